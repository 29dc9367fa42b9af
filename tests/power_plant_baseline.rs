//! The `baseline` configuration inside the plant (docs/model.md §D2): G4 on an IEEE 421.5 ESAC1A,
//! G2 on its AVR with an IEEEST, the others on AVR + conventional PSS. Initialisation is flat on
//! both cases; the linearisation of `ne39-pai` is stable (its rightmost mode is printed and bounded),
//! so it is flat-tested for 60 s and rides through `fault-bus16`. `ne39-paper` `baseline` is stable
//! too (unlike its `none`, `avr` and `manual`), and flat-tested likewise.

use gridfmu::power::case::{ExcitationMode, Pss, load_case};
use gridfmu::power::disturbance::Scenario;
use gridfmu::power::plant::{
    Configuration, Plant, PlantConfig, PlantInputs, StudyGenerators, TerminationReason,
    apply_configuration, simulate,
};
use nalgebra::{Complex, DMatrix, DVector};

fn max_abs(v: &[f64]) -> (usize, f64) {
    v.iter().enumerate().fold(
        (0, 0.0),
        |(k, m), (i, x)| if x.abs() > m { (i, x.abs()) } else { (k, m) },
    )
}

/// Eigenvalues of a Jacobian, rightmost first.
fn eigenvalues(j: &DMatrix<f64>) -> Vec<(f64, f64)> {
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

/// Without the (numerically split) zero pair of the common angle and common speed.
fn nonzero(ev: &[(f64, f64)]) -> Vec<(f64, f64)> {
    ev.iter()
        .copied()
        .filter(|(re, im)| (re * re + im * im).sqrt() > 1e-2)
        .collect()
}

fn zeta((re, im): (f64, f64)) -> f64 {
    -re / (re * re + im * im).sqrt().max(1e-300)
}

/// Normalised participation of every state in the mode nearest `lambda` (inverse iteration).
fn participation(j: &DMatrix<f64>, lambda: (f64, f64)) -> Vec<f64> {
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
    p.iter().map(|x| x / max).collect()
}

/// The oscillatory electromechanical mode (0.1–2 Hz) in which `G2.omega` participates most.
fn g2_mode(plant: &Plant, j: &DMatrix<f64>) -> (f64, f64) {
    let k = plant
        .state_names()
        .iter()
        .position(|s| s == "G2.omega")
        .expect("G2.omega");
    let ev = eigenvalues(j);
    ev.iter()
        .copied()
        .filter(|&(_, im)| im > 0.6 && im < 13.0)
        .map(|l| (l, participation(j, l)[k]))
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(l, _)| l)
        .expect("an electromechanical mode")
}

fn plant(case: &str, config: Configuration) -> Plant {
    let case = load_case(case).expect("case");
    Plant::new(&case, &PlantConfig::new(config)).expect("plant")
}

#[test]
fn baseline_starts_in_equilibrium_on_both_cases() {
    for case_name in ["ne39-pai", "ne39-paper"] {
        let mut p = plant(case_name, Configuration::Baseline);
        let names = p.state_names().to_vec();
        // The ESAC1A and IEEEST states are in the state vector.
        for s in [
            "G4.esac1a.VM",
            "G4.esac1a.xLL",
            "G4.esac1a.VA",
            "G4.esac1a.VE",
            "G4.esac1a.xF",
            "G2.ieeest.x1",
        ] {
            assert!(names.iter().any(|n| n == s), "{case_name}: no state {s}");
        }
        assert!(!names.iter().any(|n| n.starts_with("G2.pss_")));
        let dx = p.derivatives().expect("derivatives");
        let (k, m) = max_abs(&dx);
        println!(
            "{case_name} baseline: {} states, max |dx/dt| = {m:.3e} ({})",
            dx.len(),
            names[k]
        );
        assert!(m < 1e-8, "{case_name} baseline: {} = {m:e}", names[k]);
        // G4's field voltage and current at t = 0 are the operating point's (Efd0 = Ifd0).
        let g4 = &p.outputs().generators[3];
        assert_eq!(g4.generator, 4);
        assert!((g4.efd - g4.ifd).abs() < 1e-9, "{} {}", g4.efd, g4.ifd);
        assert!(g4.d_ifd.abs() < 1e-9);
    }
}

