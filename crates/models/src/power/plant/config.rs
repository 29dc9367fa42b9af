//! The named controller configurations of docs/model.md §D2, applied to a case.
//!
//! | configuration | G4 | G2 | others |
//! |---|---|---|---|
//! | `none` (the paper's open loop) | `fixed` | `avr`, no PSS | `avr` + conventional PSS |
//! | `avr` | `avr`, no PSS | `avr`, no PSS | `avr` + conventional PSS |
//! | `manual` | `fixed` | `fixed` | `fixed` (no PSS anywhere) |
//! | `baseline` | `esac1a` (IEEE 421.5 AC1A sample data, TR = 0.02 s), no PSS | `avr` + IEEEST ([`baseline_ieeest`]) | `avr` + conventional PSS |
//! | `baseline-fmu` | `external_efd`, no PSS | `avr`, PSS `external` (the Vs input) | `avr` + conventional PSS |
//! | `enhanced` | `external_vc` + the supervised controller ([`Supplementary::enhanced`]) | `avr` + the PSS tuned with it | `avr` + conventional PSS |
//!
//! `baseline` is docs/model.md §D2's conventional comparison (G4 `external_efd` with an ESAC1A,
//! G2 `avr` with an IEEEST) with the ESAC1A run inside the plant (mode `esac1a`), so that it is
//! checked without a master. G4's ESAC1A data: the machine's own `esac1a` table if the case gives one, else the IEEE
//! sample data ([`crate::power::devices::esac1a::Esac1aParams::default`]).
//!
//! `baseline-fmu` is the plant side of `baseline` for co-simulation with `Ieee421Baseline.fmu`
//! ([`crate::fmus::ieee421_baseline`]): G4 reads its field voltage from the `G4.dEfd` input (the
//! FMU's ESAC1A), G2 its stabiliser signal from `G2.Vs` (the FMU's IEEEST). With both inputs at 0
//! it is the operating point of `baseline`, but open loop on G2's mode: it is not in
//! [`Configuration::ALL`] (run it closed with the baseline FMU).
//!
//! "Conventional PSS" is the lead-lag PSS the case gives the machine; when the case gives it none
//! (or another kind), [`conventional_pss`] (K = 20, Tw = 10 s, T1 = T3 = 0.15 s, T2 = T4 = 0.05 s,
//! ±0.1 pu: docs/model.md §D2 measured facts, §7 limits). "G4" and "G2" stand for the generators
//! of [`StudyGenerators`] (by default the paper's G4 and G2, docs/model.md §D2), found by their
//! generator number (`gen` of the machine table).
//!
//! The designed configurations (`vc`, `designed`, `design-b`) put the designed voltage controller on
//! G4 (`external_vc`) and, for `designed` and `design-b`, the designed PSS on G2 (on its AVR); `vc`
//! leaves G2 on its AVR without PSS. Without [`Supplementary`] data they describe the plant side of a
//! co-simulation: G4 `external_vc` reading its Vc input, G2 `avr` with its PSS outside (`external`,
//! the Vs input); with it ([`apply_supplementary`], `PlantConfig::supplementary`) the controllers run
//! inside the plant, linearised and integrated with it. The design pipeline
//! (`crate::control::design`) makes the data (`designed`: Design A, `design-b`: Design B).

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Serialize};

use crate::power::case::{
    Case, ExcitationMode, IeeestPss, LeadLagPss, LinearVoltageController, Pss,
};
use crate::power::devices::supervised_vc::SupervisedVcParams;

/// Which generators carry the study's controllers (docs/model.md §D2): the voltage controller
/// (and the baseline's ESAC1A) on `vc`, the PSS (and the baseline's IEEEST) on `pss`. The
/// default is the paper's choice, G4 and G2 (docs/model.md §P1, "Control task").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct StudyGenerators {
    /// Generator number of the voltage controller (G4 in the paper).
    pub vc: u32,
    /// Generator number of the PSS (G2 in the paper).
    pub pss: u32,
}

impl Default for StudyGenerators {
    fn default() -> Self {
        Self { vc: 4, pss: 2 }
    }
}

impl StudyGenerators {
    /// Whether these are the defaults (to leave them out of serialised configurations).
    pub fn is_default(&self) -> bool {
        *self == Self::default()
    }

    /// The role of generator `generator`.
    fn role(&self, generator: u32) -> Role {
        if generator == self.vc {
            Role::Vc
        } else if generator == self.pss {
            Role::Pss
        } else {
            Role::Other
        }
    }
}

/// What a generator carries in a configuration.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Role {
    /// The voltage controller's generator (G4).
    Vc,
    /// The PSS's generator (G2).
    Pss,
    /// Any other generator.
    Other,
}

