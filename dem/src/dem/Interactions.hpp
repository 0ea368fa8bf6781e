// Interactions: the pair list's and wall-pair list's rows, and the break
// log's events. The pair list is sorted by (i, j) and holds each contact
// candidate's shear history and the index of its bond in the bond store.
#pragma once

#include "dem/Vec3.hpp"
#include "dem/models/ParallelBond.hpp"

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace dem
{

//- (i, j) as one key that sorts like the pair: the order of the pair list
//  and the bond store
inline std::uint64_t pairKey(std::int32_t i, std::int32_t j)
{
    return (std::uint64_t(std::uint32_t(i)) << 32) | std::uint32_t(j);
}

//- One bond failure (SPEC 2): where, when, how, between whom
struct BreakEvent
{
    double time;              //!< [s]
    Vec3 centre;              //!< bond centre (contact point) [m]
    Vec3 normal;              //!< unit normal, particle idA -> idB
    models::BreakMode mode;
    std::int64_t idA, idB;    //!< persistent particle ids
    double pressure;          //!< injection pressure at the time [Pa]
    //- Flat joints: the element that broke (-1: the whole bond, as a
    //  parallel bond or breakBond); last: 1 when the bond has no bonded
    //  element left (a bond break), 0 for a partial break of a face
    std::int32_t element = -1;
    std::int32_t last = 1;
};

//- The break log's order, the same in a serial and a decomposed run:
//  (time, idA, idB, element), with idA < idB
inline bool breakOrder(const BreakEvent& a, const BreakEvent& b)
{
    if (a.time != b.time) return a.time < b.time;
    if (a.idA != b.idA) return a.idA < b.idA;
    if (a.idB != b.idB) return a.idB < b.idB;
    return a.element < b.element;
}

//- Put the events log[from, end) of one step in the log's order: each
//  one seen from its lower-id particle (idA < idB, the normal from A to
//  B), then sorted by breakOrder. The pair kernel meets the bonds in the
//  pair list's order, which follows the particles' current (Morton)
//  indices, so without this the order within a step would depend on the
//  re-sort and, decomposed, on the ranks.
inline void orderBreaks(std::vector<BreakEvent>& log, std::size_t from)
{
    for (std::size_t k = from; k < log.size(); ++k)
    {
        BreakEvent& e = log[k];
        if (e.idA > e.idB)
        {
            std::swap(e.idA, e.idB);
            e.normal = -e.normal;
        }
    }
    if (log.size() > from + 1)
    {
        std::stable_sort
        (
            log.begin() + std::ptrdiff_t(from), log.end(), breakOrder
        );
    }
}

//- A contact candidate: shear history and the pair's bond (or -1). The
//  rolling-resistance moment, when that is on, is kept apart
//  (World::rollingMoments) so that the pair stays 40 bytes without it.
struct Pair
{
    std::int32_t i, j;
    std::int32_t bond;
    std::int32_t pad_;
    Vec3 fs;
};

//- A particle-wall contact candidate
struct WallPair
{
    std::int32_t p, wall;
    Vec3 fs;
};

} // namespace dem
