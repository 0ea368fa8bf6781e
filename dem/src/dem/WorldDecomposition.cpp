// World's domain decomposition (World.hpp, decompose): migration, ghosts,
// and the exchanges of a step. Serial Worlds never come here.
//
// Ownership: a particle belongs to the rank whose box holds it at the last
// neighbour rebuild; a pair or bond (and its history) to the rank that owns
// its lower-id particle. That rank alone evaluates it, on its own particle
// and on the other's ghost, and the ghost's share of force and moment goes
// back to its owner (addGhostForces). So each interaction is computed once,
// as in a serial run, and a bond breaks on one rank only, at the step the
// serial run breaks it (up to the order in which the forces on a particle
// are summed).
#include "dem/World.hpp"
#include "dem/Permute.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <unordered_map>

namespace dem
{

namespace
{

//- Adds the seconds of its life to a counter
class Stopwatch
{
public:
    explicit Stopwatch(double& seconds)
    :
        seconds_(seconds), t0_(std::chrono::steady_clock::now())
    {}
    ~Stopwatch()
    {
        seconds_ += std::chrono::duration<double>
        (
            std::chrono::steady_clock::now() - t0_
        ).count();
    }

private:
    double& seconds_;
    std::chrono::steady_clock::time_point t0_;
};

template<class T>
using ValueType = typename std::decay_t<T>::value_type;

//- A per-particle array of the copies' reductions has one value for each
//  own particle and ghost
void checkCopies(std::size_t n, std::size_t nParticles)
{
    if (n != nParticles)
    {
        throw std::invalid_argument
        (
            "dem::World: " + std::to_string(n) + " values for the copies of "
          + std::to_string(nParticles) + " particles (own and ghosts)"
        );
    }
}

//- Append particle i's values of every per-particle array
void packParticle(ByteWriter& w, const Particles& p, std::size_t i)
{
    p.forEachArray([&](const char*, const auto& a) { w.put(a[i]); });
}

void unpackParticle(ByteReader& r, Particles& p)
{
    p.forEachArray
    (
        [&](const char*, auto& a) { a.push_back(r.template get<ValueType<decltype(a)>>()); }
    );
}

//- The owners' values of arrays... copied to their ghosts: sent[s] lists
//  the own particles that are ghosts on rank s, ghosts from rank r are
//  [begin[r], begin[r + 1])
template<class... T>
void forwardToGhosts
(
    Communicator& comm,
    const std::vector<std::vector<std::int32_t>>& sent,
    const std::vector<std::size_t>& begin,
    std::vector<std::vector<char>>& send,
    std::vector<std::vector<char>>& recv,
    std::vector<T>&... arrays
)
{
    const std::size_t nRanks = sent.size();
    constexpr std::size_t bytes = (sizeof(T) + ...);
    for (std::size_t s = 0; s < nRanks; ++s)
    {
        send[s].clear();
        ByteWriter w(send[s]);
        for (const std::int32_t i : sent[s])
        {
            (w.put(arrays[i]), ...);
        }
        recv[s].resize((begin[s + 1] - begin[s])*bytes);
    }
    comm.exchangeKnown(send, recv);
    for (std::size_t r = 0; r < nRanks; ++r)
    {
        ByteReader rd(recv[r]);
        for (std::size_t i = begin[r]; i < begin[r + 1]; ++i)
        {
            ((arrays[i] = rd.template get<T>()), ...);
        }
    }
}

//- The ghosts' values of arrays... combined into their owners' by op(own,
//  ghost) (the reverse of forwardToGhosts)
template<class Op, class... T>
void combineToOwners
(
    Op op,
    Communicator& comm,
    const std::vector<std::vector<std::int32_t>>& sent,
    const std::vector<std::size_t>& begin,
    std::vector<std::vector<char>>& send,
    std::vector<std::vector<char>>& recv,
    std::vector<T>&... arrays
)
{
    const std::size_t nRanks = sent.size();
    constexpr std::size_t bytes = (sizeof(T) + ...);
    for (std::size_t r = 0; r < nRanks; ++r)
    {
        send[r].clear();
        ByteWriter w(send[r]);
        for (std::size_t i = begin[r]; i < begin[r + 1]; ++i)
        {
            (w.put(arrays[i]), ...);
        }
        recv[r].resize(sent[r].size()*bytes);
    }
    comm.exchangeKnown(send, recv);
    for (std::size_t s = 0; s < nRanks; ++s)
    {
        ByteReader rd(recv[s]);
        for (const std::int32_t i : sent[s])
        {
            (op(arrays[i], rd.template get<T>()), ...);
        }
    }
}

//- The ghosts' values of arrays... added to their owners'
template<class... T>
void addToOwners
(
    Communicator& comm,
    const std::vector<std::vector<std::int32_t>>& sent,
    const std::vector<std::size_t>& begin,
    std::vector<std::vector<char>>& send,
    std::vector<std::vector<char>>& recv,
    std::vector<T>&... arrays
)
{
    combineToOwners
    (
        [](auto& a, const auto& b) { a += b; }, comm, sent, begin, send, recv,
        arrays...
    );
}

//- Pairs, bonds and wall contacts keyed by particle ids: how rows travel
//  between ranks (migration, gatherState). put*: one row into a message;
//  get*: one row out of it, appended here.
struct IdRows
{
    struct PairRow { std::int64_t a, b; Vec3 fs, rolling; };
    struct BondRow { std::int64_t a, b; };
    struct WallRow { std::int64_t p; std::int32_t wall; Vec3 fs; };

    std::size_t ne = 0;     //!< flat-joint elements per bond (0: none)
    std::vector<PairRow> pairs;
    std::vector<BondRow> bondIds;
    std::vector<models::Bond> bonds;
    std::vector<models::FlatJointFace> faces;
    std::vector<models::ElementState> elements;
    std::vector<WallRow> walls;

    static void putPair
    (
        ByteWriter& w, std::int64_t a, std::int64_t b, const Vec3& fs,
        const Vec3& rolling
    )
    {
        w.put(PairRow{a, b, fs, rolling});
    }
    //- faces: the store's (empty with parallel bonds), row r
    static void putBond
    (
        ByteWriter& w, std::int64_t a, std::int64_t b, const BondStore& store,
        std::size_t r
    )
    {
        w.put(BondRow{a, b});
        w.put(store.rows()[r]);
        const std::size_t ne = std::size_t(store.nElements());
        if (ne)
        {
            w.put(store.faces()[r]);
            for (std::size_t k = 0; k < ne; ++k)
            {
                w.put(store.elements()[r*ne + k]);
            }
        }
    }
    static void putWall(ByteWriter& w, std::int64_t p, const WallPair& c)
    {
        w.put(WallRow{p, c.wall, c.fs});
    }

