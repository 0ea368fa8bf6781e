/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

\*---------------------------------------------------------------------------*/

#include "bondNetwork.H"
#include "Map.H"
#include "scalarField.H"
#include "vectorField.H"
#include "Pstream.H"
#include "demConversions.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::bpm::bondNetwork::update(const dem::World& world)
{
    const bool decomposed = world.decomposed();
    bool unchanged =
        nBreaks_ == std::int64_t(world.breaks().size())
     && step_ == world.stepCount()
     && nBonds_ == world.nBonds();
    if (decomposed)
    {
        // The updates below are collective
        unchanged = !returnReduce(!unchanged, orOp<bool>());
    }
    if (unchanged)
    {
        return;
    }
    step_ = world.stepCount();
    nBonds_ = world.nBonds();
    nBreaks_ = std::int64_t(world.breaks().size());

    const auto& bonds = world.bonds();
    const dem::Particles& P = world.particles();

    if (decomposed)
    {
        // Each bond is on the processor of its lower-id particle: the
        // intact bonds of each particle, summed over its copies
        std::vector<double> ends(P.size(), 0.0);
        for (const auto& b : bonds)
        {
            if (b.alive)
            {
                ends[b.i] += 1;
                ends[b.j] += 1;
            }
        }
        world.sumOverCopies(ends);
        label nIntact = 0;
        for (const double e : ends)
        {
            nIntact += label(e + 0.5);
        }
        intact_.setSize(nIntact);
        nIntact = 0;
        for (std::size_t i = 0; i < ends.size(); ++i)
        {
            for (label k = 0; k < label(ends[i] + 0.5); ++k)
            {
                intact_[nIntact++] = labelPair(label(i), -1);
            }
        }
    }
    else
    {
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
    }

    const auto& breaks = world.breaks();
    broken_.setSize(label(breaks.size()));
    if (!returnReduce(breaks.size() > 0, orOp<bool>()))
    {
        broken_.clear();
        return;
    }

    const auto& id = P.id;
    Map<label> indexOf(2*label(id.size()));
    for (std::size_t i = 0; i < id.size(); ++i)
    {
        indexOf.insert(label(id[i]), label(i));
    }

    // A flat joint's face is a crack when its last bonded element breaks
    // (last); the partial breaks before it leave the face bonded
    if (!decomposed)
    {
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
                brokenBond& bb = broken_[nBroken++];
                bb.i = *a;
                bb.j = *b;
                bb.delta = toFoam(P.x[*b] - P.x[*a]);
                bb.RA = P.radius[*a];
                bb.RB = P.radius[*b];
            }
        }
        broken_.setSize(nBroken);
        return;
    }

    // Decomposed: the positions and radii of both particles of every
    // broken bond from their owners (one processor each, the others add
    // zero; every processor has the same break log)
    const label nOwn = label(world.nOwned());
    const label nEvents = label(breaks.size());
    // Event k's particles A and B: entries 2k and 2k + 1
    vectorField xAB(2*nEvents, Zero);
    scalarField rAB(2*nEvents, Zero);
    for (label k = 0; k < nEvents; ++k)
    {
        const auto& e = breaks[k];
        if (!e.last)
        {
            continue;
        }
        for (const label end : {0, 1})
        {
            const auto i = indexOf.cfind(label(end ? e.idB : e.idA));
            if (i.found() && *i < nOwn)
            {
                xAB[2*k + end] = toFoam(P.x[*i]);
                rAB[2*k + end] = P.radius[*i];
            }
        }
    }
    Pstream::listCombineGather(xAB, plusEqOp<vector>());
    Pstream::listCombineScatter(xAB);
    Pstream::listCombineGather(rAB, plusEqOp<scalar>());
    Pstream::listCombineScatter(rAB);

    label nBroken = 0;
    for (label k = 0; k < nEvents; ++k)
    {
        const auto& e = breaks[k];
        // Both particles still somewhere (radius > 0), one of them here
        if (!e.last || !(rAB[2*k] > 0) || !(rAB[2*k + 1] > 0))
        {
            continue;
        }
        const auto a = indexOf.cfind(label(e.idA));
        const auto b = indexOf.cfind(label(e.idB));
        if (!a.found() && !b.found())
        {
            continue;
        }
        brokenBond& bb = broken_[nBroken++];
        bb.i = a.found() ? *a : -1;
        bb.j = b.found() ? *b : -1;
        bb.delta = xAB[2*k + 1] - xAB[2*k];
        bb.RA = rAB[2*k];
        bb.RB = rAB[2*k + 1];
    }
    broken_.setSize(nBroken);
}


// ************************************************************************* //
