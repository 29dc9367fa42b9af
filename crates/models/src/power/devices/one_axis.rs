//! Synchronous generator: the paper's one-axis model, and its classical and salient variants.
//!
//! Per unit on the system base, stator resistance neglected, ωs = 2π·f (docs/model.md §P2):
//!
//! ```text
//! dδ/dt   = ωs·(ω − 1)                                   (paper eq 1)
//! dω/dt   = [Pm − Pe − D·(ω − 1)] / (2H)                 (paper eq 2, Pe = E'q·Iq for one-axis)
//! dE'q/dt = [Efd − E'q − (Xd − X'd)·Id] / T'd0           (paper eq 3)
//! ```
//!
//! Stator (algebraic), in the rotor frame `Vd + jVq = V·e^{−j(δ − π/2)}` (q axis at angle δ):
//! - `one_axis` ("E'q behind X'd", transient saliency neglected, docs/model.md §P2):
//!   `Vd = X'd·Iq`, `Vq = E'q − X'd·Id`, so `Vt = sqrt[(E'q − X'd·Id)² + (X'd·Iq)²]` (paper eq 4) and
//!   `Pe = Vd·Id + Vq·Iq = E'q·Iq`;
//! - `classical`: the same stator with E'q constant (dE'q/dt = 0): a constant E' behind X'd;
//! - `salient_one_axis`: `Vd = Xq·Iq`, `Vq = E'q − X'd·Id`, `Pe = E'q·Iq + (Xq − X'd)·Id·Iq`
//!   (docs/model.md §D2).
//!
//! Generator convention: the current leaves the machine; `P + jQ = V·conj(I)`, so
//! `P = Vd·Id + Vq·Iq` and `Q = Vq·Id − Vd·Iq`. The field current in per unit of the air-gap line
//! is `Ifd = E'q + (Xd − X'd)·Id` (docs/model.md §D2), equal to Efd in steady state.

use crate::numeric::math;
use nalgebra::{Complex, DMatrix};
use serde::{Deserialize, Serialize};

use super::{Device, Initialised};

type Complex64 = Complex<f64>;

/// Generator model (docs/model.md §D2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MachineModel {
    /// One-axis, "E'q behind X'd" (docs/model.md §P2, eqs 1–3): δ, ω, E'q.
    OneAxis,
    /// Classical: constant E' behind X'd: δ, ω.
    Classical,
    /// Salient one-axis: Vd = Xq·Iq, Pe = E'q·Iq + (Xq − X'd)·Id·Iq.
    SalientOneAxis,
}

/// The constants the generator equations use.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GeneratorParams {
    /// Dynamic model.
    pub model: MachineModel,
    /// Inertia constant H (s).
    pub h: f64,
    /// Damping D (pu).
    pub d: f64,
    /// Xd (pu).
    pub xd: f64,
    /// X'd (pu).
    pub xd_prime: f64,
    /// Xq (pu) (salient model only).
    pub xq: f64,
    /// T'd0 (s).
    pub td0_prime: f64,
    /// Synchronous speed ωs (rad/s).
    pub omega_s: f64,
}

impl GeneratorParams {
    /// Reactance of the q-axis stator equation: Xq for the salient model, X'd otherwise.
    pub fn xq_stator(&self) -> f64 {
        match self.model {
            MachineModel::SalientOneAxis => self.xq,
            MachineModel::OneAxis | MachineModel::Classical => self.xd_prime,
        }
    }
}

/// Dynamic state of a generator.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GeneratorState {
    /// Rotor angle δ (rad) (q axis, network frame).
    pub delta: f64,
    /// Speed ω (pu).
    pub omega: f64,
    /// Transient emf E'q (pu).
    pub e_qp: f64,
}

/// Network-frame phasor to rotor (d, q) components: `d + jq = x·e^{−j(δ − π/2)}`.
pub fn to_dq(x: Complex64, delta: f64) -> (f64, f64) {
    let r = x * math::polar(1.0, -(delta - std::f64::consts::FRAC_PI_2));
    (r.re, r.im)
}

/// Rotor (d, q) components to the network-frame phasor: `x = (d + jq)·e^{j(δ − π/2)}`.
pub fn from_dq(d: f64, q: f64, delta: f64) -> Complex64 {
    Complex64::new(d, q) * math::polar(1.0, delta - std::f64::consts::FRAC_PI_2)
}

