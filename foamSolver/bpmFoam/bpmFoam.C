/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Application
    bpmFoam

Group
    grpLagrangianSolvers

Description
    Transient solver for a bonded-particle model of rock (libdem: linear
    contacts, parallel bonds, servo and velocity walls) in an OpenFOAM case,
    optionally coupled to a porosity-weighted incompressible fluid (SPEC 5,
    the paper's Eq 10-12).

    It reads constant/demProperties, packs the sample box (dem::packBox),
    bonds the contacts, and in each OpenFOAM time step runs as many DEM steps
    as fit into deltaT, with the walls following the loading stages of
    demProperties.

    With constant/couplingProperties (fluid on) each time step is:
      1. the DEM sub-cycles over deltaT with the fluid forces held constant
         (skipped with evolveParticles no: a fixed bed);
      2. exchange: particles located in cells, void fraction n
         (voidFractionModel), drag coefficients (forceModels) -> Ksl, Us;
      3. PIMPLE on the porosity-weighted momentum and pressure equations
         (UEqn.H, pEqn.H; DPMFoam's pattern, drag semi-implicit, gravity
         from constant/g if present);
      4. exchange again: the fluid forces of the new fluid state are written
         into libdem's fluidForce for the next DEM sub-cycle.
    Without the file, or with fluid off, bpmFoam is DEM only.

    Output: the usual log plus DEM lines and a progress line (every
    progressInterval time steps of system/controlDict, default 10, and at
    every write: t, DEM steps, breaks, bore pressure, ETA); at each write
    time a row of postProcessing/dem/<startTime>/walls.dat (wall stresses
    and positions, bonds, breaks), the DEM state <time>/uniform/dem.h5
    (decomposed, with parallel HDF5: one file that every processor writes
    its part of, processor0/<time>/uniform/dem.h5) and demControl and,
    with the fluid, p, U, phi, n, Ksl, Us, Fp.

    Restart (SPEC 7): a start time other than 0 (startFrom latestTime or
    startTime) reads the DEM state from <startTime>/uniform/dem.h5 instead
    of packing a sample (FatalError if it is missing) and continues the
    loading programme at the stage it had reached. It continues bit for
    bit as the uninterrupted run would have: the time value comes back
    from uniform/time (setRestartTime.H), every ascii number of the fields
    is written to 17 digits, the void fraction keeps its old time from
    the first exchange, the flow-rate bore's state is written whole, and
    the first exchange's fluid forces are checked against the state's
    (restartForceCheck.H, a log line). With startFrom latestTime a time
    directory that a kill cut short (no uniform/demControl, the last file
    of each write) is moved aside to <time>.incomplete and the run starts
    from the last complete write (skipIncompleteTimes.H).

Usage
    \b bpmFoam [OPTION]

    -parallel decomposes the fluid and the DEM: each processor's DEM is
    the particles of its mesh's box and a ghost shell around it (method
    simple or hierarchical; bpm::decomposeDem, doc/userGuide.md section 3).
    decomposeParDict's demDecomposition replicated runs the whole DEM on
    every processor instead (the reference).

    constant/couplingProperties (optional; see bpm::couplingProperties):
    \verbatim
    fluid               on;
    evolveParticles     yes;
    voidFractionModel   centre;
    forceModels         (ErgunWenYu pressureGradient);
    \endverbatim
    constant/transportProperties: rho and mu (or nu); 0/p [Pa], 0/U;
    constant/g optional. A permeability model (permeabilityModel
    bondedRock: doc/models/rockPermeability.md) solves the rock's tensor
    resistance (permeableUEqn.H, permeablePEqn.H); a borehole patch of p
    may be pressure-controlled (any fixed value) or flow-rate controlled
    (boreholeFlowRate: doc/models/injection.md); couplingProperties'
    injection { patch ...; endAfterBreaks N; stopAfterInitiation M; }
    records the injection and ends the run N breaks after its first, or M
    DEM steps after its initiation (its breakdown; injectionTable.H).

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "pimpleControl.H"
#include "bpmReconstruct.H"
#include "uniformDimensionedFields.H"
#include "IFstream.H"
#include "OFstream.H"

#include "demProperties.H"
#include "demConversions.H"
#include "createDemWorld.H"
#include "decomposeDem.H"
#include "wallsTable.H"

