// Restart: the time value exactly as the run that wrote the start time had
// it. OpenFOAM's Time takes its value from the directory name (0.004), but
// the writing run had reached it by adding deltaT (0.00400000000000000036),
// and that last bit changes what follows: the injection table of 0/p, the
// DEM sub-cycle's target time. <start>/uniform/time keeps the value to 18
// digits (Time::writeTimeDict), which gives the double back exactly. A
// value that is not the directory's time (a hand-edited or renamed
// directory) is left alone.
if (runTime.startTime().value() > 0)
{
    const IOdictionary timeDict
    (
        IOobject
        (
            "time",
            runTime.timeName(),
            "uniform",
            runTime,
            IOobject::READ_IF_PRESENT,
            IOobject::NO_WRITE,
            false
        )
    );

    scalar storedTime = 0;
    if
    (
        timeDict.readIfPresent("value", storedTime)
     && Time::timeName(storedTime) == runTime.timeName()
    )
    {
        // uniform/time holds the user time
        runTime.setTime
        (
            runTime.userTimeToTime(storedTime),
            runTime.timeIndex()
        );
    }
}
