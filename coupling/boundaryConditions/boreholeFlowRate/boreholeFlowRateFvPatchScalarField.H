/*---------------------------------------------------------------------------*\
  bpmFoam: CFD-DEM fracturing of bonded-particle rock
-------------------------------------------------------------------------------
Class
    Foam::bpm::boreholeFlowRateFvPatchScalarField

Description
    Injection by flow-rate control (SPEC 6): the pressure of a borehole
    patch into which a pump delivers the volume rate Q(t). The bore is one
    lumped volume V_b of fluid of compressibility c_b, at the uniform
    pressure p_b it imposes on the patch (a fixed value), so that

        V_b c_b dp_b/dt = Q(t) - sum_f T_f (p_b - p_f,cell)

    with F(p_b) the volume rate from the bore into the cells, the fluid's
    flux through the patch of the pressure equation just solved (bpmFoam's
    pressure equations call solved() after each solve). F is linear in p_b
    for a given pressure matrix, so each update is one Newton step from the
    latest solve (p_ref, F_ref),

        p_b = p_ref + (Q - C (p_ref - p_b^o)/dt - F_ref)/(C/dt + G),

    C = V_b c_b, with G = dF/dp_b the secant of the last two solves (in the
    first step against the state it started from; before any solve, the
    faces' two-point coefficients sum n_f Dp_f |S_f| delta_f). Implicit, so
    stable when a fracture opens and G grows by orders of magnitude (an
    explicit update would need dt < C/G, ~1e-6 s then). p_b^o of a step is
    the bore's own volume balance with the flux that left it in the step
    before, so the injected volume is exact whatever the correctors'
    convergence; it and G are written (storedPressure, conductance) for a
    restart, with the latest solve (solvedPressure, solvedOutflow) and the
    imposed p_b (boreholePressure), all to 17 digits: a restart goes on
    bit for bit as the uninterrupted run.

    With a permeability model's mobilityScale S the simulated time runs S
    times faster than the physical one: Q here is the simulated rate, S
    times the physical pump rate for the same pressure history in units of
    the scaled time (doc/models/injection.md).

Usage
    \verbatim
    borehole
    {
        type            boreholeFlowRate;
        flowRate        table ((0 0) (0.002 0) (0.0021 1e-8)); // Q(t) [m^3/s]
        volume          1.6e-7;     // V_b [m^3]: bore and line, > 0
        compressibility 4.6e-10;    // c_b [1/Pa], > 0
        value           uniform 0;  // p_b at the start [Pa]
    }
    \endverbatim

    Optional: `Dp`, `n` and `phi` (defaults Dp, n, phi), the names of the
    face coefficient, the void fraction and the face flux. A missing or non-positive
    `volume` or `compressibility` stops with an error naming the field
    file and the keyword.

SourceFiles
    boreholeFlowRateFvPatchScalarField.C

\*---------------------------------------------------------------------------*/

#ifndef bpm_boreholeFlowRateFvPatchScalarField_H
#define bpm_boreholeFlowRateFvPatchScalarField_H

#include "fixedValueFvPatchFields.H"
#include "Function1.H"
#include "volFieldsFwd.H"

namespace Foam
{
namespace bpm
{

class boreholeFlowRateFvPatchScalarField
:
    public fixedValueFvPatchScalarField
{
    // Private data

        //- Q(t), the volume rate into the bore [m^3/s]
        autoPtr<Function1<scalar>> flowRate_;

        //- The bore's constants
        struct Parameters
        {
            //- V_b [m^3] and c_b [1/Pa]
            scalar volume;
            scalar compressibility;

            //- Names of the face coefficient, the void fraction and the
            //  face flux
            word DpName;
            word nName;
            word phiName;
        } params_;

        //- The bore's state between updates and solves
        struct State
        {
            //- p_b at the end of the last completed time step (its volume
            //  balance's), and of the latest update
            scalar pOld = 0;
            scalar pBore = 0;

            //- The time index of pOld
            label timeIndex = -1;

            //- Q of the latest update (the step being solved) [m^3/s]
            scalar qLast = 0;

            //- G = dF/dp_b, the conductance the bore sees [m^3/(Pa s)]:
            //  the secant of the last two solves (0: not known yet)
            scalar slope = 0;

            //- p_b and F of the latest solve, and how many in this step
            //  (0 from a start or restart until the first solve)
            scalar pSolved = 0;
            scalar FSolved = 0;
            label nSolved = 0;

            //- A solve has been recorded (since the start, or by the run
            //  that wrote the restart's state)
            bool everSolved = false;

            //- At a restart, p_b of the writing run's volume balance (its
            //  storedPressure), until the first solve
            scalar pStored = 0;

            //- p_b and F the time step started from
            scalar pStart = 0;
            scalar FStart = 0;
        } state_;

        //- The volume rate out of the bore into the cells, sum n_f phi
        //  (0 before the fluxes exist)
        scalar outflow() const;

        //- p_b of the bore's volume balance over the last time step with
        //  the flux that left it
        scalar storedPressure() const;

        //- Read a positive scalar keyword, FatalIOError otherwise
        static scalar readPositive(const dictionary& dict, const word& key);

public:

    //- Runtime type information
    TypeName("boreholeFlowRate");


    // Constructors

        boreholeFlowRateFvPatchScalarField
        (
            const fvPatch&,
            const DimensionedField<scalar, volMesh>&
        );

        boreholeFlowRateFvPatchScalarField
        (
            const fvPatch&,
            const DimensionedField<scalar, volMesh>&,
            const dictionary&
        );

        boreholeFlowRateFvPatchScalarField
        (
            const boreholeFlowRateFvPatchScalarField&,
            const fvPatch&,
            const DimensionedField<scalar, volMesh>&,
            const fvPatchFieldMapper&
        );

        boreholeFlowRateFvPatchScalarField
        (
            const boreholeFlowRateFvPatchScalarField&
        );

        virtual tmp<fvPatchScalarField> clone() const
        {
            return tmp<fvPatchScalarField>
            (
                new boreholeFlowRateFvPatchScalarField(*this)
            );
        }

        boreholeFlowRateFvPatchScalarField
        (
            const boreholeFlowRateFvPatchScalarField&,
            const DimensionedField<scalar, volMesh>&
        );

        virtual tmp<fvPatchScalarField> clone
        (
            const DimensionedField<scalar, volMesh>& iF
        ) const
        {
            return tmp<fvPatchScalarField>
            (
                new boreholeFlowRateFvPatchScalarField(*this, iF)
            );
        }


    // Member functions

        //- The bore pressure p_b [Pa]
        scalar boreholePressure() const
        {
            return state_.pBore;
        }

        //- The pump's rate now [m^3/s]
        scalar flowRate() const;

        //- Record F(p_b), the volume rate out of the bore, of the solve
        //  just done
        void solved(const scalar F);

        //- After each solve of the pressure equation: solved() on every
        //  boreholeFlowRate patch of p, with F from the volume flux of the
        //  fluid balance just solved (outward normal; in rock relative to
        //  the skeleton, permeablePEqn.H)
        static void solved
        (
            volScalarField& p,
            const surfaceScalarField& volumeFlux
        );

        //- Solve the bore's balance for p_b and impose it
        virtual void updateCoeffs();

        virtual void write(Ostream&) const;
};

} // End namespace bpm
} // End namespace Foam

#endif
