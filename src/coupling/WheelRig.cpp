#include "coupling/WheelRig.h"

#include "core/Error.h"

#include <cmath>

namespace grit
{

WheelRig::WheelRig(GranularWorld& soil, RigidWorld& rigid, const TriangleMesh& wheelMesh, MaterialId mat,
                   const WheelRigSettings& s)
    : mSoil(soil), mRigid(rigid), mS(s)
{
    Require(s.radius > 0 && s.width > 0 && s.mass > 0, "wheel rig: radius, width and mass must be positive");
    Require(std::isfinite(s.slip) && s.slip < 1, "wheel rig: slip must be a number below 1, got ", s.slip);
    Require(s.rampTime >= 0 && s.lowerSpeed >= 0, "wheel rig: ramp time and lowering speed must be >= 0");
    Require(soil.TimeStep() > 0, "wheel rig: set the granular time step first");
    RigidBodyDesc c;
    c.motion = BodyMotion::Kinematic;
    c.position = s.start;
    mCarriage = rigid.AddBody(c);
    RigidBodyDesc w;
    w.mass = s.mass;
    // A solid cylinder about y: I_y = m r^2 / 2, I_x = I_z = m (3 r^2 + W^2) / 12.
    const Real r = s.radius, W = s.width;
    w.inertia =
        Vec3(s.mass * (3 * r * r + W * W) / 12, s.mass * r * r / 2, s.mass * (3 * r * r + W * W) / 12);
    w.position = s.start;
    mWheel = rigid.AddBody(w);
    mJoint = rigid.AddWheelJoint(mCarriage, mWheel, Ramp(0) * s.omega, s.maxMotorTorque);
    if (s.lowerSpeed > 0) rigid.SetSliderDrive(mJoint, -s.lowerSpeed, s.maxSliderForce);
    auto mesh = std::make_unique<MeshWall>(wheelMesh, mat);
    mMesh = mesh.get();
    mMesh->SetPose(s.start, Quat::Identity());
    mMesh->ResetMotion();
    mWall = soil.AddWall(std::move(mesh));
    mCarriageX = s.start.x();
}

Real WheelRig::Ramp(Real t) const
{
    return mS.rampTime > 0 ? std::min(1.0, t / mS.rampTime) : 1.0;
}

void WheelRig::SyncMesh()
{
    mMesh->SetPose(mRigid.Position(mWheel), mRigid.Orientation(mWheel), mRigid.Velocity(mWheel),
                   mRigid.AngularVelocity(mWheel));
}

void WheelRig::Step()
{
    const Real dt = mSoil.TimeStep();
    SyncMesh();
    mSoil.Step(1);
    const Vec3 centre = mRigid.Position(mWheel);
    Vec3 F, T;
    mSoil.WallWrench(mWall, centre, F, T);
    mRigid.SetExternalWrench(mWheel, F, T);

    // Carriage at v = omega r (1 - i) (Eq. 14), ramped with omega.
    mTime += dt;
    const Real ramp = Ramp(mTime);
    const Real v = ramp * mS.omega * mS.radius * (1 - mS.slip);
    mCarriageX += v * dt;
    const Vec3 carriage(mCarriageX, mS.start.y(), mS.start.z());
    mRigid.SetKinematicState(mCarriage, carriage, Quat::Identity(), Vec3(v, 0, 0), Vec3::Zero());
    mRigid.SetWheelSpeed(mJoint, ramp * mS.omega);
    // Prescribed sinkage: lower at the set speed, then hold at the set height.
    if (mS.lowerSpeed > 0 && !mHolding && centre.z() <= mS.holdHeight)
    {
        mHolding = true;
        mRigid.SetSliderDrive(mJoint, 0.0, mS.maxSliderForce);
    }
    mRigid.Step(dt);

    mLast.time = mTime;
    mLast.netTraction = F.x();
    // Soil torque about the axle (+y is the driven sense of rotation): resisting it is positive.
    mLast.grossTraction = -T.y() / mS.radius;
    mLast.verticalForce = F.z();
    mLast.axleHeight = centre.z();
    mLast.lowestPoint = centre.z() - mS.radius;
    mLast.forwardPosition = centre.x();
    const Real w = mRigid.AngularVelocity(mWheel).y();
    mLast.slip = w != 0 ? 1 - mRigid.Velocity(mWheel).x() / (w * mS.radius) : 0.0;
    mLast.motorTorque = mRigid.MotorTorque(mJoint);
}

} // namespace grit
