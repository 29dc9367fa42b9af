//! PSS/E ESDC1A: the IEEE Std 421.5-2005 type DC1A excitation system (a DC commutator exciter
//! with a continuously acting regulator whose supply does not depend on the terminal voltage),
//! as a slot device.
//!
//! Sources: IEEE Std 421.5-2005 §5.1 (type DC1A; 2016 the same diagram); the PSS/E Model
//! Library's ESDC1A data sheet (record order TR KA TA TB TC VRMAX VRMIN KE TE KF TF1 SWITCH E1
//! SE(E1) E2 SE(E2), 16 values, as ANDES's `andes/io/psse-dyr.yaml` maps it).
//!
//! ```text
//! VM:   TR·dVM/dt = VT − VM                         (TR = 0: VM = VT)
//!       u = Vref − VM + VS − VF
//! LL:   TB·dLL/dt = u − LL,  y = LL + TC/TB·(u − LL) (TB = 0: y = u)
//! VR:   TA·dVR/dt = KA·y − VR,  VRMIN ≤ VR ≤ VRMAX   (non-windup; TA = 0: VR = clamp(KA·y))
//! EFD:  TE·dEFD/dt = VR − (KE + SE(EFD))·EFD
//! XF:   TF1·dXF/dt = EFD − XF,  VF = KF·(EFD − XF)/TF1
//! ```
//!
//! The diagram is IEEEX1's (the 1979/1981 DC1) and runs on the DC exciter core of
//! [`exdc2`](super::exdc2) with fixed regulator limits: the same saturation (PSS/E's quadratic
//! form through the two points), KE = 0 replaced by the KE that makes VR0 = 0 (KE = −SE(EFD0),
//! PSS/E's convention for its DC exciters), SWITCH read and unused, no speed multiplication.
//!
//! - What the 2005 diagram adds and gridfmu has not: the under-excitation limiter's HV gate
//!   (VUEL, alternate input points) and the over-excitation input: no such signal in
//!   `MachineSignals`, as with PSS/E's defaults (no limiter connected).
//! - Differences from ANDES's ESDC1A (`andes/models/exciter/esdc1a.py`, derived from its
//!   ESDC2A), PSS/E followed: ANDES takes KE = 0 literally (VR0 = SE(EFD0)·EFD0) and reads
//!   VRMAX = 0 as unlimited (999); here KE = 0 is PSS/E's computed KE and VRMAX is the value
//!   given. ANDES also leaves out the HV gate.
//!
//! States, in order: `VM`, `LL`, `VR`, `EFD`, `XF`. All signals on the machine's MVA base.

use super::exdc2::{DcExciter, Exdc2Params};
use super::slot::{MachineSignals, ParamError, SlotDevice, SlotInitError};

/// ESDC1A parameters: the 16 values of the DC exciter record, in its `.dyr` order (the same
/// fields as EXDC2's; VRMAX and VRMIN are fixed limits here).
pub type Esdc1aParams = Exdc2Params;

/// The ESDC1A exciter: its parameters and, after `initialise`, its Vref.
#[derive(Debug, Clone, PartialEq)]
pub struct Esdc1a {
    /// Its `.dyr` parameters.
    pub params: Esdc1aParams,
    core: DcExciter,
}

