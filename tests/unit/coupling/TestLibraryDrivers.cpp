// Drivers from a plugin library (examples/plugin_slip_driver, C): built by name with checked
// settings, commanding what the built-ins command, keeping their state through a checkpoint.
#include "BuiltinDrivers.h"
#include "coupling/LibraryDrivers.h"

#include <catch2/catch.hpp>

using namespace grit;

TEST_CASE("A library's wheel driver commands what constant_slip commands and keeps its state",
          "[drivers][plugins]")
{
    DriverRegistry r = MakeBuiltinDriverRegistry();
    LoadDriverLibrary(GRIT_TEST_DRIVER_PLUGIN_PATH, &r, nullptr);
    const std::map<std::string, std::string> values = {
        {"omega", "3"}, {"slip", "0.25"}, {"ramp_time", "0.1"}};
    auto lib = r.Create("ramped_slip", PluginSettings("scene.yaml: wheel.driver.settings", values));
    auto builtin = r.Create("constant_slip", PluginSettings("scene.yaml: wheel.driver.settings", values));
    for (Real t : {0.0, 0.03, 0.1, 0.5})
    {
        const WheelState st{t, 0.3, 0.267};
        const WheelCommand a = lib->Command(st), b = builtin->Command(st);
        CHECK(a.omega == b.omega);
        CHECK(a.carriageSpeed == b.carriageSpeed);
        CHECK(a.sliderDriven == b.sliderDriven);
    }
    CHECK(lib->Command({0.5, 0.3, 0.267}).carriageSpeed == Approx(3 * 0.267 * 0.75).epsilon(1e-15));
    // Its state (the commands given) goes through a checkpoint.
    const std::vector<Real> saved = lib->SaveState();
    REQUIRE(saved == std::vector<Real>{5});
    auto again = r.Create("ramped_slip", PluginSettings("s", values));
    again->LoadState(saved);
    CHECK(again->SaveState() == saved);
    CHECK_THROWS_WITH(again->LoadState({1, 2}),
                      Catch::Contains("ramped_slip") && Catch::Contains("expected 1"));
}

TEST_CASE("A library driver's bad settings are refused naming the driver and the key", "[drivers][plugins]")
{
    DriverRegistry r;
    JointDriverRegistry j;
    LoadDriverLibrary(GRIT_TEST_DRIVER_PLUGIN_PATH, &r, &j);
    const auto make = [&](std::map<std::string, std::string> v)
    { return r.Create("ramped_slip", PluginSettings("scene.yaml: wheel.driver.settings", v)); };
    CHECK_THROWS_WITH(make({{"slip", "0.2"}}),
                      Catch::Contains("ramped_slip") && Catch::Contains("'omega' is required"));
    CHECK_THROWS_WITH(make({{"omega", "3"}, {"slip", "1.5"}}), Catch::Contains("slip must be below 1"));
    CHECK_THROWS_WITH(make({{"omega", "3"}, {"slip", "0.2"}, {"slipp", "0.2"}}),
                      Catch::Contains("scene.yaml: wheel.driver.settings") &&
                          Catch::Contains("unknown key 'slipp'"));
    auto joint = j.Create("ramped_speed",
                          PluginSettings("s", {{"speed", "2"}, {"max_torque", "40"}, {"ramp_time", "1"}}));
    const JointCommand c = joint->Command(0.25);
    CHECK(c.speed == 0.5);
    CHECK(c.maxTorque == 40);
    CHECK_FALSE(c.torqueMode);
    // A library asked for contact models only registers none of these: refused, naming the file.
    CHECK_THROWS_WITH(LoadDriverLibrary(GRIT_TEST_DRIVER_PLUGIN_PATH, nullptr, nullptr),
                      Catch::Contains("registered nothing"));
}
