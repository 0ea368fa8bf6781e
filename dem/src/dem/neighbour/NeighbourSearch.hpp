// NeighbourSearch: all sphere pairs closer than RA + RB + skin, efficient for
// radius ratios of 20 and more.
//
// Particles are binned by radius into levels whose largest radius doubles
// from one level to the next; each level has its own hashed cell grid with
// cells of 2 r_max(level) + skin. A particle looks for partners in its own
// level (j > i) and in every coarser level; its reach there is at most one
// coarse cell, so it visits at most 8 cells per level. No small sphere sits
// in a cell sized for large ones, and no large sphere scans the many small
// cells it covers. Cells are hashed
// (open addressing) so memory follows the particle count, not the box volume
// in units of the smallest cell; a level whose box holds few more cells than
// particles (the coarse ones) uses a plain cell array instead.
#pragma once

#include "dem/Vec3.hpp"

#include <cstdint>
#include <vector>

namespace dem
{

class NeighbourSearch
{
public:
    //- Sorted keys (i << 32 | j), i < j, of all pairs within the cutoff
    void build
    (
        const std::vector<Vec3>& x,
        const std::vector<double>& radius,
        double skin,
        std::vector<std::uint64_t>& keys
    );

    //- Brute-force reference (for tests)
    static void bruteForce
    (
        const std::vector<Vec3>& x,
        const std::vector<double>& radius,
        double skin,
        std::vector<std::uint64_t>& keys
    );

    std::size_t nLevels() const { return levels_.size(); }
    std::size_t bytes() const;

private:
    struct Slot
    {
        std::uint64_t key;
        std::uint32_t start, count;
    };

    struct Level
    {
        double rMax = 0;     // largest radius binned here
        double h = 0;        // cell size
        std::vector<std::uint64_t> sortKeys;  // (cell << 32 | particle)
        std::vector<std::int32_t> members;    // particle indices by cell
        std::vector<Slot> table;              // hash of cell -> range
        std::uint64_t mask = 0;
        // Dense levels (few empty cells): cell ranges by linear index
        bool dense = false;
        std::int64_t nx = 0, ny = 0, nz = 0;
        std::vector<std::uint32_t> cellStart;
    };

    static std::uint64_t cellKey(std::int64_t cx, std::int64_t cy, std::int64_t cz)
    {
        return std::uint64_t(cx) | (std::uint64_t(cy) << 21)
             | (std::uint64_t(cz) << 42);
    }
    static std::uint64_t hash(std::uint64_t k)
    {
        k ^= k >> 31;
        k *= 0x9e3779b97f4a7c15ULL;
        return k ^ (k >> 29);
    }
    //- The cell's range of members; count 0 when empty
    Slot find(const Level& L, std::uint64_t key) const;

    std::vector<Level> levels_;
    std::vector<std::int32_t> levelOf_;
};

} // namespace dem
