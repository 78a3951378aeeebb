// Uniform cell grid for the sphere-sphere neighbour search (O(N) time and memory).
#pragma once

#include "core/Types.h"
#include "granular/Domain.h"

#include <cstdint>
#include <vector>

namespace grit
{

/// Builds the Verlet list of sphere pairs: every pair (i < j) of spheres of different clumps whose
/// centres are closer than r_i + r_j + margin (minimum image on periodic axes). Pairs come out sorted
/// by key (i << 32 | j), whatever the thread count.
class NeighborGrid
{
public:
    /// `positions` (m), `radii` (m), `owners` (clump index per sphere), `margin` (m): interaction
    /// range plus Verlet skin. Result replaces `keys`.
    void BuildPairs(const std::vector<Vec3>& positions, const std::vector<Real>& radii,
                    const std::vector<std::uint32_t>& owners, const Domain& domain, Real margin,
                    std::vector<std::uint64_t>& keys);

    /// Number of cells of the last build (for diagnostics and tests).
    std::size_t CellCount() const { return mCellStart.empty() ? 0 : mCellStart.size() - 1; }

private:
    std::vector<std::uint32_t> mCellOf;    // cell of each sphere
    std::vector<std::uint32_t> mCellStart; // CSR offsets into mCellSpheres
    std::vector<std::uint32_t> mCellSpheres;
    std::vector<std::vector<std::uint64_t>> mThreadKeys;
};

/// Key of an ordered pair (a < b of the caller's choosing).
inline std::uint64_t PairKey(std::uint32_t a, std::uint32_t b)
{
    return (std::uint64_t(a) << 32) | b;
}
inline std::uint32_t KeyFirst(std::uint64_t k)
{
    return std::uint32_t(k >> 32);
}
inline std::uint32_t KeySecond(std::uint64_t k)
{
    return std::uint32_t(k & 0xffffffffu);
}

/// Wall contacts: side j packs the wall index (24 bits) and a contact slot (8 bits), so a sphere can
/// hold several distinct contacts with one wall (a mesh corner).
constexpr int kMaxWallSlots = 8;
inline std::uint64_t WallKey(std::uint32_t sphere, std::uint32_t wall, std::uint32_t slot)
{
    return PairKey(sphere, (wall << 8) | slot);
}
inline std::uint32_t KeyWall(std::uint64_t k)
{
    return KeySecond(k) >> 8;
}
inline std::uint32_t KeySlot(std::uint64_t k)
{
    return KeySecond(k) & 0xffu;
}

} // namespace grit
