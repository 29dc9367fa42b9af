"""Trajectories of imported grids (`gridfmu simulate --case FILE.raw --dyr FILE.dyr`) against
ANDES's on the same files.

The cases are ANDES's own, read from the installed package (never copied: ANDES is GPL), with
ANDES's `Toggle` event records left out (gridfmu ignores them with a note; here they are removed
from a copy handed to ANDES). Disturbance: a 3-phase bus fault, impedance j1e-4 pu, from 1.0 to
1.1 s; 10 s; ANDES's implicit trapezoidal method at a 1/240-s step, gridfmu's RK4 at the same
step, both recording every step.

Stated tolerances (issue 25): every machine's rotor angle relative to the first machine within
0.01 rad of ANDES's at every output instant; terminal voltages within 0.005 pu at every instant
but the two discontinuities (t = 1.0 and 1.1 s exactly, where the two tools record opposite
sides of the jump). Run with `--conventions andes` (where the published definitions of PSS/E and
ANDES differ, ANDES's: the torque is the governor's power; EXDC2's limits constant). The default,
PSS/E's conventions, is measured against ANDES too and printed, not asserted (docs/cases.md).

Models none of ANDES's cases has are run on kundur_full.dyr with its records rewritten (EXDC2 as
ESDC2A, an ST4B record as ESST4B: asserted as above; GENROU as GENSAL: measured, not asserted,
since ANDES runs GENSAL records as GENROU).

Run: GRIDFMU_BIN=target/release/gridfmu python -m pytest validation/test_import_dynamics.py -s
"""

import csv
import math
import os
import re
import subprocess
import tempfile
from pathlib import Path

import numpy as np
import pytest

andes = pytest.importorskip("andes")

CASES = Path(andes.__file__).parent / "cases"
STEP = 1.0 / 240.0
ANGLE_TOL = 0.01  # rad
VOLTAGE_TOL = 0.005  # pu
# (raw, dyr, faulted bus)
RUNS = [
    ("kundur/kundur.raw", "kundur/kundur_full.dyr", 7),
    ("kundur/kundur.raw", "kundur/kundur_gencls.dyr", 8),
    ("ieee14/ieee14.raw", "ieee14/ieee14.dyr", 9),
    ("npcc/npcc.raw", "npcc/npcc_full.dyr", 10),
]
# ANDES's kundur_full.dyr with its EXDC2 records replaced (model, replacement record values or
# None to keep EXDC2's 16 values under the new name): ESDC2A reads EXDC2's record; ESST4B a
# typical ST4B record with an integral inner loop (KIM > 0, where ANDES's and PSS/E's
# initialisations coincide, docs/cases.md). ESDC1A is not compared: ANDES 2.0.0 does not
# initialise it on this case (an IndexError in its limit adjustment, andes/core/discrete.py).
ST4B = "0.02 3.15 3.15 5.0 -0.87 0.02 1.0 2.0 1.0 -0.87 1.0 6.5 0.0 8.41 0.08 0.0 0.0"
DERIVED = [("ESDC2A", None), ("ESST4B", ST4B)]
RESULTS = []


def gridfmu_bin():
    b = os.environ.get("GRIDFMU_BIN")
    if not b:
        pytest.skip("GRIDFMU_BIN is not set")
    return b


def without_toggles(dyr: Path, folder: Path) -> Path:
    text = dyr.read_text()
    records = re.split(r"(?<=/)", text)
    out = folder / dyr.name
    out.write_text("".join(r for r in records if "toggle" not in r.lower()))
    return out


