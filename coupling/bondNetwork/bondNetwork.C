/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

\*---------------------------------------------------------------------------*/

#include "bondNetwork.H"
#include "Map.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::bpm::bondNetwork::update(const dem::World& world)
{
    if
    (
        nBreaks_ == std::int64_t(world.breaks().size())
     && step_ == world.stepCount()
     && nBonds_ == world.nBonds()
    )
    {
        return;
    }
    step_ = world.stepCount();
    nBonds_ = world.nBonds();
    nBreaks_ = std::int64_t(world.breaks().size());

    const auto& bonds = world.bonds();

    label nIntact = 0;
    for (const auto& b : bonds)
    {
        nIntact += b.alive ? 1 : 0;
    }
    intact_.setSize(nIntact);
    nIntact = 0;
    for (const auto& b : bonds)
    {
        if (b.alive)
        {
            intact_[nIntact++] = labelPair(b.i, b.j);
        }
    }

    const auto& breaks = world.breaks();
    broken_.setSize(label(breaks.size()));
    if (breaks.empty())
    {
        return;
    }

    const auto& id = world.particles().id;
    Map<label> indexOf(2*label(id.size()));
    for (std::size_t i = 0; i < id.size(); ++i)
    {
        indexOf.insert(label(id[i]), label(i));
    }

    // A flat joint's face is a crack when its last bonded element breaks
    // (last); the partial breaks before it leave the face bonded
    label nBroken = 0;
    for (const auto& e : breaks)
    {
        if (!e.last)
        {
            continue;
        }
        const auto a = indexOf.cfind(label(e.idA));
        const auto b = indexOf.cfind(label(e.idB));
        if (a.found() && b.found())
        {
            broken_[nBroken++] = labelPair(*a, *b);
        }
    }
    broken_.setSize(nBroken);
}


// ************************************************************************* //
