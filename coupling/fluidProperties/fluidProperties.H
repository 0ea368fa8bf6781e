/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Class
    Foam::bpm::fluidProperties

Description
    The fluid's properties, read from constant/transportProperties: the
    density rho and the viscosity, given either as the dynamic viscosity mu
    or as the kinematic viscosity nu (not both), and optionally the
    compressibility c_f of a weakly compressible fluid (SPEC 5):

        rho(p) = rho0 (1 + c_f (p - p0)),    psi = d rho/d p = rho0 c_f

    with rho0 = rho, the density at the reference pressure p0. c_f = 0 (the
    default) is the paper's incompressible fluid and bpmFoam then solves
    exactly the incompressible equations. c_f > 0 adds the storage term
    d(n rho)/dt to the pressure equation (bpmFoam's pEqn.H), so that pore
    pressure diffuses with D = k/(mu n c_f) instead of instantly.
    Water: c_f ~ 4.6e-10 1/Pa; supercritical CO2 at 10-16 MPa and 40 C:
    c_f ~ 1e-8 to 5e-8 1/Pa.

    Units: p is bpmFoam's pressure in Pa (not kinematic), so c_f is in 1/Pa
    and p0 in Pa.

    Real fluids (model CO2 or water, SPEC 5b): the density, the isothermal
    compressibility and the viscosity of every cell are evaluated at the
    case temperature and the cell's absolute pressure p + pressureOffset
    (bpmFoam's p is relative: 0 at the drained faces) from Span & Wagner
    (1996) with Fenghour et al. (1998) for CO2, IAPWS-IF97 region 1 with the
    IAPWS 2008 viscosity for water (coupling/correlations,
    doc/models/fluidProperties.md); rho, nu and the compressibility above
    are then the reference state's, at p = 0. A state outside the model's
    range stops the run naming the cell, T and p.
    \verbatim
    model           CO2;        // constant (default), CO2, water
    temperature     313.15;     // [K]
    pressureOffset  10e6;       // [Pa], the absolute pressure at p = 0
    \endverbatim
    These models need a permeability model (bpmFoam's permeable equations
    use rho(p) cell by cell; the scalar-drag equations do not yet).

Usage
    constant/transportProperties:
    \verbatim
    rho     1000;       // [kg/m^3]
    mu      1e-3;       // [Pa s]   (or: nu 1e-6; [m^2/s])

    // optional: weakly compressible
    compressibility 4.6e-10;    // c_f [1/Pa], >= 0
    p0              1e5;        // [Pa], where rho = rho0; needed if c_f > 0
    \endverbatim

    \table
        Property | Description                     | Required | Default
        rho      | density [kg/m^3], > 0           | yes      |
        mu       | dynamic viscosity [Pa s], > 0   | mu or nu |
        nu       | kinematic viscosity [m^2/s], > 0 | mu or nu |
        compressibility | c_f [1/Pa], >= 0          | no       | 0
        p0       | reference pressure [Pa]         | if c_f > 0 |
    \endtable

SourceFiles
    fluidProperties.C

\*---------------------------------------------------------------------------*/

#ifndef bpmFluidProperties_H
#define bpmFluidProperties_H

#include "IOdictionary.H"
#include "dimensionedScalar.H"
#include "volFieldsFwd.H"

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

        //- Compressibility c_f [1/Pa]; 0: incompressible
        dimensionedScalar compressibility_;

        //- Reference pressure p0 [Pa], where rho = rho0 (0 if c_f = 0)
        dimensionedScalar p0_;

        //- Property model: constant, CO2 or water
        word model_;

        //- Temperature [K] (CO2, water)
        scalar T_;

        //- Absolute pressure at p = 0 [Pa] (CO2, water)
        scalar pressureOffset_;


public:

    //- Runtime type information
    TypeName("fluidProperties");


    // Constructors

        //- Read constant/transportProperties of the mesh's case
        explicit fluidProperties(const objectRegistry& obr);


    // Member Functions

        //- Density [kg/m^3]; with c_f > 0 the density rho0 at p0
        const dimensionedScalar& rho() const { return rho_; }

        //- Whether the fluid is weakly compressible (c_f > 0)
        bool compressible() const { return compressibility_.value() > 0; }

        //- Compressibility c_f [1/Pa]
        const dimensionedScalar& compressibility() const
        {
            return compressibility_;
        }

        //- Reference pressure p0 [Pa]
        const dimensionedScalar& p0() const { return p0_; }

        //- psi = d rho/d p = rho0 c_f [kg/(m^3 Pa)]
        dimensionedScalar psi() const { return rho_*compressibility_; }

        //- Kinematic viscosity [m^2/s]
        const dimensionedScalar& nu() const { return nu_; }

        //- Dynamic viscosity [Pa s]
        dimensionedScalar mu() const { return rho_*nu_; }

        //- The property model's name
        const word& model() const { return model_; }

        //- Whether rho, c_f and mu vary with p cell by cell (CO2, water)
        bool variable() const { return model_ != "constant"; }

        //- Set rho [kg/m^3], psi = d rho/d p [kg/(m^3 Pa)] and mu [Pa s]
        //  of every cell and boundary face from p (variable models;
        //  FatalError naming the cell, T and p outside the model's range)
        void correct
        (
            const volScalarField& p,
            volScalarField& rho,
            volScalarField& psi,
            volScalarField& mu
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace bpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
