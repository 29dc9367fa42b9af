"""Modes of imported grids (`gridfmu modes --case FILE.raw --dyr FILE.dyr`) against ANDES's
eigenvalue analysis (`ss.EIG`) of the same files at the same power flow.

The cases are ANDES's own, read from the installed package (never copied), with its `Toggle`
records removed from the copy ANDES reads (they are events, not dynamic data). gridfmu runs with
`--conventions andes` (as the trajectory comparison, test_import_dynamics.py).

Stated resolution: an electromechanical mode (a gridfmu mode with im > 1 rad/s whose largest
participant is a rotor angle or speed) and the ANDES eigenvalue nearest to it agree when their
frequencies differ by at most 0.01 Hz and their damping ratios by at most 0.01 (the resolution
small-signal studies report). Every mode is also matched and its distance printed: the slower
controller modes are measured, not asserted (docs/cases.md, "Modes against ANDES").

Run: GRIDFMU_BIN=target/release/gridfmu python -m pytest validation/test_import_modes.py -s
"""

import json
import math
import subprocess
import tempfile
from pathlib import Path

import numpy as np
import pytest

andes = pytest.importorskip("andes")

# The trajectory comparison's helpers: the binary, and ANDES's copy without its Toggle records.
from test_import_dynamics import gridfmu_bin, without_toggles  # noqa: E402

CASES = Path(andes.__file__).parent / "cases"
FREQ_TOL_HZ = 0.01
DAMPING_TOL = 0.01
RUNS = [
    ("kundur/kundur.raw", "kundur/kundur_full.dyr"),
    ("kundur/kundur.raw", "kundur/kundur_gencls.dyr"),
    ("ieee14/ieee14.raw", "ieee14/ieee14.dyr"),
    ("npcc/npcc.raw", "npcc/npcc_full.dyr"),
]
RESULTS = []


def andes_eigenvalues(raw: Path, dyr: Path):
    andes.config_logger(stream_level=40)
    ss = andes.load(str(raw), addfile=str(dyr), setup=True, no_output=True, default_config=True)
    assert ss.PFlow.run(), "ANDES power flow"
    ss.EIG.config.plot = 0
    assert ss.EIG.run(), "ANDES eigenvalue analysis"
    return np.asarray(ss.EIG.mu), int(ss.dae.n)


def gridfmu_modes(raw: Path, dyr: Path, conventions: str = "andes"):
    out = subprocess.run(
        [gridfmu_bin(), "modes", "--case", str(raw), "--dyr", str(dyr), "--conventions", conventions,
         "--json", "--all", "--top", "1"],
        check=True, capture_output=True, text=True,
    ).stdout
    return json.loads(out)


def damping(lam: complex) -> float:
    r = abs(lam)
    return 1.0 if r == 0.0 else -lam.real / r


@pytest.mark.parametrize("raw,dyr", RUNS, ids=[r[1] for r in RUNS])
def test_modes_agree_with_andes(raw, dyr):
    with tempfile.TemporaryDirectory() as d:
        mu, n_andes = andes_eigenvalues(CASES / raw, without_toggles(CASES / dyr, Path(d)))
    rep = gridfmu_modes(CASES / raw, CASES / dyr)
    assert rep["states"] == len(rep["modes"]), "--all lists every eigenvalue"
    lam = np.array([complex(m["re"], m["im"]) for m in rep["modes"]])
    # Electromechanical: oscillatory, led by a rotor angle or speed.
    em = [
        (complex(m["re"], m["im"]), m["participation"][0]["state"])
        for m in rep["modes"]
        if m["im"] > 1.0 and m["participation"][0]["state"].endswith((".delta", ".omega"))
    ]
    assert em, "the case has electromechanical modes"
    worst_f, worst_z = electromechanical_distance(em, mu)
    # PSS/E's conventions: measured, printed, not asserted.
    rep_p = gridfmu_modes(CASES / raw, CASES / dyr, "psse")
    em_p = [
        complex(m["re"], m["im"])
        for m in rep_p["modes"]
        if m["im"] > 1.0 and m["participation"][0]["state"].endswith((".delta", ".omega"))
    ]
    f_p, z_p = electromechanical_distance([(l, "") for l in em_p], mu)
    for l, who in em:
        a = mu[np.argmin(np.abs(mu - l))]
        df = abs(abs(a.imag) - abs(l.imag)) / (2 * math.pi)
        dz = abs(damping(a) - damping(l))
        assert df <= FREQ_TOL_HZ, f"{who} mode {l:.5f}: ANDES's nearest {a:.5f}, Δf {df:.2e} Hz"
        assert dz <= DAMPING_TOL, f"{who} mode {l:.5f}: ANDES's nearest {a:.5f}, Δζ {dz:.2e}"
    # Every mode (the structural zero and the slow controller modes included), measured.
    nonzero = lam[np.abs(lam) > 1e-2]
    dist = [float(np.min(np.abs(mu - l)) / abs(l)) for l in nonzero]
    RESULTS.append((dyr, rep["states"], n_andes, len(em), worst_f, worst_z, max(dist), float(np.median(dist)), f_p, z_p))


def electromechanical_distance(em, mu):
    """Largest |Δf| (Hz) and |Δζ| of the modes `em` against their nearest ANDES eigenvalues."""
    worst_f, worst_z = 0.0, 0.0
    for l, _ in em:
        a = mu[np.argmin(np.abs(mu - l))]
        worst_f = max(worst_f, abs(abs(a.imag) - abs(l.imag)) / (2 * math.pi))
        worst_z = max(worst_z, abs(damping(a) - damping(l)))
    return worst_f, worst_z


def teardown_module(module):
    print("\n\ngridfmu modes against ANDES 2.0 EIG (andes conventions; nearest ANDES eigenvalue)")
    print(f"{'case':<26} {'states':>6} {'ANDES':>6} {'EM modes':>8} {'max Δf Hz':>10} {'max Δζ':>8} {'all: max |Δλ|/|λ|':>18} {'median':>8} {'psse: Δf Hz':>11} {'Δζ':>8}")
    for dyr, n, na, k, f, z, mx, md, fp, zp in RESULTS:
        print(f"{dyr:<26} {n:>6} {na:>6} {k:>8} {f:10.2e} {z:8.2e} {mx:18.2e} {md:8.2e} {fp:11.2e} {zp:8.2e}")
