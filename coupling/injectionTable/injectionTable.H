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

        Time  boreholePressure  bonds  broken  tension  shear

    The borehole pressure is also what libdem stores with each break event
    (dem::World::setEventPressure), so the broken-bond records carry the
    pressure at which they broke.

    Selected by the optional sub-dictionary `injection` of
    constant/couplingProperties:
    \verbatim
    injection
    {
        patch   borehole;   // the patch whose p is the injection pressure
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

        //- One row at the current time
        void write
        (
            const scalar boreholePressure,
            const label nBonds,
            const label nBroken,
            const label nTension,
            const label nShear
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace bpm
} // End namespace Foam

#endif

// ************************************************************************* //
