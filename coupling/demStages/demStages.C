/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

\*---------------------------------------------------------------------------*/

#include "demStages.H"
#include "bpmFoamCompat.H"
#include "demDictionaryReaders.H"
#include "regExp.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::bpm::demStages::check(const dictionary& wallsDict) const
{
    for (const entry& e : wallsDict)
    {
        const keyType& key = e.keyword();

        bool matched = false;
        for (const word& wallName : wallNames_)
        {
            if (key.match(wallName))
            {
                matched = true;
                break;
            }
        }

        if (!matched || !e.isDict())
        {
            FatalIOErrorInFunction(wallsDict)
                << "Entry '" << key << "' in dictionary " << wallsDict.name()
                << (e.isDict() ? " names no wall" : " is not a dictionary")
                << "; expected a dictionary for one of the walls "
                << flatOutput(wallNames_) << " (or a pattern matching some)"
                << nl << exit(FatalIOError);
        }
    }

    // Read every wall's settings once so that errors stop the run before
    // anything is computed or written
    for (const word& wallName : wallNames_)
    {
        const dictionary* dictPtr = bpmCompat::findDict(wallsDict, wallName);
        if (dictPtr)
        {
            dem::Wall probe;
            readWall(*dictPtr, probe);
        }
    }
}


void Foam::bpm::demStages::apply
(
    const dictionary& wallsDict,
    dem::World& world
) const
{
    if (world.walls().size() != std::size_t(wallNames_.size()))
    {
        FatalErrorInFunction
            << "The DEM has " << label(world.walls().size())
            << " walls; expected "
            << wallNames_.size() << ' ' << flatOutput(wallNames_)
            << exit(FatalError);
    }

    forAll(wallNames_, wi)
    {
        const dictionary* dictPtr =
            bpmCompat::findDict(wallsDict, wallNames_[wi]);

        if (dictPtr)
        {
            readWall(*dictPtr, world.wall(std::size_t(wi)));
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::bpm::demStages::demStages
(
    const dictionary& dict,
    const wordList& wallNames
)
:
    wallNames_(wallNames),
    initial_(dict.subOrEmptyDict("walls")),
    names_(),
    endTimes_(),
    walls_(),
    bondContacts_(),
    bondAtStart_(dict.getOrDefault<bool>("bondAtStart", true)),
    bondRequested_(false),
    current_(-1)
{
    check(initial_);

    const dictionary& stagesDict = dict.subOrEmptyDict("stages");

    names_ = bpmCompat::subDictNames(stagesDict);
    endTimes_.setSize(names_.size());
    walls_.setSize(names_.size());
    bondContacts_.setSize(names_.size(), false);

    forAll(names_, i)
    {
        const dictionary& stageDict = stagesDict.subDict(names_[i]);

        endTimes_[i] = stageDict.get<scalar>("endTime");
        if (i > 0 && endTimes_[i] <= endTimes_[i-1])
        {
            FatalIOErrorInFunction(stageDict)
                << "Entry 'endTime' " << endTimes_[i] << " of stage "
                << names_[i] << " is not after the end of stage "
                << names_[i-1] << " (" << endTimes_[i-1]
                << "); expected stages in time order" << nl
                << exit(FatalIOError);
        }

        walls_[i] = stageDict.subOrEmptyDict("walls");
        check(walls_[i]);

        bondContacts_[i] = stageDict.getOrDefault<bool>("bondContacts", false);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::bpm::demStages::stageOf
(
    const scalar t,
    const scalar tolerance
) const
{
    forAll(endTimes_, i)
    {
        if (t <= endTimes_[i] + tolerance)
        {
            return i;
        }
    }

    return names_.size() - 1;
}


void Foam::bpm::demStages::setInitial(dem::World& world) const
{
    apply(initial_, world);
}


void Foam::bpm::demStages::setCurrent(const label i)
{
    if (i < -1 || i >= size())
    {
        FatalErrorInFunction
            << "Stage index " << i << " out of range: there are " << size()
            << " stages" << exit(FatalError);
    }

    current_ = i;
    bondRequested_ = false;
}


bool Foam::bpm::demStages::update
(
    const scalar t,
    const scalar tolerance,
    dem::World& world
)
{
    const label stage = stageOf(t, tolerance);

    bondRequested_ = false;

    if (stage == current_)
    {
        return false;
    }

    // Stages are entered in order; a large time step may skip one, whose
    // settings still apply to the walls it names
    for (label i = max(current_ + 1, 0); i <= stage; ++i)
    {
        apply(walls_[i], world);
        bondRequested_ = bondRequested_ || bondContacts_[i];
    }
    current_ = stage;

    return true;
}


// ************************************************************************* //
