// Continuity error of the fluid volume: ddt(n) + div(n_f phi)
{
    const volScalarField contErr(fvc::ddt(n) + fvc::div(nPhi));

    const scalar sumLocalContErr = runTime.deltaTValue()
       *mag(contErr)().weightedAverage(mesh.V()).value();

    const scalar globalContErr = runTime.deltaTValue()
       *contErr.weightedAverage(mesh.V()).value();

    Info<< "time step continuity errors : sum local = " << sumLocalContErr
        << ", global = " << globalContErr << endl;
}
