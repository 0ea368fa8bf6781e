// Numerical lab tests (dem/src/dem/procedures/LabTest.hpp, SPEC 3): uniaxial
// compression against the analytic modulus of a bonded cubic lattice, the
// rate-halving check, the Brazilian formula, direct tension against the
// bond strength, determinism.
#include "dem/procedures/Genesis.hpp"
#include "dem/procedures/LabTest.hpp"
#include "dem/procedures/Packing.hpp"
#include "dem/World.hpp"
#include "dem/io/StateFile.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <string>
#include <stdexcept>

using namespace dem;

namespace
{
constexpr double pi = 3.14159265358979323846;

//- Soft rock analogue with moduli 1e8 Pa (time step ~4e-7 s)
ContactParameters contactModel()
{
    ContactParameters cp;
    cp.modulus = 1e8;
    cp.stiffnessRatio = 2.5;
    cp.friction = 0.5;
    return cp;
}

BondParameters bondModel(double strength, double cohesion)
{
    BondParameters bp;
    bp.modulus = 1e8;
    bp.stiffnessRatio = 2.5;
    bp.radiusMultiplier = 1.0;
    bp.tensileStrength = strength;
    bp.cohesion = cohesion;
    bp.gapTolerance = 0.05e-3;
    return bp;
}

//- A simple cubic lattice of nx x ny x nz touching spheres of radius R,
//  every neighbour pair bonded, in its box (six walls, as genesis makes)
World cubicLattice(int nx, int ny, int nz, double R)
{
    BondParameters bp = bondModel(1e12, 1e12);
    bp.gapTolerance = 1e-9*R;
    World w(contactModel(), bp, IntegrationParameters(), 1);
    Packing pk;
    for (int k = 0; k < nz; ++k)
    {
        for (int j = 0; j < ny; ++j)
        {
            for (int i = 0; i < nx; ++i)
            {
                pk.x.push_back(Vec3{(2*i + 1)*R, (2*j + 1)*R, (2*k + 1)*R});
                pk.radius.push_back(R);
            }
        }
    }
    pk.lo = Vec3{0, 0, 0};
    pk.hi = Vec3{2*nx*R, 2*ny*R, 2*nz*R};
    addPacking(w, pk, 2600.0, 0.0);
    w.bondContacts();
    return w;
}

//- E of the column of N bonded spheres of cubicLattice between platens:
//  N - 1 bonded contacts of stiffness k = kn + kn_b A in series with two
//  wall contacts kw = 2 R Ec, one column per (2R)^2, L0 = 2 R N
double latticeModulus(int N, double R)
{
    const double Ec = 1e8, Eb = 1e8;    // contactModel(), bondModel()
    const double k = 2*R*Ec + Eb/(2*R)*pi*R*R;
    const double kw = 2*R*Ec;
    return N/(2*R*((N - 1)/k + 2/kw));
}

//- A random bonded sample of ~330 particles by dem::generateSample (radii
//  in [0.5, 1] mm, installed unbonded at 0.1 MPa, friction 0.5), bonded
//  where the gap <= 0.05 mm, with every bond given sigma_c and c
World randomSample(double strength, double cohesion)
{
    static const World installed = []()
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
        gp.contact = contactModel();
        gp.bond = bondModel(1e12, 1e12);
        gp.install.stress = 1e5;
        gp.install.friction = 0.5;
        GenesisReport report;
        World w = generateSample(gp, report);
        std::printf
        (
            "lab-test sample: %zu particles, %zu bonds, porosity %.4f\n",
            report.nParticles, report.nBonds, report.porosity
        );
        return w;
    }();
    World w(installed);
    WorldState s = w.state();
    for (models::Bond& b : s.bonds)
    {
        b.sigmaC = strength;
        b.cohesion = cohesion;
    }
    w.restore(std::move(s));
    return w;
}

