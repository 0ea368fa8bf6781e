#include "dem/procedures/Microcracks.hpp"
#include "dem/Random.hpp"
#include "dem/World.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

namespace dem
{

namespace
{
constexpr double pi = 3.14159265358979323846;

//- R^T v with R = Rz(g) Ry(b) Rx(a)
Vec3 rotateBack(const double ang[3], const Vec3& v)
{
    const double ca = std::cos(ang[0]), sa = std::sin(ang[0]);
    const double cb = std::cos(ang[1]), sb = std::sin(ang[1]);
    const double cg = std::cos(ang[2]), sg = std::sin(ang[2]);
    // Undo Z, then Y, then X
    const Vec3 z{cg*v.x + sg*v.y, -sg*v.x + cg*v.y, v.z};
    const Vec3 y{cb*z.x - sb*z.z, z.y, sb*z.x + cb*z.z};
    return {y.x, ca*y.y + sa*y.z, -sa*y.y + ca*y.z};
}
}


double Ellipsoid::normalisedRadius2(const Vec3& p) const
{
    const Vec3 u = rotateBack(angles, p - centre);
    return (u.x/a)*(u.x/a) + (u.y/b)*(u.y/b) + (u.z/c)*(u.z/c);
}


Vec3 bondCentre(const World& world, std::size_t bond)
{
    const models::Bond& b = world.bonds()[bond];
    const Particles& P = world.particles();
    const Vec3 d = P.x[b.j] - P.x[b.i];
    const double r = norm(d);
    const double gap = r - P.radius[b.i] - P.radius[b.j];
    return P.x[b.i] + ((P.radius[b.i] + 0.5*gap)/r)*d;
}


MicrocrackReport placeMicrocracks
(
    World& world, const MicrocrackParameters& params
)
{
    if (!(params.aMax > 0) || !(params.aspect > 0) || params.aspect > 1)
    {
        throw std::invalid_argument
        (
            "dem::placeMicrocracks: need aMax > 0 and 0 < aspect <= 1"
        );
    }
    if (params.clustering < 0 || params.clustering > 1)
    {
        throw std::invalid_argument
        (
            "dem::placeMicrocracks: clustering must be in [0, 1]"
        );
    }
    const Vec3 span = params.hi - params.lo;
    if (!(span.x > 0 && span.y > 0 && span.z > 0))
    {
        throw std::invalid_argument("dem::placeMicrocracks: empty box");
    }
    if (params.targetBonds > world.nBonds())
    {
        throw std::invalid_argument
        (
            "dem::placeMicrocracks: target exceeds the bonds of the sample"
        );
    }

    // Bond centres on a grid of cell aMax for the look-up
    const std::size_t nb = world.bonds().size();
    std::vector<Vec3> centre(nb);
    const double h = params.aMax;
    auto cellOf = [&](const Vec3& p, int d)
    {
        return std::int64_t(std::floor((p[d] - params.lo[d])/h));
    };
    auto key = [](std::int64_t x, std::int64_t y, std::int64_t z)
    {
        return (std::uint64_t(x + (1 << 20)) & 0x1fffff)
             | (std::uint64_t(y + (1 << 20)) & 0x1fffff) << 21
             | (std::uint64_t(z + (1 << 20)) & 0x1fffff) << 42;
    };
    std::unordered_map<std::uint64_t, std::vector<std::size_t>> grid;
    for (std::size_t k = 0; k < nb; ++k)
    {
        if (!world.bonds()[k].alive)
        {
            continue;
        }
        centre[k] = bondCentre(world, k);
        grid[key(cellOf(centre[k], 0), cellOf(centre[k], 1), cellOf(centre[k], 2))]
            .push_back(k);
    }

    Random rng(params.seed);
    MicrocrackReport rep;
    std::vector<std::pair<double, std::size_t>> inside;
    while (rep.deleted < params.targetBonds && rep.drawn < params.maxDraws)
    {
        ++rep.drawn;
        Ellipsoid e;
        if (!rep.ellipsoids.empty() && rng.uniform() < params.clustering)
        {
            const auto& parent = rep.ellipsoids
            [
                std::min
                (
                    rep.ellipsoids.size() - 1,
                    std::size_t(rng.uniform()*double(rep.ellipsoids.size()))
                )
            ];
            e.centre =
            {
                parent.centre.x + params.clusterSpread*rng.normal(),
                parent.centre.y + params.clusterSpread*rng.normal(),
                parent.centre.z + params.clusterSpread*rng.normal()
            };
        }
        else
        {
            e.centre =
            {
                rng.uniform(params.lo.x, params.hi.x),
                rng.uniform(params.lo.y, params.hi.y),
                rng.uniform(params.lo.z, params.hi.z)
            };
        }
        for (double& a : e.angles)
        {
            a = rng.uniform(0.0, pi);
        }
        // (0, aMax]: 1 - uniform() is in (0, 1]
        e.a = params.aMax*(1.0 - rng.uniform());
        e.b = params.aMax*(1.0 - rng.uniform());
        e.c = params.aspect*std::min(e.a, e.b);

        // Candidates: cells within the largest semi-axis of the centre
        const double reach = std::max(e.a, e.b);
        inside.clear();
        const std::int64_t c0[3] =
        {
            cellOf(e.centre - Vec3{reach, reach, reach}, 0),
            cellOf(e.centre - Vec3{reach, reach, reach}, 1),
            cellOf(e.centre - Vec3{reach, reach, reach}, 2)
        };
        const std::int64_t c1[3] =
        {
            cellOf(e.centre + Vec3{reach, reach, reach}, 0),
            cellOf(e.centre + Vec3{reach, reach, reach}, 1),
            cellOf(e.centre + Vec3{reach, reach, reach}, 2)
        };
        for (std::int64_t z = c0[2]; z <= c1[2]; ++z)
        for (std::int64_t y = c0[1]; y <= c1[1]; ++y)
        for (std::int64_t x = c0[0]; x <= c1[0]; ++x)
        {
            const auto it = grid.find(key(x, y, z));
            if (it == grid.end())
            {
                continue;
            }
            for (const std::size_t k : it->second)
            {
                if (!world.bonds()[k].alive)
                {
                    continue;
                }
                const double r2 = e.normalisedRadius2(centre[k]);
                if (r2 <= 1.0)
                {
                    inside.push_back({r2, k});
                }
            }
        }
        if (inside.empty())
        {
            continue;
        }
        const std::size_t need = params.targetBonds - rep.deleted;
        if (inside.size() > need)
        {
            // Shrink to hold exactly `need` bonds: scale between the
            // need-th and the next normalised radius
            std::sort(inside.begin(), inside.end());
            const double s2 = 0.5*(inside[need - 1].first + inside[need].first);
            const double s = std::sqrt(s2);
            e.a *= s;
            e.b *= s;
            e.c *= s;
            inside.resize(need);
        }
        e.deleted = inside.size();
        for (const auto& q : inside)
        {
            world.deleteBond(q.second);
            rep.deletedCentres.push_back(centre[q.second]);
        }
        rep.deleted += inside.size();
        rep.ellipsoids.push_back(e);
        ++rep.counted;
    }
    rep.targetMet = rep.deleted == params.targetBonds;
    return rep;
}

} // namespace dem
