/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Application
    bpmReplay

Group
    grpPostProcessingUtilities

Description
    The crack growth of a finished bpmFoam case as a time series for
    ParaView, from the break log and the DEM states of its writes, without
    re-running it (issue 12 item 4; SPEC 7).

    The break log is the one of the last complete write's DEM state
    (<time>/uniform/dem.h5 with uniform/demControl; a time directory
    without demControl is an interrupted write and is skipped): every break
    of the run, restarts included. Each break's fluid pressure is the one
    bpmFoam recorded in <time>/lagrangian/brokenBonds (pressure, event) of
    that write; a break whose centre lay outside the mesh has 0.

    Writes, in postProcessing/bpmReplay/:
    \verbatim
    brokenBonds.vtp.series     frame k at time t_k (JSON, ParaView >= 5.5)
    brokenBonds/brokenBonds_<k>.vtp
                               VTK PolyData: every broken bond with
                               time <= t_k as a point (its centre), and
        time          break time [s] (natural microcracks: the run's
                      first time)
        mode          0 tension, 1 shear, -1 natural microcrack
        pressure      fluid p in the cell of the centre at the break [Pa]
        borePressure  the bore's (injection) pressure at the break [Pa]
        induced       1: broken under injection (borePressure > 0, the
                      studies' induced cracks); 0: natural (a microcrack
                      deleted before the run, or a break without injection
                      pressure)
        event         index in libdem's break log (-1 microcrack)
        normal        bond normal, particle idA -> idB
        idA, idB      the particles' persistent ids (-1 microcrack)
        element       flat joints: the element of the face that broke
                      (-1: a whole bond, a microcrack)
        last          1: the bond has no bonded element left (every
                      parallel-bond break, a microcrack); 0: a partial
                      break of a flat-joint face (threshold on it in
                      ParaView to see the bond breaks alone)
    particles.vtp.series, particles/particles_<k>.vtp   (with -particles)
                               the particles of a write time: id, d, U,
                               F (fluid force), nBonds (intact bonds) and
                               displacement (from the sample,
                               demProperties' sampleFile, else from the
                               first write)
    \endverbatim
    The frames t_k divide [-from, -to] (default: the run's first time
    directory and its last complete write) into -frames - 1 equal intervals; each frame holds the cracks
    since the start of the run (threshold on time for a window). Particle
    frames are -particles write times in the range, evenly spread.

    Natural microcracks come from the bpmMicrocracks table
    postProcessing/microcracks/deletedBonds.csv (x,y,z) when it exists, or
    the file of -microcracks.

    A decomposed case (processor* directories, no top-level states; or
    -decomposed): the DEM is replicated on every processor, so the states
    are processor0's, and the pressures are gathered from every
    processor's brokenBonds (each break is written by one processor).

Usage
    \b bpmReplay [OPTION]

    Options:
      - \par -from \<t\>, -to \<t\>
        Time range [s] (default: the first time and the last complete
        write)
      - \par -frames \<N\>
        Frames of the broken bonds (default 50)
      - \par -particles \<N\>
        Also N particle frames (write times; default 0: none)
      - \par -microcracks \<file\>
        CSV of the natural microcracks' x,y,z
      - \par -decomposed
        Read the processor directories even when the case has top-level
        states
      - \par -ascii
        ASCII VTK (default: binary, base64 inline)

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "IFstream.H"
#include "OSspecific.H"
#include "IOobject.H"
#include "dictionary.H"

#include "dem/World.hpp"
#include "dem/io/StateFile.hpp"
#include "demFiles.H"

#include <cmath>
#include <cstdint>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

using namespace Foam;

