// Triangle meshes for the public API: a rigid body's surface, given in its body frame.
#pragma once

#include "grit/Types.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace grit
{

/// An indexed triangle mesh: vertices in m, triangles wound counter-clockwise seen from outside
/// (the side the soil is on).
struct Mesh
{
    std::vector<Vector3> vertices;
    std::vector<std::array<std::uint32_t, 3>> triangles;
};

/// Reads a mesh file (OBJ, STL, PLY and the other formats assimp reads) as grit's scenes do:
/// coincident vertices welded, degenerate triangles dropped; every coordinate multiplied by
/// `scale` (e.g. 0.001 for a CAD file in millimetres). Throws Error naming the file.
GRIT_API Mesh ReadMesh(const std::string& path, double scale = 1.0);

} // namespace grit
