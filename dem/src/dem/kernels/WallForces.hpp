// WallForces: particle-wall contacts and the walls' servo control (SPEC 2).
//
// A wall is a plane body of the particle's own radius for the stiffness
// (ContactStiffness::wall) with its own friction; its contact force follows
// the linear contact model (LinearContact.hpp) with the wall's velocity.
// Each wall sums its contacts' force, normal force and stiffness, and its
// stress is the normal force over its area (wallArea: the span of the
// walls named in spanA, spanB, or the fixed area).
// Servo (PFC's): v = G (sigma_target - sigma), G = gain or, by default,
// 0.5 A/(k_wall dt) (half the step that would close the error at once),
// |v| <= maxSpeed; a wall without contacts moves in at maxSpeed.
#pragma once

#include "dem/Interactions.hpp"
#include "dem/Particles.hpp"
#include "dem/Wall.hpp"
#include "dem/models/ContactStiffness.hpp"

#include <vector>

namespace dem
{
namespace kernels
{

//- The area a wall's stress is taken over [m^2]
double wallArea(const std::vector<Wall>& walls, const Wall& W);

//- Contact forces of the wall pairs, into the particles' f and m (added)
//  and the walls' force, normalForce, stiffness and stress (set)
void wallForces
(
    Particles& p,
    std::vector<Wall>& walls,
    std::vector<WallPair>& wallPairs,
    const models::ContactStiffness& stiffness,
    double dt
);

//- Servo walls' velocities from their stresses (dt: the DEM time step)
void servoWalls(std::vector<Wall>& walls, double dt);

} // namespace kernels
} // namespace dem
