// Decomposition: the DEM's spatial subdomains, one per rank, as a grid of
// nx x ny x nz boxes over [lo, hi] (rank r = ix + nx (iy + ny iz)). The
// outer boxes reach to infinity, so that a particle that leaves [lo, hi]
// stays with the box at that edge, as the fluid decomposition's outer
// cells do.
#pragma once

#include "dem/Vec3.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace dem
{

struct Decomposition
{
    Vec3 lo{0, 0, 0}, hi{1, 1, 1};
    std::array<int, 3> cells{1, 1, 1};
    //- Optional: the interior planes along each axis (cells[a] - 1 of
    //  them, increasing, inside (lo, hi)); empty: equal boxes
    std::array<std::vector<double>, 3> cuts;

    int nDomains() const { return cells[0]*cells[1]*cells[2]; }

    //- The lower plane of grid slab c along axis a (c = cells[a]: hi)
    double plane(int a, int c) const
    {
        if (c <= 0)
        {
            return lo[a];
        }
        if (c >= cells[a])
        {
            return hi[a];
        }
        if (!cuts[a].empty())
        {
            return cuts[a][std::size_t(c - 1)];
        }
        const double l = lo[a], h = hi[a];
        return l + (h - l)*c/cells[a];
    }

    //- The grid index of position x along axis a (clamped into the grid)
    int cell(const Vec3& x, int a) const
    {
        const double xa = x[a];
        if (!cuts[a].empty())
        {
            // NaN (the rebuild then stops the run) goes to slab 0
            if (!(xa >= cuts[a].front()))
            {
                return 0;
            }
            return int
            (
                std::upper_bound(cuts[a].begin(), cuts[a].end(), xa)
              - cuts[a].begin()
            );
        }
        const double l = lo[a], h = hi[a];
        const double c = std::floor((xa - l)/(h - l)*cells[a]);
        if (!(c >= 0))
        {
            return 0;   // below, or NaN (the rebuild then stops the run)
        }
        return int(std::min(c, double(cells[a] - 1)));
    }

    //- The rank whose box holds x
    int owner(const Vec3& x) const
    {
        return cell(x, 0) + cells[0]*(cell(x, 1) + cells[1]*cell(x, 2));
    }

    //- Squared distance from x to rank r's box (0 inside)
    double distance2(int r, const Vec3& x) const
    {
        const int c[3] = {r % cells[0], (r/cells[0]) % cells[1], r/(cells[0]*cells[1])};
        double d2 = 0.0;
        for (int a = 0; a < 3; ++a)
        {
            const double bLo = c[a] == 0
                ? -std::numeric_limits<double>::infinity() : plane(a, c[a]);
            const double bHi = c[a] == cells[a] - 1
                ? std::numeric_limits<double>::infinity() : plane(a, c[a] + 1);
            const double xa = x[a];
            const double d = std::max({0.0, bLo - xa, xa - bHi});
            d2 += d*d;
        }
        return d2;
    }

    //- The width of the thinnest box along a divided axis, within [lo, hi]
    //  (infinity when nothing is divided)
    double thinnest() const
    {
        double w = std::numeric_limits<double>::infinity();
        for (int a = 0; a < 3; ++a)
        {
            for (int c = 0; cells[a] > 1 && c < cells[a]; ++c)
            {
                w = std::min(w, plane(a, c + 1) - plane(a, c));
            }
        }
        return w;
    }

    //- The grid of nRanks boxes over a box of the given span with the least
    //  area of the planes between them (OpenFOAM's simple method chooses
    //  its n by hand; this is the choice a caller that has none makes):
    //  2 ranks cut the longest side, 4 ranks a square box in 2 x 2 x 1.
    //  Ties go to the grid with more boxes along x, then along y.
    static std::array<int, 3> grid(int nRanks, const Vec3& span)
    {
        std::array<int, 3> best{nRanks, 1, 1};
        double bestArea = std::numeric_limits<double>::infinity();
        for (int nx = nRanks; nx >= 1; --nx)
        {
            for (int ny = nRanks/nx; ny >= 1; --ny)
            {
                if (nRanks % (nx*ny) != 0)
                {
                    continue;
                }
                const int nz = nRanks/(nx*ny);
                const double area =
                    (nx - 1)*span.y*span.z + (ny - 1)*span.x*span.z
                  + (nz - 1)*span.x*span.y;
                if (area < bestArea*(1.0 - 1e-12))
                {
                    bestArea = area;
                    best = {nx, ny, nz};
                }
            }
        }
        return best;
    }

    //- Planes that give each slab along axis a the same number of the
    //  centres x (a balanced decomposition of a sample whose particles are
    //  not spread evenly, e.g. refined around a bore). Each axis is cut
    //  on its own, so the boxes of a grid divided along several axes are
    //  balanced slab by slab, not box by box.
    static std::vector<double> balancedCuts
    (
        std::vector<double> x, int cells
    )
    {
        std::vector<double> cuts;
        if (cells < 2 || x.empty())
        {
            return cuts;
        }
        std::sort(x.begin(), x.end());
        for (int c = 1; c < cells; ++c)
        {
            const std::size_t k = x.size()*std::size_t(c)/std::size_t(cells);
            cuts.push_back(0.5*(x[k - (k > 0 ? 1 : 0)] + x[k]));
        }
        return cuts;
    }

    //- The grid of cells over the bounding box of the spheres (x, radius)
    //  widened by the largest radius (so that a flat layer has a width),
    //  with balanced: the planes at the centres' quantiles (balancedCuts).
    //  What World::decompose(comm, cells, shell, balanced) takes from a
    //  whole world's particles, for a caller that builds only its part.
    static Decomposition around
    (
        const std::vector<Vec3>& x,
        const std::vector<double>& radius,
        const std::array<int, 3>& cells,
        bool balanced
    )
    {
        Decomposition d;
        d.cells = cells;
        const std::size_t n = x.size();
        if (balanced && cells[0] > 0 && cells[1] > 0 && cells[2] > 0)
        {
            for (int a = 0; a < 3; ++a)
            {
                std::vector<double> xa(n);
                for (std::size_t i = 0; i < n; ++i)
                {
                    xa[i] = x[i][a];
                }
                d.cuts[std::size_t(a)] = balancedCuts(std::move(xa), cells[a]);
            }
        }
        if (n)
        {
            d.lo = d.hi = x[0];
            double rMax = radius[0];
            for (std::size_t i = 0; i < n; ++i)
            {
                const Vec3& c = x[i];
                d.lo = Vec3{std::min(d.lo.x, c.x), std::min(d.lo.y, c.y), std::min(d.lo.z, c.z)};
                d.hi = Vec3{std::max(d.hi.x, c.x), std::max(d.hi.y, c.y), std::max(d.hi.z, c.z)};
                rMax = std::max(rMax, radius[i]);
            }
            d.lo -= Vec3{rMax, rMax, rMax};
            d.hi += Vec3{rMax, rMax, rMax};
        }
        return d;
    }
};

} // namespace dem
