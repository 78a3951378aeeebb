#include "granular/ContactList.h"

#include "core/Parallel.h"

#include <algorithm>

namespace grit
{

void ContactList::Rebuild(std::vector<std::uint64_t>& newKeys)
{
    const std::size_t n = newKeys.size();
    const std::size_t h = std::size_t(historySize);
    std::vector<Real> newHistory(n * h);
    std::vector<std::uint8_t> newTouching(n);
    const bool wall = keepGeometry;
    std::vector<WallContactGeometry> newGeometry(wall ? n : 0);
    std::vector<std::uint8_t> newPresent(wall ? n : 0);
    // Both lists are sorted: each block of new keys finds its start in the old list by bisection,
    // then carries surviving histories by a merge. Blocks are fixed, so any thread count gives the
    // same result (it is a copy, not a sum, in any case).
    constexpr std::size_t kBlock = 8192;
    const std::size_t blocks = (n + kBlock - 1) / kBlock;
#pragma omp parallel for schedule(static) if (blocks > 1)
    for (std::size_t b = 0; b < blocks; ++b)
    {
        const std::size_t first = b * kBlock, last = std::min(n, first + kBlock);
        std::size_t o = std::size_t(std::lower_bound(key.begin(), key.end(), newKeys[first]) - key.begin());
        for (std::size_t k = first; k < last; ++k)
        {
            while (o < key.size() && key[o] < newKeys[k])
                ++o;
            const bool kept = o < key.size() && key[o] == newKeys[k];
            for (std::size_t q = 0; q < h; ++q)
                newHistory[k * h + q] = kept ? history[o * h + q] : 0.0;
            newTouching[k] = kept ? touching[o] : 0;
            if (wall)
            {
                newGeometry[k] = kept ? geometry[o] : WallContactGeometry();
                newPresent[k] = kept ? present[o] : 0;
            }
        }
    }
    key.swap(newKeys);
    history.swap(newHistory);
    touching.swap(newTouching);
    geometry.swap(newGeometry);
    present.swap(newPresent);
    // Sphere pairs keep their results in the world (PairForces); wall contacts keep them here.
    result.assign(wall ? n : 0, Result());
    point.assign(wall ? n : 0, Vec3::Zero());
}

std::size_t ContactList::TouchingCount() const
{
    std::size_t c = 0;
    for (auto t : touching)
        c += t;
    return c;
}

} // namespace grit
