// Progress, every progressInterval time steps and at every write: the
// simulated time, the DEM steps, the breaks so far, the bore pressure
// (with an injection record) and the remaining wall-clock time to endTime
// at the mean rate since the time loop began
if (runTime.writeTime() || runTime.timeIndex() % progressInterval == 0)
{
    const scalar elapsed = std::chrono::duration<double>
    (
        std::chrono::steady_clock::now() - loopClockStart
    ).count();
    const scalar t0 = runTime.startTime().value();
    const scalar t1 = runTime.endTime().value();
    const scalar t = runTime.value();
    const scalar eta = t > t0 ? elapsed*(t1 - t)/(t - t0) : 0;

    const label percent = label(100*t/max(t1, VSMALL) + 0.5);

    Info<< "Progress: t = " << runTime.timeName() << " s of " << t1 << " ("
        << percent << " %), DEM steps "
        << uint64_t(demWorld.stepCount())
        << ", breaks " << nDemTension + nDemShear;
    if (progressPressure > -GREAT)
    {
        Info<< ", bore pressure " << progressPressure << " Pa";
    }
    Info<< ", " << label(elapsed + 0.5) << " s elapsed, ETA "
        << std::round(eta) << " s" << nl << endl;
}
