#include "dem/kernels/PairForcesLanes.hpp"

#include <cstddef>
#include <cstdint>

// The lanes are compiled where GCC targets x86-64 without FMA in the whole
// library: with -march=native (BPMFOAM_NATIVE) the scalar loop itself may
// fuse, and the lanes could not round as it does, so that build runs the
// scalar loop.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) \
 && !defined(__FMA__)
#define DEM_PAIR_LANES 1
#include <immintrin.h>
#endif

namespace dem
{
namespace kernels
{

bool pairLanesCompiled()
{
#ifdef DEM_PAIR_LANES
    return true;
#else
    return false;
#endif
}

#ifndef DEM_PAIR_LANES

std::size_t pairForcesLanes
(
    Particles&, std::vector<Pair>&, std::vector<Vec3>&, BondStore&,
    const models::ContactStiffness&, const ContactParameters&, double,
    double, double, double, std::vector<BreakEvent>&
)
{
    return 0;   // not compiled: pairForces never calls it (pairLanesCompiled)
}

#else

namespace
{

// Outside the AVX2 region: the break log's std::vector code is the one
// compiled for any x86-64
__attribute__((noinline)) void logBreak
(
    std::vector<BreakEvent>& breaks, const BreakEvent& e
)
{
    breaks.push_back(e);
}

// The rows the lanes load four doubles at a time from
static_assert(offsetof(Pair, fs) == 16, "Pair: fs after the indices");
static_assert
(
    offsetof(models::Bond, ms) == offsetof(models::Bond, fs) + 24
 && offsetof(models::Bond, fn) == offsetof(models::Bond, fs) + 48
 && offsetof(models::Bond, mn) == offsetof(models::Bond, fs) + 56,
    "Bond: fs, ms, fn, mn in a row"
);
static_assert
(
    offsetof(models::Bond, ksA) == offsetof(models::Bond, knA) + 8
 && offsetof(models::Bond, knI) == offsetof(models::Bond, knA) + 16
 && offsetof(models::Bond, ksJ) == offsetof(models::Bond, knA) + 24
 && offsetof(models::Bond, invArea) == offsetof(models::Bond, knA) + 32
 && offsetof(models::Bond, rbOverI) == offsetof(models::Bond, knA) + 40
 && offsetof(models::Bond, rbOverJ) == offsetof(models::Bond, knA) + 48
 && offsetof(models::Bond, sigmaC) == offsetof(models::Bond, knA) + 56
 && offsetof(models::Bond, cohesion) == offsetof(models::Bond, knA) + 64
 && offsetof(models::Bond, tanPhi) == offsetof(models::Bond, knA) + 72,
    "Bond: the stiffnesses and strengths in a row"
);

//- The candidates of one block of the pair list that interact
constexpr std::size_t blockSize = 256;

} // namespace


#pragma GCC push_options
#pragma GCC target("avx2")

namespace
{

//- Four lanes of doubles; + - * / on them are GCC's vector operations
//  (one IEEE operation per lane, as the scalar code's)
using D = __m256d;

//- Four lanes of a 3-vector
struct V
{
    D x, y, z;
};

inline D bc(double a) { return _mm256_set1_pd(a); }

inline V operator+(const V& a, const V& b)
{
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
inline V operator-(const V& a, const V& b)
{
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
// s*a as Vec3's operator*(double, Vec3): {s*a.x, s*a.y, s*a.z}
inline V operator*(D s, const V& a)
{
    return {s*a.x, s*a.y, s*a.z};
}
// Vec3's dot: (a.x*b.x + a.y*b.y) + a.z*b.z
inline D dot(const V& a, const V& b)
{
    return a.x*b.x + a.y*b.y + a.z*b.z;
}
inline V cross(const V& a, const V& b)
{
    return {a.y*b.z - a.z*b.y, a.z*b.x - a.x*b.z, a.x*b.y - a.y*b.x};
}
inline D norm2(const V& a) { return dot(a, a); }

//- Lane-wise choice: t where mask, else f
inline D sel(D mask, D t, D f) { return _mm256_blendv_pd(f, t, mask); }
inline V sel(D mask, const V& t, const V& f)
{
    return {sel(mask, t.x, f.x), sel(mask, t.y, f.y), sel(mask, t.z, f.z)};
}

inline D cmpEq(D a, D b) { return _mm256_cmp_pd(a, b, _CMP_EQ_OQ); }
inline D cmpLt(D a, D b) { return _mm256_cmp_pd(a, b, _CMP_LT_OQ); }
inline D cmpGt(D a, D b) { return _mm256_cmp_pd(a, b, _CMP_GT_OQ); }
inline D cmpGe(D a, D b) { return _mm256_cmp_pd(a, b, _CMP_GE_OQ); }
inline D andMask(D a, D b) { return _mm256_and_pd(a, b); }
inline D andNotMask(D a, D b) { return _mm256_andnot_pd(a, b); }  // !a & b
inline D orMask(D a, D b) { return _mm256_or_pd(a, b); }
inline int lanes(D mask) { return _mm256_movemask_pd(mask); }

inline D absLanes(D a)
{
    return _mm256_andnot_pd(_mm256_set1_pd(-0.0), a);
}

//- Rows r0..r3 (four doubles each) to columns c0..c3 in place
inline void transpose(D& r0, D& r1, D& r2, D& r3)
{
    const D t0 = _mm256_unpacklo_pd(r0, r1);
    const D t1 = _mm256_unpackhi_pd(r0, r1);
    const D t2 = _mm256_unpacklo_pd(r2, r3);
    const D t3 = _mm256_unpackhi_pd(r2, r3);
    r0 = _mm256_permute2f128_pd(t0, t2, 0x20);
    r1 = _mm256_permute2f128_pd(t1, t3, 0x20);
    r2 = _mm256_permute2f128_pd(t0, t2, 0x31);
    r3 = _mm256_permute2f128_pd(t1, t3, 0x31);
}

//- The three doubles at a0..a3 as one V (reads no fourth double)
inline V load3(const double* a0, const double* a1, const double* a2,
    const double* a3)
{
    const __m256i m = _mm256_set_epi64x(0, -1, -1, -1);
    D r0 = _mm256_maskload_pd(a0, m);
    D r1 = _mm256_maskload_pd(a1, m);
    D r2 = _mm256_maskload_pd(a2, m);
    D r3 = _mm256_maskload_pd(a3, m);
    transpose(r0, r1, r2, r3);
    return {r0, r1, r2};
}

inline V load3(const Vec3* a, const std::int32_t* k)
{
    return load3(&a[k[0]].x, &a[k[1]].x, &a[k[2]].x, &a[k[3]].x);
}

//- A V's lanes to arrays
struct Lanes3
{
    alignas(32) double x[4];
    alignas(32) double y[4];
    alignas(32) double z[4];

    void store(const V& a)
    {
        _mm256_store_pd(x, a.x);
        _mm256_store_pd(y, a.y);
        _mm256_store_pd(z, a.z);
    }
    Vec3 operator[](int l) const { return {x[l], y[l], z[l]}; }
};

//- ContactKinematics.hpp's rotateWithContactPlane in lanes. A lane the
//  scalar code returns early from divides by 1, not by its p2 of 0: no lane
//  raises a floating-point exception the scalar code does not (OpenFOAM
//  traps division by zero and invalid operations, FOAM_SIGFPE).
inline V rotateWithContactPlane(const V& s, const V& n, D spinDt)
{
    const D zero = _mm256_setzero_pd();
    const D s2 = norm2(s);
    V p = s - dot(s, n)*n;
    p = p + spinDt*cross(n, p);
    const D p2 = norm2(p);
    const D turned = cmpGt(p2, zero);
    const D scale = _mm256_sqrt_pd(s2/sel(turned, p2, bc(1.0)));
    const V q{p.x*scale, p.y*scale, p.z*scale};
    return sel(cmpEq(s2, zero), s, sel(turned, q, p));
}

} // namespace


// Compiled for AVX2 (the region's target), called only where the CPU has it
std::size_t pairForcesLanes
(
    Particles& p,
    std::vector<Pair>& pairList,
    std::vector<Vec3>& rolling,
    BondStore& bonds,
    const models::ContactStiffness& stiffness,
    const ContactParameters& contact,
    double momentFactor,
    double dtIn,
    double time,
    double eventPressure,
    std::vector<BreakEvent>& breaks
)
{
    const Vec3* __restrict x = p.x.data();
    const Vec3* __restrict v = p.v.data();
    const Vec3* __restrict w = p.w.data();
    const double* __restrict R = p.radius.data();
    Vec3* __restrict f = p.f.data();
    Vec3* __restrict m = p.m.data();
    Pair* const pairs = pairList.data();
    const std::size_t nPairs = pairList.size();
    models::Bond* const bondRows = bonds.rows().data();
    // Rolling resistance (unbonded contacts' moments, one per pair)
    const bool rollingOn =
        contact.rollingFriction > 0.0 && rolling.size() == nPairs;
    Vec3* __restrict mr = rollingOn ? rolling.data() : nullptr;
    const D muR = bc(contact.rollingFriction);

    // Lanes without a bond read this row (their results are not kept)
    models::Bond spare{};
    const bool series = stiffness.series();
    const D dt = bc(dtIn);
    const D mu = bc(contact.friction);
    const D beta = bc(momentFactor);
    const D Ec = bc(stiffness.modulus());
    const D ksPerKn = bc(stiffness.shearPerNormal());
    const D zero = _mm256_setzero_pd();
    const D half = bc(0.5);
    const D one = bc(1.0);

    std::size_t broken = 0;
    std::int32_t active[blockSize + 4];
    for (std::size_t q0 = 0; q0 < nPairs; q0 += blockSize)
    {
        const std::size_t q1 =
            q0 + blockSize < nPairs ? q0 + blockSize : nPairs;

        // The candidates the scalar loop skips, as it skips them
        std::size_t nActive = 0;
        for (std::size_t q = q0; q < q1; ++q)
        {
            Pair& c = pairs[q];
            const Vec3 d = x[c.j] - x[c.i];
            const double r2 = norm2(d);
            const double cut = R[c.i] + R[c.j];
            if (c.bond < 0 && r2 >= cut*cut)
            {
                c.fs = {0, 0, 0};
                if (rollingOn)
                {
                    mr[q] = {0, 0, 0};
                }
            }
            else if (!(r2 <= 0.0))
            {
                active[nActive++] = std::int32_t(q);
            }
        }

        for (std::size_t g = 0; g < nActive; g += 4)
        {
            const int nl = nActive - g < 4 ? int(nActive - g) : 4;
            std::int32_t qs[4], I[4], J[4], B[4];
            for (int l = 0; l < 4; ++l)
            {
                // Lanes past the block's end repeat its last pair, unkept
                qs[l] = active[g + (l < nl ? l : nl - 1)];
                const Pair& c = pairs[qs[l]];
                I[l] = c.i;
                J[l] = c.j;
                B[l] = c.bond;
            }

            // ContactKinematics.hpp's pairKinematics
            const V xA = load3(x, I);
            const V xB = load3(x, J);
            const V vA = load3(v, I);
            const V vB = load3(v, J);
            const V wA = load3(w, I);
            const V wB = load3(w, J);
            const D RA = _mm256_set_pd(R[I[3]], R[I[2]], R[I[1]], R[I[0]]);
            const D RB = _mm256_set_pd(R[J[3]], R[J[2]], R[J[1]], R[J[0]]);

            const V d = xB - xA;
            const D r = _mm256_sqrt_pd(norm2(d));
            const V n = (one/r)*d;
            const D gap = r - RA - RB;
            const D la = RA + half*gap;
            const D lb = RB + half*gap;
            const V armA = la*n;
            const V armB = (-lb)*n;
            const V vrel = vB + cross(wB, armB) - vA - cross(wA, armA);
            const D vn = dot(vrel, n);
            const V vt = vrel - vn*n;
            const D spin = half*dot(wA + wB, n);
            const D spinDt = spin*dt;
            // The relative rotation over the step and its part in the
            // contact plane (rolling resistance and the bond's bending)
            const V dTheta = dt*(wB - wA);
            const D dThn = dot(dTheta, n);
            const V dThs = dTheta - dThn*n;

            // LinearContact.hpp's linearContactForce, where gap < 0
            D kn, ks;
            if (series)
            {
                alignas(32) double knl[4], ksl[4];
                for (int l = 0; l < 4; ++l)
                {
                    const models::Stiffness k = stiffness.pair(I[l], J[l]);
                    knl[l] = k.kn;
                    ksl[l] = k.ks;
                }
                kn = _mm256_load_pd(knl);
                ks = _mm256_load_pd(ksl);
            }
            else
            {
                kn = (RA + RB)*Ec;
                ks = kn*ksPerKn;
            }
            const D touching = cmpLt(gap, zero);
            const D fn = (-kn)*gap;
            V fs = load3
            (
                &pairs[qs[0]].fs.x, &pairs[qs[1]].fs.x, &pairs[qs[2]].fs.x,
                &pairs[qs[3]].fs.x
            );
            fs = rotateWithContactPlane(fs, n, spinDt);
            fs = fs - (ks*dt)*vt;
            const D fsMax = mu*fn;
            const D fs2 = norm2(fs);
            const D slips = andMask(touching, cmpGt(fs2, fsMax*fsMax));
            if (lanes(slips))
            {
                const D scale = fsMax/sel(slips, _mm256_sqrt_pd(fs2), one);
                fs = sel(slips, V{fs.x*scale, fs.y*scale, fs.z*scale}, fs);
            }
            const V none{zero, zero, zero};
            const V pairFs = sel(touching, fs, none);
            const V Fc = sel(touching, fn*n + fs, none);
            const __m256i bondIndex = _mm256_set_epi64x(B[3], B[2], B[1], B[0]);
            const D bonded = _mm256_castsi256_pd
            (
                _mm256_cmpgt_epi64(bondIndex, _mm256_set1_epi64x(-1))
            );

            // LinearContact.hpp's rollingResistanceMoment, where touching
            // and unbonded; the pair's moment is kept where touching and
            // bonded, zeroed where not touching
            V Mc = none;
            V mrNew = none;
            if (rollingOn)
            {
                const V mrOld = load3(mr, qs);
                const D rolls = andNotMask(bonded, touching);
                mrNew = sel(touching, mrOld, none);
                // A quad of bonded or open pairs (most of a bonded
                // sample's) has no moment to roll
                if (lanes(rolls))
                {
                    const D rBar = RA*RB/(RA + RB);
                    V r = rotateWithContactPlane(mrOld, n, spinDt);
                    r = r - (ks*rBar*rBar)*dThs;
                    const D mMax = muR*rBar*((-kn)*gap);
                    const D m2 = norm2(r);
                    const D limited = andMask(rolls, cmpGt(m2, mMax*mMax));
                    if (lanes(limited))
                    {
                        const D scale =
                            mMax/sel(limited, _mm256_sqrt_pd(m2), one);
                        r = sel(limited, V{r.x*scale, r.y*scale, r.z*scale},
                            r);
                    }
                    Mc = sel(rolls, r, none);
                    mrNew = sel(rolls, r, mrNew);
                }
            }

            // ParallelBond.hpp's updateBond, where bonded
            V F = Fc;
            V M = Mc;
            D cracked = zero, tension = zero;
            const int anyBond = lanes(bonded);
            if (anyBond)
            {
                const models::Bond* row[4];
                for (int l = 0; l < 4; ++l)
                {
                    row[l] = B[l] >= 0 ? bondRows + B[l] : &spare;
                }
                // fs.x fs.y fs.z ms.x | ms.y ms.z fn mn
                D s0 = _mm256_loadu_pd(&row[0]->fs.x);
                D s1 = _mm256_loadu_pd(&row[1]->fs.x);
                D s2 = _mm256_loadu_pd(&row[2]->fs.x);
                D s3 = _mm256_loadu_pd(&row[3]->fs.x);
                transpose(s0, s1, s2, s3);
                D t0 = _mm256_loadu_pd(&row[0]->ms.y);
                D t1 = _mm256_loadu_pd(&row[1]->ms.y);
                D t2 = _mm256_loadu_pd(&row[2]->ms.y);
                D t3 = _mm256_loadu_pd(&row[3]->ms.y);
                transpose(t0, t1, t2, t3);
                V bfs{s0, s1, s2};
                V bms{s3, t0, t1};
                D bfn = t2;
                D bmn = t3;
                // knA ksA knI ksJ | invArea rbOverI rbOverJ sigmaC
                D k0 = _mm256_loadu_pd(&row[0]->knA);
                D k1 = _mm256_loadu_pd(&row[1]->knA);
                D k2 = _mm256_loadu_pd(&row[2]->knA);
                D k3 = _mm256_loadu_pd(&row[3]->knA);
                transpose(k0, k1, k2, k3);
                D a0 = _mm256_loadu_pd(&row[0]->invArea);
                D a1 = _mm256_loadu_pd(&row[1]->invArea);
                D a2 = _mm256_loadu_pd(&row[2]->invArea);
                D a3 = _mm256_loadu_pd(&row[3]->invArea);
                transpose(a0, a1, a2, a3);
                // cohesion tanPhi
                const __m128d c0 = _mm_loadu_pd(&row[0]->cohesion);
                const __m128d c1 = _mm_loadu_pd(&row[1]->cohesion);
                const __m128d c2 = _mm_loadu_pd(&row[2]->cohesion);
                const __m128d c3 = _mm_loadu_pd(&row[3]->cohesion);
                const D cohesion = _mm256_set_m128d
                (
                    _mm_unpacklo_pd(c2, c3), _mm_unpacklo_pd(c0, c1)
                );
                const D tanPhi = _mm256_set_m128d
                (
                    _mm_unpackhi_pd(c2, c3), _mm_unpackhi_pd(c0, c1)
                );
                const D knA = k0, ksA = k1, knI = k2, ksJ = k3;
                const D invArea = a0, rbOverI = a1, rbOverJ = a2;
                const D sigmaC = a3;

                bfs = rotateWithContactPlane(bfs, n, spinDt);
                bms = rotateWithContactPlane(bms, n, spinDt);
                bfn = bfn - knA*vn*dt;
                bfs = bfs - (ksA*dt)*vt;
                bmn = bmn - ksJ*dThn;
                bms = bms - knI*dThs;

                const D sigma =
                    (-bfn)*invArea
                  + beta*_mm256_sqrt_pd(norm2(bms))*rbOverI;
                tension = cmpGe(sigma, sigmaC);
                const D tau =
                    _mm256_sqrt_pd(norm2(bfs))*invArea
                  + beta*absLanes(bmn)*rbOverJ;
                const D shear = andNotMask
                (
                    tension, cmpGe(tau, cohesion + bfn*invArea*tanPhi)
                );
                cracked = andMask(bonded, orMask(tension, shear));
                const D intact = andNotMask(cracked, bonded);
                F = sel(intact, Fc + (bfn*n + bfs), Fc);
                M = sel(intact, bmn*n + bms, Mc);

                // The bonds' new state, broken ones too (as updateBond)
                s0 = bfs.x; s1 = bfs.y; s2 = bfs.z; s3 = bms.x;
                transpose(s0, s1, s2, s3);
                t0 = bms.y; t1 = bms.z; t2 = bfn; t3 = bmn;
                transpose(t0, t1, t2, t3);
                const D st[4] = {s0, s1, s2, s3};
                const D tt[4] = {t0, t1, t2, t3};
                for (int l = 0; l < nl; ++l)
                {
                    if (B[l] >= 0)
                    {
                        models::Bond& b = bondRows[B[l]];
                        _mm256_storeu_pd(&b.fs.x, st[l]);
                        _mm256_storeu_pd(&b.ms.y, tt[l]);
                    }
                }
            }

            Lanes3 fsOut, Fl, tA, tB, mrOut;
            fsOut.store(pairFs);
            if (rollingOn)
            {
                mrOut.store(mrNew);
            }
            Fl.store(F);
            tA.store(cross(armA, F) + M);
            tB.store(cross(armB, F) + M);
            const int crackedLanes = lanes(cracked);
            Lanes3 nl3, armAl;
            if (crackedLanes)
            {
                nl3.store(n);
                armAl.store(armA);
            }
            const int tensionLanes = lanes(tension);

            // The additions and the breaks in the pair list's order
            for (int l = 0; l < nl; ++l)
            {
                Pair& c = pairs[qs[l]];
                c.fs = fsOut[l];
                if (rollingOn)
                {
                    mr[qs[l]] = mrOut[l];
                }
                const std::int32_t i = I[l], j = J[l];
                if (crackedLanes & (1 << l))
                {
                    logBreak
                    (
                        breaks,
                        BreakEvent
                        {
                            time, x[i] + armAl[l], nl3[l],
                            (tensionLanes & (1 << l))
                          ? models::BreakMode::tension
                          : models::BreakMode::shear,
                            p.id[i], p.id[j], eventPressure
                        }
                    );
                    bonds.markBroken(std::size_t(c.bond));
                    c.bond = -1;
                    ++broken;
                }
                const Vec3 Fq = Fl[l];
                f[j] += Fq;
                f[i] -= Fq;
                m[j] += tB[l];
                m[i] -= tA[l];
            }
        }
    }
    return broken;
}

#pragma GCC pop_options

#endif // DEM_PAIR_LANES

} // namespace kernels
} // namespace dem
