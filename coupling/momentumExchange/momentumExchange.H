/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Class
    Foam::bpm::momentumExchange

Description
    The cell fields of the particle-fluid momentum exchange, from the
    particles' fluid forces F_i and drag coefficients beta_i (forceModels),
    spread over cells with the void-fraction model's shares w_ic
    (particleCellWeights; centre: 1 in the centre's cell):

        Ksl = sum_i w_ic beta_i/V_c                      [kg/(m^3 s)]
        Us  = sum_i w_ic beta_i v_i/sum_i w_ic beta_i           [m/s]
        Fp  = sum_i w_ic F_i/V_c                         [N/m^3]

    Written at each write time as Ksl (the drag coefficient field), Us
    (the particle velocity the drag acts against) and Fp (the particle
    force field: the fluid force on the particles per unit volume; the
    fluid receives -Fp through its drag and pressure terms). Since the
    shares of a particle sum to 1, sum_c Fp V_c = sum_i F_i and
    sum_c Ksl V_c = sum_i beta_i.

    so that the drag the fluid loses in cell c, sum_i w_ic beta_i
    (U_c - v_i)/V_c, is Ksl (U - Us): bpmFoam's UEqn takes it as the semi-implicit source
    -Ksl U (implicit) + Ksl Us (explicit), equal and opposite to the drag
    on the particles.

SourceFiles
    momentumExchange.C

\*---------------------------------------------------------------------------*/

#ifndef bpmMomentumExchange_H
#define bpmMomentumExchange_H

#include "volFields.H"

#include "couplingParticles.H"
#include "particleCellWeights.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{

/*---------------------------------------------------------------------------*\
                      Class momentumExchange Declaration
\*---------------------------------------------------------------------------*/

class momentumExchange
{
    // Private Data

        const fvMesh& mesh_;

        //- Drag coefficient per unit volume [kg/(m^3 s)]
        volScalarField Ksl_;

        //- Drag-weighted particle velocity [m/s]
        volVectorField Us_;

        //- Fluid force on the particles per unit volume [N/m^3]
        volVectorField Fp_;


public:

    // Constructors

        explicit momentumExchange(const fvMesh& mesh);


    // Member Functions

        //- Set the fields from the particles' forces and drag coefficients
        void update
        (
            const couplingParticles& particles,
            const particleCellWeights& weights,
            const vectorField& force,
            const scalarField& beta
        );

        const volScalarField& Ksl() const { return Ksl_; }
        const volVectorField& Us() const { return Us_; }
        const volVectorField& Fp() const { return Fp_; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace bpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
