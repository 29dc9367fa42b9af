//! The blocks of the PSS/E and IEEE Std 421.5 block diagrams, as small pure functions of a state
//! `x`, an input `u` and the block's constants. A time constant of 0 removes the block's dynamics,
//! as PSS/E does: the output follows the input and the state is held (its derivative is 0, and
//! the device initialises it to the output).

/// First-order lag `K/(1 + sT)`: dx/dt.
pub fn lag_dx(x: f64, u: f64, k: f64, t: f64) -> f64 {
    if t > 0.0 { (k * u - x) / t } else { 0.0 }
}

/// First-order lag `K/(1 + sT)`: its output.
pub fn lag_out(x: f64, u: f64, k: f64, t: f64) -> f64 {
    if t > 0.0 { x } else { k * u }
}

/// Lag with a non-windup limit on its state: dx/dt, zero where the state sits on a limit and the
/// input pushes it further (IEEE Std 421.5 Annex E).
pub fn lag_nonwindup_dx(x: f64, u: f64, k: f64, t: f64, lo: f64, hi: f64) -> f64 {
    let dx = lag_dx(x, u, k, t);
    if (x >= hi && dx > 0.0) || (x <= lo && dx < 0.0) {
        0.0
    } else {
        dx
    }
}

/// Lag with a non-windup limit: its output (with T = 0, the clamped input).
pub fn lag_nonwindup_out(x: f64, u: f64, k: f64, t: f64, lo: f64, hi: f64) -> f64 {
    lag_out(x, u, k, t).clamp(lo.min(hi), hi.max(lo))
}

/// Lead-lag `(1 + sT1)/(1 + sT2)`: dx/dt of the lag's state.
pub fn lead_lag_dx(x: f64, u: f64, t2: f64) -> f64 {
    if t2 > 0.0 { (u - x) / t2 } else { 0.0 }
}

/// Lead-lag `(1 + sT1)/(1 + sT2)`: its output `x + T1/T2·(u − x)`; `u` when T2 = 0.
pub fn lead_lag_out(x: f64, u: f64, t1: f64, t2: f64) -> f64 {
    if t2 > 0.0 { x + t1 / t2 * (u - x) } else { u }
}

/// Washout `sK/(1 + sT)` (K·u's rate, filtered): dx/dt of the lag's state.
pub fn washout_dx(x: f64, u: f64, t: f64) -> f64 {
    if t > 0.0 { (u - x) / t } else { 0.0 }
}

/// Washout `sK/(1 + sT)`: its output `K·(u − x)/T`; 0 when T = 0 (no path).
pub fn washout_out(x: f64, u: f64, k: f64, t: f64) -> f64 {
    if t > 0.0 { k * (u - x) / t } else { 0.0 }
}

/// Integrator with a non-windup limit: dx/dt = K·u, zero where it pushes past a limit.
pub fn integrator_nonwindup_dx(x: f64, u: f64, k: f64, lo: f64, hi: f64) -> f64 {
    let dx = k * u;
    if (x >= hi && dx > 0.0) || (x <= lo && dx < 0.0) {
        0.0
    } else {
        dx
    }
}

/// PI controller `KP + KI/s` with non-windup limits (IEEE Std 421.5 Annex E): its output
/// `clamp(x + KP·u, lo, hi)`, `x` the integrator's state.
pub fn pi_nonwindup_out(x: f64, u: f64, kp: f64, lo: f64, hi: f64) -> f64 {
    (x + kp * u).clamp(lo.min(hi), hi.max(lo))
}

/// PI controller with non-windup limits: dx/dt = KI·u, zero while the unlimited output
/// x + KP·u is at or beyond a limit and the input drives it further.
pub fn pi_nonwindup_dx(x: f64, u: f64, kp: f64, ki: f64, lo: f64, hi: f64) -> f64 {
    let v = x + kp * u;
    let dx = ki * u;
    if (v >= hi && dx > 0.0) || (v <= lo && dx < 0.0) {
        0.0
    } else {
        dx
    }
}

