//! PSS/E SEXS: the simplified excitation system (a lead-lag and a limited first-order exciter,
//! no transducer), as a slot device.
//!
//! Sources: the PSS/E Model Library's SEXS data sheet (record order TA/TB TB K TE EMIN EMAX, 6
//! values, as ANDES's `andes/io/psse-dyr.yaml` maps it); the same structure is IEC 61970-302's
//! ExcSEXS. SEXS is not an IEEE Std 421.5 model.
//!
//! ```text
//!       u = Vref − VT + VS
//! LL:   TB·dLL/dt = u − LL,  y = LL + TA/TB·(u − LL)  (TA = (TA/TB)·TB; TB = 0: y = u)
//! EFD:  TE·dEFD/dt = K·y − EFD,  EMIN ≤ EFD ≤ EMAX    (non-windup; TE = 0: EFD = clamp(K·y))
//! ```
//!
//! - The record gives the ratio TA/TB, not TA: TA = (TA/TB)·TB.
//! - No speed multiplication (neither in PSS/E nor in ANDES's `sexs.py`), no difference from
//!   ANDES's diagram.
//!
//! States, in order: `LL`, `EFD`. All signals on the machine's MVA base.

use super::blocks;
use super::exciter_slot::{check_finite, check_nonneg, check_order, check_positive, init_error};
use super::slot::{self, MachineSignals, ParamError, SlotDevice, SlotInitError};

/// SEXS parameters, in the order of the PSS/E `.dyr` record (pu on the machine base, s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SexsParams {
    /// Ratio of the lead to the lag time constant TA/TB, ≥ 0.
    pub ta_tb: f64,
    /// Lag time constant TB (s), ≥ 0.
    pub tb: f64,
    /// Gain K, > 0.
    pub k: f64,
    /// Exciter time constant TE (s), ≥ 0.
    pub te: f64,
    /// Lower output limit EMIN (pu).
    pub emin: f64,
    /// Upper output limit EMAX (pu).
    pub emax: f64,
}

const NAMES: [&str; 6] = ["TA/TB", "TB", "K", "TE", "EMIN", "EMAX"];
const LL: usize = 0;
const EFD: usize = 1;

impl SexsParams {
    /// The parameters of a `.dyr` record (the values after the model name and ID).
    pub fn from_dyr(p: &[f64]) -> Result<Self, ParamError> {
        const M: &str = "SEXS";
        slot::expect_params(M, p, 6, 6)?;
        check_finite(M, &NAMES, p)?;
        let q = Self {
            ta_tb: p[0],
            tb: p[1],
            k: p[2],
            te: p[3],
            emin: p[4],
            emax: p[5],
        };
        check_nonneg(M, "TA/TB", q.ta_tb)?;
        check_nonneg(M, "TB", q.tb)?;
        check_nonneg(M, "TE", q.te)?;
        check_positive(M, "K", q.k)?;
        check_order(M, "EMIN", q.emin, "EMAX", q.emax)?;
        Ok(q)
    }

    /// The lead time constant TA = (TA/TB)·TB (s).
    pub fn ta(&self) -> f64 {
        self.ta_tb * self.tb
    }
}

/// The SEXS exciter: its parameters and, after `initialise`, its Vref.
#[derive(Debug, Clone, PartialEq)]
pub struct Sexs {
    /// Its `.dyr` parameters.
    pub params: SexsParams,
    vref: f64,
}

impl Sexs {
    /// The exciter of a `.dyr` record.
    pub fn from_dyr(p: &[f64]) -> Result<Self, ParamError> {
        Ok(Self {
            params: SexsParams::from_dyr(p)?,
            vref: 0.0,
        })
    }

    /// Voltage reference (set by `initialise`).
    pub fn vref(&self) -> f64 {
        self.vref
    }

    /// Sets the voltage reference.
    pub fn set_vref(&mut self, vref: f64) {
        self.vref = vref;
    }

    fn signals(&self, x: &[f64], s: &MachineSignals) -> (f64, f64) {
        let p = &self.params;
        let u = self.vref - s.vt + s.vs;
        (u, blocks::lead_lag_out(x[LL], u, p.ta(), p.tb))
    }
}

