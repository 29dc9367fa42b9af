//! Figures of merit of a disturbance response (issue 5's report): extremes, settling time to a
//! band, overshoot, and the damping ratio of the dominant oscillation (logarithmic decrement).

use crate::numeric::math;
use serde::Serialize;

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
    /// Damping ratio of the dominant oscillation (0.1–3 Hz) after `t_fit`, by the logarithmic
    /// decrement ([`dominant_oscillation`]); `None` if no oscillation is found.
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

/// (ζ, f in Hz) of the dominant oscillation (0.1–3 Hz) in `y` after `t_fit`, by the logarithmic
/// decrement: the turning points of the signal (a zig-zag filter ignores reversals smaller than
/// [`SWING_THRESHOLD`] of the signal's range after `t_fit`; each refined by a parabola through its
/// three samples), the swings between successive turning points, and a least-squares line through
/// ln(swing) against time: its slope is −σ, the mean spacing of the turning points half a damped
/// period (ω_d = π / spacing), ζ = σ / √(σ² + ω_d²). At least three swings are needed.
///
/// This is the damping of the oscillation one sees in the plot. A modal fit (matrix pencil) of a
/// large-swing, nonlinear response returns pairs of strongly damped, nearly cancelling modes of
/// large amplitude beside it, and which of them "dominates" is then a matter of definition.
pub fn dominant_oscillation(t: &[f64], y: &[f64], t_fit: f64) -> Option<(f64, f64)> {
    let k0 = t.partition_point(|&x| x < t_fit);
    let (ts, ys) = (&t[k0.min(t.len())..], &y[k0.min(y.len())..]);
    if ys.len() < 5 {
        return None;
    }
    let lo = ys.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = ys.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let threshold = SWING_THRESHOLD * (hi - lo);
    if !(threshold > 0.0 && threshold.is_finite()) {
        return None;
    }
    let turns = turning_points(ts, ys, threshold);
    if turns.len() < 4 {
        return None;
    }
    let swings: Vec<(f64, f64)> = turns
        .windows(2)
        .map(|w| (0.5 * (w[0].0 + w[1].0), (w[1].1 - w[0].1).abs()))
        .collect();
    let n = swings.len() as f64;
    let (mt, ml) = swings.iter().fold((0.0, 0.0), |(a, b), &(tm, sw)| {
        (a + tm / n, b + math::ln(sw) / n)
    });
    let (sxy, sxx) = swings.iter().fold((0.0, 0.0), |(a, b), &(tm, sw)| {
        (
            a + (tm - mt) * (math::ln(sw) - ml),
            b + (tm - mt) * (tm - mt),
        )
    });
    let sigma = -sxy / sxx;
    let spacing = (turns[turns.len() - 1].0 - turns[0].0) / (turns.len() - 1) as f64;
    let wd = std::f64::consts::PI / spacing;
    let f = wd / (2.0 * std::f64::consts::PI);
    if !(0.1..=3.0).contains(&f) || !sigma.is_finite() {
        return None;
    }
    Some((sigma / (sigma * sigma + wd * wd).sqrt(), f))
}

/// Reversals smaller than this fraction of the signal's range are not turning points.
pub const SWING_THRESHOLD: f64 = 0.05;

/// Turning points (time, value) of `y`: a maximum is confirmed once the signal has fallen
/// `threshold` below it, a minimum once it has risen `threshold` above it; the first and last
/// samples are not turning points.
fn turning_points(t: &[f64], y: &[f64], threshold: f64) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    // +1: looking for a maximum, −1: for a minimum, 0: direction not known yet.
    let mut dir = 0i8;
    let (mut ext, mut lo, mut hi) = (0usize, 0usize, 0usize);
    for k in 1..y.len() {
        match dir {
            0 => {
                if y[k] > y[hi] {
                    hi = k;
                }
                if y[k] < y[lo] {
                    lo = k;
                }
                if y[k] - y[lo] > threshold {
                    dir = 1;
                    ext = k;
                    push_turn(&mut out, t, y, lo);
                } else if y[hi] - y[k] > threshold {
                    dir = -1;
                    ext = k;
                    push_turn(&mut out, t, y, hi);
                }
            }
            1 => {
                if y[k] >= y[ext] {
                    ext = k;
                } else if y[ext] - y[k] > threshold {
                    push_turn(&mut out, t, y, ext);
                    dir = -1;
                    ext = k;
                }
            }
            _ => {
                if y[k] <= y[ext] {
                    ext = k;
                } else if y[k] - y[ext] > threshold {
                    push_turn(&mut out, t, y, ext);
                    dir = 1;
                    ext = k;
                }
            }
        }
    }
    out
}