/// Lag with non-windup limits that move with a signal (PSS/E's VT·VRMAX of EXDC2 and EXST1): as
/// [`lag_nonwindup_dx`] inside the limits, and where a limit has moved past the state (VT fell)
/// the state returns to it at the block's own rate, `(limit − x)/T`, or faster if the input
/// drives it so: the output (clamped) never waits for a wound-up state.
pub fn lag_nonwindup_moving_dx(x: f64, u: f64, k: f64, t: f64, lo: f64, hi: f64) -> f64 {
    if t <= 0.0 {
        return 0.0;
    }
    let dx = lag_nonwindup_dx(x, u, k, t, lo, hi);
    if x > hi {
        dx.min((hi - x) / t)
    } else if x < lo {
        dx.max((lo - x) / t)
    } else {
        dx
    }
}

/// Exciter saturation in PSS/E's quadratic form, `SE(x)·x = B·(x − A)²` for x > A, 0 for x ≤ A
/// (the form of the PSS/E Model Library's DC and AC exciters; IEEE Std 421.5 leaves the curve
/// between its two points to the program).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct QuadraticSaturation {
    /// Threshold A (pu): no saturation at or below it.
    pub a: f64,
    /// Curvature B (1/pu).
    pub b: f64,
}

impl QuadraticSaturation {
    /// No saturation (A = B = 0).
    pub const NONE: Self = Self { a: 0.0, b: 0.0 };

    /// The curve through the two points (E1, SE(E1)) and (E2, SE(E2)), in either order.
    ///
    /// With Pi = SE(Ei)·Ei and both points above A, sqrt(P_hi/P_lo) = r = (E_hi − A)/(E_lo − A),
    /// so `A = (r·E_lo − E_hi)/(r − 1)` and `B = P_hi/(E_hi − A)²`; a zero SE at the lower
    /// (non-zero) voltage puts the threshold there, A = E_lo (the same formula's limit).
    ///
    /// No saturation: SE(E1) = SE(E2) = 0, or a point at zero voltage (E1 = 0 or E2 = 0: the
    /// `.dyr` convention for "not given", as in ANDES's `kundur_full.dyr`, E1 = SE1 = 0,
    /// E2 = SE2 = 1, which a literal fit would read as SE(x) = x). Errors (as text, the caller
    /// names the model): a negative SE or E, E1 = E2 ≠ 0 with some SE non-zero, a product SE·E
    /// that does not grow with E.
    pub fn from_points(e1: f64, se1: f64, e2: f64, se2: f64) -> Result<Self, String> {
        for (name, v) in [("E1", e1), ("SE1", se1), ("E2", e2), ("SE2", se2)] {
            if !v.is_finite() {
                return Err(format!("saturation point {name} = {v} is not finite"));
            }
            if v < 0.0 {
                return Err(format!("saturation point {name} = {v} must be ≥ 0"));
            }
        }
        if (se1 == 0.0 && se2 == 0.0) || e1 == 0.0 || e2 == 0.0 {
            return Ok(Self::NONE);
        }
        if e1 == e2 {
            return Err(format!(
                "saturation points E1 = E2 = {e1} with SE1 = {se1}, SE2 = {se2}: two distinct \
                 voltages are needed"
            ));
        }
        let ((elo, selo), (ehi, sehi)) = if e1 < e2 {
            ((e1, se1), (e2, se2))
        } else {
            ((e2, se2), (e1, se1))
        };
        let (plo, phi) = (selo * elo, sehi * ehi);
        if phi <= plo {
            return Err(format!(
                "SE·E must grow with E: SE·E = {phi} at E = {ehi} is not above {plo} at E = {elo}"
            ));
        }
        if plo == 0.0 {
            // SE = 0 at the lower point: the threshold is there.
            return Ok(Self {
                a: elo,
                b: phi / ((ehi - elo) * (ehi - elo)),
            });
        }
        let r = (phi / plo).sqrt();
        let a = (r * elo - ehi) / (r - 1.0);
        Ok(Self {
            a,
            b: phi / ((ehi - a) * (ehi - a)),
        })
    }

    /// SE(x)·x = B·(x − A)² for x > A, else 0.
    pub fn se_times(&self, x: f64) -> f64 {
        if x > self.a {
            self.b * (x - self.a) * (x - self.a)
        } else {
            0.0
        }
    }

