// The flat-joint face (dem/src/dem/models/FlatJoint.hpp): stiffness against
// the element sums, progressive bending failure against a hand calculation,
// friction and interlock of a broken face.
#include "dem/models/FlatJoint.hpp"
#include "dem/procedures/Packing.hpp"
#include "dem/World.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

using namespace dem;
using namespace dem::models;

namespace
{
constexpr double pi = 3.14159265358979323846;

//- Contact along z at rest: n = (0 0 1), no spin
ContactKinematics restingContact()
{
    ContactKinematics k;
    k.n = {0, 0, 1};
    k.gap = 0;
    k.armA = {0, 0, 0};
    k.armB = {0, 0, 0};
    k.vn = 0;
    k.vt = {0, 0, 0};
    k.spin = 0;
    return k;
}

FlatJointFace strongFace(double R)
{
    FlatJointFace f;
    f.t1 = faceAxis({0, 0, 1});
    f.radius = R;
    f.kn = 2e13;      // Eb 40 GPa over RA + RB = 2 mm [Pa/m]
    f.ks = 2e13/2.5;
    f.sigmaC = 1e30;
    f.cohesion = 1e30;
    f.tanPhi = 0;
    f.friction = 0.5;
    return f;
}

std::vector<ElementState> bondedStates(std::size_t n)
{
    return std::vector<ElementState>(n, ElementState{{0, 0, 0}, 0, 0, 1, 0});
}

//- sum_e A_e (r_e . a)^2 over a face of radius R [m^4]
double secondMoment(const std::vector<FaceElement>& e, double R, double ax, double ay)
{
    double s = 0;
    for (const FaceElement& q : e)
    {
        const double d = (q.x*ax + q.y*ay)*R;
        s += q.area*R*R*d*d;
    }
    return s;
}

const auto noBreaks = [](int, BreakMode) { FAIL("an element broke"); };
}


TEST_CASE("flat joint: the face's elements tile the disc, and bending "
          "converges to the disc's pi R^4/4", "[unit][flatjoint]")
{
    double previous = 0;
    for (const auto nr_na : {std::pair<int, int>{1, 3}, {2, 4}, {2, 8}, {4, 16}})
    {
        const auto e = faceElements(nr_na.first, nr_na.second);
        REQUIRE(e.size() == std::size_t(nr_na.first*nr_na.second));
        double area = 0, mx = 0, my = 0;
        for (const FaceElement& q : e)
        {
            area += q.area;
            mx += q.area*q.x;
            my += q.area*q.y;
        }
        // Exact sums: the sectors tile the unit disc, centroids balance
        CHECK(area == Approx(pi).epsilon(1e-14));
        CHECK(std::abs(mx) < 1e-14);
        CHECK(std::abs(my) < 1e-14);
        // Point quadrature of the second moment: below the disc's and
        // rising with refinement (measured 0.61, 0.78, 0.91, 0.98), the
        // same about every in-plane axis for Na >= 3
        const double ratio = secondMoment(e, 1, 1, 0)/(pi/4);
        std::printf("flat joint %d x %d: bending stiffness %.4f of the disc's\n",
                    nr_na.first, nr_na.second, ratio);
        CHECK(ratio < 1);
        CHECK(ratio > previous);
        CHECK(secondMoment(e, 1, 0, 1) == Approx(secondMoment(e, 1, 1, 0)).epsilon(1e-12));
        previous = ratio;
    }
    CHECK(previous > 0.97);
    CHECK_THROWS_AS(faceElements(0, 3), std::invalid_argument);
    CHECK_THROWS_AS(faceElements(1, 2), std::invalid_argument);
}


