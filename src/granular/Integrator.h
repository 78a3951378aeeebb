// Time integration of clumps: a second-order kick-drift-kick (velocity Verlet) scheme.
//
// Translation: v(n+1/2) = v(n) + dt/2 a(n); x(n+1) = x(n) + dt v(n+1/2); v(n+1) = v(n+1/2) + dt/2 a(n+1).
// Rotation: the world angular momentum L is kicked like v; the drift rotates the body as a free rigid
// body over dt by the symmetric splitting of Dullweber, Leimkuhler & McLachlan (J. Chem. Phys. 107,
// 1997): exact rotations about body axes x (dt/2), y (dt/2), z (dt), y (dt/2), x (dt/2). It keeps
// |L| and L exactly in free flight and is time-reversible (second order). Spheres rotate in one step.
// Velocity-dependent forces (damping, tangential spring increments) at step n+1 see the predicted
// velocity v* = v(n+1/2) + dt/2 a(n), which differs from v(n+1) by O(dt^2) instead of the O(dt) of
// v(n+1/2) alone; this keeps strongly damped contacts (e = 0.1) on their nominal restitution.
#pragma once

#include "core/Types.h"
#include "granular/ParticleStore.h"

namespace grit
{

/// v += h (F + F_ext)/m + h g ; L += h T ; then rolling friction (Eq. 11) removes at most h M_r of
/// angular momentum along the particle's own angular velocity, never reversing it. h in s, g in m/s^2.
void Kick(ParticleStore& p, const Vec3& gravity, Real h);

/// x += dt v ; orientation advanced as a free rigid body with the current L (dt in s).
void Drift(ParticleStore& p, Real dt);

/// Fills contactVelocity and contactAngularVelocity: the half-step values advanced by h times the last
/// accelerations (h in s, gravity in m/s^2), rolling friction included.
void PredictContactVelocities(ParticleStore& p, const Vec3& gravity, Real h);

/// Recomputes angularVelocity from angularMomentum and orientation for every clump.
void UpdateAngularVelocities(ParticleStore& p);

/// Rotates body orientation q by one free-rigid-body step dt with body-frame principal inertia I
/// (kg m^2) and world angular momentum L (kg m^2/s). Exposed for tests.
Quat FreeRotation(const Quat& q, const Vec3& L, const Vec3& I, Real dt);

} // namespace grit
