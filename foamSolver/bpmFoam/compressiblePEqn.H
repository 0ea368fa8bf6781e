// Pressure of a weakly compressible fluid, rho = rho0 (1 + c_f (p - p0))
// (SPEC 5; fluidProperties), included by pEqn.H when c_f > 0.
//
// Mass balance of the pore fluid, divided by rho0 (r = rho/rho0):
//     d(n r)/dt + div(n_f r_f phi) = 0,    n r = n (1 - c_f p0) + c_f n p
// with the face flux of the incompressible form,
//     phi = phiHbyA + phiForces - Dp snGrad(p) |Sf|,   Dp = n_f rAU_f/rho0,
// gives, as OpenFOAM's compressible pressure-based solvers do (psi = rho0
// c_f), a pressure equation with a storage term:
//     c_f ddt(n, p) + (1 - c_f p0) ddt(n) + div(n_f r_f phiHbyA)
//   - laplacian(n_f r_f Dp, p) = 0
// The storage term is exact (linear in p: the Euler ddt(n, p) is
// (n p - n^o p^o)/dt); r_f on the faces is taken from the latest p (lagged
// by one PISO corrector). Units: p [Pa], c_f [1/Pa], every term [1/s].
//
// The momentum equation (UEqn.H) keeps rho0: in the Darcy limit of a dense
// bed the density drops out of it (n grad p = -K U, K from mu), and in its
// inertia and in Ergun's inertial term the relative error is c_f (p - p0),
// small for a weakly compressible fluid. The storage term fixes the level
// of p: no reference cell, no flux adjustment in a closed domain.
{
    const dimensionedScalar& cf = fluid.compressibility();
    const dimensionedScalar& pRef0 = fluid.p0();

    surfaceScalarField Dp("Dp", nf*rAUf/rho);

    volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U, p));

    surfaceScalarField phiHbyA
    (
        "phiHbyA",
        fvc::flux(HbyA) + nf*rAUf*fvc::ddtCorr(U, phi)
      + phiForces
    );

    // Update the pressure BCs to ensure flux consistency
    constrainPressure(p, U, phiHbyA, Dp);

    // n_f r_f: fluid volume fraction times relative density on the faces
    const surfaceScalarField nRf("nRf", nf*fvc::interpolate(rhoField)/rho);

    while (pimple.correctNonOrthogonal())
    {
        fvScalarMatrix pEqn
        (
            cf*fvm::ddt(n, p)
          + (1 - cf*pRef0)*fvc::ddt(n)
          + fvc::div(nRf*phiHbyA)
          - fvm::laplacian(nRf*Dp, p)
        );

        pEqn.solve(mesh.solver(p.select(pimple.finalInnerIter())));

        if (pimple.finalNonOrthogonalIter())
        {
            // pEqn.flux() = -n_f r_f Dp snGrad(p) |Sf| (the mass flux's
            // pressure part over rho0)
            phi = phiHbyA + pEqn.flux()/nRf;
            // Flow-rate controlled bores: the flux this p gave
            bpm::boreholeFlowRateFvPatchScalarField::solved(p, nf*phi);

            p.relax();

            U = HbyA
              + rAU*cellReconstruct((phiForces + pEqn.flux()/nRf)/rAUf);
            U.correctBoundaryConditions();

            // Discrete mass balance of this corrector (the r_f it used)
            const volScalarField contErr
            (
                cf*fvc::ddt(n, p) + (1 - cf*pRef0)*fvc::ddt(n)
              + fvc::div(nRf*phi)
            );

            #include "massContinuityErrs.H"
        }
    }

    nPhi = nf*phi;

    rhoField = rho*(1 + cf*(p - pRef0));
}
