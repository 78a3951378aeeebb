// Checkpoints: a run stopped at a checkpoint and resumed equals the run that was never stopped,
// bitwise (particles, contact histories, the wheel and its driver).
#include "../scene/SceneFiles.h"
#include "app/Runner.h"
#include "core/Error.h"
#include "core/Parallel.h"
#include "io/BedFile.h"
#include "io/Checkpoint.h"
#include "io/H5.h"

#include <catch2/catch.hpp>

#include <fstream>
#include <functional>
#include <limits>
#include <sys/wait.h>
#include <unistd.h>

using namespace grit;
using namespace grit::test;

namespace
{
std::string WheelScene(const std::filesystem::path& dir)
{
    const std::string src = GRIT_SOURCE_DIR;
    return WriteText(dir, "wheel.yaml", R"(grit: 1
include: )" + src + R"(/scenes/materials/gemm.yaml
templates:
  pair: {chain: {count: 2, radius: 0.0095, overlap: 0.3747}}
distributions:
  sand: {type: discrete, scales: [0.9, 1.0, 1.1], weights: [1, 2, 1]}
contact_model: {name: hertz_mindlin}
bed:
  file: bed.h5
  box: {lo: [-0.3, -0.12, 0.0], hi: [0.3, 0.12, 0.3]}
  wall_material: gemm1311_geometry
  template: pair
  distribution: sand
  material: gemm1311
  fill_height: 0.15
  blocks: 2
  block_settle_time: 0.1
  max_settle_time: 0.2
  kinetic_energy: 0.001
wheel:
  mesh: )" + src + R"(/meshes/wheel_smooth.obj
  material: gemm1311_geometry
  radius: 0.26745
  width: 0.1699
  mass: 99.93
  start_x: -0.05
  clearance: -0.004
  driver: {name: constant_slip, settings: {omega: 2.0, slip: 0.3, ramp_time: 0.02}}
solver:
  time_step: 2.07e-5
  end_time: 0.06
output:
  timeseries_every: 7
  flush_every: 3
  snapshot_every: 1000
)");
}

// Runs `whole` into dir/split, stopped as by a signal after `at` steps, then resumes it to the end.
RunOutcome StoppedAndResumed(const RunOptions& whole, const std::filesystem::path& dir, std::uint64_t at)
{
    RunOptions first = whole;
    first.outDir = (dir / "split").string();
    first.interruptAfter = at;
    const RunOutcome stopped = RunScene(first);
    REQUIRE(stopped.interrupted);
    REQUIRE(stopped.steps == at);
    RunOptions second = whole;
    second.outDir = first.outDir;
    second.resume = stopped.checkpointPath;
    const RunOutcome resumed = RunScene(second);
    REQUIRE(resumed.exitCode == 0);
    return resumed;
}

Table ReadTable(const std::string& path, const std::vector<std::string>& columns)
{
    h5::File f(path, h5::Mode::ReadOnly);
    h5::Handle ts = h5::OpenGroup(f.Id(), "timeseries");
    Table t;
    t.columns = columns;
    std::vector<std::vector<Real>> cols;
    for (const auto& c : columns)
        cols.push_back(h5::ReadReal(ts.Id(), c));
    for (std::size_t r = 0; r < cols[0].size(); ++r)
    {
        std::vector<Real> row;
        for (const auto& c : cols)
            row.push_back(c[r]);
        t.rows.push_back(row);
    }
    return t;
}
} // namespace

