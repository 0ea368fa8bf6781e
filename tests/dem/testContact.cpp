// Linear contact model against analytic solutions.
#include "dem/World.hpp"

#include <catch2/catch.hpp>

#include <cfenv>
#include <cmath>
#include <cstdio>

using namespace dem;

namespace
{
constexpr double pi = 3.14159265358979323846;
}

TEST_CASE("two-sphere normal collision: duration, restitution, energy",
          "[physics][contact]")
{
    // Equal spheres, head-on, no damping. Linear spring: half a period of
    // the reduced-mass oscillator, T = pi sqrt(m_eff/kn), e = 1.
    const double R = 1e-3, rho = 2600, Ec = 1e8, u = 0.1;
    const double m = 4.0/3.0*pi*R*R*R*rho;
    const double kn = 2.0*R*Ec;                 // Eq 2-3, R~ = R
    const double T = pi*std::sqrt(0.5*m/kn);

    for (const int perContact : {100, 200})
    {
        ContactParameters cp;
        cp.modulus = Ec;
        cp.friction = 0.5;
        IntegrationParameters ip;
        ip.damping = 0.0;
        ip.timeStep = T/perContact;
        World world(cp, BondParameters{}, ip);
        world.addParticle({0, 0, 0}, R, rho, {u, 0, 0});
        world.addParticle({2*R + 10*u*ip.timeStep, 0, 0}, R, rho, {-u, 0, 0});

        const double E0 = world.kineticEnergy();
        int inContact = 0;
        double maxDrift = 0.0;
        for (int s = 0; s < 3*perContact; ++s)
        {
            world.step();
            const Particles& P = world.particles();
            const double gap = norm(P.x[1] - P.x[0]) - 2*R;
            if (gap < 0)
            {
                ++inContact;
                // Energy at integer time: mean of the half-step velocities
                // is not available, so bound the leapfrog's O((w dt)^2)
                // shadow-energy oscillation with the half-step kinetic energy
                const double E = world.kineticEnergy() + 0.5*kn*gap*gap;
                maxDrift = std::max(maxDrift, std::abs(E/E0 - 1));
            }
        }
        const Particles& P = world.particles();
        const double e = (P.v[1].x - P.v[0].x)/(2*u);
        const double Tm = inContact*ip.timeStep;
        const double E1 = world.kineticEnergy();
        std::printf
        (
            "collision dt=T/%d: T=%.9g Tm=%.9g (err %.3g dt) e=%.12g "
            "E1/E0-1=%.3g maxDrift=%.3g\n",
            perContact, T, Tm, (Tm - T)/ip.timeStep, e, E1/E0 - 1, maxDrift
        );
        // Entry and exit each fall inside one step: |Tm - T| <= dt
        CHECK(std::abs(Tm - T) <= 1.0*ip.timeStep);
        // Symplectic integrator; the only loss is the force kink at entry
        // and exit, O((w dt)^2) = O((pi/N)^2)
        CHECK(std::abs(e - 1.0) < 2.0*std::pow(pi/perContact, 2));
        CHECK(std::abs(E1/E0 - 1.0) < 4.0*std::pow(pi/perContact, 2));
        // Half-step kinetic energy is off by O(w dt) inside the contact
        CHECK(maxDrift < 2.0*pi/perContact);
    }
}

