// Sample genesis (dem::generateSample, SPEC 3): determinism, porosity,
// coordination, borehole, floating particles, locked-in stress.
#include "dem/procedures/Genesis.hpp"
#include "dem/procedures/Packing.hpp"
#include "dem/World.hpp"
#include "dem/io/StateFile.hpp"
#include "genesisSample.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <unistd.h>
#include <vector>

using namespace dem;
using dem::test::smallSample;
using dem::test::withHole;

namespace
{

//- The physics tests share one sample (~750 particles with a borehole)
struct SharedSample
{
    GenesisParameters params;
    GenesisReport report;
    World world;

    SharedSample()
    :
        params(withHole(smallSample(11, 0.013))),
        report(),
        world(generateSample(params, report))
    {
        std::printf
        (
            "genesis: %zu particles (%zu packed, %zu deleted), porosity %.4f"
            " (packed %.4f), coordination %.3f, bonds/particle %.3f,\n"
            "         mean wall stress %.6g Pa, Love-Weber %.6g Pa,"
            " floating %zu -> %zu (final %zu, grown %zu, max %.3f),"
            " %llu install steps, %.2f s\n",
            report.nParticles, report.nPacked, report.nDeleted,
            report.porosity, report.packingPorosity, report.coordination,
            report.bondsPerParticle, report.meanWallStress,
            report.particleStress, report.nFloatingInitial,
            report.nFloating, report.nFloatingFinal, report.nGrown,
            report.maxGrowth, (unsigned long long)report.installSteps,
            report.totalSeconds
        );
    }
};

SharedSample& shared()
{
    static SharedSample s;
    return s;
}

//- A 9 mm box with a 1 mm bore along x (~100 particles)
GenesisParameters boredSample(std::uint64_t seed)
{
    GenesisParameters gp = smallSample(seed, 0.009);
    gp.borehole.enabled = true;
    gp.borehole.axis = Axis::x;
    gp.borehole.centre[0] = 0.0045;
    gp.borehole.centre[1] = 0.004;
    gp.borehole.radius = 1e-3;
    return gp;
}

//- Everything of a sample that a bit-for-bit comparison looks at
std::vector<double> fingerprint(const World& w, const GenesisReport& r)
{
    std::vector<double> out;
    const Particles& P = w.particles();
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        out.push_back(double(P.id[i]));
        out.push_back(P.x[i].x);
        out.push_back(P.x[i].y);
        out.push_back(P.x[i].z);
        out.push_back(P.v[i].z);
        out.push_back(P.radius[i]);
    }
    for (const models::Bond& b : w.bonds())
    {
        out.push_back(double(b.i));
        out.push_back(double(b.j));
        out.push_back(b.sigmaC);
        out.push_back(b.cohesion);
    }
    for (const Wall& W : w.walls())
    {
        out.push_back(W.point.x + W.point.y + W.point.z);
        out.push_back(W.stress);
    }
    out.push_back(r.porosity);
    out.push_back(r.particleStress);
    return out;
}

} // namespace


TEST_CASE("genesis: same seed gives the same sample bit for bit",
          "[unit][genesis]")
{
    auto fingerprint = [](std::uint64_t seed)
    {
        GenesisReport r;
        const World w = generateSample(boredSample(seed), r);
        return ::fingerprint(w, r);
    };
    const std::vector<double> a = fingerprint(5), b = fingerprint(5);
    REQUIRE(a.size() == b.size());
    std::size_t differ = 0;
    for (std::size_t k = 0; k < a.size(); ++k)
    {
        differ += (a[k] != b[k]);   // exact: bit for bit
    }
    CHECK(differ == 0);
    CHECK(fingerprint(6) != a);
}


