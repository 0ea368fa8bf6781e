/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Class
    Foam::bpm::demStages

Description
    The loading programme of the DEM: the walls' settings from the start
    (\c walls), whether the contacts are bonded at the start
    (\c bondAtStart), and a sequence of stages (\c stages), each holding
    until its \c endTime, that change the motion of some walls (servo
    consolidation to a confining stress, then a platen moved at a set
    velocity, ...) and may bond the contacts present when it begins (PFC's
    bond installation under a set isotropic stress).

    Walls are named as the faces of the packed box: xMin, xMax, yMin, yMax,
    zMin, zMax. A keyword may be a regular expression ("(x|y).*", ".*");
    as everywhere in OpenFOAM a literal name wins over a pattern and a later
    pattern over an earlier one. A wall a stage does not name keeps its
    motion. Each wall dictionary is read by bpm::readWall.

    The stage of an OpenFOAM time step (t - deltaT, t] is the first whose
    endTime >= t (to a small tolerance); after the last endTime the last
    stage goes on.

Usage
    In constant/demProperties:
    \verbatim
    bondAtStart     no;         // bond the packed sample at t = 0

    walls                       // from the start; optional
    {
        ".*"        { motion fixed; }
    }

    stages                      // optional; in time order
    {
        consolidate
        {
            endTime     0.004;
            walls
            {
                ".*"    { motion servo; targetStress 1e6; maxSpeed 0.5; }
            }
        }
        load
        {
            endTime     0.02;
            bondContacts yes;   // bond the contacts as the stage begins
            walls
            {
                zMin    { motion fixed; }
                zMax    { motion velocity; velocity (0 0 -0.02); }
            }
        }
    }
    \endverbatim

    \table
        Property     | Description                          | Required | Default
        bondAtStart  | bond the contacts at t = 0           | no  | yes
        walls        | wall settings from the start         | no  | fixed
        stages       | the stages, in time order            | no  | none
    \endtable

    A stage:
    \table
        Property     | Description                          | Required | Default
        endTime      | end of the stage [s], increasing     | yes |
        walls        | wall name (or pattern) -> wall dictionary | no | none
        bondContacts | bond the contacts as the stage begins | no | no
    \endtable

SourceFiles
    demStages.C

\*---------------------------------------------------------------------------*/

#ifndef bpmDemStages_H
#define bpmDemStages_H

#include "dictionary.H"
#include "wordList.H"
#include "scalarList.H"
#include "boolList.H"

#include "dem/World.hpp"

#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{

/*---------------------------------------------------------------------------*\
                         Class demStages Declaration
\*---------------------------------------------------------------------------*/

class demStages
{
    // Private Data

        //- Names of the walls, in the DEM's order
        wordList wallNames_;

        //- Wall settings from the start
        dictionary initial_;

        //- Stage names, in time order
        wordList names_;

        //- End time of each stage [s]
        scalarList endTimes_;

        //- The walls sub-dictionary of each stage
        List<dictionary> walls_;

        //- Whether each stage bonds the contacts as it begins
        boolList bondContacts_;

        //- Bond the contacts at the start
        bool bondAtStart_;

        //- Whether the stages entered by the last update bond the contacts
        bool bondRequested_;

        //- Index of the active stage; -1 before the first update
        label current_;


    // Private Member Functions

        //- Check that every keyword of a walls dictionary names a wall and
        //  that every wall dictionary it holds reads
        void check(const dictionary& wallsDict) const;

        //- Apply a walls dictionary to the world's walls it names
        void apply(const dictionary& wallsDict, dem::World& world) const;


public:

    // Constructors

        //- Construct from the demProperties dictionary and the wall names;
        //  checks every wall dictionary
        demStages(const dictionary& dict, const wordList& wallNames);


    // Member Functions

        //- Number of stages
        label size() const
        {
            return names_.size();
        }

        //- Index of the active stage (-1: none)
        label current() const
        {
            return current_;
        }

        //- Name of stage i
        const word& name(const label i) const
        {
            return names_[i];
        }

        //- End time of stage i [s]
        scalar endTime(const label i) const
        {
            return endTimes_[i];
        }

        //- Bond the contacts at the start?
        bool bondAtStart() const
        {
            return bondAtStart_;
        }

        //- Whether stage i bonds the contacts as it begins
        bool bondContacts(const label i) const
        {
            return bondContacts_[i];
        }

        //- Whether a stage entered by the last update() bonds the contacts
        bool bondRequested() const
        {
            return bondRequested_;
        }

        //- Index of the stage of the time step ending at t (-1: none)
        label stageOf(const scalar t, const scalar tolerance) const;

        //- Set the current stage without applying anything (restart: the
        //  walls' settings come with the DEM state); -1: none
        void setCurrent(const label i);

        //- Apply the settings from the start to the walls
        void setInitial(dem::World& world) const;

        //- Enter the stage of the time step ending at t, if it is a new
        //  one, applying its wall settings. Returns true on a change; then
        //  bondRequested() tells whether the contacts are to be bonded.
        bool update
        (
            const scalar t,
            const scalar tolerance,
            dem::World& world
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace bpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
