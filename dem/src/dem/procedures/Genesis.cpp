#include "dem/procedures/Genesis.hpp"
#include "dem/World.hpp"
#include "dem/models/LinearContact.hpp"
#include "dem/neighbour/NeighbourSearch.hpp"
#include "dem/parallel/Communicator.hpp"
#include "dem/parallel/Decomposition.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace dem
{

namespace
{
constexpr double pi = 3.14159265358979323846;

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0)
{
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

//- The box of the first six walls (dem::addPacking's order)
void wallBox(const World& world, Vec3& lo, Vec3& hi)
{
    if (world.walls().size() < std::size_t(nBoxWalls))
    {
        throw std::invalid_argument("dem::genesis: the world has no box walls");
    }
    boxWallBounds(world.walls(), lo, hi);
}

//- Sum of |F_n| l over contacts, and the number and force sum of contacts
struct ContactSums
{
    double fl = 0.0;
    double fSum = 0.0;
    std::size_t n = 0;
};

ContactSums contactSums(const World& world)
{
    const Particles& P = world.particles();
    const std::vector<models::Bond>& bonds = world.bonds();
    ContactSums s;
    const models::ContactStiffness stiffness = world.contactStiffness();
    for (const Pair& c : world.pairs())
    {
        const double l = norm(P.x[c.j] - P.x[c.i]);
        const double gap = l - P.radius[c.i] - P.radius[c.j];
        double fn = 0.0;
        if (gap < 0.0)
        {
            fn = -stiffness.pair(c.i, c.j).kn*gap;
        }
        if (c.bond >= 0 && bonds[c.bond].alive)
        {
            fn += bonds[c.bond].fn;
        }
        if (gap < 0.0 || (c.bond >= 0 && bonds[c.bond].alive))
        {
            s.fl += std::abs(fn)*l;
            s.fSum += std::abs(fn);
            ++s.n;
        }
    }
    for (std::size_t i = 0; i < world.nOwned(); ++i)
    {
        for (const Wall& W : world.walls())
        {
            const double gap = dot(P.x[i] - W.point, W.normal) - P.radius[i];
            if (gap < 0.0)
            {
                const double fn = -stiffness.wall(std::int32_t(i)).kn*gap;
                s.fl += fn*(P.radius[i] + 0.5*gap);
                s.fSum += fn;
                ++s.n;
            }
        }
    }
    if (world.decomposed())
    {
        // Each pair is on the rank of its lower-id particle, each wall
        // contact on its particle's
        double sums[3] = {s.fl, s.fSum, double(s.n)};
        world.sumOverRanks(sums, 3);
        s.fl = sums[0];
        s.fSum = sums[1];
        s.n = std::size_t(sums[2]);
    }
    return s;
}

//- Index of each persistent id (ids of a fresh world are 0..n-1)
std::vector<std::int32_t> indexById(const World& world)
{
    const Particles& P = world.particles();
    std::vector<std::int32_t> index(P.size(), -1);
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        index.at(std::size_t(P.id[i])) = std::int32_t(i);
    }
    return index;
}

struct InstallResult
{
    std::uint64_t steps = 0;
    bool converged = false;
};

//- Cycle until every servo wall is within tolerance of its stress and the
//  assembly is in equilibrium (force ratio), or maxSteps
InstallResult install(World& world, const InstallParameters& ip, bool servo)
{
    InstallResult r;
    world.run(ip.minSteps);
    r.steps += ip.minSteps;
    for (;;)
    {
        bool ok = unbalancedForceRatio(world) < ip.forceRatio;
        if (servo)
        {
            for (int k = 0; k < 6; ++k)
            {
                const double s = world.walls()[k].stress;
                ok = ok && std::abs(s/ip.stress - 1.0) < ip.tolerance;
            }
        }
        if (ok)
        {
            r.converged = true;
            return r;
        }
        if (r.steps >= ip.maxSteps)
        {
            return r;
        }
        world.run(ip.checkInterval);
        r.steps += ip.checkInterval;
    }
}

std::string wallStressLine(const World& world)
{
    std::ostringstream os;
    os.precision(4);
    os << "wall stress [Pa]";
    for (int k = 0; k < 6; ++k)
    {
        os << ' ' << world.walls()[k].stress;
    }
    return os.str();
}

} // namespace


