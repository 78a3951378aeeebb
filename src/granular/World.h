// The granular world: particles, walls, materials, contact model, neighbour search and stepping.
#pragma once

#include "core/Types.h"
#include "granular/ActiveRegion.h"
#include "granular/ClumpTemplate.h"
#include "granular/ContactList.h"
#include "granular/ContactModel.h"
#include "granular/Domain.h"
#include "granular/Material.h"
#include "granular/NeighborGrid.h"
#include "granular/ParticleStore.h"
#include "granular/Wall.h"

#include <memory>
#include <vector>

namespace grit
{

struct WorldSettings
{
    Vec3 gravity = Vec3(0, 0, -9.81); ///< m/s^2
    Domain domain;                    ///< periodic axes
    /// Verlet skin, m. 0 means the documented default: 0.25 x the smallest sphere radius.
    Real skin = 0;
    /// Rebuild the neighbour list at least every this many steps (0: only when the skin requires).
    std::size_t rebuildEvery = 0;
    /// Largest overlap allowed at the start (step 0), as a fraction of the smaller radius of the
    /// pair (of the sphere's against a wall); 0: not checked. Particles placed deep in each other
    /// or in a wall leave at hundreds of m/s: a setup mistake, refused with their ids.
    Real maxInitialOverlap = 0.1;
    /// Fastest a particle may move, m/s (0: unbounded; < 0: set at the start to 10 m/s + 10 x (the
    /// fastest particle's speed + the free-fall speed over the particles' height)): beyond it the run
    /// has blown up without a NaN (a step too large), and RequireFiniteState fails naming the particle.
    Real maxSpeed = -1;
    /// Deepest overlap allowed during the run, as a fraction of the smaller radius of a particle
    /// pair (of the sphere's against a plane wall); 0: not checked. Soft-sphere contacts in a
    /// resolved run overlap by a few per cent (grains wedged by a wheel in a loose test bed reach
    /// half a radius); a whole radius means the contacts have failed (a step too large, a body
    /// forced through the soil), and RequireFiniteState fails naming the pair.
    /// A body's mesh is not watched: a wheel may start in grains standing above the bed.
    Real maxOverlap = 1.0;
    /// Largest rise of the mechanical energy (kinetic + gravitational, J) allowed in a world where
    /// nothing does work on the particles (no moving wall or body, no external force), as a multiple
    /// of the energy its start state has to give (its kinetic energy plus its weight over its height
    /// above the lowest particle); 0: not checked. A closed system only loses energy; a step too
    /// large for the contacts makes it (docs/scenes.md, "solver").
    Real maxEnergyGain = 1.0;
    /// Soil at rest far from the bodies frozen (see ActiveRegion.h); off by default.
    ActiveRegionSettings activeRegion;
};

/// Owns and steps a DEM system. One step (see Integrator.h): kick dt/2, drift dt, rebuild the
/// neighbour lists if any sphere moved more than skin/2 since the last build, contact forces,
/// kick dt/2. Results do not depend on the thread count.
class GranularWorld
{
public:
    explicit GranularWorld(const WorldSettings& settings = {});

    MaterialTable& Materials() { return mMaterials; }
    const MaterialTable& Materials() const { return mMaterials; }
    TemplateId AddTemplate(const ClumpTemplate& t);
    const ClumpTemplate& Template(TemplateId id) const { return mTemplates.at(id); }
    std::size_t TemplateCount() const { return mTemplates.size(); }
    /// Adds a clump (see ParticleStore::AddClump); density comes from the material. Returns its index.
    std::uint32_t AddClump(TemplateId tpl, const Vec3& x, const Quat& q = Quat::Identity(), Real scale = 1,
                           MaterialId mat = 0, const Vec3& v = Vec3::Zero(), const Vec3& w = Vec3::Zero());
    /// Adds a wall; returns its index.
    std::size_t AddWall(std::unique_ptr<Wall> wall);
    Wall& GetWall(std::size_t k) { return *mWalls.at(k); }
    const Wall& GetWall(std::size_t k) const { return *mWalls.at(k); }
    /// Takes wall k away (a gate opened, a box lifted): it touches nothing from the next step on.
    void RemoveWall(std::size_t k);
    void SetContactModel(std::unique_ptr<ContactModel> model);
    const ContactModel* Model() const { return mModel.get(); }

