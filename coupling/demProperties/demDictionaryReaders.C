/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

\*---------------------------------------------------------------------------*/

#include "demDictionaryReaders.H"
#include "demConversions.H"
#include "unitConversion.H"

// * * * * * * * * * * * * * * * Enumerations  * * * * * * * * * * * * * * * //

const Foam::bpmCompat::enumNames<dem::ContactParameters::Stiffness>
Foam::bpm::contactStiffnessNames
({
    { dem::ContactParameters::Stiffness::modulus, "modulus" },
    { dem::ContactParameters::Stiffness::series, "series" },
});


const Foam::bpmCompat::enumNames<dem::BondParameters::Distribution>
Foam::bpm::bondStrengthDistributionNames
({
    { dem::BondParameters::Distribution::normal, "normal" },
    { dem::BondParameters::Distribution::weibull, "weibull" },
});


const Foam::bpmCompat::enumNames<dem::BondParameters::Model>
Foam::bpm::bondModelNames
({
    { dem::BondParameters::Model::parallel, "parallel" },
    { dem::BondParameters::Model::flatJoint, "flatJoint" },
});


const Foam::bpmCompat::enumNames<dem::Wall::Motion>
Foam::bpm::wallMotionNames
({
    { dem::Wall::Motion::fixed, "fixed" },
    { dem::Wall::Motion::velocity, "velocity" },
    { dem::Wall::Motion::servo, "servo" },
});


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    using Foam::scalar;

    inline bool positive(const scalar x) { return x > 0; }
    inline bool nonNegative(const scalar x) { return x >= 0; }
    inline bool anyValue(const scalar) { return true; }
}


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::string Foam::bpm::boundedExpectation(const char* expected)
{
    return string(expected) + " and |value| <= 1e20";
}


void Foam::bpm::invalidEntry
(
    const dictionary& dict,
    const word& keyword,
    const scalar value,
    const string& expected
)
{
    // Point at the entry's own line where it exists, else at the dictionary
    const entry* eptr = dict.findEntry(keyword, keyType::REGEX);

    if (eptr && eptr->isStream())
    {
        FatalIOErrorInFunction(eptr->stream())
            << "Entry '" << keyword << "' in dictionary " << dict.name()
            << " has value " << value << "; expected " << expected.c_str()
            << nl << exit(FatalIOError);
    }

    FatalIOErrorInFunction(dict)
        << "Entry '" << keyword << "' in dictionary " << dict.name()
        << " has value " << value << "; expected " << expected.c_str() << nl
        << exit(FatalIOError);
}


dem::ContactParameters Foam::bpm::readContactParameters
(
    const dictionary& dict
)
{
    dem::ContactParameters p;

    p.stiffness = bpmCompat::getEnumOrDefault
    (
        contactStiffnessNames,
        "stiffness",
        dict,
        dem::ContactParameters::Stiffness::modulus
    );

    if (p.stiffness == dem::ContactParameters::Stiffness::modulus)
    {
        p.modulus =
            getChecked(dict, "modulus", positive, "a modulus Ec > 0 [Pa]");
        p.stiffnessRatio =
            getChecked(dict, "stiffnessRatio", positive, "kn/ks > 0");
    }

    p.friction =
        getChecked(dict, "friction", nonNegative, "a coefficient >= 0");

    p.rollingFriction = getCheckedOrDefault
    (
        dict, "rollingFriction", 0.0, nonNegative,
        "a rolling resistance coefficient >= 0"
    );

    return p;
}


Foam::bpm::particleStiffnessParameters Foam::bpm::readParticleStiffness
(
    const dictionary& dict
)
{
    particleStiffnessParameters k;

    const auto mode = bpmCompat::getEnumOrDefault
    (
        contactStiffnessNames,
        "stiffness",
        dict,
        dem::ContactParameters::Stiffness::modulus
    );

    if (mode == dem::ContactParameters::Stiffness::series)
    {
        k.normal = getChecked
        (
            dict, "normalStiffness", positive, "a stiffness > 0 [N/m]"
        );
        k.shear = getChecked
        (
            dict, "shearStiffness", positive, "a stiffness > 0 [N/m]"
        );
    }

    return k;
}


