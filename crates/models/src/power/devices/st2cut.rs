//! ST2CUT, the PSS/E dual-input stabiliser with terminal-voltage cut-off, of a `.dyr` record: a
//! slot device ([`SlotDevice`]).
//!
//! Source: the PSS/E Model Library, ST2CUT (record `IBUS 'ST2CUT' ID M1 IB1 M2 IB2 K1 K2 T1 T2
//! T3 T4 T5 T6 T7 T8 T9 T10 LSMAX LSMIN VCU VCL`, M1 and M2 input codes, IB1 and IB2 their remote
//! buses); the order and names checked against ANDES's PSS/E mapping (`andes/io/psse-dyr.yaml`,
//! where M1, IB1, M2, IB2 are `MODE`, `BUSR`, `MODE2`, `BUSR2`) and its model
//! (`andes/models/pss/st2cut.py`). With the inputs u1, u2 of codes M1, M2
//! ([`super::stabiliser_slot::PssInput`]; code 0: no input):
//!
//! ```text
//! IN  = K1/(1 + sT1) · u1 + K2/(1 + sT2) · u2                       (transducers)
//! VSS = sT3/(1 + sT4) · (1 + sT5)/(1 + sT6) · (1 + sT7)/(1 + sT8) · (1 + sT9)/(1 + sT10) · IN,
//!       clamped to [LSMIN, LSMAX]
//! Vs  = VSS while VT0 + VCL ≤ Vt ≤ VT0 + VCU, 0 outside (VCU = 0 or VCL = 0: that side
//!       unlimited), VT0 the terminal voltage at initialisation
//! ```
//!
//! States, six whatever the constants (a block with a zero time constant passes its input and
//! holds its state, the [`super::blocks`] convention): the two transducers, the washout, the
//! three lead-lags. At the steady inputs u10, u20 the transducers rest at K1·u10 and K2·u20, the
//! washout at their sum, and its output 0 leaves the lead-lags at 0: Vs = 0. The output limit
//! is a clamp with no state behind it (nothing to wind up). A lead (T3, T5, T7, T9) with a zero
//! lag (T4, T6, T8, T10) is improper and refused.
//!
//! The cut-off band is measured from the initial terminal voltage VT0, as PSS/E's ST2CUT diagram
//! draws it, ANDES implements it (`VCU + v0`, `VCL + v0`) and OpalRT's Modelica library of the
//! PSS/E models does (VT0 captured at initialisation); IEEEST's band is absolute
//! ([`super::ieeest_dyr`]). Differences from ANDES, which the integrator can measure: input code
//! 4, accelerating power, is PSS/E's PMECH − PELEC here and `tm − tm0` (system base) in ANDES;
//! ANDES compares the bus voltage (bus or IB1) with the band, here the terminal voltage.

use super::blocks;
use super::dyr_check;
use super::slot::{self, MachineSignals, ParamError, SlotDevice, SlotInitError};
use super::stabiliser_slot::{PssInput, cut_off};

/// The model name.
pub const MODEL: &str = "ST2CUT";

/// Number of parameters of the record after the ID.
pub const PARAMS: usize = 20;

const NAMES: [&str; PARAMS] = [
    "M1", "IB1", "M2", "IB2", "K1", "K2", "T1", "T2", "T3", "T4", "T5", "T6", "T7", "T8", "T9",
    "T10", "LSMAX", "LSMIN", "VCU", "VCL",
];

/// ST2CUT parameters in the order of the `.dyr` record.
#[derive(Debug, Clone, PartialEq)]
pub struct St2cutParams {
    /// Input code M1 of the first input (0: none).
    pub m1: f64,
    /// Remote bus IB1 of the first input (0: the machine's own).
    pub ib1: f64,
    /// Input code M2 of the second input (0: none).
    pub m2: f64,
    /// Remote bus IB2 of the second input.
    pub ib2: f64,
    /// Gain K1 of the first transducer.
    pub k1: f64,
    /// Gain K2 of the second transducer.
    pub k2: f64,
    /// Time constants T1..T10 (s).
    pub t: [f64; 10],
    /// Upper output limit LSMAX (pu).
    pub lsmax: f64,
    /// Lower output limit LSMIN (pu).
    pub lsmin: f64,
    /// Upper cut-off VCU (pu above VT0; 0: none).
    pub vcu: f64,
    /// Lower cut-off VCL (pu from VT0, negative below; 0: none).
    pub vcl: f64,
}

