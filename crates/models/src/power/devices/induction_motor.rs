//! Induction motor, third order (stator transients neglected), in the synchronous (network) frame,
//! motor convention (current into the motor), per unit on the motor's own MVA base.
//!
//! # Authoritative dq form (docs/model.md §D3)
//! With `Xs = Xls + Xm`, `X' = Xls + Xm·Xlr/(Xm + Xlr)`, `T'dom = (Xlr + Xm)/(ωs·Rr)` (s) and the
//! network frame read as `V = Vd + jVq`, `E' = E'd + jE'q`, `I = Id + jIq`:
//!
//! ```text
//! Vd − E'd = Rs·Id − X'·Iq,   Vq − E'q = Rs·Iq + X'·Id        i.e.  V − E' = (Rs + jX')·I
//! dE'd/dt =  ωs·s·E'q − (E'd + (Xs − X')·Iq)/T'dom
//! dE'q/dt = −ωs·s·E'd − (E'q − (Xs − X')·Id)/T'dom
//! 2Hm·ds/dt = Tm(s) − Te,   Te = E'd·Id + E'q·Iq,   Tm = T0·(a + b·(1 − s)²)
//! ```
//!
//! # Polar form (paper eqs 5–8, signs corrected: docs/model.md §P2), derived here
//! In complex form the emf equation is `dE'/dt = −j·ωs·s·E' − (E' − j·(Xs − X')·I)/T'dom`. Write
//! `E' = j·E'm·e^{jδm}` (E'm along the q axis of a frame at angle δm) and
//! `Idm + jIqm = I·e^{−jδm}`. Multiplying by `−j·e^{−jδm}` and separating real and imaginary parts:
//!
//! ```text
//! V·e^{−jδm} = (Rs + jX')·(Idm + jIqm) + jE'm                          (5)
//! 2Hm·ds/dt = Tm − E'm·Iqm                                              (6)
//! dE'm/dt = [−E'm + (X − X')·Idm] / T'dom                               (7, corrected)
//! dδm/dt  = −s·ωs + (X − X')·Iqm / (T'dom·E'm)                          (8, corrected)
//! ```
//!
//! since `Te = Re(E'·conj(I)) = Re(jE'm·(Idm − jIqm)) = E'm·Iqm`. The unit test
//! `polar_and_dq_forms_agree` checks the two forms against each other numerically.

use crate::numeric::math;
use nalgebra::Complex;
use serde::{Deserialize, Serialize};
use thiserror::Error;

use super::{Device, Initialised};
use crate::numeric::search::{Stop, bisect, golden_section_max};

type Complex64 = Complex<f64>;

/// Third-order induction-motor parameters, per unit on the motor base (docs/model.md §D3).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MotorParameters {
    /// Stator resistance Rs.
    pub rs: f64,
    /// Stator leakage reactance Xls.
    pub xls: f64,
    /// Magnetising reactance Xm.
    pub xm: f64,
    /// Rotor resistance Rr.
    pub rr: f64,
    /// Rotor leakage reactance Xlr.
    pub xlr: f64,
    /// Inertia constant Hm (s).
    pub hm: f64,
}
impl MotorParameters {
    /// Open-circuit reactance Xs = Xls + Xm.
    pub fn xs(&self) -> f64 {
        self.xls + self.xm
    }

    /// Transient reactance X' = Xls + Xm·Xlr/(Xm + Xlr).
    pub fn x_prime(&self) -> f64 {
        self.xls + self.xm * self.xlr / (self.xm + self.xlr)
    }

    /// Rotor open-circuit time constant T'dom = (Xlr + Xm)/(ωs·Rr) (s).
    pub fn t_dom(&self, frequency_hz: f64) -> f64 {
        (self.xlr + self.xm) / (2.0 * std::f64::consts::PI * frequency_hz * self.rr)
    }
}
/// Tm = T0·(a + b·(1 − s)²), T0 from the operating point (docs/model.md §D3).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LoadTorque {
    /// Constant part a.
    pub a: f64,
    /// Quadratic (speed squared) part b.
    pub b: f64,
}

