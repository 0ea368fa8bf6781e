/*---------------------------------------------------------------------------*\
  bpmFoam: CFD-DEM fracturing of bonded-particle rock
\*---------------------------------------------------------------------------*/

#include "boreholeFlowRateFvPatchScalarField.H"
#include "addToRunTimeSelectionTable.H"
#include "surfaceFields.H"
#include "volFields.H"

#include <limits>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::bpm::boreholeFlowRateFvPatchScalarField::readPositive
(
    const dictionary& dict,
    const word& key
)
{
    const scalar value = dict.get<scalar>(key);
    if (!(value > 0) || !std::isfinite(value))
    {
        FatalIOErrorInFunction(dict)
            << "boreholeFlowRate: " << key << " " << value
            << " must be positive and finite" << nl
            << exit(FatalIOError);
    }
    return value;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::bpm::boreholeFlowRateFvPatchScalarField::
boreholeFlowRateFvPatchScalarField
(
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF
)
:
    fixedValueFvPatchScalarField(p, iF),
    flowRate_(),
    params_{1, 1, "Dp", "n", "phi"},
    state_()
{}


Foam::bpm::boreholeFlowRateFvPatchScalarField::
boreholeFlowRateFvPatchScalarField
(
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF,
    const dictionary& dict
)
:
    fixedValueFvPatchScalarField(p, iF, dict, false),
    flowRate_(Function1<scalar>::New("flowRate", dict)),
    params_
    {
        readPositive(dict, "volume"),
        readPositive(dict, "compressibility"),
        dict.getOrDefault<word>("Dp", "Dp"),
        dict.getOrDefault<word>("n", "n"),
        dict.getOrDefault<word>("phi", "phi")
    },
    state_()
{
    // p_b: the area-weighted mean of the value given; on a restart the
    // bore's own pressure from its volume balance, written with the value
    // (it differs from the value by the last corrector's residual)
    const scalarField value("value", dict, p.size());
    const scalar area = gSum(p.magSf());
    state_.pBore = area > 0 ? gSum(value*p.magSf())/area : 0;
    state_.pBore = dict.getOrDefault<scalar>("storedPressure", state_.pBore);
    state_.pOld = state_.pBore;
    state_.slope = dict.getOrDefault<scalar>("conductance", 0);
    state_.timeIndex = db().time().timeIndex();

    if (dict.readIfPresent("solvedPressure", state_.pSolved))
    {
        // A restart where the writing run stood (write() gives all of it
        // to 17 digits): the latest solve, the reference of the next
        // step's Newton update; the balance's pressure, that step's p_b^o;
        // the imposed value as it was
        state_.FSolved = dict.get<scalar>("solvedOutflow");
        state_.everSolved = true;
        state_.pStored = state_.pBore;
        state_.pBore = dict.get<scalar>("boreholePressure");
        fvPatchScalarField::operator=(value);
    }
    else
    {
        fvPatchScalarField::operator=(state_.pBore);
    }
}


Foam::bpm::boreholeFlowRateFvPatchScalarField::
boreholeFlowRateFvPatchScalarField
(
    const boreholeFlowRateFvPatchScalarField& ptf,
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    fixedValueFvPatchScalarField(ptf, p, iF, mapper),
    flowRate_(ptf.flowRate_.clone()),
    params_(ptf.params_),
    state_(ptf.state_)
{}


Foam::bpm::boreholeFlowRateFvPatchScalarField::
boreholeFlowRateFvPatchScalarField
(
    const boreholeFlowRateFvPatchScalarField& ptf
)
:
    fixedValueFvPatchScalarField(ptf),
    flowRate_(ptf.flowRate_.clone()),
    params_(ptf.params_),
    state_(ptf.state_)
{}


Foam::bpm::boreholeFlowRateFvPatchScalarField::
boreholeFlowRateFvPatchScalarField
(
    const boreholeFlowRateFvPatchScalarField& ptf,
    const DimensionedField<scalar, volMesh>& iF
)
:
    fixedValueFvPatchScalarField(ptf, iF),
    flowRate_(ptf.flowRate_.clone()),
    params_(ptf.params_),
    state_(ptf.state_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::bpm::boreholeFlowRateFvPatchScalarField::flowRate() const
{
    return flowRate_->value(db().time().timeOutputValue());
}


Foam::scalar
Foam::bpm::boreholeFlowRateFvPatchScalarField::outflow() const
{
    if
    (
        !db().foundObject<surfaceScalarField>(params_.phiName)
     || !db().foundObject<volScalarField>(params_.nName)
    )
    {
        return 0;
    }
    const fvsPatchScalarField& phi =
        patch().lookupPatchField<surfaceScalarField, scalar>(params_.phiName);
    const fvPatchScalarField& n =
        patch().lookupPatchField<volScalarField, scalar>(params_.nName);
    // phi points out of the fluid domain, into the bore
    return -gSum(n*phi);
}


Foam::scalar
Foam::bpm::boreholeFlowRateFvPatchScalarField::storedPressure() const
{
    // Just after a start or restart nothing has been solved: p_b is the
    // value read
    if (state_.nSolved == 0)
    {
        return state_.everSolved ? state_.pStored : state_.pBore;
    }

    // The lagged cells of the last corrector leave the imposed p_b off the
    // bore's balance by the corrector's residual; the balance with the
    // fluid's own flux out (n_f phi on the patch) keeps the bore's volume
    // exact: C (p - p^o)/dt = Q - Q_out
    const scalar C = params_.volume*params_.compressibility;
    const scalar dt = db().time().deltaTValue();
    return state_.pOld + dt*(state_.qLast - state_.FSolved)/C;
}


void Foam::bpm::boreholeFlowRateFvPatchScalarField::updateCoeffs()
{
    if (updated())
    {
        return;
    }

    const Time& time = db().time();
    if (time.timeIndex() != state_.timeIndex)
    {
        // A new time step: the bore's old pressure is the one its volume
        // balance gives for the last step with the flux that left it
        state_.pOld = storedPressure();
        state_.pStart = state_.everSolved ? state_.pSolved : state_.pBore;
        state_.FStart = state_.everSolved ? state_.FSolved : outflow();
        state_.timeIndex = time.timeIndex();
        state_.nSolved = 0;
    }

    const scalar C = params_.volume*params_.compressibility;
    const scalar dt = time.deltaTValue();
    const scalar Q = flowRate();
    state_.qLast = Q;

    // The bore's balance f(p_b) = C (p_b - p^o)/dt + F(p_b) - Q = 0, F the
    // volume rate out of the bore that the pressure equation gives for p_b:
    // one Newton step from the latest solve (p_ref, F_ref) with the slope
    // G = dF/dp_b. F is linear in p_b for a given matrix, so with the
    // secant slope of the last two solves (solved(), called by the
    // pressure equation after each solve) the step is exact. Before two
    // solves, the slope of the last step, and at the start the faces'
    // two-point coefficients sum T_f (an upper bound: the cells' pressure
    // follows the bore's)
    scalar pRef = state_.pBore;
    scalar FRef = outflow();
    if (state_.everSolved)
    {
        // This step's latest solve, or the last step's final one
        pRef = state_.pSolved;
        FRef = state_.FSolved;
    }

    scalar G = state_.slope;
    if (!(G > 0) && db().foundObject<surfaceScalarField>(params_.DpName))
    {
        const fvsPatchScalarField& Dp =
            patch().lookupPatchField<surfaceScalarField, scalar>(params_.DpName);
        const fvPatchScalarField& n =
            patch().lookupPatchField<volScalarField, scalar>(params_.nName);
        G = gSum(n*Dp*patch().magSf()*patch().deltaCoeffs());
    }
    G = max(G, scalar(0));

    state_.pBore = pRef + (Q - C*(pRef - state_.pOld)/dt - FRef)/(C/dt + G);

    if (!std::isfinite(state_.pBore))
    {
        FatalErrorInFunction
            << "boreholeFlowRate on patch " << patch().name()
            << " of field " << internalField().name()
            << ": the bore pressure is not finite at t = "
            << time.timeName() << " (flowRate " << Q << ", volume "
            << params_.volume << ", compressibility " << params_.compressibility << ")"
            << exit(FatalError);
    }

    fvPatchScalarField::operator==(state_.pBore);

    fixedValueFvPatchScalarField::updateCoeffs();
}


void Foam::bpm::boreholeFlowRateFvPatchScalarField::solved(const scalar F)
{
    // The secant against the step's previous solve; before any slope is
    // known (the first step), against the state the step started from
    const bool secant = state_.nSolved > 0 || !(state_.slope > 0);
    const scalar p0 = state_.nSolved > 0 ? state_.pSolved : state_.pStart;
    const scalar F0 = state_.nSolved > 0 ? state_.FSolved : state_.FStart;
    const scalar dp = state_.pBore - p0;
    if (secant && mag(dp) > 1e-9*max(mag(state_.pBore), mag(p0)))
    {
        const scalar G = (F - F0)/dp;
        if (G > 0 && std::isfinite(G))
        {
            state_.slope = G;
        }
    }
    state_.pSolved = state_.pBore;
    state_.FSolved = F;
    ++state_.nSolved;
    state_.everSolved = true;
}


void Foam::bpm::boreholeFlowRateFvPatchScalarField::solved
(
    volScalarField& p,
    const surfaceScalarField& volumeFlux
)
{
    forAll(p.boundaryFieldRef(), patchi)
    {
        fvPatchScalarField& pp = p.boundaryFieldRef()[patchi];
        if (isA<boreholeFlowRateFvPatchScalarField>(pp))
        {
            // volumeFlux points out of the fluid domain, into the bore
            refCast<boreholeFlowRateFvPatchScalarField>(pp).solved
            (
                -gSum(volumeFlux.boundaryField()[patchi])
            );
        }
    }
}


void Foam::bpm::boreholeFlowRateFvPatchScalarField::write(Ostream& os) const
{
    fvPatchScalarField::write(os);
    flowRate_->writeData(os);
    os.writeEntry("volume", params_.volume);
    os.writeEntry("compressibility", params_.compressibility);
    os.writeEntryIfDifferent<word>("Dp", "Dp", params_.DpName);
    os.writeEntryIfDifferent<word>("n", "n", params_.nName);
    os.writeEntryIfDifferent<word>("phi", "phi", params_.phiName);
    // The state, to 17 digits whatever writePrecision is, so that a
    // restart continues exactly as the run would have
    const int precision = os.precision
    (
        std::numeric_limits<scalar>::max_digits10
    );
    os.writeEntry("storedPressure", storedPressure());
    os.writeEntry("conductance", state_.slope);
    if (state_.everSolved)
    {
        os.writeEntry("boreholePressure", state_.pBore);
        os.writeEntry("solvedPressure", state_.pSolved);
        os.writeEntry("solvedOutflow", state_.FSolved);
    }
    os.precision(precision);
    writeEntry("value", os);
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{
    makePatchTypeField
    (
        fvPatchScalarField,
        boreholeFlowRateFvPatchScalarField
    );
}
}

// ************************************************************************* //
