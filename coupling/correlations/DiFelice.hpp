// DiFelice: the Di Felice (1994) drag law for a sphere in a suspension.
//
// A pure formula (no OpenFOAM, no libdem). With the conventions of
// ErgunWenYu.hpp (F_i = beta_i (u - v_i), beta_i = K V_i/(1 - n)):
//
//     F_i = 1/2 Cd0 rho (pi d^2/4) n^2 w (u - v_i) n^-chi
//     beta_i = pi/8 Cd0 rho d^2 w n^(2 - chi)
//     Cd0 = (0.63 + 4.8/sqrt(Re))^2        (Dallavalle's single-sphere law)
//     chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2/2)
//     Re  = n rho w d/mu
//
// n^2 w^2 is the square of the superficial slip velocity (Di Felice writes
// the law in it); n^-chi is his voidage function, fitted to data over
// 1e-2 < Re < 1e4.
//
// Single-sphere limit (n -> 1, Re -> 0): Cd0 -> 23.04/Re, so
// beta -> 2.88 pi mu d = 0.96 x the Stokes drag 3 pi mu d: Dallavalle's
// Cd0 is 4 % under 24/Re at creeping flow, by construction.
//
// Units: mu [Pa s], rho [kg/m^3], d [m], w = |u - v| [m/s], n [-];
// K [kg/(m^3 s)], beta [kg/s].
//
// Reference:
//   R. Di Felice, The voidage function for fluid-particle interaction
//     systems, Int. J. Multiphase Flow 20 (1994) 153-159,
//     doi:10.1016/0301-9322(94)90011-6.
#pragma once

#include "ErgunWenYu.hpp"

#include <cmath>

namespace bpm
{
namespace correlations
{
namespace diFelice
{

//- The voidage exponent chi(Re) [-]
inline double chi(double Re)
{
    const double a = 1.5 - std::log10(Re);
    return 3.7 - 0.65*std::exp(-0.5*a*a);
}

//- beta/V [kg/(m^3 s)]; finite as w -> 0
inline double betaPerVolume(const DragInput& in)
{
    // Cd0 w = (0.63 sqrt(w) + 4.8 sqrt(mu/(n rho d)))^2, finite at w = 0
    const double s =
        0.63*std::sqrt(in.w) + 4.8*std::sqrt(in.mu/(in.n*in.rho*in.d));
    const double Re = reynoldsNumber(in);
    // chi -> 3.7 as Re -> 0; guard log10(0)
    const double x = Re > 0 ? chi(Re) : 3.7;
    // beta/V = (pi/8 Cd0 rho d^2 w n^(2-chi))/(pi d^3/6)
    return 0.75*s*s*in.rho/in.d*std::pow(in.n, 2.0 - x);
}

//- K [kg/(m^3 s)]
inline double K(const DragInput& in)
{
    return (1.0 - in.n)*betaPerVolume(in);
}

//- beta of a sphere of diameter in.d [kg/s]
inline double beta(const DragInput& in)
{
    return betaPerVolume(in)*sphereVolume(in.d);
}

} // namespace diFelice
} // namespace correlations
} // namespace bpm
