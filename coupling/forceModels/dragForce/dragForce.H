/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Class
    Foam::bpm::forceModels::dragForce

Description
    The particle loop shared by the drag laws: for each particle i in the
    mesh, with U_i and n_i the fluid velocity and void fraction at its
    centre (the couplingProperties interpolation: cell value or cellPoint),
    w = |U_i - v_i|,
        beta_i = Law::betaPerVolume(n_i, w, d_i, mu, rho) V_i
        F_i = beta_i (U_i - v_i)
    with U the interstitial fluid velocity and n the void fraction; the
    fluid gets the reaction through beta (bpm::momentumExchange), as
    -beta_i (U_c - v_i) in the cells of the particle: with cellPoint the
    particle's drag and the fluid's reaction differ by beta_i (U_i - U_c),
    the price of the semi-implicit source (CFDEMcoupling does the same). Law is a
    formula of coupling/correlations/ wrapped in a struct with a static
    betaPerVolume; each law is its own model folder (ErgunWenYu, DiFelice)
    that names the instantiation and adds it to the selection table.

    Coefficients (<model>Coeffs): U (fluid velocity field, default U), n
    (void fraction field, default n).

SourceFiles
    dragForce.C

\*---------------------------------------------------------------------------*/

#ifndef bpmForceModelsDragForce_H
#define bpmForceModelsDragForce_H

#include "forceModel.H"
#include "ErgunWenYu.hpp"   // bpm::correlations::DragInput

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{
namespace forceModels
{

/*---------------------------------------------------------------------------*\
                          Class dragForce Declaration
\*---------------------------------------------------------------------------*/

template<class Law>
class dragForce
:
    public forceModel
{
    // Private Data

        //- Name of the fluid velocity field
        const word UName_;

        //- Name of the void fraction field
        const word nName_;


public:

    //- Runtime type information (set per law by the model's .C file)
    TypeName("dragForce");


    // Constructors

        dragForce
        (
            const dictionary& coeffs,
            const fvMesh& mesh,
            const fluidProperties& fluid
        );


    //- Destructor
    virtual ~dragForce() = default;


    // Member Functions

        virtual void addForce
        (
            const couplingParticles& particles,
            vectorField& force,
            scalarField& beta
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace forceModels
} // End namespace bpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "dragForce.C"
#endif

#endif

// ************************************************************************* //
