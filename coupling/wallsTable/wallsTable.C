/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

\*---------------------------------------------------------------------------*/

#include "wallsTable.H"
#include "OSspecific.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    // Options of the table: enough digits to follow a platen moving by
    // micrometres on a centimetre sample
    Foam::dictionary tableOptions()
    {
        Foam::dictionary dict;
        dict.add("writePrecision", 10);
        return dict;
    }

    // Coordinate of a plane along the axis of its normal
    Foam::scalar planePosition(const dem::Wall& w)
    {
        const double ax = std::abs(w.normal.x);
        const double ay = std::abs(w.normal.y);
        const double az = std::abs(w.normal.z);

        if (ax >= ay && ax >= az)
        {
            return w.point.x;
        }
        if (ay >= az)
        {
            return w.point.y;
        }
        return w.point.z;
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::bpm::wallsTable::writeFileHeader()
{
    if (!writeToFile())
    {
        return;
    }

    OFstream& os = file();

    writeHeader(os, "DEM walls");
    writeHeader
    (
        os,
        "stress: compressive normal stress [Pa]; position: plane coordinate"
        " along its normal's axis [m]"
    );
    writeHeader
    (
        os,
        "stage: loading stage (1-based, 0: none); bonds: intact;"
        " broken/tension/shear: cumulative breaks"
    );

    writeCommented(os, "Time");
    writeTabbed(os, "stage");
    for (const word& name : wallNames_)
    {
        writeTabbed(os, name + "_stress");
    }
    for (const word& name : wallNames_)
    {
        writeTabbed(os, name + "_position");
    }
    writeTabbed(os, "bonds");
    writeTabbed(os, "broken");
    writeTabbed(os, "tension");
    writeTabbed(os, "shear");
    os  << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::bpm::wallsTable::wallsTable
(
    const Time& runTime,
    const wordList& wallNames
)
:
    bpmCompat::writeFile
    (
        runTime,
        bpmCompat::supersedeTable(runTime, "dem", "walls"),
        "walls",
        tableOptions()
    ),
    wallNames_(wallNames)
{
    writeFileHeader();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::bpm::wallsTable::write
(
    const std::vector<dem::Wall>& walls,
    const label stage,
    const label nBonds,
    const label nBroken,
    const label nTension,
    const label nShear
)
{
    if (!writeToFile())
    {
        return;
    }

    OFstream& os = file();

    writeCurrentTime(os);
    os  << tab << stage;
    for (const dem::Wall& w : walls)
    {
        os  << tab << w.stress;
    }
    for (const dem::Wall& w : walls)
    {
        os  << tab << planePosition(w);
    }
    os  << tab << nBonds << tab << nBroken << tab << nTension << tab
        << nShear << endl;
}


// ************************************************************************* //
