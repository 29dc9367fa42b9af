"""Shared fixtures and helpers for the FMU validation suite.

Everything the tests compare against is computed here or in the tests themselves (closed forms,
an independent Python master); nothing is taken from gridfmu's own output except the quantity
under test.

Environment:
  GRIDFMU_BIN      path to the gridfmu binary (for `gridfmu cosim`)
  GRIDFMU_FMU_DIR  folder with RobustExcitation.fmu and FirstOrderLag.fmu
  GRIDFMU_DESIGN_DIR  optional: folder with design-A.json / design-B.json of this build
"""

from __future__ import annotations

import csv
import math
import os
import shutil
import subprocess
import tempfile
import time
from ctypes import byref
from pathlib import Path

import numpy as np
import pytest

# --------------------------------------------------------------------------------------------
# The test design data/designs/test-diagonal-7.json, restated independently here.
# --------------------------------------------------------------------------------------------
ORDER = 7
VC_MIN, VC_MAX = -0.5, 0.5
PSS = dict(Kstab=0.43, Tw=5.0, T1=0.25, T2=0.02, T3=0.252, T4=0.039)
VS_MIN, VS_MAX = -0.1, 0.1

CTRL_FMU = "RobustExcitation.fmu"
LAG_FMU = "FirstOrderLag.fmu"
LAG_GUID = "{5f1c2a7e-9b3d-4e8a-a6c1-0d2f4b7e9a31}"


def vc_unit_step(tau):
    """Unlimited Vc response to a unit step of dVtr, tau = t - t0 (0 for tau <= 0).

    x_k' = -k x_k + u, Vc = sum x_k  =>  Vc(tau) = sum_k (1 - exp(-k tau)) / k.
    """
    tau = np.asarray(tau, dtype=float)
    out = np.zeros_like(tau)
    pos = tau > 0
    for k in range(1, ORDER + 1):
        out[pos] += -np.expm1(-k * tau[pos]) / k
    return out


def pss_unit_step(tau, include_zero=True):
    """Unlimited PSS response to a unit step of dOmega, tau = t - t0.

    G(s) = Kstab * sTw/(1+sTw) * (1+sT1)/(1+sT2) * (1+sT3)/(1+sT4).
    Y(s) = G(s)/s = c (s+1/T1)(s+1/T3) / ((s+1/Tw)(s+1/T2)(s+1/T4)), c = Kstab T1 T3/(T2 T4),
    so y(tau) = sum_p r_p exp(p tau), r_p = c (p+1/T1)(p+1/T3) / prod_{q != p} (p - q).
    y(0+) = c (the direct feedthrough). With include_zero, tau == 0 gives y(0+) (the step has
    happened); tau < 0 gives 0.
    """
    K, Tw, T1, T2, T3, T4 = (PSS[k] for k in ("Kstab", "Tw", "T1", "T2", "T3", "T4"))
    c = K * T1 * T3 / (T2 * T4)
    poles = [-1.0 / Tw, -1.0 / T2, -1.0 / T4]
    tau = np.asarray(tau, dtype=float)
    out = np.zeros_like(tau)
    on = tau >= 0 if include_zero else tau > 0
    for i, p in enumerate(poles):
        den = 1.0
        for j, q in enumerate(poles):
            if j != i:
                den *= p - q
        r = c * (p + 1.0 / T1) * (p + 1.0 / T3) / den
        out[on] += r * np.exp(p * tau[on])
    return out


def pss_feedthrough():
    return PSS["Kstab"] * PSS["T1"] * PSS["T3"] / (PSS["T2"] * PSS["T4"])


# --------------------------------------------------------------------------------------------
# Fixtures
# --------------------------------------------------------------------------------------------
@pytest.fixture(scope="session")
def fmu_dir() -> Path:
    d = os.environ.get("GRIDFMU_FMU_DIR")
    if not d:
        pytest.skip("GRIDFMU_FMU_DIR is not set: export the FMUs (gridfmu export + "
                    "tests/fixtures/c_fmu/build_fmu.sh) into a folder and point it there")
    p = Path(d)
    if not p.is_dir():
        pytest.fail(f"GRIDFMU_FMU_DIR={d} is not a folder")
    return p


