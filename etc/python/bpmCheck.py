"""bpmCheck: what the tutorials' and tests' checks and table scripts share.

etc/bashrc puts etc/python on PYTHONPATH, so a check (a bash script that
sources etc/bashrc and runs "$BPMFOAM_PYTHON" on a heredoc) or a table
script that an Allrun runs imports it as it is:

    import bpmCheck

    check = bpmCheck.Check(width=62)
    expect = check.expect
    p = bpmCheck.internalField("0.1/p")
    expect(abs(p.mean()) < 1e-8, "p at rest (%.1e Pa)" % abs(p.mean()))
    check.exit()                        # "check: PASS" or "check: FAIL"

  Check           expect()'s pass/fail lines, the failures, the verdict
  internalField   an ascii OpenFOAM field's internalField as an array
  entry           a dictionary's "keyword value;" as a float
  timeDirs, latestTime   a case's time directories
  readTable       a table with a '#' header line: {column name: values}
  writeTable      a table the same way (numpy.savetxt, '#' header)

Only numpy and the standard library (Debian's python3-numpy).
"""
import os
import re
import sys

import numpy as np


class Check:
    """The pass/fail lines of one check and its verdict.

    Each expect(cond, what) prints one line and records a failure:
      Check(width=W)          '    <what, padded to W> ok' (or FAIL)
      Check(fmt=F)            F % (what, 'ok' or 'FAIL'), F with two %s
      Check(prefix=P)         P + 'pass: <what>' (or P + 'FAIL: <what>')
    """

    def __init__(self, width=60, fmt=None, prefix=None):
        self.fmt = fmt if fmt is not None else "    %%-%ds %%s" % width
        self.prefix = prefix
        self.failed = []

    @property
    def ok(self):
        """True while every expect() passed"""
        return not self.failed

    def expect(self, cond, what):
        """one pass/fail line; returns bool(cond)"""
        cond = bool(cond)
        if self.prefix is not None:
            print(self.prefix + ("pass: " if cond else "FAIL: ") + what)
        else:
            print(self.fmt % (what, "ok" if cond else "FAIL"))
        if not cond:
            self.failed.append(what)
        return cond

    def exit(self, verdict=True):
        """print 'check: PASS' or 'check: FAIL' (unless verdict is False)
        and exit 0 or 1"""
        if verdict:
            print("check: %s" % ("PASS" if self.ok else "FAIL"))
        sys.exit(0 if self.ok else 1)


# ---- OpenFOAM files ----------------------------------------------------------

_uniform = re.compile(r"internalField\s+uniform\s+(\([^)]*\)|[^;\s]+)\s*;")
_nonuniform = re.compile(r"internalField\s+nonuniform\s+List<(\w+)>\s*"
                         r"(\d+)\s*\(")
_entry = re.compile(r"\(([^()]*)\)")


def internalField(path, n=None):
    """The internalField of an ascii OpenFOAM field file.

    nonuniform List<scalar>: shape (N,); List<vector> (or any other
    parenthesised type): shape (N, k); an empty list: shape (0,).
    uniform: n copies of the value, or one (shape (1,) or (1, k)) when n
    is None.
    """
    text = open(path).read()
    start = text.index("internalField")
    m = _uniform.match(text, start)
    if m:
        value = m.group(1)
        if value.startswith("("):
            row = [float(x) for x in value.strip("()").split()]
            return np.tile(row, (1 if n is None else n, 1))
        return np.full(1 if n is None else n, float(value))
    if re.compile(r"internalField\s+nonuniform\s+0\s*\(\s*\)").match(
            text, start):
        return np.zeros(0)
    m = _nonuniform.match(text, start)
    if m is None:
        raise ValueError("%s: no ascii internalField" % path)
    kind, count = m.group(1), int(m.group(2))
    if count == 0:
        return np.zeros(0)
    if kind == "scalar":
        body = text[m.end():text.index(")", m.end())]
        return np.array(body.split(), dtype=float).reshape(count)
    rows = []
    for e in _entry.finditer(text, m.end()):
        if len(rows) == count:
            break
        rows.append([float(x) for x in e.group(1).split()])
    return np.array(rows, dtype=float).reshape(count, -1)


def entry(path, key):
    """the value of the first line "key value;" of a dictionary, a float"""
    m = re.search(r"^\s*%s\s+([^;\s]+)\s*;" % key, open(path).read(), re.M)
    return float(m.group(1))


def timeDirs(case=".", zero=True):
    """the names of a case's time directories, in time order (without 0 and
    any time <= 0 when zero is False)"""
    names = [t for t in os.listdir(case)
             if re.match(r"^[-+0-9.eE]+$", t) and os.path.isdir(
                 os.path.join(case, t))]
    names = [t for t in names if _isNumber(t) and (zero or float(t) > 0)]
    return sorted(names, key=float)


def latestTime(case="."):
    """the path of a case's latest time directory"""
    return os.path.join(case, timeDirs(case)[-1])


def _isNumber(s):
    try:
        float(s)
        return True
    except ValueError:
        return False


# ---- tables --------------------------------------------------------------------

def readTable(path):
    """a whitespace table whose last '#' line names its columns:
    {name: column (numpy array)}"""
    with open(path) as f:
        header = [l for l in f if l.startswith("#")][-1].lstrip("#").split()
    data = np.atleast_2d(np.loadtxt(path, comments="#"))
    return {name: data[:, k] for k, name in enumerate(header)}


def writeTable(path, rows, header, fmt="%.10g"):
    """rows (one list of numbers each) to path, with '# ' before each line
    of header (the last names the columns); makes path's directory"""
    d = os.path.dirname(path)
    if d:
        os.makedirs(d, exist_ok=True)
    np.savetxt(path, rows, fmt=fmt, header=header)
