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
//  was.
bool decomposeDem(const fvMesh& mesh, dem::World& world);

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