@pytest.fixture(scope="session")
def gridfmu_bin() -> Path:
    b = os.environ.get("GRIDFMU_BIN")
    if not b:
        pytest.skip("GRIDFMU_BIN is not set: point it to target/release/gridfmu")
    p = Path(b)
    if not (p.is_file() and os.access(p, os.X_OK)):
        pytest.fail(f"GRIDFMU_BIN={b} is not an executable file")
    return p


@pytest.fixture(scope="session")
def design_file(gridfmu_bin, tmp_path_factory):
    """order ("A", "B" or "enhanced") -> the default design of that order (`gridfmu design`;
    "enhanced": `gridfmu design --enhanced`, Design A with the enhanced controller's section),
    computed once per session: every export of the suite passes it with --design instead of
    designing again.

    With GRIDFMU_DESIGN_DIR set, design-<order>.json there are taken where they exist:
    test.sh points it to the files the Rust tests of the same run wrote from the same pipeline
    (tests/common/mod.rs, default_designs), so that each design is computed once per run."""
    cache = {}
    shared = os.environ.get("GRIDFMU_DESIGN_DIR")

    def get(order: str = "A") -> Path:
        if order not in cache and shared and (Path(shared) / f"design-{order}.json").is_file():
            cache[order] = Path(shared) / f"design-{order}.json"
        if order not in cache:
            out = tmp_path_factory.mktemp("designs") / f"design-{order}.json"
            # "enhanced": Design A's file with the enhanced controller's section.
            args = (["--enhanced"] if order == "enhanced" else ["--order", order])
            p = subprocess.run([str(gridfmu_bin), "design", *args, "--out", str(out)],
                               capture_output=True, text=True, timeout=300)
            assert p.returncode == 0, p.stderr
            cache[order] = out
        return cache[order]

    return get


def _need(fmu_dir: Path, name: str) -> Path:
    p = fmu_dir / name
    if not p.is_file():
        pytest.fail(f"{p} is missing")
    return p


@pytest.fixture(scope="session")
def ctrl_fmu(fmu_dir) -> Path:
    return _need(fmu_dir, CTRL_FMU)


@pytest.fixture(scope="session")
def lag_fmu(fmu_dir) -> Path:
    return _need(fmu_dir, LAG_FMU)


def make_unzipper(base_dir):
    """A function path -> (unzipdir, modelDescription) that extracts each FMU once."""
    import fmpy

    cache = {}

    def get(path):
        path = Path(path)
        if path not in cache:
            d = Path(base_dir) / f"{path.stem}-{len(cache)}"
            d.mkdir(parents=True, exist_ok=True)
            fmpy.extract(str(path), str(d))
            cache[path] = (str(d), fmpy.read_model_description(str(path)))
        return cache[path]

    return get


@pytest.fixture(scope="session")
def unzipped(tmp_path_factory):
    """Extract each FMU once per session: returns a function path -> (unzipdir, modelDescription)."""
    return make_unzipper(tmp_path_factory.mktemp("unzipped"))


# --------------------------------------------------------------------------------------------
# fmpy helpers
# --------------------------------------------------------------------------------------------
class _Logger:
    """The one fmi2 callback struct of this process, kept alive for its whole life.

    fmpy's variadic-logger proxy (fmpy/logging, addLoggerProxy) keeps the Python logger in one
    *static* C variable: the last struct passed to addLoggerProxy decides where every proxied
    message goes, including those of fmpy's own default callbacks. A per-test callback struct that
    is garbage-collected therefore leaves a dangling function pointer behind (a segfault at the
    next log message). So there is exactly one, created once, and tests take views of it.
    """

    _instance = None

    def __init__(self):
        from fmpy import calloc, free
        from fmpy.fmi2 import (fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                               fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)
        from fmpy.logging import addLoggerProxy

        self.messages = []

        def logger(env, instance, status, category, message):
            self.messages.append((instance.decode(errors="replace") if instance else "",
                                  int(status),
                                  category.decode(errors="replace") if category else "",
                                  message.decode(errors="replace") if message else ""))

        self._logger = fmi2CallbackLoggerTYPE(logger)
        self._alloc = fmi2CallbackAllocateMemoryTYPE(calloc)
        self._free = fmi2CallbackFreeMemoryTYPE(free)
        cb = fmi2CallbackFunctions()
        cb.logger = self._logger
        cb.allocateMemory = self._alloc
        cb.freeMemory = self._free
        addLoggerProxy(byref(cb))
        self.callbacks = cb

    @classmethod
    def get(cls):
        if cls._instance is None:
            cls._instance = cls()
        return cls._instance