/// Stator currents (Id, Iq) drawn from the machine at terminal voltage `v` (network frame).
/// From `Vd = Xq_s·Iq` and `Vq = E'q − X'd·Id` (module doc).
pub fn stator_currents(p: &GeneratorParams, e_qp: f64, delta: f64, v: Complex64) -> (f64, f64) {
    let (vd, vq) = to_dq(v, delta);
    let id = (e_qp - vq) / p.xd_prime;
    let iq = vd / p.xq_stator();
    (id, iq)
}

/// Terminal voltage (Vd, Vq) for given stator currents.
pub fn stator_voltage(p: &GeneratorParams, e_qp: f64, id: f64, iq: f64) -> (f64, f64) {
    (p.xq_stator() * iq, e_qp - p.xd_prime * id)
}

/// Air-gap electrical power Pe = Vd·Id + Vq·Iq (pu) (equals E'q·Iq for the one-axis model).
pub fn electrical_power(p: &GeneratorParams, e_qp: f64, id: f64, iq: f64) -> f64 {
    e_qp * iq + (p.xq_stator() - p.xd_prime) * id * iq
}

/// Field current Ifd = E'q + (Xd − X'd)·Id (pu) (docs/model.md §D2).
pub fn field_current(p: &GeneratorParams, e_qp: f64, id: f64) -> f64 {
    e_qp + (p.xd - p.xd_prime) * id
}

/// State derivatives `[dδ/dt, dω/dt, dE'q/dt]` (paper eqs 1–3; dE'q/dt = 0 for the classical model).
pub fn derivatives(
    p: &GeneratorParams,
    x: &GeneratorState,
    id: f64,
    iq: f64,
    pm: f64,
    efd: f64,
) -> [f64; 3] {
    let pe = electrical_power(p, x.e_qp, id, iq);
    let d_delta = p.omega_s * (x.omega - 1.0);
    let d_omega = (pm - pe - p.d * (x.omega - 1.0)) / (2.0 * p.h);
    let d_eqp = match p.model {
        MachineModel::Classical => 0.0,
        MachineModel::OneAxis | MachineModel::SalientOneAxis => {
            (efd - x.e_qp - (p.xd - p.xd_prime) * id) / p.td0_prime
        }
    };
    [d_delta, d_omega, d_eqp]
}

/// The steady state behind a power-flow result.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GeneratorInit {
    /// State at the operating point (ω = 1).
    pub state: GeneratorState,
    /// Field voltage Efd0 (pu).
    pub efd: f64,
    /// Mechanical power Pm0 = Pe0 (pu).
    pub pm: f64,
    /// Stator currents.
    pub id: f64,
    /// Stator currents.
    pub iq: f64,
    /// Terminal voltage magnitude Vt0 (pu).
    pub vt: f64,
}

/// Initialise from the terminal voltage `v` and the output `s = P + jQ` (pu, system base):
/// I = conj(S/V); the q axis lies along `V + j·Xq_s·I`; E'q = Vq + X'd·Id; Efd = Ifd (dE'q/dt = 0).
pub fn initialise(p: &GeneratorParams, v: Complex64, s: Complex64) -> GeneratorInit {
    let i = (s / v).conj();
    let delta = math::arg(v + Complex64::new(0.0, p.xq_stator()) * i);
    let (vd, vq) = to_dq(v, delta);
    let (id, iq) = to_dq(i, delta);
    let e_qp = vq + p.xd_prime * id;
    debug_assert!((vd - p.xq_stator() * iq).abs() < 1e-9);
    GeneratorInit {
        state: GeneratorState {
            delta,
            omega: 1.0,
            e_qp,
        },
        efd: field_current(p, e_qp, id),
        pm: electrical_power(p, e_qp, id, iq),
        id,
        iq,
        vt: math::abs(v),
    }
}

/// The machine as a plant device ([`Device`]): its constants and the steady state it starts from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OneAxis {
    /// Constants.
    pub p: GeneratorParams,
    /// The steady state behind the power flow (Efd0, Pm0, Id0, Iq0, Vt0).
    pub steady: GeneratorInit,
}

/// The machine's terminal in the power flow (system per unit).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TerminalFlow {
    /// Terminal voltage phasor V (pu).
    pub v: Complex64,
    /// Output S = P + jQ (pu).
    pub s: Complex64,
}

