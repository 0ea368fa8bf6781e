/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

\*---------------------------------------------------------------------------*/

#include "fluidProperties.H"
#include "Time.H"
#include "volFields.H"

#include "CO2SpanWagner.hpp"
#include "waterIF97.hpp"

#include <stdexcept>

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

//- A value in (0, upper]; FatalIOError naming the file and key otherwise.
//  The upper bounds keep the products of the fluid's terms finite (a
//  viscosity or compressibility of 1e300 overflowed): far above any fluid
//  here (rho 1e5 kg/m^3, mu 1e6 Pa s: a bitumen; c_f 1e-3 1/Pa: an ideal
//  gas at 1 kPa)
Foam::scalar readPositive
(
    const Foam::dictionary& dict,
    const Foam::word& key,
    const Foam::scalar upper = 1e20
)
{
    const Foam::scalar value = dict.get<Foam::scalar>(key);
    if (!(value > 0 && value <= upper))
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' in " << dict.name() << " is " << value
            << "; expected a value > 0 and <= " << upper << Foam::nl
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
    rho_("rho", dimDensity, 0),
    nu_("nu", dimViscosity, 0),
    compressibility_("compressibility", dimless/dimPressure, 0),
    p0_("p0", dimPressure, 0),
    model_(getOrDefault<word>("model", "constant")),
    T_(0),
    pressureOffset_(0)
{
    if (model_ != "constant" && model_ != "CO2" && model_ != "water")
    {
        FatalIOErrorInFunction(*this)
            << "Entry 'model' in " << name() << " is " << model_
            << "; expected one of 3(constant CO2 water)" << nl
            << exit(FatalIOError);
    }

    if (variable())
    {
        T_ = readPositive(*this, "temperature");
        pressureOffset_ = readPositive(*this, "pressureOffset");
        std::string why;
        const bool ok =
            model_ == "CO2"
          ? ::bpm::correlations::co2::inRange(T_, pressureOffset_, &why)
          : ::bpm::correlations::water::inRange(T_, pressureOffset_, &why);
        if (!ok)
        {
            FatalIOErrorInFunction(*this)
                << "Entries 'temperature' " << T_ << " K and 'pressureOffset' "
                << pressureOffset_ << " Pa in " << name()
                << " are outside the " << model_ << " model's range: "
                << why.c_str() << nl << exit(FatalIOError);
        }
        scalar rho = 0, cf = 0, mu = 0;
        try
        {
            if (model_ == "CO2")
            {
                const auto s =
                    ::bpm::correlations::co2::state(T_, pressureOffset_);
                rho = s.rho; cf = s.cf; mu = s.mu;
            }
            else
            {
                const auto s =
                    ::bpm::correlations::water::state(T_, pressureOffset_);
                rho = s.rho; cf = s.cf; mu = s.mu;
            }
        }
        catch (const std::exception& e)
        {
            FatalIOErrorInFunction(*this)
                << "The " << model_ << " model at 'temperature' " << T_
                << " K and 'pressureOffset' " << pressureOffset_ << " Pa in "
                << name() << ": " << e.what() << nl << exit(FatalIOError);
        }
        rho_.value() = rho;
        nu_.value() = mu/rho;
        compressibility_.value() = cf;
        p0_.value() = 0;
        return;
    }

    rho_.value() = readPositive(*this, "rho", 1e5);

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
      ? readPositive(*this, "nu", 1e6/rho_.value())
      : readPositive(*this, "mu", 1e6)/rho_.value();

    compressibility_.value() =
        getOrDefault<scalar>("compressibility", 0);

    if (!(compressibility_.value() >= 0 && compressibility_.value() <= 1e-3))
    {
        FatalIOErrorInFunction(*this)
            << "Entry 'compressibility' in " << name() << " is "
            << compressibility_.value()
            << "; expected 0 <= c_f <= 1e-3 [1/Pa] (0: incompressible)" << nl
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
        if (!(mag(p0_.value()) <= 1e10))
        {
            FatalIOErrorInFunction(*this)
                << "Entry 'p0' in " << name() << " is " << p0_.value()
                << "; expected a pressure [Pa] with |p0| <= 1e10" << nl
                << exit(FatalIOError);
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::bpm::fluidProperties::correct
(
    const volScalarField& p,
    volScalarField& rho,
    volScalarField& psi,
    volScalarField& mu
) const
{
    if (!variable())
    {
        return;
    }

    const bool co2 = model_ == "CO2";
    const auto eval = [&](const scalar pRel, const label celli)
    {
        const scalar pAbs = pRel + pressureOffset_;
        try
        {
            if (co2)
            {
                const auto s = ::bpm::correlations::co2::state(T_, pAbs);
                return vector(s.rho, s.rho*s.cf, s.mu);
            }
            const auto s = ::bpm::correlations::water::state(T_, pAbs);
            return vector(s.rho, s.rho*s.cf, s.mu);
        }
        catch (const std::exception& e)
        {
            FatalErrorInFunction
                << "The " << model_ << " model (" << name() << ") in cell "
                << celli << ": T " << T_ << " K, p " << pAbs
                << " Pa (absolute; bpmFoam's p " << pRel << " Pa): "
                << e.what() << exit(FatalError);
        }
        return vector::zero;
    };

    forAll(p, celli)
    {
        const vector s = eval(p[celli], celli);
        rho[celli] = s.x();
        psi[celli] = s.y();
        mu[celli] = s.z();
    }
    forAll(p.boundaryField(), patchi)
    {
        const fvPatchScalarField& pp = p.boundaryField()[patchi];
        const labelUList& faceCells = pp.patch().faceCells();
        forAll(pp, facei)
        {
            const vector s = eval(pp[facei], faceCells[facei]);
            rho.boundaryFieldRef()[patchi][facei] = s.x();
            psi.boundaryFieldRef()[patchi][facei] = s.y();
            mu.boundaryFieldRef()[patchi][facei] = s.z();
        }
    }
}


// ************************************************************************* //
