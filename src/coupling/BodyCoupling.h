// Any number of Bullet bodies coupled to the granular world through their surface meshes: the
// general form of the wheel rig's exchange, for vehicles.
#pragma once

#include "granular/MeshWall.h"
#include "granular/World.h"
#include "rigid/RigidWorld.h"

#include <vector>

namespace grit
{

/// Coupled stepping, in this order (as the wheel rig, docs/coupling.md):
///  1. BeginStep: each coupled body's Bullet pose and velocity become its mesh wall's pose;
///  2. the granular world steps (the caller: soil.Step(1));
///  3. EndSoil: the soil's force and torque (about the body's COM) on each body become Bullet
///     external loads for the next Bullet step (held over it);
///  4. the caller sets motors and steps Bullet by the same dt.
class BodyCoupling
{
public:
    BodyCoupling(GranularWorld& soil, RigidWorld& rigid) : mSoil(soil), mRigid(rigid) {}

    /// Couples body b: `bodyMesh` (in the body frame, about its COM, m) becomes a wall of material
    /// `mat`. Returns the coupling index.
    std::size_t Couple(RigidBodyId b, const TriangleMesh& bodyMesh, MaterialId mat);
    void BeginStep();
    void EndSoil();

    std::size_t Count() const { return mBodies.size(); }
    RigidBodyId Body(std::size_t k) const { return mBodies[k].body; }
    std::size_t Wall(std::size_t k) const { return mBodies[k].wall; }
    const MeshWall& Mesh(std::size_t k) const { return *mBodies[k].mesh; }
    /// Soil force (N) and torque about the COM (N m) on coupled body k from the last soil step.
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
    RigidWorld& mRigid;
    std::vector<Coupled> mBodies;
};

} // namespace grit
