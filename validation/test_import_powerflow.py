"""`gridfmu powerflow --case FILE.raw|FILE.m` against ANDES's and PYPOWER's power flows.

The cases are those ANDES ships in its package (read from the installed package, never copied:
ANDES is GPL). For every PSS/E `.raw`: gridfmu's bus voltages against ANDES's (`andes.run` with
its default configuration); for every MATPOWER `.m`: against ANDES's and PYPOWER's (`runpf`).
Stated tolerance: |ΔVm| ≤ 1e-6 pu and |ΔVa| ≤ 1e-6 rad at every bus. ANDES is run to a mismatch
of 1e-9 pu without the 1e-8 pu it adds to every line's impedance (see `andes_flow`). The star buses of
three-winding transformers (gridfmu numbers them above every bus of the file, ANDES differently)
are matched in file order. A table of the largest differences per case is printed (`-s`).

Run: GRIDFMU_BIN=target/release/gridfmu python -m pytest validation/test_import_powerflow.py -s
"""

import json
import math
import subprocess
from pathlib import Path

import numpy as np
import pytest

andes = pytest.importorskip("andes")
pypower_api = pytest.importorskip("pypower.api")

CASES = Path(andes.__file__).parent / "cases"
TOL = 1e-6

# case: reason. Measured differences are in the reason; the tolerance is not widened.
XFAIL = {
    "nordic44/N44_BC.raw": (
        "ANDES reads this file differently from PSS/E in two ways. (1) Its lines keep the default "
        "Sn = 100 MVA while SBASE is 1000 MVA, so every line's r and x are multiplied by 10 (b "
        "divided by 10): its power flow does not converge (50 iterations). (2) It leaves out the "
        "line-end shunts GI, BI, GJ, BJ (8 non-zero, up to 974 Mvar), which gridfmu adds to the bus "
        "shunts. Measured: with (1) corrected in ANDES's tables, max |dVm| 1.77e-2 pu, |dVa| "
        "8.16e-3 rad; with (1) corrected and the end shunts zeroed in a copy of the file, 5.5e-14 pu "
        "and 2.1e-14 rad"
    ),
}
RAW = [
    "ieee14/ieee14.raw",
    "kundur/kundur.raw",
    "ieee39/ieee39.raw",
    "wscc9/wscc9.raw",
    "wscc9/wscc9_3wxfr.raw",
    "npcc/npcc.raw",
    "wecc/wecc.raw",
    "nordic44/N44_BC.raw",
]
MATPOWER = [
    "matpower/case5.m",
    "matpower/case14.m",
    "matpower/case118.m",
    "matpower/case300.m",
    "GBnetwork/GBnetwork.m",
]

RESULTS = {}


def gridfmu_flow(binary, path):
    out = subprocess.run(
        [str(binary), "powerflow", "--case", str(path), "--json"],
        check=True, capture_output=True, text=True, timeout=1800,
    ).stdout
    report = json.loads(out)
    return {b["bus"]: (b["vm"], math.radians(b["va_deg"])) for b in report["buses"]}


def andes_flow(path, original=None):
    """ANDES's power flow of `path`, as [(bus idx, |V|, angle rad)].

    Two settings make ANDES solve gridfmu's equations to the tolerance compared: (1) ANDES adds
    1e-8 pu to the r and x of every line in its admittance (`Line.yhk`); that padding is taken
    off again wherever |z| > 1e-6 pu (it moved wecc's angles by 8.9e-6 rad and case300's by 2e-6
    rad); (2) its mismatch tolerance, 1e-6 pu by default (about 1e-6 in voltage too), is set to
    1e-9 pu (1e-8 where a line has a zero impedance). A star bus behind a zero star impedance (wscc9_3wxfr's winding 2: Z12 + Z23 = Z31)
    starts, as in gridfmu, from the voltage of that winding's bus: from ANDES's VMSTAR = 1,
    ANSTAR = 0 its Newton iteration reaches a collapsed solution (|V| = 0 at buses 5 and 10).
    """
    andes.config_logger(stream_level=50)
    ss = andes.load(str(path), setup=True, no_output=True, default_config=True)
    line = ss.Line
    z = np.hypot(line.r.v, line.x.v)
    padded = z > 1e-6
    line.r.v[padded] -= 1e-8
    line.x.v[padded] -= 1e-8
    if original is not None:
        for k in np.flatnonzero(~padded):
            b1, b2 = line.bus1.v[k], line.bus2.v[k]
            if b2 not in original and b1 in original:
                v0 = ss.Bus.get(src="v0", idx=b1, attr="v") / line.tap.v[k]
                a0 = ss.Bus.get(src="a0", idx=b1, attr="v") - line.phi.v[k]
                ss.Bus.set(src="v0", idx=b2, attr="v", value=v0)
                ss.Bus.set(src="a0", idx=b2, attr="v", value=a0)
    # Behind a 1e-8 pu impedance (admittance 5e7 pu) a mismatch of 1e-9 is out of reach of
    # floating point; 1e-8 pu there (gridfmu's own tolerance).
    ss.PFlow.config.tol = 1e-9 if padded.all() else 1e-8
    ss.PFlow.config.max_iter = 50
    ss.PFlow.run()
    assert ss.PFlow.converged, f"ANDES's power flow of {path} did not converge"
    return [(idx, float(v), float(a)) for idx, v, a in zip(ss.Bus.idx.v, ss.Bus.v.v, ss.Bus.a.v)]


