// Walls the particles touch: the general wall side of the contact interface, and analytic planes.
#pragma once

#include "core/Types.h"

#include <memory>
#include <vector>

namespace grit
{

/// Geometry of one sphere-wall contact as a wall reports it.
struct WallContactGeometry
{
    Real overlap = 0;             ///< m, > 0 overlapping, < 0 a gap
    Vec3 normal = Vec3::UnitZ();  ///< unit, from the wall towards the sphere centre
    Vec3 point = Vec3::Zero();    ///< contact point on the wall surface, m
    Vec3 velocity = Vec3::Zero(); ///< wall surface velocity at the point, m/s
    std::uint8_t feature = 0;     ///< where on a mesh the point lies: 0 face, 1 edge, 2 vertex
};

/// A wall: analytic planes here, triangle meshes of rigid bodies in src/coupling.
class Wall
{
public:
    virtual ~Wall() = default;
    /// Contacts of a sphere (centre `c`, radius `r`, m) with this wall whose surface is within
    /// r + `margin` (m): one per distinct contact direction (a flat region, or an edge or vertex
    /// shared by several faces, gives one). Writes at most `capacity` to `out`, every field of each,
    /// and returns how many there are (callers reuse `out` between queries).
    virtual int Query(const Vec3& c, Real r, Real margin, WallContactGeometry* out, int capacity) const = 0;
    /// Largest distance (m) any point of the surface has moved since the last ResetMotion(); the
    /// neighbour lists are rebuilt when it eats up the skin.
    virtual Real Motion() const { return 0; }
    virtual void ResetMotion() {}
    /// Sets what Motion() reports (m): restoring a checkpoint.
    virtual void RestoreMotion(Real) {}
    /// A body's wall (a wheel's mesh) gives a sphere (centre, radius in m) holding its whole surface,
    /// which keeps the soil near it awake (ActiveRegion); fixed walls (the bin) give none: false.
    virtual bool Bounds(Vec3& /*centre*/, Real& /*radius*/) const { return false; }
    /// Whether the wall can do work on the particles (it or its surface moves): while one can, the
    /// energy watch (WorldSettings::maxEnergyGain) is off. Unknown walls say yes.
    virtual bool DoesWork() const { return true; }
    MaterialId material = 0;
    /// A removed wall touches nothing (GranularWorld::RemoveWall); it keeps its index.
    bool removed = false;
};

/// Infinite fixed plane through `point` with unit `normal` facing the particles. `velocity` (m/s) is
/// the velocity of its surface (a belt); the plane itself does not move. Spheres whose centre is
/// behind the plane are not touched.
class PlaneWall : public Wall
{
public:
    PlaneWall(const Vec3& point, const Vec3& normal, MaterialId mat, const Vec3& velocity = Vec3::Zero());
    int Query(const Vec3& c, Real r, Real margin, WallContactGeometry* out, int capacity) const override;
    const Vec3& Point() const { return mPoint; }
    const Vec3& Normal() const { return mNormal; }
    bool DoesWork() const override { return mVelocity.squaredNorm() > 0; }

private:
    Vec3 mPoint, mNormal, mVelocity;
};

/// Adds the five planes of an open-top box [lo, hi] (m) with inward normals (or six with `closedTop`).
std::vector<std::unique_ptr<Wall>> MakeBoxWalls(const Vec3& lo, const Vec3& hi, MaterialId mat,
                                                bool closedTop);

} // namespace grit
