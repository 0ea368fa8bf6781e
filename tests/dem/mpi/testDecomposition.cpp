// The decomposed DEM against the serial one (issue 13, item 3): run with
// mpirun -np 1, 2 and 3. Every rank builds the same whole sample and runs
// it serially as the reference; a copy is decomposed over all ranks and
// run alike; the gathered results are compared.
//
// The runs are undamped (see bondedBox). Tolerances: the decomposed run
// sums the forces on a particle in another order (its own pairs, then its
// ghosts' shares from other ranks), so it differs from the serial run by
// round-off, ~1e-16 relative per step, which the contacts that open and
// close amplify about tenfold per few hundred steps. Measured over the
// runs here (printed): positions 4e-13 of rMin, velocities and forces up
// to 6e-11 of the largest, wall forces 1e-13. The bound is 1e-9, the
// issue's. Faults put in on purpose fail it by far: the ghosts' forces not
// returned to their owners gave force differences of 46 (the largest
// force's), the pairs' shear history not migrated 0.38 (crossing test).
#include "decompositionTest.hpp"
#include "../genesisSample.hpp"

#include "dem/World.hpp"
#include "dem/io/StateFile.hpp"
#include "dem/kernels/WallForces.hpp"
#include "dem/procedures/Genesis.hpp"
#include "dem/procedures/LabTest.hpp"
#include "dem/procedures/Packing.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <string>
#include <type_traits>

using namespace dem;

namespace
{

Packing box(std::size_t n, std::uint64_t seed)
{
    PackingParameters pp;
    pp.nParticles = n;
    pp.rMin = 0.5e-3;
    pp.rMax = 1.0e-3;
    pp.porosity = 0.4;
    pp.modulus = 1e8;
    pp.seed = seed;
    pp.relaxSteps = 300;
    return packBox(pp);
}

//- The packing's world with the bonded-box parameters, not yet bonded
World boxWorld
(
    const Packing& pk, bool flatJoint, std::uint64_t seed,
    double strength = 1e12, int strengthGroups = 1
)
{
    ContactParameters cp;
    cp.modulus = 1e8;
    cp.stiffnessRatio = 2.5;
    cp.friction = 0.5;
    BondParameters bp;
    bp.modulus = 1e8;
    bp.stiffnessRatio = 2.5;
    bp.tensileStrength = strength;
    bp.cohesion = strength;
    bp.tensileStrengthStd = strength < 1e12 ? 0.3*strength : 0.0;
    bp.cohesionStd = bp.tensileStrengthStd;
    bp.gapTolerance = 0.05e-3;
    bp.strengthGroups = strengthGroups;
    bp.groupReduction = strengthGroups > 1 ? 0.5 : 0.0;
    if (flatJoint)
    {
        bp.model = BondParameters::Model::flatJoint;
        bp.flatJoint.radialElements = 1;
        bp.flatJoint.angularElements = 3;
        bp.flatJoint.gappedFraction = 0.2;
        bp.flatJoint.residualFriction = 0.5;
    }
    // Undamped: local damping's sgn(v) is discontinuous at v = 0, so a
    // particle at rest whose velocity is round-off in both runs may be
    // damped one way in one and the other way in the other
    IntegrationParameters ip;
    ip.damping = 0.0;
    World world(cp, bp, ip, seed);
    addPacking(world, pk, 2600, 0.0);
    return world;
}

World bondedBox
(
    const Packing& pk, bool flatJoint, std::uint64_t seed,
    double strength = 1e12
)
{
    World world = boxWorld(pk, flatJoint, seed, strength);
    world.bondContacts();
    return world;
}

//- Lateral walls servo to 0.5 MPa, the top platen moves in. The servo
//  gain is fixed (from the initial contacts): the automatic gain follows
//  the count of wall contacts, which jumps when a particle touches a wall,
//  and a contact made one step apart by round-off would then differ by far
//  more than round-off
void confineAndLoad(World& w)
{
    w.initialise();
    for (const BoxWall k : {BoxWall::xMin, BoxWall::xMax, BoxWall::yMin, BoxWall::yMax})
    {
        Wall& W = w.wall(k);
        W.motion = Wall::Motion::servo;
        W.targetStress = 0.5e6;
        W.maxSpeed = 0.05;
        W.gain = 0.5*kernels::wallArea(w.walls(), W)/(W.stiffness*w.timeStep());
    }
    Wall& top = w.wall(BoxWall::zMax);
    top.motion = Wall::Motion::velocity;
    top.velocity = {0, 0, -0.02};
}

//- Largest differences of two gathered particle sets (same ids)
struct Difference
{
    double x = 0;   //!< position, over rMin
    double v = 0;   //!< velocity, over the largest speed
    double f = 0;   //!< contact force, over the largest force
};

Difference compare(const Particles& a, const Particles& b, double rMin)
{
    REQUIRE(a.size() == b.size());
    double vMax = 0, fMax = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        REQUIRE(a.id[i] == b.id[i]);
        vMax = std::max(vMax, norm(a.v[i]));
        fMax = std::max(fMax, norm(a.f[i]));
    }
    Difference d;
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        d.x = std::max(d.x, norm(a.x[i] - b.x[i])/rMin);
        d.v = std::max(d.v, norm(a.v[i] - b.v[i])/vMax);
        d.f = std::max(d.f, norm(a.f[i] - b.f[i])/fMax);
    }
    return d;
}

//- The test communicator without parallel HDF5: a state file written
//  through it is gathered to rank 0 (the reference for the parallel write)
class GatheringCommunicator : public Communicator
{
public:
    explicit GatheringCommunicator(std::shared_ptr<Communicator> c) : c_(std::move(c)) {}
    int rank() const override { return c_->rank(); }
    int size() const override { return c_->size(); }
    void sum(double* v, std::size_t n) override { c_->sum(v, n); }
    void min(double* v, std::size_t n) override { c_->min(v, n); }
    void max(double* v, std::size_t n) override { c_->max(v, n); }
    void sum(std::uint64_t* v, std::size_t n) override { c_->sum(v, n); }
    void exchange
    (
        const std::vector<std::vector<char>>& send,
        std::vector<std::vector<char>>& recv
    ) override
    {
        c_->exchange(send, recv);
    }
    std::vector<std::vector<char>> allGather(const std::vector<char>& mine) override
    {
        return c_->allGather(mine);
    }
private:
    std::shared_ptr<Communicator> c_;
};

//- The bytes of two arrays of plain data are the same
template<class T>
bool sameBytes(const std::vector<T>& a, const std::vector<T>& b)
{
    return a.size() == b.size()
        && (a.empty() || std::memcmp(a.data(), b.data(), a.size()*sizeof(T)) == 0);
}

//- Every per-particle array of two particle sets, bit for bit; the force
//  and moment (a step's scratch on a ghost) of the first scratchRows only
bool sameArrays
(
    const Particles& a, const Particles& b,
    std::size_t scratchRows = std::size_t(-1)
)
{
    bool same = true;
    a.forEachArray
    (
        [&](const char* name, const auto& u)
        {
            b.forEachArray
            (
                [&](const char* other, const auto& v)
                {
                    if constexpr (std::is_same_v<decltype(&u), decltype(&v)>)
                    {
                        const std::string n(name);
                        const std::size_t rows =
                            n == "f" || n == "m" ? std::min(scratchRows, u.size()) : u.size();
                        const bool ok = n != other
                         || (u.size() == v.size()
                          && (rows == 0 || std::memcmp(u.data(), v.data(), rows*sizeof(u[0])) == 0));
                        if (!ok)
                        {
                            std::printf("differs: /particles/%s\n", name);
                            same = false;
                        }
                    }
                }
            );
        }
    );
    return same;
}