TEST_CASE("genesis: an installed assembly, written and read back, bonds"
          " the sample generateSample makes, bit for bit", "[unit][genesis]")
{
    // Stages 1-3 depend on neither the bonds, nor the sample's contact
    // stiffness when the installation has its own, nor the bore or the
    // seed of the strengths: one installed assembly serves samples that
    // differ only in those (a study's calibrated samples)
    GenesisParameters gp = boredSample(5);
    gp.install.modulus = 1e9;
    gp.install.stiffnessRatio = 2.5;
    const std::string file =
        "/tmp/bpmFoam-test-installed-" + std::to_string(::getpid()) + ".h5";
    GenesisReport r0;
    {
        const World installed = installAssembly(gp, r0);
        CHECK(installed.nBonds() == 0);
        writeInstalled(installed, gp, r0, file);
    }
    GenesisParameters other = gp;
    other.contact.modulus = 2.3e9;
    other.contact.stiffnessRatio = 1.7;
    other.bond.modulus = 3.1e9;
    other.bond.tensileStrength = 8e6;
    other.bond.cohesion = 9e6;
    other.borehole.radius = 1.4e-3;
    other.wallFriction = 0.2;
    other.seed = 17;
    CHECK(installKey(other) == installKey(gp));
    for (const GenesisParameters& p : {gp, other})
    {
        GenesisReport rFresh, rRead;
        const World fresh = generateSample(p, rFresh);
        const World read = bondAssembly(readInstalled(file, p, rRead), p, rRead);
        CHECK(rRead.installedRead);
        CHECK_FALSE(rFresh.installedRead);
        const std::vector<double> a = fingerprint(fresh, rFresh);
        const std::vector<double> b = fingerprint(read, rRead);
        REQUIRE(a.size() == b.size());
        std::size_t differ = 0;
        for (std::size_t k = 0; k < a.size(); ++k)
        {
            differ += (a[k] != b[k]);   // exact: bit for bit
        }
        CHECK(differ == 0);
        CHECK(read.nBonds() == fresh.nBonds());
        CHECK(rRead.nPacked == rFresh.nPacked);
        CHECK(rRead.installSteps == rFresh.installSteps);
        CHECK(rRead.nFloating == rFresh.nFloating);
        CHECK(rRead.nGrown == rFresh.nGrown);
        CHECK(rRead.installedPorosity == rFresh.installedPorosity);
        CHECK(rRead.meanWallStress == rFresh.meanWallStress);
        CHECK(rRead.packingPorosity == rFresh.packingPorosity);
    }
    // The other bore and bonds did make another sample
    {
        GenesisReport a, b;
        CHECK(generateSample(gp, a).nBonds() != generateSample(other, b).nBonds());
    }

    // Parameters that stages 1-3 depend on: refused, naming the file and
    // the parameter with both values
    auto refused = [&](const GenesisParameters& p, const std::string& name)
    {
        GenesisReport r;
        try
        {
            readInstalled(file, p, r);
            FAIL("readInstalled accepted another " << name);
        }
        catch (const std::invalid_argument& e)
        {
            const std::string what = e.what();
            INFO(what);
            CHECK(what.find(file) != std::string::npos);
            CHECK(what.find(name + ":") != std::string::npos);
        }
    };
    GenesisParameters p = gp;
    p.install.stress = 2e5;
    refused(p, "install.stress");
    p = gp;
    p.packing.seed = 6;
    refused(p, "packing.seed");
    p = gp;
    p.install.modulus = 0;      // the installation has the case's: the
    CHECK(installKey(p) == installKey(gp));     // same 1e9 ...
    p.contact.modulus = 2e9;                    // ... until it changes
    refused(p, "install.contact.modulus");
    p = gp;
    p.floaters.maxRounds = 3;
    refused(p, "floaters.maxRounds");
    p = gp;
    p.integration.safety = 0.5;
    refused(p, "install.integration.safety");

    // Not an installed assembly: a sample's state, a truncated file, none
    {
        GenesisReport r;
        io::writeState(generateSample(gp, r), file + ".sample");
        CHECK_THROWS_WITH
        (
            readInstalled(file + ".sample", gp, r),
            Catch::Contains("/genesis: missing group")
        );
        std::remove((file + ".sample").c_str());
    }
    {
        std::FILE* in = std::fopen(file.c_str(), "rb");
        REQUIRE(in);
        std::vector<char> bytes(4096);
        const std::size_t n = std::fread(bytes.data(), 1, bytes.size(), in);
        std::fclose(in);
        std::FILE* out = std::fopen((file + ".cut").c_str(), "wb");
        std::fwrite(bytes.data(), 1, n, out);
        std::fclose(out);
        GenesisReport r;
        CHECK_THROWS_AS(readInstalled(file + ".cut", gp, r), io::StateFileError);
        std::remove((file + ".cut").c_str());
        CHECK_THROWS_WITH
        (
            readInstalled(file + ".none", gp, r),
            Catch::Contains(file + ".none")
        );
    }
    std::remove(file.c_str());
}


