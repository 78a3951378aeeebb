// Sphere-triangle contacts: a mesh surface must act exactly like the analytic surface it represents.
#include "Helpers.h"
#include "core/Random.h"
#include "granular/MeshWall.h"

#include <catch2/catch.hpp>

using namespace grit;
using namespace grit::test;

namespace
{
// The square [-L, L]^2 in the plane z = 0, normal +z: two triangles (n = 1) or an n x n grid of
// quads with jittered interior vertices, each split along a random diagonal (irregular).
TriangleMesh Square(Real L, int n, std::uint64_t seed)
{
    TriangleMesh m;
    Random rng(seed);
    const Real h = 2 * L / n;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i)
        {
            Vec3 p(-L + i * h, -L + j * h, 0);
            if (i > 0 && i < n && j > 0 && j < n)
                p += Vec3(rng.Uniform(-0.3, 0.3) * h, rng.Uniform(-0.3, 0.3) * h, 0);
            m.vertices.push_back(p);
        }
    auto id = [n](int i, int j) { return std::uint32_t(j * (n + 1) + i); };
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
        {
            const std::uint32_t a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
            if (n == 1 || rng.Uniform() < 0.5)
            {
                m.triangles.push_back({a, b, c});
                m.triangles.push_back({a, c, d});
            }
            else
            {
                m.triangles.push_back({a, b, d});
                m.triangles.push_back({b, c, d});
            }
        }
    return m;
}

struct Rig
{
    Scene s;
    MaterialId m = 0, wall = 0;
};

Rig MakeRig(Real r, const Vec3& g, Real mu = 0.3, Real e = 0.5)
{
    Rig rig{MakeScene(r, g), 0, 0};
    auto& w = *rig.s.world;
    rig.m = w.Materials().Add(Elastic("m", 1e8, 0.25, 2500));
    rig.wall = w.Materials().Add(Rigid("wall"));
    w.Materials().SetPair(rig.m, rig.m, Pair(e, mu));
    w.Materials().SetPair(rig.m, rig.wall, Pair(e, mu));
    w.SetContactModel(HertzMindlin());
    return rig;
}

// Runs a sphere from (x, v, w) on the surface given by `addSurface` and returns its trajectory.
template <typename Surface>
std::vector<Vec3> Trajectory(Surface addSurface, const Vec3& x, const Vec3& v, const Vec3& wz, int steps,
                             std::vector<Real>* fz = nullptr)
{
    const Real r = 0.01;
    Rig rig = MakeRig(r, Vec3(0, 0, -9.81));
    auto& w = *rig.s.world;
    addSurface(w, rig.wall);
    w.AddClump(rig.s.sphere, x, Quat::Identity(), 1, rig.m, v, wz);
    w.SetTimeStepFraction(0.2);
    std::vector<Vec3> out;
    for (int k = 0; k < steps; ++k)
    {
        w.Step();
        out.push_back(w.Particles().position[0]);
        if (fz) fz->push_back(w.WallForce(0).z());
    }
    return out;
}

Real MaxDifference(const std::vector<Vec3>& a, const std::vector<Vec3>& b)
{
    Real d = 0;
    for (std::size_t k = 0; k < a.size(); ++k)
        d = std::max(d, (a[k] - b[k]).norm());
    return d;
}
} // namespace

TEST_CASE("Closest point on a triangle and its feature", "[mesh-contact]")
{
    const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
    TriangleFeature f;
    CHECK(ClosestPointOnTriangle(Vec3(0.2, 0.2, 1), a, b, c, f).isApprox(Vec3(0.2, 0.2, 0)));
    CHECK(f == TriangleFeature::Face);
    CHECK(ClosestPointOnTriangle(Vec3(0.5, -1, 1), a, b, c, f).isApprox(Vec3(0.5, 0, 0)));
    CHECK(f == TriangleFeature::Edge);
    CHECK(ClosestPointOnTriangle(Vec3(2, 2, 0), a, b, c, f).isApprox(Vec3(0.5, 0.5, 0)));
    CHECK(f == TriangleFeature::Edge);
    CHECK(ClosestPointOnTriangle(Vec3(-1, -1, 3), a, b, c, f).isApprox(a));
    CHECK(f == TriangleFeature::Vertex);
}

