//! The linearisation's modes seen in a co-simulated response: NewEngland39.fmu (`ne39-pai`,
//! configuration `none`, small-signal stable) driven by our master with a 0.01 pu, 0.1 s pulse in
//! G2's stabiliser input `G2.Vs` at t = 1 s (G2 is on its AVR without PSS: ΔEfd = Ka·0.01); the
//! matrix pencil identifies the modes of the recorded speeds and of G2's power after the pulse,
//! and they must be the modes of `Plant::linearise`.
//!
//! Which linearised modes a signal should show, and how strongly, is computed rather than guessed:
//! the library plant (the code the FMU runs) is stepped through the same pulse, and the state
//! deviation Δx at its end is projected on the left eigenvectors: mode i appears in state k with
//! the complex amplitude `v_ki·(w_i·Δx)` (visibility times excitation).
//!
//! # Measured (identification from 1.1 s to 21 s, sampled every 0.05 s, default threshold 1e-3)
//! - G2's mode, linearised −0.19705 ± j7.45235 (ζ 0.02643), is the largest oscillation of
//!   `G2.dOmega` and `G2.P` and is seen in every speed: identified −0.1968..−0.1974 ±
//!   j7.4520..7.4536 (frequency within 2·10⁻⁴, ζ within 10⁻⁴); the amplitude in `G2.dOmega`
//!   1.0097e-4 against the predicted 1.0112e-4. The residual error is the fit's (a pencil of a
//!   response with ~15 visible modes and a slight nonlinearity — the 2nd harmonic of G2's mode,
//!   −0.38 ± j14.8, shows at 3·10⁻⁴ of it) and the trapezoidal rule's frequency warping,
//!   (ωh)²/12 = 1.2·10⁻⁴ at the 5-ms internal step (with a 10-ms step the identified frequency
//!   moves to the warped 7.4489 as predicted);
//! - the inter-area mode of G1, −0.7045 ± j3.8570 (ζ 0.180): −0.700..−0.710 ± j3.832..3.867 in
//!   `G1`, `G3`, `G5.dOmega` (frequency within 0.7 %, ζ within 0.002);
//! - G3's and G5's modes, −1.358 ± j7.251 (ζ 0.184) and −1.365 ± j6.791 (ζ 0.197), are 0.46 rad/s
//!   apart and die out in ≈ 0.74 s: no single signal separates them (resolving them needs a record
//!   longer than 1/Δω ≈ 2 s with them still in it). The pencil returns one mode in between, with
//!   its frequency between theirs and a damping biased low by up to 0.02 (`G5.dOmega`: −1.164 ±
//!   j6.862, ζ 0.167). That is the method's resolution, not a disagreement;
//! - the linearisation's modal superposition Σ v_ki·(w_i·Δx)·e^{λ_i t} reproduces the co-simulated
//!   speeds after the pulse to 3.4–5.4·10⁻³ of their RMS. What is left is mostly the integrator's
//!   Newton tolerance (1e-8 in state units, against speed deviations of 10⁻⁵): the library plant
//!   with a 1-ms step and a 1e-13 tolerance, pulse 0.001, agrees to 6·10⁻⁴; with the default
//!   tolerance a 0.001 pulse agrees only to 1.5·10⁻², which is why the pulse is 0.01 (its
//!   nonlinearity, the 2nd harmonic above, is smaller than that).

use crate::common;

use std::sync::OnceLock;

use gridfmu::control::identification::{Identification, PencilOptions, matrix_pencil};
use gridfmu::fmi::import::InstantiateOptions;
use gridfmu::fmi::master::{Experiment, InputSeries, Master, Ordering, RunEnd};
use gridfmu::fmus::new_england39::PlantFmuConfig;
use gridfmu::fmus::{self, FmuConfig};
use gridfmu::power::case::load_case;
use gridfmu::power::disturbance::Scenario;
use gridfmu::power::modal::{self, Mode};
use gridfmu::power::plant::config::Configuration;
use gridfmu::power::plant::{Plant, PlantConfig, PlantInputs};
use nalgebra::Complex;