/// What the machine reads at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MachineInputs {
    /// Stator current, d axis (pu).
    pub id: f64,
    /// Stator current, q axis (pu).
    pub iq: f64,
    /// Mechanical power Pm (pu).
    pub pm: f64,
    /// Field voltage Efd (pu).
    pub efd: f64,
}

impl Device for OneAxis {
    type Params = GeneratorParams;
    type OperatingPoint = TerminalFlow;
    type Inputs = MachineInputs;
    type Error = std::convert::Infallible;

    /// [`initialise`]: δ0, ω0 = 1, E'q0.
    fn initialise(p: GeneratorParams, at: &TerminalFlow) -> Result<Initialised<Self>, Self::Error> {
        let steady = initialise(&p, at.v, at.s);
        let st = steady.state;
        Ok(Initialised {
            device: Self { p, steady },
            x0: vec![st.delta, st.omega, st.e_qp],
        })
    }

    fn state_names(&self) -> Vec<String> {
        ["delta", "omega", "Eqp"].map(String::from).to_vec()
    }

    fn state_count(&self) -> usize {
        3
    }

    /// [`derivatives`] of `[δ, ω, E'q]`.
    #[inline]
    fn derivatives(&self, x: &[f64], u: &MachineInputs, dx: &mut [f64]) {
        let state = GeneratorState {
            delta: x[0],
            omega: x[1],
            e_qp: x[2],
        };
        dx[..3].copy_from_slice(&derivatives(&self.p, &state, u.id, u.iq, u.pm, u.efd));
    }

