"""GridPlant.fmu, the plant FMU of an imported case (`gridfmu export --case FILE.raw --dyr
FILE.dyr`), on ANDES's ieee14 and kundur: fmpy validates both FMI 2.0 and FMI 3.0 FMUs with 0
problems; fmpy's simulate_fmu and `gridfmu cosim` run a 3-phase bus fault set through the event
slots' start values, and the trajectories equal `gridfmu simulate` on the same files within
1e-9 at every communication point (same integrator step, 1/240 s; communication step 6 of them).

The cases are ANDES's own, read from the installed package (never copied: ANDES is GPL); the
test is skipped when ANDES is not installed.

Run: GRIDFMU_BIN=target/release/gridfmu python -m pytest validation/test_grid_plant_fmu.py -s
"""

import csv
import subprocess
from pathlib import Path

import fmpy
import numpy as np
import pytest
from fmpy.validation import validate_fmu

from conftest import run_cosim

andes = pytest.importorskip("andes")

CASES = Path(andes.__file__).parent / "cases"
H_INT = 1.0 / 240.0
STEP = 6 * H_INT
STOP = 4.0
TOL = 1e-9
# (tag, raw, dyr, faulted bus)
RUNS = [
    ("ieee14", "ieee14/ieee14.raw", "ieee14/ieee14.dyr", 9),
    ("kundur", "kundur/kundur.raw", "kundur/kundur_full.dyr", 7),
]
FAULT_AT, CLEAR_AT = 1.0, 1.1


def _event_params(bus):
    return {"event[1].kind": 1, "event[1].bus": bus, "event[1].time": FAULT_AT,
            "event[1].clearTime": CLEAR_AT}


@pytest.fixture(scope="module", params=RUNS, ids=[r[0] for r in RUNS])
def exported(request, gridfmu_bin, tmp_path_factory):
    tag, raw, dyr, bus = request.param
    out = tmp_path_factory.mktemp(f"gridplant-{tag}")
    p = subprocess.run([str(gridfmu_bin), "export", "--case", str(CASES / raw), "--dyr",
                        str(CASES / dyr), "--out", str(out), "--fmi", "2,3"],
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    assert "GridPlant.fmu (FMI 2.0" in p.stdout and "fmi3/GridPlant.fmu (FMI 3.0" in p.stdout, \
        p.stdout
    return dict(tag=tag, raw=CASES / raw, dyr=CASES / dyr, bus=bus, out=out)


@pytest.fixture(scope="module")
def reference(exported, gridfmu_bin):
    """`gridfmu simulate` on the same files, the same fault: {name: array}, time included."""
    out = exported["out"]
    scenario = out / "fault.toml"
    scenario.write_text(
        f'name = "fault"\ndefault_stop = {STOP}\n[[disturbances]]\nkind = "bus_fault"\n'
        f'bus = {exported["bus"]}\nfault = "three_phase"\nat = {FAULT_AT}\n'
        f'clear_at = {CLEAR_AT}\n'
    )
    csv_path = out / "simulate.csv"
    subprocess.run(
        [str(gridfmu_bin), "simulate", "--case", str(exported["raw"]), "--dyr",
         str(exported["dyr"]), "--scenario", str(scenario), "--step", repr(STEP),
         "--integrator-step", repr(H_INT), "--bus-voltages", "--out", str(csv_path)],
        check=True, capture_output=True, text=True, timeout=300,
    )
    rows = list(csv.DictReader(csv_path.open()))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def _paths(exported):
    return [exported["out"] / "GridPlant.fmu", exported["out"] / "fmi3" / "GridPlant.fmu"]


def _outputs(path):
    md = fmpy.read_model_description(str(path))
    return [v.name for v in md.modelVariables
            if v.causality == "output" and v.type in ("Real", "Float64")]


def _simulate_name(name):
    """The column of `gridfmu simulate` an output is: G.VsTotal is its G.Vs (the input's name)."""
    return name[: -len(".VsTotal")] + ".Vs" if name.endswith(".VsTotal") else name


def _compare(t, columns, ref, figures, label):
    """Every instant of `t` found in the reference run; every column within TOL there."""
    worst, matched = 0.0, 0
    for k, tk in enumerate(t):
        j = np.flatnonzero(np.abs(ref["time"] - tk) < 1e-9)
        assert j.size == 1, f"{label}: t = {tk} is not an instant of gridfmu simulate"
        matched += 1
        for name, col in columns.items():
            worst = max(worst, abs(col[k] - ref[_simulate_name(name)][j[0]]))
    assert matched == len(t)
    figures(f"GridPlant vs simulate, {label} (max |diff|)", worst)
    assert worst < TOL, f"{label}: {worst}"


def test_fmpy_validates_the_fmi2_and_fmi3_fmus(exported):
    for path in _paths(exported):
        problems = validate_fmu(str(path))
        assert problems == [], (path, problems)
        md = fmpy.read_model_description(str(path))
        names = {v.name for v in md.modelVariables}
        assert {"lossOfSynchronism", "integratorStep", "event[1].kind"} <= names


def test_fmpy_runs_the_fault_as_gridfmu_simulate(exported, reference, figures):
    for path in _paths(exported):
        outs = _outputs(path)
        assert {_simulate_name(n) for n in outs} == set(reference) - {"time"}, \
            "the variables of the case"
        res = fmpy.simulate_fmu(str(path), start_time=0.0, stop_time=STOP, step_size=STEP,
                                output_interval=STEP, output=outs,
                                start_values=_event_params(exported["bus"]))
        t = np.asarray(res["time"], dtype=float)
        assert t[-1] == pytest.approx(STOP)
        cols = {n: np.asarray(res[n], dtype=float) for n in outs}
        g = outs[1]  # the first generator's omega: the fault swings it
        assert np.ptp(cols[g]) > 1e-4, g
        version = "3.0" if "fmi3" in str(path) else "2.0"
        _compare(t, cols, reference, figures, f"{exported['tag']} fmpy FMI {version}")


def test_gridfmu_cosim_runs_the_fault_as_gridfmu_simulate(exported, reference, gridfmu_bin,
                                                          tmp_path, figures):
    path = _paths(exported)[0]
    outs = _outputs(path)
    params = {f"plant.{k}": v for k, v in _event_params(exported["bus"]).items()}
    res = run_cosim(gridfmu_bin, {"plant": path}, STOP, STEP, tmp_path, params=params,
                    record=[f"plant.{n}" for n in outs], timeout=300)
    cols = {n: res[f"plant.{n}"] for n in outs}
    _compare(res["time"], cols, reference, figures, f"{exported['tag']} gridfmu cosim")