def andes_run(raw: Path, dyr: Path, bus: int):
    andes.config_logger(stream_level=40)
    ss = andes.load(str(raw), addfile=str(dyr), setup=False, no_output=True, default_config=True)
    ss.add("Fault", dict(bus=bus, tf=1.0, tc=1.1, xf=1e-4, rf=0.0))
    ss.setup()
    assert ss.PFlow.run(), "ANDES power flow"
    ss.TDS.config.tf = 10.0
    ss.TDS.config.tstep = STEP
    ss.TDS.config.no_tqdm = 1
    ss.TDS.run()
    t = np.array(ss.dae.ts.t)
    buses = list(ss.Bus.idx.v)
    v = ss.dae.ts.y[:, ss.Bus.v.a]
    out = {}
    machines = [(getattr(ss, n), k) for n in ("GENROU", "GENCLS") for k in range(getattr(ss, n).n)]
    per_bus = {}
    for m, k in machines:
        per_bus[m.bus.v[k]] = per_bus.get(m.bus.v[k], 0) + 1
    for m, k in machines:
        b = m.bus.v[k]
        # gridfmu's names: G<bus>, or G<bus>_<id> where a bus has more than one machine.
        sid = m.subidx.v[k]
        sid = str(int(sid)) if isinstance(sid, (int, float)) and float(sid).is_integer() else str(sid).strip()
        name = f"G{b}" if per_bus[b] == 1 else f"G{b}_{sid}"
        out[f"{name}.delta"] = ss.dae.ts.x[:, m.delta.a][:, k]
        out[f"{name}.Vt"] = v[:, buses.index(b)]
    return t, out


def gridfmu_run(raw: Path, dyr: Path, bus: int, conventions: str, folder: Path):
    scenario = folder / "fault.toml"
    scenario.write_text(
        f'name = "bus{bus}-3ph"\ndefault_stop = 10.0\n[[disturbances]]\nkind = "bus_fault"\n'
        f'bus = {bus}\nfault = "three_phase"\nat = 1.0\nclear_at = 1.1\n'
    )
    out = folder / f"{conventions}.csv"
    subprocess.run(
        [gridfmu_bin(), "simulate", "--case", str(raw), "--dyr", str(dyr), "--scenario",
         str(scenario), "--step", repr(STEP), "--conventions", conventions, "--out", str(out)],
        check=True, capture_output=True, text=True,
    )
    rows = list(csv.DictReader(out.open()))
    t = np.array([float(r["time"]) for r in rows])
    return t, {k: np.array([float(r[k]) for r in rows]) for k in rows[0] if k != "time"}


def differences(ta, a, tg, g):
    gens = sorted({k.split(".")[0] for k in a}, key=lambda s: [int(p) for p in re.findall(r"\d+", s)])
    ref = gens[0]
    assert set(f"{x}.delta" for x in gens) <= set(g), "gridfmu names every machine G<bus>"
    keep = np.ones_like(tg, bool)
    for ev in (1.0, 1.1):
        keep &= np.abs(tg - ev) > 1e-6
    da = np.interp(tg, ta, a[f"{ref}.delta"])
    worst_angle, worst_v = 0.0, 0.0
    for x in gens:
        rel_a = np.interp(tg, ta, a[f"{x}.delta"]) - da
        rel_g = g[f"{x}.delta"] - g[f"{ref}.delta"]
        worst_angle = max(worst_angle, float(np.abs(rel_a - rel_g).max()))
        dv = np.abs(np.interp(tg, ta, a[f"{x}.Vt"]) - g[f"{x}.Vt"])[keep]
        worst_v = max(worst_v, float(dv.max()))
    return len(gens), worst_angle, worst_v


