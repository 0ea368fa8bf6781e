// Restart: the fluid forces of the first exchange against the forces the
// state file holds (the writing run's last exchange, which its next DEM
// sub-cycle used). Equal bit for bit when the fields and the DEM state
// came back exactly; the log says how far apart they are.
{
    const auto& force = demWorld.particles().fluidForce;
    scalar worst = 0;
    scalar largest = 0;
    label nDiffer = 0;
    label worstParticle = -1;
    // (the decomposed DEM: each processor's own particles, then summed)
    if (stateFluidForce.size() == force.size())
    {
        for (std::size_t i = 0; i < demWorld.nOwned(); ++i)
        {
            const vector a(bpm::toFoam(force[i]));
            const vector b(bpm::toFoam(stateFluidForce[i]));
            largest = max(largest, mag(b));
            if (a != b)
            {
                ++nDiffer;
                if (mag(a - b) > worst)
                {
                    worst = mag(a - b);
                    worstParticle = label(demWorld.particles().id[i]);
                }
            }
        }
    }
    if (demWorld.decomposed())
    {
        const scalar worstHere = worst;
        reduce(nDiffer, sumOp<label>());
        reduce(largest, maxOp<scalar>());
        reduce(worst, maxOp<scalar>());
        if (worstHere != worst)
        {
            worstParticle = -1;
        }
        reduce(worstParticle, maxOp<label>());
    }
    Info<< "Restart: fluid forces of the first exchange against the state's:"
        << ' ' << nDiffer << " of " << demParticleCount()
        << " particles differ";
    if (nDiffer)
    {
        Info<< ", at most by " << worst << " N (particle id "
            << worstParticle << "; largest force " << largest << " N)";
    }
    Info<< nl << endl;
}
