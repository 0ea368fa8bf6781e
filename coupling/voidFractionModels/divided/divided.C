/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

\*---------------------------------------------------------------------------*/

#include "divided.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{
namespace voidFractionModels
{
    defineTypeNameAndDebug(divided, 0);
    addToRunTimeSelectionTable(voidFractionModel, divided, dictionary);
}
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::label Foam::bpm::voidFractionModels::divided::locate
(
    const point& p,
    const label celli,
    const label lastCelli
) const
{
    // Face planes: the cells of the centre's neighbourhood are tried in
    // turn, so a point gets the first that holds it (exactly one for
    // convex cells); the tet test of the mesh search only as the fallback
    constexpr auto mode = polyMesh::FACE_PLANES;

    if (lastCelli >= 0 && mesh_.pointInCell(p, lastCelli, mode))
    {
        return lastCelli;
    }

    if (celli != lastCelli && mesh_.pointInCell(p, celli, mode))
    {
        return celli;
    }

    for (const label nbr : mesh_.cellCells()[celli])
    {
        if (nbr != lastCelli && mesh_.pointInCell(p, nbr, mode))
        {
            return nbr;
        }
    }

    return bounds_.contains(p) ? mesh_.findCell(p) : -1;
}


bool Foam::bpm::voidFractionModels::divided::sphereInCell
(
    const point& x,
    const scalar r,
    const label celli
) const
{
    const vectorField& Sf = mesh_.faceAreas();
    const vectorField& Cf = mesh_.faceCentres();
    const labelList& own = mesh_.faceOwner();

    for (const label facei : mesh_.cells()[celli])
    {
        // Distance from x to the face's plane, positive inside the cell
        const scalar dist =
            ((Cf[facei] - x) & Sf[facei])/mag(Sf[facei]);
        if ((own[facei] == celli ? dist : -dist) < r)
        {
            return false;
        }
    }
    return true;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::bpm::voidFractionModels::divided::divided
(
    const dictionary& coeffs,
    const fvMesh& mesh
)
:
    voidFractionModel(coeffs, mesh),
    pointsPerDiameter_(coeffs.getOrDefault<label>("pointsPerDiameter", 4)),
    minVoidFraction_(readMinVoidFraction(coeffs)),
    bounds_(mesh.points(), false)
{
    if (pointsPerDiameter_ < 2 || pointsPerDiameter_ > 10)
    {
        FatalIOErrorInFunction(coeffs)
            << "Entry 'pointsPerDiameter' in " << coeffs.name() << " is "
            << pointsPerDiameter_ << "; expected 2 to 10" << nl
            << exit(FatalIOError);
    }

    // Centres of a k x k x k lattice over [-1, 1]^3 inside the unit sphere
    const label k = pointsPerDiameter_;
    DynamicList<vector> offsets(k*k*k);
    for (label i = 0; i < k; ++i)
    {
        for (label j = 0; j < k; ++j)
        {
            for (label l = 0; l < k; ++l)
            {
                const vector c
                (
                    -1 + scalar(2*i + 1)/k,
                    -1 + scalar(2*j + 1)/k,
                    -1 + scalar(2*l + 1)/k
                );
                if (magSqr(c) <= 1)
                {
                    offsets.append(c);
                }
            }
        }
    }
    offsets_.transfer(offsets);

    Info<< "    divided: " << offsets_.size() << " points per particle"
        << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::bpm::voidFractionModels::divided::setVoidFraction
(
    const couplingParticles& particles,
    volScalarField& n
)
{
    scalarField solid(mesh_.nCells(), Zero);

    const labelList& cell = particles.cell();
    const vectorField& x = particles.x();
    const scalarField& d = particles.d();
    const scalarField& V = particles.V();
    const scalar share = 1.0/offsets_.size();
    const label nParticles = cell.size();
    const bool parallel = Pstream::parRun();

    const boundBox& bounds = bounds_;

    // Each particle's cells and point counts in this processor's mesh
    // (rows: particle i owns start[i] to start[i+1]-1); whole: the sphere
    // in its centre's cell. The weights are made from them below, once the
    // counts of every processor are known
    DynamicList<label> rowStart(nParticles + 1);
    DynamicList<label> rowCell(nParticles);
    DynamicList<label> rowCount(nParticles);
    labelList nIn(nParticles, Zero);
    boolList whole(nParticles, false);
    rowStart.append(0);

    // Cells of one particle's points and their counts (at most M)
    DynamicList<label> pointCells(offsets_.size());
    DynamicList<label> pointCounts(offsets_.size());

    forAll(cell, i)
    {
        const scalar r = 0.5*d[i];

        // A particle centred outside the mesh gets no fluid force, but the
        // part of it inside the mesh counts (no bias at a cut boundary)
        if (cell[i] < 0 && !bounds.overlaps(x[i], r*r))
        {
            rowStart.append(rowCell.size());
            continue;
        }

        // The whole sphere in its centre's cell (the common case with
        // cells several diameters wide): every point is there
        if (cell[i] >= 0 && sphereInCell(x[i], r, cell[i]))
        {
            solid[cell[i]] += V[i];
            whole[i] = true;
            rowStart.append(rowCell.size());
            continue;
        }

        pointCells.clear();
        pointCounts.clear();
        label lastCelli = -1;

        for (const vector& c : offsets_)
        {
            const point p(x[i] + r*c);
            const label celli =
                cell[i] >= 0
              ? locate(p, cell[i], lastCelli)
              : (bounds.contains(p) ? mesh_.findCell(p) : -1);
            lastCelli = celli;

            if (celli >= 0)
            {
                solid[celli] += share*V[i];

                ++nIn[i];
                const label k = pointCells.find(celli);
                if (k < 0)
                {
                    pointCells.append(celli);
                    pointCounts.append(1);
                }
                else
                {
                    ++pointCounts[k];
                }
            }
        }
        rowCell.append(pointCells);
        rowCount.append(pointCounts);
        rowStart.append(rowCell.size());
    }

    // In parallel a particle that straddles a processor face has points in
    // the cells of several processors: its shares are of all its points in
    // the mesh, on every processor, and every processor holding some of
    // them spreads the particle's momentum over its own cells (the
    // particles' forces are summed over the processors before the
    // exchange: couplingParticles::sumOverProcessors; with the decomposed
    // DEM the sums are over the particle's copies, which every processor
    // its points reach holds). A particle coupled
    // by no processor (centre outside the whole mesh) has no entries, as in
    // serial
    labelList nInAll(nIn);
    labelList coupledAll(nParticles, Zero);
    if (parallel)
    {
        forAll(cell, i)
        {
            coupledAll[i] = (cell[i] >= 0);
        }
        particles.sumOverCopies(nInAll);
        particles.sumOverCopies(coupledAll);
    }

    weights_.clear();

    forAll(cell, i)
    {
        if (whole[i])
        {
            weights_.append(cell[i], 1);
        }
        else if (cell[i] >= 0 || (parallel && coupledAll[i] > 0))
        {
            // The momentum of a coupled particle goes to the cells of its
            // points inside the mesh, in the shares of its volume there
            // (normalised: all of the particle's force reaches the fluid)
            if (nInAll[i] == 0 && cell[i] >= 0)
            {
                // Every point outside: possible only for a particle
                // smaller than the lattice spacing at a boundary
                weights_.append(cell[i], 1);
            }
            for (label k = rowStart[i]; k < rowStart[i + 1]; ++k)
            {
                weights_.append(rowCell[k], scalar(rowCount[k])/nInAll[i]);
            }
        }
        weights_.endParticle();
    }

    setFromSolidVolume(solid, minVoidFraction_, n);
}


// ************************************************************************* //
