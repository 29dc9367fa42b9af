"""docs/interop.md, "Which tool, which command", run as a user pastes it: every ```sh and
```python block in order, in one fresh folder, with the gridfmu binary's folder (and this
interpreter's, for fmutool) on the PATH. Each block must succeed and print G4.Vt at the end of the
run; the Jacobi engines (gridfmu's Jacobi, fmpy's SSP runner, libcosim, ecos) must agree to 1e-12
relative, fmu-manipulation-toolbox's sequential container with gridfmu's Gauss-Seidel run to
1e-12, the two orderings must differ by the ordering only (< 1e-2 pu), and fmutool must find the
three FMUs compliant.
"""

import re
from pathlib import Path

from conftest import doc_blocks, run_doc_blocks

DOC = Path(__file__).resolve().parent.parent / "docs" / "interop.md"


def test_every_command_runs_and_the_engines_agree(gridfmu_bin, tmp_path, figures):
    blocks = doc_blocks(DOC, "Which tool, which command")
    assert [k for k, _ in blocks] == ["sh", "python", "python", "python", "sh", "python"]
    out = "".join(run_doc_blocks(blocks, gridfmu_bin, tmp_path))
    finals = {m.group(1): float(m.group(2))
              for m in re.finditer(r"^(.+): G4\.Vt final ([-0-9.e+]+) pu$", out, flags=re.M)}
    assert set(finals) == {"gridfmu jacobi", "gridfmu gauss-seidel", "fmpy", "libcosim", "ecos",
                           "fmucontainer"}, out
    ref = finals["gridfmu jacobi"]
    for tool in ("fmpy", "libcosim", "ecos"):
        assert abs(finals[tool] - ref) <= 1e-12 * max(1.0, abs(ref)), (tool, finals)
    gs = abs(finals["gridfmu gauss-seidel"] - ref)
    assert 0 < gs < 1e-2, finals
    seq = finals["gridfmu gauss-seidel"]
    assert abs(finals["fmucontainer"] - seq) <= 1e-12 * max(1.0, abs(seq)), finals
    figures("interop commands: G4.Vt at 10 s, Jacobi engines' spread",
            max(abs(finals[t] - ref) for t in ("fmpy", "libcosim", "ecos")))
    assert out.count("seems to be compliant with FMI-2.0") == 3, out
    assert out.count("No semantic error") == 3, out
