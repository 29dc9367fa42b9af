//! One generator's local unit at the operating point: the machine with its static exciter and
//! transducer, the aggregate motor at its terminal, and the Thevenin equivalent of the rest of the
//! system seen from the terminal (docs/model.md §D6).
//!
//! # Thevenin equivalent (`thevenin_at`)
//! `Y_aug` of the plant at the operating point (lines, shunts, every other machine as its Norton
//! admittance 1/(jX'd), every other motor behind Rs + jX', static loads as the impedance they present
//! at the power-flow voltage) without the unit's own machine and motor; `Z_th = [Y⁻¹]_kk` at the
//! terminal node k, and `V_th = V0 − Z_th·I0` with `I0` the current the machine and motor together
//! send into the network at the operating point, so that the equivalent reproduces the operating
//! point exactly.

use crate::numeric::math;

use super::model::Model;
use super::{Plant, PlantError};
use crate::numeric::{Cx, Real};
use crate::power::case::{ExcitationMode, Exciter, LoadTorque, MachineModel};
use crate::power::devices::induction_motor::{self, MotorConstants, MotorPolarState, MotorState};
use crate::power::devices::one_axis::GeneratorParams;
use crate::power::network::{Complex64, driving_point_impedance};

/// Thevenin equivalent seen from a bus (system per unit).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Thevenin {
    /// Open-circuit voltage V_th (pu).
    pub v: Complex64,
    /// Impedance Z_th (pu).
    pub z: Complex64,
}

/// The aggregate motor at the unit's terminal.
#[derive(Debug, Clone, PartialEq)]
pub struct LocalMotor {
    /// Constants on the motor base.
    pub c: MotorConstants,
    /// Load-torque characteristic.
    pub torque: LoadTorque,
    /// T0 of the load torque (pu, motor base).
    pub t0: f64,
    /// Motor MVA base / system base.
    pub base_pu: f64,
    /// Polar state at the operating point (paper eqs 5–8).
    pub state0: MotorPolarState,
}

/// One generator's local unit at the operating point.
#[derive(Debug, Clone, PartialEq)]
pub struct LocalUnit {
    /// Generator number.
    pub generator: u32,
    /// Terminal bus.
    pub bus: u32,
    /// Machine constants.
    pub machine: GeneratorParams,
    /// Exciter and transducer constants.
    pub exciter: Exciter,
    /// Excitation mode in the plant the unit was taken from.
    pub mode: ExcitationMode,
    /// δ0 (rad), E'q0 (pu), Efd0 (pu), Vtr0 = Vt0 (pu), Pm0 (pu).
    pub delta0: f64,
    /// E'q0 (pu).
    pub e_qp0: f64,
    /// Efd0 (pu).
    pub efd0: f64,
    /// Vtr0 = Vt0 (pu).
    pub vtr0: f64,
    /// Pm0 (pu).
    pub pm0: f64,
    /// Terminal voltage phasor at the operating point (pu).
    pub v0: Complex64,
    /// The terminal motor, if the bus has one.
    pub motor: Option<LocalMotor>,
    /// The rest of the system seen from the terminal.
    pub thevenin: Thevenin,
}

impl Plant {
    /// The local unit of generator `number` at the operating point (t = 0 state).
    pub fn local_unit(&self, number: u32) -> Result<LocalUnit, PlantError> {
        local_unit(&self.initial, number)
    }
}

