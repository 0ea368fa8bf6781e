// DUI (paper Eq 16-19) and microcrack placement (paper section 2.5).
#include "dem/procedures/Microcracks.hpp"
#include "dem/procedures/Packing.hpp"
#include "dem/Random.hpp"
#include "dem/World.hpp"
#include "dem/analysis/Dui.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

using namespace dem;
using analysis::distributionUniformityIndex;

namespace
{
constexpr double pi = 3.14159265358979323846;

//- The DUI from g(n) by the definition, for the closed-form cases
double duiFromG(const std::vector<double>& g)
{
    double num = 0, den = 0;
    for (std::size_t n = 0; n + 1 < g.size(); ++n)
    {
        const double f0a = std::pow(8.0, -double(n));
        const double f0b = std::pow(8.0, -double(n + 1));
        num += 0.5*((g[n]*f0a - f0a) + (g[n + 1]*f0b - f0b));
        den += 0.5*((1 - f0a) + (1 - f0b));
    }
    return num/den;
}

//- One point at the centre of every sub-cube of level k (unit cube)
std::vector<Vec3> levelCentres(int k)
{
    const int m = 1 << k;
    std::vector<Vec3> p;
    for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j)
    for (int l = 0; l < m; ++l)
    {
        p.push_back({(i + 0.5)/m, (j + 0.5)/m, (l + 0.5)/m});
    }
    return p;
}
}

TEST_CASE("DUI limits: one finest cube gives 0, every finest cube gives 1",
          "[unit][dui]")
{
    std::vector<Vec3> clump;
    Random rng(1);
    for (int k = 0; k < 100; ++k)
    {
        // all inside the finest cube [0, 1/64)^3 of a unit cube, nMax = 6
        clump.push_back({rng.uniform(0, 1.0/64), rng.uniform(0, 1.0/64),
                         rng.uniform(0, 1.0/64)});
    }
    CHECK(distributionUniformityIndex(clump, {0, 0, 0}, 1.0, 6).dui == 0.0);

    const auto all = levelCentres(4);
    const auto r = distributionUniformityIndex(all, {0, 0, 0}, 1.0, 4);
    CHECK(r.dui == Approx(1.0).margin(1e-15));
    CHECK(r.g[4] == 4096u);
}

TEST_CASE("DUI of level-k centres equals the closed form", "[unit][dui]")
{
    // Hand value: nMax = 2, k = 1: f = (1, 1, 1/8), f0 = (1, 1/8, 1/64):
    // A(f,f0) = 7/16 + (7/8 + 7/64)/2, A(f1,f0) = 7/16 + (7/8 + 63/64)/2
    // -> 0.68 exactly
    CHECK(distributionUniformityIndex(levelCentres(1), {0, 0, 0}, 1.0, 2).dui
          == Approx(0.68).epsilon(1e-14));
    for (int k = 0; k <= 4; ++k)
    {
        std::vector<double> g;
        for (int n = 0; n <= 6; ++n)
        {
            g.push_back(std::pow(8.0, std::min(n, k)));
        }
        const auto r = distributionUniformityIndex(levelCentres(k), {0, 0, 0}, 1.0, 6);
        INFO("k = " << k);
        CHECK(r.dui == Approx(duiFromG(g)).epsilon(1e-13));
    }
}

TEST_CASE("DUI: faces, corners, outside points; order and duplicates",
          "[unit][dui]")
{
    // Half-open sub-cubes, the cube's upper faces in the last layer
    std::vector<Vec3> p{{0, 0, 0}, {1, 1, 1}, {1, 0, 0}, {0.5, 0.5, 0.5}};
    auto r = distributionUniformityIndex(p, {0, 0, 0}, 1.0, 1);
    CHECK(r.nPoints == 4);
    // (0,0,0) and (1,0,0) in the two x-cells of the bottom front row,
    // (1,1,1) and (0.5,0.5,0.5) together in the top corner cube
    CHECK(r.g[1] == 3u);
    p.push_back({1.0 + 1e-12, 0.5, 0.5});
    p.push_back({-1e-12, 0.5, 0.5});
    r = distributionUniformityIndex(p, {0, 0, 0}, 1.0, 1);
    CHECK(r.nOutside == 2);
    CHECK(r.g[1] == 3u);

    Random rng(2);
    std::vector<Vec3> q;
    for (int k = 0; k < 500; ++k)
    {
        q.push_back({rng.uniform(), rng.uniform()*0.3, rng.uniform()});
    }
    const double d0 = distributionUniformityIndex(q, {0, 0, 0}, 1.0, 6).dui;
    std::vector<Vec3> shuffled(q.rbegin(), q.rend());
    shuffled.insert(shuffled.end(), q.begin(), q.begin() + 200);
    const double d1 = distributionUniformityIndex(shuffled, {0, 0, 0}, 1.0, 6).dui;
    CHECK(d0 == d1);
    CHECK(d0 > 0.0);
    CHECK(d0 < 1.0);
}

