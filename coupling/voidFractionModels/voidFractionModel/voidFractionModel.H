/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Namespace
    Foam::bpm::voidFractionModels

Class
    Foam::bpm::voidFractionModel

Description
    Base class of the void-fraction models: the fluid volume fraction n of
    each cell from the particles located in the mesh (SPEC 5, paper Eq 11).
    Selected by the keyword voidFractionModel of constant/couplingProperties;
    the coefficients are in the sub-dictionary <model>Coeffs.

Usage
    constant/couplingProperties:
    \verbatim
    voidFractionModel   centre;
    centreCoeffs        { minVoidFraction 0.05; }
    \endverbatim

    Models: centre, divided, none.

SourceFiles
    voidFractionModel.C
    voidFractionModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef bpmVoidFractionModel_H
#define bpmVoidFractionModel_H

#include "fvMesh.H"
#include "volFields.H"
#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

#include "couplingParticles.H"
#include "particleCellWeights.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{

/*---------------------------------------------------------------------------*\
                      Class voidFractionModel Declaration
\*---------------------------------------------------------------------------*/

class voidFractionModel
{
protected:

    // Protected Data

        //- The <model>Coeffs sub-dictionary (empty if absent)
        const dictionary coeffs_;

        const fvMesh& mesh_;

        //- The cells and shares of each particle of the last
        //  setVoidFraction, for the momentum exchange
        particleCellWeights weights_;


    // Protected Member Functions

        //- Weights of the centre cell: one entry of share 1 for each
        //  particle inside the mesh
        void setCentreWeights(const couplingParticles& particles);

        //- The coefficient minVoidFraction (default 0.05), checked to lie
        //  in [0, 1): FatalIOError naming the file and keyword otherwise
        static scalar readMinVoidFraction(const dictionary& coeffs);

        //- n = 1 - solid/V_cell, clipped below at minVoidFraction (with a
        //  warning: the clipped cells do not conserve particle volume);
        //  boundary conditions corrected
        void setFromSolidVolume
        (
            const scalarField& solid,
            const scalar minVoidFraction,
            volScalarField& n
        ) const;


public:

    //- Runtime type information
    TypeName("voidFractionModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            voidFractionModel,
            dictionary,
            (const dictionary& coeffs, const fvMesh& mesh),
            (coeffs, mesh)
        );


    // Constructors

        voidFractionModel(const dictionary& coeffs, const fvMesh& mesh);

        //- No copy construct
        voidFractionModel(const voidFractionModel&) = delete;


    // Selectors

        //- The model named by the keyword voidFractionModel of
        //  couplingDict, with its <model>Coeffs
        static autoPtr<voidFractionModel> New
        (
            const dictionary& couplingDict,
            const fvMesh& mesh
        );


    //- Destructor
    virtual ~voidFractionModel() = default;


    // Member Functions

        //- Set n from the particles (n.correctBoundaryConditions() included)
        //  and the particles' cell weights
        virtual void setVoidFraction
        (
            const couplingParticles& particles,
            volScalarField& n
        ) = 0;

        //- The cells and shares of each particle (from setVoidFraction)
        const particleCellWeights& weights() const { return weights_; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace bpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
