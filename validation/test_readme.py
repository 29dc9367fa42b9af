"""The README's "Use the FMUs" section, run as a user pastes it: every ```sh and ```python block
in order, in one fresh folder, with the gridfmu binary's folder on the PATH (GRIDFMU_BIN) and this
interpreter as `python`. Each block must succeed; the hand-wired fmpy loop must give the numbers
of the `gridfmu cosim` run in the same order (it states so), and the SSP run in fmpy must ride
through the same fault.
"""

import csv
import re
from pathlib import Path

import pytest

from conftest import doc_blocks, run_doc_blocks

README = Path(__file__).resolve().parent.parent / "README.md"


def section_blocks():
    return doc_blocks(README, "Use the FMUs")


def test_the_section_has_the_snippets_the_readme_promises():
    kinds = [k for k, _ in section_blocks()]
    assert kinds == ["sh", "python", "python"], kinds
    sh = section_blocks()[0][1]
    # All four connections of the pair.
    for a, b in [("plant.G4.dVtr", "ctrl.G4.dVtr"), ("plant.G2.dOmega", "ctrl.G2.dOmega"),
                 ("ctrl.G4.Vc", "plant.G4.Vc"), ("ctrl.G2.Vs", "plant.G2.Vs")]:
        assert f"--connect {a} {b}" in sh


def test_every_snippet_runs_as_written(gridfmu_bin, tmp_path):
    printed = run_doc_blocks(section_blocks(), gridfmu_bin, tmp_path)

    with open(tmp_path / "pair.csv", newline="") as f:
        rows = list(csv.reader(f))
    header, last = rows[0], rows[-1]
    assert header[0] == "time" and abs(float(last[0]) - 10.0) < 1e-9, (header, last)
    vt = [float(r[header.index("plant.G4.Vt")]) for r in rows[1:]]

    def numbers(out, tag):
        m = re.search(tag + r": G4\.Vt min ([0-9.]+) pu, final ([0-9.]+) pu", out)
        assert m, out
        return float(m.group(1)), float(m.group(2))

    # The hand-wired loop is gridfmu's Gauss-Seidel order: the same numbers as pair.csv (to the
    # printed digits; the minimum over the recorded points after the start).
    hand_min, hand_final = numbers(printed[2], "by hand in fmpy")
    assert hand_final == pytest.approx(round(vt[-1], 4), abs=1e-12)
    assert hand_min == pytest.approx(round(min(vt[1:]), 4), abs=1e-12)
    # fmpy's SSP master (Jacobi) rides through the same fault: the same minimum and final value
    # to a few thousandths of a pu (the orderings differ by one step's delay).
    ssp_min, ssp_final = numbers(printed[1], "SSP in fmpy")
    assert abs(ssp_min - min(vt)) < 5e-3 and abs(ssp_final - vt[-1]) < 5e-3, (ssp_min, ssp_final)
