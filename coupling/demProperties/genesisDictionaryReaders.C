/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

\*---------------------------------------------------------------------------*/

#include "genesisDictionaryReaders.H"
#include "demDictionaryReaders.H"
#include "demConversions.H"
#include "vector2D.H"

// * * * * * * * * * * * * * * * Enumerations  * * * * * * * * * * * * * * * //

const Foam::bpmCompat::enumNames<dem::Axis> Foam::bpm::axisNames
({
    { dem::Axis::x, "x" },
    { dem::Axis::y, "y" },
    { dem::Axis::z, "z" },
});


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    using Foam::scalar;

    inline bool positive(const scalar x) { return x > 0; }
    inline bool nonNegative(const scalar x) { return x >= 0; }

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

dem::InstallParameters Foam::bpm::readInstallParameters
(
    const dictionary& sampleDict
)
{
    dem::InstallParameters p;

    p.stress = getCheckedOrDefault
    (
        sampleDict, "installStress", 0.0, nonNegative,
        "a stress >= 0 [Pa] (0: no installation)"
    );
    p.friction = getCheckedOrDefault
    (
        sampleDict, "installFriction", p.friction, nonNegative,
        "a coefficient >= 0"
    );
    p.modulus = getCheckedOrDefault
    (
        sampleDict, "installModulus", p.modulus, nonNegative,
        "a contact modulus >= 0 [Pa] (0: the contact modulus)"
    );
    p.stiffnessRatio = getCheckedOrDefault
    (
        sampleDict, "installStiffnessRatio", p.stiffnessRatio, nonNegative,
        "a kn/ks ratio >= 0 (0: the contact stiffnessRatio)"
    );
    p.tolerance = getCheckedOrDefault
    (
        sampleDict, "installTolerance", p.tolerance,
        [](const scalar t) { return t > 0 && t < 1; },
        "a relative tolerance in (0, 1)"
    );
    p.forceRatio = getCheckedOrDefault
    (
        sampleDict, "installForceRatio", p.forceRatio, positive,
        "a force ratio > 0"
    );
    p.maxSpeed = getCheckedOrDefault
    (
        sampleDict, "installMaxSpeed", p.maxSpeed, positive,
        "a speed > 0 [m/s]"
    );
    p.maxSteps = std::uint64_t
    (
        getLabel
        (
            sampleDict, "installMaxSteps", label(p.maxSteps), 1,
            "a step count > 0"
        )
    );
    p.minSteps = std::min(p.minSteps, p.maxSteps);

    return p;
}


dem::FloaterParameters Foam::bpm::readFloaterParameters
(
    const dictionary& sampleDict
)
{
    dem::FloaterParameters p;

    const dictionary& dict = sampleDict.subOrEmptyDict("floaters");

    p.minContacts = getLabel
    (
        dict, "minContacts", p.minContacts, 0,
        "a contact count >= 0 (0: no elimination)"
    );
    p.growthStep = getCheckedOrDefault
    (
        dict, "growthStep", p.growthStep, positive,
        "a relative radius growth per round > 0"
    );
    p.maxGrowth = getCheckedOrDefault
    (
        dict, "maxGrowth", p.maxGrowth, nonNegative,
        "a relative radius growth >= 0"
    );
    p.maxRounds = getLabel
    (
        dict, "maxRounds", p.maxRounds, 0, "a round count >= 0"
    );

    return p;
}


