// Porosity-weighted momentum (Eq 10, DPMFoam's UcEqn): n u is transported,
// written in non-conservative form by subtracting U times the continuity
// residual; the drag reaction -Ksl (U - Us) is split into an implicit part
// (on the diagonal: stable at any Ksl dt/rho) and an explicit part. The
// pressure gradient n grad(p)/rho and the body force n g enter as face
// fluxes (as DPMFoam's phicForces), so that a hydrostatic state is kept
// exactly.

//
// With a permeability model of mobility scale S (rockPermeability.md, Time
// scales) the fluid runs on a time scaled by S: the simulated velocity is
// S times the physical one, the drag K and the viscosity carry 1/S. The
// fluid's inertia is negligible in the physical flow (Darcy in rock,
// Stokes in open cells at Re << 1); scaled, its convection would be S
// times the physical (the S-times-faster flow along a crack jets into the
// open cells at the bore with a dynamic pressure rho u^2/S of tens of MPa
// at S = 1e4: measured, the open cells' pressure ran away at breakdown),
// so it is left out, and the time derivative is kept with 1/S: a
// relaxation of the velocity between steps (without it a Jacobi sweep of
// the viscous operator in open cells keeps its odd-even mode: measured,
// the fluid's Courant number alternated by 1e3 from step to step). The
// steady state does not depend on it. Without a model (or S = 1) the
// same operations in the same order as the plain equation.
const scalar fluidTimeScale =
    permeability->active() ? permeability->mobilityScale() : 1;

tmp<fvVectorMatrix> tInertia
(
    fluidTimeScale == 1
  ? (
        fvm::ddt(n, U) + fvm::div(nPhi, U)
      - fvm::Sp(fvc::ddt(n) + fvc::div(nPhi), U)
    )
  : dimensionedScalar("rS", dimless, 1/fluidTimeScale)
   *(fvm::ddt(n, U) - fvm::Sp(fvc::ddt(n), U))
);

// The viscosity of the momentum balance, nu/S
const dimensionedScalar nuS
(
    nu.name(), nu.dimensions(), nu.value()/fluidTimeScale
);

tmp<fvVectorMatrix> tUEqn
(
    tInertia
  - fvm::laplacian(nf*nuS, U)
  - fvc::div(n*nuS*dev2(T(fvc::grad(U))))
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
