// A plain indexed triangle mesh (positions in metres), shared by mesh import, rigid bodies and the
// particle-mesh coupling.
#pragma once

#include "core/Types.h"

#include <array>
#include <cstdint>
#include <vector>

namespace grit
{

struct TriangleMesh
{
    std::vector<Vec3> vertices;                          ///< m
    std::vector<std::array<std::uint32_t, 3>> triangles; ///< counter-clockwise seen from the normal side

    /// Unit normal of triangle t (from the winding).
    Vec3 Normal(std::size_t t) const
    {
        const auto& f = triangles[t];
        return (vertices[f[1]] - vertices[f[0]]).cross(vertices[f[2]] - vertices[f[0]]).normalized();
    }
    /// Area of triangle t, m^2.
    Real Area(std::size_t t) const
    {
        const auto& f = triangles[t];
        return 0.5 * (vertices[f[1]] - vertices[f[0]]).cross(vertices[f[2]] - vertices[f[0]]).norm();
    }
};

} // namespace grit