TEST_CASE("genesis: installation is free-rolling whatever rollingFriction",
          "[unit][genesis]")
{
    // The sample's rolling resistance is for its loading; the packing and
    // installation must not see it (it would hold the packing looser):
    // same particles and bonds bit for bit, the parameter kept for later
    auto make = [](double muR)
    {
        GenesisParameters gp = smallSample(5, 0.009);
        gp.contact.rollingFriction = muR;
        GenesisReport r;
        return generateSample(gp, r);
    };
    const World a = make(0.0), b = make(0.3);
    CHECK(b.contactParameters().rollingFriction == 0.3);
    REQUIRE(a.particles().size() == b.particles().size());
    REQUIRE(a.bonds().size() == b.bonds().size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < a.particles().size(); ++i)
    {
        const Vec3 d = a.particles().x[i] - b.particles().x[i];
        differ += (d.x != 0 || d.y != 0 || d.z != 0);
    }
    for (std::size_t k = 0; k < a.bonds().size(); ++k)
    {
        differ += a.bonds()[k].j != b.bonds()[k].j;
    }
    CHECK(differ == 0);
}


TEST_CASE("genesis: bad parameters are refused before any work",
          "[unit][genesis]")
{
    GenesisParameters gp = smallSample(1, 0.01);
    GenesisReport r;
    gp.borehole.enabled = true;
    gp.borehole.axis = Axis::y;
    gp.borehole.centre[0] = 0.005;
    gp.borehole.centre[1] = 0.005;

    gp.borehole.radius = 0.0;
    CHECK_THROWS_AS(generateSample(gp, r), std::invalid_argument);
    gp.borehole.radius = 0.006;       // wider than the box
    CHECK_THROWS_AS(generateSample(gp, r), std::invalid_argument);
    gp.borehole.radius = 0.002;
    gp.borehole.centre[1] = 0.0095;   // pokes out of z = 0.01
    CHECK_THROWS_AS(generateSample(gp, r), std::invalid_argument);
    gp.borehole.centre[1] = 0.005;
    gp.install.stress = -1.0;
    CHECK_THROWS_AS(generateSample(gp, r), std::invalid_argument);

    // y axis: the centre is (x z)
    BoreholeParameters h;
    h.enabled = true;
    h.axis = Axis::y;
    h.centre[0] = 1.0;
    h.centre[1] = 2.0;
    h.radius = 0.5;
    CHECK(axisDistance(h, Vec3{1.0, 7.0, 2.0}) == 0.0);
    CHECK(axisDistance(h, Vec3{4.0, -3.0, 6.0}) == Approx(5.0).epsilon(1e-15));
}


