// A sphere on a plane: slide-to-roll, rolling resistance (Eq. 11), and an incline rolling vs sliding.
#include "Helpers.h"

#include <catch2/catch.hpp>

using namespace grit;
using namespace grit::test;

namespace
{
constexpr Real kR = 0.01, kE = 1e8, kNu = 0.25, kRho = 2500, kG = 9.81;

struct Plane
{
    Scene s;
    MaterialId m = 0;
};

// A sphere resting on the plane z = 0 at its static overlap, under gravity g (m/s^2) that may be tilted.
Plane MakePlane(Real mu, Real mur, const Vec3& g, Real dtFraction, const Vec3& v0, const Vec3& w0)
{
    Plane p{MakeScene(kR, g), 0};
    auto& w = *p.s.world;
    p.m = w.Materials().Add(Elastic("m", kE, kNu, kRho));
    const MaterialId wall = w.Materials().Add(Rigid("wall"));
    w.Materials().SetPair(p.m, p.m, Pair(0.5, mu, mur));
    w.Materials().SetPair(p.m, wall, Pair(0.5, mu, mur));
    w.SetContactModel(HertzMindlin());
    w.AddWall(std::make_unique<PlaneWall>(Vec3::Zero(), Vec3::UnitZ(), wall));
    const Real mass = kRho * 4.0 / 3.0 * kPi * kR * kR * kR;
    const Real Estar = kE / (1 - kNu * kNu);
    const Real delta = std::pow(mass * std::abs(g.z()) / (4.0 / 3.0 * Estar * std::sqrt(kR)), 2.0 / 3.0);
    w.AddClump(p.s.sphere, Vec3(0, 0, kR - delta), Quat::Identity(), 1, p.m, v0, w0);
    w.SetTimeStepFraction(dtFraction);
    return p;
}
} // namespace

TEST_CASE("Slide to roll: rolling starts at 2 v0 / (7 mu g) with speed 5 v0 / 7", "[plane][friction]")
{
    const Real fraction = GENERATE(0.1, 0.3);
    const Real mu = 0.3, v0 = 0.5;
    Plane p = MakePlane(mu, 0, Vec3(0, 0, -kG), fraction, Vec3(v0, 0, 0), Vec3::Zero());
    auto& w = *p.s.world;
    const Real tWant = 2 * v0 / (7 * mu * kG);
    Real tRoll = -1;
    while (w.Time() < 2 * tWant)
    {
        w.Step();
        const auto& P = w.Particles();
        const Real slip = P.velocity[0].x() - P.angularVelocity[0].y() * kR;
        if (tRoll < 0 && slip < 1e-3 * v0) tRoll = w.Time();
    }
    INFO("dt fraction " << fraction);
    CHECK(tRoll == Approx(tWant).epsilon(0.01));
    CHECK(w.Particles().velocity[0].x() == Approx(5 * v0 / 7).epsilon(0.005));
    const Real mass = w.Particles().mass[0];
    const Real lost = 0.5 * mass * v0 * v0 - w.KineticEnergy();
    CHECK(lost == Approx(mass * v0 * v0 / 7).epsilon(0.01));
}

TEST_CASE("Rolling resistance: deceleration (5/7) mu_r g and stopping distance 7 v0^2 / (10 mu_r g)",
          "[plane][rolling]")
{
    const Real fraction = GENERATE(0.1, 0.3);
    const Real mur = 0.02, v0 = 0.2;
    Plane p = MakePlane(0.5, mur, Vec3(0, 0, -kG), fraction, Vec3(v0, 0, 0), Vec3(0, v0 / kR, 0));
    auto& w = *p.s.world;
    const Real aWant = 5.0 / 7.0 * mur * kG;
    // Measure the deceleration over the first half of the stopping time.
    const Real tHalf = 0.5 * v0 / aWant;
    w.Step(std::size_t(tHalf / w.TimeStep()));
    const Real aGot = (v0 - w.Particles().velocity[0].x()) / w.Time();
    std::size_t guard = 0;
    while (w.Particles().velocity[0].x() > 1e-6 && guard++ < 10000000)
        w.Step();
    w.Step(1000); // it must stay stopped, not roll back
    INFO("dt fraction " << fraction);
    CHECK(aGot == Approx(aWant).epsilon(0.01));
    CHECK(w.Particles().position[0].x() == Approx(7 * v0 * v0 / (10 * mur * kG)).epsilon(0.01));
    CHECK(std::abs(w.Particles().velocity[0].x()) < 1e-4 * v0);
    CHECK(std::abs(w.Particles().angularVelocity[0].y()) < 1e-4 * v0 / kR);
}

TEST_CASE("Incline: rolls at (5/7) g sin(theta) when tan(theta) <= 3.5 mu, else slides at g (sin - mu cos)",
          "[plane][friction]")
{
    const Real fraction = GENERATE(0.1, 0.3);
    const Real mu = 0.2; // rolling limit: tan(theta) = 0.7, theta = 35 deg
    for (Real deg : {20.0, 30.0, 45.0, 60.0})
    {
        const Real th = deg * kPi / 180;
        Plane p =
            MakePlane(mu, 0, kG * Vec3(std::sin(th), 0, -std::cos(th)), fraction, Vec3::Zero(), Vec3::Zero());
        auto& w = *p.s.world;
        w.Step(std::size_t(0.2 / w.TimeStep()));
        const auto& P = w.Particles();
        const Real a = 2 * P.position[0].x() / (w.Time() * w.Time());
        const bool rolls = std::tan(th) <= 3.5 * mu;
        const Real want = rolls ? 5.0 / 7.0 * kG * std::sin(th) : kG * (std::sin(th) - mu * std::cos(th));
        INFO("theta = " << deg << " deg, dt fraction " << fraction);
        CHECK(a == Approx(want).epsilon(0.01));
        const Real slip = P.velocity[0].x() - P.angularVelocity[0].y() * kR;
        if (rolls)
            CHECK(std::abs(slip) < 0.01 * P.velocity[0].x());
        else
            CHECK(slip > 0.1 * P.velocity[0].x());
    }
}

TEST_CASE("Incline with rolling resistance: at rest while tan(theta) <= mu_r, rolls away above",
          "[plane][rolling]")
{
    const Real fraction = GENERATE(0.1, 0.3);
    const Real mur = 0.1;
    for (Real tanTh : {0.05, 0.09, 0.12})
    {
        const Real th = std::atan(tanTh);
        Plane p = MakePlane(0.8, mur, kG * Vec3(std::sin(th), 0, -std::cos(th)), fraction, Vec3::Zero(),
                            Vec3::Zero());
        auto& w = *p.s.world;
        w.Step(std::size_t(0.5 / w.TimeStep()));
        const Real x = w.Particles().position[0].x();
        INFO("tan(theta) = " << tanTh << ", dt fraction " << fraction);
        if (tanTh <= mur)
            CHECK(std::abs(x) < 1e-3 * kR);
        else
        {
            // Net rolling torque (tan - mu_r) m g R cos: a = (5/7) g cos (tan - mu_r).
            const Real want = 5.0 / 7.0 * kG * std::cos(th) * (tanTh - mur);
            CHECK(2 * x / (w.Time() * w.Time()) == Approx(want).epsilon(0.03));
        }
    }
}
