"""A subset of the conformance matrix (examples/conformance.rs) through fmpy's FMU2Slave, on the
controller and on the plant: each illegal call returns fmi2Error (fmpy raises FMICallException
with status 3) and the same instance still does what its state allows afterwards.
"""

import math

import pytest
from fmpy.fmi1 import FMICallException

from conftest import LogCapture, new_slave, vrefs

H = 0.01
FMI2_ERROR = 3
PLANT_FMU = "NewEngland39.fmu"


@pytest.fixture(scope="session", params=["controller", "plant"])
def fmu(request, ctrl_fmu, fmu_dir):
    if request.param == "controller":
        return ctrl_fmu
    p = fmu_dir / PLANT_FMU
    if not p.is_file():
        pytest.fail(f"{p} is missing")
    return p


def expect_error(cap, fn, *args):
    before = len(cap.errors())
    with pytest.raises(FMICallException) as e:
        fn(*args)
    assert e.value.status == FMI2_ERROR, f"{e.value} (expected fmi2Error)"
    assert len(cap.errors()) > before, "fmi2Error without a log message"


def pick(md, causality):
    for v in md.modelVariables:
        if v.causality == causality and v.type == "Real":
            return v.valueReference
    pytest.fail(f"no Real {causality} in {md.modelName}")


def init(s):
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()


def steps_fine(s, md, t0=0.0, n=3):
    """n steps from t0, finite outputs."""
    out = pick(md, "output")
    for k in range(n):
        s.doStep(t0 + k * H, H)
    y = s.getReal([out])[0]
    assert math.isfinite(y), y
    return t0 + n * H


def test_dostep_before_init(unzipped, fmu):
    cap = LogCapture()
    s, md = new_slave(unzipped, fmu, "dostep")
    expect_error(cap, s.doStep, 0.0, H)
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    expect_error(cap, s.doStep, 0.0, H)
    s.exitInitializationMode()
    steps_fine(s, md)
    s.terminate()
    s.freeInstance()


def test_getreal_in_instantiated(unzipped, fmu):
    cap = LogCapture()
    s, md = new_slave(unzipped, fmu, "getreal")
    expect_error(cap, s.getReal, [pick(md, "output")])
    init(s)
    steps_fine(s, md)
    s.freeInstance()


def test_setreal_of_an_output(unzipped, fmu):
    cap = LogCapture()
    s, md = new_slave(unzipped, fmu, "setout")
    init(s)
    t = steps_fine(s, md, n=1)
    expect_error(cap, s.setReal, [pick(md, "output")], [0.0])
    s.setReal([pick(md, "input")], [0.0])
    steps_fine(s, md, t0=t)
    s.freeInstance()


def test_terminate_twice(unzipped, fmu):
    cap = LogCapture()
    s, md = new_slave(unzipped, fmu, "term")
    init(s)
    t = steps_fine(s, md, n=1)
    s.terminate()
    expect_error(cap, s.terminate)
    expect_error(cap, s.doStep, t, H)
    assert math.isfinite(s.getReal([pick(md, "output")])[0])  # get is allowed when terminated
    s.reset()
    init(s)
    steps_fine(s, md)
    s.freeInstance()


def test_reset_then_dostep(unzipped, fmu):
    cap = LogCapture()
    s, md = new_slave(unzipped, fmu, "reset")
    init(s)
    steps_fine(s, md, n=2)
    s.reset()
    expect_error(cap, s.doStep, 0.0, H)  # back in Instantiated
    expect_error(cap, s.doStep, 2 * H, H)
    init(s)
    steps_fine(s, md)
    s.freeInstance()
