// The one explicit call that registers grit's built-in wheel drivers.
#pragma once

#include "coupling/JointDriver.h"
#include "coupling/WheelDriver.h"

namespace grit
{

/// Registers every built-in driver from the table in BuiltinDrivers.cpp.
void RegisterBuiltinDrivers(DriverRegistry& registry);
/// A registry with the built-ins already registered.
DriverRegistry MakeBuiltinDriverRegistry();
/// Registers every built-in joint driver (vehicles) from the same file's second table.
void RegisterBuiltinJointDrivers(JointDriverRegistry& registry);
JointDriverRegistry MakeBuiltinJointDriverRegistry();

} // namespace grit
