//! PLACEHOLDER until the exciter models land (branch exciters): the exciter slot of an imported grid's generators.

use crate::power::devices::slot::{MachineSignals, ParamError, SlotDevice, SlotInitError};

/// Exciter models gridfmu runs.
pub const SUPPORTED: &[&str] = &[];

/// A exciter in a generator's slot.
#[derive(Debug, Clone, PartialEq)]
pub enum ExciterSlot {}

impl ExciterSlot {
    /// The exciter of a `.dyr` record (None: not a exciter model gridfmu has).
    pub fn from_dyr(_model: &str, _params: &[f64]) -> Option<Result<Self, ParamError>> {
        None
    }
}

impl SlotDevice for ExciterSlot {
    fn model(&self) -> &'static str {
        match *self {}
    }
    fn state_names(&self) -> Vec<&'static str> {
        match *self {}
    }
    fn initialise(
        &mut self,
        _o: f64,
        _s: &MachineSignals,
        _x: &mut [f64],
    ) -> Result<(), SlotInitError> {
        match *self {}
    }
    fn output(&self, _x: &[f64], _s: &MachineSignals) -> f64 {
        match *self {}
    }
    fn derivatives(&self, _x: &[f64], _s: &MachineSignals, _dx: &mut [f64]) {
        match *self {}
    }
}
