/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

\*---------------------------------------------------------------------------*/

#include "labTestDictionaryReaders.H"
#include "demDictionaryReaders.H"
#include "Switch.H"

#include <algorithm>

// * * * * * * * * * * * * * * * Enumerations  * * * * * * * * * * * * * * * //

const Foam::bpmCompat::enumNames<dem::LabTestType> Foam::bpm::labTestTypeNames
({
    { dem::LabTestType::uniaxialCompression, "uniaxialCompression" },
    { dem::LabTestType::directTension, "directTension" },
    { dem::LabTestType::brazilian, "brazilian" },
    { dem::LabTestType::triaxial, "triaxial" },
});


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    using Foam::scalar;

    inline bool positive(const scalar x) { return x > 0; }
    inline bool nonNegative(const scalar x) { return x >= 0; }
    inline bool fraction(const scalar x) { return x > 0 && x < 1; }

    //- A label entry >= lowest, with a default
    Foam::label getLabel
    (
        const Foam::dictionary& dict,
        const Foam::word& keyword,
        const Foam::label deflt,
        const Foam::label lowest,
        const char* expected
    )
    {
        const Foam::label value =
            dict.getOrDefault<Foam::label>(keyword, deflt);
        if (value < lowest)
        {
            Foam::bpm::invalidEntry(dict, keyword, value, expected);
        }
        return value;
    }
}


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

bool Foam::bpm::getSwitchOrDefault
(
    const dictionary& dict,
    const word& keyword,
    const bool deflt
)
{
    const entry* eptr = dict.findEntry(keyword, keyType::LITERAL);
    if (!eptr)
    {
        return deflt;
    }
    if (!eptr->isStream())
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << keyword << "' in dictionary " << dict.name()
            << " is a dictionary; expected yes or no" << nl
            << exit(FatalIOError);
    }

    ITstream& is = eptr->stream();
    const token t(is);
    Switch sw(Switch::INVALID);
    if (t.isWord())
    {
        sw = Switch(t.wordToken(), true);
    }
    else if (t.isLabel())
    {
        sw = Switch(int(t.labelToken()));
    }
    if (!sw.valid())
    {
        FatalIOErrorInFunction(is)
            << "Entry '" << keyword << "' in dictionary " << dict.name()
            << " has value " << t << "; expected yes/no, on/off or"
            << " true/false" << nl
            << exit(FatalIOError);
    }
    return bool(sw);
}


