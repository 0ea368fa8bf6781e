#include "dem/analysis/Dui.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace dem
{
namespace analysis
{

namespace
{

//- The DUI over the axes with use[d] (3: sub-cubes, 8^n; 2: sub-squares,
//  4^n, the other axis not looked at)
DuiResult uniformityIndex
(
    const std::vector<Vec3>& points, const Vec3& x0, double L, int nMax,
    const bool use[3]
)
{
    if (nMax < 0 || nMax > 20)
    {
        throw std::invalid_argument("DUI: nMax must be in [0, 20]");
    }
    if (!(L > 0))
    {
        throw std::invalid_argument("DUI: cube side must be > 0");
    }
    DuiResult r;
    const std::int64_t cells = std::int64_t(1) << nMax;
    std::vector<std::uint64_t> code;
    code.reserve(points.size());
    for (const Vec3& p : points)
    {
        std::int64_t c[3];
        bool inside = true;
        for (int d = 0; d < 3; ++d)
        {
            if (!use[d])
            {
                c[d] = 0;
                continue;
            }
            const double u = (p[d] - x0[d])/L;
            if (!(u >= 0.0 && u <= 1.0))
            {
                inside = false;
                break;
            }
            c[d] = std::min(cells - 1, std::int64_t(std::floor(u*double(cells))));
        }
        if (!inside)
        {
            ++r.nOutside;
            continue;
        }
        code.push_back
        (
            std::uint64_t(c[0]) | std::uint64_t(c[1]) << 21
          | std::uint64_t(c[2]) << 42
        );
    }
    r.nPoints = code.size();

    r.f.resize(nMax + 1);
    r.f0.resize(nMax + 1);
    r.g.resize(nMax + 1);
    std::vector<std::uint64_t> level;
    for (int n = 0; n <= nMax; ++n)
    {
        const int s = nMax - n;
        const std::uint64_t m = 0x1fffffULL;
        level.resize(code.size());
        for (std::size_t k = 0; k < code.size(); ++k)
        {
            const std::uint64_t c = code[k];
            level[k] = ((c & m) >> s) | (((c >> 21) & m) >> s) << 21
                     | ((c >> 42) >> s) << 42;
        }
        std::sort(level.begin(), level.end());
        r.g[n] = std::size_t(std::unique(level.begin(), level.end()) - level.begin());
        const double cubes =
            std::pow(double(1 << (int(use[0]) + int(use[1]) + int(use[2]))), n);
        r.f[n] = double(r.g[n])/cubes;
        r.f0[n] = 1.0/cubes;
    }
    if (nMax == 0 || r.nPoints == 0)
    {
        r.dui = 0.0;   // a single level carries no information
        return r;
    }
    double num = 0.0, den = 0.0;
    for (int n = 0; n < nMax; ++n)
    {
        num += 0.5*((r.f[n] - r.f0[n]) + (r.f[n + 1] - r.f0[n + 1]));
        den += 0.5*((1.0 - r.f0[n]) + (1.0 - r.f0[n + 1]));
    }
    r.dui = num/den;
    return r;
}

} // namespace


DuiResult distributionUniformityIndex
(
    const std::vector<Vec3>& points, const Vec3& x0, double L, int nMax
)
{
    const bool use[3] = {true, true, true};
    return uniformityIndex(points, x0, L, nMax, use);
}


DuiResult planarUniformityIndex
(
    const std::vector<Vec3>& points, const Vec3& x0, double L, int axis,
    int nMax
)
{
    if (axis < 0 || axis > 2)
    {
        throw std::invalid_argument("DUI: the planar axis must be 0, 1 or 2");
    }
    bool use[3] = {true, true, true};
    use[axis] = false;
    return uniformityIndex(points, x0, L, nMax, use);
}


void boundingCube(const std::vector<Vec3>& points, Vec3& x0, double& L)
{
    if (points.empty())
    {
        x0 = {0, 0, 0};
        L = 0.0;
        return;
    }
    Vec3 lo = points[0], hi = points[0];
    for (const Vec3& p : points)
    {
        for (int d = 0; d < 3; ++d)
        {
            lo[d] = std::min(lo[d], p[d]);
            hi[d] = std::max(hi[d], p[d]);
        }
    }
    x0 = lo;
    L = std::max(hi.x - lo.x, std::max(hi.y - lo.y, hi.z - lo.z));
}


std::vector<Vec3> mirrorPoints
(
    const std::vector<Vec3>& points,
    const std::vector<Vec3>& planePoints,
    const std::vector<Vec3>& planeNormals
)
{
    std::vector<Vec3> out = points;
    for (std::size_t k = 0; k < planePoints.size(); ++k)
    {
        const Vec3 n = (1.0/norm(planeNormals[k]))*planeNormals[k];
        const std::size_t m = out.size();
        for (std::size_t i = 0; i < m; ++i)
        {
            const double d = dot(out[i] - planePoints[k], n);
            out.push_back(out[i] - (2.0*d)*n);
        }
    }
    return out;
}

} // namespace analysis
} // namespace dem
