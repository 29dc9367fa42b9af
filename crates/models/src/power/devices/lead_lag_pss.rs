//! Conventional power system stabiliser on Δω (docs/model.md §P6, docs/model.md §D2):
//!
//! ```text
//! Vs = clamp( K · sTw/(1+sTw) · (1+sT1)/(1+sT2) · (1+sT3)/(1+sT4) · Δω ,  Vs_min, Vs_max )
//! ```
//!
//! Realised with three states, all zero at the operating point (Δω = 0):
//! - washout `xw`: `dxw/dt = (K·Δω − xw)/Tw`, output `y1 = K·Δω − xw`;
//! - first lead-lag `x1`: `dx1/dt = (y1 − x1)/T2`, output `y2 = x1 + (T1/T2)·(y1 − x1)`;
//! - second lead-lag `x2`: `dx2/dt = (y2 − x2)/T4`, output `y3 = x2 + (T3/T4)·(y2 − x2)`;
//!
//! and `Vs = clamp(y3)` (an output clamp: the blocks themselves are linear).
//!
//! [`LeadLagPss`] is the one set of PSS constants of the project: the case file's lead-lag PSS
//! (keys `k`, `tw`, …, `vs_max`), the design's PSS (written in design files with the paper's
//! symbols `Kstab`, `Tw`, …, `VsMax`, see `crate::control::pss::design_names`) and the
//! controller FMU's parameters.

use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};

use super::{Device, Initialised};

/// PSS constants, in the paper's symbols. Defaults are the paper's §6 values (Tw = 5 s,
/// Kstab = 0.43, T1 = 0.25 s, T2 = 0.02 s, T3 = 0.252 s — printed "0:0:252", read as 0.252 —
/// T4 = 0.039 s) and the project's output limits ±0.1 pu (not given by the paper;
/// docs/model.md §D7). In a case file the keys are lower case (`k`, `tw`, `t1`, …, `vs_min`,
/// `vs_max`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(non_snake_case)]
pub struct LeadLagPss {
    /// Gain K (Kstab, pu/pu).
    #[serde(rename = "k")]
    pub Kstab: f64,
    /// Washout time constant (s).
    #[serde(rename = "tw")]
    pub Tw: f64,
    /// First lead (s).
    #[serde(rename = "t1")]
    pub T1: f64,
    /// First lag (s).
    #[serde(rename = "t2")]
    pub T2: f64,
    /// Second lead (s).
    #[serde(rename = "t3")]
    pub T3: f64,
    /// Second lag (s).
    #[serde(rename = "t4")]
    pub T4: f64,
    /// Lower output limit (pu).
    #[serde(rename = "vs_min")]
    pub VsMin: f64,
    /// Upper output limit (pu).
    #[serde(rename = "vs_max")]
    pub VsMax: f64,
}

impl Default for LeadLagPss {
    fn default() -> Self {
        Self {
            Kstab: 0.43,
            Tw: 5.0,
            T1: 0.25,
            T2: 0.02,
            T3: 0.252,
            T4: 0.039,
            VsMin: -0.1,
            VsMax: 0.1,
        }
    }
}

/// Why PSS constants are unusable.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum PssError {
    /// A time constant out of range.
    #[error("PSS constant {name} = {value} is invalid: {why}")]
    Invalid {
        /// Constant.
        name: &'static str,
        /// Value.
        value: f64,
        /// Reason.
        why: &'static str,
    },
}

impl LeadLagPss {
    /// Check ranges: Tw, T2, T4 > 0 (otherwise the transfer function is improper), T1, T3 ≥ 0,
    /// finite gain, VsMin < VsMax.
    pub fn validate(&self) -> Result<(), PssError> {
        let bad = |name, value, why| Err(PssError::Invalid { name, value, why });
        for (name, v) in [
            ("Kstab", self.Kstab),
            ("Tw", self.Tw),
            ("T1", self.T1),
            ("T2", self.T2),
            ("T3", self.T3),
            ("T4", self.T4),
            ("VsMin", self.VsMin),
            ("VsMax", self.VsMax),
        ] {
            if !v.is_finite() {
                return bad(name, v, "must be finite");
            }
        }
        for (name, v) in [("Tw", self.Tw), ("T2", self.T2), ("T4", self.T4)] {
            if v <= 0.0 {
                return bad(name, v, "must be > 0 s");
            }
        }
        for (name, v) in [("T1", self.T1), ("T3", self.T3)] {
            if v < 0.0 {
                return bad(name, v, "must be ≥ 0 s");
            }
        }
        if self.VsMin >= self.VsMax {
            return bad("VsMin", self.VsMin, "must be below VsMax");
        }
        Ok(())
    }
}

