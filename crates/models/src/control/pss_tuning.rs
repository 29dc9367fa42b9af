//! PSS tuning by phase compensation (docs/model.md §D7): at the electromechanical mode of the
//! PSS's machine, compensate the phase of its generator–exciter–power-system transfer GEP(jω), then
//! choose the gain that brings that mode to a target damping ratio.
//!
//! - **GEP**: ΔTe/ΔVs of the PSS's machine with every rotor angle and speed held (Larsen & Swann's
//!   definition), from the full plant's Jacobian J and input column b = ∂f/∂Vs (the δ and ω rows and
//!   columns of every machine removed): `GEP(jω) = −(J[ω, keep]·(jωI − J[keep, keep])⁻¹·b[keep] +
//!   b[ω])·2H`; only its phase is used.
//! - **Lead-lags**: the paper's structure (Fig. 4) has two; each gives half of the lag of GEP at the
//!   mode frequency ω_m, centred there: `α = (1 + sin φ/2)/(1 − sin φ/2)`, `T2 = T4 = 1/(ω_m·√α)`,
//!   `T1 = T3 = α·T2`. The washout Tw is kept (the paper's 5 s by default).
//! - **Gain**: the mode's damping along a log sweep of Kstab on the plant's linearisation closed
//!   with the PSS's linear part (limits inactive at the operating point), the first gain reaching
//!   the target refined by bisection; if no gain reaches it, the gain of the best damping, and the
//!   result says so. The mode is the oscillatory mode (0.1–3 Hz) with the largest participation of
//!   the machine's speed at the lowest gain, then followed by continuity (the nearest eigenvalue,
//!   steps subdivided while it moves by more than a tenth of its modulus): by participation alone
//!   the choice may jump to another mode where two branches meet.

use crate::numeric::math;
use nalgebra::{Complex, DMatrix, DVector};
use serde::{Deserialize, Serialize};

use super::pss::{self, LeadLagPss};
use crate::power::case::{Case, ExcitationMode, Pss};
use crate::power::modal::{self, ModalError, Mode};
use crate::power::plant::{
    Configuration, InputKind, Plant, PlantConfig, PlantError, apply_configuration,
    apply_supplementary,
};

/// Options of the tuning.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PssTuningOptions {
    /// Target damping ratio of the mode.
    pub target_damping: f64,
    /// Washout time constant Tw (s) (paper §6: 5 s).
    pub tw: f64,
    /// Output limits (pu) (not in the paper: docs/model.md §D7, ±0.1).
    pub vs_limits: [f64; 2],
    /// Gain sweep: lowest and highest Kstab and the number of log-spaced points.
    pub k_range: [f64; 2],
    /// Points of the sweep.
    pub k_points: usize,
}

impl Default for PssTuningOptions {
    fn default() -> Self {
        Self {
            target_damping: 0.15,
            tw: 5.0,
            vs_limits: [-0.1, 0.1],
            k_range: [0.05, 100.0],
            k_points: 24,
        }
    }
}

/// An eigenvalue with its frequency and damping.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ModeSummary {
    /// Real part (1/s).
    pub re: f64,
    /// Imaginary part (rad/s).
    pub im: f64,
    /// Frequency (Hz).
    pub freq_hz: f64,
    /// Damping ratio.
    pub damping: f64,
}

impl From<&Mode> for ModeSummary {
    fn from(m: &Mode) -> Self {
        Self {
            re: m.re,
            im: m.im,
            freq_hz: m.freq_hz,
            damping: m.damping,
        }
    }
}

/// The result of a tuning.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PssTuning {
    /// The machine's mode without the PSS.
    pub mode_before: ModeSummary,
    /// Phase of GEP at the mode frequency (degrees; negative = lag).
    pub gep_phase_deg: f64,
    /// Phase the two lead-lags give there (degrees).
    pub lead_deg: f64,
    /// The tuned PSS (written with the design file's keys).
    #[serde(with = "pss::design_names")]
    pub pss: LeadLagPss,
    /// The machine's mode with it (on the linearisation used for the tuning).
    pub mode_after: ModeSummary,
    /// Whether the target damping was reached.
    pub reached_target: bool,
    /// The sweep: (Kstab, mode).
    pub sweep: Vec<(f64, ModeSummary)>,
}

