/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

\*---------------------------------------------------------------------------*/

#include "decomposeDem.H"
#include "IOdictionary.H"
#include "Pstream.H"
#include "boundBox.H"

#include "dem/parallel/MpiCommunicator.hpp"
#include "dem/io/StateFile.hpp"
#include "OSspecific.H"

#include <stdexcept>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- system/decomposeParDict of the whole case (read by every processor)
Foam::IOdictionary decomposeParDict(const Foam::Time& runTime)
{
    using namespace Foam;
    return IOdictionary
    (
        IOobject
        (
            "decomposeParDict",
            runTime.system(),
            word::null,
            runTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false,
            true        // the case's, not the processor directory's
        )
    );
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * //

bool Foam::bpm::demDecomposed(const Time& runTime)
{
    if (!Pstream::parRun())
    {
        return false;
    }
    const IOdictionary dict(decomposeParDict(runTime));
    const word mode(dict.getOrDefault<word>("demDecomposition", "decomposed"));
    if (mode != "decomposed" && mode != "replicated")
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'demDecomposition' is '" << mode << "'; expected"
            << " decomposed (each processor's DEM the particles of its"
            << " mesh's box, the default) or replicated (every processor"
            << " runs the whole DEM)" << nl << exit(FatalIOError);
    }
    return mode == "decomposed";
}


Foam::fileName Foam::bpm::restartDemState(const Time& runTime)
{
    const fileName own(runTime.timePath()/"uniform"/"dem.h5");
    if (Pstream::parRun() && !isFile(own))
    {
        const fileName shared(sharedDemState(runTime));
        if (isFile(shared))
        {
            return shared;
        }
    }
    return own;
}


