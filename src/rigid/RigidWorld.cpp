#include "rigid/RigidWorld.h"

#include "core/Error.h"

#include <btBulletDynamicsCommon.h>
#include <cmath>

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

    btRigidBody& Body(BodyHandle b)
    {
        Require(b < bodies.size(), "rigid world: unknown body handle ", b);
        return *bodies[b];
    }
    const btRigidBody& Body(BodyHandle b) const
    {
        Require(b < bodies.size(), "rigid world: unknown body handle ", b);
        return *bodies[b];
    }
};

RigidWorld::RigidWorld(const Vec3& gravity) : mImpl(std::make_unique<Impl>())
{
    Require(gravity.allFinite(), "rigid world: gravity must be finite (m/s^2)");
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

BodyHandle RigidWorld::AddBody(const RigidBodyDesc& d)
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
    t.setOrigin(ToBt(d.position));
    t.setRotation(ToBt(d.orientation.normalized()));
    auto state = std::make_unique<btDefaultMotionState>(t);
    btRigidBody::btRigidBodyConstructionInfo info(dynamic ? btScalar(d.mass) : 0, state.get(),
                                                  &mImpl->emptyShape,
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
    // No Bullet contacts for grit bodies: soil forces are external wrenches.
    body->setCollisionFlags(body->getCollisionFlags() | btCollisionObject::CF_NO_CONTACT_RESPONSE);
    mImpl->world.addRigidBody(body.get());
    mImpl->states.push_back(std::move(state));
    mImpl->bodies.push_back(std::move(body));
    mImpl->force.push_back(Vec3::Zero());
    mImpl->torque.push_back(Vec3::Zero());
    return BodyHandle(mImpl->bodies.size() - 1);
}

void RigidWorld::SetExternalWrench(BodyHandle b, const Vec3& f, const Vec3& t)
{
    mImpl->Body(b);
    Require(f.allFinite() && t.allFinite(), "rigid body ", b, ": external wrench must be finite");
    mImpl->force[b] = f;
    mImpl->torque[b] = t;
}

void RigidWorld::SetKinematicState(BodyHandle b, const Vec3& x, const Quat& q, const Vec3& v, const Vec3& w)
{
    btRigidBody& body = mImpl->Body(b);
    Require(body.isKinematicObject(), "rigid body ", b, ": SetKinematicState needs a kinematic body");
    btTransform t;
    t.setOrigin(ToBt(x));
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
}

Vec3 RigidWorld::Position(BodyHandle b) const
{
    return FromBt(mImpl->Body(b).getCenterOfMassPosition());
}
Quat RigidWorld::Orientation(BodyHandle b) const
{
    return FromBt(mImpl->Body(b).getOrientation());
}
Vec3 RigidWorld::Velocity(BodyHandle b) const
{
    return FromBt(mImpl->Body(b).getLinearVelocity());
}
Vec3 RigidWorld::AngularVelocity(BodyHandle b) const
{
    return FromBt(mImpl->Body(b).getAngularVelocity());
}
Real RigidWorld::Mass(BodyHandle b) const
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
    const Real* in = state.data();
    for (std::size_t b = 0; b < mImpl->bodies.size(); ++b)
    {
        btRigidBody& body = *mImpl->bodies[b];
        body.setWorldTransform(GetTransform(in));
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

std::size_t RigidWorld::AddWheelJoint(BodyHandle carriage, BodyHandle wheel, Real omega, Real maxTorque)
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
    auto fbk = std::make_unique<btJointFeedback>();
    j->setJointFeedback(fbk.get());
    j->enableFeedback(true);
    mImpl->world.addConstraint(j.get(), true);
    mImpl->joints.push_back(std::move(j));
    mImpl->feedback.push_back(std::move(fbk));
    return mImpl->joints.size() - 1;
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

Real RigidWorld::MotorTorque(std::size_t joint) const
{
    Require(joint < mImpl->joints.size(), "rigid world: unknown joint ", joint);
    // The joint's torque on the wheel about the carriage's y axis: the motor is the only constraint
    // acting about that axis.
    const btVector3 axis = mImpl->joints[joint]->getRigidBodyA().getWorldTransform().getBasis() *
                           mImpl->joints[joint]->getFrameOffsetA().getBasis().getColumn(1);
    return Real(mImpl->feedback[joint]->m_appliedTorqueBodyB.dot(axis));
}

} // namespace grit
