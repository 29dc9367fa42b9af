//! PSS/E ESST3A: the IEEE Std 421.5 type ST3A excitation system (a compound-source controlled
//! rectifier exciter: the power source VE combines the terminal voltage and current, with an inner
//! field-voltage loop VM), as a slot device.
//!
//! Sources: IEEE Std 421.5-1992/2005 §7.3 (type ST3A) and its annex on rectifier regulation
//! (FEX); the PSS/E Model Library's ESST3A data sheet (record order TR VIMAX VIMIN KM TC TB KA TA
//! VRMAX VRMIN KG KP KI VBMAX KC XL VGMAX THETAP TM VMMAX VMMIN, 21 values, as ANDES's
//! `andes/io/psse-dyr.yaml` maps it).
//!
//! ```text
//! VM:   TR·dVM/dt = VT − VM                          (TR = 0: VM = VT)
//!       VI = clamp(Vref − VM + VS, VIMIN, VIMAX)      (VS at the summing junction; no UEL gate)
//! LL:   TB·dLL/dt = VI − LL,  y = LL + TC/TB·(VI − LL)  (TB = 0: y = VI)
//! VR:   TA·dVR/dt = KA·y − VR,  VRMIN ≤ VR ≤ VRMAX     (non-windup; TA = 0: VR = clamp(KA·y))
//!       VE = |KP·e^{jθP}·V + j(KI + KP·e^{jθP}·XL)·I|  (V, I: terminal phasors, I out of the machine)
//!       IN = KC·IFD/VE,  VB = min(VE·FEX(IN), VBMAX)
//!       VG = min(KG·EFD, VGMAX)
//! VMV:  TM·dVMV/dt = KM·(VR − VG) − VMV,  VMMIN ≤ VMV ≤ VMMAX   (non-windup; the inner loop)
//!       EFD = VB·VMV
//! ```
//!
//! - θP (THETAP) is in degrees, as PSS/E's record gives it.
//! - FEX is the IEEE Std 421.5 rectifier regulation characteristic, [`fex`] of the ESAC1A
//!   module (with the exact constants of which the standard's are roundings); IFD is `s.xadifd`.
//! - TM = 0 with KG > 0 would close an algebraic loop (VG = KG·VB·VMV): refused by `from_dyr`.
//! - The under-excitation limiter's HV gate is absent (no UEL signal in `MachineSignals`): VI
//!   passes straight to the lead-lag, as with PSS/E's VUEL at its default −∞. VGMIN and VBMIN
//!   are −∞ (the record has none).
//! - Compared with ANDES's ESST3A (`andes/models/exciter/esst3a.py`): the same diagram — no speed
//!   multiplication, VR and VM non-windup, VE from the terminal phasors — so no difference to
//!   follow; ANDES evaluates FEX with the standard's rounded constants (0.577, 0.433, 1.732),
//!   which differ in the fourth digit.
//!
//! States, in order: `VM`, `LL`, `VR`, `VMV`. All signals on the machine's MVA base.

use super::blocks;
use super::esac1a::fex;
use super::exciter_slot::{
    check_finite, check_nonneg, check_order, check_positive, init_error, param_error,
};
use super::slot::{self, MachineSignals, ParamError, SlotDevice, SlotInitError};
use crate::numeric::math;
use crate::power::powerflow::Complex64;

/// ESST3A parameters, in the order of the PSS/E `.dyr` record (pu on the machine base, s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Esst3aParams {
    /// Voltage transducer time constant TR (s), ≥ 0.
    pub tr: f64,
    /// Upper limit of the voltage error VIMAX (pu).
    pub vimax: f64,
    /// Lower limit of the voltage error VIMIN (pu).
    pub vimin: f64,
    /// Inner-loop forward gain KM, > 0.
    pub km: f64,
    /// Lead-lag numerator TC (s), ≥ 0.
    pub tc: f64,
    /// Lead-lag denominator TB (s), ≥ 0.
    pub tb: f64,
    /// Regulator gain KA, > 0.
    pub ka: f64,
    /// Regulator time constant TA (s), ≥ 0.
    pub ta: f64,
    /// Regulator upper limit VRMAX (pu).
    pub vrmax: f64,
    /// Regulator lower limit VRMIN (pu).
    pub vrmin: f64,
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
    /// Maximum inner-loop feedback VGMAX (pu).
    pub vgmax: f64,
    /// Potential circuit phase angle θP (degrees).
    pub thetap: f64,
    /// Inner-loop time constant TM (s), ≥ 0 (> 0 if KG > 0).
    pub tm: f64,
    /// Inner-loop upper limit VMMAX (pu).
    pub vmmax: f64,
    /// Inner-loop lower limit VMMIN (pu).
    pub vmmin: f64,
}