TEST_CASE("flat joint: normal, shear, bending and twisting stiffness are the "
          "element sums", "[unit][flatjoint]")
{
    const double R = 0.8e-3;
    const auto e = faceElements(2, 8);
    const int n = int(e.size());
    double A = 0, J = 0;
    for (const FaceElement& q : e)
    {
        A += q.area*R*R;
        J += q.area*R*R*(q.x*q.x + q.y*q.y)*R*R;
    }
    const double I = secondMoment(e, R, 1, 0);   // about t2 (= y here)
    const double dt = 1.0;

    // Normal: an opening of 1e-9 m gives the tension kn A dU
    {
        FlatJointFace f = strongFace(R);
        auto s = bondedStates(e.size());
        ContactKinematics k = restingContact();
        k.vn = 1e-9;
        const FaceUpdate u = updateFlatJoint(f, e.data(), s.data(), n, k, {0, 0, 0}, dt, noBreaks);
        CHECK(u.force.z == Approx(-f.kn*A*1e-9).epsilon(1e-13));
        CHECK(std::abs(u.force.x) + std::abs(u.force.y) < 1e-12*std::abs(u.force.z));
        CHECK(norm(u.moment) < 1e-12*std::abs(u.force.z)*R);
        CHECK(u.nBonded == n);
    }
    // Shear: a slip of 1e-9 m along x gives -ks A dU
    {
        FlatJointFace f = strongFace(R);
        auto s = bondedStates(e.size());
        ContactKinematics k = restingContact();
        k.vt = {1e-9, 0, 0};
        const FaceUpdate u = updateFlatJoint(f, e.data(), s.data(), n, k, {0, 0, 0}, dt, noBreaks);
        CHECK(u.force.x == Approx(-f.ks*A*1e-9).epsilon(1e-13));
        CHECK(std::abs(u.force.z) < 1e-12*std::abs(u.force.x));
    }
    // Bending about y by 1e-7 rad: M_y = -kn theta sum A x^2
    {
        FlatJointFace f = strongFace(R);
        auto s = bondedStates(e.size());
        const ContactKinematics k = restingContact();
        const Vec3 t2 = cross(k.n, f.t1);
        const FaceUpdate u = updateFlatJoint(f, e.data(), s.data(), n, k, 1e-7*t2, dt, noBreaks);
        CHECK(dot(u.moment, t2) == Approx(-f.kn*I*1e-7).epsilon(1e-12));
        CHECK(std::abs(dot(u.moment, f.t1)) < 1e-12*std::abs(dot(u.moment, t2)));
        CHECK(norm(u.force) < 1e-9*f.kn*A*1e-7*R);   // balanced: no net force
    }
    // Twisting about n by 1e-7 rad: M_n = -ks theta sum A rho^2
    {
        FlatJointFace f = strongFace(R);
        auto s = bondedStates(e.size());
        const ContactKinematics k = restingContact();
        const FaceUpdate u = updateFlatJoint(f, e.data(), s.data(), n, k, {0, 0, 1e-7}, dt, noBreaks);
        CHECK(u.moment.z == Approx(-f.ks*J*1e-7).epsilon(1e-12));
        std::printf("flat joint 2 x 8, R %.2g m: kn A %.6g N/m, kn I %.6g N m,"
                    " ks J %.6g N m\n", R, f.kn*A, f.kn*I, f.ks*J);
    }
}


TEST_CASE("flat joint: bending breaks the elements one after another at the "
          "hand-calculated rotations, and the moment follows", "[physics][flatjoint]")
{
    // Pure bending theta about t2 (no normal motion): element e opens by
    // theta d_e, d_e = (t2 x r_e).n, and breaks in tension when
    // kn theta d_e >= sigma_c, i.e. at theta_e = sigma_c/(kn d_e): the
    // outer ring first. After that it carries nothing while open; the
    // compressed side keeps its stiffness. Hand calculation:
    //   M(theta) = -theta kn sum_{e bonded or d_e < 0} A_e d_e^2
    const double R = 1e-3;
    const auto e = faceElements(2, 8);
    const int n = int(e.size());
    FlatJointFace f = strongFace(R);
    f.sigmaC = 5e6;
    auto s = bondedStates(e.size());
    const ContactKinematics k = restingContact();
    const Vec3 t2 = cross(k.n, f.t1);

    std::vector<double> d(n), Ae(n), thetaBreak(n, 1e30);
    for (int q = 0; q < n; ++q)
    {
        const Vec3 r = (e[q].x*R)*f.t1 + (e[q].y*R)*t2;
        d[q] = dot(cross(t2, r), k.n);
        Ae[q] = e[q].area*R*R;
        if (d[q] > 0)
        {
            thetaBreak[q] = f.sigmaC/(f.kn*d[q]);
        }
    }
    double thetaFirst = 1e30, thetaLast = 0;
    for (int q = 0; q < n; ++q)
    {
        if (d[q] > 0)
        {
            thetaFirst = std::min(thetaFirst, thetaBreak[q]);
            thetaLast = std::max(thetaLast, thetaBreak[q]);
        }
    }
    // rad per update, not a divisor of the first break rotation
    const double step = thetaFirst/200.5;
    const int nSteps = int(1.2*thetaLast/step);
    std::vector<double> seenAt(n, -1);
    int worst = 0;
    double maxMomentError = 0;
    for (int m = 1; m <= nSteps; ++m)
    {
        const double theta = m*step;
        const FaceUpdate u = updateFlatJoint
        (
            f, e.data(), s.data(), n, k, step*t2, 1.0,
            [&](int q, BreakMode mode)
            {
                CHECK(mode == BreakMode::tension);
                seenAt[q] = theta;
            }
        );
        double expected = 0;
        for (int q = 0; q < n; ++q)
        {
            const bool broken = d[q] > 0 && theta >= thetaBreak[q]*(1 - 1e-12);
            if (!broken || d[q] < 0)
            {
                expected -= theta*f.kn*Ae[q]*d[q]*d[q];
            }
        }
        const double M = dot(u.moment, t2);
        maxMomentError =
            std::max(maxMomentError, std::abs(M - expected)/std::abs(expected));
        worst = std::max(worst, n - u.nBonded);
    }
    // Every element on the tension side broke within one increment after
    // its hand-calculated rotation, none on the compression side
    int nTensionSide = 0;
    for (int q = 0; q < n; ++q)
    {
        if (d[q] > 0)
        {
            ++nTensionSide;
            REQUIRE(seenAt[q] > 0);
            CHECK(seenAt[q] >= thetaBreak[q]*(1 - 1e-12));
            CHECK(seenAt[q] <= thetaBreak[q] + step*(1 + 1e-9));
        }
        else
        {
            CHECK(seenAt[q] < 0);
        }
    }
    std::printf("flat joint bending: %d of %d elements broke between %.4g and"
                " %.4g rad (%d increments), moment error %.2g\n", worst, n,
                thetaFirst, thetaLast, nSteps, maxMomentError);
    CHECK(worst == nTensionSide);
    // The moment is linear in theta between breaks: exact to round-off
    // (the gap is a sum of the increments)
    CHECK(maxMomentError < 1e-9);
}