def match(ours, theirs, original):
    """Max |ΔVm|, |ΔVa| over the buses; star buses (not in `original`) matched in order."""
    ours_extra = sorted(b for b in ours if b not in original)
    theirs_extra = [t for t in theirs if t[0] not in original]
    assert len(ours_extra) == len(theirs_extra), "different numbers of added (star) buses"
    pairs = [(ours[t[0]], t) for t in theirs if t[0] in original]
    pairs += [(ours[b], t) for b, t in zip(ours_extra, theirs_extra)]
    missing = set(ours) - {b for b in original} - set(ours_extra)
    assert not missing
    dvm = max(abs(o[0] - t[1]) for o, t in pairs)
    dva = max(abs(o[1] - t[2]) for o, t in pairs)
    return dvm, dva, len(pairs)


def raw_buses(path):
    """Bus numbers of a .raw file's bus data (lines 4.. up to the first `0` record; v34 after
    its system-wide data)."""
    lines = path.read_text(errors="replace").splitlines()
    version = int(lines[0].split("/")[0].split(",")[2]) if len(lines[0].split(",")) > 2 else 33
    i = 3
    if version >= 34:
        while not lines[i].strip().startswith("0"):
            i += 1
        i += 1
    buses = set()
    while not (lines[i].split("/")[0].replace(",", " ").split() or ["0"])[0] == "0":
        if not lines[i].lstrip().startswith("@!"):
            buses.add(int(lines[i].split(",")[0]))
        i += 1
    return buses


@pytest.mark.parametrize("name", RAW)
def test_raw_against_andes(name, gridfmu_bin):
    if name in XFAIL:
        pytest.xfail(XFAIL[name])
    path = CASES / name
    ours = gridfmu_flow(gridfmu_bin, path)
    original = raw_buses(path)
    dvm, dva, n = match(ours, andes_flow(path, original), original)
    RESULTS[(name, "ANDES")] = (n, dvm, dva)
    assert dvm <= TOL and dva <= TOL, f"{name}: max |dVm| {dvm:.2e}, |dVa| {dva:.2e} rad"


@pytest.mark.parametrize("name", MATPOWER)
def test_matpower_against_pypower_and_andes(name, gridfmu_bin):
    if name in XFAIL:
        pytest.xfail(XFAIL[name])
    path = CASES / name
    ours = gridfmu_flow(gridfmu_bin, path)
    ppc = pypower_loadcase(path)
    opt = pypower_api.ppoption(VERBOSE=0, OUT_ALL=0)
    res, ok = pypower_api.runpf(ppc, opt)
    assert ok, f"PYPOWER's power flow of {name} did not converge"
    theirs = [(int(b[0]), float(b[7]), math.radians(float(b[8]))) for b in res["bus"] if int(b[1]) != 4]
    dvm, dva, n = match(ours, theirs, {t[0] for t in theirs})
    RESULTS[(name, "PYPOWER")] = (n, dvm, dva)
    a = andes_flow(path)
    dvm2, dva2, n2 = match(ours, a, {t[0] for t in a})
    RESULTS[(name, "ANDES")] = (n2, dvm2, dva2)
    assert dvm <= TOL and dva <= TOL, f"{name} vs PYPOWER: |dVm| {dvm:.2e}, |dVa| {dva:.2e} rad"
    assert dvm2 <= TOL and dva2 <= TOL, f"{name} vs ANDES: |dVm| {dvm2:.2e}, |dVa| {dva2:.2e} rad"


def pypower_loadcase(path):
    """A MATPOWER .m case as PYPOWER's dict, read with a small parser of the three matrices
    (PYPOWER's loadcase reads Python cases only)."""
    text = path.read_text()
    out = {"version": "2"}

    def matrix(key):
        start = text.index(f"mpc.{key} = [")
        body = text[text.index("[", start) + 1: text.index("]", start)]
        rows = []
        for line in body.splitlines():
            line = line.split("%")[0]
            for part in line.split(";"):
                vals = part.replace(",", " ").split()
                if vals:
                    rows.append([float(v) for v in vals])
        return np.array(rows)

    for line in text.splitlines():
        if line.strip().startswith("mpc.baseMVA"):
            out["baseMVA"] = float(line.split("=")[1].split(";")[0])
    out["bus"], out["gen"], out["branch"] = matrix("bus"), matrix("gen"), matrix("branch")
    return out


def teardown_module(module):
    if RESULTS:
        print("\n\ncase                          against  buses   max|dVm| pu   max|dVa| rad")
        for (name, ref), (n, dvm, dva) in sorted(RESULTS.items()):
            print(f"{name:<30}{ref:<9}{n:>6}   {dvm:11.2e}   {dva:11.2e}")
