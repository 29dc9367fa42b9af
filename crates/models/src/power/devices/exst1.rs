//! PSS/E EXST1: the IEEE 1981 type ST1 excitation system (a potential-source controlled-rectifier
//! exciter: the rectifier bridge is fed from the generator terminals), as a slot device.
//!
//! Sources: IEEE Committee Report, "Excitation system models for power system stability studies",
//! IEEE Trans. PAS-100 (1981), type ST1 (the diagram IEEE Std 421.5-1992 §7.1, ST1A, grew from,
//! without its UEL/OEL inputs and second lead-lag); the PSS/E Model Library's EXST1 data sheet
//! (record order TR VIMAX VIMIN TC TB KA TA VRMAX VRMIN KC KF TF, 12 values, as ANDES's
//! `andes/io/psse-dyr.yaml` maps it).
//!
//! ```text
//! VM:   TR·dVM/dt = VT − VM                          (TR = 0: VM = VT)
//!       VI = clamp(Vref − VM + VS − VF, VIMIN, VIMAX)
//! LL:   TB·dLL/dt = VI − LL,  y = LL + TC/TB·(VI − LL)  (TB = 0: y = VI)
//! VA:   TA·dVA/dt = KA·y − VA                         (TA = 0: VA = KA·y)
//!       EFD = clamp(VA, VT·VRMIN − KC·IFD, VT·VRMAX − KC·IFD)
//! XF:   TF·dXF/dt = EFD − XF,  VF = KF·(EFD − XF)/TF  (rate feedback sKF/(1 + sTF) of EFD)
//! ```
//!
//! - The output limiter follows the regulator lag (PSS/E draws it outside the block), so it is a
//!   plain clamp and VA has no non-windup limit; VA stays bounded by KA·VIMAX, and the output
//!   comes off the limit once VA has crossed back (after a few TA and TB).
//! - The field current IFD is `s.xadifd` (XadIfd, the machine model's field base), as PSS/E's
//!   EXST1 reads it.
//! - TA = 0 with KF > 0 would close an algebraic loop (EFD = f(VF(EFD))): refused by `from_dyr`.
//! - Differences from ANDES's EXST1 (`andes/models/exciter/exst1.py`), PSS/E followed: ANDES
//!   feeds the rate feedback from the regulator output before the limiter and its output limits
//!   are VRMAX − KC·IFD and VRMIN − KC·IFD without the factor VT; here the feedback is of EFD
//!   (after the limiter) and the limits carry VT, as in the IEEE ST1 diagram. The two agree
//!   whenever the limiter is inactive and VT = 1 at the limit.
//! - No speed multiplication (neither in PSS/E nor in ANDES).
//!
//! States, in order: `VM`, `LL`, `VA`, `XF`. All signals on the machine's MVA base.

use super::blocks;
use super::exciter_slot::{
    check_finite, check_nonneg, check_order, check_positive, init_error, param_error,
};
use super::slot::{self, MachineSignals, ParamError, SlotDevice, SlotInitError};

/// EXST1 parameters, in the order of the PSS/E `.dyr` record (pu on the machine base, s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Exst1Params {
    /// Voltage transducer time constant TR (s), ≥ 0.
    pub tr: f64,
    /// Upper limit of the voltage error VIMAX (pu).
    pub vimax: f64,
    /// Lower limit of the voltage error VIMIN (pu).
    pub vimin: f64,
    /// Lead-lag numerator TC (s), ≥ 0.
    pub tc: f64,
    /// Lead-lag denominator TB (s), ≥ 0.
    pub tb: f64,
    /// Regulator gain KA, > 0.
    pub ka: f64,
    /// Regulator time constant TA (s), ≥ 0 (> 0 if KF > 0).
    pub ta: f64,
    /// Output upper limit VRMAX (pu of VT).
    pub vrmax: f64,
    /// Output lower limit VRMIN (pu of VT).
    pub vrmin: f64,
    /// Rectifier loading factor KC, ≥ 0.
    pub kc: f64,
    /// Rate feedback gain KF, ≥ 0.
    pub kf: f64,
    /// Rate feedback time constant TF (s), ≥ 0 (> 0 if KF > 0).
    pub tf: f64,
}

