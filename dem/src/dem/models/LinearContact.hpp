// LinearContact: the linear contact model with Coulomb friction (SPEC 2).
//
//   Fn  = kn * overlap                  (compression only)             [N]
//   dFs = -ks * dUs = -ks * vt * dt     (incremental, in the contact plane) [N]
//   |Fs| <= mu * Fn                     (Coulomb slip)
//
// Stiffness (paper Eq 2-5; Potyondy & Cundall 2004):
//   modulus mode:  kn = 2 R~ Ec, R~ = (RA + RB)/2,  ks = kn/(kn/ks)     [N/m]
//   series mode:   kn = knA knB/(knA + knB), ks likewise
// A wall counts as a body of the particle's radius (R~ = R).
//
// Rolling resistance (unbonded particle-particle contacts; Itasca's rrlinear
// model, Ai et al. 2011, Powder Technol 206:269-282,
// doi:10.1016/j.powtec.2010.09.030, their model C without the viscous part):
//   Rbar = RA RB/(RA + RB),  kr = ks Rbar^2                        [N m/rad]
//   dMr = -kr dTheta_b,  dTheta_b = ((wB - wA) dt) in the contact plane
//   |Mr| <= mu_r Rbar Fn                                           [N m]
// Mr acts on B (A receives -Mr) and is carried with the contact plane.
#pragma once

#include "dem/models/ContactKinematics.hpp"

namespace dem
{
namespace models
{

//- kn [N/m] of two spheres in modulus mode (Eq 2, 3); Ec in Pa, R in m
inline double contactNormalStiffness(double RA, double RB, double Ec)
{
    return (RA + RB)*Ec;
}

//- Series combination of per-particle stiffnesses (Eq 4, 5) [N/m]
inline double seriesStiffness(double kA, double kB)
{
    return kA*kB/(kA + kB);
}

//- Advance the shear force of a contact with overlap (-k.gap > 0) by one
//  step. Returns the total contact force on B; fs is the stored shear force.
inline Vec3 linearContactForce
(
    const ContactKinematics& k, double kn, double ks, double mu, double dt,
    Vec3& fs
)
{
    const double fn = -kn*k.gap;   // gap < 0 in contact
    rotateWithContactPlane(fs, k.n, k.spin*dt);
    fs -= (ks*dt)*k.vt;
    const double fsMax = mu*fn;
    const double fs2 = norm2(fs);
    if (fs2 > fsMax*fsMax)
    {
        fs *= fsMax/std::sqrt(fs2);
    }
    return fn*k.n + fs;
}

//- Advance the rolling-resistance moment mr of a contact with overlap by one
//  step; dTheta = (wB - wA) dt. Returns mr, the moment on B.
inline Vec3 rollingResistanceMoment
(
    const ContactKinematics& k, double RA, double RB, double kn, double ks,
    double muR, const Vec3& dTheta, double dt, Vec3& mr
)
{
    const double rBar = RA*RB/(RA + RB);
    rotateWithContactPlane(mr, k.n, k.spin*dt);
    const Vec3 dThs = dTheta - dot(dTheta, k.n)*k.n;
    mr -= (ks*rBar*rBar)*dThs;
    const double mMax = muR*rBar*(-kn*k.gap);
    const double m2 = norm2(mr);
    if (m2 > mMax*mMax)
    {
        mr *= mMax/std::sqrt(m2);
    }
    return mr;
}

} // namespace models
} // namespace dem
