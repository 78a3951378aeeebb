// `grit settle`: a settling bed of GEMM clumps in an open box, printing what it did.
#include "SettleCommand.h"

#include "BuiltinPlugins.h"
#include "core/Error.h"
#include "core/Parallel.h"
#include "granular/BedFill.h"
#include "granular/Gemm.h"
#include "granular/World.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

namespace grit
{

namespace
{
void SettleUsage()
{
    std::puts("usage: grit settle [--material NAME] [--count N] [--spheres K] [--threads T] [--time S]\n"
              "  Settles up to N clumps (default 2000; the 0.4 x 0.3 x 1.2 m fill lattice holds about 1000)\n"
              "  of K spheres (default 2; r = 9.5 mm, 37.47 % overlap, scale N(1, 0.1) in [0.8, 1.2]) of\n"
              "  GEMM material NAME (default 1311) in an open box under gravity for S seconds of simulated\n"
              "  time (default 1.0) and prints what it did. SI units throughout.");
}

} // namespace

int SettleMain(int argc, char** argv)
{
    std::string material = "1311";
    std::size_t count = 2000;
    int spheres = 2, threads = GetThreadCount();
    Real duration = 1.0;
    for (int a = 2; a < argc; ++a)
    {
        const std::string k = argv[a];
        auto value = [&]() -> std::string
        {
            Require(a + 1 < argc, "grit settle: option ", k, " needs a value");
            return argv[++a];
        };
        if (k == "--material")
            material = value();
        else if (k == "--count")
            count = std::stoul(value());
        else if (k == "--spheres")
            spheres = std::stoi(value());
        else if (k == "--threads")
            threads = std::stoi(value());
        else if (k == "--time")
            duration = std::stod(value());
        else if (k == "--help" || k == "-h")
        {
            SettleUsage();
            return 0;
        }
        else
            Fail("grit settle: unknown option '", k, "' (see grit settle --help)");
    }
    SetThreadCount(threads);
    WorldSettings ws;
    GranularWorld world(ws);
    const GemmIds ids = AddGemm(world.Materials(), material);
    const TemplateId tpl = world.AddTemplate(MakeSphereChainTemplate("gemm", spheres, 0.0095, 0.3747));
    const Vec3 lo(0, 0, 0), hi(0.4, 0.3, 1.2);
    for (auto& w : MakeBoxWalls(lo, hi, ids.geometry, false))
        world.AddWall(std::move(w));
    LatticeFill fill;
    fill.lo = lo;
    fill.hi = hi;
    fill.count = count;
    fill.templateId = tpl;
    fill.material = ids.particle;
    fill.scale = ScaleDistribution::Normal(0.1, 0.8, 1.2);
    const std::size_t placed = FillLattice(world, fill);
    const auto registry = MakeBuiltinRegistry();
    world.SetContactModel(
        registry.Create(FindGemm(material).jkr ? "hertz_mindlin_jkr" : "hertz_mindlin", {}));
    world.SetTimeStepFraction(0.2);
    const std::size_t steps = std::size_t(duration / world.TimeStep());
    std::printf("grit settle: %zu clumps of %d spheres, GEMM %s, dt = %.3e s (20 %% of Rayleigh %.3e s), "
                "%zu steps, %d threads\n",
                placed, spheres, material.c_str(), world.TimeStep(), world.RayleighTimeStep(), steps,
                threads);
    const auto t0 = std::chrono::steady_clock::now();
    const std::size_t report = std::max<std::size_t>(1, steps / 10);
    for (std::size_t s = 0; s < steps; s += report)
    {
        world.Step(std::min(report, steps - s));
        std::printf("  t = %6.3f s  kinetic energy = %.4e J  contacts = %zu\n", world.Time(),
                    world.KineticEnergy(), world.TouchingPairCount() + world.TouchingWallCount());
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    // Surface height: the mean over columns (about 4 cm square) of the highest sphere top in each.
    const auto& P = world.Particles();
    Real mass = 0, rms = 0;
    for (std::size_t c = 0; c < P.ClumpCount(); ++c)
        mass += P.mass[c];
    const Real mean = SurfaceHeight(P, lo, hi, 10, 7, &rms);
    std::printf(
        "settled: surface height %.4f m (column tops vary by %.4f m rms), bulk density %.0f kg/m^3\n"
        "         (particle mass / box volume below the surface), %zu contacts, %zu neighbour rebuilds,\n"
        "         %.2f s wall time, %.3e particle-steps/s, state hash %016llx\n",
        mean, rms, mass / (hi.x() * hi.y() * mean), world.TouchingPairCount() + world.TouchingWallCount(),
        world.RebuildCount(), wall, double(placed) * steps / wall,
        static_cast<unsigned long long>(world.StateHash()));
    return 0;
}

} // namespace grit
