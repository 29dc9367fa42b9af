//! PSS/E ESDC2A: the IEEE Std 421.5-2005 type DC2A excitation system (a DC commutator exciter
//! whose regulator is supplied from the generator terminals, so that its limits scale with the
//! terminal voltage), as a slot device.
//!
//! Sources: IEEE Std 421.5-2005 §5.2 (type DC2A; 2016 the same diagram); the PSS/E Model
//! Library's ESDC2A data sheet (record order TR KA TA TB TC VRMAX VRMIN KE TE KF TF1 SWITCH E1
//! SE(E1) E2 SE(E2), 16 values, as ANDES's `andes/io/psse-dyr.yaml` maps it).
//!
//! ```text
//! VM:   TR·dVM/dt = VT − VM                         (TR = 0: VM = VT)
//!       u = Vref − VM + VS − VF
//! LL:   TB·dLL/dt = u − LL,  y = LL + TC/TB·(u − LL) (TB = 0: y = u)
//! VR:   TA·dVR/dt = KA·y − VR,  VT·VRMIN ≤ VR ≤ VT·VRMAX   (non-windup; TA = 0: clamp(KA·y))
//! EFD:  TE·dEFD/dt = VR − (KE + SE(EFD))·EFD
//! XF:   TF1·dXF/dt = EFD − XF,  VF = KF·(EFD − XF)/TF1
//! ```
//!
//! The diagram is EXDC2's (the 1981 DC2) and runs on its DC exciter core
//! ([`exdc2`](super::exdc2)), the moving limits VT·VRMAX, VT·VRMIN held in the derivative
//! ([`blocks::lag_nonwindup_moving_dx`](super::blocks::lag_nonwindup_moving_dx)); the same
//! saturation, KE = 0 convention (KE = −SE(EFD0)), SWITCH read and unused, no speed
//! multiplication.
//!
//! - What the 2005 diagram adds and gridfmu has not: the under-excitation limiter's HV gate and
//!   the over-excitation input (no such signals in `MachineSignals`: PSS/E's defaults).
//! - Differences from ANDES's ESDC2A (`andes/models/exciter/esdc2a.py`), PSS/E followed: ANDES
//!   takes KE = 0 literally and reads VRMAX = 0 as unlimited (999·VT); here KE = 0 is PSS/E's
//!   computed KE and VRMAX the value given. ANDES's limits are VT-scaled too, so unlike EXDC2
//!   this model does not change with `--conventions`.
//!
//! States, in order: `VM`, `LL`, `VR`, `EFD`, `XF`. All signals on the machine's MVA base.

use super::exdc2::{DcExciter, Exdc2Params};
use super::slot::{MachineSignals, ParamError, SlotDevice, SlotInitError};

/// ESDC2A parameters: the 16 values of the DC exciter record, in its `.dyr` order (the same
/// fields as EXDC2's; VRMAX and VRMIN in pu of VT).
pub type Esdc2aParams = Exdc2Params;

/// The ESDC2A exciter: its parameters and, after `initialise`, its Vref.
#[derive(Debug, Clone, PartialEq)]
pub struct Esdc2a {
    /// Its `.dyr` parameters.
    pub params: Esdc2aParams,
    core: DcExciter,
}

