#include "dem/procedures/Packing.hpp"
#include "dem/Random.hpp"
#include "dem/World.hpp"
#include "dem/parallel/Communicator.hpp"
#include "dem/parallel/Decomposition.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dem
{

namespace
{
constexpr double pi = 3.14159265358979323846;
inline double sphereVolume(double r) { return 4.0/3.0*pi*r*r*r; }
}


Packing packBox
(
    const PackingParameters& params,
    const std::shared_ptr<Communicator>& comm
)
{
    if (!(params.rMin > 0) || params.rMax < params.rMin)
    {
        throw std::invalid_argument("dem::packBox: need 0 < rMin <= rMax");
    }
    if (!(params.porosity > 0) || !(params.porosity < 1))
    {
        throw std::invalid_argument("dem::packBox: porosity must be in (0, 1)");
    }

    Random rng(params.seed);
    Packing pk;
    pk.lo = params.lo;
    pk.hi = params.hi;

    // Radii, uniform in [rMin, rMax]
    double vp = 0.0;
    const Vec3 span0 = params.hi - params.lo;
    const bool sizeToFit = params.nParticles > 0
        && !(span0.x > 0 && span0.y > 0 && span0.z > 0);
    const PackingRefinement& ref = params.refinement;
    std::vector<Vec3> drawn;    // centres drawn with the radii (refinement)
    if (ref.enabled)
    {
        if (params.nParticles > 0)
        {
            throw std::invalid_argument
            (
                "dem::packBox: a refinement zone needs the box filled to the"
                " porosity (nParticles 0)"
            );
        }
        if (!(ref.factor > 0) || !(ref.factor <= 1))
        {
            throw std::invalid_argument
            (
                "dem::packBox: refinement factor must be in (0, 1]"
            );
        }
        if (!(ref.radius > 0) || ref.axis < 0 || ref.axis > 2)
        {
            throw std::invalid_argument
            (
                "dem::packBox: refinement needs a radius > 0 and an axis"
                " 0, 1 or 2"
            );
        }
        if (!(span0.x > 0 && span0.y > 0 && span0.z > 0))
        {
            throw std::invalid_argument("dem::packBox: empty box");
        }
        // Each region (the zone in the box, the rest) filled to the
        // porosity on its own: a centre drawn uniformly in the box, its
        // radius from the region it falls in, until the next particle would
        // overfill that region
        auto inZone = [&](const Vec3& x)
        {
            return axisDistance(ref.axis, ref.centre, x) < ref.radius;
        };
        // The zone's share of the box's cross-section, by a midpoint rule
        // (1000 x 1000 points: 1e-3 of the zone's edge)
        const int a = transverseAxis(ref.axis, 0);
        const int b = transverseAxis(ref.axis, 1);
        const int nq = 1000;
        const double la = params.hi[a] - params.lo[a];
        const double lb = params.hi[b] - params.lo[b];
        std::size_t nIn = 0;
        Vec3 q = params.lo;
        for (int ia = 0; ia < nq; ++ia)
        {
            q[a] = params.lo[a] + (ia + 0.5)*la/nq;
            for (int ib = 0; ib < nq; ++ib)
            {
                q[b] = params.lo[b] + (ib + 0.5)*lb/nq;
                nIn += inZone(q);
            }
        }
        const double share = double(nIn)/(double(nq)*double(nq));
        const double solid = (1.0 - params.porosity)*span0.x*span0.y*span0.z;
        const double target[2] = {(1.0 - share)*solid, share*solid};
        double filled[2] = {0.0, 0.0};
        bool full[2] = {target[0] <= 0, target[1] <= 0};
        while (!(full[0] && full[1]))
        {
            const Vec3 x
            {
                rng.uniform(params.lo.x, params.hi.x),
                rng.uniform(params.lo.y, params.hi.y),
                rng.uniform(params.lo.z, params.hi.z)
            };
            const int zone = inZone(x) ? 1 : 0;
            if (full[zone])
            {
                continue;
            }
            const double r = (zone ? ref.factor : 1.0)
                *rng.uniform(params.rMin, params.rMax);
            if (filled[zone] + sphereVolume(r) > target[zone])
            {
                full[zone] = true;
                continue;
            }
            pk.radius.push_back(r);
            drawn.push_back(x);
            pk.nRefined += std::size_t(zone);
            filled[zone] += sphereVolume(r);
            vp += sphereVolume(r);
        }
    }
    else if (params.nParticles > 0)
    {
        for (std::size_t k = 0; k < params.nParticles; ++k)
        {
            const double r = rng.uniform(params.rMin, params.rMax);
            pk.radius.push_back(r);
            vp += sphereVolume(r);
        }
        if (sizeToFit)
        {
            const double L = std::cbrt(vp/(1.0 - params.porosity));
            pk.hi = pk.lo + Vec3{L, L, L};
        }
    }
    else
    {
        if (!(span0.x > 0 && span0.y > 0 && span0.z > 0))
        {
            throw std::invalid_argument("dem::packBox: empty box");
        }
        const double target = (1.0 - params.porosity)*span0.x*span0.y*span0.z;
        for (;;)
        {
            const double r = rng.uniform(params.rMin, params.rMax);
            if (vp + sphereVolume(r) > target)
            {
                break;
            }
            pk.radius.push_back(r);
            vp += sphereVolume(r);
        }
    }
    const Vec3 span = pk.hi - pk.lo;
    if (2.0*params.rMax >= std::min(span.x, std::min(span.y, span.z)))
    {
        throw std::invalid_argument("dem::packBox: box smaller than a particle");
    }

    // Random centres, then growth from half size in stages. Density is
    // scaled as 1/R^2 while packing (m ~ R, k ~ R) so that every particle
    // relaxes at the same rate whatever the radius ratio.
    const std::size_t n = pk.radius.size();
    ContactParameters contact;
    contact.modulus = params.modulus;
    contact.friction = 0.0;
    BondParameters bond;
    IntegrationParameters integ;
    integ.damping = 0.7;
    integ.safety = 0.5;
    World world(contact, bond, integ, params.seed);

    const double s0 = 0.5;
    const int nStage = 6;
    const auto scale = [&](int stage)
    {
        return std::min(1.0, s0 + (1.0 - s0)*double(stage)/nStage);
    };
    // Every centre is drawn on every rank (one sequence); decomposed, each
    // rank then builds only the particles of its box, with their radii of
    // the first growth, as the whole world decomposed after it would
    // hold them (the boxes those of its centres and first-growth radii)
    std::vector<Vec3> centres(n);
    for (std::size_t k = 0; k < n; ++k)
    {
        const double r = pk.radius[k];
        const double rs = s0*r;
        Vec3 x;
        if (drawn.empty())
        {
            x = Vec3
            {
                rng.uniform(pk.lo.x + rs, pk.hi.x - rs),
                rng.uniform(pk.lo.y + rs, pk.hi.y - rs),
                rng.uniform(pk.lo.z + rs, pk.hi.z - rs)
            };
        }
        else
        {
            // the drawn centre, moved inside the walls by its reduced radius
            x = Vec3
            {
                std::min(std::max(drawn[k].x, pk.lo.x + rs), pk.hi.x - rs),
                std::min(std::max(drawn[k].y, pk.lo.y + rs), pk.hi.y - rs),
                std::min(std::max(drawn[k].z, pk.lo.z + rs), pk.hi.z - rs)
            };
        }
        centres[k] = x;
    }
    const auto add = [&](std::size_t k)
    {
        const double r = pk.radius[k];
        const double rho = params.density*(params.rMin/r)*(params.rMin/r);
        return world.addParticle(centres[k], s0*r, rho);
    };
    Decomposition boxes;
    std::vector<std::int64_t> ids;
    if (comm)
    {
        std::vector<double> r1(n);
        for (std::size_t k = 0; k < n; ++k)
        {
            r1[k] = scale(1)*pk.radius[k];
        }
        boxes = Decomposition::around
        (
            centres, r1, Decomposition::grid(comm->size(), pk.hi - pk.lo), true
        );
        for (std::size_t k = 0; k < n; ++k)
        {
            if (boxes.owner(centres[k]) == comm->rank())
            {
                world.setRadius(add(k), r1[k]);
                ids.push_back(std::int64_t(k));
            }
        }
    }
    else
    {
        for (std::size_t k = 0; k < n; ++k)
        {
            add(k);
        }
    }
    std::vector<Vec3>().swap(centres);
    addPacking(world, Packing{{}, {}, pk.lo, pk.hi, 0.0, 0}, 1.0, 0.0);
    const auto grow = [&](int stage)
    {
        const double s = scale(stage);
        const Particles& P = world.particles();
        for (std::size_t i = 0; i < world.nOwned(); ++i)
        {
            // radius by persistent id (indices are re-sorted); decomposed,
            // the ghosts take theirs at the rebuild this causes
            world.setRadius(std::int32_t(i), s*pk.radius[std::size_t(P.id[i])]);
        }
    };
    if (comm)
    {
        // Decomposed after the first growth, so that its Morton order (by
        // the mean radius) is the serial run's first; the shell of the
        // full-size particles (the default skin, half the smallest radius,
        // is smaller while they are small)
        const auto rr = std::minmax_element(pk.radius.begin(), pk.radius.end());
        const double shell = 2.0*(*rr.second) + 0.5*(*rr.first);
        world.decomposeParts(comm, boxes, shell, ids);
    }
    else
    {
        grow(1);
    }
    for (int stage = 1; stage <= nStage + 2; ++stage)
    {
        if (stage > 1)
        {
            grow(stage);
        }
        world.run(std::uint64_t(params.relaxSteps));
    }

    // Every centre by id on every rank (decomposed: each rank's own, all
    // gathered, 32 bytes a particle)
    pk.x.assign(n, Vec3{0, 0, 0});
    const Particles& P = world.particles();
    if (comm)
    {
        std::vector<char> mine;
        mine.reserve(world.nOwned()*(sizeof(std::int64_t) + sizeof(Vec3)));
        ByteWriter w(mine);
        for (std::size_t i = 0; i < world.nOwned(); ++i)
        {
            w.put(P.id[i]);
            w.put(P.x[i]);
        }
        for (const std::vector<char>& b : comm->allGather(mine))
        {
            ByteReader r(b);
            while (!r.done())
            {
                const auto id = r.get<std::int64_t>();
                pk.x[std::size_t(id)] = r.get<Vec3>();
            }
        }
    }
    else
    {
        for (std::size_t i = 0; i < n; ++i)
        {
            pk.x[std::size_t(P.id[i])] = P.x[i];
        }
    }
    pk.porosity = 1.0 - vp/(span.x*span.y*span.z);
    return pk;
}


void addPacking
(
    World& world, const Packing& packing, double density, double wallFriction
)
{
    for (std::size_t k = 0; k < packing.x.size(); ++k)
    {
        world.addParticle(packing.x[k], packing.radius[k], density);
    }
    const std::int32_t base = std::int32_t(world.walls().size());
    const Vec3 lo = packing.lo, hi = packing.hi;
    for (int k = 0; k < nBoxWalls; ++k)
    {
        const BoxWall which = BoxWall(k);
        const int axis = k/2;
        Wall W;
        W.point = which == lowerWall(axis) ? lo : hi;
        W.normal = boxWallNormal(which);
        W.friction = wallFriction;
        // The loaded area: the distances between the walls across the
        // other two axes
        const int a = (axis + 1) % 3, b = (axis + 2) % 3;
        W.spanA[0] = base + int(wallIndex(lowerWall(a)));
        W.spanA[1] = base + int(wallIndex(upperWall(a)));
        W.spanB[0] = base + int(wallIndex(lowerWall(b)));
        W.spanB[1] = base + int(wallIndex(upperWall(b)));
        world.addWall(W);
    }
}

} // namespace dem
