// The genesis tests' small samples (testGenesis.cpp, and the decomposed
// genesis in mpi/testDecomposition.cpp)
#pragma once

#include "dem/procedures/Genesis.hpp"

#include <cstdint>

namespace dem
{
namespace test
{

//- A small box with the case-test material (tests/cases/generateSample):
//  radii uniform in [0.5, 1] mm, installation at 0.1 MPa
inline GenesisParameters smallSample(std::uint64_t seed, double side)
{
    GenesisParameters gp;
    gp.packing.lo = {0, 0, 0};
    gp.packing.hi = {side, side, side};
    gp.packing.rMin = 0.5e-3;
    gp.packing.rMax = 1.0e-3;
    gp.packing.porosity = 0.4;
    gp.packing.density = 2600;
    gp.packing.modulus = 1e8;
    gp.packing.relaxSteps = 200;
    gp.packing.seed = seed;
    gp.seed = seed;
    gp.contact.modulus = 1e9;
    gp.contact.stiffnessRatio = 2.5;
    gp.contact.friction = 0.5;
    gp.bond.modulus = 1e9;
    gp.bond.stiffnessRatio = 2.5;
    gp.bond.tensileStrength = 5e6;
    gp.bond.tensileStrengthStd = 1e6;
    gp.bond.cohesion = 5e6;
    gp.bond.cohesionStd = 1e6;
    gp.bond.gapTolerance = 1e-5;
    gp.install.stress = 1e5;
    return gp;
}

//- The physics tests' sample: the 13 mm box of seed 11 with a 1.5 mm
//  bore along z (~600 particles)
inline GenesisParameters withHole(GenesisParameters gp)
{
    gp.borehole.enabled = true;
    gp.borehole.axis = Axis::z;
    gp.borehole.centre[0] = 0.0065;
    gp.borehole.centre[1] = 0.0060;
    gp.borehole.radius = 1.5e-3;
    return gp;
}

} // namespace test
} // namespace dem