#[test]
fn baseline_ne39_pai_is_small_signal_stable_and_g2_is_well_damped() {
    let mut p = plant("ne39-pai", Configuration::Baseline);
    let j = p.linearise(1e-6).expect("jacobian");
    let ev = nonzero(&eigenvalues(&j));
    let worst = ev[0];
    let least_damped = ev
        .iter()
        .copied()
        .filter(|&(_, im)| im > 0.6)
        .min_by(|a, b| zeta(*a).total_cmp(&zeta(*b)))
        .expect("oscillatory modes");
    let g2 = g2_mode(&p, &j);
    let part = participation(&j, least_damped);
    let mut top: Vec<(usize, f64)> = part.iter().copied().enumerate().collect();
    top.sort_by(|a, b| b.1.total_cmp(&a.1));
    let top: Vec<String> = top
        .iter()
        .take(4)
        .map(|&(k, x)| format!("{} {x:.2}", p.state_names()[k]))
        .collect();
    println!("least damped mode's participation: {}", top.join(", "));
    println!(
        "ne39-pai baseline: rightmost {:.5} {:+.4}j; least damped oscillatory {:.4} {:+.4}j (ζ {:.4}); \
         G2 mode {:.4} {:+.4}j (ζ {:.4})",
        worst.0,
        worst.1,
        least_damped.0,
        least_damped.1,
        zeta(least_damped),
        g2.0,
        g2.1,
        zeta(g2)
    );
    assert!(worst.0 < -1e-3, "{worst:?}");
    // The least damped is G4's own mode on its high-gain ESAC1A without PSS (ζ ≈ 0.020).
    assert!(zeta(least_damped) > 0.01, "{least_damped:?}");
    assert!(zeta(g2) > 0.12, "G2 mode {g2:?}");
}

#[test]
fn baseline_ne39_pai_stays_flat_for_60_s_and_rides_through_fault_bus16() {
    let case = load_case("ne39-pai").expect("case");
    let cfg = PlantConfig::new(Configuration::Baseline);
    let ts = simulate(&case, &cfg, &Scenario::flat(), 60.0, 0.05).expect("runs");
    assert!(ts.termination.is_none());
    assert!((ts.time.last().copied().unwrap_or(0.0) - 60.0).abs() < 1e-9);
    let drift = drift(&ts);
    println!("ne39-pai baseline 60 s flat: drift {drift:.3e}");
    assert!(drift < 1e-6, "{drift:e}");

    let ts = simulate(&case, &cfg, &Scenario::fault_bus16(), 10.0, 0.01).expect("runs");
    println!(
        "ne39-pai baseline fault-bus16: {:?}",
        ts.termination.as_ref().map(|t| &t.reason)
    );
    assert!(ts.termination.is_none(), "{:?}", ts.termination);
    assert!(ts.values.iter().all(|r| r.iter().all(|v| v.is_finite())));
    // The oscillation has died down by the end: G2's speed within 1e-4 pu over the last second.
    let k = ts
        .names
        .iter()
        .position(|n| n == "G2.omega")
        .expect("G2.omega");
    let tail: Vec<f64> = ts
        .time
        .iter()
        .zip(&ts.values)
        .filter(|(t, _)| **t >= 9.0)
        .map(|(_, r)| r[k])
        .collect();
    let spread = tail.iter().copied().fold(f64::NEG_INFINITY, f64::max)
        - tail.iter().copied().fold(f64::INFINITY, f64::min);
    assert!(spread < 1e-4, "G2.omega spread over 9–10 s: {spread:e}");
    // G4's ESAC1A forces the field during the fault: Efd rises above its initial value.
    let e = ts.names.iter().position(|n| n == "G4.Efd").expect("G4.Efd");
    let efd0 = ts.values[0][e];
    let efd_max = ts
        .values
        .iter()
        .map(|r| r[e])
        .fold(f64::NEG_INFINITY, f64::max);
    assert!(efd_max > efd0 + 0.5, "G4 Efd {efd0} → max {efd_max}");
}

