"""Illegal call sequences and bad arguments on RobustExcitation.fmu, through fmpy.

Each case checks that the call returns fmi2Error (fmpy raises FMICallException with status 3;
not fmi2Fatal, which would leave the instance unusable), that the process is still alive, and
that the same instance (or a new one, where the FMU must refuse to create one) then runs a
correct step sequence: Vc after 10 steps of dVtr = 0.1 equals 0.1 * sum_k (1 - exp(-0.01 k))/k.

A guard first runs every case in a child process, so that an abort or a segfault in the FMU is
reported as a failure naming the case instead of killing pytest.
"""

import math
import os
import subprocess
import sys
from ctypes import byref

import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave, fmi2CoSimulation, fmi2ModelExchange

from conftest import LogCapture, make_unzipper, new_slave, vc_unit_step, vrefs

H = 1e-3
FMI2_ERROR = 3


def expect_error(fn, *args):
    with pytest.raises(FMICallException) as e:
        fn(*args)
    assert e.value.status == FMI2_ERROR, f"{e.value} (expected fmi2Error)"


def init(s, t0=0.0):
    s.setupExperiment(startTime=t0)
    s.enterInitializationMode()
    s.exitInitializationMode()


def check_works(s, vr, t0=0.0, initialise=True):
    """A correct sequence on s from t0 gives the closed-form Vc (states at 0 at t0)."""
    if initialise:
        init(s, t0)
    s.setReal([vr["G4.dVtr"], vr["G2.dOmega"]], [0.1, 0.0])
    for k in range(10):
        s.doStep(t0 + k * H, H)
    vc = s.getReal([vr["G4.Vc"]])[0]
    want = 0.1 * vc_unit_step([10 * H])[0]
    assert abs(vc - want) <= 1e-12, (vc, want)


def after_init(unzipped, fmu, name, cap=None):
    s, md = new_slave(unzipped, fmu, name, capture=cap)
    init(s)
    return s, vrefs(md)


# ---------------------------------------------------------------------------- the cases
def case_dostep_before_init(unzipped, fmu, cap):
    s, md = new_slave(unzipped, fmu, "c1", capture=cap)
    vr = vrefs(md)
    expect_error(s.doStep, 0.0, H)
    s.setupExperiment(startTime=0.0)
    expect_error(s.doStep, 0.0, H)
    s.enterInitializationMode()
    expect_error(s.doStep, 0.0, H)  # still initialising
    s.exitInitializationMode()
    check_works(s, vr, initialise=False)
    return s


def case_getreal_before_init(unzipped, fmu, cap):
    s, md = new_slave(unzipped, fmu, "c2", capture=cap)
    vr = vrefs(md)
    expect_error(s.getReal, [vr["G4.Vc"]])
    check_works(s, vr)
    return s


def case_setreal_output(unzipped, fmu, cap):
    s, vr = after_init(unzipped, fmu, "c3", cap)
    before = s.getReal([vr["G4.Vc"], vr["G2.Vs"]])
    expect_error(s.setReal, [vr["G4.Vc"]], [0.3])
    expect_error(s.setReal, [vr["G2.Vs"]], [0.3])
    assert s.getReal([vr["G4.Vc"], vr["G2.Vs"]]) == before
    check_works(s, vr, initialise=False)
    return s


def case_set_fixed_or_constant_after_init(unzipped, fmu, cap):
    s, md = new_slave(unzipped, fmu, "c4", capture=cap)
    vr = vrefs(md)
    init(s)
    expect_error(s.setReal, [vr["Ac[1,1]"]], [-10.0])
    expect_error(s.setReal, [vr["Kstab"]], [1.0])
    expect_error(s.setInteger, [vr["order"]], [3])
    assert s.getReal([vr["Ac[1,1]"], vr["Kstab"]]) == [-1.0, 0.43]
    assert s.getInteger([vr["order"]]) == [7]
    check_works(s, vr, initialise=False)
    return s


def case_unknown_value_reference(unzipped, fmu, cap):
    s, vr = after_init(unzipped, fmu, "c5", cap)
    n_real = 1 + max(v for v in vr.values())
    expect_error(s.getReal, [n_real + 1000])
    expect_error(s.setReal, [n_real + 1000], [1.0])
    expect_error(s.getReal, [vr["G4.Vc"], 0xFFFFFFFF])
    expect_error(s.getInteger, [99])
    expect_error(s.getBoolean, [99])
    expect_error(s.setBoolean, [99], [True])
    check_works(s, vr, initialise=False)
    return s