/// Number of states.
pub const STATES: usize = 3;

/// Output Vs and derivatives of the three states `[xw, x1, x2]` for the speed deviation `d_omega`.
pub fn evaluate(p: &LeadLagPss, x: &[f64], d_omega: f64) -> (f64, [f64; STATES]) {
    let u = p.Kstab * d_omega;
    let y1 = u - x[0];
    let y2 = x[1] + (p.T1 / p.T2) * (y1 - x[1]);
    let y3 = x[2] + (p.T3 / p.T4) * (y2 - x[2]);
    let vs = y3.clamp(p.VsMin, p.VsMax);
    (vs, [y1 / p.Tw, (y1 - x[1]) / p.T2, (y2 - x[2]) / p.T4])
}

impl LeadLagPss {
    /// Output Vs (pu) of the states `x` for the speed deviation `d_omega` ([`evaluate`]).
    #[inline]
    pub fn output(&self, x: &[f64], d_omega: f64) -> f64 {
        evaluate(self, x, d_omega).0
    }
}

impl Device for LeadLagPss {
    type Params = LeadLagPss;
    /// Nothing: at the operating point Δω = 0 and every state is 0.
    type OperatingPoint = ();
    /// Speed deviation Δω (pu).
    type Inputs = f64;
    type Error = std::convert::Infallible;

    fn initialise(params: LeadLagPss, _at: &()) -> Result<Initialised<Self>, Self::Error> {
        Ok(Initialised {
            device: params,
            x0: vec![0.0; STATES],
        })
    }

    fn state_names(&self) -> Vec<String> {
        ["pss_w", "pss_1", "pss_2"].map(String::from).to_vec()
    }

    fn state_count(&self) -> usize {
        STATES
    }

    #[inline]
    fn derivatives(&self, x: &[f64], d_omega: &f64, dx: &mut [f64]) {
        dx[..STATES].copy_from_slice(&evaluate(self, x, *d_omega).1);
    }

