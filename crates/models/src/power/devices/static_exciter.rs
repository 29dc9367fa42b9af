//! Static exciter with its terminal-voltage transducer, in the four excitation modes of
//! docs/model.md §D2, working on deviations from the operating point.
//!
//! ```text
//! dVtr/dt = (Vt − Vtr) / Tr                                 (docs/model.md §P2, transducer)
//! fixed:        Efd = Efd0
//! avr:          Efd = clamp(Efd0 + Ka·(Vtr0 − Vtr + Vs))      (proportional static AVR)
//! external_vc:  Efd = clamp(Efd0 + Ka·(Vc + Vs))              (paper eq 4: Efd = Ka·(Vc + Vpss))
//! external_efd: Efd = Efd0 + dEfd                             (a whole exciter outside the plant)
//! ```
//!
//! (Mode `esac1a` is not a static exciter: the plant runs [`super::esac1a`] for it; this module's
//! [`field_voltage`] returns its operating-point value Efd0 + dEfd.)
//!
//! `clamp` limits Efd to Efd_min ≤ Efd ≤ Efd_max of the case. A static exciter has no dynamics of its own besides
//! the transducer, so the limit is a plain output clamp. In `external_efd` the outside exciter (e.g.
//! ESAC1A) applies its own limits, and `fixed` is the operating-point value itself: neither is
//! clamped here. Paper eq (4) writes Efd = Ka·(Vc + Vpss) for deviations; the plant keeps Efd0 so
//! that its inputs are 0 at the operating point (docs/model.md §D2, coupling signals).

use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};

use super::{Device, Initialised};

/// Static exciter and terminal-voltage transducer (docs/model.md §P2, eq 4).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Exciter {
    /// Gain Ka (pu/pu).
    pub ka: f64,
    /// Transducer time constant Tr (s).
    pub tr: f64,
    /// Lower field-voltage limit (pu).
    pub efd_min: f64,
    /// Upper field-voltage limit (pu).
    pub efd_max: f64,
}
/// How a generator's field voltage is made (docs/model.md §D2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ExcitationMode {
    /// Efd = Efd0 (manual excitation).
    Fixed,
    /// Efd = Efd0 + Ka·(Vtr0 − Vtr + Vs).
    Avr,
    /// Efd = Efd0 + Ka·(Vc + Vs), Vc an input (paper eq 4).
    ExternalVc,
    /// Efd = Efd0 + dEfd, dEfd an input.
    ExternalEfd,
    /// IEEE Std 421.5 ESAC1A exciter run inside the plant ([`crate::power::devices::esac1a`], the
    /// machine's `esac1a` data): Efd = VE·FEX(KC·IFD/VE) + dEfd, Vs (internal PSS + input) at its
    /// summing junction; Vc is not used.
    Esac1a,
}

/// Operating-point values the exciter holds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExciterOperatingPoint {
    /// Field voltage at the operating point (pu).
    pub efd0: f64,
    /// Transducer output at the operating point (= Vt0) (pu).
    pub vtr0: f64,
}

/// Signals entering the exciter, all deviations (0 at the operating point) except `vtr`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ExciterInputs {
    /// Transducer output Vtr (pu).
    pub vtr: f64,
    /// Supplementary voltage-controller signal Vc (pu) (`external_vc`).
    pub vc: f64,
    /// Stabiliser signal Vs (pu) (`avr`, `external_vc`).
    pub vs: f64,
    /// Field-voltage deviation dEfd (pu) (`external_efd`).
    pub d_efd: f64,
}

/// Whether the regulator output sits on a limit.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LimitState {
    /// Within Efd_min ≤ Efd ≤ Efd_max.
    Free,
    /// Clamped at Efd_min.
    AtMin,
    /// Clamped at Efd_max.
    AtMax,
}

/// Field voltage and limiter state for the given mode and inputs.
pub fn field_voltage(
    mode: ExcitationMode,
    exciter: &Exciter,
    op: &ExciterOperatingPoint,
    u: &ExciterInputs,
) -> (f64, LimitState) {
    match mode {
        ExcitationMode::Fixed => (op.efd0, LimitState::Free),
        ExcitationMode::Avr => clamp(op.efd0 + exciter.ka * (op.vtr0 - u.vtr + u.vs), exciter),
        ExcitationMode::ExternalVc => clamp(op.efd0 + exciter.ka * (u.vc + u.vs), exciter),
        ExcitationMode::ExternalEfd => (op.efd0 + u.d_efd, LimitState::Free),
        // Not a static exciter: the plant evaluates the ESAC1A from its own states
        // (devices::esac1a); at its operating point it gives Efd0, plus dEfd, unclamped here.
        ExcitationMode::Esac1a => (op.efd0 + u.d_efd, LimitState::Free),
    }
}

