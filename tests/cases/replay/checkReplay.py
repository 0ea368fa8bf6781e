"""checkReplay.py (pvbatch): what ParaView's own readers read from the
replay case's output, against the DEM states (h5py). Run by ./check as
    xvfb-run -a pvbatch checkReplay.py
in this folder, after ./Allrun. Prints one line per assertion and
"check: PASS" or "check: FAIL" (exit 1).
"""
import glob
import json
import os

import h5py
import numpy as np
from paraview import simple as ps
from paraview import servermanager as sm
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import (vtkCompositeDataSet,
                                           vtkStaticCellLocator)
from vtkmodules.vtkIOImage import vtkPNGReader

import bpmCheck

check = bpmCheck.Check(width=64)
expect = check.expect


def blocks(data, path=""):
    """{'/a/b': leaf dataset} of a (multi)block data set"""
    out = {}
    if data is None:
        return out
    if data.IsA("vtkMultiBlockDataSet"):
        for i in range(data.GetNumberOfBlocks()):
            name = data.GetMetaData(i).Get(vtkCompositeDataSet.NAME())
            out.update(blocks(data.GetBlock(i), path + "/" + str(name)))
    else:
        out[path] = data
    return out


def pointArrays(ds):
    pd = ds.GetPointData()
    return {pd.GetArrayName(i): vtk_to_numpy(pd.GetArray(i))
            for i in range(pd.GetNumberOfArrays())}


def inMesh(mesh, points):
    """How many points lie in a cell of the mesh (a cell locator's)"""
    loc = vtkStaticCellLocator()
    loc.SetDataSet(mesh)
    loc.BuildLocator()
    return sum(loc.FindCell([float(c) for c in p]) >= 0 for p in points)


def foamLagrangian(case, decomposed):
    """ParaView's OpenFOAM reader at the last time: {cloud: (n, arrays)}
    and the internal mesh"""
    fname = os.path.join(case, "check.foam")
    open(fname, "w").close()
    r = ps.OpenFOAMReader(FileName=fname)
    r.CaseType = "Decomposed Case" if decomposed else "Reconstructed Case"
    r.UpdatePipelineInformation()
    regions = [m for m in r.GetProperty("MeshRegions").Available
               if m.startswith("lagrangian/")]
    r.MeshRegions = regions + ["internalMesh"]
    r.LagrangianArrays = r.GetProperty("LagrangianArrays").Available
    t = max(r.TimestepValues)
    r.UpdatePipeline(t)
    out = {}
    mesh = None
    for path, ds in blocks(sm.Fetch(r)).items():
        for cloud in ("dem", "brokenBonds"):
            if path.endswith("/" + cloud):
                out[cloud] = (ds.GetNumberOfPoints(), pointArrays(ds))
        if path.endswith("internalMesh"):
            mesh = ds
    ps.Delete(r)
    os.remove(fname)
    return t, out, mesh


def series(file):
    """ParaView's reading of a .vtp.series: [(time, n, arrays, points)]"""
    with open(file) as f:
        times = [float(e["time"]) for e in json.load(f)["files"]]
    r = ps.OpenDataFile(file)
    r.UpdatePipelineInformation()
    frames = []
    for t in r.TimestepValues:
        r.UpdatePipeline(t)
        ds = sm.Fetch(r)
        pts = vtk_to_numpy(ds.GetPoints().GetData()) \
            if ds.GetNumberOfPoints() else np.zeros((0, 3))
        frames.append((t, ds.GetNumberOfPoints(), pointArrays(ds), pts))
    ps.Delete(r)
    return times, frames


def lastState(root):
    states = [d for d in glob.glob(root + "/*/uniform/demControl")]
    times = sorted(os.path.dirname(os.path.dirname(d)) for d in states)
    return max(times, key=lambda d: float(os.path.basename(d)))


breakArrays = {"time", "mode", "pressure", "borePressure", "induced",
               "event", "normal", "idA", "idB", "element", "last"}
cloudArrays = {"dem": {"d", "U", "F", "nBonds", "origId"},
               "brokenBonds": {"time", "mode", "pressure", "event"}}