// ---- checks -----------------------------------------------------------------

void checkBorehole
(
    const BoreholeParameters& hole, const Vec3& lo, const Vec3& hi
)
{
    if (!hole.enabled)
    {
        return;
    }
    if (int(hole.axis) < 0 || int(hole.axis) > 2)
    {
        throw std::invalid_argument
        (
            "dem::genesis: borehole axis must be x, y or z"
        );
    }
    if (!(hole.radius > 0))
    {
        throw std::invalid_argument("dem::genesis: borehole radius must be > 0");
    }
    for (int k = 0; k < 2; ++k)
    {
        const int a = transverseAxis(int(hole.axis), k);
        if
        (
            !(hole.centre[k] - hole.radius > lo[a])
         || !(hole.centre[k] + hole.radius < hi[a])
        )
        {
            std::ostringstream os;
            os << "dem::genesis: the borehole (centre " << hole.centre[k]
               << ", radius " << hole.radius << " along coordinate " << a
               << ") does not fit in the box [" << lo[a] << ", " << hi[a]
               << "]";
            throw std::invalid_argument(os.str());
        }
    }
}


void checkGenesisParameters(const GenesisParameters& params)
{
    const InstallParameters& ip = params.install;
    auto require = [](bool ok, const char* what)
    {
        if (!ok)
        {
            throw std::invalid_argument(std::string("dem::genesis: ") + what);
        }
    };
    require(ip.stress >= 0, "install stress must be >= 0");
    require(ip.friction >= 0, "install friction must be >= 0");
    require(ip.tolerance > 0, "install tolerance must be > 0");
    require(ip.forceRatio > 0, "install force ratio must be > 0");
    require(ip.maxSpeed > 0, "install maxSpeed must be > 0");
    require(ip.checkInterval > 0, "install checkInterval must be > 0");
    require(params.floaters.minContacts >= 0, "floater minContacts must be >= 0");
    require(params.floaters.maxGrowth >= 0, "floater maxGrowth must be >= 0");
    require(params.floaters.maxRounds >= 0, "floater maxRounds must be >= 0");
    require(params.floaters.growthStep > 0, "floater growthStep must be > 0");
    const Vec3 span = params.packing.hi - params.packing.lo;
    if (span.x > 0 && span.y > 0 && span.z > 0)
    {
        checkBorehole(params.borehole, params.packing.lo, params.packing.hi);
    }
    else if (params.borehole.enabled)
    {
        require(params.borehole.radius > 0, "borehole radius must be > 0");
    }
}


double axisDistance(const BoreholeParameters& hole, const Vec3& x)
{
    return axisDistance(int(hole.axis), hole.centre, x);
}


// ---- measurements -----------------------------------------------------------

std::vector<int> contactCounts(World& world, bool walls)
{
    const Particles& P = world.particles();
    std::vector<int> count(P.size(), 0);
    for (const Pair& c : world.pairs())
    {
        const double cut = P.radius[c.i] + P.radius[c.j];
        if (norm2(P.x[c.j] - P.x[c.i]) < cut*cut)
        {
            ++count[c.i];
            ++count[c.j];
        }
    }
    if (world.decomposed())
    {
        // A ghost's contacts on this rank go to its owner, and every copy
        // gets the particle's whole count
        std::vector<double> c(count.begin(), count.end());
        world.sumOverCopies(c);
        for (std::size_t i = 0; i < c.size(); ++i)
        {
            count[i] = int(c[i]);
        }
    }
    if (walls)
    {
        for (std::size_t i = 0; i < P.size(); ++i)
        {
            for (const Wall& W : world.walls())
            {
                count[i] += dot(P.x[i] - W.point, W.normal) < P.radius[i];
            }
        }
    }
    return count;
}


std::size_t countFloating(World& world, int minContacts)
{
    const std::vector<int> count = contactCounts(world, true);
    double n = double(std::count_if
    (
        count.begin(), count.begin() + std::ptrdiff_t(world.nOwned()),
        [=](int c) { return c < minContacts; }
    ));
    world.sumOverRanks(&n, 1);
    return std::size_t(n);
}


