// A spinning asymmetric clump in free flight: angular momentum and energy are conserved.
#include "Helpers.h"

#include <catch2/catch.hpp>

using namespace grit;
using namespace grit::test;

TEST_CASE("Free asymmetric clump conserves angular momentum (round-off) and energy", "[clump][integrator]")
{
    const Real dt = GENERATE(1e-4, 4e-4);
    WorldSettings ws;
    ws.gravity = Vec3::Zero();
    GranularWorld w(ws);
    const MaterialId m = w.Materials().Add(Elastic("m", 1e8, 0.25, 2500));
    w.Materials().SetPair(m, m, Pair(0.5, 0.5));
    const TemplateId t = w.AddTemplate(ClumpTemplate(
        "tri",
        {{Vec3(0, 0, 0), 0.01}, {Vec3(0.012, 0.004, -0.002), 0.008}, {Vec3(-0.003, 0.011, 0.006), 0.006}}));
    // Spin about an axis near the intermediate one, the hard case (it tumbles).
    w.AddClump(t, Vec3::Zero(), Quat(Eigen::AngleAxis<Real>(0.3, Vec3(1, 2, 3).normalized())), 1, m,
               Vec3(0.1, 0, 0), Vec3(3, 40, 5));
    w.SetContactModel(HertzMindlin());
    w.SetTimeStep(dt);
    w.Step(1);
    const Vec3 L0 = w.Particles().angularMomentum[0];
    const Real E0 = w.KineticEnergy();
    Real worstE = 0;
    for (int k = 0; k < 10000; ++k)
    {
        w.Step();
        worstE = std::max(worstE, std::abs(w.KineticEnergy() - E0) / E0);
    }
    const Vec3 L1 = w.Particles().angularMomentum[0];
    INFO("dt = " << dt);
    CHECK((L1 - L0).norm() < 1e-12 * L0.norm());
    CHECK(worstE < 1e-3);
    // The body really tumbled: its angular velocity changed direction.
    CHECK(w.Particles().angularVelocity[0].normalized().dot(Vec3(3, 40, 5).normalized()) < 0.999);
    CHECK(w.Particles().position[0].x() == Approx(0.1 * w.Time()).epsilon(1e-12));
}

TEST_CASE("Energy error of the free rotation shrinks as dt^2 (second order)", "[clump][integrator]")
{
    auto run = [](Real dt)
    {
        WorldSettings ws;
        ws.gravity = Vec3::Zero();
        GranularWorld w(ws);
        const MaterialId m = w.Materials().Add(Elastic("m", 1e8, 0.25, 2500));
        w.Materials().SetPair(m, m, Pair(0.5));
        const TemplateId t = w.AddTemplate(MakeSphereChainTemplate("pair", 2, 0.01, 0.3747));
        w.AddClump(t, Vec3::Zero(), Quat::Identity(), 1, m, Vec3::Zero(), Vec3(20, 5, 1));
        w.SetContactModel(HertzMindlin());
        w.SetTimeStep(dt);
        w.Step(1);
        const Real E0 = w.KineticEnergy();
        Real worst = 0;
        while (w.Time() < 0.5)
        {
            w.Step();
            worst = std::max(worst, std::abs(w.KineticEnergy() - E0) / E0);
        }
        return worst;
    };
    const Real e1 = run(2e-3), e2 = run(1e-3);
    CHECK(e1 > 0);
    CHECK(e1 / e2 == Approx(4.0).epsilon(0.25));
}
