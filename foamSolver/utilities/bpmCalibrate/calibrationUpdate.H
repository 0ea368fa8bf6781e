/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Namespace
    Foam::bpm::calibration

Description
    The update rule of bpmCalibrate: from the micro-parameters and the
    macro-properties of the iterations so far, the micro-parameters of the
    next one. Plain C++ (no OpenFOAM types): the formulas only.

    Four knobs, four macro-properties, in two triangular pairs:

      r = kn/ks (contact and bond)  ->  nu            (nu depends on r only)
      sE (Ec and Eb scaled)         ->  E = sE f(r)   (E scales with sE)
      q = the ratio knob            ->  R = UCS/T     (R depends on q only)
      s (all strengths scaled)      ->  UCS = s g(q)  (UCS scales with s)

    A DEM sample whose stiffnesses are all multiplied by a factor has the
    same strains under the same stresses divided by it (E ~ sE exactly but
    for the locked-in stress of genesis); likewise its strengths with the
    bond strengths (UCS ~ s, T ~ s, R independent of s). So each knob is
    updated by a log-linear (secant) model of its own property:

      nu:  r' = r exp((nu_t - nu)/a),        a = d nu/d ln r
      R:   q' = q exp((ln R_t - ln R)/b),    b = d ln R/d ln q
      E:   sE' = sE (E_t/E) exp(-c (ln r' - ln r)),  c = d ln(E/sE)/d ln r
      UCS: s'  = s (UCS_t/UCS) exp(-d (ln q' - ln q)), d = d ln(UCS/s)/d ln q

    a, b, c, d are secants through the last iteration and the latest
    earlier one whose knob differs (|d ln x| > 1e-3), clamped to a range
    of the right sign; before there are two such iterations, a default.
    Each step of ln r and ln q is capped (maxLogStepR, maxLogStepQ) and
    r, q are kept in their bounds.

    nu is the noisiest of the four (a slope of lateral strains over the
    10-50 % rows: +-0.01 between samples whose kn/ks differ by 10 %, on
    ~1000 particles), as large as the effect of a 10 % step of r. So r is
    held while nu is within nuHold of its target (half its tolerance), and
    a is bounded below by 0.05 (the tutorials' samples: 0.04-0.1): a
    noise-flat secant must not throw r to its bound.

    Targets (_t) are E, nu, UCS and T (R_t = UCS_t/T_t). When the ratio knob
    is at a bound and R still misses R_t, q stays there and s keeps
    matching UCS: T then misses its target by R/R_t. With strengthFromT
    (calibrationProperties strengthTarget tensileStrength) s matches T
    instead, and UCS misses by R/R_t:

      T:   s'  = s (T_t/T) exp(-(d - b) (ln q' - ln q))

    (ln(T/s) = ln(UCS/s) - ln R, so its slope in ln q is d - b).

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef bpmCalibrationUpdate_H
#define bpmCalibrationUpdate_H

#include <algorithm>
#include <cmath>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{
namespace calibration
{

//- The knobs of one iteration (relative to the start values, but r and q
//  are the values themselves)
struct knobs
{
    double sE = 1;      //!< factor on Ec and Eb [-]
    double r = 1;       //!< contact kn/ks [-] (bond kn/ks in proportion)
    double s = 1;       //!< factor on every bond strength [-]
    double q = 1;       //!< value of the ratio knob [-]
};

//- The measured macro-properties of one iteration
struct properties
{
    double E = 0;       //!< [Pa]
    double nu = 0;      //!< [-]
    double UCS = 0;     //!< [Pa]
    double T = 0;       //!< [Pa]
};

//- Slope bounds and defaults of the four secants, step caps and knob bounds
struct updateSettings
{
    double aDefault = 0.1, aMin = 0.05, aMax = 0.5;     // d nu/d ln r
    double bDefault = 0.3, bMin = 0.02, bMax = 3.0;     // d ln R/d ln q
    double cDefault = -0.3, cMin = -1.0, cMax = 0.0;    // d ln(E/sE)/d ln r
    double dDefault = 0.3, dMin = -0.5, dMax = 1.0;     // d ln(UCS/s)/d ln q
    double maxLogStepR = std::log(1.5); //!< cap of |d ln r|
    double maxLogStepQ = std::log(3.0); //!< cap of |d ln q|
    double nuHold = 0.015;              //!< r held while |nu - nu_t| <= this
    double rMin = 1.0, rMax = 10.0;
    double qMin = 0.1, qMax = 10.0;

