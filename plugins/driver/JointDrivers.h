// Joint drivers for vehicles: constant speed, constant torque, and a speed profile over time.
#pragma once

#include "coupling/JointDriver.h"
#include "granular/PluginSettings.h"

#include <vector>

namespace grit
{

/// constant_speed: keys speed (rad/s, required), max_torque (N m, required), ramp_time (s, default 0:
/// the speed rises linearly from 0 over it).
class ConstantSpeedDriver : public JointDriver
{
public:
    explicit ConstantSpeedDriver(const PluginSettings& s);
    std::string Name() const override { return "constant_speed"; }
    JointCommand Command(Real time) override;

private:
    Real mSpeed = 0, mMaxTorque = 0, mRamp = 0;
};

/// constant_torque: key torque (N m, required), applied to b about the axis (and -torque to a).
class ConstantTorqueDriver : public JointDriver
{
public:
    explicit ConstantTorqueDriver(const PluginSettings& s);
    std::string Name() const override { return "constant_torque"; }
    JointCommand Command(Real time) override;

private:
    Real mTorque = 0;
};

/// speed_profile: keys times (s, increasing list) and speeds (rad/s, same length), max_torque (N m);
/// the speed is interpolated linearly in time and held at the ends.
class SpeedProfileDriver : public JointDriver
{
public:
    explicit SpeedProfileDriver(const PluginSettings& s);
    std::string Name() const override { return "speed_profile"; }
    JointCommand Command(Real time) override;

private:
    std::vector<Real> mTimes, mSpeeds;
    Real mMaxTorque = 0;
};

} // namespace grit
