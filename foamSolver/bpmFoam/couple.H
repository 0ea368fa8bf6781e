// One exchange (SPEC 5): locate the particles in the cells, the void
// fraction n, the fluid forces on the particles (held constant by the DEM
// until the next exchange) and the fields of the fluid's drag source.
// The bond breaks of the DEM sub-cycle just run are taken first, with the
// pressure the sub-cycle saw. Wall-clock time of each part is summed
// (coupling log line, doc/performance.md).
{
    using clock = std::chrono::steady_clock;
    const auto seconds = [](clock::time_point a, clock::time_point b)
    {
        return std::chrono::duration<double>(b - a).count();
    };

    demOutput.collectBreaks(demWorld);

    // The particles have moved since the last exchange (the DEM stepped,
    // or this is the first): else their cells, the void fraction and the
    // bonds are the last exchange's (decided alike on every processor)
    const bool demMoved = returnReduce
    (
        coupledParticles != label(demWorld.particles().size())
     || coupledDemSteps != demWorld.stepCount(),
        orOp<bool>()
    );
    coupledParticles = label(demWorld.particles().size());
    coupledDemSteps = demWorld.stepCount();

    const auto t0 = clock::now();

    if (demMoved)
    {
        couplingParticles.update(demWorld);
    }

    const auto t1 = clock::now();

    if (demMoved)
    {
        voidFraction->setVoidFraction(couplingParticles, n);
    }
    nf = fvc::interpolate(n);
    nPhi = nf*phi;

    // The cells' permeability from the bonds (intact and broken) and n
    if (permeability->active())
    {
        if (demMoved)
        {
            bondNetwork.update(demWorld);
        }
        permeability->update
        (
            couplingParticles, voidFraction->weights(), bondNetwork, n, U,
            rhoField, muField
        );
    }

    const auto t2 = clock::now();

    particleForce.setSize(couplingParticles.size());
    particleBeta.setSize(couplingParticles.size());
    particleForce = Zero;
    particleBeta = Zero;

    // With the bore wall's traction the forces take the gradient of the
    // pore pressure beyond the wall (pLoad), and the wall its traction
    const volScalarField& pLoad =
        boreTraction
      ? boreTraction->loadPressure
        (
            p,
            permeability->active() ? &permeability->pumping() : nullptr,
            couplingParticles
        )
      : p;

    forAll(forceModels, modeli)
    {
        forceModels[modeli].addForce
        (
            couplingParticles, particleForce, particleBeta
        );
    }

    if (boreTraction)
    {
        boreTraction->addForce(couplingParticles, p, particleForce);
    }

    // The permeability's drag: its reaction on the particles
    if (permeability->active())
    {
        // The quasi-static (Darcy) drag of rock cells, n (rho g - grad p)
        const volVectorField darcyDrag
        (
            "darcyDrag", n*(rhoField*g - fvc::grad(pLoad))
        );
        permeability->addForce
        (
            couplingParticles, voidFraction->weights(), n, U, darcyDrag,
            particleForce
        );
    }

    // In parallel every processor holding part of a particle spreads its
    // momentum over its own cells: the whole force and drag coefficient
    couplingParticles.sumOverProcessors(particleForce, particleBeta);

    exchange.update
    (
        couplingParticles, voidFraction->weights(), particleForce,
        particleBeta
    );

    // A non-finite fluid force (the fields, or a permeability or drag
    // computed from them, overflowed) stops the run here, before the DEM
    // takes it, naming the particle and its cell
    {
        // (the forces are the same on every processor: the first bad
        // particle, its cell on the processor that couples it)
        label bad = -1;
        forAll(particleForce, i)
        {
            const vector& f = particleForce[i];
            if
            (
                !std::isfinite(f.x()) || !std::isfinite(f.y())
             || !std::isfinite(f.z())
            )
            {
                bad = i;
                break;
            }
        }
        if (returnReduce(bad >= 0, orOp<bool>()))
        {
            label badCell = -1, badProc = -1;
            if (bad >= 0 && couplingParticles.cell()[bad] >= 0)
            {
                badCell = couplingParticles.cell()[bad];
                badProc = Pstream::myProcNo();
            }
            reduce(badProc, maxOp<label>());
            if (badProc != Pstream::myProcNo())
            {
                badCell = -1;
            }
            reduce(badCell, maxOp<label>());
            FatalErrorInFunction
                << "The fluid force on particle id "
                << (bad >= 0 ? label(demWorld.particles().id[bad]) : -1)
                << " is not finite at time " << runTime.timeName()
                << " (its cell " << badCell
                << (Pstream::parRun() ? ", processor " + Foam::name(badProc) : "")
                << "; p in ["
                << gMin(p.primitiveField()) << ", "
                << gMax(p.primitiveField()) << "] Pa, |U| up to "
                << gMax(mag(U.primitiveField())()) << " m/s)" << nl
                << "    The coupling diverged: a fluid time step too large,"
                << " or a sample that came apart. Nothing of this time is"
                << " written; the last time written (or started from), "
                << lastWriteTime << ", is intact"
                << exit(FatalError);
        }
    }

    couplingParticles.writeForces(particleForce, demWorld.couplingView());

    const auto t3 = clock::now();

    couplingLocationSeconds += seconds(t0, t1);
    couplingVoidFractionSeconds += seconds(t1, t2);
    couplingForceSeconds += seconds(t2, t3);
    couplingSeconds += seconds(t0, t3);
    ++nCouplings;
}
