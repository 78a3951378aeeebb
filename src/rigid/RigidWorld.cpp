#include "rigid/RigidWorld.h"

#include "core/Error.h"

#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <limits>

namespace grit
{

namespace
{
btVector3 ToBt(const Vec3& v)
{
    return btVector3(btScalar(v.x()), btScalar(v.y()), btScalar(v.z()));
}
Vec3 FromBt(const btVector3& v)
{
    return Vec3(v.x(), v.y(), v.z());
}
btQuaternion ToBt(const Quat& q)
{
    return btQuaternion(btScalar(q.x()), btScalar(q.y()), btScalar(q.z()), btScalar(q.w()));
}
Quat FromBt(const btQuaternion& q)
{
    return Quat(q.w(), q.x(), q.y(), q.z());
}
} // namespace

struct RigidWorld::Impl
{
    btDefaultCollisionConfiguration config;
    btCollisionDispatcher dispatcher{&config};
    btDbvtBroadphase broadphase;
    btSequentialImpulseConstraintSolver solver;
    btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
    // Bodies carry an empty compound shape: Bullet needs a shape, and grit wants no Bullet contacts.
    btEmptyShape emptyShape;
    std::vector<std::unique_ptr<btDefaultMotionState>> states;
    std::vector<std::unique_ptr<btRigidBody>> bodies;
    std::vector<std::unique_ptr<btGeneric6DofSpring2Constraint>> joints;
    std::vector<std::unique_ptr<btJointFeedback>> feedback;
    std::vector<Vec3> force, torque;
    // Bullet shapes of bodies that take part in Bullet contacts, and meshes they refer to.
    std::vector<std::unique_ptr<btCollisionShape>> shapes;
    std::vector<std::unique_ptr<btTriangleMesh>> triangleMeshes;
    std::vector<JointDesc::Type> jointTypes;
    Real lastDt = 0;

