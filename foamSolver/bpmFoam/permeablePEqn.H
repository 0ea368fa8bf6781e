// Pressure with a permeability model's tensor resistance (permeableUEqn.H
// made rTU), included by pEqn.H: the pressure equation of pEqn.H (and of
// compressiblePEqn.H for c_f > 0) with the tensor Dp = n_f rTU_f/rho,
//     phi = phiHbyA - (Dp & Sf) . grad(p)  (laplacian with tensor gamma),
// HbyA = rTU & (H + K Us/rho), and U reconstructed as
// U = HbyA + rTU & (n g - n grad(p)/rho).
{
    const volTensorField& rTU = trTU();
    const surfaceTensorField rTUf("rTUf", fvc::interpolate(rTU));

    const surfaceTensorField Dp("Dp", nf*rTUf/rho);

    volVectorField HbyA
    (
        constrainHbyA
        (
            rTU & (UEqn.H() + (permeability->K() & permeability->Us())/rho),
            U,
            p
        )
    );

    // Face flux of rTU n g
    const surfaceScalarField phiForcesT
    (
        "phiForcesT",
        (nf*(rTUf & g)) & mesh.Sf()
    );

    surfaceScalarField phiHbyA("phiHbyA", fvc::flux(HbyA));

    if (!fluid.compressible() && p.needReference())
    {
        adjustPhi(phiHbyA, U, p);
    }

    phiHbyA += phiForcesT;

    if (fluid.compressible())
    {
        const dimensionedScalar& cf = fluid.compressibility();
        const dimensionedScalar& pRef0 = fluid.p0();

        // n_f r_f: fluid volume fraction times relative density on faces
        const surfaceScalarField nRf
        (
            "nRf", nf*fvc::interpolate(rhoField)/rho
        );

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
                phi = phiHbyA + pEqn.flux()/nRf;

                p.relax();

                U = HbyA + (rTU & (n*g - n*fvc::grad(p)/rho));
                U.correctBoundaryConditions();

                const volScalarField contErr
                (
                    cf*fvc::ddt(n, p) + (1 - cf*pRef0)*fvc::ddt(n)
                  + fvc::div(nRf*phi)
                );

                Info<< "time step mass continuity errors : sum local = "
                    << runTime.deltaTValue()
                      *mag(contErr)().weightedAverage(mesh.V()).value()
                    << ", global = "
                    << runTime.deltaTValue()
                      *contErr.weightedAverage(mesh.V()).value()
                    << endl;
            }
        }

        nPhi = nf*phi;

        rhoField = rho*(1 + cf*(p - pRef0));
    }
    else
    {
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

                p.relax();

                U = HbyA + (rTU & (n*g - n*fvc::grad(p)/rho));
                U.correctBoundaryConditions();
            }
        }

        nPhi = nf*phi;

        #include "fluidContinuityErrs.H"
    }
}