    void getPair(ByteReader& rd) { pairs.push_back(rd.get<PairRow>()); }
    void getBond(ByteReader& rd)
    {
        bondIds.push_back(rd.get<BondRow>());
        bonds.push_back(rd.get<models::Bond>());
        if (ne)
        {
            faces.push_back(rd.get<models::FlatJointFace>());
            for (std::size_t k = 0; k < ne; ++k)
            {
                elements.push_back(rd.get<models::ElementState>());
            }
        }
    }
    void getWall(ByteReader& rd) { walls.push_back(rd.get<WallRow>()); }
};

//- The rows of one message: what migrates with a particle
struct Outgoing
{
    std::vector<char> particles, pairs, bonds, wallPairs;
    std::uint64_t nParticles = 0, nPairs = 0, nBonds = 0, nWallPairs = 0;
};

} // namespace


bool World::anyRank(bool flag) const
{
    if (!comm_)
    {
        return flag;
    }
    const Stopwatch clock(stats_.communicationSeconds);
    return comm_->any(flag);
}


void World::decompose
(
    std::shared_ptr<Communicator> comm,
    const std::array<int, 3>& cells,
    double shell,
    bool balanced
)
{
    // The particles' bounding box, widened by the largest radius (so that
    // a flat layer has a width)
    const Decomposition d = Decomposition::around(p_.x, p_.radius, cells, balanced);
    decompose(std::move(comm), d, shell);
}


void World::decompose
(
    std::shared_ptr<Communicator> comm,
    const Decomposition& d,
    double shell
)
{
    if (!comm)
    {
        throw std::invalid_argument("dem::World::decompose: no communicator");
    }
    if (comm_)
    {
        throw std::logic_error("dem::World::decompose: already decomposed");
    }
    if (!(shell > 0))
    {
        shell = defaultGhostShell();
    }
    startDecomposition(std::move(comm), d, shell);
    // Every rank holds the whole world's break log: shared from here on
    breaksShared_ = breaks_.size();
    bonds_.compact();
    redistribute(true);
    valid_ = false;
}


void World::decomposeParts
(
    std::shared_ptr<Communicator> comm,
    const Decomposition& d,
    double shell,
    const std::vector<std::int64_t>& ids
)
{
    if (!comm)
    {
        throw std::invalid_argument("dem::World::decomposeParts: no communicator");
    }
    if (comm_)
    {
        throw std::logic_error("dem::World::decomposeParts: already decomposed");
    }
    // The parts together: ids 0..N-1, each once (their count, sum and
    // largest say so unless two errors cancel), and nothing that would
    // name a particle by another rank's index
    const std::size_t n = p_.size();
    std::uint64_t sums[3] = {n, 0, 0};
    double largest[3] =
    {
        -1.0,
        -std::numeric_limits<double>::infinity(),
        -std::numeric_limits<double>::infinity()
    };
    bool bad = ids.size() != n || !bonds_.rows().empty()
            || !pairs_.rows().empty() || !breaks_.empty();
    for (std::size_t i = 0; !bad && i < n; ++i)
    {
        bad = ids[i] < 0;
        sums[1] += std::uint64_t(ids[i]);
        largest[0] = std::max(largest[0], double(ids[i]));
        largest[1] = std::max(largest[1], -p_.radius[i]);
        largest[2] = std::max(largest[2], p_.radius[i]);
    }
    sums[2] = bad ? 1 : 0;
    comm->sum(sums, 3);
    comm->max(largest, 3);
    const std::uint64_t total = sums[0];
    const std::uint64_t idSum = total % 2 == 0
        ? (total/2)*(total - 1) : total*((total - 1)/2);
    if (sums[2] || sums[1] != idSum || largest[0] + 1 != double(total))
    {
        throw std::invalid_argument
        (
            "dem::World::decomposeParts: the ranks' particles are not one"
            " world's parts (ids " + std::string(sums[2] ? "missing, negative"
            " or with bonds, pairs or breaks beside them" : "not 0..N-1 each"
            " once") + ", " + std::to_string(total) + " particles)"
        );
    }
    if (!(shell > 0))
    {
        shell = defaultGhostShell(-largest[1], largest[2], integration_, bond_);
    }
    startDecomposition(std::move(comm), d, shell);
    p_.id = ids;
    breaksShared_ = 0;
    sorted_ = false;
    redistribute(false);
    valid_ = false;
}


void World::startDecomposition
(
    std::shared_ptr<Communicator> comm,
    const Decomposition& d,
    double shell
)
{
    const std::array<int, 3>& cells = d.cells;
    if
    (
        cells[0] < 1 || cells[1] < 1 || cells[2] < 1
     || cells[0]*cells[1]*cells[2] != comm->size()
    )
    {
        throw std::invalid_argument
        (
            "dem::World::decompose: " + std::to_string(cells[0]) + " x "
          + std::to_string(cells[1]) + " x " + std::to_string(cells[2])
          + " subdomains for " + std::to_string(comm->size()) + " ranks"
        );
    }
    if (!(d.hi.x > d.lo.x) || !(d.hi.y > d.lo.y) || !(d.hi.z > d.lo.z))
    {
        throw std::invalid_argument("dem::World::decompose: an empty box");
    }
    for (int a = 0; a < 3; ++a)
    {
        const std::vector<double>& c = d.cuts[std::size_t(a)];
        bool ok = c.empty() || int(c.size()) == cells[a] - 1;
        for (std::size_t k = 0; ok && k < c.size(); ++k)
        {
            ok = c[k] > (k ? c[k - 1] : d.lo[a])
              && c[k] < d.hi[a];
        }
        if (!ok)
        {
            throw std::invalid_argument
            (
                "dem::World::decompose: the planes along axis "
              + std::to_string(a) + " are not " + std::to_string(cells[a] - 1)
              + " increasing positions inside the box"
            );
        }
    }
    const std::size_t n = p_.size();
    if (d.thinnest() < shell)
    {
        throw std::invalid_argument
        (
            "dem::World::decompose: a subdomain is " + std::to_string(d.thinnest())
          + " m thin, thinner than the ghost shell " + std::to_string(shell)
          + " m (2 rMax + skin + gapTolerance): use fewer subdomains along"
            " that axis"
        );
    }
    comm_ = std::move(comm);
    decomposition_ = d;
    shell_ = shell;
    nOwned_ = n;
    sendBuffers_.assign(std::size_t(comm_->size()), {});
    recvBuffers_.assign(std::size_t(comm_->size()), {});
}


double World::defaultGhostShell() const
{
    double rMin = 1.0, rMax = 1.0;
    if (!p_.radius.empty())
    {
        rMin = *std::min_element(p_.radius.begin(), p_.radius.end());
        rMax = *std::max_element(p_.radius.begin(), p_.radius.end());
    }
    return defaultGhostShell(rMin, rMax, integration_, bond_);
}


double World::defaultGhostShell
(
    double rMin, double rMax, const IntegrationParameters& integration,
    const BondParameters& bond
)
{
    const double skin = integration.skin > 0 ? integration.skin : 0.5*rMin;
    return 2.0*rMax + skin + std::max(0.0, bond.gapTolerance);
}


void World::redistribute(bool replicated)
{
    const int nRanks = comm_->size(), me = comm_->rank();
    const std::size_t nOld = p_.size();
    const std::size_t nOwnedOld = replicated ? nOld : nOwned_;
    const std::vector<std::int64_t> oldId = p_.id;
    const bool rolling = !pairs_.rolling().empty();
    const std::size_t ne = std::size_t(bonds_.nElements());

    // ---- 1. where each own particle goes -----------------------------------
    std::vector<int> dest(nOwnedOld);
    for (std::size_t i = 0; i < nOwnedOld; ++i)
    {
        dest[i] = decomposition_.owner(p_.x[i]);
    }
    // From a replicated world, every rank has every particle: keep one's own
    const auto stays = [&](std::size_t i) { return i < nOwnedOld && dest[i] == me; };
    // The row (a, b) of old indices is this rank's and moves with its
    // lower-id particle when that one leaves
    const auto rowOwner = [&](std::int32_t a, std::int32_t b)
    {
        return oldId[a] < oldId[b] ? a : b;
    };

    // ---- 2. migration: particles with the rows they own --------------------
    std::vector<Outgoing> out(static_cast<std::size_t>(nRanks));
    if (!replicated)
    {
        for (std::size_t i = 0; i < nOwnedOld; ++i)
        {
            if (dest[i] != me)
            {
                Outgoing& o = out[std::size_t(dest[i])];
                ByteWriter w(o.particles);
                packParticle(w, p_, i);
                ++o.nParticles;
            }
        }
        const std::vector<Pair>& pr = pairs_.rows();
        for (std::size_t q = 0; q < pr.size(); ++q)
        {
            const std::size_t a = std::size_t(rowOwner(pr[q].i, pr[q].j));
            if (a < nOwnedOld && dest[a] != me)
            {
                Outgoing& o = out[std::size_t(dest[a])];
                ByteWriter w(o.pairs);
                IdRows::putPair
                (
                    w, oldId[pr[q].i], oldId[pr[q].j], pr[q].fs,
                    rolling ? pairs_.rolling()[q] : Vec3{0, 0, 0}
                );
                ++o.nPairs;
            }
        }
        const std::vector<models::Bond>& br = bonds_.rows();
        for (std::size_t r = 0; r < br.size(); ++r)
        {
            const std::size_t a = std::size_t(rowOwner(br[r].i, br[r].j));
            if (a < nOwnedOld && dest[a] != me)
            {
                Outgoing& o = out[std::size_t(dest[a])];
                ByteWriter w(o.bonds);
                IdRows::putBond(w, oldId[br[r].i], oldId[br[r].j], bonds_, r);
                ++o.nBonds;
            }
        }
        for (const WallPair& c : wallPairs_)
        {
            const std::size_t a = std::size_t(c.p);
            if (a < nOwnedOld && dest[a] != me)
            {
                Outgoing& o = out[std::size_t(dest[a])];
                ByteWriter w(o.wallPairs);
                IdRows::putWall(w, oldId[a], c);
                ++o.nWallPairs;
            }
        }
    }
    for (int r = 0; r < nRanks; ++r)
    {
        std::vector<char>& b = sendBuffers_[std::size_t(r)];
        b.clear();
        const Outgoing& o = out[std::size_t(r)];
        ByteWriter w(b);
        w.put(o.nParticles);
        w.put(o.nPairs);
        w.put(o.nBonds);
        w.put(o.nWallPairs);
        b.insert(b.end(), o.particles.begin(), o.particles.end());
        b.insert(b.end(), o.pairs.begin(), o.pairs.end());
        b.insert(b.end(), o.bonds.begin(), o.bonds.end());
        b.insert(b.end(), o.wallPairs.begin(), o.wallPairs.end());
    }
    out.clear();
    comm_->exchange(sendBuffers_, recvBuffers_);

    // ---- 3. own particles: those that stay, then those that came -----------
    {
        std::size_t k = 0;
        std::vector<char> keep(nOld, 0);
        for (std::size_t i = 0; i < nOld; ++i)
        {
            keep[i] = stays(i);
        }
        p_.forEachArray
        (
            [&](const char*, auto& a)
            {
                std::size_t m = 0;
                for (std::size_t i = 0; i < nOld; ++i)
                {
                    if (keep[i])
                    {
                        a[m++] = a[i];
                    }
                }
                a.resize(m);
                k = m;
            }
        );
        nOwned_ = k;
    }
    IdRows arrived;
    arrived.ne = ne;
    for (int r = 0; r < nRanks; ++r)
    {
        ByteReader rd(recvBuffers_[std::size_t(r)]);
        const auto np = rd.get<std::uint64_t>();
        const auto nq = rd.get<std::uint64_t>();
        const auto nb = rd.get<std::uint64_t>();
        const auto nw = rd.get<std::uint64_t>();
        for (std::uint64_t k = 0; k < np; ++k)
        {
            unpackParticle(rd, p_);
        }
        for (std::uint64_t k = 0; k < nq; ++k)
        {
            arrived.getPair(rd);
        }
        for (std::uint64_t k = 0; k < nb; ++k)
        {
            arrived.getBond(rd);
        }
        for (std::uint64_t k = 0; k < nw; ++k)
        {
            arrived.getWall(rd);
        }
    }
    nOwned_ = p_.size();

    // ---- 4. Morton order of the own particles (as a serial re-sort) --------
    if
    (
        !sorted_
     || (integration_.sortInterval > 0 && stats_.rebuilds > 0
      && stats_.rebuilds % std::uint64_t(integration_.sortInterval) == 0)
    )
    {
        const std::vector<std::int32_t> order = mortonOrder(nOwned_);
        p_.forEachArray([&](const char*, auto& a) { permute(a, order); });
        sorted_ = true;
    }

    // ---- 5. ghosts: own particles within the shell of another's box --------
    const double shell2 = shell_*shell_;
    ghostSend_.assign(std::size_t(nRanks), {});
    for (int s = 0; s < nRanks; ++s)
    {
        std::vector<char>& b = sendBuffers_[std::size_t(s)];
        b.clear();
        if (s == me)
        {
            continue;
        }
        ByteWriter w(b);
        for (std::size_t i = 0; i < nOwned_; ++i)
        {
            if (decomposition_.distance2(s, p_.x[i]) < shell2)
            {
                ghostSend_[std::size_t(s)].push_back(std::int32_t(i));
                packParticle(w, p_, i);
            }
        }
    }
    comm_->exchange(sendBuffers_, recvBuffers_);
    ghostBegin_.assign(std::size_t(nRanks) + 1, nOwned_);
    for (int r = 0; r < nRanks; ++r)
    {
        ghostBegin_[std::size_t(r)] = p_.size();
        ByteReader rd(recvBuffers_[std::size_t(r)]);
        while (!rd.done())
        {
            unpackParticle(rd, p_);
        }
    }
    ghostBegin_[std::size_t(nRanks)] = p_.size();
    const std::size_t n = p_.size();

    // ---- 6. every list in the new indices ----------------------------------
    std::unordered_map<std::int64_t, std::int32_t> index;
    index.reserve(2*n);
    for (std::size_t i = 0; i < n; ++i)
    {
        index.emplace(p_.id[i], std::int32_t(i));
    }
    const auto indexOfId = [&](std::int64_t id)
    {
        const auto it = index.find(id);
        return it == index.end() ? -1 : it->second;
    };
    const auto ownRow = [&](std::int32_t a, std::int32_t b)
    {
        return std::size_t(p_.id[a] < p_.id[b] ? a : b) < nOwned_;
    };
    // A row of this rank's whose other particle is not here: the shell is
    // too thin for it (a bond stretched beyond it, or a particle moved far)
    const auto missing = [&](std::int64_t a, std::int64_t b)
    {
        throw std::runtime_error
        (
            "dem::World: the pair or bond of particles " + std::to_string(a)
          + " and " + std::to_string(b) + " reaches beyond the ghost shell ("
          + std::to_string(shell_) + " m) at t = " + std::to_string(time_)
          + " s: decompose with a wider shell"
        );
    };
    // The new index of each old one (-1: gone), looked up once per
    // particle rather than three times per pair and bond row
    std::vector<std::int32_t> newOfOld(nOld);
    for (std::size_t i = 0; i < nOld; ++i)
    {
        newOfOld[i] = indexOfId(oldId[i]);
    }
    // A row of old indices (a, b) stays this rank's: its lower-id particle
    // is now one of its own
    const auto mine = [&](std::int32_t a, std::int32_t b)
    {
        const std::int32_t o = newOfOld[std::size_t(rowOwner(a, b))];
        return o >= 0 && std::size_t(o) < nOwned_;
    };
    std::vector<std::int32_t> identity(n);
    std::iota(identity.begin(), identity.end(), 0);

    // The rows stay where they are: each list is moved out of its store,
    // compacted in place to the rows that stay this rank's, renumbered,
    // and the arrived rows appended (no second copy of the lists).
    // carry(kept, r, row) moves row r's companions to kept; returns the
    // rows kept.
    const auto keepMine = [&](auto& rows, auto&& carry)
    {
        std::size_t kept = 0;
        for (std::size_t r = 0; r < rows.size(); ++r)
        {
            auto c = rows[r];
            if (!mine(c.i, c.j))
            {
                continue;
            }
            const std::int32_t a = newOfOld[std::size_t(c.i)];
            const std::int32_t b = newOfOld[std::size_t(c.j)];
            if (a < 0 || b < 0)
            {
                missing(oldId[c.i], oldId[c.j]);
            }
            c.i = a;
            c.j = b;
            rows[kept] = c;
            carry(kept, r, c);
            ++kept;
        }
        rows.resize(kept);
        return kept;
    };
    // Room for the rows that arrive with a little to spare: a list does not
    // double (and fault in twice its memory) when a few rows come
    const auto room = [](std::size_t need) { return need + need/128 + 64; };
    {
        std::vector<Pair> rows = std::move(pairs_.rows());
        std::vector<Vec3> roll = std::move(pairs_.rolling());
        const std::size_t kept = keepMine
        (
            rows,
            [&](std::size_t k, std::size_t q, const Pair&)
            {
                if (rolling)
                {
                    roll[k] = roll[q];
                }
            }
        );
        const std::size_t need = kept + arrived.pairs.size();
        if (need > rows.capacity())
        {
            rows.reserve(room(need));
        }
        if (rolling)
        {
            roll.resize(kept);
            roll.reserve(rows.capacity());
        }
        for (const IdRows::PairRow& c : arrived.pairs)
        {
            const std::int32_t a = indexOfId(c.a), b = indexOfId(c.b);
            if (a < 0 || b < 0 || !ownRow(a, b))
            {
                missing(c.a, c.b);
            }
            Pair q{};
            q.i = a;
            q.j = b;
            q.bond = -1;
            q.fs = c.fs;
            rows.push_back(q);
            if (rolling)
            {
                roll.push_back(c.rolling);
            }
        }
        pairs_.assign(std::move(rows), std::move(roll));
        pairs_.renumber(identity);
    }
    {
        std::vector<models::Bond> rows = std::move(bonds_.rows());
        std::vector<models::FlatJointFace> faces = std::move(bonds_.faces());
        std::vector<models::ElementState> elements =
            std::move(bonds_.elements());
        std::size_t nIntact = 0;
        const std::size_t kept = keepMine
        (
            rows,
            [&](std::size_t k, std::size_t r, const models::Bond& c)
            {
                nIntact += c.alive ? 1 : 0;
                if (ne)
                {
                    faces[k] = faces[r];
                    std::copy
                    (
                        elements.begin() + std::ptrdiff_t(r*ne),
                        elements.begin() + std::ptrdiff_t((r + 1)*ne),
                        elements.begin() + std::ptrdiff_t(k*ne)
                    );
                }
            }
        );
        const std::size_t need = kept + arrived.bonds.size();
        if (need > rows.capacity())
        {
            rows.reserve(room(need));
        }
        if (ne)
        {
            faces.resize(kept);
            elements.resize(kept*ne);
            faces.reserve(rows.capacity());
            elements.reserve(rows.capacity()*ne);
        }
        const auto add = [&]
        (
            models::Bond b, std::int32_t a, std::int32_t c,
            const models::FlatJointFace* face,
            const models::ElementState* e
        )
        {
            b.i = a;
            b.j = c;
            nIntact += b.alive ? 1 : 0;
            rows.push_back(b);
            if (ne)
            {
                faces.push_back(*face);
                elements.insert(elements.end(), e, e + ne);
            }
        };
        for (std::size_t k = 0; k < arrived.bonds.size(); ++k)
        {
            const std::int64_t ia = arrived.bondIds[k].a, ib = arrived.bondIds[k].b;
            const std::int32_t a = indexOfId(ia), b = indexOfId(ib);
            if (a < 0 || b < 0 || !ownRow(a, b))
            {
                missing(ia, ib);
            }
            add
            (
                arrived.bonds[k], a, b,
                ne ? &arrived.faces[k] : nullptr,
                ne ? &arrived.elements[k*ne] : nullptr
            );
        }
        bonds_.assign(std::move(rows), nIntact, std::move(faces), std::move(elements));
        bonds_.renumber(identity);
    }
    {
        std::vector<WallPair> wp;
        for (const WallPair& c : wallPairs_)
        {
            const std::int32_t a = newOfOld[std::size_t(c.p)];
            if (a >= 0 && std::size_t(a) < nOwned_)
            {
                wp.push_back(WallPair{a, c.wall, c.fs});
            }
        }
        for (const IdRows::WallRow& c : arrived.walls)
        {
            wp.push_back(WallPair{indexOfId(c.p), c.wall, c.fs});
        }
        std::sort
        (
            wp.begin(), wp.end(),
            [](const WallPair& a, const WallPair& b)
            {
                return a.p != b.p ? a.p < b.p : a.wall < b.wall;
            }
        );
        wallPairs_.swap(wp);
    }
    x0_ = p_.x;
    if (replicated)
    {
        // The arrays had room for the whole sample: give it back (the
        // bond store keeps a little room for bonds that arrive)
        p_.forEachArray([](const char*, auto& a) { a.shrink_to_fit(); });
        x0_.shrink_to_fit();
        std::vector<std::uint64_t>().swap(keys_);
        const auto fitWithRoom = [&room](auto& a)
        {
            std::remove_reference_t<decltype(a)> b;
            b.reserve(room(a.size()));
            b.assign(a.begin(), a.end());
            a.swap(b);
        };
        fitWithRoom(bonds_.rows());
        if (ne)
        {
            fitWithRoom(bonds_.faces());
            fitWithRoom(bonds_.elements());
        }
    }
}


void World::updateGhosts()
{
    const Stopwatch clock(stats_.communicationSeconds);
    forwardToGhosts(*comm_, ghostSend_, ghostBegin_, sendBuffers_, recvBuffers_, p_.x, p_.v, p_.w);
}


void World::addGhostValues(std::vector<double>& a)
{
    const Stopwatch clock(stats_.communicationSeconds);
    addToOwners(*comm_, ghostSend_, ghostBegin_, sendBuffers_, recvBuffers_, a);
}


void World::addGhostValues(std::vector<Vec3>& a)
{
    const Stopwatch clock(stats_.communicationSeconds);
    addToOwners(*comm_, ghostSend_, ghostBegin_, sendBuffers_, recvBuffers_, a);
}


void World::addGhostForces()
{
    // Force and moment in one message
    const Stopwatch clock(stats_.communicationSeconds);
    addToOwners(*comm_, ghostSend_, ghostBegin_, sendBuffers_, recvBuffers_, p_.f, p_.m);
}


Particles World::gatherParticles() const
{
    Particles all;
    if (!comm_)
    {
        all = p_;
    }
    else
    {
        std::vector<char> mine;
        ByteWriter w(mine);
        for (std::size_t i = 0; i < nOwned_; ++i)
        {
            packParticle(w, p_, i);
        }
        for (const std::vector<char>& b : comm_->allGather(mine))
        {
            ByteReader rd(b);
            while (!rd.done())
            {
                unpackParticle(rd, all);
            }
        }
    }
    std::vector<std::int32_t> order(all.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort
    (
        order.begin(), order.end(),
        [&](std::int32_t a, std::int32_t b) { return all.id[a] < all.id[b]; }
    );
    all.forEachArray([&](const char*, auto& a) { permute(a, order); });
    return all;
}


template<class Op, class T>
void World::combineOverCopies(Op op, std::vector<T>& a) const
{
    if (!comm_)
    {
        return;
    }
    checkCopies(a.size(), p_.size());
    const Stopwatch clock(stats_.communicationSeconds);
    combineToOwners(op, *comm_, ghostSend_, ghostBegin_, sendBuffers_, recvBuffers_, a);
    forwardToGhosts(*comm_, ghostSend_, ghostBegin_, sendBuffers_, recvBuffers_, a);
}


void World::sumOverCopies(std::vector<double>& a) const
{
    combineOverCopies([](double& x, double y) { x += y; }, a);
}


void World::sumOverCopies(std::vector<Vec3>& a) const
{
    combineOverCopies([](Vec3& x, const Vec3& y) { x += y; }, a);
}


void World::minOverCopies(std::vector<double>& a) const
{
    combineOverCopies([](double& x, double y) { x = std::min(x, y); }, a);
}


void World::shareBreaks()
{
    if (!comm_)
    {
        return;
    }
    std::vector<BreakEvent> all = gatherBreaks();
    breaks_.swap(all);
    breaksShared_ = breaks_.size();
}


std::vector<BreakEvent> World::gatherBreaks() const
{
    if (!comm_)
    {
        return breaks_;
    }
    // The shared part is on every rank already: the rest from each
    std::vector<BreakEvent> all
    (
        breaks_.begin(), breaks_.begin() + std::ptrdiff_t(breaksShared_)
    );
    std::vector<char> mine;
    ByteWriter w(mine);
    for (std::size_t k = breaksShared_; k < breaks_.size(); ++k)
    {
        w.put(breaks_[k]);
    }
    for (const std::vector<char>& b : comm_->allGather(mine))
    {
        ByteReader rd(b);
        while (!rd.done())
        {
            all.push_back(rd.get<BreakEvent>());
        }
    }
    // Each rank's events are in that order already (orderBreaks)
    std::stable_sort
    (
        all.begin() + std::ptrdiff_t(breaksShared_), all.end(), breakOrder
    );
    return all;
}


WorldState World::gatherState() const
{
    if (!comm_)
    {
        return state();
    }
    const std::size_t ne = std::size_t(bonds_.nElements());
    const bool rolling = !pairs_.rolling().empty();
    std::vector<char> mine;
    ByteWriter w(mine);
    w.put(std::uint64_t(nOwned_));
    for (std::size_t i = 0; i < nOwned_; ++i)
    {
        packParticle(w, p_, i);
        w.put(x0_[i]);
    }
    const std::vector<Pair>& pr = pairs_.rows();
    w.put(std::uint64_t(pr.size()));
    for (std::size_t q = 0; q < pr.size(); ++q)
    {
        IdRows::putPair
        (
            w, p_.id[pr[q].i], p_.id[pr[q].j], pr[q].fs,
            rolling ? pairs_.rolling()[q] : Vec3{0, 0, 0}
        );
    }
    const std::vector<models::Bond>& br = bonds_.rows();
    w.put(std::uint64_t(br.size()));
    for (std::size_t r = 0; r < br.size(); ++r)
    {
        IdRows::putBond(w, p_.id[br[r].i], p_.id[br[r].j], bonds_, r);
    }
    w.put(std::uint64_t(wallPairs_.size()));
    for (const WallPair& c : wallPairs_)
    {
        IdRows::putWall(w, p_.id[c.p], c);
    }
    const std::vector<std::vector<char>> every = comm_->allGather(mine);

    WorldState s;
    s.contact = contact_;
    s.bond = bond_;
    s.integration = integration_;
    s.rng = random_.state();
    IdRows rows;
    rows.ne = ne;
    for (const std::vector<char>& b : every)
    {
        ByteReader rd(b);
        const auto np = rd.get<std::uint64_t>();
        for (std::uint64_t k = 0; k < np; ++k)
        {
            unpackParticle(rd, s.particles);
            s.rebuildPositions.push_back(rd.get<Vec3>());
        }
        const auto nq = rd.get<std::uint64_t>();
        for (std::uint64_t k = 0; k < nq; ++k)
        {
            rows.getPair(rd);
        }
        const auto nb = rd.get<std::uint64_t>();
        for (std::uint64_t k = 0; k < nb; ++k)
        {
            rows.getBond(rd);
        }
        const auto nw = rd.get<std::uint64_t>();
        for (std::uint64_t k = 0; k < nw; ++k)
        {
            rows.getWall(rd);
        }
    }

    // The rows in the gathered particles' indices (rank by rank), then as
    // a serial World keeps them
    const std::size_t n = s.particles.size();
    std::unordered_map<std::int64_t, std::int32_t> index;
    index.reserve(2*n);
    for (std::size_t i = 0; i < n; ++i)
    {
        index.emplace(s.particles.id[i], std::int32_t(i));
    }
    for (std::size_t k = 0; k < rows.bonds.size(); ++k)
    {
        rows.bonds[k].i = index.at(rows.bondIds[k].a);
        rows.bonds[k].j = index.at(rows.bondIds[k].b);
    }
    s.bonds = std::move(rows.bonds);
    s.faces = std::move(rows.faces);
    s.elements = std::move(rows.elements);
    s.pairs.reserve(rows.pairs.size());
    for (const IdRows::PairRow& c : rows.pairs)
    {
        s.pairs.push_back(Pair{index.at(c.a), index.at(c.b), -1, 0, c.fs});
        if (rolling)
        {
            s.rolling.push_back(c.rolling);
        }
    }
    for (const IdRows::WallRow& c : rows.walls)
    {
        s.wallPairs.push_back(WallPair{index.at(c.p), c.wall, c.fs});
    }
    s = inIdOrder(std::move(s));
    fillReplicated(s, s.counters.nBonds);
    s.counters.sorted = false;   // as inIdOrder's
    return s;
}


void World::fillReplicated(WorldState& s, std::size_t nBonds) const
{
    s.walls = walls_;
    s.rebuildWallPoints = wallPoint0_;
    s.symmetryPlanes = symmetryPlanes_;
    s.breaks = gatherBreaks();
    s.counters = counters();
    double d2 = maxDisplacement2_;
    comm_->max(&d2, 1);
    std::uint64_t nScaled = nScaled_;
    comm_->sum(&nScaled, 1);
    s.counters.maxDisplacement2 = d2;
    s.counters.nBonds = nBonds;
    s.counters.nDensityScaled = std::size_t(nScaled);
}


WorldState World::inIdOrder(WorldState&& s)
{
    const std::size_t n = s.particles.size();
    const auto check = [n](std::int64_t k, const char* what)
    {
        if (k < 0 || std::uint64_t(k) >= n)
        {
            throw std::invalid_argument
            (
                std::string("dem::World::inIdOrder: ") + what + " index "
              + std::to_string(k) + " out of range"
            );
        }
    };
    for (const models::Bond& b : s.bonds)
    {
        check(b.i, "bond particle");
        check(b.j, "bond particle");
    }
    for (const Pair& c : s.pairs)
    {
        check(c.i, "pair particle");
        check(c.j, "pair particle");
    }
    for (const WallPair& c : s.wallPairs)
    {
        check(c.p, "wall-pair particle");
    }

    // Particles in id order
    std::vector<std::int32_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::sort
    (
        order.begin(), order.end(),
        [&](std::int32_t a, std::int32_t b)
        {
            return s.particles.id[a] < s.particles.id[b];
        }
    );
    std::vector<std::int32_t> newIndex(n);
    for (std::size_t k = 0; k < n; ++k)
    {
        newIndex[std::size_t(order[k])] = std::int32_t(k);
    }
    s.particles.forEachArray([&](const char*, auto& a) { permute(a, order); });
    if (s.rebuildPositions.size() == n)
    {
        permute(s.rebuildPositions, order);
    }
    std::vector<std::int32_t> identity(n);
    std::iota(identity.begin(), identity.end(), 0);

    // Every list in those indices, oriented and sorted as a serial World
    // keeps them
    BondStore store;
    if (s.bond.model == BondParameters::Model::flatJoint)
    {
        store.setFlatJoint
        (
            s.bond.flatJoint.radialElements, s.bond.flatJoint.angularElements
        );
    }
    std::size_t nIntact = 0;
    for (models::Bond& b : s.bonds)
    {
        b.i = newIndex[std::size_t(b.i)];
        b.j = newIndex[std::size_t(b.j)];
        nIntact += b.alive ? 1 : 0;
    }
    store.assign
    (
        std::move(s.bonds), nIntact, std::move(s.faces), std::move(s.elements)
    );
    store.renumber(identity);

    PairList list;
    for (Pair& c : s.pairs)
    {
        c.i = newIndex[std::size_t(c.i)];
        c.j = newIndex[std::size_t(c.j)];
        c.bond = -1;
    }
    list.assign(std::move(s.pairs), std::move(s.rolling));
    list.renumber(identity);

    // Each pair's link to its bond row, as the step keeps them. The
    // lists are moved out of their stores, not copied: this runs on a
    // whole file's state, or on a rank's part of it, at its largest
    std::vector<Pair>& linked = list.rows();
    {
        const std::vector<models::Bond>& b = store.rows();
        std::size_t r = 0;
        for (Pair& c : linked)
        {
            const std::uint64_t key = pairKey(c.i, c.j);
            while (r < b.size() && pairKey(b[r].i, b[r].j) < key)
            {
                ++r;
            }
            // The last of equal rows (a broken row before a new one)
            std::size_t q = r;
            while (q + 1 < b.size() && pairKey(b[q + 1].i, b[q + 1].j) == key)
            {
                ++q;
            }
            if (q < b.size() && pairKey(b[q].i, b[q].j) == key && store.kept(q))
            {
                c.bond = std::int32_t(q);
            }
        }
    }
    s.pairs = std::move(linked);
    s.rolling = std::move(list.rolling());
    s.counters.nBonds = store.nIntact();
    s.bonds = std::move(store.rows());
    s.faces = std::move(store.faces());
    s.elements = std::move(store.elements());
    for (WallPair& c : s.wallPairs)
    {
        c.p = newIndex[std::size_t(c.p)];
    }
    std::sort
    (
        s.wallPairs.begin(), s.wallPairs.end(),
        [](const WallPair& a, const WallPair& b)
        {
            return a.p != b.p ? a.p < b.p : a.wall < b.wall;
        }
    );
    // Ids follow the packing's order, not space: a World restored in id
    // order re-sorts (Morton) at its first rebuild, or it would step with
    // neighbours scattered over memory until the re-sort interval
    s.counters.sorted = false;
    return std::move(s);
}


WorldStatePart World::statePart() const
{
    WorldStatePart part;
    if (!comm_)
    {
        part.state = state();
        part.rowsParticles = part.state.particles.size();
        part.rowsPairs = part.state.pairs.size();
        part.rowsBonds = part.state.bonds.size();
        part.rowsWallPairs = part.state.wallPairs.size();
        return part;
    }
    const int nRanks = comm_->size(), me = comm_->rank();

    // Each table's rows on every rank: this rank's first rows
    const std::vector<models::Bond>& br = bonds_.rows();
    const std::vector<Pair>& pr = pairs_.rows();
    std::vector<char> mine;
    {
        ByteWriter w(mine);
        w.put(std::uint64_t(nOwned_));
        w.put(std::uint64_t(pr.size()));
        w.put(std::uint64_t(br.size()));
        w.put(std::uint64_t(wallPairs_.size()));
        w.put(std::uint64_t(nScaled_));
        w.put(maxDisplacement2_);
    }
    const std::vector<std::vector<char>> counts = comm_->allGather(mine);
    part.decomposition = decomposition_;
    part.shell = shell_;
    for (int r = 0; r < nRanks; ++r)
    {
        ByteReader rd(counts[std::size_t(r)]);
        const std::uint64_t c[5] =
        {
            rd.get<std::uint64_t>(), rd.get<std::uint64_t>(),
            rd.get<std::uint64_t>(), rd.get<std::uint64_t>(),
            rd.get<std::uint64_t>()
        };
        part.rankParticles.push_back(c[0]);
        part.rankPairs.push_back(c[1]);
        part.rankBonds.push_back(c[2]);
        part.rankWallPairs.push_back(c[3]);
        part.rankDensityScaled.push_back(c[4]);
        part.rankMaxDisplacement2.push_back(rd.get<double>());
        if (r < me)
        {
            part.firstParticle += c[0];
            part.firstPair += c[1];
            part.firstBond += c[2];
            part.firstWallPair += c[3];
        }
        part.rowsParticles += c[0];
        part.rowsPairs += c[1];
        part.rowsBonds += c[2];
        part.rowsWallPairs += c[3];
    }
    if (part.rowsParticles > std::uint64_t(std::numeric_limits<std::int32_t>::max()))
    {
        throw std::runtime_error
        (
            "dem::World::statePart: " + std::to_string(part.rowsParticles)
          + " particles: the state file's indices are 32-bit"
        );
    }

    // The file row of every particle here: own ones from this rank's
    // first row, ghosts their owner's
    std::vector<std::int32_t> row(p_.size(), -1);
    for (std::size_t i = 0; i < nOwned_; ++i)
    {
        row[i] = std::int32_t(part.firstParticle + i);
    }
    {
        const auto nr = static_cast<std::size_t>(nRanks);
        std::vector<std::vector<char>> send(nr), recv(nr);
        forwardToGhosts(*comm_, ghostSend_, ghostBegin_, send, recv, row);
    }

    WorldState& s = part.state;
    s.contact = contact_;
    s.bond = bond_;
    s.integration = integration_;
    s.rng = random_.state();
    // Own particles: the first nOwned_ rows of every array
    s.particles = p_;
    s.particles.forEachArray([&](const char*, auto& a) { a.resize(nOwned_); });
    s.rebuildPositions.assign(x0_.begin(), x0_.begin() + std::ptrdiff_t(nOwned_));
    s.pairs.reserve(pr.size());
    for (const Pair& c : pr)
    {
        Pair q = c;
        q.i = row[std::size_t(c.i)];
        q.j = row[std::size_t(c.j)];
        q.bond = c.bond >= 0 ? std::int32_t(part.firstBond + std::uint64_t(c.bond)) : -1;
        s.pairs.push_back(q);
    }
    s.rolling = pairs_.rolling();
    s.bonds = br;
    for (models::Bond& b : s.bonds)
    {
        b.i = row[std::size_t(b.i)];
        b.j = row[std::size_t(b.j)];
    }
    s.faces = bonds_.faces();
    s.elements = bonds_.elements();
    s.wallPairs = wallPairs_;
    for (WallPair& c : s.wallPairs)
    {
        c.p = row[std::size_t(c.p)];
    }
    fillReplicated(s, nBondsTotal());
    return part;
}


void World::restorePart(std::shared_ptr<Communicator> comm, WorldStatePart&& part)
{
    if (!comm)
    {
        throw std::invalid_argument("dem::World::restorePart: no communicator");
    }
    if (comm_)
    {
        throw std::logic_error("dem::World::restorePart: already decomposed");
    }
    const int nRanks = comm->size(), me = comm->rank();
    const auto nr = std::size_t(nRanks);
    WorldState& s = part.state;
    const std::size_t np = s.particles.size();
    const std::uint64_t first = part.firstParticle;

    // Every rank learns whether any rank's part is wrong before going on,
    // so that none is left waiting in an exchange
    std::string error;
    const auto agree = [&](const char* stage)
    {
        if (comm->any(!error.empty()))
        {
            throw std::invalid_argument
            (
                "dem::World::restorePart: "
              + (error.empty() ? std::string("another rank's part is inconsistent (") + stage + ")" : error)
            );
        }
    };
    const auto fail = [&](const std::string& what)
    {
        if (error.empty())
        {
            error = what;
        }
    };
    const Decomposition& d = part.decomposition;
    for
    (
        const std::vector<std::uint64_t>* v :
        {
            &part.rankParticles, &part.rankPairs, &part.rankBonds,
            &part.rankWallPairs, &part.rankDensityScaled
        }
    )
    {
        if (v->size() != nr)
        {
            fail("the layout is of " + std::to_string(v->size()) + " ranks, not "
                + std::to_string(nRanks));
        }
    }
    if (part.rankMaxDisplacement2.size() != nr)
    {
        fail("the layout's displacements are not one per rank");
    }
    if (d.nDomains() != nRanks)
    {
        fail("a decomposition of " + std::to_string(d.nDomains())
            + " boxes for " + std::to_string(nRanks) + " ranks");
    }
    if (!(part.shell > 0) || d.thinnest() < part.shell)
    {
        fail("the ghost shell " + std::to_string(part.shell)
            + " m is not positive or wider than a box");
    }
    if (error.empty())
    {
        if (part.rankParticles[std::size_t(me)] != np)
        {
            fail(std::to_string(np) + " particles where the layout says "
                + std::to_string(part.rankParticles[std::size_t(me)]));
        }
        if (part.rankPairs[std::size_t(me)] != s.pairs.size()
         || part.rankBonds[std::size_t(me)] != s.bonds.size()
         || part.rankWallPairs[std::size_t(me)] != s.wallPairs.size())
        {
            fail("the pairs, bonds or wall pairs are not the layout's count");
        }
    }
    s.particles.forEachArray
    (
        [&](const char* name, const auto& a)
        {
            if (a.size() != np)
            {
                fail(std::string("particle array ") + name + " has "
                    + std::to_string(a.size()) + " rows, not " + std::to_string(np));
            }
        }
    );
    if (s.counters.valid && s.rebuildPositions.size() != np)
    {
        fail("the rebuild positions are not one per particle");
    }
    if (!s.rolling.empty() && s.rolling.size() != s.pairs.size())
    {
        fail("the rolling moments are not one per pair");
    }
    std::unique_ptr<World> made;
    try
    {
        // A fresh world checks the parameters
        made = std::make_unique<World>(s.contact, s.bond, s.integration);
    }
    catch (const std::invalid_argument& e)
    {
        fail(e.what());
    }
    agree("counts");
    World& n = *made;
    n.random_.setState(s.rng);
    n.p_ = std::move(s.particles);
    n.x0_ = std::move(s.rebuildPositions);
    n.comm_ = comm;
    n.decomposition_ = d;
    n.shell_ = part.shell;
    n.nOwned_ = np;
    n.sendBuffers_.assign(nr, {});
    n.recvBuffers_.assign(nr, {});

    // The ghosts: each own particle within the shell of another's box at
    // the last rebuild, in own order, as redistribute() sent them, with
    // its rebuild position and its row of the file
    const std::vector<Vec3>& at = n.x0_.size() == np ? n.x0_ : n.p_.x;
    const double shell2 = part.shell*part.shell;
    n.ghostSend_.assign(nr, {});
    for (int r = 0; r < nRanks; ++r)
    {
        std::vector<char>& b = n.sendBuffers_[std::size_t(r)];
        b.clear();
        if (r == me)
        {
            continue;
        }
        ByteWriter w(b);
        for (std::size_t i = 0; i < np; ++i)
        {
            if (d.distance2(r, at[i]) < shell2)
            {
                n.ghostSend_[std::size_t(r)].push_back(std::int32_t(i));
                packParticle(w, n.p_, i);
                w.put(at[i]);
                w.put(std::int64_t(first + i));
            }
        }
    }
    comm->exchange(n.sendBuffers_, n.recvBuffers_);
    std::unordered_map<std::int64_t, std::int32_t> ghostOfRow;
    n.ghostBegin_.assign(nr + 1, np);
    for (int r = 0; r < nRanks; ++r)
    {
        n.ghostBegin_[std::size_t(r)] = n.p_.size();
        ByteReader rd(n.recvBuffers_[std::size_t(r)]);
        while (!rd.done())
        {
            unpackParticle(rd, n.p_);
            const Vec3 x0 = rd.get<Vec3>();
            if (n.x0_.size() >= np)
            {
                n.x0_.push_back(x0);
            }
            ghostOfRow.emplace(rd.get<std::int64_t>(), std::int32_t(n.p_.size() - 1));
        }
    }
    n.ghostBegin_[nr] = n.p_.size();

    // Every list in this rank's indices, in the order it was written
    const auto local = [&](std::int64_t row) -> std::int32_t
    {
        if (row >= std::int64_t(first) && row < std::int64_t(first + np))
        {
            return std::int32_t(row - std::int64_t(first));
        }
        const auto it = ghostOfRow.find(row);
        if (it == ghostOfRow.end())
        {
            fail("particle row " + std::to_string(row)
                + " of a pair or bond is neither this rank's nor a ghost");
            return -1;
        }
        return it->second;
    };
    const auto ownsRow = [&](std::int32_t a, std::int32_t b)
    {
        return a >= 0 && b >= 0
            && std::size_t(n.p_.id[std::size_t(a)] < n.p_.id[std::size_t(b)] ? a : b) < np;
    };
    const std::int64_t firstBond = std::int64_t(part.firstBond);
    const std::int64_t nb = std::int64_t(s.bonds.size());
    for (Pair& c : s.pairs)
    {
        const std::int32_t a = local(c.i), b = local(c.j);
        if (!ownsRow(a, b))
        {
            fail("a pair that is not this rank's");
        }
        c.i = a;
        c.j = b;
        if (c.bond >= 0)
        {
            if (c.bond < firstBond || c.bond >= firstBond + nb)
            {
                fail("a pair's bond row " + std::to_string(c.bond) + " is not this rank's");
            }
            c.bond = std::int32_t(c.bond - firstBond);
        }
    }
    std::size_t nIntact = 0;
    for (models::Bond& c : s.bonds)
    {
        const std::int32_t a = local(c.i), b = local(c.j);
        if (!ownsRow(a, b))
        {
            fail("a bond that is not this rank's");
        }
        c.i = a;
        c.j = b;
        nIntact += c.alive ? 1 : 0;
    }
    for (WallPair& c : s.wallPairs)
    {
        const std::int64_t a = std::int64_t(c.p) - std::int64_t(first);
        if (a < 0 || a >= std::int64_t(np) || c.wall < 0 || std::size_t(c.wall) >= s.walls.size())
        {
            fail("a wall pair's particle or wall is not this rank's");
        }
        c.p = std::int32_t(a);
    }
    if (error.empty())
    {
        try
        {
            n.pairs_.assign(std::move(s.pairs), std::move(s.rolling));
            n.bonds_.assign
            (
                std::move(s.bonds), nIntact, std::move(s.faces),
                std::move(s.elements)
            );
        }
        catch (const std::invalid_argument& e)
        {
            fail(e.what());
        }
    }
    agree("lists");

    n.walls_ = std::move(s.walls);
    n.wallPoint0_ = std::move(s.rebuildWallPoints);
    n.wallPairs_ = std::move(s.wallPairs);
    n.symmetryPlanes_ = std::move(s.symmetryPlanes);
    // The whole log, on every rank
    n.breaks_ = std::move(s.breaks);
    n.breaksShared_ = n.breaks_.size();
    // The counters, with this rank's own displacement and scaled count
    n.setCounters(s.counters);
    n.maxDisplacement2_ = part.rankMaxDisplacement2[std::size_t(me)];
    n.nScaled_ = std::size_t(part.rankDensityScaled[std::size_t(me)]);
    *this = std::move(n);
}


void World::sumOverRanks(double* values, std::size_t n) const
{
    if (comm_)
    {
        const Stopwatch clock(stats_.communicationSeconds);
        comm_->sum(values, n);
    }
}


void World::maxOverRanks(double* values, std::size_t n) const
{
    if (comm_)
    {
        const Stopwatch clock(stats_.communicationSeconds);
        comm_->max(values, n);
    }
}


int World::rank() const
{
    return comm_ ? comm_->rank() : 0;
}


std::size_t World::nBondsTotal() const
{
    std::uint64_t n = bonds_.nIntact();
    if (comm_)
    {
        comm_->sum(&n, 1);
    }
    return std::size_t(n);
}

} // namespace dem