//- Two worlds' whole states, bit for bit (the break log field by field:
//  its events have padding)
bool sameState(const World& x, const World& y)
{
    const WorldState a = x.state(), b = y.state();
    bool same = sameArrays(a.particles, b.particles);
    const auto check = [&](bool ok, const char* what)
    {
        if (!ok)
        {
            std::printf("differs: %s\n", what);
            same = false;
        }
    };
    check(sameBytes(a.rebuildPositions, b.rebuildPositions), "x0");
    check(sameBytes(a.pairs, b.pairs), "pairs");
    check(sameBytes(a.rolling, b.rolling), "rolling");
    check(sameBytes(a.bonds, b.bonds), "bonds");
    check(sameBytes(a.faces, b.faces), "faces");
    check(sameBytes(a.elements, b.elements), "faceElements");
    check(sameBytes(a.wallPairs, b.wallPairs), "wallPairs");
    check(a.breaks.size() == b.breaks.size(), "breaks");
    for (std::size_t k = 0; same && k < a.breaks.size(); ++k)
    {
        const BreakEvent& e = a.breaks[k];
        const BreakEvent& f = b.breaks[k];
        check
        (
            e.time == f.time && e.idA == f.idA && e.idB == f.idB
         && e.element == f.element && e.last == f.last
         && norm(e.centre - f.centre) == 0 && norm(e.normal - f.normal) == 0,
            "a break event"
        );
    }
    check(a.counters.steps == b.counters.steps && a.counters.nBonds == b.counters.nBonds
       && a.counters.time == b.counters.time && a.counters.sorted == b.counters.sorted
       && a.counters.maxDisplacement2 == b.counters.maxDisplacement2, "counters");
    check(a.walls.size() == b.walls.size(), "walls");
    for (std::size_t k = 0; same && k < a.walls.size(); ++k)
    {
        check(norm(a.walls[k].point - b.walls[k].point) == 0
           && norm(a.walls[k].force - b.walls[k].force) == 0, "a wall");
    }
    return same;
}

//- Two decomposed worlds' parts on this rank, bit for bit: every
//  particle array of the own particles and of the ghosts (but the ghosts'
//  force and moment, a step's scratch: a ghost's share, returned to its
//  owner), the lists with their history (the pairs' links to their bonds
//  where the lists are valid: decompose() leaves them to the first
//  rebuild), the whole break log and the counters. Collective
bool samePart(const World& x, const World& y)
{
    const std::size_t nOwn = x.nOwned();
    bool same = nOwn == y.nOwned()
        && x.particles().size() == y.particles().size();
    same = sameArrays(x.particles(), y.particles(), nOwn) && same;
    const auto check = [&](bool ok, const char* what)
    {
        if (!ok)
        {
            std::printf("differs: %s\n", what);
            same = false;
        }
    };
    check(sameBytes(x.rebuildPositions(), y.rebuildPositions()), "x0");
    // The pairs field by field (not their padding)
    const StepCounters a = x.counters(), b = y.counters();
    const bool links = a.valid && b.valid;
    bool pairs = x.pairs().size() == y.pairs().size();
    for (std::size_t k = 0; pairs && k < x.pairs().size(); ++k)
    {
        const Pair& p = x.pairs()[k];
        const Pair& q = y.pairs()[k];
        pairs = p.i == q.i && p.j == q.j && (!links || p.bond == q.bond)
            && std::memcmp(&p.fs, &q.fs, sizeof(Vec3)) == 0;
    }
    check(pairs, "pairs");
    check(sameBytes(x.rollingMoments(), y.rollingMoments()), "rolling");
    check(sameBytes(x.bonds(), y.bonds()), "bonds");
    check(sameBytes(x.faces(), y.faces()), "faces");
    check(sameBytes(x.faceElements(), y.faceElements()), "faceElements");
    check(sameBytes(x.wallPairs(), y.wallPairs()), "wallPairs");
    const std::vector<BreakEvent> ex = x.gatherBreaks(), ey = y.gatherBreaks();
    bool breaks = ex.size() == ey.size();
    for (std::size_t k = 0; breaks && k < ex.size(); ++k)
    {
        breaks = ex[k].time == ey[k].time && ex[k].idA == ey[k].idA
            && ex[k].idB == ey[k].idB && ex[k].element == ey[k].element;
    }
    check(breaks, "breaks");
    check(a.steps == b.steps && a.nBonds == b.nBonds && a.time == b.time
       && a.sorted == b.sorted && a.valid == b.valid
       && a.maxDisplacement2 == b.maxDisplacement2, "counters");
    return same;
}

std::array<int, 3> along(int axis)
{
    std::array<int, 3> c{1, 1, 1};
    c[axis] = demTestCommunicator->size();
    return c;
}

} // namespace


TEST_CASE("decomposed: the elastic response of a confined bonded box agrees"
          " with serial to 1e-9", "[mpi]")
{
    const Packing pk = box(2000, 3);
    for (int axis = 0; axis < 3; ++axis)
    {
        World serial = bondedBox(pk, false, 5);
        confineAndLoad(serial);
        // Both start from an initialise with these walls (servo speeds),
        // and so re-sort at the same rebuilds
        World parallel = serial;
        parallel.decompose(demTestCommunicator, along(axis));
        serial.initialise();
        parallel.initialise();

        serial.run(600);
        parallel.run(600);

        const Difference d = compare
        (
            serial.gatherParticles(), parallel.gatherParticles(), 0.5e-3
        );
        double fw = 0, fwMax = 0;
        for (std::size_t k = 0; k < serial.walls().size(); ++k)
        {
            fwMax = std::max(fwMax, norm(serial.walls()[k].force));
            fw = std::max(fw, norm(serial.walls()[k].force - parallel.walls()[k].force));
        }
        fw /= fwMax;
        const std::size_t nb = parallel.nBondsTotal();
        std::printf
        (
            "decomposed %d x %d x %d: %zu own on rank %d, x %.2e, v %.2e,"
            " f %.2e, wall force %.2e, top stress %.6g MPa\n",
            along(axis)[0], along(axis)[1], along(axis)[2],
            parallel.nOwned(), demTestCommunicator->rank(), d.x, d.v, d.f, fw,
            serial.walls()[5].stress/1e6
        );
        CHECK(nb == serial.nBonds());
        CHECK(parallel.stepCount() == serial.stepCount());
        CHECK(std::abs(parallel.time() - serial.time()) < 1e-12*serial.time());
        CHECK(d.x < 1e-9);
        CHECK(d.v < 1e-9);
        CHECK(d.f < 1e-9);
        CHECK(fw < 1e-9);
        // The platen has loaded the sample: a comparison of something
        CHECK(serial.walls()[5].stress > 0.1e6);
    }
}


