// The scene-driven subcommands: grit run, bed, check, info, test.
#pragma once

namespace grit
{

/// Exit codes of every grit command.
enum ExitCode : int
{
    kExitOk = 0,
    kExitFailed = 1, ///< an expectation failed (grit test / grit run with an expect block)
    kExitUsage = 2,  ///< bad command line
    kExitInput = 3,  ///< bad scene, mesh or result file (the message names file, line and key)
    kExitRuntime = 4 ///< the run itself failed
};

int RunMain(int argc, char** argv);
int BedMain(int argc, char** argv);
int CheckMain(int argc, char** argv);
int InfoMain(int argc, char** argv);
int TrackMain(int argc, char** argv);
int TestMain(int argc, char** argv);

} // namespace grit