impl Esdc2a {
    /// The exciter of a `.dyr` record (the values after the model name and ID).
    pub fn from_dyr(p: &[f64]) -> Result<Self, ParamError> {
        let params = Exdc2Params::read("ESDC2A", p, true)?;
        let core = params.core("ESDC2A", true)?;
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

impl SlotDevice for Esdc2a {
    fn model(&self) -> &'static str {
        "ESDC2A"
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

    /// Typical DC2A data (the magnitudes of IEEE Std 421.5's DC2A sample: KA 300, TA 0.01,
    /// VRMAX 4.95, VRMIN −4.9, KE 1, TE 1.33, KF 0.1, TF1 0.675, SE(3.05) 0.279,
    /// SE(2.29) 0.117), with a transducer TR = 0.02 s.
    const DC2A: [f64; 16] = [
        0.02, 300.0, 0.01, 0.0, 0.0, 4.95, -4.9, 1.0, 1.33, 0.1, 0.675, 0.0, 3.05, 0.279, 2.29,
        0.117,
    ];

    fn signals(vt: f64) -> MachineSignals {
        MachineSignals {
            omega: 1.0,
            vt,
            ..Default::default()
        }
    }

    fn sat() -> QuadraticSaturation {
        QuadraticSaturation::from_points(3.05, 0.279, 2.29, 0.117).unwrap()
    }

    #[test]
    fn the_record_reads_in_order_and_initialises_to_a_steady_state() {
        let mut d = Esdc2a::from_dyr(&DC2A).unwrap();
        assert_eq!(
            (d.params.tr, d.params.ka, d.params.tf1),
            (0.02, 300.0, 0.675)
        );
        assert_eq!((d.params.e2, d.params.se2), (2.29, 0.117));
        let mut x = [0.0; 5];
        let s = signals(1.03);
        d.initialise(2.4, &s, &mut x).unwrap();
        assert!(max_abs_derivative(&d, &x, &s) < 1e-12);
        assert_eq!(d.output(&x, &s), 2.4);
        // VR0 = (KE + SE(EFD0))·EFD0; Vref = VT + VR0/KA.
        let vr0 = 2.4 + sat().se_times(2.4);
        assert!((x[2] - vr0).abs() < 1e-14);
        assert!((d.vref() - (1.03 + vr0 / 300.0)).abs() < 1e-14);
        assert_eq!(d.effective_ke(), 1.0);
    }

    #[test]
    fn a_vref_step_settles_on_the_saturation_curve() {
        // KF = 0.01: the slowest mode, τ ≈ (TE + KE'·TF1 + KA·KF)/KE' with KE' = d(SE·E)/dE + KE
        // ≈ 1.3, is 4 s (25 s with the record's KF = 0.1).
        let mut p = DC2A;
        p[9] = 0.01;
        let mut d = Esdc2a::from_dyr(&p).unwrap();
        let mut x = [0.0; 5];
        let s = signals(1.0);
        d.initialise(2.4, &s, &mut x).unwrap();
        let vr0 = x[2];
        let delta = 0.002;
        d.set_vref(d.vref() + delta);
        let mut dx = [0.0; 5];
        d.derivatives(&x, &s, &mut dx);
        // TB = 0: dVR/dt = KA·Δ/TA = 300·0.002/0.01 = 60.
        assert!((dx[2] - 60.0).abs() < 1e-9, "{}", dx[2]);
        // Final value: VR1 = VR0 + KA·Δ and KE·E + B·(E − A)² = VR1, the larger root of
        // B·E² + (KE − 2AB)·E + (B·A² − VR1) = 0.
        simulate(&d, &mut x, &s, 5e-4, 100.0);
        let (a, b) = (sat().a, sat().b);
        let vr1 = vr0 + 300.0 * delta;
        let (qa, qb, qc) = (b, 1.0 - 2.0 * a * b, b * a * a - vr1);
        let e = (-qb + (qb * qb - 4.0 * qa * qc).sqrt()) / (2.0 * qa);
        assert!(e > a);
        assert!((x[3] - e).abs() < 1e-8, "{} vs {e}", x[3]);
        assert!((x[2] - vr1).abs() < 1e-8);
    }

    #[test]
    fn the_limit_scales_with_vt_and_does_not_wind_up() {
        let mut d = Esdc2a::from_dyr(&DC2A).unwrap();
        let mut x = [0.0; 5];
        let s = signals(1.0);
        d.initialise(2.4, &s, &mut x).unwrap();
        let v0 = d.vref();
        d.set_vref(v0 + 1.0);
        simulate(&d, &mut x, &s, 2e-4, 1.0);
        assert!(x[2] <= 4.95 + 1e-12 && x[2] > 4.95 - 1e-9, "VR = {}", x[2]);
        // VT falls to 0.6: the limit falls to 2.97 and VR follows it down.
        simulate(&d, &mut x, &signals(0.6), 2e-4, 0.2);
        assert!(x[2] <= 2.97 + 1e-4 && x[2] > 2.97 - 1e-6, "VR = {}", x[2]);
        // The error reverses: VR leaves the limit at once.
        d.set_vref(v0 - 1.0);
        let mut dx = [0.0; 5];
        d.derivatives(&x, &signals(0.6), &mut dx);
        assert!(dx[2] < -1000.0, "{}", dx[2]);
    }

    #[test]
    fn from_dyr_refuses_wrong_counts_and_bad_values() {
        let mut p = DC2A.to_vec();
        p.push(1.0);
        assert!(
            Esdc2a::from_dyr(&p)
                .unwrap_err()
                .message
                .contains("ESDC2A takes 16")
        );
        let mut p = DC2A;
        (p[5], p[6]) = (-1.0, 1.0);
        assert!(
            Esdc2a::from_dyr(&p)
                .unwrap_err()
                .message
                .contains("VRMIN = 1 above VRMAX = -1")
        );
        let mut p = DC2A;
        (p[12], p[13], p[14], p[15]) = (3.0, 0.5, 4.0, 0.2);
        assert!(
            Esdc2a::from_dyr(&p)
                .unwrap_err()
                .message
                .contains("SE·E must grow")
        );
        let mut d = Esdc2a::from_dyr(&DC2A).unwrap();
        // EFD0 = 4.5 needs VR0 = 4.5 + B·(4.5 − A)² above 4.95·0.9.
        let e = d.initialise(4.5, &signals(0.9), &mut [0.0; 5]).unwrap_err();
        assert!(e.message.contains("VRMAX·VT"), "{}", e.message);
    }
}
