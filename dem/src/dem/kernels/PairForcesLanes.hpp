// PairForcesLanes: the pair loop of contacts and parallel bonds four pairs
// at a time, in AVX2 lanes (x86-64 with GCC; elsewhere not compiled).
//
// The same arithmetic as the scalar loop (PairForces.cpp with
// LinearContact.hpp, ParallelBond.hpp and ContactKinematics.hpp), operation
// for operation: the same products and sums in the same association, the
// square roots and divisions of the lanes correctly rounded like the scalar
// ones, no fused multiply-add, and each `if` of the scalar code a lane mask
// that selects what the scalar branch would have kept. So every pair ends
// on the scalar loop's bits. Only the order of the additions into a
// particle's force and moment could differ, and it does not: the lanes
// compute each pair's force, moments and its contact's and bond's new
// state, and the additions into f and m, and the breaks, are then made
// one pair after the other, in the pair list's order, as the scalar loop
// makes them.
//
// A pass over a block of the pair list first sets aside the candidates the
// scalar loop skips (unbonded and apart: shear force zeroed; coincident
// centres: untouched), so the lanes hold only pairs that interact. A lane
// whose result is not kept (a branch the scalar code does not take, a pair
// without a bond reading a zero row) never divides by zero or takes the
// root of a negative: the lanes raise no floating-point exception the
// scalar loop does not, so they run under OpenFOAM's trapping
// (FOAM_SIGFPE).
//
// Used with parallel bonds or no bonds, with or without rolling resistance;
// flat joints run the scalar loop.
#pragma once

#include "dem/BondStore.hpp"
#include "dem/Interactions.hpp"
#include "dem/Parameters.hpp"
#include "dem/Particles.hpp"
#include "dem/models/ContactStiffness.hpp"

#include <cstddef>
#include <vector>

namespace dem
{
namespace kernels
{

//- True where this build has the lane loop (x86-64, GCC)
bool pairLanesCompiled();

//- The pair loop in lanes (the CPU must have AVX2); the arguments and the
//  result as kernels::pairForces's, with parallel bonds only
//  (bonds.nElements() == 0)
std::size_t pairForcesLanes
(
    Particles& p,
    std::vector<Pair>& pairs,
    std::vector<Vec3>& rolling,
    BondStore& bonds,
    const models::ContactStiffness& stiffness,
    const ContactParameters& contact,
    double momentFactor,
    double dt,
    double time,
    double eventPressure,
    std::vector<BreakEvent>& breaks
);

} // namespace kernels
} // namespace dem
