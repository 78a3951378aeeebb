// SoA store of clumps (rigid multi-sphere particles) and the spheres they own.
#pragma once

#include "core/Types.h"
#include "granular/ClumpTemplate.h"

#include <vector>

namespace grit
{

/// What the contact loops read of one sphere, packed so a pair touches two records only. Filled
/// each step from the owner's state (position after the drift, predicted contact velocities, and the
/// mid-step velocities the drift moved it with, which advance the tangential springs).
struct SphereKinematics
{
    Vec3 x = Vec3::Zero();   ///< world centre, m
    Real r = 0;              ///< radius, m
    Vec3 arm = Vec3::Zero(); ///< centre minus owner's COM, world frame, m
    Real invMass = 0;        ///< owner's 1/mass, 1/kg
    Vec3 v = Vec3::Zero();   ///< contact velocity of the sphere centre, v + w x arm, m/s
    Vec3 w = Vec3::Zero();   ///< owner's contact angular velocity, rad/s
    MaterialId material = 0;
    std::uint32_t owner = 0;
    bool centred = true;    ///< arm is zero (a lone sphere at its clump's COM)
    Vec3 vm = Vec3::Zero(); ///< the centre's displacement over the last drift / dt, m/s
    Vec3 wm = Vec3::Zero(); ///< owner's angular velocity over the last drift (mid-step), rad/s
};

/// Hot per-clump arrays (state and accumulators) apart from cold bookkeeping, and per-sphere arrays.
/// Clump c owns spheres [firstSphere[c], firstSphere[c] + sphereCount[c]). The body frame of a clump
/// is its template's principal frame, so inertia is diagonal there.
struct ParticleStore
{
    // --- hot clump state ---
    std::vector<Vec3> position;               ///< COM position, m
    std::vector<Quat> orientation;            ///< body -> world rotation
    std::vector<Vec3> velocity;               ///< COM velocity, m/s
    std::vector<Vec3> angularMomentum;        ///< about the COM, world frame, kg m^2/s
    std::vector<Vec3> angularVelocity;        ///< world frame, rad/s (derived from angularMomentum)
    std::vector<Vec3> contactVelocity;        ///< velocity the contact laws see (predicted to step end), m/s
    std::vector<Vec3> contactAngularVelocity; ///< angular velocity the contact laws see, rad/s
    std::vector<Vec3> force;                  ///< total contact force, N (gravity added in the integrator)
    std::vector<Vec3> torque;        ///< contact torque about the COM, N m (without rolling friction)
    std::vector<Real> rollingMoment; ///< sum of |rolling-friction torque| magnitudes, N m (Eq. 11)
    std::vector<Vec3> externalForce; ///< user-applied constant force, N (zero unless set)
    std::vector<Real> invMass;       ///< 1/kg
    std::vector<Vec3> invInertia;    ///< principal 1/(kg m^2), body frame
    // --- cold clump bookkeeping ---
    std::vector<Real> mass;    ///< kg
    std::vector<Vec3> inertia; ///< principal moments, kg m^2
    std::vector<Real> scale;   ///< size scale factor applied to the template
    std::vector<TemplateId> templateId;
    std::vector<MaterialId> material;
    std::vector<std::uint32_t> firstSphere;
    std::vector<std::uint32_t> sphereCount;
    std::vector<std::uint8_t> centred; ///< 1: one sphere at the COM (no rotation needed for it)
    std::vector<std::uint8_t> simple;  ///< 1: centred and isotropic (the integrator's fast path)
    /// Body axis (0, 1, 2) about which the clump is rotationally symmetric (the other two principal
    /// moments equal, as for a chain of spheres), or -1: such clumps turn by the exact free-body
    /// solution instead of the splitting.
    std::vector<std::int8_t> symmetryAxis;
    std::vector<std::uint64_t> id; ///< stable user-visible id

    // --- spheres ---
    std::vector<Vec3> spherePosition;               ///< world centre, m (from the owner's pose)
    std::vector<Vec3> sphereOffset;                 ///< centre in the owner's body frame, scaled, m
    std::vector<Real> sphereRadius;                 ///< scaled radius, m
    std::vector<std::uint32_t> sphereOwner;         ///< owning clump index
    std::vector<std::uint32_t> sphereSlot;          ///< index of the sphere in its template
    std::vector<SphereKinematics> sphereKinematics; ///< contact-loop view of each sphere (derived)

    std::size_t ClumpCount() const { return position.size(); }
    std::size_t SphereCount() const { return spherePosition.size(); }

    /// Appends a clump of template `tpl` (id `tid`) at COM position `x` (m) with body orientation `q`,
    /// scale `s`, material `mat` of density `rho` (kg/m^3), velocity `v` (m/s) and angular velocity
    /// `w` (rad/s, world). Returns the clump index.
    std::uint32_t AddClump(const ClumpTemplate& tpl, TemplateId tid, const Vec3& x, const Quat& q, Real s,
                           MaterialId mat, Real rho, const Vec3& v, const Vec3& w);

    /// Index of the first clump whose position, orientation, velocity or angular momentum is not
    /// finite (NaN or infinite), or whose kinetic energy overflows, or ClumpCount() when none is.
    std::size_t FirstNonFinite() const;

    /// Recomputes every sphere's world position and kinematics record from its owner's state.
    void UpdateSpherePositions();
    /// Same for the spheres of clump c; returns the largest squared distance (m^2) of those spheres
    /// from `reference` (or 0 if it is empty).
    Real UpdateClumpSpheres(std::size_t c, const std::vector<Vec3>& reference);
    /// The same with the clump's rotation matrix R (body to world) already at hand.
    Real UpdateClumpSpheres(std::size_t c, const std::vector<Vec3>& reference, const Mat3& R);
    /// UpdateClumpSpheres after a drift of `dt` (s) with COM velocity velocity[c] and mid-step angular
    /// velocity `wMid` (rad/s, world): also sets each record's vm to the centre's exact displacement
    /// over the drift / dt (from the arm before and after it) and wm to wMid.
    Real DriftClumpSpheres(std::size_t c, const std::vector<Vec3>& reference, const Mat3& R, const Vec3& wMid,
                           Real dt);

private:
    Real RefreshSpheres(std::size_t c, const std::vector<Vec3>& reference, const Mat3& R, const Vec3* wMid,
                        Real invDt);
};

/// True when principal moments I (kg m^2) are exactly equal (a sphere, or a clump made so).
inline bool Isotropic(const Vec3& I)
{
    return I[0] == I[1] && I[1] == I[2];
}

/// Which body axis (0, 1, 2) principal moments I (kg m^2) are symmetric about (the other two exactly
/// equal), or -1. An isotropic I gives 0: test for isotropy first where it matters.
inline int SymmetryAxis(const Vec3& I)
{
    if (I[1] == I[2]) return 0;
    if (I[0] == I[2]) return 1;
    if (I[0] == I[1]) return 2;
    return -1;
}

} // namespace grit
