#include "dem/kernels/Integration.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dem
{
namespace kernels
{

namespace
{
inline double sgn(double a) { return double((a > 0) - (a < 0)); }
}


double integrate
(
    Particles& p,
    const IntegrationParameters& integration,
    const std::vector<SymmetryPlane>& planes,
    const std::vector<Vec3>& rebuildPositions,
    double dt,
    double maxDisplacement2,
    std::size_t nParticles
)
{
    const std::size_t n = std::min(p.size(), nParticles);
    const double alpha = integration.damping;
    const Vec3 g = integration.gravity;
    const bool damp = alpha > 0.0;
    const bool sym = !planes.empty();

    Vec3* __restrict x = p.x.data();
    Vec3* __restrict v = p.v.data();
    Vec3* __restrict w = p.w.data();
    const Vec3* __restrict f = p.f.data();
    const Vec3* __restrict m = p.m.data();
    const Vec3* __restrict ff = p.fluidForce.data();
    const Vec3* __restrict fm = p.fluidMoment.data();
    const double* __restrict mass = p.mass.data();
    const double* __restrict invMass = p.invMass.data();
    const double* __restrict invI = p.invInertia.data();
    const std::uint8_t* __restrict fix = p.fixity.data();
    const Vec3* __restrict x0 = rebuildPositions.data();
    double maxD2 = maxDisplacement2;
    bool nonFinite = false;

    for (std::size_t i = 0; i < n; ++i)
    {
        if (!(fix[i] & Fixity::fixVelocity))
        {
            Vec3 F = f[i] + ff[i] + mass[i]*g;
            if (damp)
            {
                F.x -= alpha*std::abs(F.x)*sgn(v[i].x);
                F.y -= alpha*std::abs(F.y)*sgn(v[i].y);
                F.z -= alpha*std::abs(F.z)*sgn(v[i].z);
            }
            v[i] += (invMass[i]*dt)*F;
        }
        if (!(fix[i] & Fixity::fixSpin))
        {
            Vec3 M = m[i] + fm[i];
            if (damp)
            {
                M.x -= alpha*std::abs(M.x)*sgn(w[i].x);
                M.y -= alpha*std::abs(M.y)*sgn(w[i].y);
                M.z -= alpha*std::abs(M.z)*sgn(w[i].z);
            }
            w[i] += (invI[i]*dt)*M;
        }
        if (sym && p.symmetry[i])
        {
            for (std::size_t k = 0; k < planes.size(); ++k)
            {
                if (p.symmetry[i] & (1u << k))
                {
                    const Vec3& nk = planes[k].normal;
                    v[i] -= dot(v[i], nk)*nk;
                    w[i] = dot(w[i], nk)*nk;
                }
            }
        }
        x[i] += dt*v[i];
        const double d2 = norm2(x[i] - x0[i]);
        maxD2 = d2 > maxD2 ? d2 : maxD2;
        nonFinite |= (d2 != d2);
    }
    // A NaN anywhere forces the rebuild, which reports the particle
    return nonFinite ? std::numeric_limits<double>::quiet_NaN() : maxD2;
}


double moveWalls
(
    std::vector<Wall>& walls,
    const std::vector<Vec3>& point0,
    double dt,
    double wallDisplacement
)
{
    for (std::size_t k = 0; k < walls.size(); ++k)
    {
        Wall& W = walls[k];
        if (W.motion != Wall::Motion::fixed)
        {
            W.point += dt*W.velocity;
            wallDisplacement = std::max
            (
                wallDisplacement,
                std::abs(dot(W.point - point0[k], W.normal))
            );
        }
    }
    return wallDisplacement;
}

} // namespace kernels
} // namespace dem
