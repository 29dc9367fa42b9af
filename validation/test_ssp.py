"""The SSP 1.0 packages `gridfmu export` writes beside the FMUs (`NewEngland39_RobustExcitation.ssp`,
`NewEngland39_Ieee421Baseline.ssp`), run by `fmpy.ssp.simulation.simulate_ssp`, against
`gridfmu cosim` with the same FMUs, wiring and step.

fmpy's SSP master (fmpy/ssp/simulation.py, 0.3.32) is a Jacobi scheme: every component steps with
the connector values of the previous point, then the connections are applied. Its connectors start
at 0 (gridfmu's deviation signals are 0 at the operating point, so this is the exchange after
initialisation), its time is a running sum of the step, and its row k, stamped t_k, holds the
values after the step to t_{k+1}. So row k is compared with gridfmu's Jacobi point k + 1.

Stated tolerance: |a - b| <= 1e-9 * max(1, |b|) on every plant signal and on the controller outputs
without direct feedthrough. Outputs with feedthrough (the PSS's Vs, ESAC1A's Efd) are recorded by
fmpy before the next inputs are set and by gridfmu after, so they differ by the feedthrough times
the input's change over one step; for RobustExcitation's Vs that term is computed from the design
and removed, and the rest must meet the same tolerance.

fmpy's simulate_ssp does not apply the SSD's ParameterBindings itself (it takes a `parameter_set`
argument); for the `vc` package the test reads the binding out of the SSD with fmpy's reader and
passes it on.
"""

import json
import subprocess
import zipfile

import numpy as np
import pytest

from conftest import feedthrough_outputs, pair_wiring, run_cosim, ssp_stop_time

H = 0.005  # the stop time: the scenario's, from the SSD's DefaultExperiment
PLANT = ["G4.Vt", "G4.P", "G2.Vt", "G2.Q", "G2.delta", "G4.delta", "G5.delta"]
PAIRS = {
    # plant-config -> (ssp name, partner instance, partner fmu); the wiring is the SSD's
    "designed": ("NewEngland39_RobustExcitation", "ctrl", "RobustExcitation.fmu"),
    "vc": ("NewEngland39_RobustExcitation", "ctrl", "RobustExcitation.fmu"),
    "baseline-fmu": ("NewEngland39_Ieee421Baseline", "base", "Ieee421Baseline.fmu"),
}