TEST_CASE("A wheel run stopped at a checkpoint and resumed equals the uninterrupted run bitwise",
          "[app][checkpoint]")
{
    const auto dir = ScratchDir("resume");
    const std::string scene = WheelScene(dir);
    const int threads = GetThreadCount();

    RunOptions whole;
    whole.scene = scene;
    whole.outDir = (dir / "whole").string();
    whole.progress = false;
    const RunOutcome a = RunScene(whole);
    REQUIRE(a.exitCode == 0);
    REQUIRE(a.steps > 2000);

    RunOptions first = whole;
    first.outDir = (dir / "split").string();
    first.interruptAfter = 1234; // not a multiple of the record or snapshot interval
    const RunOutcome b1 = RunScene(first);
    REQUIRE(b1.interrupted);
    CHECK(b1.exitCode == 130);
    CHECK(b1.steps == 1234);
    // The checkpoint carries the wall time spent so far (s).
    const double wallAtStop = ReadCheckpoint(b1.checkpointPath).wallSeconds;
    CHECK(wallAtStop > 0);
    CHECK(wallAtStop <= b1.wallSeconds);

    RunOptions second = whole;
    second.outDir.clear(); // a resume without -o continues the checkpoint's folder
    second.resume = b1.checkpointPath;
    const RunOutcome b2 = RunScene(second);
    REQUIRE(b2.exitCode == 0);
    CHECK(b2.resultPath == b1.resultPath);
    CHECK(b2.steps == a.steps);
    CHECK(b2.stateHash == a.stateHash);
    // The resumed run's wall time continues the checkpoint's clock, so a sweep's wall_time_s is the
    // case's, not only its last process's.
    CHECK(b2.processWallSeconds > 0);
    CHECK(b2.wallSeconds == Approx(wallAtStop + b2.processWallSeconds).epsilon(1e-12));
    {
        h5::File f(b2.resultPath, h5::Mode::ReadOnly);
        CHECK(h5::GetAttrReal(f.Id(), "wall_time_s") == b2.wallSeconds);
        CHECK(h5::GetAttrReal(f.Id(), "wall_time_last_process_s") == b2.processWallSeconds);
        CHECK_FALSE(h5::HasAttr(f.Id(), "wall_time_note"));
    }

    // The timeseries on disk, wheel columns included, is the same to the last bit.
    const Table ta = ReadTable(a.resultPath, a.table.columns), tb = ReadTable(b2.resultPath, a.table.columns);
    REQUIRE(ta.rows.size() == tb.rows.size());
    std::size_t differing = 0;
    for (std::size_t r = 0; r < ta.rows.size(); ++r)
        differing += ta.rows[r] == tb.rows[r] ? 0 : 1;
    CHECK(differing == 0);
    CHECK(b2.table.rows == a.table.rows);
    SetThreadCount(threads);
}

namespace
{
// Runs `scene` into dir/out, stopped as by a signal after `at` steps; returns the options that
// resume it from its checkpoint (and `stopped`, the first run's outcome).
RunOptions StoppedRun(const std::string& scene, const std::filesystem::path& dir, std::uint64_t at,
                      const std::vector<std::string>& overrides, RunOutcome& stopped)
{
    RunOptions o;
    o.scene = scene;
    o.overrides = overrides;
    o.outDir = (dir / "out").string();
    o.progress = false;
    o.interruptAfter = at;
    stopped = RunScene(o);
    REQUIRE(stopped.interrupted);
    o.interruptAfter = 0;
    o.resume = stopped.checkpointPath;
    return o;
}
} // namespace

TEST_CASE("A resume with a different scene is refused", "[app][checkpoint]")
{
    const auto dir = ScratchDir("resume-refused");
    RunOutcome r;
    RunOptions again = StoppedRun(WriteText(dir, "s.yaml", kMinimalScene), dir, 10, {}, r);
    again.overrides = {"solver.end_time=0.03"};
    CHECK_THROWS_WITH(RunScene(again), Catch::Contains("different scene"));
    again.overrides.clear();
    CHECK(RunScene(again).exitCode == 0);
}

TEST_CASE("A resume on a bed file rebuilt since the checkpoint is refused", "[app][checkpoint]")
{
    // The checkpoint holds the particles, but the run's surface height (its sinkage datum) comes from
    // the bed file: a bed rebuilt in between would give the resumed run another one.
    const auto dir = ScratchDir("resume-bed");
    RunOutcome r;
    RunOptions again =
        StoppedRun(WheelScene(dir), dir, 20, {"bed.block_settle_time=0.02", "bed.max_settle_time=0.02"}, r);
    const std::string bedFile = (dir / "bed.h5").string();
    SavedBed bed = LoadBed(bedFile);
    const SavedBed original = bed;
    bed.position[0].z() += 1e-9;
    SaveBed(bedFile, bed);
    CHECK_THROWS_WITH(RunScene(again), Catch::Contains("was made on bed " + BedFingerprint(original)) &&
                                           Catch::Contains("holds bed " + BedFingerprint(bed)));
    SaveBed(bedFile, original);
    CHECK(RunScene(again).exitCode == 0);
}

