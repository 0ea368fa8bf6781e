// Pressure (model A of Zhou et al. 2010, as CFDEMcoupling's cfdemSolverPiso,
// in DPMFoam's form): U = HbyA + rAU (n g - n grad(p)/rho), so the face flux
// is phi = phiHbyA + phiForces - Dp snGrad(p) |Sf| with Dp = n_f rAU_f/rho,
// and fluid continuity ddt(n) + div(n_f phi) = 0 gives the equation for p.
// rAU, rAUf and phiForces come from UEqn.H.
// A weakly compressible fluid (c_f > 0) solves the mass balance with its
// storage term instead: compressiblePEqn.H. With c_f = 0 (the default) the
// incompressible block below runs unchanged.
if (permeability->active())
{
    #include "permeablePEqn.H"
}
else if (fluid.compressible())
{
    #include "compressiblePEqn.H"
}
else
{
    surfaceScalarField Dp("Dp", nf*rAUf/rho);

    volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U, p));

    surfaceScalarField phiHbyA
    (
        "phiHbyA",
        fvc::flux(HbyA) + nf*rAUf*fvc::ddtCorr(U, phi)
    );

    if (p.needReference())
    {
        adjustPhi(phiHbyA, U, p);
    }

    phiHbyA += phiForces;

    // Update the pressure BCs to ensure flux consistency
    constrainPressure(p, U, phiHbyA, Dp);

    while (pimple.correctNonOrthogonal())
    {
        fvScalarMatrix pEqn
        (
            fvm::laplacian(nf*Dp, p)
         ==
            fvc::div(nf*phiHbyA) + fvc::ddt(n)
        );

        pEqn.setReference(pRefCell, pRefValue);

        pEqn.solve(mesh.solver(p.select(pimple.finalInnerIter())));

        if (pimple.finalNonOrthogonalIter())
        {
            phi = phiHbyA - pEqn.flux()/nf;
            // Flow-rate controlled bores: the flux this p gave
            bpm::boreholeFlowRateFvPatchScalarField::solved(p, nf*phi);

            p.relax();

            U = HbyA
              + rAU*cellReconstruct((phiForces - pEqn.flux()/nf)/rAUf);
            U.correctBoundaryConditions();
        }
    }

    nPhi = nf*phi;

    #include "fluidContinuityErrs.H"
}