def case_nan_input(unzipped, fmu, cap):
    s, vr = after_init(unzipped, fmu, "c6", cap)
    for bad in (math.nan, math.inf, -math.inf):
        expect_error(s.setReal, [vr["G4.dVtr"]], [bad])
        expect_error(s.setReal, [vr["G2.dOmega"]], [bad])
    # the refused value was not stored: a step with the last good inputs (0) keeps 0
    s.doStep(0.0, H)
    assert s.getReal([vr["G4.Vc"], vr["G2.Vs"]]) == [0.0, 0.0]
    expect_error(s.setReal, [vr["VcMax"]], [math.nan])
    check_works(s, vr, t0=H, initialise=False)
    return s


def case_bad_step_size(unzipped, fmu, cap):
    s, vr = after_init(unzipped, fmu, "c7", cap)
    for h in (0.0, -H, math.nan, math.inf):
        expect_error(s.doStep, 0.0, h)
    check_works(s, vr, initialise=False)
    return s


def case_communication_point_discontinuity(unzipped, fmu, cap):
    s, vr = after_init(unzipped, fmu, "c8", cap)
    s.doStep(0.0, H)
    expect_error(s.doStep, 0.5, H)       # jump ahead
    expect_error(s.doStep, 0.0, H)       # step again from the old point
    expect_error(s.doStep, math.nan, H)
    s.doStep(H, H)                       # the right point still works
    s.terminate()
    s.reset()
    check_works(s, vr)
    return s


def case_past_stop_time(unzipped, fmu, cap):
    s, md = new_slave(unzipped, fmu, "c9", capture=cap)
    vr = vrefs(md)
    s.setupExperiment(startTime=0.0, stopTime=10 * H)
    s.enterInitializationMode()
    s.exitInitializationMode()
    for k in range(10):
        s.doStep(k * H, H)
    with pytest.raises(FMICallException) as e:
        s.doStep(10 * H, H)
    assert e.value.status in (2, 3)  # Discard (then with the terminated flag) or Error
    if e.value.status == 2:
        from fmpy.fmi2 import fmi2Terminated
        assert s.getBooleanStatus(fmi2Terminated)
    s.reset()
    check_works(s, vr)
    return s


def case_after_terminate(unzipped, fmu, cap):
    s, vr = after_init(unzipped, fmu, "c10", cap)
    s.terminate()
    expect_error(s.doStep, 0.0, H)
    expect_error(s.setReal, [vr["G4.dVtr"]], [0.1])
    s.getReal([vr["G4.Vc"]])  # allowed after terminate
    s.reset()
    check_works(s, vr)
    return s


def case_init_twice(unzipped, fmu, cap):
    s, vr = after_init(unzipped, fmu, "c11", cap)
    expect_error(s.setupExperiment, None, 0.0, None)
    expect_error(s.enterInitializationMode)
    expect_error(s.exitInitializationMode)
    check_works(s, vr, initialise=False)
    return s


def case_unsupported_functions(unzipped, fmu, cap):
    s, vr = after_init(unzipped, fmu, "c12", cap)
    expect_error(s.setRealInputDerivatives, [vr["G4.dVtr"]], [1], [0.0])
    expect_error(s.getRealOutputDerivatives, [vr["G4.Vc"]], [1])
    expect_error(s.cancelStep)
    check_works(s, vr, initialise=False)
    return s


def case_wrong_guid(unzipped, fmu, cap):
    with pytest.raises(Exception, match="Failed to instantiate"):
        new_slave(unzipped, fmu, "c13", guid="{00000000-0000-0000-0000-000000000000}",
                  capture=cap)
    # a new instance with the right GUID works
    s, md = new_slave(unzipped, fmu, "c13b", capture=cap)
    check_works(s, vrefs(md))
    return s


