/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

\*---------------------------------------------------------------------------*/

#include "demOutput.H"
#include "demConversions.H"
#include "Cloud.H"
#include "passiveParticle.H"
#include "IOField.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    // Round-trip precision for the break coordinates and pressures
    Foam::dictionary tableOptions()
    {
        Foam::dictionary dict;
        dict.add("writePrecision", 12);
        return dict;
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::bpm::demOutput::writeFileHeader()
{
    if (!writeToFile())
    {
        return;
    }

    OFstream& os = file();
    writeHeader(os, "DEM bond breaks (every break of this run)");
    writeHeader
    (
        os,
        "time: DEM time [s]; x y z: bond centre [m]; mode: 0 tension,"
        " 1 shear; pressure: fluid p in the cell of the centre [Pa]"
        " (0 without fluid or outside the mesh); element: the flat-joint"
        " element that broke (-1: a whole bond); last: 1 when the bond"
        " has no bonded element left (a bond break), 0 for a partial break"
    );
    writeCommented(os, "time");
    writeTabbed(os, "x");
    writeTabbed(os, "y");
    writeTabbed(os, "z");
    writeTabbed(os, "mode");
    writeTabbed(os, "pressure");
    writeTabbed(os, "element");
    writeTabbed(os, "last");
    os  << endl;
}


Foam::label Foam::bpm::demOutput::findCell(const point& p) const
{
    return mesh_.bounds().contains(p) ? mesh_.findCell(p) : -1;
}


void Foam::bpm::demOutput::readPreviousBreaks(const dem::World& world)
{
    const auto& events = world.breaks();

    labelList cells(label(events.size()), -1);
    forAll(cells, k)
    {
        cells[k] = findCell(toFoam(events[k].centre));
    }
    couplingParticles::keepLowestProcessor(cells);
    breakCell_.append(cells);
    breakPressure_.setSize(cells.size(), Zero);

    if (events.empty())
    {
        return;
    }

    const fileName local(cloud::prefix/breaksCloudName_);
    IOobject pIo
    (
        "pressure",
        mesh_.time().timeName(),
        local,
        mesh_,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    IOobject eIo(pIo, "event");

    const bool found =
        pIo.typeHeaderOk<IOField<scalar>>(true)
     && eIo.typeHeaderOk<IOField<label>>(true);

    if (found)
    {
        const IOField<scalar> pressure(pIo);
        const IOField<label> event(eIo);

        if (event.size() != pressure.size())
        {
            FatalIOErrorInFunction(eIo.objectPath())
                << eIo.objectPath() << " has " << event.size()
                << " entries, " << pIo.objectPath() << " "
                << pressure.size() << exit(FatalIOError);
        }

        forAll(event, j)
        {
            if (event[j] < 0 || event[j] >= breakPressure_.size())
            {
                FatalIOErrorInFunction(eIo.objectPath())
                    << "Break index " << event[j] << " of "
                    << eIo.objectPath() << " is not one of the "
                    << breakPressure_.size() << " breaks of the DEM state"
                    << exit(FatalIOError);
            }
            breakPressure_[event[j]] = pressure[j];
        }
    }
    else
    {
        label nInside = 0;
        for (const label celli : breakCell_)
        {
            nInside += (celli >= 0);
        }
        if (nInside)
        {
            WarningInFunction
                << "No " << pIo.objectPath() << ": the pressures of the "
                << nInside << " earlier breaks in the mesh are lost (0 in"
                << " lagrangian/brokenBonds from now on)" << endl;
        }
    }

    Info<< "DEM output: " << events.size() << " earlier breaks"
        << (found ? " with" : " without") << " their pressures ("
        << pIo.objectPath() << ")" << endl;
}


void Foam::bpm::demOutput::writeParticles(const dem::World& world)
{
    const dem::Particles& P = world.particles();

    located_.update(world);

    const label nAll = label(P.size());

    labelList nBonds(nAll, Zero);
    for (const dem::models::Bond& b : world.bonds())
    {
        if (b.alive && b.i >= 0 && b.i < nAll && b.j >= 0 && b.j < nAll)
        {
            ++nBonds[b.i];
            ++nBonds[b.j];
        }
    }
    // The decomposed DEM holds a bond on one processor: its particles'
    // counts summed over their copies
    if (world.decomposed())
    {
        located_.sumOverCopies(nBonds);
    }

    const labelList& cell = located_.cell();

    // Each write's clouds count their particles from 0 (OpenFOAM's counter
    // is a static of the run): the cloudProperties' particleCount of a
    // write is then the same after a restart as without one
    passiveParticle::particleCount_ = 0;

    Cloud<passiveParticle> cloud
    (
        mesh_,
        particleCloudName_,
        IDLList<passiveParticle>()
    );

    DynamicList<label> which(nAll);
    forAll(cell, i)
    {
        if (cell[i] >= 0)
        {
            passiveParticle* pPtr =
                new passiveParticle(mesh_, located_.x()[i], cell[i]);
            pPtr->origId() = label(P.id[i]);
            cloud.addParticle(pPtr);
            which.append(i);
        }
    }

    const label np = which.size();
    const bool valid = np > 0;

    IOField<scalar> d(cloud.fieldIOobject("d", IOobject::NO_READ), np);
    IOField<vector> U(cloud.fieldIOobject("U", IOobject::NO_READ), np);
    IOField<vector> F(cloud.fieldIOobject("F", IOobject::NO_READ), np);
    IOField<label> nb(cloud.fieldIOobject("nBonds", IOobject::NO_READ), np);

    const bool haveForce = P.fluidForce.size() == P.size();

    forAll(which, k)
    {
        const label i = which[k];
        d[k] = located_.d()[i];
        U[k] = located_.v()[i];
        F[k] = haveForce ? toFoam(P.fluidForce[i]) : vector::zero;
        nb[k] = nBonds[i];
    }

    cloud.write(valid);
    d.write(valid);
    U.write(valid);
    F.write(valid);
    nb.write(valid);
}


void Foam::bpm::demOutput::writeBreaks(const dem::World& world) const
{
    const auto& events = world.breaks();

    passiveParticle::particleCount_ = 0;

    Cloud<passiveParticle> cloud
    (
        mesh_,
        breaksCloudName_,
        IDLList<passiveParticle>()
    );

    DynamicList<label> which;
    forAll(breakCell_, k)
    {
        if (breakCell_[k] >= 0)
        {
            passiveParticle* pPtr = new passiveParticle
            (
                mesh_,
                toFoam(events[k].centre),
                breakCell_[k]
            );
            pPtr->origId() = k;
            cloud.addParticle(pPtr);
            which.append(k);
        }
    }

    const label np = which.size();
    const bool valid = np > 0;

    IOField<scalar> time(cloud.fieldIOobject("time", IOobject::NO_READ), np);
    IOField<label> mode(cloud.fieldIOobject("mode", IOobject::NO_READ), np);
    IOField<scalar> pressure
    (
        cloud.fieldIOobject("pressure", IOobject::NO_READ),
        np
    );
    IOField<label> event(cloud.fieldIOobject("event", IOobject::NO_READ), np);
    IOField<label> element
    (
        cloud.fieldIOobject("element", IOobject::NO_READ),
        np
    );
    IOField<label> last(cloud.fieldIOobject("last", IOobject::NO_READ), np);

    forAll(which, j)
    {
        const label k = which[j];
        time[j] = events[k].time;
        mode[j] = label(events[k].mode);
        pressure[j] = breakPressure_[k];
        event[j] = k;
        element[j] = label(events[k].element);
        last[j] = label(events[k].last);
    }

    cloud.write(valid);
    time.write(valid);
    mode.write(valid);
    pressure.write(valid);
    event.write(valid);
    element.write(valid);
    last.write(valid);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::bpm::demOutput::demOutput
(
    const fvMesh& mesh,
    const dem::World& world
)
:
    bpmCompat::writeFile
    (
        mesh.time(),
        bpmCompat::supersedeTable(mesh.time(), "dem", "breaks"),
        "breaks",
        tableOptions()
    ),
    mesh_(mesh),
    particleCloudName_("dem"),
    breaksCloudName_("brokenBonds"),
    pName_("p"),
    located_(mesh)
{
    writeFileHeader();
    readPreviousBreaks(world);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::bpm::demOutput::collectBreaks(const dem::World& world)
{
    const auto& events = world.breaks();
    const label n0 = breakCell_.size();
    const label nNew = label(events.size()) - n0;

    if (returnReduce(nNew, maxOp<label>()) <= 0)
    {
        return;
    }

    const volScalarField* pPtr = mesh_.findObject<volScalarField>(pName_);

    // The value of the processor whose cell holds the centre
    labelList cells(nNew, -1);
    for (label k = 0; k < nNew; ++k)
    {
        cells[k] = findCell(toFoam(events[n0 + k].centre));
    }
    couplingParticles::keepLowestProcessor(cells);
    breakCell_.append(cells);

    scalarField pNew(nNew, Zero);
    for (label k = 0; k < nNew; ++k)
    {
        if (cells[k] >= 0 && pPtr)
        {
            pNew[k] = (*pPtr)[cells[k]];
        }
    }
    Pstream::listCombineGather(pNew, plusEqOp<scalar>());
    Pstream::listCombineScatter(pNew);

    breakPressure_.append(pNew);

    if (writeToFile())
    {
        OFstream& os = file();
        for (label k = 0; k < nNew; ++k)
        {
            const dem::BreakEvent& ev = events[n0 + k];
            os  << ev.time << tab << ev.centre.x << tab << ev.centre.y
                << tab << ev.centre.z << tab << label(ev.mode) << tab
                << breakPressure_[n0 + k] << tab << label(ev.element)
                << tab << label(ev.last) << endl;
        }
    }
}


void Foam::bpm::demOutput::write(const dem::World& world)
{
    collectBreaks(world);
    writeParticles(world);
    writeBreaks(world);
}


// ************************************************************************* //
