"""One-machine test benches against ANDES: one per dynamic model gridfmu runs for imported grids.

The bench (written here as PSS/E v33 text, our own data): bus 1 the machine under test (100 MVA
on the 100-MVA system base, 80 MW at 1.0 pu), bus 2 a mid bus with a 30 MW + 10 Mvar load, bus 3
an almost infinite bus (a GENCLS of 1000 MVA, H = 1e4 s, X'd = 0.01 pu on its base); two
parallel lines 1-2 and one line 2-3. The `.dyr` holds the machine under test (GENROU or GENCLS)
with the model under test in its slot and what the slot needs (a stabiliser sits on EXST1,
ANDES's `ieee14.dyr` record). The parameters are those of ANDES's shipped `.dyr` files, typed
in here as data (the source file is named per record), or typical values where no shipped file
has the model (IEEET1) or its record does nothing (ST2CUT's K1 = 0 in `ieee14.dyr`).

Two runs per model, 5 s each:
- `trip`: one of the two 1-2 lines trips at 1.0 s (a small disturbance; no limit is reached);
- `fault`: a 3-phase fault at bus 2, j1e-4 pu (gridfmu's fixed fault impedance of imported
  grids and ANDES's `Fault` default), from 1.0 to 1.1 s: field forcing reaches the limits.
ANDES's trapezoidal method at 1/240 s, gridfmu's RK4 at 1/240 s with `--conventions andes`.

Compared, at every gridfmu output instant but the event instants (where the two tools record
opposite sides of a jump): the rotor angle relative to the infinite bus's machine (0.01 rad),
the terminal voltage (0.005 pu) and, where the model under test drives them, Efd (an exciter or
a stabiliser; ANDES's machine input `vf`), Tm (a governor; ANDES's machine input `tm`, the
governor's `pout` under ANDES's convention) and Vs (a stabiliser; ANDES's `vsout`), each within
1 % of its initial value or 0.01 pu, whichever is larger. A run beyond a tolerance is an
`xfail(strict=True)` with the measured value and the reason (MEASURED): in every such run a limit
acts and ANDES at 1/240 s is not resolved to the tolerance there, which
`test_the_xfails_are_andes_step_error` measures (EXDC2 adds ANDES's EFD·ω, a documented
definition difference; ST2CUT's fault run is step-limited in gridfmu too). `-s` prints the
tables of the measured differences (docs/cases.md, "One-machine benches against ANDES").

Run: GRIDFMU_BIN=target/release/gridfmu python -m pytest validation/test_model_benches.py -s
"""

import csv
import os
import subprocess
import tempfile
from pathlib import Path

import numpy as np
import pytest

andes = pytest.importorskip("andes")

STEP = 1.0 / 240.0
STOP = 5.0
ANGLE_TOL = 0.01  # rad
VOLTAGE_TOL = 0.005  # pu
SIGNAL_REL, SIGNAL_ABS = 0.01, 0.01  # 1 % of the initial value or 0.01 pu

