#include "BedIo.h"

#include "BuiltinPlugins.h"
#include "core/Error.h"
#include "core/Log.h"
#include "granular/BedFill.h"
#include "granular/Gemm.h"

#include <cmath>
#include <cstdio>
#include <fstream>

namespace grit::bench
{

std::unique_ptr<GranularWorld> MakeBedWorld(const BedSpec& spec, Vec3& hi)
{
    const ClumpTemplate tpl = MakeSphereChainTemplate("gemm", spec.spheres, 0.0095, 0.3747);
    // Footprint of one particle ~ (2 x bounding radius)^2; square side for `layers` layers.
    const Real d = 2.0 * tpl.BoundingRadius();
    const Real side = d * std::sqrt(Real(spec.n) / spec.layers);
    WorldSettings ws;
    ws.domain.periodic[0] = ws.domain.periodic[1] = true;
    ws.domain.lo = Vec3::Zero();
    ws.domain.hi = Vec3(side, side, 0);
    auto w = std::make_unique<GranularWorld>(ws);
    const GemmIds ids = AddGemm(w->Materials(), "1311");
    w->AddTemplate(tpl);
    w->AddWall(std::make_unique<PlaneWall>(Vec3::Zero(), Vec3::UnitZ(), ids.geometry));
    w->SetContactModel(MakeBuiltinRegistry().Create("hertz_mindlin", {}));
    hi = Vec3(side, side, 4.0 * spec.layers * d);
    return w;
}

void SettleBed(GranularWorld& w, const BedSpec& spec, const Vec3& hi)
{
    LatticeFill f;
    f.lo = Vec3::Zero();
    f.hi = hi;
    f.count = spec.n;
    f.templateId = 0;
    f.material = 0;
    f.scale = ScaleDistribution::Normal(0.1, 0.7, 1.3);
    f.jitter = 0.02;
    const std::size_t placed = FillLattice(w, f);
    Require(placed == spec.n, "bench bed: lattice holds only ", placed, " of ", spec.n, " clumps");
    w.SetTimeStepFraction(0.2);
    while (w.Time() < 1.0)
    {
        w.Step(500);
        const Real ke = w.KineticEnergy() / Real(spec.n);
        Log(LogLevel::Info, "settling: t = ", w.Time(), " s, kinetic energy per clump ", ke, " J");
        if (w.Time() > 0.2 && ke < 1e-6) break;
    }
}

void SaveBed(const GranularWorld& w, const std::string& path)
{
    std::ofstream out(path, std::ios::binary);
    Require(bool(out), "cannot write bed file '", path, "'");
    const auto& P = w.Particles();
    const std::uint64_t n = P.ClumpCount();
    out.write(reinterpret_cast<const char*>(&n), sizeof n);
    for (std::size_t c = 0; c < n; ++c)
    {
        const Real rec[14] = {P.position[c].x(),        P.position[c].y(),
                              P.position[c].z(),        P.orientation[c].w(),
                              P.orientation[c].x(),     P.orientation[c].y(),
                              P.orientation[c].z(),     P.velocity[c].x(),
                              P.velocity[c].y(),        P.velocity[c].z(),
                              P.angularVelocity[c].x(), P.angularVelocity[c].y(),
                              P.angularVelocity[c].z(), P.scale[c]};
        out.write(reinterpret_cast<const char*>(rec), sizeof rec);
    }
    Require(bool(out), "error writing bed file '", path, "'");
}

void LoadBed(GranularWorld& w, const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    Require(bool(in), "cannot read bed file '", path, "'");
    std::uint64_t n = 0;
    in.read(reinterpret_cast<char*>(&n), sizeof n);
    for (std::uint64_t c = 0; c < n && in; ++c)
    {
        Real r[14];
        in.read(reinterpret_cast<char*>(r), sizeof r);
        w.AddClump(0, Vec3(r[0], r[1], r[2]), Quat(r[3], r[4], r[5], r[6]), r[13], 0, Vec3(r[7], r[8], r[9]),
                   Vec3(r[10], r[11], r[12]));
    }
    Require(bool(in), "bed file '", path, "' is truncated");
}

} // namespace grit::bench