    /// With Id, Iq held: `Pe = E'q·Iq + (Xq_s − X'd)·Id·Iq` gives `∂Pe/∂E'q = Iq`.
    fn jacobian(&self, _x: &[f64], u: &MachineInputs) -> Option<DMatrix<f64>> {
        let p = &self.p;
        let d_eqp = match p.model {
            MachineModel::Classical => 0.0,
            MachineModel::OneAxis | MachineModel::SalientOneAxis => -1.0 / p.td0_prime,
        };
        #[rustfmt::skip]
        let j = DMatrix::from_row_slice(3, 3, &[
            0.0, p.omega_s, 0.0,
            0.0, -p.d / (2.0 * p.h), -u.iq / (2.0 * p.h),
            0.0, 0.0, d_eqp,
        ]);
        Some(j)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params(model: MachineModel) -> GeneratorParams {
        // G4 of Pai's table (machines_pai.csv), D = 0.
        GeneratorParams {
            model,
            h: 28.6,
            d: 0.0,
            xd: 0.262,
            xd_prime: 0.0436,
            xq: 0.258,
            td0_prime: 5.69,
            omega_s: 2.0 * std::f64::consts::PI * 60.0,
        }
    }

    const MODELS: [MachineModel; 3] = [
        MachineModel::OneAxis,
        MachineModel::Classical,
        MachineModel::SalientOneAxis,
    ];

    #[test]
    fn dq_transform_round_trip_and_axes() {
        let x = Complex64::new(0.3, -0.8);
        let (d, q) = to_dq(x, 0.7);
        assert!(math::abs(from_dq(d, q, 0.7) - x) < 1e-15);
        // A phasor along the q axis (angle δ) has no d component.
        let (d, q) = to_dq(math::polar(2.0, 0.4), 0.4);
        assert!(d.abs() < 1e-15 && (q - 2.0).abs() < 1e-15);
    }

    #[test]
    fn initial_state_is_an_equilibrium_with_the_given_output() {
        let v = math::polar(0.9972, 0.05);
        let s = Complex64::new(6.32, 1.09);
        for model in MODELS {
            let p = params(model);
            let init = initialise(&p, v, s);
            let (id, iq) = stator_currents(&p, init.state.e_qp, init.state.delta, v);
            assert!((id - init.id).abs() < 1e-12 && (iq - init.iq).abs() < 1e-12);
            let dx = derivatives(&p, &init.state, id, iq, init.pm, init.efd);
            assert!(dx.iter().all(|d| d.abs() < 1e-12), "{model:?}: {dx:?}");
            // Output power from the terminal quantities: P = Vd·Id + Vq·Iq, Q = Vq·Id − Vd·Iq.
            let (vd, vq) = stator_voltage(&p, init.state.e_qp, id, iq);
            assert!((vd * id + vq * iq - s.re).abs() < 1e-12);
            assert!((vq * id - vd * iq - s.im).abs() < 1e-12);
            assert!(((vd * vd + vq * vq).sqrt() - 0.9972).abs() < 1e-12);
            // No stator losses: Pm = Pe = P.
            assert!((init.pm - s.re).abs() < 1e-12);
        }
    }

    #[test]
    fn one_axis_terminal_voltage_formula_of_the_paper() {
        // Vt = sqrt[(E'q − X'd·Id)² + (X'd·Iq)²] (paper eq 4).
        let p = params(MachineModel::OneAxis);
        let init = initialise(&p, math::polar(1.02, -0.2), Complex64::new(5.0, 2.0));
        let vt = ((init.state.e_qp - p.xd_prime * init.id).powi(2)
            + (p.xd_prime * init.iq).powi(2))
        .sqrt();
        assert!((vt - 1.02).abs() < 1e-12);
        // Efd0 = E'q + (Xd − X'd)·Id exceeds E'q for an over-excited machine.
        assert!(init.efd > init.state.e_qp);
    }

    #[test]
    fn classical_emf_is_the_voltage_behind_xd_prime() {
        let p = params(MachineModel::Classical);
        let v = math::polar(1.0, 0.1);
        let s = Complex64::new(4.0, 1.0);
        let init = initialise(&p, v, s);
        let i = (s / v).conj();
        let e = v + Complex64::new(0.0, p.xd_prime) * i;
        assert!((math::abs(e) - init.state.e_qp).abs() < 1e-12);
        assert!((math::arg(e) - init.state.delta).abs() < 1e-12);
        let dx = derivatives(&p, &init.state, init.id, init.iq, init.pm, 0.0);
        assert_eq!(dx[2], 0.0, "classical E' is constant whatever Efd");
    }

    #[test]
    fn salient_power_has_the_saliency_term() {
        let p = params(MachineModel::SalientOneAxis);
        let (e_qp, id, iq) = (1.1, 0.5, 0.8);
        let expected = e_qp * iq + (0.258 - 0.0436) * id * iq;
        assert!((electrical_power(&p, e_qp, id, iq) - expected).abs() < 1e-15);
    }

    #[test]
    fn more_mechanical_power_accelerates_and_more_field_raises_emf() {
        let p = params(MachineModel::OneAxis);
        let init = initialise(&p, Complex64::new(1.0, 0.0), Complex64::new(6.0, 1.0));
        let dx = derivatives(
            &p,
            &init.state,
            init.id,
            init.iq,
            init.pm + 0.572,
            init.efd + 0.569,
        );
        assert!((dx[1] - 0.572 / (2.0 * 28.6)).abs() < 1e-12);
        assert!((dx[2] - 0.569 / 5.69).abs() < 1e-12);
        let fast = GeneratorState {
            omega: 1.01,
            ..init.state
        };
        let dx = derivatives(&p, &fast, init.id, init.iq, init.pm, init.efd);
        assert!((dx[0] - 0.01 * 2.0 * std::f64::consts::PI * 60.0).abs() < 1e-9);
    }

    #[test]
    fn device_starts_at_rest_and_its_jacobian_matches_finite_differences() {
        use crate::power::devices::finite_difference_jacobian;
        for model in MODELS {
            let p = params(model);
            let at = TerminalFlow {
                v: math::polar(1.02, 0.1),
                s: Complex64::new(6.5, 1.2),
            };
            let Ok(init) = OneAxis::initialise(p, &at);
            // One distinct name per state, in the order of x0 = [δ, ω, E'q].
            let names = init.device.state_names();
            assert_eq!((names.len(), init.x0.len()), (init.device.state_count(), 3));
            assert!(names[0] != names[1] && names[1] != names[2] && names[0] != names[2]);
            let s = init.device.steady;
            let u = MachineInputs {
                id: s.id,
                iq: s.iq,
                pm: s.pm,
                efd: s.efd,
            };
            let mut dx = [1.0; 3];
            init.device.derivatives(&init.x0, &u, &mut dx);
            assert!(dx.iter().all(|d| d.abs() < 1e-12), "{model:?}: {dx:?}");
            let x = [0.3, 1.01, 0.9];
            let j = init.device.jacobian(&x, &u).expect("analytic");
            let fd = finite_difference_jacobian(&init.device, &x, &u);
            assert!((j - fd).amax() < 1e-6, "{model:?}");
        }
    }
}
