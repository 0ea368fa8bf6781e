/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

\*---------------------------------------------------------------------------*/

#include "microcrackDictionaryReaders.H"
#include "demDictionaryReaders.H"

#include "dem/World.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::bpm::microcrackSettings Foam::bpm::readMicrocrackSettings
(
    const dictionary& dict
)
{
    auto positive = [](const scalar v) { return v > 0; };

    microcrackSettings s;
    if (dict.found("targetBonds") == dict.found("targetFraction"))
    {
        FatalIOErrorInFunction(dict)
            << "Give exactly one of targetBonds and targetFraction"
            << exit(FatalIOError);
    }
    if (dict.found("targetBonds"))
    {
        s.byCount = true;
        s.targetBonds = dict.get<label>("targetBonds");
        if (s.targetBonds < 1)
        {
            invalidEntry(dict, "targetBonds", s.targetBonds, "a count >= 1");
        }
    }
    else
    {
        s.targetFraction = getChecked
        (
            dict, "targetFraction",
            [](const scalar v) { return v > 0 && v <= 1; },
            "a fraction in (0, 1]"
        );
    }

    dem::MicrocrackParameters& mp = s.params;
    mp.aMax = getChecked(dict, "aMax", positive, "a length > 0 [m]");
    mp.aspect = getChecked
    (
        dict, "aspect", [](const scalar v) { return v > 0 && v <= 1; },
        "c/min(a, b) in (0, 1]"
    );
    mp.clustering = getCheckedOrDefault
    (
        dict, "clustering", 0, [](const scalar v) { return v >= 0 && v <= 1; },
        "a probability in [0, 1]"
    );
    mp.clusterSpread = getCheckedOrDefault
    (
        dict, "clusterSpread", mp.aMax, positive, "a length > 0 [m]"
    );
    const label seed = dict.getOrDefault<label>("seed", 1);
    if (seed < 0)
    {
        invalidEntry(dict, "seed", seed, "a seed >= 0");
    }
    mp.seed = std::uint64_t(seed);
    s.nMax = dict.getOrDefault<label>("nMax", 6);
    if (s.nMax < 1 || s.nMax > 20)
    {
        invalidEntry(dict, "nMax", s.nMax, "1 .. 20");
    }
    return s;
}


dem::MicrocrackParameters Foam::bpm::microcrackParameters
(
    const microcrackSettings& settings,
    const dictionary& dict,
    const dem::World& sample
)
{
    const label nBonds = label(sample.nBonds());
    dem::MicrocrackParameters mp = settings.params;
    if (settings.byCount)
    {
        if (settings.targetBonds > nBonds)
        {
            invalidEntry
            (
                dict, "targetBonds", settings.targetBonds,
                "1 .. the sample's " + Foam::name(nBonds) + " bonds"
            );
        }
        mp.targetBonds = std::size_t(settings.targetBonds);
    }
    else
    {
        mp.targetBonds =
            std::size_t(std::llround(settings.targetFraction*nBonds));
    }

    const auto& W = sample.walls();
    if (W.size() < std::size_t(dem::nBoxWalls))
    {
        FatalErrorInFunction
            << "The sample has no box walls (genesis's six): no box for the"
            << " microcracks of " << dict.name()
            << exit(FatalError);
    }
    dem::boxWallBounds(W, mp.lo, mp.hi);
    return mp;
}


Foam::bpm::microcrackPlacement Foam::bpm::placeMicrocracks
(
    const microcrackSettings& settings,
    const dictionary& dict,
    dem::World& sample
)
{
    microcrackPlacement m;
    m.params = microcrackParameters(settings, dict, sample);
    try
    {
        sample.initialise();
        m.report = dem::placeMicrocracks(sample, m.params);
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction << e.what() << exit(FatalError);
    }
    if (!m.report.targetMet)
    {
        FatalIOErrorInFunction(dict)
            << "Only " << label(m.report.deleted) << " of "
            << label(m.params.targetBonds) << " bonds deleted after "
            << label(m.report.drawn) << " ellipsoids; nothing written (raise"
            << " aMax or lower the target)" << exit(FatalIOError);
    }
    const dem::Vec3 span = m.params.hi - m.params.lo;
    m.dui = dem::analysis::distributionUniformityIndex
    (
        m.report.deletedCentres, m.params.lo,
        std::max(span.x, std::max(span.y, span.z)), int(settings.nMax)
    );
    return m;
}


Foam::string Foam::bpm::microcrackSummary(const dem::MicrocrackParameters& p)
{
    std::ostringstream os;
    os  << "target " << p.targetBonds << " bonds, aMax " << p.aMax
        << " m, aspect " << p.aspect << ", clustering " << p.clustering
        << " (spread " << p.clusterSpread << " m), seed " << p.seed;
    return os.str();
}


// ************************************************************************* //