impl St2cutParams {
    /// The parameters of a record `M1 IB1 M2 IB2 K1 K2 T1 … T10 LSMAX LSMIN VCU VCL` (20 values
    /// after the ID).
    pub fn from_dyr(p: &[f64]) -> Result<Self, ParamError> {
        slot::expect_params(MODEL, p, PARAMS, PARAMS)?;
        dyr_check::finite(MODEL, &NAMES, p)?;
        let mut t = [0.0; 10];
        t.copy_from_slice(&p[6..16]);
        let g = Self {
            m1: p[0],
            ib1: p[1],
            m2: p[2],
            ib2: p[3],
            k1: p[4],
            k2: p[5],
            t,
            lsmax: p[16],
            lsmin: p[17],
            vcu: p[18],
            vcl: p[19],
        };
        for (j, v) in g.t.iter().enumerate() {
            dyr_check::non_negative(MODEL, NAMES[6 + j], *v)?;
        }
        for (lead, lag) in [(2, 3), (4, 5), (6, 7), (8, 9)] {
            dyr_check::proper(MODEL, NAMES[6 + lead], g.t[lead], NAMES[6 + lag], g.t[lag])?;
        }
        if g.lsmin >= g.lsmax {
            return Err(dyr_check::error(
                MODEL,
                format!("LSMIN = {} must be < LSMAX = {}", g.lsmin, g.lsmax),
            ));
        }
        Ok(g)
    }
}

/// The ST2CUT in a stabiliser slot.
#[derive(Debug, Clone, PartialEq)]
pub struct St2cut {
    /// Parameters.
    pub p: St2cutParams,
    /// The first input (None: code 0).
    pub input1: Option<PssInput>,
    /// The second input (None: code 0).
    pub input2: Option<PssInput>,
    /// Terminal voltage at initialisation VT0 (pu), the centre of the cut-off band.
    pub vt0: f64,
}

impl St2cut {
    /// The device of a record: input codes and blocks validated (VT0 = 1 until initialised).
    pub fn from_dyr(p: &[f64]) -> Result<Self, ParamError> {
        let p = St2cutParams::from_dyr(p)?;
        Ok(Self {
            input1: PssInput::from_code(MODEL, "M1", p.m1, "IB1", p.ib1)?,
            input2: PssInput::from_code(MODEL, "M2", p.m2, "IB2", p.ib2)?,
            p,
            vt0: 1.0,
        })
    }

    fn inputs(&self, s: &MachineSignals) -> (f64, f64) {
        let v = |i: Option<PssInput>| i.map_or(0.0, |i| i.value(s));
        (v(self.input1), v(self.input2))
    }

    /// The washout's input IN and output.
    fn washout(&self, x: &[f64], s: &MachineSignals) -> (f64, f64) {
        let t = &self.p.t;
        let (u1, u2) = self.inputs(s);
        let input =
            blocks::lag_out(x[0], u1, self.p.k1, t[0]) + blocks::lag_out(x[1], u2, self.p.k2, t[1]);
        (input, blocks::washout_out(x[2], input, t[2], t[3]))
    }

    /// The three lead-lags' inputs and the last one's output.
    fn lead_lags(&self, x: &[f64], s: &MachineSignals) -> ([f64; 3], f64) {
        let t = &self.p.t;
        let w = self.washout(x, s).1;
        let l1 = blocks::lead_lag_out(x[3], w, t[4], t[5]);
        let l2 = blocks::lead_lag_out(x[4], l1, t[6], t[7]);
        let l3 = blocks::lead_lag_out(x[5], l2, t[8], t[9]);
        ([w, l1, l2], l3)
    }

    /// VSS before the cut-off: the chain's output clamped to [LSMIN, LSMAX].
    pub fn vss(&self, x: &[f64], s: &MachineSignals) -> f64 {
        self.lead_lags(x, s).1.clamp(self.p.lsmin, self.p.lsmax)
    }
}

