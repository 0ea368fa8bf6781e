/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Namespace
    Foam::bpm::permeabilityModels

Class
    Foam::bpm::permeabilityModel

Description
    Base class of the cell permeability models (SPEC 5b): each sets, at every
    exchange, the resistance tensor K of each cell [kg/(m^3 s)], the drag
    per unit cell volume K (u - u_s) between the fluid (interstitial
    velocity u) and the cell's solid (volume-mean particle velocity u_s),
    and the permeability tensor k = n^2 mu K^-1 [m^2] it stands for.

    The fluid takes -K (u - u_s) implicitly as a tensor (bpmFoam's
    permeableUEqn.H, permeablePEqn.H: porousSimpleFoam's implicit porosity
    in the porosity-weighted equations); each particle i of a cell gets its
    volume share of the reaction,

        F_i = V_i/(1 - n) K (u - u_s),

    so that in steady flow the drag plus the pressure-gradient force on a
    particle is Eq 12, -V_i grad p/(1 - n), whatever k. The drag acts
    against the cell's mean particle velocity, not each particle's own:
    with the K of a tight rock (n^2 mu/k_m ~ 1e15 kg/(m^3 s)) a particle's
    vibration would otherwise become a force far above its bonds'. The
    particles' volume, velocity and bonds count in each cell with the
    void-fraction model's shares (divided: the cells a particle overlaps),
    so that every cell with solid (n < 1) has a resistance.

    With a model other than none, list only the non-drag force models in
    forceModels (pressureGradient): the model is the drag.

Usage
    constant/couplingProperties:
    \verbatim
    permeabilityModel   bondedRock;     // default none
    bondedRockCoeffs    { permeability 1e-19; residualAperture 1e-6; }
    \endverbatim

    Models: bondedRock, none.

SourceFiles
    permeabilityModel.C
    permeabilityModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef bpmPermeabilityModel_H
#define bpmPermeabilityModel_H

#include "fvMesh.H"
#include "volFields.H"
#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

#include <optional>

#include "couplingParticles.H"
#include "bondNetwork.H"
#include "particleCellWeights.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{

/*---------------------------------------------------------------------------*\
                      Class permeabilityModel Declaration
\*---------------------------------------------------------------------------*/

class permeabilityModel
{
protected:

    // Protected Data

        //- The <model>Coeffs sub-dictionary (empty if absent)
        const dictionary coeffs_;

        const fvMesh& mesh_;

        //- Resistance tensor K [kg/(m^3 s)]
        volSymmTensorField K_;

        //- K's eigen-decomposition per cell, K = sum_i KValues_i a_i a_i
        //  with a_i the rows of KAxes (identity and 0 where K = 0): the
        //  solver inverts A I + K/rho from it (rTU), since a cofactor
        //  inverse cancels to zero when K spans 1e6 and more between the
        //  directions along and across a crack
        tensorField KAxes_;
        vectorField KValues_;

        //- Permeability tensor k = n^2 mu K^-1 of the cells with solid
        //  [m^2] (zero where there is none); written for paraFoam
        volSymmTensorField k_;

        //- Volume-mean particle velocity of each cell [m/s]
        volVectorField Us_;

        //- The share of the skeleton's volume change ddt(n) that pumps
        //  fluid in the mass balance [-]: 1 in a granular pack, 0 in
        //  intact rock (see rockPermeability.md, Mass balance)
        volScalarField pumping_;


    // Protected Member Functions

        //- A scalar of coeffs, >= 0 (positive: > 0) and <= upper;
        //  required without a default. FatalIOError naming the file and
        //  the keyword for a missing, non-finite or out-of-range value
        scalar readCoeff
        (
            const word& keyword,
            const bool positive,
            const std::optional<scalar> defaultValue = std::nullopt,
            const scalar upper = GREAT
        ) const;


public:

    //- Runtime type information
    TypeName("permeabilityModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            permeabilityModel,
            dictionary,
            (
                const dictionary& coeffs,
                const fvMesh& mesh
            ),
            (coeffs, mesh)
        );


    // Constructors

        permeabilityModel(const dictionary& coeffs, const fvMesh& mesh);

        //- No copy construct
        permeabilityModel(const permeabilityModel&) = delete;


    // Selectors

        //- The model of the keyword permeabilityModel of couplingDict
        //  (default none), with its <model>Coeffs
        static autoPtr<permeabilityModel> New
        (
            const dictionary& couplingDict,
            const fvMesh& mesh
        );


    //- Destructor
    virtual ~permeabilityModel() = default;


    // Member Functions

        //- Whether the model adds a resistance (none: false, and the
        //  solver runs its scalar-drag equations unchanged)
        virtual bool active() const { return true; }

        //- The mobility (fluid-time) scale S: the fluid runs S times
        //  faster than the DEM (1: not scaled)
        virtual scalar mobilityScale() const { return 1; }

        //- Set K, k and Us from the particles (located, and spread over
        //  cells with the void-fraction model's shares), the bonds, and
        //  the fluid's n, U, rho and mu
        virtual void update
        (
            const couplingParticles& particles,
            const particleCellWeights& weights,
            const bondNetwork& bonds,
            const volScalarField& n,
            const volVectorField& U,
            const volScalarField& rho,
            const volScalarField& mu
        ) = 0;

        //- Add F_i = sum_c w_ic V_i/(1 - n_c) D_c to each particle inside
        //  the mesh [N], over the cells c its volume went to with the
        //  shares w_ic (centre: its centre's cell), so that the particles
        //  of a cell take its drag D V_c in total. The drag per unit volume
        //      D = (1 - pumping) darcyDrag + pumping K (U - Us):
        //  in rock the quasi-static (Darcy) drag darcyDrag = n (rho g -
        //  grad p) that the fluid's momentum balance gives when its inertia
        //  is negligible, in a pack K (U - Us). Why not K (U - Us) in rock:
        //  the DEM holds the force over the fluid step while its particles
        //  move, and K V dt/m ~ 1e5 there (K ~ 1e13 kg/(m^3 s)): a force
        //  from a relative velocity that the skeleton's motion changes
        //  within the step overshoots by that factor (explicit coupling of
        //  a stiff drag)
        void addForce
        (
            const couplingParticles& particles,
            const particleCellWeights& weights,
            const volScalarField& n,
            const volVectorField& U,
            const volVectorField& darcyDrag,
            vectorField& force
        ) const;

        const volSymmTensorField& K() const { return K_; }

        //- inv(A I + K/rho) of cell c, from K's eigen-decomposition
        tensor rTU(const label c, const scalar A, const scalar rho) const;

        //- rTU & (b + K Us/rho) of cell c, in K's eigenbasis:
        //      sum_i a_i (a_i.b + kappa_i/rho a_i.Us)/(A + kappa_i/rho)
        //  (the solver's HbyA with b = H). A skeleton moving at Us with
        //  b = A Us gives back Us to round-off whatever K: the product of
        //  the stored tensors rTU and K, whose eigenvalues span 1e16 and
        //  more across a crack, would lose it
        vector rTUdot
        (
            const label c,
            const scalar A,
            const scalar rho,
            const vector& b
        ) const;

        const volSymmTensorField& k() const { return k_; }
        const volVectorField& Us() const { return Us_; }
        const volScalarField& pumping() const { return pumping_; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace bpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
