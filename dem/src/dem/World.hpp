// World: a DEM system of bonded spheres and planar walls, and its step loop.
//
// The step follows PFC's calculation cycle (the paper's Figure 4):
//   law of motion (leapfrog, local non-viscous damping; external and fluid
//      forces held in fluidForce/fluidMoment are added here)
//   -> neighbours (Verlet list, rebuilt on displacement)
//   -> contact and bond forces (one pass over interacting pairs)
//   -> wall contacts and servo control
// After step() the state is x(t), v(t - dt/2) and the forces at x(t).
//
// Storage is structure-of-arrays; interactions are one contiguous pair list
// (shear history + index of the pair's bond) kept sorted by (i, j), so a
// bonded contact is evaluated once and a rebuild merges history in linear
// time. Particles are re-sorted along a Morton curve for locality.
#pragma once

#include "dem/Parameters.hpp"
#include "dem/Random.hpp"
#include "dem/Vec3.hpp"
#include "dem/Wall.hpp"
#include "dem/models/BondStrength.hpp"
#include "dem/models/ParallelBond.hpp"
#include "dem/neighbour/NeighbourSearch.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace dem
{

class World;

namespace io
{
void writeState(const World& world, const std::string& path);
void readState(World& world, const std::string& path);
}

//- One bond failure (SPEC 2): where, when, how, between whom
struct BreakEvent
{
    double time;              //!< [s]
    Vec3 centre;              //!< bond centre (contact point) [m]
    Vec3 normal;              //!< unit normal, particle idA -> idB
    models::BreakMode mode;
    std::int64_t idA, idB;    //!< persistent particle ids
    double pressure;          //!< injection pressure at the time [Pa]
};

//- Particle data, structure of arrays. Index order may change (Morton
//  re-sort); `id` is the persistent identity.
struct Particles
{
    std::vector<Vec3> x, v, w;          //!< position, velocity, spin
    std::vector<Vec3> f, m;             //!< contact force, moment (last step)
    std::vector<Vec3> fluidForce;       //!< external force held constant [N]
    std::vector<Vec3> fluidMoment;      //!< external moment [N m]
    std::vector<double> radius, mass, invMass, invInertia;
    std::vector<double> kn, ks;         //!< per-particle stiffness (series)
    std::vector<std::uint8_t> fixity;   //!< Fixity bits
    std::vector<std::uint8_t> symmetry; //!< bit k: touches symmetry plane k
    std::vector<std::int64_t> id;

    std::size_t size() const { return x.size(); }
};

//- A contact candidate: shear history and the pair's bond (or -1). The
//  rolling-resistance moment, when that is on, is kept apart
//  (World::rollingMoments) so that the pair stays 40 bytes without it.
struct Pair
{
    std::int32_t i, j;
    std::int32_t bond;
    std::int32_t pad_;
    Vec3 fs;
};

//- A particle-wall contact candidate
struct WallPair
{
    std::int32_t p, wall;
    Vec3 fs;
};

//- Timing and size figures for the benchmark
struct WorldStatistics
{
    std::uint64_t steps = 0;
    std::uint64_t rebuilds = 0;
    double neighbourSeconds = 0.0;
    std::size_t bytes = 0;
};

class World
{
public:
    World
    (
        const ContactParameters& contact,
        const BondParameters& bond,
        const IntegrationParameters& integration,
        std::uint64_t seed = 1
    );

    // ---- building -----------------------------------------------------------

    //- Add a sphere; returns its index. Mass from radius and density.
    std::int32_t addParticle
    (
        const Vec3& x, double radius, double density,
        const Vec3& v = {0, 0, 0}, std::uint8_t fixity = Fixity::free
    );

    //- Per-particle stiffnesses for series mode [N/m]
    void setParticleStiffness(std::int32_t i, double kn, double ks);

    //- Change a radius keeping density; neighbour lists are rebuilt
    void setRadius(std::int32_t i, double radius);

    std::int32_t addWall(const Wall& wall);
    void addSymmetryPlane(const SymmetryPlane& plane);

    //- Bond every pair with gap <= gapTolerance; strengths drawn from the
    //  parameters' distributions with this world's RNG. Returns bonds made.
    std::size_t bondContacts();

    //- Bond a particular pair (indices); returns false if already bonded
    bool addBond(std::int32_t i, std::int32_t j);

    //- Remove a bond without recording a break (microcracks, SPEC 4)
    void deleteBond(std::size_t b);

    //- Break a bond as a step would (a break event at the present time,
    //  with the event pressure, centre at the contact point): for tests and
    //  for cracks made on purpose (e.g. a planar crack of known aperture)
    void breakBond(std::size_t b, models::BreakMode mode);

    //- Remove particles (current indices), with their bonds (no break
    //  events) and contacts; the rest keep their order, ids, contact
    //  history and bond loads. Returns the number removed.
    std::size_t removeParticles(const std::vector<std::int32_t>& indices);

    //- Build neighbour lists and the time step; called by step() if needed
    void initialise();

    // ---- running ------------------------------------------------------------

    void step();
    void run(std::uint64_t nSteps);

    //- Pressure recorded with break events from now on [Pa]
    void setEventPressure(double p) { eventPressure_ = p; }

    // ---- access -------------------------------------------------------------

    Particles& particles() { return p_; }
    const Particles& particles() const { return p_; }
    std::vector<Wall>& walls() { return walls_; }
    const std::vector<Wall>& walls() const { return walls_; }
    const std::vector<models::Bond>& bonds() const { return bonds_; }
    std::vector<models::Bond>& bonds() { return bonds_; }
    const std::vector<Pair>& pairs() const { return pairs_; }
    //- Rolling-resistance moment on j of each pair [N m], row for row with
    //  pairs(); empty while contact rollingFriction is 0
    const std::vector<Vec3>& rollingMoments() const { return rolling_; }
    const std::vector<BreakEvent>& breaks() const { return breaks_; }
    const std::vector<SymmetryPlane>& symmetryPlanes() const
    {
        return symmetryPlanes_;
    }
    const ContactParameters& contactParameters() const { return contact_; }
    const BondParameters& bondParameters() const { return bond_; }
    IntegrationParameters& integration() { return integration_; }
    const IntegrationParameters& integration() const { return integration_; }
    Random& random() { return random_; }

    double time() const { return time_; }
    double timeStep() const { return dt_; }
    std::uint64_t stepCount() const { return stats_.steps; }
    std::size_t nBonds() const { return nBonds_; }
    std::size_t nContacts() const;

    //- Particles whose inertia density scaling raised at the last rebuild
    std::size_t nDensityScaled() const { return nScaled_; }
    double kineticEnergy() const;
    const WorldStatistics& statistics() const;

    //- Index of the particle with persistent id, or -1
    std::int32_t indexOf(std::int64_t id) const;

private:
    // The state file reads and writes every member below
    friend void io::writeState(const World&, const std::string&);
    friend void io::readState(World&, const std::string&);

    //- sigma_c and c of a new bond, with the group-wise reduction over the
    //  radius range [rMin, rMax] (unused with one strength group)
    void drawStrengths
    (
        models::Bond& b,
        const models::StrengthSampler& tensile,
        const models::StrengthSampler& cohesion,
        double rMin,
        double rMax
    );
    void rebuild();
    void reorder();
    void computeTimeStep();
    //- Contact and bond forces; increments over dt (0: evaluate only)
    void computeForces(double dt);
    //- The pair loop; Rolling: rolling resistance on (a compile-time
    //  switch, so the plain model's loop carries no trace of it)
    template<bool Rolling>
    void pairForces(double dt);
    void wallForces(double dt);
    void updateWallMotion();
    void integrate(double dt);
    void compactBonds();
    double wallArea(const Wall& w) const;

    ContactParameters contact_;
    BondParameters bond_;
    IntegrationParameters integration_;
    Random random_;

    Particles p_;
    std::vector<Wall> walls_;
    std::vector<SymmetryPlane> symmetryPlanes_;
    std::vector<models::Bond> bonds_;   // sorted by (i, j)
    std::vector<Pair> pairs_;           // sorted by (i, j)
    std::vector<Vec3> rolling_;         // per pair, or empty (no rolling)
    std::vector<Vec3> scratchRolling_;
    std::vector<WallPair> wallPairs_;
    std::vector<BreakEvent> breaks_;

    NeighbourSearch search_;
    std::vector<std::uint64_t> keys_;   // scratch
    std::vector<Pair> scratchPairs_;
    std::vector<Vec3> x0_;              // positions at last rebuild
    std::vector<Vec3> wallPoint0_;
    double maxDisplacement2_ = 0.0;
    double wallDisplacement_ = 0.0;

    double skin_ = 0.0;
    double dt_ = 0.0;
    double time_ = 0.0;
    double eventPressure_ = 0.0;
    std::int64_t nextId_ = 0;
    std::size_t nBonds_ = 0;
    std::size_t nScaled_ = 0;
    bool valid_ = false;
    bool sorted_ = false;
    // Radius range for addBond's strength groups; not state (recomputed)
    double radiusMin_ = 0.0, radiusMax_ = 0.0;
    bool radiusRangeValid_ = false;
    mutable WorldStatistics stats_;
};

} // namespace dem