TEST_CASE("genesis: Love-Weber mean stress of a compressed cubic lattice",
          "[unit][genesis]")
{
    // N^3 equal spheres on a simple cubic lattice of spacing a = 2R - d,
    // in equilibrium in a box whose walls overlap the outer spheres by d
    // (box side L = N a - d): every contact carries F = kn d. Pair branch
    // vectors are a long, wall arms R - d/2 = a/2, so
    // sum F l = 3 N^2 F a [(N - 1) + 2/2] = 3 N^3 F a and p = N^3 F a/L^3,
    // while each wall carries N^2 F/L^2: they differ by N a/L - 1 = d/L,
    // the contact point sitting d/2 beyond the wall plane (~1e-4 here).
    const int N = 4;
    const double R = 1e-3, d = 1e-6, a = 2*R - d, L = N*a - d;
    ContactParameters cp;
    cp.modulus = 1e9;
    cp.friction = 0.0;
    World w(cp, BondParameters{}, IntegrationParameters{});
    Packing pk;
    for (int i = 0; i < N; ++i)
        for (int j = 0; j < N; ++j)
            for (int k = 0; k < N; ++k)
            {
                pk.x.push_back(Vec3{R - d + i*a, R - d + j*a, R - d + k*a});
                pk.radius.push_back(R);
            }
    pk.lo = {0, 0, 0};
    pk.hi = {L, L, L};
    addPacking(w, pk, 2600);
    w.initialise();
    const double F = 2*R*cp.modulus*d;
    const double p = loveWeberMeanStress(w);
    std::printf("lattice: Love-Weber %.10g Pa (exact %.10g), wall %.10g Pa"
        " (exact %.10g), force ratio %.3g\n", p, N*N*N*F*a/(L*L*L),
        w.walls()[0].stress, N*N*F/(L*L), unbalancedForceRatio(w));
    // Round-off only: sums of 3 N^2 (N + 1) terms of one size
    CHECK(p == Approx(N*N*N*F*a/(L*L*L)).epsilon(1e-9));
    for (const Wall& W : w.walls())
    {
        CHECK(W.stress == Approx(N*N*F/(L*L)).epsilon(1e-9));
    }
    CHECK(p == Approx(w.walls()[0].stress).epsilon(2*d/L));
    CHECK(unbalancedForceRatio(w) < 1e-6);   // in equilibrium
    // Contacts: every sphere has 6, walls counted; a corner 3 without
    CHECK(contactCounts(w, false)[w.indexOf(0)] == 3);
    CHECK(contactCounts(w, true)[w.indexOf(0)] == 6);
    CHECK(countFloating(w, 6) == 0);
    CHECK(countFloating(w, 7) == std::size_t(N*N*N));
}


TEST_CASE("genesis: porosity near the target", "[physics][genesis]")
{
    SharedSample& s = shared();
    const GenesisReport& r = s.report;
    const double target = s.params.packing.porosity;
    // Radii are drawn until their volume fills the box to the target, so
    // the packing is within one particle volume (1/N ~ 0.15 %) of it.
    CHECK(r.packingPorosity == Approx(target).margin(0.002));
    // The installation relaxes the packing to the jamming porosity of
    // frictionless spheres in this box: ~0.36 in the bulk (radii uniform in
    // [R, 2R]) but looser in the layer along the walls, 0.41-0.42 for the
    // whole of a 9-diameter box (measured over seeds). Tolerance 0.03.
    CHECK(r.installedPorosity == Approx(target).margin(0.03));
    CHECK(r.installConverged);
    // Deleting the particles that intersect the hole (centre within
    // R_h + r) empties, on average, the cylinder of radius R_h + r_v, r_v
    // the volume-weighted mean radius (4/5 (b^5 - a^5)/(b^4 - a^4) for radii
    // uniform in [a, b]): with n the installed porosity,
    //   1 - n' = (1 - n)(V - pi (R_h + r_v)^2 L)/(V - pi R_h^2 L).
    // The cylinder lies mostly in the denser bulk while n averages in the
    // loose wall layers, so more is deleted than the model says: measured
    // 0.001-0.01 above it. Bounds [-0.005, +0.02].
    const BoreholeParameters& h = s.params.borehole;
    const double L = r.hi.z - r.lo.z;
    const double a = s.params.packing.rMin, b = s.params.packing.rMax;
    const double rv = 0.8*(std::pow(b, 5) - std::pow(a, 5))
                     /(std::pow(b, 4) - std::pow(a, 4));
    const double Rv = h.radius + rv;
    const double model = 1.0 - (1.0 - r.installedPorosity)
       *(r.boxVolume - M_PI*Rv*Rv*L)/(r.boxVolume - r.holeVolume);
    std::printf("porosity: installed %.4f, with the hole %.4f (model %.4f)\n",
        r.installedPorosity, r.porosity, model);
    CHECK(r.porosity > model - 0.005);
    CHECK(r.porosity < model + 0.02);
}


TEST_CASE("genesis: mean coordination number of the installed sample",
          "[physics][genesis]")
{
    const GenesisReport& r = shared().report;
    // Frictionless spheres jam isostatic: Z = 2d = 6 on the force-bearing
    // backbone (O'Hern et al. 2003, doi:10.1103/PhysRevE.68.011306), plus
    // an excess ~ sqrt(compression) that is < 0.1 at sigma/Ec = 1e-4.
    // Floaters, and the particles at the walls and at the borehole (a
    // third of this box, their wall contacts not counted) lower the mean
    // (measured 4.6-4.8): bounds [4, 6].
    CHECK(r.coordination > 4.0);
    CHECK(r.coordination < 6.0);
    // Every contact is bonded; gapTolerance > 0 also bonds near contacts
    CHECK(r.bondsPerParticle >= r.coordination);
}