dem::LabTestParameters Foam::bpm::readLabTestParameters
(
    const dictionary& dict
)
{
    dem::LabTestParameters p;

    p.strainRate = getCheckedOrDefault
    (
        dict, "strainRate", p.strainRate, positive, "a strain rate > 0 [1/s]"
    );
    p.maxStrain = getCheckedOrDefault
    (
        dict, "maxStrain", p.maxStrain, fraction, "a strain in (0, 1)"
    );
    p.stopFraction = getCheckedOrDefault
    (
        dict, "stopFraction", p.stopFraction, fraction,
        "a fraction of the peak in (0, 1)"
    );
    const scalar maxStrain = p.maxStrain;
    p.recordStrain = getCheckedOrDefault
    (
        dict, "recordStrain", p.recordStrain,
        [=](const scalar e) { return e > 0 && e < maxStrain; },
        "a strain interval in (0, maxStrain)"
    );

    p.fitLow = getCheckedOrDefault
    (
        dict, "fitLow", p.fitLow,
        [](const scalar f) { return f >= 0 && f < 1; },
        "a fraction of the peak in [0, 1)"
    );
    const scalar fitLow = p.fitLow;
    p.fitHigh = getCheckedOrDefault
    (
        dict, "fitHigh", p.fitHigh,
        [=](const scalar f) { return f > fitLow && f <= 1; },
        "a fraction of the peak in (fitLow, 1]"
    );

    // Absent: the test's default (libdem's -1)
    if (dict.found("platenFriction", keyType::LITERAL))
    {
        p.platenFriction = getChecked
        (
            dict, "platenFriction", nonNegative, "a coefficient >= 0"
        );
    }

    p.relaxForceRatio = getCheckedOrDefault
    (
        dict, "relaxForceRatio", p.relaxForceRatio, positive,
        "a force ratio > 0"
    );
    p.relaxMinSteps = std::uint64_t
    (
        getLabel
        (
            dict, "relaxMinSteps", label(p.relaxMinSteps), 0,
            "a step count >= 0"
        )
    );
    p.relaxMaxSteps = std::uint64_t
    (
        getLabel
        (
            dict, "relaxMaxSteps", label(p.relaxMaxSteps),
            label(p.relaxMinSteps), "a step count >= relaxMinSteps"
        )
    );

    if (dict.found("damping", keyType::LITERAL))
    {
        p.damping = getChecked
        (
            dict, "damping", [](const scalar a) { return a >= 0 && a < 1; },
            "a damping coefficient in [0, 1)"
        );
    }
    if (dict.found("densityScaling", keyType::LITERAL))
    {
        p.densityScaling =
            getSwitchOrDefault(dict, "densityScaling", false) ? 1 : 0;
    }

    p.progressFraction = getCheckedOrDefault
    (
        dict, "progressFraction", p.progressFraction,
        [](const scalar f) { return f >= 0 && f <= 1; },
        "a fraction in [0, 1] (0: no progress lines)"
    );

    p.gripDepth = getCheckedOrDefault
    (
        dict, "gripDepth", p.gripDepth, nonNegative,
        "a depth >= 0 [m] (0: 2 x the largest radius)"
    );
    p.discDiameter = getCheckedOrDefault
    (
        dict, "discDiameter", p.discDiameter, nonNegative,
        "a diameter >= 0 [m] (0: min(Lx, Lz) of the sample)"
    );
    p.discThickness = getCheckedOrDefault
    (
        dict, "discThickness", p.discThickness, nonNegative,
        "a thickness >= 0 [m] (0: min(Ly, D/2))"
    );
    p.confiningTolerance = getCheckedOrDefault
    (
        dict, "confiningTolerance", p.confiningTolerance, fraction,
        "a relative tolerance in (0, 1) of the walls' stress on sigma_3"
    );

    return p;
}


void Foam::bpm::checkLabTestGeometry
(
    const dictionary& dict,
    const dem::LabTestType test,
    const dem::LabTestParameters& p,
    const dem::World& sample
)
{
    dem::Vec3 lo, hi;
    dem::labTestBox(sample, lo, hi);
    const dem::Vec3 L = hi - lo;

    if (test == dem::LabTestType::brazilian)
    {
        const scalar dMax = std::min(L.x, L.z);
        if (p.discDiameter > dMax*(1 + 1e-9))
        {
            invalidEntry
            (
                dict, "discDiameter", p.discDiameter,
                "a diameter <= min(Lx, Lz) = " + Foam::name(dMax)
              + " m of the sample (disc axis y, loaded along z)"
            );
        }
        if (p.discThickness > L.y*(1 + 1e-9))
        {
            invalidEntry
            (
                dict, "discThickness", p.discThickness,
                "a thickness <= Ly = " + Foam::name(L.y) + " m of the sample"
            );
        }
    }

    if (test == dem::LabTestType::triaxial && !dem::labTestBox(sample, lo, hi))
    {
        FatalIOErrorInFunction(dict)
            << "The triaxial test needs the sample's box walls (a sample of"
            << " bpmGenerateSample has them); this sample has none" << nl
            << exit(FatalIOError);
    }

    if (test == dem::LabTestType::directTension && p.gripDepth > 0)
    {
        const std::vector<double>& r = sample.particles().radius;
        const scalar rMax =
            r.empty() ? 0 : *std::max_element(r.begin(), r.end());
        if (!(L.z > 2*p.gripDepth + 2*rMax))
        {
            invalidEntry
            (
                dict, "gripDepth", p.gripDepth,
                "a depth below (Lz - 2 rMax)/2 = "
              + Foam::name(0.5*(L.z - 2*rMax)) + " m: the grips must leave"
                " a free length"
            );
        }
    }
}


// ************************************************************************* //
