// grit threading helpers: thread-count control and a fixed-order parallel sum.
#pragma once

#include "core/Types.h"

#include <cstddef>
#include <functional>

namespace grit
{

/// Sets the number of OpenMP threads grit uses (n >= 1).
void SetThreadCount(int n);
/// Number of OpenMP threads grit uses.
int GetThreadCount();

/// Sets the thread count of the calling thread's parallel regions for its lifetime and restores
/// the previous count after: a library's world steps with its own count, leaving the host's alone.
class ScopedThreadCount
{
public:
    explicit ScopedThreadCount(int n);
    ~ScopedThreadCount();
    ScopedThreadCount(const ScopedThreadCount&) = delete;
    ScopedThreadCount& operator=(const ScopedThreadCount&) = delete;

private:
    int mSaved;
};

/// Sums f(k) for k in [0, n) with a result that does not depend on the thread count: partial sums
/// over fixed blocks of kSumBlock elements, then the block sums added in block order.
Real DeterministicSum(std::size_t n, const std::function<Real(std::size_t)>& f);

constexpr std::size_t kSumBlock = 4096;
/// Loops over fewer items than this run on one thread: below it, thread start-up costs more than
/// it saves. (Results are the same either way.)
constexpr std::size_t kParallelMin = 2048;

} // namespace grit