void print(const char* what, const LabTestResult& r)
{
    std::printf
    (
        "%s %s: %zu particles, strength %.9g Pa at strain %.6g, E %.9g Pa,"
        " nu %.6g (%zu rows, R2 %.6f), %zu broken (%zu tension), stop %s,"
        " %llu steps, %.2f s; release %llu steps, ratio %.3g, %zu broken\n",
        what, labTestName(r.test), r.nParticles, r.strength, r.peakStrain,
        r.youngModulus, r.poissonRatio, r.fitPoints, r.fitR2, r.broken,
        r.tension, r.stop == LabTestStop::postPeak ? "post-peak" : "maxStrain",
        (unsigned long long)r.steps, r.seconds,
        (unsigned long long)r.relaxSteps, r.relaxForceRatio, r.relaxBroken
    );
}

} // namespace


TEST_CASE("lab test: least-squares line", "[unit][labtest]")
{
    double a, r2;
    const double b = fitLine({0, 1, 2, 3}, {1, 3, 5, 7}, a, r2);
    CHECK(b == Approx(2.0).epsilon(1e-14));
    CHECK(a == Approx(1.0).epsilon(1e-14));
    CHECK(r2 == Approx(1.0).epsilon(1e-14));
    CHECK(std::isnan(fitLine({1}, {2}, a, r2)));
}


TEST_CASE("lab test: bad parameters are refused", "[unit][labtest]")
{
    const World w = cubicLattice(2, 2, 4, 0.5e-3);
    LabTestParameters p;
    p.strainRate = 0;
    CHECK_THROWS_AS(uniaxialCompression(w, p), std::invalid_argument);
    p = LabTestParameters();
    p.fitLow = 0.6;
    CHECK_THROWS_AS(uniaxialCompression(w, p), std::invalid_argument);
    p = LabTestParameters();
    p.discDiameter = 1.0;   // larger than the sample
    CHECK_THROWS_AS(brazilian(w, p), std::invalid_argument);
    p = LabTestParameters();
    p.gripDepth = 1.5e-3;   // grips of 1.5 of the 4 layers each
    CHECK_THROWS_AS(directTension(w, p), std::invalid_argument);
}


TEST_CASE("lab test: uniaxial E and nu of a bonded cubic lattice",
          "[physics][labtest]")
{
    // Column of N spheres between the platens: N - 1 bonded contacts of
    // stiffness k = kn + kn_b A in series with two wall contacts kw = 2 R Ec;
    // one column per (2R)^2 of cross-section and L0 = 2 R N:
    //   E = N / (2 R ((N - 1)/k + 2/kw)),
    // kn = 2 R~ Ec (Eq 2), kn_b A = Eb/(2 R~) pi (lambda R)^2 (Eq 6).
    // A cubic lattice has no Poisson coupling: nu = 0.
    const double R = 0.5e-3;
    const int N = 8;
    const World sample = cubicLattice(3, 3, N, R);
    const double E = latticeModulus(N, R);

    LabTestParameters p;
    p.strainRate = 0.2;
    p.maxStrain = 2e-3;
    p.recordStrain = 2e-5;
    const LabTestResult r = uniaxialCompression(sample, p);
    print("cubic lattice", r);
    std::printf("analytic E %.9g Pa\n", E);

    CHECK(r.stop == LabTestStop::maxStrain);
    CHECK(r.broken == 0);
    CHECK(r.length == Approx(2*N*R).epsilon(1e-9));
    CHECK(r.area == Approx(36*R*R).epsilon(1e-9));
    // 0.5 %: each platen moves at 8e-4 m/s, 2.5e-6 of the lattice's wave
    // speed (~330 m/s), so the inertial lag of the stress is a constant
    // strain offset of ~5e-6 that the slope does not see; measured: 0.03 %
    CHECK(r.youngModulus == Approx(E).epsilon(0.005));
    CHECK(std::abs(r.poissonRatio) < 1e-3);
    CHECK(r.fitR2 > 0.9999);
}


