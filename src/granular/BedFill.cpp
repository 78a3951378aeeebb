#include "granular/BedFill.h"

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

std::size_t FillLattice(GranularWorld& world, const LatticeFill& f)
{
    Require(f.scale.minScale > 0 && f.scale.maxScale >= f.scale.minScale,
            "lattice fill: scale range must satisfy 0 < min <= max");
    Require(f.scale.scales.size() == f.scale.weights.size(), "lattice fill: one weight per discrete scale");
    const ClumpTemplate& t = world.Template(f.templateId);
    const Real spacing = 2.0 * t.BoundingRadius() * f.scale.Largest() * (1.0 + 2.0 * f.jitter);
    const Vec3 ext = f.hi - f.lo;
    const int nx = int(std::floor(ext.x() / spacing)), ny = int(std::floor(ext.y() / spacing)),
              nz = int(std::floor(ext.z() / spacing));
    Require(nx > 0 && ny > 0 && nz > 0, "lattice fill: box is smaller than one particle");
    Random rng(f.seed);
    std::size_t placed = 0;
    for (int k = 0; k < nz && placed < f.count; ++k)
        for (int j = 0; j < ny && placed < f.count; ++j)
            for (int i = 0; i < nx && placed < f.count; ++i)
            {
                Vec3 x = f.lo + spacing * Vec3(i + 0.5, j + 0.5, k + 0.5);
                x += spacing * f.jitter * Vec3(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1));
                Quat q(rng.Normal(), rng.Normal(), rng.Normal(), rng.Normal());
                q.normalize();
                const Vec3 v = f.velocity * Vec3(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1));
                world.AddClump(f.templateId, x, q, f.scale.Sample(rng), f.material, v);
                ++placed;
            }
    return placed;
}

Real SurfaceHeight(const ParticleStore& p, const Vec3& lo, const Vec3& hi, int nx, int ny, Real* rms)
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
    Real mean = 0, var = 0;
    for (Real t : top)
        mean += t / Real(top.size());
    for (Real t : top)
        var += (t - mean) * (t - mean) / Real(top.size());
    if (rms) *rms = std::sqrt(var);
    return mean;
}

} // namespace grit
