// Bond strength mechanisms beyond the paper's plain parallel bond: strength
// distributions (normal, Weibull), the group-wise strength reduction, the
// moment contribution factor beta and the friction-angle shear strength,
// against closed forms.
#include "dem/World.hpp"
#include "dem/models/BondStrength.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <vector>

using namespace dem;

namespace
{
constexpr double pi = 3.14159265358979323846;
constexpr double R = 1e-3, rho = 2600, Eb = 1e9;

struct Moments
{
    double mean, cov;
};

Moments moments(const std::vector<double>& s)
{
    double m = 0.0;
    for (const double x : s) { m += x; }
    m /= double(s.size());
    double v = 0.0;
    for (const double x : s) { v += (x - m)*(x - m); }
    v /= double(s.size() - 1);
    return {m, std::sqrt(v)/m};
}

// A touching pair along x, both particles kinematically driven: A at the
// origin with spin wA, B at 2R with velocity vB and spin wB
World drivenPair
(
    const BondParameters& bp, const Vec3& vB, const Vec3& wA, const Vec3& wB
)
{
    ContactParameters cp;
    cp.modulus = 1e9;
    IntegrationParameters ip;
    ip.timeStep = 1e-7;
    ip.damping = 0.0;
    World world(cp, bp, ip);
    const std::int32_t i =
        world.addParticle({0, 0, 0}, R, rho, {0, 0, 0}, Fixity::fixAll);
    const std::int32_t j =
        world.addParticle({2*R, 0, 0}, R, rho, vB, Fixity::fixAll);
    world.setSpin(i, wA);
    world.setSpin(j, wB);
    world.bondContacts();
    return world;
}

BondParameters pairBond(double sigmaC, double c)
{
    BondParameters bp;
    bp.modulus = Eb;
    bp.stiffnessRatio = 2.0;
    bp.tensileStrength = sigmaC;
    bp.cohesion = c;
    return bp;
}

// Steps until the bond breaks (or limit)
std::uint64_t stepsToBreak(World& world, std::uint64_t limit)
{
    std::uint64_t k = 0;
    while (world.breaks().empty() && k < limit)
    {
        world.step();
        ++k;
    }
    return k;
}
}


TEST_CASE("bond strength: Weibull shape from the CoV", "[unit][bondStrength]")
{
    // k = 1: the exponential distribution, CoV 1; k = 2 (Rayleigh):
    // CoV^2 = Gamma(2)/Gamma(1.5)^2 - 1 = 4/pi - 1
    const double k1 = models::weibullShape(1.0);
    const double k2 = models::weibullShape(std::sqrt(4/pi - 1));
    std::printf("weibullShape: k(1) = %.15g, k(Rayleigh) = %.15g\n", k1, k2);
    // Bisection to 1e-13 in ln k; lgamma round-off ~1e-15
    CHECK(k1 == Approx(1.0).epsilon(1e-10));
    CHECK(k2 == Approx(2.0).epsilon(1e-10));
    CHECK_THROWS_AS(models::weibullShape(0.0), std::invalid_argument);
    CHECK_THROWS_AS(models::weibullShape(-0.1), std::invalid_argument);
}


TEST_CASE("bond strength: sampled mean and CoV match the parameters",
          "[unit][bondStrength]")
{
    // n draws: the sample mean's standard error is CoV/sqrt(n) = 7e-4
    // relative at CoV 0.3, the sample CoV's about CoV sqrt((kurt - 1)/(4n))
    // < 6e-4 relative (kurtosis < 4 for these): 5e-3 is > 5 standard errors
    const std::size_t n = 200000;
    const double mean = 5e6;
    for (const double cov : {0.1, 0.3})
    {
        for (const auto dist :
            {BondParameters::Distribution::normal,
             BondParameters::Distribution::weibull})
        {
            const models::StrengthSampler sampler(mean, cov*mean, dist);
            Random rng(7);
            std::vector<double> s(n);
            for (double& x : s) { x = sampler.draw(rng); }
            const Moments m = moments(s);
            std::printf("sampler %s CoV %.2f: mean/mu - 1 = %.3g, "
                "CoV/CoV0 - 1 = %.3g\n",
                dist == BondParameters::Distribution::weibull
                    ? "weibull" : "normal", cov,
                m.mean/mean - 1, m.cov/cov - 1);
            CHECK(std::abs(m.mean/mean - 1) < 5e-3);
            CHECK(std::abs(m.cov/cov - 1) < 2e-2);
            // Same seed, same draws
            Random again(7);
            CHECK(sampler.draw(again) == s.front());
        }
    }
}


