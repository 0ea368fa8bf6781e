/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Function
    Foam::bpm::createDemWorld

Description
    The DEM of a run starting at runTime's start time (SPEC 7), in one of
    three ways:
      - restart (start time > 0): the whole DEM state from the start time's
        uniform/dem.h5 (in parallel, if a processor has none, the one
        file that a decomposed run's processors wrote together into
        processor0's), and the loading programme's stage from
        uniform/demControl, both written by bpmFoam's demWrite.H;
      - sample (time 0, demProperties sampleFile): a bonded sample written
        by bpmGenerateSample, with the walls' settings from the start;
      - packing (time 0, otherwise): demProperties' sample box packed,
        its particles and six walls added, the contacts bonded unless
        bondAtStart is no, the walls' settings from the start.
    The world returned is initialised (neighbour lists, time step). In a
    parallel run whose DEM is decomposed (bpm::demDecomposed) it is
    decomposed to the processor meshes (bpm::decomposeDem); a state or
    sample file is then read in part by each processor: its own rows of a
    restart that the same decomposition wrote (bit for bit), otherwise its
    own particles and what touches them (dem::io::readStateDecomposed), so
    that no processor holds the whole DEM.

    A missing state or sample file stops with a FatalError naming it (a
    FatalIOError naming sampleFile and demProperties for the sample); a
    sample box outside the mesh is warned about. A corrupt state file
    throws libdem's StateFileError, which names the file and dataset.

Usage
    \verbatim
    dem::World demWorld(bpm::createDemWorld(mesh, props));
    \endverbatim

SourceFiles
    createDemWorld.C

\*---------------------------------------------------------------------------*/

#ifndef bpmCreateDemWorld_H
#define bpmCreateDemWorld_H

#include "fvMesh.H"

#include "demProperties.H"

#include "dem/World.hpp"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{

//- The DEM world of a run on mesh starting at its time's start time (a
//  packed sample box should lie in the mesh), decomposed to the
//  processor meshes where the run's DEM is. Sets the stages' initial
//  (time 0) or current (restart) position. Collective in parallel.
dem::World createDemWorld
(
    const fvMesh& mesh,
    demProperties& properties
);

} // End namespace bpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
