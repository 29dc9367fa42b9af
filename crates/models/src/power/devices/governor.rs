//! TGOV1 speed governor (optional, off by default: docs/model.md §D1), per unit on the system
//! base:
//!
//! ```text
//! T1·dx1/dt = Pref − (ω − 1)/R − x1,   x1 held within [Vmin, Vmax] (non-windup)
//! T3·dx2/dt = x1 − x2
//! Pm = x2 + (T2/T3)·(x1 − x2) − Dt·(ω − 1)
//! ```
//!
//! with `Pref = Pm0` so that `x1 = x2 = Pm0` at the operating point.

use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};

use super::{Device, Initialised};

/// TGOV1: droop R, valve T1 with limits, reheat T2/T3, turbine damping Dt.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Tgov1 {
    /// Permanent droop R (pu).
    pub r: f64,
    /// Valve time constant T1 (s).
    pub t1: f64,
    /// Lead T2 (s).
    pub t2: f64,
    /// Lag T3 (s).
    pub t3: f64,
    /// Turbine damping Dt (pu).
    pub dt: f64,
    /// Valve upper limit (pu on system base).
    pub v_max: f64,
    /// Valve lower limit (pu on system base).
    pub v_min: f64,
}

/// Number of states.
pub const STATES: usize = 2;

/// Mechanical power and derivatives of `[x1, x2]`.
pub fn evaluate(g: &Tgov1, x: &[f64], p_ref: f64, omega: f64) -> (f64, [f64; STATES]) {
    let dw = omega - 1.0;
    let mut d1 = (p_ref - dw / g.r - x[0]) / g.t1;
    if (x[0] >= g.v_max && d1 > 0.0) || (x[0] <= g.v_min && d1 < 0.0) {
        d1 = 0.0;
    }
    let d2 = (x[0] - x[1]) / g.t3;
    let pm = x[1] + (g.t2 / g.t3) * (x[0] - x[1]) - g.dt * dw;
    (pm, [d1, d2])
}

/// The TGOV1 as a plant device ([`Device`]): its constants and the power reference `Pref = Pm0`.
#[derive(Debug, Clone, PartialEq)]
pub struct Tgov1Governor {
    /// Constants.
    pub p: Tgov1,
    /// Power reference Pref (pu).
    pub p_ref: f64,
}

/// Why a governor cannot hold its operating point.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GovernorError {
    /// Pm0 must lie within the valve limits.
    #[error("Pm0 = {pm0:.3} pu lies outside governor.v_min..v_max")]
    OutsideLimits {
        /// Mechanical power at the operating point (pu).
        pm0: f64,
    },
}

impl Tgov1Governor {
    /// Mechanical power Pm (pu) of the states `x` at speed `omega` (pu).
    #[inline]
    pub fn output(&self, x: &[f64], omega: f64) -> f64 {
        evaluate(&self.p, x, self.p_ref, omega).0
    }
}

impl Device for Tgov1Governor {
    type Params = Tgov1;
    /// Mechanical power Pm0 (pu).
    type OperatingPoint = f64;
    /// Speed ω (pu).
    type Inputs = f64;
    type Error = GovernorError;

    /// `x1 = x2 = Pref = Pm0`, which must lie within `[v_min, v_max]`.
    fn initialise(p: Tgov1, pm0: &f64) -> Result<Initialised<Self>, GovernorError> {
        let pm0 = *pm0;
        if !(pm0 >= p.v_min && pm0 <= p.v_max) {
            return Err(GovernorError::OutsideLimits { pm0 });
        }
        Ok(Initialised {
            device: Self { p, p_ref: pm0 },
            x0: vec![pm0, pm0],
        })
    }

    fn state_names(&self) -> Vec<String> {
        ["gov_1", "gov_2"].map(String::from).to_vec()
    }

    fn state_count(&self) -> usize {
        STATES
    }

    #[inline]
    fn derivatives(&self, x: &[f64], omega: &f64, dx: &mut [f64]) {
        dx[..STATES].copy_from_slice(&evaluate(&self.p, x, self.p_ref, *omega).1);
    }