const PULSE: f64 = 0.01;
const PULSE_START: f64 = 1.0;
const PULSE_LENGTH: f64 = 0.1;
const STOP: f64 = 21.0;
const STEP: f64 = 0.01;
/// Identification sampling: every 5th communication point (0.05 s; Nyquist 10 Hz).
const EVERY: usize = 5;

/// Recorded signals: the speeds (deviation ω − 1) of these generators, and G2's power.
const SPEEDS: [u32; 4] = [1, 2, 3, 5];

struct Data {
    /// Time after the pulse's end (s), at the identification's sampling.
    t: Vec<f64>,
    /// `G<g>.dOmega` for [`SPEEDS`], then `G2.P − P0`, sampled as `t`.
    signals: Vec<(String, Vec<f64>)>,
    /// Every linearised mode (both members of each pair).
    modes: Vec<Mode>,
    /// Per speed of [`SPEEDS`]: each mode's complex amplitude in that speed after the pulse.
    amplitudes: Vec<Vec<Complex<f64>>>,
}

fn cosimulate() -> (Vec<f64>, Vec<(String, Vec<f64>)>) {
    let cfg = PlantFmuConfig::new(
        load_case("ne39-pai").unwrap(),
        Configuration::None,
        Scenario::flat(),
    )
    .unwrap();
    let fmu = fmus::export(
        &FmuConfig::NewEngland39 {
            plant: Box::new(cfg),
        },
        common::library(),
        &common::temp_dir("pulse"),
        "test",
    )
    .unwrap();
    let mut m = Master::new();
    m.add_fmu("plant", &fmu, InstantiateOptions::default())
        .unwrap();
    m.drive(InputSeries {
        target: "plant.G2.Vs".into(),
        times: vec![0.0, PULSE_START, PULSE_START + PULSE_LENGTH],
        values: vec![0.0, PULSE, 0.0],
    })
    .unwrap();
    let mut names: Vec<String> = SPEEDS.iter().map(|g| format!("G{g}.dOmega")).collect();
    names.push("G2.P".into());
    for n in &names {
        m.record(&format!("plant.{n}")).unwrap();
    }
    let (rec, end) = m
        .run(&Experiment {
            start: 0.0,
            stop: STOP,
            step: STEP,
            ordering: Ordering::GaussSeidel,
            record_every: 1,
        })
        .unwrap();
    assert_eq!(end, RunEnd::Completed);
    let time = rec.column("time").unwrap();
    let k0 = time
        .iter()
        .position(|&x| x >= PULSE_START + PULSE_LENGTH - 1e-9)
        .unwrap();
    let t: Vec<f64> = time[k0..]
        .iter()
        .step_by(EVERY)
        .map(|x| x - (PULSE_START + PULSE_LENGTH))
        .collect();
    let signals = names
        .iter()
        .map(|n| {
            let y = rec.column(&format!("plant.{n}")).unwrap();
            // Before the pulse the plant sits at its operating point: deviations from it.
            assert!(
                y[..100]
                    .iter()
                    .all(|v| (v - y[0]).abs() < 1e-9 * y[0].abs().max(1.0)),
                "{n} moved before the pulse"
            );
            let y0 = if n.ends_with(".P") { y[0] } else { 0.0 };
            let s = y[k0..].iter().step_by(EVERY).map(|v| v - y0).collect();
            (n.clone(), s)
        })
        .collect();
    (t, signals)
}