TEST_CASE("flat joint: a broken face slides at mu Fn and still resists "
          "bending while compressed", "[physics][flatjoint]")
{
    const double R = 1e-3;
    const auto e = faceElements(2, 8);
    const int n = int(e.size());
    FlatJointFace f = strongFace(R);
    std::vector<ElementState> s(e.size(), ElementState{{0, 0, 0}, 0, 0, 0, 0});
    double A = 0;
    for (const FaceElement& q : e)
    {
        A += q.area*R*R;
    }
    ContactKinematics k = restingContact();

    // Close by 1e-8 m: Fn = kn A 1e-8 (unbonded elements in compression)
    k.vn = -1e-8;
    FaceUpdate u = updateFlatJoint(f, e.data(), s.data(), n, k, {0, 0, 0}, 1.0, noBreaks);
    const double Fn = f.kn*A*1e-8;
    CHECK(u.force.z == Approx(Fn).epsilon(1e-13));
    CHECK(u.nBonded == 0);

    // Slide along x in steps of 1e-9 m: elastic ks A u until mu Fn, then
    // held at mu Fn (each element at mu Fn_e)
    k.vn = 0;
    k.vt = {1e-9, 0, 0};
    const double slip = f.friction*Fn/(f.ks*A);   // the elastic range [m]
    int elastic = 0, sliding = 0;
    for (int m = 1; m <= 30; ++m)
    {
        u = updateFlatJoint(f, e.data(), s.data(), n, k, {0, 0, 0}, 1.0, noBreaks);
        if (m*1e-9 < slip*(1 - 1e-9))
        {
            CHECK(-u.force.x == Approx(f.ks*A*m*1e-9).epsilon(1e-12));
            ++elastic;
        }
        else
        {
            CHECK(-u.force.x == Approx(f.friction*Fn).epsilon(1e-12));
            ++sliding;
        }
        CHECK(u.force.z == Approx(Fn).epsilon(1e-13));
    }
    CHECK(elastic > 0);
    CHECK(sliding > 0);

    // Bending by less than the closure keeps every element compressed:
    // the broken face resists rotation with the bonded stiffness kn I
    // (the interlock a broken parallel bond does not have)
    k.vt = {0, 0, 0};
    const Vec3 t2 = cross(k.n, f.t1);
    const double I = secondMoment(e, R, dot(f.t1, Vec3{1, 0, 0}), dot(f.t1, Vec3{0, 1, 0}));
    const double theta = 0.5e-8/R;
    u = updateFlatJoint(f, e.data(), s.data(), n, k, theta*t2, 1.0, noBreaks);
    CHECK(dot(u.moment, t2) == Approx(-f.kn*I*theta).epsilon(1e-9));
    // Opened fully (no compression): nothing
    k.vn = 2e-8;
    u = updateFlatJoint(f, e.data(), s.data(), n, k, -theta*t2, 1.0, noBreaks);
    CHECK(norm(u.force) == 0);
    CHECK(norm(u.moment) == 0);
}


