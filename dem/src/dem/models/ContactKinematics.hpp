// ContactKinematics: geometry and relative motion at a contact point, shared
// by the linear contact model and the parallel bond so that a bonded contact
// is evaluated once per step.
//
// Convention: body A (index i) and body B (index j, or a wall); the unit normal
// n points from A to B; every force and moment stored for an interaction is
// the one acting on B (A receives the opposite).
#pragma once

#include "dem/Vec3.hpp"

namespace dem
{
namespace models
{

struct ContactKinematics
{
    Vec3 n;        //!< unit normal A -> B
    double gap;    //!< surface separation [m] (negative: overlap)
    Vec3 armA;     //!< contact point minus centre of A [m]
    Vec3 armB;     //!< contact point minus centre of B [m]
    double vn;     //!< normal relative velocity of B w.r.t. A [m/s] (> 0 opening)
    Vec3 vt;       //!< tangential relative velocity [m/s]
    double spin;   //!< mean spin about n, (wA + wB).n / 2 [rad/s]
};

//- Kinematics of a sphere pair; d = xB - xA with distance r > 0
inline ContactKinematics pairKinematics
(
    const Vec3& d, double r, double RA, double RB,
    const Vec3& vA, const Vec3& wA, const Vec3& vB, const Vec3& wB
)
{
    ContactKinematics k;
    k.n = (1.0/r)*d;
    k.gap = r - RA - RB;
    // Contact point halfway across the overlap (or gap)
    const double la = RA + 0.5*k.gap;
    const double lb = RB + 0.5*k.gap;
    k.armA = la*k.n;
    k.armB = -lb*k.n;
    // vB + wB x armB - vA - wA x armA, the arms being along n: one cross
    const Vec3 vrel = vB - vA - cross(la*wA + lb*wB, k.n);
    k.vn = dot(vrel, k.n);
    k.vt = vrel - k.vn*k.n;
    k.spin = 0.5*dot(wA + wB, k.n);
    return k;
}

//- Carry a vector stored in the contact plane along with the plane: project
//  onto the current plane, rotate by the mean spin about n over dt, and keep
//  its length (objective incremental update, as PFC / LIGGGHTS do).
//
//  With sn = s.n, the projection has |p|^2 = |s|^2 - sn^2 and the turn
//  p += spinDt n x p multiplies it by 1 + spinDt^2, so the factor that
//  restores |s| is f = (1 - x)^(-1/2) (1 + y)^(-1/2), x = sn^2/|s|^2,
//  y = spinDt^2. In a step both are tiny (the plane turns by ~1e-7 rad), so
//  f is its series to second order, 1 + (x - y)/2 + 3 (x^2 + y^2)/8 - x y/4,
//  whose truncation (below 1e-18 for x, y <= 1e-6) is under the rounding
//  of the square root it replaces; a larger turn takes the square root.
inline void rotateWithContactPlane(Vec3& s, const Vec3& n, double spinDt)
{
    const double s2 = norm2(s);
    if (s2 == 0.0)
    {
        return;
    }
    const double sn = dot(s, n);
    Vec3 p = s - sn*n;
    p += spinDt*cross(n, p);
    const double sn2 = sn*sn;
    const double y = spinDt*spinDt;
    constexpr double small = 1e-6;
    if (sn2 <= small*s2 && y <= small)
    {
        const double x = sn2/s2;
        p *= 1.0 + 0.5*(x - y) + 0.375*(x*x + y*y) - 0.25*x*y;
    }
    else
    {
        const double p2 = norm2(p);
        if (p2 > 0.0)
        {
            p *= std::sqrt(s2/p2);
        }
    }
    s = p;
}

} // namespace models
} // namespace dem