    /// Rayleigh time step of the current particles, s: min over spheres of
    /// pi r sqrt(rho/G) / (0.1631 nu + 0.8766).
    Real RayleighTimeStep() const;
    void SetTimeStep(Real dt);
    /// Sets dt = fraction x RayleighTimeStep().
    void SetTimeStepFraction(Real fraction);
    Real TimeStep() const { return mDt; }

    /// Advances `steps` time steps.
    void Step(std::size_t steps = 1);
    /// Marks particle state as changed by the caller: neighbours and forces are rebuilt next step.
    void Invalidate() { mDirty = true; }

    ParticleStore& Particles() { return mParticles; }
    const ParticleStore& Particles() const { return mParticles; }
    const WorldSettings& Settings() const { return mSettings; }
    Real Time() const { return mTime; }
    std::uint64_t StepCount() const { return mStep; }
    std::size_t RebuildCount() const { return mRebuilds; }

    /// Translational plus rotational kinetic energy, J.
    Real KineticEnergy() const;
    /// Total linear momentum, kg m/s.
    Vec3 Momentum() const;
    /// Contacts (particle-particle, particle-wall) that carried force in the last evaluation.
    std::size_t TouchingPairCount() const { return mPairs.TouchingCount(); }
    std::size_t TouchingWallCount() const { return mWallContacts.TouchingCount(); }
    /// Force the particles exert on wall k, N (fixed-order sum).
    Vec3 WallForce(std::size_t k) const;
    /// Force (N) and torque about point `about` (N m) the particles exert on wall k.
    void WallWrench(std::size_t k, const Vec3& about, Vec3& force, Vec3& torque) const;
    std::size_t WallCount() const { return mWalls.size(); }
    /// Throws NumericalFailure naming the first clump whose state is NaN or infinite, or whose kinetic
    /// energy overflows (a step blew up).
    /// Every neighbour rebuild checks this first (`midStep`: the message names the step under way),
    /// as a cell grid cannot place such a sphere.
    void RequireFiniteState(bool midStep = false) const;
    /// FNV-1a hash of positions, orientations, velocities and angular momenta.
    std::uint64_t StateHash() const;
    const ContactList& PairContacts() const { return mPairs; }
    /// Wall-clock seconds spent per phase since construction: integrate (both halves), rebuild,
    /// pair forces, wall forces, reduction.
    struct PhaseTimes
    {
        double integrate = 0, rebuild = 0, pairs = 0, walls = 0, reduce = 0;
    };
    const PhaseTimes& Times() const { return mTimes; }
    const ContactList& WallContacts() const { return mWallContacts; }
    /// Which clumps are frozen, and how many clump-steps the active region has skipped.
    const ActiveRegion& Activity() const { return mActive; }

    /// Everything a step reads that the scene does not give: state, last forces, neighbour lists
    /// with contact histories, rebuild bookkeeping. RestoreCheckpoint(SaveCheckpoint()) on a world
    /// built the same way continues bitwise.
    struct Checkpoint
    {
        std::vector<Vec3> position, velocity, angularMomentum, angularVelocity, contactVelocity,
            contactAngularVelocity, force, torque, externalForce, reference;
        std::vector<Quat> orientation;
        std::vector<Real> rollingMoment, wallMotion;
        ContactList pairs, walls;
        Real time = 0;
        std::uint64_t step = 0;
        std::size_t rebuilds = 0, stepsSinceRebuild = 0;
        bool wallOverflow = false;
        std::vector<std::uint8_t> wallRemoved;
        bool forceRebuild = false;
        ActiveRegion::State active;
        /// The health watches' references (m/s, J, J): the speed bound, the energy at step 0 and
        /// the energy scale the gain is measured in. maxSpeed < 0: not recorded (set from the state).
        Real maxSpeed = -1, energyStart = 0, energyScale = 0;
    };
    Checkpoint SaveCheckpoint();
    void RestoreCheckpoint(const Checkpoint& c);

private:
    void SetupRange();
    void BuildIndex();
    void Prepare();
    void Rebuild();
    bool NeedRebuild(Real worstDisplacement2) const;
    void ComputeForces();
    /// At step 0, throws a GritError naming the first contact deeper than maxInitialOverlap.
    void RequireModestOverlaps() const;
    /// Sets mMaxSpeed from the settings, or for an automatic bound from the present state; and the
    /// energy watch's reference (mEnergyStart, mEnergyScale) from the present state.
    void SetSpeedBound();
    /// Sets the energy watch's reference (mEnergyStart, mEnergyScale) from the present state.
    void SetEnergyReference();
    /// Overlap of neighbour pair k (mPairs), m: the radii's sum less the centres' distance (by the
    /// minimum image on periodic axes); negative while apart.
    Real PairOverlap(std::size_t k, const Domain::Image& image) const;
    /// Kinetic (translational and rotational) plus gravitational energy of the particles, J.
    Real MechanicalEnergy() const;
    /// True while something may do work on the particles: a wall that moves or moves its surface
    /// (Wall::DoesWork), an external force, or gravity along a periodic axis.
    bool WorkDone() const;
    /// Throws a NumericalFailure naming the deepest pair (or plane contact) beyond maxOverlap.
    void RequireBoundedOverlaps(bool midStep) const;
    /// Throws a NumericalFailure when the energy has risen beyond maxEnergyGain.
    void RequireNoEnergyGain(bool midStep) const;
    void ComputePairForces();
    template <int kHistory> void PairForces();
    void ComputeWallForces();
    void UpdateWallGeometry();
    void Reduce();

