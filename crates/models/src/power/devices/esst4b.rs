//! PSS/E ESST4B: the IEEE Std 421.5-2005 type ST4B excitation system (a potential- or
//! compound-source controlled rectifier exciter with a PI voltage regulator and a PI inner
//! field-voltage loop), as a slot device.
//!
//! Sources: IEEE Std 421.5-2005 §7.4 (type ST4B), its rectifier-regulation annex (FEX) and its
//! annex on the non-windup PI; the PSS/E Model Library's ESST4B data sheet (record order TR KPR
//! KIR VRMAX VRMIN TA KPM KIM VMMAX VMMIN KG KP KI VBMAX KC XL THETAP, 17 values, as ANDES's
//! `andes/io/psse-dyr.yaml` maps it).
//!
//! ```text
//! VC:   TR·dVC/dt = VT − VC                          (TR = 0: VC = VT)
//!       u1 = Vref − VC + VS                          (VS at the summing junction)
//! XR:   VR = clamp(XR + KPR·u1, VRMIN, VRMAX),  dXR/dt = KIR·u1  (non-windup PI)
//! VA:   TA·dVA/dt = VR − VA                          (TA = 0: VA = VR)
//!       VE = |KP·e^{jθP}·V + j(KI + KP·e^{jθP}·XL)·I|  (V, I: terminal phasors, I out of the machine)
//!       IN = KC·IFD/VE,  VB = min(VE·FEX(IN), VBMAX)
//!       u2 = VA − VG,  VG = KG·EFD
//! XM:   VM = clamp(XM + KPM·u2, VMMIN, VMMAX),  dXM/dt = KIM·u2  (non-windup PI)
//!       EFD = VB·VM
//! ```
//!
//! - The inner loop is algebraic where KPM·KG > 0 (VM = XM + KPM·(VA − KG·VB·VM)): solved
//!   exactly, VM = clamp((XM + KPM·VA)/(1 + KPM·KG·VB), VMMIN, VMMAX) (the unlimited output
//!   falls with VM, so the clamp of the loop's solution is the loop's solution with the clamp).
//! - The PIs are the standard's non-windup PI ([`blocks::pi_nonwindup_dx`]): the integrator
//!   is held while the output is at a limit and the input drives it further. KIR = 0 or
//!   KIM = 0 makes a PI proportional (its state stays 0); KP = KI = 0 in a PI is refused.
//! - θP (THETAP) in degrees; FEX is [`fex`] (the exact constants); IFD is `s.xadifd`; VE as
//!   ESST3A computes it.
//! - What the diagram has and gridfmu has not: the OEL's LV gate on EFD and the UEL input (no
//!   such signals in `MachineSignals`, PSS/E's defaults). PSS/E's ESST4B has no VGMAX (the
//!   2016 standard's ST4C adds one): VG is not limited.
//! - Differences from ANDES's ESST4B (`andes/models/exciter/esst4b.py`), PSS/E and the standard
//!   followed: ANDES's PIs are tracking anti-windup PIs (back-calculation with a tracking gain of
//!   its config, 2) whose integrators start at the whole steady output (VR0 = VG0 at u1 = 0,
//!   VM0 = EFD0/VB0 at u2 = 0), so that with KIR = 0 or KIM = 0 the controller keeps that output
//!   as a constant offset; here a proportional PI has none and its input carries the steady
//!   state (u1 = VA0/KPR, u2 = VM0/KPM). ANDES limits VG at a VGMAX of its own (default 20, not
//!   in the record) and evaluates FEX with the standard's rounded constants.
//!
//! States, in order: `VC`, `XR`, `VA`, `XM`. All signals on the machine's MVA base.

use super::blocks;
use super::esac1a::fex;
use super::esst3a::compound_source_ve;
use super::exciter_slot::{
    check_finite, check_nonneg, check_order, check_positive, init_error, param_error,
};
use super::slot::{self, MachineSignals, ParamError, SlotDevice, SlotInitError};
use crate::numeric::math;
use crate::power::powerflow::Complex64;

