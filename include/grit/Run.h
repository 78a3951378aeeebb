// Running a whole scene file, as `grit run` does: result.h5, result.xmf and checkpoints in a folder.
#pragma once

#include "grit/Types.h"

#include <cstdint>
#include <string>
#include <vector>

namespace grit
{

struct RunRequest
{
    std::string scene;                  ///< scene file (docs/scenes.md)
    std::vector<std::string> overrides; ///< "path.to.key=value", as `grit run --set`
    std::string outDir;                 ///< where the result goes ("": grit-out)
    int threads = 0;                    ///< 0: the scene's solver.threads, else all available
    bool replace = false;               ///< a result already in outDir may be replaced
    std::string resume;                 ///< a checkpoint to continue from ("" for a new run)
};

struct RunReport
{
    int exitCode = 0;       ///< 0 done, 1 an expectation failed, 130/143 stopped by a signal
    std::string resultPath; ///< result.h5
    std::uint64_t steps = 0;
    double wallSeconds = 0;      ///< s
    std::uint64_t stateHash = 0; ///< the particles' state at the end (Soil::StateHash)
};

/// Runs a scene to its end. Throws Error for bad input or a run that blew up; rows written before
/// an error stay in the result file (its status says why it ended).
GRIT_API RunReport RunScene(const RunRequest& request);

} // namespace grit
