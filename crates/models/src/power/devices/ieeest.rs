//! IEEEST power system stabiliser on Δω, the baseline PSS of G2 (docs/model.md §D2). IEEEST is the
//! IEEE Std 421.5 stabiliser with the general A1..A6 signal filter as carried by the usual stability
//! tools (the PSS/E model of that name; same fields in NREL's PowerSystems.jl `IEEEST`, which also
//! lists the VCU/VCL cut-off):
//!
//! ```text
//! Vs = clamp( F(s) · (1+sT1)/(1+sT2) · (1+sT3)/(1+sT4) · KS · sT5/(1+sT6) · Δω,  LSMIN, LSMAX )
//! F(s) = (1 + A5·s + A6·s²) / [(1 + A1·s + A2·s²)·(1 + A3·s + A4·s²)]
//! ```
//!
//! The terminal-voltage cut-off of the standard (VCU/VCL: Vs = 0 when Vt leaves [VCL, VCU]) is
//! **omitted**: the input is Δω only, and the output limit is a plain clamp (no state behind it).
//!
//! State-space realisation, in the order of the blocks (all states 0 at Δω = 0):
//! - filter N(s)/D(s), N = 1 + A5·s + A6·s², D = (1 + A1·s + A2·s²)(1 + A3·s + A4·s²) = Σ d_k s^k of
//!   degree n ≤ 4 (the highest nonzero d_k): controllable canonical form, n states z_0..z_{n−1},
//!   `dz_k/dt = z_{k+1}` (k < n−1), `dz_{n−1}/dt = (Δω − Σ_{k<n} d_k·z_k)/d_n`, output
//!   `y1 = Σ_{k<n} N_k·z_k + N_n·dz_{n−1}/dt` (so Z_0 = Δω/D(s), Y1 = N(s)·Z_0). n = 0 is the unity
//!   filter (A1..A6 all 0). N of higher degree than D is improper: an error naming A5 or A6;
//! - lead-lags `dx/dt = (v − x)/T2`, `y = x + (T1/T2)·(v − x)` (1 state each); T2 = 0 with T1 = 0 is
//!   unity (no state), T2 = 0 with T1 ≠ 0 is improper: an error naming T1 (likewise T3/T4);
//! - gain and washout `dw/dt = (v − w)/T6`, `y = KS·(T5/T6)·(v − w)` (1 state); T6 = 0 with T5 = 0 is
//!   a zero output (no state), T6 = 0 with T5 ≠ 0 is improper: an error naming T5.
//!
//! Units: Δω and Vs in pu, times in s, A1, A3, A5 in s, A2, A4, A6 in s².

use nalgebra::Complex;
use serde::{Deserialize, Serialize};

use super::{Device, Initialised};

/// Largest state count: a 4th-order filter, two lead-lags and the washout.
pub const MAX_STATES: usize = 7;

/// IEEEST parameters (field names as in the case file's `IeeestPss`).
///
/// The defaults are **placeholders**, not a tuning: no filter (A1..A6 = 0), the conventional PSS of
/// docs/model.md §D2 recast as IEEEST (KS = 20, T1 = T3 = 0.15 s, T2 = T4 = 0.05 s, washout
/// T5 = T6 = 10 s, so T5·s/(1+sT6) is the conventional sTw/(1+sTw)), limits ±0.1 pu. Each lead-lag
/// gives its maximum lead, 30°, at 1/sqrt(T1·T2) = 11.5 rad/s (1.8 Hz) and still about 26° at
/// 7.45 rad/s (the G2 mode of docs/model.md §D2), and adds lead across 0.5–1.5 Hz. The project
/// tunes G2's set by phase compensation at its mode later and documents those values.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct IeeestParams {
    /// Filter denominator coefficient A1 (s).
    pub a1: f64,
    /// Filter denominator coefficient A2 (s²).
    pub a2: f64,
    /// Filter denominator coefficient A3 (s).
    pub a3: f64,
    /// Filter denominator coefficient A4 (s²).
    pub a4: f64,
    /// Filter numerator coefficient A5 (s).
    pub a5: f64,
    /// Filter numerator coefficient A6 (s²).
    pub a6: f64,
    /// First lead T1 (s).
    pub t1: f64,
    /// First lag T2 (s).
    pub t2: f64,
    /// Second lead T3 (s).
    pub t3: f64,
    /// Second lag T4 (s).
    pub t4: f64,
    /// Washout numerator T5 (s).
    pub t5: f64,
    /// Washout denominator T6 (s).
    pub t6: f64,
    /// Gain KS (pu/pu).
    pub ks: f64,
    /// Lower output limit LSMIN (pu).
    pub ls_min: f64,
    /// Upper output limit LSMAX (pu).
    pub ls_max: f64,
}