/// Clamp a regulator output to Efd_min ≤ Efd ≤ Efd_max.
pub fn clamp(efd: f64, exciter: &Exciter) -> (f64, LimitState) {
    if efd > exciter.efd_max {
        (exciter.efd_max, LimitState::AtMax)
    } else if efd < exciter.efd_min {
        (exciter.efd_min, LimitState::AtMin)
    } else {
        (efd, LimitState::Free)
    }
}

/// Transducer derivative dVtr/dt = (Vt − Vtr)/Tr.
pub fn transducer_derivative(exciter: &Exciter, vt: f64, vtr: f64) -> f64 {
    (vt - vtr) / exciter.tr
}

/// Whether the operating point lies strictly inside the limits (a regulated machine needs it).
pub fn operating_point_within_limits(exciter: &Exciter, efd0: f64) -> bool {
    efd0 > exciter.efd_min && efd0 < exciter.efd_max
}

/// The static exciter with its transducer as a plant device ([`Device`]): one state, Vtr.
#[derive(Debug, Clone, PartialEq)]
pub struct StaticExciter {
    /// Constants.
    pub exciter: Exciter,
    /// Excitation mode.
    pub mode: ExcitationMode,
    /// The operating point it holds.
    pub op: ExciterOperatingPoint,
}

/// The static exciter's data: its constants and the mode it runs in.
#[derive(Debug, Clone, PartialEq)]
pub struct StaticExciterParams {
    /// Constants.
    pub exciter: Exciter,
    /// Excitation mode.
    pub mode: ExcitationMode,
}

/// Why a static exciter cannot hold its operating point.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StaticExciterError {
    /// A regulated machine (modes `avr`, `external_vc`) needs Efd0 strictly inside the limits.
    #[error("Efd0 = {efd0:.3} pu lies outside Efd_min..Efd_max")]
    FieldVoltageOutsideLimits {
        /// Field voltage at the operating point (pu).
        efd0: f64,
    },
}

impl StaticExciter {
    /// Field voltage for the transducer output `u.vtr` and the other inputs ([`field_voltage`]).
    #[inline]
    pub fn output(&self, u: &ExciterInputs) -> f64 {
        field_voltage(self.mode, &self.exciter, &self.op, u).0
    }
}

impl Device for StaticExciter {
    type Params = StaticExciterParams;
    type OperatingPoint = ExciterOperatingPoint;
    /// Terminal voltage magnitude Vt (pu).
    type Inputs = f64;
    type Error = StaticExciterError;

    /// Vtr0 = Vt0; in modes `avr` and `external_vc` Efd0 must lie inside the limits.
    fn initialise(
        params: StaticExciterParams,
        at: &ExciterOperatingPoint,
    ) -> Result<Initialised<Self>, StaticExciterError> {
        let regulated = matches!(
            params.mode,
            ExcitationMode::Avr | ExcitationMode::ExternalVc
        );
        if regulated && !operating_point_within_limits(&params.exciter, at.efd0) {
            return Err(StaticExciterError::FieldVoltageOutsideLimits { efd0: at.efd0 });
        }
        Ok(Initialised {
            device: Self {
                exciter: params.exciter,
                mode: params.mode,
                op: *at,
            },
            x0: vec![at.vtr0],
        })
    }

    fn state_names(&self) -> Vec<String> {
        vec!["Vtr".to_string()]
    }

    fn state_count(&self) -> usize {
        1
    }

    #[inline]
    fn derivatives(&self, x: &[f64], vt: &f64, dx: &mut [f64]) {
        dx[0] = transducer_derivative(&self.exciter, *vt, x[0]);
    }

