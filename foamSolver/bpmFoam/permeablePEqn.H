// Pressure with a permeability model's tensor resistance (permeableUEqn.H
// made rTU), included by pEqn.H: the pressure equation of pEqn.H (and of
// compressiblePEqn.H for c_f > 0) with the face coefficient
// Dp = n_f rTU_n/rho (rTU_n the harmonic mean of the two cells' normal
// components Sn & rTU & Sn: a two-point flux, below),
//     phi = phiHbyA - Dp |Sf| snGrad(p),
// HbyA = rTU & (H + K Us/rho), and U reconstructed from the face fluxes,
// U = HbyA + reconstruct(phi - flux(HbyA)).
//
// Mass balance: the skeleton's motion pumps fluid only in the share
// `pumping` of each cell (the permeability model's; 0 in intact rock, 1 in
// a pack). In intact rock the balance is that of the fluid's flux relative
// to the skeleton, n (u - u_s): the DEM pack's n and u_s change by
// grain-scale rearrangements (and by the servo walls' loading) that a
// tight matrix (t_diff >> dt) would turn into pressures of GPa, while the
// rock it stands for has a porosity of a few per cent
// (doc/models/rockPermeability.md, Mass balance). With c_f > 0,
//     c_f n ddt(p) + pumping r ddt(n)
//   + div(n_f r_f (phiHbyA - phiSkeleton)) - laplacian(n_f r_f Dp, p) = 0
// with r = rho/rho0 (1 where c_f = 0) and phiSkeleton the part of phiHbyA
// that moves with the skeleton (below): in intact rock the fluid moves
// relative to its skeleton by the Darcy flux alone.
{
    const volScalarField& pumping = permeability->pumping();

    const volTensorField& rTU = trTU();

    const surfaceVectorField Sn(mesh.Sf()/mesh.magSf());

    // The face's normal conductance rTU_n = Sn & rTU_f & Sn, the two cells'
    // normal components added in series (a weighted harmonic mean, the
    // two-point transmissibility of reservoir simulators): a face between
    // tight rock and an open cell is as tight as the rock half of it
    // (a linear mean would make it as open as the open half). A coupled
    // (processor) face takes the same mean with the neighbour processor's
    // cell, so that both sides hold one coefficient (the matrix stays
    // symmetric in parallel); other boundary faces take their cell's.
    surfaceScalarField rTUn
    (
        IOobject("rTUn", runTime.timeName(), mesh),
        mesh,
        dimensionedScalar(dimTime, Zero)
    );
    {
        const labelUList& own = mesh.owner();
        const labelUList& nei = mesh.neighbour();
        const surfaceScalarField& w = mesh.weights();
        forAll(rTUn, facei)
        {
            const vector& n = Sn[facei];
            const scalar rP = n & rTU[own[facei]] & n;
            const scalar rN = n & rTU[nei[facei]] & n;
            rTUn[facei] = 1/(w[facei]/rP + (1 - w[facei])/rN);
        }
        forAll(rTUn.boundaryField(), patchi)
        {
            fvsPatchScalarField& pr = rTUn.boundaryFieldRef()[patchi];
            const vectorField& pn = Sn.boundaryField()[patchi];
            const labelUList& fc = mesh.boundary()[patchi].faceCells();
            const fvPatchTensorField& rTUp = rTU.boundaryField()[patchi];
            if (rTUp.coupled())
            {
                const tensorField rTUnei(rTUp.patchNeighbourField());
                const scalarField& wp = w.boundaryField()[patchi];
                forAll(pr, i)
                {
                    const scalar rP = pn[i] & rTU[fc[i]] & pn[i];
                    const scalar rN = pn[i] & rTUnei[i] & pn[i];
                    pr[i] = 1/(wp[i]/rP + (1 - wp[i])/rN);
                }
            }
            else
            {
                forAll(pr, i)
                {
                    pr[i] = pn[i] & rTU[fc[i]] & pn[i];
                }
            }
        }
    }

    // A real fluid's density cell by cell, else the constant rho0
    const bool cellRho = fluid.variable();
    tmp<volScalarField> tRhoM
    (
        cellRho
      ? tmp<volScalarField>(rhoField)
      : tmp<volScalarField>::New
        (
            IOobject("rhoM", runTime.timeName(), mesh),
            mesh,
            rho
        )
    );
    const volScalarField& rhoM = tRhoM();

    // The face's coefficient of the pressure laplacian, n_f rTU_n/rho: a
    // two-point flux. The tensor laplacian's anisotropic part
    // ((D - (Sn & D & Sn) Sn Sn) & Sf) . grad(p) would be an explicit
    // source: along an open crack that is not aligned with the faces the
    // anisotropy is 1e5 and more, the explicit part unbounded, and it lifted
    // the pore pressure of the crack's cells to several times the bore's
    // within a few steps (doc/models/rockPermeability.md, Forces). The flux
    // across a face is driven by the pressure difference of its two cells
    // alone: bounded by the boundary pressures, and exact where the cracks
    // and the faces are aligned.
    const surfaceScalarField Dp
    (
        "Dp",
        nf*(cellRho ? rTUn/fvc::interpolate(rhoM) : rTUn/rho)
    );

    // HbyA = rTU & (H + K Us/rho), cell by cell in K's eigenbasis
    // (permeabilityModel::rTUdot: a skeleton moving at Us gives Us whatever
    // the crack's anisotropy). Not the field product rTU & tmp: OpenFOAM's
    // `tensorField & tmp<vectorField>` writes the result into the tmp's own
    // storage through __restrict__ pointers (ListLoopM.H), so the y and z
    // components read an x already overwritten; with a crack's rTU and
    // K Us/rho (1e13) that made 3e9 m/s of a skeleton's 0.01 m/s
    // (bpmReconstruct.H). Boundary values: the cell's, as the product gave
    volVectorField HbyA0
    (
        IOobject("HbyA0", runTime.timeName(), mesh),
        mesh,
        dimensionedVector(U.dimensions(), Zero),
        extrapolatedCalculatedFvPatchVectorField::typeName
    );
    {
        const volVectorField H(UEqn.H());
        const scalarField A(UEqn.A());
        forAll(HbyA0, celli)
        {
            HbyA0[celli] = permeability->rTUdot
            (
                celli, A[celli], rhoM[celli], H[celli]
            );
        }
        HbyA0.correctBoundaryConditions();
    }
    volVectorField HbyA(constrainHbyA(HbyA0, U, p));

    // Face flux of rTU n g
    const surfaceScalarField phiForcesT
    (
        "phiForcesT",
        nf*rTUn*(g & mesh.Sf())
    );

    surfaceScalarField phiHbyA("phiHbyA", fvc::flux(HbyA));

    if (!fluid.compressible() && p.needReference())
    {
        adjustPhi(phiHbyA, U, p);
    }

    phiHbyA += phiForcesT;

    // The explicit flux that moves with the skeleton: all of phiHbyA on a
    // face that touches rock (pumping < 1 on either side: the smaller
    // pumping of the two cells), none in a pack or open fluid. There the
    // fluid crosses a face only by the pressure-driven (Darcy) flux of the
    // laplacian; an explicit flux of an open neighbour would otherwise have
    // to pass the rock's matrix and raise pressures of MPa
    surfaceScalarField pumpingf("pumpingf", fvc::interpolate(pumping));
    {
        const labelUList& own = mesh.owner();
        const labelUList& nei = mesh.neighbour();
        forAll(pumpingf, facei)
        {
            pumpingf[facei] = min(pumping[own[facei]], pumping[nei[facei]]);
        }
        // A processor face: the same with the neighbour processor's cell
        forAll(pumpingf.boundaryField(), patchi)
        {
            const fvPatchScalarField& pp = pumping.boundaryField()[patchi];
            if (pp.coupled())
            {
                pumpingf.boundaryFieldRef()[patchi] =
                    min(pp.patchInternalField(), pp.patchNeighbourField());
            }
        }
    }
    const surfaceScalarField phiSkeleton
    (
        "phiSkeleton", (1 - pumpingf)*phiHbyA
    );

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
            // Storage: c_f n ddt(p) for the constant model; for a real
            // fluid the Newton-linearised n (rho(p) - rho^o)/(rho0 dt)
            // about the latest iterate p*, rho(p) ~ rho* + psi* (p - p*),
            // which conserves mass as the correctors converge
            const dimensionedScalar rDeltaT(1/runTime.deltaT());
            tmp<fvScalarMatrix> tStorage
            (
                cellRho
              ? (
                    fvm::Sp(n*psiField*rDeltaT/rho, p)
                  + n*(rhoField - psiField*p - rhoField.oldTime())
                   *rDeltaT/rho
                )
              : cf*n*fvm::ddt(p)
            );

            fvScalarMatrix pEqn
            (
                tStorage
              + pumping*(rhoField.oldTime()/rho)*fvc::ddt(n)
              + fvc::div(nRf*(phiHbyA - phiSkeleton))
              - fvm::laplacian(nRf*Dp, p)
            );

            pEqn.solve(mesh.solver(p.select(pimple.finalInnerIter())));

            if (pimple.finalNonOrthogonalIter())
            {
                phi = phiHbyA + pEqn.flux()/nRf;
                // Flow-rate controlled bores: the flux this p gave
                bpm::boreholeFlowRateFvPatchScalarField::solved
                (
                    p, nf*(phi - phiSkeleton)
                );

                p.relax();

                // The velocity of the face fluxes (not rTU & grad(p): an
                // open cell enclosed by rock has a huge rTU of its own,
                // and the cell gradient of the pressure across its tight
                // faces made its velocity grow by 1e6 m/s per step, an
                // explicit flux that lifted its pressure above the bore's)
                U = HbyA + cellReconstruct(phiForcesT + pEqn.flux()/nRf);
                U.correctBoundaryConditions();

                if (cellRho)
                {
                    fluid.correct(p, rhoField, psiField, muField);
                }

                const volScalarField contErr
                (
                    (
                        cellRho
                      ? n*(rhoField - rhoField.oldTime())*rDeltaT/rho
                      : cf*n*fvc::ddt(p)
                    )
                  + pumping*(rhoField.oldTime()/rho)*fvc::ddt(n)
                  + fvc::div(nRf*(phi - phiSkeleton))
                );

                #include "massContinuityErrs.H"
            }
        }

        nPhi = nf*phi;

        if (!cellRho)
        {
            rhoField = rho*(1 + cf*(p - pRef0));
        }
    }
    else
    {
        while (pimple.correctNonOrthogonal())
        {
            fvScalarMatrix pEqn
            (
                fvm::laplacian(nf*Dp, p)
             ==
                fvc::div(nf*(phiHbyA - phiSkeleton)) + pumping*fvc::ddt(n)
            );

            pEqn.setReference(pRefCell, pRefValue);

            pEqn.solve(mesh.solver(p.select(pimple.finalInnerIter())));

            if (pimple.finalNonOrthogonalIter())
            {
                phi = phiHbyA - pEqn.flux()/nf;
                // Flow-rate controlled bores: the flux this p gave
                bpm::boreholeFlowRateFvPatchScalarField::solved
                (
                    p, nf*(phi - phiSkeleton)
                );

                p.relax();

                U = HbyA + cellReconstruct(phiForcesT - pEqn.flux()/nf);
                U.correctBoundaryConditions();
            }
        }

        nPhi = nf*phi;

        // Continuity error of the balance solved (relative to the skeleton
        // in rock)
        const volScalarField contErr
        (
            pumping*fvc::ddt(n) + fvc::div(nf*(phi - phiSkeleton))
        );
        Info<< "time step continuity errors : sum local = "
            << runTime.deltaTValue()
              *mag(contErr)().weightedAverage(mesh.V()).value()
            << ", global = "
            << runTime.deltaTValue()
              *contErr.weightedAverage(mesh.V()).value()
            << endl;
    }
}
