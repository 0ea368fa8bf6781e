// The mass continuity error of a compressible pressure corrector: contErr
// (in scope, [1/s]: the discrete mass balance over rho0 that the corrector
// solved) times the time step, volume-weighted: sum local (of |contErr|)
// and global. Included by compressiblePEqn.H and permeablePEqn.H.
Info<< "time step mass continuity errors : sum local = "
    << runTime.deltaTValue()
      *mag(contErr)().weightedAverage(mesh.V()).value()
    << ", global = "
    << runTime.deltaTValue()
      *contErr.weightedAverage(mesh.V()).value()
    << endl;
