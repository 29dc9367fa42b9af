"""The paper's four experiments (Figs. 5-12) on the FMUs `gridfmu export` writes, run by a
hand-written fmpy FMU2Slave master and by `gridfmu cosim` with the same wiring, step and ordering
(gridfmu's documented stepping rules, see test_fmu2slave.py): every recorded signal agrees to
|a - b| <= 1e-9 * max(1, |b|), and a run that loses synchronism (fmi2Discard) ends at the same
time in both.

The runs are those of `gridfmu reproduce` (section 6), at their full length: the stop time is the
scenario's, read from the DefaultExperiment of the SSP package the export writes beside the FMUs,
and so is the wiring (connections and parameter bindings: gridfmu's `studies::pairs::pairing`).
Each configuration's FMUs: the plant side of `designed` (G4 `external_vc`, G2's PSS outside) with
RobustExcitation.fmu of Design A (`designed`) or of Design B (`design-b`); the plant side of `vc`
(G4 `external_vc`, G2 without PSS) with Design A and enablePss = false (`vc`); the plant side
`baseline-fmu` with Ieee421Baseline.fmu (`baseline`); the plant side of `designed` with the
enhanced controller's RobustExcitation.fmu (`enhanced`, beyond the paper's runs).
"""

import subprocess

import numpy as np
import pytest

from conftest import fmu2slave_master, pair_wiring, run_cosim, ssp_stop_time

H = 0.005
PLANT = ["plant.G4.Vt", "plant.G4.P", "plant.G2.Vt", "plant.G2.Q", "plant.G2.delta",
         "plant.G4.delta", "plant.G5.delta"]
# (scenario, configuration) of the paper's figures, as in crates/studies/src/experiments.rs
RUNS = [("line16-19-3ph", "designed"), ("line16-19-3ph", "vc"),
        ("line5-6-2lg", "designed"), ("line5-6-2lg", "vc"),
        ("bus20-load-step", "designed"), ("bus20-load-step", "design-b"),
        ("bus20-3ph", "designed"), ("bus20-3ph", "baseline"),
        # The enhanced controller (its Vc has a direct term on dVtr, its supervision and
        # integral states are inside the FMU): the same pair's wiring.
        ("line16-19-3ph", "enhanced"), ("bus20-load-step", "enhanced")]


@pytest.fixture(scope="module")
def exports(gridfmu_bin, design_file, tmp_path_factory):
    """(scenario, plant-config, order) -> export folder, each exported once."""
    cache = {}

    def get(scenario, plant_config="designed", order="A"):
        key = (scenario, plant_config, order)
        if key not in cache:
            out = tmp_path_factory.mktemp(f"{scenario}-{plant_config}-{order}")
            p = subprocess.run([str(gridfmu_bin), "export", "--out", str(out), "--scenario",
                                scenario, "--plant-config", plant_config,
                                "--design", str(design_file(order))],
                               capture_output=True, text=True, timeout=300)
            assert p.returncode == 0, p.stderr
            cache[key] = out
        return cache[key]

    return get


def setup(exports, scenario, config):
    """The FMUs, the wiring (connections and parameters, from the SSD the export writes), the
    signals to record and the stop time of one run."""
    if config == "baseline":
        d = exports(scenario, "baseline-fmu")
        ssp = d / "NewEngland39_Ieee421Baseline.ssp"
        wires, params = pair_wiring(ssp)
        return ({"plant": d / "NewEngland39.fmu", "base": d / "Ieee421Baseline.fmu"}, wires,
                PLANT + ["base.G4.dEfd", "base.G2.Vs"], params, ssp_stop_time(ssp))
    # `vc`: its own export, whose SSD binds enablePss = false.
    d = exports(scenario, "vc" if config == "vc" else "designed",
                {"design-b": "B", "enhanced": "enhanced"}.get(config, "A"))
    ssp = d / "NewEngland39_RobustExcitation.ssp"
    wires, params = pair_wiring(ssp)
    return ({"plant": d / "NewEngland39.fmu", "ctrl": d / "RobustExcitation.fmu"}, wires,
            PLANT + ["ctrl.G4.Vc", "ctrl.G2.Vs"], params, ssp_stop_time(ssp))


@pytest.mark.parametrize("ordering", ["gauss-seidel", "jacobi"])
@pytest.mark.parametrize("scenario,config", RUNS)
def test_the_experiment_in_fmpy_agrees_with_gridfmu(gridfmu_bin, exports, unzipped, tmp_path,
                                                    scenario, config, ordering, figures):
    fmus, wires, record, params, stop = setup(exports, scenario, config)
    # The order of the --fmu options of run_cosim (dict order): plant, then the controller.
    py = fmu2slave_master(unzipped, fmus, wires, record, stop, H, ordering, params=params)
    cosim_params = {k: int(v) for k, v in params.items()}  # enablePss is a Boolean
    gr = run_cosim(gridfmu_bin, fmus, stop, H, tmp_path, connect=wires, record=record,
                   ordering=ordering, params=cosim_params, timeout=300)
    assert len(py["time"]) == len(gr["time"]), (py["ended"], gr["time"][-1])
    assert py["time"][-1] == gr["time"][-1]
    worst = 0.0
    for sig in record:
        a, b = py[sig], gr[sig]
        worst = max(worst, float(np.max(np.abs(a - b) / np.maximum(1.0, np.abs(b)))))
    end = f"rode through {stop:g} s" if py["ended"] is None \
        else f"lost synchronism at {py['ended'][1]:.3f} s"
    figures(f"{scenario} {config}, fmpy FMU2Slave vs gridfmu ({ordering}, {end})",
            f"{worst:.2e} relative")
    assert worst <= 1e-9, worst
    # The disturbance is really there, and the controller acts on it.
    vt = py["plant.G4.Vt"] if scenario != "line5-6-2lg" else py["plant.G2.Vt"]
    k1 = np.searchsorted(py["time"], 1.0)
    assert np.max(np.abs(vt[k1:] - vt[0])) > 5e-3
    ctrl_out = record[-2]
    assert np.abs(py[ctrl_out]).max() > 1e-5