fn local_unit(model: &Model, number: u32) -> Result<LocalUnit, PlantError> {
    let mut m = model.clone();
    let x0 = m.x0.clone();
    m.solve_network(&x0)?;
    let g = m
        .gens
        .iter()
        .find(|g| g.number == number)
        .ok_or_else(|| PlantError::Unsupported {
            what: format!("local unit: no generator G{number}"),
        })?
        .clone();
    if g.p().model != MachineModel::OneAxis {
        return Err(PlantError::Unsupported {
            what: format!(
                "local unit: G{number} must use the one-axis model (paper eqs 1–3), not {:?}",
                g.p().model
            ),
        });
    }
    let k = g.node;
    let v0 = m.v[k];
    let (delta0, e_qp0) = (x0[g.offset], x0[g.offset + 2]);
    // Machine current out of the machine: (E_g − V)/(jX'd), E_g = E'q·e^{jδ} (one_axis).
    let e_g = math::polar(e_qp0, delta0);
    let mut i_net = (e_g - v0) / Complex64::new(0.0, g.p().xd_prime);
    let mut y = super::model::augmented_admittance_of(&m);
    y[(k, k)] -= g.yg;
    let motor = match m.motors.iter().find(|mo| mo.node == k) {
        Some(mo) => {
            let st = MotorState {
                e_d: x0[mo.motor.offset],
                e_q: x0[mo.motor.offset + 1],
                slip: x0[mo.motor.offset + 2],
            };
            y[(k, k)] -= mo.y_motor * mo.base_pu;
            // Motor current into the motor on the system base.
            i_net -= mo.y_motor * mo.base_pu * (v0 - st.emf());
            Some(LocalMotor {
                c: mo.motor.device.c,
                torque: mo.motor.device.torque.clone(),
                t0: mo.motor.device.t0,
                base_pu: mo.base_pu,
                state0: induction_motor::to_polar(&st),
            })
        }
        None => None,
    };
    let z = driving_point_impedance(y, k)?;
    Ok(LocalUnit {
        generator: number,
        bus: g.bus,
        machine: *g.p(),
        exciter: g.exciter.device.exciter.clone(),
        mode: g.exciter.device.mode,
        delta0,
        e_qp0,
        efd0: g.efd0(),
        vtr0: g.vtr0(),
        pm0: g.pm0(),
        v0,
        motor,
        thevenin: Thevenin {
            v: v0 - z * i_net,
            z,
        },
    })
}

/// Names of the local model's states, docs/model.md §P4 order.
pub const LOCAL_STATES: [&str; 7] = ["delta", "omega", "Eqp", "Vtr", "delta_m", "slip", "Em"];

/// Index of each state in the local model.
pub mod idx {
    /// δ (rad).
    pub const DELTA: usize = 0;
    /// ω (pu).
    pub const OMEGA: usize = 1;
    /// E'q (pu).
    pub const EQP: usize = 2;
    /// Vtr (pu).
    pub const VTR: usize = 3;
    /// δm (rad).
    pub const DELTA_M: usize = 4;
    /// s (pu).
    pub const SLIP: usize = 5;
    /// E'm (pu).
    pub const EM: usize = 6;
}

/// The local unit as a nonlinear system `dx/dt = f(x, u)`, u = Vc (mode `external_vc`:
/// Efd = Efd0 + Ka·u, limits not modelled), x = [δ, ω, E'q, Vtr, δm, s, E'm] (7 states; 4 without a
/// motor). Equations: paper eqs 1–4 (one-axis machine, "E'q behind X'd"), 5–8 with the corrected
/// signs (motor, polar; [`induction_motor`]), the network a single node: the machine's Norton
/// source, the motor's and the Thevenin source's.
#[derive(Debug, Clone)]
pub struct LocalModel {
    /// The unit.
    pub unit: LocalUnit,
    y_g: Complex64,
    y_th: Complex64,
    y_m: Complex64,
    y_sum: Complex64,
}

/// Complex sensitivities of the node voltage and currents to one state.
#[derive(Debug, Clone, Copy, Default)]
struct Signals {
    v: Complex64,
    /// Machine current in its dq frame, Id + jIq.
    i_dq: Complex64,
    /// Motor current (motor base) in the E'm frame, Idm + jIqm.
    i_m: Complex64,
}

impl LocalModel {
    /// From a unit.
    pub fn new(unit: LocalUnit) -> Self {
        let y_g = Complex64::new(0.0, -1.0 / unit.machine.xd_prime);
        let y_th = Complex64::new(1.0, 0.0) / unit.thevenin.z;
        let y_m = unit.motor.as_ref().map_or(Complex64::new(0.0, 0.0), |m| {
            Complex64::new(m.base_pu, 0.0) / Complex64::new(m.c.rs, m.c.x_prime)
        });
        Self {
            y_sum: y_g + y_th + y_m,
            unit,
            y_g,
            y_th,
            y_m,
        }
    }

    /// Number of states (7 with a motor, else 4).
    pub fn n(&self) -> usize {
        if self.unit.motor.is_some() { 7 } else { 4 }
    }

    /// State names.
    pub fn state_names(&self) -> Vec<String> {
        LOCAL_STATES[..self.n()]
            .iter()
            .map(|s| s.to_string())
            .collect()
    }

    /// The operating point x0.
    pub fn x0(&self) -> Vec<f64> {
        let u = &self.unit;
        let mut x = vec![u.delta0, 1.0, u.e_qp0, u.vtr0];
        if let Some(m) = &u.motor {
            x.extend([m.state0.delta_m, m.state0.slip, m.state0.e_m]);
        }
        x
    }

