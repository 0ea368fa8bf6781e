// DEM state in HDF5: bit-for-bit restart, atomic writes, clean failures.
#include "dem/procedures/Packing.hpp"
#include "dem/World.hpp"
#include "dem/io/StateFile.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <unistd.h>

using namespace dem;

namespace
{
std::string tmpName(const char* tag)
{
    return "/tmp/bpmFoam-test-" + std::string(tag) + "-"
         + std::to_string(::getpid()) + ".h5";
}

//- A bonded box under a moving platen and servo side walls, weak enough
//  that bonds break, with frequent re-sorting (every state path exercised)
World loadedBox
(
    void (*adjust)(BondParameters&) = nullptr, double rollingFriction = 0
)
{
    PackingParameters pp;
    pp.nParticles = 600;
    pp.rMin = 0.5e-3;
    pp.rMax = 1.0e-3;
    pp.modulus = 1e8;
    pp.seed = 3;
    pp.relaxSteps = 200;
    const Packing pk = packBox(pp);
    ContactParameters cp;
    cp.modulus = 1e8;
    cp.stiffnessRatio = 2.5;
    cp.friction = 0.5;
    cp.rollingFriction = rollingFriction;
    BondParameters bp;
    bp.modulus = 1e8;
    bp.stiffnessRatio = 2.5;
    bp.tensileStrength = 4e5;
    bp.tensileStrengthStd = 1e5;
    bp.cohesion = 4e5;
    bp.cohesionStd = 1e5;
    bp.gapTolerance = 0.05e-3;
    if (adjust)
    {
        adjust(bp);
    }
    IntegrationParameters ip;
    ip.sortInterval = 2;
    World world(cp, bp, ip, 3);
    addPacking(world, pk, 2600, 0.1);
    world.bondContacts();
    for (int k = 0; k < 4; ++k)
    {
        world.wall(std::size_t(k)).motion = Wall::Motion::servo;
        world.wall(std::size_t(k)).targetStress = 2e5;
    }
    world.wall(BoxWall::zMax).motion = Wall::Motion::velocity;
    world.wall(BoxWall::zMax).velocity = {0, 0, -0.2};
    world.addSymmetryPlane(SymmetryPlane{pk.lo, {1, 0, 0}});
    world.setEventPressure(1.5e6);
    return world;
}

std::vector<double> snapshot(const World& w)
{
    std::vector<double> s;
    const Particles& P = w.particles();
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        s.push_back(double(P.id[i]));
        for (const Vec3* a : {&P.x[i], &P.v[i], &P.w[i], &P.f[i], &P.m[i]})
        {
            s.push_back(a->x); s.push_back(a->y); s.push_back(a->z);
        }
    }
    for (const models::Bond& b : w.bonds())
    {
        s.push_back(b.fn); s.push_back(b.mn); s.push_back(b.fs.x);
        s.push_back(b.ms.y);
    }
    for (const models::ElementState& e : w.faceElements())
    {
        s.push_back(e.gap); s.push_back(e.fn); s.push_back(e.fs.y);
        s.push_back(double(e.bonded));
    }
    for (const models::FlatJointFace& f : w.faces())
    {
        s.push_back(f.t1.x); s.push_back(f.t1.z);
    }
    for (const Pair& c : w.pairs())
    {
        s.push_back(c.fs.x); s.push_back(c.fs.z);
    }
    for (const Vec3& mr : w.rollingMoments())
    {
        s.push_back(mr.x); s.push_back(mr.y);
    }
    for (const Wall& W : w.walls())
    {
        s.push_back(W.point.z); s.push_back(W.stress);
    }
    s.push_back(w.time());
    s.push_back(double(w.breaks().size()));
    s.push_back(double(w.statistics().rebuilds));
    return s;
}
}

TEST_CASE("state file: N steps, write, read, M steps equals N + M",
          "[unit][state]")
{
    const std::uint64_t N = 1500, M = 1500;
    World a = loadedBox();
    a.run(N + M);

    World b = loadedBox();
    b.run(N);
    const std::string file = tmpName("restart");
    io::writeState(b, file);

    World c(ContactParameters{}, BondParameters{}, IntegrationParameters{});
    io::readState(c, file);
    CHECK(c.stepCount() == N);
    c.run(M);

    const auto sa = snapshot(a), sc = snapshot(c);
    std::printf("restart: %zu breaks, %llu rebuilds, %zu values compared\n",
        a.breaks().size(), (unsigned long long)a.statistics().rebuilds, sa.size());
    REQUIRE(a.breaks().size() > 0);            // the path through breaks ran
    REQUIRE(sa.size() == sc.size());
    CHECK(std::memcmp(sa.data(), sc.data(), sa.size()*sizeof(double)) == 0);
    // Break events (with the pressure) survive the round trip
    REQUIRE(c.breaks().size() == a.breaks().size());
    CHECK(c.breaks().front().pressure == 1.5e6);
    CHECK(c.breaks().back().idB == a.breaks().back().idB);
    std::remove(file.c_str());
}