RAW = """\
0,   100.00, 33, 0, 1, 60.00     / one-machine bench, gridfmu validation/test_model_benches.py
ONE MACHINE AGAINST AN ALMOST INFINITE BUS
BUS 1 MACHINE UNDER TEST, BUS 3 INFINITE
     1,'GEN         ',  20.0000,2,   1,   1,   1,1.00000,   0.0000,1.10000,0.90000,1.10000,0.90000
     2,'MID         ', 230.0000,1,   1,   1,   1,1.00000,   0.0000,1.10000,0.90000,1.10000,0.90000
     3,'INF         ', 230.0000,3,   1,   1,   1,1.00000,   0.0000,1.10000,0.90000,1.10000,0.90000
0 /End of Bus data, Begin Load data
     2,'1 ',1,   1,   1,    30.000,    10.000,     0.000,     0.000,     0.000,     0.000,   1,1,1
0 /End of Load data, Begin Fixed shunt data
0 /End of Fixed shunt data, Begin Generator data
     1,'1 ',    80.000,     0.000,   999.000,  -999.000,1.00000,     0,   100.000, 0.00000E+0, {zx1}, 0.00000E+0, 0.00000E+0,1.00000,1,  100.0,   999.000,  -999.000,   1,1.0000
     3,'1 ',     0.000,     0.000,  9999.000, -9999.000,1.00000,     0,  1000.000, 0.00000E+0, 1.00000E-2, 0.00000E+0, 0.00000E+0,1.00000,1,  100.0,  9999.000, -9999.000,   1,1.0000
0 /End of Generator data, Begin Branch data
     1,      2,'1 ', 1.00000E-2, 2.00000E-1,   0.00000,    0.00,    0.00,    0.00,  0.00000,  0.00000,  0.00000,  0.00000,1,1,   0.00,   1,1.0000
     1,      2,'2 ', 1.00000E-2, 2.00000E-1,   0.00000,    0.00,    0.00,    0.00,  0.00000,  0.00000,  0.00000,  0.00000,1,1,   0.00,   1,1.0000
     2,      3,'1 ', 5.00000E-3, 1.00000E-1,   0.00000,    0.00,    0.00,    0.00,  0.00000,  0.00000,  0.00000,  0.00000,1,1,   0.00,   1,1.0000
0 /End of Branch data, Begin Transformer data
0 /End of Transformer data, Begin Area interchange data
0 /End of Area interchange data, Begin Two-terminal dc line data
0 /End of Two-terminal dc line data, Begin VSC dc line data
0 /End of VSC dc line data, Begin Impedance correction table data
0 /End of Impedance correction table data, Begin Multi-terminal dc line data
0 /End of Multi-terminal dc line data, Begin Multi-section line data
0 /End of Multi-section line data, Begin Zone data
0 /End of Zone data, Begin Inter-area transfer data
0 /End of Inter-area transfer data, Begin Owner data
0 /End of Owner data, Begin FACTS device data
0 /End of FACTS device data, Begin Switched shunt data
0 /End of Switched shunt data, Begin GNE device data
0 /End of GNE device data, Begin Induction machine data
0 /End of Induction machine data
Q
"""

# The infinite bus: H = 1e4 s on 1000 MVA (2e5 s on the system base), X'd 1e-3 pu system base.
INFINITE = "3 'GENCLS' 1  10000.0  0.0 /"
# ANDES's ieee14.dyr, generator 1 (saturated round rotor).
GENROU = ("1 'GENROU' 1  6.5 0.06 0.2 0.05  4.0 0.0  1.8 1.75 0.6 0.8  0.23 0.15  0.09 0.38 /",
          0.23)
GENCLS = ("1 'GENCLS' 1  6.5 0.0 /", 0.23)
EXST1 = "1 'EXST1' 1  0.02 99.0 -99.0 0.0 0.02 50.0 0.02 9999.0 -9999.0 0.0 0.01 1.0 /"  # ieee14.dyr, gen 2

# PSS/E's order of a record's values, and the order ANDES 2.0.0 reads them in where the two
# differ (andes/io/psse-dyr.yaml): ANDES's ESAC1A mapping lists VAMAX, VAMIN before KA, TA and
# the saturation points before KC … TF, so a PSS/E record read by ANDES gets its values in the
# wrong parameters (ACTIVSg2000's ESAC1A records would get TA = −15.2 s). ANDES is handed a copy
# reordered to its mapping, so that both tools run the same parameters (docs/cases.md).
PSSE_ORDER = {"ESAC1A": "TR TB TC KA TA VAMAX VAMIN TE KF TF KC KD KE E1 SE1 E2 SE2 VRMAX VRMIN"}
ANDES_ORDER = {"ESAC1A": "TR TB TC VAMAX VAMIN KA TA VRMAX VRMIN TE E1 SE1 E2 SE2 KC KD KE KF TF"}

