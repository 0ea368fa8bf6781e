"""The results of one fracturing run (a bpmFoam case with an injection),
for plotFracture and the studies' summaries (tutorials/fracturing/*).

Run(case):
  breakdown()  plotInjection's breakdown.dat: {quantity: value}
  table()      bpmFoam's injection table breaks.dat (Time, boreholePressure,
               bonds, broken, tension, shear, pInitiation)
  breaks()     the bond breaks of the last DEM state's break log, in
               time order: {time, centre, pressure, mode}; with flat
               joints only the events that leave a face with no bonded
               element (its /breaks/last 1), not the partial ones
  bore()       (x, y, radius) of the bore (demProperties sample/borehole)
  box()        (min, max) of the sample (demProperties sample)
  stresses()   (SH, Sh, Sv) [Pa]
  induced(tEnd=inf)   the injection's breaks (recorded with a bore
               pressure > 0) up to time tEnd
  crackAngle(points)  orientation of a point set about the bore: the
               principal axis of the centres' second moment in the x-y
               plane, against x (S_H), in [0, 90] deg
  planarDui(points, name)  the planar DUI (bpmDUI -planar z: 4^n columns
               through the slab, nMax planarNMax(), 5 for the benchmark's
               slab), the index for slabs (doc/decisions.md)
  inducedRow(steps)  the columns of a study's table: p_b, Eq 14, the
               induced cracks N steps after breakdown (count, planar and
               cube DUI, angle, median distance from the bore), the
               count, planar DUI and distance at N/4, and
               Check.runChecks' columns
  penetration()  the pore pressure's reach into the intact rock: the
               volume mean of p over the cells within one bore radius of
               the bore wall (a < r < 2a), over the bore pressure, at the
               last write before the injection's first break (later, the
               cracks conduct)
readField(path)  the internalField of an OpenFOAM field file (ascii or
               binary) as a numpy array
readTable(path)  a summary's table (tab-separated rows after a comment
               line naming the columns) as a list of {column: text}
line(x, y)     intercept, slope, r of the least-squares line
microcrackSample(dir)  a microcracked sample of microcrackDUI/stressRatio
               (samples/<s>: its calibration and its slab): the
               calibration's E, nu, UCS, T, the slab's deleted bonds and
               their planar and cube DUIs
Check          the studies' pass/fail checks: expect(cond, what), the
               per-run checks of a study's row (runChecks), finish()
"""
import glob
import math
import os
import re
import subprocess

import numpy as np

import bpmCheck


def entry(path, name):
    return subprocess.run(["foamDictionary", "-entry", name, "-value", path],
                          check=True, capture_output=True, text=True
                          ).stdout.strip()


def readField(path):
    """internalField of an OpenFOAM field file, ascii or binary"""
    b = open(path, "rb").read()
    i = b.find(b"internalField")
    m = re.search(rb"internalField\s+nonuniform\s+List<(\w+)>\s*(\d+)\s*\(",
                  b[i:i + 200])
    if not m:
        raise SystemExit("fracturing: %s: no nonuniform internalField" % path)
    nc = {b"scalar": 1, b"vector": 3, b"symmTensor": 6}[m.group(1)]
    n = int(m.group(2))
    start = i + m.end()
    if re.search(rb"format\s+binary", b[:2000]):
        a = np.frombuffer(b[start:start + 8*n*nc], dtype=np.float64)
    else:
        txt = b[start:].split(b")\n;")[0].replace(b"(", b" ").replace(b")", b" ")
        a = np.array(txt.split(), dtype=float)
    return a.reshape(n, nc) if nc > 1 else a


def vector(text):
    return [float(v) for v in text.strip("()").split()]


