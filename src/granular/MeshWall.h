// A triangle mesh as a granular wall: the sphere-triangle contacts of particles with a rigid body's
// surface, one contact per distinct direction (face, edge or vertex alike), with the body's motion.
#pragma once

#include "core/TriangleMesh.h"
#include "granular/Wall.h"

#include <vector>

namespace grit
{

/// Geometry of the closest point of a triangle to a point.
enum class TriangleFeature : std::uint8_t
{
    Face,
    Edge,
    Vertex
};

/// Closest point on triangle (a, b, c) to p, and which feature it lies on (Ericson, Real-Time
/// Collision Detection, 5.1.5, by Voronoi regions).
Vec3 ClosestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c,
                            TriangleFeature& feature);

/// A rigid surface given in its body frame and placed by a pose. For a sphere it reports the closest
/// point of every nearby triangle, nearest first, and drops each one that lies on or behind the
/// tangent plane of a nearer accepted contact: triangles of one flat region, and faces meeting at an
/// edge or vertex the sphere touches, so give one contact, while a concave corner gives one per
/// face. Spheres whose centre is behind a triangle are not touched by it.
class MeshWall : public Wall
{
public:
    /// `bodyMesh` in the body frame (m), material `mat`.
    MeshWall(TriangleMesh bodyMesh, MaterialId mat);

    /// Places the body: origin at `x` (m) with orientation `q`, moving at `v` (m/s) and `w` (rad/s,
    /// world, about `x`).
    void SetPose(const Vec3& x, const Quat& q, const Vec3& v = Vec3::Zero(), const Vec3& w = Vec3::Zero());
    int Query(const Vec3& c, Real r, Real margin, WallContactGeometry* out, int capacity) const override;
    Real Motion() const override { return mMotion; }
    void ResetMotion() override { mMotion = 0; }
    void RestoreMotion(Real m) override { mMotion = m; }
    bool Bounds(Vec3& centre, Real& radius) const override
    {
        centre = mX;
        radius = mRadius;
        return true;
    }
    /// Sets the pose exactly as saved (no normalisation, no motion added): restoring a checkpoint.
    void RestorePose(const Vec3& x, const Quat& q, const Vec3& v, const Vec3& w);
    const Vec3& Velocity() const { return mV; }
    const Vec3& AngularVelocity() const { return mW; }

    const TriangleMesh& BodyMesh() const { return mMesh; }
    const Vec3& Position() const { return mX; }
    const Quat& Orientation() const { return mQ; }

private:
    void BuildGrid();

    TriangleMesh mMesh;
    std::vector<Vec3> mNormals; // per triangle, body frame
    // Uniform grid over the body-frame bounding box: cell -> triangles overlapping it (CSR).
    Vec3 mLo = Vec3::Zero();
    Real mCell = 1;
    int mDims[3] = {1, 1, 1};
    std::vector<std::uint32_t> mCellStart, mCellTriangles;
    Real mRadius = 0; // largest distance of a vertex from the body origin, m
    Vec3 mX = Vec3::Zero(), mV = Vec3::Zero(), mW = Vec3::Zero();
    Quat mQ = Quat::Identity();
    Mat3 mR = Mat3::Identity();
    Real mMotion = 0;
};

} // namespace grit
