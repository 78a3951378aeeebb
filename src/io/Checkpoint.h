// Checkpoints: the full state of a run in one HDF5 file, enough to continue it bitwise.
#pragma once

#include "granular/World.h"

#include <string>
#include <vector>

namespace grit
{

struct CheckpointData
{
    std::string sceneText;   ///< resolved scene of the run (a resume must use the same)
    std::string resultPath;  ///< the run's result file (absolute path where it was written)
    std::string runId;       ///< the run's id (NewRunId), also in its result file
    std::size_t records = 0; ///< timeseries rows written up to this point
    /// Wall time (s) the run had taken up to this checkpoint, over all its processes; negative in
    /// a checkpoint written before grit carried it.
    double wallSeconds = -1;
    /// BedFingerprint of the bed the run started from; empty without a bed, or in a checkpoint
    /// written before grit carried it.
    std::string bed;
    GranularWorld::Checkpoint world;
    std::vector<Real> rigid; ///< RigidWorld::SaveState (empty without rigid bodies)
    std::vector<Real> rig;   ///< WheelRig::SaveState (empty without a wheel)
};

/// Writes atomically: a temporary file renamed over `path`, so an interrupted write keeps the
/// previous checkpoint.
void WriteCheckpoint(const std::string& path, const CheckpointData& data);
CheckpointData ReadCheckpoint(const std::string& path);

} // namespace grit