const NAMES: [&str; 12] = [
    "TR", "VIMAX", "VIMIN", "TC", "TB", "KA", "TA", "VRMAX", "VRMIN", "KC", "KF", "TF",
];

const TR: usize = 0;
const LL: usize = 1;
const VA: usize = 2;
const XF: usize = 3;

impl Exst1Params {
    /// The parameters of a `.dyr` record (the values after the model name and ID).
    pub fn from_dyr(p: &[f64]) -> Result<Self, ParamError> {
        const M: &str = "EXST1";
        slot::expect_params(M, p, 12, 12)?;
        check_finite(M, &NAMES, p)?;
        let q = Self {
            tr: p[0],
            vimax: p[1],
            vimin: p[2],
            tc: p[3],
            tb: p[4],
            ka: p[5],
            ta: p[6],
            vrmax: p[7],
            vrmin: p[8],
            kc: p[9],
            kf: p[10],
            tf: p[11],
        };
        for (name, v) in [
            ("TR", q.tr),
            ("TC", q.tc),
            ("TB", q.tb),
            ("TA", q.ta),
            ("KC", q.kc),
            ("KF", q.kf),
            ("TF", q.tf),
        ] {
            check_nonneg(M, name, v)?;
        }
        check_positive(M, "KA", q.ka)?;
        check_order(M, "VIMIN", q.vimin, "VIMAX", q.vimax)?;
        check_order(M, "VRMIN", q.vrmin, "VRMAX", q.vrmax)?;
        if q.kf > 0.0 && q.tf == 0.0 {
            return Err(param_error(format!(
                "{M}: KF = {} with TF = 0 is a pure derivative feedback",
                q.kf
            )));
        }
        if q.kf > 0.0 && q.ta == 0.0 {
            return Err(param_error(format!(
                "{M}: KF = {} with TA = 0 closes an algebraic loop through the rate feedback",
                q.kf
            )));
        }
        Ok(q)
    }
}

/// The EXST1 exciter: its parameters and, after `initialise`, its Vref.
#[derive(Debug, Clone, PartialEq)]
pub struct Exst1 {
    /// Its `.dyr` parameters.
    pub params: Exst1Params,
    vref: f64,
}

