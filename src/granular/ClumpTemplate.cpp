#include "granular/ClumpTemplate.h"

#include "core/Error.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace grit
{

MassProperties ComputeMassProperties(const std::vector<TemplateSphere>& spheres, int resolution)
{
    Require(!spheres.empty(), "clump template: needs at least one sphere");
    Require(resolution >= 8, "clump template: integration resolution must be >= 8, got ", resolution);
    MassProperties mp;
    if (spheres.size() == 1)
    {
        // A sphere is exact: V = 4/3 pi r^3, I = 2/5 V r^2 about any axis through the centre.
        const Real r = spheres[0].radius;
        mp.volume = 4.0 / 3.0 * kPi * r * r * r;
        mp.centerOfMass = spheres[0].center;
        mp.inertiaAtCom = Mat3::Identity() * (0.4 * mp.volume * r * r);
        mp.principalMoments = Vec3::Constant(0.4 * mp.volume * r * r);
        mp.principalAxes = Mat3::Identity();
        return mp;
    }

    Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
    for (const auto& s : spheres)
    {
        lo = lo.cwiseMin(s.center - Vec3::Constant(s.radius));
        hi = hi.cwiseMax(s.center + Vec3::Constant(s.radius));
    }
    // Raw moments about the origin: M0 = int 1, M1 = int x, M2 = int x x^T.
    const Real hy = (hi.y() - lo.y()) / resolution, hz = (hi.z() - lo.z()) / resolution;
    Real m0 = 0;
    Vec3 m1 = Vec3::Zero();
    Mat3 m2 = Mat3::Zero();
    std::vector<std::pair<Real, Real>> intervals;
    for (int iy = 0; iy < resolution; ++iy)
    {
        const Real y = lo.y() + (iy + 0.5) * hy;
        for (int iz = 0; iz < resolution; ++iz)
        {
            const Real z = lo.z() + (iz + 0.5) * hz;
            intervals.clear();
            for (const auto& s : spheres)
            {
                const Real d2 =
                    (y - s.center.y()) * (y - s.center.y()) + (z - s.center.z()) * (z - s.center.z());
                const Real h2 = s.radius * s.radius - d2;
                if (h2 > 0)
                {
                    const Real h = std::sqrt(h2);
                    intervals.emplace_back(s.center.x() - h, s.center.x() + h);
                }
            }
            if (intervals.empty()) continue;
            std::sort(intervals.begin(), intervals.end());
            // Merge overlapping chords so the overlap of spheres is counted once.
            Real a = intervals[0].first, b = intervals[0].second;
            auto flush = [&](Real x0, Real x1)
            {
                const Real l0 = x1 - x0, l1 = 0.5 * (x1 * x1 - x0 * x0),
                           l2 = (x1 * x1 * x1 - x0 * x0 * x0) / 3.0;
                const Real w = hy * hz;
                m0 += w * l0;
                m1 += w * Vec3(l1, y * l0, z * l0);
                m2(0, 0) += w * l2;
                m2(1, 1) += w * y * y * l0;
                m2(2, 2) += w * z * z * l0;
                m2(0, 1) += w * y * l1;
                m2(0, 2) += w * z * l1;
                m2(1, 2) += w * y * z * l0;
            };
            for (std::size_t k = 1; k < intervals.size(); ++k)
            {
                if (intervals[k].first <= b)
                    b = std::max(b, intervals[k].second);
                else
                {
                    flush(a, b);
                    a = intervals[k].first;
                    b = intervals[k].second;
                }
            }
            flush(a, b);
        }
    }
    m2(1, 0) = m2(0, 1);
    m2(2, 0) = m2(0, 2);
    m2(2, 1) = m2(1, 2);
    mp.volume = m0;
    mp.centerOfMass = m1 / m0;
    // Second moment about the COM, then inertia I = tr(S) 1 - S.
    const Mat3 S = m2 - m0 * mp.centerOfMass * mp.centerOfMass.transpose();
    mp.inertiaAtCom = Mat3::Identity() * S.trace() - S;
    Eigen::SelfAdjointEigenSolver<Mat3> eig(mp.inertiaAtCom);
    mp.principalMoments = eig.eigenvalues();
    mp.principalAxes = eig.eigenvectors();
    if (mp.principalAxes.determinant() < 0) mp.principalAxes.col(2) *= -1.0;
    return mp;
}

ClumpTemplate::ClumpTemplate(std::string name, const std::vector<TemplateSphere>& spheres, int resolution)
    : mName(std::move(name))
{
    Require(!spheres.empty(), "clump template '", mName, "': needs at least one sphere");
    for (std::size_t k = 0; k < spheres.size(); ++k)
    {
        Require(spheres[k].center.allFinite(), "clump template '", mName, "': sphere ", k,
                " centre must be three finite numbers (m)");
        Require(std::isfinite(spheres[k].radius) && spheres[k].radius > 0, "clump template '", mName,
                "': sphere ", k, " radius must be a positive number (m), got ", spheres[k].radius);
    }
    mMass = ComputeMassProperties(spheres, resolution);
    const Mat3 axes = mMass.principalAxes;
    mBodyToTemplate = Quat(axes);
    mBodyToTemplate.normalize();
    for (const auto& s : spheres)
    {
        TemplateSphere b;
        b.center = axes.transpose() * (s.center - mMass.centerOfMass);
        b.radius = s.radius;
        mBodySpheres.push_back(b);
        mBoundingRadius = std::max(mBoundingRadius, b.center.norm() + b.radius);
    }
}

Real ClumpTemplate::MinSphereRadius() const
{
    Real r = mBodySpheres[0].radius;
    for (const auto& s : mBodySpheres)
        r = std::min(r, s.radius);
    return r;
}

Real ClumpTemplate::EquivalentRadius() const
{
    return std::cbrt(3.0 * mMass.volume / (4.0 * kPi));
}

ClumpTemplate MakeSphereChainTemplate(const std::string& name, int count, Real radius, Real overlapFraction)
{
    Require(count >= 1, "clump template '", name, "': sphere count must be >= 1, got ", count);
    Require(overlapFraction >= 0 && overlapFraction < 2, "clump template '", name,
            "': overlap fraction must be in [0, 2), got ", overlapFraction);
    const Real spacing = (2.0 - overlapFraction) * radius;
    std::vector<TemplateSphere> spheres;
    for (int k = 0; k < count; ++k)
        spheres.push_back({Vec3((k - 0.5 * (count - 1)) * spacing, 0, 0), radius});
    return ClumpTemplate(name, spheres);
}

} // namespace grit
