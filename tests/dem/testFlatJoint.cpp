// The flat-joint face (dem/src/dem/models/FlatJoint.hpp): stiffness against
// the element sums, progressive bending failure against a hand calculation,
// friction and interlock of a broken face.
#include "dem/models/FlatJoint.hpp"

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
