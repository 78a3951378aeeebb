// Wheel drivers: what the rig's carriage, axle motor and slider are told to do each step. Drivers are
// plugins (plugins/driver), built by name from plain settings through a DriverRegistry.
#pragma once

#include "core/Types.h"
#include "granular/NamedRegistry.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace grit
{

/// What a driver sees of the rig.
struct WheelState
{
    Real time = 0;       ///< s since the start
    Real axleHeight = 0; ///< m
    Real radius = 0;     ///< wheel radius, m
};

/// What a driver asks for.
struct WheelCommand
{
    Real carriageSpeed = 0;    ///< forward speed of the carriage, m/s
    Real omega = 0;            ///< axle speed about +y, rad/s
    bool sliderDriven = false; ///< false: the slider is free (free sinkage)
    Real sliderVelocity = 0;   ///< wheel velocity along the slider when driven, m/s (negative lowers)
    Real maxSliderForce = 0;   ///< N
};

class WheelDriver
{
public:
    virtual ~WheelDriver() = default;
    virtual std::string Name() const = 0;
    /// The command for the step that starts at `state.time` (drivers may keep state, e.g. holding).
    virtual WheelCommand Command(const WheelState& state) = 0;
    /// State a driver keeps between steps (for checkpoints); drivers without any return nothing.
    virtual std::vector<Real> SaveState() const { return {}; }
    virtual void LoadState(const std::vector<Real>&) {}
};

/// Drivers by name; built-ins come from the table in plugins/BuiltinDrivers.cpp.
class DriverRegistry : public NamedRegistry<WheelDriver>
{
public:
    DriverRegistry() : NamedRegistry<WheelDriver>("driver") {}
};

} // namespace grit
