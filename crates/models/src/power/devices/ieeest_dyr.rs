//! IEEEST stabiliser of a `.dyr` record, a slot device ([`SlotDevice`]) over the equations of
//! [`super::ieeest`] (the 39-bus plant's IEEEST, unchanged).
//!
//! Sources: IEEE Std 421.5 (the IEEEST of its 1981 and 1992 editions, PSS1A's general filter);
//! the PSS/E Model Library, IEEEST (record `IBUS 'IEEEST' ID ICS IB A1 A2 A3 A4 A5 A6 T1 T2 T3 T4
//! T5 T6 KS LSMAX LSMIN VCU VCL`); the order and names checked against ANDES's PSS/E mapping
//! (`andes/io/psse-dyr.yaml`, where ICS is `MODE` and IB `BUSR`) and its model
//! (`andes/models/pss/ieeest.py`). With the input u of code ICS
//! ([`super::stabiliser_slot::PssInput`]):
//!
//! ```text
//! VSS = (1 + A5·s + A6·s²)/((1 + A1·s + A2·s²)(1 + A3·s + A4·s²)) · (1 + sT1)/(1 + sT2)
//!       · (1 + sT3)/(1 + sT4) · KS · sT5/(1 + sT6) · u,       clamped to [LSMIN, LSMAX]
//! Vs  = VSS while VCL ≤ Vt ≤ VCU, 0 outside (VCU = 0 or VCL = 0: that side unlimited)
//! ```
//!
//! These are [`super::ieeest`]'s equations (its realisation: the filter in controllable
//! canonical form, the lead-lags, the washout; blocks with zero time constants have no state),
//! fed here with the absolute input u rather than Δω. At the steady input u0 every block rests
//! at u0 (the filter's first state, the lead-lags' and the washout's states), so the washout
//! gives 0: Vs = 0 with every derivative zero. The output limit is a clamp with no state behind
//! it (nothing to wind up). VCU and VCL compare the terminal voltage with absolute levels, as in
//! PSS/E's diagram.
//!
//! Differences from ANDES, which the integrator can measure:
//! - **code 4, accelerating power**: PSS/E's PMECH − PELEC on the machine base (here `tm·ω −
//!   pe`); ANDES reads `tm − tm0`, the change of mechanical power, on its system base.
//! - **code 3, electrical power**: both on the machine base (ANDES divides its system-base `te`
//!   by Sn/Sb); ANDES's `te` is the air-gap torque, here `pe` is the terminal power.
//! - **cut-off voltage**: ANDES compares the voltage of the bus (or IB) with VCU/VCL; here the
//!   machine's terminal voltage `vt` (the same where the machine sits on its bus).

use super::dyr_check;
use super::ieeest::{self, IeeestParams};
use super::slot::{self, MachineSignals, ParamError, SlotDevice, SlotInitError};
use super::stabiliser_slot::{PssInput, cut_off};

/// The model name.
pub const MODEL: &str = "IEEEST";

/// Number of parameters of the record after the ID.
pub const PARAMS: usize = 19;

const NAMES: [&str; PARAMS] = [
    "ICS", "IB", "A1", "A2", "A3", "A4", "A5", "A6", "T1", "T2", "T3", "T4", "T5", "T6", "KS",
    "LSMAX", "LSMIN", "VCU", "VCL",
];

/// IEEEST parameters in the order of the `.dyr` record.
#[derive(Debug, Clone, PartialEq)]
pub struct IeeestRecord {
    /// Input code ICS (1–5 supplied).
    pub ics: f64,
    /// Remote bus IB (0: the machine's own).
    pub ib: f64,
    /// Filter coefficients A1..A6 (s, s², s, s², s, s²).
    pub a: [f64; 6],
    /// Time constants T1..T6 (s).
    pub t: [f64; 6],
    /// Gain KS.
    pub ks: f64,
    /// Upper output limit LSMAX (pu).
    pub lsmax: f64,
    /// Lower output limit LSMIN (pu).
    pub lsmin: f64,
    /// Upper cut-off voltage VCU (pu; 0: none).
    pub vcu: f64,
    /// Lower cut-off voltage VCL (pu; 0: none).
    pub vcl: f64,
}

