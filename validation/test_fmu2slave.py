"""Closed loop RobustExcitation <-> FirstOrderLag (C FMU), three independent ways:

1. a hand-written fmpy FMU2Slave master, written to gridfmu's documented ordering:
   instances step in the order of the --fmu options; Gauss-Seidel sets each FMU's inputs from the
   latest outputs just before it steps and reads its outputs right after; Jacobi sets every input
   from the previous point's outputs, steps all, reads all; after each communication point every
   input is set again before recording; one output exchange after initialisation; points
   t_k = k*H and a constant step H (the last step STOP - t);
2. `gridfmu cosim` with the same wiring, ordering and step;
3. a numpy recursion of the same sampled-data loop (exact ZOH of dx_k/dt = -k x_k + dVtr and of
   dy/dt = (K u - y)/T), which needs no FMU at all.

Wiring: lag.u <- ctrl.G4.Vc, ctrl.G4.dVtr <- lag.y; lag K = -0.5, y0 = 0.05; 5 s at 1 ms.
"""

import math

import numpy as np
import pytest

from conftest import fmu2slave_master, run_cosim

STOP, H = 5.0, 1e-3
LAG_K, LAG_Y0, LAG_T = -0.5, 0.05, 0.5
RECORD = ["ctrl.G4.Vc", "ctrl.G2.Vs", "lag.y", "lag.steps"]
WIRES = [("ctrl.G4.Vc", "lag.u"), ("lag.y", "ctrl.G4.dVtr")]


def python_master(unzipped, ctrl_fmu, lag_fmu, ordering):
    """The hand-written FMU2Slave master (conftest.fmu2slave_master). Returns {signal: np.array}."""
    return fmu2slave_master(unzipped, {"ctrl": ctrl_fmu, "lag": lag_fmu}, WIRES, RECORD, STOP, H,
                            ordering, params={"lag.K": LAG_K, "lag.y0": LAG_Y0})


def numpy_reference(ordering):
    """The same loop, by the exact ZOH recursions (Vc within its limits throughout)."""
    ks = np.arange(1.0, 8.0)
    n = max(1, math.ceil(STOP / H - 1e-9))
    x = np.zeros(7)
    y = LAG_Y0
    vc = 0.0
    ex = np.exp(-ks * H)
    ey = math.exp(-H / LAG_T)
    vcs, ys = [vc], [y]
    for _ in range(n):
        vc_prev = vc
        x = x * ex + (1.0 - ex) / ks * y
        vc = float(np.clip(x.sum(), -0.5, 0.5))
        u = vc if ordering == "gauss-seidel" else vc_prev
        y = LAG_K * u + (y - LAG_K * u) * ey
        vcs.append(vc)
        ys.append(y)
    return np.array(vcs), np.array(ys)


def gridfmu_run(gridfmu_bin, ctrl_fmu, lag_fmu, tmp_path, ordering):
    return run_cosim(gridfmu_bin, {"ctrl": ctrl_fmu, "lag": lag_fmu}, STOP, H, tmp_path,
                     connect=WIRES, params={"lag.K": LAG_K, "lag.y0": LAG_Y0},
                     record=RECORD, ordering=ordering)


@pytest.mark.parametrize("ordering", ["gauss-seidel", "jacobi"])
def test_closed_loop_fmpy_vs_gridfmu(gridfmu_bin, ctrl_fmu, lag_fmu, unzipped, tmp_path,
                                     ordering, figures):
    py = python_master(unzipped, ctrl_fmu, lag_fmu, ordering)
    gf = gridfmu_run(gridfmu_bin, ctrl_fmu, lag_fmu, tmp_path, ordering)
    n = round(STOP / H) + 1
    assert len(py["time"]) == n and len(gf["time"]) == n
    assert np.array_equal(py["time"], gf["time"])
    # the loop did something: y left y0, Vc moved, and the lag counted its steps
    assert np.ptp(gf["ctrl.G4.Vc"]) > 0.02 and np.ptp(gf["lag.y"]) > 0.02
    assert np.array_equal(gf["lag.steps"], np.arange(n, dtype=float))
    worst, identical = 0.0, True
    for sig in RECORD:
        a, b = py[sig], gf[sig]
        d = np.abs(a - b)
        worst = max(worst, float(d.max()))
        identical &= bool(np.array_equal(a, b))
        bad = np.nonzero(d > 1e-9 * np.maximum(1.0, np.abs(b)))[0]
        assert bad.size == 0, (f"{sig}: {bad.size} samples disagree, first at t={gf['time'][bad[0]]}: "
                               f"fmpy {a[bad[0]]!r} vs gridfmu {b[bad[0]]!r}")
    figures(f"closed loop {ordering}: max |fmpy master - gridfmu cosim|", worst)
    figures(f"closed loop {ordering}: bit-identical", identical)


@pytest.mark.parametrize("ordering", ["gauss-seidel", "jacobi"])
def test_closed_loop_numpy_reference(gridfmu_bin, ctrl_fmu, lag_fmu, tmp_path, ordering, figures):
    gf = gridfmu_run(gridfmu_bin, ctrl_fmu, lag_fmu, tmp_path, ordering)
    vc, y = numpy_reference(ordering)
    assert np.max(np.abs(vc)) < 0.5  # no limiting in this run, so the recursion is the answer
    e = max(np.max(np.abs(gf["ctrl.G4.Vc"] - vc)), np.max(np.abs(gf["lag.y"] - y)))
    figures(f"closed loop {ordering}: max |gridfmu - numpy ZOH recursion|", e)
    assert e <= 1e-9
    assert np.all(gf["ctrl.G2.Vs"] == 0.0)  # dOmega is not driven


def test_orderings_differ(gridfmu_bin, ctrl_fmu, lag_fmu, tmp_path):
    """Gauss-Seidel and Jacobi are really different schemes (guards against a no-op option)."""
    gs = gridfmu_run(gridfmu_bin, ctrl_fmu, lag_fmu, tmp_path, "gauss-seidel")
    ja = gridfmu_run(gridfmu_bin, ctrl_fmu, lag_fmu, tmp_path, "jacobi")
    d = np.max(np.abs(gs["lag.y"] - ja["lag.y"]))
    assert 1e-7 < d < 1e-2