/// Add the turning point at sample `k`, refined by the parabola through k − 1, k, k + 1 (samples
/// at the ends of the record are not turning points: the record starts or ends mid-swing).
fn push_turn(out: &mut Vec<(f64, f64)>, t: &[f64], y: &[f64], k: usize) {
    if k == 0 || k + 1 >= y.len() {
        return;
    }
    let (a, b, c) = (y[k - 1], y[k], y[k + 1]);
    let den = a - 2.0 * b + c;
    let h = 0.5 * (t[k + 1] - t[k - 1]);
    let (dt, v) = if den != 0.0 {
        let d = 0.5 * (a - c) / den;
        (d * h, b - 0.25 * (a - c) * d)
    } else {
        (0.0, b)
    };
    out.push((t[k] + dt, v));
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_damping_one_sees_beside_a_fast_mode_and_a_drift() {
        // 0.3·e^{−0.2t}cos(2π·0.9 t) (ζ 0.035) + 0.05·e^{−3t}cos(2π·2.4 t) (fast, small)
        // + 0.05·(1 − e^{−0.3t}) (a slow drift), 10 s at 10 ms.
        let dt = 0.01;
        let t: Vec<f64> = (0..1001).map(|k| k as f64 * dt).collect();
        let w = 2.0 * std::f64::consts::PI * 0.9;
        let y: Vec<f64> = t
            .iter()
            .map(|&x| {
                let fast = 2.0 * std::f64::consts::PI * 2.4;
                0.3 * math::exp(-0.2 * x) * math::cos(w * x)
                    + 0.05 * math::exp(-3.0 * x) * math::cos(fast * x)
                    + 0.05 * (1.0 - math::exp(-0.3 * x))
            })
            .collect();
        let (zeta, f) = dominant_oscillation(&t, &y, 0.0).unwrap();
        assert!((f - 0.9).abs() < 0.01, "{f}");
        let expected = 0.2 / (0.04 + w * w).sqrt();
        assert!((zeta - expected).abs() < 0.005, "{zeta} vs {expected}");
    }

    #[test]
    fn a_growing_oscillation_has_negative_damping_and_a_decay_has_none() {
        let dt = 0.02;
        let t: Vec<f64> = (0..501).map(|k| k as f64 * dt).collect();
        let w = 2.0 * std::f64::consts::PI * 1.1;
        let grow: Vec<f64> = t
            .iter()
            .map(|&x| math::exp(0.1 * x) * math::sin(w * x))
            .collect();
        let (zeta, f) = dominant_oscillation(&t, &grow, 0.0).unwrap();
        assert!((f - 1.1).abs() < 0.01, "{f}");
        assert!((zeta + 0.1 / (0.01 + w * w).sqrt()).abs() < 1e-3, "{zeta}");
        let decay: Vec<f64> = t.iter().map(|&x| math::exp(-0.5 * x)).collect();
        assert_eq!(dominant_oscillation(&t, &decay, 0.0), None);
        let flat = vec![1.0; t.len()];
        assert_eq!(dominant_oscillation(&t, &flat, 0.0), None);
    }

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
                    1.0 - 0.1 * math::exp(-s * tau) * math::cos(w * tau)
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

    /// A parabola's vertex between samples is found exactly (the three-point fit of a
    /// quadratic is the quadratic).
    #[test]
    fn turning_points_of_parabolas_are_their_vertices() {
        let t: Vec<f64> = (0..=10).map(|k| k as f64 * 0.1).collect();
        let y: Vec<f64> = t.iter().map(|&x| 1.0 - (x - 0.537).powi(2)).collect();
        // Rising from 0.71 to 1 (the start is not a turn: the record starts mid-swing), then
        // falling to 0.79: one maximum.
        let turns = turning_points(&t, &y, 0.05);
        assert_eq!(turns.len(), 1, "{turns:?}");
        assert!(
            (turns[0].0 - 0.537).abs() < 1e-12 && (turns[0].1 - 1.0).abs() < 1e-12,
            "{turns:?}"
        );
        // A minimum: y = 0.7 + (t − 0.46)², vertex (0.46, 0.7), offset by 2 s.
        let y: Vec<f64> = t.iter().map(|&x| 0.7 + (x - 0.46).powi(2)).collect();
        let t2: Vec<f64> = t.iter().map(|x| x + 2.0).collect();
        let turns = turning_points(&t2, &y, 0.05);
        assert_eq!(turns.len(), 1, "{turns:?}");
        assert!(
            (turns[0].0 - 2.46).abs() < 1e-12 && (turns[0].1 - 0.7).abs() < 1e-12,
            "{turns:?}"
        );
        // The first and last samples are never turning points.
        let mut out = Vec::new();
        push_turn(&mut out, &t, &y, 0);
        push_turn(&mut out, &t, &y, t.len() - 1);
        assert!(out.is_empty());
    }
}
