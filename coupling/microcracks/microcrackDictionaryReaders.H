/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Namespace
    Foam::bpm

Description
    The natural-microcrack generator's entries (paper section 2.5, SPEC 4;
    dem::placeMicrocracks), read by bpmMicrocracks from
    constant/microcrackProperties and by bpmCalibrate from the
    \c microcracks sub-dictionary of constant/calibrationProperties, so
    that a calibration on a microcracked sample and the microcracks placed
    later in a case come from the same entries. Every value is checked
    when read, before anything is computed; the count (targetBonds against
    the sample's bonds) and the box (the sample's six walls) when the
    sample is known. An impossible value stops with FatalIOError naming the
    file, the keyword and what was expected.

Usage
    The entries (an example: bpmMicrocracks.C, bpmCalibrate's
    calibrationProperties.H):

    \table
        Property       | Description                         | Required | Default
        targetBonds    | bonds to delete                     | one of   |
        targetFraction | fraction of the sample's bonds      | the two  |
        aMax           | largest semi-axis [m]               | yes |
        aspect         | c/min(a, b)                         | yes |
        clustering     | probability of a clustered centre   | no  | 0
        clusterSpread  | std of a clustered centre [m]       | no  | aMax
        seed           | random seed                         | no  | 1
        nMax           | DUI levels                          | no  | 6
    \endtable

SourceFiles
    microcrackDictionaryReaders.C

\*---------------------------------------------------------------------------*/

#ifndef bpm_microcrackDictionaryReaders_H
#define bpm_microcrackDictionaryReaders_H

#include "dictionary.H"

#include "dem/procedures/Microcracks.hpp"
#include "dem/analysis/Dui.hpp"

namespace dem
{
    class World;
}

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{

//- The generator's entries, checked, before the sample is known
struct microcrackSettings
{
    //- The generator's parameters without the count and the box
    dem::MicrocrackParameters params;

    //- targetBonds given (else targetFraction)
    bool byCount = false;
    label targetBonds = 0;
    scalar targetFraction = 0;

    //- DUI levels of the report
    label nMax = 6;
};


//- What placing them did
struct microcrackPlacement
{
    dem::MicrocrackParameters params;   //!< with the count and the box
    dem::MicrocrackReport report;
    dem::analysis::DuiResult dui;       //!< of the deleted bonds, over the
                                        //  cube of the box's largest side
};


//- Read and check the entries of dict (stops with FatalIOError)
microcrackSettings readMicrocrackSettings(const dictionary& dict);

//- The parameters for a sample: the count from targetBonds or
//  targetFraction of its bonds (FatalIOError on dict's keyword when
//  targetBonds exceeds them), the box from its first six walls (genesis's
//  box: FatalError without them)
dem::MicrocrackParameters microcrackParameters
(
    const microcrackSettings& settings,
    const dictionary& dict,
    const dem::World& sample
);

//- Place them in the sample as bpmMicrocracks does (initialise, then
//  dem::placeMicrocracks) and take their DUI; FatalIOError on dict when
//  the target cannot be met, before the caller writes anything
microcrackPlacement placeMicrocracks
(
    const microcrackSettings& settings,
    const dictionary& dict,
    dem::World& sample
);

//- The count and the parameters for the log
string microcrackSummary(const dem::MicrocrackParameters& p);

} // End namespace bpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