fn predict() -> (Vec<Mode>, Vec<Vec<Complex<f64>>>) {
    let case = load_case("ne39-pai").unwrap();
    let mut plant = Plant::new(&case, &PlantConfig::new(Configuration::None)).unwrap();
    let a = plant.linearise(1e-6).unwrap();
    let names = plant.state_names().to_vec();
    let modes = modal::all_modes(&a, &names, 5).unwrap();
    let g2 = plant
        .generator_numbers()
        .iter()
        .position(|&g| g == 2)
        .unwrap();
    let x0 = plant.state().to_vec();
    let mut u = PlantInputs::zeros(plant.generator_count());
    u.vs[g2] = PULSE;
    plant.step(0.0, PULSE_LENGTH, &u).unwrap();
    let dx: Vec<f64> = plant.state().iter().zip(&x0).map(|(x, y)| x - y).collect();
    let amplitudes = SPEEDS
        .iter()
        .map(|g| {
            let k = names
                .iter()
                .position(|n| *n == format!("G{g}.omega"))
                .unwrap();
            modes
                .iter()
                .map(|m| {
                    m.right[k]
                        * m.left
                            .iter()
                            .zip(&dx)
                            .map(|(w, d)| w * d)
                            .sum::<Complex<f64>>()
                })
                .collect()
        })
        .collect();
    (modes, amplitudes)
}

fn data() -> &'static Data {
    static D: OnceLock<Data> = OnceLock::new();
    D.get_or_init(|| {
        let (t, signals) = cosimulate();
        let (modes, amplitudes) = predict();
        Data {
            t,
            signals,
            modes,
            amplitudes,
        }
    })
}

fn identify(y: &[f64]) -> Identification {
    matrix_pencil(y, STEP * EVERY as f64, &PencilOptions::default()).unwrap()
}

/// The linearised mode nearest `(re, im)` with im > 0.
fn linear_mode(d: &Data, re: f64, im: f64) -> (usize, &Mode) {
    d.modes
        .iter()
        .enumerate()
        .filter(|(_, m)| m.im > 0.0)
        .min_by(|a, b| {
            let da = (a.1.re - re).hypot(a.1.im - im);
            let db = (b.1.re - re).hypot(b.1.im - im);
            da.total_cmp(&db)
        })
        .unwrap()
}

fn print_id(name: &str, id: &Identification) {
    println!(
        "{name}: order {}, residual {:.1e} of RMS {:.1e}",
        id.order, id.residual_rms, id.signal_rms
    );
    for m in &id.modes {
        println!(
            "   {:+.5} ± j{:.5}  ζ {:.5}  {:.4} Hz  amplitude {:.4e}",
            m.re, m.im, m.damping, m.freq_hz, m.amplitude
        );
    }
}

#[test]
fn g2s_mode_is_identified_in_every_signal_as_linearised() {
    let d = data();
    let g2 = modal::least_damped_of_generator(&d.modes, 2, 1e-2).unwrap();
    let g2_index = d.modes.iter().position(|m| m == g2).unwrap();
    println!(
        "linearised G2 mode {:+.5} ± j{:.5} ζ {:.5}",
        g2.re, g2.im, g2.damping
    );
    for (name, y) in &d.signals {
        let id = identify(y);
        print_id(name, &id);
        let m = id.nearest(g2.re, g2.im).unwrap();
        let df = (m.im - g2.im).abs() / g2.im;
        let dz = (m.damping - g2.damping).abs();
        println!("  G2's mode: frequency off by {df:.1e} (relative), ζ by {dz:.1e}");
        // Expected: the trapezoidal warping 1.2e-4 and the fit's own 1e-4 (module docs).
        assert!(df < 1e-3, "{name}: {m:?}");
        assert!(dz < 1e-3, "{name}: {m:?}");
        if name == "G2.dOmega" || name == "G2.P" {
            let top = id.oscillatory().next().unwrap();
            assert_eq!(top, m, "{name}: G2's mode is the largest oscillation");
        }
        if name == "G2.dOmega" {
            let predicted = 2.0 * d.amplitudes[1][g2_index].norm();
            println!("  amplitude {:.4e}, predicted {predicted:.4e}", m.amplitude);
            assert!((m.amplitude / predicted - 1.0).abs() < 0.02);
        }
    }
}