dem::BondParameters Foam::bpm::readBondParameters(const dictionary& dict)
{
    dem::BondParameters p;

    p.modulus = getChecked(dict, "modulus", positive, "a modulus Eb > 0 [Pa]");
    p.stiffnessRatio =
        getChecked(dict, "stiffnessRatio", positive, "kn_b/ks_b > 0");
    p.radiusMultiplier = getCheckedOrDefault
    (
        dict, "radiusMultiplier", 1.0, positive, "lambda > 0"
    );

    p.tensileStrength =
        getChecked(dict, "tensileStrength", positive, "a strength > 0 [Pa]");
    p.tensileStrengthStd = getCheckedOrDefault
    (
        dict, "tensileStrengthStd", 0.0, nonNegative, "a deviation >= 0 [Pa]"
    );

    p.cohesion =
        getChecked(dict, "cohesion", positive, "a cohesion > 0 [Pa]");
    p.cohesionStd = getCheckedOrDefault
    (
        dict, "cohesionStd", 0.0, nonNegative, "a deviation >= 0 [Pa]"
    );

    p.frictionAngle = degToRad
    (
        getCheckedOrDefault
        (
            dict,
            "frictionAngle",
            0.0,
            [](const scalar phi) { return phi >= 0 && phi < 90; },
            "an angle in [0, 90) [deg]"
        )
    );

    p.gapTolerance = getCheckedOrDefault
    (
        dict, "gapTolerance", 0.0, nonNegative, "a gap >= 0 [m]"
    );

    p.strengthDistribution = bpmCompat::getEnumOrDefault
    (
        bondStrengthDistributionNames,
        "strengthDistribution",
        dict,
        dem::BondParameters::Distribution::normal
    );

    p.momentFactor = getCheckedOrDefault
    (
        dict,
        "momentFactor",
        1.0,
        [](const scalar b) { return b >= 0 && b <= 1; },
        "a moment contribution factor beta in [0, 1]"
    );

    p.strengthGroups = label
    (
        getCheckedOrDefault
        (
            dict,
            "strengthGroups",
            1.0,
            [](const scalar n) { return n >= 1 && n <= 1000 && n == std::floor(n); },
            "an integer number of groups in [1, 1000]"
        )
    );

    p.groupReduction = getCheckedOrDefault
    (
        dict,
        "groupReduction",
        0.0,
        [](const scalar r) { return r >= 0 && r < 1; },
        "a reduction in [0, 1)"
    );

    p.model = bpmCompat::getEnumOrDefault
    (
        bondModelNames, "model", dict, dem::BondParameters::Model::parallel
    );
    const dictionary* fjDict = dict.findDict("flatJoint");
    for
    (
        const char* keyword :
        {
            "radialElements", "angularElements", "gappedFraction",
            "installationGap", "residualFriction"
        }
    )
    {
        if (dict.found(keyword))
        {
            FatalIOErrorInFunction(dict)
                << "Entry '" << keyword << "' in " << dict.name()
                << " belongs in the sub-dictionary flatJoint { }, with"
                << " model flatJoint" << nl << exit(FatalIOError);
        }
    }
    if (p.model == dem::BondParameters::Model::flatJoint)
    {
        if (!fjDict)
        {
            FatalIOErrorInFunction(dict)
                << "Missing sub-dictionary 'flatJoint' in " << dict.name()
                << ": model flatJoint needs flatJoint { radialElements N;"
                << " angularElements N; } (optional: gappedFraction,"
                << " installationGap, residualFriction)" << nl
                << exit(FatalIOError);
        }
        const dictionary& fj = *fjDict;
        const auto count = [&](const char* keyword, scalar least)
        {
            return int
            (
                getChecked
                (
                    fj, keyword,
                    [&](const scalar n)
                    {
                        return n >= least && n <= 64 && n == std::floor(n);
                    },
                    least > 1
                  ? "an integer number of sectors in [3, 64]"
                  : "an integer number of rings in [1, 64]"
                )
            );
        };
        p.flatJoint.radialElements = count("radialElements", 1);
        p.flatJoint.angularElements = count("angularElements", 3);
        p.flatJoint.gappedFraction = getCheckedOrDefault
        (
            fj, "gappedFraction", 0.0,
            [](const scalar f) { return f >= 0 && f <= 1; },
            "a fraction of the elements in [0, 1]"
        );
        p.flatJoint.installationGap = getCheckedOrDefault
        (
            fj, "installationGap", 0.0, nonNegative, "a gap >= 0 [m]"
        );
        p.flatJoint.residualFriction = getCheckedOrDefault
        (
            fj, "residualFriction", 0.0, nonNegative,
            "a friction coefficient >= 0 of the unbonded elements"
        );
    }
    else if (fjDict)
    {
        FatalIOErrorInFunction(*fjDict)
            << "Sub-dictionary 'flatJoint' in " << dict.name()
            << " is given with model parallel: set model flatJoint, or"
            << " remove it" << nl << exit(FatalIOError);
    }

    // The Weibull shape must exist for the CoV asked for
    if (p.strengthDistribution == dem::BondParameters::Distribution::weibull)
    {
        const auto checkCoV = [&](const char* keyword, scalar sd, scalar mean)
        {
            const scalar cov = sd/mean;
            if (sd > 0 && !(cov >= 1e-5 && cov <= 10))
            {
                invalidEntry
                (
                    dict, keyword, sd,
                    "a deviation whose CoV (std/mean) is 0 or in [1e-5, 10]"
                    " for a Weibull distribution"
                );
            }
        };
        checkCoV("tensileStrengthStd", p.tensileStrengthStd, p.tensileStrength);
        checkCoV("cohesionStd", p.cohesionStd, p.cohesion);
    }

    return p;
}