impl Exst1 {
    /// The exciter of a `.dyr` record.
    pub fn from_dyr(p: &[f64]) -> Result<Self, ParamError> {
        Ok(Self {
            params: Exst1Params::from_dyr(p)?,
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

    /// The output limits (VT·VRMIN − KC·IFD, VT·VRMAX − KC·IFD) at the signals.
    pub fn efd_limits(&self, s: &MachineSignals) -> (f64, f64) {
        let p = &self.params;
        (
            s.vt * p.vrmin - p.kc * s.xadifd,
            s.vt * p.vrmax - p.kc * s.xadifd,
        )
    }

    /// (VI, y, EFD) at the states: EFD is a function of the states alone (TA > 0 when KF > 0).
    fn signals(&self, x: &[f64], s: &MachineSignals) -> (f64, f64, f64) {
        let p = &self.params;
        let vm = if p.tr > 0.0 { x[TR] } else { s.vt };
        let (lo, hi) = self.efd_limits(s);
        // With TA > 0, EFD = clamp(VA) needs no VF; with TA = 0, KF = 0 and VF = 0.
        let efd_of_state = x[VA].clamp(lo.min(hi), hi.max(lo));
        let vf = blocks::washout_out(x[XF], efd_of_state, p.kf, p.tf);
        let vi = (self.vref - vm + s.vs - vf).clamp(p.vimin, p.vimax);
        let y = blocks::lead_lag_out(x[LL], vi, p.tc, p.tb);
        let efd = blocks::lag_out(x[VA], y, p.ka, p.ta).clamp(lo.min(hi), hi.max(lo));
        (vi, y, efd)
    }
}

impl SlotDevice for Exst1 {
    fn model(&self) -> &'static str {
        "EXST1"
    }

    fn state_names(&self) -> Vec<&'static str> {
        vec!["VM", "LL", "VA", "XF"]
    }

    fn initialise(
        &mut self,
        efd0: f64,
        s: &MachineSignals,
        x: &mut [f64],
    ) -> Result<(), SlotInitError> {
        let p = self.params;
        let (lo, hi) = self.efd_limits(s);
        if !efd0.is_finite() {
            return Err(init_error("EXST1", format!("EFD0 = {efd0}")));
        }
        if efd0 > hi {
            return Err(init_error(
                "EXST1",
                format!(
                    "EFD0 = {efd0} above VT·VRMAX − KC·IFD = {} × {} − {} × {} = {hi}",
                    s.vt, p.vrmax, p.kc, s.xadifd
                ),
            ));
        }
        if efd0 < lo {
            return Err(init_error(
                "EXST1",
                format!(
                    "EFD0 = {efd0} below VT·VRMIN − KC·IFD = {} × {} − {} × {} = {lo}",
                    s.vt, p.vrmin, p.kc, s.xadifd
                ),
            ));
        }
        let vi0 = efd0 / p.ka;
        if vi0 > p.vimax || vi0 < p.vimin {
            return Err(init_error(
                "EXST1",
                format!(
                    "EFD0 = {efd0} needs VI0 = EFD0/KA = {vi0}, outside [VIMIN, VIMAX] = [{}, {}]",
                    p.vimin, p.vimax
                ),
            ));
        }
        x[TR] = s.vt;
        x[LL] = vi0;
        x[VA] = efd0;
        x[XF] = efd0;
        self.vref = vi0 + s.vt - s.vs;
        Ok(())
    }

    fn output(&self, x: &[f64], s: &MachineSignals) -> f64 {
        self.signals(x, s).2
    }

    fn derivatives(&self, x: &[f64], s: &MachineSignals, dx: &mut [f64]) {
        let p = &self.params;
        let (vi, y, efd) = self.signals(x, s);
        dx[TR] = blocks::lag_dx(x[TR], s.vt, 1.0, p.tr);
        dx[LL] = blocks::lead_lag_dx(x[LL], vi, p.tb);
        dx[VA] = blocks::lag_dx(x[VA], y, p.ka, p.ta);
        dx[XF] = blocks::washout_dx(x[XF], efd, p.tf);
    }
}

#[cfg(test)]
mod tests {
    use super::super::exciter_slot::test_support::{max_abs_derivative, simulate};
    use super::*;

    /// EXST1 of bus 2 in ANDES's `ieee14.dyr`.
    const IEEE14: [f64; 12] = [
        0.02, 99.0, -99.0, 0.0, 0.02, 50.0, 0.02, 9999.0, -9999.0, 0.0, 0.01, 1.0,
    ];

    fn signals() -> MachineSignals {
        MachineSignals {
            omega: 1.0,
            vt: 1.045,
            xadifd: 1.9,
            ..Default::default()
        }
    }

    fn initialised(p: &[f64], efd0: f64) -> (Exst1, Vec<f64>) {
        let mut d = Exst1::from_dyr(p).unwrap();
        let mut x = vec![0.0; 4];
        d.initialise(efd0, &signals(), &mut x).unwrap();
        (d, x)
    }

    #[test]
    fn the_ieee14_record_counts_12_and_initialises_to_a_steady_state() {
        let (d, x) = initialised(&IEEE14, 1.9);
        let s = signals();
        assert_eq!(d.params.tb, 0.02);
        assert_eq!(d.params.ka, 50.0);
        assert_eq!(d.params.tf, 1.0);
        assert!(max_abs_derivative(&d, &x, &s) < 1e-12);
        assert_eq!(d.output(&x, &s), 1.9);
        assert!((d.vref() - (1.045 + 1.9 / 50.0)).abs() < 1e-12);
    }

