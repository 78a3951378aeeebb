// A height map of a bed's surface: the spheres' upper envelope sampled on a regular grid, so that a
// sinkage can be read against the soil's own height under a point rather than against a mean.
#pragma once

#include "granular/ParticleStore.h"

#include <vector>

namespace grit
{

/// The upper envelope of a set of spheres over x in [lo.x, hi.x) and y in [lo.y, hi.y): at points
/// `spacing` apart (m), the first half a spacing in from lo, the highest point of any sphere above
/// the point, or lo.z() where none is. Made once; it does not follow later motion.
class SurfaceMap
{
public:
    SurfaceMap() = default;
    /// Samples the envelope of the spheres of `p` (m). Throws when the window holds no point.
    SurfaceMap(const ParticleStore& p, const Vec3& lo, const Vec3& hi, Real spacing);

    bool Empty() const { return mTop.empty(); }
    int CountX() const { return mNx; }
    int CountY() const { return mNy; }
    Real Spacing() const { return mSpacing; }
    /// Envelope height at grid point (i, j), m.
    Real Height(int i, int j) const { return mTop[std::size_t(j) * mNx + i]; }
    /// Mean height over every point, summed in grid order (the same bits at any thread count), m.
    Real Mean() const;
    /// Mean height (m) of the points within `radius` (m) of (x, y), or NaN when (x, y) lies outside
    /// the window or no point is that close.
    Real MeanAround(Real x, Real y, Real radius) const;

private:
    Vec3 mLo = Vec3::Zero(), mHi = Vec3::Zero();
    Real mSpacing = 0;
    int mNx = 0, mNy = 0;
    std::vector<Real> mTop;
};

} // namespace grit
