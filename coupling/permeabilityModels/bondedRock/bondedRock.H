/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Class
    Foam::bpm::permeabilityModels::bondedRock

Description
    Permeability of a bonded-particle rock (SPEC 5b; equations in
    correlations/rockPermeability.hpp and doc/models/rockPermeability.md):

      - the intact rock's permeability k_m sets the resistance of a cell
        whose bonds hold, K_rock = n^2 mu/k_m;
      - a cell whose bonds are all broken (or that has none) has the pack's
        Gidaspow drag (Ergun / Wen-Yu) of its particles' volume-mean
        diameter; in between K falls linearly from K_rock once the intact
        fraction f of the cell's bond ends drops below intactFraction;
      - each broken bond (a break event of libdem) adds the cubic-law
        conductivity a w^3/(12 V_c) (I - e e) of a crack facet normal to the
        bond, aperture w = current surface separation + residualAperture,
        facet area a = (R_A + R_B)^2, half to each of its particles, and
        each particle's part over the cells its volume went to (the
        void-fraction model's shares), as are its volume, velocity and
        intact-bond count.

    The permeability tensor k = n^2 mu/K_mat I + k_frac; K = n^2 mu k^-1/S,
    with the mobility scale S (mobilityScale): the fluid's k/mu times S in
    every cell, so that pore pressure diffuses S times faster than in the
    rock it stands for. A ramp of t_sim simulated seconds then has the
    t_ramp/t_diff of a physical ramp of S t_sim (SPEC 5b, Time scales).
    The steady drag does not depend on S (Eq 12).

    A bond of an end outside the mesh contributes nothing there.

Usage
    constant/couplingProperties:
    \verbatim
    permeabilityModel   bondedRock;
    bondedRockCoeffs
    {
        permeability        1e-19;  // k_m [m^2], > 0
        residualAperture    1e-6;   // w_r [m], >= 0
        intactFraction      0.5;    // f_c, (0, 1]
        mobilityScale       1;      // S, > 0
        fractureFlow        yes;    // broken bonds conduct
    }
    forceModels         (pressureGradient);
    \endverbatim

    \table
        Property         | Description                      | Required | Default
        permeability     | intact rock k_m [m^2], > 0       | yes      |
        residualAperture | closed-crack aperture [m], >= 0  | yes      |
        intactFraction   | f_c, (0, 1]                      | no       | 0.5
        mobilityScale    | fluid-time scale S, > 0          | no       | 1
        fractureFlow     | broken bonds conduct (cubic law) | no       | yes
    \endtable

    Writes kPerm (the permeability tensor [m^2]) at write times.

SourceFiles
    bondedRock.C

\*---------------------------------------------------------------------------*/

#ifndef bpmBondedRock_H
#define bpmBondedRock_H

#include "permeabilityModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{
namespace permeabilityModels
{

/*---------------------------------------------------------------------------*\
                          Class bondedRock Declaration
\*---------------------------------------------------------------------------*/

class bondedRock
:
    public permeabilityModel
{
    // Private Data

        //- Intact rock permeability k_m [m^2]
        const scalar km_;

        //- Residual aperture w_r [m]
        const scalar residualAperture_;

        //- Intact fraction f_c down to which the cell keeps K_rock
        const scalar intactFraction_;

        //- Mobility (fluid-time) scale S
        const scalar mobilityScale_;

        //- Do broken bonds conduct (the cubic law)? Off: the impermeable
        //  limit of the benchmark (the bore pressure loads the bore wall)
        const bool fractureFlow_;


public:

    //- Runtime type information
    TypeName("bondedRock");


    // Constructors

        bondedRock(const dictionary& coeffs, const fvMesh& mesh);


    // Member Functions

        void update
        (
            const couplingParticles& particles,
            const particleCellWeights& weights,
            const bondNetwork& bonds,
            const volScalarField& n,
            const volVectorField& U,
            const volScalarField& rho,
            const volScalarField& mu
        ) override;

        scalar permeability() const { return km_; }
        scalar residualAperture() const { return residualAperture_; }
        scalar mobilityScale() const override { return mobilityScale_; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace permeabilityModels
} // End namespace bpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