/// Why a tuning failed.
#[derive(Debug, thiserror::Error)]
pub enum TuningError {
    /// The plant could not be built or linearised.
    #[error(transparent)]
    Plant(#[from] PlantError),
    /// The eigen decomposition failed.
    #[error(transparent)]
    Modal(#[from] ModalError),
    /// No such generator.
    #[error("PSS tuning: no generator G{0} in the case")]
    NoGenerator(u32),
    /// No electromechanical mode of the machine was found.
    #[error("PSS tuning: no oscillatory mode (0.1–3 Hz) with G{0}'s speed participating")]
    NoMode(u32),
    /// Options out of range.
    #[error("PSS tuning options: {0}")]
    Options(String),
}

/// The case of `base` with its configuration (and designed controllers) applied.
pub fn configured_case(case: &Case, base: &PlantConfig) -> Case {
    let mut c = case.clone();
    apply_configuration(&mut c, base.configuration, base.study_generators());
    if let Some(sup) = &base.supplementary {
        apply_supplementary(&mut c, base.configuration, sup);
    }
    c
}

/// Tune the PSS of generator `generator` on `case` under `base` (which must leave that machine on
/// its AVR without PSS: `none` for Design B, `vc` with the voltage controller for Design A).
pub fn tune_pss(
    case: &Case,
    base: &PlantConfig,
    generator: u32,
    opts: &PssTuningOptions,
) -> Result<PssTuning, TuningError> {
    let valid = opts.target_damping > 0.0
        && opts.target_damping < 1.0
        && opts.tw > 0.0
        && opts.k_range[0] > 0.0
        && opts.k_range[1] > opts.k_range[0]
        && opts.k_points >= 2
        && opts.vs_limits[0] < opts.vs_limits[1];
    if !valid {
        return Err(TuningError::Options(format!("{opts:?}")));
    }
    let mut c = configured_case(case, base);
    let m = c
        .machines
        .iter_mut()
        .find(|m| m.generator == generator)
        .ok_or(TuningError::NoGenerator(generator))?;
    m.excitation = ExcitationMode::Avr;
    m.pss = Pss::None;
    let h = m.h;
    let cfg = PlantConfig {
        configuration: Configuration::AsCase,
        supplementary: None,
        ..base.clone()
    };
    let mut plant = Plant::new(&c, &cfg)?;
    let names = plant.linear_state_names();
    let gi = plant
        .generator_numbers()
        .iter()
        .position(|&g| g == generator)
        .ok_or(TuningError::NoGenerator(generator))?;
    let j = plant.linearise(1e-6)?;
    let mut b = plant.input_column(InputKind::Vs, gi, 1e-6)?;
    // A sampled controller's states (after the plant's) do not read Vs.
    b.resize(j.nrows(), 0.0);
    let w_name = format!("G{generator}.omega");
    let w_idx = names
        .iter()
        .position(|s| *s == w_name)
        .ok_or(TuningError::NoGenerator(generator))?;
    let before = machine_mode(&j, &names, w_idx, generator)?;
    let wm = before.im;

    // GEP(jω_m) with every δ and ω held.
    let keep: Vec<usize> = (0..names.len())
        .filter(|&k| !(names[k].ends_with(".delta") || names[k].ends_with(".omega")))
        .collect();
    let gep = {
        let m = keep.len();
        let a = DMatrix::from_fn(m, m, |r, q| {
            let v = Complex::new(-j[(keep[r], keep[q])], 0.0);
            if r == q { v + Complex::new(0.0, wm) } else { v }
        });
        let bb = DVector::from_fn(m, |r, _| Complex::new(b[keep[r]], 0.0));
        let z = a
            .lu()
            .solve(&bb)
            .ok_or_else(|| TuningError::Options("GEP: singular (jωI − A)".into()))?;
        let mut d_omega_dot = Complex::new(b[w_idx], 0.0);
        for (r, &k) in keep.iter().enumerate() {
            d_omega_dot += Complex::new(j[(w_idx, k)], 0.0) * z[r];
        }
        -d_omega_dot * (2.0 * h)
    };
    let gep_phase = math::arg(gep);
    let half = (-gep_phase / 2.0).clamp(-70f64.to_radians(), 70f64.to_radians());
    let alpha = (1.0 + math::sin(half)) / (1.0 - math::sin(half));
    let t2 = 1.0 / (wm * alpha.sqrt());
    let t1 = alpha * t2;
    let with_gain = |k: f64| LeadLagPss {
        Kstab: k,
        Tw: opts.tw,
        T1: t1,
        T2: t2,
        T3: t1,
        T4: t2,
        VsMin: opts.vs_limits[0],
        VsMax: opts.vs_limits[1],
    };
    let lead = {
        let s = Complex::new(0.0, wm);
        let ll = (Complex::new(1.0, 0.0) + s * t1) / (Complex::new(1.0, 0.0) + s * t2);
        2.0 * math::arg(ll).to_degrees()
    };

    // Gain sweep on the closed linearisation; the mode followed from the lowest gain (where it is
    // the machine's, by participation) by continuity, the steps halved where it moves too far.
    let closed = |k: f64| close_with_pss(&j, &b, w_idx, &with_gain(k), &names, generator);
    let (k_lo, k_hi) = (opts.k_range[0], opts.k_range[1]);
    let first = {
        let (a, n2) = closed(k_lo);
        machine_mode(&a, &n2, w_idx, generator)?
    };
    let follow = |k: f64, from: ModeSummary| -> Result<ModeSummary, TuningError> {
        let (a, n2) = closed(k);
        nearest_mode(&a, &n2, from, generator)
    };
    // One step of the sweep, subdivided until the mode moves by less than a tenth of its distance
    // to the origin per substep.
    let step = |k0: f64, k1: f64, from: ModeSummary| -> Result<ModeSummary, TuningError> {
        let mut parts = 1usize;
        loop {
            let mut m = from;
            let mut ok = true;
            for p in 1..=parts {
                let k = k0 * math::powf(k1 / k0, p as f64 / parts as f64);
                let next = follow(k, m)?;
                let jump = math::abs(Complex::new(next.re - m.re, next.im - m.im));
                if jump > 0.1 * math::abs(Complex::new(m.re, m.im)) && parts < 64 {
                    ok = false;
                    break;
                }
                m = next;
            }
            if ok {
                return Ok(m);
            }
            parts *= 2;
        }
    };
    let mut sweep = vec![(k_lo, first)];
    let mut crossing = (first.damping >= opts.target_damping).then_some(0);
    if crossing.is_none() {
        for i in 1..opts.k_points {
            let k = k_lo * math::powf(k_hi / k_lo, i as f64 / (opts.k_points - 1) as f64);
            let (kp, mp) = *sweep.last().expect("non-empty");
            let m = step(kp, k, mp)?;
            sweep.push((k, m));
            if m.damping >= opts.target_damping {
                crossing = Some(i);
                break;
            }
        }
    }
    let (kstab, mode_after, reached) = match crossing {
        Some(0) => (sweep[0].0, sweep[0].1, true),
        Some(i) => {
            // Kstab to 0.1 %: ζ then within about 1e-4 of the target; each probe follows the mode
            // from the lower end of the bracket.
            let (mut lo, mut hi) = (sweep[i - 1].0, sweep[i].0);
            let (mut m_lo, mut best) = (sweep[i - 1].1, sweep[i].1);
            for _ in 0..30 {
                let mid = (lo * hi).sqrt();
                let m = step(lo, mid, m_lo)?;
                if m.damping >= opts.target_damping {
                    hi = mid;
                    best = m;
                } else {
                    lo = mid;
                    m_lo = m;
                }
                if hi / lo < 1.0 + 1e-3 {
                    break;
                }
            }
            (hi, best, true)
        }
        None => {
            let (k, m) = *sweep
                .iter()
                .max_by(|a, b| a.1.damping.total_cmp(&b.1.damping))
                .expect("k_points ≥ 2");
            (k, m, false)
        }
    };
    Ok(PssTuning {
        mode_before: before,
        gep_phase_deg: gep_phase.to_degrees(),
        lead_deg: lead,
        pss: with_gain(kstab),
        mode_after,
        reached_target: reached,
        sweep,
    })
}

/// `[[J + b·D·e_ωᵀ, b·C], [B·e_ωᵀ, A_pss]]`: the linearisation closed with the PSS's linear part.
fn close_with_pss(
    j: &DMatrix<f64>,
    b: &[f64],
    w_idx: usize,
    p: &LeadLagPss,
    names: &[String],
    generator: u32,
) -> (DMatrix<f64>, Vec<String>) {
    let ss = pss::state_space(p).expect("validated constants");
    let (n, k) = (j.nrows(), ss.a.nrows());
    let mut a = DMatrix::zeros(n + k, n + k);
    a.view_mut((0, 0), (n, n)).copy_from(j);
    for r in 0..n {
        a[(r, w_idx)] += b[r] * ss.d;
        for q in 0..k {
            a[(r, n + q)] = b[r] * ss.c[q];
        }
    }
    for r in 0..k {
        a[(n + r, w_idx)] = ss.b[r];
        for q in 0..k {
            a[(n + r, n + q)] = ss.a[(r, q)];
        }
    }
    let mut n2 = names.to_vec();
    n2.extend((1..=k).map(|i| format!("G{generator}.pss.x{i}")));
    (a, n2)
}

/// The oscillatory mode (0.1–3 Hz) with the largest participation of state `w_idx`.
fn machine_mode(
    a: &DMatrix<f64>,
    names: &[String],
    w_idx: usize,
    generator: u32,
) -> Result<ModeSummary, TuningError> {
    let modes = modal::modes(a, names, 3)?;
    modes
        .iter()
        .filter(|m| m.im > 0.0 && (0.1..=3.0).contains(&m.freq_hz))
        .filter_map(|m| m.participation_of(w_idx).map(|p| (p, m)))
        .max_by(|x, y| x.0.total_cmp(&y.0))
        .map(|(_, m)| ModeSummary::from(m))
        .ok_or(TuningError::NoMode(generator))
}

/// The oscillatory mode (0.1–3 Hz) nearest to `previous`: the same branch followed by continuity
/// as the gain grows (by participation alone it may jump to another mode where two meet).
fn nearest_mode(
    a: &DMatrix<f64>,
    names: &[String],
    previous: ModeSummary,
    generator: u32,
) -> Result<ModeSummary, TuningError> {
    let modes = modal::modes(a, names, 3)?;
    modes
        .iter()
        .filter(|m| m.im > 0.0 && (0.1..=3.0).contains(&m.freq_hz))
        .map(|m| {
            (
                math::abs(Complex::new(m.re - previous.re, m.im - previous.im)),
                m,
            )
        })
        .min_by(|x, y| x.0.total_cmp(&y.0))
        .map(|(_, m)| ModeSummary::from(m))
        .ok_or(TuningError::NoMode(generator))
}