TEST_CASE("genesis: no particle in the borehole", "[physics][genesis]")
{
    SharedSample& s = shared();
    const Particles& P = s.world.particles();
    const BoreholeParameters& h = s.params.borehole;
    std::size_t inside = 0, intersecting = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        const double rho = axisDistance(h, P.x[i]);
        inside += (rho < h.radius);
        intersecting += (rho < h.radius + P.radius[i]);
    }
    CHECK(inside == 0);
    CHECK(intersecting == 0);
    CHECK(s.report.nDeleted > 0);
    CHECK(s.report.nParticles + s.report.nDeleted == s.report.nPacked);
}


TEST_CASE("genesis: floating particles after elimination",
          "[physics][genesis]")
{
    SharedSample& s = shared();
    const GenesisReport& r = s.report;
    // Installed at sigma/Ec = 1e-4, contact overlaps are ~1e-4 R and a
    // tiny rearrangement opens one, so each re-installation turns a few
    // particles into floaters again: elimination brings ~10 % down to
    // 1-3 % (measured over seeds). Bounds: at most 5 % of the particles
    // and half the count before elimination; no particle grown past its cap.
    CHECK(2*r.nFloating <= r.nFloatingInitial);
    CHECK(double(r.nFloating) <= 0.05*double(r.nPacked));
    CHECK(r.maxGrowth <= s.params.floaters.maxGrowth + 1e-12);
    CHECK(r.nGrown > 0);
}


TEST_CASE("genesis: locked-in stress equals the installation stress",
          "[physics][genesis]")
{
    SharedSample& s = shared();
    const GenesisReport& r = s.report;
    // The installation stops with every wall within tolerance (1 %)
    for (int k = 0; k < 6; ++k)
    {
        CHECK(r.wallStress[k]
           == Approx(s.params.install.stress).epsilon(s.params.install.tolerance));
    }
    // In equilibrium the Love-Weber mean over all contacts (walls included)
    // equals the mean boundary stress (exact for the lattice above); the
    // residual unbalanced force (ratio < 5 %) makes the difference: 2 %
    CHECK(r.particleStress == Approx(r.meanWallStress).epsilon(0.02));
    CHECK(r.forceRatio < s.params.install.forceRatio);
}


