// Whole-system tests: servo walls on a bonded box, symmetry planes,
// determinism.
#include "dem/procedures/Packing.hpp"
#include "dem/World.hpp"
#include "dem/analysis/Escape.hpp"
#include "dem/kernels/PairForces.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cfenv>
#include <cstdio>
#include <cmath>
#include <cstring>
#include <string>

using namespace dem;

namespace
{
Packing smallBox(std::uint64_t seed)
{
    PackingParameters pp;
    pp.nParticles = 800;
    pp.rMin = 0.5e-3;
    pp.rMax = 1.0e-3;
    pp.porosity = 0.4;
    pp.modulus = 1e8;
    pp.seed = seed;
    pp.relaxSteps = 300;
    return packBox(pp);
}

//- strength, spread: the bonds' sigma_c and c and their standard deviation
//  (by default too strong to break)
World bondedBox
(
    const Packing& pk, std::uint64_t seed, double strength = 1e12,
    double spread = 0.0,
    ContactParameters::Stiffness stiffness =
        ContactParameters::Stiffness::modulus,
    bool bond = true,
    double rollingFriction = 0.0
)
{
    ContactParameters cp;
    cp.stiffness = stiffness;
    cp.rollingFriction = rollingFriction;
    cp.modulus = 1e8;
    cp.stiffnessRatio = 2.5;
    cp.friction = 0.5;
    BondParameters bp;
    bp.modulus = 1e8;
    bp.stiffnessRatio = 2.5;
    bp.tensileStrength = strength;
    bp.tensileStrengthStd = spread;
    bp.cohesion = strength;
    bp.cohesionStd = spread;
    bp.gapTolerance = 0.05e-3;
    IntegrationParameters ip;
    World world(cp, bp, ip, seed);
    addPacking(world, pk, 2600, 0.0);
    if (bond)
    {
        world.bondContacts();
    }
    return world;
}
}

TEST_CASE("packing reaches the target porosity and is dense",
          "[unit][packing]")
{
    const Packing pk = smallBox(1);
    World world = bondedBox(pk, 1);
    world.initialise();
    const double coord = 2.0*double(world.nContacts())/double(pk.x.size());
    std::printf("packing: porosity %.4f, contacts/particle %.2f, bonds %zu\n",
        pk.porosity, coord, world.nBonds());
    // Radii are drawn until the volume fits: porosity within 1 % of target
    CHECK(pk.porosity == Approx(0.4).margin(0.01));
    // A jammed packing: mean coordination well above the isostatic 4
    CHECK(coord > 4.0);
    // Every particle inside the box
    for (std::size_t k = 0; k < pk.x.size(); ++k)
    {
        CHECK(pk.x[k].x > pk.lo.x);
        CHECK(pk.x[k].z < pk.hi.z);
    }
}

TEST_CASE("servo walls hold a set stress on a bonded box within 1 %",
          "[physics][walls]")
{
    const Packing pk = smallBox(2);
    World world = bondedBox(pk, 2);
    const double target = 1e6;
    for (std::size_t k = 0; k < world.walls().size(); ++k)
    {
        Wall& W = world.wall(k);
        W.motion = Wall::Motion::servo;
        W.targetStress = target;
        W.maxSpeed = 0.05;
    }
    world.run(4000);
    // Mean and worst stress over a further window of steps
    double worst = 0.0;
    std::vector<double> mean(6, 0.0);
    const int window = 500;
    for (int s = 0; s < window; ++s)
    {
        world.step();
        for (int k = 0; k < 6; ++k)
        {
            const double sk = world.walls()[k].stress;
            mean[k] += sk/window;
            worst = std::max(worst, std::abs(sk/target - 1));
        }
    }
    for (int k = 0; k < 6; ++k)
    {
        std::printf("servo wall %d: mean stress %.6g (rel err %.3g)\n",
            k, mean[k], mean[k]/target - 1);
        CHECK(mean[k] == Approx(target).epsilon(0.01));
    }
    std::printf("servo: worst instantaneous rel err %.3g\n", worst);
    CHECK(worst < 0.01);
}

