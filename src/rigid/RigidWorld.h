// The rigid-body side of grit: a Bullet dynamics world that grit steps, its bodies and the wheel rig.
// Bullet (single precision here) is used only in src/rigid; the rest of grit sees handles and Eigen.
#pragma once

#include "core/TriangleMesh.h"
#include "core/Types.h"

#include <memory>
#include <vector>

namespace grit
{

/// Handle of a body in a RigidWorld.
using RigidBodyId = std::uint32_t;

/// How a body moves.
enum class BodyMotion
{
    Dynamic,   ///< integrated by Bullet under gravity, joints and external wrenches
    Kinematic, ///< moved by grit (SetKinematicState); pushes dynamic bodies through joints
    Static     ///< never moves
};

/// A body's shape for Bullet's own rigid contacts (against the ground and other shaped bodies).
/// Bodies without one (the default) feel no Bullet contacts: only joints and external wrenches.
struct CollisionShape
{
    enum class Type
    {
        None,
        Box,      ///< half extents, m
        Sphere,   ///< radius, m
        Cylinder, ///< radius and half width along the body's y axis, m (a wheel)
        Convex    ///< the convex hull of a mesh's vertices (body frame), m
    };
    Type type = Type::None;
    Vec3 halfExtents = Vec3::Zero();
    Real radius = 0, halfWidth = 0;
    TriangleMesh mesh;
    Real friction = 0.8;    ///< Coulomb coefficient against other Bullet shapes
    Real restitution = 0.0; ///< Bullet's restitution
};

struct RigidBodyDesc
{
    BodyMotion motion = BodyMotion::Dynamic;
    Real mass = 0;                       ///< kg (dynamic bodies)
    Vec3 inertia = Vec3::Zero();         ///< principal moments about the COM in body axes, kg m^2
    Vec3 position = Vec3::Zero();        ///< COM, m
    Quat orientation = Quat::Identity(); ///< body -> world
    Vec3 velocity = Vec3::Zero();        ///< m/s
    Vec3 angularVelocity = Vec3::Zero(); ///< rad/s, world
    CollisionShape shape;                ///< none: no Bullet contacts
};

/// A joint between two bodies, placed at `anchor` (m, world) with `axis` (world unit vector) at the
/// moment it is added. Revolute: rotation about the axis is free (optionally motor-driven);
/// prismatic: translation along the axis is free (optionally on a spring-damper); fixed: nothing
/// is free. Every other relative motion is locked.
struct JointDesc
{
    enum class Type
    {
        Revolute,
        Prismatic,
        Fixed
    };
    Type type = Type::Revolute;
    RigidBodyId a = 0, b = 0;
    Vec3 anchor = Vec3::Zero(), axis = Vec3::UnitY();
    bool motor = false;      ///< revolute: a velocity motor
    Real motorSpeed = 0;     ///< rad/s of b relative to a, right-handed about the axis
    Real maxMotorTorque = 0; ///< N m
    Real stiffness = 0;      ///< prismatic: N/m (0: no spring), rest length at the position it was added
    Real damping = 0;        ///< prismatic: N s/m
};

/// Bullet world with no collision shapes between grit's bodies unless asked: soil forces enter only
/// as external wrenches (SetExternalWrench), never through Bullet's contact solver.
class RigidWorld
{
public:
    /// gravity in m/s^2. `origin` (m, world) is the point Bullet's coordinates are measured from:
    /// Bullet here is single precision (24-bit mantissa), so a body 0.5 m from it has its position
    /// rounded to 6e-8 m and a step's displacement below half of that is lost (at dt = 2e-5 s, any
    /// speed under 1.4 mm/s). Put it near the bodies whose small motions matter (a wheel's axle).
    /// Everything grit passes in or reads back stays in world coordinates.
    explicit RigidWorld(const Vec3& gravity, const Vec3& origin = Vec3::Zero());
    ~RigidWorld();
    RigidWorld(const RigidWorld&) = delete;
    RigidWorld& operator=(const RigidWorld&) = delete;

