//! The machine of a generator built from role slots (`power::grid`): one of the machine models,
//! each a voltage behind its source impedance towards the network.

use crate::power::devices::gencls::{Gencls, GenclsParams};
use crate::power::devices::genrou::{Genrou, GenrouParams};
use crate::power::devices::gensal::{Gensal, GensalParams};
use crate::power::devices::slot::{ParamError, SlotInitError};
use crate::power::powerflow::Complex64;

/// Machine models gridfmu runs.
pub const SUPPORTED: &[&str] = &["GENCLS", "GENROU", "GENSAL"];

/// A machine in a generator's machine slot.
#[derive(Debug, Clone, PartialEq)]
pub enum MachineSlot {
    /// Classical.
    Gencls(Gencls),
    /// Round rotor.
    Genrou(Genrou),
    /// Salient pole.
    Gensal(Gensal),
}

/// What a machine needs at t = 0 from its controllers.
#[derive(Debug, Clone, PartialEq)]
pub struct MachineSteadyState {
    /// Its states.
    pub x0: Vec<f64>,
    /// Field voltage Efd0 (pu; 0 for a machine without a field).
    pub efd0: f64,
    /// Mechanical torque Tm0 (pu, machine base).
    pub tm0: f64,
}

impl MachineSlot {
    /// The machine of a `.dyr` record (None: not a machine model gridfmu has); `z_source` is
    /// the generator's ZSORCE (machine base).
    pub fn from_dyr(
        model: &str,
        params: &[f64],
        z_source: Complex64,
        f_hz: f64,
    ) -> Option<Result<Self, ParamError>> {
        Some(match model {
            "GENCLS" => {
                GenclsParams::from_dyr(params).map(|p| Self::Gencls(Gencls::new(p, z_source, f_hz)))
            }
            "GENROU" => GenrouParams::from_dyr(params)
                .map(|p| Self::Genrou(Genrou::new(p, z_source.re, f_hz))),
            "GENSAL" => GensalParams::from_dyr(params)
                .map(|p| Self::Gensal(Gensal::new(p, z_source.re, f_hz))),
            _ => return None,
        })
    }

    /// Model name.
    pub fn model(&self) -> &'static str {
        match self {
            Self::Gencls(_) => "GENCLS",
            Self::Genrou(_) => "GENROU",
            Self::Gensal(_) => "GENSAL",
        }
    }

    /// State names (δ first, ω second in every model).
    pub fn state_names(&self) -> Vec<&'static str> {
        match self {
            Self::Gencls(m) => m.state_names(),
            Self::Genrou(m) => m.state_names(),
            Self::Gensal(m) => m.state_names(),
        }
    }

    /// The source impedance (machine base).
    pub fn source_impedance(&self) -> Complex64 {
        match self {
            Self::Gencls(m) => m.z,
            Self::Genrou(m) => m.source_impedance(),
            Self::Gensal(m) => m.source_impedance(),
        }
    }

    /// The voltage behind it (network frame).
    pub fn source_voltage(&self, x: &[f64]) -> Complex64 {
        match self {
            Self::Gencls(m) => m.source_voltage(x),
            Self::Genrou(m) => m.source_voltage(x),
            Self::Gensal(m) => m.source_voltage(x),
        }
    }

    /// Field current XadIfd (0 without a field).
    pub fn xadifd(&self, x: &[f64], i: Complex64) -> f64 {
        match self {
            Self::Gencls(_) => 0.0,
            Self::Genrou(m) => m.xadifd(x, i),
            Self::Gensal(m) => m.xadifd(x, i),
        }
    }

    /// Electrical torque.
    pub fn torque(&self, x: &[f64], i: Complex64) -> f64 {
        match self {
            Self::Gencls(m) => m.torque(x, i),
            Self::Genrou(m) => m.torque(x, i),
            Self::Gensal(m) => m.torque(x, i),
        }
    }

    /// dx/dt.
    pub fn derivatives(&self, x: &[f64], i: Complex64, efd: f64, tm: f64, dx: &mut [f64]) {
        match self {
            Self::Gencls(m) => m.derivatives(x, i, tm, dx),
            Self::Genrou(m) => m.derivatives(x, i, efd, tm, dx),
            Self::Gensal(m) => m.derivatives(x, i, efd, tm, dx),
        }
    }

    /// Whether the model has a field winding (an exciter slot means something).
    pub fn has_field(&self) -> bool {
        matches!(self, Self::Genrou(_) | Self::Gensal(_))
    }

    /// Steady state at terminal voltage `v` and current `i` (network frame, machine base).
    pub fn steady_state(
        &mut self,
        v: Complex64,
        i: Complex64,
    ) -> Result<MachineSteadyState, SlotInitError> {
        match self {
            Self::Gencls(m) => {
                m.steady_state(v, i)
                    .map(|(x0, tm0)| MachineSteadyState { x0, efd0: 0.0, tm0 })
            }
            Self::Genrou(m) => m
                .steady_state(v, i)
                .map(|(x0, efd0, tm0)| MachineSteadyState { x0, efd0, tm0 }),
            Self::Gensal(m) => m
                .steady_state(v, i)
                .map(|(x0, efd0, tm0)| MachineSteadyState { x0, efd0, tm0 }),
        }
    }
}