impl SlotDevice for Sexs {
    fn model(&self) -> &'static str {
        "SEXS"
    }

    fn state_names(&self) -> Vec<&'static str> {
        vec!["LL", "EFD"]
    }

    fn initialise(
        &mut self,
        efd0: f64,
        s: &MachineSignals,
        x: &mut [f64],
    ) -> Result<(), SlotInitError> {
        let p = self.params;
        if !efd0.is_finite() {
            return Err(init_error("SEXS", format!("EFD0 = {efd0}")));
        }
        if efd0 > p.emax {
            return Err(init_error(
                "SEXS",
                format!("EFD0 = {efd0} above EMAX = {}", p.emax),
            ));
        }
        if efd0 < p.emin {
            return Err(init_error(
                "SEXS",
                format!("EFD0 = {efd0} below EMIN = {}", p.emin),
            ));
        }
        let u0 = efd0 / p.k;
        x[LL] = u0;
        x[EFD] = efd0;
        self.vref = u0 + s.vt - s.vs;
        Ok(())
    }

    fn output(&self, x: &[f64], s: &MachineSignals) -> f64 {
        let p = &self.params;
        let (_, y) = self.signals(x, s);
        blocks::lag_nonwindup_out(x[EFD], y, p.k, p.te, p.emin, p.emax)
    }

    fn derivatives(&self, x: &[f64], s: &MachineSignals, dx: &mut [f64]) {
        let p = &self.params;
        let (u, y) = self.signals(x, s);
        dx[LL] = blocks::lead_lag_dx(x[LL], u, p.tb);
        dx[EFD] = blocks::lag_nonwindup_dx(x[EFD], y, p.k, p.te, p.emin, p.emax);
    }

    fn enforce_limits(&self, x: &mut [f64]) {
        let p = &self.params;
        if p.te > 0.0 {
            x[EFD] = x[EFD].clamp(p.emin, p.emax);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::exciter_slot::test_support::{max_abs_derivative, simulate};
    use super::*;

    /// SEXS of bus 5100 in ANDES's `nordic44/N44_BC.dyr`: TA/TB 0.05, TB 100, K 200, TE 0.5, EMIN 0,
    /// EMAX 4 (the record's second line).
    const WECC: [f64; 6] = [0.05, 100.0, 200.0, 0.5, 0.0, 4.0];

    fn signals() -> MachineSignals {
        MachineSignals {
            omega: 1.0,
            vt: 1.0,
            ..Default::default()
        }
    }

    #[test]
    fn initialise_is_a_steady_state() {
        let mut d = Sexs::from_dyr(&WECC).unwrap();
        let mut x = [0.0; 2];
        let s = signals();
        d.initialise(2.0, &s, &mut x).unwrap();
        assert!(max_abs_derivative(&d, &x, &s) < 1e-12);
        assert_eq!(d.output(&x, &s), 2.0);
        assert!((d.vref() - (1.0 + 2.0 / 200.0)).abs() < 1e-15);
    }

    #[test]
    fn a_vref_step_gives_the_lead_slope_and_the_gain() {
        let mut d = Sexs::from_dyr(&WECC).unwrap();
        let mut x = [0.0; 2];
        let s = signals();
        d.initialise(2.0, &s, &mut x).unwrap();
        let delta = 1e-4;
        d.set_vref(d.vref() + delta);
        let mut dx = [0.0; 2];
        d.derivatives(&x, &s, &mut dx);
        // y jumps by TA/TB·Δ: dEFD/dt = K·0.05·Δ/TE = 200·0.05·1e-4/0.5 = 2e-3.
        assert!((dx[1] - 2e-3).abs() < 1e-12);
        // After the lead-lag has settled (TB = 100 s): ΔEFD = K·Δ = 0.02.
        simulate(&d, &mut x, &s, 1e-2, 3000.0);
        assert!(
            (d.output(&x, &s) - 2.02).abs() < 1e-9,
            "{}",
            d.output(&x, &s)
        );
    }

    #[test]
    fn the_output_limit_holds_and_releases() {
        let mut d = Sexs::from_dyr(&WECC).unwrap();
        let mut x = [0.0; 2];
        let s = signals();
        d.initialise(2.0, &s, &mut x).unwrap();
        let v0 = d.vref();
        d.set_vref(v0 + 1.0);
        simulate(&d, &mut x, &s, 1e-3, 3.0);
        assert_eq!(x[1], 4.0);
        d.set_vref(v0 - 1.0);
        let mut dx = [0.0; 2];
        d.derivatives(&x, &s, &mut dx);
        assert!(dx[1] < 0.0);
        simulate(&d, &mut x, &s, 1e-3, 0.2);
        assert!(d.output(&x, &s) < 3.0);
    }

    #[test]
    fn refusals_name_the_limit_and_the_value() {
        let mut d = Sexs::from_dyr(&WECC).unwrap();
        let e = d.initialise(4.5, &signals(), &mut [0.0; 2]).unwrap_err();
        assert!(e.message.contains("EMAX = 4"), "{}", e.message);
        assert!(
            Sexs::from_dyr(&WECC[..5])
                .unwrap_err()
                .message
                .contains("takes 6")
        );
        assert!(
            Sexs::from_dyr(&[0.05, -1.0, 200.0, 0.5, 0.0, 4.0])
                .unwrap_err()
                .message
                .contains("TB = -1")
        );
        assert!(
            Sexs::from_dyr(&[0.05, 1.0, 200.0, 0.5, 4.0, 0.0])
                .unwrap_err()
                .message
                .contains("EMIN = 4")
        );
    }
}
