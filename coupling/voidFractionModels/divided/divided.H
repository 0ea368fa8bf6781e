/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Class
    Foam::bpm::voidFractionModels::divided

Description
    Void fraction that splits each particle's volume among the cells it
    overlaps (SPEC 5), smoother than centre: the sphere is represented by
    the M points of a cubic lattice (k per diameter, cell centres of the
    lattice) that lie inside it, each carrying V_i/M; a point's share goes
    to the cell holding the point,

        n = 1 - (1/V_cell) sum_i sum_{points of i in cell} V_i/M

    k = 4 gives M = 32 points (CFDEMcoupling's "divided" uses 29). Every
    point inside the mesh counts, also those of a particle centred outside
    it (which gets no fluid force, as with centre): the volume the mesh sees
    is the lattice estimate of the particle volume inside it, and two meshes
    that split a sample see the whole of it between them.

    The momentum exchange uses the same split: the drag coefficient and the
    fluid force of a particle centred in the mesh go to the cells of its
    lattice points inside the mesh, in proportion to the points in each
    (bpm::particleCellWeights, bpm::momentumExchange), so the fluid's drag
    source and Fp are the particles' forces cell by cell, and their sums
    over the cells equal the sums over the particles to round-off. In
    parallel a particle that straddles a processor face has lattice points
    in the cells of several processors: its shares are over all its points
    in the mesh (the counts summed over the processors), and each
    processor holding some of them spreads the particle's momentum over its
    own cells, so a decomposed run splits it as the serial one does (the
    forces are summed over the processors before the exchange,
    couplingParticles::sumOverProcessors).

    Points are located from the centre's cell (the previous point's cell,
    the centre's cell and its neighbours with the face-plane test, then the
    mesh search); for particles centred outside the
    mesh but overlapping it, by the mesh search. A sphere whose distance to
    every face plane of its centre's cell is at least its radius lies
    wholly in that cell: its volume and momentum go there without locating
    the points (the common case when cells are several diameters wide;
    packedBed: the void fraction step went from 106 to about 18 ms per
    exchange).

    Reference: CFDEMcoupling's dividedVoidFraction (Goniva et al. 2012,
    Particuology 10:582-591, doi:10.1016/j.partic.2012.05.002), with a
    lattice instead of its fixed point set.

Usage
    \verbatim
    voidFractionModel   divided;
    dividedCoeffs
    {
        pointsPerDiameter   4;
        minVoidFraction     0.05;
    }
    \endverbatim

    \table
        Property          | Description                 | Required | Default
        pointsPerDiameter | lattice points per diameter, 2..10 | no | 4
        minVoidFraction   | lower clip of n [-], in [0, 1) | no    | 0.05
    \endtable

SourceFiles
    divided.C

\*---------------------------------------------------------------------------*/

#ifndef bpmVoidFractionModelsDivided_H
#define bpmVoidFractionModelsDivided_H

#include "voidFractionModel.H"
#include "boundBox.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{
namespace voidFractionModels
{

/*---------------------------------------------------------------------------*\
                           Class divided Declaration
\*---------------------------------------------------------------------------*/

class divided
:
    public voidFractionModel
{
    // Private Data

        //- Lattice points per diameter
        const label pointsPerDiameter_;

        //- Lower clip of the void fraction [-]
        const scalar minVoidFraction_;

        //- Bounding box of this processor's mesh (polyMesh::bounds() is
        //  the whole mesh's in parallel): a point outside it is in no
        //  cell here, without a mesh search
        const boundBox bounds_;

        //- Offsets of the points from the centre, in radii
        List<vector> offsets_;


    // Private Member Functions

        //- The cell holding p: the cell of the particle's previous point
        //  (lastCelli, -1 for none), the centre's cell celli, its
        //  neighbours, then the mesh search; -1 outside
        label locate
        (
            const point& p,
            const label celli,
            const label lastCelli
        ) const;

        //- Whether the sphere (x, r) lies inside cell celli: every face
        //  plane at least r away (exact for convex cells with planar
        //  faces; then all of the particle's points are in the cell)
        bool sphereInCell
        (
            const point& x,
            const scalar r,
            const label celli
        ) const;


public:

    //- Runtime type information
    TypeName("divided");


    // Constructors

        divided(const dictionary& coeffs, const fvMesh& mesh);


    //- Destructor
    virtual ~divided() = default;


    // Member Functions

        //- Number of points per particle
        label nPoints() const { return offsets_.size(); }

        virtual void setVoidFraction
        (
            const couplingParticles& particles,
            volScalarField& n
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace voidFractionModels
} // End namespace bpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
