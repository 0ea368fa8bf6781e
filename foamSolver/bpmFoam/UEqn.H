// Porosity-weighted momentum (Eq 10, DPMFoam's UcEqn): n u is transported,
// written in non-conservative form by subtracting U times the continuity
// residual; the drag reaction -Ksl (U - Us) is split into an implicit part
// (on the diagonal: stable at any Ksl dt/rho) and an explicit part. The
// pressure gradient n grad(p)/rho and the body force n g enter as face
// fluxes (as DPMFoam's phicForces), so that a hydrostatic state is kept
// exactly.

//
// With a permeability model of mobility scale S (rockPermeability.md, Time
// scales) the drag K carries a factor 1/S; in the cells with solid the
// fluid's inertia carries 1/S as well, so that its relaxation time against
// the drag, rho/K, keeps its physical ratio to the fluid step (without it,
// flow along a crack would be limited by inertia instead of by the cubic
// law). Cells without solid (the bore side, the margin) keep their
// inertia. Without a model the inertia is not scaled: the same
// operations in the same order as the plain equation.
tmp<fvVectorMatrix> tInertia
(
    fvm::ddt(n, U) + fvm::div(nPhi, U)
  - fvm::Sp(fvc::ddt(n) + fvc::div(nPhi), U)
);

if (permeability->active())
{
    // 1/S where the cell has solid (a resistance), 1 elsewhere
    const scalar S = permeability->mobilityScale();
    volScalarField::Internal inertia
    (
        IOobject("inertia", runTime.timeName(), mesh),
        mesh,
        dimensionedScalar(dimless, Zero)
    );
    const volSymmTensorField& Kp = permeability->K();
    forAll(inertia, celli)
    {
        inertia[celli] = magSqr(Kp[celli]) > 0 ? 1/S : 1;
    }
    tInertia.ref() *= inertia;
}

tmp<fvVectorMatrix> tUEqn
(
    tInertia
  - fvm::laplacian(nf*nu, U)
  - fvc::div(n*nu*dev2(T(fvc::grad(U))))
 ==
  - fvm::Sp(exchange.Ksl()/rho, U)
  + exchange.Ksl()*exchange.Us()/rho
);

fvVectorMatrix& UEqn = tUEqn.ref();

UEqn.relax();

volScalarField rAU(1.0/UEqn.A());
surfaceScalarField rAUf("rAUf", fvc::interpolate(rAU));

// Face flux of rAU n g
surfaceScalarField phiForces("phiForces", nf*rAUf*(g & mesh.Sf()));

// A permeability model's tensor resistance: 1/A as a tensor
// (permeableUEqn.H); without one, the scalar-drag equations below
tmp<volTensorField> trTU;

if (permeability->active())
{
    #include "permeableUEqn.H"
}
else if (pimple.momentumPredictor())
{
    solve
    (
        UEqn
     ==
        cellReconstruct
        (
            phiForces/rAUf - nf*fvc::snGrad(p)*mesh.magSf()/rho
        )
    );
}
