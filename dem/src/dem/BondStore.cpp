#include "dem/BondStore.hpp"

#include <algorithm>
#include <utility>

namespace dem
{

namespace
{
bool byPair(const models::Bond& a, const models::Bond& b)
{
    return pairKey(a.i, a.j) < pairKey(b.i, b.j);
}
}


bool BondStore::bonded(std::int32_t i, std::int32_t j) const
{
    const std::uint64_t k = pairKey(i, j);
    const auto it = std::lower_bound
    (
        rows_.begin(), rows_.end(), k,
        [](const models::Bond& b, std::uint64_t v) { return pairKey(b.i, b.j) < v; }
    );
    return it != rows_.end() && pairKey(it->i, it->j) == k && it->alive;
}


void BondStore::insert(const models::Bond& b)
{
    const std::uint64_t k = pairKey(b.i, b.j);
    const auto it = std::lower_bound
    (
        rows_.begin(), rows_.end(), k,
        [](const models::Bond& r, std::uint64_t v) { return pairKey(r.i, r.j) < v; }
    );
    rows_.insert(it, b);
    ++nIntact_;
}


void BondStore::insert(const std::vector<models::Bond>& made)
{
    rows_.insert(rows_.end(), made.begin(), made.end());
    std::stable_sort(rows_.begin(), rows_.end(), byPair);
    nIntact_ += made.size();
}


void BondStore::compact()
{
    rows_.erase
    (
        std::remove_if
        (
            rows_.begin(), rows_.end(),
            [](const models::Bond& b) { return !b.alive; }
        ),
        rows_.end()
    );
}


void BondStore::renumber(const std::vector<std::int32_t>& newIndex)
{
    for (models::Bond& b : rows_)
    {
        b.i = newIndex[b.i];
        b.j = newIndex[b.j];
        if (b.i > b.j)
        {
            std::swap(b.i, b.j);
            b.fs = -b.fs;
            b.ms = -b.ms;
        }
    }
    std::sort(rows_.begin(), rows_.end(), byPair);
}


void BondStore::removeParticles(const std::vector<std::int32_t>& newIndex)
{
    // The index map is monotone, so (i, j) order is preserved
    rows_.erase
    (
        std::remove_if
        (
            rows_.begin(), rows_.end(),
            [&](const models::Bond& b)
            {
                return !b.alive || newIndex[b.i] < 0 || newIndex[b.j] < 0;
            }
        ),
        rows_.end()
    );
    for (models::Bond& b : rows_)
    {
        b.i = newIndex[b.i];
        b.j = newIndex[b.j];
    }
    nIntact_ = rows_.size();
}

} // namespace dem
