//! The stabilisers a generator's stabiliser slot can hold, one enum over the slot stabiliser
//! models built from a `.dyr` record by its model name, and what they share: PSS/E's input signal
//! codes ([`PssInput`]) and the terminal-voltage cut-off ([`cut_off`]).
//!
//! PSS/E's input codes (PSS/E Model Library, IEEEST and ST2CUT; the same list in ANDES's
//! `andes/models/pss/ieeest.py`): 1 rotor speed deviation, 2 bus frequency deviation, 3 generator
//! electrical power on the machine MVA base, 4 generator accelerating power, 5 bus voltage, 6 the
//! derivative of the bus voltage (ST2CUT also 0: input unused). The codes that read a bus (2, 5,
//! 6) read the remote bus of the record's IB when it is not 0.
//!
//! What gridfmu supplies ([`MachineSignals`]): 1 as `ω − 1`; 2 as `bus_frequency_deviation`; 3
//! as `pe`; 4 as `PMECH − PELEC = tm·ω − pe` (PSS/E's accelerating power; ANDES uses `tm − tm0`,
//! the change of mechanical power on its system base, instead); 5 as `vt`, the machine's terminal
//! bus. Code 6 (no signal of dV/dt) and a remote bus for codes 2 and 5 (the signals are the
//! machine's own) are refused by the records' `from_dyr`, naming the code or the bus.

use super::dyr_check;
use super::ieeest_dyr::IeeestSlot;
use super::slot::{MachineSignals, ParamError, SlotDevice, SlotInitError};
use super::st2cut::St2cut;

/// A stabiliser input signal gridfmu can supply (PSS/E's input codes 1–5).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PssInput {
    /// 1: rotor speed deviation ω − 1 (pu).
    Speed,
    /// 2: bus frequency deviation (pu).
    BusFrequency,
    /// 3: electrical power Pe (pu on the machine base).
    ElectricalPower,
    /// 4: accelerating power PMECH − PELEC (pu on the machine base).
    AcceleratingPower,
    /// 5: bus voltage magnitude (pu).
    BusVoltage,
}

impl PssInput {
    /// The input of code `code` (the record's parameter `code_name`) read at the bus `bus`
    /// (parameter `bus_name`, 0: the machine's own): `None` for code 0 (no input), an error for a
    /// code gridfmu cannot supply.
    pub fn from_code(
        model: &str,
        code_name: &str,
        code: f64,
        bus_name: &str,
        bus: f64,
    ) -> Result<Option<Self>, ParamError> {
        let c = dyr_check::integer(model, code_name, code)?;
        let b = dyr_check::integer(model, bus_name, bus)?;
        if b < 0 {
            return Err(dyr_check::error(
                model,
                format!("{bus_name} = {b} is not a bus number"),
            ));
        }
        let input = match c {
            0 => return Ok(None),
            1 => Self::Speed,
            2 => Self::BusFrequency,
            3 => Self::ElectricalPower,
            4 => Self::AcceleratingPower,
            5 => Self::BusVoltage,
            6 => {
                return Err(dyr_check::error(
                    model,
                    format!(
                        "{code_name} = 6 (derivative of the bus voltage): gridfmu supplies no \
                         such signal"
                    ),
                ));
            }
            _ => {
                return Err(dyr_check::error(
                    model,
                    format!("{code_name} = {c} is not an input code (1 to 6)"),
                ));
            }
        };
        if b != 0 && matches!(input, Self::BusFrequency | Self::BusVoltage) {
            return Err(dyr_check::error(
                model,
                format!(
                    "{code_name} = {c} at the remote bus {bus_name} = {b}: gridfmu supplies the \
                     machine's own bus only (set {bus_name} = 0)"
                ),
            ));
        }
        Ok(Some(input))
    }

    /// Its value at the signals `s`.
    pub fn value(self, s: &MachineSignals) -> f64 {
        match self {
            Self::Speed => s.omega - 1.0,
            Self::BusFrequency => s.bus_frequency_deviation,
            Self::ElectricalPower => s.pe,
            Self::AcceleratingPower => s.tm * s.omega - s.pe,
            Self::BusVoltage => s.vt,
        }
    }
}

/// The cut-off of PSS/E's stabilisers: `vss` while `vt` lies within
/// `[reference + vcl, reference + vcu]`, 0 outside; a limit of 0 is no limit.
pub fn cut_off(vss: f64, vt: f64, vcu: f64, vcl: f64, reference: f64) -> f64 {
    if (vcu != 0.0 && vt > reference + vcu) || (vcl != 0.0 && vt < reference + vcl) {
        0.0
    } else {
        vss
    }
}

/// A stabiliser in a generator's slot.
#[derive(Debug, Clone, PartialEq)]
pub enum StabiliserSlot {
    /// PSS/E IEEEST ([`super::ieeest_dyr`]).
    Ieeest(IeeestSlot),
    /// PSS/E ST2CUT ([`super::st2cut`]).
    St2cut(St2cut),
}

impl StabiliserSlot {
    /// The stabiliser models gridfmu has, as PSS/E spells them.
    pub const SUPPORTED: &[&str] = &["IEEEST", "ST2CUT"];