TEST_CASE("lab test: uniaxial E and nu of a random elastic sample do not "
          "change when the rate is halved", "[physics][labtest]")
{
    // Unbreakable bonds: the loading is elastic (contacts may slip), so E
    // and nu are the sample's and must not depend on a slow enough rate
    const World sample = randomSample(1e12, 1e12);
    LabTestParameters p;
    p.strainRate = 1.0;
    p.maxStrain = 5e-3;     // the stress left after the release is < 10 %
    p.recordStrain = 2e-5;
    const RateCheckResult rc =
        loadingRateCheck(LabTestType::uniaxialCompression, sample, p);
    print("elastic, rate r  ", rc.rate);
    print("elastic, rate r/2", rc.halfRate);
    std::printf("E change %.4g, strength change %.4g\n", rc.modulusChange,
        rc.strengthChange);

    CHECK(rc.rate.broken == 0);
    CHECK(rc.rate.stop == LabTestStop::maxStrain);
    // 1 %: the inertial lag of a stress wave crossing the 13 mm sample is a
    // strain offset of ~4e-8 at rate 1/s (wave speed ~300 m/s), a slope
    // change below 1e-4; contact slip is rate-independent under damping
    CHECK(rc.modulusChange < 0.01);
    CHECK(rc.rate.poissonRatio
       == Approx(rc.halfRate.poissonRatio).margin(0.01));
    // A random packing of bonded spheres with kn/ks = 2.5: 0 < nu < 0.5
    CHECK(rc.rate.poissonRatio > 0.0);
    CHECK(rc.rate.poissonRatio < 0.5);
    CHECK(rc.rate.fitR2 > 0.999);
}


TEST_CASE("lab test: Brazilian tensile strength is 2F/(pi D t) of the peak "
          "platen force", "[physics][labtest]")
{
    const World sample = randomSample(1e6, 1e6);
    LabTestParameters p;
    p.strainRate = 1.0;
    p.maxStrain = 0.03;
    p.discDiameter = 0.009;
    p.discThickness = 0.005;
    const LabTestResult r = brazilian(sample, p);
    print("Brazilian", r);

    CHECK(r.discDiameter == 0.009);
    CHECK(r.discThickness == 0.005);
    CHECK(r.stop == LabTestStop::postPeak);
    CHECK(r.tension > 0);
    // the formula, applied to the measured peak force
    CHECK(r.strength == Approx(2*r.peakForce/(pi*0.009*0.005)).epsilon(1e-12));
    // every curve row obeys it, and no row exceeds the peak (which is
    // tracked every step, the rows every recordStrain)
    double rowMax = 0.0;
    for (const LabTestPoint& q : r.curve)
    {
        CHECK(q.stress == Approx(2*q.force/(pi*0.009*0.005)).epsilon(1e-12));
        rowMax = std::max(rowMax, q.stress);
    }
    CHECK(rowMax <= r.strength);
    CHECK(rowMax > 0.95*r.strength);
    // the disc: centres within D/2 of the axis and t/2 of the mid-plane
    CHECK(r.nParticles > 100);
}


TEST_CASE("lab test: direct tension strength is proportional to the bond "
          "tensile strength", "[physics][labtest]")
{
    // Doubling sigma_c (cohesion high enough that no bond fails in shear)
    // doubles every bond's failure load; the sample's response is linear
    // up to the first break, so T doubles except for the locked-in contact
    // forces of the packing, which do not scale (here a few % of the bond
    // loads at failure). Tolerance 10 % for them and the changed order of
    // failures after the first break.
    LabTestParameters p;
    p.strainRate = 1.0;
    p.maxStrain = 0.02;
    const LabTestResult r1 = directTension(randomSample(1e6, 1e9), p);
    const LabTestResult r2 = directTension(randomSample(2e6, 1e9), p);
    print("sigma_c 1 MPa", r1);
    print("sigma_c 2 MPa", r2);
    std::printf("T ratio %.6f\n", r2.strength/r1.strength);
    CHECK(r1.stop == LabTestStop::postPeak);
    CHECK(r2.stop == LabTestStop::postPeak);
    CHECK(r1.shear == 0);
    CHECK(r2.strength/r1.strength == Approx(2.0).epsilon(0.1));
    CHECK(r1.nGrip[0] > 0);
    CHECK(r1.nGrip[1] > 0);
}