namespace
{
BondParameters flatJointBonds(int nr, int na, double gapped)
{
    BondParameters bp;
    bp.model = BondParameters::Model::flatJoint;
    bp.flatJoint.radialElements = nr;
    bp.flatJoint.angularElements = na;
    bp.flatJoint.gappedFraction = gapped;
    bp.flatJoint.installationGap = 2e-6;
    bp.flatJoint.residualFriction = 0.5;
    bp.modulus = 4e10;
    bp.stiffnessRatio = 2.5;
    bp.radiusMultiplier = 0.8;
    bp.tensileStrength = 5e6;
    bp.cohesion = 1e30;
    return bp;
}
}

TEST_CASE("flat joint in a World: a pair pulled apart carries kn pi R^2 "
          "times the opening, then every element breaks in tension, the "
          "last flagged", "[physics][flatjoint]")
{
    // Two spheres of 1 mm touching along x, both fixed, B pulled at v:
    // the face (R = 0.8 mm, kn = Eb/(RA + RB)) opens by v t, and
    // F = -kn pi R^2 v t on B (the areas sum to pi R^2 exactly). Every
    // element has the same stress kn g, so all 8 break in the step where
    // kn g >= sigma_c: 7 partial events and the last.
    const double R = 1e-3, v = 1e-3, dt = 1e-8;
    IntegrationParameters ip;
    ip.damping = 0.0;
    ip.timeStep = dt;
    const BondParameters bp = flatJointBonds(2, 4, 0.0);
    World world(ContactParameters{}, bp, ip);
    world.addParticle({0, 0, 0}, R, 2600, {0, 0, 0}, Fixity::fixAll);
    world.addParticle({2*R, 0, 0}, R, 2600, {v, 0, 0}, Fixity::fixAll);
    REQUIRE(world.bondContacts() == 1);
    REQUIRE(world.faces().size() == 1);
    REQUIRE(world.faceElements().size() == 8);
    const double kn = bp.modulus/(2*R);
    const double Rf = 0.8*R;
    const double kA = kn*pi*Rf*Rf;
    const double gBreak = bp.tensileStrength/kn;      // 0.25 um

    const int n = 10;
    world.run(n);
    const std::int32_t b = world.indexOf(1);
    const double g = n*v*dt;
    CHECK(g < gBreak);
    CHECK(world.particles().f[b].x == Approx(-kA*g).epsilon(1e-9));
    CHECK(std::abs(world.particles().f[b].y) < 1e-9*kA*g);
    CHECK(world.bonds()[0].fn == Approx(-kA*g).epsilon(1e-9));
    CHECK(world.nBonds() == 1);

    // On to the break: the step where the opening reaches sigma_c/kn
    const auto nBreak = std::uint64_t(std::ceil(gBreak/(v*dt) - 1e-9));
    world.run(nBreak - n + 5);
    REQUIRE(world.breaks().size() == 8);
    int nLast = 0;
    for (const BreakEvent& e : world.breaks())
    {
        CHECK(e.mode == BreakMode::tension);
        CHECK(e.time == Approx(double(nBreak)*dt).epsilon(1e-6));
        nLast += e.last;
    }
    CHECK(nLast == 1);
    CHECK(world.breaks().back().last == 1);
    CHECK(world.nBonds() == 0);
    std::printf("flat joint pair: %zu element breaks at step %llu (hand "
        "calculation %llu), F = %.6g N (kn pi R^2 g = %.6g N)\n",
        world.breaks().size(),
        (unsigned long long)std::llround(world.breaks().back().time/dt),
        (unsigned long long)nBreak, world.particles().f[b].x, -kA*g);
    // Open and unbonded: nothing is carried
    CHECK(world.particles().f[world.indexOf(1)].x == 0.0);
}

