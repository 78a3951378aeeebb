// Taking a wall away mid-run (a gate opening): from the next step it pushes nothing, and a sphere
// that rested on it falls at g.
#include "Helpers.h"

#include <catch2/catch.hpp>

using namespace grit;
using namespace grit::test;

TEST_CASE("A removed floor lets a resting sphere fall freely at g", "[wall]")
{
    for (const Real dt : {2e-5, 5e-5})
    {
        const Real g = 9.81, r = 0.01;
        Scene s = MakeScene(r, Vec3(0, 0, -g));
        GranularWorld& w = *s.world;
        const MaterialId m = w.Materials().Add(Elastic("m", 1e7, 0.3, 2500));
        const MaterialId wall = w.Materials().Add(Rigid("wall"));
        w.Materials().SetPair(m, m, Pair(0.2, 0.5));
        w.Materials().SetPair(m, wall, Pair(0.2, 0.5));
        const std::size_t floor = w.AddWall(std::make_unique<PlaneWall>(Vec3::Zero(), Vec3::UnitZ(), wall));
        w.AddClump(s.sphere, Vec3(0, 0, r), Quat::Identity(), 1, m);
        w.SetContactModel(HertzMindlin());
        w.SetTimeStep(dt);
        w.Step(std::size_t(0.2 / dt)); // comes to rest
        INFO("dt = " << dt);
        REQUIRE(w.WallForce(floor).z() == Approx(-w.Particles().mass[0] * g).epsilon(1e-3));
        REQUIRE(w.TouchingWallCount() == 1);
        const Real z0 = w.Particles().position[0].z(), v0 = w.Particles().velocity[0].z();
        const Real a0 = w.Particles().force[0].z() / w.Particles().mass[0]; // last contact push, m/s^2
        w.RemoveWall(floor);
        const std::size_t n = std::size_t(0.05 / dt);
        w.Step(n);
        const Real t = Real(n) * dt;
        CHECK(w.TouchingWallCount() == 0);
        CHECK(w.WallForce(floor).norm() == 0.0);
        // Kick-drift-kick: the first half kick still carries the floor's last push (dt/2 a0), then the
        // motion is exact free fall.
        CHECK(w.Particles().velocity[0].z() == Approx(v0 + 0.5 * dt * a0 - g * t).epsilon(1e-9));
        CHECK(w.Particles().position[0].z() ==
              Approx(z0 + (v0 + 0.5 * dt * a0) * t - 0.5 * g * t * t).epsilon(1e-9));
    }
}
