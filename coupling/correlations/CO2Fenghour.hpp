// CO2Fenghour: the viscosity of carbon dioxide as a function of temperature
// and density, Fenghour, Wakeham & Vesovic (1998).
//
// A pure formula (no OpenFOAM, no libdem):
//
//     eta(T, rho) = eta0(T) + Delta eta(rho, T) [+ Delta eta_c(rho, T)]
//
//   zero-density limit (Chapman-Enskog, Eq. 3-5 of the paper):
//     eta0 = 1.00697 T^(1/2)/Psi*(T*)                           [uPa s]
//     ln Psi*(T*) = sum_{i=0}^{4} a_i (ln T*)^i,   T* = T/(eps/k)
//     eps/k = 251.196 K,
//     a_i = 0.235156, -0.491266, 5.211155e-2, 5.347906e-2, -1.537102e-2
//
//   excess viscosity (Eq. 8, Table 3; rho in kg/m^3):
//     Delta eta = d11 rho + d21 rho^2 + d64 rho^6/T*^3
//               + d81 rho^8 + d82 rho^8/T*                      [uPa s]
//     d11 = 0.4071119e-2, d21 = 0.7198037e-4, d64 = 0.2411697e-16,
//     d81 = 0.2971072e-22, d82 = -0.1627888e-22
//
//   critical enhancement Delta eta_c: NOT included. The paper's
//   correlation has no term of its own for it (the enhancement is confined
//   to a small region around the critical point). Its check values are
//   reproduced to their printed digits except the near-critical one, 304 K
//   and 254.320 kg/m^3: 20.902 uPa s here against 20.99 printed, 0.42 %
//   low, presumably the enhancement included in that table entry (CoolProp,
//   which also omits it, tests that point at 1 %). Near the critical point
//   this law under-predicts eta by that order.
//
// Range (paper): 200 K <= T <= 1000 K at p <= 300 MPa, and
// 1000 K <= T <= 1500 K at p <= 30 MPa. Uncertainty 0.3 % in the dilute gas
// near room temperature, up to 5 % at the highest pressures.
//
// Units: T [K], rho [kg/m^3]; the functions return Pa s (the paper's uPa s
// times 1e-6).
//
// Reference:
//   A. Fenghour, W.A. Wakeham, V. Vesovic, The viscosity of carbon dioxide,
//     J. Phys. Chem. Ref. Data 27 (1998) 31-44, doi:10.1063/1.556013.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

namespace bpm
{
namespace correlations
{
namespace co2
{
namespace fenghour
{

//- Energy scaling parameter eps/k [K]
constexpr double epsilonOverK = 251.196;

//- Temperature range of the correlation [K]
constexpr double Tmin = 200.0;
constexpr double Tmax = 1500.0;

//- Highest pressure of the range below (above) 1000 K [Pa]
constexpr double pMaxBelow1000K = 300e6;
constexpr double pMaxAbove1000K = 30e6;

//- Zero-density viscosity eta0(T) [Pa s]
inline double zeroDensity(double T)
{
    constexpr double a[5] =
        {0.235156, -0.491266, 5.211155e-2, 5.347906e-2, -1.537102e-2};
    const double x = std::log(T/epsilonOverK);
    const double lnPsi = a[0] + x*(a[1] + x*(a[2] + x*(a[3] + x*a[4])));
    return 1e-6*1.00697*std::sqrt(T)*std::exp(-lnPsi);
}

//- Excess viscosity Delta eta(rho, T) [Pa s]
inline double excess(double T, double rho)
{
    constexpr double d11 = 0.4071119e-2;
    constexpr double d21 = 0.7198037e-4;
    constexpr double d64 = 0.2411697e-16;
    constexpr double d81 = 0.2971072e-22;
    constexpr double d82 = -0.1627888e-22;
    const double Ts = T/epsilonOverK;
    const double r2 = rho*rho;
    const double r6 = r2*r2*r2;
    const double r8 = r6*r2;
    return 1e-6
       *(d11*rho + d21*r2 + d64*r6/(Ts*Ts*Ts) + d81*r8 + d82*r8/Ts);
}

} // namespace fenghour


//- Viscosity of CO2 [Pa s] at T [K] and rho [kg/m^3], Fenghour et al.
//  (1998) without critical enhancement. Throws std::domain_error outside
//  200 K <= T <= 1500 K or for a negative or non-finite density.
inline double viscosity(double T, double rho)
{
    if
    (
        !(std::isfinite(T) && T >= fenghour::Tmin && T <= fenghour::Tmax)
     || !(std::isfinite(rho) && rho >= 0.0)
    )
    {
        throw std::domain_error
        (
            "co2::viscosity (Fenghour 1998): T = " + std::to_string(T)
          + " K, rho = " + std::to_string(rho) + " kg/m^3 outside the"
            " correlation's range 200 K <= T <= 1500 K, rho >= 0"
        );
    }
    return fenghour::zeroDensity(T) + fenghour::excess(T, rho);
}

} // namespace co2
} // namespace correlations
} // namespace bpm
