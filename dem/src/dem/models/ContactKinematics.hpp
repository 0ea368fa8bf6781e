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
    const Vec3 vrel = vB + cross(wB, k.armB) - vA - cross(wA, k.armA);
    k.vn = dot(vrel, k.n);
    k.vt = vrel - k.vn*k.n;
    k.spin = 0.5*dot(wA + wB, k.n);
    return k;
}

//- Carry a vector stored in the contact plane along with the plane: project
//  onto the current plane, rotate by the mean spin about n over dt, and keep
//  its length (objective incremental update, as PFC / LIGGGHTS do).
inline void rotateWithContactPlane(Vec3& s, const Vec3& n, double spinDt)
{
    const double s2 = norm2(s);
    if (s2 == 0.0)
    {
        return;
    }
    Vec3 p = s - dot(s, n)*n;
    p += spinDt*cross(n, p);
    const double p2 = norm2(p);
    if (p2 > 0.0)
    {
        p *= std::sqrt(s2/p2);
    }
    s = p;
}

} // namespace models
} // namespace dem
