//! PSS/E EXDC2: the IEEE 1981 type DC2 excitation system (a DC commutator exciter with a
//! continuously acting regulator supplied from the generator terminals), as a slot device; and
//! the DC exciter core it shares with [`ieeex1`](super::ieeex1) (IEEE type DC1) and
//! [`ieeet1`](super::ieeet1) (IEEE 1968 type 1).
//!
//! Sources: IEEE Committee Report, "Excitation system models for power system stability studies",
//! IEEE Trans. PAS-100 (1981), type DC2 (the same diagram as IEEE Std 421.5-1992/2005 §5.2, DC2A,
//! without its UEL/OEL inputs); the PSS/E Model Library's EXDC2 data sheet (the order of the
//! `.dyr` record: TR KA TA TB TC VRMAX VRMIN KE TE KF TF1 SWITCH E1 SE(E1) E2 SE(E2), 16 values,
//! confirmed by ANDES's mapping `andes/io/psse-dyr.yaml`).
//!
//! ```text
//! VM:   TR·dVM/dt = VT − VM                         (TR = 0: VM = VT)
//!       u = Vref − VM + VS − VF                      (VS: the stabiliser, at the summing junction)
//! LL:   TB·dLL/dt = u − LL,  y = LL + TC/TB·(u − LL) (TB = 0: y = u)
//! VR:   TA·dVR/dt = KA·y − VR,  VT·VRMIN ≤ VR ≤ VT·VRMAX   (non-windup; TA = 0: VR = clamp(KA·y))
//! EFD:  TE·dEFD/dt = VR − (KE + SE(EFD))·EFD         (the exciter; TE > 0)
//! XF:   TF1·dXF/dt = EFD − XF,  VF = KF·(EFD − XF)/TF1   (rate feedback sKF/(1 + sTF1) of EFD)
//! ```
//!
//! - The regulator limits of DC2 are proportional to the terminal voltage (the regulator's
//!   supply): VT·VRMAX and VT·VRMIN, as the IEEE DC2/DC2A diagram and PSS/E's EXDC2 draw them.
//!   The integrator sees no signals after a step (`SlotDevice::enforce_limits` has only the
//!   states), so the moving limit is held in the derivative instead: a VR left above a limit that
//!   fell with VT returns to it at the rate 1/TA ([`blocks::lag_nonwindup_moving_dx`]), and the
//!   output in use is always clamped. IEEEX1 and IEEET1 have fixed limits, clamped in
//!   `enforce_limits`.
//! - Saturation: PSS/E's quadratic form `SE(EFD)·EFD = B·(EFD − A)²` above A, through the two
//!   points ([`blocks::QuadraticSaturation`]); ANDES (`andes/models/exciter/saturation.py`,
//!   `ExcQuadSat`) fits the same curve (its `A = E2 − (E1 − E2)/(a − 1)` with
//!   `a = sqrt(SE1·E1/(SE2·E2))` is the same threshold). Where they part: ANDES switches
//!   saturation off whenever SE1·E1 = 0 (its `a = 0` gate); here it is off when SE1 = SE2 = 0 or
//!   a point is at zero voltage (E1 = 0 or E2 = 0, the case of `kundur_full.dyr`, E1 = SE1 = 0,
//!   E2 = SE2 = 1, which both read as no saturation), while SE1 = 0 at an E1 > 0 is the fit's own
//!   limit, a threshold A = E1 (ANDES: none).
//! - KE = 0 in the data: PSS/E's convention for the DC exciters (quoted in the IEC 61970-302
//!   description of ExcDC2A) is to compute the effective KE that makes the initial VR zero,
//!   KE = −SE(EFD0); done in `initialise`.
//! - SWITCH is read and not used (PSS/E's EXDC2 does not use it).
//! - Differences from ANDES's EXDC2 (`andes/models/exciter/exdc2.py`), PSS/E followed: ANDES
//!   multiplies the output by the rotor speed (EFD·ω) and its regulator limits are the constant
//!   VRMAX/VRMIN; here EFD is not multiplied by speed, and the limits are VT·VRMAX/VT·VRMIN.
//!
//! States, in order: `VM`, `LL`, `VR`, `EFD`, `XF`. All signals on the machine's MVA base.

use super::blocks::{self, QuadraticSaturation};
use super::exciter_slot::{
    check_finite, check_nonneg, check_order, check_positive, init_error, param_error,
};
use super::slot::{self, MachineSignals, ParamError, SlotDevice, SlotInitError};