TEST_CASE("A checkpoint of another format is refused by name, not by a size", "[app][checkpoint]")
{
    const auto dir = ScratchDir("resume-format");
    RunOutcome r;
    const RunOptions again = StoppedRun(WriteText(dir, "s.yaml", kMinimalScene), dir, 10, {}, r);
    {
        // What a checkpoint of the first format looks like: no format attribute at all.
        h5::File f(r.checkpointPath, h5::Mode::ReadWrite);
        REQUIRE(h5::HasAttr(f.Id(), "format"));
        H5Adelete(f.Id(), "format");
    }
    CHECK_THROWS_WITH(RunScene(again), Catch::Contains("has format 1, this grit reads format 4") &&
                                           Catch::Contains("written by an older grit"));
}

TEST_CASE("An input error found part way through a run names the scene and keeps the rows",
          "[app][checkpoint]")
{
    // A driver's omega of 1e300 rad/s passes its plugin's checks (positive, finite); the wheel's
    // mesh is refused once its pose is no longer finite, in the first step.
    const auto dir = ScratchDir("mid-run-input");
    RunOptions o;
    o.scene = GRIT_SOURCE_DIR "/tests/data/tiny_rig.yaml";
    o.overrides = {"variables.bed_dir=" + (dir / "beds").string(), "wheel.driver.settings.omega=1e300"};
    o.outDir = (dir / "out").string();
    o.progress = false;
    o.force = true; // run twice into one folder
    CHECK_THROWS_AS(RunScene(o), GritError);
    CHECK_THROWS_WITH(RunScene(o),
                      Catch::StartsWith(o.scene + ": mesh wall: pose and velocities must be finite") &&
                          Catch::Contains("keeps its first 1 records"));
    h5::File f((dir / "out" / "result.h5").string(), h5::Mode::ReadOnly);
    CHECK_THAT(h5::GetAttrString(f.Id(), "status"), Catch::StartsWith("failed: mesh wall"));
}

TEST_CASE("A resume whose result lacks a column this grit writes is refused, naming the column",
          "[app][checkpoint]")
{
    // As a result written by a grit from before a column (a vehicle's local sinkage) looks.
    const auto dir = ScratchDir("resume-column");
    RunOutcome r;
    const RunOptions again = StoppedRun(WriteText(dir, "s.yaml", kMinimalScene), dir, 10, {}, r);
    {
        h5::File f(r.resultPath, h5::Mode::ReadWrite);
        h5::Handle ts = h5::OpenGroup(f.Id(), "timeseries");
        h5::Delete(ts.Id(), "particle0_vz");
    }
    CHECK_THROWS_WITH(RunScene(again), Catch::Contains("no timeseries column 'particle0_vz'") &&
                                           Catch::Contains("run the case again from the start"));
}

TEST_CASE("A damaged checkpoint is refused naming the file and the dataset, and never read past",
          "[app][checkpoint]")
{
    const auto dir = ScratchDir("resume-damaged");
    RunOutcome r;
    const RunOptions again = StoppedRun(WriteText(dir, "s.yaml", kMinimalScene), dir, 10, {}, r);
    const std::string saved = (dir / "saved.h5").string();
    std::filesystem::copy_file(r.checkpointPath, saved);
    // Each damage is made on a fresh copy of the checkpoint, then the run is resumed from it.
    const auto damaged = [&](const std::function<void(hid_t)>& damage)
    {
        std::filesystem::copy_file(saved, r.checkpointPath,
                                   std::filesystem::copy_options::overwrite_existing);
        h5::File f(r.checkpointPath, h5::Mode::ReadWrite);
        h5::Handle g = h5::OpenGroup(f.Id(), "granular");
        damage(g.Id());
    };
    damaged(
        [](hid_t g)
        {
            std::vector<Vec3> torque = h5::ReadVectors(g, "torque");
            torque.pop_back();
            h5::Delete(g, "torque");
            h5::WriteVectors(g, "torque", torque);
        });
    CHECK_THROWS_WITH(RunScene(again), Catch::Contains(r.checkpointPath) &&
                                           Catch::Contains("/granular/torque holds 0 entries, expected 1"));
    damaged(
        [](hid_t g)
        {
            std::vector<Vec3> x = h5::ReadVectors(g, "position");
            x[0].z() = std::numeric_limits<Real>::quiet_NaN();
            h5::Delete(g, "position");
            h5::WriteVectors(g, "position", x);
        });
    CHECK_THROWS_WITH(RunScene(again), Catch::Contains("/granular/position row 0 is not finite"));
    // A wall-contact list whose features outnumber its keys: read as it was, it ran past the geometry.
    damaged(
        [](hid_t g)
        {
            h5::Handle w = h5::OpenGroup(g, "walls");
            std::vector<std::uint8_t> feature = h5::ReadU8(w.Id(), "feature");
            feature.push_back(0);
            h5::Delete(w.Id(), "feature");
            h5::Write(w.Id(), "feature", feature.data(), {hsize_t(feature.size())});
        });
    CHECK_THROWS_WITH(RunScene(again), Catch::Contains("/granular/walls/feature holds"));
    std::filesystem::copy_file(saved, r.checkpointPath, std::filesystem::copy_options::overwrite_existing);
    CHECK(RunScene(again).exitCode == 0);
}

