#include "core/Hash.h"

namespace grit
{

void Hasher::Add(const void* data, std::size_t size)
{
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < size; ++k)
    {
        mState ^= bytes[k];
        mState *= 1099511628211ull;
    }
}

} // namespace grit
