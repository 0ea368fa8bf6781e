/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

\*---------------------------------------------------------------------------*/

#include "bondedRock.H"
#include "addToRunTimeSelectionTable.H"

#include "ErgunWenYu.hpp"
#include "rockPermeability.hpp"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{
namespace permeabilityModels
{
    defineTypeNameAndDebug(bondedRock, 0);
    addToRunTimeSelectionTable(permeabilityModel, bondedRock, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::bpm::permeabilityModels::bondedRock::bondedRock
(
    const dictionary& coeffs,
    const fvMesh& mesh
)
:
    permeabilityModel(coeffs, mesh),
    km_(readNonNegative("permeability", true)),
    residualAperture_(readNonNegative("residualAperture", false)),
    intactFraction_
    (
        [this]()
        {
            const scalar half = 0.5;
            const scalar fc = readNonNegative("intactFraction", true, &half);
            if (fc > 1)
            {
                FatalIOErrorInFunction(coeffs_)
                    << "Entry 'intactFraction' in " << coeffs_.name()
                    << " is " << fc << "; expected a value in (0, 1]" << nl
                    << exit(FatalIOError);
            }
            return fc;
        }()
    ),
    mobilityScale_
    (
        [this]()
        {
            const scalar one = 1;
            return readNonNegative("mobilityScale", true, &one);
        }()
    )
{
    k_.writeOpt() = IOobject::AUTO_WRITE;

    Info<< "    bondedRock: k_m " << km_ << " m^2, residual aperture "
        << residualAperture_ << " m, intact fraction " << intactFraction_
        << ", mobility scale " << mobilityScale_ << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::bpm::permeabilityModels::bondedRock::update
(
    const couplingParticles& particles,
    const bondNetwork& bonds,
    const volScalarField& n,
    const volVectorField& U,
    const volScalarField& rho,
    const volScalarField& mu
)
{
    namespace rp = ::bpm::correlations::rockPermeability;

    const label nCells = mesh_.nCells();
    const scalarField& Vc = mesh_.V();
    const labelList& cell = particles.cell();
    const vectorField& x = particles.x();
    const vectorField& v = particles.v();
    const scalarField& d = particles.d();
    const scalarField& V = particles.V();

    // Solid volume, volume-weighted diameter and velocity of each cell
    scalarField Vs(nCells, Zero);
    scalarField Vd(nCells, Zero);
    vectorField Vv(nCells, Zero);
    forAll(cell, i)
    {
        const label c = cell[i];
        if (c >= 0)
        {
            Vs[c] += V[i];
            Vd[c] += V[i]*d[i];
            Vv[c] += V[i]*v[i];
        }
    }

    // Bond ends per cell, intact and broken
    scalarField intactEnds(nCells, Zero);
    scalarField brokenEnds(nCells, Zero);
    for (const labelPair& b : bonds.intact())
    {
        for (const label i : {b.first(), b.second()})
        {
            if (cell[i] >= 0)
            {
                intactEnds[cell[i]] += 1;
            }
        }
    }

    // Cubic-law conductivity of the broken bonds, half to each end's cell
    symmTensorField kFrac(nCells, Zero);
    for (const labelPair& b : bonds.broken())
    {
        const label i = b.first(), j = b.second();
        const vector delta = x[j] - x[i];
        const scalar dist = mag(delta);
        if (dist < VSMALL)
        {
            continue;
        }
        const vector e = delta/dist;
        const scalar RA = 0.5*d[i], RB = 0.5*d[j];
        const scalar w = rp::aperture(dist, RA, RB, residualAperture_);
        const scalar a = rp::facetArea(RA, RB);
        const symmTensor plane = symmTensor::I - sqr(e);
        for (const label end : {i, j})
        {
            const label c = cell[end];
            if (c >= 0)
            {
                brokenEnds[c] += 1;
                kFrac[c] += 0.5*rp::facetPermeability(a, w, Vc[c])*plane;
            }
        }
    }

    symmTensorField& K = K_.primitiveFieldRef();
    symmTensorField& k = k_.primitiveFieldRef();
    vectorField& Us = Us_.primitiveFieldRef();

    for (label c = 0; c < nCells; ++c)
    {
        if (Vs[c] <= 0)
        {
            K[c] = Zero;
            k[c] = Zero;
            Us[c] = Zero;
            continue;
        }

        Us[c] = Vv[c]/Vs[c];

        const scalar nc = n[c];
        const scalar muc = mu[c];
        const scalar ends = intactEnds[c] + brokenEnds[c];
        const scalar f = ends > 0 ? intactEnds[c]/ends : 0;

        const ::bpm::correlations::DragInput in
        {
            nc, mag(U[c] - Us[c]), Vd[c]/Vs[c], muc, rho[c]
        };
        const scalar Kpack = ::bpm::correlations::ergunWenYu::K(in);
        const scalar Krock = rp::resistance(nc, muc, km_);
        const scalar Kmat =
            rp::matrixResistance(f, intactFraction_, Krock, Kpack);

        if (Kmat <= VSMALL)
        {
            // No resistance of the matrix: nothing to invert
            K[c] = Zero;
            k[c] = Zero;
            continue;
        }

        k[c] = nc*nc*muc/Kmat*symmTensor::I + kFrac[c];
        K[c] = nc*nc*muc/mobilityScale_*inv(k[c]);
    }

    K_.correctBoundaryConditions();
    k_.correctBoundaryConditions();
    Us_.correctBoundaryConditions();
}


// ************************************************************************* //
