/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

\*---------------------------------------------------------------------------*/

#include "calibrationProperties.H"
#include "demDictionaryReaders.H"
#include "labTestDictionaryReaders.H"
#include "Time.H"

// * * * * * * * * * * * * * * * Enumerations  * * * * * * * * * * * * * * * //

const Foam::bpmCompat::enumNames<Foam::bpm::ratioKnob>
Foam::bpm::ratioKnobNames
({
    { ratioKnob::none, "none" },
    { ratioKnob::cohesionRatio, "cohesionRatio" },
    { ratioKnob::momentFactor, "momentFactor" },
    { ratioKnob::strengthCoV, "strengthCoV" },
});


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    using namespace Foam;

    inline bool positive(const scalar x) { return x > 0; }

    //- targets/<name> { value; tolerance; }
    bpm::calibrationTarget readTarget
    (
        const dictionary& targets,
        const word& name,
        const bool required,
        const char* valueExpected,
        const char* tolExpected
    )
    {
        bpm::calibrationTarget t;
        if (!required && !targets.found(name, keyType::LITERAL))
        {
            return t;
        }
        const dictionary& d = targets.subDict(name);
        t.value = bpm::getChecked(d, "value", positive, valueExpected);
        t.tolerance = bpm::getChecked(d, "tolerance", positive, tolExpected);
        t.active = true;
        return t;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::bpm::calibrationProperties::calibrationProperties(const Time& runTime)
:
    IOdictionary
    (
        IOobject
        (
            "calibrationProperties",
            runTime.constant(),
            runTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    )
{
    const dictionary& targets = subDict("targets");
    youngModulus = readTarget
    (
        targets, "youngModulus", true, "a modulus > 0 [Pa]",
        "a relative tolerance > 0"
    );
    poissonRatio = readTarget
    (
        targets, "poissonRatio", true, "a Poisson ratio > 0",
        "an absolute tolerance > 0"
    );
    if (poissonRatio.value >= 0.5)
    {
        invalidEntry
        (
            targets.subDict("poissonRatio"), "value", poissonRatio.value,
            "a Poisson ratio in (0, 0.5)"
        );
    }
    UCS = readTarget
    (
        targets, "UCS", true, "a strength > 0 [Pa]",
        "a relative tolerance > 0"
    );
    tensileStrength = readTarget
    (
        targets, "tensileStrength", true, "a strength > 0 [Pa]",
        "a relative tolerance > 0"
    );
    density = readTarget
    (
        targets, "density", false, "a bulk density > 0 [kg/m3]",
        "a relative tolerance > 0"
    );

    tensileTest = bpmCompat::getEnumOrDefault
    (
        labTestTypeNames, "tensileTest", *this,
        dem::LabTestType::directTension
    );
    if (tensileTest == dem::LabTestType::uniaxialCompression)
    {
        FatalIOErrorInFunction(*this)
            << "Entry 'tensileTest' in dictionary " << name()
            << " is uniaxialCompression; expected directTension or"
            << " brazilian (the test that gives the tensile strength)" << nl
            << exit(FatalIOError);
    }

    const word strengthTarget
    (
        getOrDefault<word>("strengthTarget", "UCS")
    );
    if (strengthTarget != "UCS" && strengthTarget != "tensileStrength")
    {
        FatalIOErrorInFunction(*this)
            << "Entry 'strengthTarget' in dictionary " << name()
            << " has value " << strengthTarget << "; expected UCS or"
            << " tensileStrength (the strength the bond strengths' scale"
            << " follows)" << nl << exit(FatalIOError);
    }
    strengthFromT = (strengthTarget == "tensileStrength");

    maxIterations = getOrDefault<label>("maxIterations", 10);
    if (maxIterations < 1)
    {
        invalidEntry
        (
            *this, "maxIterations", maxIterations, "an iteration count >= 1"
        );
    }

    knob = bpmCompat::getEnumOrDefault
    (
        ratioKnobNames, "ratioKnob", *this, ratioKnob::cohesionRatio
    );

    // Each knob's range and the signs of its effects: a larger c/sigma_c
    // suppresses shear failure (UCS up, T little); a smaller beta takes
    // the bending moment out of the failure check, which compression
    // loads more than tension (UCS/T up as beta falls); a wider strength
    // scatter gives tension weak links to localise at (T down faster
    // than UCS: UCS/T up, UCS down)
    if (knob == ratioKnob::momentFactor)
    {
        ratioMin = 0.01;
        ratioMax = 1;
        bDefault = -0.3; bMin = -3; bMax = -0.02;
        dDefault = -0.3; dMin = -1; dMax = 0.5;
    }
    else if (knob == ratioKnob::strengthCoV)
    {
        ratioMin = 0.02;
        ratioMax = 1;
        bDefault = 0.3; bMin = 0.02; bMax = 3;
        dDefault = -0.3; dMin = -1; dMax = 0.5;
    }

    ratioMin = getCheckedOrDefault
    (
        *this, "ratioMin", ratioMin, positive, "a knob value > 0"
    );
    const scalar rMin = ratioMin;
    ratioMax = getCheckedOrDefault
    (
        *this, "ratioMax", ratioMax,
        [=](const scalar x) { return x > rMin; }, "a knob value > ratioMin"
    );
    stiffnessRatioMin = getCheckedOrDefault
    (
        *this, "stiffnessRatioMin", stiffnessRatioMin, positive,
        "a kn/ks ratio > 0"
    );
    const scalar sMin = stiffnessRatioMin;
    stiffnessRatioMax = getCheckedOrDefault
    (
        *this, "stiffnessRatioMax", stiffnessRatioMax,
        [=](const scalar x) { return x > sMin; },
        "a kn/ks ratio > stiffnessRatioMin"
    );

    // Every start value present must be positive
    if (const dictionary* sd = findDict("start"))
    {
        for (const entry& e : *sd)
        {
            getChecked(*sd, e.keyword(), positive, "a start value > 0");
        }
        for (const entry& e : *sd)
        {
            static const wordList known
            ({
                "contactModulus", "bondModulus", "stiffnessRatio",
                "tensileStrength", "ratio", "cohesionRatio", "momentFactor",
                "density"
            });
            if (!known.found(e.keyword()))
            {
                FatalIOErrorInFunction(*sd)
                    << "Unknown entry '" << e.keyword() << "' in dictionary "
                    << sd->name() << "; expected one of "
                    << flatOutput(known) << nl << exit(FatalIOError);
            }
        }
    }

    uniaxial = readLabTestParameters
    (
        subOrEmptyDict
        (
            word(labTestTypeNames[dem::LabTestType::uniaxialCompression])
          + "Coeffs"
        )
    );
    tension = readLabTestParameters
    (
        subOrEmptyDict(word(labTestTypeNames[tensileTest]) + "Coeffs")
    );

    if (found("microcracks"))
    {
        if (!isDict("microcracks"))
        {
            FatalIOErrorInFunction(*this)
                << "Entry 'microcracks' in " << name() << " is not a"
                << " dictionary (bpmMicrocracks' entries)" << nl
                << exit(FatalIOError);
        }
        microcracksActive = true;
        microcracks = readMicrocrackSettings(subDict("microcracks"));
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::bpm::calibrationProperties::start
(
    const word& keyword,
    const scalar deflt
) const
{
    const dictionary* sd = findDict("start");
    if (sd && sd->found(keyword, keyType::LITERAL))
    {
        return sd->get<scalar>(keyword);
    }
    return deflt;
}


// ************************************************************************* //
