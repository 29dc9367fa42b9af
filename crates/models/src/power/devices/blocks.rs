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
    }
}
