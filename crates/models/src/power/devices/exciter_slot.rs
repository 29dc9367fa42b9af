//! The PSS/E exciters gridfmu has as slot devices, one enum over them: [`ExciterSlot`] is built
//! from a `.dyr` record's model name and parameters ([`ExciterSlot::from_dyr`]) and delegates
//! [`SlotDevice`] to its variant. The models, each in its own file, are
//! [`exdc2`](super::exdc2), [`ieeex1`](super::ieeex1), [`ieeet1`](super::ieeet1),
//! [`exst1`](super::exst1), [`esst3a`](super::esst3a), [`sexs`](super::sexs),
//! [`esdc1a`](super::esdc1a), [`esdc2a`](super::esdc2a), [`esst4b`](super::esst4b) and
//! [`esac1a`](super::esac1a) (the 39-bus baseline's exciter, read from a `.dyr` record too).
//!
//! Also here: the parameter checks the models' `from_dyr` share (their messages name the model,
//! the parameter and its value).

use super::esac1a::Esac1a;
use super::esdc1a::Esdc1a;
use super::esdc2a::Esdc2a;
use super::esst3a::Esst3a;
use super::esst4b::Esst4b;
use super::exdc2::Exdc2;
use super::exst1::Exst1;
use super::ieeet1::Ieeet1;
use super::ieeex1::Ieeex1;
use super::sexs::Sexs;
use super::slot::{MachineSignals, ParamError, SlotDevice, SlotInitError};

/// An exciter in a generator's slot.
#[derive(Debug, Clone, PartialEq)]
pub enum ExciterSlot {
    /// IEEE 1981 type DC2 (PSS/E EXDC2).
    Exdc2(Exdc2),
    /// IEEE 1981 type ST1 (PSS/E EXST1).
    Exst1(Exst1),
    /// IEEE Std 421.5 type ST3A (PSS/E ESST3A).
    Esst3a(Esst3a),
    /// Simplified excitation system (PSS/E SEXS).
    Sexs(Sexs),
    /// IEEE 1979 type 1 / DC1 (PSS/E IEEEX1).
    Ieeex1(Ieeex1),
    /// IEEE 1968 type 1 (PSS/E IEEET1).
    Ieeet1(Ieeet1),
    /// IEEE Std 421.5-2005 type DC1A (PSS/E ESDC1A).
    Esdc1a(Esdc1a),
    /// IEEE Std 421.5-2005 type DC2A (PSS/E ESDC2A).
    Esdc2a(Esdc2a),
    /// IEEE Std 421.5-2005 type ST4B (PSS/E ESST4B).
    Esst4b(Esst4b),
    /// IEEE Std 421.5-2005 type AC1A (PSS/E ESAC1A).
    Esac1a(Esac1a),
}