/// ESST4B parameters, in the order of the PSS/E `.dyr` record (pu on the machine base, s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Esst4bParams {
    /// Voltage transducer time constant TR (s), ≥ 0.
    pub tr: f64,
    /// Voltage regulator proportional gain KPR, ≥ 0.
    pub kpr: f64,
    /// Voltage regulator integral gain KIR, ≥ 0 (KPR + KIR > 0).
    pub kir: f64,
    /// Regulator upper limit VRMAX (pu).
    pub vrmax: f64,
    /// Regulator lower limit VRMIN (pu).
    pub vrmin: f64,
    /// Regulator output lag TA (s), ≥ 0.
    pub ta: f64,
    /// Inner-loop proportional gain KPM, ≥ 0.
    pub kpm: f64,
    /// Inner-loop integral gain KIM, ≥ 0 (KPM + KIM > 0).
    pub kim: f64,
    /// Inner-loop upper limit VMMAX (pu).
    pub vmmax: f64,
    /// Inner-loop lower limit VMMIN (pu).
    pub vmmin: f64,
    /// Inner-loop feedback gain KG, ≥ 0.
    pub kg: f64,
    /// Potential circuit gain KP, ≥ 0.
    pub kp: f64,
    /// Compound circuit (current) gain KI, ≥ 0.
    pub ki: f64,
    /// Maximum power-source voltage VBMAX (pu), > 0.
    pub vbmax: f64,
    /// Rectifier loading factor KC, ≥ 0.
    pub kc: f64,
    /// Reactance of the potential source XL (pu), ≥ 0.
    pub xl: f64,
    /// Potential circuit phase angle θP (degrees).
    pub thetap: f64,
}

const NAMES: [&str; 17] = [
    "TR", "KPR", "KIR", "VRMAX", "VRMIN", "TA", "KPM", "KIM", "VMMAX", "VMMIN", "KG", "KP", "KI",
    "VBMAX", "KC", "XL", "THETAP",
];

const VC: usize = 0;
const XR: usize = 1;
const VA: usize = 2;
const XM: usize = 3;

impl Esst4bParams {
    /// The parameters of a `.dyr` record (the values after the model name and ID).
    pub fn from_dyr(p: &[f64]) -> Result<Self, ParamError> {
        const M: &str = "ESST4B";
        slot::expect_params(M, p, 17, 17)?;
        check_finite(M, &NAMES, p)?;
        let q = Self {
            tr: p[0],
            kpr: p[1],
            kir: p[2],
            vrmax: p[3],
            vrmin: p[4],
            ta: p[5],
            kpm: p[6],
            kim: p[7],
            vmmax: p[8],
            vmmin: p[9],
            kg: p[10],
            kp: p[11],
            ki: p[12],
            vbmax: p[13],
            kc: p[14],
            xl: p[15],
            thetap: p[16],
        };
        for (name, v) in [
            ("TR", q.tr),
            ("KPR", q.kpr),
            ("KIR", q.kir),
            ("TA", q.ta),
            ("KPM", q.kpm),
            ("KIM", q.kim),
            ("KG", q.kg),
            ("KP", q.kp),
            ("KI", q.ki),
            ("KC", q.kc),
            ("XL", q.xl),
        ] {
            check_nonneg(M, name, v)?;
        }
        check_positive(M, "VBMAX", q.vbmax)?;
        check_order(M, "VRMIN", q.vrmin, "VRMAX", q.vrmax)?;
        check_order(M, "VMMIN", q.vmmin, "VMMAX", q.vmmax)?;
        for (pi, kp, ki) in [("KPR, KIR", q.kpr, q.kir), ("KPM, KIM", q.kpm, q.kim)] {
            if kp == 0.0 && ki == 0.0 {
                return Err(param_error(format!(
                    "{M}: {pi} both 0: the PI passes nothing"
                )));
            }
        }
        if q.kp == 0.0 && q.ki == 0.0 {
            return Err(param_error(format!(
                "{M}: KP = KI = 0: the power source VE is 0"
            )));
        }
        Ok(q)
    }
}

/// The ESST4B exciter: its parameters and, after `initialise`, its Vref.
#[derive(Debug, Clone, PartialEq)]
pub struct Esst4b {
    /// Its `.dyr` parameters.
    pub params: Esst4bParams,
    /// KP·e^{jθP}.
    kpc: Complex64,
    vref: f64,
}