TEST_CASE("symmetry plane: touching particles keep zero normal velocity",
          "[unit][walls]")
{
    ContactParameters cp;
    cp.modulus = 1e8;
    IntegrationParameters ip;
    ip.damping = 0.0;
    World world(cp, BondParameters{}, ip);
    world.addParticle({0.0, 0, 0}, 1e-3, 2600, {1, 2, 3});
    world.addParticle({5e-3, 0, 0}, 1e-3, 2600, {1, 2, 3});
    world.setSpin(0, {4, 5, 6});
    world.addSymmetryPlane(SymmetryPlane{{0.5e-3, 0, 0}, {1, 0, 0}});
    world.run(10);
    const Particles& P = world.particles();
    const std::int32_t a = world.indexOf(0), b = world.indexOf(1);
    CHECK(P.v[a].x == 0.0);
    CHECK(P.v[a].y == 2.0);
    CHECK(P.w[a].x == 4.0);
    CHECK(P.w[a].y == 0.0);
    CHECK(P.v[b].x == 1.0);   // not touching: free
}

TEST_CASE("same seed gives bit-identical runs", "[unit][determinism]")
{
    auto runOnce = [](std::uint64_t seed)
    {
        const Packing pk = smallBox(seed);
        World world = bondedBox(pk, seed);
        Wall& top = world.wall(BoxWall::zMax);
        top.motion = Wall::Motion::velocity;
        top.velocity = {0, 0, -0.05};
        world.run(1500);
        std::vector<double> out;
        const Particles& P = world.particles();
        for (std::size_t i = 0; i < P.size(); ++i)
        {
            out.push_back(double(P.id[i]));
            out.push_back(P.x[i].x);
            out.push_back(P.x[i].y);
            out.push_back(P.x[i].z);
            out.push_back(P.w[i].z);
        }
        out.push_back(double(world.nBonds()));
        out.push_back(world.walls()[5].stress);
        return out;
    };
    const auto a = runOnce(5);
    const auto b = runOnce(5);
    const auto c = runOnce(6);
    REQUIRE(a.size() == b.size());
    CHECK(std::memcmp(a.data(), b.data(), a.size()*sizeof(double)) == 0);
    CHECK(a != c);
}

TEST_CASE("a non-finite state stops the run with the particle's id",
          "[unit][errors]")
{
    ContactParameters cp;
    cp.modulus = 1e8;
    World world(cp, BondParameters{}, IntegrationParameters{});
    world.addParticle({0, 0, 0}, 1e-3, 2600);
    world.addParticle({5e-3, 0, 0}, 1e-3, 2600);
    world.run(5);
    world.setFluidLoad(world.indexOf(1), {std::nan(""), 0, 0}, {0, 0, 0});
    CHECK_THROWS_WITH(world.run(5), Catch::Contains("particle id 1"));
}

TEST_CASE("escape: a particle beyond the margin outside a wall is found",
          "[unit][walls][errors]")
{
    World world(ContactParameters{}, BondParameters{}, IntegrationParameters{});
    world.addParticle({0, 0, 0}, 1e-3, 2600);
    world.addParticle({5e-3, 0, 0}, 1e-3, 2600);
    world.addParticle({9e-3, 0, 0}, 1e-3, 2600);
    using analysis::findEscape;

    // No walls: no box to leave
    CHECK(findEscape(world.particles(), world.walls(), 1e-3).particle == -1);

    // Walls at x = -2 mm and 7 mm, normals into the box: particle id 2 is
    // 2 mm outside the second
    Wall lo, hi;
    lo.point = {-2e-3, 0, 0};
    lo.normal = {1, 0, 0};
    hi.point = {7e-3, 0, 0};
    hi.normal = {-1, 0, 0};
    world.addWall(lo);
    world.addWall(hi);

    const auto e = findEscape(world.particles(), world.walls(), 1e-3);
    CHECK(e.particle == world.indexOf(2));
    CHECK(e.wall == 1);
    CHECK(e.outside == Approx(2e-3).epsilon(1e-12));
    // within a wider margin: not escaped
    CHECK(findEscape(world.particles(), world.walls(), 2.5e-3).particle == -1);

    // A non-finite position counts as outside
    Vec3 x0 = world.particles().x[world.indexOf(0)];
    x0.x = std::nan("");
    world.setPosition(world.indexOf(0), x0);
    const auto f = findEscape(world.particles(), world.walls(), 1e-2);
    CHECK(f.particle == world.indexOf(0));
}

