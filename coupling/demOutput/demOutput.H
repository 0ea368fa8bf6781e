/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Class
    Foam::bpm::demOutput

Description
    The DEM's output for paraFoam / ParaView's OpenFOAM reader (SPEC 7):
    two lagrangian clouds written at each write time with OpenFOAM's own
    particle IO (Cloud<passiveParticle>: barycentric positions, the
    cartesian coordinates, origId, origProcId), and the table of bond
    breaks.

    <time>/lagrangian/dem: every DEM particle whose centre lies in a cell
    of this processor's mesh, with the fields
    \verbatim
    d        diameter [m]
    U        velocity [m/s]
    F        fluid force held during the DEM sub-cycle [N] (0 DEM only)
    nBonds   intact bonds of the particle [-]
    origId   libdem's persistent particle id
    \endverbatim
    Particles outside the mesh are not written (a lagrangian particle needs
    a cell). In parallel each processor writes the particles located in its
    own cells (a particle or bond centre on a processor face: the
    lowest-numbered processor holding it).

    <time>/lagrangian/brokenBonds: the centres of every bond broken so far
    whose centre lies in the mesh, with
    \verbatim
    time      DEM time of the break [s]
    mode      0 tension, 1 shear
    pressure  fluid pressure p of the cell holding the bond centre, the
              value the DEM sub-cycle of the break saw [Pa] (0 without
              the fluid)
    event     index of the break in libdem's list (0-based)
    element   flat joints: the element of the face that broke; -1 for a
              whole bond (a parallel bond)
    last      1 when the bond has no bonded element left (a bond break:
              every parallel-bond break), 0 for a partial break of a
              flat-joint face
    \endverbatim

    postProcessing/dem/<startTime>/breaks.dat: one row per break of this
    run (those outside the mesh too, with pressure 0), columns
    time x y z mode pressure element last.

    The pressure of a break is taken when the solver collects the new
    breaks: right after the DEM sub-cycle (couple.H, before the fluid is
    solved again) and at each write (DEM only). A restart reads the
    pressures of the earlier breaks back from
    <startTime>/lagrangian/brokenBonds, so the cloud continues unchanged.

SourceFiles
    demOutput.C

\*---------------------------------------------------------------------------*/

#ifndef bpmDemOutput_H
#define bpmDemOutput_H

#include "bpmFoamCompat.H"
#include "fvMesh.H"
#include "volFields.H"
#include "DynamicList.H"

#include "couplingParticles.H"

#include "dem/World.hpp"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{

/*---------------------------------------------------------------------------*\
                         Class demOutput Declaration
\*---------------------------------------------------------------------------*/

class demOutput
:
    public bpmCompat::writeFile
{
    // Private Data

        const fvMesh& mesh_;

        //- Name of the particle cloud
        const word particleCloudName_;

        //- Name of the broken-bonds cloud
        const word breaksCloudName_;

        //- Name of the fluid pressure field looked up for the breaks
        const word pName_;

        //- Own incremental location of the particles (also DEM only)
        couplingParticles located_;

        //- Per libdem break event: the cell of its centre (-1 outside this
        //  processor's mesh) and the fluid pressure there [Pa]
        DynamicList<label> breakCell_;
        DynamicList<scalar> breakPressure_;


    // Private Member Functions

        //- The column header of breaks.dat
        void writeFileHeader();

        //- The cell of point p, -1 outside this processor's mesh
        label findCell(const point& p) const;

        //- Read the pressures of the breaks recorded before a restart
        void readPreviousBreaks(const dem::World& world);

        void writeParticles(const dem::World& world);

        void writeBreaks(const dem::World& world) const;


public:

    // Constructors

        //- Open breaks.dat; on a restart take the earlier breaks'
        //  pressures from <startTime>/lagrangian/brokenBonds
        demOutput(const fvMesh& mesh, const dem::World& world);


    //- Destructor
    virtual ~demOutput() = default;


    // Member Functions

        //- Record the breaks libdem added since the last call, with the
        //  pressure of field p (if registered) in the cell of each centre,
        //  and append them to breaks.dat
        void collectBreaks(const dem::World& world);

        //- Write both clouds for the current time (collects first)
        void write(const dem::World& world);

        //- Breaks recorded so far
        label nBreaks() const { return breakCell_.size(); }

        //- The particle locator (location statistics)
        const couplingParticles& located() const { return located_; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace bpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
