// ParallelBond: the parallel-bond model of Potyondy & Cundall (2004),
// "A bonded-particle model for rock", Int J Rock Mech Min Sci 41:1329-1364,
// doi:10.1016/j.ijrmms.2004.09.011; the paper's Eq 6-9.
//
// Geometry:   Rb = lambda min(RA, RB),  A = pi Rb^2,  I = pi Rb^4/4,
//             J = pi Rb^4/2                                           [m, m^2, m^4]
// Stiffness:  kn_b = Eb/(2 R~), R~ = (RA + RB)/2,  ks_b = kn_b/(kn_b/ks_b)
//                                                                    [Pa/m]
// Increments from the relative motion at the contact point over dt:
//   dFn = kn_b A dUn       (dUn > 0 closing; Fn > 0 compression)     [N]
//   dFs = -ks_b A dUs                                                [N]
//   dMn = -ks_b J dThn     (twist)                                   [N m]
//   dMs = -kn_b I dThs     (bending)                                 [N m]
// Peripheral stresses (Eq 8, 9), tension positive:
//   sigma_max = -Fn/A + beta |Ms| Rb/I,  tau_max = |Fs|/A + beta |Mn| Rb/J
//                                                                    [Pa]
// beta in [0, 1] is the moment contribution factor (PFC5's pb_mcf; Itasca,
// PFC 5.0 documentation, "Linear Parallel Bond Model"): 1 is Eq 8, 9; 0
// checks the strength on the force terms alone. It only enters the failure
// check: the bond still carries and transmits Ms and Mn in full.
// Failure: tension if sigma_max >= sigma_c, else shear if
//   tau_max >= tau_c = c + (Fn/A) tan(phi).
#pragma once

#include "dem/models/ContactKinematics.hpp"

#include <cstdint>

namespace dem
{
namespace models
{

//- One parallel bond: stiffness, strength and its force/moment state.
//  Forces and moments are those acting on particle j (SPEC 2 convention).
struct Bond
{
    std::int32_t i, j;         //!< particle indices, i < j
    std::int32_t alive;        //!< 1 while intact
    std::int32_t pad_;

    Vec3 fs;                   //!< shear force [N]
    Vec3 ms;                   //!< bending moment [N m]
    double fn;                 //!< normal force, compression positive [N]
    double mn;                 //!< twisting moment [N m]

    double knA, ksA;           //!< kn_b A, ks_b A [N/m]
    double knI, ksJ;           //!< kn_b I, ks_b J [N m/rad]
    double invArea;            //!< 1/A [1/m^2]
    double rbOverI, rbOverJ;   //!< Rb/I, Rb/J [1/m^3]
    double sigmaC;             //!< tensile strength [Pa]
    double cohesion;           //!< c [Pa]
    double tanPhi;             //!< tan(phi) [-]
};

enum class BreakMode : std::uint8_t { tension = 0, shear = 1 };

//- Fill a bond's geometry and stiffness; strengths are set by the caller
inline void initialiseBond
(
    Bond& b, double RA, double RB, double lambda, double Eb, double ratio
)
{
    constexpr double pi = 3.14159265358979323846;
    const double rb = lambda*(RA < RB ? RA : RB);
    const double A = pi*rb*rb;
    const double I = 0.25*pi*rb*rb*rb*rb;
    const double J = 2.0*I;
    const double kn = Eb/(RA + RB);
    const double ks = kn/ratio;
    b.knA = kn*A;
    b.ksA = ks*A;
    b.knI = kn*I;
    b.ksJ = ks*J;
    b.invArea = 1.0/A;
    b.rbOverI = rb/I;
    b.rbOverJ = rb/J;
    b.fs = {0, 0, 0};
    b.ms = {0, 0, 0};
    b.fn = 0.0;
    b.mn = 0.0;
    b.alive = 1;
}

//- Eq 8, the moment term weighted by beta (1: the paper's Eq 8)
inline double bondTensileStress(const Bond& b, double beta = 1.0)
{
    return -b.fn*b.invArea + beta*norm(b.ms)*b.rbOverI;
}

//- Eq 9, the moment term weighted by beta (1: the paper's Eq 9)
inline double bondShearStress(const Bond& b, double beta = 1.0)
{
    return norm(b.fs)*b.invArea + beta*std::abs(b.mn)*b.rbOverJ;
}

//- Advance the bond by one step; dTheta = (wB - wA) dt; beta the moment
//  contribution factor of the failure check. Returns true if it fails,
//  with mode set.
inline bool updateBond
(
    Bond& b, const ContactKinematics& k, const Vec3& dTheta, double dt,
    double beta, BreakMode& mode
)
{
    const double spinDt = k.spin*dt;
    rotateWithContactPlane(b.fs, k.n, spinDt);
    rotateWithContactPlane(b.ms, k.n, spinDt);

    b.fn -= b.knA*k.vn*dt;
    b.fs -= (b.ksA*dt)*k.vt;

    const double dThn = dot(dTheta, k.n);
    const Vec3 dThs = dTheta - dThn*k.n;
    b.mn -= b.ksJ*dThn;
    b.ms -= b.knI*dThs;

    const double sigma = bondTensileStress(b, beta);
    if (sigma >= b.sigmaC)
    {
        mode = BreakMode::tension;
        return true;
    }
    const double tau = bondShearStress(b, beta);
    if (tau >= b.cohesion + b.fn*b.invArea*b.tanPhi)
    {
        mode = BreakMode::shear;
        return true;
    }
    return false;
}

} // namespace models
} // namespace dem
