// Genesis: a bonded rock sample (SPEC 3, Genesis), PFC's sequence
// (Potyondy & Cundall 2004, doi:10.1016/j.ijrmms.2004.09.011, section 3.1):
//
//   1 pack       radius expansion in a box (dem::packBox)
//   2 install    servo-control all six walls to a small isotropic stress,
//                unbonded and, as in PFC's genesis, frictionless by default
//                (the locked-in stress), always free-rolling (contact
//                rollingFriction off); done when every wall is within
//                tolerance and the unbalanced-force ratio is small
//   3 floaters   a floater has fewer than minContacts contacts (wall
//                contacts count, as PFC counts them). Each round grows
//                every floater into its k-th nearest particle neighbour
//                (k = minContacts less its wall contacts) plus the mean
//                contact overlap, by at most growthStep r_packed per round
//                and maxGrowth r_packed in all, with the walls held; then
//                the assembly relaxes, the stress is installed again and
//                the floaters are counted. Those left are reported.
//   4 borehole   delete every particle that intersects the cylindrical
//                hole (centre distance to the axis < hole radius + particle
//                radius), so no particle protrudes into the hole
//   5 bond       move the particles, at rest, into a world with the case's
//                contact model, true density and integration (walls fixed
//                where the installation left them, time 0) and bond every
//                pair with gap <= gapTolerance. No cycling after the hole is
//                cut: unbonded particles would fall into it.
//
// Stages 2 and 3 run quasi-static with local damping 0.7, no gravity and
// the World's density scaling (inertia raised so every particle is stable
// at the slowest one's step); the end state does not depend on the masses.
// Floater counts do not fall monotonically (contacts open and close as each
// re-installation settles): the installed state of the round with the
// fewest floaters is kept.
//
// The porosity of a sample under a stress far below the contact modulus is
// the jamming porosity of the installation, set by the size distribution,
// the box (a wall layer is looser) and the installation friction, not by
// the packing's target: a target below it is relaxed to it. Radii uniform
// in [R, 2R], frictionless: ~0.41 in a 9-diameter box, less in larger
// ones; installFriction 0.5 gives ~0.43.
//
// The installation world's contact shear forces are not carried over to
// the bonded sample (World has no particle removal yet, so step 5 rebuilds
// the world); with the default frictionless installation there are none.
//
// Same parameters and seed: the same sample, bit for bit.
//
// Decomposed (a communicator given): stages 1-3 step over the ranks, each
// rank its box's particles and a ghost shell that holds the largest grown
// floater's neighbours; the floaters are counted over every copy's
// contacts and grown by their owners. Stages 4-5 run decomposed too: each
// rank cuts the hole from its own particles, and the bonded sample is
// decomposed over the installation's boxes (World::decomposeParts), each
// bond's strengths drawn by its particles' ids (World::BondDraw::byIds)
// where a serial genesis draws them in the pair list's order: no rank
// holds the whole sample.
#pragma once