double loveWeberMeanStress(World& world)
{
    Vec3 lo, hi;
    wallBox(world, lo, hi);
    const Vec3 span = hi - lo;
    const double V = span.x*span.y*span.z;
    return contactSums(world).fl/(3.0*V);
}


double unbalancedForceRatio(World& world)
{
    const Particles& P = world.particles();
    // Collective when decomposed: every rank sums, then all decide alike
    const ContactSums s = contactSums(world);
    double fu[2] = {0.0, double(world.nOwned())};
    for (std::size_t i = 0; i < world.nOwned(); ++i)
    {
        fu[0] += norm(P.f[i] + P.fluidForce[i]);
    }
    world.sumOverRanks(fu, 2);
    if (s.n == 0 || !(s.fSum > 0) || !(fu[1] > 0))
    {
        return std::numeric_limits<double>::infinity();
    }
    return (fu[0]/fu[1])/(s.fSum/double(s.n));
}


namespace
{

//- The progress lines: os << ... then flush() hands one to the log
struct LogLines : std::ostringstream
{
    const GenesisLog& log;

    explicit LogLines(const GenesisLog& l) : log(l) { precision(6); }

    void flush()
    {
        if (log)
        {
            log(str());
        }
        str("");
    }
};

// The installation's contact model: the case's, with the installation's
// friction and, where set, its own modulus and kn/ks
ContactParameters installContact(const GenesisParameters& params)
{
    ContactParameters c = params.contact;
    c.friction = params.install.friction;
    if (params.install.modulus > 0)
    {
        c.modulus = params.install.modulus;
    }
    if (params.install.stiffnessRatio > 0)
    {
        c.stiffnessRatio = params.install.stiffnessRatio;
    }
    // Free rolling while installing: rolling resistance is a property of the
    // bonded material's broken contacts, and during the genesis it would
    // only hold the packing looser (coordination 2.9 instead of 3.7 at
    // mu_r = 0.2 on the lab-test tutorial sample)
    c.rollingFriction = 0.0;
    return c;
}

// The installation's integration: quasi-static, no gravity
IntegrationParameters installIntegration(const GenesisParameters& params)
{
    IntegrationParameters g = params.integration;
    g.damping = 0.7;
    g.gravity = Vec3{0, 0, 0};
    // Quasi-static: inertia raised so every particle is stable at the
    // slowest one's step; the end state does not depend on the masses
    g.densityScaling = true;
    return g;
}

} // namespace


// ---- genesis ----------------------------------------------------------------

