#include "driver/JointDrivers.h"

#include "core/Error.h"
#include "core/NumberText.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace grit
{

namespace
{
Real Required(const PluginSettings& s, const char* key, const char* plugin, const char* unit)
{
    const Real v = s.GetReal(key, std::nan(""));
    Require(std::isfinite(v), "joint driver ", plugin, ": key '", key, "' (", unit, ") is required");
    return v;
}

// A list written as "a, b, c" (the scene passes YAML lists this way).
std::vector<Real> List(const PluginSettings& s, const char* key, const char* plugin)
{
    const std::string text = s.GetText(key, "");
    Require(!text.empty(), "joint driver ", plugin, ": key '", key, "' (a list of numbers) is required");
    std::vector<Real> out;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ','))
    {
        // Items may be spaced ("1, 2"): the grammar reads the number between the spaces.
        const std::size_t first = item.find_first_not_of(" \t"), last = item.find_last_not_of(" \t");
        Real v = 0;
        const bool ok = first != std::string::npos &&
                        ParseNumberText(item.substr(first, last - first + 1), v) && std::isfinite(v);
        Require(ok, "joint driver ", plugin, ": '", key, "' must be a list of numbers, got '", text, "'");
        out.push_back(v);
    }
    return out;
}
} // namespace

ConstantSpeedDriver::ConstantSpeedDriver(const PluginSettings& s)
{
    mSpeed = Required(s, "speed", "constant_speed", "rad/s");
    mMaxTorque = Required(s, "max_torque", "constant_speed", "N m");
    mRamp = s.GetReal("ramp_time", 0.0);
    Require(mMaxTorque > 0, "joint driver constant_speed: 'max_torque' must be > 0 (N m)");
    Require(mRamp >= 0, "joint driver constant_speed: 'ramp_time' must be >= 0 (s)");
    s.Finish("constant_speed");
}

JointCommand ConstantSpeedDriver::Command(Real time)
{
    JointCommand c;
    c.speed = (mRamp > 0 ? std::min(1.0, time / mRamp) : 1.0) * mSpeed;
    c.maxTorque = mMaxTorque;
    return c;
}

ConstantTorqueDriver::ConstantTorqueDriver(const PluginSettings& s)
{
    mTorque = Required(s, "torque", "constant_torque", "N m");
    s.Finish("constant_torque");
}

JointCommand ConstantTorqueDriver::Command(Real)
{
    JointCommand c;
    c.torqueMode = true;
    c.torque = mTorque;
    return c;
}

SpeedProfileDriver::SpeedProfileDriver(const PluginSettings& s)
{
    mTimes = List(s, "times", "speed_profile");
    mSpeeds = List(s, "speeds", "speed_profile");
    mMaxTorque = Required(s, "max_torque", "speed_profile", "N m");
    Require(mTimes.size() == mSpeeds.size() && !mTimes.empty(),
            "joint driver speed_profile: 'times' and 'speeds' need the same, non-zero length");
    Require(std::is_sorted(mTimes.begin(), mTimes.end()) &&
                std::adjacent_find(mTimes.begin(), mTimes.end()) == mTimes.end(),
            "joint driver speed_profile: 'times' must increase");
    Require(mMaxTorque > 0, "joint driver speed_profile: 'max_torque' must be > 0 (N m)");
    s.Finish("speed_profile");
}

JointCommand SpeedProfileDriver::Command(Real time)
{
    JointCommand c;
    c.maxTorque = mMaxTorque;
    if (time <= mTimes.front())
        c.speed = mSpeeds.front();
    else if (time >= mTimes.back())
        c.speed = mSpeeds.back();
    else
    {
        const std::size_t k =
            std::size_t(std::upper_bound(mTimes.begin(), mTimes.end(), time) - mTimes.begin());
        const Real f = (time - mTimes[k - 1]) / (mTimes[k] - mTimes[k - 1]);
        c.speed = mSpeeds[k - 1] + f * (mSpeeds[k] - mSpeeds[k - 1]);
    }
    return c;
}

} // namespace grit