namespace
{

// * * * * * * * * * * * * * * * * DEM states  * * * * * * * * * * * * * * //

//- A complete write: its time and directory
struct Write
{
    scalar time;
    word name;
    fileName dir;
};

//- The complete writes under root (the case, or processor0), by time
DynamicList<Write> findWrites(const fileName& root)
{
    DynamicList<Write> writes;
    for (const instant& t : TimePaths::findTimes(root))
    {
        const fileName dir(root/t.name());
        if (!isFile(dir/"uniform"/"dem.h5"))
        {
            continue;
        }
        if (!isFile(dir/"uniform"/"demControl"))
        {
            WarningInFunction
                << dir << " has uniform/dem.h5 but no uniform/demControl:"
                << " an interrupted write, skipped" << endl;
            continue;
        }
        writes.append(Write{t.value(), t.name(), dir});
    }
    return writes;
}


//- Read a lagrangian field file (ascii or binary, OpenFOAM header)
template<class Type>
bool readCloudField(const Time& runTime, const fileName& file, List<Type>& v)
{
    if (!isFile(file))
    {
        return false;
    }
    IFstream is(file);
    IOobject io
    (
        file.name(), runTime.timeName(), runTime,
        IOobject::NO_READ, IOobject::NO_WRITE, false
    );
    if (!io.readHeader(is))
    {
        FatalIOErrorInFunction(file)
            << "No OpenFOAM header in " << file << exit(FatalIOError);
    }
    is >> v;
    if (is.bad())
    {
        FatalIOErrorInFunction(file)
            << "Cannot read the list of " << file << exit(FatalIOError);
    }
    return true;
}


// * * * * * * * * * * * * * * * * VTK output  * * * * * * * * * * * * * * //

template<class T> const char* vtkType();
template<> const char* vtkType<double>() { return "Float64"; }
template<> const char* vtkType<std::int32_t>() { return "Int32"; }
template<> const char* vtkType<std::int64_t>() { return "Int64"; }


std::string base64(const void* data, std::size_t n)
{
    static const char* table =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    const auto* b = static_cast<const unsigned char*>(data);
    std::string out;
    out.reserve(4*((n + 2)/3));
    for (std::size_t i = 0; i < n; i += 3)
    {
        const unsigned v =
            (unsigned(b[i]) << 16)
          | (i + 1 < n ? unsigned(b[i + 1]) << 8 : 0u)
          | (i + 2 < n ? unsigned(b[i + 2]) : 0u);
        out += table[(v >> 18) & 63];
        out += table[(v >> 12) & 63];
        out += i + 1 < n ? table[(v >> 6) & 63] : '=';
        out += i + 2 < n ? table[v & 63] : '=';
    }
    return out;
}


//- One VTK XML PolyData file of vertices with point data
class vtpFile
{
    std::ostringstream os_;
    const bool ascii_;

public:

    vtpFile(const std::vector<dem::Vec3>& points, bool ascii)
    :
        ascii_(ascii)
    {
        const std::int64_t n = std::int64_t(points.size());
        os_ << "<?xml version=\"1.0\"?>\n"
            << "<VTKFile type=\"PolyData\" version=\"1.0\""
            << " byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
            << "  <PolyData>\n"
            << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\""
            << n << "\" NumberOfLines=\"0\" NumberOfStrips=\"0\""
            << " NumberOfPolys=\"0\">\n"
            << "      <Points>\n";
        std::vector<double> xyz;
        xyz.reserve(3*points.size());
        for (const dem::Vec3& p : points)
        {
            xyz.insert(xyz.end(), {p.x, p.y, p.z});
        }
        array("Points", 3, xyz);
        os_ << "      </Points>\n"
            << "      <Verts>\n";
        std::vector<std::int64_t> conn(points.size()), offs(points.size());
        for (std::int64_t i = 0; i < n; ++i)
        {
            conn[i] = i;
            offs[i] = i + 1;
        }
        array("connectivity", 1, conn);
        array("offsets", 1, offs);
        os_ << "      </Verts>\n"
            << "      <PointData>\n";
    }

    template<class T>
    void array(const char* name, int nComp, const std::vector<T>& v)
    {
        os_ << "        <DataArray type=\"" << vtkType<T>() << "\" Name=\""
            << name << "\" NumberOfComponents=\"" << nComp
            << "\" format=\"" << (ascii_ ? "ascii" : "binary") << "\">\n";
        if (ascii_)
        {
            os_ << std::setprecision(std::numeric_limits<T>::max_digits10);
            for (std::size_t i = 0; i < v.size(); ++i)
            {
                os_ << (i % 9 ? " " : (i ? "\n" : "")) << v[i];
            }
        }
        else
        {
            // The byte count, then the data, each base64 encoded
            const std::uint64_t nBytes = v.size()*sizeof(T);
            os_ << base64(&nBytes, sizeof(nBytes))
                << base64(v.data(), nBytes);
        }
        os_ << "\n        </DataArray>\n";
    }

