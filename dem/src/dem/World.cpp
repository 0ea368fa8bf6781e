#include "dem/World.hpp"
#include "dem/Permute.hpp"
#include "dem/kernels/Integration.hpp"
#include "dem/kernels/PairForces.hpp"
#include "dem/kernels/TimeStep.hpp"
#include "dem/kernels/WallForces.hpp"
#include "dem/models/BondStrength.hpp"
#include "dem/models/LinearContact.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace dem
{

namespace
{
constexpr double pi = 3.14159265358979323846;

//- A decomposed World changes only by stepping and the named mutators
void refuseDecomposed(bool decomposed, const char* what)
{
    if (decomposed)
    {
        throw std::logic_error
        (
            std::string("dem::World::") + what + ": not on a decomposed world"
            " (build, bond and cut the whole sample, then decompose)"
        );
    }
}



//- Spread the low 21 bits of v to every third bit (Morton code)
inline std::uint64_t spreadBits(std::uint64_t v)
{
    v &= 0x1fffffULL;
    v = (v | v << 32) & 0x1f00000000ffffULL;
    v = (v | v << 16) & 0x1f0000ff0000ffULL;
    v = (v | v << 8) & 0x100f00f00f00f00fULL;
    v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
    v = (v | v << 2) & 0x1249249249249249ULL;
    return v;
}


// Particles::forEachArray must name every array: a new one changes this
static_assert
(
    sizeof(Particles) == 16*sizeof(std::vector<double>),
    "a per-particle array was added to dem::Particles: add it to"
    " Particles::forEachArray and update this count"
);

} // namespace


World::World
(
    const ContactParameters& contact,
    const BondParameters& bond,
    const IntegrationParameters& integration,
    std::uint64_t seed
)
:
    contact_(contact),
    bond_(bond),
    integration_(integration),
    random_(seed)
{
    if (!(contact_.modulus > 0) || !(contact_.stiffnessRatio > 0))
    {
        throw std::invalid_argument("dem::World: contact modulus and kn/ks must be > 0");
    }
    if (!(bond_.modulus > 0) || !(bond_.stiffnessRatio > 0)
     || !(bond_.radiusMultiplier > 0))
    {
        throw std::invalid_argument("dem::World: bond modulus, kn/ks and lambda must be > 0");
    }
    if
    (
        !(bond_.tensileStrengthStd >= 0) || !(bond_.cohesionStd >= 0)
     || !(bond_.momentFactor >= 0 && bond_.momentFactor <= 1)
     || bond_.strengthGroups < 1
     || !(bond_.groupReduction >= 0 && bond_.groupReduction < 1)
    )
    {
        throw std::invalid_argument
        (
            "dem::World: strength std must be >= 0, momentFactor in [0, 1], "
            "strengthGroups >= 1, groupReduction in [0, 1)"
        );
    }
    if (bond_.model == BondParameters::Model::flatJoint)
    {
        const BondParameters::FlatJoint& fj = bond_.flatJoint;
        if
        (
            !(fj.gappedFraction >= 0 && fj.gappedFraction <= 1)
         || !(fj.installationGap >= 0) || !(fj.residualFriction >= 0)
        )
        {
            throw std::invalid_argument
            (
                "dem::World: flat joint gappedFraction must be in [0, 1],"
                " installationGap and residualFriction >= 0"
            );
        }
        try
        {
            bonds_.setFlatJoint(fj.radialElements, fj.angularElements);
        }
        catch (const std::invalid_argument& e)
        {
            throw std::invalid_argument(std::string("dem::World: ") + e.what());
        }
    }
    // Fails here, not at bonding, on a CoV the Weibull shape cannot give
    models::StrengthSampler
    (
        bond_.tensileStrength, bond_.tensileStrengthStd,
        bond_.strengthDistribution
    );
    models::StrengthSampler
    (
        bond_.cohesion, bond_.cohesionStd, bond_.strengthDistribution
    );
    if (integration_.damping < 0 || integration_.damping >= 1)
    {
        throw std::invalid_argument("dem::World: damping must be in [0, 1)");
    }
}


std::int32_t World::addParticle
(
    const Vec3& x, double radius, double density, const Vec3& v,
    std::uint8_t fixity
)
{
    refuseDecomposed(bool(comm_), "addParticle");
    if (!(radius > 0) || !(density > 0))
    {
        throw std::invalid_argument("dem::World::addParticle: radius and density must be > 0");
    }
    const double mass = 4.0/3.0*pi*radius*radius*radius*density;
    p_.x.push_back(x);
    p_.v.push_back(v);
    p_.w.push_back({0, 0, 0});
    p_.f.push_back({0, 0, 0});
    p_.m.push_back({0, 0, 0});
    p_.fluidForce.push_back({0, 0, 0});
    p_.fluidMoment.push_back({0, 0, 0});
    p_.radius.push_back(radius);
    p_.mass.push_back(mass);
    p_.invMass.push_back(1.0/mass);
    p_.invInertia.push_back(1.0/(0.4*mass*radius*radius));
    // Default per-particle stiffness reproduces modulus mode for equal spheres
    p_.kn.push_back(4.0*radius*contact_.modulus);
    p_.ks.push_back(4.0*radius*contact_.modulus/contact_.stiffnessRatio);
    p_.fixity.push_back(fixity);
    p_.symmetry.push_back(0);
    p_.id.push_back(nextId_++);
    radiusRangeValid_ = false;
    valid_ = false;
    sorted_ = false;
    return std::int32_t(p_.size() - 1);
}


void World::setParticleStiffness(std::int32_t i, double kn, double ks)
{
    p_.kn[i] = kn;
    p_.ks[i] = ks;
    valid_ = false;
}


void World::setRadius(std::int32_t i, double radius)
{
    const double density = p_.mass[i]/(4.0/3.0*pi*std::pow(p_.radius[i], 3));
    const double mass = 4.0/3.0*pi*radius*radius*radius*density;
    p_.radius[i] = radius;
    radiusRangeValid_ = false;
    p_.mass[i] = mass;
    p_.setTrueInertia(std::size_t(i));
    valid_ = false;
}


void World::setPosition(std::int32_t i, const Vec3& x)
{
    p_.x.at(std::size_t(i)) = x;
    valid_ = false;
}


void World::setVelocity(std::int32_t i, const Vec3& v)
{
    p_.v.at(std::size_t(i)) = v;
}


void World::setSpin(std::int32_t i, const Vec3& w)
{
    p_.w.at(std::size_t(i)) = w;
}


void World::setFixity(std::int32_t i, std::uint8_t fixity)
{
    p_.fixity.at(std::size_t(i)) = fixity;
}


void World::setFluidLoad
(
    std::int32_t i, const Vec3& force, const Vec3& moment
)
{
    p_.fluidForce.at(std::size_t(i)) = force;
    p_.fluidMoment.at(std::size_t(i)) = moment;
}


void World::freeParticles()
{
    for (std::size_t i = 0; i < p_.size(); ++i)
    {
        p_.fixity[i] = Fixity::free;
        p_.fluidForce[i] = Vec3{0, 0, 0};
        p_.fluidMoment[i] = Vec3{0, 0, 0};
    }
}


void World::setIntegration(const IntegrationParameters& integration)
{
    integration_ = integration;
    valid_ = false;
}


void World::removeWalls()
{
    walls_.clear();
    wallPairs_.clear();
    wallPoint0_.clear();
    valid_ = false;
}


std::int32_t World::addWall(const Wall& wall)
{
    Wall w = wall;
    const double len = norm(w.normal);
    if (!(len > 0))
    {
        throw std::invalid_argument("dem::World::addWall: zero normal");
    }
    w.normal *= 1.0/len;
    walls_.push_back(w);
    valid_ = false;
    return std::int32_t(walls_.size() - 1);
}


void World::addSymmetryPlane(const SymmetryPlane& plane)
{
    if (symmetryPlanes_.size() >= 8)
    {
        throw std::invalid_argument("dem::World: at most 8 symmetry planes");
    }
    SymmetryPlane s = plane;
    s.normal *= 1.0/norm(s.normal);
    symmetryPlanes_.push_back(s);
    valid_ = false;
}


std::size_t World::bondContacts()
{
    return bondContacts(comm_ ? BondDraw::byIds : BondDraw::sequence);
}


std::size_t World::bondContacts(BondDraw draw)
{
    const bool byIds = draw == BondDraw::byIds;
    if (comm_ && !byIds)
    {
        throw std::logic_error
        (
            "dem::World::bondContacts: strengths drawn in sequence on a"
            " decomposed world (the pair list's order is the decomposition's):"
            " draw them by ids"
        );
    }
    if (!valid_)
    {
        initialise();
    }
    const double tol = std::max(0.0, bond_.gapTolerance);
    std::vector<std::uint64_t> keys;
    // The radius range of the whole sample (decomposed: of every rank's
    // own particles), for the search's cutoff and the strength groups
    double range[2] =
    {
        -std::numeric_limits<double>::infinity(),
        -std::numeric_limits<double>::infinity()
    };
    for (std::size_t i = 0; i < nOwned(); ++i)
    {
        range[0] = std::max(range[0], -p_.radius[i]);
        range[1] = std::max(range[1], p_.radius[i]);
    }
    maxOverRanks(range, 2);
    const double rMin = -range[0], rMax = range[1];
    // Search with a cutoff just beyond the tolerance, then test exactly
    // (decomposed, a rank without particles makes none, collectively)
    if (!p_.x.empty())
    {
        search_.build(p_.x, p_.radius, tol + 1e-9*rMin, keys);
    }

    std::vector<models::Bond> made;
    std::vector<models::FlatJointFace> faces;
    std::vector<models::ElementState> elements;
    const std::size_t ne = std::size_t(bonds_.nElements());
    const double tanPhi = std::tan(bond_.frictionAngle);
    const models::StrengthSampler tensile
    (
        bond_.tensileStrength, bond_.tensileStrengthStd,
        bond_.strengthDistribution
    );
    const models::StrengthSampler cohesion
    (
        bond_.cohesion, bond_.cohesionStd, bond_.strengthDistribution
    );
    // By ids: each bond's generator from the pair's ids and this world's
    // state, which every rank shares
    std::uint64_t base = 0;
    for (const std::uint64_t w : random_.state())
    {
        base = Random::mix(base ^ w);
    }
    const std::vector<models::Bond>& rows = bonds_.rows();
    auto existing = rows.begin();
    for (const std::uint64_t key : keys)
    {
        const auto i = std::int32_t(key >> 32);
        const auto j = std::int32_t(key & 0xffffffffULL);
        // By ids, the bond is made from its lower-id particle A to B, as
        // on any rank and in any order, and stored (i, j) mirrored
        const bool flip = byIds && p_.id[i] > p_.id[j];
        const std::int32_t a = flip ? j : i, b = flip ? i : j;
        if (std::size_t(a) >= nOwned())
        {
            continue;   // decomposed: the rank of the lower id bonds it
        }
        const double gap = norm(p_.x[b] - p_.x[a]) - p_.radius[a] - p_.radius[b];
        if (gap > tol)
        {
            continue;
        }
        while (existing != rows.end() && pairKey(existing->i, existing->j) < key)
        {
            ++existing;
        }
        if
        (
            existing != rows.end()
         && bonds_.kept(std::size_t(existing - rows.begin()))
         && pairKey(existing->i, existing->j) == key
        )
        {
            continue;
        }
        Random own;
        if (byIds)
        {
            own.reseed(Random::mix(Random::mix(base ^ std::uint64_t(p_.id[a])) ^ std::uint64_t(p_.id[b])));
        }
        Random& rng = byIds ? own : random_;
        models::Bond bd{};
        bd.i = a;
        bd.j = b;
        models::initialiseBond
        (
            bd, p_.radius[a], p_.radius[b], bond_.radiusMultiplier,
            bond_.modulus, bond_.stiffnessRatio
        );
        drawStrengths(bd, tensile, cohesion, rMin, rMax, rng);
        bd.tanPhi = tanPhi;
        if (ne)
        {
            faces.emplace_back();
            elements.resize(elements.size() + ne);
            models::ElementState* e = elements.data() + elements.size() - ne;
            if (installFace(bd, faces.back(), e, rng) == 0)
            {
                faces.pop_back();
                elements.resize(elements.size() - ne);
                continue;
            }
            if (flip)
            {
                bonds_.mirror(bd, e);
            }
        }
        else if (flip)
        {
            bonds_.mirror(bd, nullptr);
        }
        made.push_back(bd);
    }
    bonds_.insert(made, faces, elements);
    valid_ = false;
    std::size_t nMade = made.size();
    if (comm_)
    {
        std::uint64_t n = nMade;
        comm_->sum(&n, 1);
        nMade = std::size_t(n);
    }
    return nMade;
}


bool World::addBond(std::int32_t i, std::int32_t j)
{
    refuseDecomposed(bool(comm_), "addBond");
    if (i == j)
    {
        return false;
    }
    if (i > j)
    {
        std::swap(i, j);
    }
    if (bonds_.bonded(i, j))
    {
        return false;
    }
    models::Bond b{};
    b.i = i;
    b.j = j;
    models::initialiseBond
    (
        b, p_.radius[i], p_.radius[j], bond_.radiusMultiplier,
        bond_.modulus, bond_.stiffnessRatio
    );
    // The radius range of the groups, cached: a caller may add a sample's
    // bonds one by one
    if (bond_.strengthGroups > 1 && !radiusRangeValid_)
    {
        radiusMin_ = *std::min_element(p_.radius.begin(), p_.radius.end());
        radiusMax_ = *std::max_element(p_.radius.begin(), p_.radius.end());
        radiusRangeValid_ = true;
    }
    const double rMin = radiusMin_, rMax = radiusMax_;
    drawStrengths
    (
        b,
        models::StrengthSampler
        (
            bond_.tensileStrength, bond_.tensileStrengthStd,
            bond_.strengthDistribution
        ),
        models::StrengthSampler
        (
            bond_.cohesion, bond_.cohesionStd, bond_.strengthDistribution
        ),
        rMin, rMax, random_
    );
    b.tanPhi = std::tan(bond_.frictionAngle);
    if (bonds_.flatJoint())
    {
        models::FlatJointFace face;
        std::vector<models::ElementState> e(std::size_t(bonds_.nElements()));
        if (installFace(b, face, e.data(), random_) == 0)
        {
            return false;
        }
        bonds_.insert(b, &face, e.data());
    }
    else
    {
        bonds_.insert(b);
    }
    valid_ = false;
    return true;
}


int World::installFace
(
    const models::Bond& b,
    models::FlatJointFace& face,
    models::ElementState* elements,
    Random& rng
)
{
    const BondParameters::FlatJoint& fj = bond_.flatJoint;
    const double RA = p_.radius[b.i], RB = p_.radius[b.j];
    const Vec3 d = p_.x[b.j] - p_.x[b.i];
    const double dist = norm(d);
    face.t1 = models::faceAxis((1.0/dist)*d);
    face.radius = bond_.radiusMultiplier*std::min(RA, RB);
    face.kn = bond_.modulus/(RA + RB);
    face.ks = face.kn/bond_.stiffnessRatio;
    face.sigmaC = b.sigmaC;
    face.cohesion = b.cohesion;
    face.tanPhi = b.tanPhi;
    face.friction = fj.residualFriction;
    // A bonded element is installed closed (an overlap stays as
    // compression, a gap within the bonding tolerance is closed stress
    // free); a gapped one open by the installation gap
    const double gap = dist - RA - RB;
    int nBonded = 0;
    for (int q = 0; q < bonds_.nElements(); ++q)
    {
        models::ElementState& e = elements[q];
        e = models::ElementState{};
        const bool gapped =
            fj.gappedFraction > 0 && rng.uniform() < fj.gappedFraction;
        e.bonded = gapped ? 0 : 1;
        e.gap = gapped ? std::max(gap, 0.0) + fj.installationGap : std::min(gap, 0.0);
        e.fn = e.gap < 0 ? -face.kn*face.radius*face.radius*bonds_.faceGeometry()[q].area*e.gap : 0.0;
        nBonded += e.bonded;
    }
    return nBonded;
}


void World::drawStrengths
(
    models::Bond& b,
    const models::StrengthSampler& tensile,
    const models::StrengthSampler& cohesion,
    double rMin,
    double rMax,
    Random& rng
)
{
    b.sigmaC = tensile.draw(rng);
    b.cohesion = cohesion.draw(rng);
    if (bond_.strengthGroups > 1)
    {
        const double r = std::min(p_.radius[b.i], p_.radius[b.j]);
        const double f = models::groupStrengthFactor
        (
            models::strengthGroup(r, rMin, rMax, bond_.strengthGroups),
            bond_.strengthGroups, bond_.groupReduction
        );
        b.sigmaC *= f;
        b.cohesion *= f;
    }
}


void World::breakBond(std::size_t b, models::BreakMode mode)
{
    const models::Bond& bond = bonds_.rows().at(b);
    if (!bond.alive)
    {
        return;
    }
    const std::int32_t i = bond.i, j = bond.j;
    const Vec3 d = p_.x[j] - p_.x[i];
    const double dist = norm(d);
    const Vec3 n = (1.0/dist)*d;
    // The contact point: halfway across the gap (or the overlap)
    const double arm = p_.radius[i] + 0.5*(dist - p_.radius[i] - p_.radius[j]);
    breaks_.push_back
    (
        BreakEvent
        {
            time_, p_.x[i] + arm*n, n, mode, p_.id[i], p_.id[j],
            eventPressure_
        }
    );
    orderBreaks(breaks_, breaks_.size() - 1);
    // A flat joint breaks whole: every element unbonded
    const std::size_t ne = std::size_t(bonds_.nElements());
    for (std::size_t k = b*ne; k < (b + 1)*ne; ++k)
    {
        bonds_.elements()[k].bonded = 0;
    }
    deleteBond(b);
}


void World::deleteBond(std::size_t b)
{
    const models::Bond& bond = bonds_.rows().at(b);
    if (!bond.alive)
    {
        return;
    }
    bonds_.markBroken(b);
    pairs_.unlinkBond(bond.i, bond.j);
}


std::size_t World::removeParticles(const std::vector<std::int32_t>& indices)
{
    refuseDecomposed(bool(comm_), "removeParticles");
    radiusRangeValid_ = false;
    const std::size_t n = p_.size();
    std::vector<std::int32_t> newIndex(n, 0);
    for (const std::int32_t i : indices)
    {
        if (i < 0 || std::size_t(i) >= n)
        {
            throw std::out_of_range("dem::World::removeParticles: bad index");
        }
        newIndex[i] = -1;
    }
    std::int32_t next = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        if (newIndex[i] == 0)
        {
            newIndex[i] = next++;
        }
    }
    const std::size_t removed = n - std::size_t(next);
    if (removed == 0)
    {
        return 0;
    }

    auto compact = [&](auto& a)
    {
        if (a.size() != n)
        {
            return;
        }
        std::size_t k = 0;
        for (std::size_t i = 0; i < n; ++i)
        {
            if (newIndex[i] >= 0)
            {
                a[k++] = a[i];
            }
        }
        a.resize(k);
    };
    p_.forEachArray([&](const char*, auto& a) { compact(a); });
    compact(x0_);

    // The index map is monotone, so (i, j) order is preserved
    bonds_.removeParticles(newIndex);
    pairs_.removeParticles(newIndex);
    wallPairs_.erase
    (
        std::remove_if
        (
            wallPairs_.begin(), wallPairs_.end(),
            [&](const WallPair& c) { return newIndex[c.p] < 0; }
        ),
        wallPairs_.end()
    );
    for (WallPair& c : wallPairs_)
    {
        c.p = newIndex[c.p];
    }
    valid_ = false;
    return removed;
}