/// EXDC2 parameters, in the order of the PSS/E `.dyr` record (pu on the machine base, s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Exdc2Params {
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
    /// Regulator upper limit VRMAX (pu of VT).
    pub vrmax: f64,
    /// Regulator lower limit VRMIN (pu of VT).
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

impl Exdc2Params {
    /// The parameters of a `.dyr` record (the values after the model name and ID).
    pub fn from_dyr(p: &[f64]) -> Result<Self, ParamError> {
        Self::read("EXDC2", p, true)
    }

    /// The 16 values of a DC exciter record of `model` (EXDC2, ESDC1A and ESDC2A share it), the
    /// values checked for the core with `vt_limits`.
    pub(crate) fn read(
        model: &'static str,
        p: &[f64],
        vt_limits: bool,
    ) -> Result<Self, ParamError> {
        slot::expect_params(model, p, 16, 16)?;
        check_finite(model, &NAMES, p)?;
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
        params.core(model, vt_limits)?;
        Ok(params)
    }

    /// The DC exciter core of these values for `model`.
    pub(crate) fn core(
        &self,
        model: &'static str,
        vt_limits: bool,
    ) -> Result<DcExciter, ParamError> {
        DcExciter::new(
            model,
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
            vt_limits,
        )
    }
}

/// The EXDC2 exciter: its parameters and, after `initialise`, its Vref.
#[derive(Debug, Clone, PartialEq)]
pub struct Exdc2 {
    /// Its `.dyr` parameters.
    pub params: Exdc2Params,
    core: DcExciter,
}

impl Exdc2 {
    /// Regulator limits VT·VRMAX, VT·VRMIN (true, PSS/E and IEEE DC2: the default) or the
    /// constants VRMAX, VRMIN (false, ANDES's EXDC2).
    pub fn set_vt_limits(&mut self, on: bool) {
        self.core.set_vt_limits(on);
    }

