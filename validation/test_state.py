"""FMU state of RobustExcitation through fmpy: get/set, serialize/deserialize, and restore of the
serialized bytes in a fresh Python process. Every comparison is bit for bit (==)."""

import json
import subprocess
import sys
import textwrap

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from conftest import new_slave, vrefs

H = 1e-3
N_BEFORE, N_AFTER = 700, 800


def u_of(k):
    """A varied input sequence (both inputs move, Vc and Vs both leave 0, limits get hit)."""
    dvtr = 0.15 * np.sin(0.013 * k) + (0.2 if 300 <= k < 600 else 0.0)
    domega = 2e-3 * np.cos(0.021 * k) + (5e-3 if 900 <= k < 1100 else 0.0)
    return float(dvtr), float(domega)


def init(s):
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()


def run(s, vr, k0, n):
    """n steps from point k0; returns the (Vc, Vs) rows sampled after each step."""
    ins, outs = [vr["G4.dVtr"], vr["G2.dOmega"]], [vr["G4.Vc"], vr["G2.Vs"]]
    rows = []
    for k in range(k0, k0 + n):
        s.setReal(ins, list(u_of(k)))
        s.doStep(k * H, H)
        rows.append(s.getReal(outs))
    return rows


def test_get_set_and_serialize_roundtrip(ctrl_fmu, unzipped, figures):
    s, md = new_slave(unzipped, ctrl_fmu, "state")
    vr = vrefs(md)
    outs = [vr["G4.Vc"], vr["G2.Vs"]]
    try:
        init(s)
        run(s, vr, 0, N_BEFORE)
        at_snapshot = s.getReal(outs + [vr["G4.dVtr"], vr["G2.dOmega"]])
        state = s.getFMUstate()
        blob = s.serializeFMUstate(state)
        assert isinstance(blob, bytes) and len(blob) > 10 * 8  # 10 states at least
        ref = run(s, vr, N_BEFORE, N_AFTER)
        assert np.max(np.abs(np.array(ref)[:, 0])) > 0.1 and np.max(np.abs(np.array(ref)[:, 1])) > 1e-3

        # 1. set the saved state: same point, same outputs and inputs, same continuation
        s.setFMUstate(state)
        assert s.getReal(outs + [vr["G4.dVtr"], vr["G2.dOmega"]]) == at_snapshot
        again = run(s, vr, N_BEFORE, N_AFTER)
        assert again == ref

        # 2. deserialize into a new state object and set it
        st2 = s.deSerializeFMUstate(blob)
        s.setFMUstate(st2)
        assert s.getReal(outs) == at_snapshot[:2]
        assert run(s, vr, N_BEFORE, N_AFTER) == ref
        # serializing the deserialized state gives the same bytes
        assert s.serializeFMUstate(st2) == blob

        # 3. deserialize into a second, fresh instance in this process
        s2, _ = new_slave(unzipped, ctrl_fmu, "state2")
        try:
            init(s2)
            st3 = s2.deSerializeFMUstate(blob)
            s2.setFMUstate(st3)
            assert s2.getReal(outs) == at_snapshot[:2]
            assert run(s2, vr, N_BEFORE, N_AFTER) == ref
            s2.freeFMUstate(st3)
        finally:
            s2.freeInstance()

        # the state carries the time: continuing from another point is a discontinuity
        s.setFMUstate(state)
        with pytest.raises(FMICallException):
            s.doStep((N_BEFORE + N_AFTER) * H, H)
        assert run(s, vr, N_BEFORE, 5) == ref[:5]

        s.freeFMUstate(state)
        s.freeFMUstate(st2)
        figures("FMU state: serialized size (bytes)", len(blob))
        figures("FMU state: set/deserialize continuation bit-identical", True)
    finally:
        s.freeInstance()


def test_corrupt_serialized_state_is_refused(ctrl_fmu, unzipped):
    s, md = new_slave(unzipped, ctrl_fmu, "corrupt")
    vr = vrefs(md)
    try:
        init(s)
        run(s, vr, 0, 10)
        blob = s.serializeFMUstate(s.getFMUstate())
        for bad in (blob[: len(blob) // 2], b"\x00" * len(blob), blob + b"\x01\x02\x03"):
            with pytest.raises(FMICallException):
                s.deSerializeFMUstate(bad)
        # still fine afterwards
        run(s, vr, 10, 10)
    finally:
        s.freeInstance()


CHILD = textwrap.dedent(r"""
    import json, sys
    sys.path.insert(0, sys.argv[1])
    import fmpy
    from fmpy.fmi2 import FMU2Slave
    from test_state import run, init
    fmu, blob_path, unzip = sys.argv[2], sys.argv[3], sys.argv[4]
    fmpy.extract(fmu, unzip)
    md = fmpy.read_model_description(fmu)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    s = FMU2Slave(guid=md.guid, unzipDirectory=unzip,
                  modelIdentifier=md.coSimulation.modelIdentifier, instanceName="child")
    s.instantiate()
    init(s)
    st = s.deSerializeFMUstate(open(blob_path, "rb").read())
    s.setFMUstate(st)
    first = s.getReal([vr["G4.Vc"], vr["G2.Vs"]])
    rows = run(s, vr, int(sys.argv[5]), int(sys.argv[6]))
    print(json.dumps({"first": [x.hex() for x in first],
                      "rows": [[x.hex() for x in r] for r in rows]}))
    s.terminate()
    s.freeInstance()
""")


def test_serialized_state_in_fresh_process(ctrl_fmu, unzipped, tmp_path):
    s, md = new_slave(unzipped, ctrl_fmu, "parent")
    vr = vrefs(md)
    try:
        init(s)
        run(s, vr, 0, N_BEFORE)
        first = s.getReal([vr["G4.Vc"], vr["G2.Vs"]])
        blob = s.serializeFMUstate(s.getFMUstate())
        ref = run(s, vr, N_BEFORE, N_AFTER)
    finally:
        s.freeInstance()
    (tmp_path / "state.bin").write_bytes(blob)
    (tmp_path / "child.py").write_text(CHILD)
    import os
    p = subprocess.run([sys.executable, str(tmp_path / "child.py"), os.path.dirname(__file__),
                        str(ctrl_fmu), str(tmp_path / "state.bin"), str(tmp_path / "unz"),
                        str(N_BEFORE), str(N_AFTER)], capture_output=True, text=True, timeout=60)
    assert p.returncode == 0, p.stderr
    out = json.loads(p.stdout.strip().splitlines()[-1])
    assert [float.fromhex(x) for x in out["first"]] == first
    rows = [[float.fromhex(x) for x in r] for r in out["rows"]]
    assert len(rows) == N_AFTER
    assert rows == ref
