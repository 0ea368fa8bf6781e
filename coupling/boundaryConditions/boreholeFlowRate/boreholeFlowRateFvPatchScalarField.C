/*---------------------------------------------------------------------------*\
  bpmFoam: CFD-DEM fracturing of bonded-particle rock
\*---------------------------------------------------------------------------*/

#include "boreholeFlowRateFvPatchScalarField.H"
#include "addToRunTimeSelectionTable.H"
#include "surfaceFields.H"
#include "volFields.H"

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
    volume_(1),
    compressibility_(1),
    DpName_("Dp"),
    nName_("n"),
    phiName_("phi"),
    pOld_(0),
    pBore_(0),
    timeIndex_(-1),
    restarted_(true),
    qLast_(0),
    slope_(0),
    pSolved_(0),
    FSolved_(0),
    nSolved_(0),
    everSolved_(false),
    pStart_(0),
    FStart_(0)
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
    volume_(readPositive(dict, "volume")),
    compressibility_(readPositive(dict, "compressibility")),
    DpName_(dict.getOrDefault<word>("Dp", "Dp")),
    nName_(dict.getOrDefault<word>("n", "n")),
    phiName_(dict.getOrDefault<word>("phi", "phi")),
    pOld_(0),
    pBore_(0),
    timeIndex_(db().time().timeIndex()),
    restarted_(true),
    qLast_(0),
    slope_(0),
    pSolved_(0),
    FSolved_(0),
    nSolved_(0),
    everSolved_(false),
    pStart_(0),
    FStart_(0)
{
    // p_b: the area-weighted mean of the value given (uniform in a case
    // that starts or restarts from this condition's own write)
    const scalarField value("value", dict, p.size());
    const scalar area = gSum(p.magSf());
    pBore_ = area > 0 ? gSum(value*p.magSf())/area : 0;
    // A restart: the bore's own pressure from its volume balance, written
    // with the value (it differs from the value by the last corrector's
    // residual)
    pBore_ = dict.getOrDefault<scalar>("storedPressure", pBore_);
    pOld_ = pBore_;
    slope_ = dict.getOrDefault<scalar>("conductance", 0);
    fvPatchScalarField::operator=(pBore_);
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
    volume_(ptf.volume_),
    compressibility_(ptf.compressibility_),
    DpName_(ptf.DpName_),
    nName_(ptf.nName_),
    phiName_(ptf.phiName_),
    pOld_(ptf.pOld_),
    pBore_(ptf.pBore_),
    timeIndex_(ptf.timeIndex_),
    restarted_(ptf.restarted_),
    qLast_(ptf.qLast_),
    slope_(ptf.slope_),
    pSolved_(ptf.pSolved_),
    FSolved_(ptf.FSolved_),
    nSolved_(ptf.nSolved_),
    everSolved_(ptf.everSolved_),
    pStart_(ptf.pStart_),
    FStart_(ptf.FStart_)
{}


Foam::bpm::boreholeFlowRateFvPatchScalarField::
boreholeFlowRateFvPatchScalarField
(
    const boreholeFlowRateFvPatchScalarField& ptf
)
:
    fixedValueFvPatchScalarField(ptf),
    flowRate_(ptf.flowRate_.clone()),
    volume_(ptf.volume_),
    compressibility_(ptf.compressibility_),
    DpName_(ptf.DpName_),
    nName_(ptf.nName_),
    phiName_(ptf.phiName_),
    pOld_(ptf.pOld_),
    pBore_(ptf.pBore_),
    timeIndex_(ptf.timeIndex_),
    restarted_(ptf.restarted_),
    qLast_(ptf.qLast_),
    slope_(ptf.slope_),
    pSolved_(ptf.pSolved_),
    FSolved_(ptf.FSolved_),
    nSolved_(ptf.nSolved_),
    everSolved_(ptf.everSolved_),
    pStart_(ptf.pStart_),
    FStart_(ptf.FStart_)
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
    volume_(ptf.volume_),
    compressibility_(ptf.compressibility_),
    DpName_(ptf.DpName_),
    nName_(ptf.nName_),
    phiName_(ptf.phiName_),
    pOld_(ptf.pOld_),
    pBore_(ptf.pBore_),
    timeIndex_(ptf.timeIndex_),
    restarted_(ptf.restarted_),
    qLast_(ptf.qLast_),
    slope_(ptf.slope_),
    pSolved_(ptf.pSolved_),
    FSolved_(ptf.FSolved_),
    nSolved_(ptf.nSolved_),
    everSolved_(ptf.everSolved_),
    pStart_(ptf.pStart_),
    FStart_(ptf.FStart_)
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
        !db().foundObject<surfaceScalarField>(phiName_)
     || !db().foundObject<volScalarField>(nName_)
    )
    {
        return 0;
    }
    const fvsPatchScalarField& phi =
        patch().lookupPatchField<surfaceScalarField, scalar>(phiName_);
    const fvPatchScalarField& n =
        patch().lookupPatchField<volScalarField, scalar>(nName_);
    // phi points out of the fluid domain, into the bore
    return -gSum(n*phi);
}


