/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Class
    Foam::bpm::forceModels::noForce

Description
    No fluid force (TypeName none): the particles feel nothing from the
    fluid; with voidFractionModel centre the fluid still sees the
    particles' volume.

Usage
    \verbatim
    forceModels     (none);
    \endverbatim

SourceFiles
    noForce.C

\*---------------------------------------------------------------------------*/

#ifndef bpmForceModelsNoForce_H
#define bpmForceModelsNoForce_H

#include "forceModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{
namespace forceModels
{

/*---------------------------------------------------------------------------*\
                           Class noForce Declaration
\*---------------------------------------------------------------------------*/

class noForce
:
    public forceModel
{
public:

    //- Runtime type information
    TypeName("none");


    // Constructors

        noForce
        (
            const dictionary& coeffs,
            const fvMesh& mesh,
            const fluidProperties& fluid
        );


    //- Destructor
    virtual ~noForce() = default;


    // Member Functions

        virtual void addForce
        (
            const couplingParticles&,
            vectorField&,
            scalarField&
        ) const
        {}
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace forceModels
} // End namespace bpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