const NAMES: [&str; 21] = [
    "TR", "VIMAX", "VIMIN", "KM", "TC", "TB", "KA", "TA", "VRMAX", "VRMIN", "KG", "KP", "KI",
    "VBMAX", "KC", "XL", "VGMAX", "THETAP", "TM", "VMMAX", "VMMIN",
];

const TR: usize = 0;
const LL: usize = 1;
const VR: usize = 2;
const VMV: usize = 3;

impl Esst3aParams {
    /// The parameters of a `.dyr` record (the values after the model name and ID).
    pub fn from_dyr(p: &[f64]) -> Result<Self, ParamError> {
        const M: &str = "ESST3A";
        slot::expect_params(M, p, 21, 21)?;
        check_finite(M, &NAMES, p)?;
        let q = Self {
            tr: p[0],
            vimax: p[1],
            vimin: p[2],
            km: p[3],
            tc: p[4],
            tb: p[5],
            ka: p[6],
            ta: p[7],
            vrmax: p[8],
            vrmin: p[9],
            kg: p[10],
            kp: p[11],
            ki: p[12],
            vbmax: p[13],
            kc: p[14],
            xl: p[15],
            vgmax: p[16],
            thetap: p[17],
            tm: p[18],
            vmmax: p[19],
            vmmin: p[20],
        };
        for (name, v) in [
            ("TR", q.tr),
            ("TC", q.tc),
            ("TB", q.tb),
            ("TA", q.ta),
            ("KG", q.kg),
            ("KP", q.kp),
            ("KI", q.ki),
            ("KC", q.kc),
            ("XL", q.xl),
            ("TM", q.tm),
        ] {
            check_nonneg(M, name, v)?;
        }
        check_positive(M, "KM", q.km)?;
        check_positive(M, "KA", q.ka)?;
        check_positive(M, "VBMAX", q.vbmax)?;
        check_order(M, "VIMIN", q.vimin, "VIMAX", q.vimax)?;
        check_order(M, "VRMIN", q.vrmin, "VRMAX", q.vrmax)?;
        check_order(M, "VMMIN", q.vmmin, "VMMAX", q.vmmax)?;
        if q.kg > 0.0 && q.tm == 0.0 {
            return Err(param_error(format!(
                "{M}: KG = {} with TM = 0 closes an algebraic loop through the inner feedback",
                q.kg
            )));
        }
        Ok(q)
    }
}

/// The compound power source of the ST3A and ST4B exciters, VE = |KPC·V + j(KI + KPC·XL)·I|
/// with KPC = KP·e^{jθP}, from the terminal phasors of the signals.
pub(crate) fn compound_source_ve(kpc: Complex64, ki: f64, xl: f64, s: &MachineSignals) -> f64 {
    let j = Complex64::new(0.0, 1.0);
    math::abs(kpc * s.v + j * (ki + kpc * xl) * s.i)
}

/// The ESST3A exciter: its parameters and, after `initialise`, its Vref.
#[derive(Debug, Clone, PartialEq)]
pub struct Esst3a {
    /// Its `.dyr` parameters.
    pub params: Esst3aParams,
    /// KP·e^{jθP}.
    kpc: Complex64,
    vref: f64,
}

