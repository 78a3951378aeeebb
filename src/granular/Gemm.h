// The ten EDEM GEMM sand materials of the paper (Table 2, as cleaned in shared/reference).
#pragma once

#include "granular/Material.h"

#include <string>
#include <vector>

namespace grit
{

/// One GEMM material: particle-particle (p) and particle-geometry (g) pair coefficients.
struct GemmMaterial
{
    std::string name; ///< e.g. "1311"
    PairProps particle, geometry;
    bool jkr = false; ///< gamma != 0: the paper used Hertz-Mindlin + JKR
};

/// All ten, in the paper's order. Common: nu = 0.25, rho = 3300 kg/m^3, G = 10 MPa (E = 25 MPa).
const std::vector<GemmMaterial>& GemmMaterials();
/// Looks one up by name ("1311"); throws listing the known names.
const GemmMaterial& FindGemm(const std::string& name);

/// Ids of a GEMM setup in a MaterialTable.
struct GemmIds
{
    MaterialId particle, geometry;
};
/// Adds "gemm<name>" (particle) and "gemm<name>_geometry" (walls, same elastic constants; the paper
/// does not give the geometry's) with their pairs.
GemmIds AddGemm(MaterialTable& table, const std::string& name);

} // namespace grit
