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