TEST_CASE("lab test: the same sample and parameters give the same curve bit "
          "for bit", "[unit][labtest][determinism]")
{
    const World sample = randomSample(1e6, 1e6);
    LabTestParameters p;
    p.strainRate = 2.0;
    p.maxStrain = 0.01;
    const LabTestResult a = directTension(sample, p);
    const LabTestResult b = directTension(sample, p);
    REQUIRE(a.curve.size() == b.curve.size());
    std::size_t differ = 0;
    for (std::size_t k = 0; k < a.curve.size(); ++k)
    {
        differ += a.curve[k].stress != b.curve[k].stress;
        differ += a.curve[k].axialStrain != b.curve[k].axialStrain;
        differ += a.curve[k].lateralStrain[0] != b.curve[k].lateralStrain[0];
        differ += a.curve[k].broken != b.curve[k].broken;
    }
    CHECK(differ == 0);
    CHECK(a.strength == b.strength);
}


TEST_CASE("lab test: a sample read back from its state file tests the same",
          "[unit][labtest]")
{
    // bpmLabTest reads constant/sample.h5: the result must be that of the
    // world that was written
    const World sample = randomSample(1e6, 1e6);
    const std::string path = "testLabTest.sample.h5";
    io::writeState(sample, path);
    World read{ContactParameters{}, BondParameters{}, IntegrationParameters{}};
    io::readState(read, path);
    std::remove(path.c_str());

    LabTestParameters p;
    p.strainRate = 4.0;
    p.maxStrain = 0.01;
    const LabTestResult a = directTension(sample, p);
    const LabTestResult b = directTension(read, p);
    CHECK(a.strength == b.strength);
    CHECK(a.curve.size() == b.curve.size());
    CHECK(a.broken == b.broken);
}


TEST_CASE("lab test: extracting particles keeps the bonds' state",
          "[unit][labtest]")
{
    World sample = randomSample(1e6, 2e6);
    WorldState s = sample.state();
    s.bonds[3].fn = 0.25;           // a load to carry over
    sample.restore(std::move(s));
    const double sigma3 = sample.bonds()[3].sigmaC;
    std::vector<char> all(sample.particles().size(), 1);
    World copy = extractParticles(sample, all);
    REQUIRE(copy.nBonds() == sample.nBonds());
    REQUIRE(copy.particles().size() == sample.particles().size());
    std::size_t differ = 0;
    for (std::size_t b = 0; b < copy.bonds().size(); ++b)
    {
        const models::Bond& x = copy.bonds()[b];
        const models::Bond& y = sample.bonds()[b];
        differ += x.i != y.i || x.j != y.j || x.sigmaC != y.sigmaC
               || x.cohesion != y.cohesion || x.fn != y.fn || x.knA != y.knA;
    }
    CHECK(differ == 0);
    CHECK(copy.bonds()[3].fn == 0.25);
    CHECK(copy.bonds()[3].sigmaC == sigma3);
    // ... and none of the loading (World::clearLoading): no walls, no
    // contact history, time 0, new ids, the true masses
    CHECK(copy.walls().empty());
    CHECK(copy.pairs().empty());
    CHECK(copy.breaks().empty());
    CHECK(copy.time() == 0);
    CHECK(copy.stepCount() == 0);
    std::size_t renumbered = 0, trueMass = 0;
    for (std::size_t i = 0; i < copy.particles().size(); ++i)
    {
        const Particles& P = copy.particles();
        renumbered += P.id[i] == std::int64_t(i) && P.fixity[i] == 0;
        trueMass += P.mass[i] == sample.particles().mass[i]
                 && P.invMass[i] == 1.0/P.mass[i];
    }
    CHECK(renumbered == copy.particles().size());
    CHECK(trueMass == copy.particles().size());

    // Without every other particle: only bonds with both ends kept remain
    std::vector<char> half(all.size(), 0);
    for (std::size_t i = 0; i < half.size(); i += 2)
    {
        half[i] = 1;
    }
    std::size_t both = 0;
    for (const models::Bond& b : sample.bonds())
    {
        both += b.alive && half[b.i] && half[b.j];
    }
    const World part = extractParticles(sample, half);
    CHECK(part.particles().size() == (all.size() + 1)/2);
    CHECK(part.nBonds() == both);
}


