// What the coupled step needs of a rigid-body engine, and nothing more: read a body's pose and
// velocity, hold a wrench on it over the next rigid step, advance. Bullet's RigidWorld is one
// implementation (BulletBodies); a host program's own bodies are another (src/api/Soil.cpp).
#pragma once

#include "core/Types.h"

#include <cstdint>

namespace grit
{

/// Orientation `q` turned for `t` s at the constant angular velocity `w` (rad/s, world): a rigid
/// body's rotation over a step at its present rate (unchanged where w t is 0).
inline Quat TurnedAt(const Quat& q, const Vec3& w, Real t)
{
    const Real angle = w.norm() * t;
    return angle > 0 ? Quat(Eigen::AngleAxis<Real>(angle, w.normalized())) * q : q;
}

/// Index of a body in a RigidBodies implementation (RigidWorld's body index for Bullet).
using RigidBodyId = std::uint32_t;

class RigidBodies
{
public:
    virtual ~RigidBodies() = default;
    /// The body's reference point (its centre of mass for Bullet), m; orientation body -> world.
    virtual Vec3 Position(RigidBodyId b) const = 0;
    virtual Quat Orientation(RigidBodyId b) const = 0;
    /// Velocity of the reference point (m/s) and angular velocity (rad/s, world frame).
    virtual Vec3 Velocity(RigidBodyId b) const = 0;
    virtual Vec3 AngularVelocity(RigidBodyId b) const = 0;
    /// The soil's force (N) and torque about the reference point (N m), held over the next Advance.
    virtual void SetExternalWrench(RigidBodyId b, const Vec3& force, const Vec3& torque) = 0;
    /// Advances every body by dt s.
    virtual void Advance(Real dt) = 0;
};

} // namespace grit