TEST_CASE("impossible parameters are refused", "[unit][errors]")
{
    ContactParameters bad;
    bad.modulus = -1;
    CHECK_THROWS_AS(World(bad, BondParameters{}, IntegrationParameters{}),
                    std::invalid_argument);
    World world(ContactParameters{}, BondParameters{}, IntegrationParameters{});
    CHECK_THROWS_AS(world.addParticle({0, 0, 0}, -1e-3, 2600),
                    std::invalid_argument);
    PackingParameters pp;
    pp.nParticles = 10;
    pp.rMin = 2e-3;
    pp.rMax = 1e-3;
    CHECK_THROWS_AS(packBox(pp), std::invalid_argument);
}

TEST_CASE("density scaling: same quasi-static answer with a larger step",
          "[physics][walls]")
{
    // A polydisperse bonded box (radius ratio 4) pressed by a servo platen
    // to 1 MPa, other walls fixed; elastic (unbreakable bonds). The static
    // equilibrium does not depend on the masses, so the platen's travel
    // must agree; the scaled run may take a larger step.
    PackingParameters pp;
    pp.nParticles = 700;
    pp.rMin = 0.25e-3;
    pp.rMax = 1.0e-3;
    pp.modulus = 1e8;
    pp.seed = 9;
    pp.relaxSteps = 300;
    const Packing pk = packBox(pp);

    auto travel = [&](bool scaling, double& dt, std::size_t& nScaled)
    {
        World world = bondedBox(pk, 9);
        IntegrationParameters ip = world.integration();
        ip.densityScaling = scaling;
        world.setIntegration(ip);
        Wall& top = world.wall(BoxWall::zMax);
        top.motion = Wall::Motion::servo;
        top.targetStress = 1e6;
        top.maxSpeed = 0.05;
        const double z0 = top.point.z;
        // Same physical duration is not needed: run to rest
        double prev = 0.0;
        for (int block = 0; block < 400; ++block)
        {
            world.run(500);
            const double d = z0 - world.walls()[5].point.z;
            if (block > 5 && std::abs(d - prev) < 1e-5*d
             && std::abs(world.walls()[5].stress/1e6 - 1) < 1e-3)
            {
                break;
            }
            prev = d;
        }
        dt = world.timeStep();
        nScaled = world.nDensityScaled();
        return z0 - world.walls()[5].point.z;
    };
    double dt0, dt1;
    std::size_t n0, n1;
    const double d0 = travel(false, dt0, n0);
    const double d1 = travel(true, dt1, n1);
    std::printf("density scaling: travel %.6g vs %.6g (rel %.3g), dt %.3g vs %.3g,"
        " %zu particles scaled\n", d0, d1, d1/d0 - 1, dt0, dt1, n1);
    CHECK(n0 == 0);
    CHECK(n1 > 0);
    CHECK(dt1 > 2.0*dt0);
    // Frictional contacts make the static state weakly path dependent:
    // allow 2 % between the two loading histories
    CHECK(d1 == Approx(d0).epsilon(0.02));
}