/// The designed controllers of configurations `vc`, `designed` and `design-b`, to run inside the
/// plant.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Supplementary {
    /// Generator number carrying the voltage controller (G4 in the paper).
    pub vc_generator: u32,
    /// The voltage controller.
    pub voltage_controller: LinearVoltageController,
    /// Generator number carrying the PSS (G2 in the paper).
    pub pss_generator: u32,
    /// The PSS (paper Fig. 4; used by `designed`, `design-b` and `enhanced`, not by `vc`).
    pub pss: LeadLagPss,
    /// The controllers of `enhanced` (replacing `voltage_controller` and `pss` there). Not
    /// written when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub enhanced: Option<Enhanced>,
}

/// The controllers of configuration `enhanced` (docs/design.md, "The enhanced controller").
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Enhanced {
    /// The supervised voltage controller (on the voltage controller's generator).
    pub controller: SupervisedVcParams,
    /// The PSS tuned with it in the loop (on the PSS's generator).
    pub pss: LeadLagPss,
}

/// A named configuration of the generators' excitation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Configuration {
    /// The modes and PSSs exactly as written in the case file.
    AsCase,
    /// The paper's open loop.
    None,
    /// G2 and G4 on their AVRs without PSS.
    Avr,
    /// Every machine at fixed field voltage.
    Manual,
    /// The conventional comparison: G4 ESAC1A, G2 AVR + IEEEST.
    Baseline,
    /// The plant side of `baseline` for `Ieee421Baseline.fmu`: G4 `external_efd`, G2 `avr` with
    /// its PSS outside.
    BaselineFmu,
    /// The paper's "voltage controller only": G4 on the designed voltage controller, G2 AVR.
    Vc,
    /// Design A: the voltage controller on G4 and the PSS tuned with it in the loop on G2.
    Designed,
    /// Design B: the voltage controller on G4 and the PSS tuned before it, on G2.
    DesignB,
    /// Beyond the paper: the supervised minimax LQG controller with integral action and
    /// anti-windup on G4 (docs/design.md, "The enhanced controller"), the PSS tuned with it on G2.
    Enhanced,
}

impl Supplementary {
    /// The generators the designed controllers sit on.
    pub fn generators(&self) -> StudyGenerators {
        StudyGenerators {
            vc: self.vc_generator,
            pss: self.pss_generator,
        }
    }
}

impl Configuration {
    /// The CLI name.
    pub fn name(self) -> &'static str {
        match self {
            Self::AsCase => "case",
            Self::None => "none",
            Self::Avr => "avr",
            Self::Manual => "manual",
            Self::Baseline => "baseline",
            Self::BaselineFmu => "baseline-fmu",
            Self::Vc => "vc",
            Self::Designed => "designed",
            Self::DesignB => "design-b",
            Self::Enhanced => "enhanced",
        }
    }

    /// The configurations that need no design.
    pub const ALL: [Configuration; 4] = [Self::None, Self::Avr, Self::Manual, Self::Baseline];

    /// The configurations that carry designed controllers ([`Supplementary`]).
    pub const DESIGNED: [Configuration; 4] =
        [Self::Vc, Self::Designed, Self::DesignB, Self::Enhanced];

    /// Whether the configuration carries designed controllers.
    pub fn is_designed(self) -> bool {
        Self::DESIGNED.contains(&self)
    }
}

impl fmt::Display for Configuration {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Configuration {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "case" => Ok(Self::AsCase),
            "none" => Ok(Self::None),
            "avr" => Ok(Self::Avr),
            "manual" => Ok(Self::Manual),
            "baseline" => Ok(Self::Baseline),
            "baseline-fmu" => Ok(Self::BaselineFmu),
            "vc" => Ok(Self::Vc),
            "designed" => Ok(Self::Designed),
            "design-b" => Ok(Self::DesignB),
            "enhanced" => Ok(Self::Enhanced),
            other => Err(format!(
                "unknown configuration '{other}' (available: case, none, avr, manual, baseline, baseline-fmu, vc, designed, design-b, enhanced)"
            )),
        }
    }
}

/// The conventional lead-lag PSS of docs/model.md §D2.
pub fn conventional_pss() -> LeadLagPss {
    LeadLagPss {
        Kstab: 20.0,
        Tw: 10.0,
        T1: 0.15,
        T2: 0.05,
        T3: 0.15,
        T4: 0.05,
        VsMin: -0.1,
        VsMax: 0.1,
    }
}

