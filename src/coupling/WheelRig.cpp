#include "coupling/WheelRig.h"

#include "core/Error.h"

#include <cmath>

namespace grit
{

WheelRig::WheelRig(GranularWorld& soil, RigidWorld& rigid, const TriangleMesh& wheelMesh, MaterialId mat,
                   const WheelRigSettings& s, std::unique_ptr<WheelDriver> driver)
    : mSoil(soil), mRigid(rigid), mS(s), mDriver(std::move(driver))
{
    Require(s.radius > 0 && s.width > 0 && s.mass > 0, "wheel rig: radius, width and mass must be positive");
    Require(mDriver != nullptr, "wheel rig: a driver is required");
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
    mJoint = rigid.AddWheelJoint(mCarriage, mWheel, 0.0, s.maxMotorTorque);
    auto mesh = std::make_unique<MeshWall>(wheelMesh, mat);
    mMesh = mesh.get();
    mMesh->SetPose(s.start, Quat::Identity());
    mMesh->ResetMotion();
    mWall = soil.AddWall(std::move(mesh));
    mCarriageX = s.start.x();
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

    // The driver commands the step that ends at t + dt.
    const WheelCommand cmd = mDriver->Command({mTime, centre.z(), mS.radius});
    mTime += dt;
    mCarriageX += cmd.carriageSpeed * dt;
    const Vec3 carriage(mCarriageX, mS.start.y(), mS.start.z());
    mRigid.SetKinematicState(mCarriage, carriage, Quat::Identity(), Vec3(cmd.carriageSpeed, 0, 0),
                             Vec3::Zero());
    mRigid.SetWheelSpeed(mJoint, cmd.omega);
    mRigid.SetSliderDrive(mJoint, cmd.sliderVelocity, cmd.sliderDriven ? cmd.maxSliderForce : 0.0);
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