TEST_CASE("A sphere resting on a plane, two triangles or an irregular triangulation feels the same force",
          "[mesh-contact]")
{
    const Real r = 0.01;
    // Positions: inside a face, on the shared diagonal of the two-triangle square, on a grid vertex.
    for (const Vec3& at : {Vec3(0.013, -0.021, 0), Vec3(0.0, 0.0, 0), Vec3(0.05, 0.05, 0)})
    {
        const Vec3 x = at + Vec3(0, 0, 0.999 * r);
        auto plane = [](GranularWorld& w, MaterialId m)
        { w.AddWall(std::make_unique<PlaneWall>(Vec3::Zero(), Vec3::UnitZ(), m)); };
        auto two = [](GranularWorld& w, MaterialId m)
        { w.AddWall(std::make_unique<MeshWall>(Square(0.2, 1, 1), m)); };
        auto fine = [](GranularWorld& w, MaterialId m)
        { w.AddWall(std::make_unique<MeshWall>(Square(0.2, 40, 5), m)); };
        auto regular = [](GranularWorld& w, MaterialId m)
        {
            TriangleMesh sq = Square(0.2, 4, 9); // vertices at multiples of 0.1: (0.05, 0.05) is interior...
            w.AddWall(std::make_unique<MeshWall>(sq, m));
        };
        std::vector<Real> f0, f1, f2, f3;
        const auto p0 = Trajectory(plane, x, Vec3::Zero(), Vec3::Zero(), 400, &f0);
        const auto p1 = Trajectory(two, x, Vec3::Zero(), Vec3::Zero(), 400, &f1);
        const auto p2 = Trajectory(fine, x, Vec3::Zero(), Vec3::Zero(), 400, &f2);
        const auto p3 = Trajectory(regular, x, Vec3::Zero(), Vec3::Zero(), 400, &f3);
        INFO("sphere above " << at.transpose());
        for (std::size_t k = 0; k < f0.size(); ++k)
        {
            CHECK(f1[k] == Approx(f0[k]).epsilon(1e-9).margin(1e-12));
            CHECK(f2[k] == Approx(f0[k]).epsilon(1e-9).margin(1e-12));
            CHECK(f3[k] == Approx(f0[k]).epsilon(1e-9).margin(1e-12));
        }
        CHECK(MaxDifference(p0, p1) < 1e-12);
        CHECK(MaxDifference(p0, p2) < 1e-12);
    }
}

TEST_CASE("The shadow rule: one contact on a flat region or shared vertex, one per face in a corner",
          "[mesh-contact]")
{
    // A vertex shared by many triangles of a fan, exactly below the sphere.
    MeshWall fan(Square(0.2, 40, 5), 0);
    WallContactGeometry g[8];
    CHECK(fan.Query(Vec3(-0.2 + 20 * 0.01, -0.2 + 20 * 0.01, 0.0099), 0.01, 0.001, g, 8) == 1);
    // A concave corner: floor and wall of a box mesh.
    TriangleMesh box;
    box.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {0, 1, 1}};
    box.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 3, 5}, {0, 5, 4}}; // floor (+z), wall x = 0 (+x)
    MeshWall corner(box, 0);
    const int n = corner.Query(Vec3(0.0099, 0.5, 0.0099), 0.01, 0.0, g, 8);
    REQUIRE(n == 2);
    CHECK(std::abs(g[0].normal.dot(g[1].normal)) < 1e-12);
    CHECK(g[0].overlap == Approx(1e-4).epsilon(1e-9));
}

TEST_CASE("A sphere rolling across many triangle edges: no force spike, same motion as on a plane",
          "[mesh-contact]")
{
    const Real r = 0.01;
    const Vec3 x(-0.15, 0.003, r - 4.5e-6), v(0.5, 0.1, 0),
        wz(-0.1 / r, 0.5 / r, 0); // rolling along (0.5, 0.1)
    auto plane = [](GranularWorld& w, MaterialId m)
    { w.AddWall(std::make_unique<PlaneWall>(Vec3::Zero(), Vec3::UnitZ(), m)); };
    auto fine = [](GranularWorld& w, MaterialId m)
    { w.AddWall(std::make_unique<MeshWall>(Square(0.2, 40, 11), m)); };
    std::vector<Real> f0, f1;
    const auto p0 = Trajectory(plane, x, v, wz, 6000, &f0);
    const auto p1 = Trajectory(fine, x, v, wz, 6000, &f1);
    const Real weight = 2500 * 4.0 / 3.0 * kPi * r * r * r * 9.81;
    Real worst = 0;
    for (std::size_t k = 3000; k < f1.size(); ++k) // after the start-up bounce has died away
        worst = std::max(worst, std::abs(-f1[k] - weight) / weight); // f1: force on the wall
    INFO("f at the worst: " << worst);
    CHECK(worst < 0.01);
    CHECK(MaxDifference(p0, p1) < 1e-9);
    CHECK(p1.back().x() > 0.0); // it crossed many triangles (edges 1 cm apart)
}