dem::IntegrationParameters Foam::bpm::readIntegrationParameters
(
    const dictionary& dict
)
{
    dem::IntegrationParameters p;

    p.damping = getCheckedOrDefault
    (
        dict,
        "damping",
        p.damping,
        [](const scalar a) { return a >= 0 && a < 1; },
        "a damping coefficient in [0, 1)"
    );
    p.safety = getCheckedOrDefault
    (
        dict,
        "safety",
        p.safety,
        [](const scalar s) { return s > 0 && s <= 1; },
        "a fraction of the critical time step in (0, 1]"
    );
    p.timeStep = getCheckedOrDefault
    (
        dict, "timeStep", p.timeStep, nonNegative, "0 (automatic) or > 0 [s]"
    );
    p.skin = getCheckedOrDefault
    (
        dict, "skin", p.skin, nonNegative, "0 (automatic) or > 0 [m]"
    );
    p.gravity = toDem
    (
        dict.getOrDefault<vector>("gravity", toFoam(p.gravity))
    );
    p.densityScaling =
        dict.getOrDefault<bool>("densityScaling", p.densityScaling);

    const label sortInterval =
        dict.getOrDefault<label>("sortInterval", p.sortInterval);
    if (sortInterval < 0)
    {
        invalidEntry(dict, "sortInterval", sortInterval, "an interval >= 0");
    }
    p.sortInterval = sortInterval;

    return p;
}


dem::PackingParameters Foam::bpm::readPackingParameters
(
    const dictionary& dict,
    const label seed
)
{
    dem::PackingParameters p;

    const vector lo = dict.get<vector>("min");
    p.lo = toDem(lo);

    const label nParticles = dict.getOrDefault<label>("nParticles", 0);
    if (nParticles < 0)
    {
        invalidEntry
        (
            dict, "nParticles", nParticles, "0 (fill to porosity) or > 0"
        );
    }
    p.nParticles = std::size_t(nParticles);

    // Without max the packing sizes a cube for nParticles (hi == lo)
    vector hi(lo);
    if (nParticles == 0 || dict.found("max", keyType::LITERAL))
    {
        hi = dict.get<vector>("max");

        for (direction d = 0; d < vector::nComponents; ++d)
        {
            if (hi[d] <= lo[d])
            {
                FatalIOErrorInFunction(dict)
                    << "Entry 'max' " << hi << " in dictionary "
                    << dict.name() << " is not above 'min' " << lo
                    << " in component " << vector::componentNames[d]
                    << "; expected a box with max > min" << nl
                    << exit(FatalIOError);
            }
        }
    }
    p.hi = toDem(hi);

    p.rMin = getChecked(dict, "rMin", positive, "a radius > 0 [m]");
    p.rMax = getChecked(dict, "rMax", positive, "a radius > 0 [m]");
    if (p.rMin > p.rMax)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'rMin' " << p.rMin << " is larger than 'rMax' "
            << p.rMax << " in dictionary " << dict.name()
            << "; expected rMin <= rMax" << nl
            << exit(FatalIOError);
    }

    p.porosity = getCheckedOrDefault
    (
        dict,
        "porosity",
        p.porosity,
        [](const scalar n) { return n > 0 && n < 1; },
        "a porosity in (0, 1)"
    );
    p.density =
        getChecked(dict, "density", positive, "a density > 0 [kg/m^3]");
    p.modulus = getCheckedOrDefault
    (
        dict, "packingModulus", p.modulus, positive, "a modulus > 0 [Pa]"
    );

    const label relaxSteps =
        dict.getOrDefault<label>("relaxSteps", p.relaxSteps);
    if (relaxSteps <= 0)
    {
        invalidEntry(dict, "relaxSteps", relaxSteps, "a step count > 0");
    }
    p.relaxSteps = relaxSteps;

    p.seed = std::uint64_t(seed);

    return p;
}


void Foam::bpm::readWall(const dictionary& dict, dem::Wall& wall)
{
    wall.motion = bpmCompat::getEnum(wallMotionNames, "motion", dict);

    switch (wall.motion)
    {
        case dem::Wall::Motion::fixed:
        {
            wall.velocity = dem::Vec3{0, 0, 0};
            break;
        }

        case dem::Wall::Motion::velocity:
        {
            wall.velocity = toDem(dict.get<vector>("velocity"));
            break;
        }

        case dem::Wall::Motion::servo:
        {
            wall.velocity = dem::Vec3{0, 0, 0};
            wall.targetStress = getChecked
            (
                dict, "targetStress", nonNegative, "a stress >= 0 [Pa]"
            );
            wall.gain = getCheckedOrDefault
            (
                dict, "gain", 0.0, anyValue, "a gain [m/(s Pa)]"
            );
            wall.maxSpeed = getCheckedOrDefault
            (
                dict, "maxSpeed", 1.0, positive, "a speed > 0 [m/s]"
            );
            break;
        }
    }

    wall.friction = getCheckedOrDefault
    (
        dict, "friction", wall.friction, nonNegative, "a coefficient >= 0"
    );
}


// ************************************************************************* //
