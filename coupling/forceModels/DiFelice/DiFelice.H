/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Class
    Foam::bpm::forceModels::DiFelice

Description
    Di Felice's drag law: a single-sphere drag coefficient times the
    voidage function n^-chi(Re).

    Per particle i in cell c: w = |U_c - v_i|,
        beta_i = correlations::diFelice::betaPerVolume(n_c, w, d_i, mu, rho)
               *V_i
        F_i = beta_i (U_c - v_i)
    with U the interstitial fluid velocity and n the void fraction; the
    fluid gets the reaction through beta (bpm::momentumExchange). The
    formula, its units and limits: coupling/correlations/DiFelice.hpp.

    Reference:
        R. Di Felice, Int. J. Multiphase Flow 20 (1994) 153-159,
        doi:10.1016/0301-9322(94)90011-6.

Usage
    \verbatim
    forceModels     (DiFelice pressureGradient);
    DiFeliceCoeffs
    {
        U       U;      // interstitial fluid velocity field
        n       n;      // void fraction field
    }
    \endverbatim

    \table
        Property | Description                    | Required | Default
        U        | name of the fluid velocity     | no       | U
        n        | name of the void fraction      | no       | n
    \endtable

SourceFiles
    DiFelice.C, ../dragForce/dragForce.C (the particle loop)

\*---------------------------------------------------------------------------*/

#ifndef bpmForceModelsDiFelice_H
#define bpmForceModelsDiFelice_H

#include "dragForce.H"
#include "DiFelice.hpp"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{
namespace forceModels
{

//- The law of coupling/correlations/DiFelice.hpp for dragForce
struct DiFeliceLaw
{
    static scalar betaPerVolume(const ::bpm::correlations::DragInput& in)
    {
        return ::bpm::correlations::diFelice::betaPerVolume(in);
    }
};

typedef dragForce<DiFeliceLaw> DiFelice;

} // End namespace forceModels
} // End namespace bpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
