/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Class
    Foam::bpm::forceModels::ErgunWenYu

Description
    Gidaspow's drag law (Ergun for n < 0.8, Wen & Yu above); SPEC 5:
    beta_i = K V_i/(1 - n), K = 150 mu (1-n)^2/(n d^2) + 1.75 rho (1-n) w/d
    for n < 0.8.

    Per particle i in cell c: w = |U_c - v_i|,
        beta_i = correlations::ergunWenYu::betaPerVolume(n_c, w, d_i, mu, rho)
               *V_i
        F_i = beta_i (U_c - v_i)
    with U the interstitial fluid velocity and n the void fraction; the
    fluid gets the reaction through beta (bpm::momentumExchange). The
    formula, its units and limits: coupling/correlations/ErgunWenYu.hpp.

    Reference:
        D. Gidaspow, Multiphase Flow and Fluidization, Academic Press
        (1994), doi:10.1016/C2009-0-21244-X; S. Ergun, Chem. Eng. Prog. 48
        (1952) 89-94; C.Y. Wen, Y.H. Yu, Chem. Eng. Prog. Symp. Ser. 62
        (1966) 100-111.

Usage
    \verbatim
    forceModels     (ErgunWenYu pressureGradient);
    ErgunWenYuCoeffs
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
    ErgunWenYu.C, ../dragForce/dragForce.C (the particle loop)

\*---------------------------------------------------------------------------*/

#ifndef bpmForceModelsErgunWenYu_H
#define bpmForceModelsErgunWenYu_H

#include "dragForce.H"
#include "ErgunWenYu.hpp"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{
namespace forceModels
{

//- The law of coupling/correlations/ErgunWenYu.hpp for dragForce
struct ErgunWenYuLaw
{
    static scalar betaPerVolume(const ::bpm::correlations::DragInput& in)
    {
        return ::bpm::correlations::ergunWenYu::betaPerVolume(in);
    }
};

typedef dragForce<ErgunWenYuLaw> ErgunWenYu;

} // End namespace forceModels
} // End namespace bpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
