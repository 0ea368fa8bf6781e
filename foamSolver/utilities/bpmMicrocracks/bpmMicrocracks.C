/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Application
    bpmMicrocracks

Group
    grpPreProcessingUtilities

Description
    Places natural microcracks in a bonded sample (paper section 2.5,
    SPEC 4; dem::placeMicrocracks): random flat ellipsoids delete the bonds
    whose centres they contain until a target count is reached. Reads
    constant/sample.h5, writes it back (atomically) without the deleted
    bonds, and writes postProcessing/microcracks/deletedBonds.csv (x,y,z of
    the deleted bond centres, for bpmDUI and ParaView's CSV reader),
    ellipsoids.csv and report.dat (ellipsoids drawn and counted, bonds
    deleted, DUI of the deleted bonds over the sample's cube).

    Nothing is written if an entry is bad or the target cannot be met.

Usage
    \b bpmMicrocracks [OPTION]

    constant/microcrackProperties:
    \verbatim
    targetFraction  0.1;    // or targetBonds 480;
    aMax            2e-3;   // largest semi-axis a, b [m]
    aspect          0.1;    // c/min(a, b), (0, 1]
    clustering      0;      // probability of a clustered centre [0, 1]
    clusterSpread   1e-3;   // its standard deviation [m]
    seed            1;
    nMax            6;      // DUI levels
    \endverbatim

    The entries, their defaults and checks: coupling/microcracks/
    microcrackDictionaryReaders.H (shared with bpmCalibrate's microcracks).

    Options: \c -state \<file\> (default constant/sample.h5).

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "IOdictionary.H"
#include "OFstream.H"
#include "OSspecific.H"

#include "demDictionaryReaders.H"
#include "microcrackDictionaryReaders.H"
#include "demFiles.H"

#include "dem/procedures/Microcracks.hpp"
#include "dem/World.hpp"
#include "dem/analysis/Dui.hpp"
#include "dem/io/StateFile.hpp"

#include <cmath>

using namespace Foam;

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Delete the bonds inside random flat ellipsoids (natural"
        " microcracks) of the sample in constant/sample.h5"
    );
    argList::noParallel();
    argList::noFunctionObjects();
    argList::addOption
    (
        "state", "file", "DEM state (default constant/sample.h5)"
    );

    #include "setRootCase.H"
    #include "createTime.H"

    // ---- input -------------------------------------------------------------

    IOdictionary dict
    (
        IOobject
        (
            "microcrackProperties",
            runTime.constant(),
            runTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    );

    fileName statePath = args.getOrDefault<fileName>
    (
        "state", runTime.constantPath()/"sample.h5"
    );
    if (!statePath.isAbsolute())
    {
        statePath = runTime.globalPath()/statePath;
    }

    dem::World world(bpm::emptyDemWorld());
    bpm::readDemState(world, statePath);
    const label nBonds0 = label(world.nBonds());

    const bpm::microcrackSettings settings = bpm::readMicrocrackSettings(dict);
    const label nMax = settings.nMax;

    Info<< "Sample: " << label(world.particles().size()) << " particles, "
        << nBonds0 << " bonds" << nl << endl;

    // ---- placement ---------------------------------------------------------

    const bpm::microcrackPlacement placed =
        bpm::placeMicrocracks(settings, dict, world);
    const dem::MicrocrackParameters& mp = placed.params;
    const dem::MicrocrackReport& rep = placed.report;
    const dem::analysis::DuiResult& dui = placed.dui;
    Info<< "Microcracks: " << bpm::microcrackSummary(mp).c_str() << nl
        << endl;

    // ---- output ------------------------------------------------------------

    const fileName dir = runTime.globalPath()/"postProcessing"/"microcracks";
    mkDir(dir);
    {
        OFstream os(dir/"deletedBonds.csv");
        os.precision(12);
        os  << "x,y,z" << nl;
        for (const dem::Vec3& p : rep.deletedCentres)
        {
            os  << p.x << ',' << p.y << ',' << p.z << nl;
        }
    }
    {
        OFstream os(dir/"ellipsoids.csv");
        os.precision(12);
        os  << "x,y,z,alpha,beta,gamma,a,b,c,deleted" << nl;
        for (const dem::Ellipsoid& e : rep.ellipsoids)
        {
            os  << e.centre.x << ',' << e.centre.y << ',' << e.centre.z << ','
                << e.angles[0] << ',' << e.angles[1] << ',' << e.angles[2]
                << ',' << e.a << ',' << e.b << ',' << e.c << ','
                << label(e.deleted) << nl;
        }
    }
    {
        OFstream os(dir/"report.dat");
        os.precision(12);
        os  << "# bpmMicrocracks report" << nl
            << "# quantity\tvalue" << nl
            << "bondsBefore\t" << nBonds0 << nl
            << "targetBonds\t" << label(mp.targetBonds) << nl
            << "bondsDeleted\t" << label(rep.deleted) << nl
            << "bondsAfter\t" << label(world.nBonds()) << nl
            << "ellipsoidsDrawn\t" << label(rep.drawn) << nl
            << "ellipsoidsCounted\t" << label(rep.counted) << nl
            << "DUI\t" << dui.dui << nl
            << "nMax\t" << nMax << nl;
        for (label n = 0; n <= nMax; ++n)
        {
            os  << "f" << n << '\t' << dui.f[n] << nl;
        }
    }
    try
    {
        dem::io::writeState(world, statePath);
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction << e.what() << exit(FatalError);
    }

    Info<< "Ellipsoids drawn " << label(rep.drawn) << ", counted "
        << label(rep.counted) << nl
        << "Bonds deleted " << label(rep.deleted) << " of " << nBonds0
        << " (" << 100.0*scalar(rep.deleted)/scalar(nBonds0) << " %)" << nl
        << "Wrote " << statePath << " and " << dir << nl;
    Sout.precision(12);
    Sout<< nl << "DUI = " << dui.dui << endl;

    return 0;
}


// ************************************************************************* //
