// The active region: soil at rest far from every body is frozen, so a wheel crossing a long bin
// pays for the soil near it only (docs/decisions/0002-active-region.md).
//
// A clump freezes when, for `restTime` in a row, it lay farther than `margin` from the
// bounding sphere of every body wall (Wall::Bounds), no point of it moved faster than `restSpeed`,
// and its net force (contacts, gravity, external) stayed below `restForce` of its weight. Freezing
// sets its velocities to zero; from then on it is not integrated, and a pair of two frozen spheres
// is not evaluated: both are still, so its force, history and shares stay exactly what they were.
// A frozen clump wakes before the forces of a step where a body's sphere plus the margin reaches
// one of its spheres, or after a step where its net force rose above 2 x `restForce` of its weight
// (moving soil pressed on it) or one of its contacts touched a particle moving against it faster
// than `restSpeed`. A woken clump starts from rest at the step's forces (its first half-kick is the
// step's second one).
#pragma once

#include "core/Types.h"
#include "granular/Domain.h"
#include "granular/ParticleStore.h"

#include <memory>
#include <vector>

namespace grit
{

class Wall;

struct ActiveRegionSettings
{
    bool enabled = false;
    Real margin = 0.1;     ///< m beyond a body's bounding sphere inside which soil stays awake
    Real restSpeed = 2e-3; ///< m/s: a point of a clump slower than this is at rest
    Real restForce = 0.05; ///< net force / weight below which a still clump is at rest
    Real restTime = 0.02;  ///< s at rest, away from bodies, before a clump freezes
};

class ActiveRegion
{
public:
    /// Takes the settings for a step of `dt` (s): a clump freezes after ceil(restTime / dt) steps.
    void Configure(const ActiveRegionSettings& s, Real dt);
    const ActiveRegionSettings& Settings() const { return mSettings; }
    bool Enabled() const { return mSettings.enabled; }

    /// Sizes the flags for `clumps` and `spheres`; new clumps start awake.
    void Resize(std::size_t clumps, std::size_t spheres);
    /// Wakes every clump (the caller changed the particle state).
    void WakeAll();
    /// Before a step's forces: wakes clumps marked by the last forces and those a body reaches.
    void Wake(const ParticleStore& p, const std::vector<std::unique_ptr<Wall>>& walls, const Domain& domain);
    /// After a step (forces and velocities of its end): marks frozen clumps whose net force grew for
    /// waking, counts rest steps and freezes clumps at rest away from the bodies. Gravity in m/s^2.
    void Freeze(ParticleStore& p, const std::vector<std::unique_ptr<Wall>>& walls, const Domain& domain,
                const Vec3& gravity);
    /// Marks frozen clump c to wake before the next step's forces (safe from several threads).
    void MarkWake(std::uint32_t c) { __atomic_store_n(&mWake[c], std::uint8_t(1), __ATOMIC_RELAXED); }

    /// Per clump / per sphere: 1 frozen. Null when the region is off (nothing is ever frozen).
    const std::uint8_t* ClumpFrozen() const { return Enabled() ? mFrozen.data() : nullptr; }
    const std::uint8_t* SphereFrozen() const { return Enabled() ? mSphereFrozen.data() : nullptr; }
    std::size_t FrozenCount() const { return mFrozenCount; }
    /// Clump-steps skipped so far (frozen clumps summed over the steps taken).
    std::uint64_t FrozenClumpSteps() const { return mFrozenClumpSteps; }
    std::uint64_t ClumpSteps() const { return mClumpSteps; }

    /// What a checkpoint keeps: per clump frozen flag, steps at rest and pending wake.
    struct State
    {
        std::vector<std::uint8_t> frozen, wake;
        std::vector<std::uint32_t> restCount;
        std::uint64_t frozenClumpSteps = 0, clumpSteps = 0;
    };
    State Save() const;
    /// Restores a saved state (empty vectors: every clump awake) for a store `p` of that size, whose
    /// frozen clumps' contact records get the zero drift velocities freezing gave them.
    void Restore(const State& s, ParticleStore& p);

private:
    void SetSpheres(const ParticleStore& p, std::size_t c, std::uint8_t frozen);

    ActiveRegionSettings mSettings;
    std::uint32_t mRestSteps = 1;
    std::vector<std::uint8_t> mFrozen, mWake, mSphereFrozen;
    std::vector<std::uint32_t> mRestCount;
    std::size_t mFrozenCount = 0;
    std::uint64_t mFrozenClumpSteps = 0, mClumpSteps = 0;
};

} // namespace grit