TEST_CASE("removing particles keeps the rest, their bonds and history",
          "[unit][remove]")
{
    const Packing pk = smallBox(4);
    World world = bondedBox(pk, 4);
    Wall& top = world.wall(BoxWall::zMax);
    top.motion = Wall::Motion::velocity;
    top.velocity = {0, 0, -0.05};
    world.run(200);
    const std::size_t n0 = world.particles().size();
    const std::size_t b0 = world.nBonds();

    // Remove every particle whose id is a multiple of 7
    std::vector<std::int32_t> drop;
    const Particles& P = world.particles();
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        if (P.id[i] % 7 == 0)
        {
            drop.push_back(std::int32_t(i));
        }
    }
    // Expected survivors: bonds between kept particles, with their loads
    std::vector<std::pair<std::int64_t, std::int64_t>> kept;
    std::vector<double> keptFn;
    for (const models::Bond& b : world.bonds())
    {
        if (b.alive && P.id[b.i] % 7 && P.id[b.j] % 7)
        {
            kept.push_back({P.id[b.i], P.id[b.j]});
            keptFn.push_back(b.fn);
        }
    }
    REQUIRE(world.removeParticles(drop) == drop.size());
    CHECK(world.particles().size() == n0 - drop.size());
    CHECK(world.nBonds() == kept.size());
    CHECK(world.nBonds() < b0);
    CHECK(world.breaks().empty());
    const Particles& Q = world.particles();
    for (std::size_t i = 0; i < Q.size(); ++i)
    {
        CHECK(Q.id[i] % 7 != 0);
    }
    for (std::size_t k = 0; k < world.bonds().size(); ++k)
    {
        const models::Bond& b = world.bonds()[k];
        CHECK(Q.id[b.i] == kept[k].first);
        CHECK(Q.id[b.j] == kept[k].second);
        CHECK(b.fn == keptFn[k]);
    }
    // And it runs on
    world.run(50);
    CHECK(world.particles().size() == n0 - drop.size());
}


TEST_CASE("every per-particle array follows its particle through removal "
          "and re-sorting", "[unit][remove]")
{
    // Particles::forEachArray is the list that removal, re-sorting and the
    // state file use. Give each particle values of its own in the arrays
    // that initialise() does not recompute, remove some, re-sort, and find
    // every value back with its id.
    const Packing pk = smallBox(6);
    World world = bondedBox(pk, 6);
    IntegrationParameters ip = world.integration();
    ip.sortInterval = 1;
    world.setIntegration(ip);
    WorldState s = world.state();
    for (std::size_t i = 0; i < s.particles.size(); ++i)
    {
        const double t = double(s.particles.id[i]);
        s.particles.fluidForce[i] = {t, -t, 2*t};
        s.particles.fluidMoment[i] = {3*t, t, -t};
        s.particles.kn[i] = 1e5 + t;
        s.particles.ks[i] = 2e5 + t;
        s.particles.w[i] = {1e-3*t, 0, 0};
    }
    world.restore(std::move(s));
    const Particles& P = world.particles();
    // Per id: the bytes of every array but f and m (initialise recomputes
    // the forces)
    const auto rows = [](const World& w)
    {
        const Particles& Q = w.particles();
        std::vector<std::pair<std::int64_t, std::string>> r(Q.size());
        for (std::size_t i = 0; i < Q.size(); ++i)
        {
            r[i].first = Q.id[i];
            Q.forEachArray
            (
                [&](const char* name, const auto& a)
                {
                    if (std::strcmp(name, "f") && std::strcmp(name, "m"))
                    {
                        r[i].second.append
                        (
                            reinterpret_cast<const char*>(&a[i]), sizeof(a[i])
                        );
                    }
                }
            );
        }
        std::sort(r.begin(), r.end());
        return r;
    };
    std::vector<std::int32_t> drop;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        if (P.id[i] % 5 == 0)
        {
            drop.push_back(std::int32_t(i));
        }
    }
    auto expected = rows(world);
    expected.erase
    (
        std::remove_if
        (
            expected.begin(), expected.end(),
            [](const auto& r) { return r.first % 5 == 0; }
        ),
        expected.end()
    );
    std::vector<std::int64_t> order0(P.id.begin(), P.id.end());
    world.removeParticles(drop);
    order0.erase
    (
        std::remove_if
        (
            order0.begin(), order0.end(),
            [](std::int64_t id) { return id % 5 == 0; }
        ),
        order0.end()
    );
    world.initialise();   // rebuild, re-sort (sortInterval 1)
    const std::vector<std::int64_t> order1
    (
        world.particles().id.begin(), world.particles().id.end()
    );
    CHECK(order1 != order0);   // the re-sort moved particles
    const auto found = rows(world);
    REQUIRE(found.size() == expected.size());
    std::size_t same = 0;
    for (std::size_t k = 0; k < found.size(); ++k)
    {
        same += found[k] == expected[k];
    }
    CHECK(same == found.size());
}