    fn emfs(&self, x: &[f64]) -> (Complex64, Complex64) {
        let e_g = math::polar(x[idx::EQP], x[idx::DELTA]);
        let e_m = if self.unit.motor.is_some() {
            Complex64::new(0.0, x[idx::EM]) * math::polar(1.0, x[idx::DELTA_M])
        } else {
            Complex64::new(0.0, 0.0)
        };
        (e_g, e_m)
    }

    fn signals(&self, x: &[f64]) -> Signals {
        let (e_g, e_m) = self.emfs(x);
        let v = (self.y_g * e_g + self.y_th * self.unit.thevenin.v + self.y_m * e_m) / self.y_sum;
        let r = rot_dq(x[idx::DELTA]);
        let i_dq = self.y_g * (e_g - v) * r;
        let i_m = match &self.unit.motor {
            Some(m) => {
                (v - e_m) / Complex64::new(m.c.rs, m.c.x_prime) * math::polar(1.0, -x[idx::DELTA_M])
            }
            None => Complex64::new(0.0, 0.0),
        };
        Signals { v, i_dq, i_m }
    }

    /// `f(x, u)`.
    pub fn rhs(&self, x: &[f64], u: f64) -> Vec<f64> {
        self.rhs_in(x, u)
    }

    /// `f(x, u)` in any arithmetic ([`Real`]): `f64`, intervals (an enclosure of f over a box),
    /// dual numbers (its Jacobian), dual numbers over intervals (an enclosure of the Jacobian).
    /// The same equations as [`Self::jacobian`] differentiates by hand.
    pub fn rhs_in<T: Real>(&self, x: &[T], u: T) -> Vec<T> {
        let p = &self.unit.machine;
        let un = &self.unit;
        let c = |v: f64| T::cst(v);
        // Network: V = (y_g·E_g + y_th·V_th + y_m·E_m)/(y_g + y_th + y_m), one node.
        let e_g = Cx::from_polar(x[idx::EQP], x[idx::DELTA]);
        let mut v =
            e_g.scale(self.y_g / self.y_sum) + Cx::cst(self.y_th * un.thevenin.v / self.y_sum);
        let e_m = un.motor.as_ref().map(|_| {
            // E_m = j·E'm·e^{jδm}.
            let (s, co) = (x[idx::DELTA_M].sin(), x[idx::DELTA_M].cos());
            Cx::new(-(x[idx::EM] * s), x[idx::EM] * co)
        });
        if let Some(e_m) = e_m {
            v = v + e_m.scale(self.y_m / self.y_sum);
        }
        // Machine current in its dq frame: y_g·(E_g − V)·e^{−j(δ − π/2)} = …·(sin δ + j·cos δ).
        let rot = Cx::new(x[idx::DELTA].sin(), x[idx::DELTA].cos());
        let i_dq = (e_g - v).scale(self.y_g) * rot;
        let (id, iq) = (i_dq.re, i_dq.im);
        let efd = c(un.efd0) + u.scale(un.exciter.ka);
        let dw = x[idx::OMEGA] - c(1.0);
        let mut f = vec![
            dw.scale(p.omega_s),
            (c(un.pm0) - x[idx::EQP] * iq - dw.scale(p.d)).scale(1.0 / (2.0 * p.h)),
            (efd - x[idx::EQP] - id.scale(p.xd - p.xd_prime)).scale(1.0 / p.td0_prime),
            (v.norm() - x[idx::VTR]).scale(1.0 / un.exciter.tr),
        ];
        if let (Some(m), Some(e_m)) = (&un.motor, e_m) {
            let dx = m.c.xs - m.c.x_prime;
            // Motor current (motor base) in the E'm frame: (V − E_m)/(Rs + jX')·e^{−jδm}.
            let back = Cx::new(x[idx::DELTA_M].cos(), -x[idx::DELTA_M].sin());
            let i_m = (v - e_m)
                .scale(Complex64::new(1.0, 0.0) / Complex64::new(m.c.rs, m.c.x_prime))
                * back;
            let (idm, iqm) = (i_m.re, i_m.im);
            let (slip, em) = (x[idx::SLIP], x[idx::EM]);
            // Tm = T0·(a + b·(1 − s)²).
            let tm = (c(m.torque.a) + (c(1.0) - slip).sqr().scale(m.torque.b)).scale(m.t0);
            f.push(-slip.scale(m.c.omega_s) + (iqm / em).scale(dx / m.c.t_dom));
            f.push((tm - em * iqm).scale(1.0 / (2.0 * m.c.hm)));
            f.push((-em + idm.scale(dx)).scale(1.0 / m.c.t_dom));
        }
        f
    }

