// rockPermeability: the flow resistance of a cell of bonded rock, from the
// intact rock's permeability k_m, the granular pack's drag law, and the
// cubic-law conductivity of the broken bonds in the cell (SPEC 5b).
//
// A pure formula (no OpenFOAM, no libdem). Notation: n void fraction of the
// cell [-], mu dynamic viscosity [Pa s], V_c cell volume [m^3], K the
// momentum-exchange coefficient per unit cell volume [kg/(m^3 s)] such that
// the drag on the solid of the cell per unit volume is K (u - u_s), u the
// interstitial fluid velocity (as bpm::correlations::ergunWenYu's K).
//
//   Darcy <-> K:  the superficial velocity n u = -(k/mu) grad p and the
//   steady momentum balance n grad p = -K u give
//       K = n^2 mu/k,          k = n^2 mu/K                              (1)
//   (Ergun's viscous term is (1) with the Kozeny-Carman k of the pack.)
//
//   Matrix resistance, from the fraction f of the cell's bonds still intact
//   (f = intact/(intact + broken) bond ends; a cell without bonds has f = 0):
//       s = min(1, f/f_c)
//       K_mat = K_pack + s (K_rock - K_pack),   K_rock = n^2 mu/k_m       (2)
//   A cell keeps the rock's resistance while at least the fraction f_c of
//   its bonds holds; below it the resistance falls linearly to the pack's
//   (Ergun/Wen-Yu) at f = 0. Linear in K is a series (harmonic) average of
//   the two permeabilities: the rock stays tight until it is rubble. The
//   flow along broken bonds is not in (2) but in (3).
//
//   Cubic law (Witherspoon et al. 1980): a broken bond is a crack facet of
//   area a_b normal to the bond (unit vector e_b), aperture
//       w_b = max(0, |x_B - x_A| - R_A - R_B) + w_r                     (4)
//   (w_r the residual aperture: a closed crack keeps w_r). A facet that
//   spans a cell of width s across it carries the flow of a slot,
//   q = -w^3/(12 mu) grad p per unit width, i.e. a cell permeability
//   w^3/(12 s) along its plane. A facet covering the part a_b of the cell's
//   cross-section V_c/s adds that fraction of it, so s drops out:
//       k_frac = sum_b a_b w_b^3/(12 V_c) (I - e_b e_b)                  (3)
//   The facet area is the face a bond occupies in a simple-cubic packing of
//   its two spheres,
//       a_b = (R_A + R_B)^2                                              (5)
//   exact for a lattice (the bonds crossing a plane tile it); see
//   doc/models/rockPermeability.md for random packs.
//
//   Cell permeability and resistance tensor:
//       k = n^2 mu/K_mat I + k_frac,      K = n^2 mu k^-1                (6)
//   flow along an open crack sees w^3/12-conductivity; flow across it sees
//   the matrix only.
//
// References:
//   P.A. Witherspoon, J.S.Y. Wang, K. Iwai, J.E. Gale, Validity of cubic law
//     for fluid flow in a deformable rock fracture, Water Resour. Res. 16
//     (1980) 1016-1024, doi:10.1029/WR016i006p01016.
//   S. Ergun (1952), see ErgunWenYu.hpp.
#pragma once

#include <algorithm>

#include <cmath>

