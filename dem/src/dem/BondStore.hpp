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
//
// Flat joints (setFlatJoint): every row also has a face (models::
// FlatJointFace) and nElements() element states, in arrays parallel to the
// rows that every operation moving rows carries along. A row is intact
// while any of its elements is bonded. Swapping A and B mirrors the face:
// in each ring, sector j becomes sector Na-1-j (t2 = n x t1 changes sign
// with n), and the elements' shear forces change sign. A flat joint whose
// last element has broken is no longer intact (alive 0) but its row stays,
// an unbonded face (FlatJointFace::unbonded), until every element has
// opened.
#pragma once

#include "dem/Interactions.hpp"
#include "dem/models/FlatJoint.hpp"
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

    //- Is (i, j), i < j, bonded by an intact row (or joined by an
    //  unbonded flat-joint face, which a new bond may not replace)?
    bool bonded(std::int32_t i, std::int32_t j) const;

    //- Is row r kept by compaction: intact, or an unbonded face?
    bool kept(std::size_t r) const
    {
        return rows_[r].alive || (nElements_ && faces_[r].unbonded);
    }

    //- Flat joints: end every unbonded face (their rows go at the next
    //  compaction; clearLoading: a face without bond is contact history)
    void endUnbondedFaces();

    //- Insert one new intact row at its place (b.i < b.j); with flat
    //  joints, its face and nElements() element states
    void insert
    (
        const models::Bond& b,
        const models::FlatJointFace* face = nullptr,
        const models::ElementState* elements = nullptr
    );

    //- Add new intact rows (each i < j) and sort them in; rows of equal
    //  (i, j) keep their order (the broken before the new). With flat
    //  joints, one face per row and nElements() element states per row.
    void insert
    (
        const std::vector<models::Bond>& made,
        const std::vector<models::FlatJointFace>& faces = {},
        const std::vector<models::ElementState>& elements = {}
    );

    // ---- flat joints ------------------------------------------------------

    //- Make every row a flat joint of nRadial x nAngular elements (on an
    //  empty store; throws std::invalid_argument for a face
    //  faceElements refuses or a store that has rows)
    void setFlatJoint(int nRadial, int nAngular);

    bool flatJoint() const { return nElements_ > 0; }
    int nRadial() const { return nRadial_; }
    int nAngular() const { return nAngular_; }
    //- Elements per face (0: parallel bonds)
    int nElements() const { return nElements_; }
    //- The face's elements at unit radius (faceElements)
    const std::vector<models::FaceElement>& faceGeometry() const
    {
        return geometry_;
    }
    //- One face per row; nElements() element states per row, row by row
    const std::vector<models::FlatJointFace>& faces() const { return faces_; }
    std::vector<models::FlatJointFace>& faces() { return faces_; }
    const std::vector<models::ElementState>& elements() const
    {
        return elements_;
    }
    std::vector<models::ElementState>& elements() { return elements_; }

    //- Mark row b broken (it must be intact)
    void markBroken(std::size_t b)
    {
        rows_[b].alive = 0;
        --nIntact_;
    }

    //- Drop the broken rows (an unbonded flat-joint face is kept)
    void compact();

    //- A row seen from its other particle: A and B swapped, the loads on
    //  the new B (its shear force and moment, with flat joints each
    //  element's, the sectors mirrored) of the other sign; e: the row's
    //  elements (unused with parallel bonds). Its own inverse, exactly
    void mirror(models::Bond& b, models::ElementState* e) const;

    //- The particles renumbered by newIndex (a permutation): rows remapped,
    //  A and B swapped where needed (loads on B change sign), re-sorted
    void renumber(const std::vector<std::int32_t>& newIndex);

    //- Particles removed (newIndex -1) and the rest renumbered in order:
    //  the rows of removed particles and the broken rows are dropped
    void removeParticles(const std::vector<std::int32_t>& newIndex);

    //- Replace everything (a restored state; faces and elements as the
    //  rows, empty with parallel bonds)
    void assign
    (
        std::vector<models::Bond>&& rows,
        std::size_t nIntact,
        std::vector<models::FlatJointFace>&& faces = {},
        std::vector<models::ElementState>&& elements = {}
    );

    std::size_t bytes() const
    {
        return rows_.capacity()*sizeof(models::Bond)
          + faces_.capacity()*sizeof(models::FlatJointFace)
          + elements_.capacity()*sizeof(models::ElementState);
    }

private:
    //- Keep the rows r for which keep(r) is true, in order (with faces;
    //  keep(r) is called once per row, in order, before row r moves)
    template<class Keep>
    void keepRows(Keep&& keep);

    //- Stable sort of the rows by (i, j), faces and elements with them
    void sortWithFaces();

    std::vector<models::Bond> rows_;
    std::size_t nIntact_ = 0;

    int nRadial_ = 0, nAngular_ = 0, nElements_ = 0;
    std::vector<models::FaceElement> geometry_;
    std::vector<models::FlatJointFace> faces_;
    std::vector<models::ElementState> elements_;
};

} // namespace dem