    /// ∂f/∂u (u = Vc): Ka/T'd0 on the E'q row.
    pub fn input_column(&self) -> Vec<f64> {
        let mut b = vec![0.0; self.n()];
        b[idx::EQP] = self.unit.exciter.ka / self.unit.machine.td0_prime;
        b
    }

    /// The analytic Jacobian ∂f/∂x at `x` (row-major n × n), by the chain rule through the
    /// single-node network: V is linear in the two emfs, so each state's sensitivity is a complex
    /// number carried through the currents.
    #[allow(clippy::needless_range_loop)] // k is a state index used in every row's formula
    pub fn jacobian(&self, x: &[f64]) -> Vec<Vec<f64>> {
        let n = self.n();
        let p = &self.unit.machine;
        let un = &self.unit;
        let s = self.signals(x);
        let (e_g, e_m) = self.emfs(x);
        let j_unit = Complex64::new(0.0, 1.0);
        let r = rot_dq(x[idx::DELTA]);
        let q = math::polar(1.0, -x.get(idx::DELTA_M).copied().unwrap_or(0.0));
        let i_g = self.y_g * (e_g - s.v);
        let mut jac = vec![vec![0.0; n]; n];
        for k in 0..n {
            // Sensitivities of the emfs to state k.
            let (de_g, de_m) = match k {
                idx::DELTA => (j_unit * e_g, Complex64::new(0.0, 0.0)),
                idx::EQP => (math::polar(1.0, x[idx::DELTA]), Complex64::new(0.0, 0.0)),
                idx::DELTA_M => (Complex64::new(0.0, 0.0), j_unit * e_m),
                idx::EM => (
                    Complex64::new(0.0, 0.0),
                    j_unit * math::polar(1.0, x[idx::DELTA_M]),
                ),
                _ => (Complex64::new(0.0, 0.0), Complex64::new(0.0, 0.0)),
            };
            let dv = (self.y_g * de_g + self.y_m * de_m) / self.y_sum;
            let mut di_dq = self.y_g * (de_g - dv) * r;
            if k == idx::DELTA {
                di_dq -= j_unit * i_g * r;
            }
            let (did, diq) = (di_dq.re, di_dq.im);
            let d_eqp = if k == idx::EQP { 1.0 } else { 0.0 };
            // Row δ: ωs·(ω − 1).
            jac[idx::DELTA][k] = if k == idx::OMEGA { p.omega_s } else { 0.0 };
            // Row ω: (Pm − E'q·Iq − D(ω − 1))/(2H).
            let d_omega = if k == idx::OMEGA { p.d } else { 0.0 };
            jac[idx::OMEGA][k] = -(d_eqp * s.i_dq.im + x[idx::EQP] * diq + d_omega) / (2.0 * p.h);
            // Row E'q: (Efd − E'q − (Xd − X'd)·Id)/T'd0.
            jac[idx::EQP][k] = (-d_eqp - (p.xd - p.xd_prime) * did) / p.td0_prime;
            // Row Vtr: (|V| − Vtr)/Tr.
            let dvt = (s.v.conj() * dv).re / math::abs(s.v);
            let d_vtr = if k == idx::VTR { 1.0 } else { 0.0 };
            jac[idx::VTR][k] = (dvt - d_vtr) / un.exciter.tr;
            if let Some(m) = &un.motor {
                let dxm = m.c.xs - m.c.x_prime;
                let z_m = Complex64::new(m.c.rs, m.c.x_prime);
                let i_mb = (s.v - e_m) / z_m;
                let mut di_m = (dv - de_m) / z_m * q;
                if k == idx::DELTA_M {
                    di_m -= j_unit * i_mb * q;
                }
                let (didm, diqm) = (di_m.re, di_m.im);
                let (slip, em) = (x[idx::SLIP], x[idx::EM]);
                let (iqm, d_em) = (s.i_m.im, if k == idx::EM { 1.0 } else { 0.0 });
                let d_slip = if k == idx::SLIP { 1.0 } else { 0.0 };
                // Row δm: −s·ωs + (X − X')·Iqm/(T'dom·E'm).
                jac[idx::DELTA_M][k] =
                    -d_slip * m.c.omega_s + dxm / m.c.t_dom * (diqm / em - iqm * d_em / (em * em));
                // Row s: (Tm(s) − E'm·Iqm)/(2Hm), Tm = T0·(a + b(1 − s)²).
                let dtm = -2.0 * m.t0 * m.torque.b * (1.0 - slip) * d_slip;
                jac[idx::SLIP][k] = (dtm - d_em * iqm - em * diqm) / (2.0 * m.c.hm);
                // Row E'm: (−E'm + (X − X')·Idm)/T'dom.
                jac[idx::EM][k] = (-d_em + dxm * didm) / m.c.t_dom;
            }
        }
        jac
    }
}

