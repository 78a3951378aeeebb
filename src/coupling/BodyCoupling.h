// Any number of rigid bodies coupled to the granular world through their surface meshes: the
// exchange of the coupled step (CoupledStepper) for the wheel rig, vehicles and API hosts.
#pragma once

#include "core/TriangleMesh.h"
#include "coupling/RigidBodies.h"
#include "granular/MeshWall.h"
#include "granular/World.h"

#include <vector>

namespace grit
{

/// The bodies' side of the coupled step (CoupledStepper.h): PlaceMeshes before each soil step,
/// AccumulateSoil after it, HoldAverage once the soil steps of a rigid step are done.
class BodyCoupling
{
public:
    BodyCoupling(GranularWorld& soil, RigidBodies& rigid) : mSoil(soil), mRigid(rigid) {}

    /// Couples body b: `bodyMesh` (in the body frame, about its COM, m) becomes a wall of material
    /// `mat`. Returns the coupling index.
    std::size_t Couple(RigidBodyId b, const TriangleMesh& bodyMesh, MaterialId mat);
    /// Places each body's mesh where its rigid pose and velocities carry it in `ahead` s (0: the
    /// rigid pose itself), moving with those velocities.
    void PlaceMeshes(Real ahead);
    /// Adds the soil's wrench on each body from the soil step just taken (substep k of the rigid
    /// step; k = 0 starts the sums), the torque about the body's point where its mesh was placed.
    void AccumulateSoil(std::size_t k);
    /// Averages the sums over `substeps` soil steps and holds them on the rigid bodies.
    void HoldAverage(std::size_t substeps);

    std::size_t Count() const { return mBodies.size(); }
    RigidBodyId Body(std::size_t k) const { return mBodies[k].body; }
    std::size_t Wall(std::size_t k) const { return mBodies[k].wall; }
    const MeshWall& Mesh(std::size_t k) const { return *mBodies[k].mesh; }
    /// Soil force (N) and torque about the reference point (N m) on coupled body k, averaged over
    /// the soil steps of the last rigid step.
    const Vec3& Force(std::size_t k) const { return mBodies[k].force; }
    const Vec3& Torque(std::size_t k) const { return mBodies[k].torque; }
    /// The vertex of body k's mesh with the lowest world z now (the first of equals), world frame, m.
    Vec3 LowestVertex(std::size_t k) const;
    /// Mesh poses and last loads, for checkpoints.
    std::vector<Real> SaveState() const;
    void LoadState(const std::vector<Real>& s);

private:
    struct Coupled
    {
        RigidBodyId body;
        std::size_t wall;
        MeshWall* mesh;
        Vec3 force = Vec3::Zero(), torque = Vec3::Zero();
    };
    GranularWorld& mSoil;
    RigidBodies& mRigid;
    std::vector<Coupled> mBodies;
};

} // namespace grit
