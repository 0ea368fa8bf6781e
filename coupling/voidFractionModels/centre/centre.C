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
    minVoidFraction_(readMinVoidFraction(coeffs))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::bpm::voidFractionModels::centre::setVoidFraction
(
    const couplingParticles& particles,
    volScalarField& n
)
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

    setFromSolidVolume(solid, minVoidFraction_, n);

    setCentreWeights(particles);
}


// ************************************************************************* //