TEST_CASE("sphere sliding on a wall decelerates at mu g", "[physics][contact]")
{
    // Sphere resting on a horizontal wall (equilibrium overlap m g/kn),
    // launched at v0 without spin. While it slips: dv/dt = -mu g and
    // dw/dt = 5 mu g/(2 R); slip ends at v = 5/7 v0, t = 2 v0/(7 mu g).
    const double R = 1e-3, rho = 2600, Ec = 1e8, mu = 0.3, g = 9.81, v0 = 1.0;
    const double m = 4.0/3.0*pi*R*R*R*rho;
    const double kn = 2.0*R*Ec;

    ContactParameters cp;
    cp.modulus = Ec;
    cp.stiffnessRatio = 2.5;
    IntegrationParameters ip;
    ip.damping = 0.0;
    ip.timeStep = 1e-6;
    ip.gravity = {0, 0, -g};
    World world(cp, BondParameters{}, ip);
    world.addParticle({0, 0, R - m*g/kn}, R, rho, {v0, 0, 0});
    Wall floor;
    floor.point = {0, 0, 0};
    floor.normal = {0, 0, 1};
    floor.friction = mu;
    world.addWall(floor);

    const double tSlip = 2.0*v0/(7.0*mu*g);
    const auto n1 = std::uint64_t(0.1*tSlip/ip.timeStep);
    const auto n2 = std::uint64_t(0.9*tSlip/ip.timeStep);
    world.run(n1);
    const double v1 = world.particles().v[0].x, t1 = world.time();
    world.run(n2 - n1);
    const double v2 = world.particles().v[0].x, t2 = world.time();
    const double a = (v2 - v1)/(t2 - t1);
    world.run(std::uint64_t(0.5*tSlip/ip.timeStep));
    const double vRoll = world.particles().v[0].x;
    const double wRoll = world.particles().w[0].y;
    std::printf
    (
        "sliding: a=%.10g (mu g=%.10g, rel err %.3g) vRoll=%.8g (5/7=%.8g) "
        "w R=%.8g\n", a, -mu*g, a/(-mu*g) - 1, vRoll, 5.0/7.0, wRoll*R
    );
    // During slip the friction force is exactly mu m g: only round-off and
    // the O(g dt) spring transient before t1 remain
    CHECK(a == Approx(-mu*g).epsilon(1e-6));
    // Rolling: the elastic shear spring oscillates about the rolling state
    // with amplitude ~ mu g/(omega_s) relative, well under 0.5 %
    CHECK(vRoll == Approx(5.0/7.0*v0).epsilon(5e-3));
    CHECK(wRoll*R == Approx(vRoll).epsilon(5e-3));
}

TEST_CASE("series stiffness (Eq 4, 5): collision duration uses kA kB/(kA+kB)",
          "[physics][contact]")
{
    const double R = 1e-3, rho = 2600, u = 0.1;
    const double kA = 1e5, kB = 4e5;
    const double kn = kA*kB/(kA + kB);
    const double m = 4.0/3.0*pi*R*R*R*rho;
    const double T = pi*std::sqrt(0.5*m/kn);
    ContactParameters cp;
    cp.stiffness = ContactParameters::Stiffness::series;
    IntegrationParameters ip;
    ip.damping = 0.0;
    ip.timeStep = T/200;
    World world(cp, BondParameters{}, ip);
    const auto a = world.addParticle({0, 0, 0}, R, rho, {u, 0, 0});
    const auto b = world.addParticle({2*R + 5*u*ip.timeStep, 0, 0}, R, rho,
                                     {-u, 0, 0});
    world.setParticleStiffness(a, kA, kA);
    world.setParticleStiffness(b, kB, kB);
    int inContact = 0;
    double maxOverlap = 0.0;
    for (int s = 0; s < 600; ++s)
    {
        world.step();
        const Particles& P = world.particles();
        const double gap = norm(P.x[1] - P.x[0]) - 2*R;
        if (gap < 0)
        {
            ++inContact;
            maxOverlap = std::max(maxOverlap, -gap);
        }
    }
    const double Tm = inContact*ip.timeStep;
    // Peak overlap of the reduced-mass oscillator: u_rel sqrt(m_eff/kn)
    const double peak = 2*u*std::sqrt(0.5*m/kn);
    std::printf("series: T=%.9g Tm=%.9g peak=%.9g measured=%.9g\n",
        T, Tm, peak, maxOverlap);
    CHECK(std::abs(Tm - T) <= ip.timeStep);
    // Sampled once per step: the peak is missed by at most (w dt)^2/8
    CHECK(maxOverlap == Approx(peak).epsilon(1e-3));
}


