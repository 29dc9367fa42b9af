"""One of the paper's experiments (Figs. 7-8: 2LG fault at the middle of line 5-6, configuration
`designed`) on the FMUs `gridfmu export` writes (the computed Design A and the plant side of
`designed`, the fault in the plant's event slots), run by a hand-written fmpy FMU2Slave master and by
`gridfmu cosim` with the same wiring, step and ordering (gridfmu's documented stepping rules, see
test_fmu2slave.py): every recorded signal agrees to |a - b| <= 1e-9 * max(1, |b|).
"""

import math
import subprocess

import numpy as np
import pytest

from conftest import new_slave, run_cosim, vrefs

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


def fmpy_master(unzipped, fmus, ordering):
    insts = []
    for name in ("plant", "ctrl"):  # the order of the --fmu options below
        s, md = new_slave(unzipped, fmus[name], name)
        insts.append((name, s, vrefs(md)))
    idx = {n: i for i, (n, _, _) in enumerate(insts)}

    def ref(sig):
        inst, var = sig.split(".", 1)
        return idx[inst], insts[idx[inst]][2][var]

    wires = [(ref(a), ref(b)) for a, b in WIRES]
    n = len(insts)
    out_vrs = [[] for _ in range(n)]
    for (si, svr), _ in wires:
        if svr not in out_vrs[si]:
            out_vrs[si].append(svr)
    in_of = [[(dvr, (si, svr)) for (si, svr), (di, dvr) in wires if di == i] for i in range(n)]
    out = [dict() for _ in range(n)]

    def read_outputs(i):
        out[i].update(zip(out_vrs[i], insts[i][1].getReal(out_vrs[i])))

    def set_inputs(i):
        if in_of[i]:
            insts[i][1].setReal([d for d, _ in in_of[i]], [out[si][svr] for _, (si, svr) in in_of[i]])

    rec = [ref(s) for s in RECORD]
    rows = []

    def sample(t):
        rows.append([t] + [insts[i][1].getReal([vr])[0] for i, vr in rec])

    try:
        for _, s, _ in insts:
            s.setupExperiment(startTime=0.0, stopTime=STOP)
        for _, s, _ in insts:
            s.enterInitializationMode()
        for _, s, _ in insts:
            s.exitInitializationMode()
        for i in range(n):
            read_outputs(i)
        for i in range(n):
            set_inputs(i)
        sample(0.0)
        n_steps = max(1, math.ceil(STOP / H - 1e-9))
        t = 0.0
        for k in range(n_steps):
            t_next = STOP if k + 1 == n_steps else (k + 1) * H
            h = STOP - t if k + 1 == n_steps else H
            if ordering == "jacobi":
                for i in range(n):
                    set_inputs(i)
            for i in range(n):
                if ordering == "gauss-seidel":
                    set_inputs(i)
                insts[i][1].doStep(t, h)
                if ordering == "gauss-seidel":
                    read_outputs(i)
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
    return {c: a[:, j] for j, c in enumerate(["time"] + RECORD)}


@pytest.mark.parametrize("ordering", ["gauss-seidel", "jacobi"])
def test_the_2lg_experiment_in_fmpy_agrees_with_gridfmu(gridfmu_bin, pair, unzipped, tmp_path,
                                                        ordering, figures):
    py = fmpy_master(unzipped, pair, ordering)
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
