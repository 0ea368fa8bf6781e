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
    const label celli
) const
{
    if (mesh_.pointInCell(p, celli))
    {
        return celli;
    }

    for (const label nbr : mesh_.cellCells()[celli])
    {
        if (mesh_.pointInCell(p, nbr))
        {
            return nbr;
        }
    }

    return mesh_.bounds().contains(p) ? mesh_.findCell(p) : -1;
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
    minVoidFraction_(readMinVoidFraction(coeffs))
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

    WarningInFunction
        << "voidFractionModel divided: n is divided among the cells a"
        << " particle overlaps, but the drag source (Ksl, Us) and the force"
        << " field Fp are still assigned to the cell of the particle's"
        << " centre; the exchange is equal and opposite in total only."
        << " Use centre for validated runs." << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::bpm::voidFractionModels::divided::setVoidFraction
(
    const couplingParticles& particles,
    volScalarField& n
) const
{
    scalarField solid(mesh_.nCells(), Zero);

    const labelList& cell = particles.cell();
    const vectorField& x = particles.x();
    const scalarField& d = particles.d();
    const scalarField& V = particles.V();
    const scalar share = 1.0/offsets_.size();

    const boundBox& bounds = mesh_.bounds();

    forAll(cell, i)
    {
        const scalar r = 0.5*d[i];

        // A particle centred outside the mesh gets no fluid force, but the
        // part of it inside the mesh counts (no bias at a cut boundary)
        if (cell[i] < 0 && !bounds.overlaps(x[i], r*r))
        {
            continue;
        }

        for (const vector& c : offsets_)
        {
            const point p(x[i] + r*c);
            const label celli =
                cell[i] >= 0
              ? locate(p, cell[i])
              : (bounds.contains(p) ? mesh_.findCell(p) : -1);

            if (celli >= 0)
            {
                solid[celli] += share*V[i];
            }
        }
    }

    setFromSolidVolume(solid, minVoidFraction_, n);
}


// ************************************************************************* //
