// Parallel bond (Potyondy & Cundall 2004; paper Eq 6-9) against closed forms.
#include "dem/World.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

using namespace dem;

namespace
{
constexpr double pi = 3.14159265358979323846;
constexpr double R = 1e-3, rho = 2600, Eb = 1e9;

// A touching pair along x, both particles kinematically driven
World bondedPair(double sigmaC, double tauC, const Vec3& v1, const Vec3& w1)
{
    ContactParameters cp;
    cp.modulus = 1e9;
    BondParameters bp;
    bp.modulus = Eb;
    bp.stiffnessRatio = 2.0;
    bp.tensileStrength = sigmaC;
    bp.cohesion = tauC;
    IntegrationParameters ip;
    ip.timeStep = 1e-7;
    ip.damping = 0.0;
    World world(cp, bp, ip);
    world.addParticle({0, 0, 0}, R, rho, {0, 0, 0}, Fixity::fixAll);
    const std::int32_t j =
        world.addParticle({2*R, 0, 0}, R, rho, v1, Fixity::fixAll);
    world.setSpin(j, w1);
    world.bondContacts();
    return world;
}

const models::Bond& theBond(const World& w) { return w.bonds().front(); }
}

TEST_CASE("bonded pair in tension: F = kn_b A elongation, breaks on time",
          "[physics][bond]")
{
    const double u = 1e-3;                // pulling speed [m/s]
    const double sigmaC = 2e6;
    World world = bondedPair(sigmaC, 1e12, {u, 0, 0}, {0, 0, 0});
    REQUIRE(world.nBonds() == 1);
    const double knb = Eb/(2*R);          // Eq 6, R~ = R
    const double A = pi*R*R;
    const double dt = world.timeStep();
    // Break at the first step whose elongation gives sigma >= sigma_c
    const auto kBreak = std::uint64_t(std::ceil(sigmaC/(knb*u*dt) - 1e-9));

    std::uint64_t k = 0;
    double maxErr = 0.0;
    while (world.breaks().empty() && k < 2*kBreak)
    {
        world.step();
        ++k;
        if (world.nBonds() == 1)
        {
            const Particles& P = world.particles();
            const std::int32_t j = world.indexOf(1);
            const double elong = norm(P.x[j] - P.x[world.indexOf(0)]) - 2*R;
            const double F = -P.f[j].x;    // bond pulls particle 1 back
            maxErr = std::max(maxErr, std::abs(F/(knb*A*elong) - 1));
        }
    }
    std::printf("tension: kBreak=%llu measured=%llu maxRelErr(F)=%.3g\n",
        (unsigned long long)kBreak, (unsigned long long)k, maxErr);
    CHECK(maxErr < 1e-9);                  // exact up to round-off
    REQUIRE(world.breaks().size() == 1);
    CHECK(k == kBreak);
    const BreakEvent& ev = world.breaks().front();
    CHECK(ev.mode == models::BreakMode::tension);
    CHECK(ev.idA == 0);
    CHECK(ev.idB == 1);
    CHECK(ev.normal.x == Approx(1.0));
    CHECK(ev.centre.x == Approx(R + 0.5*u*kBreak*dt).epsilon(1e-9));
    CHECK(world.nBonds() == 0);
    // Load released: the pair is apart, no contact force remains
    world.step();
    CHECK(norm(world.particles().f[world.indexOf(1)]) == 0.0);
}

TEST_CASE("bonded pair in shear: F = ks_b A us, shear break on time",
          "[physics][bond]")
{
    const double u = 1e-3;
    const double tauC = 1e5;              // breaks at us = 2e-5 R
    World world = bondedPair(1e12, tauC, {0, u, 0}, {0, 0, 0});
    const double ksb = Eb/(2*R)/2.0;
    const double A = pi*R*R;
    const double dt = world.timeStep();
    const auto kBreak = std::uint64_t(std::ceil(tauC/(ksb*u*dt) - 1e-9));
    std::uint64_t k = 0;
    double maxErr = 0.0;
    while (world.breaks().empty() && k < 2*kBreak)
    {
        world.step();
        ++k;
        if (world.nBonds() == 1)
        {
            const double us = u*world.time();
            maxErr = std::max
            (
                maxErr, std::abs(norm(theBond(world).fs)/(ksb*A*us) - 1)
            );
        }
    }
    std::printf("shear: kBreak=%llu measured=%llu maxRelErr(Fs)=%.3g\n",
        (unsigned long long)kBreak, (unsigned long long)k, maxErr);
    // The normal turns by us/2R: |Fs| differs from ks_b A us by O((us/2R)^2)
    CHECK(maxErr < 1e-6);
    REQUIRE(world.breaks().size() == 1);
    CHECK(world.breaks().front().mode == models::BreakMode::shear);
    CHECK(std::abs(double(k) - double(kBreak)) <= 1.0);
}

