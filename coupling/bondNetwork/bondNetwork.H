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

    A broken bond whose particle has been removed is dropped. Each broken
    bond comes with its geometry, the centre distance vector and the radii,
    so that a processor holding only one of its particles has it.

    With the decomposed DEM (dem::World::decomposed) a processor lists the
    particles it holds (own and ghosts): an intact bond's pair as (i, -1)
    for each intact bond of particle i, as many as it has on all
    processors (its ends, summed over the copies), and a broken bond with
    -1 for a particle it does not hold, the geometry from the processors
    that own the two particles.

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
#include "vector.H"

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
public:

    //- A broken bond: its particles (-1: not on this processor), the
    //  centre distance vector from i to j and the radii
    struct brokenBond
    {
        label i = -1, j = -1;
        vector delta = Zero;
        scalar RA = 0, RB = 0;
    };


private:

    // Private Data

        //- Particle pairs of the intact bonds
        List<labelPair> intact_;

        //- The broken bonds
        List<brokenBond> broken_;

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
        const List<brokenBond>& broken() const { return broken_; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace bpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
