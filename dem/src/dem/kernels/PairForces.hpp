// PairForces: the contact and bond forces of the pair list, one pass over
// the contact candidates (SPEC 2; the paper's force-displacement step).
//
// Each pair (i, j) in contact gets the linear contact force with Coulomb
// friction (LinearContact.hpp; kn, ks from ContactStiffness) and, when on
// and unbonded, the rolling-resistance moment; a bonded pair adds its
// parallel bond's increments (ParallelBond.hpp), and a bond that fails its
// tension or shear check is marked dead, unlinked from its pair and logged
// as a BreakEvent at the contact point. Forces and moments are added to
// f and m of both particles (equal and opposite; moments about each
// centre). dt 0: forces of the present configuration, no increments.
#pragma once

#include "dem/BondStore.hpp"
#include "dem/Interactions.hpp"
#include "dem/Parameters.hpp"
#include "dem/Particles.hpp"
#include "dem/models/ContactStiffness.hpp"
#include "dem/models/ParallelBond.hpp"

#include <cstddef>
#include <vector>

namespace dem
{
namespace kernels
{

//- Which code the pair loop runs: compiled for any x86-64 (generic), or with
//  AVX2 (the default where the CPU has it): there the pairs with parallel
//  bonds or none (rolling resistance or not) run four at a time in AVX2
//  lanes (PairForcesLanes.hpp), flat joints the loop compiled for AVX2.
//  Both codes give the same results bit for bit (no fused multiply-add;
//  PairForces.cpp says why).
enum class PairLoopCode { generic, avx2 };

//- The code in use
PairLoopCode pairLoopCode();

//- Run this code from now on; false, and unchanged, if the CPU cannot
bool setPairLoopCode(PairLoopCode code);

//- The pair loop; rolling: the per-pair rolling moments (used when contact
//  rollingFriction > 0 and one per pair). A bond that breaks is marked
//  broken in the store and logged at time with eventPressure. Returns the
//  number of bonds broken.
std::size_t pairForces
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
