// Drag correlations (coupling/correlations): hand-computed values, limits,
// continuity and monotonicity. Pure formulas: no OpenFOAM, no libdem.
#include "ErgunWenYu.hpp"
#include "DiFelice.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

using namespace bpm::correlations;

namespace
{
constexpr double pi = 3.14159265358979323846;

// Water-like fluid, 1 mm sphere
constexpr double mu = 1e-3, rho = 1000.0, d = 1e-3;

DragInput input(double n, double w)
{
    return DragInput{n, w, d, mu, rho};
}
}

TEST_CASE("ErgunWenYu: hand-computed values", "[unit][correlations]")
{
    // Ergun, n = 0.4, w = 0.01 m/s:
    //   beta/V = 150 mu (1-n)/(n d^2) + 1.75 rho w/d
    //          = 150e-3 0.6/(0.4e-6) + 1.75e3 0.01/1e-3 = 225000 + 17500
    //   K = (1 - n) beta/V = 145500
    // Rounding only: 1e-12 relative
    CHECK(ergunWenYu::betaPerVolume(input(0.4, 0.01))
          == Approx(242500.0).epsilon(1e-12));
    CHECK(ergunWenYu::K(input(0.4, 0.01)) == Approx(145500.0).epsilon(1e-12));

    // Wen-Yu, n = 0.9, w = 0.01 m/s:
    //   Re = n rho w d/mu = 9, Cd = 24/9 (1 + 0.15 9^0.687) = 4.4764417
    //   beta/V = 3/4 Cd rho w/d n^-1.65 = 39947.909 (python3, 8 digits)
    CHECK(wenYu::dragCoefficient(9.0) == Approx(4.476441711).epsilon(1e-9));
    CHECK(ergunWenYu::betaPerVolume(input(0.9, 0.01))
          == Approx(39947.90944).epsilon(1e-9));

    // Newton regime: Cd = 0.44 for Re >= 1000
    CHECK(wenYu::dragCoefficient(2000.0) == 0.44);
}

TEST_CASE("DiFelice: hand-computed value", "[unit][correlations]")
{
    // n = 0.9, w = 0.01 m/s: Re = 9, Cd0 = (0.63 + 4.8/3)^2 = 4.9729,
    // chi = 3.7 - 0.65 exp(-(1.5 - log10 9)^2/2) = 3.1399384,
    // beta/V = 3/4 Cd0 rho w/d n^(2 - chi) = 42056.363 (python3)
    CHECK(diFelice::chi(9.0) == Approx(3.139938419).epsilon(1e-9));
    CHECK(diFelice::betaPerVolume(input(0.9, 0.01))
          == Approx(42056.36284).epsilon(1e-9));
    CHECK(diFelice::K(input(0.9, 0.01))
          == Approx(0.1*42056.36284).epsilon(1e-9));
}

TEST_CASE("single sphere at creeping flow: Stokes drag", "[unit][correlations]")
{
    // n -> 1, Re -> 0: beta -> 3 pi mu d. Re = 1e-8 here: Schiller-Naumann's
    // correction 0.15 Re^0.687 ~ 5e-7 and n^-1.65 at n = 1 - 1e-9 ~ 1 + 2e-9,
    // so Wen-Yu within 1e-6.
    const double stokes = 3.0*pi*mu*d;
    const double n = 1.0 - 1e-9;
    const double w = 1e-11;     // Re = rho w d/mu = 1e-8

    const double betaWY = ergunWenYu::beta(input(n, w));
    CAPTURE(betaWY, stokes);
    CHECK(betaWY == Approx(stokes).epsilon(1e-6));

    // Di Felice: Cd0 -> 23.04/Re, i.e. 0.96 Stokes by construction; the
    // 0.63 sqrt(Re)/4.8 term is 1.3e-5 relative at Re = 1e-8 (squared: 2.6e-5)
    const double betaDF = diFelice::beta(input(n, w));
    CAPTURE(betaDF);
    CHECK(betaDF == Approx(0.96*stokes).epsilon(5e-5));

    // w = 0 exactly: finite, the same limit
    CHECK(ergunWenYu::beta(input(n, 0.0)) == Approx(stokes).epsilon(1e-6));
    CHECK(diFelice::beta(input(n, 0.0)) == Approx(0.96*stokes).epsilon(1e-6));
}

