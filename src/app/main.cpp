// The grit command: scene-driven runs (run, bed, check, info, track, test) and two built-in demos
// (settle, wheel).
#include "SceneCommands.h"
#include "SettleCommand.h"
#include "SummarizeCommand.h"
#include "WheelCommand.h"
#include "io/ResultFile.h"

#include <cstdio>
#include <cstring>
#include <exception>

using namespace grit;

namespace
{
void Usage()
{
    std::puts("usage: grit COMMAND [options]   (grit COMMAND --help for each; grit --version)\n"
              "  run SCENE     run a scene file, writing HDF5 results, snapshots and checkpoints\n"
              "  bed SCENE     build and save the scene's settled bed\n"
              "  check SCENE   validate a scene without running it\n"
              "  info FILE.h5  what a result, bed or checkpoint file holds\n"
              "  track SCENE   how high the wheel's track stands on the scene's saved bed\n"
              "  summarize FILE.h5  a result's window means, deviations and standard errors\n"
              "  test SCENE... run scenes and check their expect blocks\n"
              "  settle        demo: a settling bed of GEMM clumps\n"
              "  wheel         demo: the paper's wheel on a small bed, without a scene file\n"
              "Exit codes: 0 ok, 1 expectation failed, 2 bad command line, 3 bad input, 4 run failed,\n"
              "130/143 stopped by SIGINT/SIGTERM.");
}
} // namespace

int main(int argc, char** argv)
{
    try
    {
        if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h"))
        {
            Usage();
            return argc < 2 ? kExitUsage : kExitOk;
        }
        const char* c = argv[1];
        if (!std::strcmp(c, "--version") || !std::strcmp(c, "version"))
        {
            std::printf("grit %s (commit %s)\n", GritVersion().c_str(), GritCommit().c_str());
            return kExitOk;
        }
        if (!std::strcmp(c, "run")) return RunMain(argc, argv);
        if (!std::strcmp(c, "bed")) return BedMain(argc, argv);
        if (!std::strcmp(c, "check")) return CheckMain(argc, argv);
        if (!std::strcmp(c, "info")) return InfoMain(argc, argv);
        if (!std::strcmp(c, "track")) return TrackMain(argc, argv);
        if (!std::strcmp(c, "summarize")) return SummarizeMain(argc, argv);
        if (!std::strcmp(c, "test")) return TestMain(argc, argv);
        if (!std::strcmp(c, "settle")) return SettleMain(argc, argv);
        if (!std::strcmp(c, "wheel")) return WheelMain(argc, argv);
        std::fprintf(stderr, "grit: unknown command '%s' (see grit --help)\n", c);
        return kExitUsage;
    }
    catch (const std::exception& e)
    {
        std::fprintf(stderr, "grit: error: %s\n", e.what());
        return kExitRuntime;
    }
}
