/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Class
    Foam::bpm::voidFractionModels::noVoidFraction

Description
    No particles in the fluid: n = 1 everywhere (the fluid solver reduces
    to plain incompressible PIMPLE; drag models still act on the particles).

Usage
    \verbatim
    voidFractionModel   none;
    \endverbatim

SourceFiles
    noVoidFraction.C

\*---------------------------------------------------------------------------*/

#ifndef bpmNoVoidFraction_H
#define bpmNoVoidFraction_H

#include "voidFractionModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{
namespace voidFractionModels
{

/*---------------------------------------------------------------------------*\
                            Class noVoidFraction Declaration
\*---------------------------------------------------------------------------*/

class noVoidFraction
:
    public voidFractionModel
{
public:

    //- Runtime type information
    TypeName("none");


    // Constructors

        noVoidFraction(const dictionary& coeffs, const fvMesh& mesh);


    //- Destructor
    virtual ~noVoidFraction() = default;


    // Member Functions

        virtual void setVoidFraction
        (
            const couplingParticles& particles,
            volScalarField& n
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace voidFractionModels
} // End namespace bpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