TEST_CASE("breakBond records a break event like a step's", "[unit]")
{
    BondParameters bp;
    bp.gapTolerance = 2e-5;
    World world(ContactParameters{}, bp, IntegrationParameters{});
    // Two spheres 10 um apart: the event's centre is halfway across the gap
    world.addParticle({0, 0, 0}, 1e-3, 2600);
    world.addParticle({2.01e-3, 0, 0}, 1e-3, 2600);
    REQUIRE(world.bondContacts() == 1);
    world.setEventPressure(3e6);

    world.breakBond(0, models::BreakMode::tension);

    CHECK(world.nBonds() == 0);
    REQUIRE(world.breaks().size() == 1);
    const BreakEvent& e = world.breaks()[0];
    CHECK(e.centre.x == Approx(1.005e-3).epsilon(1e-12));
    CHECK(e.normal.x == Approx(1.0).epsilon(1e-15));
    CHECK(e.idA == world.particles().id[0]);
    CHECK(e.idB == world.particles().id[1]);
    CHECK(e.mode == models::BreakMode::tension);
    CHECK(e.pressure == 3e6);

    // A broken bond is not broken again
    world.breakBond(0, models::BreakMode::shear);
    CHECK(world.breaks().size() == 1);
}

TEST_CASE("named mutators: each changes what it names and no more",
          "[unit][mutators]")
{
    // Two spheres far apart (no contact), no damping, a fixed step: the
    // law of motion is v += F/m dt, x += v dt, exact to round-off
    IntegrationParameters ip;
    ip.damping = 0.0;
    ip.timeStep = 1e-6;
    World world(ContactParameters{}, BondParameters{}, ip);
    const std::int32_t a = world.addParticle({0, 0, 0}, 1e-3, 2600);
    const std::int32_t b = world.addParticle({1e-2, 0, 0}, 1e-3, 2600);
    const double m = world.particles().mass[a];

    world.setVelocity(a, {1, 0, 0});
    world.setFixity(b, Fixity::fixAll);
    world.setVelocity(b, {0, 2, 0});
    world.setSpin(b, {0, 0, 3});
    world.run(10);
    const Particles& P = world.particles();
    const std::int32_t ia = world.indexOf(0), ib = world.indexOf(1);
    CHECK(P.x[ia].x == Approx(10*1e-6).epsilon(1e-12));
    CHECK(P.v[ib].y == 2.0);        // a fixed particle keeps its velocity
    CHECK(P.w[ib].z == 3.0);
    CHECK(P.x[ib].y == Approx(10*2e-6).epsilon(1e-12));

    // A fluid load accelerates by F/m
    world.setFluidLoad(ia, {2e-3, 0, 0}, {0, 0, 0});
    world.run(1);
    CHECK(P.v[ia].x == Approx(1.0 + 2e-3/m*1e-6).epsilon(1e-14));

    // Gravity through setIntegration acts from the next step on
    IntegrationParameters g = world.integration();
    g.gravity = {0, 0, -9.81};
    world.setIntegration(g);
    world.setFluidLoad(ia, {0, 0, 0}, {0, 0, 0});
    world.run(1);
    CHECK(world.integration().gravity.z == -9.81);
    CHECK(P.v[world.indexOf(0)].z == Approx(-9.81e-6).epsilon(1e-12));
    CHECK(P.v[world.indexOf(1)].z == 0.0);    // fixed: gravity does not move it

    // A particle put into contact is in contact at the next step
    CHECK(world.nContacts() == 0);
    const Vec3 xb = P.x[world.indexOf(1)];
    world.setPosition(world.indexOf(0), xb - Vec3{1.99e-3, 0, 0});
    world.run(1);
    CHECK(world.nContacts() == 1);

    // Walls: one at a time by index or box name; removeWalls drops them
    // with their contacts and the run goes on without them
    Wall lo;
    lo.point = {-5e-3, 0, 0};
    lo.normal = {1, 0, 0};
    world.addWall(lo);
    world.wall(0).motion = Wall::Motion::velocity;
    world.wall(0).velocity = {1e-3, 0, 0};
    world.run(2);
    CHECK(world.walls()[0].point.x == Approx(-5e-3 + 2e-9).epsilon(1e-12));
    CHECK_THROWS_AS(world.wall(BoxWall::xMax), std::out_of_range);
    world.removeWalls();
    CHECK(world.walls().empty());
    world.run(2);
    CHECK(world.stepCount() == 17);
    CHECK_THROWS_AS(world.wall(0), std::out_of_range);
}


