/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

\*---------------------------------------------------------------------------*/

#include "fluidProperties.H"
#include "Time.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{
    defineTypeNameAndDebug(fluidProperties, 0);
}
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

Foam::scalar readPositive(const Foam::dictionary& dict, const Foam::word& key)
{
    const Foam::scalar value = dict.get<Foam::scalar>(key);
    if (!(value > 0))
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' in " << dict.name() << " is " << value
            << "; expected a value > 0" << Foam::nl
            << Foam::exit(Foam::FatalIOError);
    }
    return value;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::bpm::fluidProperties::fluidProperties(const objectRegistry& obr)
:
    IOdictionary
    (
        IOobject
        (
            "transportProperties",
            obr.time().constant(),
            obr,
            IOobject::MUST_READ_IF_MODIFIED,
            IOobject::NO_WRITE
        )
    ),
    rho_("rho", dimDensity, readPositive(*this, "rho")),
    nu_("nu", dimViscosity, 0),
    compressibility_("compressibility", dimless/dimPressure, 0),
    p0_("p0", dimPressure, 0)
{
    const bool hasMu = found("mu");
    const bool hasNu = found("nu");

    if (hasMu == hasNu)
    {
        FatalIOErrorInFunction(*this)
            << "Give the viscosity as one of 'mu' [Pa s] or 'nu' [m^2/s] in "
            << name() << (hasMu ? " (both are given)" : " (neither is given)")
            << nl << exit(FatalIOError);
    }

    nu_.value() =
        hasNu
      ? readPositive(*this, "nu")
      : readPositive(*this, "mu")/rho_.value();

    compressibility_.value() =
        getOrDefault<scalar>("compressibility", 0);

    if (!(compressibility_.value() >= 0))
    {
        FatalIOErrorInFunction(*this)
            << "Entry 'compressibility' in " << name() << " is "
            << compressibility_.value()
            << "; expected c_f >= 0 [1/Pa] (0: incompressible)" << nl
            << exit(FatalIOError);
    }

    if (compressible())
    {
        if (!found("p0"))
        {
            FatalIOErrorInFunction(*this)
                << "With 'compressibility' " << compressibility_.value()
                << " > 0 in " << name() << " the reference pressure 'p0' [Pa]"
                << " (where rho = rho0) is needed" << nl
                << exit(FatalIOError);
        }
        p0_.value() = get<scalar>("p0");
    }
}


// ************************************************************************* //
