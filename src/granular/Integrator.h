// Time integration of clumps: a second-order kick-drift-kick (velocity Verlet) scheme.
//
// Translation: v(n+1/2) = v(n) + dt/2 a(n); x(n+1) = x(n) + dt v(n+1/2); v(n+1) = v(n+1/2) + dt/2 a(n+1).
// Rotation: the world angular momentum L is kicked like v; the drift rotates the body as a free rigid
// body over dt by the symmetric splitting of Dullweber, Leimkuhler & McLachlan (J. Chem. Phys. 107,
// 1997): exact rotations about body axes x (dt/2), y (dt/2), z (dt), y (dt/2), x (dt/2). It keeps
// L exactly in free flight and is time-reversible (second order). Spheres rotate in one exact step,
// and clumps symmetric about a body axis (sphere chains) by the exact free-body solution.
// The dampers at step n+1 see the predicted velocity v* = v(n+1/2) + dt/2 a(n), which differs from
// v(n+1) by O(dt^2) instead of the O(dt) of v(n+1/2) alone; this keeps strongly damped contacts
// (e = 0.1) on their nominal restitution. The tangential springs advance with the velocities the drift
// moved the spheres with (v(n+1/2) and the chord of each sphere's arm), so a spring and the positions
// move together: the sticking oscillation is integrated like the normal one, to second order without
// numerical damping (with v* it would lose amplitude at a damping ratio of about omega_t dt / 4).
// The per-clump work of a step is fused into two passes (BeginStep, EndStep) to read memory once.
#pragma once

#include "core/Types.h"
#include "granular/ParticleStore.h"

#include <vector>

namespace grit
{

/// First half of a step for every clump: kick dt/2 with the last forces, drift dt, predict the
/// contact velocities, and refresh sphere positions and kinematics. Returns the largest squared
/// sphere displacement from `reference` (m^2). h = dt/2 (s), gravity in m/s^2. Clumps with
/// frozen[c] = 1 (ActiveRegion; null: none) are left as they are.
Real BeginStep(ParticleStore& p, const Vec3& gravity, Real h, Real dt, const std::vector<Vec3>& reference,
               const std::uint8_t* frozen = nullptr);

/// Second half: kick dt/2 with the new forces and update angular velocities (frozen clumps skipped).
void EndStep(ParticleStore& p, const Vec3& gravity, Real h, const std::uint8_t* frozen = nullptr);

/// Sets contact velocities to the current velocities (before the first force evaluation).
void ResetContactVelocities(ParticleStore& p);

/// World angular momentum L + h T after a kick of h (s), with rolling friction (Eq. 11) removing at
/// most h M_r of momentum along the particle's own angular velocity, never reversing it.
Vec3 KickedMomentum(const ParticleStore& p, std::size_t c, const Vec3& L, Real h, const Quat& q);

/// Angular velocity (rad/s, world) of clump c with orientation q for world angular momentum L.
Vec3 AngularVelocity(const ParticleStore& p, std::size_t c, const Vec3& L, const Quat& q);

/// Rotates body orientation q by one free-rigid-body step dt with body-frame principal inertia I
/// (kg m^2) and world angular momentum L (kg m^2/s).
Quat FreeRotation(const Quat& q, const Vec3& L, const Vec3& I, Real dt);

} // namespace grit