    /// Linear blocks: with `a = T1/T2`, the rows of `[xw, x1, x2]` are `[−1/Tw, 0, 0]`,
    /// `[−1/T2, −1/T2, 0]` and `[−a/T4, (1 − a)/T4, −1/T4]`.
    fn jacobian(&self, _x: &[f64], _d_omega: &f64) -> Option<DMatrix<f64>> {
        let a = self.T1 / self.T2;
        #[rustfmt::skip]
        let j = DMatrix::from_row_slice(3, 3, &[
            -1.0 / self.Tw, 0.0, 0.0,
            -1.0 / self.T2, -1.0 / self.T2, 0.0,
            -a / self.T4, (1.0 - a) / self.T4, -1.0 / self.T4,
        ]);
        Some(j)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numeric::math;

    fn pss() -> LeadLagPss {
        LeadLagPss {
            Kstab: 20.0,
            Tw: 10.0,
            T1: 0.15,
            T2: 0.05,
            T3: 0.15,
            T4: 0.05,
            VsMin: -0.1,
            VsMax: 0.1,
        }
    }

    #[test]
    fn rest_at_zero_and_lead_on_a_step() {
        let (vs, dx) = evaluate(&pss(), &[0.0; 3], 0.0);
        assert_eq!(vs, 0.0);
        assert_eq!(dx, [0.0; 3]);
        // A speed step of 1e-4: the instantaneous gain is K·(T1/T2)·(T3/T4) = 180.
        let (vs, _) = evaluate(&pss(), &[0.0; 3], 1e-4);
        assert!((vs - 0.018).abs() < 1e-12);
        // Clamped.
        assert_eq!(evaluate(&pss(), &[0.0; 3], 1.0).0, 0.1);
    }

    #[test]
    fn washout_settles_back_to_zero() {
        // Integrate a constant Δω with explicit Euler: the washout removes the steady value.
        let p = pss();
        let mut x = [0.0; 3];
        let h = 1e-3;
        for _ in 0..200_000 {
            let (_, dx) = evaluate(&p, &x, 1e-4);
            for k in 0..3 {
                x[k] += h * dx[k];
            }
        }
        assert!(evaluate(&p, &x, 1e-4).0.abs() < 1e-9);
    }

    #[test]
    fn device_jacobian_matches_finite_differences() {
        let Ok(init) = LeadLagPss::initialise(pss(), &());
        assert_eq!(init.x0, vec![0.0; 3]);
        let x = [0.01, -0.02, 0.005];
        let j = init.device.jacobian(&x, &1e-3).expect("analytic");
        let fd = crate::power::devices::finite_difference_jacobian(&init.device, &x, &1e-3);
        assert!((&j - &fd).amax() < 1e-6, "{j} {fd}");
    }

    /// The realisation's frequency response C(sI − A)⁻¹B + D (read off `evaluate` with small
    /// unit inputs, inside the output limits) against the conventional PSS
    /// Kstab · sTw/(1 + sTw) · (1 + sT1)/(1 + sT2) · (1 + sT3)/(1 + sT4), distinct constants.
    #[test]
    fn the_realisation_has_the_lead_lag_transfer_function() {
        use nalgebra::{Complex, DVector};
        let p = LeadLagPss {
            Kstab: 12.0,
            Tw: 3.0,
            T1: 0.4,
            T2: 0.07,
            T3: 0.25,
            T4: 0.03,
            VsMin: -0.1,
            VsMax: 0.2,
        };
        p.validate().unwrap();
        let e = 1e-6;
        let mut a = DMatrix::<f64>::zeros(3, 3);
        let mut c = [0.0; 3];
        for j in 0..3 {
            let mut x = [0.0; 3];
            x[j] = e;
            let (vs, dx) = evaluate(&p, &x, 0.0);
            a.set_column(j, &DVector::from_row_slice(&dx).scale(1.0 / e));
            c[j] = vs / e;
        }
        let (vs, b) = evaluate(&p, &[0.0; 3], e);
        let (b, d) = (b.map(|v| v / e), vs / e);
        let cx = |v: f64| Complex::new(v, 0.0);
        for w in [0.05, 0.5, 3.0, 30.0] {
            let s = Complex::new(0.0, w);
            let m = DMatrix::<Complex<f64>>::identity(3, 3) * s - a.map(cx);
            let z = m
                .lu()
                .solve(&DVector::from_iterator(3, b.iter().map(|&v| cx(v))))
                .unwrap();
            let g = (0..3).map(|k| z[k] * c[k]).sum::<Complex<f64>>() + d;
            let one = cx(1.0);
            let want = s * (p.Kstab * p.Tw) / (one + s * p.Tw) * (one + s * p.T1)
                / (one + s * p.T2)
                * (one + s * p.T3)
                / (one + s * p.T4);
            assert!(
                math::abs(g - want) < 1e-6 * math::abs(want),
                "ω {w}: {g} vs {want}"
            );
        }
        // The analytic Jacobian is the A read off here.
        let j = p.jacobian(&[0.0; 3], &0.0).unwrap();
        assert!((&j - &a).amax() < 1e-9, "{j} {a}");
        assert_eq!(evaluate(&p, &[0.0; 3], -1.0).0, p.VsMin);
    }

    #[test]
    fn bad_constants_are_named() {
        let name = |q: LeadLagPss| match q.validate() {
            Err(PssError::Invalid { name, .. }) => name,
            Ok(()) => panic!("accepted"),
        };
        assert_eq!(
            name(LeadLagPss {
                Kstab: f64::NAN,
                ..pss()
            }),
            "Kstab"
        );
        assert_eq!(name(LeadLagPss { Tw: 0.0, ..pss() }), "Tw");
        assert_eq!(name(LeadLagPss { T4: -1.0, ..pss() }), "T4");
        assert_eq!(name(LeadLagPss { T3: -0.1, ..pss() }), "T3");
        assert_eq!(
            name(LeadLagPss {
                VsMin: 0.1,
                ..pss()
            }),
            "VsMin"
        );
        // T1 = T3 = 0 (pure lags) is allowed.
        LeadLagPss {
            T1: 0.0,
            T3: 0.0,
            ..pss()
        }
        .validate()
        .unwrap();
        let Ok(init) = LeadLagPss::initialise(pss(), &());
        assert_eq!(init.device.state_names().len(), init.device.state_count());
    }
}
