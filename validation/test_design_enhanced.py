"""The enhanced controller of `gridfmu design --enhanced`, rebuilt independently from its design
file: the minimax LQG Riccati equations (26)–(27) of the augmented design model (the file's
`enhanced_design`: Design A's scaled model with the regulator u = −kp·y + v closed and the
integral z = ∫y dt added) re-solved by scipy at the file's τ, the gains K and L and the
observer matrix of (28)–(29) from them, and the runtime controller the FMU runs (the `enhanced`
section) assembled from those by the formulas of docs/design.md ("The enhanced controller"):

    states [z, x̂]:  Ac = [[0, 0], [L_z, Ac_mm]],  Bc = [1; L_y],  Cc = [0, K],  Dc = −kp,
                    Bw = [0; B1]   (integral state 0)

Here B2·D2ᵀ ≠ 0 (the regulator feeds the measurement noise back, z integrates it), so (26) is
solved in its general form: A − B2·D2ᵀΓ⁻¹C2 and B2(I − D2ᵀΓ⁻¹D2)B2ᵀ.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

sl = pytest.importorskip("scipy.linalg")


def rel(a, b) -> float:
    return float(np.linalg.norm(np.asarray(a) - b) / max(np.linalg.norm(b), 1e-300))


@pytest.fixture(scope="module")
def design(design_file) -> dict:
    return json.loads(design_file("enhanced").read_text())


def test_the_enhanced_controller_is_the_minimax_lqg_controller_of_its_augmented_model(design):
    ed = design["enhanced_design"]
    dm = ed["design_model"]
    a, b1, b2 = (np.array(dm[k]) for k in ("A", "B1", "B2"))
    c1, c2, d2 = (np.array(dm[k]) for k in ("C1", "C2", "D2"))
    r, g = np.array(ed["weights"]["R"]), np.array(ed["weights"]["G"])
    tau = ed["tau"]
    n, k = a.shape[0], b2.shape[1]
    # The augmentation: z = ∫y dt is the last state; y and z are measured.
    assert np.allclose(a[-1, :-1], c2[0, :-1]) and a[-1, -1] == 0.0
    assert c2.shape == (2, n) and c2[1, -1] == 1.0
    r_tau = r + tau * c1.T @ c1
    # (27) as a CARE with B = [B1 B2], R = diag(G, −τI) (D1 = 0: no cross term).
    x = sl.solve_continuous_are(
        a, np.hstack([b1, b2]), r_tau,
        np.block([[g, np.zeros((1, k))], [np.zeros((k, 1)), -tau * np.eye(k)]]))
    # (26) in the general form, as the dual CARE.
    gam = d2 @ d2.T
    gi = np.linalg.inv(gam)
    a_y = a - b2 @ d2.T @ gi @ c2
    q_y = b2 @ (np.eye(k) - d2.T @ gi @ d2) @ b2.T
    w, v = np.linalg.eigh(r_tau / tau)
    half = v @ np.diag(np.sqrt(np.clip(w, 0.0, None)))
    p = c2.shape[0]
    y = sl.solve_continuous_are(
        a_y.T, np.hstack([c2.T, half]), q_y,
        np.block([[gam, np.zeros((p, n))], [np.zeros((n, p)), -np.eye(n)]]))
    assert np.linalg.eigvalsh(x).min() > 0 and np.linalg.eigvalsh(y).min() > 0
    rho = max(abs(np.linalg.eigvals(x @ y)))
    print(f"enhanced: tau {tau:.4e}, rho(XY) {rho:.4e} (file {ed['rho_xy']:.4e})")
    assert rho < tau and abs(rho - ed["rho_xy"]) < 1e-6 * rho
    kk = -np.linalg.solve(g, b1.T @ x)
    ll = np.linalg.solve(np.eye(n) - y @ x / tau, y @ c2.T + b2 @ d2.T) @ gi
    ac_mm = a + b1 @ kk - ll @ c2 + (b2 - ll @ d2) @ b2.T @ x / tau
    # The runtime controller, assembled as the docs say.
    kp = ed["settings"]["avr_gain"] if ed["settings"]["topology"] == "avr" else 0.0
    m = n
    ac = np.zeros((m + 1, m + 1))
    ac[1:, 1:] = ac_mm
    ac[1:, 0] = ll[:, 1]
    bc = np.concatenate([[1.0], ll[:, 0]])
    cc = np.concatenate([[0.0], kk[0]])
    bw = np.concatenate([[0.0], b1[:, 0]])
    c = design["enhanced"]["controller"]
    for name, want, got in [("Ac", ac, np.array(c["ac"])), ("Bc", bc, np.array(c["bc"])),
                            ("Cc", cc, np.array(c["cc"])), ("Bw", bw, np.array(c["bw"]))]:
        e = rel(got, want)
        print(f"enhanced {name} vs scipy: {e:.2e}")
        assert e < 1e-7, (name, e)
    assert c["dc"] == -kp and c["integrator"] == 0
    # The limits are the exciter's floor and ceiling at the operating point, in Vc.
    lo, hi = c["vc_min"], c["vc_max"]
    assert lo < 0 < hi
