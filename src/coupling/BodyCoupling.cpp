#include "coupling/BodyCoupling.h"

#include "core/Error.h"

#include <memory>

namespace grit
{

std::size_t BodyCoupling::Couple(RigidBodyId b, const TriangleMesh& bodyMesh, MaterialId mat)
{
    auto mesh = std::make_unique<MeshWall>(bodyMesh, mat);
    MeshWall* raw = mesh.get();
    raw->SetPose(mRigid.Position(b), mRigid.Orientation(b));
    raw->ResetMotion();
    const std::size_t wall = mSoil.AddWall(std::move(mesh));
    mBodies.push_back({b, wall, raw});
    return mBodies.size() - 1;
}

void BodyCoupling::PlaceMeshes(Real ahead)
{
    for (auto& c : mBodies)
    {
        const Vec3 x = mRigid.Position(c.body), v = mRigid.Velocity(c.body),
                   w = mRigid.AngularVelocity(c.body);
        const Quat q = mRigid.Orientation(c.body);
        if (ahead == 0)
        {
            c.mesh->SetPose(x, q, v, w);
            continue;
        }
        // Rigid motion at constant velocities over `ahead`: what the rigid step will do, to first
        // order, while the soil takes its substeps.
        c.mesh->SetPose(x + v * ahead, TurnedAt(q, w, ahead), v, w);
    }
}

void BodyCoupling::AccumulateSoil(std::size_t k)
{
    for (auto& c : mBodies)
    {
        if (k == 0)
        {
            mSoil.WallWrench(c.wall, c.mesh->Position(), c.force, c.torque);
            continue;
        }
        Vec3 f, t;
        mSoil.WallWrench(c.wall, c.mesh->Position(), f, t);
        c.force += f;
        c.torque += t;
    }
}

void BodyCoupling::HoldAverage(std::size_t substeps)
{
    for (auto& c : mBodies)
    {
        if (substeps > 1)
        {
            c.force /= Real(substeps);
            c.torque /= Real(substeps);
        }
        mRigid.SetExternalWrench(c.body, c.force, c.torque);
    }
}

Vec3 BodyCoupling::LowestVertex(std::size_t k) const
{
    const MeshWall& m = *mBodies[k].mesh;
    const Mat3 R = m.Orientation().toRotationMatrix();
    Vec3 low = Vec3::Constant(1e300);
    for (const Vec3& v : m.BodyMesh().vertices)
    {
        const Vec3 x = m.Position() + R * v;
        if (x.z() < low.z()) low = x;
    }
    return low;
}

std::vector<Real> BodyCoupling::SaveState() const
{
    std::vector<Real> s;
    for (const auto& c : mBodies)
    {
        const MeshWall& m = *c.mesh;
        const Vec3 &x = m.Position(), &v = m.Velocity(), &w = m.AngularVelocity();
        const Quat& q = m.Orientation();
        s.insert(s.end(),
                 {x.x(), x.y(), x.z(), q.w(), q.x(), q.y(), q.z(), v.x(), v.y(), v.z(), w.x(), w.y(), w.z(),
                  c.force.x(), c.force.y(), c.force.z(), c.torque.x(), c.torque.y(), c.torque.z()});
    }
    return s;
}

void BodyCoupling::LoadState(const std::vector<Real>& s)
{
    constexpr std::size_t kPer = 19;
    Require(s.size() == kPer * mBodies.size(), "body coupling: saved state has ", s.size(),
            " numbers, expected ", kPer * mBodies.size());
    for (std::size_t k = 0; k < mBodies.size(); ++k)
    {
        const Real* p = &s[kPer * k];
        mBodies[k].mesh->RestorePose(Vec3(p[0], p[1], p[2]), Quat(p[3], p[4], p[5], p[6]),
                                     Vec3(p[7], p[8], p[9]), Vec3(p[10], p[11], p[12]));
        mBodies[k].force = Vec3(p[13], p[14], p[15]);
        mBodies[k].torque = Vec3(p[16], p[17], p[18]);
    }
}

} // namespace grit
