// The HDF5 result of a run: /timeseries (one growing dataset per column), /snapshots/<n> (particles
// and rigid meshes), /summary, and the run's attributes; plus an XDMF file beside it for ParaView.
// Records are buffered and flushed every few records, so a killed run keeps what was flushed; every
// write first reserves its room (h5::File::Reserve), so a full disk stops the run with the file as
// the last flush left it.
#pragma once

#include "core/TriangleMesh.h"
#include "granular/ParticleStore.h"
#include "io/H5.h"

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace grit
{

/// Attributes of the root group.
struct RunInfo
{
    std::string sceneFile, sceneText; ///< the scene as given, and its resolved YAML
    std::string runId;                ///< the run's id (NewRunId), also in its checkpoints
    int threads = 1;
    Real timeStep = 0, rayleighFraction = 0; ///< s, and as a fraction of the Rayleigh step
    std::string bed;                         ///< BedFingerprint of the run's bed (empty: none)
    int bedBuilder = 0;                      ///< kBedBuilder of that bed (0: none)
    Real bedSlopeX = 0, bedSlopeY = 0;       ///< its surface slopes, m/m
};

/// A rigid mesh drawn in a snapshot: body-frame mesh placed at a pose.
struct PlacedMesh
{
    std::string name;
    const TriangleMesh* mesh = nullptr;
    Vec3 position = Vec3::Zero();
    Quat orientation = Quat::Identity();
};

/// One summary entry: a quantity's mean and standard deviation over the window.
struct SummaryEntry
{
    std::string quantity;
    Real mean = 0, std = 0;
    /// Standard error of the mean by batch means (10 blocks of consecutive records, which allows
    /// for their correlation); NaN with fewer than 20 samples.
    Real sem = 0;
    std::size_t samples = 0;
};

/// The summary's window: records whose column `by` lies in [lo, hi] (in `unit`).
struct SummaryWindow
{
    std::string by = "time";
    Real lo = -1e300, hi = 1e300;
    std::string unit = "s";
};

/// Version of the result file's layout (root attribute format_version). 2: units attributes,
/// variable-length strings, the summary window as attributes and each quantity's sem.
constexpr long long kResultFormat = 2;

class ResultFile
{
public:
    /// Creates `path` (and the XDMF file beside it, same name with .xmf).
    ResultFile(const std::string& path, const std::vector<std::string>& columns, const RunInfo& info);
    /// Reopens an existing result to continue a run: keeps the first `records` timeseries rows and
    /// the snapshots taken at or before `step`, and drops the rest (written after the checkpoint).
    ResultFile(const std::string& path, const std::vector<std::string>& columns, std::size_t records,
               std::uint64_t step);

    /// Buffers one timeseries row (same order as the columns); flushes every `flushEvery` rows.
    void Add(const std::vector<Real>& row);
    void SetFlushEvery(std::size_t n) { mFlushEvery = n; }
    /// Writes buffered rows and flushes the file to disk.
    void Flush();
    std::size_t Records() const { return mRecords + mBuffer.size(); }
    /// Rows on disk (those of the last successful flush).
    std::size_t FlushedRecords() const { return mRecords; }

    /// Writes /snapshots/<n> for the particles and meshes at `step`/`time` (s); rewrites the XDMF.
    void Snapshot(std::uint64_t step, Real time, const ParticleStore& p,
                  const std::vector<PlacedMesh>& meshes);
    /// Writes /summary (replacing an earlier one): window description, entries, and `attributes`
    /// (name, value in SI units) on the group.
    void Summary(const std::string& window, const SummaryWindow& w, const std::vector<SummaryEntry>& entries,
                 const std::vector<std::pair<std::string, Real>>& attributes = {});
    /// Sets a root attribute (e.g. wall time, status).
    void SetAttribute(const std::string& name, const std::string& value);
    void SetAttribute(const std::string& name, Real value);
    /// After a failure: writes the root `status` into the room every reservation kept for it and
    /// flushes; false (and nothing written) when the file was abandoned or that room is gone.
    bool SetFinalStatus(const std::string& status);
    /// False once a write failed part way (the file keeps what the last flush left).
    bool Writable() const { return !mFile->Abandoned(); }
    const std::string& Path() const { return mFile->Path(); }

private:
    struct SnapshotInfo
    {
        std::uint64_t step;
        Real time;
        std::size_t clumps, spheres;
        std::vector<std::pair<std::string, std::size_t>> meshes; // name, triangle count
        std::vector<std::size_t> vertices;
    };
    void WriteXdmf() const;
    void WriteHeader(const std::vector<std::string>& columns, const RunInfo& info);
    void FlushRows();
    void WriteSnapshot(std::uint64_t step, Real time, const ParticleStore& p,
                       const std::vector<PlacedMesh>& meshes);
    void WriteSummary(const std::string& window, const SummaryWindow& w,
                      const std::vector<SummaryEntry>& entries,
                      const std::vector<std::pair<std::string, Real>>& attributes);
    /// Runs `write`; on a WriteFailure abandons the file (h5::File::Abandon) and rethrows.
    template <typename F> void Guarded(F&& write);

    std::unique_ptr<h5::File> mFile;
    std::string mXdmfPath;
    std::vector<std::string> mColumns;
    std::vector<std::vector<Real>> mBuffer;
    std::size_t mRecords = 0, mFlushEvery = 10;
    std::vector<SnapshotInfo> mSnapshots;
};

/// Version text "grit <version> (<git commit>)" built into this binary.
std::string GritVersion();
std::string GritCommit();

} // namespace grit