# model -> (machine, records of the slot devices, compared signals)
BENCHES = {
    "GENCLS": (GENCLS, [], []),
    "GENROU": (GENROU, [], []),
    # kundur_full.dyr, generator 1.
    "EXDC2": (GENROU, ["1 'EXDC2' 1  0.02 20.0 0.02 1.0 1.0 5.2 -4.16 1.0 0.83 0.0754 1.246 0.0 "
                       "0.0 0.0 1.0 1.0 /"], ["Efd"]),
    # npcc_full.dyr, generator 21.
    "IEEEX1": (GENROU, ["1 'IEEEX1' 1  0.0 50.0 0.06 0.0 0.0 1.0 -1.0 -0.02 0.5 0.08 1.0 0.0 "
                        "2.0 0.0016 3.0 1.73 /"], ["Efd"]),
    # No shipped record: typical IEEE type 1 values (KA 400, TA 0.04, KE 1, TE 0.8, KF 0.03).
    "IEEET1": (GENROU, ["1 'IEEET1' 1  0.0 400.0 0.04 7.3 -7.3 1.0 0.8 0.03 1.0 0.0 "
                        "2.8 0.04 3.73 0.33 /"], ["Efd"]),
    "EXST1": (GENROU, [EXST1], ["Efd"]),
    # ieee14.dyr, generator 1.
    "ESST3A": (GENROU, ["1 'ESST3A' 1  0.02 0.2 -0.2 8.0 1.0 5.0 20.0 0.0 99.0 -99.0 1.0 3.67 "
                        "0.435 5.48 0.01 0.0098 3.86 3.33 0.4 99.0 0.0 /"], ["Efd"]),
    # N44_BC.dyr, generator 5100.
    "SEXS": (GENROU, ["1 'SEXS' 1  0.05 100.0 200.0 0.5 0.0 4.0 /"], ["Efd"]),
    # ieee14.dyr, generator 3 (input 3: electrical power), on EXST1.
    "IEEEST": (GENROU, [EXST1, "1 'IEEEST' 1  3 0  0.0 0.0 0.0 0.0 0.0 0.0  0.0 0.0 0.0 0.75 "
                        "1.0 4.2  -2.0 0.1 -0.1 0.0 0.0 /"], ["Efd", "Vs"]),
    # ieee14.dyr, generator 1, with K1 = 20 (the shipped record's K1 = 0 leaves Vs = 0);
    # input 1: speed; on EXST1.
    "ST2CUT": (GENROU, [EXST1, "1 'ST2CUT' 1  1 0 0 0  20.0 0.0 0.0 0.0 30.0 30.0 0.23 0.025 "
                        "0.23 0.025 0.0 0.0 0.06 -0.06 0.0 0.0 /"], ["Efd", "Vs"]),
    # ieee14.dyr, generator 1.
    "TGOV1": (GENROU, ["1 'TGOV1' 1  0.05 0.05 1.05 0.3 1.0 2.1 0.0 /"], ["Tm"]),
    # ieee14.dyr, generator 2.
    "IEEEG1": (GENROU, ["1 'IEEEG1' 1  0 0 20.0 0.1 0.0 0.2 1.0 -1.0 0.95 0.0 0.1 0.0 0.0 0.0 "
                        "0.0 0.0 0.0 0.3 0.0 8.72 0.7 0.0 /"], ["Tm"]),
    # IEEE Std 421.5's AC1A sample data (G4's exciter in the 39-bus baseline; no shipped ANDES
    # case has ESAC1A), TR = 0.02 s, with KF = 0, VRMAX/VRMIN = VAMAX/VAMIN and KA = 50: ANDES
    # 2.0.0's ESAC1A has no rate feedback at its summing junction and no VR limits
    # (docs/cases.md), so only data without them run the same equations in both, and without
    # the rate feedback the sample's KA = 400 leaves an exciter mode that grows after the trip
    # in both tools. ANDES reads its copy in ANDES's order (ANDES_ORDER).
    "ESAC1A": (GENROU, ["1 'ESAC1A' 1  0.02 0.0 0.0 50.0 0.02 14.5 -14.5 0.8 0.0 1.0 0.2 0.38 "
                        "1.0 4.18 0.1 3.14 0.03 14.5 -14.5 /"], ["Efd"]),
    # N44_BC.dyr, generator 3115.
    "HYGOV": (GENROU, ["1 'HYGOV' 1  0.06 0.4 5.0 0.05 0.2 0.1 1.0 0.0 1.0 1.0577 0.5 0.1 /"],
              ["Tm"]),
}

