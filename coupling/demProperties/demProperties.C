/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

\*---------------------------------------------------------------------------*/

#include "demProperties.H"
#include "demConversions.H"
#include "unitConversion.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{
    defineTypeNameAndDebug(demProperties, 0);
}
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    // The seed, checked before any member that uses it is built
    Foam::label readSeed(const Foam::dictionary& dict)
    {
        const Foam::label seed = dict.getOrDefault<Foam::label>("seed", 1);
        if (seed < 0)
        {
            Foam::bpm::invalidEntry(dict, "seed", seed, "a seed >= 0");
        }
        return seed;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::bpm::demProperties::demProperties(const Time& runTime)
:
    IOdictionary
    (
        IOobject
        (
            "demProperties",
            runTime.constant(),
            runTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    ),
    seed_(readSeed(*this)),
    contact_(readContactParameters(subDict("contact"))),
    particleStiffness_(readParticleStiffness(subDict("contact"))),
    wallFriction_
    (
        getCheckedOrDefault
        (
            subDict("contact"),
            "wallFriction",
            0.0,
            [](const scalar mu) { return mu >= 0; },
            "a coefficient >= 0"
        )
    ),
    bond_(readBondParameters(subDict("bond"))),
    integration_(readIntegrationParameters(subOrEmptyDict("integration"))),
    packing_(readPackingParameters(subDict("sample"), seed_)),
    stages_(*this, boxWallNames())
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::bpm::demProperties::report(Ostream& os) const
{
    os  << "DEM parameters from " << filePath() << nl
        << "    contact: " << contactStiffnessNames[contact_.stiffness];
    if (contact_.stiffness == dem::ContactParameters::Stiffness::modulus)
    {
        os  << ", Ec = " << contact_.modulus << " Pa, kn/ks = "
            << contact_.stiffnessRatio;
    }
    else
    {
        os  << ", kn = " << particleStiffness_.normal << " N/m, ks = "
            << particleStiffness_.shear << " N/m";
    }
    os  << ", mu = " << contact_.friction << ", wall mu = " << wallFriction_
        << nl
        << "    bond: Eb = " << bond_.modulus << " Pa, kn/ks = "
        << bond_.stiffnessRatio << ", lambda = " << bond_.radiusMultiplier
        << nl
        << "          sigma_c = " << bond_.tensileStrength << " +- "
        << bond_.tensileStrengthStd << " Pa, c = " << bond_.cohesion
        << " +- " << bond_.cohesionStd << " Pa, phi = "
        << radToDeg(bond_.frictionAngle) << " deg" << nl
        << "    integration: damping = " << integration_.damping
        << ", safety = " << integration_.safety << ", dt = "
        << (integration_.timeStep > 0 ? "fixed " : "automatic")
        ;
    if (integration_.timeStep > 0)
    {
        os  << integration_.timeStep << " s";
    }
    os  << ", gravity = " << toFoam(integration_.gravity) << nl
        << "    sample: box " << toFoam(packing_.lo) << ' '
        << toFoam(packing_.hi) << ", radii [" << packing_.rMin << ", "
        << packing_.rMax << "] m, porosity " << packing_.porosity
        << ", density " << packing_.density << " kg/m^3, seed " << seed_
        << nl;

    if (stages_.size())
    {
        os  << "    stages:";
        for (label i = 0; i < stages_.size(); ++i)
        {
            os  << ' ' << stages_.name(i) << " (to " << stages_.endTime(i)
                << " s)";
        }
        os  << nl;
    }
}


// ************************************************************************* //
