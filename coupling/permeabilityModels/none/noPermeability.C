/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

\*---------------------------------------------------------------------------*/

#include "noPermeability.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{
namespace permeabilityModels
{
    defineTypeNameAndDebug(noPermeability, 0);
    addToRunTimeSelectionTable(permeabilityModel, noPermeability, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::bpm::permeabilityModels::noPermeability::noPermeability
(
    const dictionary& coeffs,
    const fvMesh& mesh
)
:
    permeabilityModel(coeffs, mesh)
{}


// ************************************************************************* //