TEST_CASE("decomposed: a bond stretched across a subdomain boundary breaks"
          " at the serial step", "[mpi]")
{
    ContactParameters cp;
    cp.modulus = 1e8;
    cp.stiffnessRatio = 2.5;
    BondParameters bp;
    bp.modulus = 1e8;
    bp.stiffnessRatio = 2.5;
    bp.tensileStrength = 2e6;
    bp.cohesion = 1e12;
    IntegrationParameters ip;
    ip.timeStep = 1e-7;   // both particles' motion is set: no critical step
    const int nRanks = demTestCommunicator->size();
    // Boxes of 2 mm along x over [-L, L]; the pair straddles the first
    // boundary, so that with 3 ranks the last one has no particle
    const double L = 3e-3, r = 0.5e-3;
    const double xb = -L + 2*L/nRanks*(nRanks > 1 ? 1 : 0.5);
    World serial(cp, bp, ip, 1);
    serial.addParticle({xb - r, 0, 0}, r, 2600, {0, 0, 0}, Fixity::fixVelocity | Fixity::fixSpin);
    serial.addParticle({xb + r, 0, 0}, r, 2600, {0.2, 0, 0}, Fixity::fixVelocity | Fixity::fixSpin);
    REQUIRE(serial.bondContacts() == 1);
    World parallel = serial;
    Decomposition d;
    d.lo = {-L, -L, -L};
    d.hi = {L, L, L};
    d.cells = {nRanks, 1, 1};
    parallel.decompose(demTestCommunicator, d);
    REQUIRE(parallel.nOwned() == std::size_t(nRanks == 1 ? 2 : (demTestCommunicator->rank() < 2 ? 1 : 0)));

    for (int s = 0; s < 5000 && serial.nBonds() > 0; ++s)
    {
        serial.step();
    }
    const std::uint64_t steps = serial.stepCount();
    parallel.run(steps);
    const std::size_t after = parallel.nBondsTotal();
    const std::vector<BreakEvent> breaks = parallel.gatherBreaks();

    REQUIRE(serial.breaks().size() == 1);
    REQUIRE(breaks.size() == 1);
    CHECK(after == 0);
    CHECK(breaks[0].idA == serial.breaks()[0].idA);
    CHECK(breaks[0].idB == serial.breaks()[0].idB);
    CHECK(breaks[0].mode == models::BreakMode::tension);
    // The same step: the times agree to well within one step
    CHECK(std::abs(breaks[0].time - serial.breaks()[0].time) < 0.01*serial.timeStep());
    std::printf("decomposed pair: break at step %.0f, rank %d owns %zu\n",
        serial.breaks()[0].time/serial.timeStep(), demTestCommunicator->rank(),
        parallel.nOwned());
}


TEST_CASE("decomposed: a world decomposed after breaks, and the shared"
          " break log", "[mpi]")
{
    // The pair of the test above, broken serially, then decomposed: every
    // rank holds the one break (before the shared log, gatherBreaks gave
    // it once per rank); a second pair breaking decomposed is shared to
    // every rank's breaks() at the serial step
    ContactParameters cp;
    cp.modulus = 1e8;
    BondParameters bp;
    bp.modulus = 1e8;
    bp.tensileStrength = 2e6;
    bp.cohesion = 1e12;
    IntegrationParameters ip;
    ip.timeStep = 1e-7;
    const int nRanks = demTestCommunicator->size();
    const double L = 3e-3, r = 0.5e-3;
    const double xb = -L + 2*L/nRanks*(nRanks > 1 ? 1 : 0.5);
    World serial(cp, bp, ip, 1);
    const auto moved = Fixity::fixVelocity | Fixity::fixSpin;
    serial.addParticle({xb - r, 0, 0}, r, 2600, {0, 0, 0}, moved);
    serial.addParticle({xb + r, 0, 0}, r, 2600, {0.2, 0, 0}, moved);
    serial.addParticle({xb - r, 0, 2*L}, r, 2600, {0, 0, 0}, moved);
    serial.addParticle({xb + r, 0, 2*L}, r, 2600, {0, 0, 0}, moved);
    REQUIRE(serial.bondContacts() == 2);
    for (int s = 0; s < 5000 && serial.nBonds() > 1; ++s)
    {
        serial.step();
    }
    REQUIRE(serial.breaks().size() == 1);

    // Pull the second pair apart from here, in both runs
    World parallel = serial;
    for (World* w : {&serial, &parallel})
    {
        for (std::size_t i = 0; i < w->particles().size(); ++i)
        {
            const auto& p = w->particles();
            if (p.id[i] == 3)
            {
                w->setVelocity(std::int32_t(i), {0.2, 0, 0});
            }
        }
    }
    Decomposition d;
    d.lo = {-L, -L, -L};
    d.hi = {L, L, 3*L};
    d.cells = {nRanks, 1, 1};
    parallel.decompose(demTestCommunicator, d);
    CHECK(parallel.gatherBreaks().size() == 1);
    CHECK(parallel.breaks().size() == 1);

    for (int s = 0; s < 5000 && serial.nBonds() > 0; ++s)
    {
        serial.step();
    }
    parallel.run(serial.stepCount() - parallel.stepCount());
    parallel.shareBreaks();
    REQUIRE(serial.breaks().size() == 2);
    REQUIRE(parallel.breaks().size() == 2);
    CHECK(parallel.gatherBreaks().size() == 2);
    CHECK(parallel.breaks()[1].idA == serial.breaks()[1].idA);
    CHECK(std::abs(parallel.breaks()[1].time - serial.breaks()[1].time) < 0.01*serial.timeStep());
    // Sharing again adds nothing
    parallel.shareBreaks();
    CHECK(parallel.breaks().size() == 2);
    CHECK(parallel.gatherState().breaks.size() == 2);
}