#include "couplingProperties.H"
#include "fluidProperties.H"
#include "couplingParticles.H"
#include "voidFractionModel.H"
#include "forceModel.H"
#include "permeabilityModel.H"
#include "bondNetwork.H"
#include "momentumExchange.H"
#include "boreholeTraction.H"
#include "demOutput.H"
#include "injectionTable.H"
#include "boreholeFlowRateFvPatchScalarField.H"

#include "dem/World.hpp"
#include "dem/io/StateFile.hpp"
#include "dem/analysis/Escape.hpp"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <thread>

#include <signal.h>
#include <unistd.h>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

//- Write the time's fields (runTime.write(), or writeAndEnd) with every
//  ascii number to 17 digits whatever writePrecision says: a uniform value
//  ("value uniform 4999999.999999999") is ascii even in binary format, and
//  a restart must read back what the run held (SPEC 7). Tables and logs
//  keep writePrecision.
bool writeExact(Foam::Time& runTime, const bool andEnd = false)
{
    const unsigned int precision = Foam::IOstream::defaultPrecision();
    const unsigned int exact = std::numeric_limits<double>::max_digits10;
    Foam::IOstream::defaultPrecision(std::max(precision, exact));
    const bool written = andEnd ? runTime.writeAndEnd() : runTime.write();
    Foam::IOstream::defaultPrecision(precision);
    return written;
}


//- The kill test's hook (tests/cases/kill): with the environment variable
//  BPMFOAM_TEST_WRITE_PAUSE set to a number of seconds, each write stops
//  that long after the part named (the fields; dem.h5), saying so in the
//  log, so that a kill can be aimed inside a write. Unset: nothing.
void writePause(const char* after)
{
    static const char* env = std::getenv("BPMFOAM_TEST_WRITE_PAUSE");
    const double seconds = env ? std::atof(env) : 0;
    if (seconds > 0)
    {
        Foam::Info<< "bpmFoam: write paused for " << seconds << " s after "
            << after << " (BPMFOAM_TEST_WRITE_PAUSE)" << Foam::endl;
        std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
    }
}


//- What a floating-point exception means, written by fpeHandler before
//  OpenFOAM's stack trace (set at every time step: setFpeMessage)
char fpeMessage[1024] = "";

//- The SIGFPE handler before fpeHandler (OpenFOAM's, with FOAM_SIGFPE)
struct sigaction fpePrevious;

void fpeHandler(int sig)
{
    // Async-signal-safe: write(2) of a prepared buffer
    const ssize_t written = ::write(STDERR_FILENO, fpeMessage,
                                    std::strlen(fpeMessage));
    static_cast<void>(written);
    if
    (
        fpePrevious.sa_handler != SIG_DFL
     && fpePrevious.sa_handler != SIG_IGN
     && fpePrevious.sa_handler != fpeHandler
    )
    {
        fpePrevious.sa_handler(sig);    // its stack trace, then the default
    }
    ::signal(sig, SIG_DFL);
    ::raise(sig);
}

//- Put fpeHandler in front of the SIGFPE handler OpenFOAM installed
void installFpeMessage()
{
    struct sigaction action;
    action.sa_handler = fpeHandler;
    sigemptyset(&action.sa_mask);
    action.sa_flags = 0;
    sigaction(SIGFPE, &action, &fpePrevious);
}

//- The message for a floating-point exception in the step to time
void setFpeMessage(const std::string& time, const std::string& lastWrite)
{
    std::snprintf
    (
        fpeMessage, sizeof(fpeMessage),
        "\n--> bpmFoam: floating-point exception in the time step to"
        " t = %s s: a value overflowed or became NaN (the fluid or the DEM"
        " diverged: a time step too large, or a sample that came apart)."
        " Nothing of this time is written; the last time written (or"
        " started from), %s, is intact. With FOAM_SIGFPE=false bpmFoam"
        " names the field and cell instead.\n\n",
        time.c_str(), lastWrite.c_str()
    );
}

} // End anonymous namespace