#[test]
fn g1s_inter_area_mode_is_identified_where_it_is_visible() {
    let d = data();
    let (i, g1) = linear_mode(d, -0.70, 3.86);
    assert_eq!(g1.participation[0].state, "G1.omega", "{g1:?}");
    let mut checked = 0;
    for (s, g) in SPEEDS.iter().enumerate() {
        // Visible: at least 10 % of the largest oscillation predicted in that speed.
        let largest = d
            .modes
            .iter()
            .zip(&d.amplitudes[s])
            .filter(|(m, _)| m.im > 0.0)
            .map(|(_, a)| a.norm())
            .fold(0.0, f64::max);
        let share = d.amplitudes[s][i].norm() / largest;
        let (name, y) = &d.signals[s];
        let id = identify(y);
        let m = id.nearest(g1.re, g1.im).unwrap();
        println!(
            "G{g}: predicted share {share:.2}; identified {:+.4} ± j{:.4} ζ {:.4} (linearised {:+.4} ± j{:.4} ζ {:.4})",
            m.re, m.im, m.damping, g1.re, g1.im, g1.damping
        );
        if share >= 0.1 {
            checked += 1;
            assert!((m.im - g1.im).abs() / g1.im < 0.01, "{name}: {m:?}");
            assert!((m.damping - g1.damping).abs() < 0.005, "{name}: {m:?}");
        }
    }
    assert!(checked >= 3, "G1's mode visible in only {checked} speeds");
}

#[test]
fn g3s_and_g5s_close_modes_come_out_as_one_in_between() {
    // −1.358 ± j7.251 and −1.365 ± j6.791: 0.46 rad/s apart, gone in ≈ 0.74 s (module docs).
    let d = data();
    let (_, g3) = linear_mode(d, -1.36, 7.25);
    let (_, g5) = linear_mode(d, -1.37, 6.79);
    assert!(g3.participation[0].state.starts_with("G3."), "{g3:?}");
    assert!(g5.participation[0].state.starts_with("G5."), "{g5:?}");
    let (f_lo, f_hi) = (g5.im.min(g3.im), g5.im.max(g3.im));
    let (z_lo, z_hi) = (g5.damping.min(g3.damping), g5.damping.max(g3.damping));
    for (name, y) in &d.signals {
        if name == "G1.dOmega" {
            continue; // they are < 20 % of its largest oscillation there
        }
        let id = identify(y);
        // The identified mode nearest the pair's midpoint.
        let m = id
            .nearest((g3.re + g5.re) / 2.0, (f_lo + f_hi) / 2.0)
            .unwrap();
        println!(
            "{name}: {:+.4} ± j{:.4} ζ {:.4} (between j{f_lo:.4}..j{f_hi:.4}, ζ {z_lo:.3}..{z_hi:.3})",
            m.re, m.im, m.damping
        );
        assert!(m.im > 0.99 * f_lo && m.im < 1.01 * f_hi, "{name}: {m:?}");
        assert!(
            m.damping > z_lo - 0.03 && m.damping < z_hi + 0.01,
            "{name}: {m:?}"
        );
    }
}

#[test]
fn the_modal_superposition_reproduces_the_cosimulated_speeds() {
    let d = data();
    for (s, g) in SPEEDS.iter().enumerate() {
        let (_, y) = &d.signals[s];
        let mut err2 = 0.0;
        let mut sig2 = 0.0;
        for (k, &t) in d.t.iter().enumerate() {
            let lin: f64 = d
                .modes
                .iter()
                .zip(&d.amplitudes[s])
                .map(|(m, c)| (c * (m.eigenvalue() * t).exp()).re)
                .sum();
            err2 += (y[k] - lin).powi(2);
            sig2 += y[k] * y[k];
        }
        let rel = (err2 / sig2).sqrt();
        println!("G{g}.dOmega: linear modal prediction off by {rel:.2e} of its RMS");
        assert!(rel < 0.01, "G{g}: {rel}");
    }
}
