#include "rigid/MeshImport.h"

#include "core/Error.h"
#include "core/Log.h"

#include <algorithm>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>

namespace grit
{

MeshImportReport WeldAndClean(TriangleMesh& mesh, Real tolerance, const std::string& source)
{
    MeshImportReport report;
    // Weld by snapping to a grid of cell `tolerance` and comparing within the 27 neighbouring
    // cells, so that points closer than the tolerance merge wherever they fall.
    const Real cell = std::max(tolerance, 1e-300);
    std::map<std::tuple<long long, long long, long long>, std::vector<std::uint32_t>> grid;
    std::vector<std::uint32_t> remap(mesh.vertices.size());
    std::vector<Vec3> kept;
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
    {
        const Vec3& x = mesh.vertices[v];
        const long long cx = std::llround(x.x() / cell), cy = std::llround(x.y() / cell),
                        cz = std::llround(x.z() / cell);
        long found = -1;
        for (long long dx = -1; dx <= 1 && found < 0; ++dx)
            for (long long dy = -1; dy <= 1 && found < 0; ++dy)
                for (long long dz = -1; dz <= 1 && found < 0; ++dz)
                {
                    auto it = grid.find({cx + dx, cy + dy, cz + dz});
                    if (it == grid.end()) continue;
                    for (std::uint32_t k : it->second)
                        if ((kept[k] - x).norm() <= tolerance)
                        {
                            found = long(k);
                            break;
                        }
                }
        if (found >= 0)
        {
            remap[v] = std::uint32_t(found);
            ++report.weldedVertices;
            continue;
        }
        remap[v] = std::uint32_t(kept.size());
        grid[{cx, cy, cz}].push_back(std::uint32_t(kept.size()));
        kept.push_back(x);
    }
    Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
    for (const Vec3& x : kept)
    {
        lo = lo.cwiseMin(x);
        hi = hi.cwiseMax(x);
    }
    const Real diag = kept.empty() ? 0.0 : (hi - lo).norm();
    std::vector<std::array<std::uint32_t, 3>> tris;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    {
        std::array<std::uint32_t, 3> f = {remap[mesh.triangles[t][0]], remap[mesh.triangles[t][1]],
                                          remap[mesh.triangles[t][2]]};
        const Real area = 0.5 * (kept[f[1]] - kept[f[0]]).cross(kept[f[2]] - kept[f[0]]).norm();
        if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2] || area <= 1e-14 * diag * diag)
        {
            ++report.degenerateTriangles;
            Log(LogLevel::Warning, "mesh '", source, "': dropped degenerate triangle ", t, " (area ", area,
                " m^2)");
            continue;
        }
        tris.push_back(f);
    }
    mesh.vertices.swap(kept);
    mesh.triangles.swap(tris);
    return report;
}

namespace
{
// A PLY header states its element counts; one that declares more vertices or faces than the file's
// bytes can hold (each takes at least 3 bytes, binary or ASCII) is refused at once, before the
// importer sizes its buffers by it (a header claiming 1e9 vertices took it half a minute).
void RequirePlausiblePlyHeader(const std::string& path, std::uintmax_t bytes)
{
    std::ifstream in(path, std::ios::binary);
    std::string line;
    if (!std::getline(in, line) || line.rfind("ply", 0) != 0) return; // not PLY: the importer decides
    for (int k = 0; k < 1000 && std::getline(in, line); ++k)
    {
        if (line.rfind("end_header", 0) == 0) return;
        std::istringstream words(line);
        std::string keyword, element;
        double count = 0;
        if (words >> keyword >> element >> count && keyword == "element" && count * 3 > double(bytes))
            Fail("mesh file '", path, "': its PLY header declares ", count, " ", element,
                 " elements, more than its ", bytes, " bytes can hold (a damaged or truncated file)");
    }
}
} // namespace

TriangleMesh LoadMesh(const std::string& path, const MeshTransform& tf, Real weldTolerance,
                      MeshImportReport* report)
{
    namespace fs = std::filesystem;
    Require(fs::exists(path), "mesh file '", path, "': does not exist");
    Require(fs::is_regular_file(path), "mesh file '", path, "': is not a regular file");
    {
        std::ifstream probe(path, std::ios::binary);
        Require(bool(probe), "mesh file '", path, "': cannot be opened for reading");
    }
    Require(fs::file_size(path) > 0, "mesh file '", path, "': is empty");
    RequirePlausiblePlyHeader(path, fs::file_size(path));
    Require(tf.scale.allFinite() && (tf.scale.array() != 0).all(), "mesh file '", path,
            "': scale must be three finite non-zero numbers");
    Assimp::Importer importer;
    // Triangulate polygons; welding is ours (with a tolerance), so no JoinIdenticalVertices here.
    const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_SortByPType);
    Require(scene != nullptr, "mesh file '", path, "': cannot be read (", importer.GetErrorString(),
            "); expected OBJ, STL or PLY with triangles");
    TriangleMesh mesh;
    const Mat3 R = tf.rotation.normalized().toRotationMatrix();
    for (unsigned m = 0; m < scene->mNumMeshes; ++m)
    {
        const aiMesh* am = scene->mMeshes[m];
        const std::uint32_t base = std::uint32_t(mesh.vertices.size());
        for (unsigned v = 0; v < am->mNumVertices; ++v)
        {
            const aiVector3D& p = am->mVertices[v];
            // A NaN vertex would pass the welding and make its triangles "degenerate" far from here.
            Require(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z), "mesh file '", path,
                    "': a vertex is not finite (", p.x, ", ", p.y, ", ", p.z, ")");
            mesh.vertices.push_back(R * Vec3(p.x, p.y, p.z).cwiseProduct(tf.scale) + tf.translation);
        }
        for (unsigned f = 0; f < am->mNumFaces; ++f)
            if (am->mFaces[f].mNumIndices == 3)
                mesh.triangles.push_back({base + am->mFaces[f].mIndices[0], base + am->mFaces[f].mIndices[1],
                                          base + am->mFaces[f].mIndices[2]});
    }
    // A mirroring scale turns the winding inside out; flip it back so normals keep their side.
    if (tf.scale.prod() < 0)
        for (auto& t : mesh.triangles)
            std::swap(t[1], t[2]);
    Require(!mesh.triangles.empty(), "mesh file '", path, "': holds no triangles");
    const MeshImportReport r = WeldAndClean(mesh, weldTolerance, path);
    Require(!mesh.triangles.empty(), "mesh file '", path, "': every triangle is degenerate");
    if (report) *report = r;
    return mesh;
}

} // namespace grit