void World::clearLoading()
{
    refuseDecomposed(bool(comm_), "clearLoading");
    walls_.clear();
    wallPairs_.clear();
    wallPoint0_.clear();
    symmetryPlanes_.clear();
    breaks_.clear();
    pairs_.clear();
    bonds_.endUnbondedFaces();
    bonds_.compact();
    const std::size_t n = p_.size();
    for (std::size_t i = 0; i < n; ++i)
    {
        p_.f[i] = p_.m[i] = Vec3{0, 0, 0};
        p_.fluidForce[i] = p_.fluidMoment[i] = Vec3{0, 0, 0};
        p_.setTrueInertia(i);
        p_.fixity[i] = Fixity::free;
        p_.symmetry[i] = 0;
        p_.id[i] = std::int64_t(i);
    }
    nextId_ = std::int64_t(n);
    x0_.clear();
    maxDisplacement2_ = wallDisplacement_ = 0.0;
    skin_ = dt_ = time_ = eventPressure_ = 0.0;
    nScaled_ = 0;
    stats_ = WorldStatistics();
    valid_ = sorted_ = false;
    radiusRangeValid_ = false;
}


void World::initialise()
{
    rebuild();
    // Forces of the current configuration, without increments: history
    // (shear forces, bond loads) is kept, nothing is advanced
    computeForces(0.0);
    wallForces(0.0);
    updateWallMotion();
    valid_ = true;
}


