// PairList: the contact candidates of a World, one row per pair (i < j,
// sorted by (i, j)) with its shear history and the index of its bond in
// the BondStore (or -1), and, when rolling resistance is on, each pair's
// rolling moment in a parallel array (so that a row stays 40 bytes
// without it).
//
// The list is remade at every neighbour rebuild by merge(): the
// candidates of the neighbour search and the bonded pairs, with the
// history of the pairs that were already there carried over. Renumbering
// the particles keeps i < j by swapping, which flips the stored shear
// force and rolling moment (they act on B).
#pragma once

#include "dem/Interactions.hpp"
#include "dem/Vec3.hpp"
#include "dem/models/ParallelBond.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace dem
{

class PairList
{
public:
    const std::vector<Pair>& rows() const { return rows_; }
    std::vector<Pair>& rows() { return rows_; }

    //- Rolling moment on j of each pair [N m]; empty when off
    const std::vector<Vec3>& rolling() const { return rolling_; }
    std::vector<Vec3>& rolling() { return rolling_; }

    std::size_t size() const { return rows_.size(); }

    void clear();

    //- Replace everything (a restored state)
    void assign(std::vector<Pair>&& rows, std::vector<Vec3>&& rolling);

    //- The pair (i, j), i < j, no longer has a bond
    void unlinkBond(std::int32_t i, std::int32_t j);

    //- The particles renumbered by newIndex (a permutation)
    void renumber(const std::vector<std::int32_t>& newIndex);

    //- Particles removed (newIndex -1), the rest renumbered in order; the
    //  bond links are cleared (the next merge makes them)
    void removeParticles(const std::vector<std::int32_t>& newIndex);

    //- Remake the list from the search's candidate keys (sorted) and the
    //  bond rows (sorted, no broken rows), keeping the history of pairs
    //  already listed; rolling: keep rolling moments
    void merge
    (
        const std::vector<std::uint64_t>& keys,
        const std::vector<models::Bond>& bondRows,
        bool rolling
    );

    std::size_t bytes() const;

private:
    std::vector<Pair> rows_;
    std::vector<Vec3> rolling_;
    std::vector<Pair> scratch_;
    std::vector<Vec3> scratchRolling_;
};

} // namespace dem