TEST_CASE("A run can end by wheel travel instead of time", "[app]")
{
    const auto dir = ScratchDir("travel");
    RunOptions o;
    o.scene = WheelScene(dir);
    o.outDir = (dir / "out").string();
    o.progress = false;
    // `~` (null) removes a key, so a travel end replaces the time end.
    o.overrides = {"solver.end_time=~", "solver.end_wheel_x=-0.045", "solver.max_time=1.0"};
    const RunOutcome r = RunScene(o);
    REQUIRE(r.exitCode == 0);
    const int x = r.table.Column("wheel_x"), t = r.table.Column("time");
    const auto& last = r.table.rows.back();
    CHECK(last[x] >= -0.045);
    CHECK(last[t] < 0.5);
    // It stopped at the first step past the target: the step before was short of it.
    CHECK(last[x] - 2.07e-5 * 2.0 * 0.26745 * 2 < -0.045);
}

TEST_CASE("A vehicle run stopped at a checkpoint and resumed equals the uninterrupted run bitwise",
          "[app][checkpoint][vehicle]")
{
    const auto dir = ScratchDir("resume-vehicle");
    RunOptions whole;
    whole.scene = GRIT_SOURCE_DIR "/tests/scenes/rover_rest_patch.yaml";
    // The bed the rover_rest_patch scene test builds (the same bed section: built once, shared).
    whole.overrides = {std::string("variables.bed_dir=") + GRIT_TEST_BED_DIR, "solver.end_time=0.2",
                       "expect=[]", "variables.wheel_speed=2.0"};
    whole.outDir = (dir / "whole").string();
    whole.progress = false;
    const RunOutcome a = RunScene(whole);
    REQUIRE(a.exitCode == 0);
    const RunOutcome b2 = StoppedAndResumed(whole, dir, 1234);
    CHECK(b2.stateHash == a.stateHash);
    const int fz = a.table.Column("soil_fz_total");
    REQUIRE(fz >= 0);
    CHECK(a.table.rows.back()[fz] > 0); // the wheels reached the soil before the end
    CHECK(b2.table.rows == a.table.rows);
}

TEST_CASE("A vehicle driving on Bullet ground contacts resumes close to, not bitwise with, the whole run",
          "[app][checkpoint][vehicle]")
{
    const auto dir = ScratchDir("resume-ground");
    RunOptions whole;
    whole.scene = GRIT_SOURCE_DIR "/tests/data/rover_ground.yaml";
    whole.outDir = (dir / "whole").string();
    whole.progress = false;
    const RunOutcome a = RunScene(whole);
    REQUIRE(a.exitCode == 0);
    const int vx = a.table.Column("body_chassis_vx");
    CHECK(a.table.rows.back()[vx] > 0.1); // it drives on the ground
    const RunOutcome b2 = StoppedAndResumed(whole, dir, 2345);
    // Bullet's contact caches (manifold points and their warm-start impulses) are not in a
    // checkpoint, so a resumed run rebuilds them: it departs from the whole run at Bullet's single
    // precision. Known limitation (docs/scenes.md); the soil side and contact-free bodies are exact.
    REQUIRE(b2.table.rows.size() == a.table.rows.size());
    const int x = a.table.Column("body_chassis_x");
    CHECK(std::abs(b2.table.rows.back()[x] - a.table.rows.back()[x]) < 1e-4);
    CHECK(std::abs(b2.table.rows.back()[vx] - a.table.rows.back()[vx]) < 0.01);
}

