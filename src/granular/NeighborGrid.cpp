#include "granular/NeighborGrid.h"
#include "core/Parallel.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <omp.h>

namespace grit
{

void NeighborGrid::BuildPairs(const std::vector<Vec3>& positions, const std::vector<Real>& radii,
                              const std::vector<std::uint32_t>& owners, const Domain& domain, Real margin,
                              std::vector<std::uint64_t>& keys)
{
    keys.clear();
    const std::size_t n = positions.size();
    if (n < 2)
    {
        mCellStart.assign(1, 0);
        return;
    }
    Real rmax = 0;
    Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
    for (std::size_t i = 0; i < n; ++i)
    {
        rmax = std::max(rmax, radii[i]);
        const Vec3 x = domain.Wrap(positions[i]);
        lo = lo.cwiseMin(x);
        hi = hi.cwiseMax(x);
    }
    // A cell holds every partner within reach of its neighbours: edge >= 2 rmax + margin.
    Real h = 2.0 * rmax + margin;
    std::array<int, 3> dims;
    Vec3 origin;
    for (;;)
    {
        std::size_t cells = 1;
        for (int k = 0; k < 3; ++k)
        {
            if (domain.periodic[k])
            {
                origin[k] = domain.lo[k];
                dims[k] = std::max(1, int(std::floor(domain.Length(k) / h)));
            }
            else
            {
                origin[k] = lo[k];
                dims[k] = std::max(1, int(std::floor((hi[k] - lo[k]) / h)) + 1);
            }
            cells *= std::size_t(dims[k]);
        }
        // Keep memory O(N) when a few particles fly far away: coarser cells instead of a huge grid.
        if (cells <= 4 * n + 64) break;
        h *= 1.5;
    }
    Vec3 cellSize;
    for (int k = 0; k < 3; ++k)
        cellSize[k] = domain.periodic[k] ? domain.Length(k) / dims[k] : h;
    const std::size_t cellCount = std::size_t(dims[0]) * dims[1] * dims[2];

    // Counting sort of spheres into cells; within a cell spheres stay in index order.
    mCellOf.resize(n);
    mCellStart.assign(cellCount + 1, 0);
#pragma omp parallel for schedule(static) if (n >= kParallelMin)
    for (std::size_t i = 0; i < n; ++i)
    {
        const Vec3 x = domain.Wrap(positions[i]);
        int c[3];
        for (int k = 0; k < 3; ++k)
            c[k] = std::clamp(int((x[k] - origin[k]) / cellSize[k]), 0, dims[k] - 1);
        mCellOf[i] = std::uint32_t((c[2] * dims[1] + c[1]) * dims[0] + c[0]);
    }
    for (std::size_t i = 0; i < n; ++i)
        ++mCellStart[mCellOf[i] + 1];
    for (std::size_t c = 0; c < cellCount; ++c)
        mCellStart[c + 1] += mCellStart[c];
    mCellSpheres.resize(n);
    {
        std::vector<std::uint32_t> fill(mCellStart.begin(), mCellStart.end() - 1);
        for (std::size_t i = 0; i < n; ++i)
            mCellSpheres[fill[mCellOf[i]]++] = std::uint32_t(i);
    }

    // Each thread scans a contiguous block of spheres and keeps its pairs in (i, j) order; joining
    // the blocks in order gives the same sorted list for any thread count.
    const Domain::Image image = domain.MakeImage();
    const int threads = omp_get_max_threads();
    mThreadKeys.resize(threads);
    for (auto& v : mThreadKeys)
        v.clear();
#pragma omp parallel if (n >= kParallelMin)
    {
        const int t = omp_get_thread_num();
        const int nt = omp_get_num_threads();
        auto& out = mThreadKeys[t];
        const std::size_t begin = n * t / nt, end = n * (t + 1) / nt;
        std::vector<std::uint32_t> partners;
        for (std::size_t i = begin; i < end; ++i)
        {
            const std::uint32_t cell = mCellOf[i];
            const int cx = int(cell % dims[0]), cy = int((cell / dims[0]) % dims[1]),
                      cz = int(cell / (dims[0] * dims[1]));
            // Distinct neighbour cells per axis (periodic wrap; a short axis has fewer than three).
            int nb[3][3] = {}, nbCount[3] = {};
            const int cc[3] = {cx, cy, cz};
            for (int k = 0; k < 3; ++k)
            {
                nbCount[k] = 0;
                for (int d = -1; d <= 1; ++d)
                {
                    int v = cc[k] + d;
                    if (domain.periodic[k])
                        v = (v + dims[k]) % dims[k];
                    else if (v < 0 || v >= dims[k])
                        continue;
                    bool seen = false;
                    for (int q = 0; q < nbCount[k]; ++q)
                        seen |= nb[k][q] == v;
                    if (!seen) nb[k][nbCount[k]++] = v;
                }
            }
            partners.clear();
            const Vec3& xi = positions[i];
            const Real ri = radii[i] + margin;
            const std::uint32_t oi = owners[i];
            for (int a = 0; a < nbCount[2]; ++a)
                for (int b = 0; b < nbCount[1]; ++b)
                    for (int c = 0; c < nbCount[0]; ++c)
                    {
                        const std::size_t nc =
                            (std::size_t(nb[2][a]) * dims[1] + nb[1][b]) * dims[0] + nb[0][c];
                        // A cell lists its spheres in index order: walk it from the top and stop at
                        // the first index <= i, so only partners j > i are ever examined.
                        for (std::uint32_t p = mCellStart[nc + 1]; p-- > mCellStart[nc];)
                        {
                            const std::uint32_t j = mCellSpheres[p];
                            if (j <= i) break;
                            if (owners[j] == oi) continue;
                            const Vec3 d = image(positions[j] - xi);
                            const Real reach = ri + radii[j];
                            if (d.squaredNorm() < reach * reach) partners.push_back(j);
                        }
                    }
            std::sort(partners.begin(), partners.end());
            for (std::uint32_t j : partners)
                out.push_back(PairKey(std::uint32_t(i), j));
        }
    }
    std::size_t total = 0;
    for (const auto& v : mThreadKeys)
        total += v.size();
    keys.reserve(total);
    for (const auto& v : mThreadKeys)
        keys.insert(keys.end(), v.begin(), v.end());
}

} // namespace grit
