#include "granular/SurfaceMap.h"

#include "core/Error.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace grit
{

namespace
{
// The grid points of an axis (point k at a + (k + 1/2) h, k < n) within r of c: k0 to k1.
void Span(Real c, Real r, Real a, Real h, int n, int& k0, int& k1)
{
    k0 = std::max(0, int(std::ceil((c - r - a) / h - 0.5)));
    k1 = std::min(n - 1, int(std::floor((c + r - a) / h - 0.5)));
}
} // namespace

SurfaceMap::SurfaceMap(const ParticleStore& p, const Vec3& lo, const Vec3& hi, Real spacing)
    : mLo(lo), mHi(hi), mSpacing(spacing)
{
    Require(spacing > 0 && hi.x() > lo.x() && hi.y() > lo.y(), "upper envelope: empty window or spacing");
    // Point k of an axis sits at lo + (k + 1/2) spacing; the axis holds those below hi.
    auto count = [&](Real a, Real b)
    {
        int n = 0;
        while (a + (n + 0.5) * spacing < b)
            ++n;
        return n;
    };
    mNx = count(lo.x(), hi.x());
    mNy = count(lo.y(), hi.y());
    Require(mNx > 0 && mNy > 0, "upper envelope: the window (", hi.x() - lo.x(), " x ", hi.y() - lo.y(),
            " m) holds no point ", spacing, " m apart");
    mTop.assign(std::size_t(mNx) * mNy, lo.z());
    for (std::size_t s = 0; s < p.SphereCount(); ++s)
    {
        const Vec3& x = p.spherePosition[s];
        const Real r = p.sphereRadius[s];
        int i0, i1, j0, j1;
        Span(x.x(), r, lo.x(), spacing, mNx, i0, i1);
        Span(x.y(), r, lo.y(), spacing, mNy, j0, j1);
        for (int j = j0; j <= j1; ++j)
        {
            const Real dy = lo.y() + (j + 0.5) * spacing - x.y();
            for (int i = i0; i <= i1; ++i)
            {
                const Real dx = lo.x() + (i + 0.5) * spacing - x.x();
                const Real d2 = r * r - dx * dx - dy * dy;
                if (d2 <= 0) continue;
                Real& t = mTop[std::size_t(j) * mNx + i];
                t = std::max(t, x.z() + std::sqrt(d2));
            }
        }
    }
}

Real SurfaceMap::Mean() const
{
    Real sum = 0;
    for (Real t : mTop)
        sum += t;
    return sum / Real(mTop.size());
}

Real SurfaceMap::MeanAround(Real x, Real y, Real radius) const
{
    const Real nan = std::numeric_limits<Real>::quiet_NaN();
    // Outside the window (or NaN): the map says nothing there.
    if (Empty() || !(x >= mLo.x() && x < mHi.x() && y >= mLo.y() && y < mHi.y())) return nan;
    int i0, i1, j0, j1;
    Span(x, radius, mLo.x(), mSpacing, mNx, i0, i1);
    Span(y, radius, mLo.y(), mSpacing, mNy, j0, j1);
    Real sum = 0;
    int n = 0;
    for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i)
        {
            const Real dx = mLo.x() + (i + 0.5) * mSpacing - x, dy = mLo.y() + (j + 0.5) * mSpacing - y;
            if (dx * dx + dy * dy > radius * radius) continue;
            sum += Height(i, j);
            ++n;
        }
    return n > 0 ? sum / Real(n) : nan;
}

} // namespace grit