class Run:
    def __init__(self, case):
        self.case = case
        self.dem = os.path.join(case, "constant/demProperties")
        self.out = os.path.join(case, "postProcessing/injection/0")

    def breakdown(self):
        bd = {}
        for line in open(os.path.join(self.out, "breakdown.dat")):
            if not line.startswith("#"):
                k, v, _ = line.split("\t")
                bd[k] = float(v)
        return bd

    def table(self):
        return np.loadtxt(os.path.join(self.out, "breaks.dat"), comments="#")

    def lastState(self):
        states = glob.glob(os.path.join(self.case, "[0-9]*/uniform/dem.h5"))
        if not states:
            raise SystemExit("fracturing: %s: no DEM state" % self.case)
        return sorted(states, key=lambda p: float(p.split("/")[-3]))[-1]

    def breaks(self):
        import h5py
        with h5py.File(self.lastState(), "r") as f:
            g = f["breaks"]
            b = {k: g[k][:] for k in ("time", "centre", "pressure", "mode")}
            last = g["last"][:] if "last" in g else np.ones(len(b["time"]))
        whole = last != 0
        b = {k: v[whole] for k, v in b.items()}
        order = np.argsort(b["time"], kind="stable")
        return {k: v[order] for k, v in b.items()}

    def bore(self):
        cx, cy = vector(entry(self.dem, "sample/borehole/centre"))
        return cx, cy, float(entry(self.dem, "sample/borehole/radius"))

    def box(self):
        return (np.array(vector(entry(self.dem, "sample/min"))),
                np.array(vector(entry(self.dem, "sample/max"))))

    def stresses(self):
        return tuple(float(entry(self.dem, k)) for k in ("SH", "Sh", "Sv"))

    def induced(self, tEnd=math.inf):
        b = self.breaks()
        keep = (b["pressure"] > 0) & (b["time"] <= tEnd)
        return {k: v[keep] for k, v in b.items()}

    def crackAngle(self, points):
        if len(points) < 3:
            return float("nan")
        cx, cy, _ = self.bore()
        x, y = points[:, 0] - cx, points[:, 1] - cy
        M = np.array([[np.mean(x*x), np.mean(x*y)],
                      [np.mean(x*y), np.mean(y*y)]])
        val, vec = np.linalg.eigh(M)
        v = vec[:, np.argmax(val)]
        return math.degrees(math.atan2(abs(v[1]), abs(v[0])))

    def sampleBox(self):
        """(lo, hi, mean diameter) of the sample: its six walls and
        particles in constant/sample.h5"""
        import h5py
        with h5py.File(os.path.join(self.case, "constant/sample.h5"),
                       "r") as f:
            p = f["walls/point"][()]
            r = f["particles/radius"][()]
        lo = np.array([p[0][0], p[2][1], p[4][2]])
        hi = np.array([p[1][0], p[3][1], p[5][2]])
        return lo, hi, 2.0*float(np.mean(r))

    def nMax(self):
        """the DUI's finest level: the largest n for which the sample's
        shortest side over 2^n is at least the mean particle diameter (as
        the microcrack studies, tutorials/microcracks/studyTool nMax)"""
        lo, hi, d = self.sampleBox()
        n = 0
        while float(min(hi - lo))/2**(n + 1) >= d:
            n += 1
        return n

    def dui(self, points, name, nMax=None):
        """bpmDUI of the points (bond centres) mapped affinely from the
        sample's box onto a cube of its shortest side (2^n x 2^n x 2^n
        sub-boxes of the slab: the microcrack studies' mapping); the
        output postProcessing/DUI/<name>.{dat,png} of the case. nan for
        no point."""
        if len(points) == 0:
            return float("nan")
        lo, hi, d = self.sampleBox()
        side = hi - lo
        L = float(side.min())
        cube = lo + (np.asarray(points) - lo)*(L/side)
        return self._bpmDUI(cube, name + "Cube", name, lo, L, d,
                            self.nMax() if nMax is None else nMax)

    def _bpmDUI(self, points, csvName, name, lo, L, d, n, extra=()):
        """bpmDUI on the points (written to <case>/<csvName>.csv) over the
        box of corner lo and side L, the DUI of its last line"""
        csv = os.path.abspath(os.path.join(self.case, csvName + ".csv"))
        with open(csv, "w") as f:
            f.write("x,y,z\n")
            for q in np.asarray(points):
                f.write("%.17g,%.17g,%.17g\n" % tuple(q))
        log = subprocess.run(
            ["bpmDUI", "-case", self.case, "-points", csv, "-box",
             "%.17g %.17g %.17g %.17g" % (lo[0], lo[1], lo[2], L),
             "-diameter", "%.17g" % d, "-nMax", str(n), "-name", name]
            + list(extra), capture_output=True, text=True)
        if log.returncode != 0:
            raise SystemExit("fracturing: bpmDUI failed on %s:\n%s"
                             % (csv, log.stdout + log.stderr))
        last = [l for l in log.stdout.splitlines() if l.startswith("DUI = ")]
        return float(last[-1].split("=")[1])

    def planarNMax(self):
        """the planar DUI's finest level: the largest n for which the
        shorter side of the sample's x-y square over 2^n is at least the
        mean particle diameter (5 for the 50 mm slab of d = 1.52 mm)"""
        _, _, d = self.sampleBox()
        L = self._planarSide()
        n = 0
        while L/2**(n + 1) >= d:
            n += 1
        return n

    def _planarSide(self):
        lo, hi, _ = self.sampleBox()
        return float(min(hi[0] - lo[0], hi[1] - lo[1]))

    def planarDui(self, points, name, nMax=None):
        """bpmDUI -planar z of the points: 4^n columns through the slab
        over the square of the sample's x-y box (its shorter side; the
        slab is square), nMax planarNMax(); output
        postProcessing/DUI/<name>.{dat,png}. nan for no point."""
        if len(points) == 0:
            return float("nan")
        lo, _, d = self.sampleBox()
        return self._bpmDUI(points, name, name, lo, self._planarSide(), d,
                            self.planarNMax() if nMax is None else nMax,
                            ("-planar", "z"))

    def log(self):
        return open(os.path.join(self.case, "log.bpmFoam")).read()

    def demTimeStep(self):
        """the DEM time step [s] (bpmFoam's 'DEM: N steps of dt s' lines)"""
        m = re.findall(r"DEM: \d+ steps of ([0-9.eE+-]+) s", self.log())
        if not m:
            raise SystemExit("fracturing: %s: no DEM step in log.bpmFoam"
                             % self.case)
        return float(m[-1])

    def stepsPerFluidStep(self):
        m = re.findall(r"DEM: (\d+) steps of", self.log())
        return max(int(v) for v in m)

    def loggedBreakdown(self):
        """bpmFoam's breakdown time (its 'Injection: breakdown at t = ...'
        line, the injection's online pick of plotInjection's rule); nan
        without one"""
        m = re.findall(r"Injection: breakdown at t = ([0-9.eE+-]+) s",
                       self.log())
        return float(m[0]) if m else float("nan")

    def endTime(self):
        """the time at which bpmFoam ended the run by the injection's
        control (nan: it ran to endTime)"""
        m = re.findall(r"writing and ending at t = ([0-9.eE+-]+)", self.log())
        return float(m[-1]) if m else float("nan")

    def wallError(self):
        """largest relative error of the six wall stresses at tInject"""
        SH, Sh, Sv = self.stresses()
        tInject = float(entry(os.path.join(self.case, "0/p"), "tInject"))
        w = np.loadtxt(os.path.join(self.case,
                                    "postProcessing/dem/0/walls.dat"),
                       comments="#")
        row = w[np.argmin(abs(w[:, 0] - tInject))]
        targets = [SH, SH, Sh, Sh, Sv, Sv]
        return max(abs(row[2 + i]/targets[i] - 1) for i in range(6))

    def inducedAfter(self, steps):
        """the injection's breaks up to `steps` DEM steps after the
        breakdown (plotInjection's breakdownTime): the paper's induced
        cracks 'when the fracturing process runs 10,000 steps after the
        crack initiation'"""
        tb = self.breakdown()["breakdownTime"]
        if not np.isfinite(tb):
            return self.induced(-math.inf)
        return self.induced(tb + (steps + 0.5)*self.demTimeStep())

    def distanceFromBore(self, points):
        """the median distance [mm] of the points from the bore's axis
        (nan for none)"""
        if len(points) == 0:
            return float("nan")
        cx, cy, _ = self.bore()
        p = np.asarray(points)
        return 1e3*float(np.median(np.hypot(p[:, 0] - cx, p[:, 1] - cy)))

    def inducedRow(self, steps, earlySteps=None):
        """the columns a study's table takes from a run, N = steps DEM
        steps after breakdown (Check.runChecks' and the induced cracks'):
        pb, eq14 [MPa], induced, inducedDUIxy (planar), inducedDUI
        (cube), angle [deg], rMedian [mm] (their median distance from the
        bore's axis), tb, tbLog [ms], steps, stepsAfter,
        stepsPerFluidStep, wallErr; and the same count, planar DUI and
        distance at earlySteps (default steps/4: before the cracks reach
        the slab's sides): earlySteps, inducedEarly, inducedDUIxyEarly,
        rMedianEarly"""
        bd = self.breakdown()
        ind = self.inducedAfter(steps)
        if earlySteps is None:
            earlySteps = steps//4
        early = self.inducedAfter(earlySteps)
        tb = bd["breakdownTime"]
        return dict(
            pb=bd["breakdownPressure"]/1e6, eq14=bd["eq14"]/1e6,
            induced=len(ind["time"]),
            inducedDUIxy=self.planarDui(ind["centre"], "inducedXY"),
            inducedDUI=self.dui(ind["centre"], "induced"),
            angle=self.crackAngle(ind["centre"]),
            rMedian=self.distanceFromBore(ind["centre"]),
            earlySteps=earlySteps, inducedEarly=len(early["time"]),
            inducedDUIxyEarly=self.planarDui(early["centre"],
                                             "inducedXYEarly"),
            rMedianEarly=self.distanceFromBore(early["centre"]),
            tb=1e3*tb, tbLog=1e3*self.loggedBreakdown(), steps=steps,
            stepsAfter=(self.endTime() - tb)/self.demTimeStep(),
            stepsPerFluidStep=self.stepsPerFluidStep(),
            wallErr=self.wallError())

    def penetration(self):
        ind = self.induced()
        tb = float(ind["time"][0]) if len(ind["time"]) else math.inf
        table = self.table()
        times = sorted((t for t in os.listdir(self.case)
                        if re.fullmatch(r"[0-9.e-]+", t)
                        and 0 < float(t) < tb), key=float)
        if not times:
            return float("nan")
        t = times[-1]
        pBore = table[np.argmin(abs(table[:, 0] - float(t))), 1]
        if not pBore > 0:
            return float("nan")
        subprocess.run(["postProcess", "-case", self.case, "-time", t,
                        "-funcs", "(writeCellCentres writeCellVolumes)"],
                       check=True, capture_output=True)
        C = readField(os.path.join(self.case, t, "C"))
        V = readField(os.path.join(self.case, t, "V"))
        p = readField(os.path.join(self.case, t, "p"))
        cx, cy, R = self.bore()
        r = np.hypot(C[:, 0] - cx, C[:, 1] - cy)
        ring = (r > R) & (r < 2*R)
        return float(np.sum(p[ring]*V[ring])/np.sum(V[ring])/pBore)


