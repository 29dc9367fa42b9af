"""NewEngland39.fmu, the reference plant, in fmpy: it runs standalone under `simulate_fmu` with a
disturbance set through its event-slot parameters, and fmpy's run agrees with gridfmu's master
on every output; loss of synchronism reaches fmpy as a terminated simulation, not a hang."""

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

from conftest import report, run_cosim

PLANT_FMU = "NewEngland39.fmu"

# A 3-phase fault at bus 16 from 0.5 s to 0.6 s, through the event slots (kind 1 = bus fault).
FAULT = {"event[1].kind": 1, "event[1].bus": 16, "event[1].time": 0.5, "event[1].clearTime": 0.6}
# Every generator on its AVR: avoids the open loop of `none` (the paper's unstable case).
SIGNALS = ["G4.Vt", "G4.P", "G2.delta", "G2.omega", "G9.Efd", "Bus16.Vm", "Bus20.Vm"]


@pytest.fixture(scope="module")
def plant_fmu(fmu_dir):
    p = fmu_dir / PLANT_FMU
    if not p.is_file():
        pytest.skip(f"{PLANT_FMU} not in {fmu_dir}")
    return p


def avr_everywhere(plant_fmu):
    md = read_model_description(str(plant_fmu))
    return {v.name: 1 for v in md.modelVariables if v.name.endswith(".excitationMode")}


def test_fmpy_and_gridfmu_master_agree_on_the_plant(plant_fmu, gridfmu_bin, tmp_path):
    params = {**avr_everywhere(plant_fmu), **FAULT}
    stop, step = 2.0, 0.01
    res = simulate_fmu(str(plant_fmu), start_time=0.0, stop_time=stop, output_interval=step,
                       start_values=params, output=SIGNALS, fmi_type="CoSimulation")
    ours = run_cosim(gridfmu_bin, {"plant": plant_fmu}, stop, step, tmp_path,
                     params={f"plant.{k}": v for k, v in params.items()},
                     record=[f"plant.{s}" for s in SIGNALS])
    assert len(res) == len(ours["time"]), (len(res), len(ours["time"]))
    np.testing.assert_allclose(res["time"], ours["time"], rtol=0, atol=1e-9)
    worst = 0.0
    for s in SIGNALS:
        a, b = res[s], ours[f"plant.{s}"]
        assert np.all(np.isfinite(a))
        worst = max(worst, float(np.max(np.abs(a - b) / np.maximum(1.0, np.abs(b)))))
    report("plant: max rel |fmpy simulate_fmu - gridfmu cosim|", worst)
    assert worst <= 1e-9
    # The fault is there: bus 16 collapses during it and recovers after.
    v16 = res["Bus16.Vm"]
    t = res["time"]
    assert v16[(t > 0.52) & (t < 0.58)].max() < 0.05
    assert v16[t > 1.5].min() > 0.9


def test_an_uncleared_fault_terminates_the_fmpy_run(plant_fmu):
    params = {**avr_everywhere(plant_fmu), **FAULT, "event[1].clearTime": 1000.0}
    res = simulate_fmu(str(plant_fmu), start_time=0.0, stop_time=20.0, output_interval=0.01,
                       start_values=params, output=["G2.delta", "lossOfSynchronism"],
                       fmi_type="CoSimulation")
    # fmpy stops at the discard (our FMU reports fmi2Terminated = true); outputs stay finite.
    assert res["time"][-1] < 20.0
    assert bool(res["lossOfSynchronism"][-1])
    assert np.all(np.isfinite(res["G2.delta"]))
    report("plant: uncleared bus-16 fault ends the run at t (s)", float(res["time"][-1]))