# (model, run) -> (measured, reason): runs beyond a tolerance by a documented definition
# difference.
# Measured at 1/240 s (ANDES 2.0.0): each beyond its tolerance where a limit acts, by ANDES's
# step error there (its first-order handling of the limiters: a regulator's anti-windup limit,
# EXST1's output clamp, ST2CUT's output clamp), which test_the_xfails_are_andes_step_error
# measures: cutting ANDES's step to 1/2400 s moves its solution by more than the tolerance,
# gridfmu's by less. Not a difference of the models' definitions, and not a tie: xfail.
STEP_ERROR = "ANDES's step error at 1/240 s where a limit acts (see test_the_xfails_are_andes_step_error)"
MEASURED = {
    ("EXDC2", "fault"): ({"Efd": 9.87e-2}, STEP_ERROR + "; plus ANDES's EXDC2 output EFD·ω "
                         "(exdc2.rs: the documented difference --conventions andes does not cover, "
                         "2.3e-2 pu at ω = 1.0098)"),
    ("IEEEX1", "fault"): ({"Efd": 1.12e-1}, STEP_ERROR),
    ("IEEET1", "fault"): ({"delta": 3.00e-2, "Efd": 3.92e-1}, STEP_ERROR),
    ("EXST1", "fault"): ({"Efd": 6.45e-2}, STEP_ERROR),
    ("ESAC1A", "fault"): ({"Efd": 1.31e-1}, STEP_ERROR + " (VA at VAMAX through the fault)"),
    ("IEEEST", "fault"): ({"Efd": 6.01e-2}, STEP_ERROR + " (of its exciter, EXST1)"),
    ("ST2CUT", "trip"): ({"Efd": 7.12e-2}, STEP_ERROR + " (ST2CUT's output at LSMAX, EXST1)"),
    # Here gridfmu's RK4 is step-limited too: Vs swings from LSMAX to LSMIN within one step
    # just after the clearing, and cutting gridfmu's step to 1/2400 s moves its Efd by 6.5e-2.
    ("ST2CUT", "fault"): ({"Efd": 1.72e-1}, STEP_ERROR + " (of EXST1), and gridfmu's: Vs "
                          "swings from LSMAX to LSMIN within one step after the clearing"),
}
# The runs where gridfmu's own step error at 1/240 s is beyond the tolerance too (measured).
GRIDFMU_STEP_LIMITED = {("ST2CUT", "fault")}
XFAIL = {k: "measured " + ", ".join(f"max |Δ{s}| {v:.2e}" for s, v in m.items()) + ": " + why
         for k, (m, why) in MEASURED.items()}
# (model, run) -> the signals beyond their tolerance at 1/240 s.
XFAIL_SIGNALS = {k: list(m) for k, (m, _) in MEASURED.items()}

RUNS = ["trip", "fault"]
RESULTS = []


def gridfmu_bin():
    b = os.environ.get("GRIDFMU_BIN")
    if not b:
        pytest.skip("GRIDFMU_BIN is not set")
    return b


def write_case(model, folder: Path, for_andes=False):
    (machine, zx), slot, _ = BENCHES[model]
    raw = folder / "bench.raw"
    raw.write_text(RAW.format(zx1=f"{zx:.5E}"))
    dyr = folder / ("bench-andes.dyr" if for_andes else "bench.dyr")
    if for_andes:
        slot = [andes_order(r) for r in slot]
    dyr.write_text("\n".join([machine, *slot, INFINITE]) + "\n")
    return raw, dyr


def andes_order(record: str) -> str:
    """A PSS/E record with its values in the order ANDES reads its model in."""
    head = record.split("'")
    model = head[1].strip()
    if model not in ANDES_ORDER:
        return record
    values = head[2].replace("/", " ").split()[1:]  # after the ID
    named = dict(zip(PSSE_ORDER[model].split(), values, strict=True))
    ordered = [named[n] for n in ANDES_ORDER[model].split()]
    return f"{head[0]}'{model}' 1  {' '.join(ordered)} /"


def andes_run(raw: Path, dyr: Path, run: str, step=STEP, stop=STOP):
    andes.config_logger(stream_level=40)
    ss = andes.load(str(raw), addfile=str(dyr), setup=False, no_output=True, default_config=True)
    if run == "fault":
        ss.add("Fault", dict(bus=2, tf=1.0, tc=1.1, xf=1e-4, rf=0.0))
    else:
        # The first line 1-2 of the file, the one gridfmu trips.
        k = next(i for i in range(ss.Line.n) if {ss.Line.bus1.v[i], ss.Line.bus2.v[i]} == {1, 2})
        ss.add("Toggle", dict(model="Line", dev=ss.Line.idx.v[k], t=1.0))
    ss.setup()
    assert ss.PFlow.run(), "ANDES power flow"
    ss.TDS.config.tf = stop
    ss.TDS.config.tstep = step
    ss.TDS.config.no_tqdm = 1
    ss.TDS.run()
    t = np.array(ss.dae.ts.t)
    buses = list(ss.Bus.idx.v)
    v = ss.dae.ts.y[:, ss.Bus.v.a]
    out = {}
    for name in ("GENROU", "GENCLS"):
        m = getattr(ss, name)
        for k in range(m.n):
            b = m.bus.v[k]
            out[f"G{b}.delta"] = ss.dae.ts.x[:, m.delta.a][:, k]
            out[f"G{b}.Vt"] = v[:, buses.index(b)]
            out[f"G{b}.Efd"] = ss.dae.ts.y[:, m.vf.a][:, k]
            out[f"G{b}.Tm"] = ss.dae.ts.y[:, m.tm.a][:, k]
    for name in ("IEEEST", "ST2CUT"):
        m = getattr(ss, name)
        if m.n:
            out["G1.Vs"] = ss.dae.ts.y[:, m.vsout.a][:, 0]
    return t, out