class LogCapture:
    """The log messages (instance, status, category, message) from its creation on."""

    def __init__(self):
        self._log = _Logger.get()
        self._start = len(self._log.messages)
        self.callbacks = self._log.callbacks

    @property
    def messages(self):
        return self._log.messages[self._start:]

    def errors(self):
        return [m for m in self.messages if m[1] >= 3]


def vrefs(md):
    """name -> value reference."""
    return {v.name: v.valueReference for v in md.modelVariables}


def new_slave(unzipped, fmu_path, instance_name="inst", guid=None, capture=None):
    """An instantiated fmpy FMU2Slave (guid defaults to the one in the model description)."""
    from fmpy.fmi2 import FMU2Slave

    unzipdir, md = unzipped(fmu_path)
    s = FMU2Slave(guid=md.guid if guid is None else guid,
                  unzipDirectory=unzipdir,
                  modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName=instance_name)
    s.instantiate(callbacks=_Logger.get().callbacks)  # see _Logger: always the same struct
    return s, md


# --------------------------------------------------------------------------------------------
# gridfmu cosim
# --------------------------------------------------------------------------------------------
def write_input_csv(path: Path, times, columns: dict):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time", *columns.keys()])
        for i, t in enumerate(times):
            w.writerow([repr(float(t))] + [repr(float(v[i])) for v in columns.values()])


def fmu2slave_master(unzipped, fmus: dict, wires, record, stop, h_step, ordering, params=None):
    """A hand-written fmpy FMU2Slave master written to gridfmu's documented ordering: instances
    step in the order of `fmus`; Gauss-Seidel sets each FMU's inputs from the latest outputs just
    before it steps and reads its outputs right after; Jacobi sets every input from the previous
    point's outputs, steps all, reads all; after each communication point every input is set again
    before recording; one output exchange after initialisation; points t_k = k*H and a constant
    step H (the last step stop - t). `params` {"inst.var": value} are set before initialisation.
    An fmi2Discard from fmi2DoStep ends the run as in gridfmu's master (a last sample at the
    instance's fmi2LastSuccessfulTime). Returns {signal: np.array} incl. time, and "ended"."""
    from fmpy.fmi1 import FMICallException
    from fmpy.fmi2 import fmi2LastSuccessfulTime

    insts = []  # (name, slave, vr map, int-var names)
    types = []  # per instance: variable name -> type
    for name, path in fmus.items():
        s, md = new_slave(unzipped, path, name)
        ints = {v.name for v in md.modelVariables if v.type == "Integer"}
        insts.append((name, s, vrefs(md), ints))
        types.append({v.name: v.type for v in md.modelVariables})
    idx = {name: i for i, (name, *_r) in enumerate(insts)}

    def ref(sig):
        inst, var = sig.split(".", 1)
        i = idx[inst]
        return i, insts[i][2][var]

    wired = [(ref(a), ref(b)) for a, b in wires]
    n = len(insts)
    # per instance: outputs it feeds (vr list) and inputs it takes [(vr, (src inst, src vr))]
    out_vrs = [[] for _ in range(n)]
    for (si, svr), _ in wired:
        if svr not in out_vrs[si]:
            out_vrs[si].append(svr)
    in_of = [[(dvr, (si, svr)) for (si, svr), (di, dvr) in wired if di == i] for i in range(n)]
    out = [dict() for _ in range(n)]

    def read_outputs(i):
        if out_vrs[i]:
            out[i].update(zip(out_vrs[i], insts[i][1].getReal(out_vrs[i])))

    def set_inputs(i):
        if in_of[i]:
            insts[i][1].setReal([d for d, _ in in_of[i]], [out[si][svr] for _, (si, svr) in in_of[i]])

    rec_refs = []
    for sig in record:
        i, vr = ref(sig)
        rec_refs.append((i, vr, sig.split(".", 1)[1] in insts[i][3]))
    rows = []

    def sample(t):
        row = [t]
        for i, vr, is_int in rec_refs:
            s = insts[i][1]
            row.append(float(s.getInteger([vr])[0]) if is_int else s.getReal([vr])[0])
        rows.append(row)

    try:
        for _, s, _, _ in insts:
            s.setupExperiment(startTime=0.0, stopTime=stop)
        for sig, value in (params or {}).items():
            i, vr = ref(sig)
            # Value references are per type: set through the variable's own type.
            kind = types[i][sig.split(".", 1)[1]]
            if kind == "Boolean":
                insts[i][1].setBoolean([vr], [bool(value)])
            elif kind in ("Integer", "Enumeration"):
                insts[i][1].setInteger([vr], [int(value)])
            else:
                insts[i][1].setReal([vr], [float(value)])
        for _, s, _, _ in insts:
            s.enterInitializationMode()
        for _, s, _, _ in insts:
            s.exitInitializationMode()
        for i in range(n):
            read_outputs(i)
        for i in range(n):
            set_inputs(i)
        sample(0.0)
        n_steps = max(1, math.ceil(stop / h_step - 1e-9))
        t = 0.0
        ended = None
        for k in range(n_steps):
            t_next = stop if k + 1 == n_steps else (k + 1) * h_step
            # gridfmu's master: a constant step (the last one lands on the stop time); the
            # points are start + k*step, not a running sum
            h = stop - t if k + 1 == n_steps else h_step
            if ordering == "jacobi":
                for i in range(n):
                    set_inputs(i)
            for i in range(n):
                if ordering == "gauss-seidel":
                    set_inputs(i)
                try:
                    insts[i][1].doStep(t, h)
                except FMICallException as e:
                    # gridfmu's master on fmi2Discard: one last sample at the instance's last
                    # successful time, then a clean stop.
                    if e.status != 2:
                        raise
                    ended = (insts[i][0], insts[i][1].getRealStatus(fmi2LastSuccessfulTime))
                    sample(ended[1])
                    break
                if ordering == "gauss-seidel":
                    read_outputs(i)
            if ended is not None:
                break
            if ordering == "jacobi":
                for i in range(n):
                    read_outputs(i)
            t = t_next
            for i in range(n):
                set_inputs(i)
            sample(t)
        for _, s, _, _ in insts:
            s.terminate()
    finally:
        for _, s, _, _ in insts:
            s.freeInstance()
    a = np.array(rows)
    res = {c: a[:, j] for j, c in enumerate(["time"] + list(record))}
    res["ended"] = ended  # None, or (instance, time) of an fmi2Discard
    return res


