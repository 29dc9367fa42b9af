"""One of the paper's experiments (Figs. 7-8: 2LG fault at the middle of line 5-6, configuration
`designed`) on the FMUs `gridfmu export` writes (the computed Design A and the plant side of
`designed`, the fault in the plant's event slots), run by a hand-written fmpy FMU2Slave master and by
`gridfmu cosim` with the same wiring, step and ordering (gridfmu's documented stepping rules, see
test_fmu2slave.py): every recorded signal agrees to |a - b| <= 1e-9 * max(1, |b|).
"""

import subprocess

import numpy as np
import pytest

from conftest import fmu2slave_master, run_cosim

STOP, H = 3.0, 0.005
WIRES = [("plant.G4.dVtr", "ctrl.G4.dVtr"), ("plant.G2.dOmega", "ctrl.G2.dOmega"),
         ("ctrl.G4.Vc", "plant.G4.Vc"), ("ctrl.G2.Vs", "plant.G2.Vs")]
RECORD = ["plant.G4.Vt", "plant.G2.Vt", "plant.G2.Q", "plant.G2.delta", "ctrl.G4.Vc", "ctrl.G2.Vs"]


@pytest.fixture(scope="module")
def pair(gridfmu_bin, tmp_path_factory):
    out = tmp_path_factory.mktemp("pair")
    p = subprocess.run([str(gridfmu_bin), "export", "--out", str(out), "--scenario", "line5-6-2lg"],
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    return {"plant": out / "NewEngland39.fmu", "ctrl": out / "RobustExcitation.fmu"}


@pytest.mark.parametrize("ordering", ["gauss-seidel", "jacobi"])
def test_the_2lg_experiment_in_fmpy_agrees_with_gridfmu(gridfmu_bin, pair, unzipped, tmp_path,
                                                        ordering, figures):
    # The order of the --fmu options of run_cosim (dict order): plant, then ctrl.
    py = fmu2slave_master(unzipped, pair, WIRES, RECORD, STOP, H, ordering)
    gr = run_cosim(gridfmu_bin, pair, STOP, H, tmp_path, connect=WIRES, record=RECORD,
                   ordering=ordering, timeout=300)
    assert len(py["time"]) == len(gr["time"])
    worst = 0.0
    for sig in RECORD:
        a, b = py[sig], gr[sig]
        worst = max(worst, float(np.max(np.abs(a - b) / np.maximum(1.0, np.abs(b)))))
    figures(f"2LG experiment, fmpy FMU2Slave vs gridfmu ({ordering})", f"{worst:.2e} relative")
    assert worst <= 1e-9, worst
    # The fault is really there: G2's voltage dips during it, and the controller acts.
    vt = py["plant.G2.Vt"]
    assert vt.min() < 0.9 * vt[0]
    assert np.abs(py["ctrl.G4.Vc"]).max() > 1e-4
