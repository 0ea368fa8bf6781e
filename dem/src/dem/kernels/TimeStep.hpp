// TimeStep: the critical time step of the leapfrog and PFC's density
// scaling (SPEC 2).
//
// Each particle's translational and rotational stiffness sums its contacts'
// and bonds' (kn + kn_b A per pair, ks R^2 + ks_b A R^2 + kn_b I + ks_b J for
// rotation, rolling resistance ks Rbar^2 when on, walls kn and ks R^2), at
// least one like contact (a free particle may meet one next step); its
// critical step is sqrt(m/k_t) and sqrt(I/k_r). Fixed degrees of freedom
// do not count.
//   no scaling: dt = safety * min over particles (or the fixed step)
//   scaling:    dt = safety * max over particles (or the fixed step), and
//               each particle's inertia raised to k (dt/safety)^2 where
//               its own critical step is shorter (gravity keeps the true
//               mass). Switching scaling off restores the true inertia.
#pragma once

#include "dem/Interactions.hpp"
#include "dem/Parameters.hpp"
#include "dem/Particles.hpp"
#include "dem/models/ContactStiffness.hpp"
#include "dem/models/ParallelBond.hpp"

#include <cstddef>
#include <vector>

#include <functional>

namespace dem
{
namespace kernels
{

//- What a decomposed World adds to the time step: its own particles are
//  the first nOwned; addGhostStiffness adds the stiffness sums its ghosts
//  collected to their owners' (and may leave the ghosts' as they are);
//  reduce takes the critical steps' minimum and maximum over the ranks
struct TimeStepDecomposition
{
    std::size_t nOwned = 0;
    std::function<void(std::vector<double>& kt, std::vector<double>& kr)>
        addGhostStiffness;
    std::function<void(double& dtMin, double& dtMax)> reduce;
};

//- The time step [s]; with density scaling sets invMass and invInertia.
//  nScaled: particles whose inertia is raised (read: before, for the
//  switch back; written: now). decomposition: a decomposed World's (the
//  particles after nOwned are ghosts, left out of the step and scaling).
double timeStep
(
    Particles& p,
    const models::ContactStiffness& stiffness,
    const std::vector<Pair>& pairs,
    const std::vector<models::Bond>& bonds,
    const std::vector<WallPair>& wallPairs,
    const ContactParameters& contact,
    const IntegrationParameters& integration,
    std::size_t& nScaled,
    const TimeStepDecomposition* decomposition = nullptr
);

} // namespace kernels
} // namespace dem