def pair_wiring(ssp):
    """The wiring of an exported pair as gridfmu states it once (`studies::pairs::pairing`), read
    from the SSD of the SSP package `gridfmu export` writes beside the FMUs: the connections as
    ("instance.variable", "instance.variable") pairs, in the SSD's order, and the inline parameter
    bindings as {"instance.variable": value} (a Boolean as 0.0 / 1.0)."""
    import xml.etree.ElementTree as ET
    import zipfile

    with zipfile.ZipFile(ssp) as z:
        root = ET.fromstring(z.read("SystemStructure.ssd"))
    ns = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
          "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues"}
    wires = [(f"{c.get('startElement')}.{c.get('startConnector')}",
              f"{c.get('endElement')}.{c.get('endConnector')}")
             for c in root.iterfind(".//ssd:Connections/ssd:Connection", ns)]
    params = {}
    for comp in root.iterfind(".//ssd:Elements/ssd:Component", ns):
        for p in comp.iterfind(".//ssv:Parameter", ns):
            (v,) = list(p)
            value = v.get("value")
            if v.tag.endswith("Boolean"):
                value = 1.0 if value in ("true", "1") else 0.0
            params[f"{comp.get('name')}.{p.get('name')}"] = float(value)
    return wires, params


def feedthrough_outputs(fmu_path):
    """The outputs whose ModelStructure lists an input among their dependencies (direct
    feedthrough), as the FMU declares them; an output without a dependency list counts too."""
    import fmpy

    md = fmpy.read_model_description(str(fmu_path))
    inputs = {v.name for v in md.modelVariables if v.causality == "input"}
    return {o.variable.name for o in md.outputs
            if o.dependencies is None or any(d.name in inputs for d in o.dependencies)}


def ssp_stop_time(ssp):
    """The DefaultExperiment stopTime of an SSP package (the scenario's stop time)."""
    import xml.etree.ElementTree as ET
    import zipfile

    with zipfile.ZipFile(ssp) as z:
        root = ET.fromstring(z.read("SystemStructure.ssd"))
    ns = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription"}
    return float(root.find("ssd:DefaultExperiment", ns).get("stopTime"))


