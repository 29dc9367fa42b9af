"""Standalone runs of RobustExcitation.fmu against closed forms (independent of the FMU's code).

* fmpy.simulate_fmu driven by an input structured array (fmpy's master: inputs applied at t, then
  doStep(t, h), then outputs recorded at t + h with the inputs still held);
* gridfmu cosim driven by an input CSV (gridfmu's master: inputs for t set before recording at t);
* tunable parameters (limits, enable switches) changed mid-run by hand.

Closed forms (conftest.py): Vc(t) = sum_j A_j * sum_k (1 - exp(-k (t - t_j)))/k, clipped to
[VcMin, VcMax]; Vs(t) = sum_j B_j * s_pss(t - t_j) with s_pss from partial fractions, clipped.
The exact ZOH integration of the FMU means these hold at the communication points to rounding.
"""

import numpy as np
import pytest
from fmpy import simulate_fmu
from scipy import signal

from conftest import (PSS, VC_MAX, VC_MIN, VS_MAX, VS_MIN, new_slave, pss_feedthrough,
                      pss_unit_step, run_cosim, vc_unit_step, vrefs, write_input_csv)

H = 1e-3
TOL = 1e-9

# (time, dVtr level after, dOmega level after); levels are held until the next event
SMALL = dict(dvtr=[(0.2, 0.05), (1.5, -0.1)], domega=[(0.3, 1e-3), (1.0, -5e-4), (2.2, 0.0)])
LARGE = dict(dvtr=[(0.1, 0.3), (2.0, -0.3)], domega=[(0.3, 0.01), (1.0, -0.01)])
STOP = 3.0


def expected(t, events, unit_step, applied_at_event, lo, hi, h=H):
    """sum of level changes times the unit response; `applied_at_event`: whether the sample at the
    event time already sees the new input (gridfmu records after setting inputs; fmpy before)."""
    y = np.zeros_like(t)
    level = 0.0
    for te, new in events:
        a = new - level
        level = new
        tau = t - te
        on = tau > -h / 2 if applied_at_event else tau > h / 2
        tau = np.where(on, np.maximum(tau, 0.0), -1.0)
        y += a * unit_step(tau)
    return np.clip(y, lo, hi)


def structured_input(case):
    """fmpy input: duplicate time rows at each event make an exact step."""
    times = sorted({0.0, STOP} | {te for te, _ in case["dvtr"]} | {te for te, _ in case["domega"]})

    def level(events, t, after):
        v = 0.0
        for te, new in events:
            if te < t or (after and te == t):
                v = new
        return v

    rows = []
    for t in times:
        rows.append((t, level(case["dvtr"], t, False), level(case["domega"], t, False)))
        rows.append((t, level(case["dvtr"], t, True), level(case["domega"], t, True)))
    return np.array(rows, dtype=[("time", np.float64), ("G4.dVtr", np.float64),
                                 ("G2.dOmega", np.float64)])


def test_closed_forms_agree_with_scipy():
    """Check the oracle itself: closed forms vs scipy's exact ZOH discretisation of the tf."""
    K, Tw, T1, T2, T3, T4 = (PSS[k] for k in ("Kstab", "Tw", "T1", "T2", "T3", "T4"))
    num = np.polymul(np.polymul([K * Tw, 0.0], [T1, 1.0]), [T3, 1.0])
    den = np.polymul(np.polymul([Tw, 1.0], [T2, 1.0]), [T4, 1.0])
    n = 3000
    t = np.arange(n + 1) * H
    sysd = signal.cont2discrete(signal.tf2ss(num, den) + (), H, method="zoh")
    _, y = signal.dstep(sysd, n=n + 1)
    # dstep's sample k is the output at k*H with the input already 1 since 0 (feedthrough)
    assert np.max(np.abs(y[0].ravel() - pss_unit_step(t))) < 1e-9
    assert pss_unit_step(np.array([0.0]))[0] == pytest.approx(pss_feedthrough(), rel=1e-14)
    A = -np.diag(np.arange(1.0, 8.0))
    ss = signal.cont2discrete((A, np.ones((7, 1)), np.ones((1, 7)), np.zeros((1, 1))), H,
                              method="zoh")
    _, yv = signal.dstep(ss, n=n + 1)
    assert np.max(np.abs(yv[0].ravel() - vc_unit_step(t))) < 1e-9


@pytest.mark.parametrize("case_name", ["small", "large"])
def test_simulate_fmu_closed_form(ctrl_fmu, case_name, figures):
    case = SMALL if case_name == "small" else LARGE
    res = simulate_fmu(str(ctrl_fmu), start_time=0.0, stop_time=STOP, output_interval=H,
                       input=structured_input(case), output=["G4.Vc", "G2.Vs"])
    t = res["time"]
    assert len(t) == round(STOP / H) + 1
    assert np.max(np.abs(t - np.arange(len(t)) * H)) < 1e-12
    vc = expected(t, case["dvtr"], vc_unit_step, False, VC_MIN, VC_MAX)
    vs = expected(t, case["domega"], pss_unit_step, False, VS_MIN, VS_MAX)
    e_vc = np.max(np.abs(res["G4.Vc"] - vc))
    e_vs = np.max(np.abs(res["G2.Vs"] - vs))
    figures(f"simulate_fmu {case_name}: max |Vc - closed form|", e_vc)
    figures(f"simulate_fmu {case_name}: max |Vs - closed form|", e_vs)
    if case_name == "large":  # the limits were really reached
        assert np.isclose(vc.max(), VC_MAX) and np.isclose(vc.min(), VC_MIN)
        assert np.isclose(vs.max(), VS_MAX) and np.isclose(vs.min(), VS_MIN)
    else:
        assert 0.1 < np.max(np.abs(vc)) < VC_MAX and 0.02 < np.max(np.abs(vs)) < VS_MAX
    assert e_vc <= TOL, f"Vc off the closed form by {e_vc:.3e}"
    assert e_vs <= TOL, f"Vs off the closed form by {e_vs:.3e}"