Foam::scalar
Foam::bpm::boreholeFlowRateFvPatchScalarField::storedPressure() const
{
    // Just after a start or restart the step has not been solved: p_b is
    // the stored value read
    if (restarted_ || timeIndex_ < 0)
    {
        return pBore_;
    }

    // The lagged cells of the last corrector leave the imposed p_b off the
    // bore's balance by the corrector's residual; the balance with the
    // fluid's own flux out (n_f phi on the patch) keeps the bore's volume
    // exact: C (p - p^o)/dt = Q - Q_out
    const scalar C = volume_*compressibility_;
    const scalar dt = db().time().deltaTValue();
    return pOld_ + dt*(qLast_ - (nSolved_ > 0 ? FSolved_ : outflow()))/C;
}


void Foam::bpm::boreholeFlowRateFvPatchScalarField::updateCoeffs()
{
    if (updated())
    {
        return;
    }

    const Time& time = db().time();
    if (time.timeIndex() != timeIndex_)
    {
        // A new time step: the bore's old pressure is the one its volume
        // balance gives for the last step with the flux that left it
        pOld_ = storedPressure();
        pStart_ = everSolved_ ? pSolved_ : pBore_;
        FStart_ = everSolved_ ? FSolved_ : outflow();
        timeIndex_ = time.timeIndex();
        restarted_ = false;
        nSolved_ = 0;
    }

    const scalar C = volume_*compressibility_;
    const scalar dt = time.deltaTValue();
    const scalar Q = flowRate();
    qLast_ = Q;

    // The bore's balance f(p_b) = C (p_b - p^o)/dt + F(p_b) - Q = 0, F the
    // volume rate out of the bore that the pressure equation gives for p_b:
    // one Newton step from the latest solve (p_ref, F_ref) with the slope
    // G = dF/dp_b. F is linear in p_b for a given matrix, so with the
    // secant slope of the last two solves (solved(), called by the
    // pressure equation after each solve) the step is exact. Before two
    // solves, the slope of the last step, and at the start the faces'
    // two-point coefficients sum T_f (an upper bound: the cells' pressure
    // follows the bore's)
    scalar pRef = pBore_;
    scalar FRef = outflow();
    if (everSolved_)
    {
        // This step's latest solve, or the last step's final one
        pRef = pSolved_;
        FRef = FSolved_;
    }

    scalar G = slope_;
    if (!(G > 0) && db().foundObject<surfaceScalarField>(DpName_))
    {
        const fvsPatchScalarField& Dp =
            patch().lookupPatchField<surfaceScalarField, scalar>(DpName_);
        const fvPatchScalarField& n =
            patch().lookupPatchField<volScalarField, scalar>(nName_);
        G = gSum(n*Dp*patch().magSf()*patch().deltaCoeffs());
    }
    G = max(G, scalar(0));

    pBore_ = pRef + (Q - C*(pRef - pOld_)/dt - FRef)/(C/dt + G);

    if (!std::isfinite(pBore_))
    {
        FatalErrorInFunction
            << "boreholeFlowRate on patch " << patch().name()
            << " of field " << internalField().name()
            << ": the bore pressure is not finite at t = "
            << time.timeName() << " (flowRate " << Q << ", volume "
            << volume_ << ", compressibility " << compressibility_ << ")"
            << exit(FatalError);
    }

    fvPatchScalarField::operator==(pBore_);

    fixedValueFvPatchScalarField::updateCoeffs();
}


void Foam::bpm::boreholeFlowRateFvPatchScalarField::solved(const scalar F)
{
    // The secant against the step's previous solve; before any slope is
    // known (the first step), against the state the step started from
    const bool secant = nSolved_ > 0 || !(slope_ > 0);
    const scalar p0 = nSolved_ > 0 ? pSolved_ : pStart_;
    const scalar F0 = nSolved_ > 0 ? FSolved_ : FStart_;
    const scalar dp = pBore_ - p0;
    if (secant && mag(dp) > 1e-9*max(mag(pBore_), mag(p0)))
    {
        const scalar G = (F - F0)/dp;
        if (G > 0 && std::isfinite(G))
        {
            slope_ = G;
        }
    }
    pSolved_ = pBore_;
    FSolved_ = F;
    ++nSolved_;
    everSolved_ = true;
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
    os.writeEntry("volume", volume_);
    os.writeEntry("compressibility", compressibility_);
    os.writeEntryIfDifferent<word>("Dp", "Dp", DpName_);
    os.writeEntryIfDifferent<word>("n", "n", nName_);
    os.writeEntryIfDifferent<word>("phi", "phi", phiName_);
    os.writeEntry("storedPressure", storedPressure());
    os.writeEntry("conductance", slope_);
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
