#include "SceneCommands.h"

#include "app/Runner.h"
#include "core/Error.h"
#include "core/Parallel.h"
#include "core/Stop.h"
#include "io/BedFile.h"
#include "io/H5.h"
#include "scene/BedFactory.h"
#include "scene/RunEstimate.h"
#include "scene/SceneBuild.h"
#include "scene/Track.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace grit
{

namespace
{
const char* kRunHelp =
    "usage: grit run SCENE [--set path.to.key=value]... [-o DIR] [--threads N] [--resume CKPT] [--force]\n"
    "                [--quiet] [--progress-every S]\n"
    "  Runs a scene file: builds (or loads) its bed, steps to solver.end_time (or the wheel's\n"
    "  solver.end_wheel_x), and writes DIR/result.h5 (timeseries, snapshots, summary; default DIR\n"
    "  grit-out), DIR/result.xmf for ParaView and DIR/checkpoint.h5 (every output.checkpoint_every\n"
    "  steps and on SIGINT/SIGTERM). DIR is locked while the run writes it (DIR/grit.lock): a second\n"
    "  run into it is refused. An existing DIR/result.h5 is replaced only with --force. --resume\n"
    "  continues from a checkpoint, bitwise as if never stopped (same scene and --set values), writing\n"
    "  the result of DIR (default: the checkpoint's folder), which must be the checkpoint's run.\n"
    "  Progress goes to stderr: one line rewritten in place on a terminal, elsewhere (a batch job,\n"
    "  nohup, tee) a plain line every S seconds (default 30; 0: none); --quiet: neither.\n"
    "  Exit codes: 0 done, 1 an expectation failed, 2 bad command line, 3 bad input, 4 run failed,\n"
    "  130/143 stopped by SIGINT/SIGTERM (checkpoint written).";
const char* kBedHelp =
    "usage: grit bed SCENE [--set k=v]... [--threads N] [--force]\n"
    "  Builds the scene's bed (bed section) and saves it to bed.file, printing its particle\n"
    "  count, bulk density, surface height, flatness and slopes. An existing file is kept unless\n"
    "  --force. Exit codes as grit run.";
const char* kCheckHelp =
    "usage: grit check SCENE [--set k=v]... [--load-plugins]\n"
    "  Reads and checks a scene (includes, overrides, every key, plugins, mesh files) without\n"
    "  running it, and prints what a run will take (particles, the resolved time step against the\n"
    "  Rayleigh step, steps, memory) and the resolved scene. A plugin library is checked only\n"
    "  with --load-plugins (loading it runs its code). Exit 0 when valid, 3 with the first problem.";
const char* kTrackHelp =
    "usage: grit track SCENE [--set k=v]...\n"
    "  The wheel's track on the scene's saved bed (bed.file must exist; grit bed builds it): the\n"
    "  strip the wheel runs over (its width, the summary window), the mean height of the spheres'\n"
    "  upper envelope over it and over the bin, and their difference, the offset a run adds to its\n"
    "  sinkage's mean as the summary's track_sinkage. Prints YAML, in m (heights to 17 digits, the\n"
    "  run's bits). Exit codes as grit run.";
const char* kInfoHelp =
    "usage: grit info FILE.h5\n"
    "  What a result (or bed, or checkpoint) file holds: attributes, timeseries columns and\n"
    "  lengths, snapshots, and the summary.";
const char* kTestHelp =
    "usage: grit test SCENE... [--set k=v]... [-o DIR] [--threads N]\n"
    "  Runs each scene and checks its expect block, printing expected, got and PASS/FAIL\n"
    "  for each expectation, into DIR/<scene name> (default DIR grit-out), replacing earlier results.\n"
    "  Exit 0 when all pass, 1 otherwise.";

struct Args
{
    std::vector<std::string> positional, overrides;
    std::string outDir, resume; // outDir "": the command's default
    int threads = 0;
    double progressEvery = 30; // s
    bool quiet = false, force = false, help = false, loadPlugins = false;
};

Args Parse(int argc, char** argv, const char* help)
{
    Args a;
    for (int k = 2; k < argc; ++k)
    {
        const std::string s = argv[k];
        auto value = [&]() -> std::string
        {
            if (k + 1 >= argc) throw std::invalid_argument("option " + s + " needs a value");
            return argv[++k];
        };
        if (s == "--help" || s == "-h")
            a.help = true;
        else if (s == "--set")
            a.overrides.push_back(value());
        else if (s == "-o")
            a.outDir = value();
        else if (s == "--resume")
            a.resume = value();
        else if (s == "--threads")
        {
            const std::string v = value();
            std::size_t used = 0;
            int n = 0;
            try
            {
                n = std::stoi(v, &used);
            }
            catch (const std::exception&)
            {
            }
            if (used != v.size() || n < 1)
                throw std::invalid_argument("--threads needs a positive integer, got '" + v + "'");
            a.threads = n;
        }
        else if (s == "--quiet")
            a.quiet = true;
        else if (s == "--progress-every")
        {
            const std::string v = value();
            std::size_t used = 0;
            double t = -1;
            try
            {
                t = std::stod(v, &used);
            }
            catch (const std::exception&)
            {
            }
            if (used != v.size() || !(t >= 0) || !std::isfinite(t))
                throw std::invalid_argument("--progress-every needs seconds >= 0, got '" + v + "'");
            a.progressEvery = t;
        }
        else if (s == "--force")
            a.force = true;
        else if (s == "--load-plugins")
            a.loadPlugins = true;
        else if (!s.empty() && s[0] == '-')
            throw std::invalid_argument("unknown option '" + s + "'");
        else
            a.positional.push_back(s);
    }
    if (a.help) std::puts(help);
    return a;
}

int UsageError(const char* cmd, const std::string& what)
{
    std::fprintf(stderr, "grit %s: %s (see grit %s --help)\n", cmd, what.c_str(), cmd);
    return kExitUsage;
}

// Parses the command line (usage errors exit 2), answers --help, checks the positional count
// (exactly one when `single`, else at least one), then runs `body`, mapping input errors to
// kExitInput and others to kExitRuntime.
template <typename F>
int Command(int argc, char** argv, const char* cmd, const char* help, bool single, const char* expected,
            F&& body)
{
    Args a;
    try
    {
        a = Parse(argc, argv, help);
    }
    catch (const std::invalid_argument& e)
    {
        return UsageError(cmd, e.what());
    }
    if (a.help) return kExitOk;
    if (single ? a.positional.size() != 1 : a.positional.empty()) return UsageError(cmd, expected);
    try
    {
        return body(a);
    }
    catch (const Interrupted& e)
    {
        std::fprintf(stderr, "grit %s: %s\n", cmd, e.what());
        return 128 + e.signal;
    }
    catch (const GritError& e)
    {
        std::fprintf(stderr, "grit %s: error: %s\n", cmd, e.what());
        return kExitInput;
    }
    catch (const std::exception& e)
    {
        std::fprintf(stderr, "grit %s: failed: %s\n", cmd, e.what());
        return kExitRuntime;
    }
}

void PrintOutcome(const RunOutcome& r)
{
    std::printf("result: %s (%zu records, %llu steps, %.1f s wall)\n", r.resultPath.c_str(),
                r.table.rows.size(), (unsigned long long)r.steps, r.wallSeconds);
    if (!r.expectations.empty()) std::fputs(FormatExpectations(r.expectations).c_str(), stdout);
}
} // namespace

int RunMain(int argc, char** argv)
{
    return Command(argc, argv, "run", kRunHelp, true, "expected one scene file",
                   [&](const Args& a)
                   {
                       InstallStopHandlers();
                       RunOptions o;
                       o.scene = a.positional[0];
                       o.overrides = a.overrides;
                       o.outDir = a.outDir;
                       o.threads = a.threads;
                       o.resume = a.resume;
                       o.force = a.force;
                       o.progress = !a.quiet;
                       o.progressEvery = a.progressEvery;
                       const RunOutcome r = RunScene(o);
                       PrintOutcome(r);
                       return r.exitCode;
                   });
}

int BedMain(int argc, char** argv)
{
    return Command(argc, argv, "bed", kBedHelp, true, "expected one scene file",
                   [&](const Args& a)
                   {
                       InstallStopHandlers();
                       const Scene s = LoadScene(a.positional[0], a.overrides);
                       Require(s.bed.has_value(), a.positional[0], ": the scene has no 'bed' section");
                       if (a.threads > 0)
                           SetThreadCount(a.threads);
                       else if (s.solver.threads > 0)
                           SetThreadCount(s.solver.threads);
                       if (std::filesystem::exists(s.bed->file) && !a.force)
                       {
                           // An existing file is only this scene's bed if it was built from the same
                           // 'bed' section by this builder; another one is refused as by `grit run`.
                           const SavedBed old = LoadSceneBed(
                               s, "delete it, point bed.file elsewhere, or rebuild it with --force");
                           std::printf("bed %s exists: %s (use --force to rebuild)\n", s.bed->file.c_str(),
                                       DescribeBed(old).c_str());
                           return kExitOk;
                       }
                       const SavedBed b =
                           BuildBed(s, [](const std::string& line) { std::printf("%s\n", line.c_str()); });
                       SaveBed(s.bed->file, b);
                       std::printf("bed saved to %s: %s\n", s.bed->file.c_str(), DescribeBed(b).c_str());
                       return kExitOk;
                   });
}

int CheckMain(int argc, char** argv)
{
    return Command(
        argc, argv, "check", kCheckHelp, false, "expected a scene file",
        [&](const Args& a)
        {
            for (const auto& file : a.positional)
            {
                const Scene s = LoadScene(file, a.overrides, a.loadPlugins);
                ValidateMeshes(s);
                CheckBedFill(s);
                if (!s.pluginLibrary.empty() && !a.loadPlugins)
                    std::printf("# %s: contact_model.library %s not loaded (--load-plugins checks it)\n",
                                file.c_str(), s.pluginLibrary.c_str());
                // Warnings went to stderr as the scene was read; the summary line counts them.
                const std::string warned = s.warnings.empty()
                                               ? std::string()
                                               : "; " + std::to_string(s.warnings.size()) +
                                                     (s.warnings.size() == 1 ? " warning" : " warnings");
                std::printf("# %s: valid (%zu materials, %zu templates, %zu particles, %zu walls%s%s, %zu "
                            "expectations%s)\n",
                            file.c_str(), s.materials.size(), s.templates.size(), s.particles.size(),
                            s.walls.size(), s.bed ? ", a bed" : "", s.wheel ? ", a wheel" : "",
                            s.expects.size(), warned.c_str());
                const RunEstimate e = EstimateRun(s);
                if (!e.bedRefused.empty())
                    std::printf("# bed file refused for this scene: %s\n", e.bedRefused.c_str());
                std::printf(
                    "# run: %zu particles (%zu spheres%s), time step %.4g s (%.3g of the Rayleigh step "
                    "%.4g s), ",
                    e.clumps, e.spheres,
                    !s.bed          ? ""
                    : e.bedFromFile ? ", the bed from its file"
                                    : ", the bed at most, when built",
                    e.timeStep, e.rayleighStep > 0 ? e.timeStep / e.rayleighStep : 0.0, e.rayleighStep);
                if (s.solver.endWheelX)
                    std::printf("until the wheel reaches x = %.4g m", *s.solver.endWheelX);
                else
                    std::printf("%.4g steps to t = %.4g s", e.steps, s.solver.endTime);
                std::printf(", particles' memory about %.0f MB\n%s", e.memoryBytes / 1e6,
                            s.resolvedText.c_str());
            }
            return kExitOk;
        });
}

int TrackMain(int argc, char** argv)
{
    return Command(argc, argv, "track", kTrackHelp, true, "expected one scene file",
                   [&](const Args& a)
                   {
                       const std::string file = a.positional[0];
                       const Scene s = LoadScene(file, a.overrides);
                       Require(s.bed.has_value() && s.wheel.has_value(), file,
                               ": the track needs a scene with a 'bed' and a 'wheel' section");
                       Require(std::filesystem::exists(s.bed->file), file, ": bed.file '", s.bed->file,
                               "' does not exist (build it with grit bed ", file, ")");
                       const SavedBed bed = LoadSceneBed(s, "rebuild it with grit bed --force");
                       // The particles as a run places them, without its walls, rig or steps.
                       const TrackSurface t = MeasureTrack(s, MakeSoil(s, &bed)->Particles());
                       std::printf("bed_file: %s\n"
                                   "strip: {lo: [%.9g, %.9g], hi: [%.9g, %.9g]}\n"
                                   "bin: {lo: [%.9g, %.9g], hi: [%.9g, %.9g]}\n"
                                   "strip_height_m: %.17g\nbin_height_m: %.17g\ntrack_offset_m: %.17g\n"
                                   "bed_surface_height_m: %.17g\n",
                                   s.bed->file.c_str(), t.stripLo.x(), t.stripLo.y(), t.stripHi.x(),
                                   t.stripHi.y(), t.binLo.x(), t.binLo.y(), t.binHi.x(), t.binHi.y(),
                                   t.stripHeight, t.binHeight, t.Offset(), bed.surface);
                       return kExitOk;
                   });
}

namespace
{
herr_t PrintAttr(hid_t loc, const char* name, const H5A_info_t*, void*)
{
    h5::Handle a(H5Aopen(loc, name, H5P_DEFAULT), H5Aclose);
    h5::Handle type(H5Aget_type(a.Id()), H5Tclose);
    if (H5Tget_class(type.Id()) == H5T_STRING)
    {
        std::string v = h5::GetAttrString(loc, name);
        if (v.size() > 70 || v.find('\n') != std::string::npos)
            v = v.substr(0, std::min<std::size_t>(v.find('\n'), 70)) + " ... (" + std::to_string(v.size()) +
                " chars)";
        std::printf("  %s: %s\n", name, v.c_str());
    }
    else if (H5Tget_class(type.Id()) == H5T_FLOAT)
        std::printf("  %s: %.9g\n", name, h5::GetAttrReal(loc, name));
    else
        std::printf("  %s: %lld\n", name, h5::GetAttrInt(loc, name));
    return 0;
}
} // namespace

int InfoMain(int argc, char** argv)
{
    return Command(argc, argv, "info", kInfoHelp, true, "expected one .h5 file",
                   [&](const Args& a)
                   {
                       const std::string path = a.positional[0];
                       Require(std::filesystem::is_regular_file(path), "'", path, "' does not exist");
                       h5::File f(path, h5::Mode::ReadOnly);
                       const hid_t root = f.Id();
                       // A result (it has a run status) always holds these groups: one without them
                       // is damaged or cut short, and says so rather than listing less.
                       if (h5::HasAttr(root, "status") && h5::HasAttr(root, "run_id"))
                           for (const char* group : {"timeseries", "snapshots"})
                               Require(h5::Exists(root, group), "result '", path, "' has no /", group,
                                       " group: the file is damaged or was cut short");
                       hsize_t idx = 0;
                       H5Aiterate2(root, H5_INDEX_NAME, H5_ITER_INC, &idx, PrintAttr, nullptr);
                       if (h5::Exists(root, "bed"))
                       {
                           std::printf("bed:\n");
                           h5::Handle g = h5::OpenGroup(root, "bed");
                           idx = 0;
                           H5Aiterate2(g.Id(), H5_INDEX_NAME, H5_ITER_INC, &idx, PrintAttr, nullptr);
                       }
                       if (h5::Exists(root, "timeseries"))
                       {
                           h5::Handle g = h5::OpenGroup(root, "timeseries");
                           const std::string cols = h5::GetAttrString(g.Id(), "columns");
                           const std::string first = cols.substr(0, cols.find(','));
                           std::printf("timeseries: %llu records of: %s\n",
                                       (unsigned long long)h5::Length(g.Id(), first), cols.c_str());
                       }
                       if (h5::Exists(root, "snapshots"))
                       {
                           h5::Handle g = h5::OpenGroup(root, "snapshots");
                           H5G_info_t gi;
                           H5Gget_info(g.Id(), &gi);
                           std::printf("snapshots: %llu\n", (unsigned long long)gi.nlinks);
                       }
                       if (h5::Exists(root, "summary"))
                       {
                           h5::Handle g = h5::OpenGroup(root, "summary");
                           std::printf("summary over %s:\n", h5::GetAttrString(g.Id(), "window").c_str());
                           hsize_t at = 0;
                           H5Aiterate2(
                               g.Id(), H5_INDEX_NAME, H5_ITER_INC, &at,
                               [](hid_t loc, const char* name, const H5A_info_t* i, void* d)
                               { return std::strcmp(name, "window") ? PrintAttr(loc, name, i, d) : 0; },
                               nullptr);
                           H5G_info_t gi;
                           H5Gget_info(g.Id(), &gi);
                           std::vector<std::string> names;
                           int width = 16; // the longest name sets the column (a vehicle's are long)
                           for (hsize_t k = 0; k < gi.nlinks; ++k)
                           {
                               char name[256] = {0};
                               H5Lget_name_by_idx(g.Id(), ".", H5_INDEX_NAME, H5_ITER_INC, k, name,
                                                  sizeof name, H5P_DEFAULT);
                               names.push_back(name);
                               width = std::max(width, int(names.back().size()));
                           }
                           for (const std::string& name : names)
                           {
                               h5::Handle q = h5::OpenGroup(g.Id(), name);
                               std::printf("  %-*s mean %14.6g  std %12.6g  (%lld samples)\n", width,
                                           name.c_str(), h5::GetAttrReal(q.Id(), "mean"),
                                           h5::GetAttrReal(q.Id(), "std"), h5::GetAttrInt(q.Id(), "samples"));
                           }
                       }
                       else if (h5::Exists(root, "timeseries"))
                           std::printf("summary: none (the run did not finish)\n");
                       return kExitOk;
                   });
}

int TestMain(int argc, char** argv)
{
    return Command(argc, argv, "test", kTestHelp, false, "expected one or more scene files",
                   [&](const Args& a)
                   {
                       int failed = 0;
                       for (const auto& file : a.positional)
                       {
                           RunOptions o;
                           o.scene = file;
                           o.overrides = a.overrides;
                           o.outDir = (std::filesystem::path(a.outDir.empty() ? "grit-out" : a.outDir) /
                                       std::filesystem::path(file).stem())
                                          .string();
                           o.threads = a.threads;
                           o.progress = false;
                           o.force = true; // verification runs are scratch: each run replaces the last
                           const RunOutcome r = RunScene(o);
                           std::printf("== %s (%.1f s)\n", file.c_str(), r.wallSeconds);
                           if (r.expectations.empty())
                           {
                               std::printf("FAIL  %s has no expect block\n", file.c_str());
                               ++failed;
                           }
                           std::fputs(FormatExpectations(r.expectations).c_str(), stdout);
                           for (const auto& e : r.expectations)
                               failed += e.pass ? 0 : 1;
                       }
                       std::printf("%s: %d failed\n", failed ? "FAILED" : "passed", failed);
                       return failed ? kExitFailed : kExitOk;
                   });
}

} // namespace grit
