// The built-in joint drivers: what each commands over time, and bad settings named.
#include "BuiltinDrivers.h"
#include "core/Error.h"

#include <catch2/catch.hpp>

using namespace grit;

namespace
{
std::unique_ptr<JointDriver> Make(const std::string& name, const std::map<std::string, std::string>& keys)
{
    return MakeBuiltinJointDriverRegistry().Create(name, PluginSettings("test", keys));
}
} // namespace

TEST_CASE("Joint drivers command speed, torque or a speed profile", "[driver]")
{
    auto speed = Make("constant_speed", {{"speed", "4"}, {"max_torque", "20"}, {"ramp_time", "0.5"}});
    CHECK(speed->Command(0.25).speed == Approx(2.0));
    CHECK(speed->Command(2.0).speed == Approx(4.0));
    CHECK(speed->Command(2.0).maxTorque == 20.0);
    CHECK_FALSE(speed->Command(1.0).torqueMode);

    auto torque = Make("constant_torque", {{"torque", "-3.5"}});
    CHECK(torque->Command(1.0).torqueMode);
    CHECK(torque->Command(1.0).torque == -3.5);

    auto profile =
        Make("speed_profile", {{"times", "0, 1, 3"}, {"speeds", "0, 2, -2"}, {"max_torque", "10"}});
    CHECK(profile->Command(-1).speed == 0.0);
    CHECK(profile->Command(0.5).speed == Approx(1.0));
    CHECK(profile->Command(2.0).speed == Approx(0.0));
    CHECK(profile->Command(2.5).speed == Approx(-1.0));
    CHECK(profile->Command(9.0).speed == -2.0);

    CHECK_THROWS_WITH(Make("constant_speed", {{"speed", "1"}}), Catch::Contains("max_torque"));
    CHECK_THROWS_WITH(Make("speed_profile", {{"times", "0, 1"}, {"speeds", "1"}, {"max_torque", "1"}}),
                      Catch::Contains("same"));
    CHECK_THROWS_WITH(Make("speed_profile", {{"times", "1, 0"}, {"speeds", "1, 2"}, {"max_torque", "1"}}),
                      Catch::Contains("increase"));
    CHECK_THROWS_WITH(Make("constant_torque", {{"torque", "1"}, {"torqe", "2"}}), Catch::Contains("torqe"));
}