def gridfmu_run(raw: Path, dyr: Path, run: str, folder: Path, integrator_step=None, stop=STOP):
    scenario = folder / f"{run}.toml"
    head = f'name = "bench-{run}"\ndefault_stop = {stop}\n[[disturbances]]\n'
    if run == "fault":
        body = 'kind = "bus_fault"\nbus = 2\nfault = "three_phase"\nat = 1.0\nclear_at = 1.1\n'
    else:
        body = 'kind = "line_trip"\nfrom = 1\nto = 2\nat = 1.0\n'
    scenario.write_text(head + body)
    out = folder / f"{run}.csv"
    extra = [] if integrator_step is None else ["--integrator-step", repr(integrator_step)]
    p = subprocess.run(
        [gridfmu_bin(), "simulate", "--case", str(raw), "--dyr", str(dyr), "--scenario",
         str(scenario), "--step", repr(STEP), "--conventions", "andes", "--out", str(out), *extra],
        capture_output=True, text=True,
    )
    assert p.returncode == 0, p.stderr
    rows = list(csv.DictReader(out.open()))
    t = np.array([float(r["time"]) for r in rows])
    return t, {k: np.array([float(r[k]) for r in rows]) for k in rows[0] if k != "time"}


def differences(ta, a, tg, g, signals):
    keep = np.ones_like(tg, bool)
    for ev in (1.0, 1.1):
        keep &= np.abs(tg - ev) > 1e-6
    rel_a = np.interp(tg, ta, a["G1.delta"] - a["G3.delta"])
    rel_g = g["G1.delta"] - g["G3.delta"]
    d = {"delta": float(np.abs(rel_a - rel_g)[keep].max()),
         "Vt": float(np.abs(np.interp(tg, ta, a["G1.Vt"]) - g["G1.Vt"])[keep].max())}
    tol = {"delta": ANGLE_TOL, "Vt": VOLTAGE_TOL}
    for s in signals:
        ga = np.interp(tg, ta, a[f"G1.{s}"])
        d[s] = float(np.abs(ga - g[f"G1.{s}"])[keep].max())
        tol[s] = max(SIGNAL_REL * abs(g[f"G1.{s}"][0]), SIGNAL_ABS)
    return d, tol


CASES = [(m, r) for m in BENCHES for r in RUNS]


def params():
    out = []
    for m, r in CASES:
        marks = []
        if (m, r) in XFAIL:
            marks.append(pytest.mark.xfail(strict=True, reason=XFAIL[(m, r)]))
        out.append(pytest.param(m, r, id=f"{m}-{r}", marks=marks))
    return out


@pytest.mark.parametrize("model,run", params())
def test_bench_agrees_with_andes(model, run):
    signals = BENCHES[model][2]
    with tempfile.TemporaryDirectory() as d:
        folder = Path(d)
        raw, dyr = write_case(model, folder)
        ta, a = andes_run(raw, write_case(model, folder, for_andes=True)[1], run)
        assert ta[-1] >= STOP - 1e-9, "ANDES ran to the end"
        tg, g = gridfmu_run(raw, dyr, run, folder)
    assert tg[-1] == pytest.approx(STOP)
    diff, tol = differences(ta, a, tg, g, signals)
    RESULTS.append((model, run, diff, tol))
    over = {k: f"{v:.3e} > {tol[k]:.3e}" for k, v in diff.items() if v > tol[k]}
    assert not over, f"beyond tolerance: {over}"


FINE = 10  # the finer step of the step-error check: 1/2400 s
FINE_STOP = 2.0  # s: the limits act between 1.0 and 1.5 s
STEP_RESULTS = []


