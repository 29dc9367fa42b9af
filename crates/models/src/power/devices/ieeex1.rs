//! PSS/E IEEEX1: the IEEE type DC1 excitation system (a DC commutator exciter with a continuously
//! acting regulator, the regulator supplied from a source unaffected by the terminal voltage), as
//! a slot device.
//!
//! Sources: IEEE Committee Report, "Excitation system representation for power system stability
//! studies", IEEE Trans. PAS-98 (1979) / PAS-100 (1981), type DC1 (the diagram of IEEE Std
//! 421.5-1992/2005 §5.1, DC1A, without its UEL/OEL inputs); the PSS/E Model Library's IEEEX1 data
//! sheet (record order TR KA TA TB TC VRMAX VRMIN KE TE KF TF1 SWITCH E1 SE(E1) E2 SE(E2), 16
//! values, as ANDES's `andes/io/psse-dyr.yaml` maps it).
//!
//! The block diagram is EXDC2's ([`exdc2`](super::exdc2), whose core this model uses) with fixed
//! regulator limits VRMIN ≤ VR ≤ VRMAX (non-windup) instead of VT·VRMIN, VT·VRMAX. The same
//! saturation (PSS/E's quadratic form), the same KE = 0 convention, SWITCH read and unused, no
//! speed multiplication (ANDES's IEEEX1 has none either; `andes/models/exciter/ieeex1.py`).
//!
//! States, in order: `VM`, `LL`, `VR`, `EFD`, `XF`.

use super::exciter_slot::check_finite;
use super::exdc2::{DcData, DcExciter};
use super::slot::{self, MachineSignals, ParamError, SlotDevice, SlotInitError};

/// IEEEX1 parameters, in the order of the PSS/E `.dyr` record (pu on the machine base, s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ieeex1Params {
    /// Voltage transducer time constant TR (s), ≥ 0.
    pub tr: f64,
    /// Regulator gain KA, > 0.
    pub ka: f64,
    /// Regulator time constant TA (s), ≥ 0.
    pub ta: f64,
    /// Lead-lag denominator TB (s), ≥ 0.
    pub tb: f64,
    /// Lead-lag numerator TC (s), ≥ 0.
    pub tc: f64,
    /// Regulator upper limit VRMAX (pu).
    pub vrmax: f64,
    /// Regulator lower limit VRMIN (pu).
    pub vrmin: f64,
    /// Exciter self-excitation constant KE (0: computed at initialisation).
    pub ke: f64,
    /// Exciter time constant TE (s), > 0.
    pub te: f64,
    /// Rate feedback gain KF, ≥ 0.
    pub kf: f64,
    /// Rate feedback time constant TF1 (s), ≥ 0 (> 0 if KF > 0).
    pub tf1: f64,
    /// SWITCH (not used).
    pub switch: f64,
    /// First saturation point E1 (pu).
    pub e1: f64,
    /// SE(E1).
    pub se1: f64,
    /// Second saturation point E2 (pu).
    pub e2: f64,
    /// SE(E2).
    pub se2: f64,
}

const NAMES: [&str; 16] = [
    "TR", "KA", "TA", "TB", "TC", "VRMAX", "VRMIN", "KE", "TE", "KF", "TF1", "SWITCH", "E1", "SE1",
    "E2", "SE2",
];

impl Ieeex1Params {
    /// The parameters of a `.dyr` record (the values after the model name and ID).
    pub fn from_dyr(p: &[f64]) -> Result<Self, ParamError> {
        slot::expect_params("IEEEX1", p, 16, 16)?;
        check_finite("IEEEX1", &NAMES, p)?;
        let params = Self {
            tr: p[0],
            ka: p[1],
            ta: p[2],
            tb: p[3],
            tc: p[4],
            vrmax: p[5],
            vrmin: p[6],
            ke: p[7],
            te: p[8],
            kf: p[9],
            tf1: p[10],
            switch: p[11],
            e1: p[12],
            se1: p[13],
            e2: p[14],
            se2: p[15],
        };
        params.core()?;
        Ok(params)
    }

    fn core(&self) -> Result<DcExciter, ParamError> {
        DcExciter::new(
            "IEEEX1",
            DcData {
                tr: self.tr,
                ka: self.ka,
                ta: self.ta,
                tb: self.tb,
                tc: self.tc,
                vrmax: self.vrmax,
                vrmin: self.vrmin,
                ke: self.ke,
                te: self.te,
                kf: self.kf,
                tf: self.tf1,
                tf_name: "TF1",
                sat: [self.e1, self.se1, self.e2, self.se2],
            },
            false,
        )
    }
}

/// The IEEEX1 exciter: its parameters and, after `initialise`, its Vref.
#[derive(Debug, Clone, PartialEq)]
pub struct Ieeex1 {
    /// Its `.dyr` parameters.
    pub params: Ieeex1Params,
    core: DcExciter,
}

