// BondStore (dem/src/dem/BondStore.hpp): sorted rows, the intact count,
// renumbering with the A-B swap, removal, compaction; pairOrder, the
// rebuild's sort of rows by (i, j).
#include "dem/BondStore.hpp"
#include "dem/Permute.hpp"

#include <catch2/catch.hpp>

#include <algorithm>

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


TEST_CASE("pairOrder sorts rows by (i, j) as a comparison sort does, stably",
          "[unit][bonds]")
{
    // Rows of a renumbered list: 20 000 unique (i, j), i < j, in a shuffled
    // order; the counting sort's permutation gives std::sort's result
    struct Row
    {
        std::int32_t i, j;
        int tag;
    };
    std::vector<Row> rows;
    std::uint64_t s = 88172645463325252ULL;
    auto next = [&s]() { s ^= s << 13; s ^= s >> 7; s ^= s << 17; return s; };
    for (std::int32_t i = 0; i < 4000; ++i)
    {
        for (std::int32_t k = 1; k <= 5; ++k)
        {
            rows.push_back(Row{i, i + k + 5*int(next() % 50), 0});
        }
    }
    for (std::size_t k = rows.size(); k > 1; --k)
    {
        std::swap(rows[k - 1], rows[next() % k]);
    }
    for (std::size_t k = 0; k < rows.size(); ++k)
    {
        rows[k].tag = int(k);
    }
    std::vector<Row> expected = rows;
    std::sort
    (
        expected.begin(), expected.end(),
        [](const Row& a, const Row& b)
        {
            return a.i != b.i ? a.i < b.i : a.j < b.j;
        }
    );
    CHECK_FALSE(pairSorted(rows));
    const std::vector<std::int32_t> order = pairOrder(rows);
    std::vector<Row> got = rows;
    permute(got, order);
    std::size_t same = 0;
    for (std::size_t k = 0; k < got.size(); ++k)
    {
        same += got[k].i == expected[k].i && got[k].j == expected[k].j
            && got[k].tag == expected[k].tag;
    }
    CHECK(same == rows.size());
    CHECK(pairSorted(got));

    // Equal keys (a broken row and a new bond of the pair, before a
    // compaction) keep their order
    const std::vector<Row> twice{{3, 4, 0}, {1, 2, 1}, {3, 4, 2}, {0, 9, 3}};
    const std::vector<std::int32_t> o2 = pairOrder(twice);
    CHECK(o2 == std::vector<std::int32_t>{3, 1, 0, 2});
    CHECK_FALSE(pairSorted(twice));
}
