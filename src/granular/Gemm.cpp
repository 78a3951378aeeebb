#include "granular/Gemm.h"

#include "core/Error.h"

namespace grit
{

const std::vector<GemmMaterial>& GemmMaterials()
{
    // Columns: e^p, mu_s^p, mu_r^p, gamma^p | e^g, mu_s^g, mu_r^g, gamma^g (gemm-materials.md).
    static const std::vector<GemmMaterial> k = {
        {"1507", {0.35, 0.92, 0.0, 4.5}, {0.5, 0.45, 0.15, 4.5}, true},
        {"1301", {0.15, 0.68, 0.0, 0.0}, {0.5, 0.45, 0.15, 0.0}, false},
        {"1311", {0.55, 0.68, 0.0, 0.0}, {0.5, 0.45, 0.15, 0.0}, false},
        {"1615", {0.55, 1.04, 0.0, 18.0}, {0.5, 0.45, 0.15, 18.0}, true},
        {"1706", {0.35, 1.16, 0.0, 0.0}, {0.5, 0.45, 0.15, 0.0}, false},
        {"1111", {0.55, 0.44, 0.0, 0.0}, {0.5, 0.45, 0.15, 0.0}, false},
        {"1501", {0.35, 0.92, 0.0, 18.0}, {0.5, 0.45, 0.15, 18.0}, true},
        {"1308", {0.35, 0.68, 0.0, 9.0}, {0.5, 0.45, 0.15, 9.0}, true},
        {"1105", {0.15, 0.44, 0.0, 18.0}, {0.5, 0.45, 0.15, 18.0}, true},
        {"1636", {0.75, 1.04, 0.05, 0.0}, {0.5, 0.45, 0.15, 0.0}, false},
    };
    return k;
}

const GemmMaterial& FindGemm(const std::string& name)
{
    std::string known;
    for (const auto& m : GemmMaterials())
    {
        if (m.name == name) return m;
        known += (known.empty() ? "" : ", ") + m.name;
    }
    Fail("unknown GEMM material '", name, "'; expected one of ", known);
}

GemmIds AddGemm(MaterialTable& table, const std::string& name)
{
    const GemmMaterial& g = FindGemm(name);
    MaterialProps p;
    p.name = "gemm" + name;
    p.poissonRatio = 0.25;
    p.density = 3300;
    p.youngsModulus = 2.0 * 1.0e7 * (1.0 + 0.25); // from G = 10 MPa
    GemmIds ids;
    ids.particle = table.Add(p);
    p.name += "_geometry";
    ids.geometry = table.Add(p);
    table.SetPair(ids.particle, ids.particle, g.particle);
    table.SetPair(ids.particle, ids.geometry, g.geometry);
    return ids;
}

} // namespace grit