TEST_CASE("flat joint in a World: a face sheared off its bond stays, "
          "unbonded, carrying compression and friction, until it opens",
          "[physics][flatjoint]")
{
    // Pressed together by d = 0.1 um, then sheared along y: the bonded
    // elements break in shear (c = 0.1 MPa, phi 0) and the face goes on,
    // unbonded, at Fs = mu Fn, Fn = kn pi R^2 d (mu 0.5); pulled apart
    // past d it opens everywhere and ends: an ordinary contact again.
    const double R = 1e-3, dt = 1e-8;
    IntegrationParameters ip;
    ip.damping = 0.0;
    ip.timeStep = dt;
    BondParameters bp = flatJointBonds(1, 4, 0.0);
    bp.cohesion = 1e5;
    World world(ContactParameters{}, bp, ip);
    world.addParticle({0, 0, 0}, R, 2600, {0, 0, 0}, Fixity::fixAll);
    world.addParticle({2*R, 0, 0}, R, 2600, {-0.1, 0, 0}, Fixity::fixAll);
    REQUIRE(world.bondContacts() == 1);
    const std::int32_t ib = world.indexOf(1);
    world.run(100);                                 // closed by 0.1 um
    const double kn = bp.modulus/(2*R), Rf = 0.8*R;
    const double Fn = kn*pi*Rf*Rf*1e-7;
    CHECK(world.particles().f[ib].x == Approx(Fn).epsilon(1e-9));

    // Sheared by 0.15 um: the elements break at ks u = c (u 12.5 nm) and
    // slide from ks u = mu kn d (u 0.125 um) on. The normal has turned by
    // u/(2R) = 7.5e-5 rad, which puts 7.5e-5 Fn of the normal force on y
    // and mu 7.5e-5 Fn of the friction on x: tolerances 5e-4 on Fs, 1e-4
    // on Fn
    world.setVelocity(ib, {0, 0.1, 0});
    world.run(150);
    REQUIRE(world.breaks().size() == 4);
    CHECK(world.breaks().back().last == 1);
    CHECK(world.breaks().back().mode == BreakMode::shear);
    CHECK(world.nBonds() == 0);
    REQUIRE(world.faces().size() == 1);
    CHECK(world.faces()[0].unbonded == 1);
    CHECK(world.particles().f[ib].x == Approx(Fn).epsilon(1e-4));
    CHECK(world.particles().f[ib].y == Approx(-0.5*Fn).epsilon(5e-4));
    world.initialise();                             // a rebuild keeps it
    REQUIRE(world.faces().size() == 1);
    CHECK(world.pairs()[0].bond == 0);

    world.setVelocity(ib, {0.1, 0, 0});
    world.run(101);                                 // open by 1 nm
    CHECK(world.faces()[0].unbonded == 0);
    CHECK(world.pairs()[0].bond == -1);
    CHECK(world.particles().f[ib].x == 0.0);
    world.initialise();                             // the row goes
    CHECK(world.faces().empty());
    CHECK(world.bonds().empty());
    CHECK(world.breaks().size() == 4);
}

TEST_CASE("flat joint in a World: gapped elements carry nothing until their "
          "installation gap closes", "[physics][flatjoint]")
{
    // All but the bonded elements are gapped by 2 um: pushed together by
    // c < 2 um the face's force is that of the bonded elements alone;
    // beyond 2 um the gapped ones join in compression
    const double R = 1e-3, v = -1.0, dt = 1e-8;      // 10 nm per step
    IntegrationParameters ip;
    ip.damping = 0.0;
    ip.timeStep = dt;
    const BondParameters bp = flatJointBonds(1, 8, 0.5);
    World world(ContactParameters{}, bp, ip, 7);
    world.addParticle({0, 0, 0}, R, 2600, {0, 0, 0}, Fixity::fixAll);
    world.addParticle({2*R, 0, 0}, R, 2600, {v, 0, 0}, Fixity::fixAll);
    REQUIRE(world.bondContacts() == 1);
    double aBonded = 0, aAll = 0;
    int nGapped = 0;
    const auto& geo = world.bondStore().faceGeometry();
    const double Rf = 0.8*R;
    for (std::size_t q = 0; q < geo.size(); ++q)
    {
        const double A = geo[q].area*Rf*Rf;
        aAll += A;
        if (world.faceElements()[q].bonded)
        {
            aBonded += A;
        }
        else
        {
            ++nGapped;
            CHECK(world.faceElements()[q].gap == 2e-6);
        }
    }
    REQUIRE(nGapped > 0);
    REQUIRE(nGapped < 8);
    const double kn = bp.modulus/(2*R);
    world.run(100);                      // closed by 1 um
    CHECK(world.particles().f[world.indexOf(1)].x
       == Approx(kn*aBonded*1e-6).epsilon(1e-9));
    world.run(200);                      // by 3 um: the gapped by 1 um
    const double expected = kn*aBonded*3e-6 + kn*(aAll - aBonded)*1e-6;
    CHECK(world.particles().f[world.indexOf(1)].x
       == Approx(expected).epsilon(1e-6));
}