    fn jacobian(&self, _x: &[f64], _vt: &f64) -> Option<DMatrix<f64>> {
        Some(DMatrix::from_element(1, 1, -1.0 / self.exciter.tr))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn exciter() -> Exciter {
        // The case defaults (ne39-*.toml): Ka = 50, Tr = 0.02 s, Efd in [−7, 7].
        Exciter {
            ka: 50.0,
            tr: 0.02,
            efd_min: -7.0,
            efd_max: 7.0,
        }
    }

    const OP: ExciterOperatingPoint = ExciterOperatingPoint {
        efd0: 1.8,
        vtr0: 1.0,
    };

    #[test]
    fn every_mode_gives_efd0_at_the_operating_point() {
        let u = ExciterInputs {
            vtr: OP.vtr0,
            ..ExciterInputs::default()
        };
        for mode in [
            ExcitationMode::Fixed,
            ExcitationMode::Avr,
            ExcitationMode::ExternalVc,
            ExcitationMode::ExternalEfd,
        ] {
            let (efd, lim) = field_voltage(mode, &exciter(), &OP, &u);
            assert_eq!(efd, 1.8, "{mode:?}");
            assert_eq!(lim, LimitState::Free);
        }
    }

    #[test]
    fn avr_is_proportional_to_the_voltage_error_plus_vs() {
        let u = ExciterInputs {
            vtr: 0.99,
            vs: 0.002,
            ..ExciterInputs::default()
        };
        let (efd, _) = field_voltage(ExcitationMode::Avr, &exciter(), &OP, &u);
        assert!((efd - (1.8 + 50.0 * (0.01 + 0.002))).abs() < 1e-12);
        // Vc and dEfd do not act in this mode.
        let v = ExciterInputs {
            vc: 1.0,
            d_efd: 1.0,
            ..u
        };
        assert_eq!(
            field_voltage(ExcitationMode::Avr, &exciter(), &OP, &v).0,
            efd
        );
    }

    #[test]
    fn external_vc_follows_paper_eq_4_and_ignores_vtr() {
        let u = ExciterInputs {
            vtr: 0.5,
            vc: 0.01,
            vs: -0.004,
            d_efd: 3.0,
        };
        let (efd, _) = field_voltage(ExcitationMode::ExternalVc, &exciter(), &OP, &u);
        assert!((efd - (1.8 + 50.0 * 0.006)).abs() < 1e-12);
    }

    #[test]
    fn limits_clamp_the_regulated_modes_only() {
        let deep_dip = ExciterInputs {
            vtr: 0.2,
            ..ExciterInputs::default()
        };
        assert_eq!(
            field_voltage(ExcitationMode::Avr, &exciter(), &OP, &deep_dip),
            (7.0, LimitState::AtMax)
        );
        let swell = ExciterInputs {
            vtr: 1.3,
            ..ExciterInputs::default()
        };
        assert_eq!(
            field_voltage(ExcitationMode::Avr, &exciter(), &OP, &swell),
            (-7.0, LimitState::AtMin)
        );
        let big = ExciterInputs {
            d_efd: 10.0,
            ..ExciterInputs::default()
        };
        assert_eq!(
            field_voltage(ExcitationMode::ExternalEfd, &exciter(), &OP, &big).0,
            11.8
        );
        assert!(operating_point_within_limits(&exciter(), 1.8));
        assert!(!operating_point_within_limits(&exciter(), 7.5));
    }

    #[test]
    fn transducer_is_a_first_order_lag() {
        assert!((transducer_derivative(&exciter(), 1.0, 0.98) - 1.0).abs() < 1e-12);
        assert_eq!(transducer_derivative(&exciter(), 1.0, 1.0), 0.0);
    }

    #[test]
    fn device_holds_vt0_and_refuses_an_efd0_beyond_the_limits_when_regulated() {
        let params = |mode| StaticExciterParams {
            exciter: exciter(),
            mode,
        };
        let init = StaticExciter::initialise(params(ExcitationMode::Avr), &OP).expect("inside");
        assert_eq!(init.x0, vec![1.0]);
        let mut dx = [1.0];
        init.device.derivatives(&init.x0, &OP.vtr0, &mut dx);
        assert_eq!(dx, [0.0]);
        let j = init.device.jacobian(&[0.9], &1.0).expect("analytic");
        let fd = crate::power::devices::finite_difference_jacobian(&init.device, &[0.9], &1.0);
        assert!((j - fd).amax() < 1e-6);
        let beyond = ExciterOperatingPoint { efd0: 7.5, ..OP };
        for mode in [ExcitationMode::Avr, ExcitationMode::ExternalVc] {
            assert_eq!(
                StaticExciter::initialise(params(mode), &beyond).err(),
                Some(StaticExciterError::FieldVoltageOutsideLimits { efd0: 7.5 })
            );
        }
        assert!(StaticExciter::initialise(params(ExcitationMode::Fixed), &beyond).is_ok());
    }
}
