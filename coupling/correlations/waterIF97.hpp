// waterIF97: compressed liquid water, IAPWS-IF97 region 1 (density and
// isothermal compressibility from the Gibbs energy), with the IAPWS 2008
// viscosity: the fluid state (rho, c_f, mu) that the CFD-DEM solver needs
// per cell.
//
// A pure formula (no OpenFOAM, no libdem).
//
//   Region 1 (IF97 Eq. 7, Table 2, 34 coefficients):
//     g(p, T)/(R T) = gamma(pi, tau)
//                   = sum_i n_i (7.1 - pi)^I_i (tau - 1.222)^J_i
//     pi = p/p*, tau = T*/T,  p* = 16.53 MPa, T* = 1386 K, R = 461.526 J/(kg K)
//   and from it (IF97 Table 3; gamma_x = d gamma/dx):
//     v   = (R T/p) pi gamma_pi                  rho = 1/v
//     c_f = (1/rho)(d rho/d p)_T = -(1/v)(dv/dp)_T
//         = -(1/p) pi gamma_pipi/gamma_pi
//     h   = R T tau gamma_tau,  u = R T (tau gamma_tau - pi gamma_pi)
//     s   = R (tau gamma_tau - gamma),  cp = -R tau^2 gamma_tautau
//     cv  = R (-tau^2 gamma_tautau + (gamma_pi - tau gamma_pitau)^2/gamma_pipi)
//     w^2 = R T gamma_pi^2
//           /((gamma_pi - tau gamma_pitau)^2/(tau^2 gamma_tautau) - gamma_pipi)
//
//   Region 4, saturation pressure (IF97 Eq. 30, Table 34, n_1..n_10):
//     theta = T + n9/(T - n10),  A = theta^2 + n1 theta + n2,
//     B = n3 theta^2 + n4 theta + n5,  C = n6 theta^2 + n7 theta + n8,
//     p_s/(1 MPa) = [2C/(-B + (B^2 - 4AC)^(1/2))]^4
//
//   Region 1 is 273.15 K <= T <= 623.15 K, p_s(T) <= p <= 100 MPa; a state
//   outside (steam below p_s, T above 623.15 K: regions 2, 3, 5, not
//   implemented) is reported by inRange() and thrown as std::domain_error by
//   state() and density(), naming T and p.
//
//   Viscosity, IAPWS 2008 (Eq. 10-12, Tables 1-2):
//     mu = mu* mu0(Tb) mu1(Tb, rhob) mu2,  Tb = T/647.096 K,
//     rhob = rho/(322 kg/m^3), mu* = 1e-6 Pa s
//     mu0 = 100 Tb^(1/2)/sum_{i=0}^{3} H_i/Tb^i
//     mu1 = exp(rhob sum_{i=0}^{5} (1/Tb - 1)^i
//                    sum_{j=0}^{6} H_ij (rhob - 1)^j)
//     mu2 = 1: the critical enhancement is left out, as the release allows
//     for industrial use; it is significant only in a small region around
//     the critical point (T within a few K of 647.096 K, rho near
//     322 kg/m^3), far from region 1 (T <= 623.15 K), where mu2 = 1 is
//     therefore no approximation in practice.
//   viscosity(T, rho) accepts 253.15 K <= T <= 1173.15 K (the release's
//   temperature range, metastable supercooled liquid included) and
//   rho > 0; the release's pressure limits are not checked there (state()
//   stays in region 1, which lies inside them).
//
// Units: T [K], p [Pa], rho [kg/m^3], v [m^3/kg], c_f [1/Pa], mu [Pa s],
// h, u [J/kg], s, cp, cv [J/(kg K)], w [m/s].
//
// References:
//   IAPWS R7-97(2012), Revised Release on the IAPWS Industrial Formulation
//     1997 for the Thermodynamic Properties of Water and Steam (2007; rev.
//     2012); W. Wagner et al., J. Eng. Gas Turbines Power 122 (2000)
//     150-182, doi:10.1115/1.483186.
//   IAPWS R12-08, Release on the IAPWS Formulation 2008 for the Viscosity
//     of Ordinary Water Substance (2008); M.L. Huber et al., J. Phys. Chem.
//     Ref. Data 38 (2009) 101-125, doi:10.1063/1.3088050.
#pragma once

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace bpm
{
namespace correlations
{
namespace water
{

// * * * * * * * * * * * * * * * * Constants * * * * * * * * * * * * * * * //

constexpr double R = 461.526;          //!< IF97 gas constant [J/(kg K)]
constexpr double Tc = 647.096;         //!< critical temperature [K]
constexpr double rhoc = 322.0;         //!< critical density [kg/m^3]

//- Region 1 limits
constexpr double TminRegion1 = 273.15;      //!< [K]
constexpr double TmaxRegion1 = 623.15;      //!< [K]
constexpr double pMaxRegion1 = 100e6;       //!< [Pa]

//- Temperature range of the viscosity formulation [K]
constexpr double TminViscosity = 253.15;
constexpr double TmaxViscosity = 1173.15;


namespace if97
{

constexpr double pStar = 16.53e6;      //!< [Pa]
constexpr double TStar = 1386.0;       //!< [K]
constexpr int nTerms = 34;

// Table 2
constexpr int I[nTerms] =
{
    0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1, 2, 2, 2, 2, 2, 3, 3, 3, 4, 4,
    4, 5, 8, 8, 21, 23, 29, 30, 31, 32
};
constexpr int J[nTerms] =
{
    -2, -1, 0, 1, 2, 3, 4, 5, -9, -7, -1, 0, 1, 3, -3, 0, 1, 3, 17, -4, 0,
    6, -5, -2, 10, -8, -11, -6, -29, -31, -38, -39, -40, -41
};
constexpr double n[nTerms] =
{
     0.14632971213167,     -0.84548187169114,    -0.37563603672040e1,
     0.33855169168385e1,   -0.95791963387872,     0.15772038513228,
    -0.16616417199501e-1,   0.81214629983568e-3,  0.28319080123804e-3,
    -0.60706301565874e-3,  -0.18990068218419e-1, -0.32529748770505e-1,
    -0.21841717175414e-1,  -0.52838357969930e-4, -0.47184321073267e-3,
    -0.30001780793026e-3,   0.47661393906987e-4, -0.44141845330846e-5,
    -0.72694996297594e-15, -0.31679644845054e-4, -0.28270797985312e-5,
    -0.85205128120103e-9,  -0.22425281908000e-5, -0.65171222895601e-6,
    -0.14341729937924e-12, -0.40516996860117e-6, -0.12734301741641e-8,
    -0.17424871230634e-9,  -0.68762131295531e-18, 0.14478307828521e-19,
     0.26335781662795e-22, -0.11947622640071e-22, 0.18228094581404e-23,
    -0.93537087292458e-25
};

//- gamma and its derivatives at (pi, tau)
struct Gibbs
{
    double g, gp, gpp, gt, gtt, gpt;
};

//- withTau: also gamma, gamma_tau, gamma_tautau, gamma_pitau (else zero)
inline Gibbs gibbs(double pi, double tau, bool withTau = true)
{
    const double a = 7.1 - pi;
    const double b = tau - 1.222;
    // a^k, k = 0..32; b^k, k = -43..17 (stored at k + 43)
    double aPow[33];
    aPow[0] = 1.0;
    for (int k = 1; k <= 32; ++k)
    {
        aPow[k] = aPow[k - 1]*a;
    }
    double bPow[61];
    bPow[43] = 1.0;
    for (int k = 1; k <= 17; ++k)
    {
        bPow[43 + k] = bPow[43 + k - 1]*b;
    }
    const double bInv = 1.0/b;
    for (int k = 1; k <= 43; ++k)
    {
        bPow[43 - k] = bPow[43 - k + 1]*bInv;
    }

    Gibbs G{0, 0, 0, 0, 0, 0};
    for (int i = 0; i < nTerms; ++i)
    {
        const int Ii = I[i];
        const int Ji = J[i];
        const double bJ = bPow[43 + Ji];
        if (Ii >= 1)
        {
            G.gp -= n[i]*Ii*aPow[Ii - 1]*bJ;
        }
        if (Ii >= 2)
        {
            G.gpp += n[i]*Ii*(Ii - 1)*aPow[Ii - 2]*bJ;
        }
        if (withTau)
        {
            const double bJ1 = bPow[43 + Ji - 1];
            G.g += n[i]*aPow[Ii]*bJ;
            G.gt += n[i]*aPow[Ii]*Ji*bJ1;
            G.gtt += n[i]*aPow[Ii]*Ji*(Ji - 1)*bPow[43 + Ji - 2];
            if (Ii >= 1)
            {
                G.gpt -= n[i]*Ii*aPow[Ii - 1]*Ji*bJ1;
            }
        }
    }
    return G;
}

//- Saturation pressure, region 4 (Eq. 30) [Pa], 273.15 K <= T <= 647.096 K
inline double saturationPressure(double T)
{
    constexpr double n1 = 0.11670521452767e4;
    constexpr double n2 = -0.72421316703206e6;
    constexpr double n3 = -0.17073846940092e2;
    constexpr double n4 = 0.12020824702470e5;
    constexpr double n5 = -0.32325550322333e7;
    constexpr double n6 = 0.14915108613530e2;
    constexpr double n7 = -0.48232657361591e4;
    constexpr double n8 = 0.40511340542057e6;
    constexpr double n9 = -0.23855557567849;
    constexpr double n10 = 0.65017534844798e3;
    const double th = T + n9/(T - n10);
    const double A = th*th + n1*th + n2;
    const double B = n3*th*th + n4*th + n5;
    const double C = n6*th*th + n7*th + n8;
    const double x = 2.0*C/(-B + std::sqrt(B*B - 4.0*A*C));
    return 1e6*x*x*x*x;
}

//- "T = ... K, p = ... Pa" for messages
inline std::string stateString(double T, double p)
{
    char buf[96];
    std::snprintf(buf, sizeof(buf), "T = %.10g K, p = %.10g Pa", T, p);
    return buf;
}

} // namespace if97


// * * * * * * * * * * * * * * * Public interface * * * * * * * * * * * * * //

//- Fluid state of the CFD-DEM solver
struct State
{
    double rho;     //!< density [kg/m^3]
    double cf;      //!< isothermal compressibility (1/rho)(drho/dp)_T [1/Pa]
    double mu;      //!< dynamic viscosity [Pa s]
};

//- Region 1 properties at (T, p)
struct Properties
{
    double v;       //!< [m^3/kg]
    double cf;      //!< [1/Pa]
    double h;       //!< [J/kg]
    double u;       //!< [J/kg]
    double s;       //!< [J/(kg K)]
    double cp;      //!< [J/(kg K)]
    double cv;      //!< [J/(kg K)]
    double w;       //!< speed of sound [m/s]
};

//- Saturation pressure p_s(T) [Pa] (IF97 region 4)
inline double saturationPressure(double T)
{
    return if97::saturationPressure(T);
}

//- Is (T, p) in IF97 region 1 (273.15 K <= T <= 623.15 K,
//  p_s(T) <= p <= 100 MPa)? why: the reason if not
inline bool inRange(double T, double p, std::string* why = nullptr)
{
    const char* reason = nullptr;
    if (!(std::isfinite(T) && std::isfinite(p)))
    {
        reason = "not a finite number";
    }
    else if (T < TminRegion1)
    {
        reason = "T below 273.15 K, the lower end of IF97 region 1";
    }
    else if (T > TmaxRegion1)
    {
        reason = "T above 623.15 K, the upper end of IF97 region 1"
            " (the compressed liquid, the only region this model covers)";
    }
    else if (p > pMaxRegion1)
    {
        reason = "p above 100 MPa, the upper end of IF97 region 1";
    }
    else if (!(p >= if97::saturationPressure(T)))
    {
        reason = "p below the saturation pressure: steam (IF97 region 2),"
            " outside this liquid-water model";
    }
    if (reason && why)
    {
        *why = if97::stateString(T, p) + ": " + reason;
        if (std::isfinite(T) && T >= TminRegion1 && T <= TmaxRegion1)
        {
            char buf[64];
            std::snprintf
            (
                buf, sizeof(buf), " (p_s = %.10g Pa)",
                if97::saturationPressure(T)
            );
            *why += buf;
        }
    }
    return !reason;
}

//- Region 1 properties at (T, p); throws std::domain_error outside
inline Properties properties(double T, double p)
{
    std::string why;
    if (!inRange(T, p, &why))
    {
        throw std::domain_error("water::properties (IF97 region 1): " + why);
    }
    const double pi = p/if97::pStar;
    const double tau = if97::TStar/T;
    const if97::Gibbs G = if97::gibbs(pi, tau);
    Properties P;
    const double RT = R*T;
    P.v = RT/p*pi*G.gp;
    P.cf = -pi*G.gpp/(p*G.gp);
    P.h = RT*tau*G.gt;
    P.u = RT*(tau*G.gt - pi*G.gp);
    P.s = R*(tau*G.gt - G.g);
    P.cp = -R*tau*tau*G.gtt;
    const double x = G.gp - tau*G.gpt;
    P.cv = R*(-tau*tau*G.gtt + x*x/G.gpp);
    P.w = std::sqrt(RT*G.gp*G.gp/(x*x/(tau*tau*G.gtt) - G.gpp));
    return P;
}

//- Density [kg/m^3] at (T, p) in region 1; throws std::domain_error outside
inline double density(double T, double p)
{
    std::string why;
    if (!inRange(T, p, &why))
    {
        throw std::domain_error("water::density (IF97 region 1): " + why);
    }
    const double pi = p/if97::pStar;
    const if97::Gibbs G = if97::gibbs(pi, if97::TStar/T, false);
    return p/(R*T*pi*G.gp);
}

//- Viscosity [Pa s] at T [K] and rho [kg/m^3], IAPWS 2008 with mu2 = 1.
//  Throws std::domain_error outside 253.15 K <= T <= 1173.15 K or for
//  rho <= 0
inline double viscosity(double T, double rho)
{
    if
    (
        !(std::isfinite(T) && T >= TminViscosity && T <= TmaxViscosity)
     || !(std::isfinite(rho) && rho > 0)
    )
    {
        throw std::domain_error
        (
            "water::viscosity (IAPWS 2008): T = " + std::to_string(T)
          + " K, rho = " + std::to_string(rho) + " kg/m^3 outside"
            " 253.15 K <= T <= 1173.15 K, rho > 0"
        );
    }
    constexpr double H0[4] = {1.67752, 2.20462, 0.6366564, -0.241605};
    constexpr double H1[6][7] =
    {
        { 5.20094e-1,  2.22531e-1, -2.81378e-1,  1.61913e-1, -3.25372e-2,
          0.0,         0.0},
        { 8.50895e-2,  9.99115e-1, -9.06851e-1,  2.57399e-1,  0.0,
          0.0,         0.0},
        {-1.08374,     1.88797,    -7.72479e-1,  0.0,         0.0,
          0.0,         0.0},
        {-2.89555e-1,  1.26613,    -4.89837e-1,  0.0,         6.98452e-2,
          0.0,        -4.35673e-3},
        { 0.0,         0.0,        -2.57040e-1,  0.0,         0.0,
          8.72102e-3,  0.0},
        { 0.0,         1.20573e-1,  0.0,         0.0,         0.0,
          0.0,        -5.93264e-4}
    };
    const double Tb = T/Tc;
    const double rb = rho/rhoc;
    const double iT = 1.0/Tb;
    const double mu0 =
        100.0*std::sqrt(Tb)/(H0[0] + iT*(H0[1] + iT*(H0[2] + iT*H0[3])));
    const double x = iT - 1.0;
    const double y = rb - 1.0;
    double sum = 0.0;
    double xi = 1.0;
    for (int i = 0; i < 6; ++i)
    {
        double inner = 0.0;
        for (int j = 6; j >= 0; --j)
        {
            inner = inner*y + H1[i][j];
        }
        sum += xi*inner;
        xi *= x;
    }
    const double mu1 = std::exp(rb*sum);
    return 1e-6*mu0*mu1;
}

//- rho, c_f and mu at (T, p) in region 1. Throws std::domain_error (naming
//  T and p) outside region 1
inline State state(double T, double p)
{
    std::string why;
    if (!inRange(T, p, &why))
    {
        throw std::domain_error("water::state (IF97 region 1): " + why);
    }
    const double pi = p/if97::pStar;
    const if97::Gibbs G = if97::gibbs(pi, if97::TStar/T, false);
    const double rho = p/(R*T*pi*G.gp);
    const double cf = -pi*G.gpp/(p*G.gp);
    return {rho, cf, viscosity(T, rho)};
}

} // namespace water
} // namespace correlations
} // namespace bpm
