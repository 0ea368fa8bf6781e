#include "dem/PairList.hpp"
#include "dem/Permute.hpp"

#include <algorithm>
#include <numeric>
#include <utility>

namespace dem
{

void PairList::clear()
{
    rows_.clear();
    rolling_.clear();
}


void PairList::assign(std::vector<Pair>&& rows, std::vector<Vec3>&& rolling)
{
    rows_ = std::move(rows);
    rolling_ = std::move(rolling);
}


void PairList::unlinkBond(std::int32_t i, std::int32_t j)
{
    const std::uint64_t k = pairKey(i, j);
    auto it = std::lower_bound
    (
        rows_.begin(), rows_.end(), k,
        [](const Pair& p, std::uint64_t v) { return pairKey(p.i, p.j) < v; }
    );
    if (it != rows_.end() && pairKey(it->i, it->j) == k)
    {
        it->bond = -1;
    }
}


void PairList::renumber(const std::vector<std::int32_t>& newIndex)
{
    const bool rolling = !rolling_.empty() && rolling_.size() == rows_.size();
    for (std::size_t q = 0; q < rows_.size(); ++q)
    {
        Pair& c = rows_[q];
        c.i = newIndex[c.i];
        c.j = newIndex[c.j];
        if (c.i > c.j)
        {
            std::swap(c.i, c.j);
            c.fs = -c.fs;
            if (rolling)
            {
                rolling_[q] = -rolling_[q];
            }
        }
    }
    // Pairs and their rolling moments in (i, j) order (keys are unique)
    if (pairSorted(rows_))
    {
        return;
    }
    const std::vector<std::int32_t> order = pairOrder(rows_);
    permuteInPlace(rows_, order);
    if (rolling)
    {
        permuteInPlace(rolling_, order);
    }
}


void PairList::removeParticles(const std::vector<std::int32_t>& newIndex)
{
    auto gone = [&](std::int32_t i, std::int32_t j)
    {
        return newIndex[i] < 0 || newIndex[j] < 0;
    };
    if (rolling_.size() == rows_.size() && !rolling_.empty())
    {
        std::size_t kept = 0;
        for (std::size_t q = 0; q < rows_.size(); ++q)
        {
            if (!gone(rows_[q].i, rows_[q].j))
            {
                rows_[kept] = rows_[q];
                rolling_[kept] = rolling_[q];
                ++kept;
            }
        }
        rows_.resize(kept);
        rolling_.resize(kept);
    }
    else
    {
        rolling_.clear();
        rows_.erase
        (
            std::remove_if
            (
                rows_.begin(), rows_.end(),
                [&](const Pair& c) { return gone(c.i, c.j); }
            ),
            rows_.end()
        );
    }
    for (Pair& c : rows_)
    {
        c.i = newIndex[c.i];
        c.j = newIndex[c.j];
        c.bond = -1;   // relinked by the rebuild
    }
}


void PairList::merge
(
    const std::vector<std::uint64_t>& keys,
    const std::vector<models::Bond>& bondRows,
    bool rolling
)
{
    scratch_.clear();
    scratch_.reserve(keys.size() + bondRows.size()/8 + 16);
    scratchRolling_.clear();
    if (rolling)
    {
        scratchRolling_.reserve(scratch_.capacity());
    }
    std::size_t a = 0, b = 0, o = 0;
    const std::size_t nk = keys.size(), nb = bondRows.size(), no = rows_.size();
    while (a < nk || b < nb)
    {
        const std::uint64_t ka = a < nk ? keys[a] : ~0ULL;
        const std::uint64_t kb = b < nb ? pairKey(bondRows[b].i, bondRows[b].j) : ~0ULL;
        const std::uint64_t k = std::min(ka, kb);
        Pair c;
        c.i = std::int32_t(k >> 32);
        c.j = std::int32_t(k & 0xffffffffULL);
        c.bond = -1;
        c.pad_ = 0;
        c.fs = {0, 0, 0};
        Vec3 mr{0, 0, 0};
        if (kb == k)
        {
            c.bond = std::int32_t(b);
            ++b;
        }
        if (ka == k)
        {
            ++a;
        }
        while (o < no && pairKey(rows_[o].i, rows_[o].j) < k)
        {
            ++o;
        }
        if (o < no && pairKey(rows_[o].i, rows_[o].j) == k)
        {
            c.fs = rows_[o].fs;
            if (o < rolling_.size())
            {
                mr = rolling_[o];
            }
        }
        scratch_.push_back(c);
        if (rolling)
        {
            scratchRolling_.push_back(mr);
        }
    }
    rows_.swap(scratch_);
    rolling_.swap(scratchRolling_);
    // The old list is not kept between rebuilds: 40 bytes per pair
    std::vector<Pair>().swap(scratch_);
    std::vector<Vec3>().swap(scratchRolling_);
}


std::size_t PairList::bytes() const
{
    return (rows_.capacity() + scratch_.capacity())*sizeof(Pair);
}

} // namespace dem