impl IeeestRecord {
    /// The parameters of a record `ICS IB A1 … VCL` (19 values after the ID).
    pub fn from_dyr(p: &[f64]) -> Result<Self, ParamError> {
        slot::expect_params(MODEL, p, PARAMS, PARAMS)?;
        dyr_check::finite(MODEL, &NAMES, p)?;
        let mut a = [0.0; 6];
        a.copy_from_slice(&p[2..8]);
        let mut t = [0.0; 6];
        t.copy_from_slice(&p[8..14]);
        Ok(Self {
            ics: p[0],
            ib: p[1],
            a,
            t,
            ks: p[14],
            lsmax: p[15],
            lsmin: p[16],
            vcu: p[17],
            vcl: p[18],
        })
    }

    /// The blocks as [`super::ieeest`] holds them.
    pub fn chain(&self) -> IeeestParams {
        let [a1, a2, a3, a4, a5, a6] = self.a;
        let [t1, t2, t3, t4, t5, t6] = self.t;
        IeeestParams {
            a1,
            a2,
            a3,
            a4,
            a5,
            a6,
            t1,
            t2,
            t3,
            t4,
            t5,
            t6,
            ks: self.ks,
            ls_min: self.lsmin,
            ls_max: self.lsmax,
        }
    }
}

/// The IEEEST in a stabiliser slot.
#[derive(Debug, Clone, PartialEq)]
pub struct IeeestSlot {
    /// The record's parameters.
    pub record: IeeestRecord,
    /// Its blocks (validated).
    pub chain: IeeestParams,
    /// Its input signal.
    pub input: PssInput,
    /// Number of states.
    n: usize,
}

impl IeeestSlot {
    /// The device of a record: input code and blocks validated.
    pub fn from_dyr(p: &[f64]) -> Result<Self, ParamError> {
        let record = IeeestRecord::from_dyr(p)?;
        let input = PssInput::from_code(MODEL, "ICS", record.ics, "IB", record.ib)?
            .ok_or_else(|| dyr_check::error(MODEL, "ICS = 0 is not an input code (1 to 6)"))?;
        let chain = record.chain();
        chain.validate().map_err(|e| {
            let name = match e.field {
                "ls_min" => "LSMIN".to_string(),
                "ls_max" => "LSMAX".to_string(),
                f => f.to_uppercase(),
            };
            if e.reason.contains(&name) {
                dyr_check::error(MODEL, e.reason)
            } else {
                dyr_check::error(MODEL, format!("{name} {}", e.reason))
            }
        })?;
        Ok(Self {
            n: ieeest::state_count(&chain),
            record,
            chain,
            input,
        })
    }

    /// VSS before the cut-off: the chain's output clamped to [LSMIN, LSMAX].
    pub fn vss(&self, x: &[f64], s: &MachineSignals) -> f64 {
        let mut work = [0.0; ieeest::MAX_STATES];
        ieeest::derivatives_into(&self.chain, x, self.input.value(s), &mut work[..self.n])
            .clamp(self.chain.ls_min, self.chain.ls_max)
    }
}

