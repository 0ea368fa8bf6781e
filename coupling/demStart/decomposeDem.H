/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Function
    Foam::bpm::decomposeDem
    Foam::bpm::gatherDem
    Foam::bpm::sharedDemState
    Foam::bpm::demCommunicator

Description
    The DEM of a parallel run, decomposed to match the fluid's processor
    meshes (issue 13; doc/libdem.md, "Domain decomposition"; doc/decisions.md).

    system/decomposeParDict chooses (optional entry):
    \verbatim
    demDecomposition    decomposed;     // default: each processor's DEM
                                        // is the particles in its mesh's
                                        // box and a ghost shell around it
    demDecomposition    replicated;     // every processor runs the whole
                                        // DEM (the reference)
    \endverbatim

    Decomposed, processor r's DEM box is its mesh's: the processor meshes
    of method simple or hierarchical tile a grid n = (nx ny nz) of the
    whole mesh, processor r = ix + nx (iy + ny iz) (OpenFOAM's numbering),
    and the DEM's planes between the slabs lie between the slabs' meshes.
    Where the meshes' faces between two slabs are not one plane (an O-grid
    cut across its blocks), the planes lie half way and the ghost shell
    grows by the overlap, so that every particle touching a processor's
    cells is on that processor (own or ghost). Then each processor
    couples the particles in its own cells; a particle's partial forces
    from several processors are summed over its copies
    (dem::World::sumOverCopies).

    Bad input (FatalIOError naming system/decomposeParDict and the entry):
    demDecomposition neither word; a method other than simple or
    hierarchical; n whose product is not the number of processors;
    processor meshes that are not such a grid (numbered otherwise: a
    slab's meshes reach past the next slab's, or leave a gap); a slab
    thinner than the ghost shell.

SourceFiles
    decomposeDem.C

\*---------------------------------------------------------------------------*/

#ifndef bpmDecomposeDem_H
#define bpmDecomposeDem_H

#include "fvMesh.H"

#include "dem/World.hpp"

#include <memory>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{

//- In a parallel run with decomposeParDict's demDecomposition decomposed
//  (the default), decompose world (the whole world, the same on every
//  processor) over the processors, each one's DEM box holding its mesh,
//  and return true. Collective. Serial or replicated: false, world as it
//  was. With a stateFile (a restart's state or a sample, world not read
//  yet): world becomes the file's state decomposed so. When a decomposed
//  run over the same processor boxes wrote the file, each processor
//  reads its own rows back (dem::io::readStatePart): the restart goes on
//  bit for bit as the uninterrupted run. Otherwise (another number of
//  processors, other boxes, a serial run's file, a bpmGenerateSample
//  sample) each processor reads its own particles and the pairs, bonds
//  and particles that touch them (dem::io::readStateDecomposed): the
//  world that reading the whole file and decomposing it gives. No
//  processor holds the whole DEM either way.
bool decomposeDem
(
    const fvMesh& mesh,
    dem::World& world,
    const fileName& stateFile = fileName::null
);

//- Is the DEM of this run decomposed over the processors (a parallel run
//  whose decomposeParDict's demDecomposition is decomposed, the default)?
//  Then a state or sample file is read by decomposeDem (stateFile),
//  not before. FatalIOError on a demDecomposition that is neither word.
bool demDecomposed(const Time& runTime);

//- The DEM state file a run restarting at runTime's start time reads:
//  <time>/uniform/dem.h5 of this processor or, where a decomposed run
//  wrote one file for all processors, processor0's (sharedDemState)
fileName restartDemState(const Time& runTime);

//- Collective: the whole of a decomposed world as a serial World (a copy
//  of world when not decomposed)
dem::World gatherDem(const dem::World& world);

//- The communicator of a parallel run's processors for libdem (all of
//  MPI_COMM_WORLD), null when not parallel: dem::generateSample over the
//  processors (bpmGenerateSample -parallel)
std::shared_ptr<dem::Communicator> demCommunicator();

//- The state file that every processor of a decomposed DEM writes its
//  part of (parallel HDF5, dem::io::writesFromAllRanks): processor0's
//  <time>/uniform/dem.h5, the same path on every processor
fileName sharedDemState(const Time& runTime);

} // End namespace bpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