World installAssembly
(
    const GenesisParameters& params,
    GenesisReport& report,
    const GenesisLog& log,
    const std::shared_ptr<Communicator>& comm
)
{
    checkGenesisParameters(params);
    LogLines os(log);
    auto flush = [&]() { os.flush(); };

    report = GenesisReport();
    const auto t0 = Clock::now();

    // ---- 1 pack --------------------------------------------------------------
    const Packing pk = packBox(params.packing, comm);
    report.nPacked = pk.x.size();
    report.packingPorosity = pk.porosity;
    report.packSeconds = secondsSince(t0);
    os << "pack: " << pk.x.size() << " particles, porosity " << pk.porosity
       << " in (" << pk.lo.x << ' ' << pk.lo.y << ' ' << pk.lo.z << ") ("
       << pk.hi.x << ' ' << pk.hi.y << ' ' << pk.hi.z << "), "
       << report.packSeconds << " s";
    if (params.packing.refinement.enabled)
    {
        os << "; " << pk.nRefined << " of them refined (radius x "
           << params.packing.refinement.factor << ") within "
           << params.packing.refinement.radius << " m of the axis";
    }
    flush();
    checkBorehole(params.borehole, pk.lo, pk.hi);

    // ---- 2 install: unbonded, installation friction, quasi-static --------------
    const auto t1 = Clock::now();
    World w
    (
        installContact(params), params.bond, installIntegration(params),
        params.seed
    );
    // Decomposed: each rank builds its box's particles only, over the boxes
    // a whole world of them would take (Decomposition::around)
    Decomposition installBoxes;
    std::vector<std::int64_t> installIds;
    if (comm)
    {
        installBoxes = Decomposition::around
        (
            pk.x, pk.radius, Decomposition::grid(comm->size(), pk.hi - pk.lo),
            true
        );
        Packing part;
        part.lo = pk.lo;
        part.hi = pk.hi;
        for (std::size_t k = 0; k < pk.x.size(); ++k)
        {
            if (installBoxes.owner(pk.x[k]) == comm->rank())
            {
                part.x.push_back(pk.x[k]);
                part.radius.push_back(pk.radius[k]);
                installIds.push_back(std::int64_t(k));
            }
        }
        addPacking(w, part, params.packing.density, 0.0);
    }
    else
    {
        addPacking(w, pk, params.packing.density, 0.0);
    }
    const bool series =
        params.contact.stiffness == ContactParameters::Stiffness::series;
    if (series)
    {
        for (std::size_t i = 0; i < w.particles().size(); ++i)
        {
            w.setParticleStiffness
            (
                std::int32_t(i), params.particleKn, params.particleKs
            );
        }
    }
    const bool servo = params.install.stress > 0;
    if (servo)
    {
        for (int k = 0; k < 6; ++k)
        {
            Wall& W = w.wall(std::size_t(k));
            W.motion = Wall::Motion::servo;
            W.targetStress = params.install.stress;
            W.maxSpeed = params.install.maxSpeed;
            W.gain = 0.0;
        }
    }
    if (comm)
    {
        // The ghost shell of the largest particle a floater round can grow
        // (maxGrowth), with the search reach of one growth step
        const auto rr = std::minmax_element(pk.radius.begin(), pk.radius.end());
        const double rGrown = (1.0 + params.floaters.maxGrowth)*(*rr.second);
        const double skin = params.integration.skin > 0
            ? params.integration.skin : 0.5*(*rr.first);
        const double shell = 2.0*rGrown + skin
            + params.floaters.growthStep*rGrown
            + std::max(0.0, params.bond.gapTolerance);
        w.decomposeParts(comm, installBoxes, shell, installIds);
        os << "decomposed: " << comm->size() << " ranks, ghost shell "
           << shell << " m";
        flush();
    }
    w.initialise();
    os << "packed: " << wallStressLine(w) << ", "
       << countFloating(w, 3) << " with < 3 contacts";
    flush();

    InstallResult ir = install(w, params.install, servo);
    report.installSteps += ir.steps;
    report.installConverged = ir.converged;
    os << "install: " << (servo ? "servo walls" : "fixed walls") << ", "
       << ir.steps << " steps, " << (ir.converged ? "converged" : "NOT converged")
       << ", force ratio " << unbalancedForceRatio(w) << ", " << wallStressLine(w);
    flush();

    // ---- 3 floaters ----------------------------------------------------------
    const int nf =
        params.floaters.minContacts > 0 ? params.floaters.minContacts : 3;
    std::vector<char> grown(pk.x.size(), 0);

    // Grow every floater into its k-th nearest particle neighbour (k = nf
    // less its wall contacts) by the mean contact overlap, by at most one
    // growth step and up to the cap. Returns the number grown.
    auto growFloaters = [&](std::size_t& nFloaters) -> std::size_t
    {
        // Decomposed: each rank grows its own floaters, from the gaps to
        // its own particles and ghosts (the shell holds every neighbour in
        // reach), with the whole sample's mean overlap
        const Particles& P = w.particles();
        const std::vector<int> count = contactCounts(w, true);
        const std::size_t n = P.size();
        const std::size_t nOwn = w.nOwned();
        std::vector<std::int32_t> slot(n, -1);
        std::vector<std::int32_t> floaters;
        double rMaxNow = 0.0;
        for (std::size_t i = 0; i < nOwn; ++i)
        {
            rMaxNow = std::max(rMaxNow, P.radius[i]);
            if (count[i] < nf)
            {
                slot[i] = std::int32_t(floaters.size());
                floaters.push_back(std::int32_t(i));
            }
        }
        w.maxOverRanks(&rMaxNow, 1);

        // Gaps to every neighbour within reach of one growth step
        std::vector<std::uint64_t> keys;
        NeighbourSearch search;
        const double reach = params.floaters.growthStep*rMaxNow;
        search.build(P.x, P.radius, reach + 1e-12, keys);
        std::vector<std::vector<double>> gaps(floaters.size());
        double overlapSum = 0.0;
        std::size_t nOverlap = 0;
        for (const std::uint64_t key : keys)
        {
            const auto i = std::int32_t(key >> 32);
            const auto j = std::int32_t(key & 0xffffffffULL);
            const double gap = norm(P.x[j] - P.x[i]) - P.radius[i] - P.radius[j];
            // each pair once: on the rank of its lower-id particle
            const std::int32_t low = P.id[i] < P.id[j] ? i : j;
            if (gap < 0.0 && std::size_t(low) < nOwn)
            {
                overlapSum -= gap;
                ++nOverlap;
            }
            if (slot[i] >= 0) { gaps[slot[i]].push_back(gap); }
            if (slot[j] >= 0) { gaps[slot[j]].push_back(gap); }
        }
        double sums[3] = {overlapSum, double(nOverlap), double(floaters.size())};
        w.sumOverRanks(sums, 3);
        const double overlap = sums[1] > 0 ? sums[0]/sums[1] : 0.0;
        nFloaters = std::size_t(sums[2]);

        std::size_t nGrownNow = 0;
        for (std::size_t f = 0; f < floaters.size(); ++f)
        {
            const std::int32_t i = floaters[f];
            const double r = P.radius[i];
            const double r0 = pk.radius[std::size_t(P.id[i])];
            const double rCap = r0*(1.0 + params.floaters.maxGrowth);
            double target = r + params.floaters.growthStep*r0;
            std::vector<double>& g = gaps[f];
            const int nTouch = int(std::count_if
            (
                g.begin(), g.end(), [](double x) { return x < 0.0; }
            ));
            const int k = nf - (count[i] - nTouch);
            if (k >= 1 && g.size() >= std::size_t(k))
            {
                std::nth_element(g.begin(), g.begin() + (k - 1), g.end());
                target = std::min(target, r + std::max(0.0, g[k - 1]) + overlap);
            }
            target = std::min(target, rCap);
            if (target > r)
            {
                w.setRadius(i, target);
                grown[std::size_t(P.id[i])] = 1;
                ++nGrownNow;
            }
        }
        w.initialise();
        double nGrownAll = double(nGrownNow);
        w.sumOverRanks(&nGrownAll, 1);
        return std::size_t(nGrownAll);
    };

    // A round: grow the floaters with the walls held (a servo would answer
    // each local stress rise by opening the box and loosening the whole
    // packing), relax to equilibrium, install the stress again, count
    auto setServo = [&](bool on)
    {
        for (int k = 0; k < 6; ++k)
        {
            Wall& W = w.wall(std::size_t(k));
            W.motion = on ? Wall::Motion::servo : Wall::Motion::fixed;
            W.velocity = Vec3{0, 0, 0};
        }
    };
    report.nFloatingInitial = countFloating(w, nf);
    report.nFloating = report.nFloatingInitial;

    // Contacts open and close as each re-installation settles, so the count
    // does not fall monotonically: the installed state with the fewest
    // floaters is kept (every one of them is an installed equilibrium)
    struct Best
    {
        World world;
        std::vector<char> grown;
        std::size_t nFloating;
        bool converged;
        int round;
    };
    std::unique_ptr<Best> best;

    int round = 0;
    while
    (
        params.floaters.minContacts > 0 && report.nFloating > 0
     && round < params.floaters.maxRounds
    )
    {
        ++round;
        std::size_t nFloaters = 0;
        const std::size_t nGrownNow = growFloaters(nFloaters);
        setServo(false);
        const InstallResult relax = install(w, params.install, false);
        setServo(servo);
        ir = install(w, params.install, servo);
        report.installSteps += relax.steps + ir.steps;
        report.installConverged = ir.converged;
        report.nFloating = countFloating(w, nf);
        os << "floaters: round " << round << ": " << nFloaters << " with < "
           << nf << " contacts, " << nGrownNow << " grown, "
           << relax.steps + ir.steps << " steps; " << report.nFloating
           << " left";
        flush();
        if (ir.converged && (!best || report.nFloating < best->nFloating))
        {
            best.reset(new Best{w, grown, report.nFloating, ir.converged, round});
        }
        if (nGrownNow == 0)
        {
            break;   // every floater at its cap
        }
    }
    report.floaterRounds = round;
    if (best && best->nFloating < report.nFloating)
    {
        w = std::move(best->world);
        grown.swap(best->grown);
        report.nFloating = best->nFloating;
        report.installConverged = best->converged;
        os << "floaters: kept the state of round " << best->round << " ("
           << report.nFloating << " floating)";
        flush();
    }
    best.reset();   // a whole copy of the installed world: not needed now
    for (std::size_t i = 0; i < w.nOwned(); ++i)
    {
        const Particles& P = w.particles();
        const std::size_t id = std::size_t(P.id[i]);
        report.maxGrowth =
            std::max(report.maxGrowth, P.radius[i]/pk.radius[id] - 1.0);
    }
    w.maxOverRanks(&report.maxGrowth, 1);
    if (comm)
    {
        // grown on any rank (a particle may have moved between rounds)
        std::vector<double> g(grown.begin(), grown.end());
        w.maxOverRanks(g.data(), g.size());
        std::copy(g.begin(), g.end(), grown.begin());
    }
    report.nGrown = std::size_t(std::count(grown.begin(), grown.end(), char(1)));

    // Locked-in stress of the installed assembly
    for (int k = 0; k < 6; ++k)
    {
        report.wallStress[k] = w.walls()[k].stress;
        report.meanWallStress += w.walls()[k].stress/6.0;
    }
    report.particleStress = loveWeberMeanStress(w);
    {
        Vec3 lo, hi;
        wallBox(w, lo, hi);
        const Vec3 span = hi - lo;
        double vp = 0.0;
        for (std::size_t i = 0; i < w.nOwned(); ++i)
        {
            const double r = w.particles().radius[i];
            vp += 4.0/3.0*pi*r*r*r;
        }
        w.sumOverRanks(&vp, 1);
        report.installedPorosity = 1.0 - vp/(span.x*span.y*span.z);
    }
    report.forceRatio = unbalancedForceRatio(w);
    report.installSeconds = secondsSince(t1);
    os << "installed: porosity " << report.installedPorosity
       << ", mean wall stress " << report.meanWallStress
       << " Pa, Love-Weber mean stress " << report.particleStress << " Pa, "
       << report.nFloating << " floating, " << report.installSeconds << " s";
    flush();
    return w;
}


