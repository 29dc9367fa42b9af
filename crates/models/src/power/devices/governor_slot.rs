//! PLACEHOLDER until the governor models land (branch governors): the governor slot of an imported grid's generators.

use crate::power::devices::slot::{MachineSignals, ParamError, SlotDevice, SlotInitError};

/// Governor models gridfmu runs.
pub const SUPPORTED: &[&str] = &[];

/// A governor in a generator's slot.
#[derive(Debug, Clone, PartialEq)]
pub enum GovernorSlot {}

impl GovernorSlot {
    /// The governor of a `.dyr` record (None: not a governor model gridfmu has).
    pub fn from_dyr(_model: &str, _params: &[f64]) -> Option<Result<Self, ParamError>> {
        None
    }
}

impl SlotDevice for GovernorSlot {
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