impl Default for IeeestParams {
    /// Placeholder set (see the type's documentation): not tuned for any machine.
    fn default() -> Self {
        Self {
            a1: 0.0,
            a2: 0.0,
            a3: 0.0,
            a4: 0.0,
            a5: 0.0,
            a6: 0.0,
            t1: 0.15,
            t2: 0.05,
            t3: 0.15,
            t4: 0.05,
            t5: 10.0,
            t6: 10.0,
            ks: 20.0,
            ls_min: -0.1,
            ls_max: 0.1,
        }
    }
}

/// A rejected IEEEST parameter set; `field` names the parameter as spelt in [`IeeestParams`].
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("IEEEST parameter `{field}`: {reason}")]
pub struct IeeestError {
    /// The offending parameter.
    pub field: &'static str,
    /// Why it is rejected.
    pub reason: String,
}

fn bad(field: &'static str, reason: impl Into<String>) -> IeeestError {
    IeeestError {
        field,
        reason: reason.into(),
    }
}

impl IeeestParams {
    /// Check every parameter: finite, A1..A6 and T1..T6 ≥ 0, LSMIN < LSMAX, every block proper.
    pub fn validate(&self) -> Result<(), IeeestError> {
        let coeffs = [
            ("a1", self.a1),
            ("a2", self.a2),
            ("a3", self.a3),
            ("a4", self.a4),
            ("a5", self.a5),
            ("a6", self.a6),
            ("t1", self.t1),
            ("t2", self.t2),
            ("t3", self.t3),
            ("t4", self.t4),
            ("t5", self.t5),
            ("t6", self.t6),
        ];
        for (field, v) in coeffs {
            if !(v.is_finite() && v >= 0.0) {
                return Err(bad(field, format!("must be finite and ≥ 0, is {v}")));
            }
        }
        for (field, v) in [
            ("ks", self.ks),
            ("ls_min", self.ls_min),
            ("ls_max", self.ls_max),
        ] {
            if !v.is_finite() {
                return Err(bad(field, format!("must be finite, is {v}")));
            }
        }
        if self.ls_min >= self.ls_max {
            return Err(bad(
                "ls_min",
                format!("LSMIN = {} must be < LSMAX = {}", self.ls_min, self.ls_max),
            ));
        }
        let n = filter_order(self);
        if self.a6 != 0.0 && n < 2 {
            return Err(bad(
                "a6",
                format!(
                    "A6 = {} needs a filter denominator of degree ≥ 2 (it is {n}): improper",
                    self.a6
                ),
            ));
        }
        if self.a5 != 0.0 && n < 1 {
            return Err(bad(
                "a5",
                format!(
                    "A5 = {} with A1..A4 = 0 is an improper (pure-derivative) filter",
                    self.a5
                ),
            ));
        }
        for (lead, lag, nl, ng) in [
            (self.t1, self.t2, "t1", "T2"),
            (self.t3, self.t4, "t3", "T4"),
            (self.t5, self.t6, "t5", "T6"),
        ] {
            if lag == 0.0 && lead != 0.0 {
                return Err(bad(
                    nl,
                    format!(
                        "{} = {lead} with {ng} = 0 is improper (pure derivative)",
                        nl.to_uppercase()
                    ),
                ));
            }
        }
        Ok(())
    }
}

/// Denominator D(s) = (1 + A1·s + A2·s²)(1 + A3·s + A4·s²), coefficients d_0..d_4 (d_0 = 1).
pub fn filter_denominator(p: &IeeestParams) -> [f64; 5] {
    [
        1.0,
        p.a1 + p.a3,
        p.a2 + p.a4 + p.a1 * p.a3,
        p.a1 * p.a4 + p.a2 * p.a3,
        p.a2 * p.a4,
    ]
}

/// Numerator N(s) = 1 + A5·s + A6·s², coefficients N_0..N_2.
pub fn filter_numerator(p: &IeeestParams) -> [f64; 3] {
    [1.0, p.a5, p.a6]
}