dem::BoreholeParameters Foam::bpm::readBoreholeParameters
(
    const dictionary& sampleDict,
    const dem::PackingParameters& packing
)
{
    dem::BoreholeParameters p;

    const dictionary* dictPtr =
        sampleDict.findDict("borehole", keyType::LITERAL);
    if (!dictPtr)
    {
        return p;
    }
    const dictionary& dict = *dictPtr;

    p.enabled = true;
    p.axis = bpmCompat::getEnum(axisNames, "axis", dict);

    const vector2D centre = dict.get<vector2D>("centre");
    p.centre[0] = centre.x();
    p.centre[1] = centre.y();

    p.radius = getChecked(dict, "radius", positive, "a radius > 0 [m]");

    // The hole must lie inside the box's cross-section. Without 'max' the
    // packing sizes a cube from nParticles, unknown before packing.
    const dem::Vec3 span = packing.hi - packing.lo;
    if (!(span.x > 0 && span.y > 0 && span.z > 0))
    {
        FatalIOErrorInFunction(dict)
            << "Dictionary " << dict.name() << " needs the box of the"
            << " sample: give 'max' in " << sampleDict.name()
            << " with a borehole" << nl << exit(FatalIOError);
    }

    const int ax = int(p.axis);
    const int a = (ax == 0 ? 1 : 0);
    const int b = (ax == 2 ? 1 : 2);
    const vector lo(toFoam(packing.lo));
    const vector hi(toFoam(packing.hi));

    const int other[2] = {a, b};
    for (int k = 0; k < 2; ++k)
    {
        const direction d = direction(other[k]);
        if (!(p.centre[k] > lo[d] && p.centre[k] < hi[d]))
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'centre' " << centre << " in dictionary "
                << dict.name() << " is outside the box in "
                << vector::componentNames[d] << " [" << lo[d] << ", "
                << hi[d] << "]; expected the (" << vector::componentNames[a]
                << ' ' << vector::componentNames[b]
                << ") coordinates of the axis, inside the box" << nl
                << exit(FatalIOError);
        }
        if
        (
            !(p.centre[k] - p.radius > lo[d])
         || !(p.centre[k] + p.radius < hi[d])
        )
        {
            invalidEntry
            (
                dict, "radius", p.radius,
                "a hole inside the box: centre " + Foam::name(p.centre[k])
              + " -+ radius within (" + Foam::name(lo[d]) + ", "
              + Foam::name(hi[d]) + ") in " + vector::componentNames[d]
            );
        }
    }

    return p;
}


dem::GenesisParameters Foam::bpm::readGenesisParameters
(
    const demProperties& props
)
{
    const dictionary& sampleDict = props.subDict("sample");

    dem::GenesisParameters params;
    params.packing = props.packing();
    params.contact = props.contact();
    params.bond = props.bond();
    params.integration = props.integration();
    params.wallFriction = props.wallFriction();
    params.particleKn = props.particleStiffness().normal;
    params.particleKs = props.particleStiffness().shear;
    params.seed = std::uint64_t(props.seed());
    params.install = readInstallParameters(sampleDict);
    params.floaters = readFloaterParameters(sampleDict);
    params.borehole = readBoreholeParameters(sampleDict, params.packing);

    // Finer particles about the bore: the packing's refinement cylinder
    const dictionary* refDict = params.borehole.enabled
        ? sampleDict.subDict("borehole").findDict
          (
              "refinement", keyType::LITERAL
          )
        : nullptr;
    if (refDict)
    {
        dem::PackingRefinement& ref = params.packing.refinement;
        ref.enabled = true;
        ref.axis = int(params.borehole.axis);
        ref.centre[0] = params.borehole.centre[0];
        ref.centre[1] = params.borehole.centre[1];
        ref.radius = params.borehole.radius + getChecked
        (
            *refDict, "width", positive, "a width > 0 [m]"
        );
        ref.factor = getChecked
        (
            *refDict, "factor",
            [](const scalar f) { return f > 0 && f <= 1; },
            "a radius factor in (0, 1]"
        );
        if (params.packing.nParticles > 0)
        {
            FatalIOErrorInFunction(*refDict)
                << "Dictionary " << refDict->name() << " needs the box"
                << " filled to the porosity: 'nParticles' must be 0 in "
                << sampleDict.name() << nl << exit(FatalIOError);
        }
    }
    return params;
}


// ************************************************************************* //
