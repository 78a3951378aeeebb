// The run's health watches (WorldSettings::maxOverlap, maxEnergyGain, and the checkpoint held to
// them): each stops a failing run that the finite-state and speed checks let through, and none
// stops a resolved one.
#include "Helpers.h"

#include <catch2/catch.hpp>

using namespace grit;
using namespace grit::test;

namespace
{
constexpr Real kR = 0.01, kE = 1e8, kNu = 0.25, kRho = 2500;

// Static Hertz load of a sphere pressed into a rigid plane by `fraction` of its radius:
// F = 4/3 E* sqrt(R) delta^(3/2), E* = E / (1 - nu^2) (Johnson, Contact Mechanics, Eq. 4.23).
Real HertzLoad(Real fraction)
{
    const Real Estar = kE / (1 - kNu * kNu), delta = fraction * kR;
    return 4.0 / 3.0 * Estar * std::sqrt(kR) * std::pow(delta, 1.5);
}

// A damped sphere pressed into the plane z = 0 by a force ramped to F (N) over the first quarter of
// `steps` steps at `dtFraction` of the Rayleigh step, without gravity; returns its overlap (m).
Real PressIntoPlane(Real F, Real maxOverlap, Real dtFraction, int steps)
{
    WorldSettings ws;
    ws.gravity = Vec3::Zero();
    ws.maxOverlap = maxOverlap;
    ws.maxSpeed = 0; // the watch under test is the overlap's
    GranularWorld w(ws);
    const TemplateId t = w.AddTemplate(ClumpTemplate("s", {{Vec3::Zero(), kR}}));
    const MaterialId m = w.Materials().Add(Elastic("m", kE, kNu, kRho));
    const MaterialId wall = w.Materials().Add(Rigid("wall"));
    w.Materials().SetPair(m, m, Pair(0.2));
    w.Materials().SetPair(m, wall, Pair(0.2));
    w.SetContactModel(HertzMindlin());
    w.AddWall(std::make_unique<PlaneWall>(Vec3::Zero(), Vec3::UnitZ(), wall));
    w.AddClump(t, Vec3(0, 0, kR), Quat::Identity(), 1, m);
    w.SetTimeStepFraction(dtFraction);
    for (int k = 0; k < steps; ++k)
    {
        w.Particles().externalForce[0] = Vec3(0, 0, -F * std::min(1.0, 4.0 * (k + 1) / steps));
        w.Step();
        w.RequireFiniteState();
    }
    return kR - w.Particles().position[0].z();
}

// Two elastic spheres (r = 1 cm) meeting head-on at 0.5 m/s each, no gravity; returns the kinetic
// energy after the collision over the one before.
Real HeadOn(Real dtFraction, Real maxEnergyGain, Real maxSpeed = -1)
{
    WorldSettings ws;
    ws.gravity = Vec3::Zero();
    ws.maxEnergyGain = maxEnergyGain;
    ws.maxSpeed = maxSpeed;
    GranularWorld w(ws);
    const TemplateId t = w.AddTemplate(ClumpTemplate("s", {{Vec3::Zero(), kR}}));
    const MaterialId m = w.Materials().Add(Elastic("m", kE, kNu, kRho));
    w.Materials().SetPair(m, m, Pair(1.0, 0.0));
    w.SetContactModel(HertzMindlin());
    w.AddClump(t, Vec3(-1.01 * kR, 0, 0), Quat::Identity(), 1, m, Vec3(0.5, 0, 0));
    w.AddClump(t, Vec3(1.01 * kR, 0, 0), Quat::Identity(), 1, m, Vec3(-0.5, 0, 0));
    w.SetTimeStep(dtFraction * w.RayleighTimeStep());
    const Real e0 = w.KineticEnergy();
    const int steps = int(std::ceil(0.002 / w.TimeStep())); // contact lasts about 0.2 ms
    for (int k = 0; k < steps; ++k)
    {
        w.Step();
        w.RequireFiniteState();
    }
    return w.KineticEnergy() / e0;
}
} // namespace

