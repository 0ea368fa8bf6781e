/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

\*---------------------------------------------------------------------------*/

#include "DiFelice.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{
namespace forceModels
{
    defineTemplateTypeNameAndDebugWithName(DiFelice, "DiFelice", 0);
    addToRunTimeSelectionTable(forceModel, DiFelice, dictionary);
}
}
}


// ************************************************************************* //
