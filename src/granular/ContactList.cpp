#include "granular/ContactList.h"

#include <algorithm>

namespace grit
{

void ContactList::Rebuild(std::vector<std::uint64_t>& newKeys)
{
    const std::size_t n = newKeys.size();
    const std::size_t h = std::size_t(historySize);
    std::vector<Real> newHistory(n * h, 0.0);
    std::vector<std::uint8_t> newTouching(n, 0);
    // Both lists are sorted, so one merge pass carries every surviving history.
    std::size_t o = 0;
    for (std::size_t k = 0; k < n; ++k)
    {
        while (o < key.size() && key[o] < newKeys[k])
            ++o;
        if (o < key.size() && key[o] == newKeys[k])
        {
            std::copy_n(history.begin() + o * h, h, newHistory.begin() + k * h);
            newTouching[k] = touching[o];
        }
    }
    key.swap(newKeys);
    history.swap(newHistory);
    touching.swap(newTouching);
    result.assign(n, Result());
    point.assign(n, Vec3::Zero());
}

std::size_t ContactList::TouchingCount() const
{
    std::size_t c = 0;
    for (auto t : touching)
        c += t;
    return c;
}

} // namespace grit
