// system/controlDict's time controls, checked before the Time object
// reads them: each impossible value stops with FatalIOError naming the
// file and the keyword (OpenFOAM's own reading either names neither, or
// goes on to a floating-point exception or a loop without end: a
// writeInterval of 1e300 overflowed its conversion to a step count, a
// deltaT of 0 never advanced). controlDictEntries: the parsed file, also
// for skipIncompleteTimes.H.
const dictionary controlDictEntries
(
    [&args]()
    {
        const fileName file
        (
            args.rootPath()/args.globalCaseName()/"system"/"controlDict"
        );
        IFstream is(file);
        return is.good() ? dictionary(is) : dictionary();
    }()
);

if (!controlDictEntries.empty())
{
    const dictionary& cd = controlDictEntries;

    const auto stop = [&cd](const word& key, const string& what)
    {
        const entry* e = cd.findEntry(key, keyType::LITERAL);
        if (e && e->isStream())
        {
            FatalIOErrorInFunction(e->stream())
                << "Entry '" << key << "' in " << cd.name() << ": "
                << what.c_str() << nl << exit(FatalIOError);
        }
        FatalIOErrorInFunction(cd)
            << "Entry '" << key << "' in " << cd.name() << ": "
            << what.c_str() << nl << exit(FatalIOError);
    };

    const auto number = [&](const word& key, const bool needed)
    {
        scalar value = 0;
        if (!cd.found(key, keyType::LITERAL))
        {
            if (needed)
            {
                stop(key, "missing");
            }
            return value;
        }
        const entry& e = *cd.findEntry(key, keyType::LITERAL);
        ITstream& is = e.stream();
        token t(is);
        if (!t.isNumber() || !is.eof() || !std::isfinite(t.number()))
        {
            stop(key, "expected one finite number, found "
                 + string(e.stream().toString()));
        }
        return scalar(t.number());
    };

    const wordList startFroms({"firstTime", "startTime", "latestTime"});
    const word startFrom = cd.getOrDefault<word>("startFrom", "startTime");
    if (!startFroms.found(startFrom))
    {
        stop("startFrom", "'" + startFrom + "'; expected one of firstTime,"
             " startTime, latestTime");
    }

    const scalar startTime = number("startTime", startFrom == "startTime");
    if (!(startTime >= 0 && startTime <= 1e30))
    {
        stop("startTime", Foam::name(startTime) + "; expected 0 <= startTime"
             " <= 1e30 [s]");
    }

    const word stopAt = cd.getOrDefault<word>("stopAt", "endTime");
    const scalar endTime = number("endTime", stopAt == "endTime");
    if (!(endTime >= 0 && endTime <= 1e30))
    {
        stop("endTime", Foam::name(endTime) + "; expected 0 <= endTime <= 1e30"
             " [s]");
    }

    const scalar deltaT = number("deltaT", true);
    if (!(deltaT > 0 && deltaT <= 1e30))
    {
        stop("deltaT", Foam::name(deltaT) + "; expected a time step > 0 [s]");
    }

    const word writeControl =
        cd.getOrDefault<word>("writeControl", "timeStep");
    const scalar writeInterval = number("writeInterval", true);
    const bool steps = writeControl == "timeStep";
    if
    (
        !(writeInterval > 0)
     || (steps && !(writeInterval <= labelMax && writeInterval >= 1))
     || !(writeInterval <= 1e30)
    )
    {
        stop
        (
            "writeInterval",
            Foam::name(writeInterval) + "; expected "
          + (steps ? "a number of time steps >= 1 (writeControl timeStep)"
                   : "an interval > 0")
        );
    }
}
