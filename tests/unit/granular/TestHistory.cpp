// Contact history survives neighbour rebuilds: static friction holds without creep.
#include "Helpers.h"

#include <catch2/catch.hpp>

using namespace grit;
using namespace grit::test;

TEST_CASE("A sphere held by static and rolling friction does not creep through rebuilds", "[history]")
{
    const std::size_t every = GENERATE(1, 7);
    const Real r = 0.01, E = 1e8, nu = 0.25, rho = 2500, mu = 0.5, mur = 0.6, g = 9.81;
    WorldSettings ws;
    ws.gravity = Vec3(0, 0, -g);
    ws.rebuildEvery = every;
    GranularWorld w(ws);
    const TemplateId t = w.AddTemplate(ClumpTemplate("s", {{Vec3::Zero(), r}}));
    const MaterialId m = w.Materials().Add(Elastic("m", E, nu, rho));
    const MaterialId wall = w.Materials().Add(Rigid("wall"));
    w.Materials().SetPair(m, m, Pair(0.3, mu, mur));
    w.Materials().SetPair(m, wall, Pair(0.3, mu, mur));
    w.SetContactModel(HertzMindlin());
    w.AddWall(std::make_unique<PlaneWall>(Vec3::Zero(), Vec3::UnitZ(), wall));
    w.AddClump(t, Vec3(0, 0, r), Quat::Identity(), 1, m);
    w.SetTimeStepFraction(0.2);
    w.Step(std::size_t(0.05 / w.TimeStep())); // settle
    const Real mass = w.Particles().mass[0];
    // A pull through the centre at 60 % of the sliding limit, applied at once: the tangential spring
    // overshoots by a third (e = 0.3) before it settles. Its rolling moment, F r with the overshoot,
    // stays below mu_r F_n r, so rolling friction holds the spin and the spring holds the slide.
    const Real F = 0.6 * mu * mass * g;
    w.Particles().externalForce[0] = Vec3(F, 0, 0);
    const std::size_t n = std::size_t(0.05 / w.TimeStep());
    w.Step(n);
    const Real x1 = w.Particles().position[0].x();
    const std::size_t rebuilds1 = w.RebuildCount();
    w.Step(20 * n);
    const Real x2 = w.Particles().position[0].x();
    INFO("rebuild every " << every << " steps");
    CHECK(w.RebuildCount() - rebuilds1 >= 20 * n / every);
    // Elastic stretch of the Mindlin spring, F / S_t with S_t = 8 G* sqrt(R delta) (Eq. 9).
    const Real delta = std::pow(mass * g / (4.0 / 3.0 * E / (1 - nu * nu) * std::sqrt(r)), 2.0 / 3.0);
    const Real St = 8 * (E / (2 * (1 + nu)) / (2 - nu)) * std::sqrt(r * delta);
    CHECK(x1 == Approx(F / St).epsilon(0.05));
    CHECK(std::abs(x2 - x1) < 1e-3 * F / St);
}

TEST_CASE("A clump held by static friction and rolling resistance stays put through rebuilds", "[history]")
{
    const std::size_t every = GENERATE(1, 5);
    const Real r = 0.01, g = 9.81, mu = 0.5;
    WorldSettings ws;
    ws.gravity = Vec3(0, 0, -g);
    ws.rebuildEvery = every;
    GranularWorld w(ws);
    const TemplateId t = w.AddTemplate(MakeSphereChainTemplate("pair", 2, r, 0.3747));
    const MaterialId m = w.Materials().Add(Elastic("m", 1e8, 0.25, 2500));
    const MaterialId wall = w.Materials().Add(Rigid("wall"));
    w.Materials().SetPair(m, m, Pair(0.3, mu));
    w.Materials().SetPair(m, wall, Pair(0.3, mu));
    w.SetContactModel(HertzMindlin());
    w.AddWall(std::make_unique<PlaneWall>(Vec3::Zero(), Vec3::UnitZ(), wall));
    // A two-sphere clump lying on its side cannot roll along its axis: a pull along x must be held by
    // the two tangential springs alone.
    w.AddClump(t, Vec3(0, 0, r), Quat::Identity(), 1, m);
    w.SetTimeStepFraction(0.2);
    w.Step(std::size_t(0.05 / w.TimeStep()));
    const Real mass = w.Particles().mass[0];
    w.Particles().externalForce[0] = Vec3(0.8 * mu * mass * g, 0, 0);
    const std::size_t n = std::size_t(0.05 / w.TimeStep());
    w.Step(n);
    const Real x1 = w.Particles().position[0].x();
    w.Step(20 * n);
    const Real x2 = w.Particles().position[0].x();
    INFO("rebuild every " << every);
    // Elastic tangential displacement is micrometres; creep would grow with time.
    CHECK(std::abs(x1) < 1e-5);
    CHECK(std::abs(x2 - x1) < 1e-8);
}
