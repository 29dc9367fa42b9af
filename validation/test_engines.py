"""Other co-simulation engines run gridfmu's FMUs (issue 14, part 3, begun): DNV's libcosim
(PyPI `libcosimpy`, the Open Simulation Platform's engine) runs the designed pair wired by hand
from its SSP package's connections, and both SSP packages as they are (their step from the SSD's
OSP annotation); Vico/ecos runs both SSP packages; fmu-manipulation-toolbox's checker passes
every FMU of the export.

libcosim's fixed-step algorithm is a Jacobi scheme: at each point every slave's inputs are set from
the outputs of the previous point, then all step. Its time-series sample k is the value at t_k = k·h,
so it is compared with `gridfmu cosim --ordering jacobi` row k. Stated tolerance on every signal
without direct feedthrough: |a - b| <= 1e-12 * max(1, |b|). libcosim reads outputs before it sets
the new inputs, gridfmu after (README, "Commands"), so an output with direct feedthrough (the PSS's
G2.Vs) differs by the feedthrough term; that difference is measured and reported, not bounded
(docs/interop.md).
"""

import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import fmpy
import numpy as np
import pytest

from conftest import pair_wiring, run_cosim

H = 0.005
STOP = 10.0
SCENARIO = "line5-6-2lg"
NO_FEEDTHROUGH = ["plant.G4.Vt", "plant.G4.P", "plant.G2.Vt", "plant.G2.delta", "ctrl.G4.Vc"]


