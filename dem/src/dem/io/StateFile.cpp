#include "dem/io/StateFile.hpp"
#include "dem/World.hpp"
#include "dem/parallel/Communicator.hpp"
#include "dem/io/Hdf5Files.hpp"

#include <cstdio>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <limits>
#include <memory>
#include <type_traits>
#include <vector>

namespace dem
{
namespace io
{

namespace
{

template<class T> hid_t h5type();
template<> hid_t h5type<double>() { return H5T_NATIVE_DOUBLE; }
template<> hid_t h5type<std::int32_t>() { return H5T_NATIVE_INT32; }
template<> hid_t h5type<std::int64_t>() { return H5T_NATIVE_INT64; }
template<> hid_t h5type<std::uint64_t>() { return H5T_NATIVE_UINT64; }
template<> hid_t h5type<std::uint8_t>() { return H5T_NATIVE_UINT8; }

using detail::Handle;
using detail::fsyncPath;
using detail::directoryOf;

//- Error context: the file being read or written
struct Context
{
    std::string file;

    [[noreturn]] void fail(const std::string& where, const std::string& what) const
    {
        throw StateFileError
        (
            "DEM state file " + file + ": " + where + ": " + what
        );
    }
};

// ---- writing ----------------------------------------------------------------

//- The rows of a table that this process writes. Serial (parallel
//  false): all of them. A file that every rank writes together: rows
//  [first, first + n) of total, n this rank's; or, replicated, a table
//  that is the same on every rank, which rank 0 writes
struct Slab
{
    bool parallel = false;
    bool replicated = false;
    bool rankZero = true;
    hsize_t first = 0, total = 0;

    static Slab rows(std::uint64_t first, std::uint64_t total)
    {
        return Slab{true, false, true, first, total};
    }
    static Slab same(bool rankZero)
    {
        return Slab{true, true, rankZero, 0, 0};
    }
};

struct Writer
{
    const Context& ctx;
    hid_t group;
    std::string path;
    Slab slab = Slab();