TEST_CASE("bonded pair in twisting: Mn = ks_b J theta, shear break on time",
          "[physics][bond]")
{
    const double omega = 1.0;             // [rad/s] about the bond axis
    const double tauC = 1e6;
    World world = bondedPair(1e12, tauC, {0, 0, 0}, {omega, 0, 0});
    const double ksb = Eb/(2*R)/2.0;
    const double J = 0.5*pi*R*R*R*R;
    const double dt = world.timeStep();
    // tau = |Mn| Rb/J = ks_b Rb theta
    const auto kBreak = std::uint64_t(std::ceil(tauC/(ksb*R*omega*dt) - 1e-9));
    std::uint64_t k = 0;
    double maxErr = 0.0;
    while (world.breaks().empty() && k < 2*kBreak)
    {
        world.step();
        ++k;
        if (world.nBonds() == 1)
        {
            const double theta = omega*world.time();
            maxErr = std::max
            (
                maxErr, std::abs(-theBond(world).mn/(ksb*J*theta) - 1)
            );
        }
    }
    std::printf("twist: kBreak=%llu measured=%llu maxRelErr(Mn)=%.3g\n",
        (unsigned long long)kBreak, (unsigned long long)k, maxErr);
    CHECK(maxErr < 1e-9);
    REQUIRE(world.breaks().size() == 1);
    CHECK(world.breaks().front().mode == models::BreakMode::shear);
    CHECK(std::abs(double(k) - double(kBreak)) <= 1.0);
}

TEST_CASE("bonded cantilever: tip deflection against Euler-Bernoulli",
          "[physics][bond]")
{
    // N bonds of length L = 2R (plus a tiny gap so no contact acts). A bond
    // resists bending with M = kn_b I theta, i.e. EI_eff = kn_b I L. Under a
    // tip load P: delta_EB = P (N L)^3 / (3 EI_eff). The discrete chain adds
    // -1/(4N^2) (bonds at mid-span of each link) and shear N P/(ks_b A):
    // both below 0.1 % for N = 20.
    const int N = 20;
    const double gap = 1e-9;
    const double L = 2*R + gap;
    const double P = 1e-3;

    ContactParameters cp;
    cp.modulus = 1e9;
    BondParameters bp;
    bp.modulus = Eb;
    bp.stiffnessRatio = 1.0;
    bp.tensileStrength = 1e12;
    bp.cohesion = 1e12;
    bp.gapTolerance = 2*gap;
    IntegrationParameters ip;
    ip.damping = 0.7;
    World world(cp, bp, ip);
    for (int k = 0; k <= N; ++k)
    {
        world.addParticle({k*L, 0, 0}, R, rho, {0, 0, 0},
                          k == 0 ? Fixity::fixAll : Fixity::free);
    }
    REQUIRE(world.bondContacts() == std::size_t(N));
    world.setFluidLoad(world.indexOf(N), {0, 0, -P}, {0, 0, 0});

    const double knb = Eb/(2*R + 0.0);
    const double A = pi*R*R, I = 0.25*pi*R*R*R*R;
    const double EI = knb*I*L;
    const double deltaEB = P*std::pow(N*L, 3)/(3*EI);
    const double sumSq = std::pow(double(N), 3)/3.0 - N/12.0;
    const double deltaChain = P*L*L*sumSq/(knb*I) + N*P/(knb*A);

    double prev = 0.0, delta = 0.0;
    for (int block = 0; block < 200; ++block)
    {
        world.run(5000);
        delta = -world.particles().x[world.indexOf(N)].z;
        if (block > 4 && std::abs(delta - prev) < 1e-7*delta)
        {
            break;
        }
        prev = delta;
    }
    std::printf
    (
        "cantilever: delta=%.9g EB=%.9g (rel err %.3g) chain=%.9g (%.3g)\n",
        delta, deltaEB, delta/deltaEB - 1, deltaChain, delta/deltaChain - 1
    );
    CHECK(delta == Approx(deltaEB).epsilon(2e-3));
    // The exact discrete answer, to the small-rotation geometry (delta/NL ~ 1e-3)
    CHECK(delta == Approx(deltaChain).epsilon(5e-4));
}