/// Degree n of D(s): the number of filter states (0 for the unity filter).
pub fn filter_order(p: &IeeestParams) -> usize {
    let d = filter_denominator(p);
    (0..5).rev().find(|&k| d[k] != 0.0).unwrap_or(0)
}

/// Number of states: filter order + one per lead-lag with T2 (T4) > 0 + one for the washout if T6 > 0.
pub fn state_count(p: &IeeestParams) -> usize {
    filter_order(p) + usize::from(p.t2 > 0.0) + usize::from(p.t4 > 0.0) + usize::from(p.t6 > 0.0)
}

/// The steady state at Δω = 0: all zeros (`state_count(p)` of them).
pub fn initial_state(p: &IeeestParams) -> Vec<f64> {
    vec![0.0; state_count(p)]
}

/// A lead-lag (1+sTa)/(1+sTb) on state `x` with input `v`: (derivative, output). Needs `tb > 0`.
fn lead_lag(ta: f64, tb: f64, x: f64, v: f64) -> (f64, f64) {
    ((v - x) / tb, x + ta / tb * (v - x))
}

/// Writes the derivatives into `dx` and returns the unclamped output. `x` and `dx` must hold
/// `state_count(p)` values (panics otherwise); `p` must have passed [`IeeestParams::validate`].
pub fn derivatives_into(p: &IeeestParams, x: &[f64], dw: f64, dx: &mut [f64]) -> f64 {
    let m = state_count(p);
    assert!(
        x.len() == m && dx.len() == m,
        "IEEEST: {m} states expected, got x: {}, dx: {}",
        x.len(),
        dx.len()
    );
    // Filter, controllable canonical form.
    let n = filter_order(p);
    let mut v = if n == 0 {
        dw
    } else {
        let d = filter_denominator(p);
        let num = filter_numerator(p);
        let nk = |k: usize| if k < 3 { num[k] } else { 0.0 };
        dx[..n - 1].copy_from_slice(&x[1..n]); // dz_k/dt = z_{k+1}
        let top = (dw - (0..n).map(|k| d[k] * x[k]).sum::<f64>()) / d[n];
        dx[n - 1] = top;
        (0..n).map(|k| nk(k) * x[k]).sum::<f64>() + nk(n) * top
    };
    let mut i = n;
    for (ta, tb) in [(p.t1, p.t2), (p.t3, p.t4)] {
        if tb > 0.0 {
            let (d, y) = lead_lag(ta, tb, x[i], v);
            dx[i] = d;
            v = y;
            i += 1;
        }
    }
    // Gain and washout KS·sT5/(1+sT6) = KS·(T5/T6)·(1 − 1/(1+sT6)).
    if p.t6 > 0.0 {
        dx[i] = (v - x[i]) / p.t6;
        p.ks * p.t5 / p.t6 * (v - x[i])
    } else {
        0.0 // T5 = T6 = 0 (validated): a zero transfer function.
    }
}

/// Time derivatives of the states and the unclamped output for the speed deviation `dw` (pu).
pub fn derivatives(p: &IeeestParams, x: &[f64], dw: f64) -> (Vec<f64>, f64) {
    let mut dx = vec![0.0; x.len()];
    let y = derivatives_into(p, x, dw, &mut dx);
    (dx, y)
}

/// The stabiliser output Vs (pu), clamped to [LSMIN, LSMAX].
pub fn output(p: &IeeestParams, x: &[f64], dw: f64) -> f64 {
    derivatives(p, x, dw).1.clamp(p.ls_min, p.ls_max)
}

/// The transfer function Vs/Δω at complex frequency `s` (without the limits), evaluated directly
/// from the block formula: for phase-compensation tuning and checks.
pub fn transfer_function(p: &IeeestParams, s: Complex<f64>) -> Complex<f64> {
    let one = Complex::new(1.0, 0.0);
    let num = one + s * p.a5 + s * s * p.a6;
    let den = (one + s * p.a1 + s * s * p.a2) * (one + s * p.a3 + s * s * p.a4);
    let ll = |a: f64, b: f64| (one + s * a) / (one + s * b);
    num / den * ll(p.t1, p.t2) * ll(p.t3, p.t4) * p.ks * (s * p.t5) / (one + s * p.t6)
}

