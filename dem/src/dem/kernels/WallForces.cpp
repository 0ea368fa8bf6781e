#include "dem/kernels/WallForces.hpp"
#include "dem/models/LinearContact.hpp"

#include <algorithm>
#include <cmath>

namespace dem
{
namespace kernels
{

double wallArea(const std::vector<Wall>& walls, const Wall& W)
{
    if (W.spanA[0] >= 0 && W.spanA[1] >= 0 && W.spanB[0] >= 0 && W.spanB[1] >= 0)
    {
        const Wall& a0 = walls[W.spanA[0]];
        const Wall& a1 = walls[W.spanA[1]];
        const Wall& b0 = walls[W.spanB[0]];
        const Wall& b1 = walls[W.spanB[1]];
        return std::abs(dot(a1.point - a0.point, a0.normal))
              *std::abs(dot(b1.point - b0.point, b0.normal));
    }
    return W.area;
}


void wallForces
(
    Particles& p,
    std::vector<Wall>& walls,
    std::vector<WallPair>& wallPairs,
    const models::ContactStiffness& stiffness,
    double dt
)
{
    for (Wall& W : walls)
    {
        W.force = {0, 0, 0};
        W.normalForce = 0.0;
        W.stiffness = 0.0;
    }
    for (WallPair& c : wallPairs)
    {
        Wall& W = walls[c.wall];
        const std::int32_t i = c.p;
        const double R = p.radius[i];
        const double gap = dot(p.x[i] - W.point, W.normal) - R;
        if (gap >= 0.0)
        {
            c.fs = {0, 0, 0};
            continue;
        }
        // Body A = particle, body B = wall; n points from particle to wall
        models::ContactKinematics k;
        k.n = -W.normal;
        k.gap = gap;
        k.armA = (R + 0.5*gap)*k.n;
        const Vec3 vrel = W.velocity - p.v[i] - cross(p.w[i], k.armA);
        k.vn = dot(vrel, k.n);
        k.vt = vrel - k.vn*k.n;
        k.spin = 0.5*dot(p.w[i], k.n);
        const auto [kn, ks] = stiffness.wall(i);
        const Vec3 F = models::linearContactForce(k, kn, ks, W.friction, dt, c.fs);
        p.f[i] -= F;
        p.m[i] -= cross(k.armA, F);
        W.force += F;
        W.normalForce += dot(F, k.n);
        W.stiffness += kn;
    }
    for (Wall& W : walls)
    {
        W.stress = W.normalForce/wallArea(walls, W);
    }
}


void servoWalls(std::vector<Wall>& walls, double dt)
{
    for (Wall& W : walls)
    {
        if (W.motion != Wall::Motion::servo)
        {
            continue;
        }
        double u;
        if (W.stiffness > 0.0)
        {
            const double G = W.gain > 0.0
                ? W.gain : 0.5*wallArea(walls, W)/(W.stiffness*dt);
            u = G*(W.targetStress - W.stress);
        }
        else
        {
            u = W.targetStress > 0.0 ? W.maxSpeed : 0.0;
        }
        u = std::max(-W.maxSpeed, std::min(W.maxSpeed, u));
        W.velocity = u*W.normal;
    }
}

} // namespace kernels
} // namespace dem
