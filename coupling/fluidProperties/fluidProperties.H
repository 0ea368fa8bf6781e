/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Class
    Foam::bpm::fluidProperties

Description
    The fluid's constant properties, read from constant/transportProperties:
    the density rho and the viscosity, given either as the dynamic
    viscosity mu or as the kinematic viscosity nu (not both).

Usage
    constant/transportProperties:
    \verbatim
    rho     1000;       // [kg/m^3]
    mu      1e-3;       // [Pa s]   (or: nu 1e-6; [m^2/s])
    \endverbatim

    \table
        Property | Description                     | Required | Default
        rho      | density [kg/m^3], > 0           | yes      |
        mu       | dynamic viscosity [Pa s], > 0   | mu or nu |
        nu       | kinematic viscosity [m^2/s], > 0 | mu or nu |
    \endtable

SourceFiles
    fluidProperties.C

\*---------------------------------------------------------------------------*/

#ifndef bpmFluidProperties_H
#define bpmFluidProperties_H

#include "IOdictionary.H"
#include "dimensionedScalar.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{

/*---------------------------------------------------------------------------*\
                       Class fluidProperties Declaration
\*---------------------------------------------------------------------------*/

class fluidProperties
:
    public IOdictionary
{
    // Private Data

        //- Density [kg/m^3]
        dimensionedScalar rho_;

        //- Kinematic viscosity [m^2/s]
        dimensionedScalar nu_;


public:

    //- Runtime type information
    TypeName("fluidProperties");


    // Constructors

        //- Read constant/transportProperties of the mesh's case
        explicit fluidProperties(const objectRegistry& obr);


    // Member Functions

        //- Density [kg/m^3]
        const dimensionedScalar& rho() const { return rho_; }

        //- Kinematic viscosity [m^2/s]
        const dimensionedScalar& nu() const { return nu_; }

        //- Dynamic viscosity [Pa s]
        dimensionedScalar mu() const { return rho_*nu_; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace bpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
