#include "granular/MeshWall.h"

#include "core/Error.h"

#include <algorithm>
#include <cmath>

namespace grit
{

namespace
{
constexpr int kMaxWallContacts = 16; // distinct contacts one sphere can have with one mesh
} // namespace

Vec3 ClosestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c,
                            TriangleFeature& feature)
{
    // Voronoi-region tests in the order of Ericson's algorithm (barycentric via dot products).
    const Vec3 ab = b - a, ac = c - a, ap = p - a;
    const Real d1 = ab.dot(ap), d2 = ac.dot(ap);
    feature = TriangleFeature::Vertex;
    if (d1 <= 0 && d2 <= 0) return a;
    const Vec3 bp = p - b;
    const Real d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3) return b;
    const Real vc = d1 * d4 - d3 * d2;
    feature = TriangleFeature::Edge;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
    const Vec3 cp = p - c;
    const Real d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6)
    {
        feature = TriangleFeature::Vertex;
        return c;
    }
    const Real vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
    const Real va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
        return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
    feature = TriangleFeature::Face;
    const Real denom = 1.0 / (va + vb + vc);
    return a + ab * (vb * denom) + ac * (vc * denom);
}

MeshWall::MeshWall(TriangleMesh bodyMesh, MaterialId mat) : mMesh(std::move(bodyMesh))
{
    Require(!mMesh.triangles.empty(), "mesh wall: the mesh has no triangles");
    material = mat;
    for (std::size_t t = 0; t < mMesh.triangles.size(); ++t)
    {
        for (auto v : mMesh.triangles[t])
            Require(v < mMesh.vertices.size(), "mesh wall: triangle ", t, " uses vertex ", v, " of ",
                    mMesh.vertices.size());
        Require(mMesh.Area(t) > 0, "mesh wall: triangle ", t, " is degenerate");
        mNormals.push_back(mMesh.Normal(t));
    }
    for (const Vec3& v : mMesh.vertices)
        mRadius = std::max(mRadius, v.norm());
    BuildGrid();
}

void MeshWall::BuildGrid()
{
    Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
    for (const Vec3& v : mMesh.vertices)
    {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
    }
    // About 64 cells along the longest side, and never more cells than a few per triangle cubed.
    const Vec3 ext = (hi - lo).cwiseMax(Vec3::Constant(1e-9));
    mCell = ext.maxCoeff() / 64.0;
    mLo = lo - Vec3::Constant(mCell);
    for (int k = 0; k < 3; ++k)
        mDims[k] = std::max(1, int(std::ceil((ext[k] + 2 * mCell) / mCell)));
    const std::size_t cells = std::size_t(mDims[0]) * mDims[1] * mDims[2];
    auto cellRange = [&](const Vec3& a, const Vec3& b, int* c0, int* c1)
    {
        for (int k = 0; k < 3; ++k)
        {
            c0[k] = std::clamp(int(std::floor((a[k] - mLo[k]) / mCell)), 0, mDims[k] - 1);
            c1[k] = std::clamp(int(std::floor((b[k] - mLo[k]) / mCell)), 0, mDims[k] - 1);
        }
    };
    std::vector<std::vector<std::uint32_t>> lists(cells);
    for (std::size_t t = 0; t < mMesh.triangles.size(); ++t)
    {
        const auto& f = mMesh.triangles[t];
        const Vec3 a = mMesh.vertices[f[0]].cwiseMin(mMesh.vertices[f[1]]).cwiseMin(mMesh.vertices[f[2]]);
        const Vec3 b = mMesh.vertices[f[0]].cwiseMax(mMesh.vertices[f[1]]).cwiseMax(mMesh.vertices[f[2]]);
        int c0[3], c1[3];
        cellRange(a, b, c0, c1);
        for (int z = c0[2]; z <= c1[2]; ++z)
            for (int y = c0[1]; y <= c1[1]; ++y)
                for (int x = c0[0]; x <= c1[0]; ++x)
                    lists[(std::size_t(z) * mDims[1] + y) * mDims[0] + x].push_back(std::uint32_t(t));
    }
    mCellStart.assign(cells + 1, 0);
    for (std::size_t c = 0; c < cells; ++c)
        mCellStart[c + 1] = mCellStart[c] + std::uint32_t(lists[c].size());
    mCellTriangles.clear();
    mCellTriangles.reserve(mCellStart[cells]);
    for (const auto& l : lists)
        mCellTriangles.insert(mCellTriangles.end(), l.begin(), l.end());
}

