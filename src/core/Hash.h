// grit hashing: FNV-1a 64-bit over raw bytes, used for determinism checks of simulation state.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace grit
{

/// Incremental FNV-1a (64-bit) hasher. Hashing the same bytes in the same order gives the same value
/// on every run and thread count, which is what determinism tests compare.
class Hasher
{
public:
    /// Adds `size` raw bytes.
    void Add(const void* data, std::size_t size);
    /// Adds the raw bytes of every element of a vector of trivially copyable values.
    template <typename T> void AddVector(const std::vector<T>& values)
    {
        if (!values.empty()) Add(values.data(), values.size() * sizeof(T));
    }
    /// Current hash value.
    std::uint64_t Value() const { return mState; }

private:
    std::uint64_t mState = 1469598103934665603ull;
};

} // namespace grit