/// The constants of the motor equations, on the motor base.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MotorConstants {
    /// Rs.
    pub rs: f64,
    /// X'.
    pub x_prime: f64,
    /// Xs = Xls + Xm (the paper's X).
    pub xs: f64,
    /// T'dom (s).
    pub t_dom: f64,
    /// Hm (s).
    pub hm: f64,
    /// ωs (rad/s).
    pub omega_s: f64,
}

impl MotorConstants {
    /// From a parameter set of the case and the system frequency.
    pub fn new(p: &MotorParameters, frequency_hz: f64) -> Self {
        Self {
            rs: p.rs,
            x_prime: p.x_prime(),
            xs: p.xs(),
            t_dom: p.t_dom(frequency_hz),
            hm: p.hm,
            omega_s: 2.0 * std::f64::consts::PI * frequency_hz,
        }
    }
}

/// Load torque `Tm = T0·(a + b·(1 − s)²)` (docs/model.md §D3).
pub fn load_torque(torque: &LoadTorque, t0: f64, slip: f64) -> f64 {
    t0 * (torque.a + torque.b * (1.0 - slip).powi(2))
}

/// dq state of a motor.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MotorState {
    /// E'd (pu).
    pub e_d: f64,
    /// E'q (pu).
    pub e_q: f64,
    /// Slip s (pu).
    pub slip: f64,
}

impl MotorState {
    /// E' = E'd + jE'q.
    pub fn emf(&self) -> Complex64 {
        Complex64::new(self.e_d, self.e_q)
    }
}

/// Polar state (E'm, δm, s) of the paper's eqs 5–8.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MotorPolarState {
    /// E'm = |E'| (pu).
    pub e_m: f64,
    /// δm (rad), with E' = j·E'm·e^{jδm}.
    pub delta_m: f64,
    /// Slip s (pu).
    pub slip: f64,
}

/// dq state to polar state.
pub fn to_polar(x: &MotorState) -> MotorPolarState {
    let e = x.emf();
    MotorPolarState {
        e_m: math::abs(e),
        delta_m: math::arg(e) - std::f64::consts::FRAC_PI_2,
        slip: x.slip,
    }
}

/// Polar state to dq state.
pub fn from_polar(x: &MotorPolarState) -> MotorState {
    let e = Complex64::new(0.0, x.e_m) * math::polar(1.0, x.delta_m);
    MotorState {
        e_d: e.re,
        e_q: e.im,
        slip: x.slip,
    }
}

/// Stator current into the motor, I = (V − E')/(Rs + jX') (pu, motor base).
pub fn stator_current(c: &MotorConstants, v: Complex64, e: Complex64) -> Complex64 {
    (v - e) / Complex64::new(c.rs, c.x_prime)
}

/// Electrical torque Te = E'd·Id + E'q·Iq = Re(E'·conj(I)).
pub fn electrical_torque(e: Complex64, i: Complex64) -> f64 {
    (e * i.conj()).re
}

/// dq derivatives `[dE'd/dt, dE'q/dt, ds/dt]` at terminal voltage `v` and load torque `tm`.
pub fn derivatives_dq(c: &MotorConstants, x: &MotorState, v: Complex64, tm: f64) -> [f64; 3] {
    let i = stator_current(c, v, x.emf());
    let dx = c.xs - c.x_prime;
    let d_ed = c.omega_s * x.slip * x.e_q - (x.e_d + dx * i.im) / c.t_dom;
    let d_eq = -c.omega_s * x.slip * x.e_d - (x.e_q - dx * i.re) / c.t_dom;
    let d_s = (tm - electrical_torque(x.emf(), i)) / (2.0 * c.hm);
    [d_ed, d_eq, d_s]
}

/// Polar derivatives `[dE'm/dt, dδm/dt, ds/dt]` (paper eqs 5–8 with the corrected signs).
pub fn derivatives_polar(
    c: &MotorConstants,
    x: &MotorPolarState,
    v: Complex64,
    tm: f64,
) -> [f64; 3] {
    let rotate = math::polar(1.0, -x.delta_m);
    // Eq 5 solved for the current in the E'm frame.
    let i_m = (v * rotate - Complex64::new(0.0, x.e_m)) / Complex64::new(c.rs, c.x_prime);
    let (idm, iqm) = (i_m.re, i_m.im);
    let dx = c.xs - c.x_prime;
    let d_em = (-x.e_m + dx * idm) / c.t_dom;
    let d_delta = -x.slip * c.omega_s + dx * iqm / (c.t_dom * x.e_m);
    let d_s = (tm - x.e_m * iqm) / (2.0 * c.hm);
    [d_em, d_delta, d_s]
}