    void array(const char* name, const std::vector<dem::Vec3>& v)
    {
        std::vector<double> xyz;
        xyz.reserve(3*v.size());
        for (const dem::Vec3& p : v)
        {
            xyz.insert(xyz.end(), {p.x, p.y, p.z});
        }
        array(name, 3, xyz);
    }

    //- Close and write (beside, then renamed)
    void write(const fileName& file)
    {
        os_ << "      </PointData>\n"
            << "    </Piece>\n"
            << "  </PolyData>\n"
            << "</VTKFile>\n";
        {
            std::ofstream of(file + ".tmp", std::ios::binary);
            of << os_.str();
            if (!of.good())
            {
                FatalErrorInFunction
                    << "Cannot write " << file << exit(FatalError);
            }
        }
        mv(file + ".tmp", file);
    }
};


//- The .series file of a frame list (names relative to it)
void writeSeries
(
    const fileName& file,
    const wordList& names,
    const std::vector<double>& times
)
{
    std::ostringstream os;
    os  << std::setprecision(17)
        << "{\n  \"file-series-version\" : \"1.0\",\n  \"files\" : [\n";
    forAll(names, k)
    {
        os  << "    { \"name\" : \"" << names[k] << "\", \"time\" : "
            << times[k] << " }" << (k + 1 < names.size() ? "," : "")
            << "\n";
    }
    os  << "  ]\n}\n";
    std::ofstream of(file + ".tmp");
    of << os.str();
    of.close();
    mv(file + ".tmp", file);
}


word frameName(const word& base, label k)
{
    std::ostringstream os;
    os  << base << '_' << std::setw(4) << std::setfill('0') << k << ".vtp";
    return os.str();
}


//- Remove the frames of an earlier replay of this series
void clearSeries(const fileName& outDir, const word& base)
{
    if (isDir(outDir/base))
    {
        rmDir(outDir/base);
    }
    rm(outDir/(base + ".vtp.series"));
    mkDir(outDir/base);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * Main  * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "The crack growth of a finished case as a ParaView time series:"
        " broken bonds (and particles) from the break log and the DEM states"
    );
    argList::noParallel();
    argList::addOption("from", "t", "start of the range [s]");
    argList::addOption("to", "t", "end of the range [s]");
    argList::addOption("frames", "N", "broken-bond frames (default 50)");
    argList::addOption
    (
        "particles", "N", "particle frames, at write times (default 0)"
    );
    argList::addOption
    (
        "microcracks", "file",
        "natural microcracks x,y,z (default"
        " postProcessing/microcracks/deletedBonds.csv when present)"
    );
    argList::addBoolOption
    (
        "decomposed", "read the processor directories"
    );
    argList::addBoolOption("ascii", "ASCII VTK (default binary)");

    #include "setRootCase.H"
    #include "createTime.H"

    const fileName caseDir = args.path();
    const bool ascii = args.found("ascii");

    // ---- the writes ----------------------------------------------------------

    label nProcs = 0;
    while (isDir(caseDir/("processor" + Foam::name(nProcs))))
    {
        ++nProcs;
    }

    DynamicList<Write> writes;
    bool decomposed = args.found("decomposed");
    if (!decomposed)
    {
        writes = findWrites(caseDir);
        decomposed = writes.empty() && nProcs > 0;
    }
    if (decomposed)
    {
        if (!nProcs)
        {
            FatalErrorInFunction
                << "Option -decomposed: no processor directories in "
                << caseDir << exit(FatalError);
        }
        writes = findWrites(caseDir/"processor0");
    }
    if (writes.empty())
    {
        FatalErrorInFunction
            << "No complete write (<time>/uniform/dem.h5 and demControl) in "
            << (decomposed ? caseDir/"processor0" : caseDir)
            << ": nothing to replay" << exit(FatalError);
    }
    Info<< "Case: " << (decomposed ? "decomposed, " : "serial, ");
    if (decomposed)
    {
        Info<< nProcs << " processors, ";
    }
    Info<< writes.size() << " complete writes from " << writes.first().name
        << " to " << writes.last().name << nl;