impl Ieeex1 {
    /// The exciter of a `.dyr` record.
    pub fn from_dyr(p: &[f64]) -> Result<Self, ParamError> {
        let params = Ieeex1Params::from_dyr(p)?;
        let core = params.core()?;
        Ok(Self { params, core })
    }

    /// Voltage reference (set by `initialise`).
    pub fn vref(&self) -> f64 {
        self.core.vref
    }

    /// Sets the voltage reference.
    pub fn set_vref(&mut self, vref: f64) {
        self.core.vref = vref;
    }
}

impl SlotDevice for Ieeex1 {
    fn model(&self) -> &'static str {
        "IEEEX1"
    }
    fn state_names(&self) -> Vec<&'static str> {
        DcExciter::STATE_NAMES.to_vec()
    }
    fn initialise(
        &mut self,
        efd0: f64,
        s: &MachineSignals,
        x: &mut [f64],
    ) -> Result<(), SlotInitError> {
        self.core.initialise(efd0, s, x)
    }
    fn output(&self, x: &[f64], _s: &MachineSignals) -> f64 {
        x[DcExciter::EFD]
    }
    fn derivatives(&self, x: &[f64], s: &MachineSignals, dx: &mut [f64]) {
        self.core.derivatives(x, s, dx)
    }
    fn enforce_limits(&self, x: &mut [f64]) {
        self.core.enforce_limits(x)
    }
}

#[cfg(test)]
mod tests {
    use super::super::exciter_slot::test_support::{max_abs_derivative, simulate};
    use super::*;

    /// IEEEX1 of bus 21 in ANDES's `npcc_full.dyr` (TR = 0: the transducer bypassed).
    const NPCC21: [f64; 16] = [
        0.0, 50.0, 0.06, 0.0, 0.0, 1.0, -1.0, -0.02, 0.5, 0.08, 1.0, 0.0, 2.0, 0.0016, 3.0, 1.73,
    ];

    fn signals(vt: f64) -> MachineSignals {
        MachineSignals {
            omega: 1.0,
            vt,
            ..Default::default()
        }
    }

    #[test]
    fn initialise_is_a_steady_state_with_the_transducer_bypassed() {
        let mut d = Ieeex1::from_dyr(&NPCC21).unwrap();
        let mut x = [0.0; 5];
        let s = signals(1.01);
        d.initialise(2.1, &s, &mut x).unwrap();
        assert!(max_abs_derivative(&d, &x, &s) < 1e-12);
        assert_eq!(d.output(&x, &s), 2.1);
    }

    #[test]
    fn a_vref_step_settles_at_the_loop_gain() {
        // Saturation off (SE1 = SE2 = 0) for a closed form: VR = KE·EFD, ΔEFD = KA·Δ/KE.
        let mut p = NPCC21;
        (p[7], p[13], p[15]) = (1.0, 0.0, 0.0);
        let mut d = Ieeex1::from_dyr(&p).unwrap();
        let mut x = [0.0; 5];
        let s = signals(1.0);
        d.initialise(0.9, &s, &mut x).unwrap();
        let delta = 0.001;
        d.set_vref(d.vref() + delta);
        let mut dx = [0.0; 5];
        d.derivatives(&x, &s, &mut dx);
        // TB = 0 bypasses the lead-lag: dVR/dt = KA·Δ/TA.
        assert!((dx[2] - 50.0 * delta / 0.06).abs() < 1e-9);
        simulate(&d, &mut x, &s, 1e-3, 150.0);
        assert!((x[3] - (0.9 + 50.0 * delta / 1.0)).abs() < 1e-7, "{}", x[3]);
    }

    #[test]
    fn the_fixed_limit_holds_and_releases() {
        let mut d = Ieeex1::from_dyr(&NPCC21).unwrap();
        let mut x = [0.0; 5];
        let s = signals(1.0);
        d.initialise(2.1, &s, &mut x).unwrap();
        let v0 = d.vref();
        d.set_vref(v0 + 0.5);
        simulate(&d, &mut x, &s, 1e-3, 1.0);
        assert_eq!(x[2], 1.0);
        d.set_vref(v0 - 0.5);
        let mut dx = [0.0; 5];
        d.derivatives(&x, &s, &mut dx);
        assert!(dx[2] < 0.0);
        simulate(&d, &mut x, &s, 1e-3, 0.05);
        assert!(x[2] < 1.0 - 0.1, "VR = {}", x[2]);
    }

    #[test]
    fn from_dyr_refuses_wrong_counts_and_bad_values() {
        assert!(
            Ieeex1::from_dyr(&NPCC21[..14])
                .unwrap_err()
                .message
                .contains("takes 16")
        );
        let mut p = NPCC21;
        p[8] = -0.5;
        assert!(
            Ieeex1::from_dyr(&p)
                .unwrap_err()
                .message
                .contains("TE = -0.5")
        );
        let mut p = NPCC21;
        p[10] = 0.0;
        assert!(
            Ieeex1::from_dyr(&p)
                .unwrap_err()
                .message
                .contains("pure derivative")
        );
    }
}