/// Largest deviation from the first sample over the rotor angles, speeds and field voltages.
fn drift(ts: &gridfmu::power::plant::TimeSeries) -> f64 {
    let mut m: f64 = 0.0;
    for (k, name) in ts.names.iter().enumerate() {
        if name.ends_with(".delta") || name.ends_with(".omega") || name.ends_with(".Efd") {
            for row in &ts.values {
                m = m.max((row[k] - ts.values[0][k]).abs());
            }
        }
    }
    m
}

#[test]
fn ne39_paper_baseline_is_small_signal_stable_stays_flat_and_runs_fault_bus16() {
    // Unlike `none` and `avr` (G2's mode unstable) and `manual` (a motor mode), `baseline` is stable
    // on ne39-paper: the IEEEST damps G2's mode and the AVRs hold the motor buses' voltages.
    let mut p = plant("ne39-paper", Configuration::Baseline);
    let j = p.linearise(1e-6).expect("jacobian");
    let ev = nonzero(&eigenvalues(&j));
    let least = ev
        .iter()
        .copied()
        .filter(|&(_, im)| im > 0.6)
        .min_by(|a, b| zeta(*a).total_cmp(&zeta(*b)))
        .expect("oscillatory modes");
    let g2 = g2_mode(&p, &j);
    println!(
        "ne39-paper baseline: rightmost {:.5} {:+.4}j; least damped oscillatory {:.4} {:+.4}j (ζ {:.4}); \
         G2 mode {:.4} {:+.4}j (ζ {:.4})",
        ev[0].0,
        ev[0].1,
        least.0,
        least.1,
        zeta(least),
        g2.0,
        g2.1,
        zeta(g2)
    );
    assert!(ev[0].0 < -1e-3, "{:?}", ev[0]);
    assert!(zeta(least) > 0.01, "{least:?}");

    let case = load_case("ne39-paper").expect("case");
    let cfg = PlantConfig::new(Configuration::Baseline);
    let ts = simulate(&case, &cfg, &Scenario::flat(), 60.0, 0.05).expect("runs");
    assert!(ts.termination.is_none());
    let d = drift(&ts);
    println!("ne39-paper baseline 60 s flat: drift {d:.3e}");
    assert!(d < 1e-6, "{d:e}");

    let ts = simulate(&case, &cfg, &Scenario::fault_bus16(), 10.0, 0.01).expect("runs");
    println!(
        "ne39-paper baseline fault-bus16: end {:.3} s, {:?}, stalls {:?}",
        ts.time.last().copied().unwrap_or(0.0),
        ts.termination.as_ref().map(|t| &t.reason),
        ts.stalls
    );
    assert!(ts.values.iter().all(|r| r.iter().all(|v| v.is_finite())));
    // With motor set (b), the default (docs/plant.md, "Motor data"), the 150-ms bus-16 fault rides
    // through in `baseline`.
    assert!(ts.termination.is_none(), "{:?}", ts.termination);
    // With set (a) (`ne39-paper-a`) the plant is small-signal stable but not transiently: G5 loses
    // synchronism. It must be reported as such, not as an integrator failure.
    let case_a = load_case("ne39-paper-a").expect("case");
    let ts = simulate(&case_a, &cfg, &Scenario::fault_bus16(), 10.0, 0.01).expect("runs");
    assert!(ts.values.iter().all(|r| r.iter().all(|v| v.is_finite())));
    let t = ts.termination.expect("set (a) loses synchronism");
    assert!(
        matches!(t.reason, TerminationReason::LossOfSynchronism { .. }),
        "{t:?}"
    );
}