void World::reorder()
{
    const std::size_t n = p_.size();
    if (n == 0)
    {
        sorted_ = true;
        return;
    }
    const std::vector<std::int32_t> order = mortonOrder(n);
    std::vector<std::int32_t> newIndex(n);
    for (std::size_t k = 0; k < n; ++k)
    {
        newIndex[order[k]] = std::int32_t(k);
    }

    p_.forEachArray
    (
        [&](const char*, auto& a) { permute(a, order); }
    );

    // Remap interactions; swapping A and B reverses the normal, so the
    // stored shear force and bending moment (acting on B) change sign
    bonds_.renumber(newIndex);
    pairs_.renumber(newIndex);
    for (WallPair& c : wallPairs_)
    {
        c.p = newIndex[c.p];
    }
    std::sort
    (
        wallPairs_.begin(), wallPairs_.end(),
        [](const WallPair& a, const WallPair& b)
        {
            return a.p != b.p ? a.p < b.p : a.wall < b.wall;
        }
    );
    sorted_ = true;
}


std::vector<std::int32_t> World::mortonOrder(std::size_t n) const
{
    std::vector<std::int32_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    if (n == 0)
    {
        return order;
    }
    Vec3 lo = p_.x[0];
    double rSum = 0.0;
    for (std::size_t i = 0; i < n; ++i)
    {
        lo.x = std::min(lo.x, p_.x[i].x);
        lo.y = std::min(lo.y, p_.x[i].y);
        lo.z = std::min(lo.z, p_.x[i].z);
        rSum += p_.radius[i];
    }
    const double ih = 1.0/(2.0*rSum/double(n));
    std::vector<std::uint64_t> code(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        const Vec3 c = (p_.x[i] - lo)*ih;
        code[i] = spreadBits(std::uint64_t(c.x))
                | spreadBits(std::uint64_t(c.y)) << 1
                | spreadBits(std::uint64_t(c.z)) << 2;
    }
    std::stable_sort
    (
        order.begin(), order.end(),
        [&](std::int32_t a, std::int32_t b) { return code[a] < code[b]; }
    );
    return order;
}