TEST_CASE("A run that blows up fails naming the particle, keeping its rows and its last good checkpoint",
          "[app][checkpoint][nonfinite]")
{
    // Gravity of 1e157 m/s^2 upwards, dt = 5.41468e-5 s: after step n the sphere moves at n g dt, and
    // v^2 overflows (v > sqrt(DBL_MAX) = 1.3408e154 m/s) by the end of step 25, which the row due
    // there finds: after the checkpoints of steps 10 and 20 and the rows of steps 0, 5, ..., 20.
    const auto dir = ScratchDir("blow-up");
    RunOptions o;
    o.scene = WriteText(dir, "s.yaml", kMinimalScene);
    o.overrides = {"gravity=[0,0,1e157]", "output.checkpoint_every=10", "solver.max_speed=0"}; // the NaN path
    o.outDir = (dir / "out").string();
    o.progress = false;
    o.force = true; // run twice into one folder
    CHECK_THROWS_AS(RunScene(o), NumericalFailure);
    std::string message;
    try
    {
        RunScene(o);
    }
    catch (const NumericalFailure& e)
    {
        message = e.what();
    }
    CHECK_THAT(message, Catch::StartsWith(o.scene + ": the state became non-finite"));
    CHECK_THAT(message, Catch::Contains("particle 0 (id 0)") && Catch::Contains("by the end of step 25") &&
                            Catch::Contains("keeps its first 5 records") && Catch::Contains("holds step 20"));
    const std::string result = (dir / "out" / "result.h5").string();
    {
        h5::File f(result, h5::Mode::ReadOnly);
        CHECK_THAT(h5::GetAttrString(f.Id(), "status"),
                   Catch::StartsWith("failed: the state became non-finite"));
        h5::Handle ts = h5::OpenGroup(f.Id(), "timeseries");
        const std::vector<Real> t = h5::ReadReal(ts.Id(), "time"), z = h5::ReadReal(ts.Id(), "particle0_z");
        REQUIRE(t.size() == 5);
        for (const Real v : z)
            CHECK(std::isfinite(v));
    }
    // The checkpoint is the finite state of step 20; resuming it fails again the same way.
    const CheckpointData cp = ReadCheckpoint((dir / "out" / "checkpoint.h5").string());
    CHECK(cp.world.step == 20);
    CHECK(cp.records == 5);
    o.resume = (dir / "out" / "checkpoint.h5").string();
    CHECK_THROWS_WITH(RunScene(o),
                      Catch::Contains("by the end of step 25") && Catch::Contains("holds step 20"));
}