/// G2's IEEEST in configuration `baseline` (docs/model.md §D2: no standard sample set exists;
/// tuned for G2 by the conventional method, phase compensation at the mode and a gain for ζ ≈ 0.15):
///
/// | parameter | value | how |
/// |---|---|---|
/// | A1..A6 | 0 (no filter) | the one-axis model has no torsional modes to filter |
/// | T1 = T3 | 0.247 s | two equal lead-lags centred at the mode, ω_m = 1/(T2·√α), α = T1/T2 = 3.37 |
/// | T2 = T4 | 0.0731 s | each giving half of the 65.7° lag of GEP at ω_m = 7.447 rad/s (sin(φ/2) = (α−1)/(α+1)) |
/// | T5 = T6 | 10 s | washout of the conventional PSS (passes 0.1–2 Hz unaltered) |
/// | KS | 6.5 | the gain that puts G2's mode at ζ = 0.150 (sweep: KS 5 → 0.133, 8 → 0.166, 10 → 0.191) |
/// | LSMIN, LSMAX | ∓0.1 pu | the conventional PSS's limits (docs/model.md §D7) |
///
/// Measured on `ne39-pai` (tests/power_plant_baseline.rs, `tune_g2_ieeest`): the open loop — the
/// `baseline` configuration with G2 on its AVR without PSS — has G2's mode at −0.193 ± j7.447
/// (ζ = 0.026, docs/model.md §D2's 7.45 rad/s and ζ ≈ 0.026). GEP(jω) = ΔTe2/ΔVs2 with every
/// rotor angle and speed held (Larsen & Swann's method; from the plant's finite-difference Jacobian,
/// the rows and columns of every δ and ω removed, B = ∂f/∂Vs2 by finite difference) has the phase
/// −65.7° at 7.447 rad/s (−32° at 2 rad/s, −74° at 12 rad/s); the two lead-lags give +66.6° there
/// ([`crate::power::devices::ieeest::transfer_function`]), the washout +0.8°. With KS = 6.5 G2's
/// mode moves to −1.198 ± j7.873 (ζ = 0.150). Every mode of `ne39-pai` `baseline` is then damped;
/// the least damped, −0.183 ± j9.146 (ζ = 0.020), is G4's own mode on its high-gain ESAC1A, which
/// the baseline gives no PSS (docs/model.md §D2 table).
pub fn baseline_ieeest() -> IeeestPss {
    IeeestPss {
        a1: 0.0,
        a2: 0.0,
        a3: 0.0,
        a4: 0.0,
        a5: 0.0,
        a6: 0.0,
        t1: 0.247,
        t2: 0.0731,
        t3: 0.247,
        t4: 0.0731,
        t5: 10.0,
        t6: 10.0,
        ks: 6.5,
        ls_min: -0.1,
        ls_max: 0.1,
    }
}

/// Set the excitation mode and PSS of every machine of `case` for `config`, with the study's
/// controllers on the generators `gens`.
pub fn apply_configuration(case: &mut Case, config: Configuration, gens: StudyGenerators) {
    if config == Configuration::AsCase {
        return;
    }
    for m in &mut case.machines {
        let conventional = match &m.pss {
            Pss::LeadLag(p) => Pss::LeadLag(p.clone()),
            _ => Pss::LeadLag(conventional_pss()),
        };
        let (mode, pss) = match (config, gens.role(m.generator)) {
            (Configuration::Manual, _) => (ExcitationMode::Fixed, Pss::None),
            (Configuration::None, Role::Vc) => (ExcitationMode::Fixed, Pss::None),
            (Configuration::None | Configuration::Avr, Role::Pss)
            | (Configuration::Avr, Role::Vc) => (ExcitationMode::Avr, Pss::None),
            (Configuration::Baseline, Role::Vc) => (ExcitationMode::Esac1a, Pss::None),
            (Configuration::Baseline, Role::Pss) => {
                (ExcitationMode::Avr, Pss::Ieeest(baseline_ieeest()))
            }
            (Configuration::BaselineFmu, Role::Vc) => (ExcitationMode::ExternalEfd, Pss::None),
            (Configuration::BaselineFmu, Role::Pss) => (ExcitationMode::Avr, Pss::External),
            (
                Configuration::Vc
                | Configuration::Designed
                | Configuration::DesignB
                | Configuration::Enhanced,
                Role::Vc,
            ) => (ExcitationMode::ExternalVc, Pss::None),
            (Configuration::Vc, Role::Pss) => (ExcitationMode::Avr, Pss::None),
            (
                Configuration::Designed | Configuration::DesignB | Configuration::Enhanced,
                Role::Pss,
            ) => (ExcitationMode::Avr, Pss::External),
            _ => (ExcitationMode::Avr, conventional),
        };
        m.excitation = mode;
        m.pss = pss;
        m.voltage_controller = None;
        m.supervised_vc = None;
    }
}

