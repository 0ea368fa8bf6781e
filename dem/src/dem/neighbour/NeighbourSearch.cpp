#include "dem/neighbour/NeighbourSearch.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace dem
{

namespace
{
constexpr std::uint64_t emptyKey = std::numeric_limits<std::uint64_t>::max();
constexpr std::int64_t maxCell = (1 << 21) - 1;
}

const NeighbourSearch::Slot* NeighbourSearch::find
(
    const Level& L, std::uint64_t key
) const
{
    std::uint64_t s = hash(key) & L.mask;
    while (true)
    {
        const Slot& slot = L.table[s];
        if (slot.key == key)
        {
            return &slot;
        }
        if (slot.key == emptyKey)
        {
            return nullptr;
        }
        s = (s + 1) & L.mask;
    }
}

void NeighbourSearch::build
(
    const std::vector<Vec3>& x,
    const std::vector<double>& radius,
    double skin,
    std::vector<std::uint64_t>& keys
)
{
    keys.clear();
    const std::size_t n = x.size();
    if (n < 2)
    {
        return;
    }

    Vec3 lo = x[0];
    double rMin = radius[0], rMax = radius[0];
    for (std::size_t i = 0; i < n; ++i)
    {
        lo.x = std::min(lo.x, x[i].x);
        lo.y = std::min(lo.y, x[i].y);
        lo.z = std::min(lo.z, x[i].z);
        rMin = std::min(rMin, radius[i]);
        rMax = std::max(rMax, radius[i]);
    }
    if (!(rMin > 0))
    {
        throw std::invalid_argument("NeighbourSearch: radius must be > 0");
    }

    // Levels: radius bounds rMin*2, rMin*4, ... capped at rMax
    int nLev = 1;
    while (rMin*std::pow(2.0, nLev) < rMax)
    {
        ++nLev;
    }
    levels_.resize(nLev);
    for (int l = 0; l < nLev; ++l)
    {
        Level& L = levels_[l];
        L.rMax = std::min(rMax, rMin*std::pow(2.0, l + 1));
        L.h = 2.0*L.rMax + skin;
        L.sortKeys.clear();
        L.members.clear();
    }

    // Bin particles
    levelOf_.resize(n);
    const double invLn2 = 1.0/std::log(2.0);
    for (std::size_t i = 0; i < n; ++i)
    {
        int l = 0;
        if (nLev > 1)
        {
            l = int(std::ceil(std::log(radius[i]/rMin)*invLn2 - 1e-12)) - 1;
            l = std::max(0, std::min(nLev - 1, l));
            while (l > 0 && radius[i] <= levels_[l - 1].rMax) { --l; }
            while (radius[i] > levels_[l].rMax) { ++l; }
        }
        levelOf_[i] = l;
        Level& L = levels_[l];
        const double ih = 1.0/L.h;
        const auto cx = std::int64_t((x[i].x - lo.x)*ih);
        const auto cy = std::int64_t((x[i].y - lo.y)*ih);
        const auto cz = std::int64_t((x[i].z - lo.z)*ih);
        if (cx > maxCell || cy > maxCell || cz > maxCell)
        {
            throw std::runtime_error
            (
                "NeighbourSearch: domain spans more than 2^21 cells per axis"
            );
        }
        L.sortKeys.push_back(cellKey(cx, cy, cz));
        L.members.push_back(std::int32_t(i));
    }

    // Sort each level by cell, then hash the cells
    std::vector<std::pair<std::uint64_t, std::int32_t>> tmp;
    for (Level& L : levels_)
    {
        const std::size_t m = L.sortKeys.size();
        tmp.resize(m);
        for (std::size_t k = 0; k < m; ++k)
        {
            tmp[k] = {L.sortKeys[k], L.members[k]};
        }
        std::sort(tmp.begin(), tmp.end());
        for (std::size_t k = 0; k < m; ++k)
        {
            L.sortKeys[k] = tmp[k].first;
            L.members[k] = tmp[k].second;
        }
        std::size_t cap = 16;
        while (cap < 2*m) { cap *= 2; }
        L.table.assign(cap, Slot{emptyKey, 0, 0});
        L.mask = cap - 1;
        for (std::size_t k = 0; k < m;)
        {
            std::size_t e = k + 1;
            while (e < m && L.sortKeys[e] == L.sortKeys[k]) { ++e; }
            std::uint64_t s = hash(L.sortKeys[k]) & L.mask;
            while (L.table[s].key != emptyKey) { s = (s + 1) & L.mask; }
            L.table[s] = Slot{L.sortKeys[k], std::uint32_t(k), std::uint32_t(e - k)};
            k = e;
        }
    }

    // Query: each particle against its own level (j > i) and every coarser
    // level. The reach R_i + r_max(b) + skin never exceeds the coarser cell
    // size, so at most 2 x 2 x 2 cells per level are visited; a cross-level
    // pair is found once, from its smaller particle.
    for (std::size_t ii = 0; ii < n; ++ii)
    {
        const auto i = std::int32_t(ii);
        const Vec3 xi = x[ii];
        const double ri = radius[ii];
        const int li = levelOf_[ii];
        for (int lb = li; lb < nLev; ++lb)
        {
            const Level& L = levels_[lb];
            if (L.members.empty())
            {
                continue;
            }
            const double reach = ri + L.rMax + skin;
            const double ih = 1.0/L.h;
            const auto c0x = std::max<std::int64_t>(0, std::int64_t(std::floor((xi.x - reach - lo.x)*ih)));
            const auto c0y = std::max<std::int64_t>(0, std::int64_t(std::floor((xi.y - reach - lo.y)*ih)));
            const auto c0z = std::max<std::int64_t>(0, std::int64_t(std::floor((xi.z - reach - lo.z)*ih)));
            const auto c1x = std::min<std::int64_t>(maxCell, std::int64_t((xi.x + reach - lo.x)*ih));
            const auto c1y = std::min<std::int64_t>(maxCell, std::int64_t((xi.y + reach - lo.y)*ih));
            const auto c1z = std::min<std::int64_t>(maxCell, std::int64_t((xi.z + reach - lo.z)*ih));
            const bool same = (lb == li);
            for (std::int64_t cz = c0z; cz <= c1z; ++cz)
            for (std::int64_t cy = c0y; cy <= c1y; ++cy)
            for (std::int64_t cx = c0x; cx <= c1x; ++cx)
            {
                const Slot* s = find(L, cellKey(cx, cy, cz));
                if (!s)
                {
                    continue;
                }
                for (std::uint32_t k = s->start; k < s->start + s->count; ++k)
                {
                    const std::int32_t j = L.members[k];
                    if (same && j <= i)
                    {
                        continue;
                    }
                    const Vec3 d = x[j] - xi;
                    const double cut = ri + radius[j] + skin;
                    if (norm2(d) < cut*cut)
                    {
                        const auto a = std::uint64_t(std::min(i, j));
                        const auto b = std::uint64_t(std::max(i, j));
                        keys.push_back((a << 32) | b);
                    }
                }
            }
        }
    }
    std::sort(keys.begin(), keys.end());
}

void NeighbourSearch::bruteForce
(
    const std::vector<Vec3>& x,
    const std::vector<double>& radius,
    double skin,
    std::vector<std::uint64_t>& keys
)
{
    keys.clear();
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        for (std::size_t j = i + 1; j < x.size(); ++j)
        {
            const double cut = radius[i] + radius[j] + skin;
            if (norm2(x[j] - x[i]) < cut*cut)
            {
                keys.push_back((std::uint64_t(i) << 32) | std::uint64_t(j));
            }
        }
    }
}

std::size_t NeighbourSearch::bytes() const
{
    std::size_t b = levelOf_.capacity()*sizeof(std::int32_t);
    for (const Level& L : levels_)
    {
        b += L.sortKeys.capacity()*8 + L.members.capacity()*4
           + L.table.capacity()*sizeof(Slot);
    }
    return b;
}

} // namespace dem