TEST_CASE("decomposed: the breaks of one step are logged in the serial"
          " order", "[mpi]")
{
    // Six identical pairs across the first boundary, stacked in z, pulled
    // apart alike: their bonds break in the same step. They are added in
    // an order unlike their positions', and in half of them the pulled
    // particle comes first (the lower id on the +x side), so that the
    // pair list's (Morton) order and orientation differ from the ids'.
    // Both logs must be (time, idA < idB, element) with the normal from A
    // to B, event for event the same. Without orderBreaks the serial log
    // was in the pair list's order (measured: ids 2-3, 6-7, 10-11, 0-1,
    // 8-9, 4-5), and the normal of some pairs reversed.
    ContactParameters cp;
    cp.modulus = 1e8;
    BondParameters bp;
    bp.modulus = 1e8;
    bp.tensileStrength = 2e6;
    bp.cohesion = 1e12;
    IntegrationParameters ip;
    ip.timeStep = 1e-7;
    const int nRanks = demTestCommunicator->size();
    const double L = 3e-3, r = 0.5e-3;
    const double xb = -L + 2*L/nRanks*(nRanks > 1 ? 1 : 0.5);
    World serial(cp, bp, ip, 1);
    const auto moved = Fixity::fixVelocity | Fixity::fixSpin;
    const int level[6] = {3, 0, 5, 1, 4, 2};
    for (int k = 0; k < 6; ++k)
    {
        const double z = -2*L + 1.6e-3*level[k];
        if (k % 2)
        {
            serial.addParticle({xb + r, 0, z}, r, 2600, {0.2, 0, 0}, moved);
            serial.addParticle({xb - r, 0, z}, r, 2600, {0, 0, 0}, moved);
        }
        else
        {
            serial.addParticle({xb - r, 0, z}, r, 2600, {0, 0, 0}, moved);
            serial.addParticle({xb + r, 0, z}, r, 2600, {0.2, 0, 0}, moved);
        }
    }
    REQUIRE(serial.bondContacts() == 6);
    World parallel = serial;
    Decomposition d;
    d.lo = {-L, -L, -3*L};
    d.hi = {L, L, 3*L};
    d.cells = {nRanks, 1, 1};
    parallel.decompose(demTestCommunicator, d);

    for (int s = 0; s < 5000 && serial.nBonds() > 0; ++s)
    {
        serial.step();
    }
    parallel.run(serial.stepCount());
    parallel.shareBreaks();
    const std::vector<BreakEvent>& a = serial.breaks();
    const std::vector<BreakEvent>& b = parallel.breaks();
    REQUIRE(a.size() == 6);
    REQUIRE(b.size() == 6);
    for (std::size_t k = 0; k < 6; ++k)
    {
        CAPTURE(k, a[k].idA, a[k].idB, b[k].idA, b[k].idB);
        CHECK(a[k].time == a[0].time);   // one step
        CHECK(a[k].idA == std::int64_t(2*k));
        CHECK(a[k].idB == std::int64_t(2*k + 1));
        CHECK(b[k].idA == a[k].idA);
        CHECK(b[k].idB == a[k].idB);
        CHECK(std::abs(b[k].time - a[k].time) < 0.01*serial.timeStep());
        // From A to B: +x where A is the fixed particle (k even), -x else
        CHECK(a[k].normal.x == Approx(k % 2 ? -1.0 : 1.0));
        CHECK(b[k].normal.x == Approx(a[k].normal.x));
    }
}


TEST_CASE("decomposed: values summed and least over a particle's copies",
          "[mpi]")
{
    // Every own particle and ghost: sum of 1 over its copies (1 + the ranks
    // that hold it as a ghost) and least rank holding it; checked against
    // the copies' ids gathered from all ranks
    const Packing pk = box(1500, 11);
    World w = bondedBox(pk, false, 3);
    const int nRanks = demTestCommunicator->size();
    const int me = demTestCommunicator->rank();
    w.decompose(demTestCommunicator, std::array<int, 3>{nRanks, 1, 1});
    w.run(20);
    const Particles& p = w.particles();
    const std::size_t n = p.size();
    std::vector<double> ones(n, 1.0), rank(n, double(me));
    std::vector<Vec3> vec(n, Vec3{1.0, 2.0, double(me)});
    w.sumOverCopies(ones);
    w.minOverCopies(rank);
    w.sumOverCopies(vec);

    // Every rank's copies (id, rank)
    std::vector<char> mine;
    ByteWriter out(mine);
    for (std::size_t i = 0; i < n; ++i)
    {
        out.put(p.id[i]);
    }
    std::map<std::int64_t, std::pair<int, int>> copies;     // count, least
    std::map<std::int64_t, int> rankSum;
    int r = 0;
    for (const std::vector<char>& b : demTestCommunicator->allGather(mine))
    {
        ByteReader in(b);
        while (!in.done())
        {
            const auto id = in.get<std::int64_t>();
            auto it = copies.find(id);
            if (it == copies.end())
            {
                copies[id] = {1, r};
            }
            else
            {
                ++it->second.first;
                it->second.second = std::min(it->second.second, r);
            }
            rankSum[id] += r;
        }
        ++r;
    }
    std::size_t nBad = 0, nShared = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        const auto& c = copies.at(p.id[i]);
        nShared += c.first > 1;
        nBad += ones[i] != c.first || rank[i] != c.second
             || vec[i].x != c.first || vec[i].y != 2.0*c.first
             || vec[i].z != rankSum.at(p.id[i]);
    }
    CHECK(nBad == 0);
    if (nRanks > 1)
    {
        CHECK(nShared > 0);
    }
    std::vector<double> wrong(n + 1, 0.0);
    CHECK_THROWS_AS(w.sumOverCopies(wrong), std::invalid_argument);
    std::printf("copies: rank %d, %zu of %zu local particles held by more"
        " than one rank\n", me, nShared, n);
}


TEST_CASE("decomposed: particles crossing boundaries back and forth keep"
          " their bonds and contact history", "[mpi]")
{
    const Packing pk = box(1200, 7);
    for (const bool flat : {false, true})
    {
        World serial = bondedBox(pk, flat, 9);
        serial.removeWalls();
        // Random motion inside, for bond loads and history; small, as the
        // contacts it opens and closes make the motion chaotic, and the
        // round-off difference then grows tenfold per ~300 steps
        Random rng(11);
        for (std::size_t i = 0; i < serial.particles().size(); ++i)
        {
            serial.setVelocity
            (
                std::int32_t(i),
                {rng.uniform(-0.01, 0.01), rng.uniform(-0.01, 0.01), rng.uniform(-0.01, 0.01)}
            );
        }
        // Both start with their first rebuild, so that they re-sort at
        // the same rebuilds
        World parallel = serial;
        parallel.decompose(demTestCommunicator, along(0));
        serial.initialise();
        parallel.initialise();
        const double span = pk.hi.x - pk.lo.x;

        // The whole sample moves +x by a third of its width, back by two
        // thirds, and forth again: particles cross the boundaries each way
        const double dt = serial.timeStep();
        const int phase = 600;
        const double u = span/3.0/(phase*dt);
        std::size_t moved = 0;
        for (const double sign : {1.0, -1.0, -1.0, 1.0})
        {
            for (World* w : {&serial, &parallel})
            {
                for (std::size_t i = 0; i < w->nOwned(); ++i)
                {
                    const Vec3 v = w->particles().v[i];
                    w->setVelocity(std::int32_t(i), v + Vec3{sign*u, 0, 0});
                }
            }
            const Particles before = parallel.gatherParticles();
            serial.run(phase);
            parallel.run(phase);
            const Particles after = parallel.gatherParticles();
            for (std::size_t i = 0; i < before.size(); ++i)
            {
                const Decomposition& d = parallel.decomposition();
                moved += d.owner(before.x[i]) != d.owner(after.x[i]);
            }
            for (World* w : {&serial, &parallel})
            {
                for (std::size_t i = 0; i < w->nOwned(); ++i)
                {
                    const Vec3 v = w->particles().v[i];
                    w->setVelocity(std::int32_t(i), v - Vec3{sign*u, 0, 0});
                }
            }
        }
        const Difference d = compare
        (
            serial.gatherParticles(), parallel.gatherParticles(), 0.5e-3
        );
        const std::size_t nb = parallel.nBondsTotal();
        std::printf
        (
            "decomposed %s, crossing: %zu changes of subdomain, %zu bonds,"
            " x %.2e, v %.2e, f %.2e\n",
            flat ? "flat joints" : "parallel bonds", moved, nb, d.x, d.v, d.f
        );
        CHECK(nb == serial.nBonds());
        CHECK(serial.nBonds() > 1000);
        if (demTestCommunicator->size() > 1)
        {
            CHECK(moved > 200);
        }
        CHECK(d.x < 1e-9);
        CHECK(d.v < 1e-9);
        CHECK(d.f < 1e-9);
    }
}


