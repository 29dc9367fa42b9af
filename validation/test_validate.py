"""Static checks: fmpy's validator, model-description reading, binary loading (all 34 functions)."""

import glob
import os

import fmpy
from fmpy.validation import validate_fmu  # (not re-exported as fmpy.validate_fmu in 0.3.32)
import pytest
from fmpy.fmi2 import FMU2Slave

from conftest import CTRL_FMU, LAG_FMU, new_slave

# the 25 common + 9 co-simulation functions of FMI 2.0
FMI2_CS_FUNCTIONS = """
fmi2GetTypesPlatform fmi2GetVersion fmi2SetDebugLogging fmi2Instantiate fmi2FreeInstance
fmi2SetupExperiment fmi2EnterInitializationMode fmi2ExitInitializationMode fmi2Terminate fmi2Reset
fmi2GetReal fmi2GetInteger fmi2GetBoolean fmi2GetString fmi2SetReal fmi2SetInteger fmi2SetBoolean
fmi2SetString fmi2GetFMUstate fmi2SetFMUstate fmi2FreeFMUstate fmi2SerializedFMUstateSize
fmi2SerializeFMUstate fmi2DeSerializeFMUstate fmi2GetDirectionalDerivative
fmi2SetRealInputDerivatives fmi2GetRealOutputDerivatives fmi2DoStep fmi2CancelStep fmi2GetStatus
fmi2GetRealStatus fmi2GetIntegerStatus fmi2GetBooleanStatus fmi2GetStringStatus
""".split()


def all_fmus():
    d = os.environ.get("GRIDFMU_FMU_DIR")
    return sorted(glob.glob(os.path.join(d, "*.fmu"))) if d else []


def test_function_list_has_34():
    assert len(FMI2_CS_FUNCTIONS) == 34 and len(set(FMI2_CS_FUNCTIONS)) == 34


def test_fmu_dir_holds_both(fmu_dir):
    names = {os.path.basename(p) for p in all_fmus()}
    assert {CTRL_FMU, LAG_FMU} <= names, names


@pytest.mark.parametrize("path", all_fmus() or ["<GRIDFMU_FMU_DIR unset>"], ids=os.path.basename)
def test_validate_fmu(fmu_dir, path):
    problems = validate_fmu(path)
    assert problems == [], "\n".join(problems)


def test_model_description_controller(ctrl_fmu):
    md = fmpy.read_model_description(str(ctrl_fmu), validate=True)
    assert md.fmiVersion == "2.0"
    assert md.coSimulation is not None and md.modelExchange is None
    assert md.coSimulation.modelIdentifier == "RobustExcitation"
    assert md.coSimulation.canGetAndSetFMUstate and md.coSimulation.canSerializeFMUstate
    v = {x.name: x for x in md.modelVariables}
    assert [x.name for x in md.modelVariables if x.causality == "input"] == ["G4.dVtr", "G2.dOmega"]
    assert [x.name for x in md.modelVariables if x.causality == "output"] == ["G4.Vc", "G2.Vs"]
    for n in ("G4.dVtr", "G2.dOmega", "G4.Vc", "G2.Vs"):
        assert v[n].type == "Real"
    # 7x7 Ac, 7 Bc, 7 Cc: fixed parameters holding the test design
    for i in range(1, 8):
        for j in range(1, 8):
            a = v[f"Ac[{i},{j}]"]
            assert (a.causality, a.variability) == ("parameter", "fixed")
            assert float(a.start) == (-float(i) if i == j else 0.0)
        for n in (f"Bc[{i}]", f"Cc[{i}]"):
            assert (v[n].causality, v[n].variability) == ("parameter", "fixed")
            assert float(v[n].start) == 1.0
    expected = {"Kstab": 0.43, "Tw": 5.0, "T1": 0.25, "T2": 0.02, "T3": 0.252, "T4": 0.039}
    for n, val in expected.items():
        assert (v[n].causality, v[n].variability) == ("parameter", "fixed")
        assert float(v[n].start) == val
    for n, val in {"VcMin": -0.5, "VcMax": 0.5, "VsMin": -0.1, "VsMax": 0.1}.items():
        assert (v[n].causality, v[n].variability) == ("parameter", "tunable")
        assert float(v[n].start) == val
    for n in ("enableVc", "enablePss"):
        assert v[n].type == "Boolean" and v[n].variability == "tunable"
    assert v["order"].type == "Integer" and v["order"].variability == "constant"
    assert int(v["order"].start) == 7
    # ModelStructure: Vc has no direct feedthrough, Vs depends on G2.dOmega
    outs = {u.variable.name: [d.name for d in (u.dependencies or [])]
            for u in md.outputs}
    assert outs == {"G4.Vc": [], "G2.Vs": ["G2.dOmega"]}


def test_model_description_lag(lag_fmu):
    md = fmpy.read_model_description(str(lag_fmu), validate=True)
    assert md.guid == "{5f1c2a7e-9b3d-4e8a-a6c1-0d2f4b7e9a31}"
    assert md.coSimulation.modelIdentifier == "FirstOrderLag"


@pytest.mark.parametrize("name", [CTRL_FMU, LAG_FMU])
def test_binary_loads_all_34_functions(fmu_dir, unzipped, name):
    path = fmu_dir / name
    s, md = new_slave(unzipped, path, "load_check")
    try:
        missing = [f for f in FMI2_CS_FUNCTIONS if not hasattr(s.dll, f)]
        assert missing == []
        assert s.getVersion() == "2.0"
        assert s.getTypesPlatform() == "default"
        assert s.component is not None
    finally:
        s.freeInstance()


def test_two_instances_in_one_process(ctrl_fmu, unzipped):
    """canBeInstantiatedOnlyOncePerProcess=false: two live instances do not share state."""
    a, md = new_slave(unzipped, ctrl_fmu, "a")
    b, _ = new_slave(unzipped, ctrl_fmu, "b")
    vr = {x.name: x.valueReference for x in md.modelVariables}
    try:
        for s in (a, b):
            s.setupExperiment(startTime=0.0)
            s.enterInitializationMode()
            s.exitInitializationMode()
        a.setReal([vr["G4.dVtr"]], [0.1])
        b.setReal([vr["G4.dVtr"]], [0.0])
        for k in range(10):
            a.doStep(k * 0.01, 0.01)
            b.doStep(k * 0.01, 0.01)
        assert a.getReal([vr["G4.Vc"]])[0] > 0.0
        assert b.getReal([vr["G4.Vc"]])[0] == 0.0
    finally:
        a.freeInstance()
        b.freeInstance()
