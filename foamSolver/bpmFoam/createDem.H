// The DEM and its bookkeeping. bpm::createDemWorld starts the world: at
// start time 0 from a bonded sample file or a packing of the sample box,
// at a later start time (startFrom latestTime or startTime) from the start
// time's uniform/dem.h5 and uniform/demControl, written by demWrite.H
// (SPEC 7).

// The progress line (progress.H): every progressInterval time steps
// (system/controlDict, optional, default 10) and at every write
const label progressInterval =
    runTime.controlDict().getOrDefault<label>("progressInterval", 10);
if (progressInterval < 1)
{
    FatalIOErrorInFunction(runTime.controlDict())
        << "Entry 'progressInterval' is " << progressInterval
        << "; expected a number of time steps >= 1" << nl
        << exit(FatalIOError);
}

// The bore's pressure for the progress line (the injection record's;
// none without one)
scalar progressPressure = -GREAT;

// The DEM world: packed, read from a bonded sample, or restarted
// (coupling/demStart/createDemWorld.H)
const bool demRestart = runTime.startTime().value() > 0;

// In parallel the DEM is decomposed to the processor meshes (the default;
// decomposeParDict's demDecomposition replicated: every processor runs the
// whole DEM; coupling/demStart/decomposeDem.H), each processor reading its
// part of a state or sample file
dem::World demWorld(bpm::createDemWorld(mesh, demProperties));

// Escape (demEscape.H): a particle further than escapeMargin [m] outside a
// wall's plane stops the run. Default: two of the largest particle
// diameters (a particle pressed into a wall overlaps it by less than its
// radius)
scalar demEscapeMargin = 0;
{
    double rMax = 0;
    for (const double r : demWorld.particles().radius)
    {
        rMax = std::max(rMax, r);
    }
    if (demWorld.decomposed())
    {
        reduce(rMax, maxOp<double>());
    }
    demEscapeMargin =
        demProperties.getOrDefault<scalar>("escapeMargin", 4*rMax);
    if (!(demEscapeMargin > 0) || !std::isfinite(demEscapeMargin))
    {
        FatalIOErrorInFunction(demProperties)
            << "Entry 'escapeMargin' " << demEscapeMargin
            << ": the distance outside a wall at which a particle stops the"
            << " run must be a finite length > 0 [m]"
            << exit(FatalIOError);
    }
}


// The DEM's particles: with the decomposed DEM, the processors' own summed
const auto demParticleCount = [&demWorld]()
{
    return
        demWorld.decomposed()
      ? returnReduce(label(demWorld.nOwned()), sumOp<label>())
      : label(demWorld.particles().size());
};

// lastWriteTime (bpmFoam.C): the last time written, named when a run stops

// The DEM time step against the fluid's, however the DEM started
Info<< "    DEM time step " << demWorld.timeStep() << " s ("
    << runTime.deltaTValue()/demWorld.timeStep()
    << " DEM steps per time step)" << nl << endl;

if (demWorld.timeStep() > runTime.deltaTValue())
{
    WarningInFunction
        << "deltaT " << runTime.deltaTValue()
        << " s is below the DEM time step " << demWorld.timeStep()
        << " s: the DEM runs one step per time step at most and lags"
        << endl;
}

bpm::wallsTable demWallsTable(runTime, bpm::boxWallNames());

// Cumulative bond breaks by mode (events that leave the bond with no
// bonded element: every parallel-bond break, a flat-joint face's last
// element), partial breaks of flat-joint faces, and how many events have
// been counted
label nDemTension = 0;
label nDemShear = 0;
label nDemPartial = 0;
std::size_t nDemEventsCounted = 0;
const auto countDemBreaks = [&]()
{
    const auto& events = demWorld.breaks();
    for (; nDemEventsCounted < events.size(); ++nDemEventsCounted)
    {
        const dem::BreakEvent& e = events[nDemEventsCounted];
        if (!e.last)
        {
            ++nDemPartial;
        }
        else if (e.mode == dem::models::BreakMode::tension)
        {
            ++nDemTension;
        }
        else
        {
            ++nDemShear;
        }
    }
};

// Steps and seconds of the DEM since the start
std::uint64_t nDemStepsTotal = 0;
double demSeconds = 0;

// Wall-clock start of the time loop, for the ETA
const auto loopClockStart = std::chrono::steady_clock::now();

// Breaks restored with the state count as before
countDemBreaks();

// The row of the start time: at a restart it is the previous run's last
if (!demRestart)
{
    demWallsTable.write
    (
        demWorld.walls(), 0, label(demWorld.nBondsTotal()), 0, 0, 0
    );
}
