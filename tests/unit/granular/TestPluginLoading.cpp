// External plugins: a shared library with the C entry of include/grit/Plugin.h (the example plugin
// examples/plugin_linear_spring, in C) registers a model the world runs with.
#include "Helpers.h"

#include <catch2/catch.hpp>

using namespace grit;
using namespace grit::test;

TEST_CASE("An external contact-model library loads, registers and runs", "[plugins]")
{
    ContactModelRegistry r = MakeBuiltinRegistry();
    r.LoadLibrary(GRIT_TEST_PLUGIN_PATH);
    REQUIRE(r.Has("linear_spring"));
    // A sphere dropped on a plane with a linear spring bounces with e = 1 after half a period.
    const Real k = 1e5, radius = 0.01;
    Scene s = MakeScene(radius, Vec3::Zero());
    const MaterialId m = s.world->Materials().Add(Elastic("m", 1e8, 0.25, 2500));
    const MaterialId wall = s.world->Materials().Add(Rigid("wall"));
    s.world->Materials().SetPair(m, m, Pair(1.0));
    s.world->Materials().SetPair(m, wall, Pair(1.0));
    s.world->SetContactModel(r.Create("linear_spring", PluginSettings("test", {{"stiffness", "1e5"}})));
    s.world->AddWall(std::make_unique<PlaneWall>(Vec3::Zero(), Vec3::UnitZ(), wall));
    s.world->AddClump(s.sphere, Vec3(0, 0, radius), Quat::Identity(), 1, m, Vec3(0, 0, -0.1));
    const Real mass = s.world->Particles().mass[0];
    const Real halfPeriod = kPi * std::sqrt(mass / k);
    s.world->SetTimeStep(halfPeriod / 400);
    s.world->Step(410);
    CHECK(s.world->Particles().velocity[0].z() == Approx(0.1).epsilon(1e-3));
    CHECK(s.world->TouchingWallCount() == 0);
}

TEST_CASE("A plugin's bad settings are refused naming the model, the key and why", "[plugins]")
{
    ContactModelRegistry r;
    r.LoadLibrary(GRIT_TEST_PLUGIN_PATH);
    const auto make = [&](const std::string& key, const std::string& value) {
        return r.Create("linear_spring",
                        PluginSettings("scene.yaml: contact_model.settings", {{key, value}}));
    };
    CHECK_THROWS_WITH(make("stiffness", "-3"),
                      Catch::Contains("linear_spring") && Catch::Contains("stiffness must be > 0"));
    CHECK_THROWS_WITH(make("stiffness", "stiff"), Catch::Contains("stiffness") && Catch::Contains("stiff"));
    CHECK_THROWS_WITH(make("stifness", "1e5"), Catch::Contains("scene.yaml: contact_model.settings") &&
                                                   Catch::Contains("unknown key 'stifness'"));
    CHECK(make("stiffness", "2e5")->Name() == "linear_spring");
    // Loaded twice: the name is taken, and the entry's failure says so.
    CHECK_THROWS_WITH(r.LoadLibrary(GRIT_TEST_PLUGIN_PATH), Catch::Contains("grit_plugin_entry failed"));
}

TEST_CASE("Loading a missing plugin library names the file", "[plugins]")
{
    ContactModelRegistry r;
    CHECK_THROWS_WITH(r.LoadLibrary("/nonexistent/libplugin.so"),
                      Catch::Contains("/nonexistent/libplugin.so"));
}
