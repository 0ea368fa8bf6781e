// The DEM's input: constant/demProperties, checked in full before anything
// is computed or written; whether the fluid is solved (couplingProperties;
// the fluid fields are created in createFluidFields.H).

// In parallel (decomposePar, mpirun -np N bpmFoam -parallel) the fluid is
// decomposed and the DEM is not: every process runs the whole DEM, the
// same steps on the same data, and couples the particles located in its
// own cells; the fluid forces are summed over the processes
// (couplingParticles), so every copy of the DEM gets the same forces.
if (Pstream::parRun())
{
    Info<< "Parallel: " << Pstream::nProcs() << " processes; the fluid"
        << " is decomposed, the DEM is replicated on every process" << nl
        << endl;
}

Info<< "Reading demProperties\n" << endl;

bpm::demProperties demProperties(runTime);

demProperties.report(Info);
Info<< endl;

Info<< "Reading couplingProperties\n" << endl;

bpm::couplingProperties couplingProperties(runTime);

Info<< "    fluid " << (couplingProperties.fluid() ? "on" : "off")
    << ", particles "
    << (couplingProperties.evolveParticles() ? "evolve" : "fixed") << nl
    << endl;

// With the fluid: the fluid's constants and the coupling models, selected
// and checked here, before the DEM packs or anything is written
autoPtr<bpm::fluidProperties> fluidPtr;
autoPtr<bpm::voidFractionModel> voidFraction;
PtrList<bpm::forceModel> forceModels;
autoPtr<bpm::permeabilityModel> permeability;
autoPtr<bpm::boreholeTraction> boreTraction;

if (couplingProperties.fluid())
{
    Info<< "Reading transportProperties\n" << endl;

    fluidPtr.reset(new bpm::fluidProperties(mesh));

    Info<< "    rho " << fluidPtr().rho().value() << " kg/m^3, mu "
        << fluidPtr().mu().value() << " Pa s, nu "
        << fluidPtr().nu().value() << " m^2/s" << nl << endl;

    voidFraction = bpm::voidFractionModel::New(couplingProperties, mesh);

    PtrList<bpm::forceModel> models
    (
        bpm::forceModel::NewList(couplingProperties, mesh, fluidPtr())
    );
    forceModels.transfer(models);

    // The cell permeability (rock, broken bonds; default none)
    permeability = bpm::permeabilityModel::New(couplingProperties, mesh);

    // The bore pressure as a traction on the bore wall (optional)
    boreTraction = bpm::boreholeTraction::New(couplingProperties, mesh);

    // The injection record's entries, before any table is opened
    bpm::injectionTable::check(couplingProperties, mesh);

    if (fluidPtr().variable() && !permeability->active())
    {
        FatalIOErrorInFunction(fluidPtr())
            << "Entry 'model' " << fluidPtr().model() << " in "
            << fluidPtr().name() << ": a real fluid's rho(p) is solved cell"
            << " by cell by the permeable equations only; select a"
            << " permeabilityModel (bondedRock) in "
            << couplingProperties.objectPath() << nl << exit(FatalIOError);
    }

    // The fluid's initial fields must be there
    for (const word& fieldName : {"p", "U"})
    {
        IOobject io(fieldName, runTime.timeName(), mesh, IOobject::MUST_READ);
        if (!io.typeHeaderOk<volScalarField>(false))
        {
            FatalErrorInFunction
                << "With the fluid on (" << couplingProperties.objectPath()
                << ") the field " << io.objectPath() << " is needed"
                << exit(FatalError);
        }
    }

    Info<< endl;
}
