//! Modes from a measured response: the matrix-pencil method (Hua & Sarkar 1990, the
//! total-least-squares form of Sarkar & Pereira 1995) for a uniformly sampled scalar signal
//! `y_k = Σ_i b_i·z_iᵏ`, `z_i = exp(s_i·Δt)`, k = 0..N−1 (time counted from the first sample).
//!
//! 1. Hankel matrix `Y` ((N − L) × (L + 1), `Y[i][j] = y[i + j]`), pencil parameter L (default
//!    ⌊N/3⌋; N/3..N/2 is the range of least noise sensitivity);
//! 2. its SVD `Y = U·Σ·Vᵀ`; the model order M is the number of singular values above
//!    `threshold·σ₁` ([`ModelOrder::Threshold`]) or given ([`ModelOrder::Fixed`]);
//! 3. `V₁`, `V₂` = the first M right singular vectors without their last / first row; the z_i are
//!    the eigenvalues of `V₁⁺·V₂` (the shift invariance of the signal subspace); s_i = ln(z_i)/Δt;
//! 4. the complex amplitudes b_i by linear least squares on all N samples.
//!
//! A real signal gives real or complex-conjugate z; each pair is reported once (im > 0) with the
//! amplitude of its real sinusoid, `2|b|·e^{re·t}·cos(im·t + arg b)`. Frequencies are limited to
//! the Nyquist frequency 1/(2Δt): sample at least ~5 times faster than the fastest mode of
//! interest.

use crate::numeric::math;
use std::f64::consts::PI;

use nalgebra::{Complex, DMatrix, DVector};
use serde::Serialize;
use thiserror::Error;

/// How the model order is chosen.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ModelOrder {
    /// Exactly this many poles (a complex pair counts two).
    Fixed(usize),
    /// As many poles as singular values above this fraction of the largest.
    Threshold(f64),
}

/// Options of [`matrix_pencil`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PencilOptions {
    /// Model order.
    pub order: ModelOrder,
    /// Pencil parameter L (default ⌊N/3⌋).
    pub pencil: Option<usize>,
}

impl Default for PencilOptions {
    fn default() -> Self {
        Self {
            order: ModelOrder::Threshold(1e-3),
            pencil: None,
        }
    }
}

/// Errors of the identification.
#[derive(Debug, Error, PartialEq)]
pub enum IdentificationError {
    /// Too few samples for the pencil parameter and order.
    #[error("too few samples: {0}")]
    TooShort(String),
    /// The sampling interval is not positive and finite.
    #[error("sampling interval {0} is not positive and finite")]
    BadInterval(f64),
    /// A NaN or infinite sample.
    #[error("sample {0} is not finite")]
    NonFinite(usize),
    /// The options are inconsistent with the data.
    #[error("invalid options: {0}")]
    Options(String),
    /// The signal is identically zero.
    #[error("the signal is zero")]
    Zero,
    /// A decomposition failed.
    #[error("numerical failure: {0}")]
    Numerical(String),
}

/// One identified mode.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct IdentifiedMode {
    /// Real part of the continuous-time eigenvalue (1/s).
    pub re: f64,
    /// Imaginary part (rad/s), ≥ 0.
    pub im: f64,
    /// im/2π (Hz).
    pub freq_hz: f64,
    /// Damping ratio −re/|s| (1 for s = 0).
    pub damping: f64,
    /// Amplitude at the first sample (of the real sinusoid for a pair: 2|b|).
    pub amplitude: f64,
    /// Phase arg(b) (rad) at the first sample.
    pub phase: f64,
}

/// The result of [`matrix_pencil`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Identification {
    /// The modes, each complex pair once, largest amplitude first.
    pub modes: Vec<IdentifiedMode>,
    /// The model order used (poles, a pair counting two).
    pub order: usize,
    /// The pencil parameter used.
    pub pencil: usize,
    /// Singular values of the Hankel matrix, largest first.
    pub singular_values: Vec<f64>,
    /// RMS of the fit's residual over the samples.
    pub residual_rms: f64,
    /// RMS of the signal.
    pub signal_rms: f64,
}

impl Identification {
    /// The oscillatory modes (im > 0), largest amplitude first.
    pub fn oscillatory(&self) -> impl Iterator<Item = &IdentifiedMode> {
        self.modes.iter().filter(|m| m.im > 0.0)
    }

    /// The identified mode nearest (in the s-plane) to `re + j·im`.
    pub fn nearest(&self, re: f64, im: f64) -> Option<&IdentifiedMode> {
        self.modes.iter().min_by(|a, b| {
            let da = math::hypot(a.re - re, a.im - im.abs());
            let db = math::hypot(b.re - re, b.im - im.abs());
            da.total_cmp(&db)
        })
    }
}