TEST_CASE("objective rotation: the series factor keeps |s| as the square "
          "root did, and the squared failure check is Eq 8 and 9",
          "[unit][bond]")
{
    // The vector lies in the old contact plane; the plane turns by delta
    // about an axis in it and spins by spinDt about n. The exact answer, in
    // long double: project, turn, rescale to |s|. Each of the two doubles'
    // roundings is an ulp or two of |s| (2.2e-16): allow 8e-16, over the
    // series' truncation (below 1e-18 up to turns of 1e-3, where x = 1e-6).
    std::uint64_t state = 12345;
    auto uniform = [&state]()
    {
        state = state*6364136223846793005ULL + 1442695040888963407ULL;
        return double(state >> 11)*(1.0/9007199254740992.0);
    };
    double worst = 0.0, worstLength = 0.0;
    for (const double delta : {0.0, 1e-9, 1e-7, 1e-5, 1e-3, 0.1})
    {
        for (const double spinDt : {0.0, 1e-9, 1e-6, 1e-3, 0.1})
        {
            for (int trial = 0; trial < 200; ++trial)
            {
                const double a = 2*pi*uniform(), b = pi*(uniform() - 0.5);
                const Vec3 n0{std::cos(b)*std::cos(a), std::cos(b)*std::sin(a),
                              std::sin(b)};
                // An in-plane vector and a turn about another in-plane axis
                Vec3 e1 = cross(n0, Vec3{0.3, -0.7, 0.2});
                e1 *= 1.0/norm(e1);
                const Vec3 e2 = cross(n0, e1);
                const double c = 2*pi*uniform(), mag = 1e3*uniform() + 1e-3;
                const Vec3 s0 = mag*(std::cos(c)*e1 + std::sin(c)*e2);
                Vec3 n = std::cos(delta)*n0 + std::sin(delta)*e2;
                n *= 1.0/norm(n);

                Vec3 s = s0;
                models::rotateWithContactPlane(s, n, spinDt);

                long double p[3], s2 = 0, sn = 0, pn = 0;
                const double sv[3] = {s0.x, s0.y, s0.z};
                const double nv[3] = {n.x, n.y, n.z};
                for (int k = 0; k < 3; ++k)
                {
                    s2 += (long double)sv[k]*sv[k];
                    sn += (long double)sv[k]*nv[k];
                }
                for (int k = 0; k < 3; ++k) { p[k] = sv[k] - sn*nv[k]; }
                const long double q[3] =
                {
                    p[0] + spinDt*(nv[1]*p[2] - nv[2]*p[1]),
                    p[1] + spinDt*(nv[2]*p[0] - nv[0]*p[2]),
                    p[2] + spinDt*(nv[0]*p[1] - nv[1]*p[0])
                };
                for (int k = 0; k < 3; ++k) { pn += q[k]*q[k]; }
                const long double f = std::sqrt(s2/pn);
                const double out[3] = {s.x, s.y, s.z};
                for (int k = 0; k < 3; ++k)
                {
                    worst = std::max
                    (
                        worst,
                        double(std::abs(out[k] - f*q[k])/std::sqrt(s2))
                    );
                }
                worstLength = std::max
                (
                    worstLength, std::abs(norm(s)/norm(s0) - 1.0)
                );
            }
        }
    }
    std::printf("rotation: worst component %.3g, worst length %.3g of |s|\n",
        worst, worstLength);
    CHECK(worst < 8e-16);
    CHECK(worstLength < 8e-16);

    // The failure check against Eq 8 and 9 written out, on bond states
    // about their strengths: the same decision and mode wherever the
    // stress is not within 1e-12 of the strength (the two orders of the
    // arithmetic round differently only there)
    int compared = 0, tensions = 0, shears = 0;
    for (int trial = 0; trial < 20000; ++trial)
    {
        models::Bond b{};
        models::initialiseBond(b, 1e-3, 0.5e-3 + 1e-3*uniform(), 1.0, 1e10,
                               2.0);
        b.sigmaC = 1e7*uniform();
        b.cohesion = 2e7*uniform();
        b.tanPhi = uniform();
        const double beta = trial % 3 == 0 ? 0.0 : uniform();
        const double scale = 1e7/b.invArea;
        b.fn = scale*(2*uniform() - 1);
        b.fs = scale*Vec3{uniform() - 0.5, 0.0, uniform() - 0.5};
        b.ms = (scale*1e-3)*Vec3{uniform() - 0.5, 0.0, uniform() - 0.5};
        b.mn = scale*1e-3*(uniform() - 0.5);
        models::ContactKinematics k{};
        k.n = {0, 1, 0};
        // No motion: the check sees the state as set
        const double sigma = models::bondTensileStress(b, beta);
        const double tau = models::bondShearStress(b, beta);
        const double tauC = b.cohesion + b.fn*b.invArea*b.tanPhi;
        if
        (
            std::abs(sigma - b.sigmaC) < 1e-12*std::abs(b.sigmaC)
         || std::abs(tau - tauC) < 1e-12*std::abs(tauC)
        )
        {
            continue;
        }
        models::BreakMode mode;
        const bool broke = models::updateBond(b, k, {0, 0, 0}, 0.0, beta, mode);
        const bool tension = sigma >= b.sigmaC;
        const bool shear = !tension && tau >= tauC;
        ++compared;
        REQUIRE(broke == (tension || shear));
        if (broke)
        {
            REQUIRE((mode == models::BreakMode::tension) == tension);
            tensions += tension;
            shears += shear;
        }
    }
    std::printf("failure check: %d states, %d tension, %d shear\n",
        compared, tensions, shears);
    CHECK(compared > 19000);
    CHECK(tensions > 2000);
    CHECK(shears > 1000);
}
