// CO2SpanWagner: the reference equation of state of carbon dioxide, Span &
// Wagner (1996), with the density solver rho(T, p), the isothermal
// compressibility, and (with CO2Fenghour.hpp) the viscosity: the fluid
// state (rho, c_f, mu) that the CFD-DEM solver needs per cell.
//
// A pure formula (no OpenFOAM, no libdem). The reduced Helmholtz energy
//
//     a(rho, T)/(R T) = phi(delta, tau) = phi0(delta, tau) + phir(delta, tau)
//     delta = rho/rho_c,  tau = T_c/T
//
//   ideal part (Eq. 6.3, Table 27):
//     phi0 = ln delta + a1 + a2 tau + a3 ln tau
//          + sum_{i=4}^{8} a_i ln(1 - exp(-theta_i tau))
//
//   residual part (Eq. 6.5, Table 31), 42 terms:
//     i = 1..7    n_i delta^d_i tau^t_i                       (polynomial)
//     i = 8..34   n_i delta^d_i tau^t_i exp(-delta^c_i)       (exponential)
//     i = 35..39  n_i delta^d_i tau^t_i
//                 exp(-alpha_i (delta - eps_i)^2 - beta_i (tau - gamma_i)^2)
//                                                             (Gaussian)
//     i = 40..42  n_i Delta^b_i delta psi                     (non-analytic)
//       Delta = theta^2 + B_i ((delta - 1)^2)^a_i
//       theta = (1 - tau) + A_i ((delta - 1)^2)^(1/(2 beta_i))
//       psi   = exp(-C_i (delta - 1)^2 - D_i (tau - 1)^2)
//
//   from which (phi_x = d phi/dx):
//     p     = rho R T (1 + delta phir_delta)
//     dp/drho|T = R T (1 + 2 delta phir_delta + delta^2 phir_deltadelta)
//     c_f   = (1/rho)(d rho/d p)_T = 1/(rho dp/drho|T)
//     cv    = -R tau^2 (phi0_tautau + phir_tautau)
//     cp    = cv + R (1 + delta phir_delta - delta tau phir_deltatau)^2
//                   /(1 + 2 delta phir_delta + delta^2 phir_deltadelta)
//     w^2   = R T [1 + 2 delta phir_delta + delta^2 phir_deltadelta
//             - (1 + delta phir_delta - delta tau phir_deltatau)^2
//               /(tau^2 (phi0_tautau + phir_tautau))]
//     h     = R T (1 + tau (phi0_tau + phir_tau) + delta phir_delta)
//     s     = R (tau (phi0_tau + phir_tau) - phi0 - phir)
//     g     = R T (1 + phi0 + phir + delta phir_delta)
//   (h and s with Span-Wagner's reference: h = 0, s = 0 for the ideal gas at
//   298.15 K and 0.101325 MPa.)
//
// Constants: T_c = 304.1282 K, rho_c = 467.6 kg/m^3, p_c = 7.3773 MPa,
// R = 188.9241 J/(kg K); triple point T_t = 216.592 K, p_t = 0.51795 MPa.
//
// density(T, p): Newton on ln p(rho) = ln p inside a bracket in which p(rho) is
// monotone, with bisection whenever a Newton step leaves the bracket:
//   T >= T_c: [0, 1700 kg/m^3] (one root).
//   T <  T_c: the stable phase. p_sat from the ancillary Eq. 3.13 chooses
//     liquid, [rho'(T), 1700], or vapour, [0, rho''(T)], the saturated
//     densities from the ancillaries Eq. 3.14-3.15. Within 1 % of the
//     ancillary p_sat (the ancillaries differ from the equation's own
//     saturation state by up to 1e-5 in p and 0.2 % in rho at 304 K) the
//     saturation state is solved from the equation of state itself (equal
//     pressure and Gibbs energy of the two phases, Akasaka's Newton method)
//     and p is compared with that p_sat: the stable phase of the equation
//     of state, not of the ancillary.
//   The Newton iteration is on ln p (nearly linear in rho for the gas,
//   less overshoot on the convex liquid isotherm). Convergence: Newton step
//   below 1e-12 rho or |p(rho) - p| <= 1e-13 p (typically 3-7 evaluations
//   of phir_delta, phir_deltadelta), checked afterwards as |p(rho) - p| <=
//   1e-9 p or <= 1e-9 rho dp/drho; anything else is a std::domain_error
//   naming T and p.
//
// Range of the equation (paper): 216.592 K <= T <= 1100 K,
// p <= 800 MPa, fluid only: p at most the melting pressure (Eq. 3.10),
//     p_m/p_t = 1 + 1955.5390 (T/T_t - 1) + 2055.4593 (T/T_t - 1)^2,
// and, below T_t, the solid. Uncertainty in density (paper's abstract)
// 0.03-0.05 % up to 30 MPa and 523 K, larger near the critical point (see
// doc/models/fluidProperties.md).
//
// state(T, p) (rho, c_f, mu) needs the viscosity as well and so has the
// intersection of the two ranges: 216.592 K <= T <= 1100 K, p <= 300 MPa
// (p <= 30 MPa above 1000 K), below the melting pressure; inRange() checks
// that range.
//
// Units: T [K], p [Pa], rho [kg/m^3], c_f [1/Pa], mu [Pa s], cv, cp, s
// [J/(kg K)], h, u [J/kg], w [m/s].
//
// References:
//   R. Span, W. Wagner, A new equation of state for carbon dioxide covering
//     the fluid region from the triple-point temperature to 1100 K at
//     pressures up to 800 MPa, J. Phys. Chem. Ref. Data 25 (1996)
//     1509-1596, doi:10.1063/1.555991.
//   H. Akasaka, A reliable and useful method to determine the saturation
//     state from Helmholtz energy equations of state, J. Therm. Sci. Tech.
//     3 (2008) 442-451, doi:10.1299/jtst.3.442.
#pragma once

