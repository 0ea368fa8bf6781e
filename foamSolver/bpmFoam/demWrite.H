// A row of the walls table at each write time
if (runTime.writeTime())
{
    demWallsTable.write
    (
        demWorld.walls(),
        demProperties.stages().current() + 1,
        label(demWorld.nBonds()),
        nDemTension + nDemShear,
        nDemTension,
        nDemShear
    );
}
