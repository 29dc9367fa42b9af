//! PLACEHOLDER until the stabiliser models land (branch stabilisers): the stabiliser slot of an imported grid's generators.

use crate::power::devices::slot::{MachineSignals, ParamError, SlotDevice, SlotInitError};

/// Stabiliser models gridfmu runs.
pub const SUPPORTED: &[&str] = &[];

/// A stabiliser in a generator's slot.
#[derive(Debug, Clone, PartialEq)]
pub enum StabiliserSlot {}

impl StabiliserSlot {
    /// The stabiliser of a `.dyr` record (None: not a stabiliser model gridfmu has).
    pub fn from_dyr(_model: &str, _params: &[f64]) -> Option<Result<Self, ParamError>> {
        None
    }
}

impl SlotDevice for StabiliserSlot {
    fn model(&self) -> &'static str {
        match *self {}
    }
    fn state_names(&self) -> Vec<&'static str> {
        match *self {}
    }
    fn initialise(&mut self, _o: f64, _s: &MachineSignals, _x: &mut [f64]) -> Result<(), SlotInitError> {
        match *self {}
    }
    fn output(&self, _x: &[f64], _s: &MachineSignals) -> f64 {
        match *self {}
    }
    fn derivatives(&self, _x: &[f64], _s: &MachineSignals, _dx: &mut [f64]) {
        match *self {}
    }
}