void World::rebuild()
{
    const auto t0 = std::chrono::steady_clock::now();
    std::size_t bad = std::size_t(-1);
    for (std::size_t i = 0; i < nOwned(); ++i)
    {
        if
        (
            !std::isfinite(p_.x[i].x) || !std::isfinite(p_.x[i].y)
         || !std::isfinite(p_.x[i].z) || !std::isfinite(norm2(p_.v[i]))
        )
        {
            bad = i;
            break;
        }
    }
    if (anyRank(bad != std::size_t(-1)))
    {
        throw std::runtime_error
        (
            bad == std::size_t(-1)
          ? "dem::World: a particle of another rank has a non-finite"
            " position or velocity at t = " + std::to_string(time_) + " s"
          : "dem::World: particle id " + std::to_string(p_.id[bad])
          + " has a non-finite position or velocity at t = "
          + std::to_string(time_) + " s (time step too large for the"
            " stiffness, or a non-finite external force)"
        );
    }

    bonds_.compact();
    if (comm_)
    {
        redistribute(false);
    }
    else if
    (
        !sorted_
     || (integration_.sortInterval > 0 && stats_.rebuilds > 0
      && stats_.rebuilds % std::uint64_t(integration_.sortInterval) == 0)
    )
    {
        reorder();
    }
    const std::size_t n = p_.size();

    double rMin = n ? p_.radius[0] : std::numeric_limits<double>::max();
    for (std::size_t i = 0; i < n; ++i)
    {
        rMin = std::min(rMin, p_.radius[i]);
    }
    if (comm_)
    {
        comm_->min(&rMin, 1);
    }
    if (rMin == std::numeric_limits<double>::max())
    {
        rMin = 1.0;
    }
    skin_ = integration_.skin > 0 ? integration_.skin : 0.5*rMin;

    search_.build(p_.x, p_.radius, skin_, keys_);
    if (comm_)
    {
        // The pairs this rank computes: those whose lower-id particle is
        // its own (a ghost-ghost pair is another rank's)
        keys_.erase
        (
            std::remove_if
            (
                keys_.begin(), keys_.end(),
                [this](std::uint64_t key)
                {
                    const auto i = std::size_t(key >> 32);
                    const auto j = std::size_t(key & 0xffffffffULL);
                    return (p_.id[i] < p_.id[j] ? i : j) >= nOwned_;
                }
            ),
            keys_.end()
        );
    }

    // Merge: candidates U bonded pairs, carrying shear history over
    pairs_.merge(keys_, bonds_.rows(), contact_.rollingFriction > 0);

    // Wall candidates, ordered by (particle, wall)
    std::vector<WallPair> wp;
    wp.reserve(wallPairs_.size() + 16);
    std::size_t ow = 0;
    for (std::size_t i = 0; i < nOwned(); ++i)
    {
        for (std::size_t k = 0; k < walls_.size(); ++k)
        {
            const Wall& W = walls_[k];
            const double dist = dot(p_.x[i] - W.point, W.normal);
            if (dist < p_.radius[i] + skin_)
            {
                WallPair c{std::int32_t(i), std::int32_t(k), {0, 0, 0}};
                while
                (
                    ow < wallPairs_.size()
                 && (wallPairs_[ow].p < c.p
                  || (wallPairs_[ow].p == c.p && wallPairs_[ow].wall < c.wall))
                )
                {
                    ++ow;
                }
                if
                (
                    ow < wallPairs_.size() && wallPairs_[ow].p == c.p
                 && wallPairs_[ow].wall == c.wall
                )
                {
                    c.fs = wallPairs_[ow].fs;
                }
                wp.push_back(c);
            }
        }
    }
    wallPairs_.swap(wp);

    // Symmetry-plane contacts
    for (std::size_t i = 0; i < n; ++i)
    {
        std::uint8_t bits = 0;
        for (std::size_t k = 0; k < symmetryPlanes_.size(); ++k)
        {
            const SymmetryPlane& s = symmetryPlanes_[k];
            if (std::abs(dot(p_.x[i] - s.point, s.normal)) < p_.radius[i])
            {
                bits |= std::uint8_t(1u << k);
            }
        }
        p_.symmetry[i] = bits;
    }

    x0_ = p_.x;
    wallPoint0_.resize(walls_.size());
    for (std::size_t k = 0; k < walls_.size(); ++k)
    {
        wallPoint0_[k] = walls_[k].point;
    }
    maxDisplacement2_ = 0.0;
    wallDisplacement_ = 0.0;

    computeTimeStep();

    ++stats_.rebuilds;
    stats_.neighbourSeconds += std::chrono::duration<double>
    (
        std::chrono::steady_clock::now() - t0
    ).count();
}


