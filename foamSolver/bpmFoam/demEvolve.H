// Sub-cycle the DEM over this time step: the walls enter the stage of the
// step, then as many DEM steps run as fit into deltaT (SPEC 5: "run the
// DEM for as many steps as fit in the fluid step").
{
    bpm::demStages& stages = demProperties.stages();

    if
    (
        stages.update
        (
            runTime.value(),
            1e-6*runTime.deltaTValue(),
            demWorld
        )
    )
    {
        Info<< "DEM: stage " << stages.name(stages.current())
            << " (to t = " << stages.endTime(stages.current()) << " s)"
            << endl;

        if (stages.bondRequested() && demWorld.decomposed())
        {
            // Bonding is serial: the whole world gathered, bonded and
            // decomposed again
            dem::World whole(bpm::gatherDem(demWorld));
            const label nBonds = label(whole.bondContacts());
            whole.initialise();
            demWorld = whole;
            bpm::decomposeDem(mesh, demWorld);

            Info<< "DEM: bonded " << nBonds << " contacts, "
                << scalar(2*nBonds)/max(demParticleCount(), 1)
                << " bonds per particle, DEM time step "
                << demWorld.timeStep() << " s" << endl;
        }
        else if (stages.bondRequested())
        {
            const label nBonds = label(demWorld.bondContacts());
            demWorld.initialise();

            Info<< "DEM: bonded " << nBonds << " contacts, "
                << scalar(2*demWorld.nBonds())
                  /max(label(demWorld.particles().size()), 1)
                << " bonds per particle, DEM time step "
                << demWorld.timeStep() << " s" << endl;
        }
    }

    const double dt = demWorld.timeStep();
    const double behind = runTime.value() - demWorld.time();
    if (!(behind/dt < 1e9))
    {
        FatalIOErrorInFunction(runTime.controlDict())
            << "Entry 'deltaT' " << runTime.deltaTValue() << " s: the DEM,"
            << " " << behind << " s behind the fluid time " << runTime.value()
            << " s, would run " << behind/dt << " steps of " << dt << " s in"
            << " one time step (more than 1e9). A fluid time step of a few"
            << " hundred DEM steps is usual" << nl << exit(FatalIOError);
    }
    const std::uint64_t nSteps =
        behind > 0 ? std::uint64_t(std::floor(behind/dt + 1e-6)) : 0;

    const auto start = std::chrono::steady_clock::now();
    demWorld.run(nSteps);
    // The decomposed DEM: every processor's breaks in every processor's log
    demWorld.shareBreaks();
    const double seconds = std::chrono::duration<double>
    (
        std::chrono::steady_clock::now() - start
    ).count();

    nDemStepsTotal += nSteps;
    demSeconds += seconds;

    countDemBreaks();

    // Remaining wall-clock time at the mean rate since the start
    const scalar elapsed = std::chrono::duration<double>
    (
        std::chrono::steady_clock::now() - loopClockStart
    ).count();
    const scalar done = runTime.value() - runTime.startTime().value();
    const scalar eta =
        done > 0 ? elapsed*(runTime.endTime().value() - runTime.value())/done
      : 0;

    Info<< "DEM: " << label(nSteps) << " steps of " << dt
        << " s, t = " << demWorld.time() << " s, "
        << label(seconds > 0 ? scalar(nSteps)/seconds : 0) << " steps/s, ETA "
        << std::round(eta) << " s" << nl
        << "DEM: bonds " << label(demWorld.nBondsTotal()) << ", broken "
        << nDemTension + nDemShear << " (tension " << nDemTension
        << ", shear " << nDemShear << ")";
    if (nDemPartial)
    {
        Info<< ", partial (a flat-joint element, the face still bonded) "
            << nDemPartial;
    }
    Info<< nl
        << "DEM: wall stress [Pa]";

    forAll(bpm::boxWallNames(), wi)
    {
        Info<< ' ' << bpm::boxWallNames()[wi] << ' '
            << demWorld.walls()[wi].stress;
    }
    Info<< nl << endl;
}