TEST_CASE("rolling resistance: Mr = kr theta up to mu_r Rbar Fn, then holds",
          "[physics][contact][rolling]")
{
    // Two equal spheres overlapping by delta, held in place, spun oppositely
    // about y at omega: the contact points move together (no shear) and the
    // relative bending rotation is 2 omega t. Expected (rrlinear):
    // Rbar = R/2, kr = ks Rbar^2, Mr = -kr 2 omega t y until |Mr| reaches
    // mu_r Rbar Fn, Fn = kn delta; the moment on B is Mr (F is along n).
    const double R = 1e-3, rho = 2600, Ec = 1e9, ratio = 2.5;
    const double delta = 1e-6, omega = 10.0, muR = 0.1;
    const double kn = 2*R*Ec, ks = kn/ratio;
    const double rBar = 0.5*R, kr = ks*rBar*rBar;
    const double mMax = muR*rBar*kn*delta;
    for (const double mu : {muR, 0.0})
    {
        ContactParameters cp;
        cp.modulus = Ec;
        cp.stiffnessRatio = ratio;
        cp.rollingFriction = mu;
        IntegrationParameters ip;
        ip.damping = 0.0;
        ip.timeStep = 1e-7;
        World world(cp, BondParameters{}, ip);
        const std::int32_t a = world.addParticle
        (
            {0, 0, 0}, R, rho, {0, 0, 0}, Fixity::fixAll
        );
        const std::int32_t b = world.addParticle
        (
            {2*R - delta, 0, 0}, R, rho, {0, 0, 0}, Fixity::fixAll
        );
        world.setSpin(a, {0, -omega, 0});
        world.setSpin(b, {0, omega, 0});
        const double dt = ip.timeStep;
        // Slip begins at theta_s = mMax/kr
        const auto kSlip = std::uint64_t(mMax/(kr*2*omega*dt));
        double maxErr = 0.0;
        for (std::uint64_t k = 1; k <= 2*kSlip; ++k)
        {
            world.step();
            const std::int32_t j = world.indexOf(1);
            const Vec3 M = world.particles().m[j];
            if (mu == 0.0)
            {
                maxErr = std::max(maxErr, norm(M));
                continue;
            }
            const double expected = std::min(kr*2*omega*double(k)*dt, mMax);
            maxErr = std::max(maxErr, std::abs(-M.y/expected - 1));
            CHECK(std::abs(M.x) + std::abs(M.z) < 1e-12*mMax);
        }
        std::printf("rolling mu_r %.1f: kSlip %llu, max error %.3g\n",
            mu, (unsigned long long)kSlip, maxErr);
        if (mu > 0.0)
        {
            // Exact accumulation of the linear spring; the cap is exact
            CHECK(maxErr < 1e-9);
            REQUIRE(world.rollingMoments().size() == world.pairs().size());
            CHECK(norm(world.rollingMoments().front()) == Approx(mMax).epsilon(1e-12));
        }
        else
        {
            CHECK(maxErr == 0.0);   // mu_r = 0: free rolling, as before
        }
    }
}