    // ---- the time range and the frames -------------------------------------

    // The run's start: its first time directory (the start time has no DEM
    // state unless it is a restart's)
    scalar tFirst = writes.first().time;
    {
        const instantList times = TimePaths::findTimes
        (
            decomposed ? caseDir/"processor0" : caseDir
        );
        if (times.size())
        {
            tFirst = min(tFirst, times.first().value());
        }
    }
    const scalar tLast = writes.last().time;
    const scalar from = args.getOrDefault<scalar>("from", tFirst);
    const scalar to = args.getOrDefault<scalar>("to", tLast);
    const label nFrames = args.getOrDefault<label>("frames", 50);
    const label nParticleFrames = args.getOrDefault<label>("particles", 0);

    if (!std::isfinite(from) || !std::isfinite(to) || from > to)
    {
        FatalErrorInFunction
            << "Options -from " << from << " -to " << to
            << ": expected finite times with from <= to" << exit(FatalError);
    }
    if (nFrames < 1 || nFrames > 100000)
    {
        FatalErrorInFunction
            << "Option -frames " << nFrames << ": expected 1 to 100000"
            << exit(FatalError);
    }
    if (nParticleFrames < 0 || nParticleFrames > 100000)
    {
        FatalErrorInFunction
            << "Option -particles " << nParticleFrames
            << ": expected 0 to 100000" << exit(FatalError);
    }
    if (from < tFirst || to > tLast)
    {
        Info<< "Note: the range [" << from << ", " << to << "] s reaches"
            << " past the writes [" << tFirst << ", " << tLast << "] s;"
            << " the break log ends at the last write" << nl;
    }

    // ---- the breaks of the last complete write -----------------------------

    const Write& last = writes.last();
    dem::World lastWorld(bpm::emptyDemWorld());
    bpm::readDemState(lastWorld, last.dir/"uniform"/"dem.h5");
    const std::vector<dem::BreakEvent>& events = lastWorld.breaks();
    const label nBreaks = label(events.size());

    // Their fluid pressures from the brokenBonds cloud(s) of that write
    std::vector<double> cellPressure(events.size(), 0);
    std::vector<int> found(events.size(), 0);
    label nPressures = 0;
    for (label proci = 0; proci < (decomposed ? nProcs : 1); ++proci)
    {
        const fileName dir =
        (
            decomposed
          ? caseDir/("processor" + Foam::name(proci))/last.name
          : last.dir
        )/"lagrangian"/"brokenBonds";
        labelList event;
        scalarList pressure;
        if
        (
            !readCloudField(runTime, dir/"event", event)
         || !readCloudField(runTime, dir/"pressure", pressure)
        )
        {
            continue;
        }
        if (event.size() != pressure.size())
        {
            FatalIOErrorInFunction(dir/"event")
                << dir/"event" << " has " << event.size() << " entries, "
                << dir/"pressure" << " " << pressure.size()
                << exit(FatalIOError);
        }
        forAll(event, j)
        {
            if (event[j] < 0 || event[j] >= nBreaks || found[event[j]])
            {
                FatalIOErrorInFunction(dir/"event")
                    << "Break index " << event[j] << " of " << dir/"event"
                    << (event[j] >= 0 && event[j] < nBreaks
                        ? " written twice" : " is not one of the ")
                    << (event[j] >= 0 && event[j] < nBreaks
                        ? "" : Foam::name(nBreaks) + " breaks of "
                        + last.dir/"uniform"/"dem.h5")
                    << exit(FatalIOError);
            }
            found[event[j]] = 1;
            cellPressure[event[j]] = pressure[j];
            ++nPressures;
        }
    }