TEST_CASE("bond strength: Weibull left tail follows its CDF",
          "[unit][bondStrength]")
{
    // P(s < x) = 1 - exp(-(x/lambda)^k); binomial standard error of the
    // fraction below half the mean, sqrt(p(1-p)/n) ~ 6e-4: 5 sigma = 3e-3
    const std::size_t n = 200000;
    const double mean = 1e7, cov = 0.4;
    const models::StrengthSampler sampler
    (
        mean, cov*mean, BondParameters::Distribution::weibull
    );
    const double x = 0.5*mean;
    const double p = 1 - std::exp(-std::pow(x/sampler.scale(), sampler.shape()));
    Random rng(11);
    std::size_t below = 0;
    for (std::size_t k = 0; k < n; ++k)
    {
        below += sampler.draw(rng) < x;
    }
    const double f = double(below)/double(n);
    std::printf("weibull tail: k = %.6f, P(s < mu/2) = %.5f, sampled %.5f\n",
        sampler.shape(), p, f);
    CHECK(std::abs(f - p) < 5*std::sqrt(p*(1 - p)/double(n)));
    // Hand value of the CDF (Python, math.lgamma bisection): k = 2.6956,
    // P = 0.10639; the normal of the same CoV gives Phi(-1.25) = 0.10565
    CHECK(sampler.shape() == Approx(2.6956).margin(1e-4));
    CHECK(p == Approx(0.10639).margin(1e-5));
}


