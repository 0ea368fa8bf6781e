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

    with T_f = n_f Dp_f |S_f| delta_f the pressure equation's two-point
    coefficient of the face (bpmFoam's Dp: the volume flux of the fluid
    per pressure difference, the field named by `Dp`, n_f the void
    fraction of the face). It is solved implicitly in p_b against the
    cells' latest pressures each time the pressure equation is assembled,

        p_b = (C p_b^o/dt + Q + sum T_f p_c)/(C/dt + sum T_f),  C = V_b c_b,

    so that the bore's balance converges with the correctors and stays
    stable when a fracture opens and sum T_f grows by orders of magnitude
    (an explicit update would need dt < C/sum T_f, ~1e-6 s then). Before
    the pressure equation has been assembled once (no `Dp` yet) the bore is
    sealed: p_b = p_b^o + Q dt/C.

    The explicit part of the face flux (the skeleton-relative phiHbyA) is
    not in T_f: in rock it is zero (permeablePEqn.H); in a pack or open
    fluid at the bore wall the balance is then that of the pressure-driven
    flux alone.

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

    Optional: `Dp` (default Dp) and `n` (default n), the names of the face
    coefficient and of the void fraction. A missing or non-positive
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

        //- V_b [m^3]
        scalar volume_;

        //- c_b [1/Pa]
        scalar compressibility_;

        //- Names of the face coefficient and of the void fraction
        word DpName_;
        word nName_;
        word phiName_;

        //- p_b at the end of the last completed time step
        scalar pOld_;

        //- p_b of the latest update
        scalar pBore_;

        //- The time index of pOld_
        label timeIndex_;

        //- True from a (re)start until the first new time step
        bool restarted_;

        //- Q of the latest update (the step being solved) [m^3/s]
        scalar qLast_;

        //- G = dF/dp_b, the conductance the bore sees [m^3/(Pa s)]: the
        //  secant of the last two solves (0: not known yet)
        scalar slope_;

        //- p_b and F of the latest solve in this time step, and how many
        scalar pSolved_;
        scalar FSolved_;
        label nSolved_;

        //- A solve has been recorded since the (re)start
        bool everSolved_;

        //- p_b and F the time step started from
        scalar pStart_;
        scalar FStart_;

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
            return pBore_;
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
