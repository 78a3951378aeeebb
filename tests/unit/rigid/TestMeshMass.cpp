// Mass properties of closed meshes against closed forms: a box, and the paper's wheel as a cylinder.
#include "core/Error.h"
#include "rigid/MeshImport.h"
#include "rigid/MeshMass.h"

#include <catch2/catch.hpp>

using namespace grit;

namespace
{
// Box [0, a] x [0, b] x [0, c], outward counter-clockwise triangles.
TriangleMesh Box(Real a, Real b, Real c)
{
    TriangleMesh m;
    for (int k = 0; k < 8; ++k)
        m.vertices.emplace_back(k & 1 ? a : 0, k & 2 ? b : 0, k & 4 ? c : 0);
    const std::uint32_t q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                   {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& f : q)
    {
        m.triangles.push_back({f[0], f[1], f[2]});
        m.triangles.push_back({f[0], f[2], f[3]});
    }
    return m;
}
} // namespace

TEST_CASE("A box's volume, centre and inertia match the closed form", "[rigid][mass]")
{
    const Real a = 0.3, b = 0.5, c = 0.7;
    const MeshMass m = ComputeMeshMass(Box(a, b, c), "box");
    CHECK(m.volume == Approx(a * b * c).epsilon(1e-12));
    CHECK((m.centerOfMass - Vec3(a / 2, b / 2, c / 2)).norm() < 1e-12);
    const Real V = a * b * c;
    CHECK(m.inertiaAtCom(0, 0) == Approx(V * (b * b + c * c) / 12).epsilon(1e-12));
    CHECK(m.inertiaAtCom(1, 1) == Approx(V * (a * a + c * c) / 12).epsilon(1e-12));
    CHECK(m.inertiaAtCom(2, 2) == Approx(V * (a * a + b * b) / 12).epsilon(1e-12));
    CHECK(std::abs(m.inertiaAtCom(0, 1)) < 1e-14);
}

TEST_CASE("The paper's wheel mesh is a solid cylinder to its facet error", "[rigid][mass]")
{
    const TriangleMesh w = LoadMesh(GRIT_SOURCE_DIR "/meshes/wheel_smooth.obj");
    const MeshMass m = ComputeMeshMass(w, "wheel");
    const Real r = 0.26745, W = 0.1699, V = kPi * r * r * W;
    // 128 segments: the polygon's area is (128 / 2pi) sin(2pi / 128) of the circle's, 0.04 % less.
    CHECK(m.volume == Approx(V).epsilon(2e-3));
    CHECK(m.centerOfMass.norm() < 1e-6);
    CHECK(m.inertiaAtCom(1, 1) == Approx(V * r * r / 2).epsilon(3e-3));
    CHECK(m.inertiaAtCom(0, 0) == Approx(V * (3 * r * r + W * W) / 12).epsilon(3e-3));
}

TEST_CASE("An inside-out mesh is refused, naming it", "[rigid][mass]")
{
    TriangleMesh m = Box(1, 1, 1);
    for (auto& t : m.triangles)
        std::swap(t[1], t[2]);
    CHECK_THROWS_WITH(ComputeMeshMass(m, "inverted.obj"),
                      Catch::Contains("inverted.obj") && Catch::Contains("counter-clockwise"));
}