def readTable(path):
    """rows of a summary's table: the comment line just before the first
    row ('# name ...', '# fluid ...') names the columns"""
    rows, cols, last = [], None, None
    for text in open(path):
        if text.startswith("#"):
            last = text[1:].split()
            continue
        if text.strip():
            if cols is None:
                cols = last
            rows.append(dict(zip(cols, text.split())))
    return rows


def line(x, y):
    """intercept, slope, r of the least-squares line through the finite
    points (nan below 2 points; r the slope's sign for 2)"""
    x, y = np.asarray(x, float), np.asarray(y, float)
    ok = np.isfinite(x) & np.isfinite(y)
    x, y = x[ok], y[ok]
    if len(x) < 2 or np.ptp(x) == 0:
        return np.nan, np.nan, np.nan
    b, a = np.polyfit(x, y, 1)
    r = np.corrcoef(x, y)[0, 1] if len(x) > 2 else np.sign(b)
    return a, b, r


def _rows(path):
    for text in open(path):
        if text.strip() and not text.lstrip().startswith("#"):
            yield text.split()


def microcrackSample(sampleDir):
    """{iterations, converged (1: every target within its tolerance),
    matched (1: E, nu and UCS within theirs), Tmatched (T within its), E
    [GPa], nu, UCS, T [MPa], UCSoverT} of the sample's calibration
    (<dir>/calibration: bpmCalibrate's results.dat) and {bonds, deleted,
    microcrackDUIxy (planar, nMaxXY levels), microcrackDUI (cube, nMax)}
    of its slab (<dir>/base: bpmMicrocracks' report and deleted bonds),
    scale (Allrun -scale's N, <dir>/mode: 1 without), installedRead
    (1: the slab's packing and installation read from the study's
    installed assembly, bpmGenerateSample -installed; 0: made by it; -1:
    a slab made before bpmGenerateSample reported it); None before the
    slab is made"""
    base = os.path.join(sampleDir, "base")
    out = os.path.join(base, "postProcessing/microcracks")
    if not os.path.isfile(os.path.join(out, "report.dat")):
        return None
    path = os.path.join(sampleDir,
                        "calibration/postProcessing/calibration/results.dat")
    m = re.search(r"# iterations (\d+); converged (\d)", open(path).read())
    got = {w[0]: float(w[2]) for w in _rows(path)}
    within = {w[0]: abs(float(w[3])) <= float(w[4]) for w in _rows(path)}
    rep = {w[0]: float(w[1]) for w in _rows(os.path.join(out, "report.dat"))}
    pts = np.loadtxt(os.path.join(out, "deletedBonds.csv"), delimiter=",",
                     skiprows=1, ndmin=2)
    run = Run(base)
    mode = open(os.path.join(sampleDir, "mode")).read().split()
    genesis = {w[0]: float(w[1]) for w in
               _rows(os.path.join(base, "postProcessing/sample/report.dat"))}
    return dict(
        scale=int(mode[2]) if mode[1:2] == ["-scale"] else 1,
        iterations=int(m.group(1)), converged=int(m.group(2)),
        matched=int(within["youngModulus"] and within["poissonRatio"]
                    and within["UCS"]),
        Tmatched=int(within["tensileStrength"]),
        E=got["youngModulus"]/1e9, nu=got["poissonRatio"],
        UCS=got["UCS"]/1e6, T=got["tensileStrength"]/1e6,
        UCSoverT=got["UCS"]/got["tensileStrength"],
        bonds=rep["bondsBefore"], deleted=rep["bondsDeleted"],
        microcrackDUIxy=run.planarDui(pts, "microcracksXY"),
        nMaxXY=run.planarNMax(), microcrackDUI=run.dui(pts, "microcracks"),
        nMax=run.nMax(), installedRead=int(genesis.get("installedRead", -1)))