    /// The exciter of a `.dyr` record.
    pub fn from_dyr(p: &[f64]) -> Result<Self, ParamError> {
        let params = Exdc2Params::from_dyr(p)?;
        let core = params.core("EXDC2", true)?;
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

    /// The effective KE (KE, or −SE(EFD0) if the data's KE is 0).
    pub fn effective_ke(&self) -> f64 {
        self.core.ke_eff
    }
}

impl SlotDevice for Exdc2 {
    fn model(&self) -> &'static str {
        "EXDC2"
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

/// The data of a DC exciter core (one of EXDC2, IEEEX1, IEEET1; IEEET1 has TB = TC = 0).
pub(crate) struct DcData {
    pub(crate) tr: f64,
    pub(crate) ka: f64,
    pub(crate) ta: f64,
    pub(crate) tb: f64,
    pub(crate) tc: f64,
    pub(crate) vrmax: f64,
    pub(crate) vrmin: f64,
    pub(crate) ke: f64,
    pub(crate) te: f64,
    pub(crate) kf: f64,
    pub(crate) tf: f64,
    pub(crate) tf_name: &'static str,
    /// E1, SE(E1), E2, SE(E2).
    pub(crate) sat: [f64; 4],
}

/// The DC exciter of the module doc's diagram; `vt_limits` makes the regulator limits VT·VRMAX
/// and VT·VRMIN (EXDC2) instead of VRMAX and VRMIN (IEEEX1, IEEET1).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct DcExciter {
    model: &'static str,
    tr: f64,
    ka: f64,
    ta: f64,
    tb: f64,
    tc: f64,
    vrmax: f64,
    vrmin: f64,
    ke: f64,
    te: f64,
    kf: f64,
    tf: f64,
    vt_limits: bool,
    sat: QuadraticSaturation,
    /// KE in use (the data's, or −SE(EFD0) when it is 0).
    pub(crate) ke_eff: f64,
    /// Voltage reference.
    pub(crate) vref: f64,
}

impl DcExciter {
    pub(crate) const STATE_NAMES: [&'static str; 5] = ["VM", "LL", "VR", "EFD", "XF"];
    const VM: usize = 0;
    const LL: usize = 1;
    const VR: usize = 2;
    pub(crate) const EFD: usize = 3;
    const XF: usize = 4;

    /// Checks the data (finite values are the caller's check).
    pub(crate) fn new(model: &'static str, d: DcData, vt_limits: bool) -> Result<Self, ParamError> {
        for (name, v) in [
            ("TR", d.tr),
            ("TA", d.ta),
            ("TB", d.tb),
            ("TC", d.tc),
            ("KF", d.kf),
            (d.tf_name, d.tf),
        ] {
            check_nonneg(model, name, v)?;
        }
        check_positive(model, "KA", d.ka)?;
        check_positive(model, "TE", d.te)?;
        check_order(model, "VRMIN", d.vrmin, "VRMAX", d.vrmax)?;
        if d.kf > 0.0 && d.tf == 0.0 {
            return Err(param_error(format!(
                "{model}: KF = {} with {} = 0 is a pure derivative feedback",
                d.kf, d.tf_name
            )));
        }
        let [e1, se1, e2, se2] = d.sat;
        let sat = QuadraticSaturation::from_points(e1, se1, e2, se2)
            .map_err(|e| param_error(format!("{model}: {e}")))?;
        Ok(Self {
            model,
            tr: d.tr,
            ka: d.ka,
            ta: d.ta,
            tb: d.tb,
            tc: d.tc,
            vrmax: d.vrmax,
            vrmin: d.vrmin,
            ke: d.ke,
            te: d.te,
            kf: d.kf,
            tf: d.tf,
            vt_limits,
            sat,
            ke_eff: d.ke,
            vref: 0.0,
        })
    }

    /// Whether the regulator limits scale with VT (PSS/E, IEEE DC2) or are constant (ANDES).
    pub(crate) fn set_vt_limits(&mut self, on: bool) {
        self.vt_limits = on;
    }

    fn limits(&self, vt: f64) -> (f64, f64) {
        if self.vt_limits {
            (self.vrmin * vt, self.vrmax * vt)
        } else {
            (self.vrmin, self.vrmax)
        }
    }

    /// (u, y, VR in use) at the states.
    fn signals(&self, x: &[f64], s: &MachineSignals) -> (f64, f64, f64) {
        let vm = if self.tr > 0.0 { x[Self::VM] } else { s.vt };
        let vf = blocks::washout_out(x[Self::XF], x[Self::EFD], self.kf, self.tf);
        let u = self.vref - vm + s.vs - vf;
        let y = blocks::lead_lag_out(x[Self::LL], u, self.tc, self.tb);
        let (lo, hi) = self.limits(s.vt);
        let vr = blocks::lag_nonwindup_out(x[Self::VR], y, self.ka, self.ta, lo, hi);
        (u, y, vr)
    }

    pub(crate) fn initialise(
        &mut self,
        efd0: f64,
        s: &MachineSignals,
        x: &mut [f64],
    ) -> Result<(), SlotInitError> {
        if !efd0.is_finite() {
            return Err(init_error(self.model, format!("EFD0 = {efd0}")));
        }
        self.ke_eff = if self.ke == 0.0 {
            -self.sat.se(efd0)
        } else {
            self.ke
        };
        let vr0 = self.ke_eff * efd0 + self.sat.se_times(efd0);
        let (lo, hi) = self.limits(s.vt);
        let which = if self.vt_limits { "·VT" } else { "" };
        if vr0 > hi {
            return Err(init_error(
                self.model,
                format!(
                    "EFD0 = {efd0} needs VR0 = (KE + SE(EFD0))·EFD0 = {vr0}, above VRMAX{which} = {hi}"
                ),
            ));
        }
        if vr0 < lo {
            return Err(init_error(
                self.model,
                format!(
                    "EFD0 = {efd0} needs VR0 = (KE + SE(EFD0))·EFD0 = {vr0}, below VRMIN{which} = {lo}"
                ),
            ));
        }
        let u0 = vr0 / self.ka;
        x[Self::VM] = s.vt;
        x[Self::LL] = u0;
        x[Self::VR] = vr0;
        x[Self::EFD] = efd0;
        x[Self::XF] = efd0;
        self.vref = u0 + s.vt - s.vs;
        Ok(())
    }

    pub(crate) fn derivatives(&self, x: &[f64], s: &MachineSignals, dx: &mut [f64]) {
        let (u, y, vr) = self.signals(x, s);
        let (lo, hi) = self.limits(s.vt);
        let efd = x[Self::EFD];
        dx[Self::VM] = blocks::lag_dx(x[Self::VM], s.vt, 1.0, self.tr);
        dx[Self::LL] = blocks::lead_lag_dx(x[Self::LL], u, self.tb);
        dx[Self::VR] = if self.vt_limits {
            blocks::lag_nonwindup_moving_dx(x[Self::VR], y, self.ka, self.ta, lo, hi)
        } else {
            blocks::lag_nonwindup_dx(x[Self::VR], y, self.ka, self.ta, lo, hi)
        };
        dx[Self::EFD] = (vr - self.ke_eff * efd - self.sat.se_times(efd)) / self.te;
        dx[Self::XF] = blocks::washout_dx(x[Self::XF], efd, self.tf);
    }

    pub(crate) fn enforce_limits(&self, x: &mut [f64]) {
        if !self.vt_limits && self.ta > 0.0 {
            x[Self::VR] = x[Self::VR].clamp(self.vrmin, self.vrmax);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::exciter_slot::test_support::{max_abs_derivative, simulate};
    use super::*;

    /// EXDC2 of ANDES's `kundur_full.dyr` (every generator has this record).
    const KUNDUR: [f64; 16] = [
        0.02, 20.0, 0.02, 1.0, 1.0, 5.2, -4.16, 1.0, 0.83, 0.0754, 1.246, 0.0, 0.0, 0.0, 1.0, 1.0,
    ];

    fn signals(vt: f64) -> MachineSignals {
        MachineSignals {
            omega: 1.0,
            vt,
            xadifd: 1.5,
            ..Default::default()
        }
    }

    fn initialised(efd0: f64, vt: f64) -> (Exdc2, Vec<f64>) {
        let mut d = Exdc2::from_dyr(&KUNDUR).unwrap();
        let mut x = vec![0.0; d.state_count()];
        d.initialise(efd0, &signals(vt), &mut x).unwrap();
        (d, x)
    }

    #[test]
    fn the_kundur_record_counts_16_and_reads_in_order() {
        let d = Exdc2::from_dyr(&KUNDUR).unwrap();
        assert_eq!(d.params.tr, 0.02);
        assert_eq!(d.params.ka, 20.0);
        assert_eq!(d.params.vrmin, -4.16);
        assert_eq!(d.params.tf1, 1.246);
        assert_eq!(d.params.se2, 1.0);
        assert_eq!(d.state_names(), ["VM", "LL", "VR", "EFD", "XF"]);
    }

    #[test]
    fn initialise_is_a_steady_state_and_agrees_with_andes() {
        // G1 of kundur_full after ANDES 2.0.0's power flow and TDS initialisation: EFD0 =
        // 1.8965232530533755 at VT = 0.9999999965851382, where ANDES's EXDC2 has VR0 = EFD0 (no
        // saturation) and Vref0 = 1.094826159237807.
        let (efd0, vt) = (1.8965232530533755, 0.9999999965851382);
        let (d, x) = initialised(efd0, vt);
        let s = signals(vt);
        assert!(max_abs_derivative(&d, &x, &s) < 1e-12);
        assert_eq!(d.output(&x, &s), efd0);
        assert!((x[2] - efd0).abs() < 1e-15);
        assert!((d.vref() - 1.094826159237807).abs() < 1e-12, "{}", d.vref());
    }

    #[test]
    fn a_vref_step_gives_the_closed_form_slope_and_final_value() {
        let (mut d, mut x) = initialised(1.5, 1.03);
        let s = signals(1.03);
        let delta = 0.01;
        d.set_vref(d.vref() + delta);
        let mut dx = [0.0; 5];
        d.derivatives(&x, &s, &mut dx);
        // TC = TB: y jumps by Δ, dVR/dt = KA·Δ/TA = 20·0.01/0.02 = 10; dLL/dt = Δ/TB = 0.01.
        assert!((dx[2] - 10.0).abs() < 1e-9, "{}", dx[2]);
        assert!((dx[1] - 0.01).abs() < 1e-12);
        assert_eq!(dx[3], 0.0);
        // Final value, VT held: VF = 0, VR = KE·EFD0 + KA·Δ = 1.7, EFD = VR/KE = 1.7.
        simulate(&d, &mut x, &s, 1e-3, 120.0);
        assert!((x[3] - 1.7).abs() < 1e-7, "{}", x[3]);
        assert!((x[2] - 1.7).abs() < 1e-7);
    }

    #[test]
    fn the_regulator_limit_scales_with_vt_and_does_not_wind_up() {
        let (mut d, mut x) = initialised(1.5, 1.03);
        let s = signals(1.03);
        let v0 = d.vref();
        d.set_vref(v0 + 1.0);
        simulate(&d, &mut x, &s, 1e-3, 2.0);
        let hi = 5.2 * 1.03;
        assert!(x[2] <= hi + 1e-12 && x[2] > hi - 1e-9, "VR = {}", x[2]);
        // EFD heads for VRMAX·VT/KE.
        simulate(&d, &mut x, &s, 1e-3, 20.0);
        assert!((x[3] - hi).abs() < 1e-6, "{}", x[3]);
        // The error reverses: VR leaves the limit at once.
        d.set_vref(v0 - 1.0);
        let mut dx = [0.0; 5];
        d.derivatives(&x, &s, &mut dx);
        assert!(dx[2] < -100.0, "dVR/dt = {}", dx[2]);
        // VT falls to 0.5: the limit falls to 2.6 and VR follows it down at 1/TA.
        d.set_vref(v0 + 1.0);
        let low = signals(0.5);
        simulate(&d, &mut x, &low, 1e-3, 0.3);
        assert!(x[2] <= 2.6 + 1e-4 && x[2] > 2.6 - 1e-6, "VR = {}", x[2]);
    }

    #[test]
    fn an_efd0_beyond_the_limit_is_refused_with_the_values() {
        let mut d = Exdc2::from_dyr(&KUNDUR).unwrap();
        let mut x = [0.0; 5];
        // EFD0 = 5.3: VR0 = KE·EFD0 = 5.3 > 5.2·1.0.
        let e = d.initialise(5.3, &signals(1.0), &mut x).unwrap_err();
        assert_eq!(e.model, "EXDC2");
        assert!(e.message.contains("VRMAX·VT = 5.2"), "{}", e.message);
    }

    #[test]
    fn saturation_and_ke_zero_make_the_initial_vr() {
        // IEEE DC1A-like saturation, SE(2.3) = 0.1, SE(3.1) = 0.33; EFD0 = 3.1.
        let mut p = KUNDUR;
        (p[12], p[13], p[14], p[15]) = (2.3, 0.1, 3.1, 0.33);
        let mut d = Exdc2::from_dyr(&p).unwrap();
        let mut x = [0.0; 5];
        d.initialise(3.1, &signals(1.0), &mut x).unwrap();
        // VR0 = (KE + SE(3.1))·3.1 = 1.33·3.1.
        assert!((x[2] - 1.33 * 3.1).abs() < 1e-12);
        assert!(max_abs_derivative(&d, &x, &signals(1.0)) < 1e-12);
        // KE = 0: KE = −SE(EFD0) = −0.33, VR0 = 0.
        p[7] = 0.0;
        let mut d = Exdc2::from_dyr(&p).unwrap();
        d.initialise(3.1, &signals(1.0), &mut x).unwrap();
        assert!((d.effective_ke() + 0.33).abs() < 1e-12);
        assert!(x[2].abs() < 1e-12);
        assert!(max_abs_derivative(&d, &x, &signals(1.0)) < 1e-12);
    }

    #[test]
    fn from_dyr_refuses_wrong_counts_and_bad_values() {
        let e = Exdc2::from_dyr(&KUNDUR[..15]).unwrap_err();
        assert!(e.message.contains("takes 16") && e.message.contains("has 15"));
        let mut p = KUNDUR.to_vec();
        p.push(0.0);
        assert!(Exdc2::from_dyr(&p).is_err());
        let mut p = KUNDUR;
        p[2] = -0.02;
        let e = Exdc2::from_dyr(&p).unwrap_err();
        assert!(e.message.contains("TA = -0.02"), "{}", e.message);
        let mut p = KUNDUR;
        p[1] = f64::NAN;
        assert!(
            Exdc2::from_dyr(&p)
                .unwrap_err()
                .message
                .contains("KA = NaN")
        );
        let mut p = KUNDUR;
        p[8] = 0.0;
        assert!(Exdc2::from_dyr(&p).unwrap_err().message.contains("TE = 0"));
        let mut p = KUNDUR;
        (p[5], p[6]) = (-1.0, 1.0);
        assert!(
            Exdc2::from_dyr(&p)
                .unwrap_err()
                .message
                .contains("VRMIN = 1")
        );
        let mut p = KUNDUR;
        (p[12], p[13], p[14], p[15]) = (2.0, 0.5, 4.0, 0.2);
        assert!(
            Exdc2::from_dyr(&p)
                .unwrap_err()
                .message
                .contains("SE·E must grow")
        );
    }
}
