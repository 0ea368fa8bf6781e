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
    km_(readCoeff("permeability", true)),
    residualAperture_(readCoeff("residualAperture", false)),
    intactFraction_(readCoeff("intactFraction", true, 0.5, 1)),
    mobilityScale_(readCoeff("mobilityScale", true, 1)),
    fractureFlow_(coeffs_.getOrDefault<bool>("fractureFlow", true))
{
    k_.writeOpt() = IOobject::AUTO_WRITE;

    Info<< "    bondedRock: k_m " << km_ << " m^2, residual aperture "
        << residualAperture_ << " m, intact fraction " << intactFraction_
        << ", mobility scale " << mobilityScale_
        << (fractureFlow_ ? "" : ", no fracture flow") << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::bpm::permeabilityModels::bondedRock::update
(
    const couplingParticles& particles,
    const particleCellWeights& weights,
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
    const vectorField& v = particles.v();
    const scalarField& d = particles.d();
    const scalarField& V = particles.V();

    // Solid volume, volume-weighted diameter and velocity of each cell,
    // with the void fraction's shares
    scalarField Vs(nCells, Zero);
    scalarField Vd(nCells, Zero);
    vectorField Vv(nCells, Zero);
    for (label i = 0; i < weights.size(); ++i)
    {
        for (label k = weights.begin(i); k < weights.end(i); ++k)
        {
            const label c = weights.cell(k);
            const scalar wV = weights.weight(k)*V[i];
            Vs[c] += wV;
            Vd[c] += wV*d[i];
            Vv[c] += wV*v[i];
        }
    }

    // Bond ends per cell, intact and broken, spread like the particle
    scalarField intactEnds(nCells, Zero);
    scalarField brokenEnds(nCells, Zero);
    const label nWeighted = weights.size();
    for (const labelPair& b : bonds.intact())
    {
        for (const label i : {b.first(), b.second()})
        {
            // (-1: the decomposed DEM lists one end per entry)
            if (i < 0 || i >= nWeighted)
            {
                continue;
            }
            for (label k = weights.begin(i); k < weights.end(i); ++k)
            {
                intactEnds[weights.cell(k)] += weights.weight(k);
            }
        }
    }

    // Cubic-law conductivity of the broken bonds, half to each end,
    // spread like the end's particle
    symmTensorField kFrac(nCells, Zero);
    for (const bondNetwork::brokenBond& b : bonds.broken())
    {
        const label i = b.i, j = b.j;

        // The facet normal to the bond (not with fractureFlow off, or for
        // coincident particles): its aperture, area and plane
        const vector& delta = b.delta;
        const scalar dist = mag(delta);
        const bool conducts = fractureFlow_ && dist >= VSMALL;
        scalar w = 0, a = 0;
        symmTensor plane(Zero);
        if (conducts)
        {
            const scalar RA = b.RA, RB = b.RB;
            w = rp::aperture(dist, RA, RB, residualAperture_);
            a = rp::facetArea(RA, RB);
            plane = symmTensor::I - sqr(delta/dist);
        }

        for (const label end : {i, j})
        {
            if (end < 0 || end >= nWeighted)
            {
                continue;
            }
            for (label k = weights.begin(end); k < weights.end(end); ++k)
            {
                const label c = weights.cell(k);
                brokenEnds[c] += weights.weight(k);
                if (conducts)
                {
                    kFrac[c] += 0.5*weights.weight(k)
                       *rp::facetPermeability(a, w, Vc[c])*plane;
                }
            }
        }
    }

    symmTensorField& K = K_.primitiveFieldRef();
    symmTensorField& k = k_.primitiveFieldRef();
    vectorField& Us = Us_.primitiveFieldRef();
    scalarField& pumping = pumping_.primitiveFieldRef();

    for (label c = 0; c < nCells; ++c)
    {
        if (Vs[c] <= 0)
        {
            K[c] = Zero;
            k[c] = Zero;
            KAxes_[c] = tensor::I;
            KValues_[c] = Zero;
            Us[c] = Zero;
            pumping[c] = 1;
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
        // The pack's share of the matrix resistance: 1 only where the
        // matrix is a pack (s = 0), ~0 wherever the rock's resistance
        // counts at all
        pumping[c] = min
        (
            1, (1 - rp::rockShare(f, intactFraction_))*Kpack/max(Kmat, VSMALL)
        );

        if (Kmat <= VSMALL)
        {
            // No resistance of the matrix: nothing to invert
            K[c] = Zero;
            k[c] = Zero;
            KAxes_[c] = tensor::I;
            KValues_[c] = Zero;
            continue;
        }

        // k = k_mat I + k_frac shares k_frac's axes; K = n^2 mu k^-1/S by
        // the eigenvalues (k_frac's positive semi-definite ones clipped at
        // 0 against round-off): no cofactor inverse of a tensor whose
        // eigenvalues span 1e-22 to 1e-10 m^2
        const scalar kmat = nc*nc*muc/Kmat;
        const symmTensor& kf = kFrac[c];
        const double t[6] = {kf.xx(), kf.xy(), kf.xz(), kf.yy(), kf.yz(), kf.zz()};
        const auto eig = rp::symmEigen(t);
        k[c] = kmat*symmTensor::I + kf;
        K[c] = Zero;
        for (direction i = 0; i < 3; ++i)
        {
            const vector ai(eig.axis[i][0], eig.axis[i][1], eig.axis[i][2]);
            const scalar kappa =
                nc*nc*muc/(mobilityScale_*(kmat + max(eig.value[i], 0.0)));
            KAxes_[c].row(i, ai);
            KValues_[c].component(i) = kappa;
            K[c] += kappa*sqr(ai);
        }
    }

    K_.correctBoundaryConditions();
    k_.correctBoundaryConditions();
    Us_.correctBoundaryConditions();
    pumping_.correctBoundaryConditions();
}


// ************************************************************************* //
