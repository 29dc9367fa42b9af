"""Other co-simulation engines run gridfmu's FMUs: DNV's libcosim (PyPI `libcosimpy`, the Open
Simulation Platform's engine) runs every FMU alone, the designed pair wired by hand from its SSP
package's connections, and both SSP packages as they are (their step from the SSD's OSP
annotation); Vico/ecos runs every FMU alone and both SSP packages; fmu-manipulation-toolbox's
checker passes every FMU of the export, and its `fmucontainer` puts the pair into one FMU that
fmpy runs as gridfmu's Gauss-Seidel master does.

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


ALONE = {  # FMU -> outputs compared when it runs alone, its inputs at their start values (0)
    "NewEngland39": ["G4.Vt", "G4.P", "G2.Vt", "G2.delta", "G2.dOmega", "G4.dVtr"],
    "RobustExcitation": ["G4.Vc", "G2.Vs"],
    "Ieee421Baseline": ["G4.dEfd", "G2.Vs"],
}
ALONE_STOP = 2.0  # s: the plant's line 5-6 fault (1.0-1.15 s) and 0.85 s after it


def ecos_alone(fmu: Path, signals, stop, h):
    """Run one FMU alone in ecos, as a one-model simulation structure."""
    from ecospy import EcosSimulation
    from ecospy.EcosSimulationStructure import EcosSimulationStructure

    rows = []
    structure = EcosSimulationStructure()
    structure.add_model("alone", fmu)
    with EcosSimulation(structure=structure, step_size=h) as sim:
        sim.init()
        rows.append([sim.get_real(f"alone::{v}") for v in signals])
        for _ in range(int(round(stop / h))):
            sim.step()
            rows.append([sim.get_real(f"alone::{v}") for v in signals])
    return np.array(rows)


@pytest.mark.parametrize("model", list(ALONE))
@pytest.mark.parametrize("engine", ["libcosim", "ecos"])
def test_every_fmu_runs_alone_as_in_gridfmu(engine, model, pair, gridfmu_bin, tmp_path, figures):
    """Each FMU of the export alone, 2 s at 5 ms (the plant through its line 5-6 fault, the
    controllers at their operating point): sample k against gridfmu's row k, bound 1e-12
    relative (no coupling, so no ordering to match)."""
    fmu = pair / f"{model}.fmu"
    signals = ALONE[model]
    ours = run_cosim(gridfmu_bin, {"alone": fmu}, ALONE_STOP, H, tmp_path,
                     record=[f"alone.{v}" for v in signals])
    if engine == "libcosim":
        r = libcosim_run({"alone": fmu}, [], [f"alone.{v}" for v in signals], ALONE_STOP, H)
        theirs = np.column_stack([r[f"alone.{v}"] for v in signals])
    else:
        theirs = ecos_alone(fmu, signals, ALONE_STOP, H)
    # libcosim's series holds the samples at 0 … 2 s − h, ecos's the end point too.
    n = min(len(theirs), int(round(ALONE_STOP / H)) + 1)
    assert n >= int(round(ALONE_STOP / H)), len(theirs)
    worst = 0.0
    for k, v in enumerate(signals):
        a, b = theirs[:n, k], ours[f"alone.{v}"][:n]
        worst = max(worst, float(np.max(np.abs(a - b) / np.maximum(1.0, np.abs(b)))))
    figures(f"{engine}, {model}.fmu alone ({ALONE_STOP:g} s): max relative difference from "
            "gridfmu", worst)
    assert worst <= 1e-12, worst
    if model == "NewEngland39":
        assert np.min(theirs[:, signals.index("G2.Vt")]) < 0.9, "the fault shows"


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


@pytest.fixture(scope="module", params=["designed", "vc", "baseline-fmu"])
def package(request, gridfmu_bin, design_file, tmp_path_factory):
    """`gridfmu export --plant-config K`: (K, folder, partner instance, partner FMU, SSP package).
    `vc`'s package binds the controller's parameter enablePss = false (G2's PSS off): an engine
    that ignored the binding would run the designed pair and miss by far more than the bound."""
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
    wires, bindings = pair_wiring(ssp)
    assert bindings == ({"ctrl.enablePss": 0.0} if pc == "vc" else {}), bindings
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
    ours = run_cosim(gridfmu_bin, fmus, STOP, H, tmp_path, connect=wires, params=bindings,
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
    wires, bindings = pair_wiring(ssp)
    assert bindings == ({"ctrl.enablePss": 0.0} if pc == "vc" else {}), bindings
    signals = ["G4.Vt", "G4.P", "G2.Vt", "G2.delta"]
    rows = []
    with EcosSimulation(ssp_path=str(ssp), step_size=H) as sim:
        # ecos applies an SSD's parameter set only when it is named (`vc`'s is "ctrl").
        sim.init(parameter_set="ctrl" if bindings else None)
        rows.append([sim.get_real(f"plant::{v}") for v in signals])
        for _ in range(int(round(STOP / H))):
            sim.step()
            rows.append([sim.get_real(f"plant::{v}") for v in signals])
        assert abs(sim.get_time() - STOP) < 1e-9
    theirs = np.array(rows)
    fmus = {"plant": out / "NewEngland39.fmu", partner: out / partner_fmu}
    ours = run_cosim(gridfmu_bin, fmus, STOP, H, tmp_path, connect=wires, params=bindings,
                     record=[f"plant.{v}" for v in signals], ordering="jacobi")
    worst = 0.0
    for k, v in enumerate(signals):
        b = ours[f"plant.{v}"]
        assert len(b) == len(theirs)
        worst = max(worst, float(np.max(np.abs(theirs[:, k] - b) / np.maximum(1.0, np.abs(b)))))
    figures(f"ecos, SSP package {pc} ({SCENARIO}, 5 ms): max relative difference from gridfmu "
            "(Jacobi), plant signals", worst)
    assert worst <= 1e-12, worst


def ecos_binary(name):
    """ecospy ships ecos's command line and its FMU proxy beside the library."""
    import ecospy

    exe = Path(ecospy.__file__).parent / "binaries" / name
    assert exe.is_file(), exe
    exe.chmod(exe.stat().st_mode | 0o111)  # the wheel does not keep the execute bit
    return exe


def test_ecos_command_line_runs_the_ssp_packages_as_gridfmu_does(package, gridfmu_bin, tmp_path,
                                                                 figures):
    """`ecos simulate --path PACKAGE.ssp --stepSize 0.005 --stopTime 10` (ecos's own command
    line) writes a CSV of every variable at t = 0 … 9.995 s, printed with 6 decimals; its plant
    signals against gridfmu's Jacobi run, row for row. Bound: half a unit of the last printed
    decimal, 5e-7 absolute (the CSV's resolution; the engine itself agrees to 1e-12 above)."""
    pc, out, partner, partner_fmu, ssp = package
    ecos_binary("proxyfmu")
    _, bindings = pair_wiring(ssp)
    named = ["--parameterSet", "ctrl"] if bindings else []  # applied only when named
    p = subprocess.run([str(ecos_binary("ecos")), "simulate", "--path", str(ssp), "--stopTime",
                        repr(STOP), "--stepSize", repr(H), "-l", "err", *named], cwd=tmp_path,
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stdout + p.stderr
    csv_path = tmp_path / f"{ssp.stem}.csv"
    with open(csv_path) as f:
        # ", " separates the columns; names such as ctrl::Ac[4,1][REAL] hold a bare comma.
        header = [h.strip() for h in f.readline().rstrip().rstrip(",").split(", ")]
        data = np.array([[float(x) for x in line.rstrip().rstrip(",").split(", ")]
                         for line in f if line.strip()])
    assert data.shape[1] == len(header), (data.shape, len(header))
    signals = ["G4.Vt", "G4.P", "G2.Vt", "G2.delta"]
    wires, bindings = pair_wiring(ssp)
    assert bindings == ({"ctrl.enablePss": 0.0} if pc == "vc" else {}), bindings
    fmus = {"plant": out / "NewEngland39.fmu", partner: out / partner_fmu}
    ours = run_cosim(gridfmu_bin, fmus, STOP, H, tmp_path, connect=wires, params=bindings,
                     record=[f"plant.{v}" for v in signals], ordering="jacobi")
    t = data[:, header.index("time")]
    assert len(t) == int(round(STOP / H)) and abs(t[-1] - (STOP - H)) < 1e-9
    worst = 0.0
    for v in signals:
        a = data[:, header.index(f"plant::{v}[REAL]")]
        b = ours[f"plant.{v}"][:len(a)]
        worst = max(worst, float(np.max(np.abs(a - b))))
    figures(f"ecos command line, SSP package {pc} ({SCENARIO}): max |difference| from gridfmu "
            "(Jacobi), plant signals, 6 printed decimals", worst)
    assert worst <= 5e-7 + 1e-12 * 1000, worst  # plus round-off of values up to ~1000 (MW)


def test_ecos_runs_each_fmu_in_its_own_process_as_gridfmu_does(pair, gridfmu_bin, tmp_path,
                                                               figures, monkeypatch):
    """ecos's `proxyfmu://localhost?file=…` models: each FMU in a process of its own (ecos's
    proxyfmu server), the pair wired as its SSP package wires it, 10 s at 5 ms; plant signals
    against gridfmu's Jacobi run (bound 1e-12 relative)."""
    from ecospy import EcosSimulation
    from ecospy.EcosSimulationStructure import EcosSimulationStructure

    ecos_binary("proxyfmu")
    # Each proxy process writes logs/<instance>.txt into the working folder: not the repository.
    monkeypatch.chdir(tmp_path)
    wires, _ = pair_wiring(pair / "NewEngland39_RobustExcitation.ssp")
    fmus = {"plant": pair / "NewEngland39.fmu", "ctrl": pair / "RobustExcitation.fmu"}
    structure = EcosSimulationStructure()
    for name, path in fmus.items():
        structure.add_model(name, f"proxyfmu://localhost?file={path}")
    for a, b in wires:
        structure.make_real_connection(a.replace(".", "::", 1), b.replace(".", "::", 1))
    signals = ["G4.Vt", "G4.P", "G2.Vt", "G2.delta"]
    rows = []
    with EcosSimulation(structure=structure, step_size=H) as sim:
        sim.init()
        rows.append([sim.get_real(f"plant::{v}") for v in signals])
        for _ in range(int(round(STOP / H))):
            sim.step()
            rows.append([sim.get_real(f"plant::{v}") for v in signals])
    theirs = np.array(rows)
    ours = run_cosim(gridfmu_bin, fmus, STOP, H, tmp_path, connect=wires,
                     record=[f"plant.{v}" for v in signals], ordering="jacobi")
    worst = 0.0
    for k, v in enumerate(signals):
        b = ours[f"plant.{v}"]
        assert len(b) == len(theirs)
        worst = max(worst, float(np.max(np.abs(theirs[:, k] - b) / np.maximum(1.0, np.abs(b)))))
    figures(f"ecos, one process per FMU (proxyfmu), designed pair ({SCENARIO}): max relative "
            "difference from gridfmu (Jacobi), plant signals", worst)
    assert worst <= 1e-12, worst
    assert np.min(theirs[:, signals.index("G2.Vt")]) < 0.9, "the fault shows"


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


def test_fmucontainer_runs_the_pair_in_one_fmu_as_gridfmu_does(pair, gridfmu_bin, tmp_path,
                                                               figures):
    """fmu-manipulation-toolbox's `fmucontainer -sequential` builds one FMU holding the plant and
    the controller, wired as the SSP package wires them (its CSV description, written here);
    fmpy runs that FMU. Sequential mode steps the plant, then the controller with the plant's new
    outputs: gridfmu's Gauss-Seidel order. Bound: 1e-12 relative on every exposed output, the
    feedthrough ones included (the container sets inputs before it samples, as gridfmu does)."""
    wires, _ = pair_wiring(pair / "NewEngland39_RobustExcitation.ssp")
    name = {"plant": "NewEngland39.fmu", "ctrl": "RobustExcitation.fmu"}
    exposed = ["plant.G4.Vt", "plant.G2.Vt", "plant.G2.delta", "ctrl.G4.Vc", "ctrl.G2.Vs"]
    lines = ["rule;from_fmu;from_port;to_fmu;to_port"]
    lines += [f"FMU;{f};;;" for f in name.values()]
    for a, b in wires:
        (ia, va), (ib, vb) = a.split(".", 1), b.split(".", 1)
        lines.append(f"LINK;{name[ia]};{va};{name[ib]};{vb}")
    for s in exposed:
        inst, var = s.split(".", 1)
        lines.append(f"OUTPUT;{name[inst]};{var};;{s}")
    work = tmp_path / "container"
    work.mkdir()
    for f in name.values():
        shutil.copy(pair / f, work / f)
    (work / "pair.csv").write_text("\n".join(lines) + "\n")
    exe = Path(sys.executable).parent / "fmucontainer"
    tool = str(exe) if exe.exists() else shutil.which("fmucontainer")
    assert tool, "fmucontainer (fmu-manipulation-toolbox) is not installed"
    p = subprocess.run([tool, "-container", f"pair.csv:{H}", "-fmu-directory", str(work),
                        "-sequential"], capture_output=True, text=True, timeout=300)
    assert p.returncode == 0 and (work / "pair.fmu").is_file(), p.stdout + p.stderr
    r = fmpy.simulate_fmu(str(work / "pair.fmu"), stop_time=STOP, step_size=H,
                          output_interval=H, output=exposed)
    ours = run_cosim(gridfmu_bin, {"plant": pair / name["plant"], "ctrl": pair / name["ctrl"]},
                     STOP, H, tmp_path, connect=wires, record=exposed, ordering="gauss-seidel")
    n = int(round(STOP / H)) + 1
    assert len(r) == n and len(ours["time"]) == n
    assert np.max(np.abs(r["time"] - ours["time"])) < 1e-9
    worst = 0.0
    for s in exposed:
        a, b = np.asarray(r[s], dtype=float), ours[s]
        worst = max(worst, float(np.max(np.abs(a - b) / np.maximum(1.0, np.abs(b)))))
    figures(f"fmucontainer -sequential in fmpy, designed pair ({SCENARIO}): max relative "
            "difference from gridfmu (Gauss-Seidel), every exposed output", worst)
    assert worst <= 1e-12, worst
    assert np.min(r["plant.G2.Vt"]) < 0.9, "the fault shows"