TEST_CASE("decomposed: bad decompositions are refused", "[mpi]")
{
    const Packing pk = box(300, 3);
    World w = bondedBox(pk, false, 5);
    const int n = demTestCommunicator->size();
    CHECK_THROWS_WITH
    (
        World(w).decompose(demTestCommunicator, std::array<int, 3>{n + 1, 1, 1}),
        Catch::Contains("subdomains for")
    );
    if (n > 1)
    {
        // Thin boxes: the cube is ~9 mm, the shell 2.3 mm
        CHECK_THROWS_WITH
        (
            World(w).decompose(demTestCommunicator, std::array<int, 3>{n, 1, 1}, 6e-3),
            Catch::Contains("thinner than the ghost shell")
        );
    }
    World d = w;
    d.decompose(demTestCommunicator, along(2));
    CHECK_THROWS_WITH
    (
        d.bondContacts(World::BondDraw::sequence),
        Catch::Contains("drawn in sequence on a decomposed world")
    );
    CHECK_THROWS_WITH(d.addBond(0, 1), Catch::Contains("not on a decomposed world"));

    // Parts that are not one world's: refused on every rank, nothing changed
    {
        const Particles& P = w.particles();
        const int me = demTestCommunicator->rank();
        const std::size_t nPart = P.size()/std::size_t(n);
        const auto part = [&](std::int64_t shift)
        {
            World q(w.contactParameters(), w.bondParameters(), w.integration());
            std::vector<std::int64_t> ids;
            for (std::size_t i = std::size_t(me)*nPart; i < std::size_t(me + 1)*nPart; ++i)
            {
                q.addParticle(P.x[i], P.radius[i], 2600);
                ids.push_back(std::int64_t(i - std::size_t(me)*nPart)*n + me + shift);
            }
            return std::make_pair(q, ids);
        };
        const Decomposition boxes = d.decomposition();
        auto good = part(0);
        good.first.decomposeParts(demTestCommunicator, boxes, 0.0, good.second);
        double total = double(good.first.nOwned());
        good.first.sumOverRanks(&total, 1);
        CHECK(total == double(nPart*std::size_t(n)));
        auto shifted = part(1);   // ids 1..N: not 0..N-1
        CHECK_THROWS_WITH
        (
            shifted.first.decomposeParts(demTestCommunicator, boxes, 0.0, shifted.second),
            Catch::Contains("not one world's parts")
        );
        CHECK_FALSE(shifted.first.decomposed());
        auto few = part(0);
        few.second.pop_back();   // an id short
        CHECK_THROWS_WITH
        (
            few.first.decomposeParts(demTestCommunicator, boxes, 0.0, few.second),
            Catch::Contains("not one world's parts")
        );
    }
}


TEST_CASE("decomposed: the state file written by all ranks restarts a"
          " serial run and a decomposed one", "[mpi]")
{
    const Packing pk = box(1500, 4);
    for (const bool flat : {false, true})
    {
        World serial = bondedBox(pk, flat, 6);
        confineAndLoad(serial);
        World parallel = serial;
        parallel.decompose(demTestCommunicator, along(2));
        // The same, decomposed alike, through a communicator without
        // parallel HDF5
        World gathered = serial;
        gathered.decompose
        (
            std::make_shared<GatheringCommunicator>(demTestCommunicator),
            along(2)
        );
        serial.initialise();
        parallel.initialise();
        gathered.initialise();

        serial.run(300);
        parallel.run(300);
        gathered.run(300);
        const std::string path = "decomposedRestart.h5";
        io::writeState(parallel, path);

        // Every rank wrote its own rows (parallel HDF5); read back, the
        // file is the state gathered to rank 0 and written by it, bit for
        // bit
        const bool parallelHdf5 = demTestCommunicator->parallelFileAccess() >= 0;
        if (parallelHdf5)
        {
            const std::string reference = "decomposedRestartGathered.h5";
            io::writeState(gathered, reference);
            World a(ContactParameters{}, BondParameters{}, IntegrationParameters{});
            World b(ContactParameters{}, BondParameters{}, IntegrationParameters{});
            io::readState(a, path);
            io::readState(b, reference);
            CHECK(sameState(a, b));
            // Every rank has read it before it goes
            parallel.anyRank(false);
            if (demTestCommunicator->rank() == 0)
            {
                std::remove(reference.c_str());
            }
        }
        std::printf("decomposed restart: state file written %s\n",
            parallelHdf5 ? "by every rank (parallel HDF5)" : "gathered to rank 0");

        // The file is a serial World's: read by one process ...
        World restartedSerial(ContactParameters{}, BondParameters{}, IntegrationParameters{});
        io::readState(restartedSerial, path);
        CHECK(restartedSerial.particles().size() == serial.particles().size());
        CHECK(restartedSerial.nBonds() == serial.nBonds());
        CHECK(restartedSerial.stepCount() == serial.stepCount());
        // ... or decomposed again over the ranks
        World restartedParallel(ContactParameters{}, BondParameters{}, IntegrationParameters{});
        io::readState(restartedParallel, path);
        restartedParallel.decompose(demTestCommunicator, along(0));

        serial.run(300);
        parallel.run(300);
        restartedSerial.run(300);
        restartedParallel.run(300);
        const Particles ref = serial.gatherParticles();
        const Difference a = compare(ref, parallel.gatherParticles(), 0.5e-3);
        const Difference b = compare(ref, restartedSerial.gatherParticles(), 0.5e-3);
        const Difference c = compare(ref, restartedParallel.gatherParticles(), 0.5e-3);
        double fw = 0, fwMax = 0;
        for (std::size_t k = 0; k < serial.walls().size(); ++k)
        {
            fwMax = std::max(fwMax, norm(serial.walls()[k].force));
            fw = std::max(fw, norm(serial.walls()[k].force - restartedParallel.walls()[k].force));
            fw = std::max(fw, norm(serial.walls()[k].force - restartedSerial.walls()[k].force));
        }
        fw /= fwMax;
        std::printf
        (
            "decomposed restart (%s): uninterrupted f %.2e, restarted serial"
            " x %.2e f %.2e, restarted decomposed x %.2e f %.2e, walls %.2e\n",
            flat ? "flat joints" : "parallel bonds", a.f, b.x, b.f, c.x, c.f, fw
        );
        CHECK(restartedSerial.nBonds() == serial.nBonds());
        CHECK(restartedParallel.nBondsTotal() == serial.nBonds());
        CHECK(restartedSerial.stepCount() == serial.stepCount());
        CHECK(b.x < 1e-9);
        CHECK(b.f < 1e-9);
        CHECK(c.x < 1e-9);
        CHECK(c.f < 1e-9);
        CHECK(fw < 1e-9);
        if (demTestCommunicator->rank() == 0)
        {
            std::remove(path.c_str());
        }
    }
}


