// The one explicit call that registers grit's built-in wheel drivers.
#pragma once

#include "coupling/WheelDriver.h"

namespace grit
{

/// Registers every built-in driver from the table in BuiltinDrivers.cpp.
void RegisterBuiltinDrivers(DriverRegistry& registry);
/// A registry with the built-ins already registered.
DriverRegistry MakeBuiltinDriverRegistry();

} // namespace grit
