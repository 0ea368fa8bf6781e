// The DEM's input: constant/demProperties, checked in full before anything
// is computed or written. (No fluid fields yet.)

if (Pstream::parRun())
{
    FatalErrorInFunction
        << "bpmFoam runs serial only for now: the DEM is not decomposed"
        << exit(FatalError);
}

Info<< "Reading demProperties\n" << endl;

bpm::demProperties demProperties(runTime);

demProperties.report(Info);
Info<< endl;
