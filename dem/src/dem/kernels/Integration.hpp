// Integration: the law of motion (SPEC 2; PFC's leapfrog with local
// non-viscous damping) and the walls' motion.
//
//   F = f + f_fluid + m g,  F_k -= alpha |F_k| sgn(v_k)   (each component)
//   v += dt F/m',  x += dt v       (m' the inertial mass, density scaled)
//   M = m + m_fluid, damped alike,  w += dt M/I'
// Fixed velocity or spin (Fixity) is held. A particle touching a symmetry
// plane loses its normal velocity and its spin about in-plane axes.
#pragma once

#include "dem/Parameters.hpp"
#include "dem/Particles.hpp"
#include "dem/Vec3.hpp"
#include "dem/Wall.hpp"

#include <vector>

namespace dem
{
namespace kernels
{

//- One step of the first nParticles particles (all by default; a
//  decomposed World's own, not its ghosts). Returns the largest squared
//  displacement from rebuildPositions (at the last neighbour rebuild),
//  starting from maxDisplacement2; NaN when a position is not finite.
double integrate
(
    Particles& p,
    const IntegrationParameters& integration,
    const std::vector<SymmetryPlane>& planes,
    const std::vector<Vec3>& rebuildPositions,
    double dt,
    double maxDisplacement2,
    std::size_t nParticles = std::size_t(-1)
);

//- Move the walls that move by dt at their velocities. Returns the largest
//  normal displacement from point0 (at the last rebuild), starting from
//  wallDisplacement.
double moveWalls
(
    std::vector<Wall>& walls,
    const std::vector<Vec3>& point0,
    double dt,
    double wallDisplacement
);

} // namespace kernels
} // namespace dem