    /// SE(x) itself (0 for x ≤ 0).
    pub fn se(&self, x: f64) -> f64 {
        if x > 0.0 { self.se_times(x) / x } else { 0.0 }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steady_states_have_zero_derivatives() {
        assert_eq!(lag_dx(2.0, 1.0, 2.0, 0.5), 0.0);
        assert_eq!(lead_lag_dx(1.5, 1.5, 0.3), 0.0);
        assert_eq!(lead_lag_out(1.5, 1.5, 2.0, 0.3), 1.5);
        assert_eq!(washout_out(0.7, 0.7, 10.0, 1.0), 0.0);
    }

    #[test]
    fn zero_time_constants_pass_the_input() {
        assert_eq!(lag_out(9.0, 0.5, 4.0, 0.0), 2.0);
        assert_eq!(lead_lag_out(9.0, 0.5, 1.0, 0.0), 0.5);
        assert_eq!(lag_nonwindup_out(9.0, 0.5, 4.0, 0.0, -1.0, 1.5), 1.5);
        assert_eq!(washout_out(9.0, 0.5, 4.0, 0.0), 0.0);
    }

    #[test]
    fn non_windup_limits_hold_the_state() {
        assert_eq!(lag_nonwindup_dx(1.0, 5.0, 1.0, 0.1, -1.0, 1.0), 0.0);
        assert!(lag_nonwindup_dx(1.0, -5.0, 1.0, 0.1, -1.0, 1.0) < 0.0);
        assert_eq!(integrator_nonwindup_dx(-2.0, -1.0, 3.0, -2.0, 2.0), 0.0);
        assert_eq!(pi_nonwindup_out(0.8, 1.0, 0.5, -1.0, 1.0), 1.0);
        assert_eq!(pi_nonwindup_dx(0.8, 1.0, 0.5, 2.0, -1.0, 1.0), 0.0);
        assert_eq!(pi_nonwindup_dx(0.8, -1.0, 0.5, 2.0, -1.0, 1.0), -2.0);
        assert_eq!(pi_nonwindup_dx(0.2, 0.1, 0.5, 2.0, -1.0, 1.0), 0.2);
    }

    #[test]
    fn moving_limits_pull_the_state_back() {
        // Inside: the plain non-windup lag.
        assert_eq!(
            lag_nonwindup_moving_dx(0.5, 1.0, 1.0, 0.1, -1.0, 1.0),
            lag_nonwindup_dx(0.5, 1.0, 1.0, 0.1, -1.0, 1.0)
        );
        // The upper limit fell to 0.4 below the state 0.5 while the input pushes up: back at 1/T.
        assert!((lag_nonwindup_moving_dx(0.5, 9.0, 1.0, 0.1, -1.0, 0.4) + 1.0).abs() < 1e-12);
        // Pushed down harder by the input than by the limit: the input's rate.
        assert!((lag_nonwindup_moving_dx(0.5, -9.0, 1.0, 0.1, -1.0, 0.4) + 95.0).abs() < 1e-12);
        assert!((lag_nonwindup_moving_dx(-0.5, -9.0, 1.0, 0.1, -0.4, 1.0) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn quadratic_saturation_passes_through_its_points() {
        // IEEE Std 421.5 DC1A sample data: SE(3.1) = 0.33, SE(2.3) = 0.1.
        let s = QuadraticSaturation::from_points(3.1, 0.33, 2.3, 0.1).unwrap();
        assert!((s.se(3.1) - 0.33).abs() < 1e-12);
        assert!((s.se(2.3) - 0.1).abs() < 1e-12);
        assert_eq!(s.se_times(s.a), 0.0);
        // A zero SE at the lower voltage: the threshold there.
        let t = QuadraticSaturation::from_points(2.0, 0.0, 4.0, 0.5).unwrap();
        assert_eq!((t.a, t.b), (2.0, 0.5));
        // A point at zero voltage (kundur_full.dyr's EXDC2: 0, 0, 1, 1): no saturation.
        assert_eq!(
            QuadraticSaturation::from_points(0.0, 0.0, 1.0, 1.0).unwrap(),
            QuadraticSaturation::NONE
        );
        assert_eq!(
            QuadraticSaturation::from_points(0.0, 0.0, 0.0, 0.0).unwrap(),
            QuadraticSaturation::NONE
        );
        assert!(QuadraticSaturation::from_points(1.0, 0.2, 1.0, 0.3).is_err());
        assert!(QuadraticSaturation::from_points(2.0, 0.5, 4.0, 0.2).is_err());
        assert!(QuadraticSaturation::from_points(2.0, -0.1, 4.0, 0.2).is_err());
    }
}