namespace
{
// Bytes of a file, to show it untouched.
std::string Bytes(const std::filesystem::path& p)
{
    std::ifstream in(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::string Status(const std::string& result)
{
    h5::File f(result, h5::Mode::ReadOnly);
    return h5::GetAttrString(f.Id(), "status");
}

// A run of the minimal scene (written into dir) into dir/out.
RunOptions MinimalRun(const std::filesystem::path& dir)
{
    RunOptions o;
    o.scene = WriteText(dir, "s.yaml", kMinimalScene);
    o.outDir = (dir / "out").string();
    o.progress = false;
    return o;
}
} // namespace

TEST_CASE("A second run into a folder with a result is refused unless --force, leaving it untouched",
          "[app][output]")
{
    const auto dir = ScratchDir("run-existing");
    RunOptions o = MinimalRun(dir);
    const RunOutcome first = RunScene(o);
    REQUIRE(first.exitCode == 0);
    const std::string before = Bytes(first.resultPath);
    CHECK_THROWS_WITH(RunScene(o), Catch::Contains("result.h5 exists (status: finished)") &&
                                       Catch::Contains("--force") && Catch::Contains("--resume"));
    CHECK(Bytes(first.resultPath) == before);
    o.force = true;
    CHECK(RunScene(o).exitCode == 0);
    CHECK(Status(first.resultPath) == "finished");
}

TEST_CASE("A folder being written is locked: a second writer is refused, a dead writer's lock is taken over",
          "[app][output]")
{
    const auto dir = ScratchDir("run-lock");
    RunOptions o = MinimalRun(dir);
    o.force = true;
    const RunOutcome first = RunScene(o);
    REQUIRE(first.exitCode == 0);
    CHECK_FALSE(std::filesystem::exists(dir / "out" / "grit.lock")); // released at the end
    const std::string before = Bytes(first.resultPath);
    char host[256] = {};
    gethostname(host, sizeof host - 1);
    // A live writer: this process itself, as another grit would be.
    WriteText(dir / "out", "grit.lock", std::to_string(getpid()) + " " + host + "\n");
    CHECK_THROWS_WITH(RunScene(o),
                      Catch::Contains("is being written by process " + std::to_string(getpid())) &&
                          Catch::Contains("grit.lock"));
    CHECK(Bytes(first.resultPath) == before);
    // A writer that died (SIGKILL, a crash) left its lock: the next run takes it over.
    const pid_t child = fork();
    if (child == 0) _exit(0);
    REQUIRE(child > 0);
    waitpid(child, nullptr, 0);
    WriteText(dir / "out", "grit.lock", std::to_string(child) + " " + host + "\n");
    CHECK(RunScene(o).exitCode == 0);
    CHECK_FALSE(std::filesystem::exists(dir / "out" / "grit.lock"));
}

TEST_CASE("A resume writes the folder -o names, which must hold the checkpoint's own run",
          "[app][output][checkpoint]")
{
    const auto dir = ScratchDir("resume-folder");
    RunOutcome r;
    RunOptions again = StoppedRun(WriteText(dir, "s.yaml", kMinimalScene), dir, 10, {}, r);
    const std::string original = Bytes(dir / "out" / "result.h5");
    // A copy of the run folder resumes into the copy; the original is not touched.
    std::filesystem::copy(dir / "out", dir / "copy");
    RunOptions copy = again;
    copy.outDir = (dir / "copy").string();
    copy.resume = (dir / "copy" / "checkpoint.h5").string();
    const RunOutcome resumed = RunScene(copy);
    CHECK(resumed.exitCode == 0);
    CHECK(resumed.resultPath == std::filesystem::absolute(dir / "copy" / "result.h5").string());
    CHECK(Status(resumed.resultPath) == "finished");
    CHECK(Bytes(dir / "out" / "result.h5") == original);
    CHECK(Status((dir / "out" / "result.h5").string()) != "finished");
    // A folder without the run's result is refused.
    RunOptions elsewhere = again;
    elsewhere.outDir = (dir / "elsewhere").string();
    CHECK_THROWS_WITH(RunScene(elsewhere), Catch::Contains("is not there"));
    // Another run written into the folder since (forced) makes the checkpoint stale: refused, not mixed.
    std::filesystem::copy_file(dir / "out" / "checkpoint.h5", dir / "stale.h5");
    RunOptions other = again;
    other.resume.clear();
    other.force = true;
    REQUIRE(RunScene(other).exitCode == 0);
    const std::string newer = Bytes(dir / "out" / "result.h5");
    RunOptions stale = again;
    stale.resume = (dir / "stale.h5").string();
    stale.outDir = (dir / "out").string();
    CHECK_THROWS_WITH(RunScene(stale), Catch::Contains("the checkpoint is of run") &&
                                           Catch::Contains("written by another run since"));
    CHECK(Bytes(dir / "out" / "result.h5") == newer);
}

TEST_CASE("A resume from a folder or from nothing names the --resume argument and what to give",
          "[app][checkpoint]")
{
    const auto dir = ScratchDir("resume-arg");
    RunOptions o = MinimalRun(dir);
    o.outDir.clear();
    o.resume = dir.string();
    CHECK_THROWS_WITH(RunScene(o), Catch::Contains("--resume " + dir.string() + ": is a folder") &&
                                       Catch::Contains("checkpoint.h5"));
    o.resume = (dir / "none.h5").string();
    CHECK_THROWS_WITH(RunScene(o), Catch::Contains("no such checkpoint file"));
}