TEST_CASE("bond strength: group-wise reduction by the smaller radius",
          "[unit][bondStrength]")
{
    // Hand values: 4 groups over [0.5, 1] mm, reduction 0.3
    CHECK(models::strengthGroup(1.0e-3, 0.5e-3, 1e-3, 4) == 0);
    CHECK(models::strengthGroup(0.9e-3, 0.5e-3, 1e-3, 4) == 0);
    CHECK(models::strengthGroup(0.8e-3, 0.5e-3, 1e-3, 4) == 1);
    CHECK(models::strengthGroup(0.6e-3, 0.5e-3, 1e-3, 4) == 3);
    CHECK(models::strengthGroup(0.5e-3, 0.5e-3, 1e-3, 4) == 3);
    CHECK(models::groupStrengthFactor(0, 4, 0.3) == 1.0);
    CHECK(models::groupStrengthFactor(3, 4, 0.3) == Approx(0.7).epsilon(1e-15));
    CHECK(models::groupStrengthFactor(1, 4, 0.3) == Approx(0.9).epsilon(1e-15));

    // In a world: a chain large-large-small-small, two groups, reduction
    // 0.4: the large pair keeps sigma_c and c, the bonds touching a small
    // particle get 0.6 of them (deterministic strengths, std 0)
    BondParameters bp = pairBond(2e6, 3e6);
    bp.strengthGroups = 2;
    bp.groupReduction = 0.4;
    bp.gapTolerance = 1e-9;     // touching up to round-off
    World world(ContactParameters{}, bp, IntegrationParameters{});
    const double r = 0.5e-3;
    world.addParticle({0, 0, 0}, R, rho);
    world.addParticle({2*R, 0, 0}, R, rho);
    world.addParticle({3*R + r, 0, 0}, r, rho);
    world.addParticle({3*R + 3*r, 0, 0}, r, rho);
    REQUIRE(world.bondContacts() == 3);
    for (const models::Bond& b : world.bonds())
    {
        const bool large = world.particles().radius[b.i] == R
                        && world.particles().radius[b.j] == R;
        const double f = large ? 1.0 : 0.6;
        CHECK(b.sigmaC == Approx(2e6*f).epsilon(1e-15));
        CHECK(b.cohesion == Approx(3e6*f).epsilon(1e-15));
    }

    // addBond (one bond at a time, as extractParticles does) groups alike,
    // also after a particle is added and the radius range changes
    World one(ContactParameters{}, bp, IntegrationParameters{});
    one.addParticle({0, 0, 0}, R, rho);
    one.addParticle({2*R, 0, 0}, R, rho);
    one.addParticle({3*R + r, 0, 0}, r, rho);
    REQUIRE(one.addBond(0, 1));
    REQUIRE(one.addBond(1, 2));
    CHECK(one.bonds()[0].sigmaC == Approx(2e6).epsilon(1e-15));
    CHECK(one.bonds()[1].sigmaC == Approx(1.2e6).epsilon(1e-15));
    // A particle of 2 mm widens the range to [0.5, 2] mm (groups split at
    // 1.25 mm): a new bond of a 1 mm particle is in group 1 now
    one.addParticle({-3*R, 0, 0}, 2*R, rho);
    REQUIRE(one.addBond(0, 3));
    const models::Bond& late = one.bonds()[1];   // sorted: (0, 1), (0, 3)
    REQUIRE(late.j == 3);
    CHECK(late.sigmaC == Approx(1.2e6).epsilon(1e-15));
    CHECK(late.cohesion == Approx(1.8e6).epsilon(1e-15));

    bp.groupReduction = 1.0;
    CHECK_THROWS_AS
    (
        World(ContactParameters{}, bp, IntegrationParameters{}),
        std::invalid_argument
    );
}


TEST_CASE("bond strength: beta scales the bending stress, beta = 0 removes it",
          "[physics][bondStrength]")
{
    // Pure bending: A and B spin oppositely about y at omega, so the
    // contact points move together (no shear) and the relative rotation is
    // 2 omega t: Ms = kn_b I 2 omega t, sigma_max = beta kn_b Rb 2 omega t.
    // Break at the first step k with beta kn_b R 2 omega k dt >= sigma_c.
    // sigma_c/(kn_b R 2 omega dt) = 1000.3 (beta 0.5: 2000.6; not integers:
    // the step does not hinge on round-off); theta at the break 0.02 rad
    const double omega = 100.0, sigmaC = 1.0003e7;
    const double knb = Eb/(2*R);
    std::uint64_t kOne = 0;
    for (const double beta : {1.0, 0.5, 0.0})
    {
        BondParameters bp = pairBond(sigmaC, 1e12);
        bp.momentFactor = beta;
        World world = drivenPair(bp, {0, 0, 0}, {0, -omega, 0}, {0, omega, 0});
        const double dt = world.timeStep();
        const double perStep = knb*R*2*omega*dt;
        if (beta > 0)
        {
            const auto kBreak =
                std::uint64_t(std::ceil(sigmaC/(beta*perStep) - 1e-9));
            const std::uint64_t k = stepsToBreak(world, 3*kBreak);
            std::printf("bending, beta %.1f: kBreak = %llu, measured %llu\n",
                beta, (unsigned long long)kBreak, (unsigned long long)k);
            REQUIRE(world.breaks().size() == 1);
            CHECK(world.breaks().front().mode == models::BreakMode::tension);
            // The rotation accumulates exactly: the step is exact
            CHECK(k == kBreak);
            if (beta == 1.0) { kOne = k; }
            else { CHECK(std::abs(double(k) - 2.0*double(kOne)) <= 1.0); }
        }
        else
        {
            // 10x the beta = 1 break rotation: no break, and the bond still
            // carries the full moment Ms = kn_b I theta
            stepsToBreak(world, 10*kOne);
            CHECK(world.breaks().empty());
            const models::Bond& b = world.bonds().front();
            const double I = 0.25*pi*R*R*R*R;
            const double theta = 2*omega*world.time();
            CHECK(norm(b.ms) == Approx(knb*I*theta).epsilon(1e-9));
            // Exactly the force term: the moment term is multiplied by 0
            CHECK(models::bondTensileStress(b, 0.0) == -b.fn*b.invArea);
            CHECK(models::bondShearStress(b, 0.0) == norm(b.fs)*b.invArea);
            CHECK(models::bondTensileStress(b, 1.0) > 5*sigmaC);
        }
    }
}