impl ExciterSlot {
    /// The PSS/E model names gridfmu has, as a `.dyr` file spells them.
    pub const SUPPORTED: &'static [&'static str] = &[
        "EXDC2", "EXST1", "ESST3A", "SEXS", "IEEEX1", "IEEET1", "ESDC1A", "ESDC2A", "ESST4B",
        "ESAC1A",
    ];

    /// The exciter of a `.dyr` record: `None` if `model` (case and surrounding blanks ignored) is
    /// not an exciter gridfmu has, else the device or why its parameters are wrong.
    pub fn from_dyr(model: &str, params: &[f64]) -> Option<Result<Self, ParamError>> {
        let name = model.trim().to_ascii_uppercase();
        Some(match name.as_str() {
            "EXDC2" => Exdc2::from_dyr(params).map(Self::Exdc2),
            "EXST1" => Exst1::from_dyr(params).map(Self::Exst1),
            "ESST3A" => Esst3a::from_dyr(params).map(Self::Esst3a),
            "SEXS" => Sexs::from_dyr(params).map(Self::Sexs),
            "IEEEX1" => Ieeex1::from_dyr(params).map(Self::Ieeex1),
            "IEEET1" => Ieeet1::from_dyr(params).map(Self::Ieeet1),
            "ESDC1A" => Esdc1a::from_dyr(params).map(Self::Esdc1a),
            "ESDC2A" => Esdc2a::from_dyr(params).map(Self::Esdc2a),
            "ESST4B" => Esst4b::from_dyr(params).map(Self::Esst4b),
            "ESAC1A" => Esac1a::from_dyr(params).map(Self::Esac1a),
            _ => return None,
        })
    }

    fn inner(&self) -> &dyn SlotDevice {
        match self {
            Self::Exdc2(d) => d,
            Self::Exst1(d) => d,
            Self::Esst3a(d) => d,
            Self::Sexs(d) => d,
            Self::Ieeex1(d) => d,
            Self::Ieeet1(d) => d,
            Self::Esdc1a(d) => d,
            Self::Esdc2a(d) => d,
            Self::Esst4b(d) => d,
            Self::Esac1a(d) => d,
        }
    }

    fn inner_mut(&mut self) -> &mut dyn SlotDevice {
        match self {
            Self::Exdc2(d) => d,
            Self::Exst1(d) => d,
            Self::Esst3a(d) => d,
            Self::Sexs(d) => d,
            Self::Ieeex1(d) => d,
            Self::Ieeet1(d) => d,
            Self::Esdc1a(d) => d,
            Self::Esdc2a(d) => d,
            Self::Esst4b(d) => d,
            Self::Esac1a(d) => d,
        }
    }

    /// The voltage reference (set by `initialise`).
    pub fn vref(&self) -> f64 {
        match self {
            Self::Exdc2(d) => d.vref(),
            Self::Exst1(d) => d.vref(),
            Self::Esst3a(d) => d.vref(),
            Self::Sexs(d) => d.vref(),
            Self::Ieeex1(d) => d.vref(),
            Self::Ieeet1(d) => d.vref(),
            Self::Esdc1a(d) => d.vref(),
            Self::Esdc2a(d) => d.vref(),
            Self::Esst4b(d) => d.vref(),
            Self::Esac1a(d) => d.vref(),
        }
    }

    /// Sets the voltage reference (a setpoint change).
    pub fn set_vref(&mut self, vref: f64) {
        match self {
            Self::Exdc2(d) => d.set_vref(vref),
            Self::Exst1(d) => d.set_vref(vref),
            Self::Esst3a(d) => d.set_vref(vref),
            Self::Sexs(d) => d.set_vref(vref),
            Self::Ieeex1(d) => d.set_vref(vref),
            Self::Ieeet1(d) => d.set_vref(vref),
            Self::Esdc1a(d) => d.set_vref(vref),
            Self::Esdc2a(d) => d.set_vref(vref),
            Self::Esst4b(d) => d.set_vref(vref),
            Self::Esac1a(d) => d.set_vref(vref),
        }
    }
}

impl SlotDevice for ExciterSlot {
    fn model(&self) -> &'static str {
        self.inner().model()
    }

    fn state_names(&self) -> Vec<&'static str> {
        self.inner().state_names()
    }

    fn initialise(
        &mut self,
        output0: f64,
        s: &MachineSignals,
        x: &mut [f64],
    ) -> Result<(), SlotInitError> {
        self.inner_mut().initialise(output0, s, x)
    }

    fn output(&self, x: &[f64], s: &MachineSignals) -> f64 {
        self.inner().output(x, s)
    }

    fn derivatives(&self, x: &[f64], s: &MachineSignals, dx: &mut [f64]) {
        self.inner().derivatives(x, s, dx)
    }

    fn enforce_limits(&self, x: &mut [f64]) {
        self.inner().enforce_limits(x)
    }
}

/// A parameter error with its message.
pub(crate) fn param_error(message: String) -> ParamError {
    ParamError { message }
}

/// Every value of `p` finite; the error names the first that is not (`names` in record order).
pub(crate) fn check_finite(model: &str, names: &[&str], p: &[f64]) -> Result<(), ParamError> {
    for (name, v) in names.iter().zip(p) {
        if !v.is_finite() {
            return Err(param_error(format!(
                "{model} parameter {name} = {v} is not finite"
            )));
        }
    }
    Ok(())
}

/// `v ≥ 0` (time constants, gains that cannot be negative).
pub(crate) fn check_nonneg(model: &str, name: &str, v: f64) -> Result<(), ParamError> {
    if v < 0.0 {
        return Err(param_error(format!(
            "{model} parameter {name} = {v} must be ≥ 0"
        )));
    }
    Ok(())
}

/// `v > 0`.
pub(crate) fn check_positive(model: &str, name: &str, v: f64) -> Result<(), ParamError> {
    if v <= 0.0 {
        return Err(param_error(format!(
            "{model} parameter {name} = {v} must be > 0"
        )));
    }
    Ok(())
}

/// A lower limit not above its upper limit.
pub(crate) fn check_order(
    model: &str,
    lo_name: &str,
    lo: f64,
    hi_name: &str,
    hi: f64,
) -> Result<(), ParamError> {
    if lo > hi {
        return Err(param_error(format!(
            "{model} limits {lo_name} = {lo} above {hi_name} = {hi}"
        )));
    }
    Ok(())
}

/// An initialisation error of `model`.
pub(crate) fn init_error(model: &'static str, message: String) -> SlotInitError {
    SlotInitError { model, message }
}

/// Helpers of the exciters' tests.
#[cfg(test)]
pub(crate) mod test_support {
    use super::super::slot::{MachineSignals, SlotDevice};

