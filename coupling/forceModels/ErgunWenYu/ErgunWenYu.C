/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

\*---------------------------------------------------------------------------*/

#include "ErgunWenYu.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{
namespace forceModels
{
    defineTemplateTypeNameAndDebugWithName(ErgunWenYu, "ErgunWenYu", 0);
    addToRunTimeSelectionTable(forceModel, ErgunWenYu, dictionary);
}
}
}


// ************************************************************************* //
