/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Class
    Foam::bpm::permeabilityModels::noPermeability

Description
    No permeability resistance (the default): the drag is that of the
    forceModels list alone (ErgunWenYu, DiFelice), and bpmFoam solves its
    scalar-drag equations exactly as without the keyword.

Usage
    \verbatim
    permeabilityModel   none;
    \endverbatim

SourceFiles
    noPermeability.C

\*---------------------------------------------------------------------------*/

#ifndef bpmNoPermeability_H
#define bpmNoPermeability_H

#include "permeabilityModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{
namespace permeabilityModels
{

/*---------------------------------------------------------------------------*\
                        Class noPermeability Declaration
\*---------------------------------------------------------------------------*/

class noPermeability
:
    public permeabilityModel
{
public:

    //- Runtime type information
    TypeName("none");


    // Constructors

        noPermeability(const dictionary& coeffs, const fvMesh& mesh);


    // Member Functions

        bool active() const override { return false; }

        void update
        (
            const couplingParticles&,
            const particleCellWeights&,
            const bondNetwork&,
            const volScalarField&,
            const volVectorField&,
            const volScalarField&,
            const volScalarField&
        ) override
        {}
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace permeabilityModels
} // End namespace bpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
