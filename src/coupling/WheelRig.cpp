#include "coupling/WheelRig.h"

#include "core/Error.h"

#include <cmath>

namespace grit
{

WheelRig::WheelRig(GranularWorld& soil, RigidWorld& rigid, const TriangleMesh& wheelMesh, MaterialId mat,
                   const WheelRigSettings& s, std::unique_ptr<WheelDriver> driver)
    : mSoil(soil), mRigid(rigid), mS(s), mBullet(rigid), mCoupling(soil, mBullet),
      mStepper(soil, &mBullet, &mCoupling), mDriver(std::move(driver))
{
    mStepper.AddListener(this);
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
    w.inertia = s.inertia.isZero(0) ? Vec3(s.mass * (3 * r * r + W * W) / 12, s.mass * r * r / 2,
                                           s.mass * (3 * r * r + W * W) / 12)
                                    : s.inertia;
    w.position = s.start;
    mWheel = rigid.AddBody(w);
    mJoint = rigid.AddWheelJoint(mCarriage, mWheel, 0.0, s.maxMotorTorque);
    mCoupling.Couple(mWheel, wheelMesh, mat);
    mCarriageX = s.start.x();
}

std::vector<Real> WheelRig::SaveState() const
{
    const WheelMeasurements& m = mLast;
    std::vector<Real> s = {mTime,           mCarriageX,   m.time,        m.netTraction,     m.grossTraction,
                           m.verticalForce, m.axleHeight, m.lowestPoint, m.forwardPosition, m.slip,
                           m.motorTorque};
    const std::vector<Real> c = mCoupling.SaveState();
    s.insert(s.end(), c.begin(), c.end());
    const std::vector<Real> d = mDriver->SaveState();
    s.push_back(Real(d.size()));
    s.insert(s.end(), d.begin(), d.end());
    return s;
}

void WheelRig::LoadState(const std::vector<Real>& s)
{
    constexpr std::size_t kCoupling = 19; // BodyCoupling::SaveState of one body
    constexpr std::size_t kFixed = 11 + kCoupling + 1;
    Require(s.size() >= kFixed && s.size() == kFixed + std::size_t(s[kFixed - 1]),
            "wheel rig: saved state has the wrong length (", s.size(), " numbers)");
    mTime = s[0];
    mCarriageX = s[1];
    mLast = {s[2], s[3], s[4], s[5], s[6], s[7], s[8], s[9], s[10]};
    mCoupling.LoadState(std::vector<Real>(s.begin() + 11, s.begin() + 11 + kCoupling));
    mDriver->LoadState(std::vector<Real>(s.begin() + kFixed, s.end()));
}

void WheelRig::OnRigidStep(Real t, Real dt)
{
    mCentre = mRigid.Position(mWheel);
    // The driver commands the step that ends at t + dt.
    const WheelCommand cmd = mDriver->Command({t, mCentre.z(), mS.radius});
    mTime = t + dt;
    mCarriageX += cmd.carriageSpeed * dt;
    const Vec3 carriage(mCarriageX, mS.start.y(), mS.start.z());
    mRigid.SetKinematicState(mCarriage, carriage, Quat::Identity(), Vec3(cmd.carriageSpeed, 0, 0),
                             Vec3::Zero());
    mRigid.SetWheelSpeed(mJoint, cmd.omega);
    mRigid.SetSliderDrive(mJoint, cmd.sliderVelocity, cmd.sliderDriven ? cmd.maxSliderForce : 0.0);
}

void WheelRig::OnStepEnd(Real, Real)
{
    const Vec3 &F = mCoupling.Force(0), &T = mCoupling.Torque(0);
    mLast.time = mTime;
    mLast.netTraction = F.x();
    // Soil torque about the axle (+y is the driven sense of rotation): resisting it is positive.
    mLast.grossTraction = -T.y() / mS.radius;
    mLast.verticalForce = F.z();
    mLast.axleHeight = mCentre.z();
    mLast.lowestPoint = mCentre.z() - mS.radius;
    mLast.forwardPosition = mCentre.x();
    const Real w = mRigid.AngularVelocity(mWheel).y();
    mLast.slip = w != 0 ? 1 - mRigid.Velocity(mWheel).x() / (w * mS.radius) : 0.0;
    mLast.motorTorque = mRigid.MotorTorque(mJoint);
}

} // namespace grit
