//! The governors a generator's governor slot can hold, one enum over the slot governor models,
//! built from a `.dyr` record by its model name.

use super::hygov::Hygov;
use super::ieeeg1::Ieeeg1;
use super::slot::{MachineSignals, ParamError, SlotDevice, SlotInitError};
use super::tgov1::Tgov1;

/// A governor in a generator's slot.
#[derive(Debug, Clone, PartialEq)]
pub enum GovernorSlot {
    /// PSS/E TGOV1 ([`super::tgov1`]).
    Tgov1(Tgov1),
    /// IEEE type 1 steam governor ([`super::ieeeg1`]).
    Ieeeg1(Ieeeg1),
    /// PSS/E HYGOV hydro governor ([`super::hygov`]).
    Hygov(Hygov),
}

impl GovernorSlot {
    /// The governor models gridfmu has, as PSS/E spells them.
    pub const SUPPORTED: &[&str] = &["TGOV1", "IEEEG1", "HYGOV"];

    /// The governor of a record of model `model` (PSS/E's spelling, case-insensitive) with the
    /// parameters after the ID; `None` when `model` is not a governor gridfmu has.
    pub fn from_dyr(model: &str, params: &[f64]) -> Option<Result<Self, ParamError>> {
        Some(match model.to_ascii_uppercase().as_str() {
            "TGOV1" => Tgov1::from_dyr(params).map(Self::Tgov1),
            "IEEEG1" => Ieeeg1::from_dyr(params).map(Self::Ieeeg1),
            "HYGOV" => Hygov::from_dyr(params).map(Self::Hygov),
            _ => return None,
        })
    }

    fn device(&self) -> &dyn SlotDevice {
        match self {
            Self::Tgov1(d) => d,
            Self::Ieeeg1(d) => d,
            Self::Hygov(d) => d,
        }
    }

    fn device_mut(&mut self) -> &mut dyn SlotDevice {
        match self {
            Self::Tgov1(d) => d,
            Self::Ieeeg1(d) => d,
            Self::Hygov(d) => d,
        }
    }
}

impl SlotDevice for GovernorSlot {
    fn model(&self) -> &'static str {
        self.device().model()
    }

    fn state_names(&self) -> Vec<&'static str> {
        self.device().state_names()
    }

    fn state_count(&self) -> usize {
        self.device().state_count()
    }

    fn initialise(
        &mut self,
        tm0: f64,
        s: &MachineSignals,
        x: &mut [f64],
    ) -> Result<(), SlotInitError> {
        self.device_mut().initialise(tm0, s, x)
    }

    fn output(&self, x: &[f64], s: &MachineSignals) -> f64 {
        self.device().output(x, s)
    }

    fn derivatives(&self, x: &[f64], s: &MachineSignals, dx: &mut [f64]) {
        self.device().derivatives(x, s, dx)
    }

    fn enforce_limits(&self, x: &mut [f64]) {
        self.device().enforce_limits(x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn records_build_their_governor_and_others_are_not_governors() {
        let tgov1 = [0.05, 0.49, 33.0, 0.4, 2.1, 7.0, 0.0];
        let g = GovernorSlot::from_dyr("TGOV1", &tgov1).unwrap().unwrap();
        assert_eq!(g.model(), "TGOV1");
        assert_eq!(g.state_count(), 2);
        let ieeeg1 = [
            0.0, 0.0, 20.0, 0.1, 0.0, 0.2, 1.0, -1.0, 0.95, 0.0, 0.1, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
            0.3, 0.0, 8.72, 0.7, 0.0,
        ];
        let mut g = GovernorSlot::from_dyr("ieeeg1", &ieeeg1).unwrap().unwrap();
        assert_eq!(g.model(), "IEEEG1");
        let s = MachineSignals {
            omega: 1.0,
            ..MachineSignals::default()
        };
        let mut x = vec![0.0; g.state_count()];
        g.initialise(0.4, &s, &mut x).unwrap();
        assert!((g.output(&x, &s) - 0.4).abs() < 1e-12);
        let mut dx = vec![1.0; x.len()];
        g.derivatives(&x, &s, &mut dx);
        assert!(dx.iter().all(|d| d.abs() < 1e-12));
        assert!(
            GovernorSlot::from_dyr("TGOV1", &tgov1[..3])
                .unwrap()
                .is_err()
        );
        assert!(GovernorSlot::from_dyr("IEEEST", &[]).is_none());
        assert!(GovernorSlot::from_dyr("GAST", &[]).is_none());
        for m in GovernorSlot::SUPPORTED {
            assert!(GovernorSlot::from_dyr(m, &[]).is_some(), "{m}");
        }
    }
}