class Check(bpmCheck.Check):
    """pass/fail lines 'check: pass: ...' / 'check: FAIL: ...'
    (bpmCheck.Check's expect); finish() prints the verdict and exits 1 on
    any failure"""

    def __init__(self):
        super().__init__(prefix="check: ")

    def runChecks(self, r, ref):
        """a study's checks of one run (a row of its table.dat: name,
        wallErr, pb, tb, tbLog [ms], steps, stepsAfter, stepsPerFluidStep,
        induced, inducedDUI), ref: {name: p_b [MPa]} of this machine's
        reference runs:
          1. the servo walls within 2 % of their stresses when the
             injection begins
          2. breakdown found (plotInjection's rule), and bpmFoam's online
             pick of it the same row: |tbLog - tb| below a tenth of a
             fluid step (2 us)
          3. the run ended by stopAfterInitiation: between N - 1/2 and
             N - 1/2 + one fluid step's sub-cycle (+1) DEM steps after
             the breakdown
          4. at least 50 induced cracks N steps after breakdown, their DUI
             in (0, 1]
          5. p_b within 12 % of the reference (the runs are deterministic;
             the band is for another machine's round-off, amplified by the
             chaotic crack growth, as in boreholeInjection/check)"""
        g = lambda k: float(r[k])
        n = r["name"]
        self.expect(g("wallErr") < 0.02, "%s: walls at the injection's start"
                    " within %.2g %% of their targets" % (n, 100*g("wallErr")))
        self.expect(g("pb") == g("pb") and g("pb") > 0,
                    "%s: breakdown at %.2f MPa" % (n, g("pb")))
        self.expect(abs(g("tbLog") - g("tb")) < 2e-3,
                    "%s: bpmFoam's breakdown pick at %.5f ms, plotInjection's"
                    " at %.5f ms" % (n, g("tbLog"), g("tb")))
        N = g("steps")
        self.expect(N - 0.5 <= g("stepsAfter")
                    <= N - 0.5 + g("stepsPerFluidStep") + 1,
                    "%s: ended %.1f DEM steps after breakdown"
                    " (stopAfterInitiation %d, %d steps per fluid step)"
                    % (n, g("stepsAfter"), N, g("stepsPerFluidStep")))
        self.expect(g("induced") >= 50 and 0 < g("inducedDUI") <= 1,
                    "%s: %d induced cracks %d steps after breakdown, DUI %.3f"
                    % (n, g("induced"), N, g("inducedDUI")))
        if n in ref:
            self.expect(abs(g("pb")/ref[n] - 1) < 0.12,
                        "%s: p_b %.2f MPa within 12 %% of the reference"
                        " %.2f MPa" % (n, g("pb"), ref[n]))

    def finish(self):
        print("check: %s" % ("PASS" if not self.failed
                             else "FAIL (%d)" % len(self.failed)))
        raise SystemExit(1 if self.failed else 0)
