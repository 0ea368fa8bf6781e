/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Application
    bpmDUI

Group
    grpPostProcessingUtilities

Description
    The distribution uniformity index (paper Eq 16-19, SPEC 4) of a point
    set: the centres of the broken bonds of a DEM state, or any points from
    a CSV file. Prints f(n) for n = 0..nMax and, as the last line,
    "DUI = <value>"; writes postProcessing/DUI/<name>.dat (n, g, f, f0, f1)
    and a PNG of f, f0, f1 (bin/plotDUI, Debian's python3).

    The cube: -box, else the sample's box (first six walls, side = their
    largest span) for a state, else the points' bounding cube. Points of a
    state with symmetry planes are mirrored to the full sample first.
    Warns when L/2^nMax is below the mean particle diameter (of the state,
    or -diameter).

Usage
    \b bpmDUI [OPTION]

    Options:
      - \par -points \<file\>
        CSV of x,y,z (comma or blank separated; '#' comments; a first line
        that is not numeric is a header)
      - \par -state \<file\>
        DEM state (default constant/sample.h5): its broken bonds
      - \par -box "x0 y0 z0 L"
        Cube corner and side [m]
      - \par -nMax \<N\>
        Finest level (default 6)
      - \par -diameter \<d\>
        Mean particle diameter for the resolution warning [m]
      - \par -name \<word\>
        Name of the output table (default DUI)
      - \par -planar \<x|y|z\>
        The planar DUI of a slab: the square of -box's corner and side in
        the plane normal to the axis, 4^n sub-squares (columns through the
        slab along the axis; dem::analysis::planarUniformityIndex), for
        the fracturing samples whose bore runs through a few particle
        diameters of rock

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "IFstream.H"
#include "OFstream.H"
#include "OSspecific.H"

#include "dem/World.hpp"
#include "dem/analysis/Dui.hpp"
#include "dem/io/StateFile.hpp"
#include "demFiles.H"

#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

using namespace Foam;