    /// Largest |dx/dt| at `x`.
    pub(crate) fn max_abs_derivative(d: &dyn SlotDevice, x: &[f64], s: &MachineSignals) -> f64 {
        let mut dx = vec![0.0; x.len()];
        d.derivatives(x, s, &mut dx);
        dx.iter().fold(0.0_f64, |m, v| m.max(v.abs()))
    }

    /// Classical RK4 with the signals `s` held, `enforce_limits` after each step.
    pub(crate) fn simulate(d: &dyn SlotDevice, x: &mut [f64], s: &MachineSignals, dt: f64, t: f64) {
        let n = x.len();
        let steps = (t / dt).round() as usize;
        let (mut k1, mut k2, mut k3, mut k4) =
            (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        let mut xt = vec![0.0; n];
        for _ in 0..steps {
            d.derivatives(x, s, &mut k1);
            for j in 0..n {
                xt[j] = x[j] + 0.5 * dt * k1[j];
            }
            d.derivatives(&xt, s, &mut k2);
            for j in 0..n {
                xt[j] = x[j] + 0.5 * dt * k2[j];
            }
            d.derivatives(&xt, s, &mut k3);
            for j in 0..n {
                xt[j] = x[j] + dt * k3[j];
            }
            d.derivatives(&xt, s, &mut k4);
            for j in 0..n {
                x[j] += dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
            }
            d.enforce_limits(x);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_supported_name_builds_and_others_are_none() {
        let kundur_exdc2 = [
            0.02, 20.0, 0.02, 1.0, 1.0, 5.2, -4.16, 1.0, 0.83, 0.0754, 1.246, 0.0, 0.0, 0.0, 1.0,
            1.0,
        ];
        let e = ExciterSlot::from_dyr("EXDC2 ", &kundur_exdc2)
            .unwrap()
            .unwrap();
        assert_eq!(e.model(), "EXDC2");
        assert_eq!(e.state_count(), 5);
        assert!(ExciterSlot::from_dyr("GENROU", &[]).is_none());
        assert!(ExciterSlot::from_dyr("exdc2", &[1.0]).unwrap().is_err());
        for name in ExciterSlot::SUPPORTED {
            // Every supported name is recognised (the count error proves it reached the model).
            let r = ExciterSlot::from_dyr(name, &[]).expect("supported");
            assert!(r.unwrap_err().message.contains(name), "{name}");
        }
    }

    #[test]
    fn the_andes_records_build_with_their_state_counts() {
        let cases: [(&str, &[f64], usize); 3] = [
            (
                "EXDC2",
                &[
                    0.02, 20.0, 0.02, 1.0, 1.0, 5.2, -4.16, 1.0, 0.83, 0.0754, 1.246, 0.0, 0.0,
                    0.0, 1.0, 1.0,
                ],
                5,
            ),
            (
                "ESST3A",
                &[
                    0.02, 0.2, -0.2, 8.0, 1.0, 5.0, 20.0, 0.0, 99.0, -99.0, 1.0, 3.67, 0.435, 5.48,
                    0.01, 0.0098, 3.86, 3.33, 0.4, 99.0, 0.0,
                ],
                4,
            ),
            (
                "EXST1",
                &[
                    0.02, 99.0, -99.0, 0.0, 0.02, 50.0, 0.02, 9999.0, -9999.0, 0.0, 0.01, 1.0,
                ],
                4,
            ),
        ];
        for (name, p, n) in cases {
            let e = ExciterSlot::from_dyr(name, p).unwrap().unwrap();
            assert_eq!((e.model(), e.state_count()), (name, n));
            // One value more or less is refused.
            assert!(ExciterSlot::from_dyr(name, &p[1..]).unwrap().is_err());
        }
    }

    #[test]
    fn the_enum_delegates_initialise_output_and_derivatives() {
        let exst1 = [
            0.02, 99.0, -99.0, 0.0, 0.02, 50.0, 0.02, 9999.0, -9999.0, 0.0, 0.01, 1.0,
        ];
        let mut e = ExciterSlot::from_dyr("EXST1", &exst1).unwrap().unwrap();
        let s = MachineSignals {
            vt: 1.02,
            xadifd: 1.7,
            omega: 1.0,
            ..Default::default()
        };
        let mut x = vec![0.0; e.state_count()];
        e.initialise(1.7, &s, &mut x).unwrap();
        assert!((e.output(&x, &s) - 1.7).abs() < 1e-12);
        assert!(test_support::max_abs_derivative(&e, &x, &s) < 1e-12);
        let v0 = e.vref();
        e.set_vref(v0 + 0.01);
        assert!(test_support::max_abs_derivative(&e, &x, &s) > 0.1);
    }
}
