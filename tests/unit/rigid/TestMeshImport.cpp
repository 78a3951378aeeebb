// Mesh import: OBJ, STL (ASCII and binary) and PLY, transform on load, welding, degenerate
// triangles, and clear errors.
#include "core/Error.h"
#include "core/Log.h"
#include "rigid/MeshImport.h"

#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>

using namespace grit;
namespace fs = std::filesystem;

namespace
{
fs::path TempDir()
{
    const fs::path d = fs::temp_directory_path() / "grit_mesh_import_test";
    fs::create_directories(d);
    return d;
}

std::string Write(const std::string& name, const std::string& text)
{
    const fs::path p = TempDir() / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
}

// A unit square in z = 0 as two triangles, normals +z.
const char* kSquareStlAscii =
    "solid sq\n"
    "facet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n  vertex 1 1 0\n"
    " endloop\nendfacet\n"
    "facet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 1 0\n  vertex 0 1 0\n"
    " endloop\nendfacet\nendsolid sq\n";

std::string BinaryStl()
{
    std::string s(80, ' ');
    const std::uint32_t n = 2;
    s.append(reinterpret_cast<const char*>(&n), 4);
    const float tris[2][12] = {{0, 0, 1, 0, 0, 0, 1, 0, 0, 1, 1, 0}, {0, 0, 1, 0, 0, 0, 1, 1, 0, 0, 1, 0}};
    for (const auto& t : tris)
    {
        s.append(reinterpret_cast<const char*>(t), sizeof t);
        s.append(2, '\0');
    }
    return s;
}

void CheckSquare(const TriangleMesh& m, const Vec3& normal = Vec3::UnitZ())
{
    REQUIRE(m.triangles.size() == 2);
    CHECK(m.vertices.size() == 4);
    CHECK(m.Normal(0).isApprox(normal));
    CHECK(m.Normal(1).isApprox(normal));
    CHECK(m.Area(0) + m.Area(1) == Approx(1.0));
}
} // namespace

TEST_CASE("OBJ, ASCII STL, binary STL and PLY load the same welded square", "[mesh]")
{
    SetLogLevel(LogLevel::Error);
    MeshImportReport r;
    CheckSquare(LoadMesh(Write("sq.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n")));
    CheckSquare(LoadMesh(Write("sq_ascii.stl", kSquareStlAscii), {}, 1e-9, &r));
    CHECK(r.weldedVertices == 2); // STL repeats shared corners
    CheckSquare(LoadMesh(Write("sq_bin.stl", BinaryStl())));
    CheckSquare(LoadMesh(Write("sq.ply", "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\n"
                                         "property float y\nproperty float z\nelement face 2\n"
                                         "property list uchar int vertex_indices\nend_header\n"
                                         "0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n")));
    SetLogLevel(LogLevel::Info);
}

TEST_CASE("Scale, rotation and translation apply on load; a mirror keeps normals outward", "[mesh]")
{
    MeshTransform t;
    t.scale = Vec3::Constant(0.001); // a file in millimetres
    t.rotation = Quat(Eigen::AngleAxis<Real>(kPi / 2, Vec3::UnitX()));
    t.translation = Vec3(1, 2, 3);
    const TriangleMesh m =
        LoadMesh(Write("sq_mm.obj", "v 0 0 0\nv 1000 0 0\nv 1000 1000 0\nv 0 1000 0\nf 1 2 3\nf 1 3 4\n"), t);
    // A quarter turn about x takes the +z normal to -y, and (1000, 1000, 0) mm to (1, 0, 1) m.
    CheckSquare(m, -Vec3::UnitY());
    bool found = false;
    for (const Vec3& v : m.vertices)
        found |= (v - Vec3(2, 2, 4)).norm() < 1e-12;
    CHECK(found);
    MeshTransform mirror;
    mirror.scale = Vec3(1, 1, -1);
    const TriangleMesh mm = LoadMesh(Write("sq_m.obj", "v 0 0 1\nv 1 0 1\nv 1 1 1\nf 1 2 3\n"), mirror);
    CHECK(mm.Normal(0).isApprox(-Vec3::UnitZ())); // the mirrored surface faces the mirrored way
}

