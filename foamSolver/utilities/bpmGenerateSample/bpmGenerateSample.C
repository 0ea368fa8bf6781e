/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Application
    bpmGenerateSample

Group
    grpPreProcessingUtilities

Description
    Generates a bonded rock sample (SPEC 3, Genesis) from the case's
    constant/demProperties and writes the whole DEM state to
    constant/sample.h5 (dem::io::writeState; readable with
    dem::io::readState by the lab-test utilities and bpmFoam).

    PFC's procedure (Potyondy & Cundall 2004,
    doi:10.1016/j.ijrmms.2004.09.011), in libdem's dem::generateSample:
    radius-expansion packing of the sample box (dem::packBox); servo walls
    install a small isotropic stress, unbonded (installStress,
    installFriction); floating particles (fewer than 3 contacts) are grown
    until they touch 3 neighbours; particles that intersect the optional
    cylindrical borehole are deleted; the contacts are bonded.

    Report: on stdout and in postProcessing/sample/report.dat (particle
    count, porosity of the box minus the borehole, coordination number,
    bonds per particle, locked-in stress, floating particles, time taken;
    see doc/utilities/bpmGenerateSample.md).

    A bad entry stops with FATAL IO ERROR naming the file and the keyword,
    before anything is computed; nothing is written unless the whole
    genesis succeeded.

    In parallel (mpirun -np N bpmGenerateSample -parallel, in the case as
    it is: no decomposePar, no mesh) the packing, the installation and the
    floater rounds step decomposed over the N processes (libdem's
    decomposed World, boxes of dem::Decomposition::grid), and so do the
    cutting of the bore and the bonding: each process keeps its part of
    the sample (each bond's strengths drawn by its particles' ids), and
    all write the one constant/sample.h5 together (parallel HDF5), the
    format of a serial run's. The same N gives the same sample; another N
    another sample of the same statistics (doc/utilities/bpmGenerateSample.md).

    With -installed FILE the packing, the installation and the floater
    rounds (stages 1-3) are shared between samples that differ only in
    what comes after them: the bonds, the bonded sample's contact model
    when the installation has its own (installModulus,
    installStiffnessRatio), the density, the wall friction, the borehole
    and the seed of the strengths (a study's samples, each with its own
    calibrated micro-parameters). A FILE made with the same stage 1-3
    parameters is read and only the bore and the bonds are made, the same
    sample bit for bit as without it; a missing FILE is made (written
    once the whole genesis has succeeded); a FILE made with other
    parameters stops the run, naming the parameter (remove the file to
    install again). Serial runs only.

Usage
    \b bpmGenerateSample [OPTION]

    Options:
      - \par -case \<dir\>
        The case directory

      - \par -parallel
        Over the processes of mpirun (the case need not be decomposed)

      - \par -installed \<file\>
        The installed assembly (stages 1-3) to read, or to write when it
        is missing; relative to the case directory (serial only)

    constant/demProperties: \c seed, \c sample (packing and genesis entries,
    see genesisDictionaryReaders.H), \c contact, \c bond, \c integration
    as for bpmFoam (demProperties.H). Example in
    tests/cases/generateSample/constant/demProperties.

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "OFstream.H"
#include "OSspecific.H"

#include "demProperties.H"
#include "decomposeDem.H"
#include "demConversions.H"
#include "genesisDictionaryReaders.H"

#include "dem/procedures/Genesis.hpp"
#include "dem/World.hpp"
#include "dem/io/StateFile.hpp"

#include <memory>
#include <string>
#include <vector>

using namespace Foam;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- One row of the report table: name, value, unit, description
struct reportRow
{
    const char* name;
    scalar value;
    const char* unit;
    const char* description;
};


