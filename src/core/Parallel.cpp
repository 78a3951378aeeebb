#include "core/Parallel.h"

#include "core/Error.h"

#include <algorithm>
#include <omp.h>
#include <vector>

namespace grit
{

void SetThreadCount(int n)
{
    Require(n >= 1, "thread count must be >= 1, got ", n);
    omp_set_num_threads(n);
}

int GetThreadCount()
{
    return omp_get_max_threads();
}

ScopedThreadCount::ScopedThreadCount(int n) : mSaved(GetThreadCount())
{
    SetThreadCount(n);
}

ScopedThreadCount::~ScopedThreadCount()
{
    omp_set_num_threads(mSaved);
}

Real DeterministicSum(std::size_t n, const std::function<Real(std::size_t)>& f)
{
    const std::size_t blocks = (n + kSumBlock - 1) / kSumBlock;
    std::vector<Real> partial(blocks, 0.0);
#pragma omp parallel for schedule(static) if (blocks > 1)
    for (std::size_t b = 0; b < blocks; ++b)
    {
        Real s = 0.0;
        const std::size_t end = std::min(n, (b + 1) * kSumBlock);
        for (std::size_t k = b * kSumBlock; k < end; ++k)
            s += f(k);
        partial[b] = s;
    }
    Real total = 0.0;
    for (Real p : partial)
        total += p;
    return total;
}

} // namespace grit