    void array
    (
        const char* name, hid_t type, int rank, const hsize_t* dims,
        const void* data
    ) const
    {
        // The whole table's extent: this process's rows, or every rank's
        hsize_t global[2] = {dims[0], rank == 2 ? dims[1] : 1};
        if (slab.parallel && !slab.replicated)
        {
            global[0] = slab.total;
        }
        Handle space(H5Screate_simple(rank, global, nullptr), H5Sclose);
        Handle set
        (
            H5Dcreate2(group, name, type, space, H5P_DEFAULT, H5P_DEFAULT,
                       H5P_DEFAULT),
            H5Dclose
        );
        if (!space.valid() || !set.valid())
        {
            ctx.fail(path + "/" + name, "cannot create dataset");
        }
        if (global[0] == 0)
        {
            return;
        }
        if (!slab.parallel)
        {
            if (H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
            {
                ctx.fail(path + "/" + name, "write failed");
            }
            return;
        }
#ifdef H5_HAVE_PARALLEL
        // Collective: every rank writes its rows, perhaps none
        const bool mine = dims[0] > 0 && (!slab.replicated || slab.rankZero);
        const hsize_t start[2] = {slab.replicated ? 0 : slab.first, 0};
        const hsize_t count[2] = {dims[0], global[1]};
        const hsize_t memDims[2] = {std::max<hsize_t>(dims[0], 1), global[1]};
        Handle mem(H5Screate_simple(rank, memDims, nullptr), H5Sclose);
        Handle xfer(H5Pcreate(H5P_DATASET_XFER), H5Pclose);
        const bool selected = mine
          ? H5Sselect_hyperslab(space, H5S_SELECT_SET, start, nullptr, count, nullptr) >= 0
          : H5Sselect_none(space) >= 0 && H5Sselect_none(mem) >= 0;
        static const double nothing[3] = {0, 0, 0};
        if
        (
            !mem.valid() || !xfer.valid() || !selected
         || H5Pset_dxpl_mpio(xfer, H5FD_MPIO_COLLECTIVE) < 0
         || H5Dwrite(set, type, mem, space, xfer, mine ? data : nothing) < 0
        )
        {
            ctx.fail(path + "/" + name, "parallel write failed");
        }
#else
        ctx.fail(path + "/" + name, "HDF5 built without MPI: no parallel write");
#endif
    }

    template<class T>
    void put(const char* name, const std::vector<T>& v) const
    {
        const hsize_t dims[1] = {v.size()};
        array(name, h5type<T>(), 1, dims, v.data());
    }

    void put(const char* name, const std::vector<Vec3>& v) const
    {
        static_assert(sizeof(Vec3) == 3*sizeof(double), "Vec3 is 3 doubles");
        const hsize_t dims[2] = {v.size(), 3};
        array(name, H5T_NATIVE_DOUBLE, 2, dims, v.data());
    }

    template<class S, class F>
    void field(const char* name, const std::vector<S>& s, F f) const
    {
        using T = std::decay_t<decltype(f(std::declval<const S&>()))>;
        std::vector<T> out;
        out.reserve(s.size());
        for (const S& e : s)
        {
            out.push_back(f(e));
        }
        put(name, out);
    }

    template<class T>
    void attr(const char* name, T value) const
    {
        Handle space(H5Screate(H5S_SCALAR), H5Sclose);
        Handle a
        (
            H5Acreate2(group, name, h5type<T>(), space, H5P_DEFAULT, H5P_DEFAULT),
            H5Aclose
        );
        if (!a.valid() || H5Awrite(a, h5type<T>(), &value) < 0)
        {
            ctx.fail(path + "@" + name, "cannot write attribute");
        }
    }

    void attr(const char* name, bool value) const
    {
        attr(name, std::int32_t(value));
    }
};

Handle makeGroup(const Context& ctx, hid_t parent, const char* name)
{
    Handle g(H5Gcreate2(parent, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    if (!g.valid())
    {
        ctx.fail(std::string("/") + name, "cannot create group");
    }
    return Handle(H5Gopen2(parent, name, H5P_DEFAULT), H5Gclose);
}

// ---- reading ----------------------------------------------------------------

//- The rows of a table read: [first, first + count) (a chunk, or the part
//  one rank of a decomposed world wrote); all (count: npos) otherwise; or
//  the rows listed (increasing), read in chunks: a rank's particles and
//  the rows of the lists that touch them, of a file it reads in part
struct Window
{
    std::uint64_t first = 0;
    std::uint64_t count = std::uint64_t(-1);
    const std::vector<std::uint64_t>* rows = nullptr;
};

struct Reader
{
    const Context& ctx;
    hid_t group;
    std::string path;
    Window window{};    //!< the rows read (default: all)

    //- Rows in a chunk of a selection's read
    static constexpr hsize_t chunkRows = 65536;

    //- The number of rows of a dataset
    std::uint64_t rows(const char* name) const
    {
        const std::string where = path + "/" + name;
        if (H5Lexists(group, name, H5P_DEFAULT) <= 0)
        {
            ctx.fail(where, "missing dataset");
        }
        Handle set(H5Dopen2(group, name, H5P_DEFAULT), H5Dclose);
        Handle space(set.valid() ? H5Dget_space(set) : hid_t(-1), H5Sclose);
        hsize_t dims[2] = {0, 0};
        if (!space.valid() || H5Sget_simple_extent_ndims(space) < 1
         || H5Sget_simple_extent_ndims(space) > 2
         || H5Sget_simple_extent_dims(space, dims, nullptr) < 0)
        {
            ctx.fail(where, "cannot open dataset");
        }
        return dims[0];
    }

    //- Read a dataset of rank 1 (width 0) or rank 2 (n x width)
    template<class T>
    std::vector<T> raw(const char* name, int width, std::size_t expected) const
    {
        const std::string where = path + "/" + name;
        if (H5Lexists(group, name, H5P_DEFAULT) <= 0)
        {
            ctx.fail(where, "missing dataset");
        }
        Handle set(H5Dopen2(group, name, H5P_DEFAULT), H5Dclose);
        if (!set.valid())
        {
            ctx.fail(where, "cannot open dataset");
        }
        Handle space(H5Dget_space(set), H5Sclose);
        const int rank = H5Sget_simple_extent_ndims(space);
        const int wantRank = width > 0 ? 2 : 1;
        hsize_t dims[2] = {0, 0};
        if (rank != wantRank || H5Sget_simple_extent_dims(space, dims, nullptr) < 0)
        {
            ctx.fail(where, "expected rank " + std::to_string(wantRank));
        }
        if (width > 0 && dims[1] != hsize_t(width))
        {
            ctx.fail(where, "expected " + std::to_string(width) + " columns");
        }
        if (window.rows)
        {
            return selected<T>(where, set, space, wantRank, width, dims[0], expected);
        }
        const std::uint64_t first = window.first, count = window.count;
        const bool part = count != std::uint64_t(-1);
        if (part && dims[0] < first + count)
        {
            ctx.fail
            (
                where, "expected at least " + std::to_string(first + count)
              + " rows, found " + std::to_string(dims[0])
            );
        }
        const hsize_t nRows = part ? hsize_t(count) : dims[0];
        if (expected != std::size_t(-1) && nRows != expected)
        {
            ctx.fail
            (
                where, "expected " + std::to_string(expected) + " rows, found "
              + std::to_string(nRows)
            );
        }
        const hsize_t columns = width > 0 ? hsize_t(width) : 1;
        std::vector<T> v(nRows*columns);
        if (v.empty())
        {
            return v;
        }
        herr_t status = -1;
        if (part)
        {
            // Those rows only
            const hsize_t start[2] = {hsize_t(first), 0};
            const hsize_t extent[2] = {nRows, columns};
            Handle mem(H5Screate_simple(wantRank, extent, nullptr), H5Sclose);
            if
            (
                mem.valid()
             && H5Sselect_hyperslab(space, H5S_SELECT_SET, start, nullptr, extent, nullptr) >= 0
            )
            {
                status = H5Dread(set, h5type<T>(), mem, space, H5P_DEFAULT, v.data());
            }
        }
        else
        {
            status = H5Dread(set, h5type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
        }
        if (status < 0)
        {
            ctx.fail(where, "read failed (corrupt data)");
        }
        return v;
    }

    //- The selection's rows of a dataset of `total` rows, chunk by chunk
    //  (a chunk where the selection has a row), so that no more than a
    //  chunk beside them is held
    template<class T>
    std::vector<T> selected
    (
        const std::string& where, hid_t set, hid_t space, int wantRank,
        int width, hsize_t total, std::size_t expected
    ) const
    {
        const std::vector<std::uint64_t>& sel = *window.rows;
        if (expected != std::size_t(-1) && sel.size() != expected)
        {
            ctx.fail
            (
                where, "expected " + std::to_string(expected) + " rows, found "
              + std::to_string(sel.size())
            );
        }
        const hsize_t columns = width > 0 ? hsize_t(width) : 1;
        std::vector<T> v(sel.size()*columns);
        if (sel.empty())
        {
            return v;
        }
        if (sel.back() >= total)
        {
            ctx.fail
            (
                where, "expected at least " + std::to_string(sel.back() + 1)
              + " rows, found " + std::to_string(total)
            );
        }
        std::vector<T> buffer;
        std::size_t k = 0;
        while (k < sel.size())
        {
            const hsize_t start[2] = {hsize_t(sel[k]), 0};
            const hsize_t extent[2] =
            {
                std::min<hsize_t>(chunkRows, total - sel[k]), columns
            };
            buffer.resize(extent[0]*columns);
            Handle mem(H5Screate_simple(wantRank, extent, nullptr), H5Sclose);
            if
            (
                !mem.valid()
             || H5Sselect_hyperslab(space, H5S_SELECT_SET, start, nullptr, extent, nullptr) < 0
             || H5Dread(set, h5type<T>(), mem, space, H5P_DEFAULT, buffer.data()) < 0
            )
            {
                ctx.fail(where, "read failed (corrupt data)");
            }
            const hsize_t end = start[0] + extent[0];
            for (; k < sel.size() && sel[k] < end; ++k)
            {
                std::copy_n
                (
                    buffer.begin() + std::ptrdiff_t((sel[k] - start[0])*columns),
                    columns, v.begin() + std::ptrdiff_t(k*columns)
                );
            }
        }
        return v;
    }

    template<class T>
    std::vector<T> get(const char* name, std::size_t expected = std::size_t(-1)) const
    {
        return raw<T>(name, 0, expected);
    }

    std::vector<Vec3> vec(const char* name, std::size_t expected = std::size_t(-1)) const
    {
        const std::vector<double> d = raw<double>(name, 3, expected);
        std::vector<Vec3> v(d.size()/3);
        for (std::size_t k = 0; k < v.size(); ++k)
        {
            v[k] = {d[3*k], d[3*k + 1], d[3*k + 2]};
        }
        return v;
    }

    //- Read into a per-particle (or other) array of n rows
    template<class T>
    void into(const char* name, std::vector<T>& a, std::size_t n) const
    {
        a = get<T>(name, n);
    }
    void into(const char* name, std::vector<Vec3>& a, std::size_t n) const
    {
        a = vec(name, n);
    }

    template<class T>
    T attr(const char* name) const
    {
        const std::string where = path + "@" + name;
        if (H5Aexists(group, name) <= 0)
        {
            ctx.fail(where, "missing attribute");
        }
        Handle a(H5Aopen(group, name, H5P_DEFAULT), H5Aclose);
        T value{};
        if (!a.valid() || H5Aread(a, h5type<T>(), &value) < 0)
        {
            ctx.fail(where, "cannot read attribute");
        }
        return value;
    }

    double d(const char* name) const { return attr<double>(name); }
    std::int64_t i(const char* name) const { return attr<std::int64_t>(name); }
    bool b(const char* name) const { return attr<std::int32_t>(name) != 0; }
};

Handle openGroup(const Context& ctx, hid_t file, const char* name)
{
    if (H5Lexists(file, name, H5P_DEFAULT) <= 0)
    {
        ctx.fail(std::string("/") + name, "missing group");
    }
    Handle g(H5Gopen2(file, name, H5P_DEFAULT), H5Gclose);
    if (!g.valid())
    {
        ctx.fail(std::string("/") + name, "cannot open group");
    }
    return Handle(H5Gopen2(file, name, H5P_DEFAULT), H5Gclose);
}

//- What a state file holds, from a World (serial) or from one rank's
//  part of a decomposed one, with the rows of each table that it writes
struct StateView
{
    const ContactParameters* contact;
    const BondParameters* bond;
    const IntegrationParameters* integration;
    std::array<std::uint64_t, 4> rng;
    StepCounters counters;
    const Particles* particles;
    const std::vector<Vec3>* rebuildPositions;
    const std::vector<Pair>* pairs;
    const std::vector<Vec3>* rolling;
    const std::vector<models::Bond>* bonds;
    const std::vector<models::FlatJointFace>* faces;
    const std::vector<models::ElementState>* elements;
    const std::vector<WallPair>* wallPairs;
    const std::vector<Wall>* walls;
    const std::vector<Vec3>* rebuildWallPoints;
    const std::vector<SymmetryPlane>* symmetryPlanes;
    const std::vector<BreakEvent>* breaks;
    //- The ranks of a decomposed world that write the file together (0:
    //  one World writes it, its rows in its own order)
    int ranks = 0;
    //- A decomposed world's part: its layout (written as /decomposition)
    const WorldStatePart* part = nullptr;
    Slab replicated, particleRows, pairRows, bondRows, faceRows,
        elementRows, wallPairRows;

    explicit StateView(const World& w)
    :
        contact(&w.contactParameters()), bond(&w.bondParameters()),
        integration(&w.integration()), rng(w.random().state()),
        counters(w.counters()), particles(&w.particles()),
        rebuildPositions(&w.rebuildPositions()), pairs(&w.pairs()),
        rolling(&w.rollingMoments()), bonds(&w.bonds()), faces(&w.faces()),
        elements(&w.faceElements()), wallPairs(&w.wallPairs()),
        walls(&w.walls()), rebuildWallPoints(&w.rebuildWallPoints()),
        symmetryPlanes(&w.symmetryPlanes()), breaks(&w.breaks())
    {}

    //- Rank `rank`'s part of a world decomposed over nRanks: its rows of
    //  each table after the lower ranks'
    StateView(const WorldStatePart& part, int rank, int nRanks)
    :
        contact(&part.state.contact), bond(&part.state.bond),
        integration(&part.state.integration), rng(part.state.rng),
        counters(part.state.counters), particles(&part.state.particles),
        rebuildPositions(&part.state.rebuildPositions),
        pairs(&part.state.pairs), rolling(&part.state.rolling),
        bonds(&part.state.bonds), faces(&part.state.faces),
        elements(&part.state.elements), wallPairs(&part.state.wallPairs),
        walls(&part.state.walls),
        rebuildWallPoints(&part.state.rebuildWallPoints),
        symmetryPlanes(&part.state.symmetryPlanes),
        breaks(&part.state.breaks), ranks(nRanks), part(&part)
    {
        const BondParameters& b = part.state.bond;
        const bool flat = b.model == BondParameters::Model::flatJoint;
        const std::uint64_t ne = flat
          ? std::uint64_t(b.flatJoint.radialElements*b.flatJoint.angularElements)
          : 0;
        replicated = Slab::same(rank == 0);
        particleRows = Slab::rows(part.firstParticle, part.rowsParticles);
        pairRows = Slab::rows(part.firstPair, part.rowsPairs);
        bondRows = Slab::rows(part.firstBond, part.rowsBonds);
        faceRows = flat ? bondRows : Slab::rows(0, 0);
        elementRows = Slab::rows(part.firstBond*ne, part.rowsBonds*ne);
        wallPairRows = Slab::rows(part.firstWallPair, part.rowsWallPairs);
    }
};

//- Every group, dataset and attribute of the layout (doc/stateFile.md);
//  with a decomposed world's part, collective over the ranks
void writeTables(const Context& ctx, hid_t file, const StateView& v)
{
    const Writer root{ctx, file, "", v.replicated};
    root.attr("format", std::int32_t(0x44454d53));   // "DEMS"
    root.attr("version", std::int32_t(stateFileVersion));
    root.attr("decomposedRanks", std::int32_t(v.ranks));
    const StepCounters& k = v.counters;
    root.attr("time", k.time);
    root.attr("timeStep", k.timeStep);
    root.attr("eventPressure", k.eventPressure);
    root.attr("nextId", k.nextId);
    root.attr("nBonds", std::int64_t(k.nBonds));
    root.attr("steps", std::uint64_t(k.steps));
    root.attr("rebuilds", std::uint64_t(k.rebuilds));
    root.attr("valid", k.valid);
    root.attr("sorted", k.sorted);
    root.attr("skin", k.skin);
    root.attr("maxDisplacement2", k.maxDisplacement2);
    root.attr("wallDisplacement", k.wallDisplacement);
    root.put("rngState", std::vector<std::uint64_t>
    (
        v.rng.begin(), v.rng.end()
    ));

    {
        Handle g = makeGroup(ctx, file, "parameters");
        const Writer p{ctx, g, "/parameters", v.replicated};
        const ContactParameters& c = *v.contact;
        p.attr("contactStiffness", std::int32_t(c.stiffness));
        p.attr("contactModulus", c.modulus);
        p.attr("contactStiffnessRatio", c.stiffnessRatio);
        p.attr("contactFriction", c.friction);
        p.attr("contactRollingFriction", c.rollingFriction);
        const BondParameters& b = *v.bond;
        p.attr("bondModulus", b.modulus);
        p.attr("bondStiffnessRatio", b.stiffnessRatio);
        p.attr("bondRadiusMultiplier", b.radiusMultiplier);
        p.attr("bondTensileStrength", b.tensileStrength);
        p.attr("bondTensileStrengthStd", b.tensileStrengthStd);
        p.attr("bondCohesion", b.cohesion);
        p.attr("bondCohesionStd", b.cohesionStd);
        p.attr("bondFrictionAngle", b.frictionAngle);
        p.attr("bondGapTolerance", b.gapTolerance);
        p.attr("bondStrengthDistribution", std::int32_t(b.strengthDistribution));
        p.attr("bondMomentFactor", b.momentFactor);
        p.attr("bondStrengthGroups", std::int32_t(b.strengthGroups));
        p.attr("bondGroupReduction", b.groupReduction);
        p.attr("bondModel", std::int32_t(b.model));
        p.attr("flatJointRadialElements", std::int32_t(b.flatJoint.radialElements));
        p.attr("flatJointAngularElements", std::int32_t(b.flatJoint.angularElements));
        p.attr("flatJointGappedFraction", b.flatJoint.gappedFraction);
        p.attr("flatJointInstallationGap", b.flatJoint.installationGap);
        p.attr("flatJointResidualFriction", b.flatJoint.residualFriction);
        const IntegrationParameters& i = *v.integration;
        p.attr("damping", i.damping);
        p.attr("safety", i.safety);
        p.attr("fixedTimeStep", i.timeStep);
        p.attr("skin", i.skin);
        p.attr("sortInterval", std::int32_t(i.sortInterval));
        p.attr("densityScaling", i.densityScaling);
        p.attr("nDensityScaled", std::int64_t(k.nDensityScaled));
        p.put("gravity", std::vector<Vec3>{i.gravity});
    }
    {
        Handle g = makeGroup(ctx, file, "particles");
        const Writer p{ctx, g, "/particles", v.particleRows};
        v.particles->forEachArray
        (
            [&](const char* name, const auto& a) { p.put(name, a); }
        );
        p.put("x0", *v.rebuildPositions);
    }
    {
        Handle g = makeGroup(ctx, file, "pairs");
        const Writer p{ctx, g, "/pairs", v.pairRows};
        const auto& s = *v.pairs;
        p.field("i", s, [](const Pair& e) { return e.i; });
        p.field("j", s, [](const Pair& e) { return e.j; });
        p.field("bond", s, [](const Pair& e) { return e.bond; });
        p.field("fs", s, [](const Pair& e) { return e.fs; });
        p.put
        (
            "mr",
            v.rolling->size() == s.size()
          ? *v.rolling
          : std::vector<Vec3>(s.size(), Vec3{0, 0, 0})
        );
    }
    {
        Handle g = makeGroup(ctx, file, "bonds");
        const Writer p{ctx, g, "/bonds", v.bondRows};
        using B = models::Bond;
        const auto& s = *v.bonds;
        p.field("i", s, [](const B& e) { return e.i; });
        p.field("j", s, [](const B& e) { return e.j; });
        p.field("alive", s, [](const B& e) { return e.alive; });
        p.field("fs", s, [](const B& e) { return e.fs; });
        p.field("ms", s, [](const B& e) { return e.ms; });
        p.field("fn", s, [](const B& e) { return e.fn; });
        p.field("mn", s, [](const B& e) { return e.mn; });
        p.field("knA", s, [](const B& e) { return e.knA; });
        p.field("ksA", s, [](const B& e) { return e.ksA; });
        p.field("knI", s, [](const B& e) { return e.knI; });
        p.field("ksJ", s, [](const B& e) { return e.ksJ; });
        p.field("invArea", s, [](const B& e) { return e.invArea; });
        p.field("rbOverI", s, [](const B& e) { return e.rbOverI; });
        p.field("rbOverJ", s, [](const B& e) { return e.rbOverJ; });
        p.field("sigmaC", s, [](const B& e) { return e.sigmaC; });
        p.field("cohesion", s, [](const B& e) { return e.cohesion; });
        p.field("tanPhi", s, [](const B& e) { return e.tanPhi; });
    }
    {
        Handle g = makeGroup(ctx, file, "faces");
        const Writer p{ctx, g, "/faces", v.faceRows};
        using F = models::FlatJointFace;
        const auto& s = *v.faces;
        p.field("t1", s, [](const F& e) { return e.t1; });
        p.field("radius", s, [](const F& e) { return e.radius; });
        p.field("kn", s, [](const F& e) { return e.kn; });
        p.field("ks", s, [](const F& e) { return e.ks; });
        p.field("sigmaC", s, [](const F& e) { return e.sigmaC; });
        p.field("cohesion", s, [](const F& e) { return e.cohesion; });
        p.field("tanPhi", s, [](const F& e) { return e.tanPhi; });
        p.field("friction", s, [](const F& e) { return e.friction; });
        p.field("unbonded", s, [](const F& e) { return e.unbonded; });
    }
    {
        Handle g = makeGroup(ctx, file, "faceElements");
        const Writer p{ctx, g, "/faceElements", v.elementRows};
        using E = models::ElementState;
        const auto& s = *v.elements;
        p.field("fs", s, [](const E& e) { return e.fs; });
        p.field("gap", s, [](const E& e) { return e.gap; });
        p.field("fn", s, [](const E& e) { return e.fn; });
        p.field("bonded", s, [](const E& e) { return e.bonded; });
    }
    {
        Handle g = makeGroup(ctx, file, "wallPairs");
        const Writer p{ctx, g, "/wallPairs", v.wallPairRows};
        const auto& s = *v.wallPairs;
        p.field("particle", s, [](const WallPair& e) { return e.p; });
        p.field("wall", s, [](const WallPair& e) { return e.wall; });
        p.field("fs", s, [](const WallPair& e) { return e.fs; });
    }
    {
        Handle g = makeGroup(ctx, file, "walls");
        const Writer p{ctx, g, "/walls", v.replicated};
        const auto& s = *v.walls;
        p.field("point", s, [](const Wall& e) { return e.point; });
        p.field("normal", s, [](const Wall& e) { return e.normal; });
        p.field("motion", s, [](const Wall& e) { return std::int32_t(e.motion); });
        p.field("velocity", s, [](const Wall& e) { return e.velocity; });
        p.field("friction", s, [](const Wall& e) { return e.friction; });
        p.field("targetStress", s, [](const Wall& e) { return e.targetStress; });
        p.field("gain", s, [](const Wall& e) { return e.gain; });
        p.field("maxSpeed", s, [](const Wall& e) { return e.maxSpeed; });
        p.field("area", s, [](const Wall& e) { return e.area; });
        p.field("spanA0", s, [](const Wall& e) { return std::int32_t(e.spanA[0]); });
        p.field("spanA1", s, [](const Wall& e) { return std::int32_t(e.spanA[1]); });
        p.field("spanB0", s, [](const Wall& e) { return std::int32_t(e.spanB[0]); });
        p.field("spanB1", s, [](const Wall& e) { return std::int32_t(e.spanB[1]); });
        p.field("force", s, [](const Wall& e) { return e.force; });
        p.field("normalForce", s, [](const Wall& e) { return e.normalForce; });
        p.field("stiffness", s, [](const Wall& e) { return e.stiffness; });
        p.field("stress", s, [](const Wall& e) { return e.stress; });
        p.put("point0", *v.rebuildWallPoints);
    }
    {
        Handle g = makeGroup(ctx, file, "symmetryPlanes");
        const Writer p{ctx, g, "/symmetryPlanes", v.replicated};
        const auto& s = *v.symmetryPlanes;
        p.field("point", s, [](const SymmetryPlane& e) { return e.point; });
        p.field("normal", s, [](const SymmetryPlane& e) { return e.normal; });
    }
    {
        Handle g = makeGroup(ctx, file, "breaks");
        const Writer p{ctx, g, "/breaks", v.replicated};
        const auto& s = *v.breaks;
        p.field("time", s, [](const BreakEvent& e) { return e.time; });
        p.field("centre", s, [](const BreakEvent& e) { return e.centre; });
        p.field("normal", s, [](const BreakEvent& e) { return e.normal; });
        p.field("mode", s, [](const BreakEvent& e) { return std::uint8_t(e.mode); });
        p.field("idA", s, [](const BreakEvent& e) { return e.idA; });
        p.field("idB", s, [](const BreakEvent& e) { return e.idB; });
        p.field("pressure", s, [](const BreakEvent& e) { return e.pressure; });
        p.field("element", s, [](const BreakEvent& e) { return e.element; });
        p.field("last", s, [](const BreakEvent& e) { return e.last; });
    }
    if (v.part)
    {
        // The writing world's layout: a restart on as many ranks over the
        // same boxes reads each rank's rows back (readStatePart)
        Handle g = makeGroup(ctx, file, "decomposition");
        const Writer p{ctx, g, "/decomposition", v.replicated};
        const WorldStatePart& q = *v.part;
        const Decomposition& d = q.decomposition;
        p.attr("shell", q.shell);
        p.put("cells", std::vector<std::int32_t>(d.cells.begin(), d.cells.end()));
        p.put("lo", std::vector<Vec3>{d.lo});
        p.put("hi", std::vector<Vec3>{d.hi});
        p.put("cutsX", d.cuts[0]);
        p.put("cutsY", d.cuts[1]);
        p.put("cutsZ", d.cuts[2]);
        p.put("particles", q.rankParticles);
        p.put("pairs", q.rankPairs);
        p.put("bonds", q.rankBonds);
        p.put("wallPairs", q.rankWallPairs);
        p.put("densityScaled", q.rankDensityScaled);
        p.put("maxDisplacement2", q.rankMaxDisplacement2);
    }
}

//- A decomposed world's file, written by every rank together with
//  parallel HDF5 (fileAccess: an MPI-IO property list, closed here): each
//  its own rows, nothing gathered. Collective; atomic as a serial write
//  (rank 0's temporary file, renamed by rank 0 once every rank is done)
void writeParallel(const World& w, const std::string& path, hid_t fileAccess)
{
    Handle access(fileAccess, H5Pclose);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    const Context ctx{path};
    const int rank = w.rank();
    const int nRanks = w.communicator()->size();
    double pid = rank == 0 ? double(::getpid()) : 0.0;
    w.sumOverRanks(&pid, 1);
    const std::string tmp = path + ".tmp." + std::to_string(long(pid));
    std::string error;
    {
        const WorldStatePart part = w.statePart();
        try
        {
            Handle file(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access), H5Fclose);
            if (!file.valid())
            {
                ctx.fail(tmp, "cannot create file (parallel HDF5)");
            }
            writeTables(ctx, file, StateView(part, rank, nRanks));
            if (H5Fflush(file, H5F_SCOPE_GLOBAL) < 0)
            {
                ctx.fail(tmp, "flush failed");
            }
        }
        catch (const std::exception& e)
        {
            error = e.what();
        }
    }
    if (!w.anyRank(!error.empty()) && rank == 0)
    {
        fsyncPath(tmp);
        if (std::rename(tmp.c_str(), path.c_str()) != 0)
        {
            error = "DEM state file " + path
              + ": cannot rename the temporary file into place";
        }
        else
        {
            fsyncPath(directoryOf(path));
        }
    }
    if (w.anyRank(!error.empty()))
    {
        if (rank == 0)
        {
            std::remove(tmp.c_str());
        }
        throw StateFileError
        (
            error.empty()
          ? "dem::io::writeState: another rank could not write " + path
          : error
        );
    }
}

} // namespace


bool writesFromAllRanks(const World& w)
{
    if (!w.decomposed() || !w.communicator())
    {
        return false;
    }
    const hid_t fileAccess = hid_t(w.communicator()->parallelFileAccess());
    if (fileAccess < 0)
    {
        return false;
    }
    H5Pclose(fileAccess);
    return true;
}


void writeState(const World& w, const std::string& path)
{
    if (w.decomposed())
    {
        // With parallel HDF5, every rank writes its own part
        const hid_t fileAccess = w.communicator()
          ? hid_t(w.communicator()->parallelFileAccess()) : hid_t(-1);
        if (fileAccess >= 0)
        {
            writeParallel(w, path, fileAccess);
            return;
        }
        // Without: the whole state gathered, written by rank 0 as a
        // serial World's; every rank returns when it is written, and
        // throws if rank 0 could not write it
        WorldState s = w.gatherState();
        std::string error;
        if (w.rank() == 0)
        {
            try
            {
                World whole(s.contact, s.bond, s.integration);
                whole.restore(std::move(s));
                writeState(whole, path);
            }
            catch (const std::exception& e)
            {
                error = e.what();
            }
        }
        if (w.anyRank(!error.empty()))
        {
            throw StateFileError
            (
                error.empty()
              ? "dem::io::writeState: rank 0 could not write " + path
              : error
            );
        }
        return;
    }
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    const Context ctx{path};
    const std::string tmp = path + ".tmp." + std::to_string(::getpid());
    {
        Handle file(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
        if (!file.valid())
        {
            ctx.fail(tmp, "cannot create file");
        }
        try
        {
            writeTables(ctx, file, StateView(w));
            if (H5Fflush(file, H5F_SCOPE_GLOBAL) < 0)
            {
                ctx.fail(tmp, "flush failed");
            }
        }
        catch (...)
        {
            std::remove(tmp.c_str());
            throw;
        }
    }
    if (!detail::renameInto(tmp, path))
    {
        ctx.fail(path, "cannot rename the temporary file into place");
    }
}


namespace
{

//- The rows of each table that one rank reads of a file that the ranks
//  of a decomposed world wrote together: its own
struct Windows
{
    Window particles, pairs, bonds, faces, elements, wallPairs;
    std::uint64_t particleRows = 0, bondRows = 0;   //!< the whole tables'
};

//- Every table of the file into a state (win: only those rows of the
//  per-rank tables, whose indices stay the file's rows; null: all)
WorldState readTables
(
    const Context& ctx, hid_t file, int version, const Windows* win
)
{
    const Reader root{ctx, file, ""};
    WorldState n;
    const Window all;
    const auto rows = [&](Window Windows::*w) { return win ? win->*w : all; };

    {
        Handle g = openGroup(ctx, file, "parameters");
        const Reader p{ctx, g, "/parameters"};
        n.contact.stiffness =
            ContactParameters::Stiffness(p.attr<std::int32_t>("contactStiffness"));
        n.contact.modulus = p.d("contactModulus");
        n.contact.stiffnessRatio = p.d("contactStiffnessRatio");
        n.contact.friction = p.d("contactFriction");
        n.contact.rollingFriction = p.d("contactRollingFriction");
        n.bond.modulus = p.d("bondModulus");
        n.bond.stiffnessRatio = p.d("bondStiffnessRatio");
        n.bond.radiusMultiplier = p.d("bondRadiusMultiplier");
        n.bond.tensileStrength = p.d("bondTensileStrength");
        n.bond.tensileStrengthStd = p.d("bondTensileStrengthStd");
        n.bond.cohesion = p.d("bondCohesion");
        n.bond.cohesionStd = p.d("bondCohesionStd");
        n.bond.frictionAngle = p.d("bondFrictionAngle");
        n.bond.gapTolerance = p.d("bondGapTolerance");
        n.bond.strengthDistribution = BondParameters::Distribution
        (
            p.attr<std::int32_t>("bondStrengthDistribution")
        );
        n.bond.momentFactor = p.d("bondMomentFactor");
        n.bond.strengthGroups = p.attr<std::int32_t>("bondStrengthGroups");
        n.bond.groupReduction = p.d("bondGroupReduction");
        if (version >= 4)
        {
            const int model = p.attr<std::int32_t>("bondModel");
            if (model < 0 || model > 1)
            {
                ctx.fail("/parameters@bondModel", "unknown bond model " + std::to_string(model));
            }
            n.bond.model = BondParameters::Model(model);
            n.bond.flatJoint.radialElements = p.attr<std::int32_t>("flatJointRadialElements");
            n.bond.flatJoint.angularElements = p.attr<std::int32_t>("flatJointAngularElements");
            n.bond.flatJoint.gappedFraction = p.d("flatJointGappedFraction");
            n.bond.flatJoint.installationGap = p.d("flatJointInstallationGap");
            n.bond.flatJoint.residualFriction = p.d("flatJointResidualFriction");
        }
        n.integration.damping = p.d("damping");
        n.integration.safety = p.d("safety");
        n.integration.timeStep = p.d("fixedTimeStep");
        n.integration.skin = p.d("skin");
        n.integration.sortInterval = p.attr<std::int32_t>("sortInterval");
        n.integration.densityScaling = p.b("densityScaling");
        n.counters.nDensityScaled = std::size_t(p.i("nDensityScaled"));
        n.integration.gravity = p.vec("gravity", 1)[0];
    }

    n.counters.time = root.d("time");
    n.counters.timeStep = root.d("timeStep");
    n.counters.eventPressure = root.d("eventPressure");
    n.counters.nextId = root.i("nextId");
    n.counters.nBonds = std::size_t(root.i("nBonds"));
    n.counters.steps = root.attr<std::uint64_t>("steps");
    n.counters.rebuilds = root.attr<std::uint64_t>("rebuilds");
    n.counters.valid = root.b("valid");
    n.counters.sorted = root.b("sorted");
    n.counters.skin = root.d("skin");
    n.counters.maxDisplacement2 = root.d("maxDisplacement2");
    n.counters.wallDisplacement = root.d("wallDisplacement");
    {
        const auto s = root.get<std::uint64_t>("rngState", 4);
        n.rng = {s[0], s[1], s[2], s[3]};
    }

    {
        Handle g = openGroup(ctx, file, "particles");
        const Window wp = rows(&Windows::particles);
        const Reader p{ctx, g, "/particles", wp};
        // The first array (id) sets the count the others must have
        Particles& P = n.particles;
        std::size_t np = std::size_t(-1);
        P.forEachArray
        (
            [&](const char* name, auto& a)
            {
                p.into(name, a, np);
                np = a.size();
            }
        );
        // Empty in a state whose lists are not built (valid 0)
        n.rebuildPositions = p.rows("x0") == 0 ? std::vector<Vec3>{} : p.vec("x0");
        if (n.counters.valid && n.rebuildPositions.size() != np)
        {
            ctx.fail("/particles/x0", "expected one row per particle");
        }
    }
    const auto np = win ? std::int64_t(win->particleRows) : std::int64_t(n.particles.size());
    std::int64_t nBondRows = 0;
    auto checkIndex = [&](const char* where, std::int64_t k, std::int64_t limit)
    {
        if (k < 0 || k >= limit)
        {
            ctx.fail(where, "index " + std::to_string(k) + " out of range");
        }
    };
    {
        Handle g = openGroup(ctx, file, "bonds");
        const Window wb = rows(&Windows::bonds);
        const Reader p{ctx, g, "/bonds", wb};
        const auto i = p.get<std::int32_t>("i");
        const std::size_t nb = i.size();
        const auto j = p.get<std::int32_t>("j", nb);
        const auto alive = p.get<std::int32_t>("alive", nb);
        const auto fs = p.vec("fs", nb);
        const auto ms = p.vec("ms", nb);
        const auto fn = p.get<double>("fn", nb);
        const auto mn = p.get<double>("mn", nb);
        const auto knA = p.get<double>("knA", nb);
        const auto ksA = p.get<double>("ksA", nb);
        const auto knI = p.get<double>("knI", nb);
        const auto ksJ = p.get<double>("ksJ", nb);
        const auto invArea = p.get<double>("invArea", nb);
        const auto rbOverI = p.get<double>("rbOverI", nb);
        const auto rbOverJ = p.get<double>("rbOverJ", nb);
        const auto sigmaC = p.get<double>("sigmaC", nb);
        const auto cohesion = p.get<double>("cohesion", nb);
        const auto tanPhi = p.get<double>("tanPhi", nb);
        n.bonds.resize(nb);
        nBondRows = win ? std::int64_t(win->bondRows) : std::int64_t(nb);
        for (std::size_t k = 0; k < nb; ++k)
        {
            checkIndex("/bonds/i", i[k], np);
            checkIndex("/bonds/j", j[k], np);
            models::Bond& b = n.bonds[k];
            b.i = i[k]; b.j = j[k]; b.alive = alive[k]; b.pad_ = 0;
            b.fs = fs[k]; b.ms = ms[k]; b.fn = fn[k]; b.mn = mn[k];
            b.knA = knA[k]; b.ksA = ksA[k]; b.knI = knI[k]; b.ksJ = ksJ[k];
            b.invArea = invArea[k]; b.rbOverI = rbOverI[k]; b.rbOverJ = rbOverJ[k];
            b.sigmaC = sigmaC[k]; b.cohesion = cohesion[k]; b.tanPhi = tanPhi[k];
        }
    }
    if (version >= 4)
    {
        Handle g = openGroup(ctx, file, "faces");
        const Window wf = rows(&Windows::faces);
        const Reader p{ctx, g, "/faces", wf};
        const auto t1 = p.vec("t1");
        const std::size_t nf = t1.size();
        const auto radius = p.get<double>("radius", nf);
        const auto kn = p.get<double>("kn", nf);
        const auto ks = p.get<double>("ks", nf);
        const auto sigmaC = p.get<double>("sigmaC", nf);
        const auto cohesion = p.get<double>("cohesion", nf);
        const auto tanPhi = p.get<double>("tanPhi", nf);
        const auto friction = p.get<double>("friction", nf);
        const auto unbonded = p.get<std::int32_t>("unbonded", nf);
        n.faces.resize(nf);
        for (std::size_t k = 0; k < nf; ++k)
        {
            n.faces[k] = models::FlatJointFace
            {
                t1[k], radius[k], kn[k], ks[k], sigmaC[k], cohesion[k],
                tanPhi[k], friction[k], unbonded[k] != 0 ? 1 : 0, 0
            };
        }
        Handle ge = openGroup(ctx, file, "faceElements");
        const Window we = rows(&Windows::elements);
        const Reader q{ctx, ge, "/faceElements", we};
        const auto fs = q.vec("fs");
        const std::size_t ne = fs.size();
        const auto gap = q.get<double>("gap", ne);
        const auto fn = q.get<double>("fn", ne);
        const auto bonded = q.get<std::int32_t>("bonded", ne);
        n.elements.resize(ne);
        for (std::size_t k = 0; k < ne; ++k)
        {
            n.elements[k] = models::ElementState
            {
                fs[k], gap[k], fn[k], bonded[k] != 0 ? 1 : 0, 0
            };
        }
    }
    {
        Handle g = openGroup(ctx, file, "pairs");
        const Window wq = rows(&Windows::pairs);
        const Reader p{ctx, g, "/pairs", wq};
        const auto i = p.get<std::int32_t>("i");
        const std::size_t nc = i.size();
        const auto j = p.get<std::int32_t>("j", nc);
        const auto bond = p.get<std::int32_t>("bond", nc);
        const auto fs = p.vec("fs", nc);
        const auto mr = p.vec("mr", nc);
        n.pairs.resize(nc);
        for (std::size_t k = 0; k < nc; ++k)
        {
            checkIndex("/pairs/i", i[k], np);
            checkIndex("/pairs/j", j[k], np);
            if (bond[k] >= 0)
            {
                checkIndex("/pairs/bond", bond[k], nBondRows);
            }
            n.pairs[k] = Pair{i[k], j[k], bond[k], 0, fs[k]};
        }
        if (n.contact.rollingFriction > 0)
        {
            n.rolling.assign(mr.begin(), mr.end());
        }
    }
    {
        Handle g = openGroup(ctx, file, "walls");
        const Reader p{ctx, g, "/walls"};
        const auto point = p.vec("point");
        const std::size_t nw = point.size();
        const auto normal = p.vec("normal", nw);
        const auto motion = p.get<std::int32_t>("motion", nw);
        const auto velocity = p.vec("velocity", nw);
        const auto friction = p.get<double>("friction", nw);
        const auto targetStress = p.get<double>("targetStress", nw);
        const auto gain = p.get<double>("gain", nw);
        const auto maxSpeed = p.get<double>("maxSpeed", nw);
        const auto area = p.get<double>("area", nw);
        const auto a0 = p.get<std::int32_t>("spanA0", nw);
        const auto a1 = p.get<std::int32_t>("spanA1", nw);
        const auto b0 = p.get<std::int32_t>("spanB0", nw);
        const auto b1 = p.get<std::int32_t>("spanB1", nw);
        const auto force = p.vec("force", nw);
        const auto normalForce = p.get<double>("normalForce", nw);
        const auto stiffness = p.get<double>("stiffness", nw);
        const auto stress = p.get<double>("stress", nw);
        n.rebuildWallPoints = p.vec("point0");
        n.walls.resize(nw);
        for (std::size_t k = 0; k < nw; ++k)
        {
            Wall& W = n.walls[k];
            W.point = point[k]; W.normal = normal[k];
            if (motion[k] < 0 || motion[k] > 2)
            {
                ctx.fail("/walls/motion", "unknown motion " + std::to_string(motion[k]));
            }
            W.motion = Wall::Motion(motion[k]);
            W.velocity = velocity[k]; W.friction = friction[k];
            W.targetStress = targetStress[k]; W.gain = gain[k];
            W.maxSpeed = maxSpeed[k]; W.area = area[k];
            W.spanA[0] = a0[k]; W.spanA[1] = a1[k];
            W.spanB[0] = b0[k]; W.spanB[1] = b1[k];
            for (const int s : {a0[k], a1[k], b0[k], b1[k]})
            {
                if (s >= std::int32_t(nw))
                {
                    ctx.fail("/walls/span", "wall index out of range");
                }
            }
            W.force = force[k]; W.normalForce = normalForce[k];
            W.stiffness = stiffness[k]; W.stress = stress[k];
        }
    }
    {
        Handle g = openGroup(ctx, file, "wallPairs");
        const Window ww = rows(&Windows::wallPairs);
        const Reader p{ctx, g, "/wallPairs", ww};
        const auto pi = p.get<std::int32_t>("particle");
        const std::size_t nc = pi.size();
        const auto wi = p.get<std::int32_t>("wall", nc);
        const auto fs = p.vec("fs", nc);
        n.wallPairs.resize(nc);
        for (std::size_t k = 0; k < nc; ++k)
        {
            checkIndex("/wallPairs/particle", pi[k], np);
            checkIndex("/wallPairs/wall", wi[k], std::int64_t(n.walls.size()));
            n.wallPairs[k] = WallPair{pi[k], wi[k], fs[k]};
        }
    }
    {
        Handle g = openGroup(ctx, file, "symmetryPlanes");
        const Reader p{ctx, g, "/symmetryPlanes"};
        const auto point = p.vec("point");
        const auto normal = p.vec("normal", point.size());
        n.symmetryPlanes.resize(point.size());
        for (std::size_t k = 0; k < point.size(); ++k)
        {
            n.symmetryPlanes[k] = SymmetryPlane{point[k], normal[k]};
        }
    }
    {
        Handle g = openGroup(ctx, file, "breaks");
        const Reader p{ctx, g, "/breaks"};
        const auto t = p.get<double>("time");
        const std::size_t ne = t.size();
        const auto centre = p.vec("centre", ne);
        const auto normal = p.vec("normal", ne);
        const auto mode = p.get<std::uint8_t>("mode", ne);
        const auto idA = p.get<std::int64_t>("idA", ne);
        const auto idB = p.get<std::int64_t>("idB", ne);
        const auto pressure = p.get<double>("pressure", ne);
        const auto element = version >= 4
          ? p.get<std::int32_t>("element", ne) : std::vector<std::int32_t>(ne, -1);
        const auto last = version >= 4
          ? p.get<std::int32_t>("last", ne) : std::vector<std::int32_t>(ne, 1);
        n.breaks.resize(ne);
        for (std::size_t k = 0; k < ne; ++k)
        {
            n.breaks[k] = BreakEvent
            {
                t[k], centre[k], normal[k], models::BreakMode(mode[k]),
                idA[k], idB[k], pressure[k], element[k], last[k]
            };
        }
    }

    return n;
}


//- The state file at ctx.file opened for reading, its layout version
//  and decomposedRanks checked
Handle openState(const Context& ctx, int& version, int& ranks)
{
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    const std::string& path = ctx.file;
    if (::access(path.c_str(), R_OK) != 0)
    {
        ctx.fail(path, "no such file (or not readable)");
    }
    if (H5Fis_hdf5(path.c_str()) <= 0)
    {
        ctx.fail(path, "not an HDF5 file (corrupt or truncated)");
    }
    hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (id < 0)
    {
        ctx.fail(path, "cannot open (corrupt or truncated HDF5 file)");
    }
    try
    {
        const Reader root{ctx, id, ""};
        if (root.attr<std::int32_t>("format") != 0x44454d53)
        {
            ctx.fail("@format", "not a bpmFoam DEM state");
        }
        version = root.attr<std::int32_t>("version");
        if (version < oldestStateFileVersion || version > stateFileVersion)
        {
            ctx.fail("@version", "layout version " + std::to_string(version)
              + ", this build reads " + std::to_string(oldestStateFileVersion)
              + " to " + std::to_string(stateFileVersion));
        }
        // Written by the ranks of a decomposed world together: each
        // rank's rows in turn
        ranks = version >= 5 ? root.attr<std::int32_t>("decomposedRanks") : 0;
        if (ranks < 0)
        {
            ctx.fail("@decomposedRanks", "must be 0 or more, found " + std::to_string(ranks));
        }
    }
    catch (...)
    {
        H5Fclose(id);
        throw;
    }
    return Handle(id, H5Fclose);
}


//- Collective: a rank's read error (error; empty: none) stops every rank,
//  each with its own message or the word that another rank failed
void throwOnAnyRank
(
    Communicator& comm, const std::string& error, const std::string& path
)
{
    if (comm.any(!error.empty()))
    {
        throw StateFileError
        (
            error.empty()
          ? "DEM state file " + path + ": another rank could not read its part"
          : error
        );
    }
}


//- Flat-joint elements per bond row of the file (0: parallel bonds)
std::uint64_t elementsPerBond(const Context& ctx, hid_t file, int version)
{
    if (version < 4)
    {
        return 0;
    }
    Handle g = openGroup(ctx, file, "parameters");
    const Reader q{ctx, g, "/parameters"};
    if (q.attr<std::int32_t>("bondModel") != int(BondParameters::Model::flatJoint))
    {
        return 0;
    }
    return std::uint64_t
    (
        q.attr<std::int32_t>("flatJointRadialElements")
       *q.attr<std::int32_t>("flatJointAngularElements")
    );
}

} // namespace


void readState(World& w, const std::string& path)
{
    const Context ctx{path};
    int version = 0, ranks = 0;
    const Handle file = openState(ctx, version, ranks);

    // Read everything into a state first: a failure leaves w unchanged
    WorldState n = readTables(ctx, file, version, nullptr);

    try
    {
        if (ranks > 0)
        {
            // As a serial World keeps it (and as gatherState gives it)
            n = World::inIdOrder(std::move(n));
        }
        w.restore(std::move(n));
    }
    catch (const std::invalid_argument& e)
    {
        ctx.fail("/", e.what());
    }
}

bool readStatePart
(
    World& w,
    const std::string& path,
    std::shared_ptr<Communicator> comm,
    const Decomposition& d
)
{
    if (!comm)
    {
        throw std::invalid_argument("dem::io::readStatePart: no communicator");
    }
    const Context ctx{path};
    const int me = comm->rank();
    // Every rank reads the same layout and so gives the same answer; any
    // rank's error is every rank's
    std::string error;
    bool same = false;
    WorldStatePart part;
    try
    {
        int version = 0, ranks = 0;
        const Handle file = openState(ctx, version, ranks);
        if
        (
            version >= 6 && ranks == comm->size()
         && H5Lexists(file, "decomposition", H5P_DEFAULT) > 0
        )
        {
            Handle g = openGroup(ctx, file, "decomposition");
            const Reader p{ctx, g, "/decomposition"};
            const auto cells = p.get<std::int32_t>("cells", 3);
            Decomposition f;
            f.cells = {cells[0], cells[1], cells[2]};
            f.lo = p.vec("lo", 1)[0];
            f.hi = p.vec("hi", 1)[0];
            f.cuts[0] = p.get<double>("cutsX");
            f.cuts[1] = p.get<double>("cutsY");
            f.cuts[2] = p.get<double>("cutsZ");
            const auto sameVec = [](const Vec3& a, const Vec3& b)
            {
                return a.x == b.x && a.y == b.y && a.z == b.z;
            };
            same = f.cells == d.cells && sameVec(f.lo, d.lo)
                && sameVec(f.hi, d.hi) && f.cuts == d.cuts;
            if (same)
            {
                const auto nr = std::size_t(ranks);
                part.decomposition = f;
                part.shell = p.d("shell");
                part.rankParticles = p.get<std::uint64_t>("particles", nr);
                part.rankPairs = p.get<std::uint64_t>("pairs", nr);
                part.rankBonds = p.get<std::uint64_t>("bonds", nr);
                part.rankWallPairs = p.get<std::uint64_t>("wallPairs", nr);
                part.rankDensityScaled = p.get<std::uint64_t>("densityScaled", nr);
                part.rankMaxDisplacement2 = p.get<double>("maxDisplacement2", nr);
                for (int r = 0; r < ranks; ++r)
                {
                    const auto k = std::size_t(r);
                    if (r < me)
                    {
                        part.firstParticle += part.rankParticles[k];
                        part.firstPair += part.rankPairs[k];
                        part.firstBond += part.rankBonds[k];
                        part.firstWallPair += part.rankWallPairs[k];
                    }
                    part.rowsParticles += part.rankParticles[k];
                    part.rowsPairs += part.rankPairs[k];
                    part.rowsBonds += part.rankBonds[k];
                    part.rowsWallPairs += part.rankWallPairs[k];
                }
                const std::uint64_t ne = elementsPerBond(ctx, file, version);
                const auto k = std::size_t(me);
                Windows win;
                win.particles = Window{part.firstParticle, part.rankParticles[k]};
                win.pairs = Window{part.firstPair, part.rankPairs[k]};
                win.bonds = Window{part.firstBond, part.rankBonds[k]};
                win.faces = ne ? win.bonds : Window{0, 0};
                win.elements = Window{part.firstBond*ne, part.rankBonds[k]*ne};
                win.wallPairs = Window{part.firstWallPair, part.rankWallPairs[k]};
                win.particleRows = part.rowsParticles;
                win.bondRows = part.rowsBonds;
                part.state = readTables(ctx, file, version, &win);
            }
        }
    }
    catch (const StateFileError& e)
    {
        error = e.what();
    }
    throwOnAnyRank(*comm, error, path);
    if (comm->any(!same))
    {
        return false;
    }
    try
    {
        w.restorePart(std::move(comm), std::move(part));
    }
    catch (const std::invalid_argument& e)
    {
        ctx.fail("/", e.what());
    }
    return true;
}

bool readStateDecomposed
(
    World& w,
    const std::string& path,
    std::shared_ptr<Communicator> comm,
    const Decomposition& d,
    double extraShell
)
{
    if (!comm)
    {
        throw std::invalid_argument("dem::io::readStateDecomposed: no communicator");
    }
    if (readStatePart(w, path, comm, d))
    {
        return true;
    }
    const Context ctx{path};
    const int me = comm->rank();
    std::string error;
    std::unique_ptr<World> made;
    double shell = 0.0;
    try
    {
        int version = 0, ranks = 0;
        const Handle file = openState(ctx, version, ranks);
        constexpr std::uint64_t chunk = Reader::chunkRows;

        // 1. This rank's own particles (the box holding each centre, as
        //    World::decompose assigns them; bit 2 of needed) and the
        //    radius range
        Handle gp = openGroup(ctx, file, "particles");
        const std::uint64_t nRows = Reader{ctx, gp, "/particles"}.rows("id");
        std::vector<std::uint8_t> needed(nRows, 0);
        double rMin = std::numeric_limits<double>::max(), rMax = 0.0;
        for (std::uint64_t c = 0; c < nRows; c += chunk)
        {
            const std::uint64_t n = std::min(chunk, nRows - c);
            const Reader p{ctx, gp, "/particles", {c, n}};
            const std::vector<Vec3> x = p.vec("x");
            const std::vector<double> r = p.get<double>("radius");
            for (std::uint64_t k = 0; k < n; ++k)
            {
                needed[c + k] = d.owner(x[k]) == me ? 2 : 0;
                rMin = std::min(rMin, r[k]);
                rMax = std::max(rMax, r[k]);
            }
        }
        if (nRows == 0)
        {
            rMin = rMax = 1.0;      // as World::defaultGhostShell
        }
        const auto own = [&](std::int64_t row, const std::string& where)
        {
            if (row < 0 || std::uint64_t(row) >= nRows)
            {
                ctx.fail(where, "index " + std::to_string(row) + " out of range");
            }
            return (needed[std::size_t(row)] & 2) != 0;
        };

        // 2. The rows of the lists that touch an own particle, and the
        //    particles at their other ends (bit 1)
        const auto touching = [&]
        (
            const char* group, const char* a, const char* b,
            std::vector<std::uint64_t>& rows
        )
        {
            Handle g = openGroup(ctx, file, group);
            const std::string where = std::string("/") + group;
            const std::string whereA = where + "/" + a;
            const std::string whereB = b ? where + "/" + b : std::string();
            const std::uint64_t n = Reader{ctx, g, where}.rows(a);
            for (std::uint64_t c = 0; c < n; c += chunk)
            {
                const std::uint64_t m = std::min(chunk, n - c);
                const Reader p{ctx, g, where, {c, m}};
                const std::vector<std::int32_t> i = p.get<std::int32_t>(a);
                const std::vector<std::int32_t> j =
                    b ? p.get<std::int32_t>(b, m) : std::vector<std::int32_t>();
                for (std::uint64_t k = 0; k < m; ++k)
                {
                    const bool ownI = own(i[k], whereA);
                    const bool ownJ = b && own(j[k], whereB);
                    if (ownI || ownJ)
                    {
                        rows.push_back(c + k);
                        needed[std::size_t(i[k])] |= 1;
                        if (b)
                        {
                            needed[std::size_t(j[k])] |= 1;
                        }
                    }
                }
            }
            return n;
        };
        std::vector<std::uint64_t> pairRows, bondRows, wallPairRows;
        touching("pairs", "i", "j", pairRows);
        const std::uint64_t nBondRows = touching("bonds", "i", "j", bondRows);
        touching("wallPairs", "particle", nullptr, wallPairRows);

        // 3. Those rows of every table
        std::vector<std::uint64_t> particleRows;
        for (std::uint64_t k = 0; k < nRows; ++k)
        {
            if (needed[std::size_t(k)])
            {
                particleRows.push_back(k);
            }
        }
        std::vector<std::uint8_t>().swap(needed);
        const std::uint64_t ne = elementsPerBond(ctx, file, version);
        std::vector<std::uint64_t> elementRows;
        elementRows.reserve(bondRows.size()*ne);
        for (const std::uint64_t b : bondRows)
        {
            for (std::uint64_t e = 0; e < ne; ++e)
            {
                elementRows.push_back(b*ne + e);
            }
        }
        const std::vector<std::uint64_t> none;
        Windows win;
        win.particles.rows = &particleRows;
        win.pairs.rows = &pairRows;
        win.bonds.rows = &bondRows;
        win.faces.rows = ne ? &bondRows : &none;
        win.elements.rows = &elementRows;
        win.wallPairs.rows = &wallPairRows;
        win.particleRows = nRows;
        win.bondRows = nBondRows;
        WorldState s = readTables(ctx, file, version, &win);

        // 4. Indices into the rows read (in file order, so every list keeps
        //    its order, as the whole world's would)
        const auto index = [&](const std::vector<std::uint64_t>& rows, std::int64_t row, const char* what)
        {
            const auto it = std::lower_bound(rows.begin(), rows.end(), std::uint64_t(row));
            if (it == rows.end() || *it != std::uint64_t(row))
            {
                ctx.fail(what, "row " + std::to_string(row) + " not read");
            }
            return std::int32_t(it - rows.begin());
        };
        for (Pair& c : s.pairs)
        {
            c.i = index(particleRows, c.i, "/pairs/i");
            c.j = index(particleRows, c.j, "/pairs/j");
            if (c.bond >= 0)
            {
                c.bond = index(bondRows, c.bond, "/pairs/bond");
            }
        }
        std::size_t nIntact = 0;
        for (models::Bond& b : s.bonds)
        {
            b.i = index(particleRows, b.i, "/bonds/i");
            b.j = index(particleRows, b.j, "/bonds/j");
            nIntact += b.alive ? 1 : 0;
        }
        for (WallPair& c : s.wallPairs)
        {
            c.p = index(particleRows, c.p, "/wallPairs/particle");
        }
        s.counters.nBonds = nIntact;
        shell = World::defaultGhostShell(rMin, rMax, s.integration, s.bond) + extraShell;
        try
        {
            if (ranks > 0)
            {
                s = World::inIdOrder(std::move(s));
            }
            made = std::make_unique<World>(s.contact, s.bond, s.integration);
            made->restore(std::move(s));
        }
        catch (const std::invalid_argument& e)
        {
            ctx.fail("/", e.what());
        }
    }
    catch (const StateFileError& e)
    {
        error = e.what();
    }
    throwOnAnyRank(*comm, error, path);
    made->decompose(std::move(comm), d, shell);
    w = std::move(*made);
    return false;
}

Decomposition fileDecomposition
(
    const std::string& path,
    const std::array<int, 3>& cells,
    bool balanced
)
{
    const Context ctx{path};
    int version = 0, ranks = 0;
    const Handle file = openState(ctx, version, ranks);
    Handle gp = openGroup(ctx, file, "particles");
    const std::uint64_t n = Reader{ctx, gp, "/particles"}.rows("id");
    constexpr std::uint64_t chunk = Reader::chunkRows;
    // As World::decompose(comm, cells, shell, balanced) on the whole state:
    // the centres' box widened by the largest radius, and the planes at
    // the centres' quantiles (Decomposition::balancedCuts), one axis at a
    // time
    Decomposition d;
    d.cells = cells;
    const bool cut = balanced && cells[0] > 0 && cells[1] > 0 && cells[2] > 0;
    std::array<std::vector<double>, 3> along;
    double rMax = 0.0;
    for (int a = 0; a < (cut ? 3 : 1); ++a)
    {
        std::vector<double> xa;
        if (cut)
        {
            xa.reserve(std::size_t(n));
        }
        for (std::uint64_t c = 0; c < n; c += chunk)
        {
            const std::uint64_t m = std::min(chunk, n - c);
            const Reader p{ctx, gp, "/particles", {c, m}};
            const std::vector<Vec3> x = p.vec("x");
            if (a == 0)
            {
                const std::vector<double> r = p.get<double>("radius");
                for (std::uint64_t k = 0; k < m; ++k)
                {
                    if (c == 0 && k == 0)
                    {
                        d.lo = d.hi = x[0];
                        rMax = r[0];
                    }
                    d.lo = Vec3{std::min(d.lo.x, x[k].x), std::min(d.lo.y, x[k].y), std::min(d.lo.z, x[k].z)};
                    d.hi = Vec3{std::max(d.hi.x, x[k].x), std::max(d.hi.y, x[k].y), std::max(d.hi.z, x[k].z)};
                    rMax = std::max(rMax, r[k]);
                }
            }
            if (cut)
            {
                for (const Vec3& y : x)
                {
                    xa.push_back(y[a]);
                }
            }
        }
        if (cut)
        {
            d.cuts[std::size_t(a)] = Decomposition::balancedCuts(std::move(xa), cells[a]);
        }
    }
    if (n)
    {
        d.lo -= Vec3{rMax, rMax, rMax};
        d.hi += Vec3{rMax, rMax, rMax};
    }
    return d;
}

} // namespace io
} // namespace dem