impl Esst3a {
    /// The exciter of a `.dyr` record.
    pub fn from_dyr(p: &[f64]) -> Result<Self, ParamError> {
        let params = Esst3aParams::from_dyr(p)?;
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

    /// The power source VE = |KP·e^{jθP}·V + j(KI + KP·e^{jθP}·XL)·I| at the signals.
    pub fn ve(&self, s: &MachineSignals) -> f64 {
        compound_source_ve(self.kpc, self.params.ki, self.params.xl, s)
    }

    /// VB = min(VE·FEX(KC·IFD/VE), VBMAX) at the signals (0 when VE is 0).
    pub fn vb(&self, s: &MachineSignals) -> f64 {
        let p = &self.params;
        let ve = self.ve(s);
        if ve <= 0.0 {
            return 0.0;
        }
        (ve * fex(p.kc * s.xadifd / ve)).min(p.vbmax)
    }

    /// (VI, y, VR in use, EFD) at the states.
    fn signals(&self, x: &[f64], s: &MachineSignals) -> (f64, f64, f64, f64) {
        let p = &self.params;
        let vm = if p.tr > 0.0 { x[TR] } else { s.vt };
        let vi = (self.vref - vm + s.vs).clamp(p.vimin, p.vimax);
        let y = blocks::lead_lag_out(x[LL], vi, p.tc, p.tb);
        let vr = blocks::lag_nonwindup_out(x[VR], y, p.ka, p.ta, p.vrmin, p.vrmax);
        // TM > 0 whenever KG > 0, so EFD is of the state: with TM = 0, VMV = clamp(KM·VR).
        let vmv = blocks::lag_nonwindup_out(x[VMV], vr, p.km, p.tm, p.vmmin, p.vmmax);
        (vi, y, vr, self.vb(s) * vmv)
    }
}

impl SlotDevice for Esst3a {
    fn model(&self) -> &'static str {
        "ESST3A"
    }