/// Install the designed controllers of `sup` for a designed configuration (after
/// [`apply_configuration`]): the voltage controller on `sup.vc_generator` (mode `external_vc`) and,
/// except for `vc`, the PSS on `sup.pss_generator` (mode `avr`). Other configurations: unchanged.
pub fn apply_supplementary(case: &mut Case, config: Configuration, sup: &Supplementary) {
    if !config.is_designed() {
        return;
    }
    for m in &mut case.machines {
        if m.generator == sup.vc_generator {
            m.excitation = ExcitationMode::ExternalVc;
            m.pss = Pss::None;
            // `enhanced` without its controllers is the plant side of a co-simulation (Vc input).
            if config == Configuration::Enhanced {
                m.supervised_vc = sup.enhanced.as_ref().map(|e| e.controller.clone());
            } else {
                m.voltage_controller = Some(sup.voltage_controller.clone());
            }
        } else if m.generator == sup.pss_generator {
            m.excitation = ExcitationMode::Avr;
            m.pss = match (config, &sup.enhanced) {
                (Configuration::Vc, _) => Pss::None,
                (Configuration::Enhanced, Some(e)) => Pss::LeadLag(e.pss.clone()),
                (Configuration::Enhanced, None) => Pss::External,
                _ => Pss::LeadLag(sup.pss.clone()),
            };
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::power::case::load_case;

    #[test]
    fn none_is_the_papers_open_loop() {
        let mut case = load_case("ne39-paper").expect("case");
        apply_configuration(&mut case, Configuration::None, StudyGenerators::default());
        for m in &case.machines {
            match m.generator {
                4 => assert_eq!((m.excitation, &m.pss), (ExcitationMode::Fixed, &Pss::None)),
                2 => assert_eq!((m.excitation, &m.pss), (ExcitationMode::Avr, &Pss::None)),
                _ => {
                    assert_eq!(m.excitation, ExcitationMode::Avr);
                    assert!(matches!(m.pss, Pss::LeadLag(_)));
                }
            }
        }
    }

    #[test]
    fn manual_and_avr() {
        let mut case = load_case("ne39-pai").expect("case");
        apply_configuration(&mut case, Configuration::Manual, StudyGenerators::default());
        assert!(
            case.machines
                .iter()
                .all(|m| m.excitation == ExcitationMode::Fixed && m.pss == Pss::None)
        );
        apply_configuration(&mut case, Configuration::Avr, StudyGenerators::default());
        let g4 = case.machines.iter().find(|m| m.generator == 4).expect("G4");
        assert_eq!((g4.excitation, &g4.pss), (ExcitationMode::Avr, &Pss::None));
        let g3 = case.machines.iter().find(|m| m.generator == 3).expect("G3");
        assert_eq!(g3.pss, Pss::LeadLag(conventional_pss()));
        assert_eq!("manual".parse::<Configuration>(), Ok(Configuration::Manual));
        assert_eq!("vc".parse::<Configuration>(), Ok(Configuration::Vc));
        assert_eq!(
            "design-b".parse::<Configuration>(),
            Ok(Configuration::DesignB)
        );
        assert!("design-c".parse::<Configuration>().is_err());
    }

    #[test]
    fn baseline_puts_esac1a_on_g4_and_ieeest_on_g2() {
        let mut case = load_case("ne39-paper").expect("case");
        apply_configuration(
            &mut case,
            Configuration::Baseline,
            StudyGenerators::default(),
        );
        for m in &case.machines {
            match m.generator {
                4 => assert_eq!((m.excitation, &m.pss), (ExcitationMode::Esac1a, &Pss::None)),
                2 => assert_eq!(
                    (m.excitation, &m.pss),
                    (ExcitationMode::Avr, &Pss::Ieeest(baseline_ieeest()))
                ),
                _ => {
                    assert_eq!(m.excitation, ExcitationMode::Avr);
                    assert!(matches!(m.pss, Pss::LeadLag(_)));
                }
            }
        }
        assert_eq!(
            "baseline".parse::<Configuration>(),
            Ok(Configuration::Baseline)
        );
        assert_eq!(Configuration::Baseline.to_string(), "baseline");
        let mut case = load_case("ne39-paper").expect("case");
        apply_configuration(
            &mut case,
            Configuration::BaselineFmu,
            StudyGenerators::default(),
        );
        for m in &case.machines {
            match m.generator {
                4 => assert_eq!(
                    (m.excitation, &m.pss),
                    (ExcitationMode::ExternalEfd, &Pss::None)
                ),
                2 => assert_eq!(
                    (m.excitation, &m.pss),
                    (ExcitationMode::Avr, &Pss::External)
                ),
                _ => assert!(matches!(m.pss, Pss::LeadLag(_))),
            }
        }
        assert_eq!(
            "baseline-fmu".parse::<Configuration>(),
            Ok(Configuration::BaselineFmu)
        );
        // The G2 set is a valid IEEEST.
        baseline_ieeest().validate().expect("valid IEEEST");
    }
}