#include "dem/procedures/Packing.hpp"
#include "dem/Parameters.hpp"
#include "dem/Vec3.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace dem
{

class World;
class Communicator;

enum class Axis : int { x = 0, y = 1, z = 2 };

//- A cylindrical hole through the whole box along one axis
struct BoreholeParameters
{
    bool enabled = false;
    Axis axis = Axis::z;

    //- Centre in the two other coordinates, in x, y, z order: (y z) for an
    //  x axis, (x z) for y, (x y) for z [m]
    double centre[2] = {0.0, 0.0};

    double radius = 0.0;        //!< [m]
};

//- Stage 2: isotropic stress by servo walls, no bonds
struct InstallParameters
{
    double stress = 0.0;        //!< compressive stress [Pa]; 0: walls fixed
    double friction = 0.0;      //!< particle friction while installing [-]
    //- Contact modulus and kn/ks while installing (modulus mode) [Pa], [-];
    //  0: the case's. A fixed installation stiffness makes the installed
    //  geometry independent of the case's Ec and kn/ks (bpmCalibrate: the
    //  same packing and installation at every iteration); the bonded
    //  sample's contacts then carry the installed overlaps at the case's
    //  stiffness, i.e. a locked-in stress of stress x Ec/modulus
    double modulus = 0.0;
    double stiffnessRatio = 0.0;
    double tolerance = 0.01;    //!< done when every wall is within this
                                //   relative error of the stress ...
    double forceRatio = 0.05;   //!< ... and mean unbalanced force / mean
                                //   contact force is below this [-]
    double maxSpeed = 0.5;      //!< servo speed cap [m/s]
    std::uint64_t minSteps = 200;       //!< steps before the first check
    std::uint64_t maxSteps = 50000;     //!< give up (reported) after these
    std::uint64_t checkInterval = 50;
};

//- Stage 3: floating-particle elimination
struct FloaterParameters
{
    int minContacts = 3;        //!< a floater has fewer (walls count);
                                //   0: no elimination
    double growthStep = 0.05;   //!< largest growth per round, of r_packed [-]
    double maxGrowth = 0.5;     //!< cap on r/r_packed - 1 of any particle [-]
    int maxRounds = 10;         //!< grow-relax-install rounds
};

struct GenesisParameters
{
    PackingParameters packing;          //!< box, radii, target porosity, seed
    ContactParameters contact;          //!< of the bonded sample
    BondParameters bond;
    IntegrationParameters integration;
    double wallFriction = 0.0;          //!< of the bonded sample's walls [-]
    double particleKn = 0.0;            //!< series stiffness mode [N/m]
    double particleKs = 0.0;
    std::uint64_t seed = 1;             //!< the world's RNG (bond strengths)
    InstallParameters install;
    FloaterParameters floaters;
    BoreholeParameters borehole;
};

//- What genesis reports (SPEC 3: porosity, coordination number, bonds per
//  particle, locked-in stress)
struct GenesisReport
{
    std::size_t nPacked = 0;            //!< particles from packBox
    std::size_t nParticles = 0;         //!< in the sample
    std::size_t nDeleted = 0;           //!< by the borehole
    std::size_t nContacts = 0;          //!< particle-particle, overlapping
    std::size_t nBonds = 0;

    Vec3 lo{0, 0, 0}, hi{0, 0, 0};      //!< box (wall planes) of the sample
    double boxVolume = 0.0;             //!< [m^3]
    double holeVolume = 0.0;            //!< [m^3]
    double particleVolume = 0.0;        //!< [m^3]
    double packingPorosity = 0.0;       //!< packBox's, of its box
    double installedPorosity = 0.0;     //!< of the box, before the hole
    double porosity = 0.0;              //!< 1 - Vp/(box - hole)

    double coordination = 0.0;          //!< 2 contacts/particle, no walls
    double bondsPerParticle = 0.0;      //!< 2 bonds/particle

    // Locked-in stress, compression positive, at the end of installation
    double wallStress[6] = {0, 0, 0, 0, 0, 0};  //!< xMin xMax ... zMax [Pa]
    double meanWallStress = 0.0;        //!< [Pa]
    double particleStress = 0.0;        //!< Love-Weber mean [Pa]
    double forceRatio = 0.0;            //!< unbalanced/contact force [-]

    std::uint64_t installSteps = 0;     //!< DEM steps of stages 2 and 3
    bool installConverged = true;

    // Floating: fewer than minContacts contacts (3 when off), walls count
    std::size_t nFloatingInitial = 0;   //!< before elimination
    std::size_t nFloating = 0;          //!< after elimination (installed)
    std::size_t nFloatingFinal = 0;     //!< in the sample (borehole exposes)
    std::size_t nGrown = 0;             //!< particles whose radius grew
    double maxGrowth = 0.0;             //!< largest r/r_packed - 1 [-]
    int floaterRounds = 0;

    double packSeconds = 0.0, installSeconds = 0.0, totalSeconds = 0.0;
    double bondSeconds = 0.0;           //!< stages 4 and 5 [s]
    bool installedRead = false;         //!< stages 1-3 from readInstalled
};

//- Progress lines (the utility prints them OpenFOAM-style)
using GenesisLog = std::function<void(const std::string&)>;

//- Check the parameters that genesis adds to the packing's; throws
//  std::invalid_argument naming the parameter
void checkGenesisParameters(const GenesisParameters& params);

//- Throws std::invalid_argument unless the hole lies strictly inside the
//  box cross-section normal to its axis
void checkBorehole
(
    const BoreholeParameters& hole, const Vec3& lo, const Vec3& hi
);

//- Distance of a point from the hole's axis [m]
double axisDistance(const BoreholeParameters& hole, const Vec3& x);

//- Stages 1-5. The world is returned ready to step (walls fixed, time 0).
//  comm (collective: every rank calls it with the same parameters):
//  stages 1-3, the packing's growth, the installation and the floater
//  rounds, step decomposed over its ranks (Decomposition::grid's boxes);
//  each rank then cuts the hole from its own particles, and the World
//  returned is the bonded sample decomposed over the same boxes (its
//  particles numbered as a serial run numbers the survivors, in id
//  order; strengths drawn by ids), to write (io::writeState, collective)
//  or to step. The same parameters and number of ranks give the same
//  sample bit for bit; one rank gives the serial sample's particles and
//  bonds with other strengths (by ids); another number of ranks gives
//  another sample of the same statistics (the stepping's round-off
//  differs, and a packing is chaotic).
World generateSample
(
    const GenesisParameters& params,
    GenesisReport& report,
    const GenesisLog& log = GenesisLog(),
    const std::shared_ptr<Communicator>& comm = nullptr
);

// ---- the installed assembly, reused ------------------------------------------
//
// Stages 1-3 (packing, installation, floaters) depend on the packing, the
// installation and the floater parameters and, through the installation
// world, on the contact model where the installation does not set its own
// (installModulus, installStiffnessRatio) and on the integration; they do
// not depend on the bonds, the bonded sample's contact stiffness when the
// installation has its own, the wall friction or the borehole. Samples
// that differ only in those (bpmCalibrate's iterations, a study's samples
// with their own calibrated micro-parameters) share one installed
// assembly: generateSample is installAssembly then bondAssembly, and
// bondAssembly on an assembly written by writeInstalled and read back by
// readInstalled gives the same sample bit for bit. Serial worlds only.

//- Stages 1-3: the installed assembly, unbonded, before the hole (the
//  installation's world, the walls where it left them). Fills report's
//  fields of those stages
World installAssembly
(
    const GenesisParameters& params,
    GenesisReport& report,
    const GenesisLog& log = GenesisLog(),
    const std::shared_ptr<Communicator>& comm = nullptr
);

//- Stages 4-5 on installAssembly's world (or readInstalled's): the hole
//  and the bonds, with params' contact model, bonds, density and wall
//  friction. Fills the rest of report; totalSeconds is packSeconds +
//  installSeconds + the time of these stages
World bondAssembly
(
    World installed,
    const GenesisParameters& params,
    GenesisReport& report,
    const GenesisLog& log = GenesisLog(),
    const std::shared_ptr<Communicator>& comm = nullptr
);

//- The parameters stages 1-3 depend on, one "name value" line each (the
//  installation's effective contact model and integration), numbers to
//  17 significant digits: two parameter sets give the same installed
//  assembly when their keys are equal
std::string installKey(const GenesisParameters& params);

//- The installed-assembly file of a serial installAssembly world: its
//  state (io::writeState's layout) and a group /genesis with the key of
//  params (attribute "key") and report's stage 1-3 fields (attributes of
//  the report's names). Written atomically as writeState writes. Throws
//  std::invalid_argument for a decomposed world, io::StateFileError when
//  the file cannot be written
void writeInstalled
(
    const World& installed,
    const GenesisParameters& params,
    const GenesisReport& report,
    const std::string& path
);

//- Read an installed-assembly file back for params: the world to give
//  bondAssembly, with report's stage 1-3 fields as written. Throws
//  io::StateFileError (naming the file and the dataset or attribute) for
//  a missing or corrupt file or one without /genesis, and
//  std::invalid_argument naming the file and the first parameter whose
//  value differs when the file's key is not params'
World readInstalled
(
    const std::string& path,
    const GenesisParameters& params,
    GenesisReport& report
);

// ---- measurements (also used by the tests) ----------------------------------

//- Overlapping contacts of each particle (index order): particle-particle,
//  plus particle-wall with walls. The world must be initialised (after
//  step(), run() or initialise()). These measurements are collective on
//  a decomposed world: counts for its own particles and ghosts, sums and
//  means of the whole world on every rank.
std::vector<int> contactCounts(World& world, bool walls = false);

//- Floating particles: fewer than minContacts contacts, walls included
//  (PFC's count); the world must be initialised
std::size_t countFloating(World& world, int minContacts);

//- Love-Weber mean stress, compression positive, of all contacts (particle
//  and wall) in the box of the first six walls:
//    p = 1/(3V) sum_c |F_n,c| l_c
//  l = centre distance (particle pair) or centre-to-contact distance
//  (wall). Shear forces are normal to the branch vectors of spheres and
//  do not enter the mean; intact bonds add their normal force [Pa]
double loveWeberMeanStress(World& world);

//- Mean |unbalanced force| / mean contact normal force [-]
double unbalancedForceRatio(World& world);

} // namespace dem