    #[test]
    fn initialise_agrees_with_andes_at_ieee14_generator_2() {
        // GENROU_2 of ieee14 after ANDES 2.0.0's TDS initialisation: EFD0 = 1.9709041251739947 at
        // VT = 1.0300000000000578, Vref0 = 1.0694180825035378.
        let mut d = Exst1::from_dyr(&IEEE14).unwrap();
        let s = MachineSignals {
            vt: 1.0300000000000578,
            xadifd: 1.9709041251739947,
            ..signals()
        };
        let mut x = [0.0; 4];
        d.initialise(1.9709041251739947, &s, &mut x).unwrap();
        assert!(
            (d.vref() - 1.0694180825035378).abs() < 1e-12,
            "{}",
            d.vref()
        );
    }

    #[test]
    fn a_vref_step_gives_the_closed_form_slope_and_final_value() {
        let (mut d, mut x) = initialised(&IEEE14, 1.9);
        let s = signals();
        let delta = 0.001;
        d.set_vref(d.vref() + delta);
        let mut dx = [0.0; 4];
        d.derivatives(&x, &s, &mut dx);
        // TC = 0: y does not jump; dLL/dt = Δ/TB = 0.05, dVA/dt = 0.
        assert!((dx[1] - delta / 0.02).abs() < 1e-12);
        assert_eq!(dx[2], 0.0);
        // Final value: VF = 0, ΔEFD = KA·Δ = 0.05.
        simulate(&d, &mut x, &s, 1e-4, 20.0);
        assert!(
            (d.output(&x, &s) - 1.95).abs() < 1e-7,
            "{}",
            d.output(&x, &s)
        );
    }

    #[test]
    fn the_output_limit_holds_and_releases() {
        // VRMAX = 3, KC = 0.1: the upper limit is 1.045·3 − 0.1·1.9 = 2.945.
        let mut p = IEEE14;
        (p[7], p[8], p[9]) = (3.0, -3.0, 0.1);
        let (mut d, mut x) = initialised(&p, 1.9);
        let s = signals();
        let v0 = d.vref();
        d.set_vref(v0 + 0.5);
        simulate(&d, &mut x, &s, 1e-4, 2.0);
        let hi = 1.045 * 3.0 - 0.1 * 1.9;
        assert!((d.output(&x, &s) - hi).abs() < 1e-12);
        // VA is bounded by KA·VI = 50·(0.5 + VI0), VI0 = 1.9/50 (no runaway: VF = 0 at the
        // limit), and the output comes off within a few TA.
        assert!(x[2] <= 50.0 * (0.5 + 1.9 / 50.0) + 1e-9, "VA = {}", x[2]);
        d.set_vref(v0 - 0.5);
        simulate(&d, &mut x, &s, 1e-4, 0.1);
        assert!(d.output(&x, &s) < hi - 0.5, "{}", d.output(&x, &s));
    }

    #[test]
    fn refusals_name_the_limit_and_the_value() {
        let mut p = IEEE14;
        p[1] = 0.01; // VIMAX = 0.01 < EFD0/KA = 0.038
        let mut d = Exst1::from_dyr(&p).unwrap();
        let e = d.initialise(1.9, &signals(), &mut [0.0; 4]).unwrap_err();
        assert!(e.message.contains("VIMAX"), "{}", e.message);
        assert!(
            Exst1::from_dyr(&IEEE14[..11])
                .unwrap_err()
                .message
                .contains("takes 12")
        );
        let mut p = IEEE14;
        p[6] = 0.0;
        assert!(
            Exst1::from_dyr(&p)
                .unwrap_err()
                .message
                .contains("algebraic loop")
        );
        let mut p = IEEE14;
        p[4] = -0.02;
        assert!(
            Exst1::from_dyr(&p)
                .unwrap_err()
                .message
                .contains("TB = -0.02")
        );
        let mut p = IEEE14;
        p[11] = f64::INFINITY;
        assert!(
            Exst1::from_dyr(&p)
                .unwrap_err()
                .message
                .contains("TF = inf")
        );
    }
}
