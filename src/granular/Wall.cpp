#include "granular/Wall.h"

#include "core/Error.h"

namespace grit
{

PlaneWall::PlaneWall(const Vec3& point, const Vec3& normal, MaterialId mat, const Vec3& velocity)
    : mPoint(point), mNormal(normal), mVelocity(velocity)
{
    Require(point.allFinite() && normal.allFinite() && velocity.allFinite(),
            "plane wall: values must be finite");
    Require(normal.norm() > 1e-12, "plane wall: normal must be a non-zero vector");
    mNormal.normalize();
    material = mat;
}

int PlaneWall::Query(const Vec3& c, Real r, Real margin, WallContactGeometry* out, int capacity) const
{
    const Real dist = mNormal.dot(c - mPoint);
    // Spheres behind the plane (centre on the far side) are not its concern.
    if (dist < 0 || dist > r + margin) return 0;
    if (capacity > 0)
    {
        out->overlap = r - dist;
        out->normal = mNormal;
        out->point = c - dist * mNormal;
        out->velocity = mVelocity;
        out->feature = 0; // a face
    }
    return 1;
}

std::vector<std::unique_ptr<Wall>> MakeBoxWalls(const Vec3& lo, const Vec3& hi, MaterialId mat,
                                                bool closedTop)
{
    Require((hi - lo).minCoeff() > 0, "box walls: hi must exceed lo on every axis");
    std::vector<std::unique_ptr<Wall>> w;
    for (int k = 0; k < 3; ++k)
    {
        w.push_back(std::make_unique<PlaneWall>(lo, Vec3::Unit(k), mat));
        if (k < 2 || closedTop) w.push_back(std::make_unique<PlaneWall>(hi, -Vec3::Unit(k), mat));
    }
    return w;
}

} // namespace grit
