/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

\*---------------------------------------------------------------------------*/

#include "injectionTable.H"
#include "couplingParticles.H"

#include <limits>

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
        "injection",
        "breaks",
        tableOptions(patchi >= 0)
    ),
    patchi_(patchi),
    initiationCell_(-1),
    initiationFound_(false),
    nScanned_(0),
    endAfterBreaks_(0),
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
    if (endAfterBreaks_ > 0 && !active())
    {
        FatalIOErrorInFunction(couplingDict)
            << "endAfterBreaks needs the injection patch" << exit(FatalIOError);
    }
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

    const auto& breaks = world.breaks();
    if (!initiationFound_)
    {
        // Every processor holds the whole break log (the DEM is
        // replicated): the same first event everywhere
        for (; nScanned_ < breaks.size(); ++nScanned_)
        {
            const auto& e = breaks[nScanned_];
            if (e.pressure > 0)
            {
                initiationFound_ = true;
                labelList cell
                (
                    1,
                    p.mesh().findCell
                    (
                        point(e.centre.x, e.centre.y, e.centre.z)
                    )
                );
                couplingParticles::keepLowestProcessor(cell);
                initiationCell_ = cell[0];
                break;
            }
        }
    }
    if (!initiationFound_)
    {
        return std::numeric_limits<scalar>::quiet_NaN();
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
        if (breaks[nCounted_].pressure > 0)
        {
            ++nInjectionBreaks_;
        }
    }
    return nInjectionBreaks_;
}


bool Foam::bpm::injectionTable::endNow(const dem::World& world)
{
    return endAfterBreaks_ > 0 && injectionBreaks(world) >= endAfterBreaks_;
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
    if (!active() || !writeToFile())
    {
        return;
    }

    OFstream& os = file();

    writeCurrentTime(os);
    os  << tab << boreholePressure << tab << nBonds << tab << nBroken
        << tab << nTension << tab << nShear << tab << pInitiation << endl;
}


// ************************************************************************* //
