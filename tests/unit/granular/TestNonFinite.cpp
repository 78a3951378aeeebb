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