void World::computeTimeStep()
{
    if (!comm_)
    {
        dt_ = kernels::timeStep
        (
            p_, contactStiffness(), pairs_.rows(), bonds_.rows(), wallPairs_,
            contact_,
            integration_, nScaled_
        );
        return;
    }
    kernels::TimeStepDecomposition d;
    d.nOwned = nOwned_;
    d.addGhostStiffness = [this](std::vector<double>& kt, std::vector<double>& kr)
    {
        addGhostValues(kt);
        addGhostValues(kr);
    };
    d.reduce = [this](double& dtMin, double& dtMax)
    {
        comm_->min(&dtMin, 1);
        comm_->max(&dtMax, 1);
    };
    dt_ = kernels::timeStep
    (
        p_, contactStiffness(), pairs_.rows(), bonds_.rows(), wallPairs_,
        contact_,
        integration_, nScaled_, &d
    );
}


void World::computeForces(double dt)
{
    const std::size_t n = p_.size();
    std::fill(p_.f.begin(), p_.f.begin() + n, Vec3{0, 0, 0});
    std::fill(p_.m.begin(), p_.m.begin() + n, Vec3{0, 0, 0});
    const std::size_t nBreaks0 = breaks_.size();
    kernels::pairForces
    (
        p_, pairs_.rows(), pairs_.rolling(), bonds_, contactStiffness(),
        contact_,
        bond_.momentFactor, dt, time_, eventPressure_, breaks_
    );
    orderBreaks(breaks_, nBreaks0);
    if (comm_)
    {
        addGhostForces();
    }
}






