// StateFile: the whole DEM state in one HDF5 file (SPEC 2, State).
//
// Everything the next step depends on is written: particles (with the
// Verlet reference positions), the pair list with shear history, bonds with
// loads and strengths, wall contacts, walls, symmetry planes, break events,
// parameters, time, step and rebuild counters and the RNG state. A state
// read back continues bit for bit: N steps, write, read, M steps equals
// N + M steps.
//
// Writes are atomic: a temporary file beside the target is written, flushed
// and fsync'ed, then renamed over the target, so an interrupted write never
// damages the last good state. Layout: doc/stateFile.md (readable with
// h5dump or h5py).
#pragma once

#include <array>
#include <memory>
#include <stdexcept>
#include <string>

namespace dem
{

class World;
class Communicator;
struct Decomposition;

namespace io
{

//- A missing, unreadable or inconsistent state file; the message names the
//  file and the dataset or attribute
class StateFileError : public std::runtime_error
{
public:
    using std::runtime_error::runtime_error;
};

//- Current layout version written to the root attribute "version"
//  (2: bond strength distribution, moment factor, strength groups;
//   3: rolling resistance, contactRollingFriction and /pairs/mr;
//   4: flat joints, /faces, /faceElements, the bond model's attributes
//      and /breaks/element, /breaks/last;
//   5: the root attribute "decomposedRanks": 0, one World wrote the
//      file; N > 0, the N ranks of a decomposed World wrote it together,
//      each table holding each rank's rows in turn, which the reader puts
//      in id order;
//   6: the group /decomposition of such a file: the writing world's
//      boxes, ghost shell and each rank's rows, so that a restart on as
//      many ranks over the same boxes reads its own rows back,
//      readStatePart). Version 3 to 5 files are read too (3: parallel
//      bonds, every break a whole bond's).
constexpr int stateFileVersion = 6;
constexpr int oldestStateFileVersion = 3;

//- Write world's state to path. Decomposed (collective): with parallel
//  HDF5 (Communicator::parallelFileAccess) every rank writes its own rows
//  of one file, without it the state is gathered and rank 0 writes it;
//  either file is read by a serial run or by any number of ranks.
void writeState(const World& world, const std::string& path);

//- Does writeState(world) have every rank write its own part of one file
//  (world decomposed, and a communicator with parallel HDF5)? The same
//  answer on every rank; not collective.
bool writesFromAllRanks(const World& world);

//- Replace the whole state of world by the file's
void readState(World& world, const std::string& path);

//- Collective: when the file was written by the ranks of a world
//  decomposed over the boxes of d on as many ranks as comm has (its
//  /decomposition the same boxes), every rank reads its own rows only
//  and world becomes that rank's part of the written world, its own
//  particles, ghosts and lists in the order they had
//  (World::restorePart): the run goes on bit for bit as the written one
//  would have, and no process holds the whole state. Returns true then.
//  Otherwise (a serial World's file, another number of ranks or other
//  boxes) returns false with world unchanged: read it with readState and
//  decompose it. Throws StateFileError on every rank when any rank
//  cannot read its part.
bool readStatePart
(
    World& world,
    const std::string& path,
    std::shared_ptr<Communicator> comm,
    const Decomposition& d
);

//- Collective: world becomes the file's state decomposed over the boxes
//  of d, without any process holding the whole of it. A file that a
//  world decomposed so wrote on as many ranks: each rank's own rows
//  (readStatePart, bit for bit as the written run; its ghost shell), and
//  true is returned. Any other file: each rank reads, in chunks, its own
//  particles (the box holding each centre), the rows of the pairs, bonds
//  and wall contacts that touch them and the particles at their other
//  ends, and world is bit for bit what readState and then
//  World::decompose(comm, d, shell) give, shell being
//  World::defaultGhostShell() of the whole state + extraShell; false is
//  returned. Throws StateFileError on every rank when any rank cannot
//  read its part, world unchanged; World::decompose's errors as it.
bool readStateDecomposed
(
    World& world,
    const std::string& path,
    std::shared_ptr<Communicator> comm,
    const Decomposition& d,
    double extraShell = 0.0
);

//- The boxes World::decompose(comm, cells, shell, balanced) gives the
//  file's state (the particles' box widened by the largest radius, and
//  with balanced the planes at the centres' quantiles), from the file's
//  positions and radii read in chunks, not the whole state: for
//  readStateDecomposed. Not collective.
Decomposition fileDecomposition
(
    const std::string& path,
    const std::array<int, 3>& cells,
    bool balanced = false
);

} // namespace io
} // namespace dem
