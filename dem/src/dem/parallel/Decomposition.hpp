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

namespace dem
{

struct Decomposition
{
    Vec3 lo{0, 0, 0}, hi{1, 1, 1};
    std::array<int, 3> cells{1, 1, 1};

    int nDomains() const { return cells[0]*cells[1]*cells[2]; }

    //- The grid index of position x along axis a (clamped into the grid)
    int cell(const Vec3& x, int a) const
    {
        const double l = component(lo, a), h = component(hi, a);
        const double c = std::floor((component(x, a) - l)/(h - l)*cells[a]);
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
            const double l = component(lo, a), h = component(hi, a);
            const double w = (h - l)/cells[a];
            const double bLo = c[a] == 0
                ? -std::numeric_limits<double>::infinity() : l + c[a]*w;
            const double bHi = c[a] == cells[a] - 1
                ? std::numeric_limits<double>::infinity() : l + (c[a] + 1)*w;
            const double xa = component(x, a);
            const double d = std::max({0.0, bLo - xa, xa - bHi});
            d2 += d*d;
        }
        return d2;
    }

    //- The width of the thinnest box along a divided axis (infinity when
    //  nothing is divided)
    double thinnest() const
    {
        double w = std::numeric_limits<double>::infinity();
        for (int a = 0; a < 3; ++a)
        {
            if (cells[a] > 1)
            {
                w = std::min(w, (component(hi, a) - component(lo, a))/cells[a]);
            }
        }
        return w;
    }

    static double component(const Vec3& v, int a)
    {
        return a == 0 ? v.x : (a == 1 ? v.y : v.z);
    }
};

} // namespace dem