TEST_CASE("lab test: UCS/T rises as the moment factor beta falls",
          "[physics][labtest][bondStrength]")
{
    // The calibration keyword (doc/models/bondStrength.md): with c >>
    // sigma_c the uniaxial test breaks bonds by bending, which beta < 1
    // discounts, while direct tension pulls them. Measured on the
    // 1030-particle tutorial sample: UCS/T 2.7, 4.7, 11.7 at beta 1, 0.5, 0
    // (doc/validation.md). Here, 330 particles (measured 3.43, 4.74,
    // 16.9): the ratio must rise strictly at each step and at least double
    // from beta 1 to 0 (a weaker bound than the measured 4.9x: a
    // 6-particle-wide sample has a noisy peak, and the bound only has to
    // catch beta losing its effect).
    double previous = 0.0, first = 0.0;
    for (const double beta : {1.0, 0.5, 0.0})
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
        gp.contact = contactModel();
        // sigma_c/Eb = 3e-3 (the tutorial's 5e-3) keeps the beta = 0 peak
        // within 8 % strain; the installation stress scaled with it
        gp.bond = bondModel(3e5, 3e6);
        gp.bond.momentFactor = beta;
        gp.install.stress = 3e4;
        gp.install.friction = 0.5;
        GenesisReport report;
        const World sample = generateSample(gp, report);
        LabTestParameters p;
        p.strainRate = 1.0;
        p.maxStrain = 0.08;
        const LabTestResult u = uniaxialCompression(sample, p);
        const LabTestResult t = directTension(sample, p);
        const double ratio = u.strength/t.strength;
        std::printf("beta %.1f: UCS %.6g Pa, T %.6g Pa, UCS/T %.4f\n",
            beta, u.strength, t.strength, ratio);
        CHECK(u.stop == LabTestStop::postPeak);
        CHECK(t.stop == LabTestStop::postPeak);
        if (beta == 1.0)
        {
            first = ratio;
        }
        else
        {
            CHECK(ratio > previous);
        }
        previous = ratio;
    }
    CHECK(previous > 2.0*first);
}


TEST_CASE("lab test: the Mohr-Coulomb and Hoek-Brown fits recover their "
          "envelopes", "[unit][labtest][triaxial]")
{
    // Mohr-Coulomb c = 10 MPa, phi = 35 deg: sigma_1 = a + b sigma_3
    const double c = 10e6, phi = 35*pi/180;
    const double b = (1 + std::sin(phi))/(1 - std::sin(phi));
    const double a = 2*c*std::cos(phi)/(1 - std::sin(phi));
    const std::vector<double> s3 = {0, 5e6, 10e6, 20e6};
    std::vector<double> s1;
    for (double s : s3) { s1.push_back(a + b*s); }
    StrengthEnvelope e = fitStrengthEnvelope(s3, s1);
    CHECK(e.cohesion == Approx(c).epsilon(1e-12));
    CHECK(e.frictionAngle == Approx(phi).epsilon(1e-12));
    CHECK(e.r2MohrCoulomb == Approx(1).epsilon(1e-12));

    // Hoek-Brown sigma_ci = 70 MPa, m_i = 10 (s = 1, a = 1/2)
    const double sci = 70e6, mi = 10;
    s1.clear();
    for (double s : s3) { s1.push_back(s + sci*std::sqrt(mi*s/sci + 1)); }
    e = fitStrengthEnvelope(s3, s1);
    CHECK(e.sigmaCi == Approx(sci).epsilon(1e-12));
    CHECK(e.mi == Approx(mi).epsilon(1e-12));
    CHECK(e.r2HoekBrown == Approx(1).epsilon(1e-12));

    // One confinement: no envelope
    e = fitStrengthEnvelope({5e6, 5e6}, {60e6, 61e6});
    CHECK(std::isnan(e.cohesion));
    CHECK(std::isnan(e.mi));
    CHECK_THROWS_AS(fitStrengthEnvelope({1, 2}, {1}), std::invalid_argument);
}


