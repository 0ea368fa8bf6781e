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
    recorded with a borehole pressure above 0; with flat joints the first
    whose face has no bonded element left, dem::BreakEvent::last: partial
    breaks of a face count neither here nor in broken, tension, shear):
    the p_f of the paper's Eq 14 ("the pressure of the fluid cell at the crack initiation location").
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
        stopAfterInitiation 10000; // optional: write and end this many DEM
                             // steps after the injection's initiation
        initiation  breakdown; // or firstBreak: what initiation is
        breakdown            // optional: the breakdown rule's parameters
        {
            window  1e5;     // [Pa] of borehole pressure
            jump    10;      // times the mean rate so far
            floor   0.05;    // times the initial bonds, per MPa
        }
    }
    \endverbatim
    Initiation, where stopAfterInitiation counts from:
    - breakdown (default): the first row of the table where the break rate
      dN/dp over the trailing `window` of borehole pressure exceeds both
      `jump` x the mean rate since the injection began (up to the window)
      and `floor` x the initial bond count per MPa: plotInjection's rule
      (tutorials/fracturing/boreholeInjection/plotInjection), evaluated on
      the same rows (the pressures as written, 10 digits), so the two pick
      the same row. bpmFoam logs it. On restart the rows up to the start
      time are read back from postProcessing/injection/<time>/breaks.dat.
    - firstBreak: the injection's first break event (the first recorded
      with a borehole pressure above 0, the event whose cell gives
      pInitiation), found again in the DEM's break log on restart.
    The run ends at the end of the first fluid step whose DEM time is at
    least stopAfterInitiation DEM time steps past the initiation's time,
    so up to one fluid step's sub-cycle later: a count of the breaks at
    exactly N steps takes the break log's events up to the initiation
    time + N dt (their times are stored). Either end, whichever comes
    first.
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

#include <string>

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

        //- Whether that break's cell has been looked for
        bool initiationFound_;

        //- endAfterBreaks (0: off)
        label endAfterBreaks_;

        //- stopAfterInitiation [DEM steps] (0: off)
        label stopAfterInitiation_;

        //- Index in the break log of the injection's first break event
        //  (-1: none yet)
        label initiationEvent_;

        //- Initiation is the breakdown (else the first break)
        bool initiationAtBreakdown_;

        //- The breakdown rule: window [Pa], jump, floor [1/MPa]
        scalar window_;
        scalar jump_;
        scalar floor_;

        //- The table's rows so far (this run's and, on restart, those
        //  read back): time, borehole pressure (as written), bonds + broken
        //  of the first row, broken
        DynamicList<scalar> rowTime_;
        DynamicList<scalar> rowPressure_;
        DynamicList<scalar> rowBroken_;
        scalar initialBonds_;

        //- Time of the breakdown row (-1: none yet)
        scalar breakdownTime_;

        //- Why endNow() said yes (empty: it has not)
        std::string endReason_;

        //- Break events counted so far, and those of the injection among
        //  them (recorded with a borehole pressure above 0)
        std::size_t nCounted_;
        label nInjectionBreaks_;


    // Private Member Functions

        void writeFileHeader();

        //- For a patch index (-1: off)
        injectionTable(const fvMesh& mesh, const label patchi);

        //- Append a row and apply the breakdown rule to it
        void record
        (
            const scalar t,
            const scalar boreholePressure,
            const scalar nBonds,
            const scalar nBroken
        );

        //- On restart: the rows up to the start time from the tables of
        //  the earlier runs (postProcessing/injection/*/breaks.dat)
        void readEarlierRows(const fvMesh& mesh);


public:

    // Constructors

        //- From the couplingProperties dictionary (its optional `injection`
        //  sub-dictionary) and the mesh
        injectionTable(const dictionary& couplingDict, const fvMesh& mesh);

    // Static Member Functions

        //- The injection sub-dictionary's patch, endAfterBreaks and
        //  stopAfterInitiation checked (FatalIOError naming the file and
        //  the keyword) without writing anything: bpmFoam checks them
        //  before any of its tables is opened
        static void check(const dictionary& couplingDict, const fvMesh& mesh);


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

        //- Has the injection broken endAfterBreaks bonds, or is the DEM
        //  stopAfterInitiation steps past its initiation (the run then
        //  ends at this step, written)?
        bool endNow(const dem::World& world);

        //- Why endNow() said yes, for the log (empty before)
        const std::string& endReason() const
        {
            return endReason_;
        }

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