@pytest.mark.parametrize("case_name", ["small", "large"])
def test_gridfmu_cosim_input_csv_closed_form(gridfmu_bin, ctrl_fmu, tmp_path, case_name, figures):
    case = SMALL if case_name == "small" else LARGE
    times = sorted({0.0} | {te for te, _ in case["dvtr"]} | {te for te, _ in case["domega"]})

    def level(events, t):
        v = 0.0
        for te, new in events:
            if te <= t:
                v = new
        return v

    inp = tmp_path / "in.csv"
    write_input_csv(inp, times, {"ctrl.G4.dVtr": [level(case["dvtr"], t) for t in times],
                                 "ctrl.G2.dOmega": [level(case["domega"], t) for t in times]})
    r = run_cosim(gridfmu_bin, {"ctrl": ctrl_fmu}, STOP, H, tmp_path, input_csv=inp,
                  record=["ctrl.G4.Vc", "ctrl.G2.Vs"])
    t = r["time"]
    assert len(t) == round(STOP / H) + 1
    vc = expected(t, case["dvtr"], vc_unit_step, True, VC_MIN, VC_MAX)
    vs = expected(t, case["domega"], pss_unit_step, True, VS_MIN, VS_MAX)
    e_vc = np.max(np.abs(r["ctrl.G4.Vc"] - vc))
    e_vs = np.max(np.abs(r["ctrl.G2.Vs"] - vs))
    figures(f"gridfmu cosim {case_name}: max |Vc - closed form|", e_vc)
    figures(f"gridfmu cosim {case_name}: max |Vs - closed form|", e_vs)
    assert e_vc <= TOL, f"Vc off the closed form by {e_vc:.3e}"
    assert e_vs <= TOL, f"Vs off the closed form by {e_vs:.3e}"


def _init(s, t0=0.0):
    s.setupExperiment(startTime=t0)
    s.enterInitializationMode()
    s.exitInitializationMode()


def test_feedthrough_visible_before_step(ctrl_fmu, unzipped):
    """Vs depends on G2.dOmega at the same instant: setReal then getReal shows D*dOmega."""
    s, md = new_slave(unzipped, ctrl_fmu, "ft")
    vr = vrefs(md)
    try:
        _init(s)
        assert s.getReal([vr["G4.Vc"], vr["G2.Vs"]]) == [0.0, 0.0]
        s.setReal([vr["G2.dOmega"]], [1e-3])
        vs = s.getReal([vr["G2.Vs"]])[0]
        assert abs(vs - 1e-3 * pss_feedthrough()) <= 1e-12
        s.setReal([vr["G4.dVtr"]], [0.1])
        assert s.getReal([vr["G4.Vc"]])[0] == 0.0  # no feedthrough, no state change yet
        s.terminate()
    finally:
        s.freeInstance()


def test_tunable_limits_and_switches(ctrl_fmu, unzipped, figures):
    """Tunable VcMax / enableVc / VsMin / enablePss changed between steps: limits act on the
    output only (the states keep running), and the change is visible at once."""
    s, md = new_slave(unzipped, ctrl_fmu, "tun")
    vr = vrefs(md)
    b = {v.name: v.valueReference for v in md.modelVariables if v.type == "Boolean"}
    try:
        _init(s)
        A, B = 0.3, -2e-3
        s.setReal([vr["G4.dVtr"], vr["G2.dOmega"]], [A, B])
        n = 2000
        err = 0.0
        vcmax, vsmin, en_vc, en_pss = VC_MAX, VS_MIN, True, True
        for k in range(n + 1):
            t = k * H
            if k == 500:
                s.setReal([vr["VcMax"]], [0.2])
                vcmax = 0.2
            if k == 800:
                s.setReal([vr["VsMin"]], [-0.03])
                vsmin = -0.03
            if k == 1000:
                s.setBoolean([b["enableVc"]], [False])
                s.setBoolean([b["enablePss"]], [False])
                en_vc = en_pss = False
            if k == 1500:
                s.setBoolean([b["enableVc"], b["enablePss"]], [True, True])
                en_vc = en_pss = True
            vc, vs = s.getReal([vr["G4.Vc"], vr["G2.Vs"]])
            evc = np.clip(A * vc_unit_step(np.array([t]))[0], VC_MIN, vcmax) if en_vc else 0.0
            evs = np.clip(B * pss_unit_step(np.array([t]))[0], vsmin, VS_MAX) if en_pss else 0.0
            err = max(err, abs(vc - evc), abs(vs - evs))
            assert abs(vc - evc) <= TOL, f"t={t}: Vc={vc}, expected {evc}"
            assert abs(vs - evs) <= TOL, f"t={t}: Vs={vs}, expected {evs}"
            if k < n:
                s.doStep(t, H)
        figures("tunables run: max error vs closed form", err)
        # an inconsistent limit pair must be refused
        from fmpy.fmi1 import FMICallException
        with pytest.raises(FMICallException):
            s.setReal([vr["VcMin"]], [0.5])  # VcMin > VcMax (0.2)
        s.terminate()
    finally:
        s.freeInstance()