TEST_CASE("bond strength: friction-angle shear strength, pressed and sheared "
          "pair breaks on time", "[physics][bondStrength]")
{
    // B moves at (-un, ut, 0): Fn = kn_b A un t (compression),
    // |Fs| = ks_b A ut t, so tau = ks_b ut t, tau_c = c + kn_b un t tan(phi):
    // shear break at t = c/(ks_b ut - kn_b un tan(phi)). phi = 0 breaks
    // earlier. The normal turns by a = ut t/2R (5e-5 at the break), which
    // lowers the closing speed by ut a and Fn by < 0.01 %: +-1 step.
    const double un = 2e-4, ut = 1e-3, c = 2e4;
    const double knb = Eb/(2*R), ksb = knb/2.0;
    std::uint64_t kZero = 0;
    for (const double phiDeg : {0.0, 30.0})
    {
        BondParameters bp = pairBond(1e12, c);
        bp.frictionAngle = phiDeg*pi/180;
        World world = drivenPair(bp, {-un, ut, 0}, {0, 0, 0}, {0, 0, 0});
        const double dt = world.timeStep();
        const double tanPhi = std::tan(bp.frictionAngle);
        const double tBreak = c/(ksb*ut - knb*un*tanPhi);
        const auto kBreak = std::uint64_t(std::ceil(tBreak/dt - 1e-9));
        const std::uint64_t k = stepsToBreak(world, 3*kBreak);
        std::printf("pressed shear, phi %.0f: kBreak = %llu, measured %llu\n",
            phiDeg, (unsigned long long)kBreak, (unsigned long long)k);
        REQUIRE(world.breaks().size() == 1);
        CHECK(world.breaks().front().mode == models::BreakMode::shear);
        CHECK(std::abs(double(k) - double(kBreak)) <= 1.0);
        if (phiDeg == 0.0) { kZero = k; }
        // kn_b un tan(30) = 0.231 ks_b ut: 1/(1 - 0.231) = 1.30x the time;
        // +-1 step in 800 on each: 2.5e-3
        else
        {
            const double ratio = 1/(1 - knb*un*tanPhi/(ksb*ut));
            CHECK(double(k)/double(kZero) == Approx(ratio).epsilon(2.5e-3));
        }
    }
}


TEST_CASE("bond strength: same seed, same strengths; bad parameters refused",
          "[unit][bondStrength]")
{
    BondParameters bp = pairBond(5e6, 5e6);
    bp.tensileStrengthStd = 1e6;
    bp.cohesionStd = 2e6;
    bp.strengthDistribution = BondParameters::Distribution::weibull;
    bp.gapTolerance = 1e-9;
    const auto make = [&](std::uint64_t seed)
    {
        World w(ContactParameters{}, bp, IntegrationParameters{}, seed);
        for (int k = 0; k < 20; ++k)
        {
            w.addParticle({2*R*k, 0, 0}, R, rho);
        }
        w.bondContacts();
        std::vector<double> s;
        for (const models::Bond& b : w.bonds())
        {
            s.push_back(b.sigmaC);
            s.push_back(b.cohesion);
        }
        return s;
    };
    const auto a = make(5), b = make(5), c = make(6);
    REQUIRE(a.size() == 38);
    CHECK(a == b);
    CHECK(a != c);

    BondParameters bad = bp;
    bad.momentFactor = 1.5;
    CHECK_THROWS_AS(World(ContactParameters{}, bad, IntegrationParameters{}),
        std::invalid_argument);
    bad = bp;
    bad.momentFactor = -0.1;
    CHECK_THROWS_AS(World(ContactParameters{}, bad, IntegrationParameters{}),
        std::invalid_argument);
    bad = bp;
    bad.tensileStrengthStd = -1;
    CHECK_THROWS_AS(World(ContactParameters{}, bad, IntegrationParameters{}),
        std::invalid_argument);
    bad = bp;
    bad.strengthGroups = 0;
    CHECK_THROWS_AS(World(ContactParameters{}, bad, IntegrationParameters{}),
        std::invalid_argument);
}