/// The rotation into the machine's dq frame, e^{−j(δ − π/2)} (one_axis::to_dq).
fn rot_dq(delta: f64) -> Complex64 {
    math::polar(1.0, -(delta - std::f64::consts::FRAC_PI_2))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::power::case::load_case;
    use crate::power::plant::{Configuration, PlantConfig};

    fn unit(case: &str) -> LocalUnit {
        let case = load_case(case).expect("case");
        let p = Plant::new(&case, &PlantConfig::new(Configuration::None)).expect("plant");
        p.local_unit(4).expect("G4")
    }

    #[test]
    fn the_equivalent_holds_the_operating_point() {
        for name in ["ne39-paper", "ne39-pai"] {
            let m = LocalModel::new(unit(name));
            let f = m.rhs(&m.x0(), 0.0);
            let worst = f.iter().fold(0.0f64, |a, v| a.max(v.abs()));
            assert!(worst < 1e-9, "{name}: |f(x0)| = {worst:e}");
            assert_eq!(m.n(), if name == "ne39-paper" { 7 } else { 4 });
        }
    }

    #[test]
    #[allow(clippy::needless_range_loop)] // r, c index both the dual gradients and J
    fn dual_numbers_through_the_generic_equations_give_the_analytic_jacobian() {
        use crate::numeric::{Dual, Interval};
        let m = LocalModel::new(unit("ne39-paper"));
        let x0 = m.x0();
        let x: Vec<f64> = x0
            .iter()
            .zip([0.5, 0.01, -0.2, 0.1, -0.4, 0.05, 0.15])
            .map(|(a, b)| a + b)
            .collect();
        let xd: Vec<Dual<f64, 7>> = x
            .iter()
            .enumerate()
            .map(|(k, v)| Dual::variable(*v, k))
            .collect();
        let fd = m.rhs_in(&xd, Dual::constant(0.0));
        let j = m.jacobian(&x);
        for r in 0..7 {
            for c in 0..7 {
                let tol = 1e-12 * (1.0 + j[r][c].abs());
                assert!(
                    (fd[r].d[c] - j[r][c]).abs() < tol,
                    "J[{r}][{c}]: {} vs {}",
                    fd[r].d[c],
                    j[r][c]
                );
            }
        }
        // Intervals: f over a box encloses f at points of the box.
        let half = [0.3, 0.02, 0.1, 0.05, 0.2, 0.03, 0.08];
        let bx: Vec<Interval> = x
            .iter()
            .zip(half)
            .map(|(c, h)| Interval::around(*c, h))
            .collect();
        let fb = m.rhs_in(&bx, Interval::point(0.0));
        for k in 0..64u32 {
            let p: Vec<f64> = (0..7)
                .map(|i| x[i] + half[i] * if (k >> (i % 6)) & 1 == 1 { 1.0 } else { -0.6 })
                .collect();
            let fp = m.rhs(&p, 0.0);
            for r in 0..7 {
                assert!(
                    fb[r].contains(fp[r]),
                    "row {r}: {:?} misses {}",
                    fb[r],
                    fp[r]
                );
            }
        }
    }

    #[test]
    fn analytic_jacobian_matches_central_differences() {
        let m = LocalModel::new(unit("ne39-paper"));
        let x0 = m.x0();
        // At the operating point and at a point well inside the paper's polytope.
        let offsets = [[0.0; 7], [0.5, 0.01, -0.2, 0.1, -0.4, 0.05, 0.15]];
        for off in offsets {
            let x: Vec<f64> = x0.iter().zip(off).map(|(a, b)| a + b).collect();
            let j = m.jacobian(&x);
            for c in 0..7 {
                let e = 1e-6;
                let (mut xp, mut xm) = (x.clone(), x.clone());
                xp[c] += e;
                xm[c] -= e;
                let (fp, fm) = (m.rhs(&xp, 0.0), m.rhs(&xm, 0.0));
                for r in 0..7 {
                    let fd = (fp[r] - fm[r]) / (2.0 * e);
                    let tol = 1e-6 * (1.0 + fd.abs());
                    assert!(
                        (j[r][c] - fd).abs() < tol,
                        "J[{r}][{c}] analytic {} vs FD {fd}",
                        j[r][c]
                    );
                }
            }
        }
    }
}
