// ErgunWenYu: the Gidaspow (1994) drag law, Ergun (1952) for dense beds
// (n < 0.8) and Wen & Yu (1966) for dilute suspensions (n >= 0.8).
//
// A pure formula (no OpenFOAM, no libdem): the momentum-exchange coefficient
// K between the fluid and the particles of a cell, and the drag coefficient
// beta of one particle in it, such that
//
//     drag on particle i          F_i = beta_i (u - v_i)            [N]
//     drag per unit bed volume    f   = K (u - v)                   [N/m^3]
//     beta_i = K V_i/(1 - n)      (the particle's share of its cell's K)
//
// with u the interstitial fluid velocity, v the particle velocity, n the void
// fraction (fluid volume fraction), w = |u - v| the slip speed.
//
//   Ergun (n < 0.8):
//     K = 150 mu (1 - n)^2/(n d^2) + 1.75 rho (1 - n) w/d
//     beta = V [150 mu (1 - n)/(n d^2) + 1.75 rho w/d]
//   With superficial velocity U = n w and a fixed bed this is Ergun's
//     -dp/dx = K w/n = 150 mu (1-n)^2 U/(n^3 d^2) + 1.75 rho (1-n) U^2/(n^3 d)
//
//   Wen & Yu (n >= 0.8):
//     K = 3/4 Cd rho n (1 - n) w/d n^-2.65
//     beta = V 3/4 Cd rho w/d n^-1.65
//     Cd = 24/Re (1 + 0.15 Re^0.687) for Re < 1000, 0.44 above
//     Re = n rho w d/mu
//   As n -> 1 and Re -> 0 beta -> 3 pi mu d (Stokes drag of one sphere).
//
// The switch at n = 0.8 is discontinuous, as in Gidaspow's book (and
// CFDEMcoupling's and MFIX's "Gidaspow" laws); the jump is a known property
// of the law, not of this code.
//
// Units: mu dynamic viscosity [Pa s], rho fluid density [kg/m^3],
// d particle diameter [m], w slip speed [m/s], n void fraction [-],
// V particle volume [m^3]; K [kg/(m^3 s)], beta [kg/s].
//
// References:
//   S. Ergun, Fluid flow through packed columns, Chem. Eng. Prog. 48 (1952)
//     89-94.
//   C.Y. Wen, Y.H. Yu, Mechanics of fluidization, Chem. Eng. Prog. Symp.
//     Ser. 62 (1966) 100-111.
//   D. Gidaspow, Multiphase Flow and Fluidization, Academic Press (1994),
//     doi:10.1016/C2009-0-21244-X, Eqs (5.7)-(5.11).
#pragma once

#include <algorithm>
#include <cmath>

namespace bpm
{
namespace correlations
{

//- Fluid properties and the particle diameter a drag law needs
struct DragInput
{
    double n;     //!< void fraction of the particle's cell [-], 0 < n <= 1
    double w;     //!< slip speed |u - v| [m/s], >= 0
    double d;     //!< particle diameter [m]
    double mu;    //!< dynamic viscosity [Pa s]
    double rho;   //!< fluid density [kg/m^3]
};

//- Particle Reynolds number Re = n rho w d/mu [-] (Gidaspow's definition)
inline double reynoldsNumber(const DragInput& in)
{
    return in.n*in.rho*in.w*in.d/in.mu;
}

//- Volume of a sphere of diameter d [m^3]
inline double sphereVolume(double d)
{
    return M_PI/6.0*d*d*d;
}

namespace ergun
{

//- beta/V of Ergun's law [kg/(m^3 s)]
inline double betaPerVolume(const DragInput& in)
{
    return 150.0*in.mu*(1.0 - in.n)/(in.n*in.d*in.d)
         + 1.75*in.rho*in.w/in.d;
}

//- K of Ergun's law [kg/(m^3 s)]
inline double K(const DragInput& in)
{
    return (1.0 - in.n)*betaPerVolume(in);
}

} // namespace ergun

namespace wenYu
{

//- Drag coefficient of a single sphere, Schiller & Naumann up to Re = 1000,
//  Newton's 0.44 above [-]
inline double dragCoefficient(double Re)
{
    return Re < 1000.0
        ? 24.0/Re*(1.0 + 0.15*std::pow(Re, 0.687))
        : 0.44;
}

//- beta/V of the Wen-Yu law [kg/(m^3 s)]; finite as w -> 0
inline double betaPerVolume(const DragInput& in)
{
    const double Re = reynoldsNumber(in);
    // 3/4 Cd rho w/d with Cd Re/24 finite: write Cd w = 24 mu/(n rho d) (...)
    const double CdW =
        Re < 1000.0
      ? 24.0*in.mu/(in.n*in.rho*in.d)*(1.0 + 0.15*std::pow(Re, 0.687))
      : 0.44*in.w;
    return 0.75*CdW*in.rho/in.d*std::pow(in.n, -1.65);
}

//- K of the Wen-Yu law [kg/(m^3 s)]
inline double K(const DragInput& in)
{
    return (1.0 - in.n)*betaPerVolume(in);
}

} // namespace wenYu

namespace ergunWenYu
{

//- Void fraction at which Gidaspow switches from Ergun to Wen-Yu [-]
constexpr double switchVoidFraction = 0.8;

//- beta/V [kg/(m^3 s)]
inline double betaPerVolume(const DragInput& in)
{
    return in.n < switchVoidFraction
        ? ergun::betaPerVolume(in)
        : wenYu::betaPerVolume(in);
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

} // namespace ergunWenYu

} // namespace correlations
} // namespace bpm
