//! The one shape of a device in a generator's role slot (exciter, stabiliser, governor) of an
//! imported grid (`power::grid`), and the signals it reads.
//!
//! A slot device is built from its `.dyr` record (`from_dyr`, each device's own: parameters in
//! the order of the model's PSS/E definition), initialised at the steady state its machine gives
//! it ([`SlotDevice::initialise`]: its states with every derivative zero, and its reference
//! — Vref, Pref — that holds them), then evaluated in the order governor → stabiliser → exciter
//! after the network solution of each instant, so that no algebraic loop arises: each output
//! depends on the device's states and on signals already known.
//!
//! Per-unit bases: every signal is on its machine's MVA base (PSS/E's convention for dynamic
//! data), field quantities on the field base of the machine model (Efd = 1 pu gives 1 pu of
//! open-circuit terminal voltage on the air-gap line).

use crate::power::powerflow::Complex64;

/// What a slot device reads of its machine and its bus at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MachineSignals {
    /// Rotor speed ω (pu; 1 at synchronous speed).
    pub omega: f64,
    /// Electrical power at the terminal Pe (pu on the machine base).
    pub pe: f64,
    /// Mechanical torque Tm in force (pu on the machine base).
    pub tm: f64,
    /// Terminal voltage magnitude |Vt| (pu).
    pub vt: f64,
    /// Terminal voltage phasor (pu, network frame).
    pub v: Complex64,
    /// Terminal current phasor, out of the machine (pu on the machine base, network frame).
    pub i: Complex64,
    /// Field current XadIfd (pu on the machine model's field base).
    pub xadifd: f64,
    /// Stabiliser output Vs (pu), for the exciter.
    pub vs: f64,
    /// Deviation of the bus frequency from nominal (pu), for stabilisers that read it.
    pub bus_frequency_deviation: f64,
}

/// Why a slot device cannot hold its machine's steady state.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{model}: {message}")]
pub struct SlotInitError {
    /// Model name (`EXDC2`).
    pub model: &'static str,
    /// What is out of range, with the values.
    pub message: String,
}

/// Why a `.dyr` record does not give a valid device.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{message}")]
pub struct ParamError {
    /// What is wrong (count of parameters, a value out of range), with the values.
    pub message: String,
}

/// A parameter count check shared by the devices' `from_dyr`.
pub fn expect_params(model: &str, p: &[f64], min: usize, max: usize) -> Result<(), ParamError> {
    if p.len() < min || p.len() > max {
        let want = if min == max {
            format!("{min}")
        } else {
            format!("{min} to {max}")
        };
        return Err(ParamError {
            message: format!(
                "{model} takes {want} parameters after the ID, the record has {}",
                p.len()
            ),
        });
    }
    Ok(())
}

/// An exciter, a stabiliser or a governor in a generator's slot.
pub trait SlotDevice {
    /// Model name as PSS/E spells it (`EXDC2`).
    fn model(&self) -> &'static str;

    /// Names of its states, in the order of its slice of the state vector (the grid prefixes the
    /// machine, `G1.`).
    fn state_names(&self) -> Vec<&'static str>;

    /// Number of states.
    fn state_count(&self) -> usize {
        self.state_names().len()
    }

    /// Sets its states `x` so that every derivative is zero and its output is `output0` (Efd0 for
    /// an exciter, Pm0 for a governor, 0 for a stabiliser) at the signals `s`, and its reference.
    fn initialise(
        &mut self,
        output0: f64,
        s: &MachineSignals,
        x: &mut [f64],
    ) -> Result<(), SlotInitError>;

    /// Its output (Efd, Vs, or a governor's mechanical power Pm: the grid turns it into the
    /// torque, Pm/ω as PSS/E or Pm as ANDES, [`crate::power::grid::Conventions`]) at states `x`
    /// and signals `s`.
    fn output(&self, x: &[f64], s: &MachineSignals) -> f64;

    /// `dx/dt` of its states.
    fn derivatives(&self, x: &[f64], s: &MachineSignals, dx: &mut [f64]);

    /// Holds states with non-windup limits inside them after an integrator step (the default:
    /// none).
    fn enforce_limits(&self, _x: &mut [f64]) {}
}