    fn state_names(&self) -> Vec<&'static str> {
        vec!["VM", "LL", "VR", "VMV"]
    }

    fn initialise(
        &mut self,
        efd0: f64,
        s: &MachineSignals,
        x: &mut [f64],
    ) -> Result<(), SlotInitError> {
        const M: &str = "ESST3A";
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
        let vmv0 = efd0 / vb0;
        if vmv0 > p.vmmax || vmv0 < p.vmmin {
            return Err(init_error(
                M,
                format!(
                    "EFD0 = {efd0} needs VM = EFD0/VB = {vmv0} (VB = {vb0}), outside [VMMIN, VMMAX] = [{}, {}]",
                    p.vmmin, p.vmmax
                ),
            ));
        }
        let vg0 = (p.kg * efd0).min(p.vgmax);
        let vr0 = vmv0 / p.km + vg0;
        if vr0 > p.vrmax || vr0 < p.vrmin {
            return Err(init_error(
                M,
                format!(
                    "EFD0 = {efd0} needs VR0 = VM/KM + VG = {vr0}, outside [VRMIN, VRMAX] = [{}, {}]",
                    p.vrmin, p.vrmax
                ),
            ));
        }
        let vi0 = vr0 / p.ka;
        if vi0 > p.vimax || vi0 < p.vimin {
            return Err(init_error(
                M,
                format!(
                    "EFD0 = {efd0} needs VI0 = VR0/KA = {vi0}, outside [VIMIN, VIMAX] = [{}, {}]",
                    p.vimin, p.vimax
                ),
            ));
        }
        x[TR] = s.vt;
        x[LL] = vi0;
        x[VR] = vr0;
        x[VMV] = vmv0;
        self.vref = vi0 + s.vt - s.vs;
        Ok(())
    }

    fn output(&self, x: &[f64], s: &MachineSignals) -> f64 {
        self.signals(x, s).3
    }

    fn derivatives(&self, x: &[f64], s: &MachineSignals, dx: &mut [f64]) {
        let p = &self.params;
        let (vi, y, vr, efd) = self.signals(x, s);
        let vg = (p.kg * efd).min(p.vgmax);
        dx[TR] = blocks::lag_dx(x[TR], s.vt, 1.0, p.tr);
        dx[LL] = blocks::lead_lag_dx(x[LL], vi, p.tb);
        dx[VR] = blocks::lag_nonwindup_dx(x[VR], y, p.ka, p.ta, p.vrmin, p.vrmax);
        dx[VMV] = blocks::lag_nonwindup_dx(x[VMV], vr - vg, p.km, p.tm, p.vmmin, p.vmmax);
    }

    fn enforce_limits(&self, x: &mut [f64]) {
        let p = &self.params;
        if p.ta > 0.0 {
            x[VR] = x[VR].clamp(p.vrmin, p.vrmax);
        }
        if p.tm > 0.0 {
            x[VMV] = x[VMV].clamp(p.vmmin, p.vmmax);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::exciter_slot::test_support::{max_abs_derivative, simulate};
    use super::*;

    /// ESST3A of buses 1, 3, 6 and 8 in ANDES's `ieee14.dyr`.
    const IEEE14: [f64; 21] = [
        0.02, 0.2, -0.2, 8.0, 1.0, 5.0, 20.0, 0.0, 99.0, -99.0, 1.0, 3.67, 0.435, 5.48, 0.01,
        0.0098, 3.86, 3.33, 0.4, 99.0, 0.0,
    ];

    /// A generator at 1.06 pu delivering 0.9 + j0.3 pu (machine base), EFD0 = 2.1.
    fn signals() -> MachineSignals {
        let v = Complex64::new(1.06, 0.0);
        let i = (Complex64::new(0.9, 0.3) / v).conj();
        MachineSignals {
            omega: 1.0,
            vt: 1.06,
            v,
            i,
            xadifd: 2.1,
            ..Default::default()
        }
    }

    fn initialised() -> (Esst3a, Vec<f64>) {
        let mut d = Esst3a::from_dyr(&IEEE14).unwrap();
        let mut x = vec![0.0; 4];
        d.initialise(2.1, &signals(), &mut x).unwrap();
        (d, x)
    }

    /// VB at `signals()` computed by hand: VE from the phasors, FEX on its first arc.
    fn vb_by_hand() -> f64 {
        let th = 3.33_f64.to_radians();
        let (c, sn) = (math::cos(th), math::sin(th));
        // KP·e^{jθ}·V with V = 1.06: (3.67·1.06·c, 3.67·1.06·s).
        let (mut re, mut im) = (3.67 * 1.06 * c, 3.67 * 1.06 * sn);
        // I = (0.9 − j0.3)/1.06; (KI + KP·e^{jθ}·XL) = (0.435 + 3.67·0.0098·c, 3.67·0.0098·s).
        let (ir, ii) = (0.9 / 1.06, -0.3 / 1.06);
        let (ar, ai) = (0.435 + 3.67 * 0.0098 * c, 3.67 * 0.0098 * sn);
        // j·(a·I) = j·(ar·ir − ai·ii + j(ar·ii + ai·ir)) = −(ar·ii + ai·ir) + j(ar·ir − ai·ii).
        re -= ar * ii + ai * ir;
        im += ar * ir - ai * ii;
        let ve = (re * re + im * im).sqrt();
        let in_ = 0.01 * 2.1 / ve;
        assert!(in_ < 0.433);
        ve * (1.0 - in_ / 3.0_f64.sqrt())
    }

    #[test]
    fn the_ieee14_record_counts_21_and_initialises_to_a_steady_state() {
        let (d, x) = initialised();
        let s = signals();
        assert_eq!(d.params.km, 8.0);
        assert_eq!(d.params.thetap, 3.33);
        assert_eq!(d.params.vmmin, 0.0);
        assert!((d.vb(&s) - vb_by_hand()).abs() < 1e-12);
        assert!(max_abs_derivative(&d, &x, &s) < 1e-12);
        assert!((d.output(&x, &s) - 2.1).abs() < 1e-12);
        // VR0 = VM0/KM + KG·EFD0, VI0 = VR0/KA.
        let vr0 = 2.1 / vb_by_hand() / 8.0 + 2.1;
        assert!((x[2] - vr0).abs() < 1e-12);
        assert!((d.vref() - (1.06 + vr0 / 20.0)).abs() < 1e-12);
    }

    #[test]
    fn initialise_agrees_with_andes_at_ieee14_generator_1() {
        // GENROU_1 of ieee14 after ANDES 2.0.0's power flow and TDS initialisation (its machine
        // dq frame: the magnitudes VE takes do not depend on the frame): VE = 3.7205404777120172,
        // VB = 3.7112074173016834 (FEX with the standard's rounded 0.577), VM = 0.43584597156800897,
        // VR = 1.671995548930254, Vref0 = 1.1135997774465245.
        let efd0 = 1.6175148024842534;
        let s = MachineSignals {
            omega: 1.0,
            vt: 1.0300000000000118,
            v: Complex64::new(0.9086379337115653, 0.48505371395382757),
            i: Complex64::new(0.5985710190356957, 0.5574388995416362),
            xadifd: efd0,
            ..Default::default()
        };
        let mut d = Esst3a::from_dyr(&IEEE14).unwrap();
        let mut x = [0.0; 4];
        d.initialise(efd0, &s, &mut x).unwrap();
        assert!(
            (d.ve(&s) - 3.7205404777120172).abs() < 1e-12,
            "{}",
            d.ve(&s)
        );
        assert!((d.vb(&s) - 3.7112074173016834).abs() < 1e-5);
        assert!((x[3] - 0.43584597156800897).abs() < 1e-6);
        assert!((x[2] - 1.671995548930254).abs() < 1e-7);
        assert!((d.vref() - 1.1135997774465245).abs() < 1e-8, "{}", d.vref());
        assert!(max_abs_derivative(&d, &x, &s) < 1e-12);
    }

    #[test]
    fn a_vref_step_settles_at_the_inner_loop_closed_form() {
        let (mut d, mut x) = initialised();
        let s = signals();
        let delta = 0.002;
        d.set_vref(d.vref() + delta);
        // TA = 0: VR = KA·y jumps with y's lead TC/TB·Δ; dLL/dt = Δ/TB.
        let mut dx = [0.0; 4];
        d.derivatives(&x, &s, &mut dx);
        assert!((dx[1] - delta / 5.0).abs() < 1e-12);
        // dVM/dt = KM·(KA·TC/TB·Δ)/TM at the first instant.
        assert!((dx[3] - 8.0 * 20.0 * (1.0 / 5.0) * delta / 0.4).abs() < 1e-9);
        // Final value: VR = KA·(VI0 + Δ), VM = KM·(VR − KG·VB·VM) → VM = KM·VR/(1 + KM·KG·VB).
        simulate(&d, &mut x, &s, 2e-3, 120.0);
        let vb = vb_by_hand();
        let vr0 = 2.1 / vb / 8.0 + 2.1;
        let vr = vr0 + 20.0 * delta;
        let efd = vb * 8.0 * vr / (1.0 + 8.0 * 1.0 * vb);
        assert!(
            (d.output(&x, &s) - efd).abs() < 1e-8,
            "{} vs {efd}",
            d.output(&x, &s)
        );
    }

    #[test]
    fn the_input_and_inner_loop_limits_hold_and_release() {
        // The lead-lag bypassed (TB = TC = 0), so that y reverses with the error.
        let mut p = IEEE14;
        (p[4], p[5]) = (0.0, 0.0);
        let mut d = Esst3a::from_dyr(&p).unwrap();
        let mut x = vec![0.0; 4];
        let s = signals();
        d.initialise(2.1, &s, &mut x).unwrap();
        assert!(max_abs_derivative(&d, &x, &s) < 1e-12);
        let v0 = d.vref();
        // A large negative error: VI at VIMIN, VR = KA·VIMIN = −4, VM driven to VMMIN = 0.
        d.set_vref(v0 - 1.0);
        simulate(&d, &mut x, &s, 1e-3, 5.0);
        assert_eq!(x[3], 0.0);
        assert_eq!(d.output(&x, &s), 0.0);
        // The error reverses: VM leaves its lower limit at once.
        d.set_vref(v0 + 1.0);
        let mut dx = [0.0; 4];
        d.derivatives(&x, &s, &mut dx);
        // VI = VIMAX: VR = KA·VIMAX = 4, dVM/dt = KM·(4 − 0)/TM = 80.
        assert!((dx[3] - 80.0).abs() < 1e-9, "{}", dx[3]);
        simulate(&d, &mut x, &s, 1e-3, 0.05);
        assert!(d.output(&x, &s) > 0.1);
    }

    #[test]
    fn refusals_name_the_limit_and_the_value() {
        let mut d = Esst3a::from_dyr(&IEEE14).unwrap();
        // EFD0 = 8 needs VR0 = 8/VB/8 + VGMAX ≈ 4.11 and VI0 = VR0/KA ≈ 0.205 > VIMAX = 0.2.
        let e = d.initialise(8.0, &signals(), &mut [0.0; 4]).unwrap_err();
        assert!(e.message.contains("VIMAX"), "{}", e.message);
        assert!(
            d.initialise(-0.1, &signals(), &mut [0.0; 4])
                .unwrap_err()
                .message
                .contains("VMMIN")
        );
        assert!(
            Esst3a::from_dyr(&IEEE14[..20])
                .unwrap_err()
                .message
                .contains("takes 21")
        );
        let mut p = IEEE14;
        p[18] = 0.0;
        assert!(
            Esst3a::from_dyr(&p)
                .unwrap_err()
                .message
                .contains("algebraic loop")
        );
        let mut p = IEEE14;
        p[3] = -8.0;
        assert!(
            Esst3a::from_dyr(&p)
                .unwrap_err()
                .message
                .contains("KM = -8")
        );
    }
}