    label nInduced = 0, nTension = 0;
    for (const dem::BreakEvent& ev : events)
    {
        nInduced += ev.pressure > 0;
        nTension += ev.mode == dem::models::BreakMode::tension;
    }
    Info<< "Breaks: " << nBreaks << " (" << nTension << " tension, "
        << nBreaks - nTension << " shear; " << nInduced
        << " under injection pressure) from "
        << last.dir/"uniform"/"dem.h5" << nl
        << "Fluid pressures: " << nPressures << " of " << nBreaks
        << " breaks from lagrangian/brokenBonds of " << last.name
        << " (the others' centres lay outside the mesh: 0)" << nl;

    // ---- natural microcracks ------------------------------------------------

    std::vector<dem::Vec3> microcracks;
    {
        fileName file = args.getOrDefault<fileName>
        (
            "microcracks",
            "postProcessing/microcracks/deletedBonds.csv"
        );
        if (!file.isAbsolute())
        {
            file = caseDir/file;
        }
        if (args.found("microcracks") || isFile(file))
        {
            microcracks = bpm::readPointsCsv(file);
            Info<< "Natural microcracks: " << label(microcracks.size())
                << " deleted bonds from " << file << nl;
        }
    }

    const fileName outDir(caseDir/"postProcessing"/"bpmReplay");
    mkDir(outDir);

    // ---- broken-bond frames ------------------------------------------------

    {
        // The breaks by time (libdem's log is in time order; keep it so)
        std::vector<label> order(events.size());
        for (label k = 0; k < nBreaks; ++k)
        {
            order[k] = k;
        }
        std::stable_sort
        (
            order.begin(), order.end(),
            [&](label a, label b) { return events[a].time < events[b].time; }
        );

        clearSeries(outDir, "brokenBonds");
        wordList names(nFrames);
        std::vector<double> times(nFrames);

        Info<< nl << "Broken-bond frames: " << nFrames << " from " << from
            << " to " << to << " s -> " << outDir/"brokenBonds.vtp.series"
            << nl;

        std::size_t nIn = 0;
        for (label k = 0; k < nFrames; ++k)
        {
            const double t =
                nFrames > 1 ? from + (to - from)*double(k)/(nFrames - 1) : to;
            while (nIn < order.size() && events[order[nIn]].time <= t)
            {
                ++nIn;
            }
            const std::size_t nMc = microcracks.size();
            const std::size_t n = nMc + nIn;

            std::vector<dem::Vec3> x(n), normal(n, dem::Vec3{0, 0, 0});
            std::vector<double> time(n, tFirst), p(n, 0), pBore(n, 0);
            std::vector<std::int32_t> mode(n, -1), induced(n, 0);
            std::vector<std::int32_t> element(n, -1), last(n, 1);
            std::vector<std::int64_t> event(n, -1), idA(n, -1), idB(n, -1);
            for (std::size_t i = 0; i < nMc; ++i)
            {
                x[i] = microcracks[i];
            }
            for (std::size_t j = 0; j < nIn; ++j)
            {
                const label e = order[j];
                const dem::BreakEvent& ev = events[e];
                const std::size_t i = nMc + j;
                x[i] = ev.centre;
                normal[i] = ev.normal;
                time[i] = ev.time;
                p[i] = cellPressure[e];
                pBore[i] = ev.pressure;
                mode[i] = std::int32_t(ev.mode);
                induced[i] = ev.pressure > 0;
                event[i] = e;
                idA[i] = ev.idA;
                idB[i] = ev.idB;
                element[i] = ev.element;
                last[i] = ev.last;
            }

            vtpFile vtp(x, ascii);
            vtp.array("time", 1, time);
            vtp.array("mode", 1, mode);
            vtp.array("pressure", 1, p);
            vtp.array("borePressure", 1, pBore);
            vtp.array("induced", 1, induced);
            vtp.array("event", 1, event);
            vtp.array("normal", normal);
            vtp.array("idA", 1, idA);
            vtp.array("idB", 1, idB);
            vtp.array("element", 1, element);
            vtp.array("last", 1, last);

            names[k] = "brokenBonds/" + frameName("brokenBonds", k);
            times[k] = t;
            vtp.write(outDir/names[k]);

            Info<< "    frame " << k << "  time " << t << "  breaks "
                << label(nIn) << nl;
        }
        writeSeries(outDir/"brokenBonds.vtp.series", names, times);
    }