int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Distribution uniformity index (paper Eq 16-19) of broken bonds"
        " or of a point set"
    );
    argList::noParallel();
    argList::addOption("points", "file", "CSV of x,y,z points");
    argList::addOption
    (
        "state", "file", "DEM state (default constant/sample.h5)"
    );
    argList::addOption("box", "\"x0 y0 z0 L\"", "cube corner and side [m]");
    argList::addOption("nMax", "N", "finest level (default 6)");
    argList::addOption("diameter", "d", "mean particle diameter [m]");
    argList::addOption("name", "word", "output table name (default DUI)");
    argList::addOption
    (
        "planar", "x|y|z",
        "planar DUI: 4^n columns along the axis through the square of the"
        " box's side"
    );

    #include "setRootCase.H"

    const fileName caseDir = args.path();
    const label nMax = args.getOrDefault<label>("nMax", 6);
    if (nMax < 0 || nMax > 20)
    {
        FatalErrorInFunction
            << "Option -nMax " << nMax << ": expected 0 <= nMax <= 20"
            << exit(FatalError);
    }
    const word name = args.getOrDefault<word>("name", "DUI");

    std::vector<dem::Vec3> points;
    dem::Vec3 x0{0, 0, 0};
    double L = 0;
    bool haveBox = false;
    double diameter = args.getOrDefault<scalar>("diameter", 0);

    if (args.found("points"))
    {
        const fileName file = args.get<fileName>("points");
        points = bpm::readPointsCsv(file.isAbsolute() ? file : caseDir/file);
        Info<< "Points: " << label(points.size()) << " from " << file << nl;
    }
    else
    {
        fileName file = args.getOrDefault<fileName>
        (
            "state", "constant/sample.h5"
        );
        if (!file.isAbsolute())
        {
            file = caseDir/file;
        }
        dem::World world(bpm::emptyDemWorld());
        bpm::readDemState(world, file);
        // Bond breaks: a flat-joint element that leaves its face bonded
        // is not a crack of its own (dem::BreakEvent::last)
        label nPartial = 0;
        for (const dem::BreakEvent& b : world.breaks())
        {
            if (b.last)
            {
                points.push_back(b.centre);
            }
            else
            {
                ++nPartial;
            }
        }
        Info<< "Broken bonds: " << label(points.size()) << " in " << file;
        if (nPartial)
        {
            Info<< " (and " << nPartial << " partial flat-joint breaks,"
                << " not counted)";
        }
        Info<< nl;

        const auto& W = world.walls();
        if (W.size() >= std::size_t(dem::nBoxWalls))
        {
            dem::Vec3 lo, hi;
            dem::boxWallBounds(W, lo, hi);
            x0 = lo;
            L = std::max(hi.x - lo.x, std::max(hi.y - lo.y, hi.z - lo.z));
            haveBox = true;
        }
        // Mirror to the full sample across the state's symmetry planes
        if (!world.symmetryPlanes().empty())
        {
            std::vector<dem::Vec3> pp, pn;
            for (const dem::SymmetryPlane& s : world.symmetryPlanes())
            {
                pp.push_back(s.point);
                pn.push_back(s.normal);
            }
            points = dem::analysis::mirrorPoints(points, pp, pn);
            Info<< "Mirrored across " << label(pp.size())
                << " symmetry planes: " << label(points.size())
                << " points" << nl;
            if (haveBox)
            {
                // The full sample's cube: the box mirrored too
                std::vector<dem::Vec3> corners{x0, x0 + dem::Vec3{L, L, L}};
                corners = dem::analysis::mirrorPoints(corners, pp, pn);
                dem::analysis::boundingCube(corners, x0, L);
            }
        }
        if (!world.particles().size())
        {
            WarningInFunction << "The state holds no particles" << nl;
        }
        double dSum = 0;
        for (const double r : world.particles().radius)
        {
            dSum += 2*r;
        }
        if (world.particles().size() && diameter <= 0)
        {
            diameter = dSum/double(world.particles().size());
        }
    }

    if (args.found("box"))
    {
        std::istringstream bs(args["box"]);
        double b[4];
        std::string extra;
        if (!(bs >> b[0] >> b[1] >> b[2] >> b[3]) || (bs >> extra) || !(b[3] > 0))
        {
            FatalErrorInFunction
                << "Option -box \"" << args["box"] << "\": expected"
                << " \"x0 y0 z0 L\" with L > 0" << exit(FatalError);
        }
        x0 = {b[0], b[1], b[2]};
        L = b[3];
        haveBox = true;
    }
    if (!haveBox)
    {
        dem::analysis::boundingCube(points, x0, L);
        if (!(L > 0))
        {
            FatalErrorInFunction
                << "No cube: give -box, or at least two distinct points"
                << exit(FatalError);
        }
    }

    int planarAxis = -1;
    if (args.found("planar"))
    {
        const word a = args["planar"];
        planarAxis = a == "x" ? 0 : a == "y" ? 1 : a == "z" ? 2 : -1;
        if (planarAxis < 0)
        {
            FatalErrorInFunction
                << "Option -planar " << a << ": expected x, y or z"
                << exit(FatalError);
        }
    }
    const dem::analysis::DuiResult r =
        planarAxis < 0
      ? dem::analysis::distributionUniformityIndex(points, x0, L, int(nMax))
      : dem::analysis::planarUniformityIndex
        (
            points, x0, L, planarAxis, int(nMax)
        );

    Info<< (planarAxis < 0 ? "Cube" : "Square (planar, columns along ")
        << (planarAxis < 0 ? "" : args["planar"] + ")")
        << ": corner (" << x0.x << ' ' << x0.y << ' ' << x0.z
        << "), side " << L << " m; nMax " << nMax << nl
        << "Points used " << label(r.nPoints) << ", outside the cube "
        << label(r.nOutside) << nl;
    if (r.nOutside)
    {
        WarningInFunction
            << label(r.nOutside) << " points lie outside the cube and are"
            << " ignored" << nl;
    }
    const double finest = L/std::pow(2.0, double(nMax));
    if (diameter > 0 && finest < diameter)
    {
        WarningInFunction
            << "The finest sub-cube (L/2^nMax = " << finest << " m) is"
            << " smaller than the mean particle diameter " << diameter
            << " m: the finest levels resolve single bonds" << nl;
    }

    const fileName dir = caseDir/"postProcessing"/"DUI";
    mkDir(dir);
    const fileName table = dir/(name + ".dat");
    {
        OFstream os(table);
        os.precision(12);
        os  << "# DUI = " << r.dui << nl
            << "# cube corner " << x0.x << ' ' << x0.y << ' ' << x0.z
            << " side " << L << "; points " << label(r.nPoints)
            << (planarAxis < 0 ? "" : "; planar, columns along ")
            << (planarAxis < 0 ? "" : args["planar"].c_str()) << nl
            << "# n\tg\tf\tf0\tf1" << nl;
        for (label n = 0; n <= nMax; ++n)
        {
            os  << n << tab << label(r.g[n]) << tab << r.f[n] << tab
                << r.f0[n] << tab << 1 << nl;
        }
    }

    Info<< nl << "    n    g(n)          f(n)          f0(n)" << nl;
    for (label n = 0; n <= nMax; ++n)
    {
        Info<< "    " << n << "    " << label(r.g[n]) << "    " << r.f[n]
            << "    " << r.f0[n] << nl;
    }
    Info<< nl << "Table: " << table << nl;

    // The plot (Debian's python3 with matplotlib); a failure only warns
    const std::string py = std::getenv("BPMFOAM_PYTHON")
        ? std::getenv("BPMFOAM_PYTHON") : "/usr/bin/python3";
    const std::string script = std::getenv("BPMFOAM_DIR")
        ? std::string(std::getenv("BPMFOAM_DIR")) + "/bin/plotDUI" : "";
    if (!script.empty() && isFile(script))
    {
        const std::string cmd = py + " " + script + " " + table + " "
          + (dir/(name + ".png")) + " > /dev/null 2>&1";
        if (std::system(cmd.c_str()) != 0)
        {
            WarningInFunction << "Plot failed: " << cmd << nl;
        }
        else
        {
            Info<< "Plot: " << dir/(name + ".png") << nl;
        }
    }

    Sout.precision(12);
    Sout<< nl << "DUI = " << r.dui << endl;
    return 0;
}


// ************************************************************************* //
