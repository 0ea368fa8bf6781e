// permute: reorder an array by a permutation, b[k] = a[order[k]]
#pragma once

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

} // namespace dem