/// Steady-state stator current at slip `s`: with dE'/dt = 0,
/// `E' = j(Xs − X')·I/(1 + j·ωs·s·T'dom)`, so `I = V/(Rs + jX' + j(Xs − X')/(1 + j·ωs·s·T'dom))`.
pub fn steady_state_current(c: &MotorConstants, v: Complex64, slip: f64) -> Complex64 {
    let rotor =
        Complex64::new(0.0, c.xs - c.x_prime) / Complex64::new(1.0, c.omega_s * slip * c.t_dom);
    v / (Complex64::new(c.rs, c.x_prime) + rotor)
}

/// Steady-state emf at slip `s` and terminal voltage `v`.
pub fn steady_state_emf(c: &MotorConstants, v: Complex64, slip: f64) -> Complex64 {
    let i = steady_state_current(c, v, slip);
    v - Complex64::new(c.rs, c.x_prime) * i
}

/// A motor at its operating point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MotorInit {
    /// dq state.
    pub state: MotorState,
    /// Stator current (pu, motor base).
    pub current: Complex64,
    /// Complex power drawn P + jQ (pu, motor base).
    pub power: Complex64,
    /// Electrical torque Te0 (pu).
    pub torque: f64,
    /// Slip of maximum electrical power at this voltage (the initialisation's stable branch is
    /// s < this): the pull-out slip for Rs = 0, slightly above it for Rs > 0 ([`pull_out`]).
    pub slip_max_torque: f64,
}

/// Errors of motor initialisation.
#[derive(Debug, Error, PartialEq)]
pub enum MotorError {
    /// The demanded power exceeds what the motor can take on its stable branch at this voltage.
    #[error(
        "motor cannot draw {p_pu:.3} pu at |V| = {v_pu:.3} pu (maximum {p_max_pu:.3} pu on the stable branch)"
    )]
    Overloaded {
        /// Demanded electrical power (pu, motor base).
        p_pu: f64,
        /// Terminal voltage (pu).
        v_pu: f64,
        /// Largest power on the stable branch (pu).
        p_max_pu: f64,
    },
    /// The load torque's shape `a + b(1 − s0)²` must be positive at the operating slip.
    #[error("motors.torque: a + b(1 − s0)² must be positive (is {shape})")]
    TorqueShape {
        /// The shape at the operating slip.
        shape: f64,
    },
}

/// Electrical power drawn at slip `s` in steady state (pu).
fn steady_power(c: &MotorConstants, v: Complex64, slip: f64) -> f64 {
    (v * steady_state_current(c, v, slip).conj()).re
}

/// Slip of maximum electrical power/torque on (0, 1], by golden-section search (the power is
/// unimodal in s on the motoring branch).
fn slip_of_maximum(c: &MotorConstants, v: Complex64) -> f64 {
    golden_section_max((1e-9, 1.0), 200, |s| steady_power(c, v, s))
}

/// The pull-out (breakdown) point of a motor at terminal voltage `v`: the slip of maximum
/// steady-state electrical torque and that torque (pu). A load torque above it cannot be carried
/// at `v`: with constant load torque the motor decelerates until it stalls.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PullOut {
    /// Slip of maximum torque (pu).
    pub slip: f64,
    /// The maximum torque (pu, motor base).
    pub torque: f64,
}

/// Steady-state electrical torque at slip `s` and terminal voltage `v` (pu).
pub fn steady_state_torque(c: &MotorConstants, v: Complex64, slip: f64) -> f64 {
    electrical_torque(
        steady_state_emf(c, v, slip),
        steady_state_current(c, v, slip),
    )
}

/// The pull-out point on (0, 1] by golden-section search (the torque is unimodal in s on the
/// motoring branch). With Rs = 0 it is the maximum of the electrical power too
/// ([`MotorInit::slip_max_torque`]); with Rs > 0 that one lies slightly further.
pub fn pull_out(c: &MotorConstants, v: Complex64) -> PullOut {
    let slip = golden_section_max((1e-9, 1.0), 200, |s| steady_state_torque(c, v, s));
    PullOut {
        slip,
        torque: steady_state_torque(c, v, slip),
    }
}