TEST_CASE("planar DUI: limits, the closed form with 4^n, the axis ignored",
          "[unit][dui]")
{
    using analysis::planarUniformityIndex;

    // All points in one finest column [0, 1/64)^2 x [0, 1] (axis z): 0,
    // whatever their z
    std::vector<Vec3> column;
    Random rng(3);
    for (int k = 0; k < 100; ++k)
    {
        column.push_back({rng.uniform(0, 1.0/64), rng.uniform(0, 1.0/64),
                          rng.uniform(-5, 5)});
    }
    CHECK(planarUniformityIndex(column, {0, 0, 0}, 1.0, 2, 6).dui == 0.0);

    // One point per sub-square of level k, at z = 0.5 (k = 4: all 256 of
    // the finest): 1; and the closed form with g(n) = 4^min(n, k),
    // f0(n) = 4^-n. Hand value nMax 2, k 1: f = (1, 1, 1/4),
    // f0 = (1, 1/4, 1/16): A(f, f0) = 3/8 + (3/4 + 3/16)/2,
    // A(1, f0) = 3/8 + (3/4 + 15/16)/2 -> 27/39 = 9/13
    auto squares = [](int k, int axis)
    {
        const int m = 1 << k;
        std::vector<Vec3> p;
        for (int i = 0; i < m; ++i)
        for (int j = 0; j < m; ++j)
        {
            Vec3 q{0.5, 0.5, 0.5};
            q[(axis + 1) % 3] = (i + 0.5)/m;
            q[(axis + 2) % 3] = (j + 0.5)/m;
            p.push_back(q);
        }
        return p;
    };
    const auto all = planarUniformityIndex(squares(4, 2), {0, 0, 0}, 1.0, 2, 4);
    CHECK(all.dui == Approx(1.0).margin(1e-15));
    CHECK(all.g[4] == 256u);
    CHECK(all.f0[1] == 0.25);
    CHECK(planarUniformityIndex(squares(1, 2), {0, 0, 0}, 1.0, 2, 2).dui
          == Approx(9.0/13.0).epsilon(1e-14));
    for (int axis = 0; axis < 3; ++axis)
    for (int k = 0; k <= 4; ++k)
    {
        double num = 0, den = 0;
        for (int n = 0; n < 6; ++n)
        {
            const double f0a = std::pow(4.0, -n), f0b = std::pow(4.0, -n - 1);
            const double fa = std::pow(4.0, std::min(n, k))*f0a;
            const double fb = std::pow(4.0, std::min(n + 1, k))*f0b;
            num += 0.5*((fa - f0a) + (fb - f0b));
            den += 0.5*((1 - f0a) + (1 - f0b));
        }
        const auto r =
            planarUniformityIndex(squares(k, axis), {0, 0, 0}, 1.0, axis, 6);
        INFO("axis " << axis << ", k = " << k);
        CHECK(r.dui == Approx(num/den).epsilon(1e-13));
        CHECK(r.nOutside == 0u);
    }

    // Outside the square in the plane: ignored and counted; a bad axis
    std::vector<Vec3> p{{0.5, 0.5, 7}, {1.5, 0.5, 0}, {0.5, -0.1, 0}};
    const auto r = planarUniformityIndex(p, {0, 0, 0}, 1.0, 2, 2);
    CHECK(r.nPoints == 1u);
    CHECK(r.nOutside == 2u);
    CHECK_THROWS_AS(planarUniformityIndex(p, {0, 0, 0}, 1.0, 3, 2),
                    std::invalid_argument);
}

TEST_CASE("DUI: mirroring a quarter model restores the full sample",
          "[unit][dui]")
{
    // Level-3 centres of the unit cube, the quarter x < 0.5, y < 0.5,
    // mirrored across x = 0.5 and y = 0.5
    const auto full = levelCentres(3);
    std::vector<Vec3> quarter;
    for (const Vec3& p : full)
    {
        if (p.x < 0.5 && p.y < 0.5)
        {
            quarter.push_back(p);
        }
    }
    const auto m = analysis::mirrorPoints
    (
        quarter, {{0.5, 0, 0}, {0, 0.5, 0}}, {{1, 0, 0}, {0, 1, 0}}
    );
    REQUIRE(m.size() == full.size());
    CHECK(distributionUniformityIndex(m, {0, 0, 0}, 1.0, 6).dui
          == Approx(distributionUniformityIndex(full, {0, 0, 0}, 1.0, 6).dui)
             .epsilon(1e-14));
}

