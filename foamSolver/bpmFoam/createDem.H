// The DEM: at start time 0 pack the sample box, add its particles and six
// walls, bond the contacts, apply the walls' settings from the start. At a
// later start time (startFrom latestTime or startTime) read the whole DEM
// state and the loading programme's position from the start time's
// uniform/dem.h5 and uniform/demControl, written by demWrite.H (SPEC 7).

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

const bool demRestart = runTime.startTime().value() > 0;

const fileName demStateFile
(
    runTime.timePath()/"uniform"/"dem.h5"
);

if (demRestart && !isFile(demStateFile))
{
    FatalErrorInFunction
        << "Start time " << runTime.timeName() << " is not 0 but the DEM"
        << " state file " << demStateFile << " does not exist:"
        << " cannot restart the DEM (no new sample is packed)"
        << exit(FatalError);
}

// At time 0 the DEM starts either from a bonded sample written by
// bpmGenerateSample (sampleFile, e.g. "constant/sample.h5": a box with a
// borehole, say) or from a packing of demProperties' sample box
fileName demSampleFile;
if (demProperties.readIfPresent("sampleFile", demSampleFile))
{
    demSampleFile.expand();
    if (!demSampleFile.isAbsolute())
    {
        demSampleFile = runTime.globalPath()/demSampleFile;
    }
    if (!demRestart && !isFile(demSampleFile))
    {
        FatalIOErrorInFunction(demProperties)
            << "Entry 'sampleFile': the sample state " << demSampleFile
            << " does not exist (bpmGenerateSample writes it)"
            << exit(FatalIOError);
    }
}
const bool demFromSample = !demRestart && !demSampleFile.empty();

std::optional<dem::Packing> packingPtr;

if (!demRestart && !demFromSample)
{
    Info<< "Packing the sample box" << endl;

    const auto packStart = std::chrono::steady_clock::now();

    packingPtr.emplace(dem::packBox(demProperties.packing()));
    const dem::Packing& packing = *packingPtr;

    Info<< "    " << label(packing.radius.size()) << " particles in "
        << bpm::toFoam(packing.lo) << ' ' << bpm::toFoam(packing.hi)
        << ", porosity " << packing.porosity << ", "
        << std::chrono::duration<double>
           (
               std::chrono::steady_clock::now() - packStart
           ).count()
        << " s" << endl;

    {
        // The fluid mesh must hold the sample
        const boundBox sampleBox
        (
            bpm::toFoam(packing.lo), bpm::toFoam(packing.hi)
        );
        const boundBox& meshBox = mesh.bounds();
        const scalar tol = 1e-6*mag(meshBox.span());

        if
        (
            !meshBox.contains(sampleBox.min() + vector::uniform(tol))
         || !meshBox.contains(sampleBox.max() - vector::uniform(tol))
        )
        {
            WarningInFunction
                << "The sample box " << sampleBox
                << " is not inside the mesh " << meshBox << endl;
        }
    }
}

dem::World demWorld
(
    demProperties.contact(),
    demProperties.bond(),
    demProperties.integration(),
    std::uint64_t(demProperties.seed())
);

if (demFromSample)
{
    Info<< "Reading the bonded sample " << demSampleFile << endl;

    dem::io::readState(demWorld, demSampleFile);

    if (demProperties.stages().bondAtStart())
    {
        Info<< "    (bondAtStart ignored: the sample is bonded already)"
            << nl;
    }

    demProperties.stages().setInitial(demWorld.walls());

    demWorld.initialise();

    const label nParticles = label(demWorld.particles().size());

    Info<< "    " << nParticles << " particles, " << label(demWorld.nBonds())
        << " bonds, " << scalar(2*demWorld.nBonds())/max(nParticles, 1)
        << " bonds per particle, coordination number "
        << scalar(2*demWorld.nContacts())/max(nParticles, 1) << nl;
}
else if (demRestart)
{
    Info<< "Reading the DEM state " << demStateFile << endl;

    dem::io::readState(demWorld, demStateFile);

    // The loading programme's position: the stage entered last (its wall
    // settings and any bonding it did are part of the DEM state)
    const IOdictionary demControl
    (
        IOobject
        (
            "demControl",
            runTime.timeName(),
            "uniform",
            runTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    );

    demProperties.stages().setCurrent(demControl.get<label>("stage"));

    const label nParticles = label(demWorld.particles().size());

    Info<< "    " << nParticles << " particles, " << label(demWorld.nBonds())
        << " bonds, DEM t = " << demWorld.time() << " s, stage "
        << (
               demProperties.stages().current() >= 0
             ? demProperties.stages().name(demProperties.stages().current())
             : word("none")
           )
        << nl;
}
else
{
    dem::addPacking
    (
        demWorld,
        *packingPtr,
        demProperties.packing().density,
        demProperties.wallFriction()
    );

    if
    (
        demProperties.contact().stiffness
     == dem::ContactParameters::Stiffness::series
    )
    {
        const bpm::particleStiffnessParameters& k =
            demProperties.particleStiffness();

        for (std::size_t i = 0; i < demWorld.particles().size(); ++i)
        {
            demWorld.setParticleStiffness(std::int32_t(i), k.normal, k.shear);
        }
    }

    demProperties.stages().setInitial(demWorld.walls());

    demWorld.initialise();

    {
        const label nParticles = label(demWorld.particles().size());

        Info<< "    coordination number "
            << scalar(2*demWorld.nContacts())/max(nParticles, 1) << nl;

        if (demProperties.stages().bondAtStart())
        {
            const label nBonds = label(demWorld.bondContacts());

            Info<< "    " << nBonds << " bonds, "
                << scalar(2*nBonds)/max(nParticles, 1) << " bonds per particle"
                << nl;
        }
        else
        {
            Info<< "    no bonds at the start (bondAtStart no)" << nl;
        }

        // The time step follows the bond stiffnesses
        demWorld.initialise();
    }
}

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

// Cumulative break counts by mode, and how many events have been counted
label nDemTension = 0;
label nDemShear = 0;
std::size_t nDemEventsCounted = 0;

// Steps and seconds of the DEM since the start
std::uint64_t nDemStepsTotal = 0;
double demSeconds = 0;

// Wall-clock start of the time loop, for the ETA
const auto loopClockStart = std::chrono::steady_clock::now();

// Breaks restored with the state count as before
for (; nDemEventsCounted < demWorld.breaks().size(); ++nDemEventsCounted)
{
    if
    (
        demWorld.breaks()[nDemEventsCounted].mode
     == dem::models::BreakMode::tension
    )
    {
        ++nDemTension;
    }
    else
    {
        ++nDemShear;
    }
}

// The row of the start time: at a restart it is the previous run's last
if (!demRestart)
{
    demWallsTable.write
    (
        demWorld.walls(), 0, label(demWorld.nBonds()), 0, 0, 0
    );
}