impl Esst4b {
    /// The exciter of a `.dyr` record.
    pub fn from_dyr(p: &[f64]) -> Result<Self, ParamError> {
        let params = Esst4bParams::from_dyr(p)?;
        Ok(Self {
            kpc: math::polar(params.kp, params.thetap.to_radians()),
            params,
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

    /// The power source VE at the signals.
    pub fn ve(&self, s: &MachineSignals) -> f64 {
        compound_source_ve(self.kpc, self.params.ki, self.params.xl, s)
    }

    /// VB = min(VE·FEX(KC·IFD/VE), VBMAX) at the signals (0 when VE is 0).
    pub fn vb(&self, s: &MachineSignals) -> f64 {
        let ve = self.ve(s);
        if ve <= 0.0 {
            return 0.0;
        }
        (ve * fex(self.params.kc * s.xadifd / ve)).min(self.params.vbmax)
    }

    /// (u1, VR, u2, VM, EFD) at the states.
    fn signals(&self, x: &[f64], s: &MachineSignals) -> (f64, f64, f64, f64, f64) {
        let p = &self.params;
        let vc = if p.tr > 0.0 { x[VC] } else { s.vt };
        let u1 = self.vref - vc + s.vs;
        let vr = blocks::pi_nonwindup_out(x[XR], u1, p.kpr, p.vrmin, p.vrmax);
        let va = if p.ta > 0.0 { x[VA] } else { vr };
        let vb = self.vb(s);
        let vm = ((x[XM] + p.kpm * va) / (1.0 + p.kpm * p.kg * vb)).clamp(p.vmmin, p.vmmax);
        let efd = vb * vm;
        let u2 = va - p.kg * efd;
        (u1, vr, u2, vm, efd)
    }
}

impl SlotDevice for Esst4b {
    fn model(&self) -> &'static str {
        "ESST4B"
    }

    fn state_names(&self) -> Vec<&'static str> {
        vec!["VC", "XR", "VA", "XM"]
    }

    fn initialise(
        &mut self,
        efd0: f64,
        s: &MachineSignals,
        x: &mut [f64],
    ) -> Result<(), SlotInitError> {
        const M: &str = "ESST4B";
        let p = self.params;
        if !efd0.is_finite() {
            return Err(init_error(M, format!("EFD0 = {efd0}")));
        }
        let vb0 = self.vb(s);
        if vb0 <= 0.0 {
            return Err(init_error(
                M,
                format!(
                    "the power source VB = VE·FEX = {vb0} (VE = {}, IFD = {}) cannot give EFD0 = {efd0}",
                    self.ve(s),
                    s.xadifd
                ),
            ));
        }
        let vm0 = efd0 / vb0;
        if vm0 > p.vmmax || vm0 < p.vmmin {
            return Err(init_error(
                M,
                format!(
                    "EFD0 = {efd0} needs VM = EFD0/VB = {vm0} (VB = {vb0}), outside [VMMIN, VMMAX] = [{}, {}]",
                    p.vmmin, p.vmmax
                ),
            ));
        }
        // Inner PI: integral (u2 = 0, XM = VM0) or proportional (u2 = VM0/KPM, XM = 0).
        let vg0 = p.kg * efd0;
        let (xm0, u20) = if p.kim > 0.0 {
            (vm0, 0.0)
        } else {
            (0.0, vm0 / p.kpm)
        };
        let va0 = vg0 + u20;
        if va0 > p.vrmax || va0 < p.vrmin {
            return Err(init_error(
                M,
                format!(
                    "EFD0 = {efd0} needs VR0 = VG + u2 = {va0}, outside [VRMIN, VRMAX] = [{}, {}]",
                    p.vrmin, p.vrmax
                ),
            ));
        }
        let (xr0, u10) = if p.kir > 0.0 {
            (va0, 0.0)
        } else {
            (0.0, va0 / p.kpr)
        };
        x[VC] = s.vt;
        x[XR] = xr0;
        x[VA] = va0;
        x[XM] = xm0;
        self.vref = u10 + s.vt - s.vs;
        Ok(())
    }

    fn output(&self, x: &[f64], s: &MachineSignals) -> f64 {
        self.signals(x, s).4
    }

    fn derivatives(&self, x: &[f64], s: &MachineSignals, dx: &mut [f64]) {
        let p = &self.params;
        let (u1, vr, u2, _, _) = self.signals(x, s);
        dx[VC] = blocks::lag_dx(x[VC], s.vt, 1.0, p.tr);
        dx[XR] = blocks::pi_nonwindup_dx(x[XR], u1, p.kpr, p.kir, p.vrmin, p.vrmax);
        dx[VA] = blocks::lag_dx(x[VA], vr, 1.0, p.ta);
        dx[XM] = blocks::pi_nonwindup_dx(x[XM], u2, p.kpm, p.kim, p.vmmin, p.vmmax);
    }
}

#[cfg(test)]
mod tests {
    use super::super::exciter_slot::test_support::{max_abs_derivative, simulate};
    use super::*;

