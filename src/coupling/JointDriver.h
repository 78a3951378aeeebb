// Joint drivers: what a vehicle's motor joints are told each step (a speed, or a torque). Drivers
// are plugins (plugins/driver), built by name from plain settings through a JointDriverRegistry.
#pragma once

#include "core/Types.h"
#include "granular/NamedRegistry.h"

#include <memory>
#include <string>

namespace grit
{

/// What a joint driver asks of its revolute joint for the step that starts at a given time.
struct JointCommand
{
    bool torqueMode = false; ///< false: a velocity motor; true: a torque applied directly
    Real speed = 0;          ///< rad/s of the joint's body b relative to a (velocity motor)
    Real maxTorque = 0;      ///< N m the velocity motor may use
    Real torque = 0;         ///< N m on b about the axis (and its reaction on a), torque mode
};

class JointDriver
{
public:
    virtual ~JointDriver() = default;
    virtual std::string Name() const = 0;
    /// The command for the step starting at `time` (s).
    virtual JointCommand Command(Real time) = 0;
};

/// Joint drivers by name; built-ins come from the table in plugins/BuiltinDrivers.cpp.
class JointDriverRegistry : public NamedRegistry<JointDriver>
{
public:
    JointDriverRegistry() : NamedRegistry<JointDriver>("joint driver") {}
};

} // namespace grit