def case_bad_instantiate_arguments(unzipped, fmu, cap):
    unzipdir, md = unzipped(fmu)
    raw = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="raw")
    res = f"file://{unzipdir}/resources".encode()
    guid = md.guid.encode()
    try:
        cb = byref(cap.callbacks)
        assert raw.fmi2Instantiate(b"me", fmi2ModelExchange, guid, res, cb, 0, 0) is None
        assert raw.fmi2Instantiate(b"", fmi2CoSimulation, guid, res, cb, 0, 0) is None
        assert raw.fmi2Instantiate(None, fmi2CoSimulation, guid, res, cb, 0, 0) is None
        assert raw.fmi2Instantiate(b"nocb", fmi2CoSimulation, guid, res, None, 0, 0) is None
        assert raw.fmi2Instantiate(b"noguid", fmi2CoSimulation, None, res, cb, 0, 0) is None
        ok = raw.fmi2Instantiate(b"ok", fmi2CoSimulation, guid, res, cb, 0, 0)
        assert ok is not None
        raw.fmi2FreeInstance(ok)
    finally:
        raw.freeLibrary()
    s, md = new_slave(unzipped, fmu, "c14b", capture=cap)
    check_works(s, vrefs(md))
    return s


def case_null_pointer_arguments(unzipped, fmu, cap):
    s, vr = after_init(unzipped, fmu, "c15", cap)
    from fmpy.fmi2 import fmi2Real, fmi2ValueReference
    # nvr > 0 with NULL arrays
    with pytest.raises(FMICallException):
        s.fmi2GetReal(s.component, None, 1, None)
    with pytest.raises(FMICallException):
        s.fmi2SetReal(s.component, None, 1, None)
    # NULL component
    with pytest.raises(FMICallException):
        s.fmi2DoStep(None, 0.0, H, 1)
    check_works(s, vr, initialise=False)
    return s


CASES = {name[5:]: fn for name, fn in sorted(globals().items()) if name.startswith("case_")}


# ---------------------------------------------------------------------------- crash guard
def _child_main(fmu, tmp):
    """Run every case in this (child) process; print each name before running it."""
    unz = make_unzipper(tmp)
    for name, fn in CASES.items():
        print("CASE", name, flush=True)
        cap = LogCapture()
        try:
            s = fn(unz, fmu, cap)
            s.freeInstance()
        except BaseException as e:  # assertion failures are reported in-process later
            print("  raised", type(e).__name__, flush=True)
    print("ALL DONE", flush=True)


@pytest.fixture(scope="module")
def crash_guard(ctrl_fmu, tmp_path_factory):
    tmp = tmp_path_factory.mktemp("misuse-child")
    code = ("import sys; sys.path.insert(0, sys.argv[1]); import test_misuse as m; "
            "m._child_main(sys.argv[2], sys.argv[3])")
    p = subprocess.run([sys.executable, "-c", code, os.path.dirname(__file__), str(ctrl_fmu),
                        str(tmp)], capture_output=True, text=True, timeout=60)
    started = [l.split()[1] for l in p.stdout.splitlines() if l.startswith("CASE ")]
    if p.returncode != 0 or "ALL DONE" not in p.stdout:
        return started[-1] if started else "<before the first case>", p.returncode, p.stderr
    return None


@pytest.mark.parametrize("name", list(CASES))
def test_misuse(name, crash_guard, ctrl_fmu, unzipped, figures):
    if crash_guard is not None:
        died_in, rc, err = crash_guard
        if died_in == name or died_in == "<before the first case>":
            pytest.fail(f"the FMU killed its host process in case {name} (exit {rc}):\n{err[-2000:]}")
    cap = LogCapture()
    s = CASES[name](unzipped, ctrl_fmu, cap)
    s.freeInstance()
    errs = cap.errors()
    figures("misuse: error messages logged, per case", len(errs))
    assert errs, "the refused calls logged no error message"
    for inst, status, category, msg in errs:
        assert category == "logStatusError" and msg.startswith("fmi2"), (category, msg)
    if name in ("dostep_before_init", "getreal_before_init", "init_twice", "after_terminate"):
        assert any("Illegal call sequence" in m[3] for m in errs), errs


def test_status_functions(ctrl_fmu, unzipped):
    """fmi2GetRealStatus(fmi2LastSuccessfulTime) and fmi2GetBooleanStatus(fmi2Terminated) work
    (fmpy's simulate_fmu relies on the latter after a Discard); the others are refused."""
    from fmpy.fmi2 import fmi2LastSuccessfulTime, fmi2Terminated
    s, vr = after_init(unzipped, ctrl_fmu, "status")
    try:
        for k in range(7):
            s.doStep(k * H, H)
        assert s.getRealStatus(fmi2LastSuccessfulTime) == pytest.approx(7 * H, abs=1e-15)
        assert not s.getBooleanStatus(fmi2Terminated)
        check_works(s, vr, t0=7 * H, initialise=False)
    finally:
        s.freeInstance()
