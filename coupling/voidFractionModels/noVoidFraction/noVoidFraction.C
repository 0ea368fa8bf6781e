/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

\*---------------------------------------------------------------------------*/

#include "noVoidFraction.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{
namespace voidFractionModels
{
    defineTypeNameAndDebug(noVoidFraction, 0);
    addToRunTimeSelectionTable(voidFractionModel, noVoidFraction, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::bpm::voidFractionModels::noVoidFraction::noVoidFraction
(
    const dictionary& coeffs,
    const fvMesh& mesh
)
:
    voidFractionModel(coeffs, mesh)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::bpm::voidFractionModels::noVoidFraction::setVoidFraction
(
    const couplingParticles& particles,
    volScalarField& n
)
{
    n.primitiveFieldRef() = 1;
    n.correctBoundaryConditions();

    // The drag still acts (on the particles and, in reaction, on the fluid
    // of the centre cell)
    setCentreWeights(particles);
}


// ************************************************************************* //