/// Find the stable-branch slip at which the motor draws `p_pu` (pu, motor base) at `v`, and the
/// state there (bisection: the power rises monotonically with s up to the maximum).
pub fn initialise(c: &MotorConstants, v: Complex64, p_pu: f64) -> Result<MotorInit, MotorError> {
    let s_max = slip_of_maximum(c, v);
    let p_max = steady_power(c, v, s_max);
    if !(p_pu > 0.0 && p_pu < p_max) {
        return Err(MotorError::Overloaded {
            p_pu,
            v_pu: math::abs(v),
            p_max_pu: p_max,
        });
    }
    // Below the slip the power falls short of p_pu (a NaN counts as above).
    let (hi, lo) = bisect(s_max, 0.0, Stop::Iterations(200), |s| {
        steady_power(c, v, s) < p_pu
    });
    let slip = 0.5 * (lo + hi);
    let current = steady_state_current(c, v, slip);
    let e = steady_state_emf(c, v, slip);
    Ok(MotorInit {
        state: MotorState {
            e_d: e.re,
            e_q: e.im,
            slip,
        },
        current,
        power: v * current.conj(),
        torque: electrical_torque(e, current),
        slip_max_torque: s_max,
    })
}

/// The aggregate motor as a plant device ([`Device`]): its constants, its load torque and the
/// operating point it starts from (all on the motor's own base).
#[derive(Debug, Clone, PartialEq)]
pub struct InductionMotor {
    /// Constants.
    pub c: MotorConstants,
    /// Load-torque characteristic.
    pub torque: LoadTorque,
    /// T0 of the load torque, `Te0/(a + b(1 − s0)²)` (pu).
    pub t0: f64,
    /// Power drawn at the operating point P0 + jQ0 (pu).
    pub power0: Complex64,
}

/// The motor's data: constants and load torque.
#[derive(Debug, Clone, PartialEq)]
pub struct InductionMotorParams {
    /// Constants.
    pub c: MotorConstants,
    /// Load-torque characteristic.
    pub torque: LoadTorque,
}

/// The operating point a motor starts from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MotorOperatingPoint {
    /// Terminal voltage phasor V (pu).
    pub v: Complex64,
    /// Electrical power it draws (pu, motor base: the loading factor).
    pub p_pu: f64,
}

impl Device for InductionMotor {
    type Params = InductionMotorParams;
    type OperatingPoint = MotorOperatingPoint;
    /// Terminal voltage phasor V (pu).
    type Inputs = Complex64;
    type Error = MotorError;

    /// [`initialise`], then `T0 = Te0/(a + b(1 − s0)²)`, which needs a positive shape.
    fn initialise(
        params: InductionMotorParams,
        at: &MotorOperatingPoint,
    ) -> Result<Initialised<Self>, MotorError> {
        let init = initialise(&params.c, at.v, at.p_pu)?;
        let tq = &params.torque;
        let shape = tq.a + tq.b * (1.0 - init.state.slip).powi(2);
        if shape <= 0.0 {
            return Err(MotorError::TorqueShape { shape });
        }
        let st = init.state;
        Ok(Initialised {
            device: Self {
                c: params.c,
                torque: params.torque,
                t0: init.torque / shape,
                power0: init.power,
            },
            x0: vec![st.e_d, st.e_q, st.slip],
        })
    }

    fn state_names(&self) -> Vec<String> {
        ["Edp", "Eqp", "slip"].map(String::from).to_vec()
    }

    fn state_count(&self) -> usize {
        3
    }