/// Identify the modes of `y` sampled every `dt` seconds (see the module docs).
pub fn matrix_pencil(
    y: &[f64],
    dt: f64,
    options: &PencilOptions,
) -> Result<Identification, IdentificationError> {
    if !(dt.is_finite() && dt > 0.0) {
        return Err(IdentificationError::BadInterval(dt));
    }
    if let Some(k) = y.iter().position(|x| !x.is_finite()) {
        return Err(IdentificationError::NonFinite(k));
    }
    let n = y.len();
    if n < 4 {
        return Err(IdentificationError::TooShort(format!(
            "{n} samples (at least 4)"
        )));
    }
    let l = options.pencil.unwrap_or(n / 3);
    if l < 1 || l + 1 >= n {
        return Err(IdentificationError::Options(format!(
            "pencil parameter {l} for {n} samples (1 ≤ L ≤ N − 2)"
        )));
    }
    let signal_rms = (y.iter().map(|x| x * x).sum::<f64>() / n as f64).sqrt();
    if signal_rms == 0.0 {
        return Err(IdentificationError::Zero);
    }
    let rows = n - l;
    let hankel = DMatrix::from_fn(rows, l + 1, |i, j| y[i + j]);
    let svd = hankel.svd(false, true);
    let v_t = svd
        .v_t
        .as_ref()
        .ok_or_else(|| IdentificationError::Numerical("SVD without V".into()))?;
    // nalgebra does not sort the singular values: order them.
    let mut idx: Vec<usize> = (0..svd.singular_values.len()).collect();
    idx.sort_by(|&a, &b| svd.singular_values[b].total_cmp(&svd.singular_values[a]));
    let sv: Vec<f64> = idx.iter().map(|&k| svd.singular_values[k]).collect();
    let max_order = rows.min(l);
    let m = match options.order {
        ModelOrder::Fixed(m) => m,
        ModelOrder::Threshold(t) => {
            if !(t.is_finite() && t > 0.0 && t < 1.0) {
                return Err(IdentificationError::Options(format!(
                    "singular-value threshold {t} (0 < t < 1)"
                )));
            }
            sv.iter().filter(|&&s| s > t * sv[0]).count()
        }
    };
    if m == 0 || m > max_order {
        return Err(IdentificationError::Options(format!(
            "model order {m} (1..={max_order} for {n} samples and L = {l})"
        )));
    }
    // V' ((L+1)×M): the right singular vectors of the M largest singular values, as columns.
    let vp = DMatrix::from_fn(l + 1, m, |i, j| v_t[(idx[j], i)]);
    let v1 = vp.rows(0, l).into_owned();
    let v2 = vp.rows(1, l).into_owned();
    let phi = v1
        .svd(true, true)
        .solve(&v2, 1e-14)
        .map_err(|e| IdentificationError::Numerical(e.to_string()))?;
    let z = faer::Mat::<f64>::from_fn(m, m, |i, j| phi[(i, j)])
        .eigenvalues()
        .map_err(|e| IdentificationError::Numerical(format!("{e:?}")))?;
    let z: Vec<Complex<f64>> = z.into_iter().map(|c| Complex::new(c.re, c.im)).collect();
    // Amplitudes: least squares on the Vandermonde system.
    let mut vander = DMatrix::<Complex<f64>>::zeros(n, m);
    for (j, zj) in z.iter().enumerate() {
        let mut p = Complex::new(1.0, 0.0);
        for k in 0..n {
            vander[(k, j)] = p;
            p *= zj;
        }
    }
    let yc = DVector::from_iterator(n, y.iter().map(|&x| Complex::new(x, 0.0)));
    let b = vander
        .clone()
        .svd(true, true)
        .solve(&yc, 1e-14)
        .map_err(|e| IdentificationError::Numerical(e.to_string()))?;
    let fit = &vander * &b;
    let residual_rms = ((&fit - &yc).iter().map(|r| r.norm_sqr()).sum::<f64>() / n as f64).sqrt();
    let mut modes = Vec::new();
    for (zj, bj) in z.iter().zip(b.iter()) {
        if zj.im < 0.0 {
            continue;
        }
        let s = math::complex_ln(zj) / dt;
        let (re, im) = (s.re, s.im.abs());
        let mag = math::hypot(re, im);
        modes.push(IdentifiedMode {
            re,
            im,
            freq_hz: im / (2.0 * PI),
            damping: if mag == 0.0 { 1.0 } else { -re / mag },
            amplitude: if zj.im > 0.0 {
                2.0 * math::abs(bj)
            } else {
                math::abs(bj)
            },
            phase: math::arg(bj),
        });
    }
    modes.sort_by(|a, b| b.amplitude.total_cmp(&a.amplitude));
    Ok(Identification {
        modes,
        order: m,
        pencil: l,
        singular_values: sv,
        residual_rms,
        signal_rms,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// (amplitude, σ, ω, phase) sinusoids and (amplitude, σ) exponentials, sampled.
    fn signal(osc: &[(f64, f64, f64, f64)], exps: &[(f64, f64)], dt: f64, n: usize) -> Vec<f64> {
        (0..n)
            .map(|k| {
                let t = k as f64 * dt;
                osc.iter()
                    .map(|&(a, s, w, p)| a * math::exp(s * t) * math::cos(w * t + p))
                    .sum::<f64>()
                    + exps.iter().map(|&(a, s)| a * math::exp(s * t)).sum::<f64>()
            })
            .collect()
    }

    /// Deterministic, roughly Gaussian noise (sum of 12 uniforms, LCG).
    fn noise(n: usize, sigma: f64, seed: u64) -> Vec<f64> {
        let mut s = seed;
        let mut u = || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        (0..n)
            .map(|_| sigma * ((0..12).map(|_| u()).sum::<f64>() - 6.0))
            .collect()
    }

    fn zeta(s: f64, w: f64) -> f64 {
        -s / math::hypot(s, w)
    }

    const OSC: [(f64, f64, f64, f64); 3] = [
        (1.0, -0.197, 7.452, 0.3),
        (0.4, -1.36, 6.79, -1.0),
        (0.25, -0.70, 3.86, 2.0),
    ];

    #[test]
    fn noise_free_sum_of_damped_sinusoids() {
        let dt = 0.05;
        let y = signal(&OSC, &[(0.2, -0.1)], dt, 400);
        let id = matrix_pencil(&y, dt, &PencilOptions::default()).unwrap();
        assert_eq!(id.order, 7, "{:?}", id.singular_values);
        for &(a, s, w, p) in &OSC {
            let m = id.nearest(s, w).unwrap();
            assert!((m.im - w).abs() < 1e-8 * w, "{m:?}");
            assert!((m.re - s).abs() < 1e-8, "{m:?}");
            assert!((m.damping - zeta(s, w)).abs() < 1e-9, "{m:?}");
            assert!((m.amplitude - a).abs() < 1e-8, "{m:?}");
            let dp = (m.phase - p + PI).rem_euclid(2.0 * PI) - PI;
            assert!(dp.abs() < 1e-8, "{m:?}");
        }
        let real = id.nearest(-0.1, 0.0).unwrap();
        assert!(
            (real.re + 0.1).abs() < 1e-9 && real.im == 0.0 && (real.amplitude - 0.2).abs() < 1e-8
        );
        assert!(id.residual_rms < 1e-10 * id.signal_rms);
        // Largest amplitude first.
        assert!((id.modes[0].im - 7.452).abs() < 1e-6);
        assert_eq!(id.oscillatory().count(), 3);
    }

    #[test]
    fn with_small_noise() {
        let dt = 0.05;
        let n = 400;
        let clean = signal(&OSC, &[(0.2, -0.1)], dt, n);
        // 0.5 % of the largest amplitude.
        let y: Vec<f64> = clean
            .iter()
            .zip(noise(n, 5e-3, 11))
            .map(|(a, b)| a + b)
            .collect();
        // The noise fills the small singular values: a threshold above the noise floor, or the
        // right order, recover the modes.
        for opts in [
            PencilOptions {
                order: ModelOrder::Threshold(0.01),
                pencil: None,
            },
            PencilOptions {
                order: ModelOrder::Fixed(7),
                pencil: Some(n / 2),
            },
        ] {
            let id = matrix_pencil(&y, dt, &opts).unwrap();
            assert_eq!(id.order, 7, "{opts:?}: {:?}", &id.singular_values[..10]);
            for &(_, s, w, _) in &OSC {
                let m = id.nearest(s, w).unwrap();
                println!(
                    "{opts:?}: true {s} ± j{w}, identified {:.4} ± j{:.4}",
                    m.re, m.im
                );
                assert!((m.im - w).abs() < 0.01 * w, "{m:?}");
                assert!((m.damping - zeta(s, w)).abs() < 0.01, "{m:?}");
            }
            assert!(id.residual_rms < 2.0 * 5e-3, "{}", id.residual_rms);
        }
    }

    #[test]
    fn fixed_order_and_errors() {
        let dt = 0.1;
        let y = signal(&[(1.0, -0.5, 2.0, 0.0)], &[], dt, 100);
        let id = matrix_pencil(
            &y,
            dt,
            &PencilOptions {
                order: ModelOrder::Fixed(2),
                pencil: Some(40),
            },
        )
        .unwrap();
        assert_eq!((id.order, id.pencil, id.modes.len()), (2, 40, 1));
        assert!((id.modes[0].im - 2.0).abs() < 1e-9 && (id.modes[0].re + 0.5).abs() < 1e-9);
        let o = PencilOptions::default();
        assert_eq!(
            matrix_pencil(&y, 0.0, &o),
            Err(IdentificationError::BadInterval(0.0))
        );
        assert_eq!(
            matrix_pencil(&[1.0, f64::NAN, 0.0, 1.0], 0.1, &o),
            Err(IdentificationError::NonFinite(1))
        );
        assert!(matches!(
            matrix_pencil(&[1.0, 2.0], 0.1, &o),
            Err(IdentificationError::TooShort(_))
        ));
        assert_eq!(
            matrix_pencil(&[0.0; 20], 0.1, &o),
            Err(IdentificationError::Zero)
        );
        assert!(matches!(
            matrix_pencil(
                &y,
                dt,
                &PencilOptions {
                    order: ModelOrder::Fixed(50),
                    pencil: Some(40)
                }
            ),
            Err(IdentificationError::Options(_))
        ));
    }
}
