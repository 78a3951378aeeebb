// `grit wheel`: the coupled single-wheel rig on a small settled bed.
#pragma once

namespace grit
{

/// Runs `grit wheel ARGS...` (argv[1] is "wheel"); returns the exit code.
int WheelMain(int argc, char** argv);

} // namespace grit