World bondAssembly
(
    World w,
    const GenesisParameters& params,
    GenesisReport& report,
    const GenesisLog& log,
    const std::shared_ptr<Communicator>& comm
)
{
    checkGenesisParameters(params);
    LogLines os(log);
    auto flush = [&]() { os.flush(); };
    const auto t2 = Clock::now();
    const int nf =
        params.floaters.minContacts > 0 ? params.floaters.minContacts : 3;
    const bool series =
        params.contact.stiffness == ContactParameters::Stiffness::series;
    if (bool(comm) != w.decomposed())
    {
        throw std::invalid_argument
        (
            "dem::bondAssembly: the installed assembly is "
          + std::string(w.decomposed() ? "" : "not ") + "decomposed, the"
            " genesis " + (comm ? "is" : "is not")
        );
    }

    // ---- 4 borehole, 5 bond ----------------------------------------------------
    Packing sample;
    wallBox(w, sample.lo, sample.hi);
    checkBorehole(params.borehole, sample.lo, sample.hi);
    const auto inHole = [&](const Vec3& x, double r)
    {
        return params.borehole.enabled
            && axisDistance(params.borehole, x) < params.borehole.radius + r;
    };
    // Decomposed: each rank cuts its own particles and keeps them, the
    // sample's part on it, with the ids a serial run gives the survivors
    // (their order by id); the bonded sample is decomposed over the same
    // boxes, and no rank holds the whole of it
    std::vector<std::int64_t> sampleIds;
    Decomposition boxes;
    if (comm)
    {
        const Particles& P = w.particles();
        std::vector<std::int64_t> mine;
        for (std::size_t i = 0; i < w.nOwned(); ++i)
        {
            if (inHole(P.x[i], P.radius[i]))
            {
                mine.push_back(P.id[i]);
            }
        }
        std::vector<char> bytes
        (
            (const char*)mine.data(),
            (const char*)(mine.data() + mine.size())
        );
        std::vector<std::int64_t> deleted;
        for (const std::vector<char>& b : comm->allGather(bytes))
        {
            const auto* id = (const std::int64_t*)b.data();
            deleted.insert(deleted.end(), id, id + b.size()/sizeof(std::int64_t));
        }
        std::sort(deleted.begin(), deleted.end());
        report.nDeleted = deleted.size();
        for (std::size_t i = 0; i < w.nOwned(); ++i)
        {
            if (inHole(P.x[i], P.radius[i]))
            {
                continue;
            }
            sample.x.push_back(P.x[i]);
            sample.radius.push_back(P.radius[i]);
            const auto below = std::lower_bound
            (
                deleted.begin(), deleted.end(), P.id[i]
            ) - deleted.begin();
            sampleIds.push_back(P.id[i] - std::int64_t(below));
        }
        boxes = w.decomposition();
    }
    else
    {
        const Particles& P = w.particles();
        for (const std::int32_t i : indexById(w))
        {
            if (inHole(P.x[i], P.radius[i]))
            {
                ++report.nDeleted;
                continue;
            }
            sample.x.push_back(P.x[i]);
            sample.radius.push_back(P.radius[i]);
        }
    }
    double nSample = double(sample.x.size());
    w.sumOverRanks(&nSample, 1);
    // The installation's world (its lists and history, and on every rank
    // its part) is done with: give its memory back before the bonded
    // sample is built beside it
    w = World(params.contact, params.bond, params.integration, params.seed);
    if (nSample == 0)
    {
        throw std::invalid_argument
        (
            "dem::genesis: the borehole deleted every particle"
        );
    }

    // The sample at rest (the installation's velocities belong to scaled
    // masses), with the true density and the case's contact model
    World out(params.contact, params.bond, params.integration, params.seed);
    addPacking(out, sample, params.packing.density, params.wallFriction);
    if (series)
    {
        for (std::size_t k = 0; k < out.particles().size(); ++k)
        {
            out.setParticleStiffness
            (
                std::int32_t(k), params.particleKn, params.particleKs
            );
        }
    }
    sample.x = std::vector<Vec3>();
    sample.radius = std::vector<double>();
    if (comm)
    {
        // the default shell: the whole sample's 2 rMax + skin + gapTolerance
        out.decomposeParts(comm, boxes, 0.0, sampleIds);
    }
    out.initialise();
    // Serial: the strengths in the pair list's order from the seed;
    // decomposed: by the pairs' ids (World::BondDraw)
    out.bondContacts();
    out.initialise();

    // ---- report ----------------------------------------------------------------
    const Particles& P = out.particles();
    report.nParticles = std::size_t(nSample);
    report.lo = sample.lo;
    report.hi = sample.hi;
    const Vec3 span = sample.hi - sample.lo;
    report.boxVolume = span.x*span.y*span.z;
    if (params.borehole.enabled)
    {
        report.holeVolume = pi*params.borehole.radius*params.borehole.radius
                           *span[int(params.borehole.axis)];
    }
    for (std::size_t i = 0; i < out.nOwned(); ++i)
    {
        const double r = P.radius[i];
        report.particleVolume += 4.0/3.0*pi*r*r*r;
    }
    double nContacts = double(out.nContacts());
    out.sumOverRanks(&report.particleVolume, 1);
    out.sumOverRanks(&nContacts, 1);
    report.porosity =
        1.0 - report.particleVolume/(report.boxVolume - report.holeVolume);
    report.nContacts = std::size_t(nContacts);
    report.nBonds = out.nBondsTotal();
    report.coordination = 2.0*double(report.nContacts)/nSample;
    report.bondsPerParticle = 2.0*double(report.nBonds)/nSample;
    report.nFloatingFinal = countFloating(out, nf);
    report.bondSeconds = secondsSince(t2);
    report.totalSeconds =
        report.packSeconds + report.installSeconds + report.bondSeconds;

    os << "sample: " << report.nParticles << " particles (" << report.nDeleted
       << " deleted for the borehole), porosity " << report.porosity
       << ", coordination " << report.coordination << ", "
       << report.nBonds << " bonds (" << report.bondsPerParticle
       << " per particle), " << report.nFloatingFinal << " with < " << nf
       << " contacts, " << report.totalSeconds << " s";
    flush();
    return out;
}

