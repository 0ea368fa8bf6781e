// The DEM: pack the sample box, add its particles and six walls, bond the
// contacts, apply the walls' settings from the start.

if (runTime.startTime().value() != 0)
{
    WarningInFunction
        << "Start time " << runTime.startTime().value() << " is not 0;"
        << " the DEM state is not restarted yet: a new sample is packed"
        << endl;
}

Info<< "Packing the sample box" << endl;

const auto packStart = std::chrono::steady_clock::now();

const dem::Packing packing = dem::packBox(demProperties.packing());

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
            << "The sample box " << sampleBox << " is not inside the mesh "
            << meshBox << endl;
    }
}

dem::World demWorld
(
    demProperties.contact(),
    demProperties.bond(),
    demProperties.integration(),
    std::uint64_t(demProperties.seed())
);

dem::addPacking
(
    demWorld,
    packing,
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

demWallsTable.write
(
    demWorld.walls(), 0, label(demWorld.nBonds()), 0, 0, 0
);