for case, decomposed, fmt in (("serial", False, "binary"),
                              ("decomposed", True, "ascii")):
    root = case + "/processor0" if decomposed else case
    last = lastState(root)
    h = h5py.File(last + "/uniform/dem.h5", "r")
    nP = h["particles/x"].shape[0]
    bt = h["breaks/time"][:]
    bc = h["breaks/centre"][:]
    nB = len(bt)
    print("  %s (%s VTK): %d particles, %d breaks at %s" %
          (case, fmt, nP, nB, os.path.basename(last)))

    # ---- ParaView's OpenFOAM reader on the case ----------------------------
    t, lag, mesh = foamLagrangian(case, decomposed)
    # The clouds hold the particles and bond centres in the mesh (counted
    # with ParaView's cell locator): every bond centre here, and every
    # particle but one in a hundred at most: a particle of the cracked
    # wall may be thrown into the bore, which the mesh does not hold (the
    # serial run does so with one of 269 since the break log's order
    # changed its round-off)
    nPin = inMesh(mesh, h["particles/x"][:])
    nBin = inMesh(mesh, bc)
    expect(nBin == nB and nP - nPin <= max(1, nP//100),
           "%s: every bond centre and all but %d of %d particles are in the"
           " mesh" % (case, nP - nPin, nP))
    expect(abs(t - float(os.path.basename(last))) < 1e-12,
           "%s: the reader's last time is the last write (%g)" % (case, t))
    expect(set(lag) == {"dem", "brokenBonds"},
           "%s: regions lagrangian/dem and brokenBonds (%s)"
           % (case, " ".join(sorted(lag))))
    for cloud, n, nIn in (("dem", nP, nPin), ("brokenBonds", nB, nBin)):
        got = lag.get(cloud, (-1, {}))
        expect(got[0] == nIn, "%s: lagrangian/%s holds %d points (dem.h5 %d,"
               " %d in the mesh)" % (case, cloud, got[0], n, nIn))
        missing = cloudArrays[cloud] - set(got[1])
        expect(not missing, "%s: lagrangian/%s arrays %s%s" % (
            case, cloud, ",".join(sorted(cloudArrays[cloud])),
            (" (missing " + ",".join(missing) + ")") if missing else ""))

    # ---- the replay's broken bonds -----------------------------------------
    times, frames = series(case + "/postProcessing/bpmReplay/"
                           "brokenBonds.vtp.series")
    expect(len(frames) == 9 and np.allclose([f[0] for f in frames], times,
                                            rtol=0, atol=1e-15),
           "%s: 9 frames read at the series' times (%d)"
           % (case, len(frames)))
    counts = [f[1] for f in frames]
    if case == "serial":
        serialCounts = counts
    want = [int(np.sum(bt <= tk)) for tk in times]
    expect(counts == want, "%s: frame k holds the breaks up to t_k (%s)"
           % (case, " ".join(map(str, counts))))
    expect(times[0] == 0 and counts[-1] == nB and nB >= 10,
           "%s: from t = 0 (0 breaks) to all %d breaks" % (case, nB))
    tl, nl, arr, pts = frames[-1]
    missing = breakArrays - set(arr)
    expect(not missing, "%s: arrays %s%s" % (
        case, ",".join(sorted(breakArrays)),
        (" (missing " + ",".join(missing) + ")") if missing else ""))
    if not missing and nl == nB:
        ev = arr["event"].astype(int)
        expect(np.array_equal(arr["time"], bt[ev])
               and np.array_equal(pts, bc[ev]),
               "%s: times and centres are dem.h5's exactly" % case)
        expect(np.array_equal(arr["borePressure"], h["breaks/pressure"][:][ev])
               and np.array_equal(arr["mode"], h["breaks/mode"][:][ev])
               and np.array_equal(arr["induced"],
                                  (h["breaks/pressure"][:][ev] > 0))
               and np.array_equal(arr["element"], h["breaks/element"][:][ev])
               and np.array_equal(arr["last"], h["breaks/last"][:][ev]),
               "%s: bore pressure, mode, induced flag, element, last are"
               " dem.h5's" % case)
        cl = lag["brokenBonds"][1]
        byEvent = dict(zip(cl["event"].astype(int), cl["pressure"]))
        pCloud = np.array([byEvent.get(e, 0.0) for e in ev])
        # ParaView 5.11's OpenFOAM reader gives float32 arrays: 6e-8
        # relative, so to 1e-6
        expect(np.allclose(arr["pressure"], pCloud, rtol=1e-6, atol=0)
               and np.count_nonzero(pCloud) > 0,
               "%s: cell pressures are lagrangian/brokenBonds' (%d > 0)"
               % (case, np.count_nonzero(pCloud)))

    # ---- the replay's particles ---------------------------------------------
    ptimes, pframes = series(case + "/postProcessing/bpmReplay/"
                             "particles.vtp.series")
    writes = {float(os.path.basename(os.path.dirname(os.path.dirname(f)))): f
              for f in glob.glob(root + "/*/uniform/dem.h5")}
    ok = len(pframes) == 5
    worst = 0.0
    ref = h5py.File(case + "/constant/sample.h5", "r")
    x0 = dict(zip(ref["particles/id"][:], ref["particles/x"][:]))
    for tk, n, a, pts in pframes:
        s = h5py.File(writes[min(writes, key=lambda w: abs(w - tk))], "r")
        alive = int(np.sum(s["bonds/alive"][:]))
        order = np.argsort(a["id"])
        sid = np.argsort(s["particles/id"][:])
        ok &= n == s["particles/x"].shape[0]
        ok &= np.array_equal(pts[order], s["particles/x"][:][sid])
        ok &= int(np.sum(a["nBonds"])) == 2*alive
        d = s["particles/x"][:] - np.array([x0[i] for i in
                                            s["particles/id"][:]])
        worst = max(worst, float(np.abs(a["displacement"][order]
                                        - d[sid]).max()))
    expect(ok and worst < 1e-15,
           "%s: 5 particle frames: positions, nBonds, displacement"
           " (|error| %.1e m)" % (case, worst))

# ---- decomposed against serial ---------------------------------------------
# The same case on 2 processors, the DEM decomposed (each processor the
# particles of its half and ghosts), couples as the serial run. Not bit for
# bit: the decomposed DEM sums a particle's forces in another order, and
# the sample's local damping (0.7) turns that round-off into differences
# wherever a velocity component passes through zero (sgn v). Measured at
# the first write (8e-05 s, 178 DEM steps, before any break): positions
# 5.6e-9 m apart (6e-6 of rMin), fluid forces 1.6e-3 relative; the DEM
# alone (couplingProperties fluid off) differs by as much (2.2e-9 m at
# 4e-05 s), and the replicated DEM (demDecomposition replicated) is bit
# for bit. Bounds: positions 1e-7 m (1e-4 of rMin), forces 2e-2 relative;
# a coupling fault is far beyond (a particle's force from one processor
# only, or counted twice: up to 100 %). Then breaks amplify the differences,
# so the end is compared by its break count, within a tenth of the
# serial count rounded up (measured 34 against 36, and 34 against 37
# since the break log's order changed the serial run's round-off)
def state(root, t):
    f = h5py.File("%s/%s/uniform/dem.h5" % (root, t), "r")
    o = np.argsort(f["particles/id"][:])
    return f, f["particles/x"][:][o], f["particles/fluidForce"][:][o]


_, xs, Fs = state("serial", "8e-05")
_, xp, Fp = state("decomposed/processor0", "8e-05")
rel = float(np.abs(Fp - Fs).max()/np.abs(Fs).max())
dx = float(np.abs(xp - xs).max())
expect(rel < 2e-2 and dx < 1e-7,
       "decomposed: first write's fluid forces as serial's (%.1e relative),"
       " positions (%.1e m)" % (rel, dx))
ls, lp = lastState("serial"), lastState("decomposed/processor0")
ns = h5py.File(ls + "/uniform/dem.h5", "r")["breaks/time"].shape[0]
nd = h5py.File(lp + "/uniform/dem.h5", "r")["breaks/time"].shape[0]
expect(os.path.basename(ls) == os.path.basename(lp)
       and abs(ns - nd) <= int(np.ceil(0.1*ns)),
       "decomposed: runs to the end (%s s) with %d breaks (serial %d)"
       % (os.path.basename(lp), nd, ns))

# ---- the render ---------------------------------------------------------------
pngs = sorted(glob.glob("serial/postProcessing/bpmReplay/frames/cracks_*.png"))
rows = [l.split() for l in open("serial/postProcessing/bpmReplay/frames/"
                                "frames.dat") if not l.startswith("#")]
coloured = []
size = set()
for p in pngs:
    rd = vtkPNGReader()
    rd.SetFileName(p)
    rd.Update()
    img = rd.GetOutput()
    nx, ny, _ = img.GetDimensions()
    size.add((nx, ny))
    rgb = vtk_to_numpy(img.GetPointData().GetScalars())[:, :3].astype(int)
    coloured.append(int(np.sum(rgb.max(axis=1) - rgb.min(axis=1) > 60)))
growth = [c - coloured[0] for c in coloured]
expect(len(pngs) == 9 and size == {(800, 800)},
       "render: 9 frames of 800 x 800 (%d, %s)" % (len(pngs), sorted(size)))
expect([int(r[2]) for r in rows] == serialCounts,
       "render: frames.dat's break counts are the series' (%s)"
       % " ".join(r[2] for r in rows))
print("    coloured pixels over frame 0: %s" % " ".join(map(str, growth)))
expect(all(b >= a - 20 for a, b in zip(growth, growth[1:]))
       and growth[-1] > 20*10,
       "render: the cracks' pixels grow frame by frame (last %d)"
       % growth[-1])

check.exit()