TEST_CASE("genesis: a refinement zone about the borehole",
          "[physics][genesis]")
{
    // The shared sample's box and hole, with radii halved within 2 mm of the
    // wall (the zone: 3.5 mm from the axis)
    GenesisParameters gp = withHole(smallSample(11, 0.013));
    PackingRefinement& ref = gp.packing.refinement;
    ref.enabled = true;
    ref.axis = 2;
    ref.centre[0] = gp.borehole.centre[0];
    ref.centre[1] = gp.borehole.centre[1];
    ref.radius = gp.borehole.radius + 2e-3;
    ref.factor = 0.5;
    // No floater growth: every radius stays in its drawn range
    gp.floaters.maxRounds = 0;

    GenesisReport report;
    const World w = generateSample(gp, report);
    const Particles& P = w.particles();

    // Every particle has a radius from one of the two ranges. The zone is
    // decided by the drawn centre; the growth stages then move the centres.
    // Well inside the zone (by 2 rMax) every particle is fine. A few fine
    // ones percolate outward through the coarse pores while growing (here
    // 28 of 875, to 5 mm out): at most 5 % end more than 2 rMax outside.
    const double rMin = gp.packing.rMin, rMax = gp.packing.rMax;
    const double f = ref.factor;
    std::size_t fine = 0, coarse = 0, wrongInside = 0, wrongOutside = 0;
    std::size_t inHole = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        const double r = P.radius[i];
        const bool isFine = r >= f*rMin*(1 - 1e-12) && r <= f*rMax*(1 + 1e-12);
        const bool isCoarse = r >= rMin*(1 - 1e-12) && r <= rMax*(1 + 1e-12);
        REQUIRE((isFine || isCoarse));
        fine += isFine;
        coarse += isCoarse;
        const double d = axisDistance(gp.borehole, P.x[i]);
        wrongInside += (d < ref.radius - 2*rMax && !isFine);
        wrongOutside += (d > ref.radius + 2*rMax && isFine);
        inHole += (d < gp.borehole.radius + r);
    }
    CHECK(wrongInside == 0);
    CHECK(double(wrongOutside) < 0.05*double(fine));
    CHECK(inHole == 0);

    // The zone's volume share (between the wall and 3.5 mm: pi (3.5^2 -
    // 1.5^2) / 13^2 = 18.6 % of the section) holds 1/f^3 = 8 times as many
    // particles per volume: fine/coarse ~ 8 x 0.186/0.814 = 1.83. Bands:
    // the deleted hole, the zone's edge and the box walls shift it; 30 %.
    const double expected = 8.0*0.186/(1.0 - 0.186 - 3.14159*1.5*1.5/169.0);
    CHECK(double(fine)/double(coarse) > 0.7*expected);
    CHECK(double(fine)/double(coarse) < 1.3*expected);

    // Dense as the unrefined sample (porosity 0.4 targeted; the mixed sizes
    // pack as well): within 0.03
    CHECK(std::abs(report.packingPorosity - 0.4) < 0.03);

    // Same seed, same refined sample, bit for bit
    GenesisReport report2;
    const World w2 = generateSample(gp, report2);
    REQUIRE(w2.particles().size() == P.size());
    bool same = true;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        same = same && w2.particles().x[i].x == P.x[i].x
            && w2.particles().x[i].y == P.x[i].y
            && w2.particles().radius[i] == P.radius[i];
    }
    CHECK(same);

    // Bad zone: refused before any work
    GenesisParameters bad = gp;
    bad.packing.refinement.factor = 0.0;
    CHECK_THROWS_AS(packBox(bad.packing), std::invalid_argument);
    bad.packing.refinement.factor = 1.5;
    CHECK_THROWS_AS(packBox(bad.packing), std::invalid_argument);
    bad = gp;
    bad.packing.refinement.radius = -1.0;
    CHECK_THROWS_AS(packBox(bad.packing), std::invalid_argument);
}


TEST_CASE("BoxWall: addPacking's six walls by name", "[unit][genesis]")
{
    // A one-particle packing in a box (0.1, 0.2, 0.3) - (1.1, 2.2, 3.3),
    // after two walls already in the world
    World w(ContactParameters{}, BondParameters{}, IntegrationParameters{});
    w.addWall(Wall{});
    w.addWall(Wall{});
    Packing pk;
    pk.x = {{0.5, 1.0, 1.5}};
    pk.radius = {0.05};
    pk.lo = {0.1, 0.2, 0.3};
    pk.hi = {1.1, 2.2, 3.3};
    pk.porosity = 0.5;
    addPacking(w, pk, 2600.0);

    const std::vector<Wall> box(w.walls().begin() + 2, w.walls().end());
    REQUIRE(box.size() == std::size_t(nBoxWalls));
    for (int k = 0; k < nBoxWalls; ++k)
    {
        const BoxWall b = BoxWall(k);
        const Wall& W = box[wallIndex(b)];
        const int axis = k/2;
        CHECK(norm(W.normal - boxWallNormal(b)) == 0.0);
        // The normal points into the box, from its own side
        CHECK(dot(W.normal, Vec3{0.6, 1.2, 1.8} - W.point) > 0.0);
        // The area spans the other two axes' walls (offset by the two)
        const int a = (axis + 1) % 3;
        CHECK(W.spanA[0] == 2 + int(wallIndex(lowerWall(a))));
        CHECK(W.spanA[1] == 2 + int(wallIndex(upperWall(a))));
    }
    CHECK(std::string(boxWallName(BoxWall::zMax)) == "zMax");
    CHECK(wallIndex(BoxWall::yMin) == 2);

    Vec3 lo, hi;
    boxWallBounds(box, lo, hi);
    CHECK(norm(lo - pk.lo) == 0.0);
    CHECK(norm(hi - pk.hi) == 0.0);
    CHECK_THROWS_AS(boxWallBounds(std::vector<Wall>(5), lo, hi),
                    std::invalid_argument);
}
