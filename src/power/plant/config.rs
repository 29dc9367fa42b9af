//! The named controller configurations of reconstruction.md §2, applied to a case.
//!
//! | configuration | G4 | G2 | others |
//! |---|---|---|---|
//! | `none` (the paper's open loop) | `fixed` | `avr`, no PSS | `avr` + conventional PSS |
//! | `avr` | `avr`, no PSS | `avr`, no PSS | `avr` + conventional PSS |
//! | `manual` | `fixed` | `fixed` | `fixed` (no PSS anywhere) |
//!
//! "Conventional PSS" is the lead-lag PSS the case gives the machine; when the case gives it none
//! (or another kind), [`conventional_pss`] (K = 20, Tw = 10 s, T1 = T3 = 0.15 s, T2 = T4 = 0.05 s,
//! ±0.1 pu: reconstruction.md §2 measured facts, §7 limits). G2 and G4 are found by their generator
//! number (`gen` of the machine table). The designed configurations (`vc`, `designed`, `design-b`,
//! `baseline`) belong to the design issue and are not offered here.

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Serialize};

use crate::power::case::{Case, ExcitationMode, LeadLagPss, Pss};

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
}

impl Configuration {
    /// The CLI name.
    pub fn name(self) -> &'static str {
        match self {
            Self::AsCase => "case",
            Self::None => "none",
            Self::Avr => "avr",
            Self::Manual => "manual",
        }
    }

    /// The configurations offered by this module.
    pub const ALL: [Configuration; 3] = [Self::None, Self::Avr, Self::Manual];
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
            other => Err(format!(
                "unknown configuration '{other}' (available here: case, none, avr, manual)"
            )),
        }
    }
}

/// The conventional lead-lag PSS of reconstruction.md §2.
pub fn conventional_pss() -> LeadLagPss {
    LeadLagPss {
        k: 20.0,
        tw: 10.0,
        t1: 0.15,
        t2: 0.05,
        t3: 0.15,
        t4: 0.05,
        vs_min: -0.1,
        vs_max: 0.1,
    }
}

/// Set the excitation mode and PSS of every machine of `case` for `config`.
pub fn apply_configuration(case: &mut Case, config: Configuration) {
    if config == Configuration::AsCase {
        return;
    }
    for m in &mut case.machines {
        let conventional = match &m.pss {
            Pss::LeadLag(p) => Pss::LeadLag(p.clone()),
            _ => Pss::LeadLag(conventional_pss()),
        };
        let (mode, pss) = match (config, m.generator) {
            (Configuration::Manual, _) => (ExcitationMode::Fixed, Pss::None),
            (Configuration::None, 4) => (ExcitationMode::Fixed, Pss::None),
            (Configuration::None | Configuration::Avr, 2) | (Configuration::Avr, 4) => {
                (ExcitationMode::Avr, Pss::None)
            }
            _ => (ExcitationMode::Avr, conventional),
        };
        m.excitation = mode;
        m.pss = pss;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::power::case::load_case;

    #[test]
    fn none_is_the_papers_open_loop() {
        let mut case = load_case("ne39-paper").expect("case");
        apply_configuration(&mut case, Configuration::None);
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
        apply_configuration(&mut case, Configuration::Manual);
        assert!(
            case.machines
                .iter()
                .all(|m| m.excitation == ExcitationMode::Fixed && m.pss == Pss::None)
        );
        apply_configuration(&mut case, Configuration::Avr);
        let g4 = case.machines.iter().find(|m| m.generator == 4).expect("G4");
        assert_eq!((g4.excitation, &g4.pss), (ExcitationMode::Avr, &Pss::None));
        let g3 = case.machines.iter().find(|m| m.generator == 3).expect("G3");
        assert_eq!(g3.pss, Pss::LeadLag(conventional_pss()));
        assert_eq!("manual".parse::<Configuration>(), Ok(Configuration::Manual));
        assert!("vc".parse::<Configuration>().is_err());
    }
}
