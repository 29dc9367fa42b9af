//! Static part of a composite load (docs/model.md §D4), and the compensating shunt.
//!
//! Of a listed load P0 + jQ0 at the listed voltage V0, the static components are
//!
//! ```text
//! constant impedance:  S = kz·(P0 + jQ0)·(V/V0)²
//! constant power:      S = kp·(P0 + jQ0)                for V ≥ Vth
//!                      S = kp·(P0 + jQ0)·(V/Vth)²       for V < Vth (switch to impedance, continuous)
//! exciting current:    P = ke·P0·(V/V0)^np,  Q = ke·Q0·(V/V0)^nq
//! ```
//!
//! with the shares kz, kp, ke of the case (`loads`), Vth = `constant_power_to_z_below_pu` and the
//! exponents of `exciting_current_model`. The motor share is a dynamic device
//! ([`super::induction_motor`]); a shunt susceptance makes up the difference between the motor's
//! share of Q0 and the Q the motor draws at V0, so the bus demand stays P0 + jQ0 at V0.

use crate::numeric::math;
use nalgebra::Complex;
use serde::{Deserialize, Serialize};

type Complex64 = Complex<f64>;

/// Shares of each listed load P0 + jQ0 (docs/model.md §D4). They add up to 1.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LoadComposition {
    /// Constant-impedance share of P0 and Q0.
    pub constant_impedance: f64,
    /// Constant-power share of P0 and Q0.
    pub constant_power: f64,
    /// Below this voltage (pu) constant power becomes constant impedance.
    pub constant_power_to_z_below_pu: f64,
    /// Transformer exciting-current share of P0 and Q0.
    pub exciting_current: f64,
    /// Exciting-current load model.
    pub exciting_current_model: ExponentialLoad,
    /// Induction-motor share of P0 (the motor draws its own Q; a shunt makes up the difference).
    pub motor: f64,
    /// Other motor shares at some buses (the robustness study's motor-share points): the
    /// difference to `motor` is taken from (or given to) the constant-impedance share there. Not
    /// written when empty.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub motor_at: Vec<BusMotorShare>,
}
impl LoadComposition {
    /// The composition at `bus` (its own motor share, the constant-impedance share adjusted).
    pub fn at(&self, bus: u32) -> LoadComposition {
        let mut c = self.clone();
        if let Some(m) = self.motor_at.iter().find(|m| m.bus == bus) {
            c.constant_impedance += self.motor - m.motor;
            c.motor = m.motor;
        }
        c.motor_at.clear();
        c
    }

    /// Sum of the shares (1 for a valid case).
    pub fn total_share(&self) -> f64 {
        self.constant_impedance + self.constant_power + self.exciting_current + self.motor
    }
}
/// P = P0·(V/V0)^p_exponent, Q = Q0·(V/V0)^q_exponent.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExponentialLoad {
    /// Voltage exponent of P.
    pub p_exponent: f64,
    /// Voltage exponent of Q.
    pub q_exponent: f64,
}
/// A bus's own motor share ([`LoadComposition::motor_at`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BusMotorShare {
    /// The bus.
    pub bus: u32,
    /// Its induction-motor share of P0.
    pub motor: f64,
}

/// The static components of one bus's load (pu, system base).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StaticLoad {
    /// Constant-impedance power at V0.
    pub s_z: Complex64,
    /// Constant-power power.
    pub s_p: Complex64,
    /// Exciting-current power at V0.
    pub s_e: Complex64,
    /// Listed voltage V0 (pu) (the power-flow voltage).
    pub v0: f64,
    /// Below this voltage constant power behaves as an impedance (pu).
    pub v_threshold: f64,
    /// Exciting-current exponent of P.
    pub np: f64,
    /// Exciting-current exponent of Q.
    pub nq: f64,
}

impl StaticLoad {
    /// Split a listed load `s0 = P0 + jQ0` (pu) at `v0` by the case's composition.
    pub fn new(s0: Complex64, v0: f64, c: &LoadComposition) -> Self {
        Self {
            s_z: s0 * c.constant_impedance,
            s_p: s0 * c.constant_power,
            s_e: s0 * c.exciting_current,
            v0,
            v_threshold: c.constant_power_to_z_below_pu,
            np: c.exciting_current_model.p_exponent,
            nq: c.exciting_current_model.q_exponent,
        }
    }

    /// Complex power consumed at voltage magnitude `v` (pu).
    pub fn power(&self, v: f64) -> Complex64 {
        let z = self.s_z * (v / self.v0).powi(2);
        let p = if v >= self.v_threshold {
            self.s_p
        } else {
            self.s_p * (v / self.v_threshold).powi(2)
        };
        let ratio = v / self.v0;
        let e = Complex64::new(
            self.s_e.re * power_law(ratio, self.np),
            self.s_e.im * power_law(ratio, self.nq),
        );
        z + p + e
    }

    /// Current drawn at the voltage phasor `v`: I = conj(S(|V|)/V); zero at V = 0.
    pub fn current(&self, v: Complex64) -> Complex64 {
        if v.re == 0.0 && v.im == 0.0 {
            return Complex64::new(0.0, 0.0);
        }
        (self.power(math::abs(v)) / v).conj()
    }

    /// The constant-impedance admittance Y = conj(S_z)/V0² (for the network matrix and for the
    /// negative-sequence network, docs/model.md §D5).
    pub fn impedance_admittance(&self) -> Complex64 {
        self.s_z.conj() / (self.v0 * self.v0)
    }
}