@pytest.fixture(scope="module", params=sorted(PAIRS))
def exported(request, gridfmu_bin, design_file, tmp_path_factory):
    pc = request.param
    out = tmp_path_factory.mktemp(f"ssp-{pc}")
    p = subprocess.run([str(gridfmu_bin), "export", "--out", str(out), "--scenario", "line5-6-2lg",
                        "--plant-config", pc, "--design", str(design_file("A"))],
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    return pc, out


def ssp_parameters(ssp):
    """The SSD's inline ParameterBindings as one fmpy ParameterSet with `component.variable` names
    (what simulate_ssp's parameter_set expects); Boolean literals as 0/1."""
    from fmpy.ssp.ssd import Parameter, ParameterSet, find_components, read_ssd

    ps = ParameterSet(name="bindings")
    for c in find_components(read_ssd(str(ssp)).system):
        for b in c.parameterBindings:
            for values in b.parameterValues:
                for p in values.parameters:
                    v = p.value
                    if p.type == "Boolean":
                        v = 1.0 if v in ("true", "1") else 0.0
                    ps.parameters.append(Parameter(name=f"{c.name}.{p.name}", type=p.type,
                                                   value=float(v)))
    return ps


def test_the_ssd_validates_against_the_ssp_schema(exported):
    from fmpy.ssp.ssd import read_ssd

    pc, out = exported
    name = PAIRS[pc][0]
    ssd = read_ssd(str(out / f"{name}.ssp"), validate=True)  # raises on a schema violation
    comps = [e.name for e in ssd.system.elements]
    assert comps == ["plant", PAIRS[pc][1]]
    with zipfile.ZipFile(out / f"{name}.ssp") as z:
        names = set(z.namelist())
    assert {"SystemStructure.ssd", "resources/plant_NewEngland39.fmu"} <= names


def test_simulate_ssp_agrees_with_gridfmu(exported, tmp_path, gridfmu_bin, figures):
    from fmpy.ssp.simulation import simulate_ssp

    pc, out = exported
    name, partner, partner_fmu = PAIRS[pc]
    ssp = out / f"{name}.ssp"
    # gridfmu's master gets the wiring the SSD states (the one of `studies::pairs::pairing`).
    wires, bindings = pair_wiring(ssp)
    # The partner's connected outputs without direct feedthrough (its ModelStructure says which).
    direct = [a.split(".", 1)[1] for a, _ in wires if a.startswith(f"{partner}.")]
    direct = [v for v in direct if v not in feedthrough_outputs(out / partner_fmu)]
    params = ssp_parameters(ssp)
    if pc == "vc":
        assert [(p.name, p.value) for p in params.parameters] == [("ctrl.enablePss", 0.0)]
    else:
        assert params.parameters == []
    stop = ssp_stop_time(ssp)
    res = simulate_ssp(str(ssp), stop_time=stop, step_size=H,
                       parameter_set=params if params.parameters else None)

    fmus = {"plant": out / "NewEngland39.fmu", partner: out / partner_fmu}
    record = [f"plant.{s}" for s in PLANT] + [a for a, _ in wires]
    assert bindings == {p.name: p.value for p in params.parameters}
    cosim_params = {k: int(v) for k, v in bindings.items()} or None  # enablePss is a Boolean
    ours = run_cosim(gridfmu_bin, fmus, stop, H, tmp_path, connect=wires, record=record,
                     ordering="jacobi", params=cosim_params, timeout=300)
    n = len(ours["time"]) - 1
    assert len(res) >= n
    # fmpy's row k is stamped t_k and holds the values at t_{k+1}.
    assert np.max(np.abs(res["time"][:n] + H - ours["time"][1:])) < 1e-9

    def rel(a, b):
        return float(np.max(np.abs(a - b) / np.maximum(1.0, np.abs(b))))

    worst = 0.0
    for s in [f"plant.{s}" for s in PLANT] + [f"{partner}.{v}" for v in direct]:
        worst = max(worst, rel(res[s][:n], ours[s][1:]))
    figures(f"SSP {pc} (line5-6-2lg, {stop:g} s at {H * 1e3:g} ms): fmpy simulate_ssp vs gridfmu",
            f"{worst:.2e} relative")
    assert worst <= 1e-9, worst

    if partner == "ctrl":
        # G2.Vs: remove the feedthrough term D (dOmega(t_{k+1}) - dOmega(t_k)) where no limit
        # is active; D = Kstab T1 T3 / (T2 T4) from the design inside the FMU.
        with zipfile.ZipFile(out / partner_fmu) as z:
            cfg = json.loads(z.read("resources/gridfmu.json"))
        pss = next(v for k, v in _walk(cfg) if k == "pss")
        d = pss["Kstab"] * pss["T1"] * pss["T3"] / (pss["T2"] * pss["T4"])
        if pc == "vc":
            d = 0.0  # enablePss = false: Vs is 0 in both
        w = ours["plant.G2.dOmega"]
        vs_ours = ours["ctrl.G2.Vs"][1:]
        expected = vs_ours - d * (w[1:] - w[:-1])
        free = np.abs(vs_ours) < 0.999 * pss["VsMax"]
        lag = rel(res["ctrl.G2.Vs"][:n][free], expected[free])
        figures(f"SSP {pc}: G2.Vs after removing the feedthrough term", f"{lag:.2e} relative")
        assert lag <= 1e-9, lag
    # The disturbance is really there: G2's voltage dips during the fault.
    assert res["plant.G2.Vt"].min() < 0.9 * res["plant.G2.Vt"][0]


def _walk(obj):
    """(key, value) pairs of a nested JSON object, depth first."""
    if isinstance(obj, dict):
        for k, v in obj.items():
            yield k, v
            yield from _walk(v)
    elif isinstance(obj, list):
        for v in obj:
            yield from _walk(v)
