"""FMI 3.0: `gridfmu export --fmi 2,3` writes FMI 3.0 co-simulation FMUs of the three models
(OUT/fmi3/) beside the FMI 2.0 ones, from the same variable tables and the same binaries (the
library exports both APIs). fmpy validates each with 0 problems and simulates it; a
hand-written fmpy FMU3Slave master runs the pairs of the paper's eight experiment runs (those
of test_experiment_fmpy.py: four disturbances, the designed controller, the voltage controller
alone, design B and the IEEE baseline) and writes the same numbers, bit for bit, as fmpy's
FMU2Slave master (conftest) on the FMI 2.0 pair of the same export (Gauss-Seidel; Jacobi too
for the line 5-6 fault).
"""
import math
import subprocess

import fmpy
import numpy as np
import pytest
from fmpy.validation import validate_fmu

from conftest import fmu2slave_master, pair_wiring, ssp_stop_time
from test_experiment_fmpy import PLANT, RUNS

MODELS = ["NewEngland39", "RobustExcitation", "Ieee421Baseline"]
H = 0.005


@pytest.fixture(scope="module")
def both(gridfmu_bin, design_file, tmp_path_factory):
    out = tmp_path_factory.mktemp("fmi3")
    p = subprocess.run([str(gridfmu_bin), "export", "--out", str(out), "--fmi", "2,3",
                        "--scenario", "line5-6-2lg", "--design", str(design_file("A"))],
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    for m in MODELS:
        assert f"fmi3/{m}.fmu (FMI 3.0" in p.stdout, p.stdout
    return out


@pytest.mark.parametrize("model", MODELS)
def test_fmpy_validates_and_simulates_each_fmi3_fmu(model, both, figures):
    path = both / "fmi3" / f"{model}.fmu"
    problems = validate_fmu(str(path))
    assert problems == [], problems
    md = fmpy.read_model_description(str(path))
    assert md.fmiVersion == "3.0"
    assert [v.name for v in md.modelVariables if v.causality == "independent"] == ["time"]
    # The same variables as the FMI 2.0 description, in the same order, after `time`, except
    # that the scalars X[i,j] of a matrix are FMI 3.0's one array variable X, whose start
    # values are theirs in row-major order.
    md2 = fmpy.read_model_description(str(both / f"{model}.fmu"))
    arrays = {v.name: v for v in md.modelVariables if v.dimensions}
    expected, elements = [], {}
    for v in md2.modelVariables:
        base = v.name.split("[")[0]
        if base in arrays:
            elements.setdefault(base, []).append(float(v.start))
            if base not in expected:
                expected.append(base)
        else:
            expected.append(v.name)
    assert [v.name for v in md.modelVariables[1:]] == expected
    if model == "RobustExcitation":
        assert sorted(arrays) == ["Ac", "Bc", "Cc"]
    for name, v in arrays.items():
        assert math.prod(d.start for d in v.dimensions) == len(elements[name]), name
        assert [float(x) for x in v.start.split()] == elements[name], name
    r3 = fmpy.simulate_fmu(str(path), stop_time=2.0, step_size=H, output_interval=H)
    r2 = fmpy.simulate_fmu(str(both / f"{model}.fmu"), stop_time=2.0, step_size=H,
                           output_interval=H)
    assert r3.dtype.names == r2.dtype.names
    worst = max(float(np.max(np.abs(r3[n].astype(float) - r2[n].astype(float))))
                for n in r3.dtype.names)
    figures(f"FMI 3.0 {model}.fmu alone in fmpy.simulate_fmu vs its FMI 2.0 twin (2 s)", worst)
    assert worst == 0.0, worst


def fmu3slave_master(fmus: dict, wires, record, stop, h_step, ordering, tmp_path, params=None):
    """conftest's FMU2Slave master, written for fmpy's FMU3Slave: the same ordering (Gauss-Seidel
    sets each FMU's inputs just before it steps and reads its outputs right after; Jacobi sets
    every input from the previous point's outputs), points t_k = k*H, every input set again
    before recording, `params` {"inst.var": value} set before initialisation, a stop on
    terminateSimulation."""
    from fmpy.fmi3 import FMU3Slave

    insts = []
    for name, path in fmus.items():
        d = tmp_path / name
        fmpy.extract(str(path), str(d))
        md = fmpy.read_model_description(str(path))
        s = FMU3Slave(guid=md.instantiationToken, unzipDirectory=str(d),
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        s.instantiate()
        insts.append((name, s, {v.name: v.valueReference for v in md.modelVariables}))
        for key, value in (params or {}).items():
            inst, var = key.split(".", 1)
            if inst != name:
                continue
            ty = next(v.type for v in md.modelVariables if v.name == var)
            vr = [insts[-1][2][var]]
            if ty == "Boolean":
                s.setBoolean(vr, [value != 0.0])
            elif ty == "Int32":
                s.setInt32(vr, [int(value)])
            else:
                s.setFloat64(vr, [value])
    idx = {name: i for i, (name, _, _) in enumerate(insts)}

    def ref(sig):
        inst, var = sig.split(".", 1)
        return idx[inst], insts[idx[inst]][2][var]

    wired = [(ref(a), ref(b)) for a, b in wires]
    n = len(insts)
    out_vrs = [[] for _ in range(n)]
    for (si, svr), _ in wired:
        if svr not in out_vrs[si]:
            out_vrs[si].append(svr)
    in_of = [[(dvr, (si, svr)) for (si, svr), (di, dvr) in wired if di == i] for i in range(n)]
    out = [dict() for _ in range(n)]

    def read_outputs(i):
        if out_vrs[i]:
            out[i].update(zip(out_vrs[i], insts[i][1].getFloat64(out_vrs[i])))

    def set_inputs(i):
        if in_of[i]:
            insts[i][1].setFloat64([d for d, _ in in_of[i]],
                                   [out[si][svr] for _, (si, svr) in in_of[i]])

    rec = [ref(sig) for sig in record]
    rows = []

    def sample(t):
        rows.append([t] + [insts[i][1].getFloat64([vr])[0] for i, vr in rec])

    try:
        for _, s, _ in insts:
            s.enterInitializationMode(startTime=0.0, stopTime=stop)
        for _, s, _ in insts:
            s.exitInitializationMode()
        for i in range(n):
            read_outputs(i)
        for i in range(n):
            set_inputs(i)
        sample(0.0)
        n_steps = max(1, math.ceil(stop / h_step - 1e-9))
        t = 0.0
        for k in range(n_steps):
            t_next = stop if k + 1 == n_steps else (k + 1) * h_step
            h = stop - t if k + 1 == n_steps else h_step
            if ordering == "jacobi":
                for i in range(n):
                    set_inputs(i)
            ended = False
            for i in range(n):
                if ordering == "gauss-seidel":
                    set_inputs(i)
                _event, terminate, _early, last = insts[i][1].doStep(t, h)
                if terminate:
                    sample(last)
                    ended = True
                    break
                if ordering == "gauss-seidel":
                    read_outputs(i)
            if ended:
                break
            if ordering == "jacobi":
                for i in range(n):
                    read_outputs(i)
            t = t_next
            for i in range(n):
                set_inputs(i)
            sample(t)
        for _, s, _ in insts:
            s.terminate()
    finally:
        for _, s, _ in insts:
            s.freeInstance()
    a = np.array(rows)
    return {c: a[:, j] for j, c in enumerate(["time"] + list(record))}


@pytest.fixture(scope="module")
def exports(gridfmu_bin, design_file, tmp_path_factory):
    """(scenario, plant-config, order) -> a folder exported with --fmi 2,3, each once."""
    cache = {}

    def get(scenario, plant_config, order):
        key = (scenario, plant_config, order)
        if key not in cache:
            out = tmp_path_factory.mktemp(f"fmi3-{scenario}-{plant_config}-{order}")
            p = subprocess.run([str(gridfmu_bin), "export", "--out", str(out), "--fmi", "2,3",
                                "--scenario", scenario, "--plant-config", plant_config,
                                "--design", str(design_file(order))],
                               capture_output=True, text=True, timeout=300)
            assert p.returncode == 0, p.stderr
            cache[key] = out
        return cache[key]

    return get


@pytest.mark.parametrize("scenario,config,ordering",
                         [(s, c, "gauss-seidel") for s, c in RUNS]
                         + [("line5-6-2lg", "designed", "jacobi")])
def test_the_fmi3_pair_runs_as_the_fmi2_pair(scenario, config, ordering, exports, unzipped,
                                             tmp_path, figures):
    # The runs of test_experiment_fmpy.py: `vc` binds enablePss = false in its SSD.
    plant_config = {"baseline": "baseline-fmu", "vc": "vc", "design-b": "designed"}.get(
        config, "designed")
    d = exports(scenario, plant_config, "B" if config == "design-b" else "A")
    other, ssp = (("base", "Ieee421Baseline"), "NewEngland39_Ieee421Baseline.ssp") \
        if config == "baseline" else (("ctrl", "RobustExcitation"),
                                      "NewEngland39_RobustExcitation.ssp")
    wires, params = pair_wiring(d / ssp)
    record = PLANT + ([f"{other[0]}.G4.dEfd", f"{other[0]}.G2.Vs"] if config == "baseline"
                      else [f"{other[0]}.G4.Vc", f"{other[0]}.G2.Vs"])
    stop = ssp_stop_time(d / ssp)
    fmi2 = fmu2slave_master(unzipped, {"plant": d / "NewEngland39.fmu",
                                       other[0]: d / f"{other[1]}.fmu"},
                            wires, record, stop, H, ordering, params)
    fmi3 = fmu3slave_master({"plant": d / "fmi3" / "NewEngland39.fmu",
                             other[0]: d / "fmi3" / f"{other[1]}.fmu"},
                            wires, record, stop, H, ordering, tmp_path, params)
    assert len(fmi3["time"]) == len(fmi2["time"]) == round(stop / H) + 1
    worst = max(float(np.max(np.abs(fmi3[s] - fmi2[s]))) for s in ["time"] + record)
    figures(f"FMI 3.0 pair (FMU3Slave) vs FMI 2.0 pair (FMU2Slave), {scenario} {config}, "
            f"{ordering}, {stop:g} s", worst)
    assert worst == 0.0, worst
    swing = float(np.ptp(fmi3["plant.G2.delta"]))
    assert swing > 1e-3, f"the disturbance shows in G2's rotor angle ({swing} rad)"
