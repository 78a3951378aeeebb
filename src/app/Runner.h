// Running a scene end to end: build, step, write results, snapshots, checkpoints and the summary,
// and evaluate expectations. Used by `grit run` and `grit test`, and by the tests.
#pragma once

#include "scene/Results.h"

#include <cstdint>
#include <string>
#include <vector>

namespace grit
{

struct RunOptions
{
    std::string scene;                  ///< scene file
    std::vector<std::string> overrides; ///< path.to.key=value
    /// result.h5, result.xmf, checkpoint.h5 go here; "": grit-out, or for a resume the checkpoint's
    /// folder. A resume writes the result of this folder, which must be the checkpoint's run.
    std::string outDir;
    int threads = 0;           ///< 0: the scene's solver.threads, else all available
    std::string resume;        ///< checkpoint to continue from ("" for a new run)
    bool force = false;        ///< a new run may replace the folder's existing result
    bool progress = true;      ///< a progress line (rewritten on a terminal, plain lines otherwise)
    double progressEvery = 30; ///< s between plain progress lines when stderr is not a terminal (0: none)
    /// Tests only: behave as if a signal arrived after this many steps (0: never).
    std::uint64_t interruptAfter = 0;
};

struct RunOutcome
{
    int exitCode = 0; ///< 0 done, 1 an expectation failed, 130/143 interrupted by SIGINT/SIGTERM
    bool interrupted = false;
    std::string resultPath, checkpointPath;
    Table table; ///< the whole timeseries
    std::vector<ExpectResult> expectations;
    std::uint64_t stateHash = 0; ///< GranularWorld::StateHash at the end
    /// Wall time of the whole run (s): this process's, plus, after a resume, the time up to the
    /// checkpoint it resumed from (carried in the checkpoint), so a case stopped and resumed reports
    /// about what it would have taken in one go. Work redone after the checkpoint is not counted.
    double wallSeconds = 0;
    double processWallSeconds = 0; ///< wall time of this process alone (s)
    std::uint64_t steps = 0;
};

/// Runs a scene (or resumes one). Throws a GritError for bad input; results written before an
/// error stay in the result file.
RunOutcome RunScene(const RunOptions& options);

/// SIGINT/SIGTERM handlers (core/Stop.h, InstallStopHandlers) ask a running RunScene to checkpoint
/// and stop, and a bed being built to stop unsaved.

} // namespace grit