#[test]
fn every_scenario_rides_through_on_ne39_pai_baseline() {
    // Including the 2LG fault on line 5–6, whose clearing swings G4's ESAC1A regulator from one
    // limit to the other within one step (the plant then subdivides the step).
    let case = load_case("ne39-pai").expect("case");
    let cfg = PlantConfig::new(Configuration::Baseline);
    for name in gridfmu::power::disturbance::SCENARIO_NAMES {
        let s = Scenario::named(name).expect("scenario");
        let stop = s.default_stop.min(10.0);
        let ts = simulate(&case, &cfg, &s, stop, 0.01).expect("runs");
        println!(
            "ne39-pai baseline {name}: {:?}",
            ts.termination.as_ref().map(|t| &t.reason)
        );
        assert!(ts.termination.is_none(), "{name}: {:?}", ts.termination);
        assert!(
            (ts.time.last().copied().unwrap_or(0.0) - stop).abs() < 1e-9,
            "{name}"
        );
        assert!(
            ts.values.iter().all(|r| r.iter().all(|v| v.is_finite())),
            "{name}"
        );
    }
}

#[test]
fn d_efd_adds_to_the_esac1a_output_and_vs_enters_through_the_states() {
    let case = load_case("ne39-pai").expect("case");
    let mut p = Plant::new(&case, &PlantConfig::new(Configuration::Baseline)).expect("plant");
    let efd0 = p.outputs().generators[3].efd;
    let mut u = PlantInputs::zeros(p.generator_count());
    u.d_efd[3] = 0.1;
    p.update_field_voltages(&u);
    assert!((p.outputs().generators[3].efd - (efd0 + 0.1)).abs() < 1e-12);
    let mut u = PlantInputs::zeros(p.generator_count());
    u.vs[3] = 0.05;
    p.update_field_voltages(&u);
    assert!((p.outputs().generators[3].efd - efd0).abs() < 1e-12);
    // A step on G4's Vs raises its field voltage through the regulator within 0.2 s.
    p.step(0.0, 0.2, &u).expect("step");
    assert!(p.outputs().generators[3].efd > efd0 + 0.05);
}

#[test]
fn a_case_file_carries_esac1a_data_and_bad_data_names_the_field() {
    let mut case = load_case("ne39-pai").expect("case");
    apply_configuration(
        &mut case,
        Configuration::Baseline,
        StudyGenerators::default(),
    );
    let text = toml::to_string(&case).expect("serialises");
    // Absent `esac1a` data is not written (the sample data apply).
    assert!(!text.contains("[machines.esac1a]"));
    let g4 = case
        .machines
        .iter_mut()
        .find(|m| m.generator == 4)
        .expect("G4");
    assert_eq!(g4.excitation, ExcitationMode::Esac1a);
    let mut data = g4.esac1a_params();
    data.ka = 200.0;
    g4.esac1a = Some(data);
    let text = toml::to_string(&case).expect("serialises");
    let back = gridfmu::power::case::parse_case(&text, "test").expect("parses");
    let g4 = back.machines.iter().find(|m| m.generator == 4).expect("G4");
    assert_eq!(g4.esac1a_params().ka, 200.0);
    let mut p = Plant::new(&back, &PlantConfig::new(Configuration::AsCase)).expect("plant");
    let (_, m) = max_abs(&p.derivatives().expect("dx"));
    assert!(m < 1e-8, "{m:e}");

    let bad = text.replace("te = 0.8", "te = 0.0");
    assert_ne!(bad, text);
    let err = gridfmu::power::case::parse_case(&bad, "test").expect_err("te = 0 rejected");
    assert!(err.to_string().contains("esac1a.te"), "{err}");

    let mut case = load_case("ne39-pai").expect("case");
    apply_configuration(
        &mut case,
        Configuration::Baseline,
        StudyGenerators::default(),
    );
    let g2 = case
        .machines
        .iter_mut()
        .find(|m| m.generator == 2)
        .expect("G2");
    if let Pss::Ieeest(p) = &mut g2.pss {
        p.t1 = 0.3;
        p.t2 = 0.0;
    }
    let err = case.validate().expect_err("improper lead rejected");
    assert!(err.to_string().contains("pss.t1"), "{err}");
}

