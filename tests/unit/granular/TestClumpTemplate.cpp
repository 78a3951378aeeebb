// Clump mass properties against independent integrations (issue: two-sphere clump, 37.47 % overlap).
#include "granular/ClumpTemplate.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace grit;

namespace
{
// Independent check: brute-force 3D midpoint voxel integration of the union's indicator.
MassProperties Voxelise(const std::vector<TemplateSphere>& spheres, int n)
{
    Vec3 lo = Vec3::Constant(1e9), hi = Vec3::Constant(-1e9);
    for (const auto& s : spheres)
    {
        lo = lo.cwiseMin(s.center - Vec3::Constant(s.radius));
        hi = hi.cwiseMax(s.center + Vec3::Constant(s.radius));
    }
    const Vec3 h = (hi - lo) / n;
    const Real dv = h.prod();
    Real m = 0;
    Vec3 first = Vec3::Zero();
    Mat3 second = Mat3::Zero();
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            for (int k = 0; k < n; ++k)
            {
                const Vec3 x = lo + h.cwiseProduct(Vec3(i + 0.5, j + 0.5, k + 0.5));
                bool inside = false;
                for (const auto& s : spheres)
                    inside |= (x - s.center).squaredNorm() <= s.radius * s.radius;
                if (!inside) continue;
                m += dv;
                first += dv * x;
                second += dv * x * x.transpose();
            }
    MassProperties mp;
    mp.volume = m;
    mp.centerOfMass = first / m;
    const Mat3 S = second - m * mp.centerOfMass * mp.centerOfMass.transpose();
    mp.inertiaAtCom = Mat3::Identity() * S.trace() - S;
    return mp;
}

void CheckAgainst(const MassProperties& got, const MassProperties& ref, Real scaleLength)
{
    CHECK(got.volume == Approx(ref.volume).epsilon(0.005));
    CHECK((got.centerOfMass - ref.centerOfMass).norm() < 0.005 * scaleLength);
    const Real Iref = ref.inertiaAtCom.norm();
    CHECK((got.inertiaAtCom - ref.inertiaAtCom).norm() < 0.005 * Iref);
}
} // namespace

TEST_CASE("Two-sphere clump with 37.47 % overlap matches voxel integration and the lens formula", "[clump]")
{
    const Real r = 0.0095, d = (2.0 - 0.3747) * r;
    const std::vector<TemplateSphere> s = {{Vec3(-0.5 * d, 0, 0), r}, {Vec3(0.5 * d, 0, 0), r}};
    const MassProperties mp = ComputeMassProperties(s);
    // Exact union volume: two spheres less one lens, V_lens = pi (4r + d)(2r - d)^2 / 12.
    const Real vLens = kPi * (4 * r + d) * (2 * r - d) * (2 * r - d) / 12.0;
    const Real vExact = 2 * 4.0 / 3.0 * kPi * r * r * r - vLens;
    CHECK(mp.volume == Approx(vExact).epsilon(1e-4));
    CheckAgainst(mp, Voxelise(s, 200), r);
    // Symmetric about x: principal moments are (Ixx, Iyy = Izz) with Ixx the smallest.
    CHECK(mp.principalMoments[1] == Approx(mp.principalMoments[2]).epsilon(1e-6));
    CHECK(mp.principalMoments[0] < mp.principalMoments[1]);
    CHECK(std::abs(mp.principalAxes.col(0).x()) == Approx(1.0).epsilon(1e-9));
}

TEST_CASE("Asymmetric three-sphere clump: mass, COM, full inertia tensor and principal frame", "[clump]")
{
    const std::vector<TemplateSphere> s = {
        {Vec3(0, 0, 0), 0.01}, {Vec3(0.012, 0.004, -0.002), 0.008}, {Vec3(-0.003, 0.011, 0.006), 0.006}};
    const MassProperties mp = ComputeMassProperties(s);
    CheckAgainst(mp, Voxelise(s, 200), 0.01);
    ClumpTemplate t("tri", s);
    // Body spheres live in the principal frame: their inertia there is diagonal.
    const Mat3 Ibody = mp.principalAxes.transpose() * mp.inertiaAtCom * mp.principalAxes;
    CHECK(std::abs(Ibody(0, 1)) < 1e-9 * Ibody.norm());
    CHECK(std::abs(Ibody(0, 2)) < 1e-9 * Ibody.norm());
    CHECK(mp.principalAxes.determinant() == Approx(1.0));
    const MassProperties body = ComputeMassProperties(t.BodySpheres());
    CHECK(body.centerOfMass.norm() < 1e-4 * 0.01);
    CHECK(body.inertiaAtCom.diagonal().isApprox(mp.principalMoments, 1e-3));
}

TEST_CASE("A single sphere is exact", "[clump]")
{
    const MassProperties mp = ComputeMassProperties({{Vec3(1, 2, 3), 0.5}});
    CHECK(mp.volume == Approx(4.0 / 3.0 * kPi * 0.125).epsilon(1e-14));
    CHECK(mp.inertiaAtCom(0, 0) == Approx(0.4 * mp.volume * 0.25).epsilon(1e-14));
}

TEST_CASE("Bad templates are rejected with the template's name", "[clump]")
{
    CHECK_THROWS_WITH(ClumpTemplate("bad", {{Vec3::Zero(), -1.0}}),
                      Catch::Contains("'bad'") && Catch::Contains("radius"));
    CHECK_THROWS_WITH(ClumpTemplate("empty", {}), Catch::Contains("at least one sphere"));
}