TEST_CASE("Duplicate vertices weld within the tolerance; degenerate triangles are dropped", "[mesh]")
{
    SetLogLevel(LogLevel::Error);
    MeshImportReport r;
    const TriangleMesh m =
        LoadMesh(Write("dup.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 1e-12 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 0.5 0\n"
                                  "f 1 2 3\nf 4 5 6\nf 1 7 3\n"),
                 {}, 1e-9, &r);
    SetLogLevel(LogLevel::Info);
    CHECK(r.weldedVertices >= 2);      // assimp may also split shared corners, which weld back
    CHECK(r.degenerateTriangles == 1); // (0,0,0), (0.5,0.5,0), (1,1,0) are collinear
    CHECK(m.triangles.size() == 2);
    CHECK(m.vertices.size() == 5);
}

TEST_CASE("Missing, empty, unreadable, triangle-free and non-finite files give errors naming the file",
          "[mesh]")
{
    CHECK_THROWS_WITH(LoadMesh("/nonexistent/wheel.obj"),
                      Catch::Contains("/nonexistent/wheel.obj") && Catch::Contains("does not exist"));
    CHECK_THROWS_WITH(LoadMesh(Write("empty.obj", "")),
                      Catch::Contains("empty.obj") && Catch::Contains("empty"));
    CHECK_THROWS_WITH(LoadMesh(Write("junk.stl", "this is not a mesh at all\x01\x02")),
                      Catch::Contains("junk.stl"));
    CHECK_THROWS_WITH(LoadMesh(Write("points.obj", "v 0 0 0\nv 1 0 0\n")), Catch::Contains("points.obj"));
    CHECK_THROWS_AS(LoadMesh(TempDir().string()), GritError);
    CHECK_THROWS_WITH(LoadMesh(Write("nan.obj", "v 0 0 0\nv 1 0 nan\nv 0 1 0\nf 1 2 3\n")),
                      Catch::Contains("nan.obj") && Catch::Contains("not finite"));
    // A header claiming a billion vertices in a file of a hundred bytes: refused at once.
    CHECK_THROWS_WITH(
        LoadMesh(Write("huge.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000\n"
                                   "property float x\nproperty float y\nproperty float z\n"
                                   "element face 1\nproperty list uchar int vertex_indices\n"
                                   "end_header\n")),
        Catch::Contains("huge.ply") && Catch::Contains("declares 1e+09 vertex elements"));
}

TEST_CASE("The shipped wheel mesh is closed with the paper's radius to 0.1 mm", "[mesh]")
{
    const TriangleMesh m = LoadMesh(GRIT_SOURCE_DIR "/meshes/wheel_smooth.obj");
    Real rMin = 1e9, rMax = 0, volume = 0;
    for (const Vec3& v : m.vertices)
        if (std::abs(std::abs(v.y()) - 0.1699 / 2) < 1e-6 && std::hypot(v.x(), v.z()) > 0.1)
            rMax = std::max(rMax, std::hypot(v.x(), v.z()));
    for (std::size_t t = 0; t < m.triangles.size(); ++t)
    {
        const auto& f = m.triangles[t];
        volume += m.vertices[f[0]].dot(m.vertices[f[1]].cross(m.vertices[f[2]])) / 6;
        // Facet midpoints of the tread lie closest to the axis.
        const Vec3 c = (m.vertices[f[0]] + m.vertices[f[1]] + m.vertices[f[2]]) / 3;
        if (std::abs(m.Normal(t).y()) < 1e-6)
        {
            const Vec3 e = m.vertices[f[1]] - m.vertices[f[0]];
            const Vec3 mid = m.vertices[f[0]] + 0.5 * e;
            rMin = std::min(rMin, std::hypot(mid.x(), mid.z()));
            (void)c;
        }
    }
    CHECK(rMax == Approx(0.5349 / 2).epsilon(1e-6)); // assimp reads single precision
    CHECK(rMax - rMin < 1e-4);
    CHECK(volume > 0); // outward normals
    CHECK(volume == Approx(kPi * 0.26745 * 0.26745 * 0.1699).epsilon(1e-3));
}
