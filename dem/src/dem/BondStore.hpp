// BondStore: the bonds of a World, one row per bond (models::Bond: the pair,
// its stiffnesses, loads and strengths), kept sorted by (i, j) with i < j,
// and the count of intact ones.
//
// A bond that breaks stays as a broken row (alive 0) until compact(), so
// that the pair list's bond indices stay valid within a step; rows are
// compacted at each neighbour rebuild. Renumbering the particles (the
// Morton re-sort) keeps i < j by swapping A and B, which reverses the
// normal: the stored shear force and bending moment, which act on B,
// change sign.
#pragma once

#include "dem/Interactions.hpp"
#include "dem/models/ParallelBond.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace dem
{

class BondStore
{
public:
    //- The rows, sorted by (i, j). Loads and strengths may be changed
    //  through the non-const access; the pair and alive may not.
    const std::vector<models::Bond>& rows() const { return rows_; }
    std::vector<models::Bond>& rows() { return rows_; }

    std::size_t size() const { return rows_.size(); }
    std::size_t nIntact() const { return nIntact_; }

    //- Is (i, j), i < j, bonded by an intact row?
    bool bonded(std::int32_t i, std::int32_t j) const;

    //- Insert one new intact row at its place (b.i < b.j)
    void insert(const models::Bond& b);

    //- Add new intact rows (each i < j) and sort them in; rows of equal
    //  (i, j) keep their order (the broken before the new)
    void insert(const std::vector<models::Bond>& made);

    //- Mark row b broken (it must be intact)
    void markBroken(std::size_t b)
    {
        rows_[b].alive = 0;
        --nIntact_;
    }

    //- Drop the broken rows
    void compact();

    //- The particles renumbered by newIndex (a permutation): rows remapped,
    //  A and B swapped where needed (loads on B change sign), re-sorted
    void renumber(const std::vector<std::int32_t>& newIndex);

    //- Particles removed (newIndex -1) and the rest renumbered in order:
    //  the rows of removed particles and the broken rows are dropped
    void removeParticles(const std::vector<std::int32_t>& newIndex);

    //- Replace everything (a restored state)
    void assign(std::vector<models::Bond>&& rows, std::size_t nIntact)
    {
        rows_ = std::move(rows);
        nIntact_ = nIntact;
    }

    std::size_t bytes() const { return rows_.capacity()*sizeof(models::Bond); }

private:
    std::vector<models::Bond> rows_;
    std::size_t nIntact_ = 0;
};

} // namespace dem