/// The IEEEST as a plant device ([`Device`]): validated parameters and its state count.
#[derive(Debug, Clone, PartialEq)]
pub struct Ieeest {
    /// Parameters (validated).
    pub p: IeeestParams,
    /// Number of states ([`state_count`]).
    pub n: usize,
}

impl Ieeest {
    /// The stabiliser output Vs (pu), clamped to [LSMIN, LSMAX], for the speed deviation `dw`.
    #[inline]
    pub fn output(&self, x: &[f64], dw: f64) -> f64 {
        let mut work = [0.0; MAX_STATES];
        derivatives_into(&self.p, x, dw, &mut work[..self.n]).clamp(self.p.ls_min, self.p.ls_max)
    }
}

impl Device for Ieeest {
    type Params = IeeestParams;
    /// Nothing: at the operating point Δω = 0 and every state is 0.
    type OperatingPoint = ();
    /// Speed deviation Δω (pu).
    type Inputs = f64;
    type Error = IeeestError;

    /// [`IeeestParams::validate`], then all states 0 ([`initial_state`]).
    fn initialise(p: IeeestParams, _at: &()) -> Result<Initialised<Self>, IeeestError> {
        p.validate()?;
        let x0 = initial_state(&p);
        Ok(Initialised {
            device: Self { n: x0.len(), p },
            x0,
        })
    }

    fn state_names(&self) -> Vec<String> {
        super::numbered_states("ieeest.x", self.n)
    }

    fn state_count(&self) -> usize {
        self.n
    }

