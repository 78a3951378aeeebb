// Wheel and joint drivers from plugin libraries (include/grit/Plugin.h), behind the rig's
// WheelDriver and the vehicles' JointDriver interfaces.
#pragma once

#include "coupling/JointDriver.h"
#include "coupling/WheelDriver.h"

#include <string>

namespace grit
{

/// Loads `path` and registers its wheel drivers into `wheel` and its joint drivers into `joint`
/// (either may be null: that kind is ignored). Throws a GritError naming the file when it
/// cannot be loaded or registers nothing of the kinds asked for.
void LoadDriverLibrary(const std::string& path, DriverRegistry* wheel, JointDriverRegistry* joint);

} // namespace grit