TEST_CASE("state file: flat joints restart bit for bit, with their faces, "
          "element states and partial breaks", "[unit][state][flatjoint]")
{
    // 2 x 4 faces, a quarter of the elements gapped, residual friction
    // 0.4: read into default (parallel-bond) parameters, the run must
    // carry on exactly, through partial and last element breaks and
    // re-sorts (A-B swaps mirror the faces)
    const auto adjust = [](BondParameters& bp)
    {
        bp.model = BondParameters::Model::flatJoint;
        bp.flatJoint.radialElements = 2;
        bp.flatJoint.angularElements = 4;
        bp.flatJoint.gappedFraction = 0.25;
        bp.flatJoint.installationGap = 1e-6;
        bp.flatJoint.residualFriction = 0.4;
    };
    const std::uint64_t N = 1500, M = 1500;
    World a = loadedBox(adjust);
    a.run(N + M);
    World b = loadedBox(adjust);
    b.run(N);
    const std::string file = tmpName("flatjoint");
    io::writeState(b, file);
    World c(ContactParameters{}, BondParameters{}, IntegrationParameters{});
    io::readState(c, file);
    CHECK(c.bondParameters().model == BondParameters::Model::flatJoint);
    CHECK(c.bondParameters().flatJoint.angularElements == 4);
    CHECK(c.bondParameters().flatJoint.gappedFraction == 0.25);
    CHECK(c.bondParameters().flatJoint.residualFriction == 0.4);
    REQUIRE(c.faces().size() == c.bonds().size());
    REQUIRE(c.faceElements().size() == 8*c.bonds().size());
    c.run(M);
    std::size_t partial = 0, last = 0;
    for (const BreakEvent& e : a.breaks())
    {
        (e.last ? last : partial) += 1;
    }
    std::printf("flat-joint restart: %zu partial and %zu last element breaks\n",
        partial, last);
    REQUIRE(partial > 0);
    REQUIRE(last > 0);
    const auto sa = snapshot(a), sc = snapshot(c);
    REQUIRE(sa.size() == sc.size());
    CHECK(std::memcmp(sa.data(), sc.data(), sa.size()*sizeof(double)) == 0);
    REQUIRE(c.breaks().size() == a.breaks().size());
    CHECK(c.breaks().back().element == a.breaks().back().element);
    CHECK(c.breaks().back().last == a.breaks().back().last);
    std::remove(file.c_str());
}

TEST_CASE("state file: the strength mechanisms' parameters and rolling "
          "resistance survive a restart bit for bit", "[unit][state]")
{
    // Weibull strengths, beta 0.3, 3 strength groups, rolling resistance
    // 0.2: a world read into default parameters (beta 1, normal, 1 group,
    // no rolling resistance) must carry on exactly
    const auto adjust = [](BondParameters& bp)
    {
        bp.strengthDistribution = BondParameters::Distribution::weibull;
        bp.momentFactor = 0.3;
        bp.strengthGroups = 3;
        bp.groupReduction = 0.5;
    };
    const std::uint64_t N = 1000, M = 1000;
    World a = loadedBox(adjust, 0.2);
    a.run(N + M);
    World b = loadedBox(adjust, 0.2);
    b.run(N);
    std::size_t rolling = 0;
    for (const Vec3& mr : b.rollingMoments())
    {
        rolling += norm2(mr) > 0;
    }
    REQUIRE(rolling > 0);       // the rolling history is there to save
    const std::string file = tmpName("strength");
    io::writeState(b, file);
    World c(ContactParameters{}, BondParameters{}, IntegrationParameters{});
    io::readState(c, file);
    CHECK(c.contactParameters().rollingFriction == 0.2);
    CHECK(c.bondParameters().momentFactor == 0.3);
    CHECK(c.bondParameters().strengthGroups == 3);
    CHECK(c.bondParameters().groupReduction == 0.5);
    CHECK(c.bondParameters().strengthDistribution
       == BondParameters::Distribution::weibull);
    c.run(M);
    const auto sa = snapshot(a), sc = snapshot(c);
    REQUIRE(a.breaks().size() > 0);
    REQUIRE(sa.size() == sc.size());
    CHECK(std::memcmp(sa.data(), sc.data(), sa.size()*sizeof(double)) == 0);
    // The mechanisms changed the run: beta 0.3 breaks fewer bonds
    World plain = loadedBox();
    plain.run(N + M);
    std::printf("strength restart: %zu breaks (plain bonds: %zu), %zu "
        "contacts with rolling history\n",
        a.breaks().size(), plain.breaks().size(), rolling);
    CHECK(a.breaks().size() != plain.breaks().size());
    std::remove(file.c_str());
}


