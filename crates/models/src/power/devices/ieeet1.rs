//! PSS/E IEEET1: the IEEE 1968 type 1 excitation system (a continuously acting regulator and a DC
//! exciter), as a slot device.
//!
//! Sources: IEEE Committee Report, "Computer representation of excitation systems", IEEE Trans.
//! PAS-87 (1968), type 1; the PSS/E Model Library's IEEET1 data sheet (record order TR KA TA
//! VRMAX VRMIN KE TE KF TF SWITCH E1 SE(E1) E2 SE(E2), 14 values, as ANDES's
//! `andes/io/psse-dyr.yaml` maps it).
//!
//! The diagram is IEEEX1's without the lead-lag (TB = TC = 0 in the DC core of
//! [`exdc2`](super::exdc2)): transducer TR, regulator KA/(1 + sTA) with non-windup limits VRMIN,
//! VRMAX, exciter 1/(KE + SE + sTE), rate feedback sKF/(1 + sTF) of EFD. Saturation in PSS/E's
//! quadratic form, KE = 0 computed at initialisation (PSS/E's convention), SWITCH read and
//! unused, no speed multiplication (ANDES's `ieeet1.py` has none either).
//!
//! States, in order: `VM`, `LL` (unused: held at its initial value), `VR`, `EFD`, `XF`.

use super::exciter_slot::check_finite;
use super::exdc2::{DcData, DcExciter};
use super::slot::{self, MachineSignals, ParamError, SlotDevice, SlotInitError};

/// IEEET1 parameters, in the order of the PSS/E `.dyr` record (pu on the machine base, s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ieeet1Params {
    /// Voltage transducer time constant TR (s), ≥ 0.
    pub tr: f64,
    /// Regulator gain KA, > 0.
    pub ka: f64,
    /// Regulator time constant TA (s), ≥ 0.
    pub ta: f64,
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
    /// Rate feedback time constant TF (s), ≥ 0 (> 0 if KF > 0).
    pub tf: f64,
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

const NAMES: [&str; 14] = [
    "TR", "KA", "TA", "VRMAX", "VRMIN", "KE", "TE", "KF", "TF", "SWITCH", "E1", "SE1", "E2", "SE2",
];

impl Ieeet1Params {
    /// The parameters of a `.dyr` record (the values after the model name and ID).
    pub fn from_dyr(p: &[f64]) -> Result<Self, ParamError> {
        slot::expect_params("IEEET1", p, 14, 14)?;
        check_finite("IEEET1", &NAMES, p)?;
        let params = Self {
            tr: p[0],
            ka: p[1],
            ta: p[2],
            vrmax: p[3],
            vrmin: p[4],
            ke: p[5],
            te: p[6],
            kf: p[7],
            tf: p[8],
            switch: p[9],
            e1: p[10],
            se1: p[11],
            e2: p[12],
            se2: p[13],
        };
        params.core()?;
        Ok(params)
    }

    fn core(&self) -> Result<DcExciter, ParamError> {
        DcExciter::new(
            "IEEET1",
            DcData {
                tr: self.tr,
                ka: self.ka,
                ta: self.ta,
                tb: 0.0,
                tc: 0.0,
                vrmax: self.vrmax,
                vrmin: self.vrmin,
                ke: self.ke,
                te: self.te,
                kf: self.kf,
                tf: self.tf,
                tf_name: "TF",
                sat: [self.e1, self.se1, self.e2, self.se2],
            },
            false,
        )
    }
}

/// The IEEET1 exciter: its parameters and, after `initialise`, its Vref.
#[derive(Debug, Clone, PartialEq)]
pub struct Ieeet1 {
    /// Its `.dyr` parameters.
    pub params: Ieeet1Params,
    core: DcExciter,
}

impl Ieeet1 {
    /// The exciter of a `.dyr` record.
    pub fn from_dyr(p: &[f64]) -> Result<Self, ParamError> {
        let params = Ieeet1Params::from_dyr(p)?;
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

impl SlotDevice for Ieeet1 {
    fn model(&self) -> &'static str {
        "IEEET1"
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

    /// Typical type 1 data (KA 40, TA 0.04 s, TE 0.8 s, KF 0.03, TF 1 s, SE(2.8) = 0.04,
    /// SE(3.73) = 0.33).
    const DATA: [f64; 14] = [
        0.02, 40.0, 0.04, 7.3, -7.3, 1.0, 0.8, 0.03, 1.0, 0.0, 2.8, 0.04, 3.73, 0.33,
    ];

    fn signals() -> MachineSignals {
        MachineSignals {
            omega: 1.0,
            vt: 1.0,
            ..Default::default()
        }
    }

    #[test]
    fn initialise_is_a_steady_state_and_a_step_settles_at_the_loop_gain() {
        let mut d = Ieeet1::from_dyr(&DATA).unwrap();
        let mut x = [0.0; 5];
        let s = signals();
        // EFD0 = 2 is below A (SE = 0 there): VR0 = KE·EFD0 = 2.
        d.initialise(2.0, &s, &mut x).unwrap();
        assert!(max_abs_derivative(&d, &x, &s) < 1e-12);
        assert_eq!(d.output(&x, &s), 2.0);
        assert!((x[2] - 2.0).abs() < 1e-12);
        d.set_vref(d.vref() + 0.001);
        // In the linear range below saturation: ΔEFD = KA·Δ/KE = 0.04.
        simulate(&d, &mut x, &s, 1e-3, 100.0);
        assert!((x[3] - 2.04).abs() < 1e-7, "{}", x[3]);
    }

    #[test]
    fn the_limit_holds_and_releases() {
        let mut d = Ieeet1::from_dyr(&DATA).unwrap();
        let mut x = [0.0; 5];
        let s = signals();
        d.initialise(2.0, &s, &mut x).unwrap();
        let v0 = d.vref();
        d.set_vref(v0 - 1.0);
        simulate(&d, &mut x, &s, 1e-3, 0.5);
        assert_eq!(x[2], -7.3);
        d.set_vref(v0 + 1.0);
        let mut dx = [0.0; 5];
        d.derivatives(&x, &s, &mut dx);
        assert!(dx[2] > 0.0);
    }

    #[test]
    fn from_dyr_refuses_wrong_counts_and_bad_values() {
        assert!(
            Ieeet1::from_dyr(&[0.0; 16])
                .unwrap_err()
                .message
                .contains("takes 14")
        );
        let mut p = DATA;
        p[0] = -1.0;
        assert!(
            Ieeet1::from_dyr(&p)
                .unwrap_err()
                .message
                .contains("TR = -1")
        );
    }
}