    WorldSettings mSettings;
    MaterialTable mMaterials;
    std::vector<ClumpTemplate> mTemplates;
    ParticleStore mParticles;
    std::vector<std::unique_ptr<Wall>> mWalls;
    std::unique_ptr<ContactModel> mModel;
    NeighborGrid mGrid;
    ContactList mPairs, mWallContacts;
    // Reduction index (see Reduce): side-i ranges per sphere, side-j contacts per clump.
    std::vector<std::uint32_t> mSpherePairStart, mSphereWallStart, mSideJStart;
    std::vector<std::uint32_t> mPairSlot; // per pair: where its j-share is kept (side-j order)
    // Pair chunks: runs of whole side-i spheres of about kChunk pairs, fixed at each rebuild
    // whatever the thread count; chunk q holds spheres [mChunkSphere[q], mChunkSphere[q + 1]).
    std::vector<std::uint32_t> mChunkSphere;
    /// What a sphere pair gives side j (side i's share is summed per sphere as it is computed).
    struct PairResult
    {
        Vec3 force = Vec3::Zero();   // on side i, N (j gets -force)
        Vec3 torqueJ = Vec3::Zero(); // torque of -force about the COM of j's clump, N m
        Real rollJ = 0;              // rolling-friction moment magnitude on j, N m
    };
    /// Sum over one sphere's side-i pair contacts, in contact order.
    struct SideSum
    {
        Vec3 force = Vec3::Zero();  // N
        Vec3 torque = Vec3::Zero(); // about the sphere's clump COM, N m
        Real roll = 0;              // rolling-friction moment magnitude, N m
    };
    std::vector<PairResult> mPairResult;        // per pair, in side-j order; zero while out of touch
    std::vector<SideSum> mSphereSum;            // per sphere
    std::vector<std::uint32_t> mWallGroupStart; // first contact of each (sphere, wall) group
    bool mWallOverflow = false;                 // a wall found more contacts than slots
    std::vector<Vec3> mReference;               // sphere positions at the last rebuild
    Real mDt = 0, mTime = 0, mSkin = 0, mRange = 0;
    Real mSpringDt = 0; ///< time the tangential springs advance over in ComputeForces, s: mDt, 0 in Prepare
    Real mMaxSpeed = 0; ///< m/s, the bound RequireFiniteState applies (0: none), fixed at step 0
    Real mEnergyStart = 0, mEnergyScale = 0; ///< J: the energy watch's reference, fixed at step 0
    bool mWatching = false;                  ///< the watches' references are set (SetSpeedBound)
    bool mSkinWarned = false;                ///< the skin warning has been given
    std::uint64_t mStep = 0;
    std::size_t mRebuilds = 0, mStepsSinceRebuild = 0;
    bool mDirty = true;
    bool mFullEvaluation = false; // the next forces evaluate frozen pairs too (after a rebuild)
    bool mForceRebuild = false;   // a wall was removed: rebuild the lists at the next step
    PhaseTimes mTimes;
    ActiveRegion mActive;
};

} // namespace grit
