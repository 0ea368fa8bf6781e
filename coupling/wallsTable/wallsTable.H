/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Class
    Foam::bpm::wallsTable

Description
    The table postProcessing/dem/<startTime>/walls.dat, one row per call
    (the solver calls it at write times), in the layout of OpenFOAM's
    function-object tables: '#' comment header, tab-separated columns.

    Columns:
    \verbatim
    Time  stage  <wall>_stress...  <wall>_position...  bonds  broken
          tension  shear
    \endverbatim
    stress: compressive normal stress on the wall [Pa];
    position: coordinate of the wall plane along its normal's axis [m];
    stage: 1-based index of the loading stage (0: none);
    bonds: intact bonds; broken, tension, shear: cumulative bond breaks
    (flat joints: faces whose last bonded element broke; the partial breaks
    are in the break log and postProcessing/dem/<startTime>/breaks.dat).

    Written by the master process only.

SourceFiles
    wallsTable.C

\*---------------------------------------------------------------------------*/

#ifndef bpmWallsTable_H
#define bpmWallsTable_H

#include "bpmFoamCompat.H"
#include "Time.H"
#include "wordList.H"

#include "dem/Wall.hpp"

#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{

/*---------------------------------------------------------------------------*\
                         Class wallsTable Declaration
\*---------------------------------------------------------------------------*/

class wallsTable
:
    public bpmCompat::writeFile
{
    // Private Data

        //- Wall names, in the DEM's order
        wordList wallNames_;


    // Private Member Functions

        //- Write the column header
        void writeFileHeader();


public:

    // Constructors

        //- Open postProcessing/dem/<startTime>/walls.dat
        wallsTable(const Time& runTime, const wordList& wallNames);


    //- Destructor
    virtual ~wallsTable() = default;


    // Member Functions

        //- Append one row for the current time
        void write
        (
            const std::vector<dem::Wall>& walls,
            const label stage,
            const label nBonds,
            const label nBroken,
            const label nTension,
            const label nShear
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace bpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