TEST_CASE("World::state and restore: a copy carries on bit for bit, and an "
          "inconsistent state is refused with the world unchanged",
          "[unit][state]")
{
    const std::uint64_t N = 800, M = 800;
    World a = loadedBox(nullptr, 0.2);
    a.run(N);
    World c(ContactParameters{}, BondParameters{}, IntegrationParameters{});
    c.restore(a.state());
    CHECK(c.stepCount() == N);
    a.run(M);
    c.run(M);
    const auto sa = snapshot(a), sc = snapshot(c);
    REQUIRE(a.breaks().size() > 0);
    REQUIRE(sa.size() == sc.size());
    CHECK(std::memcmp(sa.data(), sc.data(), sa.size()*sizeof(double)) == 0);

    // Each of these leaves c as it was
    const auto refused = [&](void (*spoil)(WorldState&), const char* what)
    {
        WorldState s = c.state();
        spoil(s);
        CHECK_THROWS_WITH(c.restore(std::move(s)), Catch::Contains(what));
    };
    refused([](WorldState& s) { s.particles.mass.pop_back(); },
            "particle array mass has");
    refused([](WorldState& s) { s.particles.fixity.push_back(0); },
            "particle array fixity has");
    refused([](WorldState& s) { s.bonds.front().j = 1 << 30; },
            "bond particle index");
    refused([](WorldState& s) { s.pairs.back().bond = 1 << 30; },
            "pair bond index");
    refused([](WorldState& s) { s.wallPairs.front().wall = 6; },
            "wall-pair wall index");
    refused([](WorldState& s) { s.rolling.pop_back(); },
            "rolling moments");
    refused([](WorldState& s) { s.contact.modulus = -1; },
            "modulus");
    const auto sc2 = snapshot(c);
    REQUIRE(sc2.size() == sc.size());
    CHECK(std::memcmp(sc2.data(), sc.data(), sc.size()*sizeof(double)) == 0);
}


TEST_CASE("state file: missing, corrupt and truncated files fail cleanly",
          "[unit][state][errors]")
{
    World w = loadedBox();
    w.run(10);
    const std::string file = tmpName("corrupt");
    io::writeState(w, file);

    World target(ContactParameters{}, BondParameters{}, IntegrationParameters{});
    const std::string missing = file + ".absent";
    CHECK_THROWS_WITH(io::readState(target, missing),
                      Catch::Contains(missing) && Catch::Contains("no such file"));

    // Garbage bytes
    {
        std::ofstream(file + ".garbage") << "this is not HDF5";
        CHECK_THROWS_WITH(io::readState(target, file + ".garbage"),
                          Catch::Contains("not an HDF5 file"));
    }
    // Truncated: keep the first half of a valid file
    {
        std::ifstream in(file, std::ios::binary);
        std::string bytes((std::istreambuf_iterator<char>(in)),
                          std::istreambuf_iterator<char>());
        std::ofstream(file + ".half", std::ios::binary)
            << bytes.substr(0, bytes.size()/2);
        CHECK_THROWS_AS(io::readState(target, file + ".half"), io::StateFileError);
    }
    // A failed read leaves the target untouched
    CHECK(target.particles().size() == 0);

    // A write that cannot complete leaves the last good file intact
    CHECK_THROWS_AS(io::writeState(w, "/nonexistent-dir/state.h5"),
                    io::StateFileError);
    World again(ContactParameters{}, BondParameters{}, IntegrationParameters{});
    io::readState(again, file);
    CHECK(again.particles().size() == w.particles().size());

    for (const char* ext : {"", ".garbage", ".half"})
    {
        std::remove((file + ext).c_str());
    }
}