    //- If set, q is not updated (the ratio is not calibrated)
    bool fixedRatio = false;

    //- If set, s follows T instead of UCS (the strength that is matched
    //  when the ratio cannot be)
    bool strengthFromT = false;
};

//- The slopes used for the last update (reported)
struct slopes
{
    double a = 0, b = 0, c = 0, d = 0;
};


// * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * * //

inline double clamp(const double x, const double lo, const double hi)
{
    return std::min(std::max(x, lo), hi);
}


//- Secant dy/dx through the last point and the latest earlier one whose x
//  differs by more than dxMin; deflt when there is none; clamped
inline double secant
(
    const std::vector<double>& x,
    const std::vector<double>& y,
    const double deflt,
    const double lo,
    const double hi,
    const double dxMin = 1e-3
)
{
    const std::size_t n = x.size();
    if (n >= 2)
    {
        for (std::size_t j = n - 1; j-- > 0;)
        {
            const double dx = x[n - 1] - x[j];
            if (std::abs(dx) > dxMin)
            {
                return clamp((y[n - 1] - y[j])/dx, lo, hi);
            }
        }
    }
    return deflt;
}


//- The knobs of the next iteration from all previous ones (k[i], p[i]),
//  aiming at target; used returns the slopes
inline knobs update
(
    const std::vector<knobs>& k,
    const std::vector<properties>& p,
    const properties& target,
    const updateSettings& set,
    slopes& used
)
{
    const std::size_t n = k.size();

    std::vector<double> lnr(n), lnq(n), nu(n), lnR(n), lnEs(n), lnUs(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        lnr[i] = std::log(k[i].r);
        lnq[i] = std::log(k[i].q);
        nu[i] = p[i].nu;
        lnR[i] = std::log(p[i].UCS/p[i].T);
        lnEs[i] = std::log(p[i].E/k[i].sE);
        lnUs[i] = std::log(p[i].UCS/k[i].s);
    }

    used.a = secant(lnr, nu, set.aDefault, set.aMin, set.aMax);
    used.c = secant(lnr, lnEs, set.cDefault, set.cMin, set.cMax);
    used.b = secant(lnq, lnR, set.bDefault, set.bMin, set.bMax);
    used.d = secant(lnq, lnUs, set.dDefault, set.dMin, set.dMax);

    const knobs& last = k.back();
    const properties& now = p.back();
    knobs next = last;

    // nu <- r, then E <- sE at the new r
    if (std::abs(target.nu - now.nu) > set.nuHold)
    {
        const double dlnr = clamp
        (
            (target.nu - now.nu)/used.a, -set.maxLogStepR, set.maxLogStepR
        );
        next.r = clamp(last.r*std::exp(dlnr), set.rMin, set.rMax);
    }
    next.sE =
        last.sE*(target.E/now.E)
       *std::exp(-used.c*(std::log(next.r) - std::log(last.r)));

    // R <- q, then UCS <- s at the new q
    if (!set.fixedRatio)
    {
        const double lnRTarget = std::log(target.UCS/target.T);
        const double dlnq = clamp
        (
            (lnRTarget - lnR.back())/used.b, -set.maxLogStepQ, set.maxLogStepQ
        );
        next.q = clamp(last.q*std::exp(dlnq), set.qMin, set.qMax);
    }
    const double dlnq = std::log(next.q) - std::log(last.q);
    next.s =
        set.strengthFromT
      ? last.s*(target.T/now.T)*std::exp(-(used.d - used.b)*dlnq)
      : last.s*(target.UCS/now.UCS)*std::exp(-used.d*dlnq);

    return next;
}

} // End namespace calibration
} // End namespace bpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
