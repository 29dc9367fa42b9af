//! Figures of merit of a disturbance response (issue 5's report): extremes, settling time to a
//! band, overshoot, and the damping ratio of the dominant oscillation (matrix pencil).

use serde::Serialize;

use super::identification::{ModelOrder, PencilOptions, matrix_pencil};

/// The figures of one signal after a disturbance at `t0`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ResponseMetrics {
    /// Value before the disturbance (at t0).
    pub initial: f64,
    /// Minimum after t0.
    pub min: f64,
    /// Maximum after t0.
    pub max: f64,
    /// Last value.
    pub last: f64,
    /// Largest |y − initial| after t0.
    pub peak_deviation: f64,
    /// Time after t0 after which y stays within `band` (relative to |last|, at least `abs_floor`)
    /// of its last value (s); `None` if it never settles within the record.
    pub settling_time: Option<f64>,
    /// Damping ratio of the oscillation (0.1–3 Hz) with the largest amplitude after `t_fit`, from
    /// the matrix pencil; `None` if no oscillation is found.
    pub damping: Option<f64>,
    /// Its frequency (Hz).
    pub frequency_hz: Option<f64>,
}

/// The figures of `y(t)` for a disturbance at `t0`, settling band `band` (e.g. 0.02 = ±2 %) of the
/// last value (at least `abs_floor` wide), the oscillation fitted on samples after `t_fit`.
pub fn response_metrics(
    t: &[f64],
    y: &[f64],
    t0: f64,
    band: f64,
    abs_floor: f64,
    t_fit: f64,
) -> ResponseMetrics {
    let k0 = t
        .partition_point(|&x| x < t0)
        .min(y.len().saturating_sub(1));
    let initial = y[k0.saturating_sub(1)];
    let after = &y[k0..];
    let min = after.iter().copied().fold(f64::INFINITY, f64::min);
    let max = after.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let last = *y.last().unwrap_or(&initial);
    let peak_deviation = after.iter().fold(0.0f64, |m, v| m.max((v - initial).abs()));
    let width = (band * last.abs()).max(abs_floor);
    let outside = (k0..y.len()).rev().find(|&k| (y[k] - last).abs() > width);
    let settling_time = match outside {
        None => Some(0.0),
        Some(k) if k + 1 < y.len() => Some(t[k + 1] - t0),
        Some(_) => None,
    };
    let (damping, frequency_hz) = dominant_oscillation(t, y, t_fit).unzip();
    ResponseMetrics {
        initial,
        min,
        max,
        last,
        peak_deviation,
        settling_time,
        damping,
        frequency_hz,
    }
}

/// (ζ, f in Hz) of the oscillation (0.1–3 Hz) with the largest amplitude in `y` after `t_fit`,
/// fitted on samples at ≥ 20 ms (decimated) with the mean removed.
pub fn dominant_oscillation(t: &[f64], y: &[f64], t_fit: f64) -> Option<(f64, f64)> {
    let k0 = t.partition_point(|&x| x < t_fit);
    if t.len() < k0 + 20 {
        return None;
    }
    let dt = (t[t.len() - 1] - t[k0]) / (t.len() - 1 - k0) as f64;
    let every = ((0.02 / dt).round() as usize).max(1);
    let ys: Vec<f64> = y[k0..].iter().step_by(every).copied().collect();
    if ys.len() < 20 {
        return None;
    }
    let mean = ys.iter().sum::<f64>() / ys.len() as f64;
    let centred: Vec<f64> = ys.iter().map(|v| v - mean).collect();
    let id = matrix_pencil(
        &centred,
        dt * every as f64,
        &PencilOptions {
            order: ModelOrder::Threshold(1e-3),
            pencil: None,
        },
    )
    .ok()?;
    id.oscillatory()
        .filter(|m| (0.1..=3.0).contains(&m.freq_hz))
        .max_by(|a, b| a.amplitude.total_cmp(&b.amplitude))
        .map(|m| (m.damping, m.freq_hz))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_damped_sine_after_a_step() {
        // y = 1 before t0 = 1 s, then 1 − 0.1·e^{−στ}·cos(ωτ), σ = 0.5, ω = 2π·0.8 (ζ = 0.0991).
        let dt = 0.005;
        let t: Vec<f64> = (0..4001).map(|k| k as f64 * dt).collect();
        let (s, w) = (0.5, 2.0 * std::f64::consts::PI * 0.8);
        let y: Vec<f64> = t
            .iter()
            .map(|&x| {
                if x < 1.0 {
                    1.0
                } else {
                    let tau = x - 1.0;
                    1.0 - 0.1 * (-s * tau).exp() * (w * tau).cos()
                }
            })
            .collect();
        let m = response_metrics(&t, &y, 1.0, 0.02, 0.0, 1.0);
        assert!((m.min - 0.9).abs() < 1e-9 && m.initial == 1.0);
        let zeta = s / (s * s + w * w).sqrt();
        assert!((m.damping.unwrap() - zeta).abs() < 1e-3, "{:?}", m.damping);
        assert!((m.frequency_hz.unwrap() - 0.8).abs() < 1e-3);
        // Settles within ±2 % of 1 once 0.1·e^{−στ} < 0.02: τ < ln(5)/σ = 3.22 s.
        let ts = m.settling_time.unwrap();
        assert!(ts > 2.5 && ts < 3.3, "{ts}");
    }
}
