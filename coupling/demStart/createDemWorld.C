/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

\*---------------------------------------------------------------------------*/

#include "createDemWorld.H"
#include "decomposeDem.H"
#include "demConversions.H"
#include "IOdictionary.H"
#include "OSspecific.H"

#include "dem/procedures/Packing.hpp"
#include "dem/io/StateFile.hpp"

#include <chrono>
#include <cstdint>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

//- Bonds, bonds per particle and coordination number, for the log
void reportSample(const dem::World& world)
{
    // A decomposed world's sums over the processors (each holds its own
    // particles and the bonds and contacts it owns)
    label nParticles = label(world.nOwned());
    label nBonds = label(world.nBonds());
    label nContacts = label(world.nContacts());
    if (world.decomposed())
    {
        reduce(nParticles, sumOp<label>());
        reduce(nBonds, sumOp<label>());
        reduce(nContacts, sumOp<label>());
    }
    Info<< "    " << nParticles << " particles, " << nBonds
        << " bonds, " << scalar(2*nBonds)/max(nParticles, 1)
        << " bonds per particle, coordination number "
        << scalar(2*nContacts)/max(nParticles, 1) << nl;
}


//- The restart: state and stage of the start time. A decomposed DEM
//  (bpm::demDecomposed) reads the state when it is decomposed
//  (bpm::decomposeDem), each processor its own part: here only the stage
void readRestart
(
    const Time& runTime,
    const fileName& stateFile,
    bpm::demProperties& properties,
    dem::World& world
)
{
    Info<< "Reading the DEM state " << stateFile << endl;
    const bool decomposed = bpm::demDecomposed(runTime);
    if (!decomposed)
    {
        dem::io::readState(world, stateFile);
    }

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

    bpm::demStages& stages = properties.stages();
    stages.setCurrent(demControl.get<label>("stage"));

    if (!decomposed)
    {
        Info<< "    " << label(world.particles().size()) << " particles, "
            << label(world.nBonds()) << " bonds, DEM t = " << world.time()
            << " s,";
    }
    else
    {
        Info<< "   ";
    }
    Info<< " stage "
        << (stages.current() >= 0 ? stages.name(stages.current()) : word("none"))
        << nl;
}


//- The bonded sample of bpmGenerateSample, read (world: the sample's
//  state, whole or decomposed): the parameters compared, the walls set
void startSample
(
    const fileName& sampleFile,
    bpm::demProperties& properties,
    dem::World& world
)
{
    // The sample's parameters apply (its bonds' strengths were drawn from
    // them): say so for every entry of demProperties that differs
    {
        DynamicList<string> differ;
        const auto compare = [&differ]
        (
            const char* entry, const double mine, const double sample
        )
        {
            if (!(mag(mine - sample) <= 1e-12*max(mag(mine), mag(sample))))
            {
                differ.append
                (
                    string(entry) + " " + Foam::name(mine) + " (the sample's "
                  + Foam::name(sample) + ")"
                );
            }
        };
        const dem::IntegrationParameters& ip = properties.integration();
        const dem::IntegrationParameters& is = world.integration();
        compare("integration/damping", ip.damping, is.damping);
        compare("integration/safety", ip.safety, is.safety);
        compare("integration/timeStep", ip.timeStep, is.timeStep);
        compare("integration/densityScaling", ip.densityScaling, is.densityScaling);
        for (direction d = 0; d < 3; ++d)
        {
            compare("gravity", ip.gravity[d], is.gravity[d]);
        }
        const dem::ContactParameters& cp = properties.contact();
        const dem::ContactParameters& cs = world.contactParameters();
        compare("contact/modulus", cp.modulus, cs.modulus);
        compare("contact/stiffnessRatio", cp.stiffnessRatio, cs.stiffnessRatio);
        compare("contact/friction", cp.friction, cs.friction);
        compare("contact/rollingFriction", cp.rollingFriction, cs.rollingFriction);
        const dem::BondParameters& bp = properties.bond();
        const dem::BondParameters& bs = world.bondParameters();
        compare("bond/modulus", bp.modulus, bs.modulus);
        compare("bond/stiffnessRatio", bp.stiffnessRatio, bs.stiffnessRatio);
        compare("bond/tensileStrength", bp.tensileStrength, bs.tensileStrength);
        compare("bond/cohesion", bp.cohesion, bs.cohesion);
        compare("bond/momentFactor", bp.momentFactor, bs.momentFactor);
        if (differ.size())
        {
            OSstream& os = WarningInFunction;
            os  << "demProperties' entries differ from the sample "
                << sampleFile << "'s, whose parameters the run uses"
                << " (sampleFile: the sample was generated, and its bonds'"
                << " strengths drawn, with them; bpmGenerateSample makes a"
                << " sample with new ones):" << nl;
            for (const string& d : differ)
            {
                os  << "        " << d.c_str() << nl;
            }
            os  << endl;
        }
    }

    if (properties.stages().bondAtStart())
    {
        Info<< "    (bondAtStart ignored: the sample is bonded already)"
            << nl;
    }

    properties.stages().setInitial(world);
    world.initialise();
    reportSample(world);
}


