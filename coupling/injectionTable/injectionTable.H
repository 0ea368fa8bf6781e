/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Class
    Foam::bpm::injectionTable

Description
    The injection record of a fracturing run (SPEC 6, the paper's Fig 7):
    every fluid time step, the borehole pressure (area-weighted mean of p on
    the borehole patch) and the cumulative bond breaks, in
    postProcessing/injection/<startTime>/breaks.dat:

        Time  boreholePressure  bonds  broken  tension  shear  pInitiation

    pInitiation is the pore pressure p [Pa] of the cell that holds the
    centre of the first bond break of the injection (the first break event
    recorded with a borehole pressure above 0): the p_f of the paper's Eq 14
    ("the pressure of the fluid cell at the crack initiation location").
    nan until that break. The cell is found again from the DEM's break log
    on restart, so a restarted run writes the same column.

    The borehole pressure is also what libdem stores with each break event
    (dem::World::setEventPressure), so the broken-bond records carry the
    pressure at which they broke.

    Selected by the optional sub-dictionary `injection` of
    constant/couplingProperties:
    \verbatim
    injection
    {
        patch   borehole;   // the patch whose p is the injection pressure
        endAfterBreaks 2000; // optional: write and end once the injection
                             // has broken this many bonds (past breakdown)
    }
    \endverbatim
    Without it nothing is written. A patch that is not in the mesh is a
    FatalIOError naming the keyword. Written by the master process only;
    the pressure is a global (all processors) mean.

SourceFiles
    injectionTable.C

\*---------------------------------------------------------------------------*/

#ifndef bpmInjectionTable_H
#define bpmInjectionTable_H

#include "bpmFoamCompat.H"
#include "fvMesh.H"
#include "volFields.H"
#include "surfaceFields.H"

#include "dem/World.hpp"

namespace Foam
{
namespace bpm
{

/*---------------------------------------------------------------------------*\
                       Class injectionTable Declaration
\*---------------------------------------------------------------------------*/

class injectionTable
:
    public bpmCompat::writeFile
{
    // Private Data

        //- The borehole patch, -1 when off
        label patchi_;

        //- The cell of the first break of the injection on this processor
        //  (-1: not found yet, or on another processor)
        label initiationCell_;

        //- Whether that break has been found (on any processor)
        bool initiationFound_;

        //- Break events looked at so far
        std::size_t nScanned_;

        //- endAfterBreaks (0: off)
        label endAfterBreaks_;

        //- Break events counted so far, and those of the injection among
        //  them (recorded with a borehole pressure above 0)
        std::size_t nCounted_;
        label nInjectionBreaks_;


    // Private Member Functions

        void writeFileHeader();

        //- For a patch index (-1: off)
        injectionTable(const fvMesh& mesh, const label patchi);


public:

    // Constructors

        //- From the couplingProperties dictionary (its optional `injection`
        //  sub-dictionary) and the mesh
        injectionTable(const dictionary& couplingDict, const fvMesh& mesh);


    //- Destructor
    virtual ~injectionTable() = default;


    // Member Functions

        //- Is an injection patch selected?
        bool active() const
        {
            return patchi_ >= 0;
        }

        //- Area-weighted mean of p on the borehole patch, over all
        //  processors [Pa]; 0 when inactive
        scalar boreholePressure(const volScalarField& p) const;

        //- p of the cell of the first break of the injection in world's
        //  break log (looked for among the breaks not yet seen), over all
        //  processors [Pa]; nan before it
        scalar initiationPressure
        (
            const volScalarField& p,
            const dem::World& world
        );

        //- The injection's breaks so far (break events recorded with a
        //  borehole pressure above 0; the DEM's break log, so the same on
        //  restart)
        label injectionBreaks(const dem::World& world);

        //- Has the injection broken endAfterBreaks bonds (the run then ends
        //  at this step, written)?
        bool endNow(const dem::World& world);

        //- One row at the current time
        void write
        (
            const scalar boreholePressure,
            const label nBonds,
            const label nBroken,
            const label nTension,
            const label nShear,
            const scalar pInitiation
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace bpm
} // End namespace Foam

#endif

// ************************************************************************* //
