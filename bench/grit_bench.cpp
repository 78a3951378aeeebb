// Dense-bed benchmark: particle-steps per second, contacts per particle and peak memory.
//   grit_bench make  --n N --spheres K --out BED       build and settle a bed, save it
//   grit_bench run   --n N --spheres K --bed BED --steps S --threads T
//   grit_bench lammps --n N --bed BED --out DATA       export a sphere bed as a LAMMPS data file
#include "BedIo.h"

#include "core/Error.h"
#include "core/Parallel.h"

#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <string>
#include <sys/resource.h>

using namespace grit;
using namespace grit::bench;

namespace
{
std::map<std::string, std::string> Args(int argc, char** argv)
{
    std::map<std::string, std::string> a;
    for (int k = 2; k + 1 < argc; k += 2)
    {
        Require(std::strncmp(argv[k], "--", 2) == 0, "grit_bench: expected --key value, got '", argv[k], "'");
        a[argv[k] + 2] = argv[k + 1];
    }
    return a;
}

BedSpec Spec(const std::map<std::string, std::string>& a)
{
    BedSpec s;
    s.n = std::stoul(a.at("n"));
    s.spheres = a.count("spheres") ? std::stoi(a.at("spheres")) : 1;
    return s;
}

int Run(const std::map<std::string, std::string>& a)
{
    const BedSpec spec = Spec(a);
    SetThreadCount(a.count("threads") ? std::stoi(a.at("threads")) : 1);
    const std::size_t steps = a.count("steps") ? std::stoul(a.at("steps")) : 1000;
    Vec3 hi;
    auto w = MakeBedWorld(spec, hi);
    LoadBed(*w, a.at("bed"));
    w->SetTimeStep(2.07e-5); // the paper's step
    w->Step(1);              // neighbour build and first forces outside the timing
    const auto t0 = std::chrono::steady_clock::now();
    const std::size_t r0 = w->RebuildCount();
    w->Step(steps);
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    const auto& T = w->Times();
    std::printf("phases (s): integrate %.3f rebuild %.3f pairs %.3f walls %.3f reduce %.3f\n", T.integrate,
                T.rebuild, T.pairs, T.walls, T.reduce);
    const double contacts = double(w->TouchingPairCount() * 2 + w->TouchingWallCount()) / double(spec.n);
    std::printf("grit n=%zu spheres_per_clump=%d threads=%d steps=%zu seconds=%.3f particle_steps_per_s=%.4e "
                "contacts_per_particle=%.2f listed_pairs_per_particle=%.2f rebuilds=%zu peak_rss_mb=%.1f\n",
                spec.n, spec.spheres, GetThreadCount(), steps, sec, double(spec.n) * steps / sec, contacts,
                double(w->PairContacts().Size()) / double(spec.n), w->RebuildCount() - r0,
                ru.ru_maxrss / 1024.0);
    return 0;
}

int Lammps(const std::map<std::string, std::string>& a)
{
    const BedSpec spec = Spec(a);
    Require(spec.spheres == 1, "grit_bench lammps: only sphere beds can be exported");
    Vec3 hi;
    auto w = MakeBedWorld(spec, hi);
    LoadBed(*w, a.at("bed"));
    const auto& P = w->Particles();
    const auto& dom = w->Settings().domain;
    Real top = 0;
    for (std::size_t c = 0; c < P.ClumpCount(); ++c)
        top = std::max(top, P.position[c].z() + P.sphereRadius[c]);
    std::ofstream out(a.at("out"));
    out.precision(17);
    out << "grit bench bed, GEMM 1311 spheres (SI units)\n\n" << P.ClumpCount() << " atoms\n1 atom types\n\n";
    out << dom.lo.x() << " " << dom.hi.x() << " xlo xhi\n" << dom.lo.y() << " " << dom.hi.y() << " ylo yhi\n";
    out << -0.01 << " " << 2.0 * top + 0.1 << " zlo zhi\n\nAtoms # sphere\n\n";
    for (std::size_t c = 0; c < P.ClumpCount(); ++c)
    {
        const Vec3 x = dom.Wrap(P.position[c]);
        out << c + 1 << " 1 " << 2 * P.sphereRadius[c] << " 3300 " << x.x() << " " << x.y() << " " << x.z()
            << "\n";
    }
    out << "\nVelocities\n\n";
    for (std::size_t c = 0; c < P.ClumpCount(); ++c)
        out << c + 1 << " " << P.velocity[c].x() << " " << P.velocity[c].y() << " " << P.velocity[c].z()
            << " " << P.angularVelocity[c].x() << " " << P.angularVelocity[c].y() << " "
            << P.angularVelocity[c].z() << "\n";
    return 0;
}
} // namespace

int main(int argc, char** argv)
{
    try
    {
        Require(argc >= 2, "usage: grit_bench make|run|lammps --key value ... (see bench/README.md)");
        const std::string cmd = argv[1];
        const auto a = Args(argc, argv);
        if (cmd == "make")
        {
            const BedSpec spec = Spec(a);
            SetThreadCount(a.count("threads") ? std::stoi(a.at("threads")) : GetThreadCount());
            Vec3 hi;
            auto w = MakeBedWorld(spec, hi);
            SettleBed(*w, spec, hi);
            SaveBed(*w, a.at("out"));
            return 0;
        }
        if (cmd == "run") return Run(a);
        if (cmd == "lammps") return Lammps(a);
        Fail("grit_bench: unknown command '", cmd, "'");
    }
    catch (const std::exception& e)
    {
        std::fprintf(stderr, "grit_bench: error: %s\n", e.what());
        return 1;
    }
}
