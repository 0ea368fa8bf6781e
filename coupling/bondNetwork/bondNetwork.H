/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Class
    Foam::bpm::bondNetwork

Description
    The coupling layer's view of the DEM's bonds: the particle pairs of the
    intact bonds and of the broken bonds (the break events), as indices in
    the particle order of the last couplingParticles::update (libdem's
    present order). Bonds deleted for natural microcracks (SPEC 4) are in
    neither list: they are sealed and do not conduct (the paper, 2.5).
    A flat joint (doc/models/flatJoint.md) is intact while any element of
    its face is bonded and broken at the break of its last element (the
    event flagged last); its partial breaks are in neither list.

    A broken bond whose particle has been removed is dropped.

    The lists change only when the DEM steps: update() keeps them when the
    world's step count, intact-bond count and break count are those of the
    last update (bpmFoam exchanges twice per fluid step, before and after
    the fluid solution, with the DEM still in between).

SourceFiles
    bondNetwork.C

\*---------------------------------------------------------------------------*/

#ifndef bpmBondNetwork_H
#define bpmBondNetwork_H

#include "labelPair.H"
#include "List.H"

#include "dem/World.hpp"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{

/*---------------------------------------------------------------------------*\
                         Class bondNetwork Declaration
\*---------------------------------------------------------------------------*/

class bondNetwork
{
    // Private Data

        //- Particle pairs of the intact bonds
        List<labelPair> intact_;

        //- Particle pairs of the broken bonds
        List<labelPair> broken_;

        //- The world's step count, bonds and breaks at the last update;
        //  nBreaks_ -1 before the first
        std::uint64_t step_ = 0;
        std::size_t nBonds_ = 0;
        std::int64_t nBreaks_ = -1;


public:

    // Constructors

        //- Empty
        bondNetwork() = default;


    // Member Functions

        //- Copy the bond pairs of world (nothing to do if unchanged)
        void update(const dem::World& world);

        const List<labelPair>& intact() const { return intact_; }
        const List<labelPair>& broken() const { return broken_; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace bpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