void MeshWall::SetPose(const Vec3& x, const Quat& q, const Vec3& v, const Vec3& w)
{
    Require(x.allFinite() && v.allFinite() && w.allFinite() && q.coeffs().allFinite(),
            "mesh wall: pose and velocities must be finite");
    const Quat qn = q.normalized();
    // Upper bound of how far any surface point moved: translation plus rotation angle x radius.
    mMotion += (x - mX).norm() + qn.angularDistance(mQ) * mRadius;
    mX = x;
    mQ = qn;
    mR = qn.toRotationMatrix();
    mV = v;
    mW = w;
}

void MeshWall::RestorePose(const Vec3& x, const Quat& q, const Vec3& v, const Vec3& w)
{
    mX = x;
    mQ = q;
    mR = q.toRotationMatrix();
    mV = v;
    mW = w;
}

int MeshWall::Query(const Vec3& cWorld, Real r, Real margin, WallContactGeometry* out, int capacity) const
{
    const Vec3 c = mR.transpose() * (cWorld - mX);
    const Real reach = r + margin;
    int c0[3], c1[3];
    for (int k = 0; k < 3; ++k)
    {
        c0[k] = int(std::floor((c[k] - reach - mLo[k]) / mCell));
        c1[k] = int(std::floor((c[k] + reach - mLo[k]) / mCell));
        if (c1[k] < 0 || c0[k] >= mDims[k]) return 0;
        c0[k] = std::max(c0[k], 0);
        c1[k] = std::min(c1[k], mDims[k] - 1);
    }
    struct Candidate
    {
        Real d;
        std::uint32_t t;
        Vec3 p;
        TriangleFeature f;
    };
    // Few triangles are near one sphere; a small local list keeps the query allocation-free for
    // typical cases.
    thread_local std::vector<std::uint32_t> tris;
    thread_local std::vector<Candidate> cand;
    tris.clear();
    cand.clear();
    for (int z = c0[2]; z <= c1[2]; ++z)
        for (int y = c0[1]; y <= c1[1]; ++y)
            for (int x = c0[0]; x <= c1[0]; ++x)
            {
                const std::size_t cell = (std::size_t(z) * mDims[1] + y) * mDims[0] + x;
                tris.insert(tris.end(), mCellTriangles.begin() + mCellStart[cell],
                            mCellTriangles.begin() + mCellStart[cell + 1]);
            }
    std::sort(tris.begin(), tris.end());
    tris.erase(std::unique(tris.begin(), tris.end()), tris.end());
    for (std::uint32_t t : tris)
    {
        const auto& f = mMesh.triangles[t];
        // Only the front side of a triangle touches.
        if (mNormals[t].dot(c - mMesh.vertices[f[0]]) < 0) continue;
        TriangleFeature feature;
        const Vec3 p = ClosestPointOnTriangle(c, mMesh.vertices[f[0]], mMesh.vertices[f[1]],
                                              mMesh.vertices[f[2]], feature);
        const Real d = (c - p).norm();
        if (d <= reach) cand.push_back({d, t, p, feature});
    }
    std::sort(cand.begin(), cand.end(),
              [](const Candidate& a, const Candidate& b) { return a.d < b.d || (a.d == b.d && a.t < b.t); });
    // Accept nearest first; a candidate on or behind the tangent plane of an accepted contact is the
    // same contact seen from a neighbouring triangle (flat region, shared edge or vertex).
    const Real tol = 1e-9 * r;
    int count = 0;
    Vec3 accepted[kMaxWallContacts];
    Real acceptedD[kMaxWallContacts];
    for (const Candidate& k : cand)
    {
        const Vec3 dir = k.d > 0 ? Vec3((c - k.p) / k.d) : mNormals[k.t];
        bool shadowed = false;
        for (int a = 0; a < std::min(count, kMaxWallContacts) && !shadowed; ++a)
            shadowed = (c - k.p).dot(accepted[a]) >= acceptedD[a] - tol;
        if (shadowed) continue;
        if (count < kMaxWallContacts)
        {
            accepted[count] = dir;
            acceptedD[count] = k.d;
        }
        if (count < capacity)
        {
            WallContactGeometry& g = out[count];
            g.overlap = r - k.d;
            g.normal = mR * dir;
            g.point = mX + mR * k.p;
            g.velocity = mV + mW.cross(g.point - mX);
            g.feature = std::uint8_t(k.f);
        }
        ++count;
    }
    return count;
}

} // namespace grit
