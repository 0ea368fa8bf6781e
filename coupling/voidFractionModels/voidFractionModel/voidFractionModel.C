/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

\*---------------------------------------------------------------------------*/

#include "voidFractionModel.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{
    defineTypeNameAndDebug(voidFractionModel, 0);
    defineRunTimeSelectionTable(voidFractionModel, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::bpm::voidFractionModel::voidFractionModel
(
    const dictionary& coeffs,
    const fvMesh& mesh
)
:
    coeffs_(coeffs),
    mesh_(mesh)
{}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::bpm::voidFractionModel::readMinVoidFraction
(
    const dictionary& coeffs
)
{
    const scalar nMin = coeffs.getOrDefault<scalar>("minVoidFraction", 0.05);
    if (nMin < 0 || nMin >= 1)
    {
        FatalIOErrorInFunction(coeffs)
            << "Entry 'minVoidFraction' in " << coeffs.name() << " is "
            << nMin << "; expected a value in [0, 1)" << nl
            << exit(FatalIOError);
    }
    return nMin;
}


void Foam::bpm::voidFractionModel::setCentreWeights
(
    const couplingParticles& particles
)
{
    weights_.clear();

    for (const label celli : particles.cell())
    {
        if (celli >= 0)
        {
            weights_.append(celli, 1);
        }
        weights_.endParticle();
    }
}


void Foam::bpm::voidFractionModel::setFromSolidVolume
(
    const scalarField& solid,
    const scalar minVoidFraction,
    volScalarField& n
) const
{
    scalarField& nI = n.primitiveFieldRef();
    const scalarField& Vcell = mesh_.V();

    label nClipped = 0;
    forAll(nI, celli)
    {
        nI[celli] = 1 - solid[celli]/Vcell[celli];
        if (nI[celli] < minVoidFraction)
        {
            nI[celli] = minVoidFraction;
            ++nClipped;
        }
    }

    n.correctBoundaryConditions();

    if (nClipped)
    {
        WarningInFunction
            << returnReduce(nClipped, sumOp<label>()) << " cells with a void"
            << " fraction below minVoidFraction " << minVoidFraction
            << " were clipped: particle volume is not conserved there"
            << endl;
    }
}


// ************************************************************************* //