void World::wallForces(double dt)
{
    kernels::wallForces(p_, walls_, wallPairs_, contactStiffness(), dt);
    if (comm_ && !walls_.empty())
    {
        // Each rank has its own particles' contacts: the walls' totals
        std::vector<double> sums;
        sums.reserve(5*walls_.size());
        for (const Wall& W : walls_)
        {
            sums.insert
            (
                sums.end(),
                {W.force.x, W.force.y, W.force.z, W.normalForce, W.stiffness}
            );
        }
        sumOverRanks(sums.data(), sums.size());
        for (std::size_t k = 0; k < walls_.size(); ++k)
        {
            Wall& W = walls_[k];
            W.force = Vec3{sums[5*k], sums[5*k + 1], sums[5*k + 2]};
            W.normalForce = sums[5*k + 3];
            W.stiffness = sums[5*k + 4];
            W.stress = W.normalForce/kernels::wallArea(walls_, W);
        }
    }
}


void World::updateWallMotion()
{
    kernels::servoWalls(walls_, dt_);
}


void World::integrate(double dt)
{
    maxDisplacement2_ = kernels::integrate
    (
        p_, integration_, symmetryPlanes_, x0_, dt, maxDisplacement2_,
        nOwned()
    );
    wallDisplacement_ =
        kernels::moveWalls(walls_, wallPoint0_, dt, wallDisplacement_);
}


