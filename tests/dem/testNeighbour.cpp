// Neighbour search against brute force on polydisperse sets.
#include "dem/Random.hpp"
#include "dem/World.hpp"
#include "dem/neighbour/NeighbourSearch.hpp"

#include <catch2/catch.hpp>

#include <cstdio>

using namespace dem;

namespace
{
void randomSet
(
    std::uint64_t seed, std::size_t n, double rMin, double rMax, double L,
    bool clustered, std::vector<Vec3>& x, std::vector<double>& r,
    bool disjoint = false
)
{
    Random rng(seed);
    x.clear();
    r.clear();
    while (x.size() < n)
    {
        const double rk = rng.uniform(rMin, rMax);
        Vec3 p{rng.uniform(0, L), rng.uniform(0, L), rng.uniform(0, L)};
        if (clustered && x.size() % 2)
        {
            // half the particles in a small corner region
            p *= 0.2;
        }
        bool ok = true;
        for (std::size_t k = 0; disjoint && ok && k < x.size(); ++k)
        {
            ok = norm(p - x[k]) > rk + r[k];
        }
        if (ok)
        {
            r.push_back(rk);
            x.push_back(p);
        }
    }
}
}

TEST_CASE("neighbour search equals brute force at radius ratio 20",
          "[unit][neighbour]")
{
    for (const bool clustered : {false, true})
    for (const double ratio : {1.0, 2.0, 20.0})
    for (const double skinFrac : {0.0, 0.1, 0.5})
    {
        std::vector<Vec3> x;
        std::vector<double> r;
        const double rMax = 1.0;
        randomSet(7, 3000, rMax/ratio, rMax, 14.0, clustered, x, r);
        const double skin = skinFrac*rMax/ratio;
        std::vector<std::uint64_t> a, b;
        NeighbourSearch ns;
        ns.build(x, r, skin, a);
        NeighbourSearch::bruteForce(x, r, skin, b);
        INFO("ratio " << ratio << " skin " << skin << " clustered " << clustered);
        CHECK(a.size() == b.size());
        CHECK(a == b);
        if (ratio == 20.0)
        {
            CHECK(ns.nLevels() == 5);
        }
    }
}

TEST_CASE("world contact set equals brute force after motion",
          "[unit][neighbour]")
{
    // Moving particles: the Verlet list (rebuilt on displacement) must hold
    // every overlapping pair at every step
    std::vector<Vec3> x;
    std::vector<double> r;
    randomSet(11, 1500, 0.05e-3, 1.0e-3, 30e-3, false, x, r, true);
    ContactParameters cp;
    cp.modulus = 1e7;
    IntegrationParameters ip;
    ip.damping = 0.0;
    World world(cp, BondParameters{}, ip);
    Random rng(3);
    for (std::size_t k = 0; k < x.size(); ++k)
    {
        world.addParticle(x[k], r[k], 2600,
            {rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)});
    }
    int checked = 0;
    for (int s = 0; s < 2000; ++s)
    {
        world.step();
        if (s % 50 != 49)
        {
            continue;
        }
        const Particles& P = world.particles();
        std::vector<std::uint64_t> brute, listed;
        NeighbourSearch::bruteForce(P.x, P.radius, 0.0, brute);
        for (const Pair& c : world.pairs())
        {
            const double cut = P.radius[c.i] + P.radius[c.j];
            if (norm2(P.x[c.j] - P.x[c.i]) < cut*cut)
            {
                listed.push_back((std::uint64_t(c.i) << 32) | std::uint64_t(c.j));
            }
        }
        CHECK(listed == brute);
        ++checked;
    }
    std::printf("contact set checked %d times, %llu rebuilds\n", checked,
        (unsigned long long)world.statistics().rebuilds);
    // The list really was reused between rebuilds and rebuilt on time
    CHECK(world.statistics().rebuilds > 10);
    CHECK(world.statistics().rebuilds < 1000);
}
