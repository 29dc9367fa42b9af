//! Modal analysis (crates/models/src/power/modal.rs): known matrices, eigenvector identities, and the plant's
//! eigenvalues from faer against nalgebra's.

use gridfmu::power::case::load_case;
use gridfmu::power::modal::{
    self, C64, ModalError, ModalOptions, eigen, jacobian_error_estimate, modes,
};
use gridfmu::power::plant::{Configuration, Plant, PlantConfig};
use nalgebra::DMatrix;

fn names(n: usize) -> Vec<String> {
    (0..n).map(|k| format!("x{k}")).collect()
}

/// A deterministic pseudo-random matrix (LCG), entries in [−1, 1).
fn pseudo_random(n: usize, seed: u64) -> DMatrix<f64> {
    let mut s = seed;
    DMatrix::from_fn(n, n, |_, _| {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((s >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    })
}

#[test]
fn block_diagonal_with_known_eigenvalues() {
    // Blocks [[a, b], [−b, a]] have a ± jb; then two real eigenvalues.
    let pairs = [(-0.5, 3.0), (0.2, 7.0), (-2.0, 0.5)];
    let reals = [-1.0, 0.45];
    let n = 2 * pairs.len() + reals.len();
    let mut a = DMatrix::zeros(n, n);
    for (k, &(re, im)) in pairs.iter().enumerate() {
        let i = 2 * k;
        a[(i, i)] = re;
        a[(i + 1, i + 1)] = re;
        a[(i, i + 1)] = im;
        a[(i + 1, i)] = -im;
    }
    for (k, &r) in reals.iter().enumerate() {
        a[(6 + k, 6 + k)] = r;
    }
    let m = modes(&a, &names(n), 3).unwrap();
    // Pairs once: 3 pairs + 2 reals, sorted by real part, largest first.
    let got: Vec<(f64, f64)> = m.iter().map(|x| (x.re, x.im)).collect();
    let want = [
        (0.45, 0.0),
        (0.2, 7.0),
        (-0.5, 3.0),
        (-1.0, 0.0),
        (-2.0, 0.5),
    ];
    assert_eq!(got.len(), want.len(), "{got:?}");
    for (g, w) in got.iter().zip(&want) {
        assert!(
            (g.0 - w.0).abs() < 1e-12 && (g.1 - w.1).abs() < 1e-12,
            "{got:?}"
        );
    }
    // Frequency, damping, and each block's states as its participants (equal shares).
    let m1 = &m[1];
    assert!((m1.freq_hz - 7.0 / (2.0 * std::f64::consts::PI)).abs() < 1e-12);
    assert!((m1.damping - (-0.2 / 0.2f64.hypot(7.0))).abs() < 1e-12);
    let top: Vec<&str> = m1.participation[..2]
        .iter()
        .map(|p| p.state.as_str())
        .collect();
    assert!(top.contains(&"x2") && top.contains(&"x3"), "{top:?}");
    assert!(
        m1.participation[..2]
            .iter()
            .all(|p| (p.factor - 1.0).abs() < 1e-12)
    );
    assert!(m1.participation[2].factor < 1e-12);
    assert_eq!(m[0].damping, -1.0);
    assert_eq!(m[3].damping, 1.0);
    // All: both members of each pair.
    let all = modal::all_modes(&a, &names(n), 3).unwrap();
    assert_eq!(all.len(), n);
    assert_eq!(all.iter().filter(|x| x.im < 0.0).count(), 3);
    // Helpers.
    assert_eq!(modal::rightmost_real(&m, 1e-2).unwrap().re, 0.45);
    assert_eq!(modal::rightmost(&m, 1e-2).unwrap().re, 0.45);
}

#[test]
fn participation_of_a_diagonal_matrix_is_the_identity() {
    let d = [-3.0, -1.0, -2.0, 0.5, -0.1];
    let n = d.len();
    let a = DMatrix::from_diagonal(&nalgebra::DVector::from_row_slice(&d));
    let e = eigen(&a).unwrap();
    for i in 0..n {
        let p = modal::participation_factors(&e, i);
        let k = d
            .iter()
            .position(|&x| x == e.values[i].re)
            .expect("eigenvalue is a diagonal entry");
        for (j, &pj) in p.iter().enumerate() {
            let want = if j == k { 1.0 } else { 0.0 };
            assert!((pj - want).abs() < 1e-12, "mode {i}: {p:?}");
        }
    }
    let m = modes(&a, &names(n), n).unwrap();
    assert_eq!(m[0].participation[0].state, "x3");
    assert_eq!(m[0].participation[0].factor, 1.0);
    assert!(m[0].participation[1..].iter().all(|p| p.factor == 0.0));
}

#[test]
fn left_and_right_eigenvectors_are_biorthogonal() {
    for (n, seed) in [(6, 1), (25, 7), (60, 42)] {
        let a = pseudo_random(n, seed);
        let e = eigen(&a).unwrap();
        let ac = a.map(|x| C64::new(x, 0.0));
        let lambda = DMatrix::from_diagonal(&nalgebra::DVector::from_vec(e.values.clone()));
        let scale = a.norm();
        // A·V = V·Λ, W·A = Λ·W, W·V = I.
        let amax = |m: DMatrix<C64>| m.iter().map(|z| z.norm()).fold(0.0, f64::max);
        let r1 = amax(&ac * &e.right - &e.right * &lambda);
        let r2 = amax(&e.left * &ac - &lambda * &e.left);
        let r3 = amax(&e.left * &e.right - DMatrix::<C64>::identity(n, n));
        println!("n = {n}: |AV − VΛ| {r1:.1e}, |WA − ΛW| {r2:.1e}, |WV − I| {r3:.1e}");
        assert!(r1 < 1e-12 * scale * n as f64, "right residual {r1}");
        // The left rows are scaled by 1/(w·v): their residual scales with the conditioning.
        assert!(r2 < 1e-10 * scale * n as f64, "left residual {r2}");
        assert!(r3 < 1e-9, "biorthogonality {r3}");
        // Each complex eigenvalue's conjugate is there with the conjugate vectors.
        for (i, l) in e.values.iter().enumerate() {
            if l.im > 0.0 {
                assert_eq!(e.values[i + 1], l.conj());
                assert_eq!(e.right[(0, i + 1)], e.right[(0, i)].conj());
            }
        }
    }
}

#[test]
fn bad_input_is_an_error() {
    let mut a = DMatrix::<f64>::identity(3, 3);
    a[(1, 2)] = f64::INFINITY;
    assert!(matches!(
        modes(&a, &names(3), 2),
        Err(ModalError::NonFinite { row: 1, col: 2 })
    ));
    let a = DMatrix::<f64>::identity(3, 3);
    assert!(matches!(
        modes(&a, &names(2), 2),
        Err(ModalError::Dimension(_))
    ));
    assert!(modes(&DMatrix::zeros(0, 0), &[], 2).unwrap().is_empty());
}

/// Nearest-neighbour matching of two eigenvalue lists (each used once).
fn max_mismatch(a: &[C64], b: &[C64]) -> (f64, C64) {
    assert_eq!(a.len(), b.len());
    let mut used = vec![false; b.len()];
    let mut worst = (0.0, C64::new(0.0, 0.0));
    for x in a {
        let (k, d) = b
            .iter()
            .enumerate()
            .filter(|(k, _)| !used[*k])
            .map(|(k, y)| (k, (x - y).norm() / x.norm().max(1.0)))
            .min_by(|p, q| p.1.total_cmp(&q.1))
            .unwrap();
        used[k] = true;
        if d > worst.0 {
            worst = (d, *x);
        }
    }
    worst
}

#[test]
fn ne39_pai_none_faer_agrees_with_nalgebra() {
    let case = load_case("ne39-pai").unwrap();
    let mut plant = Plant::new(&case, &PlantConfig::new(Configuration::None)).unwrap();
    let j = plant.linearise(1e-6).unwrap();
    let all = modal::all_modes(&j, plant.state_names(), 3).unwrap();
    let faer_ev: Vec<C64> = all.iter().map(|m| m.eigenvalue()).collect();
    let schur = [1e-12, 1e-10, 1e-8]
        .iter()
        .find_map(|&eps| nalgebra::linalg::Schur::try_new(j.clone(), eps, 100_000))
        .expect("Schur converges");
    let na_ev: Vec<C64> = schur.complex_eigenvalues().iter().copied().collect();
    let (worst, at) = max_mismatch(&faer_ev, &na_ev);
    println!(
        "ne39-pai none: {} eigenvalues, worst mismatch {worst:.1e} at {at}",
        faer_ev.len()
    );
    // The double zero (common angle and speed, a Jordan block) is split by rounding into
    // ±√(rounding): two algorithms place it apart by up to ~1e-6; every other one agrees to ~1e-10.
    let (worst_nonzero, at) = max_mismatch(
        &faer_ev
            .iter()
            .copied()
            .filter(|x| x.norm() > 1e-3)
            .collect::<Vec<_>>(),
        &na_ev
            .iter()
            .copied()
            .filter(|x| x.norm() > 1e-3)
            .collect::<Vec<_>>(),
    );
    println!("  excluding |λ| < 1e-3: worst {worst_nonzero:.1e} at {at}");
    assert!(worst_nonzero < 1e-9, "{worst_nonzero} at {at}");
    assert!(worst < 1e-4, "{worst} at {at}");
    // The least-damped G2 mode is where tests/power_plant_modes.rs and docs/model.md §D2 put
    // it (−0.197 ± j7.45, ζ ≈ 0.026), with G2's angle and speed as its top participants.
    let m = modes(&j, plant.state_names(), 5).unwrap();
    let g2 = modal::least_damped_of_generator(&m, 2, 1e-2).unwrap();
    println!(
        "G2's mode: {:+.5} ± j{:.5}, ζ {:.5}, {:?}",
        g2.re, g2.im, g2.damping, g2.participation
    );
    assert!(
        (g2.im - 7.45).abs() < 0.05 && (g2.damping - 0.026).abs() < 0.003,
        "{g2:?}"
    );
    let top2: Vec<&str> = g2.participation[..2]
        .iter()
        .map(|p| p.state.as_str())
        .collect();
    assert!(
        top2.contains(&"G2.omega") && top2.contains(&"G2.delta"),
        "{top2:?}"
    );
    // Every non-zero mode is stable; the rightmost is a PSS washout at ≈ −0.100.
    let r = modal::rightmost(&m, 1e-2).unwrap();
    assert!((r.re + 0.1).abs() < 0.005 && r.im == 0.0, "{r:?}");
}

#[test]
fn the_finite_difference_jacobian_is_accurate() {
    for case in ["ne39-pai", "ne39-paper"] {
        let c = load_case(case).unwrap();
        let mut plant = Plant::new(&c, &PlantConfig::new(Configuration::None)).unwrap();
        let e = jacobian_error_estimate(&mut plant, 1e-6).unwrap();
        println!("{case}: {e:?}");
        assert!(e.relative < 1e-8, "{case}: {e:?}");
    }
}

#[test]
fn the_report_of_the_paper_case() {
    let case = load_case("ne39-paper").unwrap();
    let r = modal::analyse(&case, Configuration::None, &ModalOptions::default()).unwrap();
    assert_eq!(r.case, "ne39-paper");
    assert_eq!(r.configuration, "none");
    assert_eq!(r.states, 145);
    let pc = &r.paper_comparison;
    let em = pc.electromechanical.project.as_ref().unwrap();
    assert_eq!(em.participation[0].factor, 1.0);
    assert!(em.factor_of("G2.omega").is_some() && em.factor_of("G2.delta").is_some());
    // The paper's IM4 is the motor at G4's terminal bus (33).
    assert_eq!(pc.real.paper_participation[1].state, "IM33.Eqp");
    assert_eq!(pc.real.paper_participation[2].state, "IM33.Edp");
    let json = serde_json::to_value(&r).unwrap();
    for key in [
        "case",
        "configuration",
        "states",
        "jacobian_error",
        "modes",
        "paper_comparison",
    ] {
        assert!(json.get(key).is_some(), "{key}");
    }
    let m0 = &json["modes"][0];
    for key in ["re", "im", "freq_hz", "damping", "participation"] {
        assert!(m0.get(key).is_some(), "{key}");
    }
    assert!(m0.get("right").is_none(), "eigenvectors are not serialised");
}

/// The structural zero pair (common angle and speed) is labelled from its right eigenvector:
/// every rotor angle shifted together. No mode away from zero has that shape; a zero mode of
/// another kind (ESAC1A's lead-lag state with TB = TC = 0 in `baseline`) is not taken for it.
#[test]
fn the_zero_pair_is_the_common_angle_shift_by_its_eigenvector() {
    // Round-off splits the double zero either into two real modes or into a complex pair, which
    // is listed once; either way the pair's two eigenvalues must be there.
    for (case, config) in [
        ("ne39-paper", Configuration::None),
        ("ne39-pai", Configuration::None),
        ("ne39-paper", Configuration::Baseline),
    ] {
        let case = load_case(case).unwrap();
        let opts = ModalOptions::default();
        let r = modal::analyse(&case, config, &opts).unwrap();
        let names = &r.state_names;
        assert_eq!(names.len(), r.states);
        let (zeros, others): (Vec<_>, Vec<_>) = r
            .modes
            .iter()
            .partition(|m| m.magnitude() < opts.zero_tolerance);
        let shifts: Vec<_> = zeros
            .iter()
            .filter(|m| m.is_common_angle_shift(names))
            .collect();
        let eigenvalues: usize = shifts.iter().map(|m| if m.im > 0.0 { 2 } else { 1 }).sum();
        assert_eq!(
            eigenvalues,
            2,
            "{} {config}: zero modes {:?}",
            case.name,
            zeros
                .iter()
                .map(|m| (m.re, m.im, m.shape(names, 3)))
                .collect::<Vec<_>>()
        );
        // Its shape is led by the rotor angles, all equal.
        for m in &shifts {
            let top = m.shape(names, 1);
            assert!(top[0].state.ends_with(".delta"), "{top:?}");
        }
        // A zero mode of another kind is led by a state that is not a rotor angle.
        for m in zeros.iter().filter(|m| !m.is_common_angle_shift(names)) {
            let top = m.shape(names, 1);
            assert!(!top[0].state.ends_with(".delta"), "{top:?}");
        }
        let lookalikes: Vec<_> = others
            .iter()
            .filter(|m| m.is_common_angle_shift(names))
            .map(|m| (m.re, m.im, m.shape(names, 4)))
            .collect();
        assert!(
            lookalikes.is_empty(),
            "{} {config}: a non-zero mode with the zero pair's shape: {lookalikes:?}",
            case.name
        );
    }
}
