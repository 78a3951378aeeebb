// External plugins: a shared library with the extern "C" entry registers a model usable by the world.
#include "Helpers.h"

#include <catch2/catch.hpp>

using namespace grit;
using namespace grit::test;

TEST_CASE("An external contact-model library loads, registers and runs", "[plugins]")
{
    ContactModelRegistry r = MakeBuiltinRegistry();
    r.LoadLibrary(GRIT_TEST_PLUGIN_PATH);
    REQUIRE(r.Has("test_linear_spring"));
    // A sphere dropped on a plane with a linear spring bounces with e = 1 after half a period.
    const Real k = 1e5, radius = 0.01;
    Scene s = MakeScene(radius, Vec3::Zero());
    const MaterialId m = s.world->Materials().Add(Elastic("m", 1e8, 0.25, 2500));
    const MaterialId wall = s.world->Materials().Add(Rigid("wall"));
    s.world->Materials().SetPair(m, m, Pair(1.0));
    s.world->Materials().SetPair(m, wall, Pair(1.0));
    s.world->SetContactModel(r.Create("test_linear_spring", PluginSettings("test", {{"stiffness", "1e5"}})));
    s.world->AddWall(std::make_unique<PlaneWall>(Vec3::Zero(), Vec3::UnitZ(), wall));
    s.world->AddClump(s.sphere, Vec3(0, 0, radius), Quat::Identity(), 1, m, Vec3(0, 0, -0.1));
    const Real mass = s.world->Particles().mass[0];
    const Real halfPeriod = kPi * std::sqrt(mass / k);
    s.world->SetTimeStep(halfPeriod / 400);
    s.world->Step(410);
    CHECK(s.world->Particles().velocity[0].z() == Approx(0.1).epsilon(1e-3));
    CHECK(s.world->TouchingWallCount() == 0);
}

TEST_CASE("Loading a missing plugin library names the file", "[plugins]")
{
    ContactModelRegistry r;
    CHECK_THROWS_WITH(r.LoadLibrary("/nonexistent/libplugin.so"),
                      Catch::Contains("/nonexistent/libplugin.so"));
}
