// Chung & Ooi test 4 in gross sliding: tangential restitution and rebound spin against rigid-body theory.
#include "Helpers.h"

#include <catch2/catch.hpp>

using namespace grit;
using namespace grit::test;

TEST_CASE("Chung-Ooi test 4: oblique impact of an Al oxide sphere in gross sliding",
          "[hertz][friction][chung-ooi]")
{
    const Real r = 0.0025, V = 3.9, mu = 0.092, e = 0.98, E = 3.8e11, nu = 0.23, rho = 4000;
    const Real fraction = GENERATE(1.0 / 60, 1.0 / 200);
    for (Real thetaDeg : {40.0, 50.0, 70.0})
    {
        Scene s = MakeScene(r);
        const MaterialId m = s.world->Materials().Add(Elastic("alox", E, nu, rho));
        const MaterialId wall = s.world->Materials().Add(Rigid("wall"));
        s.world->Materials().SetPair(m, m, Pair(e, mu));
        s.world->Materials().SetPair(m, wall, Pair(e, mu));
        s.world->SetContactModel(HertzMindlin());
        s.world->AddWall(std::make_unique<PlaneWall>(Vec3::Zero(), Vec3::UnitZ(), wall));
        const Real th = thetaDeg * kPi / 180.0, vn = V * std::cos(th), vt = V * std::sin(th);
        s.world->AddClump(s.sphere, Vec3(0, 0, 1.001 * r), Quat::Identity(), 1, m, Vec3(vt, 0, -vn));
        const Real mass = rho * 4.0 / 3.0 * kPi * r * r * r;
        s.world->SetTimeStep(fraction * Hertz(E / (1 - nu * nu), r, mass, vn).duration);
        bool touched = false;
        for (int k = 0; k < 100000; ++k)
        {
            s.world->Step();
            if (s.world->TouchingWallCount() > 0)
                touched = true;
            else if (touched)
                break;
        }
        REQUIRE(touched);
        const auto& P = s.world->Particles();
        // Rigid-body theory for a solid sphere in gross sliding (verification-benchmarks.md).
        const Real etWant = 1.0 - mu * (1.0 + e) / std::tan(th);
        const Real spinWant = 2.5 * mu * (1.0 + e) * vn / r;
        INFO("theta = " << thetaDeg << " deg, dt = tc * " << fraction);
        CHECK(P.velocity[0].x() / vt == Approx(etWant).epsilon(0.02));
        CHECK(std::abs(P.angularVelocity[0].y()) == Approx(spinWant).epsilon(0.02));
        CHECK(P.velocity[0].z() / vn == Approx(e).epsilon(0.01));
        if (thetaDeg == 50.0) CHECK(spinWant == Approx(456.65).epsilon(1e-4));
    }
}