@pytest.mark.parametrize("raw,dyr,bus", RUNS, ids=[f"{r[1]}@{r[2]}" for r in RUNS])
def test_trajectories_agree_with_andes(raw, dyr, bus):
    with tempfile.TemporaryDirectory() as d:
        folder = Path(d)
        dyr_copy = without_toggles(CASES / dyr, folder)
        ta, a = andes_run(CASES / raw, dyr_copy, bus)
        assert ta[-1] >= 10.0 - 1e-9, "ANDES ran to 10 s"
        # gridfmu reads the original file (its Toggle records are ignored with a note).
        tg, g = gridfmu_run(CASES / raw, CASES / dyr, bus, "andes", folder)
        n, angle, volt = differences(ta, a, tg, g)
        _, angle_p, volt_p = differences(ta, a, tg, gridfmu_run(CASES / raw, CASES / dyr, bus, "psse", folder)[1])
    RESULTS.append((dyr, bus, n, angle, volt, angle_p, volt_p))
    assert tg[-1] == pytest.approx(10.0)
    assert angle <= ANGLE_TOL, f"max |Δδ_rel| {angle:.3e} rad"
    assert volt <= VOLTAGE_TOL, f"max |ΔVt| {volt:.3e} pu"


def with_exciter(dyr: Path, model: str, values, folder: Path) -> Path:
    text = dyr.read_text()

    def swap(m):
        body = m.group(1) if values is None else f" {values} "
        return f"'{model}' 1 {body}/"

    out = folder / f"kundur_{model.lower()}.dyr"
    out.write_text(re.sub(r"'EXDC2 ?'\s+1\s+([^/]*)/", swap, text))
    return out


@pytest.mark.parametrize("model,values", DERIVED, ids=[d[0] for d in DERIVED])
def test_new_exciters_agree_with_andes_on_kundur(model, values):
    raw, bus = CASES / "kundur/kundur.raw", 7
    with tempfile.TemporaryDirectory() as d:
        folder = Path(d)
        dyr = with_exciter(without_toggles(CASES / "kundur/kundur_full.dyr", folder), model, values, folder)
        assert dyr.read_text().count(f"'{model}'") == 4
        ta, a = andes_run(raw, dyr, bus)
        assert ta[-1] >= 10.0 - 1e-9, "ANDES ran to 10 s"
        tg, g = gridfmu_run(raw, dyr, bus, "andes", folder)
        n, angle, volt = differences(ta, a, tg, g)
        _, angle_p, volt_p = differences(ta, a, tg, gridfmu_run(raw, dyr, bus, "psse", folder)[1])
    RESULTS.append((f"kundur_full, {model}", bus, n, angle, volt, angle_p, volt_p))
    assert angle <= ANGLE_TOL, f"max |Δδ_rel| {angle:.3e} rad"
    assert volt <= VOLTAGE_TOL, f"max |ΔVt| {volt:.3e} pu"


def with_gensal(dyr: Path, folder: Path) -> Path:
    """kundur_full.dyr with each GENROU record as the GENSAL of the same data (T'q0, X'q
    dropped; kundur's machines are unsaturated)."""

    def swap(m):
        v = m.group(1).split()
        keep = [v[0], v[1], v[3], v[4], v[5], v[6], v[7], v[8], v[10], v[11], v[12], v[13]]
        return "'GENSAL' 1 " + " ".join(keep) + " /"

    out = folder / "kundur_gensal.dyr"
    out.write_text(re.sub(r"'GENROU'\s+1\s+([^/]*)/", swap, dyr.read_text()))
    return out


def test_gensal_against_andes_reading_it_as_genrou():
    """Measured, not asserted: ANDES has no GENSAL and runs the record as a GENROU with
    X'q = X'd, T'q0 = T'd0 (a q-axis transient circuit GENSAL has not); gridfmu runs PSS/E's
    GENSAL. The same unsaturated steady state; the difference is the q-axis dynamics."""
    raw, bus = CASES / "kundur/kundur.raw", 7
    with tempfile.TemporaryDirectory() as d:
        folder = Path(d)
        dyr = with_gensal(without_toggles(CASES / "kundur/kundur_full.dyr", folder), folder)
        assert dyr.read_text().count("'GENSAL'") == 4
        ta, a = andes_run(raw, dyr, bus)
        tg, g = gridfmu_run(raw, dyr, bus, "andes", folder)
        n, angle, volt = differences(ta, a, tg, g)
        _, angle_p, volt_p = differences(ta, a, tg, gridfmu_run(raw, dyr, bus, "psse", folder)[1])
    RESULTS.append(("kundur_full, GENSAL (not a tie)", bus, n, angle, volt, angle_p, volt_p))
    assert tg[-1] == pytest.approx(10.0)
    # At rest before the fault: the same steady state.
    before = tg < 1.0 - 1e-6
    for x in g:
        if x.endswith(".Vt"):
            assert np.abs(np.interp(tg[before], ta, a[x]) - g[x][before]).max() < 1e-4, x