TEST_CASE("decomposed: a restart on as many ranks over the same boxes reads"
          " each rank's rows and goes on bit for bit", "[mpi]")
{
    // The file holds its writers' layout only when every rank writes its
    // rows (parallel HDF5, which the build links)
    REQUIRE(demTestCommunicator->parallelFileAccess() >= 0);
    const Packing pk = box(1500, 4);
    for (const bool flat : {false, true})
    {
        // Bonds weak enough to break under the loading, and a re-sort at
        // every other rebuild, so that migration, Morton order and the
        // break log all change after the restart
        World w = bondedBox(pk, flat, 6, 4e5);
        IntegrationParameters ip = w.integration();
        ip.sortInterval = 2;
        w.setIntegration(ip);
        confineAndLoad(w);
        w.decompose(demTestCommunicator, along(0), 0.0, true);
        w.initialise();
        w.run(300);
        const std::string path = "restartPart.h5";
        io::writeState(w, path);
        const std::size_t breaksAtWrite = w.gatherBreaks().size();
        const std::uint64_t rebuildsAtWrite = w.counters().rebuilds;

        World r(ContactParameters{}, BondParameters{}, IntegrationParameters{});
        REQUIRE(io::readStatePart(r, path, demTestCommunicator, w.decomposition()));
        CHECK(r.decomposed());
        CHECK(r.nOwned() == w.nOwned());
        CHECK(r.particles().size() == w.particles().size());
        CHECK(r.ghostShell() == w.ghostShell());
        CHECK(r.nBondsTotal() == w.nBondsTotal());

        // Another decomposition, or a serial World's file: not this
        // file's layout, the world untouched
        Decomposition other = w.decomposition();
        other.lo.x -= 1e-4;
        World u(ContactParameters{}, BondParameters{}, IntegrationParameters{});
        CHECK(!io::readStatePart(u, path, demTestCommunicator, other));
        CHECK(u.particles().size() == 0);
        CHECK(!u.decomposed());

        w.run(500);
        r.run(500);
        const std::size_t breaks = w.gatherBreaks().size();
        std::printf
        (
            "restart of each rank's rows (%s, %d ranks): %zu breaks before the"
            " write, %zu after; %llu rebuilds after\n",
            flat ? "flat joints" : "parallel bonds", demTestCommunicator->size(),
            breaksAtWrite, breaks - breaksAtWrite,
            static_cast<unsigned long long>(w.counters().rebuilds - rebuildsAtWrite)
        );
        // The test means something only if the run after the restart
        // breaks bonds and rebuilds (migration, re-sorting)
        CHECK(breaks > breaksAtWrite);
        CHECK(w.counters().rebuilds >= rebuildsAtWrite + 2);
        // Each rank's part, bit for bit
        CHECK(r.nOwned() == w.nOwned());
        CHECK(r.particles().size() == w.particles().size());
        CHECK(r.particles().id == w.particles().id);
        CHECK(sameBytes(r.particles().x, w.particles().x));
        CHECK(sameBytes(r.particles().f, w.particles().f));
        // and the whole state
        WorldState sa = w.gatherState(), sb = r.gatherState();
        World a(sa.contact, sa.bond, sa.integration);
        World b(sb.contact, sb.bond, sb.integration);
        a.restore(std::move(sa));
        b.restore(std::move(sb));
        CHECK(sameState(a, b));
        w.anyRank(false);
        if (demTestCommunicator->rank() == 0)
        {
            std::remove(path.c_str());
        }
    }
}


TEST_CASE("decomposed: a state file read in part by each rank is the world"
          " that reading it whole and decomposing it gives", "[mpi]")
{
    const Packing pk = box(1500, 4);
    const std::shared_ptr<Communicator>& comm = demTestCommunicator;
    for (const bool flat : {false, true})
    {
        // A serial World's file, with breaks, contact history, servo walls
        World serial = bondedBox(pk, flat, 6, 4e5);
        confineAndLoad(serial);
        serial.initialise();
        serial.run(200);
        const std::string path = "readInPart.h5";
        if (comm->rank() == 0)
        {
            io::writeState(serial, path);
        }
        double wait = 0;
        comm->max(&wait, 1);
        // and the file of that world decomposed along x (rows rank by rank)
        World byX = serial;
        byX.decompose(comm, along(0));
        byX.run(50);
        const std::string pathX = "readInPartX.h5";
        io::writeState(byX, pathX);

        for (const std::string& file : {path, pathX})
        {
            for (const int axis : {1, 2})
            {
                // The reference: the whole state on every rank, decomposed
                World whole(ContactParameters{}, BondParameters{}, IntegrationParameters{});
                io::readState(whole, file);
                whole.decompose(comm, along(axis), whole.defaultGhostShell() + 1e-4, true);
                World part(ContactParameters{}, BondParameters{}, IntegrationParameters{});
                CHECK(!io::readStateDecomposed(part, file, comm, whole.decomposition(), 1e-4));
                CHECK(part.ghostShell() == whole.ghostShell());
                CHECK(samePart(part, whole));
                whole.run(200);
                part.run(200);
                CHECK(samePart(part, whole));
                std::printf
                (
                    "read in part (%s, %s file, along %d, %d ranks): %zu own,"
                    " %zu ghosts, %zu breaks\n",
                    flat ? "flat joints" : "parallel bonds",
                    file == path ? "serial" : "decomposed", axis, comm->size(),
                    part.nOwned(), part.particles().size() - part.nOwned(),
                    part.gatherBreaks().size()
                );
            }
        }
        // The decomposed file on its own decomposition: each rank's rows
        World same(ContactParameters{}, BondParameters{}, IntegrationParameters{});
        CHECK(io::readStateDecomposed(same, pathX, comm, byX.decomposition()));
        CHECK(samePart(same, byX));
        comm->max(&wait, 1);

        // A file cut short: every rank throws, naming it, its world as it was
        const std::string cut = "readInPartCut.h5";
        if (comm->rank() == 0)
        {
            std::ifstream in(path, std::ios::binary);
            std::string bytes((std::istreambuf_iterator<char>(in)), {});
            std::ofstream(cut, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()/2));
        }
        comm->max(&wait, 1);
        World kept = byX;
        bool threw = false;
        try
        {
            io::readStateDecomposed(kept, cut, comm, byX.decomposition());
        }
        catch (const io::StateFileError& e)
        {
            threw = std::string(e.what()).find(cut) != std::string::npos;
        }
        CHECK(threw);
        CHECK(samePart(kept, byX));
        comm->max(&wait, 1);
        if (comm->rank() == 0)
        {
            std::remove(cut.c_str());
        }
        if (comm->rank() == 0)
        {
            std::remove(path.c_str());
            std::remove(pathX.c_str());
        }
    }
}


