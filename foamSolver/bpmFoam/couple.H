// One exchange (SPEC 5): locate the particles in the cells, the void
// fraction n, the fluid forces on the particles (held constant by the DEM
// until the next exchange) and the fields of the fluid's drag source.
{
    const auto start = std::chrono::steady_clock::now();

    couplingParticles.update(demWorld.particles());

    voidFraction->setVoidFraction(couplingParticles, n);
    nf = fvc::interpolate(n);
    nPhi = nf*phi;

    particleForce.setSize(couplingParticles.size());
    particleBeta.setSize(couplingParticles.size());
    particleForce = Zero;
    particleBeta = Zero;

    forAll(forceModels, modeli)
    {
        forceModels[modeli].addForce
        (
            couplingParticles, particleForce, particleBeta
        );
    }

    exchange.update(couplingParticles, particleForce, particleBeta);

    couplingParticles.writeForces(particleForce, demWorld.particles());

    couplingSeconds += std::chrono::duration<double>
    (
        std::chrono::steady_clock::now() - start
    ).count();
}