#include "CO2Fenghour.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace bpm
{
namespace correlations
{
namespace co2
{

// * * * * * * * * * * * * * * * * Constants * * * * * * * * * * * * * * * //

constexpr double Tc = 304.1282;        //!< critical temperature [K]
constexpr double rhoc = 467.6;         //!< critical density [kg/m^3]
constexpr double pc = 7.3773e6;        //!< critical pressure [Pa]
constexpr double R = 188.9241;         //!< specific gas constant [J/(kg K)]
constexpr double Tt = 216.592;         //!< triple-point temperature [K]
constexpr double pt = 0.51795e6;       //!< triple-point pressure [Pa]

constexpr double TminEos = Tt;         //!< range of the EOS [K]
constexpr double TmaxEos = 1100.0;
constexpr double pMaxEos = 800e6;      //!< [Pa]


namespace spanWagner
{

// Table 27: ideal part
constexpr double a0[9] =
{
    0.0, 8.37304456, -3.70454304, 2.50000000,
    1.99427042, 0.62105248, 0.41195293, 1.04028922, 0.08327678
};
constexpr double theta0[9] =
{
    0.0, 0.0, 0.0, 0.0,
    3.15163, 6.11190, 6.77708, 11.32384, 27.08792
};

// Table 31: residual part, terms 1-7 (polynomial) and 8-34 (exponential)
constexpr int nPoly = 7;
constexpr int nExp = 27;
constexpr int nGauss = 5;
constexpr int nNonAnalytic = 3;

constexpr double nPE[nPoly + nExp] =
{
     0.38856823203161,    0.29385475942740e1, -0.55867188534934e1,
    -0.76753199592477,    0.31729005580416,    0.54803315897767,
     0.12279411220335,
     0.21658961543220e1,  0.15841735109724e1, -0.23132705405503,
     0.58116916431436e-1, -0.55369137205382,   0.48946615909422,
    -0.24275739843501e-1,  0.62494790501678e-1, -0.12175860225246,
    -0.37055685270086,   -0.16775879700426e-1, -0.11960736637987,
    -0.45619362508778e-1,  0.35612789270346e-1, -0.74427727132052e-2,
    -0.17395704902432e-2, -0.21810121289527e-1,  0.24332166559236e-1,
    -0.37440133423463e-1,  0.14338715756878,   -0.13491969083286,
    -0.23151225053480e-1,  0.12363125492901e-1,  0.21058321972940e-2,
    -0.33958519026368e-3,  0.55993651771592e-2, -0.30335118055646e-3
};
constexpr int dPE[nPoly + nExp] =
{
    1, 1, 1, 1, 2, 2, 3,
    1, 2, 4, 5, 5, 5, 6, 6, 6, 1, 1, 4, 4, 4, 7, 8, 2, 3, 3, 5, 5, 6, 7,
    8, 10, 4, 8
};
constexpr double tPE[nPoly + nExp] =
{
    0.0, 0.75, 1.0, 2.0, 0.75, 2.0, 0.75,
    1.5, 1.5, 2.5, 0.0, 1.5, 2.0, 0.0, 1.0, 2.0, 3.0, 6.0, 3.0, 6.0, 8.0,
    6.0, 0.0, 7.0, 12.0, 16.0, 22.0, 24.0, 16.0, 24.0, 8.0, 2.0, 28.0, 14.0
};
//- c_i of the exponential terms 8-34 (0 for the polynomial terms)
constexpr int cPE[nPoly + nExp] =
{
    0, 0, 0, 0, 0, 0, 0,
    1, 1, 1, 1, 1, 1, 1, 1, 1, 2, 2, 2, 2, 2, 2, 2, 3, 3, 3, 4, 4, 4, 4,
    4, 4, 5, 6
};

// Terms 35-39 (Gaussian); eps_i = 1 for all five
constexpr double nG[nGauss] =
{
    -0.21365488688320e3, 0.26641569149272e5, -0.24027212204557e5,
    -0.28341603423999e3, 0.21247284400179e3
};
constexpr int dG[nGauss] = {2, 2, 2, 3, 3};
constexpr double tG[nGauss] = {1.0, 0.0, 1.0, 3.0, 3.0};
constexpr double alphaG[nGauss] = {25.0, 25.0, 25.0, 15.0, 20.0};
constexpr double betaG[nGauss] = {325.0, 300.0, 300.0, 275.0, 275.0};
constexpr double gammaG[nGauss] = {1.16, 1.19, 1.19, 1.25, 1.22};

// Terms 40-42 (non-analytic); beta_i = 0.3, A_i = 0.7, D_i = 275 for all
constexpr double nNA[nNonAnalytic] =
{
    -0.66642276540751, 0.72608632349897, 0.55068668612842e-1
};
constexpr double aNA[nNonAnalytic] = {3.5, 3.5, 3.0};
constexpr double bNA[nNonAnalytic] = {0.875, 0.925, 0.875};
constexpr double BNA[nNonAnalytic] = {0.3, 0.3, 1.0};
constexpr double CNA[nNonAnalytic] = {10.0, 10.0, 12.5};
constexpr double betaNA = 0.3;
constexpr double ANA = 0.7;
constexpr double DNA = 275.0;


//- The parts of phir that depend on tau alone, computed once per
//  temperature (a density solve evaluates phir at one tau many times)
struct TauTerms
{
    double tau;
    double nTauPE[nPoly + nExp];   //!< n_i tau^t_i
    double nTauG[nGauss];          //!< n_i tau^t_i exp(-beta_i (tau-gamma_i)^2)
    double tauG[nGauss];           //!< t_i - 2 beta_i tau (tau - gamma_i)
    double psiTau;                 //!< exp(-D (tau - 1)^2)

    explicit TauTerms(double tauIn)
    :
        tau(tauIn)
    {
        const double sqrtTau = std::sqrt(tau);
        const double tau14 = std::sqrt(sqrtTau);     // tau^0.25
        for (int i = 0; i < nPoly + nExp; ++i)
        {
            // t_i are multiples of 0.25: integer part by multiplication
            const double t = tPE[i];
            const int whole = int(t);
            double v = 1.0;
            for (int k = 0; k < whole; ++k)
            {
                v *= tau;
            }
            const double frac = t - whole;
            if (frac == 0.5)
            {
                v *= sqrtTau;
            }
            else if (frac == 0.75)
            {
                v *= sqrtTau*tau14;
            }
            else if (frac == 0.25)
            {
                v *= tau14;
            }
            nTauPE[i] = nPE[i]*v;
        }
        for (int i = 0; i < nGauss; ++i)
        {
            const double dt = tau - gammaG[i];
            double v = 1.0;
            for (int k = 0; k < int(tG[i]); ++k)
            {
                v *= tau;
            }
            nTauG[i] = nG[i]*v*std::exp(-betaG[i]*dt*dt);
            tauG[i] = tG[i] - 2.0*betaG[i]*tau*dt;
        }
        psiTau = std::exp(-DNA*(tau - 1.0)*(tau - 1.0));
    }
};


//- phir and its derivatives in reduced form:
//  phi = phir, d = delta phir_delta, dd = delta^2 phir_deltadelta,
//  t = tau phir_tau, tt = tau^2 phir_tautau, dt = delta tau phir_deltatau
struct Residual
{
    double phi, d, dd, t, tt, dt;
};


//- phir at (delta, tau). WithTau: also the tau derivatives (t, tt, dt);
//  without, they are left at zero (the density solver needs d and dd only)
template<bool WithTau>
inline Residual residual(double delta, const TauTerms& T)
{
    Residual r{0, 0, 0, 0, 0, 0};

    // delta^k, k = 0..10, and exp(-delta^c), c = 1..6
    double dPow[11];
    dPow[0] = 1.0;
    for (int k = 1; k <= 10; ++k)
    {
        dPow[k] = dPow[k - 1]*delta;
    }
    double eDc[7];
    eDc[0] = 1.0;
    for (int c = 1; c <= 6; ++c)
    {
        eDc[c] = std::exp(-dPow[c]);
    }

    // Polynomial and exponential terms
    for (int i = 0; i < nPoly + nExp; ++i)
    {
        const int d = dPE[i];
        const int c = cPE[i];
        const double Dc = c ? dPow[c] : 0.0;
        const double phi = T.nTauPE[i]*dPow[d]*eDc[c];
        const double k1 = d - c*Dc;                   // delta phi_d/phi
        r.phi += phi;
        r.d += k1*phi;
        r.dd += (k1*(k1 - 1.0) - c*c*Dc)*phi;
        if (WithTau)
        {
            const double t = tPE[i];
            r.t += t*phi;
            r.tt += t*(t - 1.0)*phi;
            r.dt += t*k1*phi;
        }
    }

    // Gaussian terms (eps = 1). Every exp(-alpha x) and exp(-C x) of the
    // Gaussian and non-analytic terms is a power of e5 = exp(-5 x)
    const double dm1 = delta - 1.0;
    const double x = dm1*dm1;
    const double e5 = std::exp(-5.0*x);
    const double e10 = e5*e5;
    const double e15 = e10*e5;
    const double e20 = e10*e10;
    const double e25 = e20*e5;
    const double eAlpha[nGauss] = {e25, e25, e25, e15, e20};
    const double eC[nNonAnalytic] = {e10, e10, e10*std::sqrt(e5)};
    for (int i = 0; i < nGauss; ++i)
    {
        const double a = alphaG[i];
        const int d = dG[i];
        const double phi = T.nTauG[i]*dPow[d]*eAlpha[i];
        const double k1 = d - 2.0*a*delta*dm1;        // delta phi_d/phi
        r.phi += phi;
        r.d += k1*phi;
        r.dd += (k1*k1 - d - 2.0*a*delta*delta)*phi;
        if (WithTau)
        {
            const double kt = T.tauG[i];               // tau phi_t/phi
            const double tau = T.tau;
            r.t += kt*phi;
            r.tt += (kt*kt - tG[i] - 2.0*betaG[i]*tau*tau)*phi;
            r.dt += k1*kt*phi;
        }
    }

    // Non-analytic terms. With x = (delta - 1)^2 and q = 1/(2 beta):
    //   dDelta/ddelta = (delta-1) g,  g = A theta (2/beta) x^(q-1)
    //                                   + 2 B a x^(a-1)
    //   d2Delta/ddelta2 = g + 2 A^2/beta^2 x^(2q-1)
    //                   + 4 A theta (q-1)/beta x^(q-1) + 4 B a (a-1) x^(a-1)
    // (all powers of x non-negative: finite at delta = 1)
    {
        const double q = 0.5/betaNA;
        const double xq1 = std::cbrt(x*x);          // x^(q-1), q - 1 = 2/3
        const double xq = x*xq1;
        const double tau = T.tau;
        const double theta = (1.0 - tau) + ANA*xq;
        const double tm1 = tau - 1.0;
        for (int i = 0; i < nNonAnalytic; ++i)
        {
            const double a = aNA[i];
            const double b = bNA[i];
            const double B = BNA[i];
            const double C = CNA[i];
            // x^(a-1) for a = 3.5 or 3
            const double xa1 = (a == 3.0) ? x*x : x*x*std::sqrt(x);
            const double xa = x*xa1;
            const double Delta = theta*theta + B*xa;
            if (!(Delta > 0.0))
            {
                continue;   // delta = tau = 1 exactly: the term and its
                            // delta derivatives vanish (Delta^b, b > 0)
            }
            const double g = ANA*theta*(2.0/betaNA)*xq1 + 2.0*B*a*xa1;
            const double dD = dm1*g;
            const double ddD =
                g + 2.0*ANA*ANA/(betaNA*betaNA)*xq1*xq
              + 4.0*ANA*theta*(q - 1.0)/betaNA*xq1
              + 4.0*B*a*(a - 1.0)*xa1;

            const double Db = std::pow(Delta, b);
            const double Db1 = Db/Delta;
            const double Db2 = Db1/Delta;
            const double dDb = b*Db1*dD;
            const double ddDb = b*(Db1*ddD + (b - 1.0)*Db2*dD*dD);

            const double psi = eC[i]*T.psiTau;
            const double psid = -2.0*C*dm1*psi;
            const double psidd = (2.0*C*x - 1.0)*2.0*C*psi;

            const double n = nNA[i];
            const double phi = n*Db*delta*psi;
            const double phid = n*(Db*(psi + delta*psid) + dDb*delta*psi);
            const double phidd =
                n*(Db*(2.0*psid + delta*psidd)
              + 2.0*dDb*(psi + delta*psid) + ddDb*delta*psi);
            r.phi += phi;
            r.d += delta*phid;
            r.dd += delta*delta*phidd;

            if (WithTau)
            {
                const double tDb = -2.0*theta*b*Db1;
                const double ttDb = 2.0*b*Db1 + 4.0*theta*theta*b*(b - 1.0)*Db2;
                const double dtDb =
                    -ANA*b*(2.0/betaNA)*Db1*dm1*xq1
                  - 2.0*theta*b*(b - 1.0)*Db2*dD;
                const double psit = -2.0*DNA*tm1*psi;
                const double psitt = (2.0*DNA*tm1*tm1 - 1.0)*2.0*DNA*psi;
                const double psidt = 4.0*C*DNA*dm1*tm1*psi;

                const double phit = n*delta*(tDb*psi + Db*psit);
                const double phitt =
                    n*delta*(ttDb*psi + 2.0*tDb*psit + Db*psitt);
                const double phidt =
                    n*(Db*(psit + delta*psidt) + delta*dDb*psit
                  + tDb*(psi + delta*psid) + dtDb*delta*psi);
                r.t += tau*phit;
                r.tt += tau*tau*phitt;
                r.dt += delta*tau*phidt;
            }
        }
    }
    return r;
}


//- phi0 and its tau derivatives: phi, t = tau phi0_tau, tt = tau^2 phi0_tautau
struct Ideal
{
    double phi, t, tt;
};

inline Ideal ideal(double delta, double tau)
{
    Ideal r{std::log(delta) + a0[1] + a0[2]*tau + a0[3]*std::log(tau),
            a0[2]*tau + a0[3], -a0[3]};
    for (int i = 4; i <= 8; ++i)
    {
        const double th = theta0[i]*tau;
        const double e = std::exp(-th);
        r.phi += a0[i]*std::log(1.0 - e);
        r.t += a0[i]*th*(1.0/(1.0 - e) - 1.0);
        r.tt -= a0[i]*th*th*e/((1.0 - e)*(1.0 - e));
    }
    return r;
}


// * * * * * * * * * * * * Ancillary equations (Sec. 3) * * * * * * * * * * //

//- Vapour pressure, Eq. 3.13 [Pa], T_t <= T <= T_c
inline double ancillarySaturationPressure(double T)
{
    const double th = 1.0 - T/Tc;
    const double s =
        -7.0602087*th + 1.9391218*std::pow(th, 1.5)
      - 1.6463597*th*th - 3.2995634*th*th*th*th;
    return pc*std::exp(Tc/T*s);
}

//- Saturated liquid density, Eq. 3.14 [kg/m^3]
inline double ancillaryLiquidDensity(double T)
{
    const double th = 1.0 - T/Tc;
    const double s =
        1.9245108*std::pow(th, 0.34) - 0.62385555*std::pow(th, 0.5)
      - 0.32731127*std::pow(th, 10.0/6.0) + 0.39245142*std::pow(th, 11.0/6.0);
    return rhoc*std::exp(s);
}

//- Saturated vapour density, Eq. 3.15 [kg/m^3]
inline double ancillaryVapourDensity(double T)
{
    const double th = 1.0 - T/Tc;
    const double s =
        -1.7074879*std::pow(th, 0.34) - 0.82274670*std::pow(th, 0.5)
      - 4.6008549*th - 10.111178*std::pow(th, 7.0/3.0)
      - 29.742252*std::pow(th, 14.0/3.0);
    return rhoc*std::exp(s);
}

//- Melting pressure, Eq. 3.10 [Pa], T >= T_t
inline double meltingPressure(double T)
{
    const double x = T/Tt - 1.0;
    return pt*(1.0 + 1955.5390*x + 2055.4593*x*x);
}


// * * * * * * * * * * * * * * Density solver * * * * * * * * * * * * * * * //

//- Upper end of every density bracket [kg/m^3]: p there exceeds 800 MPa
//  at every T of the range (the densest fluid state, 800 MPa on the
//  melting line near 328 K, is about 1500 kg/m^3)
constexpr double rhoBracketMax = 1700.0;

//- Outcome of a density solve; ok false: message says why
struct DensityResult
{
    double rho;            //!< [kg/m^3]
    double Jd;             //!< (dp/drho)_T/(R T) at rho [-]
    bool ok;
    const char* message;
    int evaluations;       //!< evaluations of phir (cost)
};

//- p/(rho_c R T) and its delta derivative at delta: the two quantities of
//  the solver, J = delta (1 + delta phir_d), J_delta = 1 + 2 d + dd
struct PressureTerms
{
    double J, Jd;
};

inline PressureTerms pressureTerms(double delta, const TauTerms& tt)
{
    const Residual r = residual<false>(delta, tt);
    return {delta*(1.0 + r.d), 1.0 + 2.0*r.d + r.dd};
}

//- Root of J(delta) = Jt in [lo, hi] (J(lo) < Jt < J(hi), J increasing on
//  the bracket) from the guess x: Newton, bisection when a step leaves the
//  bracket or J_delta <= 0
inline DensityResult solveBracketed
(
    const TauTerms& tt,
    double Jt,
    double lo,
    double hi,
    double x,
    int evaluations = 0
)
{
    if (!(x > lo && x < hi))
    {
        x = 0.5*(lo + hi);
    }
    const double lnJt = std::log(Jt);
    for (int it = 0; it < 150; ++it)
    {
        const PressureTerms P = pressureTerms(x, tt);
        ++evaluations;
        const double f = P.J - Jt;
        if (f < 0)
        {
            lo = x;
        }
        else
        {
            hi = x;
        }
        // Newton on ln J(delta) = ln Jt: nearly linear on the gas side
        // (J ~ delta), and it damps the overshoot on the convex liquid side
        // (after 60 steps bisection only: rounding-level cycling of Newton
        // steps where J_delta is tiny, next to the critical point, cannot
        // last)
        double xn = (P.Jd > 0 && P.J > 0 && it < 60)
            ? x - (std::log(P.J) - lnJt)*P.J/P.Jd : -1.0;
        const bool newton = xn >= lo && xn <= hi;
        if (!newton)
        {
            xn = 0.5*(lo + hi);
        }
        if
        (
            std::abs(f) <= 1e-13*Jt
         || (newton && std::abs(xn - x) <= 1e-12*x)
         || hi - lo <= 1e-15*hi
        )
        {
            // x is the root to 1e-12 (Newton) or the bracket collapsed:
            // check the residual, as pressure (1e-9 p) or, where p is a
            // small difference of large terms (cold liquid), as density
            // (1e-9 rho)
            if
            (
                !(P.Jd > 0)
             || !(std::abs(f) <= 1e-9*Jt || std::abs(f) <= 1e-9*x*P.Jd)
            )
            {
                return {x*rhoc, 0, false, "the density iteration converged"
                    " to a point where p(rho) differs from p", evaluations};
            }
            return {(newton ? xn : x)*rhoc, P.Jd, true, "", evaluations};
        }
        x = xn;
    }
    return {x*rhoc, 0, false, "no convergence of the density iteration"
        " in 150 steps", evaluations};
}

//- Saturation state from the equation of state at T < T_c: equal pressure
//  and Gibbs energy (Akasaka 2008), Newton in (delta', delta'') from the
//  ancillary densities
struct Saturation
{
    double p;            //!< [Pa]
    double rhoLiquid;    //!< [kg/m^3]
    double rhoVapour;    //!< [kg/m^3]
    bool ok;
    int evaluations;
};

inline Saturation saturationFromEos(const TauTerms& tt, double T)
{
    double dL = ancillaryLiquidDensity(T)/rhoc;
    double dV = ancillaryVapourDensity(T)/rhoc;
    int evaluations = 0;
    for (int it = 0; it < 100; ++it)
    {
        const Residual L = residual<false>(dL, tt);
        const Residual V = residual<false>(dV, tt);
        evaluations += 2;
        // J = delta (1 + delta phir_d), K = delta phir_d + phir + ln delta
        const double JL = dL*(1.0 + L.d), JV = dV*(1.0 + V.d);
        const double KL = L.d + L.phi + std::log(dL);
        const double KV = V.d + V.phi + std::log(dV);
        const double JdL = 1.0 + 2.0*L.d + L.dd, JdV = 1.0 + 2.0*V.d + V.dd;
        const double KdL = (2.0*L.d + L.dd + 1.0)/dL;
        const double KdV = (2.0*V.d + V.dd + 1.0)/dV;
        const double det = JdV*KdL - JdL*KdV;
        if (!(std::abs(det) > 0))
        {
            break;
        }
        const double FJ = JV - JL, FK = KV - KL;
        const double stepL = (FK*JdV - FJ*KdV)/det;
        const double stepV = (FK*JdL - FJ*KdL)/det;
        // Converged: equal pressure and Gibbs energy to 1e-12, or Newton
        // steps below 1e-11. Both are needed: near T_c the Jacobian is
        // near-singular and the steps stall at rounding/J_delta; at low T
        // J = delta (1 + delta phir_d) of the liquid is a small difference
        // and its rounding exceeds 1e-12 J
        if
        (
            (std::abs(FJ) <= 1e-12*JL && std::abs(FK) <= 1e-12)
         || (std::abs(stepL) <= 1e-11*dL && std::abs(stepV) <= 1e-11*dV)
        )
        {
            const bool ok =
                dL > dV*(1.0 + 1e-9) && JL > 0
             && std::abs(FJ) <= 1e-8*JL && std::abs(FK) <= 1e-8;
            return {JL*rhoc*R*T, dL*rhoc, dV*rhoc, ok, evaluations};
        }
        // Damped so that the phases keep their order and sign
        double s = 1.0;
        while
        (
            s > 1e-3
         && !(dL + s*stepL > dV + s*stepV && dV + s*stepV > 0)
        )
        {
            s *= 0.5;
        }
        dL += s*stepL;
        dV += s*stepV;
    }
    return {0, 0, 0, false, evaluations};
}

//- The stable root of p(rho, T) = p at T_t <= T (no range check here)
inline DensityResult solveDensity(double T, double p)
{
    const TauTerms tt(Tc/T);
    const double Jt = p/(rhoc*R*T);          // = delta (1 + delta phir_d)
    const double dMax = rhoBracketMax/rhoc;
    const double dIdeal = Jt;                // ideal-gas density / rho_c

    if (T >= Tc)
    {
        // One root. Guess: the ideal gas at low density; near and above the
        // critical density the bracket's bisection takes over
        return solveBracketed(tt, Jt, 0.0, dMax, std::min(dIdeal, 1.0));
    }

    const double psA = ancillarySaturationPressure(T);
    int evaluations = 0;
    if (std::abs(p - psA) > 0.01*psA)
    {
        if (p > psA)
        {
            // Liquid: the saturated liquid density is the bracket's lower
            // end if p there is below p (check: ancillary density error)
            const double dL = ancillaryLiquidDensity(T)/rhoc;
            const PressureTerms P = pressureTerms(dL, tt);
            ++evaluations;
            if (P.J > 0 && P.J < Jt && P.Jd > 0)
            {
                // Guess: the first (ln J) Newton step from dL
                return solveBracketed
                (
                    tt, Jt, dL, dMax,
                    dL - std::log(P.J/Jt)*P.J/P.Jd, evaluations
                );
            }
        }
        else
        {
            const double dV = ancillaryVapourDensity(T)/rhoc;
            const PressureTerms P = pressureTerms(dV, tt);
            ++evaluations;
            if (P.J > Jt && P.Jd > 0)
            {
                return solveBracketed
                (
                    tt, Jt, 0.0, dV, std::min(dIdeal, dV), evaluations
                );
            }
        }
    }

    // Close to saturation (or the ancillary bracket failed): the saturation
    // state of the equation of state decides the phase
    const Saturation s = saturationFromEos(tt, T);
    evaluations += s.evaluations;
    if (!s.ok)
    {
        return {0, 0, false, "no convergence of the saturation state",
            evaluations};
    }
    if (p >= s.p)
    {
        const double dL = s.rhoLiquid/rhoc;
        return solveBracketed(tt, Jt, dL, dMax, dL*(1.0 + 1e-6),
            evaluations);
    }
    const double dV = s.rhoVapour/rhoc;
    return solveBracketed(tt, Jt, 0.0, dV, std::min(dIdeal, dV),
        evaluations);
}

//- "T = ... K, p = ... Pa" for messages
inline std::string stateString(double T, double p)
{
    char buf[96];
    std::snprintf(buf, sizeof(buf), "T = %.10g K, p = %.10g Pa", T, p);
    return buf;
}

} // namespace spanWagner


// * * * * * * * * * * * * * * * Public interface * * * * * * * * * * * * * //

//- Fluid state of the CFD-DEM solver
struct State
{
    double rho;     //!< density [kg/m^3]
    double cf;      //!< isothermal compressibility (1/rho)(drho/dp)_T [1/Pa]
    double mu;      //!< dynamic viscosity [Pa s]
};

//- Thermodynamic properties at (T, rho) from the equation of state
struct Properties
{
    double p;       //!< [Pa]
    double cf;      //!< [1/Pa]
    double cv;      //!< [J/(kg K)]
    double cp;      //!< [J/(kg K)]
    double w;       //!< speed of sound [m/s]
    double h;       //!< [J/kg]
    double u;       //!< [J/kg]
    double s;       //!< [J/(kg K)]
    double g;       //!< Gibbs energy [J/kg]
};

//- Is (T, p) inside the range of the equation of state (216.592 K <= T <=
//  1100 K, 0 < p <= 800 MPa, below the melting pressure)? why: the reason
//  if not
inline bool inRangeEos(double T, double p, std::string* why = nullptr)
{
    const char* reason = nullptr;
    if (!(std::isfinite(T) && std::isfinite(p)))
    {
        reason = "not a finite number";
    }
    else if (T < TminEos)
    {
        reason = "T below the triple point 216.592 K (solid CO2;"
            " Span-Wagner's range is 216.592-1100 K)";
    }
    else if (T > TmaxEos)
    {
        reason = "T above 1100 K, the upper end of Span-Wagner's range";
    }
    else if (!(p > 0))
    {
        reason = "p not positive";
    }
    else if (p > pMaxEos)
    {
        reason = "p above 800 MPa, the upper end of Span-Wagner's range";
    }
    else if (p > spanWagner::meltingPressure(T))
    {
        reason = "p above the melting pressure (solid CO2)";
    }
    if (reason && why)
    {
        *why = spanWagner::stateString(T, p) + ": " + reason;
    }
    return !reason;
}

//- Is (T, p) inside the range of state() (density and viscosity):
//  216.592 K <= T <= 1100 K, 0 < p <= 300 MPa (30 MPa above 1000 K), below
//  the melting pressure? why: the reason if not
inline bool inRange(double T, double p, std::string* why = nullptr)
{
    if (!inRangeEos(T, p, why))
    {
        return false;
    }
    const double pMax = T <= 1000.0
        ? fenghour::pMaxBelow1000K : fenghour::pMaxAbove1000K;
    if (p > pMax)
    {
        if (why)
        {
            *why = spanWagner::stateString(T, p) + ": p above "
              + (T <= 1000.0 ? "300 MPa" : "30 MPa (T > 1000 K)")
              + ", the range of the viscosity correlation (Fenghour 1998)";
        }
        return false;
    }
    return true;
}

//- Pressure p(T, rho) [Pa]. Throws std::domain_error for T outside
//  216.592-1100 K or a negative or non-finite density
inline double pressure(double T, double rho)
{
    if
    (
        !(std::isfinite(T) && T >= TminEos && T <= TmaxEos)
     || !(std::isfinite(rho) && rho >= 0)
    )
    {
        throw std::domain_error
        (
            "co2::pressure (Span-Wagner 1996): T = " + std::to_string(T)
          + " K, rho = " + std::to_string(rho) + " kg/m^3 outside"
            " 216.592 K <= T <= 1100 K, rho >= 0"
        );
    }
    if (rho == 0)
    {
        return 0;
    }
    const spanWagner::TauTerms tt(Tc/T);
    const spanWagner::Residual r =
        spanWagner::residual<false>(rho/rhoc, tt);
    return rho*R*T*(1.0 + r.d);
}

//- All properties at (T, rho) from the equation of state (no range check
//  beyond T > 0, rho > 0: used to reproduce the paper's tables)
inline Properties properties(double T, double rho)
{
    const double tau = Tc/T;
    const double delta = rho/rhoc;
    const spanWagner::TauTerms tt(tau);
    const spanWagner::Residual r = spanWagner::residual<true>(delta, tt);
    const spanWagner::Ideal i0 = spanWagner::ideal(delta, tau);
    Properties P;
    const double Jd = 1.0 + 2.0*r.d + r.dd;
    const double cross = 1.0 + r.d - r.dt;
    P.p = rho*R*T*(1.0 + r.d);
    P.cf = 1.0/(rho*R*T*Jd);
    P.cv = -R*(i0.tt + r.tt);
    P.cp = P.cv + R*cross*cross/Jd;
    P.w = std::sqrt(R*T*(Jd - cross*cross/(i0.tt + r.tt)));
    P.u = R*T*(i0.t + r.t);
    P.h = R*T*(1.0 + i0.t + r.t + r.d);
    P.s = R*(i0.t + r.t - i0.phi - r.phi);
    P.g = R*T*(1.0 + i0.phi + r.phi + r.d);
    return P;
}

//- Isothermal compressibility c_f = 1/(rho dp/drho|T) at (T, rho) [1/Pa]
inline double compressibility(double T, double rho)
{
    const spanWagner::TauTerms tt(Tc/T);
    const spanWagner::PressureTerms P =
        spanWagner::pressureTerms(rho/rhoc, tt);
    return 1.0/(rho*R*T*P.Jd);
}

//- Density [kg/m^3] of the stable phase at (T, p). Throws std::domain_error
//  (naming T and p) outside the equation's range or without convergence
inline double density(double T, double p)
{
    std::string why;
    if (!inRangeEos(T, p, &why))
    {
        throw std::domain_error("co2::density (Span-Wagner 1996): " + why);
    }
    const spanWagner::DensityResult r = spanWagner::solveDensity(T, p);
    if (!r.ok)
    {
        throw std::domain_error
        (
            "co2::density (Span-Wagner 1996): "
          + spanWagner::stateString(T, p) + ": " + r.message
        );
    }
    return r.rho;
}

//- Saturation pressure [Pa] and densities [kg/m^3] at T_t <= T < T_c from
//  the equation of state (equal pressure and Gibbs energy). Throws
//  std::domain_error outside that range or without convergence
inline spanWagner::Saturation saturation(double T)
{
    if (!(std::isfinite(T) && T >= Tt && T < Tc))
    {
        throw std::domain_error
        (
            "co2::saturation: T = " + std::to_string(T)
          + " K outside 216.592 K <= T < 304.1282 K"
        );
    }
    const spanWagner::TauTerms tt(Tc/T);
    const spanWagner::Saturation s = spanWagner::saturationFromEos(tt, T);
    if (!s.ok)
    {
        throw std::domain_error
        (
            "co2::saturation: no convergence at T = " + std::to_string(T)
          + " K"
        );
    }
    return s;
}

//- rho, c_f and mu at (T, p): Span-Wagner density and compressibility,
//  Fenghour viscosity. Throws std::domain_error (naming T and p) outside
//  inRange() or without convergence
inline State state(double T, double p)
{
    std::string why;
    if (!inRange(T, p, &why))
    {
        throw std::domain_error("co2::state: " + why);
    }
    const spanWagner::DensityResult r = spanWagner::solveDensity(T, p);
    if (!r.ok)
    {
        throw std::domain_error
        (
            "co2::state: " + spanWagner::stateString(T, p) + ": " + r.message
        );
    }
    // dp/drho = R T J_delta
    const double cf = 1.0/(r.rho*R*T*r.Jd);
    return {r.rho, cf, fenghour::zeroDensity(T) + fenghour::excess(T, r.rho)};
}

} // namespace co2
} // namespace correlations
} // namespace bpm
