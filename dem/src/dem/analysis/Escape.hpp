// Escape: the first particle that has left the walls' box, i.e. lies
// further than a margin on the outer side of a wall's plane (issue 12:
// a particle that leaves the walls' box stops a run, named by its id and
// position). Each wall is a plane with a unit normal pointing into the
// sample; the signed distance of a centre x from wall w is
// (x - w.point) . w.normal, negative outside. A particle pressed into a
// wall overlaps it by less than its radius; one beyond the margin has
// passed through it (an unstable time step) or was never held by it.
#pragma once

#include "dem/Wall.hpp"
#include "dem/World.hpp"

#include <cstdint>
#include <vector>

namespace dem
{
namespace analysis
{

struct Escape
{
    std::int32_t particle = -1;  //!< index in World::particles(), -1: none
    std::int32_t wall = -1;      //!< index in World::walls()
    double outside = 0;          //!< distance outside the wall's plane [m]
};

//- The first particle (lowest index) further than margin [m] outside any
//  wall's plane, with the wall it is furthest outside of; particle -1 if
//  every particle is within the margin (or there are no walls). A
//  non-finite position counts as outside (its distance is reported as is)
inline Escape findEscape
(
    const Particles& p,
    const std::vector<Wall>& walls,
    const double margin
)
{
    for (std::size_t i = 0; i < p.x.size(); ++i)
    {
        Escape e;
        for (std::size_t w = 0; w < walls.size(); ++w)
        {
            // outside by more than the margin, or not finite
            const double out = -dot(p.x[i] - walls[w].point, walls[w].normal);
            if (!(out <= margin) && !(out <= e.outside))
            {
                e = Escape{std::int32_t(i), std::int32_t(w), out};
            }
        }
        if (e.particle >= 0)
        {
            return e;
        }
    }
    return Escape{};
}

} // namespace analysis
} // namespace dem
