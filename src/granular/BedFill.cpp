#include "granular/BedFill.h"

#include "granular/SurfaceMap.h"
#include <array>

#include "core/Error.h"

#include <algorithm>
#include <cmath>

namespace grit
{

Real ScaleDistribution::Sample(Random& rng) const
{
    if (!scales.empty())
    {
        Real total = 0;
        for (Real w : weights)
            total += w;
        Real u = rng.Uniform(0, total);
        for (std::size_t k = 0; k + 1 < scales.size(); ++k)
        {
            if (u < weights[k]) return scales[k];
            u -= weights[k];
        }
        return scales.back();
    }
    if (sigma <= 0) return std::clamp(1.0, minScale, maxScale);
    // Rejection keeps the normal shape inside the range (a truncated normal, not a clamped one).
    for (int tries = 0; tries < 1000; ++tries)
    {
        const Real s = 1.0 + sigma * rng.Normal();
        if (s >= minScale && s <= maxScale) return s;
    }
    return 1.0;
}

Real ScaleDistribution::Largest() const
{
    if (scales.empty()) return maxScale;
    return *std::max_element(scales.begin(), scales.end());
}

std::array<int, 3> LatticeShape(const LatticeFill& f, const ClumpTemplate& t)
{
    Require(f.scale.minScale > 0 && f.scale.maxScale >= f.scale.minScale,
            "lattice fill: scale range must satisfy 0 < min <= max");
    Require(f.scale.scales.size() == f.scale.weights.size(), "lattice fill: one weight per discrete scale");
    Require(f.jitter >= 0 && f.jitter < 0.5, "lattice fill: jitter must be in [0, 0.5)");
    // Two neighbours jittered towards each other by `jitter` spacings each stay a bounding diameter
    // apart at this spacing, and a site half a spacing from a face keeps its clump inside the box.
    const Real minSpacing = 2.0 * t.BoundingRadius() * f.scale.Largest() / (1.0 - 2.0 * f.jitter);
    const Vec3 ext = f.hi - f.lo;
    // A box of kilometres would ask for more sites than memory holds (std::bad_alloc before, with no
    // word of the box): refused with its estimate, in doubles so that no count overflows first.
    const Real sites3 = std::floor(ext.x() / minSpacing) * std::floor(ext.y() / minSpacing) *
                        std::floor(ext.z() / minSpacing);
    Require(!(sites3 > 1e8), "lattice fill: the box (", ext.x(), " x ", ext.y(), " x ", ext.z(),
            " m) holds about ", sites3, " lattice sites for particles ", minSpacing,
            " m apart, beyond the 1e8 a fill may have (about 1.6 kB of memory per sphere); check the box's "
            "unit (m)");
    const int nx = int(std::floor(ext.x() / minSpacing)), ny = int(std::floor(ext.y() / minSpacing)),
              nz = int(std::floor(ext.z() / minSpacing));
    Require(nx > 0 && ny > 0 && nz > 0, "lattice fill: the box (", ext.x(), " x ", ext.y(), " x ", ext.z(),
            " m) is smaller than one particle (", minSpacing, " m apart)");
    return {nx, ny, nz};
}

std::size_t FillLattice(GranularWorld& world, const LatticeFill& f)
{
    const std::array<int, 3> shape = LatticeShape(f, world.Template(f.templateId));
    const int nx = shape[0], ny = shape[1], nz = shape[2];
    const Vec3 ext = f.hi - f.lo;
    // The sites span the whole box, each axis with its own spacing (at least minSpacing). A lattice
    // of one spacing starting at lo left the remainder, up to a spacing, empty at the hi faces: the
    // reduced rig's beds had one row in eleven missing at the +y wall, and settled tilted by about
    // 6 cm across their 48 cm (docs/decisions/0010-bed-building.md).
    const Vec3 spacing(ext.x() / nx, ext.y() / ny, ext.z() / nz);
    Random rng(f.seed);
    const std::size_t perLayer = std::size_t(nx) * ny;
    std::vector<std::size_t> sites(perLayer);
    std::size_t placed = 0;
    for (int k = 0; k < nz && placed < f.count; ++k)
    {
        for (std::size_t s = 0; s < perLayer; ++s)
            sites[s] = s;
        // A layer that is only partly filled takes its sites at random (a partial Fisher-Yates
        // shuffle), not row by row from the -y wall, which would leave the bed higher on that side.
        const std::size_t take = std::min(perLayer, f.count - placed);
        if (take < perLayer)
        {
            for (std::size_t s = 0; s < take; ++s)
                std::swap(sites[s], sites[s + std::size_t(rng.Uniform() * Real(perLayer - s))]);
            std::sort(sites.begin(), sites.begin() + take);
        }
        for (std::size_t n = 0; n < take; ++n)
        {
            const int i = int(sites[n] % nx), j = int(sites[n] / nx);
            // One draw per statement: the order of a call's arguments is unspecified in C++.
            Vec3 u;
            for (int a = 0; a < 3; ++a)
                u[a] = rng.Uniform(-1, 1);
            const Vec3 x = f.lo + spacing.cwiseProduct(Vec3(i + 0.5, j + 0.5, k + 0.5) + f.jitter * u);
            Real qc[4];
            for (Real& c : qc)
                c = rng.Normal();
            const Quat q = Quat(qc[0], qc[1], qc[2], qc[3]).normalized();
            Vec3 v;
            for (int a = 0; a < 3; ++a)
                v[a] = f.velocity * rng.Uniform(-1, 1);
            world.AddClump(f.templateId, x, q, f.scale.Sample(rng), f.material, v);
            ++placed;
        }
    }
    return placed;
}

bool Tilted(const SurfaceStats& s)
{
    // A bed filled level and settled under gravity along -z comes out level within the column tops'
    // grain-scale scatter (builder-1 beds were tilted by 0.13 to 0.22 across by their lattice's gap).
    // Three standard errors keep a rough small bed from warning; 0.02 keeps a smooth large one from
    // warning on a tilt that no result would notice.
    const auto beyond = [](Real slope, Real error)
    { return std::abs(slope) > std::max(Real(0.02), 3 * error); };
    return beyond(s.slopeX, s.slopeXError) || beyond(s.slopeY, s.slopeYError);
}

SurfaceStats MeasureSurface(const ParticleStore& p, const Vec3& lo, const Vec3& hi, int nx, int ny)
{
    Require(nx > 0 && ny > 0 && hi.x() > lo.x() && hi.y() > lo.y(), "surface height: empty window");
    std::vector<Real> top(std::size_t(nx) * ny, lo.z());
    for (std::size_t s = 0; s < p.SphereCount(); ++s)
    {
        const Vec3& x = p.spherePosition[s];
        if (x.x() < lo.x() || x.x() >= hi.x() || x.y() < lo.y() || x.y() >= hi.y()) continue;
        const int i = std::clamp(int((x.x() - lo.x()) / (hi.x() - lo.x()) * nx), 0, nx - 1);
        const int j = std::clamp(int((x.y() - lo.y()) / (hi.y() - lo.y()) * ny), 0, ny - 1);
        Real& t = top[std::size_t(j) * nx + i];
        t = std::max(t, x.z() + p.sphereRadius[s]);
    }
    SurfaceStats out;
    const Real n = Real(top.size());
    for (Real t : top)
        out.mean += t / n;
    // Least-squares plane z = mean + a (x - xc) + b (y - yc) through the column tops. On a full grid
    // the column centres' x and y offsets are uncorrelated, so a and b are two separate 1-D fits.
    const Real dx = (hi.x() - lo.x()) / nx, dy = (hi.y() - lo.y()) / ny;
    Real sxz = 0, sxx = 0, syz = 0, syy = 0, szz = 0;
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
        {
            const Real u = (i + 0.5 - 0.5 * nx) * dx, w = (j + 0.5 - 0.5 * ny) * dy;
            const Real z = top[std::size_t(j) * nx + i] - out.mean;
            sxz += u * z;
            sxx += u * u;
            syz += w * z;
            syy += w * w;
            szz += z * z;
        }
    out.rms = std::sqrt(szz / n);
    out.slopeX = sxx > 0 ? sxz / sxx : 0.0;
    out.slopeY = syy > 0 ? syz / syy : 0.0;
    // Standard errors of the slopes from the scatter of the tops about the plane (N - 3 degrees of
    // freedom): a few columns of coarse grains give a large slope by chance. The residuals are
    // summed directly: szz - a sxz - b syz would lose them to cancellation on a nearly flat plane.
    Real res = 0;
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
        {
            const Real u = (i + 0.5 - 0.5 * nx) * dx, w = (j + 0.5 - 0.5 * ny) * dy;
            const Real e = top[std::size_t(j) * nx + i] - out.mean - out.slopeX * u - out.slopeY * w;
            res += e * e;
        }
    const Real resVar = top.size() > 3 ? res / Real(top.size() - 3) : 0.0;
    out.slopeXError = sxx > 0 ? std::sqrt(resVar / sxx) : 0.0;
    out.slopeYError = syy > 0 ? std::sqrt(resVar / syy) : 0.0;
    return out;
}

Real SurfaceHeight(const ParticleStore& p, const Vec3& lo, const Vec3& hi, int nx, int ny, Real* rms)
{
    const SurfaceStats s = MeasureSurface(p, lo, hi, nx, ny);
    if (rms) *rms = s.rms;
    return s.mean;
}

Real UpperEnvelopeMean(const ParticleStore& p, const Vec3& lo, const Vec3& hi, Real spacing)
{
    return SurfaceMap(p, lo, hi, spacing).Mean();
}

} // namespace grit
