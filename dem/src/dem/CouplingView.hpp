// CouplingView: the narrow view of the particles that a fluid coupling gets
// (STYLE: the coupling sees plain arrays of positions, velocities, radii and
// ids, and writes one array, the fluid force), instead of the whole
// structure of arrays with masses, stiffnesses, fixities and the contact
// force. bpmFoam's couplingParticles reads and writes libdem only through it.
//
// The pointers are into the particles' own arrays: a view is valid until
// particles are added, removed or re-sorted (any step may re-sort), so take
// a fresh one for each exchange.
#pragma once

#include "dem/Vec3.hpp"

#include <cstddef>
#include <cstdint>

namespace dem
{

struct Particles;

struct CouplingView
{
    std::size_t size = 0;
    const Vec3* x = nullptr;            //!< centres [m]
    const Vec3* v = nullptr;            //!< velocities [m/s]
    const double* radius = nullptr;     //!< [m]
    const std::int64_t* id = nullptr;   //!< persistent ids
    Vec3* fluidForce = nullptr;         //!< written by the coupling [N];
                                        //!  null in a read-only view
};

//- The view of particles (World::couplingView gives the world's)
CouplingView couplingView(Particles& particles);

//- A read-only view: fluidForce is null (for output, say)
CouplingView couplingView(const Particles& particles);

} // namespace dem