namespace
{

//- A small genesis sample, bonds of 1 MPa (breakable), as testLabTest's
World rockSample()
{
    GenesisParameters gp;
    gp.packing.lo = Vec3{0, 0, 0};
    gp.packing.hi = Vec3{0.009, 0.009, 0.013};
    gp.packing.rMin = 0.5e-3;
    gp.packing.rMax = 1.0e-3;
    gp.packing.porosity = 0.4;
    gp.packing.modulus = 1e8;
    gp.packing.relaxSteps = 200;
    gp.packing.seed = 2;
    gp.seed = 2;
    gp.contact.modulus = 1e8;
    gp.contact.stiffnessRatio = 2.5;
    gp.contact.friction = 0.5;
    gp.bond.modulus = 1e8;
    gp.bond.stiffnessRatio = 2.5;
    gp.bond.tensileStrength = 1e6;
    gp.bond.tensileStrengthStd = 0.2e6;
    gp.bond.cohesion = 1e6;
    gp.bond.cohesionStd = 0.2e6;
    gp.bond.gapTolerance = 0.05e-3;
    gp.install.stress = 1e5;
    gp.install.friction = 0.5;
    GenesisReport report;
    return generateSample(gp, report);
}

//- The sample with every centre moved by delta in a random direction
World perturbed(const World& sample, double delta, std::uint64_t seed)
{
    World w(sample);
    Random rng(seed);
    for (std::size_t i = 0; i < w.particles().size(); ++i)
    {
        const Vec3 d{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
        w.setPosition(std::int32_t(i), w.particles().x[i] + delta*d);
    }
    return w;
}

} // namespace


TEST_CASE("decomposed: a lab test's UCS and tensile strength agree with"
          " serial within the round-off band", "[mpi][labtest]")
{
    const World sample = rockSample();
    // The band: serial runs of the sample with every centre moved by
    // 1e-12 rMin (5e-16 m, a few ulps of a coordinate), which once bonds
    // break spreads the results as round-off does
    for (const LabTestType test : {LabTestType::uniaxialCompression, LabTestType::directTension})
    {
        LabTestParameters p;
        p.strainRate = 2.0;
        p.maxStrain = 0.02;
        p.progressFraction = 0;
        const LabTestResult serial = runLabTest(test, sample, p);
        double band = 0, breakBand = 0;
        for (std::uint64_t k = 1; k <= 3; ++k)
        {
            const LabTestResult q = runLabTest(test, perturbed(sample, 0.5e-15, k), p);
            band = std::max(band, std::abs(q.strength - serial.strength));
            breakBand = std::max
            (
                breakBand, std::abs(double(q.broken) - double(serial.broken))
            );
        }
        LabTestParameters pp = p;
        pp.communicator = demTestCommunicator;
        const LabTestResult parallel = runLabTest(test, sample, pp);
        const double d = std::abs(parallel.strength - serial.strength);
        std::printf
        (
            "decomposed %s: serial %.9g Pa, decomposed %.9g Pa (%zu broken"
            " against %zu, band %.0f), difference %.3g, round-off band %.3g"
            " (%.2g %%)\n",
            labTestName(test), serial.strength, parallel.strength,
            parallel.broken, serial.broken, breakBand, d, band,
            100*band/serial.strength
        );
        // The break count at the end alike: within twice its band, + 2
        CHECK
        (
            std::abs(double(parallel.broken) - double(serial.broken))
         <= 2*breakBand + 2
        );
        CHECK(parallel.nParticles == serial.nParticles);
        CHECK(parallel.nBonds == serial.nBonds);
        CHECK(serial.broken > 30);
        // Within twice the band of three perturbed runs, and the band is
        // round-off's: a few per cent at most
        CHECK(d <= 2*band + 1e-9*serial.strength);
        CHECK(band < 0.05*serial.strength);
        if (demTestCommunicator->size() == 1)
        {
            CHECK(parallel.strength == serial.strength);
        }
    }
}


TEST_CASE("decomposed: balanced planes give each rank as many particles of"
          " an uneven sample, with the same response", "[mpi]")
{
    // A sample twice as dense in its lower x half: the finer particles
    const Packing coarse = box(800, 12);
    PackingParameters pp;
    pp.lo = Vec3{coarse.lo.x - 0.5*(coarse.hi.x - coarse.lo.x), coarse.lo.y, coarse.lo.z};
    pp.hi = Vec3{coarse.lo.x, coarse.hi.y, coarse.hi.z};
    pp.rMin = 0.35e-3;
    pp.rMax = 0.7e-3;
    pp.porosity = 0.4;
    pp.modulus = 1e8;
    pp.seed = 13;
    pp.relaxSteps = 300;
    const Packing fine = packBox(pp);
    Packing pk = coarse;
    pk.lo = pp.lo;
    for (std::size_t i = 0; i < fine.x.size(); ++i)
    {
        pk.x.push_back(fine.x[i]);
        pk.radius.push_back(fine.radius[i]);
    }
    World serial = bondedBox(pk, false, 5);
    serial.removeWalls();
    Random rng(3);
    for (std::size_t i = 0; i < serial.particles().size(); ++i)
    {
        serial.setVelocity
        (
            std::int32_t(i),
            {rng.uniform(-0.01, 0.01), rng.uniform(-0.01, 0.01), rng.uniform(-0.01, 0.01)}
        );
    }
    World equal = serial;
    World balanced = serial;
    equal.decompose(demTestCommunicator, along(0));
    balanced.decompose(demTestCommunicator, along(0), 0.0, true);
    serial.initialise();
    equal.initialise();
    balanced.initialise();
    double counts[2] = {double(equal.nOwned()), double(balanced.nOwned())};
    double most[2] = {counts[0], counts[1]};
    demTestCommunicator->max(most, 2);
    serial.run(400);
    balanced.run(400);
    const Difference d = compare
    (
        serial.gatherParticles(), balanced.gatherParticles(), 0.35e-3
    );
    const double n = double(serial.particles().size());
    const int ranks = demTestCommunicator->size();
    std::printf
    (
        "decomposed uneven sample, %.0f particles: largest rank %.0f (equal"
        " boxes), %.0f (balanced); balanced x %.2e f %.2e\n",
        n, most[0], most[1], d.x, d.f
    );
    // Balanced: within 1 % of n/ranks (plus one for the rounding)
    CHECK(most[1] <= n/ranks*1.01 + 1);
    if (ranks > 1)
    {
        CHECK(most[0] > n/ranks*1.1);
    }
    CHECK(d.x < 1e-9);
    CHECK(d.f < 1e-9);
}


TEST_CASE("decomposed: bonding on the ranks makes the bonds a serial world"
          " makes by ids, bit for bit (parallel bonds with strength groups,"
          " flat joints with gapped elements), along x, y and z",
          "[mpi][bond]")
{
    const Packing pk = box(3000, 21);
    const int ranks = demTestCommunicator->size();
    for (const bool flatJoint : {false, true})
    {
        World serial = boxWorld(pk, flatJoint, 5, 5e6, flatJoint ? 1 : 3);
        const std::size_t nSerial = serial.bondContacts(World::BondDraw::byIds);
        const WorldState s = World::inIdOrder(serial.state());
        REQUIRE(nSerial == s.bonds.size());
        for (int axis = 0; axis < 3; ++axis)
        {
            std::array<int, 3> cells{1, 1, 1};
            cells[std::size_t(axis)] = ranks;
            World w = boxWorld(pk, flatJoint, 5, 5e6, flatJoint ? 1 : 3);
            w.decompose(demTestCommunicator, cells);
            CHECK_THROWS_AS
            (
                w.bondContacts(World::BondDraw::sequence), std::logic_error
            );
            const std::size_t made = w.bondContacts();
            const WorldState g = w.gatherState();
            std::printf
            (
                "decomposed bonding (%s, axis %d, %d ranks): %zu bonds on"
                " this rank of %zu (serial %zu)\n",
                flatJoint ? "flat joints" : "parallel bonds", axis, ranks,
                w.bonds().size(), made, nSerial
            );
            CHECK(made == nSerial);
            CHECK(sameBytes(g.bonds, s.bonds));
            CHECK(sameBytes(g.faces, s.faces));
            CHECK(sameBytes(g.elements, s.elements));
        }
        if (flatJoint)
        {
            std::size_t gapped = 0;
            for (const models::ElementState& e : s.elements)
            {
                gapped += e.bonded == 0;
            }
            // a fifth of the elements drawn gapped (the pairs whose every
            // element drew gapped are not bonded)
            CHECK(double(gapped) > 0.1*double(s.elements.size()));
        }
    }
}


//- The bonds of a whole state (gatherState: in id order) made again on a
//  serial world of its particles, with the strengths drawn by ids from a
//  world of this seed that has drawn nothing (the genesis's bonded world)
std::vector<models::Bond> bondedByIds
(
    const WorldState& s, const GenesisParameters& gp
)
{
    World fresh(gp.contact, gp.bond, gp.integration, gp.seed);
    for (std::size_t i = 0; i < s.particles.size(); ++i)
    {
        fresh.addParticle(s.particles.x[i], s.particles.radius[i], 1000.0);
    }
    fresh.bondContacts(World::BondDraw::byIds);
    return World::inIdOrder(fresh.state()).bonds;
}


TEST_CASE("decomposed: genesis over the ranks gives a decomposed sample, again"
          " bit for bit, of the serial sample's statistics, each bond drawn by"
          " ids as a serial world would draw it",
          "[mpi][genesis]")
{
    // The physics tests' sample (tests/dem/testGenesis.cpp): 13 mm, radii
    // 0.5-1 mm, a 1.5 mm bore. 3 ranks give boxes of 4.3 mm along x, the
    // install world's ghost shell (a floater grown by half) 3.3 mm.
    const GenesisParameters gp = test::withHole(test::smallSample(11, 0.013));
    GenesisReport rs;
    const World serial = generateSample(gp, rs);
    GenesisReport r;
    const World w = generateSample(gp, r, GenesisLog(), demTestCommunicator);
    GenesisReport r2;
    const World w2 = generateSample(gp, r2, GenesisLog(), demTestCommunicator);
    const int ranks = demTestCommunicator->size();
    std::printf
    (
        "decomposed genesis on %d: %zu particles (serial %zu), porosity %.4f"
        " (%.4f), installed %.4f (%.4f), coordination %.3f (%.3f), bonds"
        " %zu (%zu), floating %zu -> %zu (%zu -> %zu), grown %zu (%zu),"
        " Love-Weber %.5g (%.5g) Pa, %llu install steps (%llu)\n",
        ranks, r.nParticles, rs.nParticles, r.porosity, rs.porosity,
        r.installedPorosity, rs.installedPorosity, r.coordination,
        rs.coordination, r.nBonds, rs.nBonds, r.nFloatingInitial,
        r.nFloating, rs.nFloatingInitial, rs.nFloating, r.nGrown, rs.nGrown,
        r.particleStress, rs.particleStress,
        (unsigned long long)r.installSteps, (unsigned long long)rs.installSteps
    );

    // Decomposed: each rank holds its part, no rank the whole
    REQUIRE(w.decomposed());
    double owned[2] = {double(w.nOwned()), double(w.nOwned())};
    w.sumOverRanks(owned, 1);
    w.maxOverRanks(owned + 1, 1);
    CHECK(owned[0] == double(r.nParticles));
    if (ranks > 1)
    {
        CHECK(owned[1] < 0.75*owned[0]);
    }
    // Determinism: the same number of ranks, the same sample
    const WorldState g = w.gatherState();
    {
        World a(gp.contact, gp.bond, gp.integration), b(a);
        a.restore(w.gatherState());
        b.restore(w2.gatherState());
        CHECK(sameState(a, b));
    }
    CHECK(r.porosity == r2.porosity);
    CHECK(r.nBonds == g.bonds.size());
    // The bonds are those a serial world of these particles makes by ids,
    // bit for bit: the same pairs, geometry and strengths
    {
        const std::vector<models::Bond> expected = bondedByIds(g, gp);
        CHECK(sameBytes(g.bonds, expected));
        std::size_t nStrengthsEqual = 0;
        const WorldState gs = World::inIdOrder(serial.state());
        for (std::size_t k = 0; k < std::min(expected.size(), gs.bonds.size()); ++k)
        {
            nStrengthsEqual += expected[k].sigmaC == gs.bonds[k].sigmaC;
        }
        if (ranks == 1)
        {
            // One rank steps as the serial World does: the same particles
            // and pairs bonded, the strengths drawn otherwise (by ids)
            const WorldState gs = World::inIdOrder(serial.state());
            CHECK(sameBytes(g.particles.x, gs.particles.x));
            CHECK(sameBytes(g.particles.radius, gs.particles.radius));
            REQUIRE(g.bonds.size() == gs.bonds.size());
            bool samePairs = true;
            for (std::size_t k = 0; k < g.bonds.size(); ++k)
            {
                const models::Bond& x = g.bonds[k];
                const models::Bond& y = gs.bonds[k];
                samePairs = samePairs && x.i == y.i && x.j == y.j
                    && x.knA == y.knA && x.ksJ == y.ksJ && x.invArea == y.invArea;
            }
            CHECK(samePairs);
            // strengths of sd 1 MPa: no two draws alike
            CHECK(nStrengthsEqual == 0);
        }
    }

    // The serial tests' physics, with their bounds (testGenesis.cpp)
    CHECK(r.installConverged);
    CHECK(r.packingPorosity == Approx(gp.packing.porosity).margin(0.002));
    CHECK(r.installedPorosity == Approx(gp.packing.porosity).margin(0.03));
    CHECK(r.coordination > 4.0);
    CHECK(r.coordination < 6.0);
    CHECK(r.bondsPerParticle >= r.coordination);
    CHECK(2*r.nFloating <= r.nFloatingInitial);
    CHECK(double(r.nFloating) <= 0.05*double(r.nPacked));
    CHECK(r.maxGrowth <= gp.floaters.maxGrowth + 1e-12);
    CHECK(r.nGrown > 0);
    for (int k = 0; k < 6; ++k)
    {
        CHECK(r.wallStress[k]
           == Approx(gp.install.stress).epsilon(gp.install.tolerance));
    }
    CHECK(r.particleStress == Approx(r.meanWallStress).epsilon(0.02));
    CHECK(r.forceRatio < gp.install.forceRatio);
    CHECK(r.nParticles + r.nDeleted == r.nPacked);
    CHECK(r.nPacked == rs.nPacked);     // the same radii
    std::size_t inHole = 0;
    for (std::size_t i = 0; i < g.particles.size(); ++i)
    {
        const Particles& P = g.particles;
        inHole += axisDistance(gp.borehole, P.x[i]) < gp.borehole.radius + P.radius[i];
    }
    CHECK(inHole == 0);

    // Against the serial sample. Bands: the serial genesis's spread over 8
    // packing seeds (11-18: installed porosity 0.412-0.417, with the bore
    // 0.451-0.460, coordination 4.48-4.61) and the decomposed runs'
    // differences from the serial run of the same seed (2 ranks, the same
    // seeds: up to 0.0044, 0.008 and 0.26, doc/libdem.md)
    CHECK(r.installedPorosity == Approx(rs.installedPorosity).margin(0.005));
    CHECK(r.porosity == Approx(rs.porosity).margin(0.01));
    CHECK(r.coordination == Approx(rs.coordination).margin(0.3));
}
