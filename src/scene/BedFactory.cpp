#include "scene/BedFactory.h"

#include "core/Error.h"
#include "core/Log.h"
#include "core/Stop.h"
#include "granular/BedFill.h"
#include "scene/SceneBuild.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

namespace grit
{

namespace
{
// Work gravity did on the clumps (J) between positions `before` and now: the displacement is taken
// by the domain's minimum image, so a clump crossing a periodic boundary (with gravity tilted along
// it, as for slope beds) counts its real descent, not its jump across the block.
Real GravityWork(const GranularWorld& w, const std::vector<Vec3>& before)
{
    const ParticleStore& p = w.Particles();
    const Domain::Image image = w.Settings().domain.MakeImage();
    Real e = 0;
    for (std::size_t c = 0; c < p.ClumpCount(); ++c)
        e += p.mass[c] * w.Settings().gravity.dot(image(p.position[c] - before[c]));
    return e;
}

// Settles `w` for at most `maxTime` (s), stopping once its kinetic energy is below `energy` (J);
// returns true when it got there. Settling grains can only gain the kinetic energy gravity gives
// them (plus what their contacts held at the start), so kinetic energy beyond that is an unstable
// step, reported against the scene file `file` instead of saving an exploded bed.
bool Settle(GranularWorld& w, Real maxTime, Real energy, const std::string& what, const std::string& file,
            const std::function<void(const std::string&)>& progress)
{
    const std::size_t chunk = std::max<std::size_t>(1, std::size_t(0.01 / w.TimeStep()));
    const std::size_t total = std::size_t(std::ceil(maxTime / w.TimeStep()));
    Real gained = w.KineticEnergy(); // the start's, plus what gravity has done since
    std::vector<Vec3> before = w.Particles().position;
    // Room for the elastic energy of the contacts at the start: every clump falling by its
    // smallest sphere's radius, far above what a packing stores and far below an explosion.
    Real slack = 0;
    {
        const ParticleStore& p = w.Particles();
        for (std::size_t c = 0; c < p.ClumpCount(); ++c)
        {
            Real r = 1e300;
            for (std::uint32_t k = p.firstSphere[c]; k < p.firstSphere[c] + p.sphereCount[c]; ++k)
                r = std::min(r, p.sphereRadius[k]);
            slack += p.mass[c] * w.Settings().gravity.norm() * r;
        }
    }
    // Settled means fallen and at rest: a fill starts at rest too, with a kinetic energy below any
    // threshold, so no settling ends before the highest grain could have fallen to the floor,
    // sqrt(2 H / g) with H its height above the lowest grain, nor while the grains' mean height still
    // moves by more than a hundredth of the smallest radius per check, and the energy must stay below
    // the threshold over two checks in a row.
    Real top = -1e300, bottom = 1e300, rmin = 1e300;
    {
        const ParticleStore& p = w.Particles();
        for (std::size_t k = 0; k < p.SphereCount(); ++k)
        {
            top = std::max(top, p.spherePosition[k].z());
            bottom = std::min(bottom, p.spherePosition[k].z());
            rmin = std::min(rmin, p.sphereRadius[k]);
        }
    }
    const auto meanHeight = [&w]()
    {
        const ParticleStore& p = w.Particles();
        Real sum = 0;
        for (std::size_t c = 0; c < p.ClumpCount(); ++c)
            sum += p.position[c].z();
        return p.ClumpCount() > 0 ? sum / Real(p.ClumpCount()) : 0.0;
    };
    Real height = meanHeight();
    const Real g = w.Settings().gravity.norm();
    const Real fallTime = top > bottom && g > 0 ? std::sqrt(2.0 * (top - bottom) / g) : 0.0;
    int quiet = 0;
    for (std::size_t done = 0; done < total;)
    {
        ThrowIfStopped("while settling the " + what + " of " + file + "; the bed was not saved");
        const std::size_t n = std::min(chunk, total - done);
        w.Step(n);
        done += n;
        gained += GravityWork(w, before);
        before = w.Particles().position;
        const Real ke = w.KineticEnergy();
        if (progress)
        {
            char line[160];
            std::snprintf(line, sizeof line, "%s: t = %.3f s, kinetic energy %.3e J (target %.3e J)",
                          what.c_str(), Real(done) * w.TimeStep(), ke, energy);
            progress(line);
        }
        if (ke > gained + slack)
            Fail(file, ": bed: ", what, ": kinetic energy ", ke, " J at t = ", Real(done) * w.TimeStep(),
                 " s exceeds the ", gained + slack,
                 " J that gravity has given the grains: the time step is unstable for these contacts (strong "
                 "damping, i.e. a low restitution, lowers the stable step); bed.time_step_fraction must be "
                 "smaller than its ",
                 w.TimeStep() / w.RayleighTimeStep(), " (a fraction of the Rayleigh step, e.g. 0.1)");
        const Real h = meanHeight();
        const bool still = std::abs(h - height) <= 0.01 * rmin;
        height = h;
        quiet = energy > 0 && ke < energy && still ? quiet + 1 : 0;
        if (quiet >= 2 && Real(done) * w.TimeStep() >= fallTime) return true;
    }
    return false;
}

SavedBed Collect(const GranularWorld& w, const BedSpec& b, bool settled, const std::string& file);
} // namespace

namespace
{
// Columns about 2 cm wide of the bed's surface measure, along x and y.
int SurfaceColumns(Real extent)
{
    return std::max(1, int(extent / 0.02));
}
} // namespace

Vec3 BedSurfaceMargin(const BedSpec& b)
{
    const Vec3 ext = b.hi - b.lo;
    return Vec3(ext.x() / SurfaceColumns(ext.x()), ext.y() / SurfaceColumns(ext.y()), 0);
}

SurfaceStats BedSurface(const BedSpec& b, const ParticleStore& p)
{
    // Keeping clear of the side walls by one column.
    const Vec3 ext = b.hi - b.lo, margin = BedSurfaceMargin(b);
    const int nx = SurfaceColumns(ext.x()), ny = SurfaceColumns(ext.y());
    return MeasureSurface(p, b.lo + margin, b.hi - margin, std::max(1, nx - 2), std::max(1, ny - 2));
}

namespace
{
SavedBed Collect(const GranularWorld& w, const BedSpec& b, bool settled, const std::string& file)
{
    const ParticleStore& p = w.Particles();
    SavedBed out;
    out.settled = settled;
    out.position = p.position;
    out.orientation = p.orientation;
    out.velocity = p.velocity;
    out.angularVelocity = p.angularVelocity;
    out.templateId.assign(p.templateId.begin(), p.templateId.end());
    out.scale = p.scale;
    out.material = b.material;
    out.section = b.sectionText;
    out.kineticEnergy = w.KineticEnergy();
    const SurfaceStats surface = BedSurface(b, p);
    // The loose fill may stand above the box while it settles (the walls reach far above it), but the
    // settled surface must lie inside: a bed above its box is not the bin the scene describes.
    Require(surface.mean <= b.hi.z(), file, ": bed: the settled surface stands at z = ", surface.mean,
            " m (mean column top), above the box top bed.box.hi[2] = ", b.hi.z(),
            " m; fewer bed.layers, a lower bed.fill_height, or a taller box");
    out.surface = surface.mean;
    out.flatness = surface.rms;
    out.slopeX = surface.slopeX;
    out.slopeY = surface.slopeY;
    out.builder = kBedBuilder;
    // A tilt means the filling or settling went wrong, or the scene tilts gravity on purpose: either
    // way the user should know before running on it.
    if (Tilted(surface))
        Log(LogLevel::Warning, file, ": bed: the settled surface slopes by ", surface.slopeX, " +- ",
            surface.slopeXError, " along x and ", surface.slopeY, " +- ", surface.slopeYError,
            " across y (m/m, least-squares plane of the column tops); a bed filled level settles level");
    Real mass = 0;
    for (Real m : p.mass)
        mass += m;
    // Bulk density over the bin's floor area up to the mean surface height.
    out.bulkDensity = mass / ((b.hi.x() - b.lo.x()) * (b.hi.y() - b.lo.y()) * (out.surface - b.lo.z()));
    return out;
}

} // namespace

std::vector<std::unique_ptr<Wall>> BinWalls(const BedSpec& b, MaterialId mat)
{
    // Open top: the sides reach well above the bed so nothing leaves the bin.
    return MakeBoxWalls(b.lo, Vec3(b.hi.x(), b.hi.y(), b.hi.z() + 10.0), mat, false);
}

LatticeFill FirstLayerFill(const Scene& s)
{
    const BedSpec& b = *s.bed;
    LatticeFill fill;
    fill.templateId = TemplateIndex(s, b.templateName);
    if (const ScaleDistribution* d = FindDistribution(s, b.distribution)) fill.scale = *d;
    fill.lo = b.lo;
    fill.hi = Vec3(b.lo.x() + (b.hi.x() - b.lo.x()) / b.blocks, b.hi.y(), b.lo.z() + b.fillHeight);
    return fill;
}

void CheckBedFill(const Scene& s)
{
    if (!s.bed) return;
    const LatticeFill fill = FirstLayerFill(s);
    const TemplateSpec& t = s.templates.at(fill.templateId);
    try
    {
        LatticeShape(fill, ClumpTemplate(t.name, t.spheres));
    }
    catch (const GritError& e)
    {
        Fail(s.file, ": bed.box / bed.fill_height / bed.blocks: ", e.what());
    }
}

SavedBed BuildBed(const Scene& s, const std::function<void(const std::string&)>& progress)
{
    Require(s.bed.has_value(), s.file, ": bed: the scene has no 'bed' section");
    const BedSpec& b = *s.bed;
    const Real blockLength = (b.hi.x() - b.lo.x()) / b.blocks;

    // 1. One block, periodic along x, with a floor and the two side walls.
    WorldSettings ws = MakeWorldSettings(s);
    ws.activeRegion.enabled = false; // settling is all motion: nothing may freeze while a bed is built
    ws.domain.periodic[0] = b.blocks > 1;
    ws.domain.lo = b.lo;
    ws.domain.hi = Vec3(b.lo.x() + blockLength, b.hi.y(), b.hi.z());
    GranularWorld block(ws);
    ConfigureSoil(s, block);
    const MaterialId wallMat = block.Materials().Find(b.wallMaterial);
    block.AddWall(std::make_unique<PlaneWall>(b.lo, Vec3::UnitZ(), wallMat));
    block.AddWall(std::make_unique<PlaneWall>(b.lo, Vec3::UnitY(), wallMat));
    block.AddWall(std::make_unique<PlaneWall>(b.hi, -Vec3::UnitY(), wallMat));
    if (b.blocks == 1)
    {
        block.AddWall(std::make_unique<PlaneWall>(b.lo, Vec3::UnitX(), wallMat));
        block.AddWall(std::make_unique<PlaneWall>(b.hi, -Vec3::UnitX(), wallMat));
    }
    // A loose lattice is about a tenth solid, so deep beds are filled in layers: each one rained in
    // above the settled top of the last, which also keeps impact speeds low.
    LatticeFill fill = FirstLayerFill(s);
    fill.count = std::size_t(1) << 40;
    fill.material = block.Materials().Find(b.material);
    Real floor = b.lo.z();
    for (int layer = 0; layer < b.layers; ++layer)
    {
        fill.lo = Vec3(b.lo.x(), b.lo.y(), floor);
        fill.hi = Vec3(b.lo.x() + blockLength, b.hi.y(), floor + b.fillHeight);
        fill.seed = b.seed + std::uint64_t(layer);
        std::size_t placed = 0;
        try
        {
            placed = FillLattice(block, fill);
        }
        catch (const GritError& e)
        {
            Fail(s.file, ": bed.box / bed.fill_height / bed.blocks: ", e.what());
        }
        if (layer == 0) block.SetTimeStepFraction(b.timeStepFraction);
        if (progress)
            progress("bed: layer " + std::to_string(layer + 1) + " of " + std::to_string(b.layers) + ": " +
                     std::to_string(placed) + " clumps in a block " + std::to_string(blockLength) +
                     " m long");
        if (layer + 1 < b.layers || b.blocks > 1)
            Settle(block, b.blockSettleTime, 0, "bed block", s.file, progress);
        const ParticleStore& p = block.Particles();
        for (std::size_t k = 0; k < p.SphereCount(); ++k)
            floor = std::max(floor, p.spherePosition[k].z() + p.sphereRadius[k]);
    }
    if (b.blocks == 1) // no tiling: the block is the bed, settled in its closed bin
        return Collect(block, b, Settle(block, b.maxSettleTime, b.kineticEnergy, "bed", s.file, progress),
                       s.file);

    // 2. Tile it. Positions are wrapped into the block; clumps that would cut the bin's end walls are
    // left out (a thin layer at the two ends), so the tiled bed starts without wall overlaps.
    WorldSettings tiled = MakeWorldSettings(s);
    tiled.activeRegion.enabled = false;
    GranularWorld bed(tiled);
    ConfigureSoil(s, bed);
    for (auto& wall : BinWalls(b, wallMat))
        bed.AddWall(std::move(wall));
    const ParticleStore& p = block.Particles();
    const Domain& dom = block.Settings().domain;
    for (int t = 0; t < b.blocks; ++t)
        for (std::size_t c = 0; c < p.ClumpCount(); ++c)
        {
            const Vec3 x = dom.Wrap(p.position[c]) + Vec3(t * blockLength, 0, 0);
            const Real reach = block.Template(p.templateId[c]).BoundingRadius() * p.scale[c];
            if (x.x() - reach < b.lo.x() || x.x() + reach > b.hi.x()) continue;
            bed.AddClump(p.templateId[c], x, p.orientation[c], p.scale[c], p.material[c], p.velocity[c],
                         p.angularVelocity[c]);
        }
    bed.SetTimeStepFraction(b.timeStepFraction);
    const bool settled = Settle(bed, b.maxSettleTime, b.kineticEnergy, "bed (tiled)", s.file, progress);
    if (!settled)
        Log(LogLevel::Warning, s.file, ": bed: kinetic energy ", bed.KineticEnergy(),
            " J still above bed.kinetic_energy = ", b.kineticEnergy,
            " J after bed.max_settle_time = ", b.maxSettleTime, " s; saved as not settled");
    return Collect(bed, b, settled, s.file);
}

void RequireSameBed(const Scene& s, const SavedBed& bed, const std::string& remedy)
{
    const BedSpec& b = *s.bed;
    Require(bed.builder == kBedBuilder, s.file, ": bed.file: '", b.file, "' was built by bed builder ",
            bed.builder, " (0: from before versions were recorded); this grit's builder is ", kBedBuilder,
            " and builds another bed from the same section (docs/scenes.md, \"The bed factory\"); ", remedy);
    if (bed.section != b.sectionText)
    {
        // Name the first line that differs, so the user sees what changed.
        std::istringstream saved(bed.section), now(b.sectionText);
        std::string a, c;
        int line = 0;
        while (true)
        {
            ++line;
            const bool moreA = bool(std::getline(saved, a)), moreC = bool(std::getline(now, c));
            if (!moreA && !moreC) break;
            if (!moreA) a = "(nothing)";
            if (!moreC) c = "(nothing)";
            if (a != c) break;
        }
        Fail(
            s.file, ": bed.file: '", b.file,
            "' was built from another bed: what shapes it (the 'bed' section, "
            "gravity, its materials, their pairs, template, distribution and contact model) differs at line ",
            line, " of its description: saved '", a, "', this scene '", c, "'; ", remedy);
    }
}

SavedBed ObtainBed(const Scene& s, const std::function<void(const std::string&)>& progress)
{
    Require(s.bed.has_value(), s.file, ": bed: the scene has no 'bed' section");
    const BedSpec& b = *s.bed;
    if (std::filesystem::exists(b.file))
        return LoadSceneBed(s, "delete it (or point bed.file elsewhere) to build this one");
    SavedBed bed = BuildBed(s, progress);
    SaveBed(b.file, bed);
    if (progress) progress("bed saved to " + b.file + ": " + DescribeBed(bed));
    return bed;
}

SavedBed LoadSceneBed(const Scene& s, const std::string& remedy)
{
    Require(s.bed.has_value(), s.file, ": bed: the scene has no 'bed' section");
    SavedBed bed = LoadBed(s.bed->file);
    RequireSameBed(s, bed, remedy);
    RequirePlausibleBed(s, bed);
    return bed;
}

void RequirePlausibleBed(const Scene& s, const SavedBed& bed)
{
    // A file that passed its own checks can still hold a state no settling gives (a damaged or
    // edited file): every clump inside the bin (a clump's reach of slack; the top is open) and at
    // rest to within a settled bed's speeds.
    const BedSpec& b = *s.bed;
    Real reach = 0; // twice the largest template's bounding radius (scales up to 2), m
    for (const auto& t : s.templates)
        reach = std::max(reach, 2.0 * ClumpTemplate(t.name, t.spheres).BoundingRadius());
    constexpr Real kMaxBedSpeed = 10.0; // m/s: settled beds move at mm/s
    for (std::size_t c = 0; c < bed.position.size(); ++c)
    {
        const Vec3& x = bed.position[c];
        const bool inside = x.x() >= b.lo.x() - reach && x.x() <= b.hi.x() + reach &&
                            x.y() >= b.lo.y() - reach && x.y() <= b.hi.y() + reach &&
                            x.z() >= b.lo.z() - reach && x.z() <= b.hi.z() + reach;
        Require(inside, s.file, ": bed.file: '", b.file, "': /bed/position row ", c, " (", x.x(), ", ", x.y(),
                ", ", x.z(), ") m lies outside the bin bed.box; the file is damaged or not this scene's bed");
        Require(bed.velocity[c].norm() <= kMaxBedSpeed &&
                    bed.angularVelocity[c].norm() * reach <= kMaxBedSpeed,
                s.file, ": bed.file: '", b.file, "': /bed/velocity row ", c, " moves at ",
                bed.velocity[c].norm(), " m/s (or spins as fast), no settled bed's speed (at most ",
                kMaxBedSpeed, " m/s); the file is damaged or not a settled bed");
    }
}

void PlaceBed(const Scene& s, const SavedBed& bed, GranularWorld& w)
{
    const MaterialId mat = w.Materials().Find(bed.material);
    for (std::size_t c = 0; c < bed.position.size(); ++c)
    {
        Require(bed.templateId[c] < s.templates.size(), s.file, ": bed file: template index out of range");
        w.AddClump(bed.templateId[c], bed.position[c], bed.orientation[c], bed.scale[c], mat, bed.velocity[c],
                   bed.angularVelocity[c]);
    }
}

std::unique_ptr<GranularWorld> MakeSoil(const Scene& s, const SavedBed* bed)
{
    auto w = std::make_unique<GranularWorld>(MakeWorldSettings(s));
    ConfigureSoil(s, *w);
    AddSceneParticles(s, *w);
    if (bed) PlaceBed(s, *bed, *w);
    return w;
}

std::string DescribeBed(const SavedBed& b)
{
    char line[256];
    std::snprintf(line, sizeof line,
                  "%zu clumps, bulk density %.1f kg/m^3, surface height %.4f m, flatness %.4f m rms, kinetic "
                  "energy %.3e J, surface slope %+.4f along x, %+.4f across y%s",
                  b.position.size(), b.bulkDensity, b.surface, b.flatness, b.kineticEnergy, b.slopeX,
                  b.slopeY, b.settled ? "" : " (NOT settled)");
    return line;
}

} // namespace grit