    /// The stabiliser of a record of model `model` (PSS/E's spelling, case-insensitive) with the
    /// parameters after the ID; `None` when `model` is not a stabiliser gridfmu has.
    pub fn from_dyr(model: &str, params: &[f64]) -> Option<Result<Self, ParamError>> {
        Some(match model.to_ascii_uppercase().as_str() {
            "IEEEST" => IeeestSlot::from_dyr(params).map(Self::Ieeest),
            "ST2CUT" => St2cut::from_dyr(params).map(Self::St2cut),
            _ => return None,
        })
    }

    fn device(&self) -> &dyn SlotDevice {
        match self {
            Self::Ieeest(d) => d,
            Self::St2cut(d) => d,
        }
    }

    fn device_mut(&mut self) -> &mut dyn SlotDevice {
        match self {
            Self::Ieeest(d) => d,
            Self::St2cut(d) => d,
        }
    }
}

impl SlotDevice for StabiliserSlot {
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
        vs0: f64,
        s: &MachineSignals,
        x: &mut [f64],
    ) -> Result<(), SlotInitError> {
        self.device_mut().initialise(vs0, s, x)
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
    fn input_codes_give_their_signals_or_a_named_error() {
        let s = MachineSignals {
            omega: 1.002,
            pe: 0.7,
            tm: 0.75,
            vt: 1.03,
            bus_frequency_deviation: 0.001,
            ..MachineSignals::default()
        };
        let v = |c: f64| {
            PssInput::from_code("X", "ICS", c, "IB", 0.0)
                .unwrap()
                .unwrap()
                .value(&s)
        };
        assert!((v(1.0) - 0.002).abs() < 1e-15);
        assert_eq!(v(2.0), 0.001);
        assert_eq!(v(3.0), 0.7);
        assert!((v(4.0) - (0.75 * 1.002 - 0.7)).abs() < 1e-15);
        assert_eq!(v(5.0), 1.03);
        assert_eq!(PssInput::from_code("X", "M1", 0.0, "IB", 0.0), Ok(None));
        let e = |c: f64, b: f64| {
            PssInput::from_code("X", "ICS", c, "IB", b)
                .unwrap_err()
                .message
        };
        assert!(e(6.0, 0.0).contains("ICS = 6 (derivative"));
        assert!(e(7.0, 0.0).contains("ICS = 7 is not"));
        assert!(e(1.5, 0.0).contains("ICS = 1.5 must be an integer"));
        assert!(e(5.0, 12.0).contains("remote bus IB = 12"));
        assert!(e(2.0, 12.0).contains("IB = 12"));
        // Codes that read the machine ignore IB, as PSS/E does.
        assert!(PssInput::from_code("X", "ICS", 3.0, "IB", 12.0).is_ok());
    }

    #[test]
    fn the_cut_off_opens_outside_its_band_and_zero_limits_are_none() {
        assert_eq!(cut_off(0.05, 1.0, 0.0, 0.0, 0.0), 0.05);
        assert_eq!(cut_off(0.05, 1.2, 1.1, 0.9, 0.0), 0.0);
        assert_eq!(cut_off(0.05, 0.8, 1.1, 0.9, 0.0), 0.0);
        assert_eq!(cut_off(0.05, 1.05, 1.1, 0.9, 0.0), 0.05);
        assert_eq!(cut_off(0.05, 1.05, 0.1, -0.1, 1.0), 0.05);
        assert_eq!(cut_off(0.05, 1.15, 0.1, -0.1, 1.0), 0.0);
        assert_eq!(cut_off(0.05, 1.15, 0.1, 0.0, 1.02), 0.0);
    }

    #[test]
    fn records_build_their_stabiliser_and_others_are_not_stabilisers() {
        let ieeest = [
            3.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.75, 1.0, 4.2, -2.0, 0.1, -0.1,
            0.0, 0.0,
        ];
        let st2cut = [
            1.0, 0.0, 0.0, 0.0, 10.0, 0.0, 0.0, 0.0, 3.0, 3.0, 0.15, 0.05, 0.15, 0.05, 0.15, 0.05,
            0.05, -0.05, 0.0, 0.0,
        ];
        let s = MachineSignals {
            omega: 1.0,
            pe: 0.8,
            vt: 1.01,
            ..MachineSignals::default()
        };
        for (m, p) in [("IEEEST", &ieeest[..]), ("st2cut", &st2cut[..])] {
            let mut d = StabiliserSlot::from_dyr(m, p).unwrap().unwrap();
            assert_eq!(d.model(), m.to_ascii_uppercase());
            let mut x = vec![f64::NAN; d.state_count()];
            d.initialise(0.0, &s, &mut x).unwrap();
            assert_eq!(d.output(&x, &s), 0.0);
            let mut dx = vec![1.0; x.len()];
            d.derivatives(&x, &s, &mut dx);
            assert!(dx.iter().all(|v| v.abs() < 1e-12), "{m}: {dx:?}");
            let e = d.initialise(0.01, &s, &mut x).unwrap_err();
            assert!(e.message.contains("Vs0 = 0.01"), "{e}");
        }
        assert!(
            StabiliserSlot::from_dyr("IEEEST", &ieeest[..5])
                .unwrap()
                .is_err()
        );
        assert!(StabiliserSlot::from_dyr("TGOV1", &[]).is_none());
        for m in StabiliserSlot::SUPPORTED {
            assert!(StabiliserSlot::from_dyr(m, &[]).is_some(), "{m}");
        }
    }
}
