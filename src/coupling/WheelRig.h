// The paper's single-wheel rig, coupled: a Bullet wheel on a kinematic carriage (vertical slider,
// driven axle) whose mesh is a wall of the granular world, exchanging forces every step.
#pragma once

#include "core/TriangleMesh.h"
#include "coupling/BodyCoupling.h"
#include "coupling/BulletBodies.h"
#include "coupling/CoupledStepper.h"
#include "coupling/WheelDriver.h"
#include "granular/MeshWall.h"
#include "granular/World.h"
#include "rigid/RigidWorld.h"

namespace grit
{

/// The rig itself; what it is told to do comes from its driver (plugins/driver).
struct WheelRigSettings
{
    Real radius = 0.5349 / 2;  ///< wheel radius r, m (paper Table 1)
    Real width = 0.1699;       ///< m
    Real mass = 99.93;         ///< kg: weight 980.33 N under 9.81 m/s^2
    Vec3 start = Vec3::Zero(); ///< wheel centre at t = 0, m
    Real maxMotorTorque = 1e5; ///< N m
    /// Principal moments about the wheel frame's x, y (axle), z, kg m^2; zero: a solid cylinder of
    /// this radius, width and mass.
    Vec3 inertia = Vec3::Zero();
};

/// What the rig measures each step (paper Eqs. 14-16), SI units.
struct WheelMeasurements
{
    Real time = 0;          ///< s
    Real netTraction = 0;   ///< Eq. 15: sum of the forward (x) components of soil forces on the wheel, N
    Real grossTraction = 0; ///< Eq. 16: soil torque about the axle / r, positive when it resists the drive, N
    Real verticalForce = 0; ///< z component of the soil force on the wheel, N
    Real axleHeight = 0;    ///< z of the wheel centre, m
    Real lowestPoint = 0;   ///< axleHeight - r, m
    Real forwardPosition = 0; ///< x of the wheel centre, m
    Real slip = 0;            ///< actual slip 1 - v_x / (omega_y r) from the wheel's own motion
    Real motorTorque = 0;     ///< torque the axle motor applied, N m
};

/// The rig's step is the CoupledStepper's, with the one wheel coupled and the rig's driver as its
/// listener (forces are held over the Bullet step):
///  1. the wheel's Bullet pose and velocity become the mesh wall's pose;
///  2. the granular world steps (contacts see the wheel surface velocity v + w x r);
///  3. the soil's force and torque on the wheel (about its centre) become Bullet external loads;
///  4. the driver's command moves the carriage to t + dt and sets the motors; Bullet steps by dt.
class WheelRig : private StepListener
{
public:
    /// `wheelMesh` in the wheel's body frame (centre at the origin, axle along y), material `mat`
    /// (the particle-geometry pairs apply). The world's time step must be set.
    WheelRig(GranularWorld& soil, RigidWorld& rigid, const TriangleMesh& wheelMesh, MaterialId mat,
             const WheelRigSettings& settings, std::unique_ptr<WheelDriver> driver);
    /// One coupled step (Stepper().Step()).
    void Step() { mStepper.Step(); }
    /// The rig's coupled stepper: a scene adds its timed events to it as listeners.
    CoupledStepper& Stepper() { return mStepper; }
    const WheelMeasurements& Last() const { return mLast; }
    std::size_t WallIndex() const { return mCoupling.Wall(0); }
    /// The rig's own state between steps (time, carriage, last measurements, driver and mesh pose);
    /// the granular and rigid worlds save theirs separately.
    std::vector<Real> SaveState() const;
    void LoadState(const std::vector<Real>& state);
    RigidBodyId Wheel() const { return mWheel; }

private:
    void OnRigidStep(Real t, Real dt) override;
    void OnStepEnd(Real t, Real dt) override;

    GranularWorld& mSoil;
    RigidWorld& mRigid;
    WheelRigSettings mS;
    BulletBodies mBullet;
    BodyCoupling mCoupling; // the wheel's mesh and soil loads (coupling 0)
    CoupledStepper mStepper;
    Vec3 mCentre = Vec3::Zero(); // the wheel centre the driver saw, m
    std::size_t mJoint = 0;
    RigidBodyId mCarriage = 0, mWheel = 0;
    std::unique_ptr<WheelDriver> mDriver;
    Real mTime = 0, mCarriageX = 0;
    WheelMeasurements mLast;
};

} // namespace grit