impl SlotDevice for St2cut {
    fn model(&self) -> &'static str {
        MODEL
    }

    fn state_names(&self) -> Vec<&'static str> {
        vec![
            "st2cut_transducer1",
            "st2cut_transducer2",
            "st2cut_washout",
            "st2cut_ll1",
            "st2cut_ll2",
            "st2cut_ll3",
        ]
    }

    /// The transducers at K1·u10, K2·u20, the washout at their sum, the lead-lags at 0; VT0 the
    /// terminal voltage.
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
        let (u1, u2) = self.inputs(s);
        if !(u1.is_finite() && u2.is_finite() && s.vt.is_finite()) {
            return Err(SlotInitError {
                model: MODEL,
                message: format!("the input signals are {u1}, {u2} with Vt = {}", s.vt),
            });
        }
        x[0] = self.p.k1 * u1;
        x[1] = self.p.k2 * u2;
        x[2] = x[0] + x[1];
        x[3..6].fill(0.0);
        self.vt0 = s.vt;
        Ok(())
    }

    /// Vs: VSS within its limits, 0 outside the cut-off band around VT0.
    fn output(&self, x: &[f64], s: &MachineSignals) -> f64 {
        cut_off(self.vss(x, s), s.vt, self.p.vcu, self.p.vcl, self.vt0)
    }

    fn derivatives(&self, x: &[f64], s: &MachineSignals, dx: &mut [f64]) {
        let t = &self.p.t;
        let (u1, u2) = self.inputs(s);
        dx[0] = blocks::lag_dx(x[0], u1, self.p.k1, t[0]);
        dx[1] = blocks::lag_dx(x[1], u2, self.p.k2, t[1]);
        let input = self.washout(x, s).0;
        dx[2] = blocks::washout_dx(x[2], input, t[3]);
        let ([w, l1, l2], _) = self.lead_lags(x, s);
        dx[3] = blocks::lead_lag_dx(x[3], w, t[5]);
        dx[4] = blocks::lead_lag_dx(x[4], l1, t[7]);
        dx[5] = blocks::lead_lag_dx(x[5], l2, t[9]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numeric::math;
    use crate::power::devices::run_slot;

    /// ieee14.dyr (ANDES), generator 1: `M1 IB1 M2 IB2 K1 K2 T1..T10 LSMAX LSMIN VCU VCL`.
    const GEN1: [f64; 20] = [
        1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 30.0, 30.0, 0.23, 0.025, 0.23, 0.025, 0.0, 0.0,
        0.06, -0.06, 0.0, 0.0,
    ];
    /// ieee14.dyr (ANDES), generator 2.
    const GEN2: [f64; 20] = [
        1.0, 0.0, 0.0, 0.0, 10.0, 0.0, 0.0, 0.0, 3.0, 3.0, 0.15, 0.05, 0.15, 0.05, 0.15, 0.05,
        0.05, -0.05, 0.0, 0.0,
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

    fn started(p: &[f64], s: &MachineSignals) -> (St2cut, Vec<f64>) {
        let mut d = St2cut::from_dyr(p).unwrap();
        let mut x = vec![f64::NAN; d.state_count()];
        d.initialise(0.0, s, &mut x).unwrap();
        (d, x)
    }

    /// A second input on Pe with a transducer lag, to rest away from 0.
    fn dual() -> [f64; 20] {
        let mut p = GEN2;
        p[2] = 3.0;
        p[5] = -0.5;
        p[7] = 0.02;
        p
    }

    #[test]
    fn the_steady_state_rests_with_vs_zero() {
        let s = signals(1.0, 0.8, 1.03);
        for p in [GEN1, GEN2, dual()] {
            let (d, x) = started(&p, &s);
            let mut dx = [1.0; 6];
            d.derivatives(&x, &s, &mut dx);
            assert!(dx.iter().all(|v| v.abs() < 1e-12), "{dx:?}");
            assert!(d.output(&x, &s).abs() < 1e-12);
            assert_eq!(d.vt0, 1.03);
        }
        let (d, x) = started(&dual(), &s);
        assert_eq!((x[1], x[2]), (-0.4, -0.4));
        assert_eq!(d.input2, Some(PssInput::ElectricalPower));
    }

    /// Generator 2's set, a step Δω: K1 passes it at once (T1 = 0), the washout passes
    /// T3/T4 = 1 of it and the lead-lags (T5/T6)·(T7/T8)·(T9/T10) = 27, so Vs jumps by 270·Δω.
    /// The washout then decays as K1·Δω·e^(−t/T4); once the lead-lags' own transients have died
    /// (T6 = T8 = T10 = 0.05 s) each passes that exponential scaled by its gain at s = −1/T4,
    /// (1 − T5/T4)/(1 − T6/T4), so Vs = K1·Δω·e^(−t/T4)·[(1 − 0.15/3)/(1 − 0.05/3)]³.
    #[test]
    fn a_speed_step_gives_the_washout_lead_lag_response() {
        let s0 = signals(1.0, 0.8, 1.0);
        let (d, mut x) = started(&GEN2, &s0);
        let dw = 1e-4;
        let s = signals(1.0 + dw, 0.8, 1.0);
        assert!((d.output(&x, &s) - 270.0 * dw).abs() < 1e-12);
        run_slot(&d, &mut x, &s, 2.0, 1e-4);
        let ll = (1.0 - 0.15 / 3.0) / (1.0 - 0.05 / 3.0);
        let want = 10.0 * dw * math::exp(-2.0 / 3.0) * ll * ll * ll;
        assert!(
            (d.output(&x, &s) - want).abs() < 1e-10,
            "{}",
            d.output(&x, &s)
        );
        // Generator 1's set has K1 = 0: no output at all.
        let (d, mut x) = started(&GEN1, &s0);
        assert_eq!(d.output(&x, &s), 0.0);
        run_slot(&d, &mut x, &s, 1.0, 1e-3);
        assert_eq!(d.output(&x, &s), 0.0);
        // The second input: a step ΔPe through K2/(1 + sT2) starts at 0 (the transducer lags).
        let (d, x) = started(&dual(), &s0);
        assert_eq!(d.output(&x, &signals(1.0, 0.9, 1.0)), 0.0);
    }

    /// A step Δω = 1e−3 (Vs would jump to 0.27) is clamped to LSMAX = 0.05; the clamp has no
    /// state, so once the lead-lags settle Vs is the linear response of the test above again. The
    /// cut-off band VT0 ± 0.1 zeroes it.
    #[test]
    fn the_output_limits_and_cut_off_hold_without_windup() {
        let mut p = GEN2;
        p[18] = 0.1;
        p[19] = -0.1;
        let s0 = signals(1.0, 0.8, 1.02);
        let (d, mut x) = started(&p, &s0);
        let s = signals(1.001, 0.8, 1.02);
        assert_eq!(d.output(&x, &s), 0.05);
        assert_eq!(d.output(&x, &signals(0.999, 0.8, 1.02)), -0.05);
        run_slot(&d, &mut x, &s, 2.0, 1e-4);
        let ll = (1.0 - 0.15 / 3.0) / (1.0 - 0.05 / 3.0);
        let want = 10.0 * 1e-3 * math::exp(-2.0 / 3.0) * ll * ll * ll;
        assert!(
            (d.output(&x, &s) - want).abs() < 1e-9,
            "{}",
            d.output(&x, &s)
        );
        assert_eq!(d.output(&x, &signals(1.001, 0.8, 1.13)), 0.0);
        assert_eq!(d.output(&x, &signals(1.001, 0.8, 0.91)), 0.0);
        assert!((d.output(&x, &signals(1.001, 0.8, 1.11)) - want).abs() < 1e-9);
    }

    #[test]
    fn bad_records_are_refused() {
        let msg = |p: &[f64]| St2cut::from_dyr(p).unwrap_err().message;
        assert!(msg(&GEN1[..19]).contains("takes 20 parameters"));
        assert!(msg(&[GEN1.as_slice(), &[0.0]].concat()).contains("the record has 21"));
        let with = |j: usize, v: f64| {
            let mut p = GEN2;
            p[j] = v;
            msg(&p)
        };
        assert!(with(0, 6.0).contains("M1 = 6 (derivative"));
        assert!(with(2, 8.0).contains("M2 = 8 is not"));
        assert!(with(0, 1.5).contains("M1 = 1.5"));
        let mut p = GEN2;
        p[0] = 2.0;
        p[1] = 7.0;
        assert!(msg(&p).contains("IB1 = 7"));
        assert!(with(8, -3.0).contains("T3 = -3"));
        assert!(with(9, 0.0).contains("T3 = 3 with T4 = 0"));
        assert!(with(15, 0.0).contains("T9 = 0.15 with T10 = 0"));
        assert!(with(17, 0.06).contains("LSMIN = 0.06"));
        assert!(with(4, f64::NAN).contains("K1 = NaN"));
    }
}
