// Flat arrays of candidate contacts (from the Verlet list) with per-contact history and results.
#pragma once

#include "core/Types.h"

#include <cstdint>
#include <vector>

namespace grit
{

/// Contacts between side i (a sphere) and side j (a sphere or a wall), sorted by key (i << 32 | j).
/// History survives a rebuild: Rebuild() matches old and new keys by a merge of the two sorted lists.
struct ContactList
{
    int historySize = 0;
    std::vector<std::uint64_t> key;
    std::vector<Real> history; ///< historySize values per contact (model-defined)
    // Results of the last force evaluation, per contact.
    std::vector<Vec3> force;      ///< on side i, N
    std::vector<Vec3> armI;       ///< contact point minus COM of i's clump, m
    std::vector<Vec3> armJ;       ///< contact point minus COM of j's clump (spheres only), m
    std::vector<Real> rollingLoad; ///< mu_r F_load, N
    std::vector<std::uint8_t> touching;

    std::size_t Size() const { return key.size(); }
    /// Replaces the contact set by `newKeys` (sorted), keeping the history of keys present before.
    void Rebuild(std::vector<std::uint64_t>& newKeys);
    /// Number of contacts that carried force in the last evaluation.
    std::size_t TouchingCount() const;
};

} // namespace grit