namespace bpm
{
namespace correlations
{
namespace rockPermeability
{

//- Eq (1): K of a Darcy medium of permeability k [kg/(m^3 s)]
inline double resistance(double n, double mu, double k)
{
    return n*n*mu/k;
}

//- Eq (2)'s s = min(1, f/f_c): the share of the rock's resistance [-]
inline double rockShare(double f, double fc)
{
    return std::min(1.0, std::max(0.0, f)/fc);
}

//- Eq (2): matrix resistance from the intact fraction f [kg/(m^3 s)]
inline double matrixResistance
(
    double f,           //!< intact fraction of the cell's bonds [-]
    double fc,          //!< intact fraction down to which K = K_rock [-]
    double Krock,       //!< n^2 mu/k_m [kg/(m^3 s)]
    double Kpack        //!< the pack's drag law [kg/(m^3 s)]
)
{
    const double s = rockShare(f, fc);
    return Kpack + s*(Krock - Kpack);
}

//- Eq (4): hydraulic aperture of a broken bond [m]
inline double aperture
(
    double distance,    //!< centre distance |x_B - x_A| [m]
    double RA,
    double RB,
    double residual     //!< residual aperture w_r [m], >= 0
)
{
    return std::max(0.0, distance - RA - RB) + residual;
}

//- Eq (5): facet area of a broken bond [m^2]
inline double facetArea(double RA, double RB)
{
    return (RA + RB)*(RA + RB);
}

//- Eq (3): the scalar of one facet's contribution, a w^3/(12 V_c) [m^2];
//  the tensor is this times (I - e e)
inline double facetPermeability(double area, double w, double cellVolume)
{
    return area*w*w*w/(12.0*cellVolume);
}

//- Eigen-decomposition of a symmetric 3x3 tensor by cyclic Jacobi
//  rotations: t = sum_i value[i] axis[i] axis[i]^T, axes orthonormal.
//  Used for the cell permeability k = k_mat I + k_frac, whose eigenvalues
//  span 1e-22 to 1e-10 m^2 across and along a crack: a cofactor inverse of
//  k (or of A I + K/rho) cancels to zero there, while the rotations keep
//  each eigenvalue to ~1e-16 of the largest (tested).
//  t: xx xy xz yy yz zz.
struct SymmEigen
{
    double value[3];
    double axis[3][3];   // axis[i] is the unit eigenvector of value[i]
};

inline SymmEigen symmEigen(const double t[6])
{
    double a[3][3] =
    {
        {t[0], t[1], t[2]},
        {t[1], t[3], t[4]},
        {t[2], t[4], t[5]}
    };
    double v[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (int sweep = 0; sweep < 50; ++sweep)
    {
        const double off =
            a[0][1]*a[0][1] + a[0][2]*a[0][2] + a[1][2]*a[1][2];
        const double diag =
            a[0][0]*a[0][0] + a[1][1]*a[1][1] + a[2][2]*a[2][2];
        if (off <= 1e-36*diag || off == 0)
        {
            break;
        }
        for (int p = 0; p < 2; ++p)
        {
            for (int q = p + 1; q < 3; ++q)
            {
                // An entry below 1e-18 of its diagonal is round-off: set
                // to 0 (its rotation's theta would overflow, and the
                // quotient below with it)
                if
                (
                    std::abs(a[p][q])
                 <= 1e-18*(std::abs(a[p][p]) + std::abs(a[q][q]))
                )
                {
                    a[p][q] = a[q][p] = 0;
                    continue;
                }
                // The rotation that zeroes a[p][q] (Golub and Van Loan,
                // Algorithm 8.4.1)
                const double theta = (a[q][q] - a[p][p])/(2*a[p][q]);
                // (|theta| <= ~1e18 here: theta^2 does not overflow)
                const double tt =
                    (theta >= 0 ? 1.0 : -1.0)
                   /(std::abs(theta) + std::sqrt(theta*theta + 1));
                const double c = 1/std::sqrt(tt*tt + 1);
                const double sn = tt*c;
                for (int k = 0; k < 3; ++k)
                {
                    const double akp = a[k][p], akq = a[k][q];
                    a[k][p] = c*akp - sn*akq;
                    a[k][q] = sn*akp + c*akq;
                }
                for (int k = 0; k < 3; ++k)
                {
                    const double apk = a[p][k], aqk = a[q][k];
                    a[p][k] = c*apk - sn*aqk;
                    a[q][k] = sn*apk + c*aqk;
                }
                for (int k = 0; k < 3; ++k)
                {
                    const double vkp = v[k][p], vkq = v[k][q];
                    v[k][p] = c*vkp - sn*vkq;
                    v[k][q] = sn*vkp + c*vkq;
                }
            }
        }
    }
    SymmEigen e;
    for (int i = 0; i < 3; ++i)
    {
        e.value[i] = a[i][i];
        for (int k = 0; k < 3; ++k)
        {
            e.axis[i][k] = v[k][i];
        }
    }
    return e;
}

} // namespace rockPermeability
} // namespace correlations
} // namespace bpm
