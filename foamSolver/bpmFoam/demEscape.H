// After a DEM sub-cycle: stop the run, before anything of this time is
// written, if a particle lies further than escapeMargin outside a wall's
// plane (dem::analysis::findEscape; createDem.H reads the margin). The
// last write stays as it was.
{
    const dem::analysis::Escape escape = dem::analysis::findEscape
    (
        demWorld.particles(),
        demWorld.walls(),
        demEscapeMargin
    );

    if (escape.particle >= 0)
    {
        const std::size_t i = std::size_t(escape.particle);
        const label w = escape.wall;
        const word wallName =
            label(demWorld.walls().size()) == bpm::boxWallNames().size()
          ? bpm::boxWallNames()[w] : word("wall" + Foam::name(w));

        FatalErrorInFunction
            << "Particle id " << label(demWorld.particles().id[i])
            << " at " << bpm::toFoam(demWorld.particles().x[i])
            << " is " << escape.outside << " m outside wall " << wallName
            << ", more than demProperties' escapeMargin " << demEscapeMargin
            << " m, at time " << runTime.timeName() << " (DEM t = "
            << demWorld.time() << " s): it has left the walls' box (an"
            << " unstable DEM or fluid time step, or a wall that does not"
            << " hold the sample). Nothing of this time is written; the"
            << " last time written (or started from), " << lastWriteTime
            << ", is intact"
            << exit(FatalError);
    }
}