void writeReport
(
    const fileName& file,
    const fileName& caseDir,
    const std::vector<reportRow>& rows
)
{
    OFstream os(file);
    os.precision(10);

    os  << "# bpmGenerateSample report" << nl
        << "# case " << caseDir << nl
        << "# stresses compression positive; coordination number:"
        << " particle-particle contacts only; floating counts: wall"
        << " contacts included" << nl
        << "# quantity\tvalue\tunit\tdescription" << nl;

    for (const reportRow& r : rows)
    {
        os  << r.name << tab << r.value << tab << r.unit << tab
            << r.description << nl;
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Generate a bonded rock sample from constant/demProperties (pack,"
        " install stress, eliminate floaters, cut the borehole, bond) and"
        " write it to constant/sample.h5"
    );
    // -parallel steps the DEM over the processes; the case is read and
    // written undecomposed, as a serial run does
    argList::noCheckProcessorDirectories();
    argList::noFunctionObjects();
    argList::addOption
    (
        "installed",
        "file",
        "Read the packing, installation and floater rounds from this file"
        " when it was made with the same parameters, else make them and"
        " write it (relative to the case; serial only)"
    );

    #include "setRootCase.H"
    #include "createTime.H"

    // ---- input: every entry checked before anything is computed ------------

    bpm::demProperties demProperties(runTime);

    const dem::GenesisParameters params =
        bpm::readGenesisParameters(demProperties);

    demProperties.report(Info);

    Info<< "    genesis: install stress " << params.install.stress
        << " Pa (friction " << params.install.friction << "), floaters: "
        << (params.floaters.minContacts > 0 ? "grow below " : "off")
        ;
    if (params.floaters.minContacts > 0)
    {
        Info<< params.floaters.minContacts << " contacts (growth <= "
            << params.floaters.maxGrowth << ", " << params.floaters.maxRounds
            << " rounds)";
    }
    Info<< nl << "    borehole: ";
    if (params.borehole.enabled)
    {
        Info<< "axis " << bpm::axisNames[params.borehole.axis] << ", centre ("
            << params.borehole.centre[0] << ' ' << params.borehole.centre[1]
            << "), radius " << params.borehole.radius << " m";
    }
    else
    {
        Info<< "none";
    }
    Info<< nl << endl;

    const fileName statePath
    (
        runTime.globalPath()/runTime.constant()/"sample.h5"
    );
    const fileName reportDir(runTime.globalPath()/"postProcessing"/"sample");

    fileName installedPath;
    const bool shareInstalled = args.readIfPresent("installed", installedPath);
    if (shareInstalled)
    {
        installedPath.expand();
        if (!installedPath.isAbsolute())
        {
            installedPath = runTime.globalPath()/installedPath;
        }
        installedPath.clean();
        if (Pstream::parRun())
        {
            FatalErrorInFunction
                << "-installed " << installedPath << ": a serial run's"
                << " option (the installed assembly of a parallel genesis"
                << " is decomposed)" << exit(FatalError);
        }
    }

    // ---- genesis -----------------------------------------------------------

    dem::GenesisReport report;

    // libdem reports what it cannot do as C++ exceptions
    try
    {
        if (Pstream::parRun())
        {
            Info<< "Parallel: the packing, installation and floater rounds"
                << " on " << Pstream::nProcs() << " processes" << nl << endl;
        }
        const dem::GenesisLog log = [](const std::string& line)
        {
            Info<< "DEM: " << line.c_str() << endl;
        };
        // -installed: the installed assembly read, or kept to be written
        // with the sample
        std::unique_ptr<dem::World> installed;
        auto genesis = [&]() -> dem::World
        {
            if (!shareInstalled)
            {
                return dem::generateSample
                (
                    params, report, log, bpm::demCommunicator()
                );
            }
            if (isFile(installedPath))
            {
                Info<< "Installed assembly: reading "
                    << runTime.relativePath(installedPath) << nl << endl;
                return dem::bondAssembly
                (
                    dem::readInstalled(installedPath, params, report),
                    params, report, log
                );
            }
            installed.reset
            (
                new dem::World(dem::installAssembly(params, report, log))
            );
            return dem::bondAssembly(*installed, params, report, log);
        };
        const dem::World world = genesis();

        // ---- report --------------------------------------------------------

        if (!report.installConverged)
        {
            WarningInFunction
                << "The installation did not converge in installMaxSteps "
                << label(params.install.maxSteps) << " steps (wall stresses"
                << " within installTolerance " << params.install.tolerance
                << " of " << params.install.stress << " Pa and force ratio"
                << " below " << params.install.forceRatio << ")" << endl;
        }
        if (mag(report.installedPorosity - params.packing.porosity) > 0.02)
        {
            WarningInFunction
                << "The installed porosity " << report.installedPorosity
                << " differs from the target " << params.packing.porosity
                << " by more than 0.02: a sample under a small stress has"
                << " the jamming porosity of its size distribution, box and"
                << " installFriction (raise installFriction for a looser"
                << " sample)" << endl;
        }

        const scalar n = scalar(report.nParticles);
        const std::vector<reportRow> rows
        ({
            {"nParticles", n, "-", "particles in the sample"},
            {"nPacked", scalar(report.nPacked), "-", "particles packed"},
            {"nDeleted", scalar(report.nDeleted), "-",
                "deleted for the borehole"},
            {"porosity", report.porosity, "-",
                "1 - particle volume/(box - borehole volume)"},
            {"targetPorosity", params.packing.porosity, "-",
                "sample/porosity"},
            {"packingPorosity", report.packingPorosity, "-",
                "after packing, before installation"},
            {"installedPorosity", report.installedPorosity, "-",
                "of the box after installation, before the borehole"},
            {"boxVolume", report.boxVolume, "m^3", "between the walls"},
            {"boreholeVolume", report.holeVolume, "m^3", "pi R^2 L"},
            {"coordinationNumber", report.coordination, "-",
                "2 contacts/particle"},
            {"nContacts", scalar(report.nContacts), "-",
                "overlapping particle pairs"},
            {"nBonds", scalar(report.nBonds), "-", "parallel bonds"},
            {"bondsPerParticle", report.bondsPerParticle, "-",
                "2 bonds/particle"},
            {"installStress", params.install.stress, "Pa",
                "target of the servo walls"},
            {"meanWallStress", report.meanWallStress, "Pa",
                "locked-in: mean of the six walls after installation"},
            {"xMinStress", report.wallStress[0], "Pa", "after installation"},
            {"xMaxStress", report.wallStress[1], "Pa", "after installation"},
            {"yMinStress", report.wallStress[2], "Pa", "after installation"},
            {"yMaxStress", report.wallStress[3], "Pa", "after installation"},
            {"zMinStress", report.wallStress[4], "Pa", "after installation"},
            {"zMaxStress", report.wallStress[5], "Pa", "after installation"},
            {"particleMeanStress", report.particleStress, "Pa",
                "locked-in: Love-Weber 1/(3V) sum |Fn| l after installation"},
            {"forceRatio", report.forceRatio, "-",
                "mean unbalanced/mean contact force after installation"},
            {"installConverged", scalar(report.installConverged), "-",
                "1: within installTolerance"},
            {"installSteps", scalar(report.installSteps), "-",
                "DEM steps of installation and floater rounds"},
            {"nFloatingInitial", scalar(report.nFloatingInitial), "-",
                "< minContacts contacts before elimination"},
            {"nFloating", scalar(report.nFloating), "-",
                "< minContacts contacts after elimination"},
            {"nFloatingFinal", scalar(report.nFloatingFinal), "-",
                "< minContacts contacts in the sample (borehole exposes)"},
            {"nGrown", scalar(report.nGrown), "-",
                "particles grown by floater elimination"},
            {"maxGrowth", report.maxGrowth, "-", "largest r/r_packed - 1"},
            {"floaterRounds", scalar(report.floaterRounds), "-",
                "elimination rounds run"},
            {"packTime", report.packSeconds, "s", "wall-clock, packing"},
            {"installTime", report.installSeconds, "s",
                "wall-clock, installation and floaters"},
            {"bondTime", report.bondSeconds, "s",
                "wall-clock, borehole and bonds"},
            {"totalTime", report.totalSeconds, "s",
                "wall-clock, genesis (pack + install + bond)"},
            {"installedRead", scalar(report.installedRead), "-",
                "1: packing and installation read (-installed; their"
                " times the run's that made them)"},
        });

        Info<< nl << "Sample" << nl
            << "    particles             " << label(n) << " ("
            << label(report.nPacked) << " packed, " << label(report.nDeleted)
            << " deleted for the borehole)" << nl
            << "    box                   " << bpm::toFoam(report.lo) << ' '
            << bpm::toFoam(report.hi) << nl
            << "    porosity              " << report.porosity
            << " (of the box minus the borehole; target "
            << params.packing.porosity << ", installed box "
            << report.installedPorosity << ")" << nl
            << "    coordination number   " << report.coordination << nl
            << "    bonds per particle    " << report.bondsPerParticle
            << " (" << label(report.nBonds) << " bonds)" << nl
            << "    locked-in stress      " << report.meanWallStress
            << " Pa (mean wall), " << report.particleStress
            << " Pa (Love-Weber mean)" << nl
            << "    floating particles    " << label(report.nFloating)
            << " after elimination (" << label(report.nFloatingInitial)
            << " before; " << label(report.nGrown) << " grown, at most "
            << 100*report.maxGrowth << " %); " << label(report.nFloatingFinal)
            << " in the sample" << nl
            << "    time                  " << report.totalSeconds << " s";
        if (report.installedRead)
        {
            Info<< " (packing and installation read from "
                << runTime.relativePath(installedPath) << ": "
                << report.bondSeconds << " s in this run)";
        }
        Info<< nl << endl;

        // ---- output: only now that everything succeeded --------------------

        // In parallel every process holds its part of the sample: all
        // write the one file (collective; serial files and parallel ones
        // are the same format)
        dem::io::writeState(world, statePath);
        if (Pstream::master())
        {
            mkDir(reportDir);
            writeReport(reportDir/"report.dat", runTime.globalPath(), rows);
        }
        Info<< "Wrote " << runTime.relativePath(statePath) << nl;
        if (installed)
        {
            dem::writeInstalled(*installed, params, report, installedPath);
            Info<< "Wrote " << runTime.relativePath(installedPath)
                << " (the installed assembly)" << nl;
        }
        Info<< "Wrote "
            << runTime.relativePath(reportDir/"report.dat") << nl << endl;
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction
            << "DEM genesis (libdem): " << e.what() << nl
            << "    from " << demProperties.objectPath()
            << exit(FatalError);
    }

    runTime.printExecutionTime(Info);

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
