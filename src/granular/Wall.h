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
};

/// A wall. Triangle-mesh walls (coupled rigid bodies) implement the same interface later.
class Wall
{
public:
    virtual ~Wall() = default;
    /// Geometry of the contact of a sphere (centre `c`, radius `r`, m) with this wall; returns false
    /// when the surface is farther than r + `margin` (m).
    virtual bool Query(const Vec3& c, Real r, Real margin, WallContactGeometry& out) const = 0;
    MaterialId material = 0;
};

/// Infinite fixed plane through `point` with unit `normal` facing the particles. `velocity` (m/s) is
/// the velocity of its surface (a belt); the plane itself does not move. Spheres whose centre is
/// behind the plane are not touched.
class PlaneWall : public Wall
{
public:
    PlaneWall(const Vec3& point, const Vec3& normal, MaterialId mat, const Vec3& velocity = Vec3::Zero());
    bool Query(const Vec3& c, Real r, Real margin, WallContactGeometry& out) const override;
    const Vec3& Point() const { return mPoint; }
    const Vec3& Normal() const { return mNormal; }

private:
    Vec3 mPoint, mNormal, mVelocity;
};

/// Adds the five planes of an open-top box [lo, hi] (m) with inward normals (or six with `closedTop`).
std::vector<std::unique_ptr<Wall>> MakeBoxWalls(const Vec3& lo, const Vec3& hi, MaterialId mat,
                                                bool closedTop);

} // namespace grit