    RigidBodyId AddBody(const RigidBodyDesc& desc);
    /// Force (N) through the COM and torque (N m, world) applied during the next Step only.
    void SetExternalWrench(RigidBodyId b, const Vec3& force, const Vec3& torque);
    /// Adds to the wrench set for the next Step (several sources on one body).
    void AddExternalWrench(RigidBodyId b, const Vec3& force, const Vec3& torque);
    /// World direction of a joint's axis now (unit).
    Vec3 JointAxis(std::size_t joint) const;
    /// Places a kinematic body (position m, orientation, velocities m/s and rad/s) for the next Step.
    void SetKinematicState(RigidBodyId b, const Vec3& x, const Quat& q, const Vec3& v, const Vec3& w);
    /// Advances by dt (s) in one Bullet substep.
    void Step(Real dt);

    Vec3 Position(RigidBodyId b) const;
    Quat Orientation(RigidBodyId b) const;
    Vec3 Velocity(RigidBodyId b) const;
    Vec3 AngularVelocity(RigidBodyId b) const;
    Real Mass(RigidBodyId b) const;
    std::size_t BodyCount() const;
    /// The point Bullet's coordinates are measured from (m, world).
    const Vec3& Origin() const { return mOrigin; }

    /// A static triangle mesh (the rigid ground: a plane, a ramp, a step) that shaped bodies touch
    /// through Bullet's contacts, with Coulomb coefficient `friction`. Returns its body handle.
    RigidBodyId AddStaticMesh(const TriangleMesh& mesh, Real friction);
    /// Adds a joint (see JointDesc); returns its index.
    std::size_t AddJoint(const JointDesc& desc);
    /// Revolute joints: motor target speed (rad/s, b relative to a about the axis) and torque limit
    /// (N m); maxTorque 0 turns the motor off.
    void SetJointMotor(std::size_t joint, Real speed, Real maxTorque);
    /// Revolute: the torque (N m) the joint applied to b about its axis in the last Step.
    Real JointTorque(std::size_t joint) const;
    /// Force (N, world) the joint applied to b in the last Step.
    Vec3 JointForce(std::size_t joint) const;
    /// Prismatic: displacement of b along the axis from where it was added, m.
    Real JointTranslation(std::size_t joint) const;
    /// Sum of the contact forces (N, world) Bullet's contacts applied to body b in the last Step.
    Vec3 ContactForce(RigidBodyId b) const;

    /// Joins `wheel` to `carriage` by a vertical slider (z free, or driven when `drivenSlider`) and a
    /// revolute joint about the carriage's y axis driven at `omega` (rad/s) by a motor of at most
    /// `maxTorque` (N m). All other relative motion is locked. Returns the joint index.
    std::size_t AddWheelJoint(RigidBodyId carriage, RigidBodyId wheel, Real omega, Real maxTorque);
    /// Sets the wheel joint's motor speed (rad/s).
    void SetWheelSpeed(std::size_t joint, Real omega);
    /// Drives the slider: target relative z velocity (m/s, negative lowers the wheel) with at most
    /// `maxForce` (N); maxForce = 0 frees it again.
    void SetSliderDrive(std::size_t joint, Real velocity, Real maxForce);
    /// Torque (N m) the joint applied to the wheel about the axle in the last Step (the motor's).
    Real MotorTorque(std::size_t joint) const;

    /// Every number Bullet carries between steps for the bodies (transforms, interpolation state,
    /// velocities) and the pending wrenches, for checkpoints: LoadState(SaveState()) continues bitwise.
    std::vector<Real> SaveState() const;
    /// Restores what SaveState returned, into a world built the same way.
    void LoadState(const std::vector<Real>& state);

private:
    struct Impl;
    Vec3 mOrigin;
    std::unique_ptr<Impl> mImpl;
};

} // namespace grit