def doc_blocks(doc: Path, heading: str):
    """The ```sh and ```python blocks of the section `## heading` of `doc`, as (kind, code)."""
    import re

    text = doc.read_text()
    start = text.index(f"\n## {heading}\n")
    end = text.index("\n## ", start + 1)
    return re.findall(r"```(sh|python)\n(.*?)```", text[start:end], flags=re.S)


def run_doc_blocks(blocks, gridfmu_bin: Path, cwd: Path):
    """Run `blocks` in order in `cwd` as a user pastes them (sh under bash -euo pipefail, python
    with this interpreter), with the gridfmu binary's folder and this interpreter's (its console
    scripts, e.g. fmutool) first on the PATH; each must exit 0. Returns their stdouts."""
    import sys

    env = dict(os.environ)
    env["PATH"] = os.pathsep.join([str(gridfmu_bin.parent), str(Path(sys.executable).parent),
                                   env.get("PATH", "")])
    printed = []
    for i, (kind, code) in enumerate(blocks):
        if kind == "sh":
            cmd = ["bash", "-euo", "pipefail", "-c", code]
        else:
            script = cwd / f"block{i}.py"
            script.write_text(code)
            cmd = [sys.executable, str(script)]
        p = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True, timeout=600)
        assert p.returncode == 0, f"block {i} ({kind}) failed:\n{code}\n{p.stdout}\n{p.stderr}"
        printed.append(p.stdout)
    return printed


def read_csv(path: Path):
    """-> (header, float64 array of rows). Uses float(), which round-trips shortest decimals."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header = [h.strip().strip('"') for h in rows[0]]
    data = np.array([[float(x) for x in r] for r in rows[1:] if r], dtype=float)
    return header, data


def run_cosim(gridfmu_bin, fmus: dict, stop, step, out_dir, *, connect=(), params=None,
              input_csv=None, record=(), ordering="gauss-seidel", start=0.0, timeout=60):
    """Run `gridfmu cosim`; returns {column: np.array} (time included)."""
    out = Path(out_dir) / f"cosim-{time.monotonic_ns()}.csv"
    cmd = [str(gridfmu_bin), "cosim"]
    for name, path in fmus.items():
        cmd += ["--fmu", f"{name}={path}"]
    for a, b in connect:
        cmd += ["--connect", a, b]
    for k, v in (params or {}).items():
        cmd += ["--param", f"{k}={v!r}" if isinstance(v, float) else f"{k}={v}"]
    if input_csv is not None:
        cmd += ["--input", str(input_csv)]
    for r in record:
        cmd += ["--record", r]
    cmd += ["--start-time", repr(float(start)), "--stop-time", repr(float(stop)),
            "--step", repr(float(step)), "--ordering", ordering, "--out", str(out)]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    assert p.returncode == 0, f"gridfmu cosim failed ({p.returncode}):\n{' '.join(cmd)}\n" \
                              f"stdout: {p.stdout}\nstderr: {p.stderr}"
    header, data = read_csv(out)
    assert header[0] == "time"
    return {h: data[:, i] for i, h in enumerate(header)}


# --------------------------------------------------------------------------------------------
# A short summary of measured figures, printed at the end of the run.
# --------------------------------------------------------------------------------------------
_FIGURES: list[tuple[str, str]] = []


def report(name: str, value):
    """Record a measured figure for the end-of-run summary."""
    if not isinstance(value, (bool, np.bool_, int, str)):
        value = f"{float(value):.3e}"
    for i, (n, v) in enumerate(_FIGURES):
        if n == name:  # same figure from several parametrised tests: one line
            _FIGURES[i] = (n, f"{v}, {value}")
            return
    _FIGURES.append((name, str(value)))


@pytest.fixture
def figures():
    return report


def pytest_terminal_summary(terminalreporter, exitstatus, config):
    tr = terminalreporter
    stats = {k: len(v) for k, v in tr.stats.items() if k in ("passed", "failed", "error",
                                                             "skipped", "xfailed")}
    tr.section("gridfmu FMU validation summary")
    tr.write_line("tests: " + ", ".join(f"{v} {k}" for k, v in sorted(stats.items())))
    for name, value in _FIGURES:
        tr.write_line(f"  {name}: {value}")