impl SlotDevice for IeeestSlot {
    fn model(&self) -> &'static str {
        MODEL
    }

    fn state_names(&self) -> Vec<&'static str> {
        let c = &self.chain;
        let mut names = ["ieeest_f1", "ieeest_f2", "ieeest_f3", "ieeest_f4"]
            [..ieeest::filter_order(c)]
            .to_vec();
        if c.t2 > 0.0 {
            names.push("ieeest_ll1");
        }
        if c.t4 > 0.0 {
            names.push("ieeest_ll2");
        }
        if c.t6 > 0.0 {
            names.push("ieeest_washout");
        }
        names
    }

    fn state_count(&self) -> usize {
        self.n
    }

    /// Every block at rest at the steady input u0: the filter's first state u0 (its others 0),
    /// the lead-lags' and the washout's states u0; Vs = 0.
    fn initialise(
        &mut self,
        vs0: f64,
        s: &MachineSignals,
        x: &mut [f64],
    ) -> Result<(), SlotInitError> {
        if vs0 != 0.0 {
            return Err(SlotInitError {
                model: MODEL,
                message: format!("a stabiliser rests at Vs = 0, not at the asked Vs0 = {vs0}"),
            });
        }
        let u0 = self.input.value(s);
        if !u0.is_finite() {
            return Err(SlotInitError {
                model: MODEL,
                message: format!("the input signal {:?} is {u0}", self.input),
            });
        }
        let n = ieeest::filter_order(&self.chain);
        x[..self.n].fill(0.0);
        if n > 0 {
            x[0] = u0; // Z0 = u/D(s), D(0) = 1
        }
        x[n..self.n].fill(u0);
        Ok(())
    }

    /// Vs: VSS within its limits, 0 outside the cut-off band.
    fn output(&self, x: &[f64], s: &MachineSignals) -> f64 {
        cut_off(self.vss(x, s), s.vt, self.record.vcu, self.record.vcl, 0.0)
    }

    fn derivatives(&self, x: &[f64], s: &MachineSignals, dx: &mut [f64]) {
        ieeest::derivatives_into(
            &self.chain,
            &x[..self.n],
            self.input.value(s),
            &mut dx[..self.n],
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numeric::math;
    use crate::power::devices::run_slot;

    /// ieee14.dyr (ANDES), generator 3: `ICS IB A1..A6 T1..T6 KS LSMAX LSMIN VCU VCL`.
    const IEEE14: [f64; 19] = [
        3.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.75, 1.0, 4.2, -2.0, 0.1, -0.1,
        0.0, 0.0,
    ];
    /// A speed-input set with a full filter and two lead-lags.
    const SPEED: [f64; 19] = [
        1.0, 0.0, 0.1, 0.01, 0.05, 0.002, 0.03, 0.0004, 0.15, 0.05, 0.15, 0.05, 10.0, 10.0, 20.0,
        0.1, -0.1, 1.1, 0.9,
    ];

    fn signals(omega: f64, pe: f64, vt: f64) -> MachineSignals {
        MachineSignals {
            omega,
            pe,
            vt,
            tm: pe,
            ..MachineSignals::default()
        }
    }

    fn started(p: &[f64], s: &MachineSignals) -> (IeeestSlot, Vec<f64>) {
        let mut d = IeeestSlot::from_dyr(p).unwrap();
        let mut x = vec![f64::NAN; d.state_count()];
        d.initialise(0.0, s, &mut x).unwrap();
        (d, x)
    }

    #[test]
    fn the_steady_state_rests_with_vs_zero() {
        for (p, s, n) in [
            (IEEE14, signals(1.0, 0.8, 1.02), 2),
            (SPEED, signals(1.0, 0.8, 1.02), 7),
        ] {
            let (d, x) = started(&p, &s);
            assert_eq!(d.state_count(), n);
            assert_eq!(d.state_names().len(), n);
            let mut dx = vec![1.0; n];
            d.derivatives(&x, &s, &mut dx);
            assert!(dx.iter().all(|v| v.abs() < 1e-12), "{dx:?}");
            assert!(d.output(&x, &s).abs() < 1e-12);
        }
        let (d, _) = started(&IEEE14, &signals(1.0, 0.8, 1.0));
        assert_eq!(d.state_names(), ["ieeest_ll2", "ieeest_washout"]);
        assert_eq!(d.input, PssInput::ElectricalPower);
    }

    /// ieee14's set: a step ΔPe through 1/(1 + sT4) · KS·sT5/(1 + sT6) (T1 = T2 = T3 = 0):
    /// Vs(t) = KS·T5·ΔPe·(e^(−t/T6) − e^(−t/T4))/(T6 − T4), 0 at the step.
    #[test]
    fn a_power_step_gives_the_lag_washout_response() {
        let s0 = signals(1.0, 0.8, 1.0);
        let (d, mut x) = started(&IEEE14, &s0);
        let dp = 0.01;
        let s = signals(1.0, 0.8 + dp, 1.0);
        let (t4, t5, t6, ks) = (0.75, 1.0, 4.2, -2.0);
        let want = |t: f64| ks * t5 * dp * (math::exp(-t / t6) - math::exp(-t / t4)) / (t6 - t4);
        assert!(d.output(&x, &s).abs() < 1e-15);
        let mut t = 0.0;
        for t_next in [0.5, 1.5, 5.0] {
            run_slot(&d, &mut x, &s, t_next - t, 1e-3);
            t = t_next;
            let vs = d.output(&x, &s);
            assert!((vs - want(t)).abs() < 1e-10, "t {t}: {vs} vs {}", want(t));
        }
    }

    /// The speed set: its filter (numerator of degree 2 over a denominator of degree 4) passes no
    /// step, so Vs starts at 0; without the filter a step Δω jumps Vs by the lead-lags' and the
    /// washout's high-frequency gain KS·(T5/T6)·(T1/T2)·(T3/T4) = 20·1·3·3 = 180.
    #[test]
    fn a_speed_step_jumps_by_the_lead_lags_and_washout_gain() {
        let s0 = signals(1.0, 0.8, 1.0);
        let (d, x) = started(&SPEED, &s0);
        let s = signals(1.0 + 1e-4, 0.8, 1.0);
        assert!(d.output(&x, &s).abs() < 1e-15);
        let mut p = SPEED;
        p[2..8].fill(0.0);
        let (d, x) = started(&p, &s0);
        let jump = 20.0 * (10.0 / 10.0) * (0.15 / 0.05) * (0.15 / 0.05) * 1e-4;
        assert!(
            (d.output(&x, &s) - jump).abs() < 1e-14,
            "{}",
            d.output(&x, &s)
        );
    }

    /// A large step ΔPe = 1 drives VSS onto LSMIN; the clamp has no state, so once the
    /// washout's response re-enters the band the output is the linear response again.
    #[test]
    fn the_output_limits_and_cut_off_hold_without_windup() {
        let s0 = signals(1.0, 0.0, 1.0);
        let (d, mut x) = started(&IEEE14, &s0);
        let s = signals(1.0, 1.0, 1.0);
        let free = |t: f64| -2.0 * (math::exp(-t / 4.2) - math::exp(-t / 0.75)) / (4.2 - 0.75);
        run_slot(&d, &mut x, &s, 1.5, 1e-3);
        assert!(free(1.5) < -0.1);
        assert_eq!(d.output(&x, &s), -0.1);
        run_slot(&d, &mut x, &s, 8.5, 1e-3);
        assert!(free(10.0) > -0.1);
        assert!((d.output(&x, &s) - free(10.0)).abs() < 1e-10);
        // The speed set's cut-off band [0.9, 1.1]: Vs = 0 outside it.
        let mut p = SPEED;
        p[2..8].fill(0.0);
        let (d, x) = started(&p, &signals(1.0, 0.8, 1.0));
        assert!((d.output(&x, &signals(1.0001, 0.8, 1.0)) - 0.018).abs() < 1e-14);
        assert_eq!(d.output(&x, &signals(1.0001, 0.8, 1.15)), 0.0);
        assert_eq!(d.output(&x, &signals(1.0001, 0.8, 0.85)), 0.0);
        assert_eq!(d.output(&x, &signals(1.01, 0.8, 1.0)), 0.1);
    }

    #[test]
    fn bad_records_are_refused() {
        let msg = |p: &[f64]| IeeestSlot::from_dyr(p).unwrap_err().message;
        assert!(msg(&IEEE14[..18]).contains("takes 19 parameters"));
        assert!(msg(&[IEEE14.as_slice(), &[0.0]].concat()).contains("the record has 20"));
        let with = |j: usize, v: f64| {
            let mut p = IEEE14;
            p[j] = v;
            msg(&p)
        };
        assert!(with(0, 6.0).contains("ICS = 6"));
        assert!(with(0, 0.0).contains("ICS = 0"));
        assert!(with(0, 9.0).contains("ICS = 9"));
        let mut p = IEEE14;
        p[0] = 5.0;
        p[1] = 14.0;
        assert!(msg(&p).contains("IB = 14"));
        assert!(with(2, -0.1).contains("A1 must be finite and ≥ 0, is -0.1"));
        assert!(with(16, 0.2).contains("LSMIN = 0.2"));
        assert!(with(8, 0.1).contains("T1 = 0.1 with T2 = 0"));
        assert!(with(14, f64::NAN).contains("KS = NaN"));
    }
}
