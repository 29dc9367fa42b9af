"""The FMUs' win64 binaries, run under Wine, against their linux64 binaries.

`./test.sh` cross-builds the FMUs' DLL and gridfmu's own tools for x86_64-pc-windows-gnu
(README, "Platforms") and points GRIDFMU_WIN64_DIR at them. Each test runs a Windows build of
gridfmu (`gridfmu.exe cosim`, the conformance matrix, `state_transfer.exe`) under Wine on the
win64 binaries inside the exported FMUs, and the Linux build of the same tool on their linux64
binaries, and compares. Stated tolerance: none. The models compute their elementary functions
in Rust (crates/models/src/numeric/math.rs), not in the platform's C library, so both
platforms compute the same bits; each comparison is of whole CSV files, byte for byte.

The Wine prefix is made fresh for the session. Wine 8 lacks Windows 10's bcryptprimitives.dll,
which Rust's standard library imports (ProcessPrng); the fixture builds a stand-in of a few
lines (tests/fixtures/wine/bcryptprimitives.c) into the prefix's system32. Real Windows has
the DLL, and the FMUs need nothing else.
"""
import os
import shutil
import subprocess
import zipfile
from pathlib import Path

import pytest

from conftest import report

ROOT = Path(__file__).resolve().parents[1]
GRIDFMU_FMUS = ["NewEngland39", "RobustExcitation", "Ieee421Baseline"]
PAIR = ["--connect", "plant.G4.dVtr", "ctrl.G4.dVtr", "--connect", "plant.G2.dOmega",
        "ctrl.G2.dOmega", "--connect", "ctrl.G4.Vc", "plant.G4.Vc", "--connect", "ctrl.G2.Vs",
        "plant.G2.Vs"]
# System DLLs of Windows 10 and later that the win64 binary may import (and nothing else).
SYSTEM_DLLS = {"kernel32.dll", "msvcrt.dll", "ntdll.dll", "userenv.dll", "ws2_32.dll",
               "bcryptprimitives.dll", "advapi32.dll", "api-ms-win-core-synch-l1-2-0.dll"}


@pytest.fixture(scope="module")
def win64_dir() -> Path:
    d = os.environ.get("GRIDFMU_WIN64_DIR")
    if not d:
        pytest.skip("GRIDFMU_WIN64_DIR is not set: ./test.sh builds the win64 tools "
                    "(target/x86_64-pc-windows-gnu/wine-tools) and sets it")
    p = Path(d)
    for exe in ["gridfmu.exe", "examples/conformance.exe", "examples/state_transfer.exe"]:
        if not (p / exe).is_file():
            pytest.fail(f"GRIDFMU_WIN64_DIR={d} has no {exe}")
    for tool in ["wine", "wineboot", "wineserver", "x86_64-w64-mingw32-gcc"]:
        if shutil.which(tool) is None:
            pytest.fail(f"{tool} is not installed (Debian: wine64, gcc-mingw-w64-x86-64)")
    return p


