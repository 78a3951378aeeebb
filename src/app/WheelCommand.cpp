// `grit wheel`: the paper's rig on a small settled bed, printing traction and sinkage as it runs.
#include "WheelCommand.h"

#include "BuiltinDrivers.h"
#include "BuiltinPlugins.h"
#include "core/Error.h"
#include "core/Parallel.h"
#include "coupling/WheelRig.h"
#include "granular/BedFill.h"
#include "granular/Gemm.h"
#include "rigid/MeshImport.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

namespace grit
{

namespace
{
void WheelUsage()
{
    std::puts("usage: grit wheel [--material NAME] [--slip I] [--omega W] [--length L] [--time S]\n"
              "                  [--spheres K] [--threads T] [--mesh FILE]\n"
              "  Settles a bed of GEMM material NAME (default 1311) of K-sphere clumps (default 1;\n"
              "  r = 9.5 mm, 37.47 % overlap) in a box L m long (default 1.0), 0.30 m wide, about\n"
              "  0.1 m deep, then drives the paper's wheel (mesh FILE, default meshes/wheel_smooth.obj;\n"
              "  99.93 kg, free slider) at omega W rad/s (default 0.36493) and slip I (default 0.2)\n"
              "  for S s (default 1.5) with dt = 2.07e-5 s, printing net traction (Eq. 15), gross\n"
              "  traction (Eq. 16), vertical force, sinkage and actual slip. SI units.");
}

/// A file grit ships (meshes/...): under share/grit of an installed grit (the executable in bin/),
/// else in the source tree of a build folder's grit (build/src/app/grit). No source path is
/// compiled in, so an installed or moved grit finds its own.
std::string ShippedFile(const std::string& relative)
{
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec).parent_path();
    for (const auto& candidate :
         {exe / ".." / "share" / "grit" / relative, exe / ".." / ".." / ".." / relative})
        if (std::filesystem::exists(candidate, ec)) return candidate.lexically_normal().string();
    return (exe / ".." / "share" / "grit" / relative).lexically_normal().string();
}

double Seconds(std::chrono::steady_clock::time_point t0)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
} // namespace

int WheelMain(int argc, char** argv)
{
    std::string material = "1311", mesh = ShippedFile("meshes/wheel_smooth.obj");
    Real slip = 0.2, omega = 0.36493, length = 1.0, duration = 1.5;
    int spheres = 1, threads = GetThreadCount();
    for (int a = 2; a < argc; ++a)
    {
        const std::string k = argv[a];
        if (k == "--help" || k == "-h")
        {
            WheelUsage();
            return 0;
        }
        Require(a + 1 < argc, "grit wheel: option ", k, " needs a value");
        const std::string v = argv[++a];
        if (k == "--material")
            material = v;
        else if (k == "--slip")
            slip = std::stod(v);
        else if (k == "--omega")
            omega = std::stod(v);
        else if (k == "--length")
            length = std::stod(v);
        else if (k == "--time")
            duration = std::stod(v);
        else if (k == "--spheres")
            spheres = std::stoi(v);
        else if (k == "--threads")
            threads = std::stoi(v);
        else if (k == "--mesh")
            mesh = v;
        else
            Fail("grit wheel: unknown option '", k, "' (see grit wheel --help)");
    }
    Require(length >= 0.6, "grit wheel: --length must be at least 0.6 m, got ", length);
    SetThreadCount(threads);
    GranularWorld soil;
    const GemmIds ids = AddGemm(soil.Materials(), material);
    const TemplateId tpl = soil.AddTemplate(MakeSphereChainTemplate("gemm", spheres, 0.0095, 0.3747));
    const Vec3 lo(-length / 2, -0.15, 0), hi(length / 2, 0.15, 0.14);
    for (auto& w : MakeBoxWalls(lo, Vec3(hi.x(), hi.y(), 2.0), ids.geometry, false))
        soil.AddWall(std::move(w));
    LatticeFill fill;
    fill.lo = lo;
    fill.hi = hi;
    fill.count = 1000000;
    fill.templateId = tpl;
    fill.material = ids.particle;
    fill.scale = ScaleDistribution::Normal(0.1, 0.7, 1.3);
    const std::size_t n = FillLattice(soil, fill);
    soil.SetContactModel(
        MakeBuiltinRegistry().Create(FindGemm(material).jkr ? "hertz_mindlin_jkr" : "hertz_mindlin", {}));
    soil.SetTimeStepFraction(0.2);
    std::printf("grit wheel: GEMM %s, %zu clumps of %d sphere(s), settling %.2f s at dt = %.3e s ...\n",
                material.c_str(), n, spheres, 0.4, soil.TimeStep());
    soil.Step(std::size_t(0.4 / soil.TimeStep()));
    Real rms = 0;
    const Real surface =
        SurfaceHeight(soil.Particles(), lo + Vec3(0.05, 0.05, 0), hi - Vec3(0.05, 0.05, 0), 12, 4, &rms);
    soil.SetTimeStep(2.07e-5);
    auto t0 = std::chrono::steady_clock::now();
    soil.Step(500);
    const double bare = Seconds(t0) / 500;
    std::printf("settled: surface height %.4f m (%.4f m rms); %.3f ms per step without the wheel\n", surface,
                rms, 1e3 * bare);

    RigidWorld rigid(soil.Settings().gravity);
    WheelRigSettings s;
    s.start = Vec3(lo.x() + 0.3, 0, surface + s.radius + 0.002);
    auto driver = MakeBuiltinDriverRegistry().Create(
        "constant_slip", PluginSettings("grit wheel", {{"omega", std::to_string(omega)},
                                                       {"slip", std::to_string(slip)},
                                                       {"ramp_time", "0.2"}}));
    WheelRig rig(soil, rigid, LoadMesh(mesh), ids.geometry, s, std::move(driver));
    const std::size_t steps = std::size_t(duration / soil.TimeStep()),
                      every = std::max<std::size_t>(1, steps / 15);
    std::printf("%8s %9s %10s %10s %10s %10s %8s\n", "t (s)", "x (m)", "Fx (N)", "T (N)", "Fz (N)",
                "sink (m)", "slip");
    Real sumF = 0, sumT = 0, sumZ = 0, sumSink = 0, sumSlip = 0;
    std::size_t counted = 0;
    t0 = std::chrono::steady_clock::now();
    for (std::size_t k = 1; k <= steps; ++k)
    {
        rig.Step();
        const WheelMeasurements& m = rig.Last();
        if (k > steps / 2)
        {
            sumF += m.netTraction;
            sumT += m.grossTraction;
            sumZ += m.verticalForce;
            sumSink += surface - m.lowestPoint;
            sumSlip += m.slip;
            ++counted;
        }
        if (k % every == 0)
            std::printf("%8.3f %9.4f %10.2f %10.2f %10.2f %10.5f %8.3f\n", m.time, m.forwardPosition,
                        m.netTraction, m.grossTraction, m.verticalForce, surface - m.lowestPoint, m.slip);
    }
    const double withWheel = Seconds(t0) / double(steps);
    const Real c = Real(counted);
    std::printf(
        "means over the second half: net traction %.2f N, gross traction %.2f N, vertical force %.2f N,\n"
        "  sinkage %.5f m, actual slip %.4f (prescribed %.4f)\n",
        sumF / c, sumT / c, sumZ / c, sumSink / c, sumSlip / c, slip);
    std::printf("time per step: %.3f ms with the wheel, %.3f ms without (%d threads)\n", 1e3 * withWheel,
                1e3 * bare, GetThreadCount());
    return 0;
}

} // namespace grit