impl Esdc1a {
    /// The exciter of a `.dyr` record (the values after the model name and ID).
    pub fn from_dyr(p: &[f64]) -> Result<Self, ParamError> {
        let params = Exdc2Params::read("ESDC1A", p, false)?;
        let core = params.core("ESDC1A", false)?;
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

impl SlotDevice for Esdc1a {
    fn model(&self) -> &'static str {
        "ESDC1A"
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
    use super::super::blocks::QuadraticSaturation;
    use super::super::exciter_slot::test_support::{max_abs_derivative, simulate};
    use super::*;

    /// Typical DC1A data (the magnitudes of IEEE Std 421.5's DC1A sample: KA 46, TA 0.06,
    /// VRMAX 1, VRMIN −0.9, KE 0 — computed —, TE 0.46, KF 0.1, TF1 1, SE(3.1) 0.33,
    /// SE(2.3) 0.1).
    const DC1A: [f64; 16] = [
        0.0, 46.0, 0.06, 0.0, 0.0, 1.0, -0.9, 0.0, 0.46, 0.1, 1.0, 0.0, 3.1, 0.33, 2.3, 0.1,
    ];

    fn signals(vt: f64) -> MachineSignals {
        MachineSignals {
            omega: 1.0,
            vt,
            ..Default::default()
        }
    }

    #[test]
    fn the_record_reads_in_order_and_initialises_to_a_steady_state() {
        let mut d = Esdc1a::from_dyr(&DC1A).unwrap();
        assert_eq!((d.params.ka, d.params.te, d.params.tf1), (46.0, 0.46, 1.0));
        assert_eq!((d.params.e1, d.params.se2), (3.1, 0.1));
        let mut x = [0.0; 5];
        let s = signals(1.02);
        d.initialise(2.5, &s, &mut x).unwrap();
        assert!(max_abs_derivative(&d, &x, &s) < 1e-12);
        assert_eq!(d.output(&x, &s), 2.5);
        // KE = 0 in the data: KE = −SE(EFD0), VR0 = 0, Vref = VT.
        let sat = QuadraticSaturation::from_points(3.1, 0.33, 2.3, 0.1).unwrap();
        assert!((d.effective_ke() + sat.se(2.5)).abs() < 1e-15);
        assert!(x[2].abs() < 1e-15);
        assert!((d.vref() - 1.02).abs() < 1e-15);
    }

    #[test]
    fn a_vref_step_gives_the_closed_form_slope_and_final_value() {
        // KE = 1: the final EFD solves KE·E + B·(E − A)² = VR0 + KA·Δ (VF → 0 at rest).
        let mut p = DC1A;
        p[7] = 1.0;
        let mut d = Esdc1a::from_dyr(&p).unwrap();
        let mut x = [0.0; 5];
        let s = signals(1.0);
        d.initialise(0.8, &s, &mut x).unwrap();
        // No saturation at 0.8 (below A): VR0 = KE·EFD0.
        assert!((x[2] - 0.8).abs() < 1e-15);
        let delta = 0.003;
        d.set_vref(d.vref() + delta);
        let mut dx = [0.0; 5];
        d.derivatives(&x, &s, &mut dx);
        // TB = 0 bypasses the lead-lag, TR = 0 the transducer: dVR/dt = KA·Δ/TA.
        assert!((dx[2] - 46.0 * delta / 0.06).abs() < 1e-9, "{}", dx[2]);
        assert_eq!(dx[3], 0.0);
        // The slowest mode, τ ≈ TF1·(1 + KA·KF/KE) = 5.6 s, has died out after 150 s.
        simulate(&d, &mut x, &s, 1e-3, 150.0);
        let vr1 = 0.8 + 46.0 * delta;
        assert!((x[2] - vr1).abs() < 1e-8, "{}", x[2]);
        let sat = QuadraticSaturation::from_points(3.1, 0.33, 2.3, 0.1).unwrap();
        // 0.938 is below A: EFD = VR/KE.
        assert!(vr1 < sat.a);
        assert!((x[3] - vr1).abs() < 1e-8, "{}", x[3]);
    }

    #[test]
    fn the_fixed_limit_does_not_wind_up() {
        let mut d = Esdc1a::from_dyr(&DC1A).unwrap();
        let mut x = [0.0; 5];
        let s = signals(1.0);
        d.initialise(2.5, &s, &mut x).unwrap();
        let v0 = d.vref();
        d.set_vref(v0 + 0.5);
        simulate(&d, &mut x, &s, 1e-3, 3.0);
        assert_eq!(x[2], 1.0);
        // A low terminal voltage does not move a DC1A limit.
        simulate(&d, &mut x, &signals(0.5), 1e-3, 0.2);
        assert_eq!(x[2], 1.0);
        // The error reverses: VR leaves the limit at once.
        d.set_vref(v0 - 0.5);
        let mut dx = [0.0; 5];
        d.derivatives(&x, &s, &mut dx);
        assert!(dx[2] < -100.0, "{}", dx[2]);
        simulate(&d, &mut x, &s, 1e-3, 0.5);
        assert_eq!(x[2], -0.9);
    }

    #[test]
    fn from_dyr_refuses_wrong_counts_and_bad_values() {
        let e = Esdc1a::from_dyr(&DC1A[..15]).unwrap_err();
        assert!(
            e.message.contains("ESDC1A takes 16") && e.message.contains("has 15"),
            "{}",
            e.message
        );
        let mut p = DC1A;
        p[1] = 0.0;
        assert!(
            Esdc1a::from_dyr(&p)
                .unwrap_err()
                .message
                .contains("ESDC1A parameter KA = 0")
        );
        let mut p = DC1A;
        p[10] = 0.0;
        assert!(
            Esdc1a::from_dyr(&p)
                .unwrap_err()
                .message
                .contains("pure derivative")
        );
        let mut p = DC1A;
        p[3] = f64::INFINITY;
        assert!(
            Esdc1a::from_dyr(&p)
                .unwrap_err()
                .message
                .contains("TB = inf")
        );
        // EFD0 beyond what VRMAX can hold.
        let mut p = DC1A;
        p[7] = 1.0;
        let mut d = Esdc1a::from_dyr(&p).unwrap();
        let e = d.initialise(1.2, &signals(1.0), &mut [0.0; 5]).unwrap_err();
        assert!(e.message.contains("above VRMAX = 1"), "{}", e.message);
    }
}
