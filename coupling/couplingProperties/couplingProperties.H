/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Class
    Foam::bpm::couplingProperties

Description
    constant/couplingProperties: whether bpmFoam solves the fluid, whether
    the DEM moves, and the selections of the coupling models (read by
    voidFractionModel::New and forceModel::NewList from this dictionary).
    An absent file means DEM only (fluid off).

Usage
    constant/couplingProperties:
    \verbatim
    fluid               on;
    evolveParticles     yes;
    voidFractionModel   centre;
    centreCoeffs        { minVoidFraction 0.05; }
    forceModels         (ErgunWenYu pressureGradient);
    interpolation       cell;
    \endverbatim

    \table
        Property          | Description                     | Required | Default
        fluid             | solve the fluid and couple      | no  | on [1]
        evolveParticles   | step the DEM (no: a fixed bed)  | no  | yes
        voidFractionModel | centre, divided or none         | with fluid |
        forceModels       | list of force models            | with fluid |
        interpolation     | fluid fields at the particles: cell or cellPoint | no | cell
    \endtable
    [1] off when the file is absent.

SourceFiles
    couplingProperties.C

\*---------------------------------------------------------------------------*/

#ifndef bpmCouplingProperties_H
#define bpmCouplingProperties_H

#include "IOdictionary.H"
#include "Switch.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{

/*---------------------------------------------------------------------------*\
                     Class couplingProperties Declaration
\*---------------------------------------------------------------------------*/

class couplingProperties
:
    public IOdictionary
{
    // Private Data

        //- Solve the fluid and couple
        bool fluid_;

        //- Step the DEM
        bool evolveParticles_;

        //- Interpolation of the fluid fields to the particles
        word interpolation_;


public:

    // Constructors

        //- Read constant/couplingProperties if present
        explicit couplingProperties(const objectRegistry& obr);


    // Member Functions

        bool fluid() const { return fluid_; }
        bool evolveParticles() const { return evolveParticles_; }

        //- The interpolation scheme of the force models (cell, cellPoint)
        const word& interpolation() const { return interpolation_; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace bpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
