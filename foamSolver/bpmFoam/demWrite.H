// Each step: the new bond breaks into breaks.dat (with the fluid they were
// already taken, with their cells' pressure, in couple.H).
// At each write time: a row of the walls table, the particle and broken-
// bond clouds (lagrangian/dem, lagrangian/brokenBonds), and the DEM state
// for a restart (SPEC 7): <time>/uniform/dem.h5 (libdem's whole state,
// written atomically) and <time>/uniform/demControl (the stage entered
// last; written last, atomically: the mark of a complete write)
demOutput.collectBreaks(demWorld);

if (runTime.writeTime())
{
    lastWriteTime = runTime.timeName();

    demOutput.write(demWorld);

    demWallsTable.write
    (
        demWorld.walls(),
        demProperties.stages().current() + 1,
        label(demWorld.nBondsTotal()),
        nDemTension + nDemShear,
        nDemTension,
        nDemShear
    );

    const fileName uniformDir(runTime.timePath()/"uniform");
    mkDir(uniformDir);

    writePause("the fields");

    // The decomposed DEM: with parallel HDF5 one file, every processor
    // writing its own part, in processor0's directory (processor0/<time>/
    // uniform/dem.h5, which a restart on any processor count reads, and
    // reconstructPar copies to <time>/uniform); without it gathered, the
    // whole state in each processor's directory, as the replicated DEM
    // writes it
    if (demWorld.decomposed() && dem::io::writesFromAllRanks(demWorld))
    {
        dem::io::writeState(demWorld, bpm::sharedDemState(runTime));
    }
    else if (demWorld.decomposed())
    {
        dem::io::writeState(bpm::gatherDem(demWorld), uniformDir/"dem.h5");
    }
    else
    {
        dem::io::writeState(demWorld, uniformDir/"dem.h5");
    }

    writePause("dem.h5");

    IOdictionary demControl
    (
        IOobject
        (
            "demControl",
            runTime.timeName(),
            "uniform",
            runTime,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        )
    );
    demControl.add("stage", demProperties.stages().current());
    demControl.add("demTime", demWorld.time());
    demControl.add("demSteps", label(demWorld.stepCount()));

    // Last and atomically (written beside, then renamed): its presence
    // marks the write complete (skipIncompleteTimes.H)
    {
        const fileName file(uniformDir/"demControl");
        {
            OFstream os(file + ".tmp");
            demControl.writeHeader(os);
            demControl.writeData(os);
            IOobject::writeEndDivider(os);
        }
        mv(file + ".tmp", file);
    }
}