TEST_CASE("lab test: triaxial E of a bonded cubic lattice under sigma_3 is "
          "the uniaxial one", "[physics][labtest][triaxial]")
{
    // The lattice of the uniaxial test under sigma_3 = 0.2 MPa: its
    // columns do not couple (nu = 0) and the contacts are linear, so the
    // deviator's slope is the same analytic E; the lateral servo walls
    // hold sigma_3 while the platens load
    const double R = 0.5e-3;
    const int N = 8;
    const World sample = cubicLattice(3, 3, N, R);
    const double E = latticeModulus(N, R);

    LabTestParameters p;
    p.strainRate = 0.2;
    p.maxStrain = 2e-3;
    p.recordStrain = 2e-5;
    p.confiningStress = 2e5;
    const LabTestResult r = triaxialCompression(sample, p);
    std::printf("triaxial cubic lattice: E %.9g Pa (analytic %.9g), nu %.3g,"
        " sigma_1 %.6g Pa, q %.6g Pa, %llu confinement steps\n",
        r.youngModulus, E, r.poissonRatio, r.strength, r.deviatorStrength,
        (unsigned long long)r.confineSteps);
    CHECK(r.test == LabTestType::triaxial);
    CHECK(r.confineConverged);
    CHECK(r.broken == 0);
    CHECK(r.youngModulus == Approx(E).epsilon(0.005));   // as uniaxial
    // nu = 0 up to the lateral servo's tracking: the walls move by the
    // force error they correct (measured 1.1e-3)
    CHECK(std::abs(r.poissonRatio) < 5e-3);
    CHECK(r.strength == Approx(r.deviatorStrength + 2e5).epsilon(1e-12));
    // sigma_1 at maxStrain: sigma_3 + E maxStrain (0.5 %)
    CHECK(r.deviatorStrength == Approx(E*2e-3).epsilon(0.01));
    CHECK_THROWS_AS
    (
        triaxialCompression(sample, LabTestParameters()), std::invalid_argument
    );
}


TEST_CASE("lab test: triaxial peak strength rises with the confinement, "
          "giving a friction angle and cohesion", "[physics][labtest][triaxial]")
{
    const World sample = randomSample(5e5, 5e6);
    LabTestParameters p;
    p.strainRate = 1.0;
    p.maxStrain = 0.03;
    p.recordStrain = 5e-5;
    std::vector<double> s3, s1;
    const LabTestResult u = uniaxialCompression(sample, p);
    s3.push_back(0);
    s1.push_back(u.strength);
    for (double c : {2e5, 5e5})
    {
        p.confiningStress = c;
        const LabTestResult r = triaxialCompression(sample, p);
        CHECK(r.confineConverged);
        s3.push_back(c);
        s1.push_back(r.strength);
    }
    const StrengthEnvelope e = fitStrengthEnvelope(s3, s1);
    std::printf("triaxial random sample: sigma_1 %.4g, %.4g, %.4g Pa at "
        "sigma_3 0, 0.2, 0.5 MPa; c %.4g Pa, phi %.2f deg (R2 %.3f), "
        "m_i %.3g; sigma_ci/UCS %.3f\n", s1[0], s1[1], s1[2], e.cohesion,
        e.frictionAngle*180/pi, e.r2MohrCoulomb, e.mi,
        u.crackInitiation/u.strength);
    CHECK(s1[1] > s1[0]);
    CHECK(s1[2] > s1[1]);
    // A frictional bonded material (contact friction 0.5: 26.6 deg at a
    // contact): a macroscopic angle between 10 and 60 deg, c > 0
    CHECK(e.frictionAngle*180/pi > 10);
    CHECK(e.frictionAngle*180/pi < 60);
    CHECK(e.cohesion > 0);
    CHECK(u.crackInitiation > 0);
    CHECK(u.crackInitiation < u.strength);
}
