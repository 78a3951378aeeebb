// Mass properties of a closed triangle mesh of uniform density: volume, centre of mass, inertia.
#pragma once

#include "core/TriangleMesh.h"

namespace grit
{

struct MeshMass
{
    Real volume = 0;                  ///< m^3 (positive for outward-facing, counter-clockwise triangles)
    Vec3 centerOfMass = Vec3::Zero(); ///< m, in the mesh's frame
    Mat3 inertiaAtCom = Mat3::Zero(); ///< kg m^2 per kg/m^3 of density, about the centre of mass
};

/// Integrates over the solid the mesh encloses by summing signed tetrahedra from the origin to each
/// triangle (divergence theorem; the second moments of a tetrahedron as in Tonon, J. Math. Stat. 1,
/// 2004). Throws naming `source` if the mesh is not closed and consistently wound (volume <= 0).
MeshMass ComputeMeshMass(const TriangleMesh& mesh, const std::string& source);

} // namespace grit
