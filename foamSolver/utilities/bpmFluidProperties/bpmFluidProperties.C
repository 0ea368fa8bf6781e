/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Application
    bpmFluidProperties

Group
    grpPreProcessingUtilities

Description
    Density, isothermal compressibility and viscosity of the real fluids of
    coupling/correlations at one state (T, p): the numbers the solver's
    fluid-property model uses per cell, for checking a case's inlet or
    initial state by hand.

      - CO2:   Span & Wagner (1996) equation of state (stable phase), Fenghour
               et al. (1998) viscosity; 216.592-1100 K, p <= 300 MPa
               (30 MPa above 1000 K), below the melting pressure
               (doi:10.1063/1.555991, doi:10.1063/1.556013)
      - water: IAPWS-IF97 region 1 (compressed liquid, 273.15-623.15 K,
               p_sat(T) <= p <= 100 MPa), IAPWS 2008 viscosity
               (doi:10.1115/1.483186, doi:10.1063/1.3088050)

    Prints exactly three lines, ten significant digits:
    \verbatim
        rho = <kg/m^3>
        cf = <1/Pa>
        mu = <Pa s>
    \endverbatim
    An unknown model, a missing or non-numeric option, or a state outside
    the model's range stops with a FATAL ERROR naming the option and its
    value (exit status 1). Equations, ranges and check values:
    doc/models/fluidProperties.md.

Usage
    \b bpmFluidProperties -model CO2|water -T \<K\> -p \<Pa\>

    Options:
      - \par -model \<word\>
        CO2 or water
      - \par -T \<K\>
        Temperature [K]
      - \par -p \<Pa\>
        Pressure [Pa]

    Example: \c bpmFluidProperties -model CO2 -T 313.15 -p 1e7

\*---------------------------------------------------------------------------*/

#include "argList.H"

#include "CO2SpanWagner.hpp"
#include "waterIF97.hpp"

#include <cstdio>
#include <stdexcept>
#include <string>

using namespace Foam;

namespace
{

//- The number given to a required option; stops naming the option if it
//  is missing or not a number
scalar readNumber(const argList& args, const word& opt)
{
    if (!args.found(opt))
    {
        FatalErrorInFunction
            << "Option -" << opt << " is required"
            << " (bpmFluidProperties -model CO2|water -T <K> -p <Pa>)"
            << exit(FatalError);
    }
    scalar value = 0;
    if (!readScalar(args[opt], value))
    {
        FatalErrorInFunction
            << "Option -" << opt << " '" << args[opt].c_str()
            << "': not a number" << exit(FatalError);
    }
    return value;
}

//- x with ten significant digits, trailing zeros kept
std::string digits(double x)
{
    char buf[40];
    std::snprintf(buf, sizeof(buf), "%#.10g", x);
    return buf;
}

} // End anonymous namespace


int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Density, isothermal compressibility and viscosity of CO2"
        " (Span-Wagner, Fenghour) or compressed liquid water (IAPWS-IF97"
        " region 1, IAPWS 2008) at one state (T, p)"
    );
    argList::noBanner();
    argList::noParallel();
    argList::removeOption("case");      // no case: one state, one answer
    argList::addOption("model", "word", "CO2 or water");
    argList::addOption("T", "K", "temperature [K]");
    argList::addOption("p", "Pa", "pressure [Pa]");

    argList args(argc, argv);

    if (!args.found("model"))
    {
        FatalErrorInFunction
            << "Option -model is required: CO2 or water"
            << exit(FatalError);
    }
    const word model = args.get<word>("model");
    if (model != "CO2" && model != "water")
    {
        FatalErrorInFunction
            << "Option -model " << model << ": unknown model. Valid models:"
            << " CO2, water" << exit(FatalError);
    }
    const scalar T = readNumber(args, "T");
    const scalar p = readNumber(args, "p");

    double rho = 0, cf = 0, mu = 0;
    try
    {
        if (model == "CO2")
        {
            const bpm::correlations::co2::State s =
                bpm::correlations::co2::state(T, p);
            rho = s.rho;
            cf = s.cf;
            mu = s.mu;
        }
        else
        {
            const bpm::correlations::water::State s =
                bpm::correlations::water::state(T, p);
            rho = s.rho;
            cf = s.cf;
            mu = s.mu;
        }
    }
    catch (const std::domain_error& e)
    {
        FatalErrorInFunction
            << "Options -model " << model << " -T " << args["T"].c_str()
            << " -p " << args["p"].c_str() << ": " << e.what()
            << exit(FatalError);
    }

    Info<< "rho = " << digits(rho).c_str() << nl
        << "cf = " << digits(cf).c_str() << nl
        << "mu = " << digits(mu).c_str() << endl;

    return 0;
}


// ************************************************************************* //
