//! Small-signal stability of the plant's configurations from the finite-difference Jacobian at the
//! operating point (which configurations may be flat-tested), and the least-damped modes.

use gridfmu::power::case::load_case;
use gridfmu::power::plant::{Configuration, Plant, PlantConfig};

/// Eigenvalues of the linearisation, sorted by real part (largest first), dropping the zero
/// eigenvalue of the angle reference (every δ shifted together).
fn modes(case: &str, config: Configuration) -> Vec<(f64, f64)> {
    let case = load_case(case).expect("case");
    let mut plant = Plant::new(&case, &PlantConfig::new(config)).expect("plant");
    let j = plant.linearise(1e-6).expect("jacobian");
    // Bounded Schur iteration (nalgebra's unbounded one can take very long on this matrix).
    let schur = [1e-12, 1e-10, 1e-8]
        .iter()
        .find_map(|&eps| nalgebra::linalg::Schur::try_new(j.clone(), eps, 100_000))
        .expect("Schur converges");
    let mut ev: Vec<(f64, f64)> = schur
        .complex_eigenvalues()
        .iter()
        .map(|c| (c.re, c.im))
        .collect();

    ev.sort_by(|a, b| b.0.total_cmp(&a.0));
    ev
}

fn report(name: &str, ev: &[(f64, f64)]) {
    println!("{name}:");
    for (re, im) in ev.iter().take(8) {
        let zeta = -re / (re * re + im * im).sqrt().max(1e-300);
        println!("  {re:+.5} {im:+.4}j  zeta {zeta:.4}");
    }
}

#[test]
#[ignore = "diagnostic: prints the least-damped modes of every case and configuration"]
fn print_modes() {
    for case in ["ne39-pai", "ne39-paper"] {
        for config in Configuration::ALL {
            report(&format!("{case} {config}"), &modes(case, config));
        }
    }
}

/// The eigenvalues that are not the (numerically split) zero pair of the angle reference and the
/// common frequency (constant Pm, D = 0: every δ shifted together, every ω shifted together).
fn nonzero(ev: &[(f64, f64)]) -> Vec<(f64, f64)> {
    ev.iter()
        .copied()
        .filter(|(re, im)| (re * re + im * im).sqrt() > 1e-2)
        .collect()
}

#[test]
fn ne39_pai_is_small_signal_stable_in_every_configuration() {
    for config in Configuration::ALL {
        let ev = nonzero(&modes("ne39-pai", config));
        let worst = ev[0];
        println!(
            "ne39-pai {config}: rightmost non-zero mode {:.5} {:+.4}j",
            worst.0, worst.1
        );
        assert!(worst.0 < -1e-3, "{config}: {worst:?}");
    }
}

#[test]
fn ne39_pai_manual_matches_the_independent_model_of_docs_model_md() {
    // docs/model.md §D2: every machine at fixed field, least damped −0.026 ± j9.63 (ζ ≈ 0.0027).
    let ev = nonzero(&modes("ne39-pai", Configuration::Manual));
    let (re, im) = ev[0];
    assert!(
        (re + 0.026).abs() < 0.002 && (im.abs() - 9.63).abs() < 0.02,
        "{re} {im}"
    );
}

#[test]
fn ne39_paper_open_loop_has_the_calibrated_lightly_damped_mode() {
    // docs/design.md, motor calibration: with 25-MW terminal motors the open loop (`none`) is
    // stable, its least-damped mode G2's at −0.0143 ± j7.265 (ζ ≈ 0.0020, the paper's ζ 0.0029;
    // measured with motor set (b), the default: docs/plant.md, "Motor data"; set (a) had
    // −0.017 ± j7.31), and it has no positive real mode (the paper's +0.45 is not found); with every
    // machine at fixed field (`manual`) the motors' rotor emfs give a positive real mode.
    let ev = nonzero(&modes("ne39-paper", Configuration::None));
    println!("ne39-paper none rightmost: {:?}", &ev[..2]);
    let (re, im) = ev[0];
    let zeta = -re / re.hypot(im);
    assert!(
        re < 0.0 && zeta < 0.005 && (im.abs() - 7.265).abs() < 0.05,
        "{re} {im}"
    );
    let manual = nonzero(&modes("ne39-paper", Configuration::Manual));
    let real = manual.iter().find(|l| l.1 == 0.0).expect("a real mode");
    assert!(real.0 > 0.05, "manual: rightmost real {real:?}");
}

/// Largest normalised participation factors of the mode nearest `lambda` (inverse iteration for
/// the right and left eigenvectors of the complexified Jacobian).
fn participation(j: &nalgebra::DMatrix<f64>, lambda: (f64, f64)) -> Vec<(usize, f64)> {
    use nalgebra::{Complex, DMatrix, DVector};
    let n = j.nrows();
    let shift = Complex::new(lambda.0, lambda.1 + 1e-7);
    let a = DMatrix::from_fn(n, n, |r, c| {
        Complex::new(j[(r, c)], 0.0)
            - if r == c {
                shift
            } else {
                Complex::new(0.0, 0.0)
            }
    });
    let iterate = |m: DMatrix<Complex<f64>>| {
        let lu = m.lu();
        let mut v = DVector::from_element(n, Complex::new(1.0, 0.0));
        for _ in 0..4 {
            v = lu.solve(&v).expect("solve");
            let norm = v.norm();
            v /= Complex::new(norm, 0.0);
        }
        v
    };
    let right = iterate(a.clone());
    let left = iterate(a.transpose());
    let p: Vec<f64> = (0..n).map(|k| (right[k] * left[k]).norm()).collect();
    let max = p.iter().copied().fold(0.0, f64::max);
    let mut idx: Vec<(usize, f64)> = p.iter().map(|x| x / max).enumerate().collect();
    idx.sort_by(|a, b| b.1.total_cmp(&a.1));
    idx.truncate(6);
    idx
}

#[test]
#[ignore = "diagnostic: participation factors of the rightmost modes of ne39-paper"]
fn print_participation() {
    for config in [Configuration::None, Configuration::Manual] {
        let case = load_case("ne39-paper").expect("case");
        let mut plant = Plant::new(&case, &PlantConfig::new(config)).expect("plant");
        let j = plant.linearise(1e-6).expect("jacobian");
        let ev = nonzero(&modes("ne39-paper", config));
        for &lambda in ev.iter().take(3) {
            let p = participation(&j, lambda);
            let names: Vec<String> = p
                .iter()
                .map(|&(k, x)| format!("{} {x:.2}", plant.state_names()[k]))
                .collect();
            println!(
                "ne39-paper {config} {:+.4} {:+.4}j: {}",
                lambda.0,
                lambda.1,
                names.join(", ")
            );
        }
    }
}
