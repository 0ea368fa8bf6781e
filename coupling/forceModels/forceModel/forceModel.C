/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

\*---------------------------------------------------------------------------*/

#include "forceModel.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{
    defineTypeNameAndDebug(forceModel, 0);
    defineRunTimeSelectionTable(forceModel, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::bpm::forceModel::forceModel
(
    const dictionary& coeffs,
    const fvMesh& mesh,
    const fluidProperties& fluid
)
:
    coeffs_(coeffs),
    mesh_(mesh),
    fluid_(fluid),
    interpolation_("cell")
{}


// ************************************************************************* //