def teardown_module(module):
    print("\n\ngridfmu simulate against ANDES 2.0 (3-phase bus fault 1.0-1.1 s, j1e-4 pu, 1/240 s, 10 s)")
    print(f"{'case':<28} {'bus':>4} {'machines':>8} {'andes: |Δδ| rad':>16} {'|ΔVt| pu':>9} {'psse: |Δδ| rad':>15} {'|ΔVt| pu':>9}")
    for dyr, bus, n, a, v, ap, vp in RESULTS:
        print(f"{dyr:<28} {bus:>4} {n:>8} {a:16.2e} {v:9.2e} {ap:15.2e} {vp:9.2e}")


def andes_spread(raw: Path, dyr: Path, bus: int, clear_at: float, tf: float) -> float:
    """Largest rotor-angle spread (rad) over ANDES's run of a bus fault from 1.0 s to `clear_at`."""
    andes.config_logger(stream_level=40)
    ss = andes.load(str(raw), addfile=str(dyr), setup=False, no_output=True, default_config=True)
    ss.add("Fault", dict(bus=bus, tf=1.0, tc=clear_at, xf=1e-4, rf=0.0))
    ss.setup()
    assert ss.PFlow.run()
    ss.TDS.config.tf = tf
    ss.TDS.config.tstep = STEP
    ss.TDS.config.no_tqdm = 1
    ss.TDS.run()
    d = ss.dae.ts.x[:, ss.GENROU.delta.a]
    return float((d.max(axis=1) - d.min(axis=1)).max())


def test_cct_of_a_bus_fault_brackets_andes_verdicts():
    """`gridfmu cct` on kundur (bus 7), ANDES's conventions: ANDES rides through the largest
    clearing time gridfmu found stable (angle spread below π, gridfmu's criterion). At the
    smallest gridfmu found unstable, 5 ms later, ANDES still rides through (measured 173°): its
    boundary lies later, by the amount docs/cases.md gives; printed, not asserted."""
    with tempfile.TemporaryDirectory() as d:
        folder = Path(d)
        raw, dyr = CASES / "kundur/kundur.raw", CASES / "kundur/kundur_full.dyr"
        subprocess.run(
            [gridfmu_bin(), "cct", "--case", str(raw), "--dyr", str(dyr), "--lines", "none",
             "--buses", "7", "--conventions", "andes", "--window", "5", "--out", str(folder)],
            check=True, capture_output=True, text=True,
        )
        row = next(csv.DictReader((folder / "cct.csv").open()))
        assert row["bound"] == "ok", row
        lower, upper = float(row["lower_s"]), float(row["upper_s"])
        assert upper - lower == pytest.approx(0.005)
        dyr_copy = without_toggles(dyr, folder)
        stable = andes_spread(raw, dyr_copy, 7, 1.0 + lower, 1.0 + lower + 5.0)
        unstable = andes_spread(raw, dyr_copy, 7, 1.0 + upper, 1.0 + upper + 5.0)
    print(f"\nkundur bus 7: gridfmu CCT in [{lower:.3f}, {upper:.3f}) s; ANDES angle spread "
          f"{math.degrees(stable):.1f}° at {lower:.3f} s, {math.degrees(unstable):.1f}° at {upper:.3f} s")
    assert stable < math.pi, f"ANDES loses synchronism at gridfmu's stable {lower} s"
    assert stable < unstable, "a longer fault swings further"