void World::step()
{
    // PFC's cycle: law of motion with the forces of the last evaluation, then
    // neighbours and force-displacement at the new positions, so that every
    // incremental displacement (v dt) is the one the positions just made.
    if (anyRank(!valid_))
    {
        initialise();
    }
    const double dt = dt_;
    integrate(dt);
    time_ += dt;
    // Written so that a NaN displacement also triggers the rebuild, whose
    // finiteness check then stops the run
    const double dMax = std::sqrt(maxDisplacement2_);
    const bool moved =
        !(2.0*dMax < skin_) || !(dMax + wallDisplacement_ < skin_);
    if (anyRank(moved))
    {
        rebuild();   // decomposed: sends the ghosts afresh
    }
    else if (comm_)
    {
        updateGhosts();
    }
    computeForces(dt);
    wallForces(dt);
    updateWallMotion();
    ++stats_.steps;
}


void World::run(std::uint64_t nSteps)
{
    for (std::uint64_t s = 0; s < nSteps; ++s)
    {
        step();
    }
}


std::size_t World::nContacts() const
{
    std::size_t c = 0;
    for (const Pair& q : pairs_.rows())
    {
        const double cut = p_.radius[q.i] + p_.radius[q.j];
        if (norm2(p_.x[q.j] - p_.x[q.i]) < cut*cut)
        {
            ++c;
        }
    }
    return c;
}


double World::kineticEnergy() const
{
    double e = 0.0;
    for (std::size_t i = 0; i < nOwned(); ++i)
    {
        e += 0.5*p_.mass[i]*norm2(p_.v[i])
           + 0.2*p_.mass[i]*p_.radius[i]*p_.radius[i]*norm2(p_.w[i]);
    }
    return e;
}


const WorldStatistics& World::statistics() const
{
    std::size_t b = x0_.capacity()*sizeof(Vec3);
    p_.forEachArray
    (
        [&](const char*, const auto& a) { b += a.capacity()*sizeof(a[0]); }
    );
    b += pairs_.bytes()
       + keys_.capacity()*8
       + bonds_.bytes()
       + wallPairs_.capacity()*sizeof(WallPair)
       + search_.bytes();
    // Decomposed: the exchange buffers and the ghosts' send lists
    for (const auto& v : sendBuffers_) { b += v.capacity(); }
    for (const auto& v : recvBuffers_) { b += v.capacity(); }
    for (const auto& v : ghostSend_) { b += v.capacity()*sizeof(std::int32_t); }
    stats_.bytes = b;
    return stats_;
}


std::int32_t World::indexOf(std::int64_t id) const
{
    for (std::size_t i = 0; i < p_.size(); ++i)
    {
        if (p_.id[i] == id)
        {
            return std::int32_t(i);
        }
    }
    return -1;
}