// ---------------------------------------------------------------------------------------------
// Tuning of G2's IEEEST (diagnostic; the values it finds are those of `baseline_ieeest`).

/// `ne39-pai` in `baseline`, but G2 without a PSS (the open loop the IEEEST is tuned on).
fn open_loop() -> Plant {
    let mut case = load_case("ne39-pai").expect("case");
    apply_configuration(
        &mut case,
        Configuration::Baseline,
        StudyGenerators::default(),
    );
    let g2 = case
        .machines
        .iter_mut()
        .find(|m| m.generator == 2)
        .expect("G2");
    g2.pss = Pss::None;
    Plant::new(&case, &PlantConfig::new(Configuration::AsCase)).expect("plant")
}

#[test]
#[ignore = "diagnostic: tunes G2's IEEEST by phase compensation (prints the GEP phase and a KS sweep)"]
fn tune_g2_ieeest() {
    use gridfmu::power::devices::ieeest::{IeeestParams, transfer_function};
    let mut p = open_loop();
    let names = p.state_names().to_vec();
    let n = names.len();
    let j = p.linearise(1e-6).expect("jacobian");
    let mode = g2_mode(&p, &j);
    println!(
        "open loop (G2 on AVR without PSS): G2 mode {mode:?}, ζ {:.4}",
        zeta(mode)
    );
    for l in nonzero(&eigenvalues(&j)).iter().take(6) {
        println!("  {:+.4} {:+.4}j ζ {:.4}", l.0, l.1, zeta(*l));
    }
    // B: ∂f/∂Vs2 by finite difference (input Vs of G2, index 1).
    let x0 = p.state().to_vec();
    let f0 = p.derivatives().expect("f0");
    let eps = 1e-6;
    let mut u = PlantInputs::zeros(p.generator_count());
    u.vs[1] = eps;
    p.step(0.0, 1e-12, &u).expect("set inputs");
    p.set_state(&x0).expect("restore");
    let f1 = p.derivatives().expect("f1");
    let b: Vec<f64> = (0..n).map(|k| (f1[k] - f0[k]) / eps).collect();
    // GEP(s) = ΔTe2/ΔVs2 with every rotor's δ and ω held (Larsen & Swann): drop those states;
    // ΔTe2 = −2H2·Δ(dω2/dt) (the ω2 row of the Jacobian, sign only: phase matters).
    let keep: Vec<usize> = (0..n)
        .filter(|&k| !(names[k].ends_with(".delta") || names[k].ends_with(".omega")))
        .collect();
    let w2 = names
        .iter()
        .position(|s| s == "G2.omega")
        .expect("G2.omega");
    let gep = |w: f64| {
        let m = keep.len();
        let a = DMatrix::from_fn(m, m, |r, c| {
            let v = Complex::new(-j[(keep[r], keep[c])], 0.0);
            if r == c { v + Complex::new(0.0, w) } else { v }
        });
        let bb = DVector::from_fn(m, |r, _| Complex::new(b[keep[r]], 0.0));
        let z = a.lu().solve(&bb).expect("solve");
        let mut te = Complex::new(0.0, 0.0);
        for (r, &k) in keep.iter().enumerate() {
            te -= Complex::new(j[(w2, k)], 0.0) * z[r];
        }
        te + Complex::new(-b[w2], 0.0)
    };
    for w in [2.0, 4.0, 6.0, mode.1, 9.0, 12.0] {
        let g = gep(w);
        println!(
            "GEP({w:.2} rad/s): |{:.4}| ∠{:.1}°",
            g.norm(),
            g.arg().to_degrees()
        );
    }
    let lag = -gep(mode.1).arg().to_degrees();
    println!("phase lag to compensate at {:.3} rad/s: {lag:.1}°", mode.1);
    // Two equal lead-lags, each half of the compensation, centred at the mode.
    let half = (lag / 2.0).to_radians();
    let alpha = (1.0 + half.sin()) / (1.0 - half.sin());
    let t2 = 1.0 / (mode.1 * alpha.sqrt());
    let t1 = alpha * t2;
    println!("α = {alpha:.3}, T1 = T3 = {t1:.4} s, T2 = T4 = {t2:.4} s");
    // The sweep with the rounded constants of `baseline_ieeest`.
    let (t1, t2) = (
        (t1 * 1000.0).round() / 1000.0,
        (t2 * 10000.0).round() / 10000.0,
    );
    println!("rounded: T1 = T3 = {t1} s, T2 = T4 = {t2} s");
    for ks in [5.0, 6.0, 6.5, 7.0, 7.5, 8.0, 10.0, 20.0, 40.0] {
        let ie = IeeestParams {
            t1,
            t2,
            t3: t1,
            t4: t2,
            ks,
            ..IeeestParams::default()
        };
        let h = transfer_function(&ie, Complex::new(0.0, mode.1));
        let mut case = load_case("ne39-pai").expect("case");
        apply_configuration(
            &mut case,
            Configuration::Baseline,
            StudyGenerators::default(),
        );
        let g2 = case
            .machines
            .iter_mut()
            .find(|m| m.generator == 2)
            .expect("G2");
        g2.pss = Pss::Ieeest(ie.clone());
        let mut q = Plant::new(&case, &PlantConfig::new(Configuration::AsCase)).expect("plant");
        let jq = q.linearise(1e-6).expect("jacobian");
        let m2 = g2_mode(&q, &jq);
        let ev = nonzero(&eigenvalues(&jq));
        let least = ev
            .iter()
            .copied()
            .filter(|&(_, im)| im > 0.6)
            .min_by(|a, b| zeta(*a).total_cmp(&zeta(*b)))
            .expect("modes");
        println!(
            "KS {ks:5.1}: PSS ∠{:.1}° at the mode; G2 mode {:+.4} {:+.4}j ζ {:.4}; rightmost {:+.4} {:+.4}j; least damped {:+.4} {:+.4}j ζ {:.4}",
            h.arg().to_degrees(),
            m2.0,
            m2.1,
            zeta(m2),
            ev[0].0,
            ev[0].1,
            least.0,
            least.1,
            zeta(least)
        );
    }
}

#[test]
fn the_plant_fmu_configuration_carries_baseline_as_mode_4() {
    use gridfmu::fmus::new_england39::{PlantFmuConfig, mode_code};
    let case = load_case("ne39-pai").expect("case");
    let cfg = PlantFmuConfig::new(case, Configuration::Baseline, Scenario::flat()).expect("config");
    // What the FMU's resources carry, read back.
    let json = serde_json::to_string(&cfg).expect("serialises");
    let back: PlantFmuConfig = serde_json::from_str(&json).expect("parses");
    let g4 = back
        .case
        .machines
        .iter()
        .find(|m| m.generator == 4)
        .expect("G4");
    assert_eq!(mode_code(g4.excitation), 4);
    let g2 = back
        .case
        .machines
        .iter()
        .find(|m| m.generator == 2)
        .expect("G2");
    assert_eq!(mode_code(g2.excitation), 1);
    assert!(matches!(g2.pss, Pss::Ieeest(_)));
    let mut p = Plant::new(&back.case, &PlantConfig::new(Configuration::AsCase)).expect("plant");
    let (_, m) = max_abs(&p.derivatives().expect("dx"));
    assert!(m < 1e-8, "{m:e}");
}
