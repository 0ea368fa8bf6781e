#include "dem/kernels/PairForces.hpp"
#include "dem/kernels/PairForcesLanes.hpp"
#include "dem/models/ContactKinematics.hpp"
#include "dem/models/LinearContact.hpp"

#include <cmath>
#include <utility>

namespace dem
{
namespace kernels
{

namespace
{

//- Rolling: rolling resistance on (a compile-time switch, so the plain
//  model's loop carries no trace of it)
template<bool Rolling>
std::size_t pairLoop
(
    Particles& p,
    std::vector<Pair>& pairList,
    std::vector<Vec3>& rolling,
    BondStore& bonds,
    const models::ContactStiffness& contactStiffness,
    const ContactParameters& contact,
    double momentFactor,
    double dt,
    double time,
    double eventPressure,
    std::vector<BreakEvent>& breaks
)
{
    // A local copy: the stores through the pair list cannot alias it
    const models::ContactStiffness stiffness = contactStiffness;
    const Vec3* __restrict x = p.x.data();
    const Vec3* __restrict v = p.v.data();
    const Vec3* __restrict w = p.w.data();
    const double* __restrict R = p.radius.data();
    Vec3* __restrict f = p.f.data();
    Vec3* __restrict m = p.m.data();
    const double mu = contact.friction;
    const double beta = momentFactor;
    const double muR = contact.rollingFriction;
    Vec3* __restrict mr = Rolling ? rolling.data() : nullptr;

    Pair* const pairs = pairList.data();
    const std::size_t nPairs = pairList.size();

    models::Bond* const bondRows = bonds.rows().data();
    // Flat joints: faces, element states and the face's geometry (null
    // with parallel bonds)
    const int ne = bonds.nElements();
    models::FlatJointFace* const faces = ne ? bonds.faces().data() : nullptr;
    models::ElementState* const elements =
        ne ? bonds.elements().data() : nullptr;
    const models::FaceElement* const geometry =
        ne ? bonds.faceGeometry().data() : nullptr;
    std::size_t broken = 0;
    for (std::size_t q = 0; q < nPairs; ++q)
    {
        Pair& c = pairs[q];
        const std::int32_t i = c.i, j = c.j;
        const Vec3 d = x[j] - x[i];
        const double r2 = norm2(d);
        const double cut = R[i] + R[j];
        if (c.bond < 0 && r2 >= cut*cut)
        {
            c.fs = {0, 0, 0};
            if (Rolling)
            {
                mr[q] = {0, 0, 0};
            }
            continue;
        }
        if (r2 <= 0.0)
        {
            continue;   // coincident centres: no defined normal
        }
        const models::ContactKinematics k = models::pairKinematics
        (
            d, std::sqrt(r2), R[i], R[j], v[i], w[i], v[j], w[j]
        );

        Vec3 F{0, 0, 0};
        Vec3 M{0, 0, 0};
        if (faces && c.bond >= 0)
        {
            // A flat joint: its face replaces the contact and the bond
            const std::size_t b = std::size_t(c.bond);
            const std::size_t nBreaks0 = breaks.size();
            const models::FaceUpdate u = models::updateFlatJoint
            (
                faces[b], geometry, elements + b*std::size_t(ne), ne, k,
                (w[j] - w[i])*dt, dt,
                [&](int e, models::BreakMode mode)
                {
                    breaks.push_back
                    (
                        BreakEvent
                        {
                            time, x[i] + k.armA, k.n, mode, p.id[i], p.id[j],
                            eventPressure, e, 0
                        }
                    );
                }
            );
            F = u.force;
            M = u.moment;
            models::Bond& row = bondRows[b];
            row.fn = dot(F, k.n);
            row.fs = F - row.fn*k.n;
            row.mn = dot(M, k.n);
            row.ms = M - row.mn*k.n;
            c.fs = {0, 0, 0};
            if (Rolling)
            {
                mr[q] = {0, 0, 0};
            }
            if (row.alive && u.nBonded == 0)
            {
                // The last bonded element: the bond is broken; the face
                // stays, unbonded, while any element is closed
                if (breaks.size() > nBreaks0)
                {
                    breaks.back().last = 1;
                }
                bonds.markBroken(b);
                ++broken;
                faces[b].unbonded = u.nClosed > 0 ? 1 : 0;
                if (!faces[b].unbonded)
                {
                    c.bond = -1;
                }
            }
            else if (!row.alive && u.nClosed == 0)
            {
                // An unbonded face that has opened everywhere ends: the
                // pair is an ordinary contact from now on (the row goes at
                // the next rebuild)
                faces[b].unbonded = 0;
                c.bond = -1;
            }
        }
        else if (k.gap < 0.0)
        {
            const auto [kn, ks] = stiffness.pair(i, j);
            F = models::linearContactForce(k, kn, ks, mu, dt, c.fs);
            if (Rolling && c.bond < 0)
            {
                M = models::rollingResistanceMoment
                (
                    k, R[i], R[j], kn, ks, muR, (w[j] - w[i])*dt, dt, mr[q]
                );
            }
        }
        else
        {
            c.fs = {0, 0, 0};
            if (Rolling)
            {
                mr[q] = {0, 0, 0};
            }
        }

        if (!faces && c.bond >= 0)
        {
            models::Bond& b = bondRows[c.bond];
            models::BreakMode mode;
            if (models::updateBond(b, k, (w[j] - w[i])*dt, dt, beta, mode))
            {
                breaks.push_back
                (
                    BreakEvent
                    {
                        time, x[i] + k.armA, k.n, mode,
                        p.id[i], p.id[j], eventPressure
                    }
                );
                bonds.markBroken(std::size_t(c.bond));
                c.bond = -1;
                ++broken;
            }
            else
            {
                F += b.fn*k.n + b.fs;
                M = b.mn*k.n + b.ms;
            }
        }

        f[j] += F;
        f[i] -= F;
        m[j] += cross(k.armB, F) + M;
        m[i] -= cross(k.armA, F) + M;
    }
    return broken;
}

// The same loop compiled twice: for any x86-64, and with AVX2 (three-operand
// VEX code, fewer register copies), chosen at run time. flatten inlines the
// loop and every model function into each, so the whole pass is compiled
// for its target. Both give the same results bit for bit: no FMA in the
// second. A fused multiply-add rounds otherwise, and genesis is chaotic (a
// changed last bit moves every particle), so every sample the tutorials
// build, and with it every study's reference numbers, would change with
// the CPU; a restart on another decomposition drifts with it too (flat
// joints 1.25e-2 apart after 300 steps where they stay 1e-13 apart;
// doc/performance.md).
template<bool Rolling, class... Args>
__attribute__((flatten)) std::size_t pairLoopGeneric(Args&&... args)
{
    return pairLoop<Rolling>(std::forward<Args>(args)...);
}

#if defined(__x86_64__) && defined(__GNUC__)
#define DEM_PAIR_LOOP_AVX2 1
template<bool Rolling, class... Args>
__attribute__((target("avx2"), flatten)) std::size_t pairLoopAvx2
(
    Args&&... args
)
{
    return pairLoop<Rolling>(std::forward<Args>(args)...);
}
#endif

bool cpuHasAvx2()
{
#ifdef DEM_PAIR_LOOP_AVX2
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2");
#else
    return false;
#endif
}

PairLoopCode& code()
{
    static PairLoopCode c =
        cpuHasAvx2() ? PairLoopCode::avx2 : PairLoopCode::generic;
    return c;
}

} // namespace


PairLoopCode pairLoopCode()
{
    return code();
}


bool setPairLoopCode(PairLoopCode c)
{
    if (c == PairLoopCode::avx2 && !cpuHasAvx2())
    {
        return false;
    }
    code() = c;
    return true;
}


std::size_t pairForces
(
    Particles& p,
    std::vector<Pair>& pairs,
    std::vector<Vec3>& rolling,
    BondStore& bonds,
    const models::ContactStiffness& stiffness,
    const ContactParameters& contact,
    double momentFactor,
    double dt,
    double time,
    double eventPressure,
    std::vector<BreakEvent>& breaks
)
{
    const bool withRolling =
        contact.rollingFriction > 0.0 && rolling.size() == pairs.size();
#ifdef DEM_PAIR_LOOP_AVX2
    if (code() == PairLoopCode::avx2)
    {
        if (bonds.nElements() == 0 && pairLanesCompiled())
        {
            return pairForcesLanes
            (
                p, pairs, rolling, bonds, stiffness, contact, momentFactor,
                dt, time, eventPressure, breaks
            );
        }
        return withRolling
          ? pairLoopAvx2<true>
            (
                p, pairs, rolling, bonds, stiffness, contact, momentFactor,
                dt, time, eventPressure, breaks
            )
          : pairLoopAvx2<false>
            (
                p, pairs, rolling, bonds, stiffness, contact, momentFactor,
                dt, time, eventPressure, breaks
            );
    }
#endif
    return withRolling
      ? pairLoopGeneric<true>
        (
            p, pairs, rolling, bonds, stiffness, contact, momentFactor, dt,
            time, eventPressure, breaks
        )
      : pairLoopGeneric<false>
        (
            p, pairs, rolling, bonds, stiffness, contact, momentFactor, dt,
            time, eventPressure, breaks
        );
}

} // namespace kernels
} // namespace dem
