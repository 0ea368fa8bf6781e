// End-of-run summary of the DEM
Info<< "DEM: " << label(nDemStepsTotal) << " steps in " << demSeconds
    << " s (" << (demSeconds > 0 ? scalar(nDemStepsTotal)/demSeconds : 0)
    << " steps/s), " << demParticleCount()
    << " particles, bonds " << label(demWorld.nBondsTotal()) << ", broken "
    << nDemTension + nDemShear << nl << endl;