namespace
{
bool sameBits(const Vec3& a, const Vec3& b)
{
    return a.x == b.x && a.y == b.y && a.z == b.z
        && std::signbit(a.x) == std::signbit(b.x)
        && std::signbit(a.y) == std::signbit(b.y)
        && std::signbit(a.z) == std::signbit(b.z);
}

//- Every particle, pair, bond and break of two worlds, bit for bit
//  (signed zeros included); the count of rows that differ
std::size_t bitDifferences(const World& a, const World& b)
{
    std::size_t differ = 0;
    const Particles& P = a.particles();
    const Particles& Q = b.particles();
    REQUIRE(P.size() == Q.size());
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        differ += !(sameBits(P.x[i], Q.x[i]) && sameBits(P.v[i], Q.v[i])
            && sameBits(P.w[i], Q.w[i]) && sameBits(P.f[i], Q.f[i])
            && sameBits(P.m[i], Q.m[i]));
    }
    REQUIRE(a.pairs().size() == b.pairs().size());
    for (std::size_t q = 0; q < a.pairs().size(); ++q)
    {
        const Pair& c = a.pairs()[q];
        const Pair& d = b.pairs()[q];
        differ += !(c.i == d.i && c.j == d.j && c.bond == d.bond
            && sameBits(c.fs, d.fs));
    }
    REQUIRE(a.bonds().size() == b.bonds().size());
    for (std::size_t k = 0; k < a.bonds().size(); ++k)
    {
        const models::Bond& c = a.bonds()[k];
        const models::Bond& d = b.bonds()[k];
        differ += !(c.alive == d.alive && sameBits(c.fs, d.fs)
            && sameBits(c.ms, d.ms) && c.fn == d.fn && c.mn == d.mn);
    }
    REQUIRE(a.breaks().size() == b.breaks().size());
    for (std::size_t k = 0; k < a.breaks().size(); ++k)
    {
        const BreakEvent& e = a.breaks()[k];
        const BreakEvent& g = b.breaks()[k];
        differ += !(e.time == g.time && e.idA == g.idA && e.idB == g.idB
            && e.mode == g.mode && sameBits(e.centre, g.centre)
            && sameBits(e.normal, g.normal));
    }
    for (std::size_t k = 0; k < a.walls().size(); ++k)
    {
        differ += !(a.walls()[k].stress == b.walls()[k].stress
            && sameBits(a.walls()[k].point, b.walls()[k].point));
    }
    return differ;
}
}

