// Microcracks: natural microcracks as flat ellipsoids whose bonds are
// deleted (paper section 2.5; SPEC 4).
//
// Repeatedly draw an ellipsoid: centre uniform over the box, rotations
// alpha, beta, gamma about the fixed X, Y, Z axes (applied in that order,
// R = Rz(gamma) Ry(beta) Rx(alpha)) uniform in [0, 180 deg), semi-axes a, b
// uniform in (0, aMax], c = aspect min(a, b). A bond whose centre p
// satisfies |diag(1/a, 1/b, 1/c) R^T (p - centre)| <= 1 lies inside and is
// deleted (World::deleteBond: no break event); particles stay. An ellipsoid
// that deletes nothing is not counted. Drawing stops at the target count;
// the last ellipsoid is shrunk about its centre (all semi-axes by one
// factor) so that it holds exactly the bonds still needed, so every deleted
// bond is inside a counted ellipsoid, none inside one survives, and the
// count is met exactly.
//
// Clustering (optional): with probability `clustering` a centre is drawn
// from a normal distribution of standard deviation `clusterSpread` about
// the centre of a randomly chosen counted ellipsoid instead of uniformly;
// clustered cracks lower the DUI of the deleted bonds at a fixed count,
// larger aMax (fewer, bigger cracks) lowers it too.
#pragma once

#include "dem/Vec3.hpp"

#include <cstdint>
#include <vector>

namespace dem
{

class World;

struct MicrocrackParameters
{
    std::size_t targetBonds = 0;   //!< bonds to delete
    Vec3 lo{0, 0, 0}, hi{0, 0, 0}; //!< box for the centres [m]
    double aMax = 1e-3;            //!< largest semi-axis a, b [m]
    double aspect = 0.1;           //!< c/min(a, b) [-]
    double clustering = 0.0;       //!< probability of a clustered centre [-]
    double clusterSpread = 1e-3;   //!< std of a clustered centre [m]
    std::uint64_t seed = 1;
    std::size_t maxDraws = 10000000; //!< stop (reported) after these
};

struct Ellipsoid
{
    Vec3 centre;
    double angles[3];              //!< alpha, beta, gamma [rad]
    double a, b, c;                //!< semi-axes [m]
    std::size_t deleted;           //!< bonds it deleted

    //- |diag(1/a,1/b,1/c) R^T (p - centre)|^2: <= 1 inside
    double normalisedRadius2(const Vec3& p) const;
};

struct MicrocrackReport
{
    std::size_t drawn = 0;         //!< ellipsoids drawn
    std::size_t counted = 0;       //!< that deleted at least one bond
    std::size_t deleted = 0;       //!< bonds deleted
    bool targetMet = false;
    std::vector<Ellipsoid> ellipsoids;   //!< the counted ones
    std::vector<Vec3> deletedCentres;    //!< bond centres deleted
};

//- Bond centre: the contact point halfway across the gap or overlap [m]
Vec3 bondCentre(const World& world, std::size_t bond);

//- Place microcracks in an initialised world (its bonds are deleted)
MicrocrackReport placeMicrocracks
(
    World& world, const MicrocrackParameters& params
);

} // namespace dem
