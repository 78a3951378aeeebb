// A blown-up step (a NaN or an overflowing state) stops the world with a NumericalFailure naming the
// particle, instead of binning NaN into the cell grid and stepping on silently.
#include "Helpers.h"
#include "core/Error.h"

#include <catch2/catch.hpp>

#include <limits>

using namespace grit;
using namespace grit::test;

namespace
{
// Two spheres 10 cm apart (clump 1 the one to break), no contact between them.
Scene TwoSpheres(Real dt)
{
    Scene s = MakeScene(0.01);
    GranularWorld& w = *s.world;
    const MaterialId m = w.Materials().Add(Elastic("m", 1e7, 0.3, 2500));
    w.Materials().SetPair(m, m, Pair(0.5, 0.5));
    w.AddClump(s.sphere, Vec3(0, 0, 0), Quat::Identity(), 1, m);
    w.AddClump(s.sphere, Vec3(0.1, 0, 0), Quat::Identity(), 1, m, Vec3(0.01, 0, 0));
    w.SetContactModel(HertzMindlin());
    w.SetTimeStep(dt);
    return s;
}
} // namespace

TEST_CASE("A NaN velocity stops the world at the next neighbour rebuild, naming the particle",
          "[granular][nonfinite]")
{
    for (const Real dt : {1e-5, 4e-5})
    {
        INFO("dt = " << dt);
        Scene s = TwoSpheres(dt);
        GranularWorld& w = *s.world;
        w.Step(10);
        CHECK(w.Particles().FirstNonFinite() == 2);
        CHECK_NOTHROW(w.RequireFiniteState());
        w.Particles().velocity[1].y() = std::numeric_limits<Real>::quiet_NaN();
        CHECK(w.Particles().FirstNonFinite() == 1);
        CHECK_THROWS_WITH(w.RequireFiniteState(),
                          Catch::Contains("by the end of step 10") && Catch::Contains("particle 1 (id 1)"));
        w.Invalidate(); // the next step rebuilds its lists, which checks first
        CHECK_THROWS_AS(w.Step(1), NumericalFailure);
        CHECK_THROWS_WITH(w.Step(1), Catch::Contains("during step 11") && Catch::Contains("time step is"));
    }
}

TEST_CASE("A finite state whose kinetic energy overflows counts as blown up", "[granular][nonfinite]")
{
    Scene s = TwoSpheres(1e-5);
    GranularWorld& w = *s.world;
    w.Particles().velocity[0] = Vec3(0, 0, 1e160); // finite, but m v^2 is beyond any double
    CHECK(std::isfinite(w.Particles().velocity[0].z()));
    CHECK(w.Particles().FirstNonFinite() == 0);
    CHECK_THROWS_AS(w.RequireFiniteState(), NumericalFailure);
    w.Particles().velocity[0] = Vec3(0, 0, 1e100); // fast, but its energy is a number
    CHECK(w.Particles().FirstNonFinite() == 2);
}

TEST_CASE("Particles placed deep in each other or in a wall are refused at the start, naming them",
          "[nonfinite][overlap]")
{
    const Real r = 0.01;
    auto world = [&](const Vec3& a, const Vec3& b, Real bound)
    {
        WorldSettings ws;
        ws.gravity = Vec3::Zero();
        ws.maxInitialOverlap = bound;
        auto w = std::make_unique<GranularWorld>(ws);
        const TemplateId t = w->AddTemplate(ClumpTemplate("s", {{Vec3::Zero(), r}}));
        const MaterialId m = w->Materials().Add(Elastic("m", 1e8, 0.25, 2500));
        const MaterialId wall = w->Materials().Add(Rigid("wall"));
        w->Materials().SetPair(m, m, Pair(0.5, 0.3));
        w->Materials().SetPair(m, wall, Pair(0.5, 0.3));
        w->SetContactModel(HertzMindlin());
        w->AddWall(std::make_unique<PlaneWall>(Vec3::Zero(), Vec3::UnitZ(), wall));
        w->AddClump(t, a, Quat::Identity(), 1, m);
        w->AddClump(t, b, Quat::Identity(), 1, m);
        w->SetTimeStepFraction(0.1);
        return w;
    };
    const Vec3 up(0, 0, 0.5);
    // Two at one point; overlapping by half a radius; one half embedded in the plane.
    CHECK_THROWS_WITH(world(up, up, 0.1)->Step(),
                      Catch::Contains("particles start overlapping: particle 0 and particle 1"));
    CHECK_THROWS_WITH(world(up, up + Vec3(1.5 * r, 0, 0), 0.1)->Step(),
                      Catch::Contains("particle 0 and particle 1 by 0.005 m") &&
                          Catch::Contains("max_initial_overlap"));
    CHECK_THROWS_WITH(world(Vec3(0, 0, 0.5 * r), up, 0.1)->Step(), Catch::Contains("particle 0 and wall 0"));
    // Touching within the bound, and any overlap with the check off, start normally.
    CHECK_NOTHROW(world(up, up + Vec3(1.95 * r, 0, 0), 0.1)->Step());
    CHECK_NOTHROW(world(up, up + Vec3(1.5 * r, 0, 0), 0.0)->Step());
}

TEST_CASE("A blow-up without NaN (a step far beyond the stable one) stops the run at solver.max_speed",
          "[nonfinite][speed]")
{
    // Two elastic spheres meeting head-on at 1 m/s: at 7.7 times the Rayleigh step the contact is
    // not resolved and they leave with thousands of times their energy, but finite.
    auto run = [](Real fraction, Real maxSpeed)
    {
        WorldSettings ws;
        ws.gravity = Vec3::Zero();
        ws.maxSpeed = maxSpeed;
        ws.maxEnergyGain = maxSpeed == 0 ? 0.0 : 1.0; // the unbounded run: no energy watch either
        GranularWorld w(ws);
        const TemplateId t = w.AddTemplate(ClumpTemplate("s", {{Vec3::Zero(), 0.01}}));
        const MaterialId m = w.Materials().Add(Elastic("m", 1e8, 0.25, 2500));
        w.Materials().SetPair(m, m, Pair(1.0, 0.0));
        w.SetContactModel(HertzMindlin());
        w.AddClump(t, Vec3(-0.0101, 0, 0), Quat::Identity(), 1, m, Vec3(0.5, 0, 0));
        w.AddClump(t, Vec3(0.0101, 0, 0), Quat::Identity(), 1, m, Vec3(-0.5, 0, 0));
        w.SetTimeStep(fraction * w.RayleighTimeStep());
        const Real e0 = w.KineticEnergy();
        for (int k = 0; k < 2000; ++k)
        {
            w.Step();
            w.RequireFiniteState();
        }
        return w.KineticEnergy() / e0;
    };
    // The default bound: 10 m/s + 10 x 0.5 m/s here; they leave at about 80 m/s.
    CHECK_THROWS_WITH(run(7.7, -1), Catch::Contains("faster than solver.max_speed") &&
                                        Catch::Contains("particle") && Catch::Contains("Rayleigh step"));
    // Without the bound it runs on, having gained energy; at a stable step it conserves it.
    CHECK(run(7.7, 0) > 1e4);
    CHECK(run(0.2, -1) == Approx(1.0).epsilon(1e-3));
}
