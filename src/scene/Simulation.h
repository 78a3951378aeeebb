// A scene made runnable: the granular world with its walls and particles (listed or from the bed),
// and, when the scene has a wheel, the Bullet rig coupled to it. Steps and samples the timeseries.
#pragma once

#include "coupling/BodyCoupling.h"
#include "coupling/BulletBodies.h"
#include "coupling/CoupledStepper.h"
#include "coupling/JointDriver.h"
#include "coupling/WheelRig.h"
#include "granular/SurfaceMap.h"
#include "granular/World.h"
#include "io/BedFile.h"
#include "io/ResultFile.h"
#include "rigid/RigidWorld.h"
#include "scene/Scene.h"
#include "scene/Track.h"

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace grit
{

/// Steps through one CoupledStepper (the wheel rig's, or its own for vehicles and soil alone), on
/// which the scene's timed events and joint drivers are listeners.
class Simulation : private StepListener
{
public:
    /// Builds everything; a bed is loaded or built (and saved) first. `progress` gets status lines.
    explicit Simulation(const Scene& scene, const std::function<void(const std::string&)>& progress = {});
    ~Simulation();

    void Step();
    /// True once the end condition (time, or wheel travel) is reached.
    bool Finished() const;
    std::uint64_t StepCount() const { return mSoil->StepCount(); }
    Real Time() const { return mSoil->Time(); }

    /// Names of the timeseries columns (SI units in docs/scenes.md), and one row of them now.
    const std::vector<std::string>& Columns() const { return mColumns; }
    void Sample(std::vector<Real>& row) const;

    const Scene& GetScene() const { return mScene; }
    GranularWorld& Soil() { return *mSoil; }
    const GranularWorld& Soil() const { return *mSoil; }
    RigidWorld* Rigid() { return mRigid.get(); }
    WheelRig* Rig() { return mRig.get(); }
    const WheelRig* Rig() const { return mRig.get(); }
    /// Surface height of the bed (m), 0 without one.
    Real BedSurfaceHeight() const { return mSurface; }
    const SavedBed* Bed() const { return mBed.get(); }
    /// The wheel's track on the bed as placed (before any step or resume), when the scene has a
    /// wheel and a bed; empty otherwise.
    const std::optional<TrackSurface>& Track() const { return mTrack; }
    /// Rigid meshes drawn with the particles, placed where they are now.
    std::vector<PlacedMesh> Meshes() const;
    /// State of the rig or of the body coupling and joint drivers, for checkpoints.
    std::vector<Real> SaveCouplingState() const;
    void LoadCouplingState(const std::vector<Real>& s);
    /// Throws NumericalFailure when the soil's or a rigid body's state is NaN or infinite (the run
    /// blew up), naming the particle or body.
    void RequireFiniteState() const;
    /// Rayleigh fraction the time step amounts to.
    Real RayleighFraction() const { return mRayleigh > 0 ? mSoil->TimeStep() / mRayleigh : 0.0; }

private:
    void BuildBodies();
    /// Timed events: walls with an end time, the bed's side taken away.
    void OnStepBegin(Real t, Real dt) override;
    /// Joint drivers command the rigid step.
    void OnRigidStep(Real t, Real dt) override;
    void SampleBodies(std::vector<Real>& row) const;

    Scene mScene;
    std::unique_ptr<GranularWorld> mSoil;
    std::unique_ptr<RigidWorld> mRigid;
    std::unique_ptr<WheelRig> mRig;
    std::unique_ptr<SavedBed> mBed;
    TriangleMesh mWheelMesh;
    std::vector<std::vector<std::size_t>> mWallIds;
    std::vector<std::size_t> mBinWalls; // x_lo, x_hi, y_lo, y_hi, floor
    std::vector<std::string> mColumns;
    // Vehicle scenes: bodies, their meshes, joints and drivers, and the soil coupling.
    std::unique_ptr<BulletBodies> mBullet;
    std::unique_ptr<BodyCoupling> mCoupling;
    std::unique_ptr<CoupledStepper> mOwnStepper; // vehicles and soil alone
    CoupledStepper* mStepper = nullptr;          // the rig's or mOwnStepper
    std::vector<RigidBodyId> mBodies;
    std::vector<TriangleMesh> mBodyMeshes;
    std::vector<int> mCoupled; // per body: coupling index or -1
    std::vector<std::size_t> mJoints;
    std::vector<std::unique_ptr<JointDriver>> mJointDrivers; // per joint (null: undriven)
    std::vector<RigidBodyId> mJointA, mJointB;
    Real mSurface = 0, mRayleigh = 0;
    std::optional<TrackSurface> mTrack;
    // Vehicle scenes on a bed: the bed's surface as placed, for each body's local sinkage, read as
    // the mean over mLocalRadius (m) about its lowest vertex against the map's mean (m).
    SurfaceMap mSurfaceMap;
    Real mLocalRadius = 0, mSurfaceMapMean = 0;
};

} // namespace grit