    #[inline]
    fn derivatives(&self, x: &[f64], dw: &f64, dx: &mut [f64]) {
        derivatives_into(&self.p, x, *dw, dx);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numeric::math;

    #[test]
    fn defaults_have_three_states_and_rest_at_zero() {
        let p = IeeestParams::default();
        p.validate().unwrap();
        assert_eq!(state_count(&p), 3);
        let (dx, y) = derivatives(&p, &initial_state(&p), 0.0);
        assert_eq!(dx, vec![0.0; 3]);
        assert_eq!(y, 0.0);
    }

    #[test]
    fn full_filter_has_seven_states() {
        let p = IeeestParams {
            a1: 0.1,
            a2: 0.01,
            a3: 0.05,
            a4: 0.002,
            ..IeeestParams::default()
        };
        assert_eq!(state_count(&p), MAX_STATES);
    }

    #[test]
    fn device_validates_and_names_its_states() {
        let init = Ieeest::initialise(IeeestParams::default(), &()).expect("valid");
        assert_eq!(init.x0, vec![0.0; 3]);
        assert_eq!(
            init.device.state_names(),
            ["ieeest.x1", "ieeest.x2", "ieeest.x3"]
        );
        let bad = IeeestParams {
            ls_min: 0.2,
            ls_max: 0.1,
            ..IeeestParams::default()
        };
        assert!(Ieeest::initialise(bad, &()).is_err());
    }

    /// The realisation's frequency response C(sI − A)⁻¹B + D (A, B, C, D read off the linear
    /// `derivatives_into` with unit vectors) against the IEEE Std 421.5 IEEEST formula
    /// (1 + A5s + A6s²)/((1 + A1s + A2s²)(1 + A3s + A4s²)) · (1 + sT1)/(1 + sT2) ·
    /// (1 + sT3)/(1 + sT4) · KS·sT5/(1 + sT6), written out here, and against `transfer_function`.
    #[test]
    fn the_realisation_has_the_standards_transfer_function() {
        use nalgebra::{DMatrix, DVector};
        let full = IeeestParams {
            a1: 0.1,
            a2: 0.01,
            a3: 0.05,
            a4: 0.002,
            a5: 0.03,
            a6: 0.0004,
            t1: 0.2,
            t2: 0.04,
            t3: 0.3,
            t4: 0.06,
            t5: 2.0,
            t6: 1.5,
            ..IeeestParams::default()
        };
        let second = IeeestParams {
            a1: 0.1,
            a2: 0.01,
            a5: 0.02,
            t3: 0.0,
            t4: 0.0,
            ..full.clone()
        };
        let first = IeeestParams {
            a1: 0.1,
            a2: 0.0,
            a5: 0.0,
            a6: 0.0,
            ..full.clone()
        };
        for p in [IeeestParams::default(), full, second, first] {
            p.validate().unwrap();
            let n = state_count(&p);
            let mut a = DMatrix::<f64>::zeros(n, n);
            let mut c = vec![0.0; n];
            for j in 0..n {
                let mut e = vec![0.0; n];
                e[j] = 1.0;
                let (col, y) = derivatives(&p, &e, 0.0);
                a.set_column(j, &DVector::from_vec(col));
                c[j] = y;
            }
            let (b, d) = derivatives(&p, &vec![0.0; n], 1.0);
            for w in [0.1, 1.0, 6.0, 40.0] {
                let s = Complex::new(0.0, w);
                let m =
                    DMatrix::<Complex<f64>>::identity(n, n) * s - a.map(|x| Complex::new(x, 0.0));
                let bx = DVector::from_iterator(n, b.iter().map(|&x| Complex::new(x, 0.0)));
                let z = m.lu().solve(&bx).expect("s not an eigenvalue");
                let g = (0..n).map(|k| z[k] * c[k]).sum::<Complex<f64>>() + d;
                let one = Complex::new(1.0, 0.0);
                let want = (one + s * p.a5 + s * s * p.a6)
                    / ((one + s * p.a1 + s * s * p.a2) * (one + s * p.a3 + s * s * p.a4))
                    * ((one + s * p.t1) / (one + s * p.t2))
                    * ((one + s * p.t3) / (one + s * p.t4))
                    * (s * p.ks * p.t5 / (one + s * p.t6));
                assert!(
                    math::abs(g - want) < 1e-9 * math::abs(want).max(1.0),
                    "{p:?} ω {w}: {g} vs {want}"
                );
                let tf = transfer_function(&p, s);
                assert!(
                    math::abs(tf - want) < 1e-12 * math::abs(want).max(1.0),
                    "ω {w}: {tf} vs {want}"
                );
            }
        }
    }

    #[test]
    fn the_output_is_clamped_and_improper_filters_are_refused() {
        let p = IeeestParams::default();
        let n = state_count(&p);
        // A step of Δω: the output jumps by the high-frequency gain KS·T5/T6·(T1/T2)·(T3/T4).
        let hf = p.ks * p.t5 / p.t6 * (p.t1 / p.t2) * (p.t3 / p.t4);
        let (_, y) = derivatives(&p, &vec![0.0; n], 1e-4);
        assert!((y - hf * 1e-4).abs() < 1e-12, "{y}");
        assert_eq!(output(&p, &vec![0.0; n], 1.0), p.ls_max);
        assert_eq!(output(&p, &vec![0.0; n], -1.0), p.ls_min);
        let dev = Ieeest::initialise(p.clone(), &()).unwrap().device;
        assert_eq!(dev.output(&vec![0.0; n], 1.0), p.ls_max);
        assert!((dev.output(&vec![0.0; n], 1e-4) - hf * 1e-4).abs() < 1e-12);
        let field = |q: IeeestParams| match q.validate() {
            Err(IeeestError { field, .. }) => field,
            other => panic!("{other:?}"),
        };
        let d = IeeestParams::default;
        assert_eq!(field(IeeestParams { a1: -0.1, ..d() }), "a1");
        assert_eq!(
            field(IeeestParams {
                ks: f64::NAN,
                ..d()
            }),
            "ks"
        );
        assert_eq!(field(IeeestParams { ls_min: 0.1, ..d() }), "ls_min");
        assert_eq!(
            field(IeeestParams {
                a6: 0.1,
                a1: 0.1,
                ..d()
            }),
            "a6"
        );
        assert_eq!(field(IeeestParams { a5: 0.1, ..d() }), "a5");
        assert_eq!(field(IeeestParams { t2: 0.0, ..d() }), "t1");
        assert_eq!(field(IeeestParams { t4: 0.0, ..d() }), "t3");
        assert_eq!(field(IeeestParams { t6: 0.0, ..d() }), "t5");
        // Degree 2 is enough for A6, degree 1 for A5.
        IeeestParams {
            a6: 0.1,
            a2: 0.1,
            ..d()
        }
        .validate()
        .unwrap();
        IeeestParams {
            a5: 0.1,
            a3: 0.1,
            ..d()
        }
        .validate()
        .unwrap();
        // T5 = T6 = 0: a zero transfer function with no washout state.
        let z = IeeestParams {
            t5: 0.0,
            t6: 0.0,
            ..d()
        };
        assert_eq!(state_count(&z), 2);
        assert_eq!(derivatives(&z, &[0.3, 0.1], 1.0).1, 0.0);
    }
}