CouplingView couplingView(const Particles& p)
{
    CouplingView c;
    c.size = p.size();
    c.x = p.x.data();
    c.v = p.v.data();
    c.radius = p.radius.data();
    c.id = p.id.data();
    return c;
}


CouplingView couplingView(Particles& p)
{
    CouplingView c = couplingView(static_cast<const Particles&>(p));
    c.fluidForce = p.fluidForce.data();
    return c;
}


StepCounters World::counters() const
{
    StepCounters c;
    c.time = time_;
    c.timeStep = dt_;
    c.eventPressure = eventPressure_;
    c.skin = skin_;
    c.maxDisplacement2 = maxDisplacement2_;
    c.wallDisplacement = wallDisplacement_;
    c.nextId = nextId_;
    c.nBonds = bonds_.nIntact();
    c.nDensityScaled = nScaled_;
    c.steps = stats_.steps;
    c.rebuilds = stats_.rebuilds;
    c.valid = valid_;
    c.sorted = sorted_;
    return c;
}


WorldState World::state() const
{
    refuseDecomposed(bool(comm_), "state");
    WorldState s;
    s.contact = contact_;
    s.bond = bond_;
    s.integration = integration_;
    s.rng = random_.state();
    s.particles = p_;
    s.rebuildPositions = x0_;
    s.pairs = pairs_.rows();
    s.rolling = pairs_.rolling();
    s.bonds = bonds_.rows();
    s.faces = bonds_.faces();
    s.elements = bonds_.elements();
    s.walls = walls_;
    s.rebuildWallPoints = wallPoint0_;
    s.wallPairs = wallPairs_;
    s.symmetryPlanes = symmetryPlanes_;
    s.breaks = breaks_;
    s.counters = counters();
    return s;
}


void World::restore(WorldState&& s)
{
    refuseDecomposed(bool(comm_), "restore");
    const auto fail = [](const std::string& what)
    {
        throw std::invalid_argument("dem::World::restore: " + what);
    };
    const std::size_t np = s.particles.size();
    s.particles.forEachArray
    (
        [&](const char* name, const auto& a)
        {
            if (a.size() != np)
            {
                fail
                (
                    std::string("particle array ") + name + " has "
                  + std::to_string(a.size()) + " rows, not "
                  + std::to_string(np)
                );
            }
        }
    );
    if (s.counters.valid && s.rebuildPositions.size() != np)
    {
        fail("the rebuild positions are not one per particle");
    }
    const auto inRange = [&](std::int64_t k, std::size_t n, const char* what)
    {
        if (k < 0 || std::uint64_t(k) >= n)
        {
            fail(std::string(what) + " index " + std::to_string(k) + " out of range");
        }
    };
    for (const models::Bond& b : s.bonds)
    {
        inRange(b.i, np, "bond particle");
        inRange(b.j, np, "bond particle");
    }
    for (const Pair& c : s.pairs)
    {
        inRange(c.i, np, "pair particle");
        inRange(c.j, np, "pair particle");
        if (c.bond >= 0)
        {
            inRange(c.bond, s.bonds.size(), "pair bond");
        }
    }
    if (!s.rolling.empty() && s.rolling.size() != s.pairs.size())
    {
        fail("the rolling moments are not one per pair");
    }
    for (const WallPair& c : s.wallPairs)
    {
        inRange(c.p, np, "wall-pair particle");
        inRange(c.wall, s.walls.size(), "wall-pair wall");
    }

    // A fresh world checks the parameters; nothing here changes on a throw
    World n(s.contact, s.bond, s.integration);
    n.random_.setState(s.rng);
    n.p_ = std::move(s.particles);
    n.x0_ = std::move(s.rebuildPositions);
    n.pairs_.assign(std::move(s.pairs), std::move(s.rolling));
    try
    {
        // checks the faces and elements against the rows
        n.bonds_.assign
        (
            std::move(s.bonds), s.counters.nBonds, std::move(s.faces),
            std::move(s.elements)
        );
    }
    catch (const std::invalid_argument& e)
    {
        fail(e.what());
    }
    n.walls_ = std::move(s.walls);
    n.wallPoint0_ = std::move(s.rebuildWallPoints);
    n.wallPairs_ = std::move(s.wallPairs);
    n.symmetryPlanes_ = std::move(s.symmetryPlanes);
    n.breaks_ = std::move(s.breaks);
    n.setCounters(s.counters);
    *this = std::move(n);
}


void World::setCounters(const StepCounters& c)
{
    time_ = c.time;
    dt_ = c.timeStep;
    eventPressure_ = c.eventPressure;
    skin_ = c.skin;
    maxDisplacement2_ = c.maxDisplacement2;
    wallDisplacement_ = c.wallDisplacement;
    nextId_ = c.nextId;
    nScaled_ = c.nDensityScaled;
    stats_.steps = c.steps;
    stats_.rebuilds = c.rebuilds;
    valid_ = c.valid;
    sorted_ = c.sorted;
}

} // namespace dem
