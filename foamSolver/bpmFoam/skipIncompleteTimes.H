// startFrom latestTime after a kill: every write of bpmFoam ends with
// <time>/uniform/demControl (demWrite.H writes it last, atomically), so a
// time directory without it was cut short (fields or the DEM state
// partly written). Such directories later than the last complete write,
// on any processor, are moved aside to <time>.incomplete, with a warning,
// before the Time object picks the latest time: the run goes on from the
// last complete write and nothing written is deleted. Time 0 (the
// initial conditions) is never touched. startFrom startTime or firstTime
// leaves the directories as they are (a missing state stops the run,
// createDem.H).
if
(
    controlDictEntries.getOrDefault<word>("startFrom", "startTime")
 == "latestTime"
)
{
    const fileName caseDir(args.path());
    const instantList times(TimePaths::findTimes(caseDir));

    // The complete writes of every processor
    List<wordList> completeTimes(Pstream::nProcs());
    DynamicList<word> mine;
    for (const instant& t : times)
    {
        const fileName marker(caseDir/t.name()/"uniform"/"demControl");
        if (t.value() > 0 && isFile(marker))
        {
            mine.append(t.name());
        }
    }
    completeTimes[Pstream::myProcNo()] = mine;
    Pstream::gatherList(completeTimes);
    Pstream::scatterList(completeTimes);

    // The latest time complete on all of them (0 if none)
    scalar lastComplete = 0;
    for (const word& name : completeTimes[0])
    {
        bool everywhere = true;
        for (const wordList& other : completeTimes)
        {
            everywhere = everywhere && other.found(name);
        }
        scalar t = 0;
        if (everywhere && readScalar(name, t))
        {
            lastComplete = max(lastComplete, t);
        }
    }

    for (const instant& t : times)
    {
        if (t.value() > lastComplete && t.value() > 0)
        {
            const fileName dir(caseDir/t.name());
            const fileName aside(dir + ".incomplete");
            rmDir(aside);
            mv(dir, aside);
            WarningInFunction
                << "Time directory " << dir << " is incomplete (no "
                << "uniform/demControl, the last file of a write: the "
                << "run was stopped while writing it" << nl
                << "    or on another processor): moved to "
                << aside.name() << "; the run starts from the last "
                << "complete write, "
                << (lastComplete > 0 ? Time::timeName(lastComplete)
                                     : word("0"))
                << nl << endl;
        }
    }
}
