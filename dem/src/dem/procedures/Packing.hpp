// Packing: a dense random packing of spheres in a box by radius expansion
// (PFC's usual genesis: random placement at reduced radii, then stepwise
// growth to full size with damped, frictionless relaxation between walls).
//
// Used by the benchmark and the tests to obtain a dense, polydisperse box
// (porosity ~0.4); the full sample genesis (borehole, floating-particle
// elimination, reports) builds on it.
#pragma once

#include "dem/Parameters.hpp"
#include "dem/Vec3.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

namespace dem
{

class World;
class Communicator;

//- The two axes normal to `axis` (0 x, 1 y, 2 z), in x, y, z order (k 0, 1)
inline int transverseAxis(int axis, int k)
{
    return k == 0 ? (axis == 0 ? 1 : 0) : (axis == 2 ? 1 : 2);
}

//- Distance of x from the line along `axis` through `centre` (its two
//  other coordinates, in x, y, z order) [m]
inline double axisDistance(int axis, const double centre[2], const Vec3& x)
{
    const double da = x[transverseAxis(axis, 0)] - centre[0];
    const double db = x[transverseAxis(axis, 1)] - centre[1];
    return std::sqrt(da*da + db*db);
}

//- A cylinder (along x, y or z, through the whole box) inside which the
//  particles are smaller: a particle whose drawn centre lies within
//  `radius` of the axis gets a radius from [factor rMin, factor rMax]
//  (e.g. a finer layer about a borehole, so that its wall is resolved by
//  more particles while the far field keeps the coarse ones)
struct PackingRefinement
{
    bool enabled = false;
    int axis = 2;                  //!< 0 x, 1 y, 2 z
    double centre[2] = {0.0, 0.0}; //!< in the two other axes, x y z order [m]
    double radius = 0.0;           //!< of the zone, from the axis [m]
    double factor = 1.0;           //!< radius scale inside, in (0, 1]
};

struct PackingParameters
{
    Vec3 lo{0, 0, 0};            //!< box corner [m]
    Vec3 hi{0, 0, 0};            //!< opposite corner [m]; with nParticles > 0
                                 //   and hi == lo a cube is sized to fit
    std::size_t nParticles = 0;  //!< 0: fill the box to the porosity
    double rMin = 0.5e-3;        //!< smallest radius [m]
    double rMax = 1.0e-3;        //!< largest radius [m]
    double porosity = 0.4;       //!< target porosity [-]
    double density = 2600.0;     //!< particle density [kg/m^3]
    double modulus = 1.0e8;      //!< contact modulus used while packing [Pa]
    std::uint64_t seed = 1;
    int relaxSteps = 400;        //!< steps per growth stage
    PackingRefinement refinement;//!< smaller particles in a cylinder
};

struct Packing
{
    std::vector<Vec3> x;
    std::vector<double> radius;
    Vec3 lo, hi;                 //!< final box
    double porosity;             //!< achieved, particle volume / box volume
    std::size_t nRefined = 0;    //!< particles drawn in the refinement zone
};

//- Radii uniformly distributed in [rMin, rMax] (in a refinement zone:
//  [factor rMin, factor rMax]), then the box packing.
//  comm (collective, every rank with the same parameters): the growth
//  stages step decomposed over its ranks (the boxes of
//  Decomposition::grid, planes at the centres' quantiles), each rank
//  building only its box's particles, and the packing (centres and radii,
//  32 bytes a particle) is gathered on every rank. Deterministic for a given
//  number of ranks; a number of ranks other than the serial run's packs
//  the same radii in another round-off, so into other positions.
Packing packBox
(
    const PackingParameters& params,
    const std::shared_ptr<Communicator>& comm = nullptr
);

//- Add the packing's particles and its six box walls to a world
void addPacking
(
    World& world, const Packing& packing, double density,
    double wallFriction = 0.0
);

} // namespace dem