TEST_CASE("Rebound in a closed mesh box equals rebound in the analytic box; grazing gains no energy",
          "[mesh-contact]")
{
    const Real r = 0.01;
    auto planes = [](GranularWorld& w, MaterialId m)
    {
        for (auto& p : MakeBoxWalls(Vec3(-0.1, -0.1, 0), Vec3(0.1, 0.1, 0.2), m, true))
            w.AddWall(std::move(p));
    };
    auto mesh = [](GranularWorld& w, MaterialId m)
    {
        // Closed box with inward normals, 12 triangles.
        TriangleMesh b;
        for (int k = 0; k < 8; ++k)
            b.vertices.push_back(Vec3(k & 1 ? 0.1 : -0.1, k & 2 ? 0.1 : -0.1, k & 4 ? 0.2 : 0.0));
        b.triangles = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                       {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
        // Wind every triangle so its normal faces the inside.
        for (std::size_t t = 0; t < b.triangles.size(); ++t)
        {
            const Vec3 centre(0, 0, 0.1);
            if (b.Normal(t).dot(centre - b.vertices[b.triangles[t][0]]) < 0)
                std::swap(b.triangles[t][1], b.triangles[t][2]);
        }
        w.AddWall(std::make_unique<MeshWall>(b, m));
    };
    const Vec3 x(0.02, -0.03, 0.1), v(0.7, 0.4, -1.2);
    const auto a = Trajectory(planes, x, v, Vec3::Zero(), 5000);
    const auto b = Trajectory(mesh, x, v, Vec3::Zero(), 5000);
    CHECK(MaxDifference(a, b) < 1e-6);

    // Grazing impact, frictionless and elastic, on a fine irregular triangulation.
    Rig rig = MakeRig(r, Vec3::Zero(), 0.0, 1.0);
    auto& w = *rig.s.world;
    w.AddWall(std::make_unique<MeshWall>(Square(0.3, 60, 3), rig.wall));
    w.AddClump(rig.s.sphere, Vec3(-0.25, 0.01, 1.0005 * r), Quat::Identity(), 1, rig.m,
               Vec3(1.0, 0.05, -0.002));
    w.SetTimeStepFraction(0.1);
    const Real e0 = 0.5 * w.Particles().mass[0] * (1.0 + 0.0025 + 4e-6);
    w.Step(std::size_t(0.4 / w.TimeStep()));
    CHECK(w.KineticEnergy() <= e0 * (1 + 1e-9));
    CHECK(w.KineticEnergy() == Approx(e0).epsilon(1e-6));
}

TEST_CASE("A mesh plane sliding under a resting sphere drags it with mu m g", "[mesh-contact]")
{
    const Real r = 0.01, mu = 0.3, g = 9.81, belt = 0.5;
    Rig rig = MakeRig(r, Vec3(0, 0, -g), mu);
    auto& w = *rig.s.world;
    auto mesh = std::make_unique<MeshWall>(Square(0.5, 10, 2), rig.wall);
    MeshWall* plane = mesh.get();
    w.AddWall(std::move(mesh));
    // The sphere cannot roll freely into the belt's speed at once; hold its spin with a large inertia?
    // No: measure the friction force during the sliding phase, where it is mu m g exactly.
    w.AddClump(rig.s.sphere, Vec3(0, 0, r - 4.5e-6), Quat::Identity(), 1, rig.m);
    w.SetTimeStepFraction(0.2);
    const Real mass = w.Particles().mass[0];
    Real x = 0;
    w.Step(200); // settle
    int sliding = 0;
    for (int k = 0; k < 200; ++k)
    {
        x += belt * w.TimeStep();
        plane->SetPose(Vec3(x, 0, 0), Quat::Identity(), Vec3(belt, 0, 0));
        w.Step();
        const Real slip = belt - (w.Particles().velocity[0].x() - w.Particles().angularVelocity[0].y() * r);
        if (k > 20 && slip > 0.01)
        {
            CHECK(w.WallForce(0).x() == Approx(-mu * mass * g).epsilon(0.01));
            ++sliding;
        }
    }
    CHECK(sliding > 100);
    CHECK(w.Particles().velocity[0].x() > 0);
}