TEST_CASE("Ergun at low Re: the viscous term alone", "[unit][correlations]")
{
    // w -> 0: K = 150 mu (1-n)^2/(n d^2) exactly (the inertial term is linear
    // in w). At w = 1e-9 m/s it is 1.75 rho w d/(150 mu (1-n)) ~ 3e-8 of it.
    for (const double n : {0.3, 0.4, 0.5, 0.7})
    {
        const double viscous = 150.0*mu*(1 - n)*(1 - n)/(n*d*d);
        CHECK(ergunWenYu::K(input(n, 0.0)) == Approx(viscous).epsilon(1e-14));
        CHECK(ergunWenYu::K(input(n, 1e-9)) == Approx(viscous).epsilon(1e-7));
    }

    // And the bed form: -dp/dx = K w/n with U = n w gives Ergun's equation
    const double n = 0.4, U = 0.003, w = U/n;
    const double ergunBed =
        150.0*mu*(1 - n)*(1 - n)*U/(n*n*n*d*d)
      + 1.75*rho*(1 - n)*U*U/(n*n*n*d);
    CHECK(ergunWenYu::K(input(n, w))*w/n == Approx(ergunBed).epsilon(1e-12));
}

TEST_CASE("drag laws: continuity and monotonicity", "[unit][correlations]")
{
    // The drag force per volume K w increases with the slip speed at fixed
    // n for both laws, and both are continuous in w (a 1e-6 relative step
    // changes K by < 1e-3). Ergun/Wen-Yu's K itself increases with w; Di
    // Felice's K does not everywhere: its exponent chi(Re) dips from 3.7 to
    // 3.05 around Re = 30, so in dense beds (n = 0.4) K falls by ~0.5 %
    // per 10 % of w there while K w still rises.
    for (const double n : {0.4, 0.6, 0.85, 0.95})
    {
        double prevWY = 0, prevFWY = 0, prevFDF = 0;
        for (double w = 1e-6; w < 10.0; w *= 1.1)
        {
            const double bWY = ergunWenYu::K(input(n, w));
            const double bDF = diFelice::K(input(n, w));
            CHECK(bWY > prevWY);
            CHECK(bWY*w > prevFWY);
            CHECK(bDF*w > prevFDF);
            const double wPlus = w*(1 + 1e-6);
            CHECK(ergunWenYu::K(input(n, wPlus)) == Approx(bWY).epsilon(1e-3));
            CHECK(diFelice::K(input(n, wPlus)) == Approx(bDF).epsilon(1e-3));
            prevWY = bWY;
            prevFWY = bWY*w;
            prevFDF = bDF*w;
        }
    }

    // Ergun K decreases with n on (0, 0.8): the bed opens, the drag falls
    for (const double w : {1e-4, 1e-2, 1.0})
    {
        double prev = HUGE_VAL;
        for (double n = 0.2; n < 0.8; n += 0.01)
        {
            const double K = ergunWenYu::K(input(n, w));
            CHECK(K < prev);
            prev = K;
        }
    }

    // Gidaspow's switch at n = 0.8 is discontinuous (a property of the law):
    // document the size of the jump at creeping flow, Ergun/Wen-Yu =
    // [150 (1-n)/n]/[18 n^-2.65] = 37.5/(18 0.8^-2.65) = 1.154
    const double below = ergunWenYu::K(input(0.8 - 1e-12, 0.0));
    const double above = ergunWenYu::K(input(0.8, 0.0));
    std::printf("ErgunWenYu jump at n = 0.8, Re = 0: Ergun/WenYu = %.6f\n",
                below/above);
    const double jump = 37.5/(18.0*std::pow(0.8, -2.65));
    CHECK(below/above == Approx(jump).epsilon(1e-9));
}