def sampled(tg, ta, a):
    return {k: np.interp(tg, ta, v) for k, v in a.items()}


@pytest.mark.skipif(
    not os.environ.get("GRIDFMU_ANDES_STEP_STUDY"),
    reason="a study of ANDES's own step error (about 2 min): set GRIDFMU_ANDES_STEP_STUDY=1; "
    "CI runs the benches and their strict xfails, not this",
)
@pytest.mark.parametrize("model,run", [pytest.param(m, r, id=f"{m}-{r}") for m, r in XFAIL])
def test_the_xfails_are_andes_step_error(model, run):
    """Where a bench is beyond a tolerance at 1/240 s: cutting the step to 1/2400 s moves ANDES's
    own solution by more than the tolerance in every signal that failed, gridfmu's by less than
    it (so at 1/240 s the reference does not resolve the comparison) except in the runs of
    GRIDFMU_STEP_LIMITED, where gridfmu's moves by more too; the difference between gridfmu at
    1/240 s and ANDES at 1/2400 s is measured and printed."""
    signals = BENCHES[model][2]
    with tempfile.TemporaryDirectory() as d:
        folder = Path(d)
        raw, dyr = write_case(model, folder)
        dyr_andes = write_case(model, folder, for_andes=True)[1]
        ta, a = andes_run(raw, dyr_andes, run, STEP, FINE_STOP)
        tf, af = andes_run(raw, dyr_andes, run, STEP / FINE, FINE_STOP)
        tg, g = gridfmu_run(raw, dyr, run, folder, None, FINE_STOP)
        _, gf = gridfmu_run(raw, dyr, run, folder, STEP / FINE, FINE_STOP)
    n = min(len(tg), len(gf["G1.delta"]))
    tg, g, gf = tg[:n], {k: v[:n] for k, v in g.items()}, {k: v[:n] for k, v in gf.items()}
    andes_moves, tol = differences(tf, af, tg, sampled(tg, ta, a), signals)
    gridfmu_moves, _ = differences(tg, gf, tg, g, signals)
    fine, _ = differences(tf, af, tg, g, signals)
    failed = XFAIL_SIGNALS[(model, run)]
    STEP_RESULTS.append((model, run, failed, andes_moves, gridfmu_moves, fine, tol))
    for s in failed:
        assert andes_moves[s] > tol[s], f"{s}: ANDES moves by {andes_moves[s]:.3e} only"
        if (model, run) in GRIDFMU_STEP_LIMITED:
            assert gridfmu_moves[s] > tol[s], f"{s}: gridfmu moves by {gridfmu_moves[s]:.3e} only"
        else:
            assert gridfmu_moves[s] < tol[s], f"{s}: gridfmu moves by {gridfmu_moves[s]:.3e}"


def teardown_module(module):
    print(f"\n\nOne-machine benches against ANDES 2.0 (1/240 s, {STOP} s, --conventions andes); "
          "max |difference| (tolerance)")
    print(f"{'model':<8} {'run':<6} {'Δδ rad':>9} {'ΔVt pu':>9} {'ΔEfd pu':>18} {'ΔTm pu':>18} "
          f"{'ΔVs pu':>18}")
    for m, r, d, tol in RESULTS:
        cols = [f"{d[k]:9.2e}" for k in ("delta", "Vt")]
        for s in ("Efd", "Tm", "Vs"):
            cols.append(f"{d[s]:9.2e} ({tol[s]:.1e})" if s in d else f"{'-':>18}")
        print(f"{m:<8} {r:<6} " + " ".join(cols))
    if STEP_RESULTS:
        print("\nStep error where a bench is beyond a tolerance (0-2 s): max |change| from 1/240 s "
              "to 1/2400 s of ANDES and of gridfmu, and |gridfmu(1/240) - ANDES(1/2400)|")
        print(f"{'model':<8} {'run':<6} {'signal':<6} {'ANDES moves':>12} {'gridfmu moves':>14} "
              f"{'fine diff':>10} {'tolerance':>10}")
        for m, r, failed, am, gm, fd, tol in STEP_RESULTS:
            for s in failed:
                print(f"{m:<8} {r:<6} {s:<6} {am[s]:12.2e} {gm[s]:14.2e} {fd[s]:10.2e} {tol[s]:10.2e}")