    // ---- particle frames ---------------------------------------------------

    if (nParticleFrames > 0)
    {
        DynamicList<label> inRange;
        forAll(writes, i)
        {
            if (writes[i].time >= from && writes[i].time <= to)
            {
                inRange.append(i);
            }
        }
        if (inRange.empty())
        {
            FatalErrorInFunction
                << "Option -particles: no write time in [" << from << ", "
                << to << "] s" << exit(FatalError);
        }
        const label n = min(nParticleFrames, inRange.size());
        labelList chosen(n);
        forAll(chosen, k)
        {
            chosen[k] = inRange
            [
                n > 1
              ? label(std::lround(double(k)*(inRange.size() - 1)/(n - 1)))
              : inRange.size() - 1
            ];
        }

        // Displacements from the sample's positions (constant/sample.h5),
        // else from the first write's
        std::unordered_map<std::int64_t, dem::Vec3> x0;
        {
            fileName sample(caseDir/"constant"/"sample.h5");
            const fileName demDict(caseDir/"constant"/"demProperties");
            if (isFile(demDict))
            {
                IFstream is(demDict);
                const dictionary dict(is);
                fileName f;
                if (dict.readIfPresent("sampleFile", f))
                {
                    f.expand();
                    sample = f.isAbsolute() ? f : caseDir/f;
                }
            }
            const fileName ref =
                isFile(sample) ? sample : writes.first().dir/"uniform"/"dem.h5";
            dem::World w0(bpm::emptyDemWorld());
            bpm::readDemState(w0, ref);
            Info<< "Displacements from " << ref << nl;
            const dem::Particles& P = w0.particles();
            for (std::size_t i = 0; i < P.size(); ++i)
            {
                x0[P.id[i]] = P.x[i];
            }
        }

        clearSeries(outDir, "particles");
        wordList names(n);
        std::vector<double> times(n);
        Info<< nl << "Particle frames: " << n << " write times -> "
            << outDir/"particles.vtp.series" << nl;

        forAll(chosen, k)
        {
            const Write& w = writes[chosen[k]];
            dem::World world(bpm::emptyDemWorld());
            bpm::readDemState(world, w.dir/"uniform"/"dem.h5");
            const dem::Particles& P = world.particles();
            const std::size_t np = P.size();

            std::vector<std::int32_t> nBonds(np, 0);
            for (const dem::models::Bond& b : world.bonds())
            {
                if
                (
                    b.alive && b.i >= 0 && std::size_t(b.i) < np
                 && b.j >= 0 && std::size_t(b.j) < np
                )
                {
                    ++nBonds[b.i];
                    ++nBonds[b.j];
                }
            }
            std::vector<double> d(np);
            std::vector<dem::Vec3> disp(np);
            for (std::size_t i = 0; i < np; ++i)
            {
                d[i] = 2*P.radius[i];
                const auto it = x0.find(P.id[i]);
                disp[i] = it == x0.end() ? dem::Vec3{0, 0, 0}
                                         : P.x[i] - it->second;
            }
            std::vector<dem::Vec3> F(P.fluidForce);
            F.resize(np, dem::Vec3{0, 0, 0});

            vtpFile vtp(P.x, ascii);
            vtp.array("id", 1, P.id);
            vtp.array("d", 1, d);
            vtp.array("U", P.v);
            vtp.array("F", F);
            vtp.array("nBonds", 1, nBonds);
            vtp.array("displacement", disp);

            names[k] = "particles/" + frameName("particles", k);
            times[k] = w.time;
            vtp.write(outDir/names[k]);

            Info<< "    frame " << k << "  time " << w.name << "  particles "
                << label(np) << nl;
        }
        writeSeries(outDir/"particles.vtp.series", names, times);
    }

    Info<< nl << "End" << nl << endl;

    return 0;
}


// ************************************************************************* //
