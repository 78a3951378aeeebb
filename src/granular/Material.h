// Materials and material pairs of the granular engine (paper Table 2, Eqs. 2-3, 6).
#pragma once

#include "core/Types.h"

#include <string>
#include <vector>

namespace grit
{

/// Bulk properties of one material. A rigid material (walls) has infinite moduli: 1/E = 1/G = 0.
struct MaterialProps
{
    std::string name;
    Real youngsModulus = 0; ///< E, Pa (ignored when rigid)
    Real poissonRatio = 0;  ///< nu, dimensionless, in [0, 0.5)
    Real density = 0;       ///< solid density rho, kg/m^3 (particles only; walls may give 0)
    bool rigid = false;     ///< true: does not deform (1/E = 1/G = 0)

    /// Shear modulus G = E / (2 (1 + nu)), Pa.
    Real ShearModulus() const { return youngsModulus / (2.0 * (1.0 + poissonRatio)); }
};

/// Interaction coefficients of a pair of materials (the paper's per-pair columns of Table 2).
struct PairProps
{
    Real restitution = 0;     ///< e, in (0, 1]
    Real staticFriction = 0;  ///< mu_s, >= 0
    Real rollingFriction = 0; ///< mu_r, >= 0 (dimensionless, EDEM "standard" rolling model, Eq. 11)
    Real surfaceEnergy = 0;   ///< gamma, J/m^2 (JKR, Eqs. 12-13; the paper's convention, w = 2 gamma)
};

/// Derived per-pair constants the contact laws read in their inner loop.
struct PairCoeffs
{
    Real Estar = 0;   ///< equivalent Young's modulus E*, Pa (Eq. 3)
    Real Gstar = 0;   ///< equivalent shear modulus G*, Pa: 1/G* = (2-nu1)/G1 + (2-nu2)/G2 (Mindlin)
    Real beta = 0;    ///< damping ratio of Eq. 6, -ln e / sqrt(ln^2 e + pi^2), dimensionless, >= 0
    Real dampN = 0;   ///< 2 sqrt(5/6) beta sqrt(2 E*): c_n = dampN sqrt(a m*) (Eqs. 4, 7), sqrt(N/m) per m
    Real dampT = 0;   ///< 2 sqrt(5/6) beta sqrt(8 G*): c_t = dampT sqrt(a m*) (Eqs. 9, 10)
    Real mus = 0;     ///< static friction coefficient
    Real mur = 0;     ///< rolling friction coefficient
    Real gamma = 0;   ///< JKR surface energy, J/m^2
    Real jkrC = 0;    ///< sqrt(pi gamma / E*) of Eq. 13, m^(1/2) (0 without cohesion)
    Real jkrPull = 0; ///< 4 sqrt(pi gamma E*), the attractive coefficient of Eq. 12, N/m^(3/2)
    PairProps props;
};

/// Damping ratio of Eq. 6, returned as a non-negative number (0 for e = 1).
Real DampingRatioFromRestitution(Real e);

/// The materials of one simulation and the coefficients of every pair among them.
class MaterialTable
{
public:
    /// Adds a material after checking its values; returns its id.
    MaterialId Add(const MaterialProps& props);
    /// Sets the pair coefficients of (a, b) (symmetric), after checking them.
    void SetPair(MaterialId a, MaterialId b, const PairProps& props);
    /// Looks up a material by name; throws if absent.
    MaterialId Find(const std::string& name) const;

    std::size_t Count() const { return mMaterials.size(); }
    const MaterialProps& Material(MaterialId id) const { return mMaterials.at(id); }
    bool HasPair(MaterialId a, MaterialId b) const;
    /// Coefficients of (a, b); throws a GritError naming both materials if the pair was never set.
    const PairCoeffs& Pair(MaterialId a, MaterialId b) const;
    /// Flat index of a pair, for inner loops: PairByIndex(PairIndex(a, b)) == Pair(a, b).
    std::uint32_t PairIndex(MaterialId a, MaterialId b) const
    {
        return static_cast<std::uint32_t>(a * mMaterials.size() + b);
    }
    const PairCoeffs& PairByIndex(std::uint32_t index) const { return mPairs[index]; }
    const std::vector<PairCoeffs>& AllPairs() const { return mPairs; }

private:
    void Resize(std::size_t oldCount);

    std::vector<MaterialProps> mMaterials;
    std::vector<PairCoeffs> mPairs; // Count() x Count(), row-major
    std::vector<char> mPairSet;
};

} // namespace grit
