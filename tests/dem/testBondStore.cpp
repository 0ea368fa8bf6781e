// BondStore (dem/src/dem/BondStore.hpp): sorted rows, the intact count,
// renumbering with the A-B swap, removal, compaction.
#include "dem/BondStore.hpp"

#include <catch2/catch.hpp>

using namespace dem;

namespace
{
models::Bond row(std::int32_t i, std::int32_t j, double fn)
{
    models::Bond b{};
    b.i = i;
    b.j = j;
    b.alive = 1;
    b.fn = fn;
    b.fs = {fn, 2*fn, 3*fn};
    b.ms = {-fn, 0, fn};
    return b;
}

std::vector<std::pair<std::int32_t, std::int32_t>> pairs(const BondStore& s)
{
    std::vector<std::pair<std::int32_t, std::int32_t>> p;
    for (const models::Bond& b : s.rows())
    {
        p.emplace_back(b.i, b.j);
    }
    return p;
}
}

TEST_CASE("bond store: sorted rows, intact count, renumbering, removal",
          "[unit][bond]")
{
    BondStore s;
    s.insert(std::vector<models::Bond>{row(2, 3, 1), row(0, 1, 2), row(1, 3, 3)});
    s.insert(row(0, 2, 4));
    using P = std::pair<std::int32_t, std::int32_t>;
    CHECK(pairs(s) == std::vector<P>{{0, 1}, {0, 2}, {1, 3}, {2, 3}});
    CHECK(s.nIntact() == 4);
    CHECK(s.bonded(1, 3));
    CHECK_FALSE(s.bonded(1, 2));

    // A broken row stays until compact(); a new bond of the same pair goes
    // before it and is the one found bonded
    s.markBroken(2);
    CHECK(s.nIntact() == 3);
    CHECK_FALSE(s.bonded(1, 3));
    s.insert(row(1, 3, 5));
    CHECK(s.bonded(1, 3));
    CHECK(s.rows()[2].alive == 1);
    CHECK(s.rows()[3].alive == 0);
    s.compact();
    CHECK(s.size() == 4);
    CHECK(s.nIntact() == 4);

    // Reverse the numbering: every pair swaps A and B, loads on B flip
    const models::Bond before = s.rows()[0];   // (0, 1)
    s.renumber({3, 2, 1, 0});
    CHECK(pairs(s) == std::vector<P>{{0, 1}, {0, 2}, {1, 3}, {2, 3}});
    const models::Bond& after = s.rows()[3];   // old (0, 1) is (2, 3)
    CHECK(after.fn == before.fn);
    CHECK(after.fs.y == -before.fs.y);
    CHECK(after.ms.x == -before.ms.x);

    // Remove particle 1 (and renumber 2, 3 to 1, 2): its rows go
    s.removeParticles({0, -1, 1, 2});
    CHECK(pairs(s) == std::vector<P>{{0, 1}, {1, 2}});
    CHECK(s.nIntact() == 2);
}