bool Foam::bpm::decomposeDem
(
    const fvMesh& mesh,
    dem::World& world,
    const fileName& stateFile
)
{
    if (!demDecomposed(mesh.time()))
    {
        return false;
    }
    const IOdictionary dict(decomposeParDict(mesh.time()));
    const label nProcs = Pstream::nProcs();

    const word method(dict.get<word>("method"));
    if (method != "simple" && method != "hierarchical")
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'method' is " << method << ": the decomposed DEM"
            << " takes each processor's mesh box as its DEM box, so the"
            << " processor meshes must tile a grid of boxes (method simple"
            << " or hierarchical), or set demDecomposition replicated"
            << nl << exit(FatalIOError);
    }
    const dictionary& coeffs =
        dict.found(method + "Coeffs")
      ? dict.subDict(method + "Coeffs")
      : dict.subDict("coeffs");
    const Vector<label> n(coeffs.get<Vector<label>>("n"));
    if (n.x() < 1 || n.y() < 1 || n.z() < 1 || n.x()*n.y()*n.z() != nProcs)
    {
        FatalIOErrorInFunction(coeffs)
            << "Entry 'n' " << n << " of " << dict.objectPath() << " gives "
            << n.x()*n.y()*n.z() << " boxes for " << nProcs
            << " processors" << nl << exit(FatalIOError);
    }

    // Every processor mesh's box (its own points: polyMesh::bounds() is
    // the whole mesh's in parallel)
    List<boundBox> boxes(nProcs);
    boxes[Pstream::myProcNo()] = boundBox(mesh.points(), false);
    Pstream::gatherList(boxes);
    Pstream::scatterList(boxes);

    const label cells[3] = {n.x(), n.y(), n.z()};
    const auto gridIndex = [&](const label r, const direction a)
    {
        return a == 0 ? r % cells[0]
             : a == 1 ? (r/cells[0]) % cells[1]
             : r/(cells[0]*cells[1]);
    };

    boundBox whole(boxes[0]);
    for (const boundBox& b : boxes)
    {
        whole.add(b);
    }

    dem::Decomposition d;
    d.lo = {whole.min().x(), whole.min().y(), whole.min().z()};
    d.hi = {whole.max().x(), whole.max().y(), whole.max().z()};
    d.cells = {int(n.x()), int(n.y()), int(n.z())};

    // The planes between the slabs: half way between one slab's meshes'
    // highest extent and the next one's lowest; the overlap, the most a
    // processor mesh reaches past its box
    scalar overlap = 0;
    for (direction a = 0; a < 3; ++a)
    {
        scalarList lo(cells[a], GREAT), hi(cells[a], -GREAT);
        forAll(boxes, r)
        {
            const label c = gridIndex(r, a);
            lo[c] = min(lo[c], boxes[r].min()[a]);
            hi[c] = max(hi[c], boxes[r].max()[a]);
        }
        for (label c = 1; c < cells[a]; ++c)
        {
            const scalar width =
                min(hi[c - 1] - lo[c - 1], hi[c] - lo[c]);
            const scalar o = hi[c - 1] - lo[c];
            if (!(o >= 0 && o < width))
            {
                FatalIOErrorInFunction(dict)
                    << "The processor meshes of " << dict.objectPath() << " (method "
                    << method << ", n " << n << ") are not a grid of boxes"
                    << " numbered x fastest: along "
                    << vector::componentNames[a] << ", slab " << c - 1
                    << " reaches to " << hi[c - 1] << " m and slab " << c
                    << " starts at " << lo[c] << " m (overlap " << o
                    << " m of slabs " << width << " m wide). The decomposed"
                    << " DEM needs its boxes to hold the processors' cells:"
                    << " use simple, or hierarchical with order xyz, or"
                    << " demDecomposition replicated" << nl
                    << exit(FatalIOError);
            }
            d.cuts[a].push_back(0.5*(hi[c - 1] + lo[c]));
            overlap = max(overlap, 0.5*mag(o));
        }
    }

    const auto comm = std::make_shared<dem::MpiCommunicator>(MPI_COMM_WORLD);
    // A file: each processor's own rows of one that this decomposition
    // wrote, else its own particles and what touches them
    bool ownRows = false;
    try
    {
        if (!stateFile.empty())
        {
            ownRows = dem::io::readStateDecomposed(world, stateFile, comm, d, overlap);
        }
        else
        {
            world.decompose(comm, d, world.defaultGhostShell() + overlap);
        }
    }
    catch (const std::invalid_argument& e)
    {
        FatalIOErrorInFunction(dict)
            << "Entries 'numberOfSubdomains' and 'n' " << n << " of "
            << dict.objectPath() << ": the DEM"
            << " cannot be decomposed to the processor meshes: " << e.what()
            << nl << exit(FatalIOError);
    }

    labelList nOwn(nProcs, Zero), nGhost(nProcs, Zero);
    nOwn[Pstream::myProcNo()] = label(world.nOwned());
    nGhost[Pstream::myProcNo()] =
        label(world.particles().size() - world.nOwned());
    Pstream::gatherList(nOwn);
    Pstream::gatherList(nGhost);

    Info<< "DEM: decomposed to the " << nProcs << " processor meshes (" << n
        << " boxes";
    for (direction a = 0; a < 3; ++a)
    {
        if (d.cuts[a].size())
        {
            Info<< ", planes " << vector::componentNames[a] << " = "
                << flatOutput(scalarList(d.cuts[a].begin(), d.cuts[a].end()));
        }
    }
    const scalar shell = world.ghostShell();
    Info<< "), ghost shell " << shell << " m (overlap of the meshes "
        << overlap << " m); particles own/ghosts per processor:";
    forAll(nOwn, r)
    {
        Info<< ' ' << nOwn[r] << '/' << nGhost[r];
    }
    Info<< endl;
    if (!stateFile.empty())
    {
        Info<< "    each processor read "
            << (ownRows ? "its own rows" : "its own particles and what touches them")
            << ": " << returnReduce(label(world.nOwned()), sumOp<label>())
            << " particles, " << label(world.nBondsTotal()) << " bonds, DEM t = "
            << world.time() << " s" << endl;
    }
    return true;
}


dem::World Foam::bpm::gatherDem(const dem::World& world)
{
    if (!world.decomposed())
    {
        return world;
    }
    dem::WorldState s = world.gatherState();
    dem::World whole(s.contact, s.bond, s.integration);
    whole.restore(std::move(s));
    return whole;
}


std::shared_ptr<dem::Communicator> Foam::bpm::demCommunicator()
{
    if (!Pstream::parRun())
    {
        return nullptr;
    }
    return std::make_shared<dem::MpiCommunicator>(MPI_COMM_WORLD);
}


Foam::fileName Foam::bpm::sharedDemState(const Time& runTime)
{
    // runTime.path() is <case>/processor<N>
    return
        runTime.path().path()/"processor0"/runTime.timeName()/"uniform"
       /"dem.h5";
}


// ************************************************************************* //
