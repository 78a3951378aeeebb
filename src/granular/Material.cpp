#include "granular/Material.h"

#include "core/Error.h"
#include "granular/ContactParts.h"

#include <cmath>

namespace grit
{

Real DampingRatioFromRestitution(Real e)
{
    // Eq. 6 of the paper; beta -> 0 as e -> 1.
    const Real l = std::log(e);
    return -l / std::sqrt(l * l + kPi * kPi);
}

MaterialId MaterialTable::Add(const MaterialProps& props)
{
    const std::string who = "material '" + props.name + "'";
    Require(!props.name.empty(), "material: name must be a non-empty string");
    for (const auto& m : mMaterials)
        Require(m.name != props.name, who, ": defined twice");
    Require(std::isfinite(props.poissonRatio) && props.poissonRatio >= 0 && props.poissonRatio < 0.5, who,
            ": poisson_ratio must be a number in [0, 0.5), got ", props.poissonRatio);
    if (!props.rigid)
        Require(std::isfinite(props.youngsModulus) && props.youngsModulus > 0, who,
                ": youngs_modulus must be a positive number in Pa, got ", props.youngsModulus);
    Require(std::isfinite(props.density) && props.density >= 0, who,
            ": density must be a non-negative number in kg/m^3, got ", props.density);
    const std::size_t old = mMaterials.size();
    mMaterials.push_back(props);
    Resize(old);
    return static_cast<MaterialId>(old);
}

void MaterialTable::Resize(std::size_t oldCount)
{
    const std::size_t n = mMaterials.size();
    std::vector<PairCoeffs> pairs(n * n);
    std::vector<char> set(n * n, 0);
    for (std::size_t a = 0; a < oldCount; ++a)
        for (std::size_t b = 0; b < oldCount; ++b)
        {
            pairs[a * n + b] = mPairs[a * oldCount + b];
            set[a * n + b] = mPairSet[a * oldCount + b];
        }
    mPairs.swap(pairs);
    mPairSet.swap(set);
}

void MaterialTable::SetPair(MaterialId a, MaterialId b, const PairProps& p)
{
    Require(a < Count() && b < Count(), "material pair: unknown material id");
    const std::string who = "material pair ('" + mMaterials[a].name + "', '" + mMaterials[b].name + "')";
    Require(std::isfinite(p.restitution) && p.restitution > 0 && p.restitution <= 1, who,
            ": restitution must be a number in (0, 1], got ", p.restitution);
    Require(std::isfinite(p.staticFriction) && p.staticFriction >= 0, who,
            ": static_friction must be a non-negative number, got ", p.staticFriction);
    Require(std::isfinite(p.rollingFriction) && p.rollingFriction >= 0, who,
            ": rolling_friction must be a non-negative number, got ", p.rollingFriction);
    Require(std::isfinite(p.surfaceEnergy) && p.surfaceEnergy >= 0, who,
            ": surface_energy must be a non-negative number in J/m^2, got ", p.surfaceEnergy);
    const MaterialProps& A = mMaterials[a];
    const MaterialProps& B = mMaterials[b];
    Require(!(A.rigid && B.rigid), who, ": both materials are rigid; one side must deform");

    // Eq. 3 and Mindlin's shear counterpart; a rigid side contributes nothing.
    auto invE = [](const MaterialProps& m)
    { return m.rigid ? 0.0 : (1.0 - m.poissonRatio * m.poissonRatio) / m.youngsModulus; };
    auto invG = [](const MaterialProps& m)
    { return m.rigid ? 0.0 : (2.0 - m.poissonRatio) / m.ShearModulus(); };
    PairCoeffs c;
    c.Estar = 1.0 / (invE(A) + invE(B));
    c.Gstar = 1.0 / (invG(A) + invG(B));
    c.beta = DampingRatioFromRestitution(p.restitution);
    // Damping prefactors so the inner loop needs one square root: sqrt(S m*) = sqrt(2 E* a m*).
    c.dampN = 2.0 * std::sqrt(5.0 / 6.0) * c.beta * std::sqrt(2.0 * c.Estar);
    c.dampT = 2.0 * std::sqrt(5.0 / 6.0) * c.beta * std::sqrt(8.0 * c.Gstar);
    c.mus = p.staticFriction;
    c.mur = p.rollingFriction;
    c.gamma = p.surfaceEnergy;
    // JKR constants of the pair (Eqs. 12-13), so a contact needs no square root for them.
    c.jkrC = parts::Jkr::CohesionConstant(c.gamma, c.Estar);
    c.jkrPull = 4.0 * std::sqrt(kPi * c.gamma * c.Estar);
    c.props = p;
    const std::size_t n = Count();
    mPairs[a * n + b] = c;
    mPairs[b * n + a] = c;
    mPairSet[a * n + b] = mPairSet[b * n + a] = 1;
}

MaterialId MaterialTable::Find(const std::string& name) const
{
    for (std::size_t k = 0; k < mMaterials.size(); ++k)
        if (mMaterials[k].name == name) return static_cast<MaterialId>(k);
    Fail("unknown material '", name, "'");
}

bool MaterialTable::HasPair(MaterialId a, MaterialId b) const
{
    return a < Count() && b < Count() && mPairSet[a * Count() + b];
}

const PairCoeffs& MaterialTable::Pair(MaterialId a, MaterialId b) const
{
    Require(HasPair(a, b), "no interaction defined for material pair ('",
            a < Count() ? mMaterials[a].name : "?", "', '", b < Count() ? mMaterials[b].name : "?", "')");
    return mPairs[a * Count() + b];
}

} // namespace grit
