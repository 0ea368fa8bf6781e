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

#include <stdexcept>
#include <string>

namespace dem
{

class World;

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
//      in id order). Version 3 and 4 files are read too (3: parallel
//      bonds, every break a whole bond's).
constexpr int stateFileVersion = 5;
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

} // namespace io
} // namespace dem