World generateSample
(
    const GenesisParameters& params,
    GenesisReport& report,
    const GenesisLog& log,
    const std::shared_ptr<Communicator>& comm
)
{
    World installed = installAssembly(params, report, log, comm);
    return bondAssembly(std::move(installed), params, report, log, comm);
}


std::string installKey(const GenesisParameters& params)
{
    std::ostringstream os;
    os.precision(17);
    auto vec = [&](const char* name, const Vec3& v)
    {
        os << name << ' ' << v.x << ' ' << v.y << ' ' << v.z << '\n';
    };
    auto num = [&](const char* name, auto v)
    {
        os << name << ' ' << v << '\n';
    };

    // 1 pack
    const PackingParameters& p = params.packing;
    vec("packing.lo", p.lo);
    vec("packing.hi", p.hi);
    num("packing.nParticles", p.nParticles);
    num("packing.rMin", p.rMin);
    num("packing.rMax", p.rMax);
    num("packing.porosity", p.porosity);
    num("packing.density", p.density);
    num("packing.modulus", p.modulus);
    num("packing.seed", p.seed);
    num("packing.relaxSteps", p.relaxSteps);
    num("packing.refinement.enabled", int(p.refinement.enabled));
    if (p.refinement.enabled)
    {
        num("packing.refinement.axis", p.refinement.axis);
        num("packing.refinement.centre0", p.refinement.centre[0]);
        num("packing.refinement.centre1", p.refinement.centre[1]);
        num("packing.refinement.radius", p.refinement.radius);
        num("packing.refinement.factor", p.refinement.factor);
    }

    // 2, 3 the installation's world
    const ContactParameters c = installContact(params);
    num("install.contact.stiffness", int(c.stiffness));
    if (c.stiffness == ContactParameters::Stiffness::series)
    {
        num("install.particleKn", params.particleKn);
        num("install.particleKs", params.particleKs);
    }
    else
    {
        num("install.contact.modulus", c.modulus);
        num("install.contact.stiffnessRatio", c.stiffnessRatio);
    }
    num("install.contact.friction", c.friction);
    num("install.contact.rollingFriction", c.rollingFriction);
    const IntegrationParameters g = installIntegration(params);
    num("install.integration.damping", g.damping);
    num("install.integration.safety", g.safety);
    num("install.integration.timeStep", g.timeStep);
    num("install.integration.skin", g.skin);
    vec("install.integration.gravity", g.gravity);
    num("install.integration.densityScaling", int(g.densityScaling));
    num("install.integration.sortInterval", g.sortInterval);
    const InstallParameters& i = params.install;
    num("install.stress", i.stress);
    num("install.tolerance", i.tolerance);
    num("install.forceRatio", i.forceRatio);
    num("install.maxSpeed", i.maxSpeed);
    num("install.minSteps", i.minSteps);
    num("install.maxSteps", i.maxSteps);
    num("install.checkInterval", i.checkInterval);
    const FloaterParameters& f = params.floaters;
    num("floaters.minContacts", f.minContacts);
    if (f.minContacts > 0)
    {
        num("floaters.growthStep", f.growthStep);
        num("floaters.maxGrowth", f.maxGrowth);
        num("floaters.maxRounds", f.maxRounds);
    }
    return os.str();
}

} // namespace dem
