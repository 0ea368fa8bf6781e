/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

\*---------------------------------------------------------------------------*/

#include "injectionTable.H"
#include "couplingParticles.H"

#include "IFstream.H"
#include "OSspecific.H"

#include <algorithm>
#include <utility>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <limits>
#include <string>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    // No file at all without an injection patch
    Foam::dictionary tableOptions(const bool on)
    {
        Foam::dictionary dict;
        dict.add("writePrecision", 10);
        dict.add("writeToFile", on);
        return dict;
    }

    Foam::label injectionPatch
    (
        const Foam::dictionary& couplingDict,
        const Foam::fvMesh& mesh
    )
    {
        using namespace Foam;

        const dictionary* dictPtr = couplingDict.findDict("injection");
        if (!dictPtr)
        {
            return -1;
        }

        const word patchName(dictPtr->get<word>("patch"));
        const label patchi = mesh.boundaryMesh().findPatchID(patchName);

        if (patchi < 0)
        {
            FatalIOErrorInFunction(*dictPtr)
                << "Entry 'patch' in dictionary " << dictPtr->name()
                << " has value " << patchName
                << "; expected a patch of the mesh: "
                << mesh.boundaryMesh().names()
                << exit(FatalIOError);
        }

        return patchi;
    }

    // `endAfterBreaks N` of the injection dictionary: 0 (off) when absent
    Foam::label injectionEndAfterBreaks(const Foam::dictionary& couplingDict)
    {
        using namespace Foam;

        const dictionary* dictPtr = couplingDict.findDict("injection");
        label n = 0;
        if (dictPtr && dictPtr->readIfPresent("endAfterBreaks", n) && n < 1)
        {
            FatalIOErrorInFunction(*dictPtr)
                << "Entry 'endAfterBreaks' in dictionary " << dictPtr->name()
                << " has value " << n << "; expected a count >= 1 (or no"
                << " entry: run to endTime)"
                << exit(FatalIOError);
        }
        return n;
    }

    // `stopAfterInitiation N` of the injection dictionary: 0 (off) when
    // absent
    Foam::label injectionStopAfterInitiation
    (
        const Foam::dictionary& couplingDict
    )
    {
        using namespace Foam;

        const dictionary* dictPtr = couplingDict.findDict("injection");
        label n = 0;
        if
        (
            dictPtr
         && dictPtr->readIfPresent("stopAfterInitiation", n)
         && n < 1
        )
        {
            FatalIOErrorInFunction(*dictPtr)
                << "Entry 'stopAfterInitiation' in dictionary "
                << dictPtr->name() << " has value " << n
                << "; expected a count of DEM steps >= 1 (or no entry: run"
                << " to endTime)"
                << exit(FatalIOError);
        }
        return n;
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::bpm::injectionTable::writeFileHeader()
{
    if (!active() || !writeToFile())
    {
        return;
    }

    OFstream& os = file();

    writeHeader(os, "Injection: borehole pressure and cumulative bond breaks");
    writeHeader
    (
        os,
        "boreholePressure: area-weighted mean of p on the borehole patch"
        " [Pa]; bonds: intact; broken/tension/shear: cumulative breaks;"
        " pInitiation: p of the cell of the injection's first break [Pa]"
    );

    writeCommented(os, "Time");
    writeTabbed(os, "boreholePressure");
    writeTabbed(os, "bonds");
    writeTabbed(os, "broken");
    writeTabbed(os, "tension");
    writeTabbed(os, "shear");
    writeTabbed(os, "pInitiation");
    os  << endl;
}


void Foam::bpm::injectionTable::record
(
    const scalar t,
    const scalar boreholePressure,
    const scalar nBonds,
    const scalar nBroken
)
{
    // The pressure as the table holds it (10 digits after the point), so
    // that the rule sees plotInjection's numbers
    char text[32];
    std::snprintf(text, sizeof(text), "%.10e", boreholePressure);
    const scalar p = std::strtod(text, nullptr);

    if (initialBonds_ < 0)
    {
        initialBonds_ = nBonds + nBroken;
    }
    rowTime_.append(t);
    rowPressure_.append(p);
    rowBroken_.append(nBroken);

    if (breakdownTime_ >= 0)
    {
        return;
    }

    // plotInjection's rule at the new row k: i0 the injection's first
    // row (p > 0), j the first row of the trailing window
    const label k = rowPressure_.size() - 1;
    label i0 = 0;
    while (i0 <= k && !(rowPressure_[i0] > 0))
    {
        ++i0;
    }
    if (i0 >= k)
    {
        return;
    }
    const label j = label
    (
        std::lower_bound
        (
            rowPressure_.cbegin() + i0,
            rowPressure_.cbegin() + k + 1,
            rowPressure_[k] - window_
        )
      - rowPressure_.cbegin()
    );
    if (j >= k || rowPressure_[k] - rowPressure_[j] <= 0)
    {
        return;
    }
    const scalar rate =
        (rowBroken_[k] - rowBroken_[j])/(rowPressure_[k] - rowPressure_[j]);
    const scalar mean =
        (rowBroken_[j] - rowBroken_[i0])
       /max(rowPressure_[j] - rowPressure_[i0], 1e-30);
    if (rate > jump_*mean && rate > floor_*initialBonds_/1e6)
    {
        breakdownTime_ = rowTime_[k];
        Info<< "Injection: breakdown at t = " << breakdownTime_
            << " s, borehole pressure " << rowPressure_[k]
            << " Pa (the break rate over the last " << window_
            << " Pa is " << rate*1e6 << " per MPa: above " << jump_
            << " x the mean " << mean*1e6 << " and " << floor_
            << " x the " << initialBonds_ << " initial bonds per MPa)"
            << nl << endl;
    }
}


void Foam::bpm::injectionTable::readEarlierRows(const fvMesh& mesh)
{
    // A run from 0 has no earlier rows
    const scalar tStart = mesh.time().value();
    if (!(tStart > 0))
    {
        return;
    }

    // (time, p, bonds, broken) of the earlier tables, master only. Each
    // table is named by its run's start time; a later one supersedes the
    // rows of the earlier ones after its start (a run restarted from an
    // earlier write abandons the rows its predecessor wrote after it)
    List<scalar> t, p, bonds, broken;
    if (Pstream::master())
    {
        const fileName dir
        (
            mesh.time().globalPath()/"postProcessing"/"injection"
        );
        DynamicList<std::pair<scalar, fileName>> tables;
        for (const fileName& sub : readDir(dir, fileName::DIRECTORY))
        {
            scalar t0;
            if (readScalar(sub, t0) && t0 < tStart*(1 + 1e-12))
            {
                tables.append(std::make_pair(t0, dir/sub/"breaks.dat"));
            }
        }
        std::sort
        (
            tables.begin(), tables.end(),
            [](const std::pair<scalar, fileName>& a,
               const std::pair<scalar, fileName>& b)
            {
                return a.first < b.first;
            }
        );

        DynamicList<FixedList<scalar, 4>> rows;
        for (const auto& table : tables)
        {
            while (rows.size() && rows.last()[0] > table.first)
            {
                rows.remove();
            }
            IFstream is(table.second);
            if (!is.good())
            {
                continue;
            }
            string line;
            while (is.getLine(line))
            {
                if (line.empty() || line[0] == '#')
                {
                    continue;
                }
                FixedList<scalar, 4> row;
                std::istringstream words(line);
                if
                (
                    !(words >> row[0] >> row[1] >> row[2] >> row[3])
                 || row[0] > tStart*(1 + 1e-12)
                 || (rows.size() && row[0] <= rows.last()[0])
                )
                {
                    continue;
                }
                rows.append(row);
            }
        }
        for (const auto& row : rows)
        {
            t.append(row[0]);
            p.append(row[1]);
            bonds.append(row[2]);
            broken.append(row[3]);
        }
    }
    Pstream::scatter(t);
    Pstream::scatter(p);
    Pstream::scatter(bonds);
    Pstream::scatter(broken);

    forAll(t, i)
    {
        record(t[i], p[i], bonds[i], broken[i]);
    }
    if (t.size())
    {
        Info<< "Injection: " << t.size() << " rows of the earlier tables"
            << " read back (postProcessing/injection/<start time>/"
            << "breaks.dat)";
        if (breakdownTime_ >= 0)
        {
            Info<< "; breakdown was at t = " << breakdownTime_ << " s";
        }
        Info<< nl << endl;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::bpm::injectionTable::injectionTable
(
    const fvMesh& mesh,
    const label patchi
)
:
    bpmCompat::writeFile
    (
        mesh.time(),
        bpmCompat::supersedeTable
        (
            mesh.time(), "injection", "breaks", patchi >= 0
        ),
        "breaks",
        tableOptions(patchi >= 0)
    ),
    patchi_(patchi),
    initiationCell_(-1),
    initiationFound_(false),
    endAfterBreaks_(0),
    stopAfterInitiation_(0),
    initiationEvent_(-1),
    initiationAtBreakdown_(true),
    window_(1e5),
    jump_(10),
    floor_(0.05),
    initialBonds_(-1),
    breakdownTime_(-1),
    nCounted_(0),
    nInjectionBreaks_(0)
{
    writeFileHeader();
}


Foam::bpm::injectionTable::injectionTable
(
    const dictionary& couplingDict,
    const fvMesh& mesh
)
:
    injectionTable(mesh, injectionPatch(couplingDict, mesh))
{
    endAfterBreaks_ = injectionEndAfterBreaks(couplingDict);
    stopAfterInitiation_ = injectionStopAfterInitiation(couplingDict);
    if ((endAfterBreaks_ > 0 || stopAfterInitiation_ > 0) && !active())
    {
        FatalIOErrorInFunction(couplingDict)
            << "endAfterBreaks and stopAfterInitiation need the injection"
            << " patch" << exit(FatalIOError);
    }
    if (!active())
    {
        return;
    }

    const dictionary& dict = couplingDict.subDict("injection");
    const word initiation
    (
        dict.getOrDefault<word>("initiation", "breakdown")
    );
    if (initiation != "breakdown" && initiation != "firstBreak")
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'initiation' in dictionary " << dict.name()
            << " has value " << initiation << "; expected breakdown or"
            << " firstBreak" << exit(FatalIOError);
    }
    initiationAtBreakdown_ = (initiation == "breakdown");

    if (const dictionary* rulePtr = dict.findDict("breakdown"))
    {
        const auto readRuleEntry = [rulePtr](const word& key, scalar& value,
                                        const bool zeroOk)
        {
            rulePtr->readIfPresent(key, value);
            if (!std::isfinite(value) || value < 0 || (!zeroOk && value == 0))
            {
                FatalIOErrorInFunction(*rulePtr)
                    << "Entry '" << key << "' in dictionary "
                    << rulePtr->name() << " has value " << value
                    << "; expected a finite number "
                    << (zeroOk ? ">= 0" : "> 0") << exit(FatalIOError);
            }
        };
        readRuleEntry("window", window_, false);
        readRuleEntry("jump", jump_, false);
        readRuleEntry("floor", floor_, true);
    }

    readEarlierRows(mesh);
}


// * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * //

void Foam::bpm::injectionTable::check
(
    const dictionary& couplingDict,
    const fvMesh& mesh
)
{
    injectionPatch(couplingDict, mesh);
    injectionEndAfterBreaks(couplingDict);
    injectionStopAfterInitiation(couplingDict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::bpm::injectionTable::boreholePressure
(
    const volScalarField& p
) const
{
    if (!active())
    {
        return 0;
    }

    const scalarField& magSf = p.mesh().magSf().boundaryField()[patchi_];
    const scalarField& pp = p.boundaryField()[patchi_];

    const scalar area = gSum(magSf);

    return area > 0 ? gSum(pp*magSf)/area : 0;
}


Foam::scalar Foam::bpm::injectionTable::initiationPressure
(
    const volScalarField& p,
    const dem::World& world
)
{
    if (!active())
    {
        return std::numeric_limits<scalar>::quiet_NaN();
    }

    // The injection's first event, found by the count's scan (every
    // processor holds the whole break log: the DEM is replicated)
    injectionBreaks(world);
    if (initiationEvent_ < 0)
    {
        return std::numeric_limits<scalar>::quiet_NaN();
    }
    if (!initiationFound_)
    {
        const auto& e = world.breaks()[initiationEvent_];
        labelList cell
        (
            1,
            p.mesh().findCell(point(e.centre.x, e.centre.y, e.centre.z))
        );
        couplingParticles::keepLowestProcessor(cell);
        initiationCell_ = cell[0];
        initiationFound_ = true;
    }

    // Outside the mesh on every processor: nan
    const label found =
        returnReduce(initiationCell_ >= 0 ? 1 : 0, sumOp<label>());
    if (!found)
    {
        return std::numeric_limits<scalar>::quiet_NaN();
    }
    return returnReduce
    (
        initiationCell_ >= 0 ? p[initiationCell_] : scalar(0),
        sumOp<scalar>()
    );
}


Foam::label Foam::bpm::injectionTable::injectionBreaks
(
    const dem::World& world
)
{
    const auto& breaks = world.breaks();
    for (; nCounted_ < breaks.size(); ++nCounted_)
    {
        // Bond breaks only: a flat-joint element that leaves its face
        // bonded is not one (dem::BreakEvent::last)
        if (breaks[nCounted_].pressure > 0 && breaks[nCounted_].last)
        {
            if (nInjectionBreaks_ == 0)
            {
                initiationEvent_ = label(nCounted_);
            }
            ++nInjectionBreaks_;
        }
    }
    return nInjectionBreaks_;
}


bool Foam::bpm::injectionTable::endNow(const dem::World& world)
{
    const label nBreaks = injectionBreaks(world);
    if (endAfterBreaks_ > 0 && nBreaks >= endAfterBreaks_)
    {
        endReason_ =
            "the injection has broken " + std::to_string(nBreaks)
          + " bonds (couplingProperties injection endAfterBreaks "
          + std::to_string(endAfterBreaks_) + ")";
        return true;
    }
    const scalar tInitiation =
        initiationAtBreakdown_ ? breakdownTime_
      : initiationEvent_ >= 0 ? world.breaks()[initiationEvent_].time
      : -1;
    if (stopAfterInitiation_ > 0 && tInitiation >= 0)
    {
        // DEM steps since the initiation, from the times (a restart finds
        // it again); half a step of slack for the sums of dt
        const double steps = (world.time() - tInitiation)/world.timeStep();
        if (steps >= stopAfterInitiation_ - 0.5)
        {
            endReason_ =
                "the DEM is " + std::to_string(std::llround(steps))
              + " steps past the injection's initiation ("
              + (initiationAtBreakdown_ ? "breakdown" : "first break")
              + " at t = " + std::to_string(tInitiation)
              + " s; couplingProperties injection stopAfterInitiation "
              + std::to_string(stopAfterInitiation_) + ")";
            return true;
        }
    }
    return false;
}


void Foam::bpm::injectionTable::write
(
    const scalar boreholePressure,
    const label nBonds,
    const label nBroken,
    const label nTension,
    const label nShear,
    const scalar pInitiation
)
{
    if (!active())
    {
        return;
    }

    record
    (
        fileObr_.time().value(),
        boreholePressure,
        scalar(nBonds),
        scalar(nBroken)
    );

    if (!writeToFile())
    {
        return;
    }

    OFstream& os = file();

    // The pressure at the table's precision (10 digits): plotInjection's
    // offline pick reads it, and the fracturing -tests check that it
    // agrees with the online one; at 17 digits one run's offline pick
    // moved a row. A restart reads the earlier rows back from here
    // (readEarlierRows): only the pick's mean since the injection began
    // uses them (the window is the restart's own rows as long as the
    // restart is a window before breakdown)
    writeCurrentTime(os);
    os  << tab << boreholePressure << tab << nBonds << tab << nBroken
        << tab << nTension << tab << nShear << tab << pInitiation << endl;
}


// ************************************************************************* //