TEST_CASE("microcrack rotation convention on hand-computed ellipsoids",
          "[unit][microcracks]")
{
    Ellipsoid e{{0, 0, 0}, {0, 0, 0}, 2.0, 1.0, 0.1, 0};
    // gamma = 90 deg about Z: body x (a = 2) along world y
    e.angles[2] = 0.5*pi;
    CHECK(e.normalisedRadius2({0, 1.9, 0}) < 1);
    CHECK(e.normalisedRadius2({1.9, 0, 0}) > 1);
    CHECK(e.normalisedRadius2({0.9, 0, 0}) < 1);   // b = 1 along world -x
    // alpha = 90 deg about X: body y (b = 1) along world z, body z (c) along -y
    e.angles[0] = 0.5*pi;
    e.angles[2] = 0.0;
    CHECK(e.normalisedRadius2({0, 0, 0.9}) < 1);
    CHECK(e.normalisedRadius2({0, 0.9, 0}) > 1);
    CHECK(e.normalisedRadius2({0, 0.09, 0}) < 1);
    // alpha then gamma, both 90 deg: a along y, b along z, c along x
    e.angles[2] = 0.5*pi;
    CHECK(e.normalisedRadius2({0, 1.9, 0}) < 1);
    CHECK(e.normalisedRadius2({0, 0, 0.9}) < 1);
    CHECK(e.normalisedRadius2({0.09, 0, 0}) < 1);
    CHECK(e.normalisedRadius2({0.2, 0, 0}) > 1);
    CHECK(e.normalisedRadius2({0, 0, 1.1}) > 1);
}

namespace
{
World bondedSample(const Packing& pk)
{
    ContactParameters cp;
    cp.modulus = 1e8;
    BondParameters bp;
    bp.modulus = 1e8;
    bp.gapTolerance = 0.05e-3;
    World w(cp, bp, IntegrationParameters{}, 1);
    addPacking(w, pk, 2600, 0.0);
    w.bondContacts();
    w.initialise();
    return w;
}

Packing samplePacking()
{
    PackingParameters pp;
    pp.nParticles = 1500;
    pp.rMin = 0.5e-3;
    pp.rMax = 1.0e-3;
    pp.seed = 5;
    pp.relaxSteps = 200;
    return packBox(pp);
}
}

TEST_CASE("microcracks delete exactly the bonds inside counted ellipsoids",
          "[unit][microcracks]")
{
    const Packing pk = samplePacking();
    World w = bondedSample(pk);
    const std::size_t b0 = w.nBonds();
    MicrocrackParameters mp;
    mp.targetBonds = b0/5;
    mp.lo = pk.lo;
    mp.hi = pk.hi;
    mp.aMax = 2e-3;
    mp.aspect = 0.2;
    mp.seed = 11;
    const MicrocrackReport rep = placeMicrocracks(w, mp);
    std::printf("microcracks: %zu of %zu bonds, %zu drawn, %zu counted\n",
        rep.deleted, b0, rep.drawn, rep.counted);
    CHECK(rep.targetMet);
    CHECK(rep.deleted == mp.targetBonds);
    CHECK(w.nBonds() == b0 - mp.targetBonds);
    CHECK(w.breaks().empty());
    CHECK(rep.counted == rep.ellipsoids.size());
    CHECK(rep.counted <= rep.drawn);
    // Every deleted centre in some counted ellipsoid
    std::size_t outside = 0;
    for (const Vec3& p : rep.deletedCentres)
    {
        bool in = false;
        for (const Ellipsoid& e : rep.ellipsoids)
        {
            in = in || e.normalisedRadius2(p) <= 1.0;
        }
        outside += !in;
    }
    CHECK(outside == 0);
    // No surviving bond inside any counted ellipsoid
    std::size_t survivors = 0;
    for (std::size_t k = 0; k < w.bonds().size(); ++k)
    {
        if (!w.bonds()[k].alive)
        {
            continue;
        }
        const Vec3 p = bondCentre(w, k);
        for (const Ellipsoid& e : rep.ellipsoids)
        {
            survivors += e.normalisedRadius2(p) <= 1.0;
        }
    }
    CHECK(survivors == 0);
}

TEST_CASE("microcracks: same seed same cracks; clustering lowers the DUI",
          "[unit][microcracks]")
{
    const Packing pk = samplePacking();
    auto crack = [&](std::uint64_t seed, double clustering, double aMax)
    {
        World w = bondedSample(pk);
        MicrocrackParameters mp;
        mp.targetBonds = w.nBonds()/10;
        mp.lo = pk.lo;
        mp.hi = pk.hi;
        mp.aMax = aMax;
        mp.aspect = 0.2;
        mp.clustering = clustering;
        mp.clusterSpread = 1e-3;
        mp.seed = seed;
        return placeMicrocracks(w, mp);
    };
    const auto a = crack(3, 0.0, 2e-3);
    const auto b = crack(3, 0.0, 2e-3);
    REQUIRE(a.deletedCentres.size() == b.deletedCentres.size());
    bool same = true;
    for (std::size_t k = 0; k < a.deletedCentres.size(); ++k)
    {
        same = same && a.deletedCentres[k].x == b.deletedCentres[k].x
                    && a.deletedCentres[k].z == b.deletedCentres[k].z;
    }
    CHECK(same);

    const double L = pk.hi.x - pk.lo.x;
    auto dui = [&](const MicrocrackReport& r)
    {
        return distributionUniformityIndex(r.deletedCentres, pk.lo, L, 3).dui;
    };
    const double uniform = dui(a);
    const double clustered = dui(crack(3, 0.9, 2e-3));
    std::printf("DUI at a fixed count: uniform %.3f, clustered %.3f\n",
        uniform, clustered);
    CHECK(clustered < uniform);
}
