#include "granular/ActiveRegion.h"

#include "core/Error.h"
#include "core/Parallel.h"
#include "granular/Wall.h"

#include <algorithm>
#include <cmath>

namespace grit
{

void ActiveRegion::Configure(const ActiveRegionSettings& s, Real dt)
{
    Require(std::isfinite(s.margin) && s.margin >= 0, "active region: margin must be >= 0 m, got ", s.margin);
    Require(std::isfinite(s.restSpeed) && s.restSpeed > 0, "active region: rest speed must be > 0 m/s, got ",
            s.restSpeed);
    Require(std::isfinite(s.restForce) && s.restForce > 0,
            "active region: rest force must be > 0 (a fraction of the weight), got ", s.restForce);
    Require(std::isfinite(s.restTime) && s.restTime >= 0, "active region: rest time must be >= 0 s, got ",
            s.restTime);
    mSettings = s;
    mRestSteps = std::uint32_t(std::max(1.0, std::min(4e9, std::ceil(s.restTime / dt - 1e-9))));
}

void ActiveRegion::Resize(std::size_t clumps, std::size_t spheres)
{
    mFrozen.resize(clumps, 0);
    mWake.resize(clumps, 0);
    mRestCount.resize(clumps, 0);
    mSphereFrozen.resize(spheres, 0);
}

void ActiveRegion::WakeAll()
{
    std::fill(mFrozen.begin(), mFrozen.end(), 0);
    std::fill(mWake.begin(), mWake.end(), 0);
    std::fill(mRestCount.begin(), mRestCount.end(), 0);
    std::fill(mSphereFrozen.begin(), mSphereFrozen.end(), 0);
    mFrozenCount = 0;
}

namespace
{
// A body's bounding sphere grown by the margin: soil reaching into it stays awake.
struct BodyZone
{
    Vec3 centre;
    Real radius; // m
};

std::vector<BodyZone> BodyZones(const std::vector<std::unique_ptr<Wall>>& walls, Real margin)
{
    std::vector<BodyZone> out;
    for (const auto& w : walls)
    {
        BodyZone z;
        if (!w->removed && w->Bounds(z.centre, z.radius))
        {
            z.radius += margin;
            out.push_back(z);
        }
    }
    return out;
}

// True when a sphere of clump c reaches into one of the zones.
bool NearBody(const ParticleStore& p, std::size_t c, const std::vector<BodyZone>& zones,
              const Domain::Image& image, bool periodic)
{
    const std::uint32_t s0 = p.firstSphere[c], s1 = s0 + p.sphereCount[c];
    for (const BodyZone& z : zones)
        for (std::uint32_t s = s0; s < s1; ++s)
        {
            Vec3 d = p.spherePosition[s] - z.centre;
            if (periodic) d = image(d);
            const Real reach = z.radius + p.sphereRadius[s];
            if (d.squaredNorm() < reach * reach) return true;
        }
    return false;
}
} // namespace

void ActiveRegion::SetSpheres(const ParticleStore& p, std::size_t c, std::uint8_t frozen)
{
    const std::uint32_t s0 = p.firstSphere[c], s1 = s0 + p.sphereCount[c];
    for (std::uint32_t s = s0; s < s1; ++s)
        mSphereFrozen[s] = frozen;
}

void ActiveRegion::Wake(const ParticleStore& p, const std::vector<std::unique_ptr<Wall>>& walls,
                        const Domain& domain)
{
    if (!Enabled() || mFrozenCount == 0) return;
    const std::vector<BodyZone> zones = BodyZones(walls, mSettings.margin);
    const Domain::Image image = domain.MakeImage();
    const bool periodic = domain.AnyPeriodic();
    const std::size_t n = p.ClumpCount();
    std::size_t woken = 0;
#pragma omp parallel for schedule(static) reduction(+ : woken) if (n >= kParallelMin)
    for (std::size_t c = 0; c < n; ++c)
    {
        if (!mFrozen[c]) continue;
        if (mWake[c] || NearBody(p, c, zones, image, periodic))
        {
            mFrozen[c] = 0;
            mWake[c] = 0;
            mRestCount[c] = 0;
            SetSpheres(p, c, 0);
            ++woken;
        }
    }
    mFrozenCount -= woken;
}

void ActiveRegion::Freeze(ParticleStore& p, const std::vector<std::unique_ptr<Wall>>& walls,
                          const Domain& domain, const Vec3& gravity)
{
    if (!Enabled()) return;
    const std::size_t n = p.ClumpCount();
    mClumpSteps += n;
    mFrozenClumpSteps += mFrozenCount;
    const std::vector<BodyZone> zones = BodyZones(walls, mSettings.margin);
    const Domain::Image image = domain.MakeImage();
    const bool periodic = domain.AnyPeriodic();
    const Real vr = mSettings.restSpeed;
    const std::uint32_t need = mRestSteps;
    // Weight per unit mass: |g|, or 9.81 m/s^2 without gravity (a scale for the force rule).
    const Real g = gravity.norm() > 0 ? gravity.norm() : 9.81;
    const Real rest2 = mSettings.restForce * mSettings.restForce * g * g;
    std::size_t frozen = 0;
#pragma omp parallel for schedule(static) reduction(+ : frozen) if (n >= kParallelMin)
    for (std::size_t c = 0; c < n; ++c)
    {
        // Net acceleration (m/s^2) the contacts, gravity and external force give the clump.
        const Real a2 = ((p.force[c] + p.externalForce[c]) * p.invMass[c] + gravity).squaredNorm();
        if (mFrozen[c])
        {
            if (a2 > 4.0 * rest2) mWake[c] = 1;
            continue;
        }
        // The fastest point of the clump moves at most |v| + |w| (|arm| + r).
        const Real w = p.angularVelocity[c].norm();
        Real reach = 0;
        const std::uint32_t s0 = p.firstSphere[c], s1 = s0 + p.sphereCount[c];
        for (std::uint32_t s = s0; s < s1; ++s)
            reach = std::max(reach, p.sphereKinematics[s].arm.norm() + p.sphereRadius[s]);
        const bool still = p.velocity[c].norm() + w * reach < vr && a2 < rest2;
        if (!still || NearBody(p, c, zones, image, periodic))
        {
            mRestCount[c] = 0;
            continue;
        }
        if (++mRestCount[c] < need) continue;
        // At rest: its velocities become zero, and the contact records its partners read say so.
        mFrozen[c] = 1;
        mWake[c] = 0;
        p.velocity[c].setZero();
        p.angularMomentum[c].setZero();
        p.angularVelocity[c].setZero();
        p.contactVelocity[c].setZero();
        p.contactAngularVelocity[c].setZero();
        for (std::uint32_t s = s0; s < s1; ++s)
        {
            SphereKinematics& k = p.sphereKinematics[s];
            k.v.setZero();
            k.w.setZero();
            k.vm.setZero();
            k.wm.setZero();
        }
        SetSpheres(p, c, 1);
        ++frozen;
    }
    mFrozenCount += frozen;
}

ActiveRegion::State ActiveRegion::Save() const
{
    State s;
    if (!Enabled()) return s;
    s.frozen = mFrozen;
    s.wake = mWake;
    s.restCount = mRestCount;
    s.frozenClumpSteps = mFrozenClumpSteps;
    s.clumpSteps = mClumpSteps;
    return s;
}

void ActiveRegion::Restore(const State& s, ParticleStore& p)
{
    const std::size_t n = p.ClumpCount();
    Resize(n, p.SphereCount());
    WakeAll();
    mFrozenClumpSteps = s.frozenClumpSteps;
    mClumpSteps = s.clumpSteps;
    if (!Enabled() || s.frozen.empty()) return; // a frozen clump is at rest: a valid awake state
    Require(s.frozen.size() == n && s.wake.size() == n && s.restCount.size() == n,
            "checkpoint: active-region flags for ", s.frozen.size(), " clumps, this world has ", n);
    mFrozen = s.frozen;
    mWake = s.wake;
    mRestCount = s.restCount;
    for (std::size_t c = 0; c < n; ++c)
    {
        Require(mFrozen[c] <= 1 && mWake[c] <= 1, "checkpoint: active-region flag of clump ", c,
                " is neither 0 nor 1");
        SetSpheres(p, c, mFrozen[c]);
        mFrozenCount += mFrozen[c];
        if (!mFrozen[c]) continue;
        // The drift velocities are not checkpointed (every awake clump's are set by its next
        // drift); a frozen clump's stay zero.
        for (std::uint32_t k = p.firstSphere[c]; k < p.firstSphere[c] + p.sphereCount[c]; ++k)
        {
            p.sphereKinematics[k].vm.setZero();
            p.sphereKinematics[k].wm.setZero();
        }
    }
}

} // namespace grit