    btRigidBody& Body(RigidBodyId b)
    {
        Require(b < bodies.size(), "rigid world: unknown body handle ", b);
        return *bodies[b];
    }
    // Adds a joint to the world with feedback on (its reaction is read after each step).
    std::size_t Add(std::unique_ptr<btGeneric6DofSpring2Constraint> j, JointDesc::Type type)
    {
        auto fbk = std::make_unique<btJointFeedback>();
        j->setJointFeedback(fbk.get());
        j->enableFeedback(true);
        world.addConstraint(j.get(), true);
        joints.push_back(std::move(j));
        feedback.push_back(std::move(fbk));
        jointTypes.push_back(type);
        return joints.size() - 1;
    }
    const btRigidBody& Body(RigidBodyId b) const
    {
        Require(b < bodies.size(), "rigid world: unknown body handle ", b);
        return *bodies[b];
    }
};

RigidWorld::RigidWorld(const Vec3& gravity, const Vec3& origin)
    : mOrigin(origin), mImpl(std::make_unique<Impl>())
{
    Require(gravity.allFinite(), "rigid world: gravity must be finite (m/s^2)");
    Require(origin.allFinite(), "rigid world: the origin must be finite (m)");
    mImpl->world.setGravity(ToBt(gravity));
    // Joint accuracy matters for the rig: more solver iterations, split impulse off.
    mImpl->world.getSolverInfo().m_numIterations = 50;
}

RigidWorld::~RigidWorld()
{
    for (auto& j : mImpl->joints)
        mImpl->world.removeConstraint(j.get());
    for (auto& b : mImpl->bodies)
        mImpl->world.removeRigidBody(b.get());
}

RigidBodyId RigidWorld::AddBody(const RigidBodyDesc& d)
{
    Require(d.position.allFinite() && d.velocity.allFinite() && d.angularVelocity.allFinite(),
            "rigid body: position and velocities must be finite");
    const bool dynamic = d.motion == BodyMotion::Dynamic;
    if (dynamic)
    {
        Require(std::isfinite(d.mass) && d.mass > 0, "rigid body: mass must be a positive number (kg), got ",
                d.mass);
        Require(d.inertia.allFinite() && (d.inertia.array() > 0).all(),
                "rigid body: inertia must be three positive numbers (kg m^2)");
    }
    btTransform t;
    t.setOrigin(ToBt(d.position - mOrigin));
    t.setRotation(ToBt(d.orientation.normalized()));
    auto state = std::make_unique<btDefaultMotionState>(t);
    btCollisionShape* shape = &mImpl->emptyShape;
    const CollisionShape& cs = d.shape;
    using ST = CollisionShape::Type;
    if (cs.type == ST::Box)
    {
        Require((cs.halfExtents.array() > 0).all(), "rigid body: box half extents must be positive (m)");
        mImpl->shapes.push_back(std::make_unique<btBoxShape>(ToBt(cs.halfExtents)));
    }
    else if (cs.type == ST::Sphere)
    {
        Require(cs.radius > 0, "rigid body: sphere radius must be positive (m)");
        mImpl->shapes.push_back(std::make_unique<btSphereShape>(btScalar(cs.radius)));
    }
    else if (cs.type == ST::Cylinder)
    {
        Require(cs.radius > 0 && cs.halfWidth > 0,
                "rigid body: cylinder radius and half width must be positive (m)");
        mImpl->shapes.push_back(std::make_unique<btCylinderShape>(
            btVector3(btScalar(cs.radius), btScalar(cs.halfWidth), btScalar(cs.radius))));
    }
    else if (cs.type == ST::Convex)
    {
        Require(cs.mesh.vertices.size() >= 4, "rigid body: a convex shape needs at least four vertices");
        auto hull = std::make_unique<btConvexHullShape>();
        for (const Vec3& v : cs.mesh.vertices)
            hull->addPoint(ToBt(v), false);
        hull->recalcLocalAabb();
        mImpl->shapes.push_back(std::move(hull));
    }
    if (cs.type != ST::None) shape = mImpl->shapes.back().get();
    btRigidBody::btRigidBodyConstructionInfo info(dynamic ? btScalar(d.mass) : 0, state.get(), shape,
                                                  dynamic ? ToBt(d.inertia) : btVector3(0, 0, 0));
    auto body = std::make_unique<btRigidBody>(info);
    body->setActivationState(DISABLE_DEACTIVATION);
    body->setDamping(0, 0);
    if (d.motion == BodyMotion::Kinematic)
        body->setCollisionFlags(body->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
    if (d.motion == BodyMotion::Static)
        body->setCollisionFlags(body->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
    body->setLinearVelocity(ToBt(d.velocity));
    body->setAngularVelocity(ToBt(d.angularVelocity));
    // Without a shape no Bullet contacts: soil forces are external wrenches.
    if (cs.type == ST::None)
        body->setCollisionFlags(body->getCollisionFlags() | btCollisionObject::CF_NO_CONTACT_RESPONSE);
    else
    {
        body->setFriction(btScalar(cs.friction));
        body->setRestitution(btScalar(cs.restitution));
    }
    mImpl->world.addRigidBody(body.get());
    mImpl->states.push_back(std::move(state));
    mImpl->bodies.push_back(std::move(body));
    mImpl->force.push_back(Vec3::Zero());
    mImpl->torque.push_back(Vec3::Zero());
    return RigidBodyId(mImpl->bodies.size() - 1);
}

void RigidWorld::SetExternalWrench(RigidBodyId b, const Vec3& f, const Vec3& t)
{
    mImpl->Body(b);
    Require(f.allFinite() && t.allFinite(), "rigid body ", b, ": external wrench must be finite");
    mImpl->force[b] = f;
    mImpl->torque[b] = t;
}

void RigidWorld::AddExternalWrench(RigidBodyId b, const Vec3& f, const Vec3& t)
{
    mImpl->Body(b);
    Require(f.allFinite() && t.allFinite(), "rigid body ", b, ": external wrench must be finite");
    mImpl->force[b] += f;
    mImpl->torque[b] += t;
}

void RigidWorld::SetKinematicState(RigidBodyId b, const Vec3& x, const Quat& q, const Vec3& v, const Vec3& w)
{
    btRigidBody& body = mImpl->Body(b);
    Require(body.isKinematicObject(), "rigid body ", b, ": SetKinematicState needs a kinematic body");
    btTransform t;
    t.setOrigin(ToBt(x - mOrigin));
    t.setRotation(ToBt(q.normalized()));
    mImpl->states[b]->setWorldTransform(t);
    body.setWorldTransform(t);
    body.setInterpolationWorldTransform(t);
    body.setLinearVelocity(ToBt(v));
    body.setAngularVelocity(ToBt(w));
}

void RigidWorld::Step(Real dt)
{
    Require(std::isfinite(dt) && dt > 0, "rigid world: time step must be positive (s)");
    for (std::size_t b = 0; b < mImpl->bodies.size(); ++b)
    {
        btRigidBody& body = *mImpl->bodies[b];
        body.clearForces();
        if (body.getInvMass() > 0)
        {
            body.applyCentralForce(ToBt(mImpl->force[b]));
            body.applyTorque(ToBt(mImpl->torque[b]));
        }
        mImpl->force[b].setZero();
        mImpl->torque[b].setZero();
    }
    // One fixed substep of exactly dt: grit and Bullet advance in lockstep.
    mImpl->world.stepSimulation(btScalar(dt), 0, btScalar(dt));
    mImpl->lastDt = dt;
}

Vec3 RigidWorld::Position(RigidBodyId b) const
{
    return FromBt(mImpl->Body(b).getCenterOfMassPosition()) + mOrigin;
}
Quat RigidWorld::Orientation(RigidBodyId b) const
{
    return FromBt(mImpl->Body(b).getOrientation());
}
Vec3 RigidWorld::Velocity(RigidBodyId b) const
{
    return FromBt(mImpl->Body(b).getLinearVelocity());
}
Vec3 RigidWorld::AngularVelocity(RigidBodyId b) const
{
    return FromBt(mImpl->Body(b).getAngularVelocity());
}
Real RigidWorld::Mass(RigidBodyId b) const
{
    const btScalar im = mImpl->Body(b).getInvMass();
    return im > 0 ? 1.0 / im : 0.0;
}
std::size_t RigidWorld::BodyCount() const
{
    return mImpl->bodies.size();
}

namespace
{
constexpr std::size_t kBodyState = 12 * 3 + 3 * 4 + 6; // three transforms, four vectors, the wrench

void PutTransform(std::vector<Real>& out, const btTransform& t)
{
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            out.push_back(Real(t.getBasis()[r][c]));
    for (int k = 0; k < 3; ++k)
        out.push_back(Real(t.getOrigin()[k]));
}
btTransform GetTransform(const Real*& in)
{
    btMatrix3x3 m;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            m[r][c] = btScalar(*in++);
    btVector3 o;
    for (int k = 0; k < 3; ++k)
        o[k] = btScalar(*in++);
    return btTransform(m, o);
}
void PutVector(std::vector<Real>& out, const btVector3& v)
{
    out.insert(out.end(), {Real(v.x()), Real(v.y()), Real(v.z())});
}
btVector3 GetVector(const Real*& in)
{
    const btVector3 v{btScalar(in[0]), btScalar(in[1]), btScalar(in[2])};
    in += 3;
    return v;
}
} // namespace

std::vector<Real> RigidWorld::SaveState() const
{
    std::vector<Real> out;
    for (std::size_t b = 0; b < mImpl->bodies.size(); ++b)
    {
        const btRigidBody& body = *mImpl->bodies[b];
        PutTransform(out, body.getWorldTransform());
        PutTransform(out, body.getInterpolationWorldTransform());
        btTransform motion;
        mImpl->states[b]->getWorldTransform(motion);
        PutTransform(out, motion);
        PutVector(out, body.getLinearVelocity());
        PutVector(out, body.getAngularVelocity());
        PutVector(out, body.getInterpolationLinearVelocity());
        PutVector(out, body.getInterpolationAngularVelocity());
        out.insert(out.end(), {mImpl->force[b].x(), mImpl->force[b].y(), mImpl->force[b].z(),
                               mImpl->torque[b].x(), mImpl->torque[b].y(), mImpl->torque[b].z()});
    }
    return out;
}

void RigidWorld::LoadState(const std::vector<Real>& state)
{
    Require(state.size() == kBodyState * mImpl->bodies.size(), "rigid world: saved state holds ",
            state.size(), " numbers, expected ", kBodyState * mImpl->bodies.size(), " (",
            mImpl->bodies.size(), " bodies)");
    // Bullet holds floats: a finite double beyond their range would become infinite inside it.
    for (std::size_t k = 0; k < state.size(); ++k)
        Require(std::isfinite(state[k]) && std::abs(state[k]) <= std::numeric_limits<float>::max(),
                "rigid world: saved state number ", k, " (", state[k],
                ") is not a finite single-precision value");
    const Real* in = state.data();
    for (std::size_t b = 0; b < mImpl->bodies.size(); ++b)
    {
        btRigidBody& body = *mImpl->bodies[b];
        body.setWorldTransform(GetTransform(in));
        // The world-frame inverse inertia follows the orientation; Bullet refreshes it only when it
        // integrates, so a restored body needs it refreshed here.
        body.updateInertiaTensor();
        body.setInterpolationWorldTransform(GetTransform(in));
        mImpl->states[b]->setWorldTransform(GetTransform(in));
        body.setLinearVelocity(GetVector(in));
        body.setAngularVelocity(GetVector(in));
        const btVector3 lv = GetVector(in), av = GetVector(in);
        body.setInterpolationLinearVelocity(lv);
        body.setInterpolationAngularVelocity(av);
        mImpl->force[b] = Vec3(in[0], in[1], in[2]);
        mImpl->torque[b] = Vec3(in[3], in[4], in[5]);
        in += 6;
    }
}

RigidBodyId RigidWorld::AddStaticMesh(const TriangleMesh& mesh, Real friction)
{
    Require(!mesh.triangles.empty(), "static mesh: no triangles");
    Require(std::isfinite(friction) && friction >= 0, "static mesh: friction must be >= 0");
    auto tm = std::make_unique<btTriangleMesh>();
    for (const auto& t : mesh.triangles)
        tm->addTriangle(ToBt(mesh.vertices[t[0]] - mOrigin), ToBt(mesh.vertices[t[1]] - mOrigin),
                        ToBt(mesh.vertices[t[2]] - mOrigin));
    auto shape = std::make_unique<btBvhTriangleMeshShape>(tm.get(), true);
    btTransform t;
    t.setIdentity();
    auto state = std::make_unique<btDefaultMotionState>(t);
    btRigidBody::btRigidBodyConstructionInfo info(0, state.get(), shape.get(), btVector3(0, 0, 0));
    auto body = std::make_unique<btRigidBody>(info);
    body->setCollisionFlags(body->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
    body->setFriction(btScalar(friction));
    mImpl->world.addRigidBody(body.get());
    mImpl->triangleMeshes.push_back(std::move(tm));
    mImpl->shapes.push_back(std::move(shape));
    mImpl->states.push_back(std::move(state));
    mImpl->bodies.push_back(std::move(body));
    mImpl->force.push_back(Vec3::Zero());
    mImpl->torque.push_back(Vec3::Zero());
    return RigidBodyId(mImpl->bodies.size() - 1);
}

std::size_t RigidWorld::AddJoint(const JointDesc& d)
{
    btRigidBody& a = mImpl->Body(d.a);
    btRigidBody& b = mImpl->Body(d.b);
    Require(d.a != d.b, "joint: both ends are body ", d.a);
    Require(d.anchor.allFinite() && d.axis.allFinite() && d.axis.norm() > 1e-12,
            "joint: anchor and a non-zero axis must be finite");
    Require(d.stiffness >= 0 && d.damping >= 0 && d.maxMotorTorque >= 0,
            "joint: stiffness, damping and motor torque must be >= 0");
    // Joint frame: its y axis along the joint axis, origin at the anchor, the same in both bodies.
    const Vec3 y = d.axis.normalized();
    const Vec3 x = (std::abs(y.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitZ()).cross(y).normalized();
    const Vec3 z = x.cross(y);
    btMatrix3x3 basis(btScalar(x.x()), btScalar(y.x()), btScalar(z.x()), btScalar(x.y()), btScalar(y.y()),
                      btScalar(z.y()), btScalar(x.z()), btScalar(y.z()), btScalar(z.z()));
    const btTransform frame(basis, ToBt(d.anchor - mOrigin));
    const btTransform fa = a.getWorldTransform().inverse() * frame,
                      fb = b.getWorldTransform().inverse() * frame;
    // Euler order X-Z-Y keeps the free rotation (y) off the middle angle, which 6dof2 confines to
    // +-pi/2 (see AddWheelJoint).
    auto j = std::make_unique<btGeneric6DofSpring2Constraint>(a, b, fa, fb, RO_XZY);
    j->setLinearLowerLimit(btVector3(0, 0, 0));
    j->setLinearUpperLimit(btVector3(0, 0, 0));
    j->setAngularLowerLimit(btVector3(0, 0, 0));
    j->setAngularUpperLimit(btVector3(0, 0, 0));
    if (d.type == JointDesc::Type::Revolute)
    {
        j->setAngularLowerLimit(btVector3(0, 1, 0)); // lower > upper: free
        j->setAngularUpperLimit(btVector3(0, -1, 0));
        if (d.motor)
        {
            j->enableMotor(4, true);
            j->setTargetVelocity(4, btScalar(-d.motorSpeed)); // Bullet's sign, as in AddWheelJoint
            j->setMaxMotorForce(4, btScalar(d.maxMotorTorque));
        }
    }
    else if (d.type == JointDesc::Type::Prismatic)
    {
        j->setLinearLowerLimit(btVector3(0, 1, 0));
        j->setLinearUpperLimit(btVector3(0, -1, 0));
        if (d.stiffness > 0)
        {
            j->enableSpring(1, true);
            j->setStiffness(1, btScalar(d.stiffness));
            j->setDamping(1, btScalar(d.damping));
            j->setEquilibriumPoint(1, 0);
        }
    }
    return mImpl->Add(std::move(j), d.type);
}

void RigidWorld::SetJointMotor(std::size_t joint, Real speed, Real maxTorque)
{
    Require(joint < mImpl->joints.size() && mImpl->jointTypes[joint] == JointDesc::Type::Revolute,
            "rigid world: joint ", joint, " is not a revolute joint");
    auto& j = *mImpl->joints[joint];
    j.enableMotor(4, maxTorque > 0);
    j.setTargetVelocity(4, btScalar(-speed));
    j.setMaxMotorForce(4, btScalar(maxTorque));
}

Real RigidWorld::JointTorque(std::size_t joint) const
{
    return MotorTorque(joint);
}

Vec3 RigidWorld::JointForce(std::size_t joint) const
{
    Require(joint < mImpl->joints.size(), "rigid world: unknown joint ", joint);
    return FromBt(mImpl->feedback[joint]->m_appliedForceBodyB);
}

Real RigidWorld::JointTranslation(std::size_t joint) const
{
    Require(joint < mImpl->joints.size(), "rigid world: unknown joint ", joint);
    auto& j = *mImpl->joints[joint];
    j.calculateTransforms();
    return Real(j.getRelativePivotPosition(1));
}

Vec3 RigidWorld::ContactForce(RigidBodyId b) const
{
    const btRigidBody& body = mImpl->Body(b);
    Vec3 f = Vec3::Zero();
    if (mImpl->lastDt <= 0) return f;
    btDispatcher* d = mImpl->world.getDispatcher();
    for (int m = 0; m < d->getNumManifolds(); ++m)
    {
        const btPersistentManifold* pm = d->getManifoldByIndexInternal(m);
        const bool isA = pm->getBody0() == &body, isB = pm->getBody1() == &body;
        if (!isA && !isB) continue;
        for (int k = 0; k < pm->getNumContacts(); ++k)
        {
            const btManifoldPoint& p = pm->getContactPoint(k);
            // The normal points from body 1 to body 0; impulses act on body 0 along it and along the
            // friction directions, and oppositely on body 1.
            const btVector3 impulse = p.m_normalWorldOnB * p.getAppliedImpulse() +
                                      p.m_lateralFrictionDir1 * p.m_appliedImpulseLateral1 +
                                      p.m_lateralFrictionDir2 * p.m_appliedImpulseLateral2;
            f += (isA ? 1.0 : -1.0) * FromBt(impulse) / mImpl->lastDt;
        }
    }
    return f;
}

std::size_t RigidWorld::AddWheelJoint(RigidBodyId carriage, RigidBodyId wheel, Real omega, Real maxTorque)
{
    btRigidBody& a = mImpl->Body(carriage);
    btRigidBody& b = mImpl->Body(wheel);
    // Joint frames at each body's origin with the world's axes at creation.
    btTransform fa = a.getWorldTransform().inverse() * b.getWorldTransform();
    btTransform fb;
    fb.setIdentity();
    // Euler order X, Z, Y: the free axle angle (y) comes last, so it may turn without limit; the
    // middle angle of a 6dof2 decomposition is confined to +-pi/2 (with X, Y, Z the joint broke as the
    // wheel passed a quarter turn). The locked x and z stay near 0, far from that limit.
    auto j = std::make_unique<btGeneric6DofSpring2Constraint>(a, b, fa, fb, RO_XZY);
    j->setLinearLowerLimit(btVector3(0, 0, 1)); // x, y locked; z lower > upper: free
    j->setLinearUpperLimit(btVector3(0, 0, -1));
    j->setAngularLowerLimit(btVector3(0, 1, 0)); // rotation about y free, x and z locked
    j->setAngularUpperLimit(btVector3(0, -1, 0));
    j->enableMotor(4, true); // index 3 + 1: rotation about y
    // Bullet's 6dof2 motor turns B relative to A the opposite way to the right-hand rule about +y.
    j->setTargetVelocity(4, btScalar(-omega));
    j->setMaxMotorForce(4, btScalar(maxTorque));
    return mImpl->Add(std::move(j), JointDesc::Type::Revolute);
}

void RigidWorld::SetWheelSpeed(std::size_t joint, Real omega)
{
    Require(joint < mImpl->joints.size(), "rigid world: unknown joint ", joint);
    mImpl->joints[joint]->setTargetVelocity(4, btScalar(-omega)); // see AddWheelJoint
}

void RigidWorld::SetSliderDrive(std::size_t joint, Real velocity, Real maxForce)
{
    Require(joint < mImpl->joints.size(), "rigid world: unknown joint ", joint);
    auto& j = *mImpl->joints[joint];
    j.enableMotor(2, maxForce > 0);
    j.setTargetVelocity(2, btScalar(-velocity)); // Bullet's sign, as for the axle motor
    j.setMaxMotorForce(2, btScalar(maxForce));
}

Vec3 RigidWorld::JointAxis(std::size_t joint) const
{
    Require(joint < mImpl->joints.size(), "rigid world: unknown joint ", joint);
    return FromBt(mImpl->joints[joint]->getRigidBodyA().getWorldTransform().getBasis() *
                  mImpl->joints[joint]->getFrameOffsetA().getBasis().getColumn(1));
}

Real RigidWorld::MotorTorque(std::size_t joint) const
{
    // The joint's torque on the wheel about the joint axis (the frame's y): the motor is the only
    // constraint acting about that axis.
    return FromBt(mImpl->feedback[joint]->m_appliedTorqueBodyB).dot(JointAxis(joint));
}

} // namespace grit
