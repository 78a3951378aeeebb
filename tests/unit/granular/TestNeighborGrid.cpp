// The cell-grid pair search equals a brute-force search, with and without periodic axes.
#include "core/Random.h"
#include "granular/NeighborGrid.h"

#include <catch2/catch.hpp>

#include <algorithm>

using namespace grit;

TEST_CASE("Grid pairs equal brute-force pairs (open and periodic, clump members excluded)", "[grid]")
{
    for (int periodic = 0; periodic < 2; ++periodic)
    {
        Domain d;
        if (periodic)
        {
            d.periodic[0] = d.periodic[1] = true;
            d.lo = Vec3(0, 0, 0);
            d.hi = Vec3(0.2, 0.05, 0);
        }
        Random rng(3);
        std::vector<Vec3> x;
        std::vector<Real> r;
        std::vector<std::uint32_t> owner;
        for (int k = 0; k < 3000; ++k)
        {
            x.emplace_back(rng.Uniform(0, 0.2), rng.Uniform(0, 0.05), rng.Uniform(0, 0.1));
            r.push_back(rng.Uniform(0.002, 0.004));
            owner.push_back(std::uint32_t(k / 2)); // pairs of spheres share an owner
        }
        const Real margin = 0.0007;
        NeighborGrid grid;
        std::vector<std::uint64_t> keys;
        grid.BuildPairs(x, r, owner, d, margin, keys);
        std::vector<std::uint64_t> brute;
        for (std::uint32_t i = 0; i < x.size(); ++i)
            for (std::uint32_t j = i + 1; j < x.size(); ++j)
                if (owner[i] != owner[j] && d.MinImage(x[j] - x[i]).norm() < r[i] + r[j] + margin)
                    brute.push_back(PairKey(i, j));
        INFO("periodic " << periodic);
        CHECK(std::is_sorted(keys.begin(), keys.end()));
        CHECK(keys == brute);
        CHECK(brute.size() > 1000);
    }
}
