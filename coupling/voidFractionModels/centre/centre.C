/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

\*---------------------------------------------------------------------------*/

#include "centre.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{
namespace voidFractionModels
{
    defineTypeNameAndDebug(centre, 0);
    addToRunTimeSelectionTable(voidFractionModel, centre, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::bpm::voidFractionModels::centre::centre
(
    const dictionary& coeffs,
    const fvMesh& mesh
)
:
    voidFractionModel(coeffs, mesh),
    minVoidFraction_(coeffs.getOrDefault<scalar>("minVoidFraction", 0.05))
{
    if (minVoidFraction_ < 0 || minVoidFraction_ >= 1)
    {
        FatalIOErrorInFunction(coeffs)
            << "Entry 'minVoidFraction' in " << coeffs.name() << " is "
            << minVoidFraction_ << "; expected a value in [0, 1)" << nl
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::bpm::voidFractionModels::centre::setVoidFraction
(
    const couplingParticles& particles,
    volScalarField& n
) const
{
    scalarField solid(mesh_.nCells(), Zero);

    const labelList& cell = particles.cell();
    const scalarField& V = particles.V();

    forAll(cell, i)
    {
        if (cell[i] >= 0)
        {
            solid[cell[i]] += V[i];
        }
    }

    scalarField& nI = n.primitiveFieldRef();
    const scalarField& Vcell = mesh_.V();

    label nClipped = 0;
    forAll(nI, celli)
    {
        nI[celli] = 1 - solid[celli]/Vcell[celli];
        if (nI[celli] < minVoidFraction_)
        {
            nI[celli] = minVoidFraction_;
            ++nClipped;
        }
    }

    n.correctBoundaryConditions();

    if (nClipped)
    {
        WarningInFunction
            << returnReduce(nClipped, sumOp<label>()) << " cells with a void"
            << " fraction below minVoidFraction " << minVoidFraction_
            << " were clipped: particle volume is not conserved there"
            << endl;
    }
}


// ************************************************************************* //
