/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Application
    bpmFoam

Group
    grpLagrangianSolvers

Description
    Transient solver for a bonded-particle model of rock (libdem: linear
    contacts, parallel bonds, servo and velocity walls) in an OpenFOAM case.

    This first version proves the chain OpenFOAM -> libbpmCoupling ->
    libdem and carries no fluid yet: it reads constant/demProperties,
    packs the sample box (dem::packBox), bonds the contacts, and in each
    OpenFOAM time step runs as many DEM steps as fit into deltaT, with the
    walls following the loading stages of demProperties. The porosity-
    weighted fluid (SPEC section 5) enters through createFields.H, UEqn.H
    and pEqn.H in the manner of DPMFoam.

    Output: the usual log plus DEM lines; at each write time a row of
    postProcessing/dem/<startTime>/walls.dat (wall stresses and positions,
    bonds, breaks).

Usage
    \b bpmFoam [OPTION]

    Runs serial only for now: the DEM is not yet decomposed.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"

#include "demProperties.H"
#include "demConversions.H"
#include "wallsTable.H"

#include "dem/Packing.hpp"
#include "dem/World.hpp"

#include <chrono>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Transient solver for a bonded-particle model of rock (libdem)"
        " in an OpenFOAM case; no fluid yet."
    );

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "createFields.H"

    // libdem reports impossible states (a non-finite position, say) as C++
    // exceptions: turn them into OpenFOAM's fatal error
    try
    {

    #include "createDem.H"

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        ++runTime;

        Info<< "Time = " << runTime.timeName() << nl << endl;

        #include "demEvolve.H"

        runTime.write();

        #include "demWrite.H"

        runTime.printExecutionTime(Info);
    }

    #include "demSummary.H"

    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction
            << "DEM (libdem): " << e.what() << nl
            << "    at time " << runTime.timeName()
            << exit(FatalError);
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