int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Transient solver for a bonded-particle model of rock (libdem)"
        " in an OpenFOAM case, optionally coupled to a porosity-weighted"
        " incompressible fluid (constant/couplingProperties)."
    );

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "checkControlDict.H"
    #include "skipIncompleteTimes.H"
    #include "createTime.H"
    #include "setRestartTime.H"
    #include "createMesh.H"
    #include "createFields.H"

    // The last time written (or started from): named when a run stops
    // (an escaped particle, a diverged fluid, a libdem error)
    word lastWriteTime = runTime.timeName();

    // libdem reports impossible states (a non-finite position, say) as C++
    // exceptions: turn them into OpenFOAM's fatal error
    try
    {

    #include "createDem.H"
    #include "createDemOutput.H"

    installFpeMessage();

    if (!couplingProperties.fluid())
    {
        Info<< "\nStarting time loop (DEM only)\n" << endl;

        while (runTime.run())
        {
            ++runTime;

            Info<< "Time = " << runTime.timeName() << nl << endl;
            setFpeMessage(runTime.timeName(), lastWriteTime);

            #include "demEvolve.H"
            #include "demEscape.H"

            writeExact(runTime);

            #include "demWrite.H"
            #include "progress.H"

            runTime.printExecutionTime(Info);
        }
    }
    else
    {
        pimpleControl pimple(mesh);

        #include "createFluidFields.H"
        #include "createCoupling.H"

        // At a restart the state holds the fluid forces of the writing
        // run's last exchange: the first exchange here must give them again
        const std::vector<dem::Vec3> stateFluidForce
        (
            demRestart ? demWorld.particles().fluidForce
          : std::vector<dem::Vec3>()
        );

        #include "couple.H"

        if (demRestart)
        {
            #include "restartForceCheck.H"
        }

        // The void fraction's old time from this first exchange on, so
        // that the first step's ddt(n) is (n - n_start)/dt, at time 0 and
        // at a restart alike (without it the old-time field would be made
        // in the first UEqn, after that step's exchange had set n, and
        // the first step after a restart would see ddt(n) = 0 where the
        // uninterrupted run saw the motion of the last sub-cycle)
        n.oldTime();

        couplingParticles.report(Info);

        // Particle volume the fluid sees (centre: equal to the volume of
        // the particles in the mesh unless n is clipped)
        Info<< "Coupling: solid volume of the cells, sum (1 - n) V = "
            << gSum((1 - n.primitiveField())*mesh.V()) << " m^3" << endl;

        Info<< "\nStarting time loop (fluid coupled"
            << (couplingProperties.evolveParticles() ? "" : ", fixed bed")
            << ")\n" << endl;

        while (runTime.run())
        {
            #include "CourantNo.H"

            ++runTime;

            Info<< "Time = " << runTime.timeName() << nl << endl;
            setFpeMessage(runTime.timeName(), lastWriteTime);

            if (couplingProperties.evolveParticles())
            {
                #include "demEvolve.H"
                #include "demEscape.H"
            }

            #include "couple.H"

            // --- Pressure-velocity PIMPLE corrector loop
            while (pimple.loop())
            {
                #include "UEqn.H"

                // --- PISO loop
                while (pimple.correct())
                {
                    #include "pEqn.H"
                }
            }

            #include "fluidFinite.H"
            #include "couple.H"

            // The borehole pressure of this fluid solution: the record of
            // the injection, and the pressure stored with the breaks its
            // forces cause in the next DEM sub-cycle
            {
                const scalar pBorehole = injection.boreholePressure(p);
                demWorld.setEventPressure(pBorehole);
                if (injection.active())
                {
                    progressPressure = pBorehole;
                }
                injection.write
                (
                    pBorehole,
                    label(demWorld.nBondsTotal()),
                    nDemTension + nDemShear,
                    nDemTension,
                    nDemShear,
                    injection.initiationPressure(p, demWorld)
                );

                if (injection.endNow(demWorld))
                {
                    Info<< "bpmFoam: " << injection.endReason().c_str()
                        << ": writing and ending at t = "
                        << runTime.timeName() << nl << endl;
                    writeExact(runTime, true);
                }
            }

            writeExact(runTime);

            #include "demWrite.H"
            #include "progress.H"

            Info<< "Coupling: " << couplingSeconds << " s in total ("
                << nCouplings << " exchanges: location "
                << couplingLocationSeconds << " s, void fraction "
                << couplingVoidFractionSeconds << " s, forces "
                << couplingForceSeconds << " s); DEM " << demSeconds
                << " s; wall " << std::chrono::duration<double>
                   (
                       std::chrono::steady_clock::now() - loopClockStart
                   ).count()
                << " s" << nl;
            runTime.printExecutionTime(Info);
        }

        couplingParticles.report(Info);
    }

    #include "demSummary.H"

    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction
            << "DEM (libdem): " << e.what() << nl
            << "    at time " << runTime.timeName() << ". Nothing of this"
            << " time is written; the last time written (or started from), "
            << lastWriteTime << ", is intact"
            << exit(FatalError);
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