    /// Typical ST4B data (the magnitudes of IEEE Std 421.5's ST4B sample: KPR = KIR = 3.15,
    /// VRMAX 1, VRMIN −0.87, TA 0.02, KPM 1, KIM 0, VMMAX 1, VMMIN −0.87, KG 0, KP 6.5, KI 0,
    /// VBMAX 8.41, KC 0.08, XL 0, θP 0), TR = 0.02 s.
    const ST4B: [f64; 17] = [
        0.02, 3.15, 3.15, 1.0, -0.87, 0.02, 1.0, 0.0, 1.0, -0.87, 0.0, 6.5, 0.0, 8.41, 0.08, 0.0,
        0.0,
    ];

    /// A generator at 1.02 pu delivering 0.8 + j0.2 pu (machine base), IFD = EFD0 = 1.9.
    fn signals() -> MachineSignals {
        let v = Complex64::new(1.02, 0.0);
        let i = (Complex64::new(0.8, 0.2) / v).conj();
        MachineSignals {
            omega: 1.0,
            vt: 1.02,
            v,
            i,
            xadifd: 1.9,
            ..Default::default()
        }
    }

    /// VB at `signals()` by hand: KI = XL = θP = 0, so VE = KP·VT; FEX on its first arc.
    fn vb_by_hand() -> f64 {
        let ve = 6.5 * 1.02;
        let in_ = 0.08 * 1.9 / ve;
        assert!(in_ < 0.433);
        ve * (1.0 - in_ / 3.0_f64.sqrt())
    }

    fn initialised(p: &[f64]) -> (Esst4b, Vec<f64>) {
        let mut d = Esst4b::from_dyr(p).unwrap();
        let mut x = vec![0.0; 4];
        d.initialise(1.9, &signals(), &mut x).unwrap();
        (d, x)
    }

    #[test]
    fn the_record_counts_17_and_initialises_to_a_steady_state() {
        let (d, x) = initialised(&ST4B);
        let s = signals();
        assert_eq!(
            (d.params.kpr, d.params.vbmax, d.params.thetap),
            (3.15, 8.41, 0.0)
        );
        assert!((d.vb(&s) - vb_by_hand()).abs() < 1e-12);
        assert!(max_abs_derivative(&d, &x, &s) < 1e-12);
        assert!((d.output(&x, &s) - 1.9).abs() < 1e-12);
        // KIM = 0, KG = 0: VM = KPM·VA, VA0 = EFD0/VB; KIR > 0: XR = VA0, Vref = VT.
        let va0 = 1.9 / vb_by_hand();
        assert!((x[2] - va0).abs() < 1e-14 && (x[1] - va0).abs() < 1e-14);
        assert_eq!(x[3], 0.0);
        assert!((d.vref() - 1.02).abs() < 1e-15);
    }

    #[test]
    fn a_vref_step_gives_the_step_and_ramp_closed_form() {
        // KIR > 0 with VT held: VR = VR0 + KPR·Δ + KIR·Δ·t, through the lag TA:
        // VA(t) = VA0 + KPR·Δ·(1 − e^{−t/TA}) + KIR·Δ·(t − TA·(1 − e^{−t/TA})); EFD = VB·KPM·VA.
        let (mut d, mut x) = initialised(&ST4B);
        let s = signals();
        let va0 = x[2];
        let delta = 0.002;
        d.set_vref(d.vref() + delta);
        let mut dx = [0.0; 4];
        d.derivatives(&x, &s, &mut dx);
        assert!((dx[1] - 3.15 * delta).abs() < 1e-15);
        assert!((dx[2] - 3.15 * delta / 0.02).abs() < 1e-12);
        let t = 0.5;
        simulate(&d, &mut x, &s, 1e-4, t);
        let e = math::exp(-t / 0.02);
        let va = va0 + 3.15 * delta * (1.0 - e) + 3.15 * delta * (t - 0.02 * (1.0 - e));
        assert!((x[2] - va).abs() < 1e-10, "{} vs {va}", x[2]);
        assert!((d.output(&x, &s) - vb_by_hand() * va).abs() < 1e-9);
    }

