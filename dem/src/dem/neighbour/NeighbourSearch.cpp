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

NeighbourSearch::Slot NeighbourSearch::find
(
    const Level& L, std::uint64_t key
) const
{
    if (L.dense)
    {
        const auto cx = std::int64_t(key & 0x1fffffULL);
        const auto cy = std::int64_t((key >> 21) & 0x1fffffULL);
        const auto cz = std::int64_t(key >> 42);
        if (cx >= L.nx || cy >= L.ny || cz >= L.nz)
        {
            return Slot{key, 0, 0};
        }
        const std::size_t c = std::size_t(cx + L.nx*(cy + L.ny*cz));
        return Slot{key, L.cellStart[c], L.cellStart[c + 1] - L.cellStart[c]};
    }
    std::uint64_t s = hash(key) & L.mask;
    while (true)
    {
        const Slot& slot = L.table[s];
        if (slot.key == key)
        {
            return slot;
        }
        if (slot.key == emptyKey)
        {
            return Slot{key, 0, 0};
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

    Vec3 lo = x[0], hi = x[0];
    double rMin = radius[0], rMax = radius[0];
    for (std::size_t i = 0; i < n; ++i)
    {
        lo.x = std::min(lo.x, x[i].x);
        lo.y = std::min(lo.y, x[i].y);
        lo.z = std::min(lo.z, x[i].z);
        hi.x = std::max(hi.x, x[i].x);
        hi.y = std::max(hi.y, x[i].y);
        hi.z = std::max(hi.z, x[i].z);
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

    // Sort each level by cell: a counting sort into a cell array where the
    // box has few more cells than members, else a sort and a hash table.
    // Both give members by (cell, index).
    std::vector<std::pair<std::uint64_t, std::int32_t>> tmp;
    std::vector<std::int32_t> scratch;
    for (Level& L : levels_)
    {
        const std::size_t m = L.sortKeys.size();
        const double ih = 1.0/L.h;
        L.nx = std::int64_t((hi.x - lo.x)*ih) + 1;
        L.ny = std::int64_t((hi.y - lo.y)*ih) + 1;
        L.nz = std::int64_t((hi.z - lo.z)*ih) + 1;
        const double nCells = double(L.nx)*double(L.ny)*double(L.nz);
        L.dense = nCells <= 4.0*double(m) + 4096.0;
        if (L.dense)
        {
            const std::size_t nc = std::size_t(nCells);
            L.cellStart.assign(nc + 1, 0);
            auto linear = [&L](std::uint64_t key)
            {
                return std::size_t
                (
                    std::int64_t(key & 0x1fffffULL)
                  + L.nx*(std::int64_t((key >> 21) & 0x1fffffULL)
                  + L.ny*std::int64_t(key >> 42))
                );
            };
            for (std::size_t k = 0; k < m; ++k)
            {
                ++L.cellStart[linear(L.sortKeys[k]) + 1];
            }
            for (std::size_t c = 0; c < nc; ++c)
            {
                L.cellStart[c + 1] += L.cellStart[c];
            }
            scratch.resize(m);
            std::vector<std::uint32_t> fill(L.cellStart.begin(), L.cellStart.end() - 1);
            for (std::size_t k = 0; k < m; ++k)
            {
                scratch[fill[linear(L.sortKeys[k])]++] = L.members[k];
            }
            L.members.swap(scratch);
            for (std::size_t k = 0; k < m; ++k)
            {
                const std::int32_t i = L.members[k];
                L.sortKeys[k] = cellKey
                (
                    std::int64_t((x[i].x - lo.x)*ih),
                    std::int64_t((x[i].y - lo.y)*ih),
                    std::int64_t((x[i].z - lo.z)*ih)
                );
            }
            std::vector<Slot>().swap(L.table);
            continue;
        }
        L.cellStart.clear();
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

    // Query, one occupied cell at a time, so that the hash look-ups serve
    // every particle of the cell:
    //   own level    the cell itself (pairs within it once) and the 13 of
    //                its 26 neighbours whose key is larger (each cell pair
    //                once);
    //   coarser      the cells of level b within r_max(a) + r_max(b) + skin
    //                of the cell; a cross-level pair is found once, from
    //                the cell of its smaller particle.
    auto test = [&](std::int32_t i, std::int32_t j)
    {
        const Vec3 d = x[j] - x[i];
        const double cut = radius[i] + radius[j] + skin;
        if (norm2(d) < cut*cut)
        {
            const auto a = std::uint64_t(std::min(i, j));
            const auto b = std::uint64_t(std::max(i, j));
            keys.push_back((a << 32) | b);
        }
    };
    std::vector<Slot> near;
    for (int la = 0; la < nLev; ++la)
    {
        const Level& A = levels_[la];
        const std::size_t m = A.members.size();
        for (std::size_t k0 = 0; k0 < m;)
        {
            const std::uint64_t key = A.sortKeys[k0];
            std::size_t k1 = k0 + 1;
            while (k1 < m && A.sortKeys[k1] == key) { ++k1; }
            const auto cx = std::int64_t(key & 0x1fffffULL);
            const auto cy = std::int64_t((key >> 21) & 0x1fffffULL);
            const auto cz = std::int64_t(key >> 42);

            // Pairs inside the cell
            for (std::size_t p = k0; p < k1; ++p)
            {
                for (std::size_t q = p + 1; q < k1; ++q)
                {
                    test(A.members[p], A.members[q]);
                }
            }

            near.clear();
            for (std::int64_t dz = -1; dz <= 1; ++dz)
            for (std::int64_t dy = -1; dy <= 1; ++dy)
            for (std::int64_t dx = -1; dx <= 1; ++dx)
            {
                const std::int64_t nx = cx + dx, ny = cy + dy, nz = cz + dz;
                if (nx < 0 || ny < 0 || nz < 0)
                {
                    continue;
                }
                const std::uint64_t nk = cellKey(nx, ny, nz);
                if (nk <= key)
                {
                    continue;
                }
                const Slot s = find(A, nk);
                if (s.count)
                {
                    near.push_back(s);
                }
            }
            for (const Slot& s : near)
            {
                for (std::size_t p = k0; p < k1; ++p)
                {
                    const std::int32_t i = A.members[p];
                    for (std::uint32_t q = s.start; q < s.start + s.count; ++q)
                    {
                        test(i, A.members[q]);
                    }
                }
            }

            // Coarser levels
            const double cLo[3] =
            {
                lo.x + double(cx)*A.h, lo.y + double(cy)*A.h, lo.z + double(cz)*A.h
            };
            for (int lb = la + 1; lb < nLev; ++lb)
            {
                const Level& B = levels_[lb];
                if (B.members.empty())
                {
                    continue;
                }
                // Search box: around the particle itself when it is alone
                // in its cell (tighter), else around the cell
                double bLo[3], bHi[3];
                if (k1 - k0 == 1)
                {
                    const std::int32_t i = A.members[k0];
                    const double e = radius[i] + B.rMax + skin;
                    for (int d = 0; d < 3; ++d)
                    {
                        bLo[d] = x[i][d] - e;
                        bHi[d] = x[i][d] + e;
                    }
                }
                else
                {
                    const double e = A.rMax + B.rMax + skin;
                    for (int d = 0; d < 3; ++d)
                    {
                        bLo[d] = cLo[d] - e;
                        bHi[d] = cLo[d] + A.h + e;
                    }
                }
                const double ih = 1.0/B.h;
                std::int64_t c0[3], c1[3];
                const double loB[3] = {lo.x, lo.y, lo.z};
                for (int d = 0; d < 3; ++d)
                {
                    c0[d] = std::max<std::int64_t>
                    (
                        0, std::int64_t(std::floor((bLo[d] - loB[d])*ih))
                    );
                    c1[d] = std::min<std::int64_t>
                    (
                        maxCell, std::int64_t((bHi[d] - loB[d])*ih)
                    );
                }
                near.clear();
                for (std::int64_t z = c0[2]; z <= c1[2]; ++z)
                for (std::int64_t y = c0[1]; y <= c1[1]; ++y)
                for (std::int64_t xx = c0[0]; xx <= c1[0]; ++xx)
                {
                    const Slot s = find(B, cellKey(xx, y, z));
                    if (s.count)
                    {
                        near.push_back(s);
                    }
                }
                for (const Slot& s : near)
                {
                    for (std::size_t p = k0; p < k1; ++p)
                    {
                        const std::int32_t i = A.members[p];
                        for (std::uint32_t q = s.start; q < s.start + s.count; ++q)
                        {
                            test(i, B.members[q]);
                        }
                    }
                }
            }
            k0 = k1;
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
           + L.table.capacity()*sizeof(Slot) + L.cellStart.capacity()*4;
    }
    return b;
}

} // namespace dem
