/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Class
    Foam::bpm::forceModels::pressureGradient

Description
    The pressure-gradient (buoyancy) force of the fluid on a particle,

        F_i = -V_i (grad p)_c

    with p the fluid pressure [Pa] and c the cell holding the particle's
    centre. With a drag law it gives the paper's Eq 12 in steady Darcy
    flow: drag plus pressure-gradient force = -V_i grad p/(1 - n).
    No implicit part (beta unchanged); the fluid's equation carries
    n grad p itself (Eq 10), so there is no reaction to add.
    With boreholeTraction (couplingProperties) the gradient is that of
    <p>Load, the pore pressure beyond the bore wall (bpm::boreholeTraction).

Usage
    \verbatim
    forceModels     (ErgunWenYu pressureGradient);
    pressureGradientCoeffs
    {
        p       p;      // pressure field [Pa]
    }
    \endverbatim

    \table
        Property | Description                    | Required | Default
        p        | name of the pressure [Pa]      | no       | p
    \endtable

SourceFiles
    pressureGradient.C

\*---------------------------------------------------------------------------*/

#ifndef bpmForceModelsPressureGradient_H
#define bpmForceModelsPressureGradient_H

#include "forceModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{
namespace forceModels
{

/*---------------------------------------------------------------------------*\
                       Class pressureGradient Declaration
\*---------------------------------------------------------------------------*/

class pressureGradient
:
    public forceModel
{
    // Private Data

        //- Name of the pressure field [Pa]
        const word pName_;


public:

    //- Runtime type information
    TypeName("pressureGradient");


    // Constructors

        pressureGradient
        (
            const dictionary& coeffs,
            const fvMesh& mesh,
            const fluidProperties& fluid
        );


    //- Destructor
    virtual ~pressureGradient() = default;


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

#endif

// ************************************************************************* //
