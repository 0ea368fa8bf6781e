/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Class
    Foam::bpm::couplingParticles

Description
    The coupling layer's one view of the DEM particles: plain OpenFOAM lists
    of positions, velocities, diameters and volumes, copied at each
    exchange from libdem's narrow dem::CouplingView (dem/CouplingView.hpp:
    positions, velocities, radii, ids and a writable fluid force; nothing
    else of the DEM), the cell that holds each particle's centre, and the
    fluid force of each particle, copied back through the same view.

    Location is incremental: a particle is first looked for in the cell it
    was in at the last exchange and that cell's neighbours, then in the
    whole mesh (octree). A particle outside the mesh gets cell -1: it adds
    nothing to the void fraction and receives no fluid force.

    Libdem may re-sort its particles (Morton order); the previous cells are
    kept by persistent particle id, so the re-sort costs nothing here.

    Parallel: with the replicated DEM (decomposeParDict demDecomposition
    replicated) every processor holds every particle and the per-particle
    sums are over the processors' lists. With the decomposed DEM
    (update(const dem::World&) of a decomposed world) a processor holds its
    own particles and ghosts, every particle touching its cells
    (bpm::decomposeDem), and the sums are over each particle's copies
    (dem::World::sumOverCopies). Either way a particle whose centre two
    processors find (on a processor face) is coupled by the lower-numbered.

    Fluid fields at the particles (interpolate) come from OpenFOAM's
    interpolation classes, selected by the keyword interpolation of
    constant/couplingProperties:
    \verbatim
    interpolation   cell;       // default: the value of the centre's cell
    interpolation   cellPoint;  // linear in the tets of the cell (cell
                                // and point values): exact for a linear
                                // field
    \endverbatim

SourceFiles
    couplingParticles.C

\*---------------------------------------------------------------------------*/

#ifndef bpmCouplingParticles_H
#define bpmCouplingParticles_H

#include "fvMesh.H"
#include "vectorField.H"
#include "scalarField.H"
#include "labelList.H"
#include "Map.H"
#include "boundBox.H"
#include "volFields.H"
#include "interpolation.H"
#include "cellPointWeight.H"
#include "PtrList.H"

#include "dem/CouplingView.hpp"
#include "dem/World.hpp"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{

/*---------------------------------------------------------------------------*\
                      Class couplingParticles Declaration
\*---------------------------------------------------------------------------*/

class couplingParticles
{
    // Private Data

        const fvMesh& mesh_;

        //- Bounding box of this processor's mesh (a static mesh; not
        //  polyMesh::bounds(), the whole mesh's in parallel)
        const boundBox bounds_;

        //- The decomposed DEM of the last update (its copies' sums); null:
        //  serial, or the replicated DEM
        const dem::World* world_;

        //- The first nOwn_ particles are this processor's own (all of
        //  them but with the decomposed DEM)
        label nOwn_;

        //- Persistent particle ids
        labelList id_;

        //- Centre positions [m]
        vectorField x_;

        //- Velocities [m/s]
        vectorField v_;

        //- Diameters [m]
        scalarField d_;

        //- Volumes [m^3]
        scalarField V_;

        //- The cell holding each centre, -1 outside the mesh
        labelList cell_;

        //- Cell at the last exchange, by persistent id
        Map<label> lastCell_;

        //- Particles found (cumulative) in the hinted cell, its
        //  neighbours, by the mesh search, and outside the mesh
        label nHint_, nNeighbour_, nSearch_, nOutside_;

        //- The cellPoint weights (tet and barycentric coordinates) of
        //  each particle inside, computed on first use after an update
        //  and shared by every field interpolated until the next
        mutable PtrList<cellPointWeight> cellPointWeights_;
        mutable bool cellPointWeightsValid_;


    // Private Member Functions

        //- The cell holding point p, -1 outside; starting at hint
        label locate(const point& p, const label hint);

        //- The cellPoint weights, computed if needed
        const PtrList<cellPointWeight>& cellPointWeights() const;

        //- keepLowestProcessor for the particles' cells (over the copies
        //  with the decomposed DEM)
        void keepLowestCopy(labelList& cells) const;


public:

    // Static Member Functions

        //- The interpolation schemes offered (OpenFOAM's names)
        static const wordList& interpolationSchemes();

        //- The keyword interpolation of couplingDict (default cell);
        //  FatalIOError naming the file, the keyword and the valid names
        //  for any other value
        static word interpolationScheme(const dictionary& couplingDict);

        //- In parallel: set to -1 the cells of the points (particles, bond
        //  centres) that a lower-numbered processor also holds, so that a
        //  point on a processor face belongs to one processor; serial: a
        //  no-op
        static void keepLowestProcessor(labelList& cells);


    // Constructors

        //- Construct for a mesh, empty
        explicit couplingParticles(const fvMesh& mesh);


    // Member Functions

        // Exchange with libdem

            //- Copy positions, velocities and radii from libdem's coupling
            //  view and locate every particle in the mesh (serial, or the
            //  replicated DEM)
            void update(const dem::CouplingView& particles);

            //- The same from the world's view; a decomposed world's own
            //  particles and ghosts, the sums over their copies
            void update(const dem::World& world);

            //- Sum a value of each particle (in the order of the last
            //  update) over the processors that hold it, the sum on every
            //  one: over the copies with the decomposed DEM, over the
            //  processors' lists with the replicated; nothing in serial
            void sumOverCopies(labelList& values) const;
            void sumOverCopies(scalarField& values) const;
            void sumOverCopies(vectorField& values) const;

            //- In parallel, sum each particle's force and drag coefficient
            //  over the processors (each has the part of its own cells: the
            //  coupling processor's drag and traction, and the Darcy drag
            //  of every processor holding part of the particle), so that
            //  every processor has the whole; nothing in serial
            void sumOverProcessors
            (
                vectorField& force,
                scalarField& beta
            ) const;

            //- Write force (one per particle, in the order of the last
            //  update; in parallel already summed over the processors by
            //  sumOverProcessors) into libdem's fluidForce; particles
            //  outside the mesh get zero
            void writeForces
            (
                const vectorField& force,
                const dem::CouplingView& particles
            ) const;


        // Access

            const fvMesh& mesh() const { return mesh_; }
            label size() const { return x_.size(); }
            const vectorField& x() const { return x_; }
            const vectorField& v() const { return v_; }
            const scalarField& d() const { return d_; }
            const scalarField& V() const { return V_; }
            const labelList& cell() const { return cell_; }
            const labelList& id() const { return id_; }

            //- This processor's own particles: the first nOwn()
            label nOwn() const { return nOwn_; }

            //- Whether the particles are a decomposed DEM's (own and
            //  ghosts)
            bool decomposed() const { return world_ != nullptr; }

            //- Particles inside the mesh
            label nInside() const;

            //- Volume of the particles inside the mesh [m^3]
            scalar volumeInside() const;

            //- Location counts (cumulative): found in the previous cell,
            //  in one of its neighbours, by the mesh search, outside
            label nHint() const { return nHint_; }
            label nNeighbour() const { return nNeighbour_; }
            label nSearch() const { return nSearch_; }
            label nOutside() const { return nOutside_; }

            //- Report the location statistics
            void report(Ostream& os) const;


        // Fluid fields at the particles

            //- Field f at each particle centre with the interpolation
            //  scheme (cell or cellPoint); Zero for particles outside
            template<class Type>
            tmp<Field<Type>> interpolate
            (
                const GeometricField<Type, fvPatchField, volMesh>& f,
                const word& scheme
            ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace bpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "couplingParticlesTemplates.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