@pytest.fixture(scope="module")
def pair(gridfmu_bin, design_file, tmp_path_factory):
    out = tmp_path_factory.mktemp("engines")
    p = subprocess.run([str(gridfmu_bin), "export", "--out", str(out), "--scenario", SCENARIO,
                        "--design", str(design_file("A"))],
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    return out


def libcosim_run(fmus: dict, wires, signals, stop, h):
    """Run `fmus` {instance: path} wired by `wires` in libcosim; {signal: samples at k*h}."""
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    ex = CosimExecution.from_step_size(step_size=int(round(h * 1e9)))  # nanoseconds
    index, refs = {}, {}
    for name, path in fmus.items():
        index[name] = ex.add_local_slave(CosimLocalSlave(fmu_path=str(path), instance_name=name))
        refs[name] = {v.name: v.valueReference
                      for v in fmpy.read_model_description(str(path)).modelVariables}

    def at(signal):
        inst, var = signal.split(".", 1)
        return index[inst], refs[inst][var]

    for a, b in wires:
        ex.connect_real_variables(*at(a), *at(b))
    n = int(round(stop / h))
    observer = CosimObserver.create_time_series(buffer_size=n + 10)
    ex.add_observer(observer)
    for s in signals:
        observer.start_time_series(*at(s), CosimVariableType.REAL)
    assert ex.simulate_until(target_time=int(round(stop * 1e9)))
    result = {}
    for s in signals:
        times, _steps, values = observer.time_series_real_samples(*at(s), from_step=0,
                                                                   sample_count=n + 1)
        result["time"] = np.array(times, dtype=float) * 1e-9
        result[s] = np.array(values, dtype=float)
    return result


def test_libcosim_runs_the_designed_pair_as_gridfmu_does(pair, gridfmu_bin, tmp_path, figures):
    wires, bindings = pair_wiring(pair / "NewEngland39_RobustExcitation.ssp")
    assert bindings == {}  # `designed`: nothing bound
    fmus = {"plant": pair / "NewEngland39.fmu", "ctrl": pair / "RobustExcitation.fmu"}
    signals = NO_FEEDTHROUGH + ["ctrl.G2.Vs"]
    theirs = libcosim_run(fmus, wires, signals, STOP, H)
    ours = run_cosim(gridfmu_bin, fmus, STOP, H, tmp_path, connect=wires, record=signals,
                     ordering="jacobi")
    n = len(theirs["time"])
    assert n >= int(round(STOP / H)), n
    assert np.max(np.abs(theirs["time"] - ours["time"][:n])) < 1e-9
    worst = 0.0
    for s in NO_FEEDTHROUGH:
        a, b = theirs[s], ours[s][:n]
        worst = max(worst, float(np.max(np.abs(a - b) / np.maximum(1.0, np.abs(b)))))
    figures(f"libcosim, designed pair ({SCENARIO}, {STOP:g} s at {H * 1e3:g} ms, Jacobi): "
            "max relative difference from gridfmu, outputs without feedthrough", worst)
    assert worst <= 1e-12, worst
    # The fault shows: the run is not a flat one that would agree trivially.
    assert np.min(theirs["plant.G2.Vt"]) < 0.9
    vs = float(np.max(np.abs(theirs["ctrl.G2.Vs"] - ours["ctrl.G2.Vs"][:n])))
    figures("libcosim: max |G2.Vs - gridfmu's| (feedthrough output, sampled before the inputs are "
            "set, pu)", vs)


@pytest.fixture(scope="module", params=["designed", "baseline-fmu"])
def package(request, gridfmu_bin, design_file, tmp_path_factory):
    """`gridfmu export --plant-config K`: (K, folder, partner instance, partner FMU, SSP package)."""
    pc = request.param
    out = tmp_path_factory.mktemp(f"engines-ssp-{pc}")
    p = subprocess.run([str(gridfmu_bin), "export", "--out", str(out), "--scenario", SCENARIO,
                        "--plant-config", pc, "--design", str(design_file("A"))],
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    model = "Ieee421Baseline" if pc == "baseline-fmu" else "RobustExcitation"
    partner = "base" if pc == "baseline-fmu" else "ctrl"
    return pc, out, partner, f"{model}.fmu", out / f"NewEngland39_{model}.ssp"


def test_libcosim_runs_the_ssp_packages_from_their_own_step(package, gridfmu_bin, tmp_path,
                                                            figures):
    """The package alone: libcosim reads the communication step from the SSD's OSP annotation
    (without it libcosim 0.0.6 has no algorithm and crashes), the FMUs and the wiring from the
    package; the run agrees with gridfmu's Jacobi run of the same FMUs and wiring."""
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver

    pc, out, partner, partner_fmu, ssp = package
    wires, _ = pair_wiring(ssp)
    ex = CosimExecution.from_ssp_file(str(ssp))  # no step given: the package's own
    index = {s.name.decode(): s.index for s in ex.slave_infos()}
    assert set(index) == {"plant", partner}, index
    refs = {"plant": {v.name: v.valueReference for v in
                      fmpy.read_model_description(str(out / "NewEngland39.fmu")).modelVariables}}
    plant_signals = ["G4.Vt", "G4.P", "G2.Vt", "G2.delta"]
    n = int(round(STOP / H))
    observer = CosimObserver.create_time_series(buffer_size=n + 10)
    ex.add_observer(observer)
    for v in plant_signals:
        observer.start_time_series(index["plant"], refs["plant"][v], CosimVariableType.REAL)
    assert ex.simulate_until(target_time=int(round(STOP * 1e9)))
    fmus = {"plant": out / "NewEngland39.fmu", partner: out / partner_fmu}
    ours = run_cosim(gridfmu_bin, fmus, STOP, H, tmp_path, connect=wires,
                     record=[f"plant.{v}" for v in plant_signals], ordering="jacobi")
    worst = 0.0
    for v in plant_signals:
        times, _steps, values = observer.time_series_real_samples(
            index["plant"], refs["plant"][v], from_step=0, sample_count=n + 1)
        assert len(values) >= n, (v, len(values))
        assert abs(times[1] - H * 1e9) < 1, "the package's step is 5 ms"
        a, b = np.array(values), ours[f"plant.{v}"][:len(values)]
        worst = max(worst, float(np.max(np.abs(a - b) / np.maximum(1.0, np.abs(b)))))
    figures(f"libcosim, SSP package {pc} ({SCENARIO}, its own 5 ms step): max relative "
            "difference from gridfmu (Jacobi), plant signals", worst)
    assert worst <= 1e-12, worst


def test_ecos_runs_the_ssp_packages_as_gridfmu_does(package, gridfmu_bin, tmp_path, figures):
    """Vico/ecos (PyPI `ecospy`, needs Debian's libtbb12, which test.sh installs) loads each
    package and steps it at 5 ms; its fixed-step scheme is Jacobi, so it is compared with
    gridfmu's Jacobi run, sample k against row k (bound 1e-12 relative)."""
    from ecospy import EcosSimulation

    pc, out, partner, partner_fmu, ssp = package
    wires, _ = pair_wiring(ssp)
    signals = ["G4.Vt", "G4.P", "G2.Vt", "G2.delta"]
    rows = []
    with EcosSimulation(ssp_path=str(ssp), step_size=H) as sim:
        sim.init()
        rows.append([sim.get_real(f"plant::{v}") for v in signals])
        for _ in range(int(round(STOP / H))):
            sim.step()
            rows.append([sim.get_real(f"plant::{v}") for v in signals])
        assert abs(sim.get_time() - STOP) < 1e-9
    theirs = np.array(rows)
    fmus = {"plant": out / "NewEngland39.fmu", partner: out / partner_fmu}
    ours = run_cosim(gridfmu_bin, fmus, STOP, H, tmp_path, connect=wires,
                     record=[f"plant.{v}" for v in signals], ordering="jacobi")
    worst = 0.0
    for k, v in enumerate(signals):
        b = ours[f"plant.{v}"]
        assert len(b) == len(theirs)
        worst = max(worst, float(np.max(np.abs(theirs[:, k] - b) / np.maximum(1.0, np.abs(b)))))
    figures(f"ecos, SSP package {pc} ({SCENARIO}, 5 ms): max relative difference from gridfmu "
            "(Jacobi), plant signals", worst)
    assert worst <= 1e-12, worst


def fmutool(*args):
    exe = Path(sys.executable).parent / "fmutool"
    tool = str(exe) if exe.exists() else shutil.which("fmutool")
    assert tool, "fmutool (fmu-manipulation-toolbox, validation/requirements.txt) is not installed"
    return subprocess.run([tool, *args], capture_output=True, text=True, timeout=120)


def test_fmu_manipulation_toolbox_finds_every_fmu_compliant(pair, tmp_path):
    fmus = sorted(pair.glob("*.fmu"))
    assert [f.name for f in fmus] == ["Ieee421Baseline.fmu", "NewEngland39.fmu",
                                      "RobustExcitation.fmu"]
    for f in fmus:
        p = fmutool("-input", str(f), "-check")
        text = p.stdout + p.stderr
        assert p.returncode == 0, text
        assert "seems to be compliant with FMI-2.0" in text, f"{f.name}: {text}"
        assert "No semantic error" in text, f"{f.name}: {text}"
    # The checker can fail: a description whose variable table contradicts its structure.
    broken = tmp_path / "broken.fmu"
    with zipfile.ZipFile(pair / "RobustExcitation.fmu") as src, \
            zipfile.ZipFile(broken, "w") as dst:
        for item in src.infolist():
            data = src.read(item.filename)
            if item.filename == "modelDescription.xml":
                data = data.replace(b'causality="output"', b'causality="input"', 1)
            dst.writestr(item, data)
    p = fmutool("-input", str(broken), "-check")
    text = p.stdout + p.stderr
    assert "semantic error(s) against the FMI-2 standard" in text, text
    assert "<Outputs> lists 'G4.Vc', which is not an output" in text, text