TEST_CASE("flat joint in a World: re-sorting (A-B swaps mirror the faces) "
          "gives the run without re-sorting to round-off",
          "[physics][flatjoint]")
{
    // A bonded box with gapped elements (faces not symmetric) under a
    // moving platen, elastic: re-sorting every rebuild swaps A and B of
    // many bonds; a face mirrored wrongly would put its gapped elements
    // on the other side and change the forces at first order. Measured
    // after 600 steps (4 rebuilds): 9e-13 relative between the two runs
    // (parallel bonds, the same box: 4e-13, the summation order; it grows
    // to 1e-4 by 1500 steps for both, the packing's chaos), 5e-3 with the
    // mirroring left out. Tolerance 1e-9: between the two.
    PackingParameters pp;
    pp.nParticles = 400;
    pp.rMin = 0.5e-3;
    pp.rMax = 1.0e-3;
    pp.modulus = 1e8;
    pp.seed = 5;
    pp.relaxSteps = 200;
    const Packing pk = packBox(pp);
    std::uint64_t rebuilds = 0;
    const auto run = [&](int sortInterval, std::size_t& swaps)
    {
        ContactParameters cp;
        cp.modulus = 1e8;
        cp.stiffnessRatio = 2.5;
        cp.friction = 0.5;
        BondParameters bp = flatJointBonds(2, 4, 0.3);
        bp.modulus = 1e8;
        bp.tensileStrength = 1e12;
        bp.gapTolerance = 0.05e-3;
        IntegrationParameters ip;
        ip.sortInterval = sortInterval;
        World world(cp, bp, ip, 5);
        addPacking(world, pk, 2600, 0.1);
        world.bondContacts();
        world.wall(BoxWall::zMax).motion = Wall::Motion::velocity;
        world.wall(BoxWall::zMax).velocity = {0, 0, -0.5};
        world.run(600);
        rebuilds = world.statistics().rebuilds;
        // pairs whose A and B changed order
        swaps = 0;
        for (const models::Bond& b : world.bonds())
        {
            swaps += world.particles().id[b.i] > world.particles().id[b.j];
        }
        REQUIRE(world.breaks().empty());
        return world.walls()[wallIndex(BoxWall::zMax)].stress;
    };
    std::size_t swapsSorted = 0, swapsNot = 0;
    const double sorted = run(1, swapsSorted);
    const double unsorted = run(0, swapsNot);
    std::printf("flat joint re-sort: platen stress %.12g against %.12g Pa, "
        "%llu rebuilds, %zu of the bonds with A after B by id\n", sorted,
        unsorted, (unsigned long long)rebuilds, swapsSorted);
    REQUIRE(swapsSorted > 100);
    CHECK(sorted > 0);
    CHECK(sorted == Approx(unsorted).epsilon(1e-9));
}

TEST_CASE("flat joint: impossible parameters are refused", "[unit][flatjoint][errors]")
{
    const auto make = [](BondParameters bp)
    {
        World w(ContactParameters{}, bp, IntegrationParameters{});
    };
    BondParameters bp = flatJointBonds(2, 4, 0.0);
    bp.flatJoint.radialElements = 0;
    CHECK_THROWS_WITH(make(bp), Catch::Contains("1 ring and 3 sectors"));
    bp = flatJointBonds(1, 2, 0.0);
    CHECK_THROWS_WITH(make(bp), Catch::Contains("1 ring and 3 sectors"));
    bp = flatJointBonds(2, 4, 1.5);
    CHECK_THROWS_WITH(make(bp), Catch::Contains("gappedFraction"));
    bp = flatJointBonds(2, 4, 0.0);
    bp.flatJoint.installationGap = -1e-6;
    CHECK_THROWS_WITH(make(bp), Catch::Contains("installationGap"));
    bp = flatJointBonds(2, 4, 0.0);
    bp.flatJoint.residualFriction = -0.1;
    CHECK_THROWS_WITH(make(bp), Catch::Contains("residualFriction"));
    // Parallel bonds ignore the flat-joint entries
    bp.model = BondParameters::Model::parallel;
    CHECK_NOTHROW(make(bp));
}
