//! The conventional power system stabiliser of the paper (Hossain et al. 2013, Fig. 4):
//! `Vs = Kstab · sTw/(1+sTw) · (1+sT1)/(1+sT2) · (1+sT3)/(1+sT4) · Δω`, with output limits,
//! as a state-space system (washout, then two lead-lag stages).

use super::lti::StateSpace;
use crate::numeric::math;
use nalgebra::{DMatrix, DVector};

pub use crate::power::devices::lead_lag_pss::{LeadLagPss, PssError};

/// The unlimited linear part of the PSS as a state-space system (3 states).
pub fn state_space(p: &LeadLagPss) -> Result<StateSpace, PssError> {
    p.validate()?;
    // Washout sTw/(1+sTw): x' = (u − x)/Tw, y = u − x.
    let washout = first_order(p.Tw, -1.0, 1.0);
    // (1+sTa)/(1+sTb): x' = (u − x)/Tb, y = (Ta/Tb)·u + (1 − Ta/Tb)·x.
    let lead_lag = |ta: f64, tb: f64| first_order(tb, 1.0 - ta / tb, ta / tb);
    Ok(washout
        .then(&lead_lag(p.T1, p.T2))
        .then(&lead_lag(p.T3, p.T4))
        .then(&StateSpace::gain(p.Kstab)))
}

/// The PSS constants as a design file writes them: the paper's symbols as keys (`Kstab`, `Tw`,
/// `T1`…`T4`, `VsMin`, `VsMax`; docs/model.md §Product), for `#[serde(with = "design_names")]`.
pub mod design_names {
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    use super::LeadLagPss;

    #[derive(Serialize, Deserialize)]
    #[allow(non_snake_case)]
    struct Keys {
        Kstab: f64,
        Tw: f64,
        T1: f64,
        T2: f64,
        T3: f64,
        T4: f64,
        VsMin: f64,
        VsMax: f64,
    }

    /// Write with the design file's keys.
    pub fn serialize<S: Serializer>(p: &LeadLagPss, s: S) -> Result<S::Ok, S::Error> {
        Keys {
            Kstab: p.Kstab,
            Tw: p.Tw,
            T1: p.T1,
            T2: p.T2,
            T3: p.T3,
            T4: p.T4,
            VsMin: p.VsMin,
            VsMax: p.VsMax,
        }
        .serialize(s)
    }

    /// Read with the design file's keys.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<LeadLagPss, D::Error> {
        let k = Keys::deserialize(d)?;
        Ok(LeadLagPss {
            Kstab: k.Kstab,
            Tw: k.Tw,
            T1: k.T1,
            T2: k.T2,
            T3: k.T3,
            T4: k.T4,
            VsMin: k.VsMin,
            VsMax: k.VsMax,
        })
    }
}

/// x' = (u − x)/t, y = c·x + d·u.
fn first_order(t: f64, c: f64, d: f64) -> StateSpace {
    StateSpace {
        a: DMatrix::from_element(1, 1, -1.0 / t),
        b: DVector::from_element(1, 1.0 / t),
        c: DVector::from_element(1, c),
        d,
    }
}

/// The closed-form unit-step response of the unlimited PSS, by partial fractions (distinct lag
/// time constants): an independent check of the state-space form.
pub fn step_response(p: &LeadLagPss, t: f64) -> f64 {
    // Y(s) = K·Tw·(1+sT1)(1+sT3) / [(1+sTw)(1+sT2)(1+sT4)]; residue at s = −1/Ti.
    let lags = [p.Tw, p.T2, p.T4];
    let mut y = 0.0;
    for (i, &ti) in lags.iter().enumerate() {
        let s = -1.0 / ti;
        let num = p.Kstab * p.Tw * (1.0 + s * p.T1) * (1.0 + s * p.T3);
        let mut den = ti; // d/ds (1 + s·Ti) at the pole
        for (j, &tj) in lags.iter().enumerate() {
            if j != i {
                den *= 1.0 + s * tj;
            }
        }
        y += num / den * math::exp(s * t);
    }
    y
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn state_space_matches_closed_form_step() {
        let p = LeadLagPss::default();
        let ss = state_space(&p).unwrap();
        assert_eq!(ss.order(), 3);
        let h = 1e-3;
        let d = ss.zoh(h);
        let mut x = DVector::zeros(3);
        let mut tmp = DVector::zeros(3);
        let mut max_err: f64 = 0.0;
        for k in 1..=3000 {
            d.advance(&mut x, 1.0, &mut tmp);
            let y = ss.c.dot(&x) + ss.d;
            max_err = max_err.max((y - step_response(&p, k as f64 * h)).abs());
        }
        assert!(max_err < 1e-12, "max error {max_err}");
        // At t = 0+ the response is the high-frequency gain K·(T1/T2)·(T3/T4).
        assert_relative_eq!(
            step_response(&p, 0.0),
            p.Kstab * p.T1 / p.T2 * p.T3 / p.T4,
            max_relative = 1e-12
        );
    }

    #[test]
    fn rejects_improper_and_nonsense() {
        let p = LeadLagPss {
            T2: 0.0,
            ..Default::default()
        };
        assert!(matches!(
            p.validate(),
            Err(PssError::Invalid { name: "T2", .. })
        ));
        let p = LeadLagPss {
            VsMin: 0.2,
            ..Default::default()
        };
        assert!(p.validate().is_err());
    }
}