@pytest.fixture(scope="module")
def wine(win64_dir, tmp_path_factory):
    """Run a Windows program under Wine: wine([exe, args...]) -> CompletedProcess."""
    prefix = tmp_path_factory.mktemp("wine-prefix")
    env = dict(os.environ, WINEPREFIX=str(prefix), WINEDEBUG="-all",
               WINEDLLOVERRIDES="mscoree,mshtml=")  # no Mono/Gecko installer prompts
    p = subprocess.run(["wineboot", "-i"], env=env, capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    shim = prefix / "drive_c" / "windows" / "system32" / "bcryptprimitives.dll"
    p = subprocess.run(["x86_64-w64-mingw32-gcc", "-shared", "-O2", "-o", str(shim),
                        str(ROOT / "tests/fixtures/wine/bcryptprimitives.c"), "-ladvapi32"],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr

    def run(args, timeout=300):
        return subprocess.run(["wine", *map(str, args)], env=env, capture_output=True,
                              text=True, timeout=timeout)

    yield run
    subprocess.run(["wineserver", "-k"], env=env, capture_output=True, timeout=60)


def win(path: Path) -> str:
    """A Linux path as the Windows program sees it: Wine maps drive Z: to /."""
    return "Z:" + str(path)


def export(gridfmu_bin, out: Path, design: Path, scenario="flat") -> Path:
    p = subprocess.run([str(gridfmu_bin), "export", "--out", str(out), "--design", str(design),
                        "--scenario", scenario, "--platforms", "linux64,win64"],
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    assert "(linux64, win64)" in p.stdout, p.stdout
    return out


@pytest.fixture(scope="module")
def exports(gridfmu_bin, design_file, win64_dir, tmp_path_factory):
    """scenario -> the folder `gridfmu export --scenario` wrote (Design A), made once each."""
    made = {}

    def get(scenario):
        if scenario not in made:
            made[scenario] = export(gridfmu_bin, tmp_path_factory.mktemp(scenario),
                                    design_file("A"), scenario)
        return made[scenario]

    return get


def test_every_exported_fmu_carries_both_binaries(fmu_dir, win64_dir):
    """The export of ./test.sh: each FMU holds binaries/linux64/<id>.so and
    binaries/win64/<id>.dll (a PE32+ x86-64 DLL exporting the 34 fmi2 functions, and the 75
    fmi3 ones of the FMI 3.0 FMUs, and importing only Windows system DLLs), beside one
    modelDescription.xml."""
    objdump = shutil.which("x86_64-w64-mingw32-objdump")
    assert objdump, "x86_64-w64-mingw32-objdump (Debian: binutils-mingw-w64-x86-64) is missing"
    for name in GRIDFMU_FMUS:
        with zipfile.ZipFile(fmu_dir / f"{name}.fmu") as z:
            names = z.namelist()
            assert f"binaries/linux64/{name}.so" in names, names
            assert f"binaries/win64/{name}.dll" in names, names
            assert names.count("modelDescription.xml") == 1
            dll = z.read(f"binaries/win64/{name}.dll")
            so = z.read(f"binaries/linux64/{name}.so")
        assert dll[:2] == b"MZ"
        pe = int.from_bytes(dll[0x3C:0x40], "little")
        assert dll[pe:pe + 4] == b"PE\0\0"
        assert int.from_bytes(dll[pe + 4:pe + 6], "little") == 0x8664  # IMAGE_FILE_MACHINE_AMD64
        assert so[:4] == b"\x7fELF"
        tmp = fmu_dir.parent / f"win64-check-{name}.dll"
        tmp.write_bytes(dll)
        try:
            out = subprocess.run([objdump, "-p", str(tmp)], capture_output=True, text=True,
                                 check=True).stdout
        finally:
            tmp.unlink()
        exported = {w for line in out.splitlines() for w in line.split() if w.startswith("fmi2")}
        assert len(exported) == 34, sorted(exported)
        # The same DLL serves the FMI 3.0 FMUs: the standard's 75 functions.
        exported3 = {w for line in out.splitlines() for w in line.split() if w.startswith("fmi3")}
        assert len(exported3) == 75, sorted(exported3)
        imported = {line.split(":", 1)[1].strip().lower() for line in out.splitlines()
                    if "DLL Name:" in line}
        assert imported <= SYSTEM_DLLS, imported - SYSTEM_DLLS
        report(f"{name}.fmu binaries (MB): linux64, win64",
               f"{len(so) / 1e6:.2f}, {len(dll) / 1e6:.2f}")


def test_the_conformance_matrix_gives_the_same_table_on_win64(fmu_dir, win64_dir, wine,
                                                              tmp_path, figures):
    """Every FMI function in every state, each on a fresh instance, on the win64 binaries: the
    same table, line for line, as on linux64, with 0 mismatches."""
    for name in GRIDFMU_FMUS:  # not the C fixture FMU of the folder: it is linux64 only
        shutil.copy(fmu_dir / f"{name}.fmu", tmp_path)
    p = wine([win64_dir / "examples/conformance.exe", win(tmp_path)])
    assert p.returncode == 0, p.stdout[-2000:] + p.stderr[-2000:]
    linux = subprocess.run(["cargo", "run", "--release", "--quiet", "--example", "conformance",
                            "--", str(tmp_path)], cwd=ROOT, capture_output=True, text=True,
                           timeout=600)
    assert linux.returncode == 0, linux.stderr

    def table(text):
        # The FMU's path is printed as each platform spells it; the run time differs.
        return [line for line in text.replace("\r\n", "\n").splitlines()
                if not line.startswith(("== ", "run time"))]

    assert table(p.stdout) == table(linux.stdout)
    summary = [line for line in table(p.stdout) if line.startswith("conformance:")]
    assert summary and " 0 mismatches, 0 errors without a log message" in summary[0], summary
    figures("conformance matrix on win64 (Wine)", summary[0].removeprefix("conformance: "))


@pytest.mark.parametrize("scenario,stop,ordering", [
    ("line5-6-2lg", 10.0, "gauss-seidel"),
    ("line5-6-2lg", 10.0, "jacobi"),
    ("bus20-load-step", 20.0, "gauss-seidel"),
])
def test_the_win64_pair_runs_as_the_linux64_pair(scenario, stop, ordering, exports, gridfmu_bin,
                                                 win64_dir, wine, tmp_path, figures):
    """`gridfmu.exe cosim` on the win64 binaries writes the same CSV, byte for byte, as
    `gridfmu cosim` on the linux64 ones: every output of both FMUs at every 5 ms point."""
    d = exports(scenario)
    args = ["--fmu", "plant={}", "--fmu", "ctrl={}", *PAIR, "--stop-time", repr(stop),
            "--step", "0.005", "--ordering", ordering, "--out", "{}"]

    def cmd(pl, ct, out):
        filled = []
        it = iter([pl, ct, out])
        for a in args:
            filled.append(a.replace("{}", next(it)) if "{}" in a else a)
        return filled

    lin = tmp_path / "linux64.csv"
    p = subprocess.run([str(gridfmu_bin), "cosim",
                        *cmd(str(d / "NewEngland39.fmu"), str(d / "RobustExcitation.fmu"),
                             str(lin))], capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    wcsv = tmp_path / "win64.csv"
    p = wine([win64_dir / "gridfmu.exe", "cosim",
              *cmd(win(d / "NewEngland39.fmu"), win(d / "RobustExcitation.fmu"), win(wcsv))])
    assert p.returncode == 0, p.stdout + p.stderr
    a, b = lin.read_bytes(), wcsv.read_bytes()
    rows = a.count(b"\n") - 1
    assert rows == round(stop / 0.005) + 1
    assert a == b, f"{scenario} {ordering}: the win64 run differs from the linux64 run"
    signals = a.split(b"\n", 1)[0].count(b",")
    figures(f"win64 vs linux64 pair, {scenario} {ordering}",
            f"{rows} rows x {signals} signals, byte-identical")


@pytest.mark.parametrize("saved_on", ["linux64", "win64"])
@pytest.mark.parametrize("fmu", ["NewEngland39", "RobustExcitation"])
def test_a_state_saved_on_one_platform_continues_on_the_other(saved_on, fmu, exports,
                                                              gridfmu_bin, win64_dir, wine,
                                                              tmp_path, figures):
    """fmi2SerializeFMUstate at t1 = 1.1 s (inside the line 5–6 fault, 1.0–1.15 s) on one
    platform, fmi2DeSerializeFMUstate in a fresh instance on the other, and on to 3 s: the
    outputs after t1 are those of one uninterrupted run, byte for byte, and the state bytes are
    those the other platform serialises at t1."""
    path = exports("line5-6-2lg") / f"{fmu}.fmu"
    linux_tool = gridfmu_bin.parent / "examples" / "state_transfer"
    assert linux_tool.is_file(), f"{linux_tool}: build it with cargo build --release --examples"
    win_tool = win64_dir / "examples" / "state_transfer.exe"

    def on(platform, *args):
        if platform == "linux64":
            p = subprocess.run([str(linux_tool), *map(str, args)], capture_output=True,
                               text=True, timeout=300)
        else:
            p = wine([win_tool, *[win(a) if isinstance(a, Path) else a for a in args]])
        assert p.returncode == 0, f"{platform} state_transfer {args}: {p.stdout}{p.stderr}"

    other = "win64" if saved_on == "linux64" else "linux64"
    state = {pl: tmp_path / f"state-{pl}.bin" for pl in ("linux64", "win64")}
    for pl in state:
        on(pl, "save", path, "1.1", state[pl])
    assert state["linux64"].read_bytes() == state["win64"].read_bytes(), \
        "the two platforms serialise different states at t1"
    resumed = tmp_path / "resumed.csv"
    on(other, "resume", path, state[saved_on], "1.1", "3.0", resumed)
    straight = tmp_path / "straight.csv"
    on(saved_on, "run", path, "3.0", straight)
    head, *rows = straight.read_text().splitlines()
    after = [r for r in rows if float(r.split(",", 1)[0]) > 1.1 + 1e-9]
    r_head, *r_rows = resumed.read_text().splitlines()
    assert r_head == head
    assert len(r_rows) == len(after) == 380
    assert r_rows == after, f"{fmu}: saved on {saved_on}, continued on {other}, differs"
    figures(f"state of {fmu} saved on {saved_on}, continued on {other}",
            f"{state[saved_on].stat().st_size} bytes, 380 rows byte-identical")
