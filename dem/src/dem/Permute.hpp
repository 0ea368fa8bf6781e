// permute: reorder an array by a permutation, b[k] = a[order[k]]; and
// pairOrder: the permutation that sorts rows of index pairs by (i, j)
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

namespace dem
{

template<class T>
void permute(std::vector<T>& a, const std::vector<std::int32_t>& order)
{
    std::vector<T> b(a.size());
    for (std::size_t k = 0; k < order.size(); ++k)
    {
        b[k] = a[order[k]];
    }
    a.swap(b);
}


//- permute without a second array: the permutation's cycles are followed
//  in place (a rebuild's bond rows are 160 bytes each, and a fresh array of
//  them is a fresh block of memory to fault in at every rebuild)
template<class T>
void permuteInPlace(std::vector<T>& a, const std::vector<std::int32_t>& order)
{
    std::vector<char> done(order.size(), 0);
    for (std::size_t k = 0; k < order.size(); ++k)
    {
        if (done[k] || std::size_t(order[k]) == k)
        {
            continue;
        }
        T first = a[k];
        std::size_t j = k;
        for (;;)
        {
            done[j] = 1;
            const std::size_t from = std::size_t(order[j]);
            if (from == k)
            {
                a[j] = first;
                break;
            }
            a[j] = a[from];
            j = from;
        }
    }
}


//- Whether rows (members i, j) are in (i, j) order already: after a
//  rebuild's renumbering most often, the particles having kept their order
template<class Row>
bool pairSorted(const std::vector<Row>& rows)
{
    for (std::size_t k = 1; k < rows.size(); ++k)
    {
        const Row& a = rows[k - 1];
        const Row& b = rows[k];
        if (a.i > b.i || (a.i == b.i && a.j >= b.j))
        {
            return false;
        }
    }
    return true;
}


//- The order that sorts rows (members i, j >= 0, each (i, j) once) by
//  (i, j), as pairKey does: a counting sort by i, then each i's few rows
//  by j. Linear in the rows and the largest index, where a comparison sort
//  of the rows themselves moved every 40-byte pair and 160-byte bond
//  log2(rows) times at each rebuild of a decomposed world. Stable.
template<class Row>
std::vector<std::int32_t> pairOrder(const std::vector<Row>& rows)
{
    std::int32_t n = 0;
    for (const Row& r : rows)
    {
        n = std::max(n, r.i + 1);
    }
    std::vector<std::int32_t> start(std::size_t(n) + 1, 0);
    for (const Row& r : rows)
    {
        ++start[std::size_t(r.i) + 1];
    }
    for (std::size_t i = 0; i < std::size_t(n); ++i)
    {
        start[i + 1] += start[i];
    }
    std::vector<std::int32_t> order(rows.size());
    {
        std::vector<std::int32_t> next(start.begin(), start.end() - 1);
        for (std::size_t k = 0; k < rows.size(); ++k)
        {
            order[std::size_t(next[std::size_t(rows[k].i)]++)] =
                std::int32_t(k);
        }
    }
    for (std::size_t i = 0; i < std::size_t(n); ++i)
    {
        // Insertion sort by j: a particle has a few rows
        for (std::int32_t a = start[i] + 1; a < start[i + 1]; ++a)
        {
            const std::int32_t k = order[std::size_t(a)];
            const std::int32_t j = rows[std::size_t(k)].j;
            std::int32_t b = a;
            while (b > start[i] && rows[std::size_t(order[std::size_t(b - 1)])].j > j)
            {
                order[std::size_t(b)] = order[std::size_t(b - 1)];
                --b;
            }
            order[std::size_t(b)] = k;
        }
    }
    return order;
}

} // namespace dem
