// The DEM's lagrangian output (bpm::demOutput): the particle cloud
// lagrangian/dem and the broken-bond cloud lagrangian/brokenBonds at each
// write time, and postProcessing/dem/<startTime>/breaks.dat. After
// createDem.H: a restart's earlier breaks come from the DEM state.

bpm::demOutput demOutput(mesh, demWorld);