    /// [`derivatives_dq`] with the load torque at the slip; a stalled rotor (s ≥ 1) stays at
    /// standstill: the load cannot drive it backwards.
    #[inline]
    fn derivatives(&self, x: &[f64], v: &Complex64, dx: &mut [f64]) {
        let st = MotorState {
            e_d: x[0],
            e_q: x[1],
            slip: x[2],
        };
        let tm = load_torque(&self.torque, self.t0, st.slip);
        let mut d = derivatives_dq(&self.c, &st, *v, tm);
        if st.slip >= 1.0 && d[2] > 0.0 {
            d[2] = 0.0;
        }
        dx[..3].copy_from_slice(&d);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn set_a() -> MotorConstants {
        // docs/model.md §D3, set (a).
        MotorConstants::new(
            &MotorParameters {
                rs: 0.0229,
                xls: 0.1153,
                xm: 3.469,
                rr: 0.0102,
                xlr: 0.0877,
                hm: 1.0,
            },
            60.0,
        )
    }

    #[test]
    fn polar_and_dq_forms_agree() {
        let c = set_a();
        let states = [
            (
                MotorState {
                    e_d: 0.1,
                    e_q: 0.9,
                    slip: 0.02,
                },
                Complex64::new(1.0, 0.05),
            ),
            (
                MotorState {
                    e_d: -0.3,
                    e_q: 0.7,
                    slip: 0.2,
                },
                Complex64::new(0.6, -0.2),
            ),
            (
                MotorState {
                    e_d: 0.8,
                    e_q: -0.1,
                    slip: -0.01,
                },
                Complex64::new(0.2, 0.9),
            ),
        ];
        for (x, v) in states {
            let tm = 0.55;
            let [d_ed, d_eq, ds] = derivatives_dq(&c, &x, v, tm);
            let p = to_polar(&x);
            let [d_em, d_delta, ds_polar] = derivatives_polar(&c, &p, v, tm);
            // |E'| and arg E' rates from the dq rates.
            let e2 = x.e_d * x.e_d + x.e_q * x.e_q;
            let d_em_dq = (x.e_d * d_ed + x.e_q * d_eq) / e2.sqrt();
            let d_delta_dq = (x.e_d * d_eq - x.e_q * d_ed) / e2;
            assert!((d_em - d_em_dq).abs() < 1e-12, "{d_em} {d_em_dq}");
            assert!(
                (d_delta - d_delta_dq).abs() < 1e-10,
                "{d_delta} {d_delta_dq}"
            );
            assert!((ds - ds_polar).abs() < 1e-12);
            let back = from_polar(&p);
            assert!((back.e_d - x.e_d).abs() < 1e-15 && (back.e_q - x.e_q).abs() < 1e-15);
        }
    }

    #[test]
    fn printed_eq_7_is_not_at_rest_at_the_steady_state() {
        // docs/model.md §P2: eq 7 as printed, dE'm/dt = −[E'm + (X − X')·Idm]/T'dom, is not zero at the
        // motoring steady state of the dq form (Idm = E'm/(X − X') > 0 there).
        let c = set_a();
        let init = initialise(&c, Complex64::new(1.0, 0.0), 0.7).expect("initialises");
        let p = to_polar(&init.state);
        let i_m = init.current * math::polar(1.0, -p.delta_m);
        let printed = -(p.e_m + (c.xs - c.x_prime) * i_m.re) / c.t_dom;
        assert!(printed.abs() > 1e-3, "{printed}");
        assert!(init.torque > 0.0);
    }

    #[test]
    fn operating_point_is_an_equilibrium_of_both_forms() {
        let c = set_a();
        let v = math::polar(0.98, -0.3);
        let init = initialise(&c, v, 0.7).expect("initialises");
        assert!((init.power.re - 0.7).abs() < 1e-9);
        assert!(init.power.im > 0.0, "a motor absorbs reactive power");
        assert!(init.state.slip > 0.0 && init.state.slip < init.slip_max_torque);
        let dx = derivatives_dq(&c, &init.state, v, init.torque);
        assert!(dx.iter().all(|d| d.abs() < 1e-9), "{dx:?}");
        let dp = derivatives_polar(&c, &to_polar(&init.state), v, init.torque);
        assert!(dp.iter().all(|d| d.abs() < 1e-9), "{dp:?}");
        // Power balance: P = Te + Rs·|I|² (no rotor-copper term: Te is the air-gap power).
        let p = init.torque + c.rs * init.current.norm_sqr();
        assert!((p - init.power.re).abs() < 1e-12);
    }

    #[test]
    fn set_a_slip_at_loading_factor_0_7_is_small() {
        // A motor at 70 % load runs a few per cent below synchronous speed.
        let init = initialise(&set_a(), Complex64::new(1.0, 0.0), 0.7).expect("initialises");
        assert!(
            init.state.slip > 0.002 && init.state.slip < 0.05,
            "{}",
            init.state.slip
        );
    }

    #[test]
    fn pull_out_is_the_equivalent_circuit_breakdown_point() {
        // Rs = 0: Thevenin equivalent of the stator and magnetising branches jXth = jXls·Xm/(Xls +
        // Xm) behind Vth = V·Xm/(Xls + Xm); the rotor branch Rr/s + jXlr. Maximum torque at
        // s = Rr/(Xth + Xlr), Tmax = Vth²/(2·(Xth + Xlr)) (the air-gap power at synchronous speed).
        let p = MotorParameters {
            rs: 0.0,
            xls: 0.08,
            xm: 3.1,
            rr: 0.009,
            xlr: 0.07,
            hm: 0.4,
        };
        let c = MotorConstants::new(&p, 60.0);
        let v = math::polar(0.97, 0.2);
        let xth = p.xls * p.xm / (p.xls + p.xm);
        let vth = math::abs(v) * p.xm / (p.xls + p.xm);
        let po = pull_out(&c, v);
        let s_max = p.rr / (xth + p.xlr);
        // A maximum located by comparing values is known to about √ε relative (the torque is flat
        // there to second order): 1e-7; the torque itself to round-off.
        assert!(
            (po.slip - s_max).abs() < 1e-7 * s_max,
            "{} {s_max}",
            po.slip
        );
        let t_max = vth * vth / (2.0 * (xth + p.xlr));
        assert!((po.torque - t_max).abs() < 1e-12, "{} {t_max}", po.torque);
        // With Rs = 0 the power maximum of the initialisation is the same point.
        let init = initialise(&c, v, 0.7).expect("initialises");
        assert!((init.slip_max_torque - po.slip).abs() < 1e-7 * po.slip);
        // Set (a) (Rs > 0): the torque peaks at a slip a little below the power's, above the
        // operating slip.
        let a = set_a();
        let init = initialise(&a, v, 0.7).expect("initialises");
        let po = pull_out(&a, v);
        assert!(init.state.slip < po.slip && po.slip < init.slip_max_torque);
        assert!(po.torque > init.torque);
    }

    #[test]
    fn overload_is_an_error() {
        let c = set_a();
        let err = initialise(&c, Complex64::new(0.3, 0.0), 0.7).expect_err("stalls at 0.3 pu");
        assert!(matches!(err, MotorError::Overloaded { .. }));
        assert!(err.to_string().contains("cannot draw"));
    }

    #[test]
    fn low_voltage_decelerates_the_motor() {
        let c = set_a();
        let v = Complex64::new(1.0, 0.0);
        let init = initialise(&c, v, 0.7).expect("initialises");
        let dx = derivatives_dq(&c, &init.state, v * 0.5, init.torque);
        assert!(dx[2] > 0.0, "slip rises when the voltage dips");
    }

    #[test]
    fn load_torque_shapes() {
        let constant = LoadTorque { a: 1.0, b: 0.0 };
        let quadratic = LoadTorque { a: 0.0, b: 1.0 };
        assert_eq!(load_torque(&constant, 0.6, 0.3), 0.6);
        assert!((load_torque(&quadratic, 0.6, 0.5) - 0.15).abs() < 1e-15);
    }

    #[test]
    fn device_rests_at_its_operating_point_and_refuses_a_negative_torque_shape() {
        let v = math::polar(0.98, -0.2);
        let at = MotorOperatingPoint { v, p_pu: 0.6 };
        let params = |a: f64, b: f64| InductionMotorParams {
            c: set_a(),
            torque: LoadTorque { a, b },
        };
        let init = InductionMotor::initialise(params(0.5, 0.5), &at).expect("stable branch");
        let mut dx = [1.0; 3];
        init.device.derivatives(&init.x0, &v, &mut dx);
        assert!(dx.iter().all(|d| d.abs() < 1e-9), "{dx:?}");
        assert!((init.device.power0.re - 0.6).abs() < 1e-9);
        // One distinct, non-empty name per state.
        let names = init.device.state_names();
        assert_eq!(names.len(), init.device.state_count());
        assert_eq!(init.x0.len(), names.len());
        assert!(
            names.iter().all(|n| !n.is_empty()) && names[0] != names[1] && names[1] != names[2]
        );
        assert!(matches!(
            InductionMotor::initialise(params(-1.0, 0.0), &at),
            Err(MotorError::TorqueShape { .. })
        ));
    }
}
