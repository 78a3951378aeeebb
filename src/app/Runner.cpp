#include "app/Runner.h"

#include "core/Error.h"
#include "core/Parallel.h"
#include "core/Stop.h"
#include "granular/MeshWall.h"
#include "io/Checkpoint.h"
#include "io/H5.h"
#include "io/OutputLock.h"
#include "scene/Simulation.h"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <unistd.h>

namespace grit
{

namespace
{

// One progress line: rewritten in place on a terminal; elsewhere (a batch job, nohup, tee) a plain
// line every `plainEvery` seconds (0: none), so a log shows the run is alive and when it ends.
class Progress
{
public:
    Progress(bool enabled, double plainEvery)
        : mOn(enabled && isatty(STDERR_FILENO)), mPlain(enabled && !mOn && plainEvery > 0),
          mEvery(plainEvery), mLast(std::chrono::steady_clock::now())
    {
    }
    void Line(const std::string& text)
    {
        if (mPlain)
        {
            const auto now = std::chrono::steady_clock::now();
            if (std::chrono::duration<double>(now - mLast).count() < mEvery) return;
            mLast = now;
            std::fprintf(stderr, "grit: progress: %s\n", text.c_str());
            std::fflush(stderr);
            return;
        }
        if (!mOn) return;
        std::fprintf(stderr, "\r%-100s", text.c_str());
        std::fflush(stderr);
        mDirty = true;
    }
    /// A line for an enabled progress report only (as the start of a run), always as a whole line.
    void Info(const std::string& text)
    {
        if (!mOn && !mPlain) return;
        Milestone(text);
    }
    /// A line worth keeping (always printed, also when not on a terminal).
    void Milestone(const std::string& text)
    {
        Done();
        std::fprintf(stderr, "grit: %s\n", text.c_str());
    }
    void Done()
    {
        if (mOn && mDirty) std::fprintf(stderr, "\n");
        mDirty = false;
    }

private:
    bool mOn, mPlain;
    double mEvery; // s
    std::chrono::steady_clock::time_point mLast;
    bool mDirty = false;
};

CheckpointData Capture(Simulation& sim, const std::string& bed, const std::string& resultPath,
                       std::size_t records, double wallSeconds)
{
    CheckpointData d;
    d.wallSeconds = wallSeconds;
    d.sceneText = sim.GetScene().resolvedText;
    d.bed = bed;
    d.resultPath = resultPath;
    d.records = records;
    d.world = sim.Soil().SaveCheckpoint();
    if (sim.Rigid()) d.rigid = sim.Rigid()->SaveState();
    d.rig = sim.SaveCouplingState();
    return d;
}

std::vector<PlacedMesh> Placed(Simulation& sim)
{
    return sim.Meshes();
}
} // namespace

RunOutcome RunScene(const RunOptions& opt)
{
    const auto t0 = std::chrono::steady_clock::now();
    // The output folder: -o, else grit-out, or for a resume the checkpoint's own folder (a copied
    // run folder resumes into itself). One writer at a time; an existing result is replaced only
    // when asked.
    const bool resuming = !opt.resume.empty();
    Require(!resuming || std::filesystem::is_regular_file(opt.resume), "--resume ", opt.resume,
            std::filesystem::is_directory(opt.resume)
                ? ": is a folder; give its checkpoint, e.g. --resume " +
                      (std::filesystem::path(opt.resume) / "checkpoint.h5").string()
                : std::string(": no such checkpoint file"));
    std::filesystem::path dir = opt.outDir;
    if (dir.empty())
        dir = resuming ? std::filesystem::absolute(opt.resume).parent_path()
                       : std::filesystem::path("grit-out");
    Require(!std::filesystem::exists(dir) || std::filesystem::is_directory(dir), "-o ", dir.string(),
            ": exists and is not a folder");
    std::filesystem::create_directories(dir);
    const OutputLock lock(dir.string());
    const std::filesystem::path resultFile = dir / "result.h5";
    if (!resuming && !opt.force && std::filesystem::exists(resultFile))
    {
        std::string status = "unreadable";
        try
        {
            h5::File f(resultFile.string(), h5::Mode::ReadOnly);
            if (h5::HasAttr(f.Id(), "status")) status = h5::GetAttrString(f.Id(), "status");
        }
        catch (const std::exception&)
        {
        }
        Fail("-o ", dir.string(), ": ", resultFile.string(), " exists (status: ", status,
             "); pass --force to replace it, --resume ", (dir / "checkpoint.h5").string(),
             " to continue its run, or choose another folder");
    }
    Scene scene = LoadScene(opt.scene, opt.overrides);
    const int threads = opt.threads > 0 ? opt.threads : scene.solver.threads;
    if (threads > 0) SetThreadCount(threads);
    Progress progress(opt.progress, opt.progressEvery);
    if (scene.bed && !std::filesystem::exists(scene.bed->file))
        progress.Milestone("building the bed " + scene.bed->file + " (saved for later runs)");
    Simulation sim(scene,
                   [&](const std::string& line)
                   {
                       if (line.rfind("bed: layer", 0) == 0 || line.rfind("bed saved", 0) == 0)
                           progress.Milestone(line);
                       else
                           progress.Line(line);
                   });
    progress.Done();
    {
        const ParticleStore& P = sim.Soil().Particles();
        const Real dtSoil = sim.Soil().TimeStep();
        char line[256];
        if (scene.solver.endWheelX)
            std::snprintf(line, sizeof line, "until the wheel reaches x = %.4g m", *scene.solver.endWheelX);
        else
            std::snprintf(line, sizeof line, "about %.4g steps to t = %.4g s", scene.solver.endTime / dtSoil,
                          scene.solver.endTime);
        const std::string end = line;
        std::snprintf(line, sizeof line,
                      "%zu particles (%zu spheres), time step %.4g s (%.3g of the Rayleigh step), %s",
                      P.ClumpCount(), P.SphereCount(), dtSoil, sim.RayleighFraction(), end.c_str());
        progress.Info(line);
    }

    RunOutcome out;
    out.resultPath = std::filesystem::absolute(resultFile).string();
    out.checkpointPath = (dir / "checkpoint.h5").string();
    out.table.columns = sim.Columns();
    std::unique_ptr<ResultFile> result;
    std::vector<Real> row;
    // Wall time before this process (s): a resumed run continues the clock of its checkpoint.
    double priorWall = 0;
    bool priorWallKnown = true;
    const auto runWall = [&]()
    { return priorWall + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
    // The bed's fingerprint, for the result, every checkpoint and a resume's check.
    const std::string bed = sim.Bed() ? BedFingerprint(*sim.Bed()) : std::string();
    // A new run's id, or the resumed run's (set from its checkpoint below).
    std::string runId = resuming ? std::string() : NewRunId();
    if (resuming)
    {
        CheckpointData cp = ReadCheckpoint(opt.resume);
        Require(cp.sceneText == scene.resolvedText, opt.resume,
                ": the checkpoint was written by a different scene "
                "(after includes, --set overrides and variables); resume with the same scene and overrides");
        // The scene names its bed by file; the fingerprint says whether that file still holds the bed
        // the run started from (a bed rebuilt since would give the run a new surface height).
        Require(cp.bed == bed, opt.resume, ": the checkpoint ",
                cp.bed.empty() ? std::string("does not record its bed (written before checkpoints did)")
                               : "was made on bed " + cp.bed,
                ", and bed.file now holds ", bed.empty() ? std::string("no bed") : "bed " + bed,
                ": run the case again from the start, without --resume");
        // The world, Bullet and the rig check what they are given but do not know the file.
        try
        {
            sim.Soil().RestoreCheckpoint(cp.world);
            if (sim.Rigid()) sim.Rigid()->LoadState(cp.rigid);
            sim.LoadCouplingState(cp.rig);
        }
        catch (const GritError& e)
        {
            Fail("checkpoint '", opt.resume, "': ", e.what());
        }
        catch (const NumericalFailure& e)
        {
            // A state beyond the run's own bounds is not one the run wrote: the file was altered.
            Fail("checkpoint '", opt.resume, "' holds a state this run cannot have reached: ", e.what());
        }
        // The rows come from the folder's result, which must be the checkpoint's run (a folder
        // written again since, or another run's copy, would mix two runs' rows).
        Require(std::filesystem::exists(out.resultPath), opt.resume, ": its run's result, ", out.resultPath,
                ", is not there (resume into the folder holding the run's result.h5, with -o)");
        {
            h5::File f(out.resultPath, h5::Mode::ReadOnly);
            const std::string id = h5::HasAttr(f.Id(), "run_id") ? h5::GetAttrString(f.Id(), "run_id") : "";
            Require(id == cp.runId, opt.resume, ": the checkpoint is of run ", cp.runId, ", but ",
                    out.resultPath, " is of ", id.empty() ? std::string("a run without an id") : "run " + id,
                    " (the folder was written by another run since): run the case again from the start");
        }
        runId = cp.runId;
        out.checkpointPath = opt.resume;
        priorWallKnown = cp.wallSeconds >= 0;
        priorWall = priorWallKnown ? cp.wallSeconds : 0.0;
        result = std::make_unique<ResultFile>(out.resultPath, sim.Columns(), cp.records, sim.StepCount());
        // The rows before the checkpoint come back from the result file for the summary.
        out.table.rows =
            ReadTimeseries(h5::File(out.resultPath, h5::Mode::ReadOnly), sim.Columns(), cp.records).rows;
    }
    else
    {
        RunInfo info;
        info.runId = runId;
        info.sceneFile = scene.file;
        info.sceneText = scene.resolvedText;
        info.threads = GetThreadCount();
        info.timeStep = sim.Soil().TimeStep();
        info.rayleighFraction = sim.RayleighFraction();
        if (const SavedBed* b = sim.Bed())
        {
            info.bed = bed;
            info.bedBuilder = b->builder;
            info.bedSlopeX = b->slopeX;
            info.bedSlopeY = b->slopeY;
        }
        RequireKnownQuantities(scene, sim.Columns());
        result = std::make_unique<ResultFile>(out.resultPath, sim.Columns(), info);
        sim.Sample(row);
        result->Add(row);
        out.table.rows.push_back(row);
        result->Snapshot(sim.StepCount(), sim.Time(), sim.Soil().Particles(), Placed(sim));
    }
    result->SetFlushEvery(std::size_t(scene.output.flushEvery));

    const OutputSpec& o = scene.output;
    const std::uint64_t every = std::uint64_t(o.timeseriesEvery);
    const std::uint64_t start = sim.StepCount();
    const Real endTime = scene.solver.endTime, dt = sim.Soil().TimeStep();
    auto lastLine = std::chrono::steady_clock::now();
    const Real startX = sim.Rig() ? sim.Rigid()->Position(sim.Rig()->Wheel()).x() : 0.0;
    // A run that fails part way keeps what it wrote: the rows so far are flushed, the result says
    // "failed" and why, and the last checkpoint (never one of a blown-up state) stays resumable.
    std::uint64_t checkpointStep = opt.resume.empty() ? 0 : start;
    try
    {
        while (!sim.Finished())
        {
            sim.Step();
            const std::uint64_t step = sim.StepCount();
            if (step % every == 0)
            {
                sim.RequireFiniteState();
                sim.Sample(row);
                result->Add(row);
                out.table.rows.push_back(row);
            }
            if (o.snapshotEvery > 0 && step % std::uint64_t(o.snapshotEvery) == 0)
                result->Snapshot(step, sim.Time(), sim.Soil().Particles(), Placed(sim));
            const bool stop =
                StopSignal() != 0 || (opt.interruptAfter > 0 && step - start >= opt.interruptAfter);
            if (stop || (o.checkpointEvery > 0 && step % std::uint64_t(o.checkpointEvery) == 0))
            {
                sim.RequireFiniteState();
                result->Flush();
                CheckpointData cp = Capture(sim, bed, out.resultPath, result->Records(), runWall());
                cp.runId = runId;
                WriteCheckpoint(out.checkpointPath, cp);
                checkpointStep = step;
            }
            if (stop)
            {
                out.interrupted = true;
                out.exitCode = StopSignal() == SIGTERM ? 143 : 130;
                result->SetAttribute("status",
                                     std::string("interrupted; resume with --resume ") + out.checkpointPath);
                result->Flush();
                progress.Done();
                std::fprintf(stderr, "grit: stopped at step %llu (t = %.6g s); checkpoint %s\n",
                             (unsigned long long)step, sim.Time(), out.checkpointPath.c_str());
                out.stateHash = sim.Soil().StateHash();
                out.steps = step;
                out.wallSeconds = runWall();
                out.processWallSeconds = out.wallSeconds - priorWall;
                return out;
            }
            const auto now = std::chrono::steady_clock::now();
            if (std::chrono::duration<double>(now - lastLine).count() >
                (opt.progressEvery > 0 ? std::min(0.5, opt.progressEvery) : 0.5))
            {
                lastLine = now;
                const double wall = std::chrono::duration<double>(now - t0).count();
                const double rate = double(step - start) / std::max(1e-9, wall);
                double left = (endTime - sim.Time()) / dt / std::max(1e-9, rate);
                char line[200];
                if (sim.Rig())
                {
                    const Real x = sim.Rigid()->Position(sim.Rig()->Wheel()).x();
                    // A travel end: extrapolate the distance still to go at the average speed so far.
                    if (scene.solver.endWheelX && x > startX)
                        left = std::min(left, wall * (*scene.solver.endWheelX - x) / (x - startX));
                    std::snprintf(line, sizeof line, "t = %.4f s  wheel x = %.4f m  %.0f steps/s  ETA %.0f s",
                                  sim.Time(), x, rate, left);
                }
                else
                    std::snprintf(line, sizeof line, "t = %.6g s  %.0f steps/s  ETA %.0f s", sim.Time(), rate,
                                  left);
                progress.Line(line);
            }
        }
        sim.RequireFiniteState();
        progress.Done();
        if (sim.StepCount() % every != 0)
        {
            sim.Sample(row);
            result->Add(row);
            out.table.rows.push_back(row);
        }
        result->Snapshot(sim.StepCount(), sim.Time(), sim.Soil().Particles(), Placed(sim));
        std::string window;
        const TrackSurface* track = sim.Track() ? &*sim.Track() : nullptr;
        SummaryWindow w;
        const std::vector<SummaryEntry> summary = Summarize(scene, out.table, window, track, &w);
        std::vector<std::pair<std::string, Real>> trackAttributes;
        if (track)
            trackAttributes = {
                {"track_offset_m", track->Offset()},        {"track_strip_height_m", track->stripHeight},
                {"track_bin_height_m", track->binHeight},   {"track_strip_x_lo_m", track->stripLo.x()},
                {"track_strip_x_hi_m", track->stripHi.x()}, {"track_strip_y_lo_m", track->stripLo.y()},
                {"track_strip_y_hi_m", track->stripHi.y()}};
        result->Summary(window, w, summary, trackAttributes);
        // A window the run never reached leaves every mean NaN: a failed run, not a result.
        bool sampled = summary.empty();
        for (const auto& e : summary)
            sampled = sampled || e.samples > 0;
        if (!sampled)
            throw std::runtime_error("the summary window (" + window +
                                     ", output.summary) held no record: the run never reached it, so "
                                     "its means are NaN");
        out.expectations = Evaluate(scene, out.table);
        bool pass = true;
        for (const auto& e : out.expectations)
            pass = pass && e.pass;
        out.exitCode = pass ? 0 : 1;
        out.wallSeconds = runWall();
        out.processWallSeconds = out.wallSeconds - priorWall;
        out.steps = sim.StepCount();
        out.stateHash = sim.Soil().StateHash();
        result->SetAttribute("wall_time_s", out.wallSeconds);
        result->SetAttribute("wall_time_last_process_s", out.processWallSeconds);
        if (!priorWallKnown)
            result->SetAttribute(
                "wall_time_note",
                std::string("wall_time_s counts from the resume only: the checkpoint it resumed from "
                            "was written before grit carried the wall time across resumes"));
        // Where the soil's time went in this process (a resumed run counts from its resume), and how
        // often the neighbour lists were rebuilt over the whole run: the first things to read when a
        // scene runs slower than the benchmarks suggest.
        const GranularWorld::PhaseTimes& phases = sim.Soil().Times();
        result->SetAttribute("neighbour_rebuilds", Real(sim.Soil().RebuildCount()));
        result->SetAttribute("phase_integrate_s", phases.integrate);
        result->SetAttribute("phase_rebuild_s", phases.rebuild);
        result->SetAttribute("phase_pairs_s", phases.pairs);
        result->SetAttribute("phase_walls_s", phases.walls);
        result->SetAttribute("phase_reduce_s", phases.reduce);
        result->SetAttribute("status", std::string("finished"));
        result->Flush();
    }
    catch (const std::exception& e)
    {
        progress.Done();
        const std::string where = checkpointStep > 0 || !opt.resume.empty()
                                      ? "; the last checkpoint, " + out.checkpointPath + ", holds step " +
                                            std::to_string(checkpointStep)
                                      : std::string("; no checkpoint was written");
        // The rows still buffered are written if the disk allows; a write that failed part way
        // leaves the file as its last flush did (ResultFile::Writable).
        try
        {
            if (result->Writable()) result->Flush();
        }
        catch (const WriteFailure&)
        {
        }
        const bool marked = result->SetFinalStatus(std::string("failed: ") + e.what());
        const std::string kept = "; the result file " + result->Path() + " keeps its first " +
                                 std::to_string(result->FlushedRecords()) + " records" +
                                 (marked ? "" : " (its status still says 'running')") + where;
        // Whatever failed part way, the message names the scene (the engine and the plugins do not
        // know it), unless it already does.
        const std::string what = e.what();
        const std::string message = (what.rfind(scene.file, 0) == 0 ? what : scene.file + ": " + what) + kept;
        if (dynamic_cast<const NumericalFailure*>(&e)) throw NumericalFailure(message);
        if (dynamic_cast<const WriteFailure*>(&e)) throw WriteFailure(message);
        if (dynamic_cast<const GritError*>(&e)) throw GritError(message);
        throw std::runtime_error(message);
    }
    return out;
}

} // namespace grit