TEST_CASE("bond strength drawn by ids: the distributions' moments, the same"
          " strength for the same pair of ids whatever the particles' order,"
          " the world's generator untouched",
          "[unit][bondStrength]")
{
    // A chain of 4001 touching particles, laid along +x and along -x (the
    // Morton re-sort then stores the pairs in opposite orders), by ids and,
    // to show the test can tell, in sequence
    const int n = 4001;
    for (const auto dist : {BondParameters::Distribution::normal,
                            BondParameters::Distribution::weibull})
    {
        BondParameters bp = pairBond(5e6, 8e6);
        bp.tensileStrengthStd = 1e6;
        bp.cohesionStd = 2e6;
        bp.strengthDistribution = dist;
        bp.gapTolerance = 1e-9;
        const auto make = [&](double direction, World::BondDraw draw)
        {
            World w(ContactParameters{}, bp, IntegrationParameters{}, 11);
            for (int k = 0; k < n; ++k)
            {
                w.addParticle({direction*2*R*k, 0, 0}, R, rho);
            }
            w.initialise();
            const auto rng = w.random().state();
            REQUIRE(w.bondContacts(draw) == std::size_t(n - 1));
            if (draw == World::BondDraw::byIds)
            {
                CHECK(w.random().state() == rng);
            }
            // sigma_c and c of the bond (k, k + 1), by k
            std::vector<double> sc(n - 1), c(n - 1);
            const Particles& P = w.particles();
            for (const models::Bond& b : w.bonds())
            {
                const auto k = std::size_t(std::min(P.id[b.i], P.id[b.j]));
                sc[k] = b.sigmaC;
                c[k] = b.cohesion;
            }
            return std::make_pair(sc, c);
        };
        const auto forward = make(+1.0, World::BondDraw::byIds);
        const auto backward = make(-1.0, World::BondDraw::byIds);
        CHECK(forward == backward);
        const auto fs = make(+1.0, World::BondDraw::sequence);
        const auto bs = make(-1.0, World::BondDraw::sequence);
        CHECK(fs != bs);
        CHECK(forward != fs);

        // 4000 draws: the mean within 4 standard errors (cov/sqrt(n): 0.3 %
        // and 0.4 %), the cov within 0.015 (its standard error about
        // cov/sqrt(2 n) = 0.0022 and 0.0028 with the Weibull's heavier
        // tail)
        const Moments ms = moments(forward.first), mc = moments(forward.second);
        std::printf("bond strength by ids (%s): sigma_c mean %.5g cov %.4f,"
            " c mean %.5g cov %.4f\n",
            dist == BondParameters::Distribution::normal ? "normal" : "Weibull",
            ms.mean, ms.cov, mc.mean, mc.cov);
        CHECK(ms.mean == Approx(5e6).epsilon(4*0.2/std::sqrt(4000.0)));
        CHECK(mc.mean == Approx(8e6).epsilon(4*0.25/std::sqrt(4000.0)));
        CHECK(ms.cov == Approx(0.2).margin(0.015));
        CHECK(mc.cov == Approx(0.25).margin(0.015));
    }
}