//- demProperties' sample box, packed, its walls set, bonded
void packSample
(
    const boundBox& meshBounds,
    bpm::demProperties& properties,
    dem::World& world
)
{
    Info<< "Packing the sample box" << endl;

    const auto packStart = std::chrono::steady_clock::now();
    const dem::Packing packing = dem::packBox(properties.packing());

    Info<< "    " << label(packing.radius.size()) << " particles in "
        << bpm::toFoam(packing.lo) << ' ' << bpm::toFoam(packing.hi)
        << ", porosity " << packing.porosity << ", "
        << std::chrono::duration<double>
           (
               std::chrono::steady_clock::now() - packStart
           ).count()
        << " s" << endl;

    // The fluid mesh must hold the sample
    const boundBox sampleBox(bpm::toFoam(packing.lo), bpm::toFoam(packing.hi));
    const scalar tol = 1e-6*mag(meshBounds.span());
    if
    (
        !meshBounds.contains(sampleBox.min() + vector::uniform(tol))
     || !meshBounds.contains(sampleBox.max() - vector::uniform(tol))
    )
    {
        WarningInFunction
            << "The sample box " << sampleBox
            << " is not inside the mesh " << meshBounds << endl;
    }

    dem::addPacking
    (
        world, packing, properties.packing().density,
        properties.wallFriction()
    );

    if
    (
        properties.contact().stiffness
     == dem::ContactParameters::Stiffness::series
    )
    {
        const bpm::particleStiffnessParameters& k =
            properties.particleStiffness();
        for (std::size_t i = 0; i < world.particles().size(); ++i)
        {
            world.setParticleStiffness(std::int32_t(i), k.normal, k.shear);
        }
    }

    properties.stages().setInitial(world);
    world.initialise();

    const label nParticles = label(world.particles().size());
    Info<< "    coordination number "
        << scalar(2*world.nContacts())/max(nParticles, 1) << nl;

    if (properties.stages().bondAtStart())
    {
        const label nBonds = label(world.bondContacts());
        Info<< "    " << nBonds << " bonds, "
            << scalar(2*nBonds)/max(nParticles, 1) << " bonds per particle"
            << nl;
    }
    else
    {
        Info<< "    no bonds at the start (bondAtStart no)" << nl;
    }

    // The time step follows the bond stiffnesses
    world.initialise();
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

dem::World Foam::bpm::createDemWorld
(
    const fvMesh& mesh,
    demProperties& properties
)
{
    const Time& runTime = mesh.time();
    const boundBox meshBounds(mesh.bounds());
    const bool restart = runTime.startTime().value() > 0;
    // A decomposed run with parallel HDF5 wrote one file for all
    // processors, in processor0's directory
    const fileName stateFile(restartDemState(runTime));
    // Decomposed, each processor reads its part of a state or sample file
    // as it decomposes it (bpm::decomposeDem)
    const bool decomposed = demDecomposed(runTime);

    if (restart && !isFile(stateFile))
    {
        FatalErrorInFunction
            << "Start time " << runTime.timeName() << " is not 0 but the DEM"
            << " state file " << stateFile << " does not exist:"
            << " cannot restart the DEM (no new sample is packed)"
            << exit(FatalError);
    }

    // At time 0 the DEM starts either from a bonded sample written by
    // bpmGenerateSample (sampleFile, e.g. "constant/sample.h5": a box with
    // a borehole, say) or from a packing of demProperties' sample box
    fileName sampleFile;
    if (properties.readIfPresent("sampleFile", sampleFile))
    {
        sampleFile.expand();
        if (!sampleFile.isAbsolute())
        {
            sampleFile = runTime.globalPath()/sampleFile;
        }
        if (!restart && !isFile(sampleFile))
        {
            FatalIOErrorInFunction(properties)
                << "Entry 'sampleFile': the sample state " << sampleFile
                << " does not exist (bpmGenerateSample writes it)"
                << exit(FatalIOError);
        }
    }

    dem::World world
    (
        properties.contact(),
        properties.bond(),
        properties.integration(),
        std::uint64_t(properties.seed())
    );

    if (restart)
    {
        readRestart(runTime, stateFile, properties, world);
        if (decomposed)
        {
            decomposeDem(mesh, world, stateFile);
        }
    }
    else if (!sampleFile.empty())
    {
        Info<< "Reading the bonded sample " << sampleFile << endl;
        if (decomposed)
        {
            decomposeDem(mesh, world, sampleFile);
        }
        else
        {
            dem::io::readState(world, sampleFile);
        }
        startSample(sampleFile, properties, world);
    }
    else
    {
        packSample(meshBounds, properties, world);
        if (decomposed)
        {
            decomposeDem(mesh, world);
        }
    }

    return world;
}


// ************************************************************************* //