TEST_CASE("A sphere pressed to the static Hertz overlap runs; pressed past max_overlap it stops the run",
          "[health][overlap]")
{
    // Resolved at two steps: the settled overlap is Hertz's, within 1 %.
    for (const Real dt : {0.1, 0.05})
        CHECK(PressIntoPlane(HertzLoad(0.3), 0.5, dt, 20000) == Approx(0.3 * kR).epsilon(0.01));
    // A load for 0.7 r (a body forced through the soil) stops the run naming the contact, the
    // depth and the bound.
    CHECK_THROWS_WITH(PressIntoPlane(HertzLoad(0.7), 0.5, 0.1, 20000),
                      Catch::Contains("contacts failed") && Catch::Contains("particle 0 and wall 0") &&
                          Catch::Contains("max_overlap = 0.5"));
    // With the watch off it settles there, as the law says: the watch is what stopped it.
    CHECK(PressIntoPlane(HertzLoad(0.7), 0.0, 0.1, 20000) == Approx(0.7 * kR).epsilon(0.01));
}

TEST_CASE("Energy gained with nothing doing work stops the run below the speed bound", "[health][energy]")
{
    // At 4 x the Rayleigh step the contact is not resolved: the pair leaves with several times its
    // energy yet well below the speed bound (10 m/s + 10 x 0.5 m/s), so only the energy watch sees it.
    const Real gained = HeadOn(4.0, 0.0);
    REQUIRE(gained > 2.5);
    REQUIRE(std::sqrt(gained) * 0.5 < 15.0);
    CHECK_THROWS_WITH(HeadOn(4.0, 1.0), Catch::Contains("the energy grew") &&
                                            Catch::Contains("nothing doing work") &&
                                            Catch::Contains("Rayleigh step"));
    // Resolved steps keep the energy (an elastic collision, e = 1) and pass the watch.
    for (const Real dt : {0.2, 0.1})
        CHECK(HeadOn(dt, 1.0) == Approx(1.0).epsilon(2e-3));
}

TEST_CASE("A checkpoint is held to the run's own bounds when it is restored", "[health][checkpoint]")
{
    WorldSettings ws;
    ws.gravity = Vec3(0, 0, -9.81);
    GranularWorld w(ws);
    const TemplateId t = w.AddTemplate(ClumpTemplate("s", {{Vec3::Zero(), kR}}));
    const MaterialId m = w.Materials().Add(Elastic("m", kE, kNu, kRho));
    w.Materials().SetPair(m, m, Pair(0.5, 0.3));
    w.SetContactModel(HertzMindlin());
    // A row of four touching spheres falling freely: neighbours of one another.
    for (int k = 0; k < 4; ++k)
        w.AddClump(t, Vec3(2 * kR * k, 0, 0.05), Quat::Identity(), 1, m);
    w.SetTimeStepFraction(0.1);
    w.Step(50);
    const GranularWorld::Checkpoint good = w.SaveCheckpoint();
    REQUIRE(good.maxSpeed == Approx(10.0)); // 10 m/s + 10 x (at rest, all at one height)
    // The untouched checkpoint restores; one with a particle at 1e6 m/s does not.
    CHECK_NOTHROW(w.RestoreCheckpoint(good));
    GranularWorld::Checkpoint fast = good;
    fast.velocity[2] = Vec3(1e6, 0, 0);
    CHECK_THROWS_WITH(w.RestoreCheckpoint(fast),
                      Catch::Contains("faster than solver.max_speed") && Catch::Contains("particle 2"));
    // Two neighbours moved into one another.
    GranularWorld::Checkpoint deep = good;
    deep.position[1] = deep.position[0] + Vec3(0.5 * kR, 0, 0); // 1.5 radii deep
    CHECK_THROWS_WITH(w.RestoreCheckpoint(deep),
                      Catch::Contains("contacts failed") && Catch::Contains("particle 0 and particle 1"));
}