TEST_CASE("copies of a pair anywhere in the pair list end alike: each has "
          "its own distance and history", "[unit][contact]")
{
    // 150 separate pairs in 5 configurations (touching, overlapping or
    // bonded, moving and spinning), pair k in configuration k % 5, 10 mm
    // from the next, so that copies of a configuration sit all along the
    // pair list (and across any blocking of it a pair loop may do); a
    // pair given another's distance, shear history or bond would end
    // apart from the other copies of its configuration. Copies differ
    // only by where they are (the round-off of the positions, ~1e-16 m at
    // 1.5 m from the origin): measured after 300 steps within 4e-14 m of
    // each other; the bound is 1e-11 m, against a relative motion of
    // 2e-5-2e-4 m over the run (a loop that gave each pair the next one's
    // distance ends 1e-4 m apart)
    const double R = 1e-3, rho = 2600;
    ContactParameters cp;
    cp.modulus = 1e8;
    cp.stiffnessRatio = 2.5;
    cp.friction = 0.3;
    BondParameters bp;
    bp.modulus = 1e8;
    bp.stiffnessRatio = 2.5;
    bp.tensileStrength = 1e9;
    bp.cohesion = 1e9;
    bp.gapTolerance = 0.02e-3;
    IntegrationParameters ip;
    ip.damping = 0.0;
    ip.timeStep = 2e-7;
    const int nPairs = 150, nConfigurations = 5;
    const auto addPair = [&](World& w, int k)
    {
        // Separations from 0.01 mm apart to 0.03 mm overlap
        const int m = k % nConfigurations;
        const double s = 2*R + 0.01e-3 - 0.01e-3*m;
        const Vec3 c{0.01*k, 0, 0};
        const double u = 0.05*m - 0.1;
        const Vec3 axis{std::cos(0.7*m), std::sin(0.7*m), 0.2};
        w.addParticle(c, R, rho, {0, 0, 0});
        const std::int32_t b = w.addParticle
        (
            c + s*(1.0/norm(axis))*axis, R, rho, u*Vec3{1, -0.5, 0.25}
        );
        w.setSpin(b, {20.0*m, -10.0*m, 5.0});
    };
    for (const bool bond : {false, true})
    {
        World w(cp, bp, ip);
        for (int k = 0; k < nPairs; ++k)
        {
            addPair(w, k);
        }
        if (bond)
        {
            w.bondContacts();
        }
        for (int s = 0; s < 300; ++s)
        {
            w.step();
        }
        // Each pair's B relative to A, and both spins, by id (2k, 2k + 1)
        const Particles& P = w.particles();
        std::vector<std::size_t> at(P.size());
        for (std::size_t i = 0; i < P.size(); ++i)
        {
            at[P.id[i]] = i;
        }
        double dMax = 0.0, wMax = 0.0, motion = 0.0;
        for (int k = nConfigurations; k < nPairs; ++k)
        {
            const int k0 = k % nConfigurations;
            const std::size_t a = at[2*k], b = at[2*k + 1];
            const std::size_t a0 = at[2*k0], b0 = at[2*k0 + 1];
            const Vec3 d = P.x[b] - P.x[a], d0 = P.x[b0] - P.x[a0];
            dMax = std::max(dMax, norm(d - d0));
            wMax = std::max
            (
                wMax, std::max(norm(P.w[a] - P.w[a0]), norm(P.w[b] - P.w[b0]))
            );
            motion = std::max(motion, norm(P.x[a] - Vec3{0.01*k, 0, 0}));
        }
        std::printf("pair copies (%s): %zu pairs in the list, %zu bonds;"
            " largest difference within a configuration %.3g m (motion %.3g"
            " m), spin %.3g rad/s\n", bond ? "bonded" : "contacts",
            w.pairs().size(), w.nBonds(), dMax, motion, wMax);
        REQUIRE(w.pairs().size() >= std::size_t(nPairs));
        CHECK(w.nBonds() == (bond ? std::size_t(nPairs) : 0u));
        CHECK(motion > 1e-6);
        CHECK(dMax < 1e-11);
        CHECK(wMax < 1e-6);
    }
}


TEST_CASE("coincident centres: no force between them and no floating-point "
          "trap", "[unit][contact]")
{
    // Two spheres at one point have no normal: the pair loop skips them,
    // so a run with division by zero and invalid operations trapped (as
    // OpenFOAM's FOAM_SIGFPE does) steps on; a third sphere touching them
    // is pushed as by two
    ContactParameters cp;
    cp.modulus = 1e8;
    cp.friction = 0.5;
    IntegrationParameters ip;
    ip.damping = 0.0;
    ip.timeStep = 1e-7;
    World w(cp, BondParameters{}, ip);
    const double R = 1e-3;
    w.addParticle({0, 0, 0}, R, 2600);
    w.addParticle({0, 0, 0}, R, 2600);
    w.addParticle({2*R - 1e-5, 0, 0}, R, 2600);
    const int before = fegetexcept();
    feenableexcept(FE_DIVBYZERO | FE_INVALID);
    for (int s = 0; s < 10; ++s)
    {
        w.step();
    }
    fedisableexcept(FE_ALL_EXCEPT);
    feenableexcept(before);
    const Particles& P = w.particles();
    double fx[3] = {0, 0, 0};
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        fx[P.id[i]] = P.f[i].x;
    }
    // Each of the pair at the origin feels the third sphere alone
    CHECK(fx[0] < 0.0);
    CHECK(fx[0] == fx[1]);
    CHECK(fx[2] == Approx(-2.0*fx[0]).epsilon(1e-12));
}
