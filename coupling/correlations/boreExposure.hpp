// boreExposure: the surface of each particle that the fluid in a borehole
// wets, as seen from the bore's axis, for the bore pressure's traction on
// the wall (SPEC 5, pressureGradient's boreholeTraction).
//
// A pure formula (no OpenFOAM, no libdem). The bore is a cylinder: a unit
// axis a through the point o, with two unit vectors e1, e2 normal to it and
// to each other, and an axial range s in [sMin, sMax] (s = (x - o) . a).
// Rays leave the axis radially, on a grid of nTheta angles and nAxial
// heights (cell centres, spacings dtheta = 2 pi/nTheta, ds = (sMax -
// sMin)/nAxial). The ray (theta, s) points along
//     e(theta) = cos(theta) e1 + sin(theta) e2
// and is stopped by the first sphere it meets, at the distance t from the
// axis. The fluid in the bore reaches exactly the surface so exposed; the
// patch of it the ray stands for covers the cylinder element t dtheta ds,
// which is the patch's projection normal to the ray (the pressure's force
// on a surface element dA of normal n has the component p dA |n . e| along
// e). So the force of a pressure p on sphere i is, radially,
//     F_i = p A_i,   A_i = sum over the rays stopped by i of t dtheta ds e
// with A_i [m^2] the exposed area vector. The tangential and axial parts
// of the pressure on a grazed surface are left out; on a sphere they
// cancel in pairs about the ray through its centre, and a pressure on a
// sphere has no moment, so F_i acts at the centre.
//
// A sphere holding the axis (its centre closer to the axis than its
// radius) stops no ray here: the caller leaves such particles (and any
// lying loose in the bore) out.
//
// Checks (tests/dem/testBoreExposure.cpp): a lone sphere far from the axis
// presents pi r^2; one behind another in the same rays presents nothing; a
// closed ring of spheres intercepts every ray.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace bpm
{
namespace correlations
{
namespace boreExposure
{

struct Bore
{
    double origin[3];   //!< a point on the axis [m]
    double axis[3];     //!< unit vector along the axis
    double e1[3];       //!< unit vector normal to the axis
    double e2[3];       //!< axis x e1
    double sMin, sMax;  //!< axial range of the rays from origin [m]
};

//- The ray grid's counts for rays no further apart than spacing [m] at
//  the distance rho [m] from the axis (at least 8 angles, 1 height)
inline void rayCounts
(
    const Bore& bore,
    const double rho,
    const double spacing,
    int& nTheta,
    int& nAxial
)
{
    const double pi = 3.14159265358979323846;
    nTheta = std::max(8, int(std::ceil(2*pi*rho/spacing)));
    nAxial = std::max(1, int(std::ceil((bore.sMax - bore.sMin)/spacing)));
}

//- The exposed area vector A[i] (3 components, normal to the axis) [m^2]
//  of each of the n spheres of centres c[i] and radii r[i]; the rays hit
//  with no sphere in front are counted in missed (those that left every
//  sphere: a gap through the whole set given)
inline void exposedAreas
(
    const Bore& bore,
    const int nTheta,
    const int nAxial,
    const std::size_t n,
    const double (*c)[3],
    const double* r,
    double (*A)[3],
    std::size_t* missed = nullptr
)
{
    const double pi = 3.14159265358979323846;
    const double dTheta = 2*pi/nTheta;
    const double ds = (bore.sMax - bore.sMin)/nAxial;

    const std::size_t nRays = std::size_t(nTheta)*std::size_t(nAxial);
    std::vector<double> tFirst(nRays, std::numeric_limits<double>::max());
    std::vector<std::size_t> who(nRays, n);

    for (std::size_t i = 0; i < n; ++i)
    {
        A[i][0] = A[i][1] = A[i][2] = 0;

        // The centre in the bore's frame: (u, v) normal to the axis, s along
        double d[3];
        for (int k = 0; k < 3; ++k)
        {
            d[k] = c[i][k] - bore.origin[k];
        }
        const double u = d[0]*bore.e1[0] + d[1]*bore.e1[1] + d[2]*bore.e1[2];
        const double v = d[0]*bore.e2[0] + d[1]*bore.e2[1] + d[2]*bore.e2[2];
        const double s =
            d[0]*bore.axis[0] + d[1]*bore.axis[1] + d[2]*bore.axis[2];
        const double rho = std::hypot(u, v), R = r[i];
        if (!(rho > R))
        {
            continue;
        }

        // The rays that can meet it: angles within asin(R/rho) of its
        // own, heights within R of its centre's
        const double theta = std::atan2(v, u), half = std::asin(R/rho);
        const long k0 = long(std::floor((theta - half)/dTheta - 0.5));
        const long k1 = long(std::ceil((theta + half)/dTheta - 0.5));
        const long j0 =
            std::max(0L, long(std::floor((s - R - bore.sMin)/ds - 0.5)));
        const long j1 = std::min
        (
            long(nAxial) - 1,
            long(std::ceil((s + R - bore.sMin)/ds - 0.5))
        );

        for (long k = k0; k <= k1; ++k)
        {
            const long kk = ((k % nTheta) + nTheta) % nTheta;
            const double th = (double(kk) + 0.5)*dTheta;
            const double ex = std::cos(th), ey = std::sin(th);
            const double along = u*ex + v*ey;
            if (along <= 0)
            {
                continue;
            }
            const double across2 = u*u + v*v - along*along;
            for (long j = j0; j <= j1; ++j)
            {
                const double dz = s - (bore.sMin + (double(j) + 0.5)*ds);
                const double q2 = across2 + dz*dz;
                if (q2 >= R*R)
                {
                    continue;
                }
                const double t = along - std::sqrt(R*R - q2);
                const std::size_t ray = std::size_t(kk)*nAxial + j;
                if (t > 0 && t < tFirst[ray])
                {
                    tFirst[ray] = t;
                    who[ray] = i;
                }
            }
        }
    }

    std::size_t nMissed = 0;
    for (long k = 0; k < nTheta; ++k)
    {
        const double th = (double(k) + 0.5)*dTheta;
        double e[3];
        for (int m = 0; m < 3; ++m)
        {
            e[m] = std::cos(th)*bore.e1[m] + std::sin(th)*bore.e2[m];
        }
        for (long j = 0; j < nAxial; ++j)
        {
            const std::size_t ray = std::size_t(k)*nAxial + j;
            const std::size_t i = who[ray];
            if (i == n)
            {
                ++nMissed;
                continue;
            }
            const double a = tFirst[ray]*dTheta*ds;
            for (int m = 0; m < 3; ++m)
            {
                A[i][m] += a*e[m];
            }
        }
    }
    if (missed)
    {
        *missed = nMissed;
    }
}

} // namespace boreExposure
} // namespace correlations
} // namespace bpm
