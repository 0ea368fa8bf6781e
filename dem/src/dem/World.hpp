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

#include "dem/BondStore.hpp"
#include "dem/CouplingView.hpp"
#include "dem/Interactions.hpp"
#include "dem/PairList.hpp"
#include "dem/Particles.hpp"
#include "dem/Parameters.hpp"
#include "dem/Random.hpp"
#include "dem/Vec3.hpp"
#include "dem/Wall.hpp"
#include "dem/models/BondStrength.hpp"
#include "dem/models/ContactStiffness.hpp"
#include "dem/models/ParallelBond.hpp"
#include "dem/neighbour/NeighbourSearch.hpp"
#include "dem/parallel/Communicator.hpp"
#include "dem/parallel/Decomposition.hpp"

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace dem
{

//- Timing and size figures for the benchmark
struct WorldStatistics
{
    std::uint64_t steps = 0;
    std::uint64_t rebuilds = 0;
    double neighbourSeconds = 0.0;
    //- Decomposed: time in the step's exchanges and reductions (waiting
    //  for the other ranks included); migration is neighbour time
    double communicationSeconds = 0.0;
    std::size_t bytes = 0;
};

//- The step loop's scalars that a restart restores
struct StepCounters
{
    double time = 0.0;              //!< [s]
    double timeStep = 0.0;          //!< [s]
    double eventPressure = 0.0;     //!< recorded with breaks [Pa]
    double skin = 0.0;              //!< Verlet skin in use [m]
    double maxDisplacement2 = 0.0;  //!< since the last rebuild [m^2]
    double wallDisplacement = 0.0;  //!< since the last rebuild [m]
    std::int64_t nextId = 0;        //!< id of the next particle added
    std::size_t nBonds = 0;         //!< intact bonds
    std::size_t nDensityScaled = 0;
    std::uint64_t steps = 0;
    std::uint64_t rebuilds = 0;
    bool valid = false;             //!< neighbour lists and dt up to date
    bool sorted = false;            //!< Morton order done
};

//- Everything a World is, as plain data: what the state file writes and
//  World::restore takes back. The per-particle arrays are Particles'; the
//  pair and wall-pair lists carry the contact history.
struct WorldState
{
    ContactParameters contact;
    BondParameters bond;
    IntegrationParameters integration;
    std::array<std::uint64_t, 4> rng{};
    Particles particles;
    std::vector<Vec3> rebuildPositions;   //!< x at the last rebuild
    std::vector<Pair> pairs;              //!< sorted by (i, j)
    std::vector<Vec3> rolling;            //!< per pair, or empty
    std::vector<models::Bond> bonds;      //!< sorted by (i, j)
    std::vector<models::FlatJointFace> faces;     //!< flat joints: per bond
    std::vector<models::ElementState> elements;   //!< per bond, per element
    std::vector<Wall> walls;
    std::vector<Vec3> rebuildWallPoints;  //!< wall points at the last rebuild
    std::vector<WallPair> wallPairs;
    std::vector<SymmetryPlane> symmetryPlanes;
    std::vector<BreakEvent> breaks;
    StepCounters counters;
};

//- One rank's part of the whole state, for a state file that every rank
//  writes (io::writeState, decomposed): state holds this rank's own
//  particles and the pairs, bonds (with faces and elements) and wall
//  pairs it owns, their particle indices being rows of the whole file
//  (each rank's own particles in turn, rank 0 first) and the pairs' bond
//  indices rows of the whole bond table; walls, symmetry planes, the
//  whole break log, the parameters and the counters (reduced over the
//  ranks) are every rank's. first*: this rank's first row of each
//  table; rows*: the whole table's rows.
struct WorldStatePart
{
    WorldState state;
    std::uint64_t firstParticle = 0, firstPair = 0, firstBond = 0,
        firstWallPair = 0;
    std::uint64_t rowsParticles = 0, rowsPairs = 0, rowsBonds = 0,
        rowsWallPairs = 0;
    //- The layout of the writing world, which World::restorePart takes
    //  back on as many ranks: its boxes and ghost shell, and per rank
    //  its rows of each table, its largest displacement since the last
    //  rebuild and its count of density-scaled particles
    Decomposition decomposition;
    double shell = 0.0;
    std::vector<std::uint64_t> rankParticles, rankPairs, rankBonds,
        rankWallPairs, rankDensityScaled;
    std::vector<double> rankMaxDisplacement2;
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

    //- Position of particle i [m]; the next step re-initialises (the
    //  forces are those of the old position until then)
    void setPosition(std::int32_t i, const Vec3& x);

    //- Translational [m/s] and angular [rad/s] velocity of particle i
    void setVelocity(std::int32_t i, const Vec3& v);
    void setSpin(std::int32_t i, const Vec3& w);

    //- Degrees of freedom particle i keeps fixed (Fixity bits): a fixed
    //  degree keeps its velocity or spin
    void setFixity(std::int32_t i, std::uint8_t fixity);

    //- Fluid force [N] and moment [N m] on particle i (a coupling writes
    //  the forces of all through couplingView())
    void setFluidLoad(std::int32_t i, const Vec3& force, const Vec3& moment);

    //- Every particle free, with no fluid force or moment
    void freeParticles();

    //- Integration settings (damping, time step, skin, gravity, density
    //  scaling, re-sort interval); the next step re-initialises
    void setIntegration(const IntegrationParameters& integration);

    std::int32_t addWall(const Wall& wall);

    //- One wall's settings: motion, velocity, servo target and gains,
    //  friction, position. The number of walls changes only by addWall and
    //  removeWalls; call initialise() after moving a wall.
    Wall& wall(std::size_t k) { return walls_.at(k); }
    Wall& wall(BoxWall k) { return wall(wallIndex(k)); }

    //- Remove every wall with its contacts (the next step re-initialises)
    void removeWalls();

    void addSymmetryPlane(const SymmetryPlane& plane);

    //- How bondContacts draws a new bond's strengths (and, with flat
    //  joints, which elements are gapped)
    enum class BondDraw
    {
        //- From this world's generator, in the order of the pair list
        //  (which particle indices, so re-sorting and decomposition, set)
        sequence,
        //- From a generator of the bond's own, seeded by the pair's ids
        //  and this world's generator state (which it does not advance):
        //  the same bonds whatever the particles' order or the ranks
        byIds
    };

    //- Bond every pair with gap <= gapTolerance; strengths drawn from the
    //  parameters' distributions, serial: in sequence, decomposed
    //  (collective): by ids, each rank the pairs whose lower-id particle
    //  is its own. Returns the bonds made (decomposed: on all ranks).
    std::size_t bondContacts();
    //- The same with the draw given; decomposed, sequence is refused
    //  (its order depends on the decomposition)
    std::size_t bondContacts(BondDraw draw);

    //- Bond a particular pair (indices); returns false if already bonded
    //  or, with flat joints, when every element of its face drew gapped
    //  (the pair stays an unbonded contact, as in bondContacts)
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

    //- A copy of everything (restore(state()) leaves the world as it was)
    WorldState state() const;

    //- Replace everything by a saved state (the state file's reader).
    //  Throws std::invalid_argument, leaving this world unchanged, when the
    //  state is inconsistent: arrays of different lengths, an index out of
    //  range, lists out of (i, j) order.
    void restore(WorldState&& state);

    //- Start again with no loading: walls, symmetry planes, the contacts'
    //  history (pairs, rolling moments), the break log, fixities,
    //  symmetry bits, external and contact forces and density scaling are
    //  removed; time, step and rebuild counts go back to 0 and the ids are
    //  renumbered 0..n-1 in index order. Positions, velocities, spins,
    //  radii, masses, stiffnesses and the intact bonds with their loads
    //  and strengths stay (with removeParticles: extractParticles).
    void clearLoading();

    //- Build neighbour lists and the time step; called by step() if needed
    void initialise();

    // ---- running ------------------------------------------------------------

    void step();
    void run(std::uint64_t nSteps);

    // ---- domain decomposition (parallel/, doc/libdem.md) --------------------

    //- Decompose over the ranks of comm into a grid of cells[0] x cells[1]
    //  x cells[2] boxes (as many as ranks) over the particles' bounding
    //  box. Collective: every rank calls it with the same whole world (the
    //  same particles, bonds and history), e.g. read from one state file.
    //  Each rank then keeps the particles in its box (its own: indices
    //  0..nOwned()-1) and ghosts, copies of the others' particles within
    //  the ghost shell of its box (indices nOwned()..), renewed at every
    //  neighbour rebuild, and the pairs and bonds whose lower-id particle
    //  is its own, with their history; a particle that changes box moves
    //  at the next rebuild with those pairs and bonds. A step is then
    //  collective. shell: the ghost shell's width [m]; 0: 2 rMax + skin +
    //  the bond's gap tolerance. balanced: the planes between the boxes at
    //  the particles' quantiles along each axis, so that each slab holds
    //  as many particles (e.g. a sample refined around a bore), instead of
    //  equal boxes. Throws std::invalid_argument when the
    //  cells are not as many as the ranks or a box is thinner than the
    //  shell.
    void decompose
    (
        std::shared_ptr<Communicator> comm,
        const std::array<int, 3>& cells,
        double shell = 0.0,
        bool balanced = false
    );
    //- The same over given boxes (d.cells: as many as ranks)
    void decompose
    (
        std::shared_ptr<Communicator> comm,
        const Decomposition& d,
        double shell = 0.0
    );
    //- Collective: become a decomposed world over the boxes d whose
    //  particles are the parts the ranks hold now, each particle on one
    //  rank (any: each moves to its box's rank), ids: their global ids,
    //  as many as this rank's particles, together 0..N-1 over the ranks.
    //  For a world built in parts (a sample no rank holds whole): every
    //  rank has the same walls and no bonds, pairs or breaks. Throws
    //  std::invalid_argument on every rank when the ids are not a
    //  numbering of the whole, or as decompose does.
    void decomposeParts
    (
        std::shared_ptr<Communicator> comm,
        const Decomposition& d,
        double shell,
        const std::vector<std::int64_t>& ids
    );

    bool decomposed() const { return bool(comm_); }
    const Decomposition& decomposition() const { return decomposition_; }
    //- This rank's own particles (all when not decomposed)
    std::size_t nOwned() const { return comm_ ? nOwned_ : p_.size(); }
    double ghostShell() const { return shell_; }
    //- The ghost shell decompose() takes by default: 2 rMax + skin + the
    //  bond's gap tolerance [m] (a caller whose boxes overlap by e, such as
    //  a fluid decomposition's, passes this + e)
    double defaultGhostShell() const;
    //- The same for particles of radii in [rMin, rMax] under these
    //  parameters (a world not yet read whole)
    static double defaultGhostShell
    (
        double rMin, double rMax, const IntegrationParameters& integration,
        const BondParameters& bond
    );

    //- Collective: every rank's own particles, sorted by id, on every rank
    Particles gatherParticles() const;
    //- Collective: every rank's break events on every rank, in the serial
    //  run's order (breakOrder: time, then idA < idB, then element)
    std::vector<BreakEvent> gatherBreaks() const;
    //- Collective: the whole world's state on every rank, as a serial
    //  World would hold it (particles in id order, every list in those
    //  indices); restore() it into a World, or write it (io::writeState
    //  does, on rank 0). Not decomposed: state().
    WorldState gatherState() const;
    //- Collective when decomposed: this rank's part of the whole state
    //  (WorldStatePart), what no rank gathers; not decomposed: all of it
    WorldStatePart statePart() const;
    //- A state whose lists index its particles in any order (a file that
    //  every rank wrote, each rank's own particles in turn) as a serial
    //  World keeps it: particles in id order, every list in those indices,
    //  oriented and sorted, each pair linked to its bond (what
    //  gatherState() gives), marked unsorted (a World restored from it
    //  re-sorts its particles in space at the first rebuild). Throws
    //  std::invalid_argument on an index out of range.
    static WorldState inIdOrder(WorldState&& state);
    //- Collective: become this rank's part of a decomposed world, as
    //  statePart() gave it on this rank of as many ranks (part.state: its
    //  own particles and the rows it owns, indexed by the rows of the
    //  whole file; first*, rows* and rank*: the layout), decomposed over
    //  part.decomposition with part.shell. The own particles keep their
    //  order, the ghosts are those the writing world had (the owners'
    //  particles within the shell of another box at the last rebuild),
    //  and every list its order, so the run goes on bit for bit as the
    //  written world would have (io::readStatePart). Throws
    //  std::invalid_argument on every rank, this world unchanged, when
    //  any rank's part is inconsistent (a count, an index out of range,
    //  a row whose particles are not here).
    void restorePart(std::shared_ptr<Communicator> comm, WorldStatePart&& part);
    //- The communicator of a decomposed world (null when not decomposed)
    const Communicator* communicator() const { return comm_.get(); }
    //- This process's rank (0 when not decomposed)
    int rank() const;
    //- Collective when decomposed: is flag true on any rank?
    bool anyRank(bool flag) const;
    //- Collective when decomposed: values summed over the ranks, in place
    //  (nothing when not decomposed)
    void sumOverRanks(double* values, std::size_t n) const;
    //- The same with the largest value
    void maxOverRanks(double* values, std::size_t n) const;
    //- Collective: intact bonds on all ranks
    std::size_t nBondsTotal() const;

    //- Collective when decomposed: a value per particle (own and ghosts,
    //  particles().size() of them) summed over the particle's copies on
    //  every rank, the sum on every copy (a fluid coupling's partial forces
    //  from each rank's cells, say). Nothing when not decomposed. The
    //  ghost shell holds every particle within 2 rMax + skin of the box.
    void sumOverCopies(std::vector<double>& a) const;
    void sumOverCopies(std::vector<Vec3>& a) const;
    //- The same with the least value of the copies
    void minOverCopies(std::vector<double>& a) const;
    //- Collective when decomposed: the break events of every rank since the
    //  last share appended to every rank's breaks(), in (time, idA, idB,
    //  element) order as gatherBreaks() gives them; breaks() is then the
    //  whole run's log on every rank. Nothing when not decomposed.
    void shareBreaks();

    //- Pressure recorded with break events from now on [Pa]
    void setEventPressure(double p) { eventPressure_ = p; }

    // ---- access -------------------------------------------------------------

    //- What a fluid coupling reads and writes (CouplingView.hpp)
    CouplingView couplingView() { return dem::couplingView(p_); }
    CouplingView couplingView() const { return dem::couplingView(p_); }
    const Particles& particles() const { return p_; }
    const std::vector<Wall>& walls() const { return walls_; }
    //- The bond rows (BondStore), sorted by (i, j), broken rows until the
    //  next rebuild
    const std::vector<models::Bond>& bonds() const { return bonds_.rows(); }
    const std::vector<Pair>& pairs() const { return pairs_.rows(); }
    //- Flat joints: each bond row's face, and its elements row by row
    //  (BondStore::nElements() per row); empty with parallel bonds
    const std::vector<models::FlatJointFace>& faces() const
    {
        return bonds_.faces();
    }
    const std::vector<models::ElementState>& faceElements() const
    {
        return bonds_.elements();
    }
    //- The bond store (rows, faces, the face's geometry)
    const BondStore& bondStore() const { return bonds_; }
    //- Rolling-resistance moment on j of each pair [N m], row for row with
    //  pairs(); empty while contact rollingFriction is 0
    const std::vector<Vec3>& rollingMoments() const { return pairs_.rolling(); }
    //- The break log, in breakOrder (time, then idA < idB, then element)
    const std::vector<BreakEvent>& breaks() const { return breaks_; }
    const std::vector<SymmetryPlane>& symmetryPlanes() const
    {
        return symmetryPlanes_;
    }
    const ContactParameters& contactParameters() const { return contact_; }
    //- kn, ks of the present particles' contacts (valid until particles
    //  are added or removed)
    models::ContactStiffness contactStiffness() const
    {
        return {contact_, p_.radius.data(), p_.kn.data(), p_.ks.data()};
    }
    const BondParameters& bondParameters() const { return bond_; }
    const IntegrationParameters& integration() const { return integration_; }
    const Random& random() const { return random_; }
    const std::vector<WallPair>& wallPairs() const { return wallPairs_; }
    //- Positions and wall points at the last neighbour-list rebuild
    const std::vector<Vec3>& rebuildPositions() const { return x0_; }
    const std::vector<Vec3>& rebuildWallPoints() const { return wallPoint0_; }
    StepCounters counters() const;

    double time() const { return time_; }
    double timeStep() const { return dt_; }
    std::uint64_t stepCount() const { return stats_.steps; }
    std::size_t nBonds() const { return bonds_.nIntact(); }
    std::size_t nContacts() const;

    //- Particles whose inertia density scaling raised at the last rebuild
    std::size_t nDensityScaled() const { return nScaled_; }
    double kineticEnergy() const;
    const WorldStatistics& statistics() const;

    //- Index of the particle with persistent id, or -1
    std::int32_t indexOf(std::int64_t id) const;

private:
    //- sigma_c and c of a new bond, with the group-wise reduction over the
    //  radius range [rMin, rMax] (unused with one strength group)
    void drawStrengths
    (
        models::Bond& b,
        const models::StrengthSampler& tensile,
        const models::StrengthSampler& cohesion,
        double rMin,
        double rMax,
        Random& rng
    );
    //- A new flat-joint bond's face and elements (bonded or, drawn with
    //  the gapped fraction, gapped); returns the bonded elements (none:
    //  the pair stays an unbonded contact)
    int installFace
    (
        const models::Bond& b,
        models::FlatJointFace& face,
        models::ElementState* elements,
        Random& rng
    );
    void rebuild();
    void reorder();
    //- The step loop's scalars from a saved state (restore, restorePart)
    void setCounters(const StepCounters& c);
    void computeTimeStep();
    //- Contact and bond forces; increments over dt (0: evaluate only)
    void computeForces(double dt);
    void wallForces(double dt);
    void updateWallMotion();
    void integrate(double dt);

    // Decomposition (WorldDecomposition.cpp)
    //- decompose's checks of the boxes and the shell (throws before
    //  anything changes), then this world's communicator and boxes
    void startDecomposition
    (
        std::shared_ptr<Communicator> comm,
        const Decomposition& d,
        double shell
    );
    //- Migrate the particles that left this rank's box (from a replicated
    //  world: drop the others'), with the pairs and bonds they own; renew
    //  the ghosts; remap every list to the new indices
    void redistribute(bool replicated);
    //- Collective: what every rank holds of the whole state (walls,
    //  symmetry planes, the whole break log) and the counters reduced over
    //  the ranks, with nBonds intact bonds in all, into s
    void fillReplicated(WorldState& s, std::size_t nBonds) const;
    //- Ghosts' x, v, w from their owners
    void updateGhosts();
    //- Ghosts' force and moment added to their owners'
    void addGhostForces();
    //- Each ghost's value added to its owner's
    void addGhostValues(std::vector<double>& a);
    void addGhostValues(std::vector<Vec3>& a);
    //- Each particle's values combined over its copies by op(own, ghost),
    //  the result on every copy (sumOverCopies, minOverCopies)
    template<class Op, class T>
    void combineOverCopies(Op op, std::vector<T>& a) const;
    //- Stable Morton order of the first n particles
    std::vector<std::int32_t> mortonOrder(std::size_t n) const;

    ContactParameters contact_;
    BondParameters bond_;
    IntegrationParameters integration_;
    Random random_;

    Particles p_;
    std::vector<Wall> walls_;
    std::vector<SymmetryPlane> symmetryPlanes_;
    BondStore bonds_;
    PairList pairs_;
    std::vector<WallPair> wallPairs_;
    std::vector<BreakEvent> breaks_;

    NeighbourSearch search_;
    std::vector<std::uint64_t> keys_;   // scratch
    std::vector<Vec3> x0_;              // positions at last rebuild
    std::vector<Vec3> wallPoint0_;
    double maxDisplacement2_ = 0.0;
    double wallDisplacement_ = 0.0;

    double skin_ = 0.0;
    double dt_ = 0.0;
    double time_ = 0.0;
    double eventPressure_ = 0.0;
    std::int64_t nextId_ = 0;
    std::size_t nScaled_ = 0;
    bool valid_ = false;
    bool sorted_ = false;
    // Radius range for addBond's strength groups; not state (recomputed)
    double radiusMin_ = 0.0, radiusMax_ = 0.0;
    bool radiusRangeValid_ = false;
    mutable WorldStatistics stats_;

    // Decomposition: none while comm_ is null
    std::shared_ptr<Communicator> comm_;
    Decomposition decomposition_;
    double shell_ = 0.0;
    std::size_t nOwned_ = 0;
    std::vector<std::vector<std::int32_t>> ghostSend_;  // per rank: own sent
    std::vector<std::size_t> ghostBegin_;   // ghosts from rank r: [r, r+1)
    mutable std::vector<std::vector<char>> sendBuffers_, recvBuffers_;
    //- breaks_[0, breaksShared_) are on every rank (decompose's whole
    //  world's, shareBreaks'); the rest this rank's own since
    std::size_t breaksShared_ = 0;
};

} // namespace dem
