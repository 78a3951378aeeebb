// Flat arrays of candidate contacts (from the Verlet list) with per-contact history and results.
#pragma once

#include "core/Types.h"
#include "granular/Wall.h"

#include <cstdint>
#include <vector>

namespace grit
{

/// Contacts between side i (a sphere) and side j (a sphere or a wall), sorted by key (i << 32 | j).
/// History survives a rebuild: Rebuild() matches old and new keys by a merge of the two sorted lists.
struct ContactList
{
    int historySize = 0;
    bool keepGeometry = false; ///< a wall-contact list (keeps `geometry` and `present`)
    std::vector<std::uint64_t> key;
    std::vector<Real> history; ///< historySize values per contact (model-defined)
    /// Wall contacts only (sphere pairs keep theirs in the world): what the contact gives the
    /// sphere's clump; all zero when it does not touch.
    struct Result
    {
        Vec3 force = Vec3::Zero();   ///< on side i, N
        Vec3 torqueI = Vec3::Zero(); ///< torque of `force` about the COM of i's clump, N m
        Real rollI = 0;              ///< rolling-friction moment magnitude on i, mu_r F_load d_i, N m
    };
    std::vector<Result> result;
    std::vector<Vec3> point; ///< contact point, world, m (wall contacts only)
    /// Wall contacts only: the geometry of the last evaluation (carried over a rebuild, so a slot
    /// keeps following the same contact direction) and whether the slot holds a contact now.
    std::vector<WallContactGeometry> geometry;
    std::vector<std::uint8_t> present;
    std::vector<std::uint8_t> touching;

    std::size_t Size() const { return key.size(); }
    /// Replaces the contact set by `newKeys` (sorted), keeping the history of keys present before.
    void Rebuild(std::vector<std::uint64_t>& newKeys);
    /// Number of contacts that carried force in the last evaluation.
    std::size_t TouchingCount() const;
};

} // namespace grit