    #[test]
    fn an_integral_inner_loop_settles_at_va_over_kg() {
        // KIR = 0 (proportional regulator), KIM = 2, KG = 1: at rest u2 = 0, EFD = VA/KG, and
        // VA = KPR·(Vref − VT) = VA0 + KPR·Δ, so EFD → EFD0 + KPR·Δ/KG.
        let mut p = ST4B;
        (p[2], p[7], p[10]) = (0.0, 2.0, 1.0);
        (p[3], p[8]) = (5.0, 5.0);
        let (mut d, mut x) = initialised(&p);
        let s = signals();
        assert!(max_abs_derivative(&d, &x, &s) < 1e-12);
        assert!((x[2] - 1.9).abs() < 1e-14, "VA0 = VG0 = KG·EFD0");
        assert!((d.vref() - (1.02 + 1.9 / 3.15)).abs() < 1e-14);
        let delta = 0.01;
        d.set_vref(d.vref() + delta);
        simulate(&d, &mut x, &s, 1e-3, 30.0);
        let efd = 1.9 + 3.15 * delta;
        assert!(
            (d.output(&x, &s) - efd).abs() < 1e-9,
            "{}",
            d.output(&x, &s)
        );
    }

    #[test]
    fn the_regulator_limit_holds_without_windup_and_releases() {
        let (mut d, mut x) = initialised(&ST4B);
        let s = signals();
        let v0 = d.vref();
        d.set_vref(v0 + 0.2);
        simulate(&d, &mut x, &s, 1e-4, 3.0);
        // VR at VRMAX = 1, the integrator held just below it (not wound up past it).
        let (_, vr, _, vm, _) = d.signals(&x, &s);
        assert_eq!(vr, 1.0);
        assert!((x[2] - 1.0).abs() < 1e-9 && (vm - 1.0).abs() < 1e-9);
        assert!(
            x[1] <= 1.0 && x[1] > 1.0 - 3.15 * 0.2 - 1e-9,
            "XR = {}",
            x[1]
        );
        // The error reverses: VR leaves the limit at once, by the proportional path.
        d.set_vref(v0 - 0.2);
        let (_, vr, _, _, _) = d.signals(&x, &s);
        assert!(vr < 1.0 - 0.5, "{vr}");
        simulate(&d, &mut x, &s, 1e-4, 3.0);
        assert_eq!(d.signals(&x, &s).1, -0.87);
        assert!((d.output(&x, &s) - vb_by_hand() * -0.87).abs() < 1e-12);
    }

    #[test]
    fn refusals_name_the_parameter_or_the_limit() {
        assert!(
            Esst4b::from_dyr(&ST4B[..16])
                .unwrap_err()
                .message
                .contains("ESST4B takes 17")
        );
        let mut p = ST4B;
        (p[1], p[2]) = (0.0, 0.0);
        assert!(
            Esst4b::from_dyr(&p)
                .unwrap_err()
                .message
                .contains("KPR, KIR both 0")
        );
        let mut p = ST4B;
        p[13] = 0.0;
        assert!(
            Esst4b::from_dyr(&p)
                .unwrap_err()
                .message
                .contains("VBMAX = 0")
        );
        let mut p = ST4B;
        p[5] = -0.1;
        assert!(
            Esst4b::from_dyr(&p)
                .unwrap_err()
                .message
                .contains("TA = -0.1")
        );
        let mut d = Esst4b::from_dyr(&ST4B).unwrap();
        // EFD0 = 7 needs VM = 7/VB ≈ 1.07 > VMMAX = 1.
        let e = d.initialise(7.0, &signals(), &mut [0.0; 4]).unwrap_err();
        assert!(e.message.contains("VMMAX"), "{}", e.message);
        let mut s = signals();
        s.v = Complex64::new(0.0, 0.0);
        let e = d.initialise(1.9, &s, &mut [0.0; 4]).unwrap_err();
        assert!(e.message.contains("power source"), "{}", e.message);
    }
}
