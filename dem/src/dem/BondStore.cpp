#include "dem/BondStore.hpp"
#include "dem/Permute.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

namespace dem
{

namespace
{
bool byPair(const models::Bond& a, const models::Bond& b)
{
    return pairKey(a.i, a.j) < pairKey(b.i, b.j);
}
}


bool BondStore::bonded(std::int32_t i, std::int32_t j) const
{
    const std::uint64_t k = pairKey(i, j);
    const auto it = std::lower_bound
    (
        rows_.begin(), rows_.end(), k,
        [](const models::Bond& b, std::uint64_t v) { return pairKey(b.i, b.j) < v; }
    );
    return it != rows_.end() && pairKey(it->i, it->j) == k
        && kept(std::size_t(it - rows_.begin()));
}


void BondStore::endUnbondedFaces()
{
    for (models::FlatJointFace& f : faces_)
    {
        f.unbonded = 0;
    }
}


void BondStore::insert
(
    const models::Bond& b,
    const models::FlatJointFace* face,
    const models::ElementState* elements
)
{
    if (flatJoint() && (!face || !elements))
    {
        throw std::invalid_argument
        (
            "dem::BondStore::insert: a flat-joint row needs its face"
        );
    }
    const std::uint64_t k = pairKey(b.i, b.j);
    const auto it = std::lower_bound
    (
        rows_.begin(), rows_.end(), k,
        [](const models::Bond& r, std::uint64_t v) { return pairKey(r.i, r.j) < v; }
    );
    const auto at = it - rows_.begin();
    rows_.insert(it, b);
    if (flatJoint())
    {
        faces_.insert(faces_.begin() + at, *face);
        elements_.insert
        (
            elements_.begin() + at*nElements_, elements, elements + nElements_
        );
    }
    ++nIntact_;
}


void BondStore::insert
(
    const std::vector<models::Bond>& made,
    const std::vector<models::FlatJointFace>& faces,
    const std::vector<models::ElementState>& elements
)
{
    if (!flatJoint())
    {
        rows_.insert(rows_.end(), made.begin(), made.end());
        std::stable_sort(rows_.begin(), rows_.end(), byPair);
        nIntact_ += made.size();
        return;
    }
    if
    (
        faces.size() != made.size()
     || elements.size() != made.size()*std::size_t(nElements_)
    )
    {
        throw std::invalid_argument
        (
            "dem::BondStore::insert: flat-joint rows need a face and their"
            " elements each"
        );
    }
    rows_.insert(rows_.end(), made.begin(), made.end());
    faces_.insert(faces_.end(), faces.begin(), faces.end());
    elements_.insert(elements_.end(), elements.begin(), elements.end());
    sortWithFaces();
    nIntact_ += made.size();
}


void BondStore::setFlatJoint(int nRadial, int nAngular)
{
    if (!rows_.empty())
    {
        throw std::invalid_argument
        (
            "dem::BondStore::setFlatJoint: the store already has bonds"
        );
    }
    geometry_ = models::faceElements(nRadial, nAngular);
    nRadial_ = nRadial;
    nAngular_ = nAngular;
    nElements_ = nRadial*nAngular;
}


void BondStore::assign
(
    std::vector<models::Bond>&& rows,
    std::size_t nIntact,
    std::vector<models::FlatJointFace>&& faces,
    std::vector<models::ElementState>&& elements
)
{
    const std::size_t nf = flatJoint() ? rows.size() : 0;
    if
    (
        faces.size() != nf
     || elements.size() != nf*std::size_t(nElements_)
    )
    {
        throw std::invalid_argument
        (
            "dem::BondStore::assign: " + std::to_string(faces.size())
          + " faces and " + std::to_string(elements.size())
          + " elements for " + std::to_string(rows.size()) + " bonds of "
          + std::to_string(nElements_) + " elements each"
        );
    }
    rows_ = std::move(rows);
    nIntact_ = nIntact;
    faces_ = std::move(faces);
    elements_ = std::move(elements);
}


template<class Keep>
void BondStore::keepRows(Keep&& keep)
{
    const std::size_t ne = std::size_t(nElements_);
    std::size_t n = 0;
    for (std::size_t r = 0; r < rows_.size(); ++r)
    {
        if (!keep(r))
        {
            continue;
        }
        if (n != r)
        {
            rows_[n] = rows_[r];
            if (ne)
            {
                faces_[n] = faces_[r];
                std::copy
                (
                    elements_.begin() + r*ne, elements_.begin() + (r + 1)*ne,
                    elements_.begin() + n*ne
                );
            }
        }
        ++n;
    }
    rows_.resize(n);
    if (ne)
    {
        faces_.resize(n);
        elements_.resize(n*ne);
    }
}


void BondStore::sortWithFaces()
{
    std::vector<std::size_t> order(rows_.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::stable_sort
    (
        order.begin(), order.end(),
        [&](std::size_t a, std::size_t b) { return byPair(rows_[a], rows_[b]); }
    );
    const std::size_t ne = std::size_t(nElements_);
    std::vector<models::Bond> rows(order.size());
    std::vector<models::FlatJointFace> faces(order.size());
    std::vector<models::ElementState> elements(order.size()*ne);
    for (std::size_t r = 0; r < order.size(); ++r)
    {
        const std::size_t o = order[r];
        rows[r] = rows_[o];
        faces[r] = faces_[o];
        std::copy
        (
            elements_.begin() + o*ne, elements_.begin() + (o + 1)*ne,
            elements.begin() + r*ne
        );
    }
    rows_.swap(rows);
    faces_.swap(faces);
    elements_.swap(elements);
}


void BondStore::compact()
{
    if (flatJoint())
    {
        keepRows([&](std::size_t r) { return kept(r); });
        return;
    }
    rows_.erase
    (
        std::remove_if
        (
            rows_.begin(), rows_.end(),
            [](const models::Bond& b) { return !b.alive; }
        ),
        rows_.end()
    );
}


void BondStore::mirror(models::Bond& b, models::ElementState* e) const
{
    std::swap(b.i, b.j);
    b.fs = -b.fs;
    b.ms = -b.ms;
    if (nElements_)
    {
        // The face seen from the other side: mirrored sectors, the shear
        // forces on the new B
        for (int ring = 0; ring < nRadial_; ++ring)
        {
            models::ElementState* q = e + ring*nAngular_;
            std::reverse(q, q + nAngular_);
        }
        for (int k = 0; k < nElements_; ++k)
        {
            e[k].fs = -e[k].fs;
        }
    }
}


void BondStore::renumber(const std::vector<std::int32_t>& newIndex)
{
    const std::size_t ne = std::size_t(nElements_);
    for (std::size_t r = 0; r < rows_.size(); ++r)
    {
        models::Bond& b = rows_[r];
        b.i = newIndex[b.i];
        b.j = newIndex[b.j];
        if (b.i > b.j)
        {
            mirror(b, ne ? elements_.data() + r*ne : nullptr);
        }
    }
    if (pairSorted(rows_))
    {
        return;
    }
    if (!ne)
    {
        permuteInPlace(rows_, pairOrder(rows_));
        return;
    }
    sortWithFaces();
}


void BondStore::removeParticles(const std::vector<std::int32_t>& newIndex)
{
    // The index map is monotone, so (i, j) order is preserved
    if (flatJoint())
    {
        keepRows
        (
            [&](std::size_t r)
            {
                return kept(r) && newIndex[rows_[r].i] >= 0
                    && newIndex[rows_[r].j] >= 0;
            }
        );
    }
    else
    {
        rows_.erase
        (
            std::remove_if
            (
                rows_.begin(), rows_.end(),
                [&](const models::Bond& b)
                {
                    return !b.alive || newIndex[b.i] < 0 || newIndex[b.j] < 0;
                }
            ),
            rows_.end()
        );
    }
    nIntact_ = 0;
    for (models::Bond& b : rows_)
    {
        b.i = newIndex[b.i];
        b.j = newIndex[b.j];
        nIntact_ += b.alive ? 1 : 0;
    }
}

} // namespace dem
