/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Namespace
    Foam::bpm::forceModels

Class
    Foam::bpm::forceModel

Description
    Base class of the fluid-force models (SPEC 5, as CFDEMcoupling's
    forceModels): each adds its force on every particle inside the mesh and,
    for a drag law, the particle's drag coefficient beta_i [kg/s], from
    which the fluid receives the semi-implicit reaction
    -sum_i beta_i (u - v_i)/V_cell (bpm::momentumExchange).

    A model asks the mesh's registry for the fields it needs (by the names in
    its coefficients) and takes the fluid's constants from
    bpm::fluidProperties. Fluid quantities at a particle come from
    couplingParticles::interpolate with the scheme of the keyword
    interpolation of constant/couplingProperties (cell: the value of the
    cell holding the centre, default; cellPoint: linear in the cell's
    tets).

    The list is the keyword forceModels of constant/couplingProperties; each
    model's coefficients are in <model>Coeffs.

Usage
    constant/couplingProperties:
    \verbatim
    forceModels         (ErgunWenYu pressureGradient);
    ErgunWenYuCoeffs    { U U; n n; }
    \endverbatim

    Models: ErgunWenYu, DiFelice, pressureGradient, none.

SourceFiles
    forceModel.C
    forceModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef bpmForceModel_H
#define bpmForceModel_H

#include "fvMesh.H"
#include "volFields.H"
#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "PtrList.H"

#include "couplingParticles.H"
#include "fluidProperties.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{

/*---------------------------------------------------------------------------*\
                         Class forceModel Declaration
\*---------------------------------------------------------------------------*/

class forceModel
{
protected:

    // Protected Data

        //- The <model>Coeffs sub-dictionary (empty if absent)
        const dictionary coeffs_;

        const fvMesh& mesh_;

        const fluidProperties& fluid_;

        //- Interpolation of the fluid fields to the particles (cell,
        //  cellPoint), the couplingProperties keyword interpolation
        word interpolation_;


public:

    //- Runtime type information
    TypeName("forceModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            forceModel,
            dictionary,
            (
                const dictionary& coeffs,
                const fvMesh& mesh,
                const fluidProperties& fluid
            ),
            (coeffs, mesh, fluid)
        );


    // Constructors

        forceModel
        (
            const dictionary& coeffs,
            const fvMesh& mesh,
            const fluidProperties& fluid
        );

        //- No copy construct
        forceModel(const forceModel&) = delete;


    // Selectors

        //- The model modelType with the coefficients <modelType>Coeffs of
        //  couplingDict
        static autoPtr<forceModel> New
        (
            const word& modelType,
            const dictionary& couplingDict,
            const fvMesh& mesh,
            const fluidProperties& fluid
        );

        //- Every model of the list forceModels of couplingDict
        static PtrList<forceModel> NewList
        (
            const dictionary& couplingDict,
            const fvMesh& mesh,
            const fluidProperties& fluid
        );


    //- Destructor
    virtual ~forceModel() = default;


    // Member Functions

        //- Add this model's force on each particle inside the mesh to force
        //  [N] and its implicit drag coefficient to beta [kg/s]
        virtual void addForce
        (
            const couplingParticles& particles,
            vectorField& force,
            scalarField& beta
        ) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace bpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
