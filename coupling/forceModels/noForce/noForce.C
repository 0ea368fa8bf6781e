/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

\*---------------------------------------------------------------------------*/

#include "noForce.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{
namespace forceModels
{
    defineTypeNameAndDebug(noForce, 0);
    addToRunTimeSelectionTable(forceModel, noForce, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::bpm::forceModels::noForce::noForce
(
    const dictionary& coeffs,
    const fvMesh& mesh,
    const fluidProperties& fluid
)
:
    forceModel(coeffs, mesh, fluid)
{}


// ************************************************************************* //
