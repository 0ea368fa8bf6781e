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

} // namespace models
} // namespace dem