TEST_CASE("the pair loop's AVX2 code gives the generic code's results bit "
          "for bit", "[unit][determinism]")
{
    // Servo-confined boxes through both codes of the pair loop: where the
    // CPU has AVX2, the pairs with parallel bonds or none in four lanes
    // (PairForcesLanes.hpp), flat joints the loop compiled for AVX2. No fused multiply-add and no reassociation in
    // either, so the same operations round alike, and each lane takes the
    // branch the scalar code takes. The cases: bonds that break (weak
    // strengths, tension and shear), both stiffness modes, and an unbonded
    // box whose contacts slide (Coulomb's limit) and open and close; the
    // first and the last again with rolling resistance (its limit
    // reached); with
    // division by zero, invalid operations and overflow trapped.
    const kernels::PairLoopCode initial = kernels::pairLoopCode();
    const Packing packing = smallBox(12);
    enum class Box { breaking, series, sliding, breakingRolling, slidingRolling };
    const auto sliding = [](Box b)
    {
        return b == Box::sliding || b == Box::slidingRolling;
    };
    auto runWith = [&packing, &sliding](kernels::PairLoopCode code, Box box)
    {
        REQUIRE(kernels::setPairLoopCode(code));
        World world = bondedBox
        (
            packing, 12, 3e5, 1e5,
            box == Box::series
          ? ContactParameters::Stiffness::series
          : ContactParameters::Stiffness::modulus,
            !sliding(box),
            box == Box::breakingRolling || box == Box::slidingRolling
          ? 0.2 : 0.0
        );
        if (box == Box::series)
        {
            const Particles& P = world.particles();
            for (std::size_t i = 0; i < P.size(); ++i)
            {
                // Per-particle stiffnesses with a spread (about 4 R Ec)
                const double k = 2.0e5*(1.0 + 0.5*double(P.id[i] % 7)/7.0);
                world.setParticleStiffness(std::int32_t(i), k, k/2.5);
            }
        }
        for (std::size_t k = 0; k < world.walls().size(); ++k)
        {
            Wall& W = world.wall(k);
            W.motion = Wall::Motion::servo;
            W.targetStress = sliding(box) ? 3e5 : 1e6;
            W.maxSpeed = 0.05;
        }
        if (sliding(box))
        {
            // The top platen driven in: the packing rearranges, its
            // contacts slide
            world.wall(BoxWall::zMax).motion = Wall::Motion::velocity;
            world.wall(BoxWall::zMax).velocity = {0, 0, -0.02};
        }
        // Under OpenFOAM's floating-point traps (FOAM_SIGFPE): a lane
        // whose result is dropped must not divide by zero either
        const int before = fegetexcept();
        feenableexcept(FE_DIVBYZERO | FE_INVALID | FE_OVERFLOW);
        world.run(1000);
        fedisableexcept(FE_ALL_EXCEPT);
        feenableexcept(before);
        return world;
    };
    if (!kernels::setPairLoopCode(kernels::PairLoopCode::avx2))
    {
        WARN("this CPU has no AVX2: the generic code only");
        CHECK(kernels::pairLoopCode() == kernels::PairLoopCode::generic);
        return;
    }
    for
    (
        Box box :
        {
            Box::breaking, Box::series, Box::sliding, Box::breakingRolling,
            Box::slidingRolling
        }
    )
    {
        const World generic = runWith(kernels::PairLoopCode::generic, box);
        const World avx2 = runWith(kernels::PairLoopCode::avx2, box);
        std::printf("AVX2 against generic (box %d): %zu breaks, %zu; "
            "%zu pairs, %zu bonds intact\n", int(box),
            generic.breaks().size(), avx2.breaks().size(),
            generic.pairs().size(), generic.nBonds());
        if (!sliding(box))
        {
            CHECK(generic.breaks().size() > 10);
        }
        if (box == Box::breakingRolling || box == Box::slidingRolling)
        {
            // The rolling moments, every one
            const std::vector<Vec3>& a = generic.rollingMoments();
            const std::vector<Vec3>& b = avx2.rollingMoments();
            REQUIRE(a.size() == generic.pairs().size());
            REQUIRE(b.size() == a.size());
            std::size_t differ = 0, nonzero = 0;
            for (std::size_t q = 0; q < a.size(); ++q)
            {
                differ += !sameBits(a[q], b[q]);
                nonzero += norm2(a[q]) > 0.0;
            }
            CHECK(nonzero > 20);
            CHECK(differ == 0);
        }
        CHECK(bitDifferences(generic, avx2) == 0);
    }
    REQUIRE(kernels::setPairLoopCode(initial));
}
