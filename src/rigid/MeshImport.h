// Mesh import through assimp (OBJ, STL ASCII and binary, PLY, and what else assimp reads).
#pragma once

#include "core/TriangleMesh.h"

#include <string>

namespace grit
{

/// Applied on load, in this order: scale, then rotation, then translation.
struct MeshTransform
{
    Vec3 scale = Vec3::Ones(); ///< per-axis factor (a file in mm takes 0.001)
    Quat rotation = Quat::Identity();
    Vec3 translation = Vec3::Zero(); ///< m
};

/// What LoadMesh did besides reading.
struct MeshImportReport
{
    std::size_t weldedVertices = 0;      ///< duplicates merged
    std::size_t degenerateTriangles = 0; ///< dropped (zero area after welding), each warned about
};

/// Loads every mesh in `path` into one triangle mesh, welds vertices closer than `weldTolerance`
/// (m, after the transform), and drops degenerate triangles with a warning. Throws a GritError naming
/// the file for a missing, unreadable or empty file, or one with no triangles.
TriangleMesh LoadMesh(const std::string& path, const MeshTransform& transform = {}, Real weldTolerance = 1e-9,
                      MeshImportReport* report = nullptr);

/// Merges vertices closer than `tolerance` (m), renumbers triangles, drops triangles that lose an
/// edge or area (relative area below 1e-14 of the bounding box), and reports what it did.
MeshImportReport WeldAndClean(TriangleMesh& mesh, Real tolerance, const std::string& source);

} // namespace grit