/// `x^n` for the exciting-current exponents: `x·x` for n = 2 (the default P exponent), `powf`
/// otherwise (`powf` was a sixth of the plant's time). glibc's `pow(x, 2)` is not always the
/// correctly rounded `x·x` (it differs in the last bit for about 1 x in 1200), so this is a
/// round-off change. Not `powi` for the Q exponent 8: repeated squaring differs from `powf` in the
/// last bit for three x in four, which shifts the design computed on the plant, and with it the
/// checked-in model description of RobustExcitation, in the 14th digit.
fn power_law(x: f64, n: f64) -> f64 {
    if n == 2.0 { x * x } else { math::powf(x, n) }
}

/// Susceptance B (pu) of the shunt that makes the bus consume `q_share` (pu) in total, given that
/// the motor draws `q_motor` (pu) at `v0`: the shunt consumes −B·V0² = q_share − q_motor.
/// Positive B is a capacitor (the usual case: a motor draws more Q than its share of Q0).
pub fn compensating_shunt_susceptance(q_share: f64, q_motor: f64, v0: f64) -> f64 {
    -(q_share - q_motor) / (v0 * v0)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn paper_composition() -> LoadComposition {
        // ne39-paper.toml: 35 % Z, 10 % P (to Z below 0.7 pu), 5 % exciting (V², V⁸), 50 % motor.
        LoadComposition {
            constant_impedance: 0.35,
            constant_power: 0.10,
            constant_power_to_z_below_pu: 0.7,
            exciting_current: 0.05,
            exciting_current_model: ExponentialLoad {
                p_exponent: 2.0,
                q_exponent: 8.0,
            },
            motor: 0.5,
            motor_at: Vec::new(),
        }
    }

    #[test]
    fn a_bus_motor_share_moves_the_difference_to_constant_impedance() {
        let mut c = paper_composition();
        c.motor_at.push(BusMotorShare {
            bus: 20,
            motor: 0.25,
        });
        let at20 = c.at(20);
        assert_eq!(at20.motor, 0.25);
        assert!((at20.constant_impedance - 0.60).abs() < 1e-15);
        assert!((at20.total_share() - 1.0).abs() < 1e-15);
        assert!(at20.motor_at.is_empty());
        assert_eq!(c.at(21), paper_composition());
    }

    #[test]
    fn static_share_at_the_listed_voltage() {
        let s0 = Complex64::new(6.8, 1.03); // bus 20 of case39_pai.m
        let load = StaticLoad::new(s0, 0.991, &paper_composition());
        let s = load.power(0.991);
        assert!(math::abs(s - s0 * 0.5) < 1e-12, "{s}");
    }

    #[test]
    fn components_follow_their_voltage_laws() {
        let s0 = Complex64::new(1.0, 0.4);
        let c = paper_composition();
        let load = StaticLoad::new(s0, 1.0, &c);
        let v = 0.9;
        let expected_p = 0.35 * 0.81 + 0.10 + 0.05 * 0.81;
        let expected_q = 0.4 * (0.35 * 0.81 + 0.10 + 0.05 * 0.9_f64.powi(8));
        let s = load.power(v);
        assert!((s.re - expected_p).abs() < 1e-12 && (s.im - expected_q).abs() < 1e-12);
    }

    #[test]
    fn constant_power_becomes_impedance_below_threshold_continuously() {
        let only_p = LoadComposition {
            constant_impedance: 0.0,
            constant_power: 1.0,
            exciting_current: 0.0,
            motor: 0.0,
            motor_at: Vec::new(),
            ..paper_composition()
        };
        let load = StaticLoad::new(Complex64::new(2.0, 1.0), 1.0, &only_p);
        let above = load.power(0.7 + 1e-12);
        let below = load.power(0.7 - 1e-12);
        assert!(math::abs(above - below) < 1e-10);
        assert!(math::abs(load.power(0.35) - Complex64::new(0.5, 0.25)) < 1e-12);
        // At a bolted fault the current goes to zero instead of infinity.
        assert_eq!(
            load.current(Complex64::new(0.0, 0.0)),
            Complex64::new(0.0, 0.0)
        );
        assert!(math::abs(load.current(Complex64::new(1e-6, 0.0))) < 1e-5);
    }

    #[test]
    fn current_reproduces_the_power() {
        let load = StaticLoad::new(Complex64::new(3.0, 1.2), 1.02, &paper_composition());
        let v = math::polar(0.95, -0.4);
        let s = v * load.current(v).conj();
        assert!(math::abs(s - load.power(0.95)) < 1e-12);
        let y = load.impedance_admittance();
        let sz = v * (y * v).conj();
        assert!(math::abs(sz - load.s_z * (0.95_f64 / 1.02).powi(2)) < 1e-12);
    }

    #[test]
    fn power_law_is_powf_to_round_off() {
        for &n in &[2.0, 8.0, 1.5] {
            for k in 0..2000 {
                let x = 0.001 + 0.000_653 * f64::from(k);
                let (a, b) = (power_law(x, n), math::powf(x, n));
                assert!((a - b).abs() <= f64::EPSILON * b, "{x}^{n}: {a} vs {b}");
            }
        }
    }

    #[test]
    fn shunt_makes_up_the_motor_reactive_difference() {
        // Motor share of Q0 is 0.2 pu but the motor draws 0.45 pu: the shunt supplies 0.25 pu.
        let b = compensating_shunt_susceptance(0.2, 0.45, 1.0);
        assert!((b - 0.25).abs() < 1e-15);
        let v0: f64 = 0.98;
        let b = compensating_shunt_susceptance(0.2, 0.45, v0);
        let q_shunt = -b * v0 * v0;
        assert!((q_shunt + 0.45 - 0.2).abs() < 1e-15);
    }
}