    /// Off the valve limits `[−1/T1, 0]`, `[1/T3, −1/T3]`; on a limit the first row is 0 while
    /// the derivative points outwards.
    fn jacobian(&self, x: &[f64], omega: &f64) -> Option<DMatrix<f64>> {
        let held = evaluate(&self.p, x, self.p_ref, *omega).1[0] == 0.0
            && (x[0] >= self.p.v_max || x[0] <= self.p.v_min);
        let d11 = if held { 0.0 } else { -1.0 / self.p.t1 };
        let t3 = self.p.t3;
        Some(DMatrix::from_row_slice(
            2,
            2,
            &[d11, 0.0, 1.0 / t3, -1.0 / t3],
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn gov() -> Tgov1 {
        Tgov1 {
            r: 0.05,
            t1: 0.5,
            t2: 1.0,
            t3: 3.0,
            dt: 0.0,
            v_max: 7.5,
            v_min: 0.0,
        }
    }

    #[test]
    fn equilibrium_and_droop() {
        let (pm, dx) = evaluate(&gov(), &[5.0, 5.0], 5.0, 1.0);
        assert_eq!(pm, 5.0);
        assert_eq!(dx, [0.0, 0.0]);
        // Under-speed opens the valve: +1 % speed error / R = 0.2 pu more.
        let (_, dx) = evaluate(&gov(), &[5.0, 5.0], 5.0, 0.99);
        assert!((dx[0] - 0.2 / 0.5).abs() < 1e-12);
        // Non-windup at the upper limit.
        let (_, dx) = evaluate(&gov(), &[7.5, 7.0], 7.5, 0.99);
        assert_eq!(dx[0], 0.0);
    }

    #[test]
    fn device_starts_at_pm0_within_the_limits_and_its_jacobian_matches() {
        let init = Tgov1Governor::initialise(gov(), &5.0).expect("inside");
        assert_eq!(init.x0, vec![5.0, 5.0]);
        let mut dx = [1.0; 2];
        init.device.derivatives(&init.x0, &1.0, &mut dx);
        assert_eq!(dx, [0.0, 0.0]);
        let x = [5.2, 4.9];
        let j = init.device.jacobian(&x, &0.995).expect("analytic");
        let fd = crate::power::devices::finite_difference_jacobian(&init.device, &x, &0.995);
        assert!((j - fd).amax() < 1e-6);
        assert_eq!(
            Tgov1Governor::initialise(gov(), &8.0).err(),
            Some(GovernorError::OutsideLimits { pm0: 8.0 })
        );
    }

    /// On a valve limit with the derivative pointing outwards x1 is held: the first row of the
    /// Jacobian is 0 there (the derivative is 0 for x1 on both sides of the limit's inside),
    /// and −1/T1 where the derivative points back inside.
    #[test]
    fn the_jacobian_holds_x1_on_a_limit_pushed_outwards() {
        let g = gov();
        let init = Tgov1Governor::initialise(g.clone(), &5.0).unwrap();
        let d = &init.device;
        for (x, omega, held) in [
            // Pref = 5: (Pref − Δω/R − x1)/T1 with R = 0.05.
            ([g.v_max, 7.0], 0.85, true), // upper limit, 15 % under-speed pushes up
            ([g.v_min, 0.5], 1.3, true),  // lower limit, 30 % over-speed pushes down
            ([g.v_max, 7.0], 1.01, false), // upper limit, pushed back down
            ([g.v_min, 0.5], 0.99, false), // lower limit, pushed back up
            ([5.2, 4.9], 0.98, false),    // inside
        ] {
            let j = d.jacobian(&x, &omega).unwrap();
            let want = if held { 0.0 } else { -1.0 / g.t1 };
            assert_eq!(j[(0, 0)], want, "x {x:?} ω {omega}");
            assert_eq!((j[(1, 0)], j[(1, 1)]), (1.0 / g.t3, -1.0 / g.t3));
            let (_, dx) = evaluate(&g, &x, d.p_ref, omega);
            assert_eq!(dx[0] == 0.0, held, "x {x:?} ω {omega}: {dx:?}");
        }
        // Pm = x2 + (T2/T3)·(x1 − x2) − Dt·Δω, with a damping Dt.
        let gd = Tgov1 { dt: 0.5, ..g };
        let (pm, _) = evaluate(&gd, &[5.3, 5.0], 5.0, 1.02);
        assert!(
            (pm - (5.0 + (1.0 / 3.0) * 0.3 - 0.5 * 0.02)).abs() < 1e-12,
            "{pm}"
        );
    }
}
