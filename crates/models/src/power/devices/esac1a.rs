//! IEEE Std 421.5 type AC1A exciter (ESAC1A): alternator with non-controlled rectifiers, the baseline
//! exciter of G4 (docs/model.md §D2; the AC1A block diagram is IEEE Std 421.5-2005 §6.1).
//!
//! ```text
//! VM:    TR·dVM/dt = Vt − VM                        (transducer; TR = 0 → VM = Vt, algebraic)
//!        u  = Vref − VM + Vs − VF                   (summing junction)
//! x_LL:  TB·dx/dt = u − x,  y = x + (TC/TB)·(u − x) (lead-lag (1+sTC)/(1+sTB); TB = 0 → y = u)
//! VA:    TA·dVA/dt = KA·y − VA, VAMIN ≤ VA ≤ VAMAX  (non-windup limits; TA = 0 → VA = clamp(KA·y))
//!        VR = clamp(VA, VRMIN, VRMAX)
//! VE:    TE·dVE/dt = VR − VFE,  VE ≥ 0              (exciter alternator; lower limit non-windup)
//!        VFE = KE·VE + SE(VE)·VE + KD·IFD
//! xF:    TF·dxF/dt = VFE − xF                       (rate feedback VF = sKF/(1+sTF)·VFE,
//!        VF = (KF/TF)·(VFE − xF)                     realised as KF/TF·(1 − 1/(1+sTF))·VFE)
//!        EFD = VE·FEX(IN),  IN = KC·IFD/VE          (rectifier regulation, IEEE 421.5 annex)
//! ```
//!
//! The rate-feedback state is the lag `xF` (VFE seen through 1/(1+sTF)), not the signal VF itself:
//! a state equal to VF would need dVFE/dt, hence dIFD/dt, which the exciter does not receive. In
//! steady state xF = VFE and VF = 0.
//!
//! Everything is per unit on the machine's base (the same base as the plant's Efd, Ifd and Vt), times
//! in seconds. The module depends on no other gridfmu module than the device trait.

use serde::{Deserialize, Serialize};

// `SlotDevice` is not imported by name: `Esac1a` is also a [`Device`], whose methods share names.
use super::slot::{self, MachineSignals, ParamError, SlotInitError};
use super::{Device, Initialised};

/// sqrt(3). IEEE Std 421.5 writes FEX with the rounded constants 0.577 (= 1/√3), 0.433 (= √3/4)
/// and 1.732 (= √3); with the exact values the three arcs join continuously at IN = √3/4 and IN = 0.75.
const SQRT3: f64 = 1.732_050_807_568_877_2;

/// Parameters of the ESAC1A exciter (all pu on the machine base, times in s).
///
/// Defaults are the IEEE Std 421.5 sample data for AC1A quoted in docs/model.md §D2
/// (KA 400, TA 0.02 s, TB = TC = 0, VAMAX/VAMIN ±14.5, TE 0.8 s, KF 0.03, TF 1 s, KC 0.20, KD 0.38,
/// KE 1.0, VE1 4.18 / SE(VE1) 0.10, VE2 3.14 / SE(VE2) 0.03, VRMAX 6.03, VRMIN −5.43), with TR = 0.02 s
/// (the upper end of the 0–0.02 s range the spec gives; the same Tr as the static exciters).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Esac1aParams {
    /// Transducer time constant TR (s), ≥ 0; 0 makes VM = Vt algebraic.
    pub tr: f64,
    /// Lead time constant TC (s), ≥ 0.
    pub tc: f64,
    /// Lag time constant TB (s), ≥ 0; 0 bypasses the lead-lag (then TC must be 0).
    pub tb: f64,
    /// Regulator gain KA (pu/pu), ≥ 0 (> 0 to initialise).
    pub ka: f64,
    /// Regulator time constant TA (s), ≥ 0; 0 makes VA algebraic.
    pub ta: f64,
    /// Upper regulator (non-windup) limit VAMAX (pu).
    pub vamax: f64,
    /// Lower regulator (non-windup) limit VAMIN (pu).
    pub vamin: f64,
    /// Upper regulator-output limit VRMAX (pu).
    pub vrmax: f64,
    /// Lower regulator-output limit VRMIN (pu).
    pub vrmin: f64,
    /// Exciter time constant TE (s), > 0.
    pub te: f64,
    /// Rate-feedback gain KF (pu), ≥ 0.
    pub kf: f64,
    /// Rate-feedback time constant TF (s), > 0.
    pub tf: f64,
    /// Rectifier loading factor KC (pu), ≥ 0.
    pub kc: f64,
    /// Demagnetising factor KD (pu), ≥ 0.
    pub kd: f64,
    /// Exciter field constant KE (pu).
    pub ke: f64,
    /// First saturation point: exciter voltage VE1 (pu).
    pub e1: f64,
    /// Saturation function at VE1, SE(VE1) (≥ 0).
    pub se1: f64,
    /// Second saturation point: exciter voltage VE2 (pu).
    pub e2: f64,
    /// Saturation function at VE2, SE(VE2) (≥ 0).
    pub se2: f64,
}

impl Default for Esac1aParams {
    /// IEEE Std 421.5 AC1A sample data (docs/model.md §D2), TR = 0.02 s.
    #[allow(clippy::approx_constant)] // VE2 = 3.14 pu is the standard's sample value, not π.
    fn default() -> Self {
        Self {
            tr: 0.02,
            tc: 0.0,
            tb: 0.0,
            ka: 400.0,
            ta: 0.02,
            vamax: 14.5,
            vamin: -14.5,
            vrmax: 6.03,
            vrmin: -5.43,
            te: 0.8,
            kf: 0.03,
            tf: 1.0,
            kc: 0.20,
            kd: 0.38,
            ke: 1.0,
            e1: 4.18,
            se1: 0.10,
            e2: 3.14,
            se2: 0.03,
        }
    }
}

/// What can go wrong with ESAC1A data or its operating point. `field` names the parameter (or input).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Esac1aError {
    /// A parameter is out of its range.
    #[error("ESAC1A parameter `{field}`: {reason}")]
    Parameter {
        /// The offending parameter, as spelt in [`Esac1aParams`].
        field: &'static str,
        /// Why it is rejected.
        reason: String,
    },
    /// The operating point cannot be held by this exciter.
    #[error("ESAC1A operating point (`{field}`): {reason}")]
    OperatingPoint {
        /// The quantity at fault (`efd0`, `ifd0`, `vt0`, `va0`, `vr0`, `ka`).
        field: &'static str,
        /// Why.
        reason: String,
    },
}

fn bad(field: &'static str, reason: impl Into<String>) -> Esac1aError {
    Esac1aError::Parameter {
        field,
        reason: reason.into(),
    }
}

fn bad_op(field: &'static str, reason: impl Into<String>) -> Esac1aError {
    Esac1aError::OperatingPoint {
        field,
        reason: reason.into(),
    }
}

impl Esac1aParams {
    /// Check every parameter; the error names the first offending field.
    pub fn validate(&self) -> Result<(), Esac1aError> {
        let all = [
            ("tr", self.tr),
            ("tc", self.tc),
            ("tb", self.tb),
            ("ka", self.ka),
            ("ta", self.ta),
            ("vamax", self.vamax),
            ("vamin", self.vamin),
            ("vrmax", self.vrmax),
            ("vrmin", self.vrmin),
            ("te", self.te),
            ("kf", self.kf),
            ("tf", self.tf),
            ("kc", self.kc),
            ("kd", self.kd),
            ("ke", self.ke),
            ("e1", self.e1),
            ("se1", self.se1),
            ("e2", self.e2),
            ("se2", self.se2),
        ];
        for (field, v) in all {
            if !v.is_finite() {
                return Err(bad(field, format!("must be finite, is {v}")));
            }
        }
        for (field, v) in [
            ("tr", self.tr),
            ("tc", self.tc),
            ("tb", self.tb),
            ("ka", self.ka),
            ("ta", self.ta),
            ("kf", self.kf),
            ("kc", self.kc),
            ("kd", self.kd),
            ("se1", self.se1),
            ("se2", self.se2),
        ] {
            if v < 0.0 {
                return Err(bad(field, format!("must be ≥ 0, is {v}")));
            }
        }
        for (field, v) in [("te", self.te), ("tf", self.tf)] {
            if v <= 0.0 {
                return Err(bad(field, format!("must be > 0, is {v}")));
            }
        }
        if self.tb == 0.0 && self.tc != 0.0 {
            return Err(bad(
                "tc",
                format!(
                    "TC = {} with TB = 0 is an improper (pure-derivative) lead",
                    self.tc
                ),
            ));
        }
        if self.vamin >= self.vamax {
            return Err(bad(
                "vamin",
                format!("VAMIN = {} must be < VAMAX = {}", self.vamin, self.vamax),
            ));
        }
        if self.vrmin >= self.vrmax {
            return Err(bad(
                "vrmin",
                format!("VRMIN = {} must be < VRMAX = {}", self.vrmin, self.vrmax),
            ));
        }
        saturation_from_points(self.e1, self.se1, self.e2, self.se2)?;
        Ok(())
    }

    /// The saturation curve of these parameters (see [`saturation_from_points`]).
    pub fn saturation(&self) -> Result<Saturation, Esac1aError> {
        saturation_from_points(self.e1, self.se1, self.e2, self.se2)
    }
}

/// The five states, in the order of the block diagram.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Esac1aState {
    /// Transducer output VM (pu). Unused (derivative 0) when TR = 0.
    pub vm: f64,
    /// Lead-lag state x_LL (pu of the summing-junction signal). Unused (derivative 0) when TB = 0.
    pub x_ll: f64,
    /// Regulator output VA (pu). Unused (derivative 0) when TA = 0.
    pub va: f64,
    /// Exciter alternator output voltage VE (pu), ≥ 0.
    pub ve: f64,
    /// Rate-feedback lag state xF: VFE through 1/(1+sTF) (pu); VF = (KF/TF)·(VFE − xF).
    pub xf: f64,
}

/// Number of states.
pub const STATES: usize = 5;

impl Esac1aState {
    /// The states as `[vm, x_ll, va, ve, xf]`.
    pub fn to_array(&self) -> [f64; STATES] {
        [self.vm, self.x_ll, self.va, self.ve, self.xf]
    }

    /// The states from the first five slots of `x`, `[vm, x_ll, va, ve, xf]`.
    pub fn from_slice(x: &[f64]) -> Self {
        Self {
            vm: x[0],
            x_ll: x[1],
            va: x[2],
            ve: x[3],
            xf: x[4],
        }
    }

    /// The states from `[vm, x_ll, va, ve, xf]`.
    pub fn from_array(x: [f64; STATES]) -> Self {
        Self::from_slice(&x)
    }
}

/// Signals entering the exciter, all absolute values (pu).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Esac1aInputs {
    /// Terminal voltage magnitude Vt (pu).
    pub vt: f64,
    /// Field current IFD (pu; with the one-axis machine IFD = E'q + (Xd − X'd)·Id).
    pub ifd: f64,
    /// Stabiliser signal Vs (pu).
    pub vs: f64,
    /// Voltage reference Vref (pu).
    pub vref: f64,
}

/// The algebraic signals of the block diagram at one instant (for outputs and checks).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Esac1aSignals {
    /// Sensed voltage VM actually used (the state, or Vt when TR = 0) (pu).
    pub vm: f64,
    /// Rate feedback VF (pu).
    pub vf: f64,
    /// Summing-junction output u = Vref − VM + Vs − VF (pu).
    pub u: f64,
    /// Lead-lag output y (pu).
    pub y: f64,
    /// Regulator output VA actually used, within [VAMIN, VAMAX] (pu).
    pub va: f64,
    /// Regulator output after the VR limits (pu).
    pub vr: f64,
    /// Exciter field current VFE = KE·VE + SE(VE)·VE + KD·IFD (pu).
    pub vfe: f64,
    /// Rectifier loading IN = KC·IFD/VE.
    pub in_: f64,
    /// Field voltage EFD = VE·FEX(IN) (pu).
    pub efd: f64,
}

/// Rectifier regulation characteristic FEX(IN) (IEEE Std 421.5, rectifier-regulation annex):
///
/// ```text
/// FEX = 1                    IN ≤ 0
///     = 1 − IN/√3            0 < IN ≤ √3/4      (standard: 1 − 0.577·IN, IN ≤ 0.433)
///     = sqrt(0.75 − IN²)     √3/4 < IN < 0.75
///     = √3·(1 − IN)          0.75 ≤ IN ≤ 1      (standard: 1.732·(1 − IN))
///     = 0                    IN > 1
/// ```
///
/// The exact constants of which the standard's are roundings make FEX continuous (and strictly
/// decreasing on [0, 1]); with the rounded ones it jumps by 1.6·10⁻⁴ at IN = 0.433.
pub fn fex(in_: f64) -> f64 {
    if in_ <= 0.0 {
        1.0
    } else if in_ <= SQRT3 / 4.0 {
        1.0 - in_ / SQRT3
    } else if in_ < 0.75 {
        (0.75 - in_ * in_).sqrt()
    } else if in_ <= 1.0 {
        SQRT3 * (1.0 - in_)
    } else {
        0.0
    }
}

/// Field voltage EFD = VE·FEX(KC·IFD/VE) (pu). VE ≤ 0 gives 0 (the rectifier blocks).
pub fn efd_of(kc: f64, ve: f64, ifd: f64) -> f64 {
    if ve <= 0.0 {
        0.0
    } else {
        ve * fex(kc * ifd / ve)
    }
}

/// Inverse of [`efd_of`] for VE: the exciter voltage that gives `efd` (> 0) at field current
/// `ifd` (≥ 0). Exact, per arc of FEX: `EFD = VE·FEX(KC·IFD/VE)` is strictly increasing in VE, and its
/// values at the breakpoints IN = √3/4 and IN = 0.75 are √3·KC·IFD and KC·IFD/√3, so (with c = KC·IFD)
///
/// ```text
/// EFD ≥ √3·c:          EFD = VE − c/√3           → VE = EFD + c/√3
/// c/√3 ≤ EFD < √3·c:   EFD² = 0.75·VE² − c²      → VE = sqrt((EFD² + c²)/0.75)
/// 0 < EFD < c/√3:      EFD = √3·(VE − c)         → VE = EFD/√3 + c
/// ```
///
/// No iteration is needed (so no tolerance: the result is exact to rounding, checked by the tests).
pub fn ve_for_efd(kc: f64, efd: f64, ifd: f64) -> f64 {
    let c = (kc * ifd).max(0.0);
    if efd >= SQRT3 * c {
        efd + c / SQRT3
    } else if efd >= c / SQRT3 {
        ((efd * efd + c * c) / 0.75).sqrt()
    } else {
        efd / SQRT3 + c
    }
}

/// Scaled quadratic exciter saturation, `SE(u)·u = B·(u − A)²` for u > A, 0 otherwise.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Saturation {
    /// Threshold A (pu).
    pub a: f64,
    /// Curvature B (1/pu).
    pub b: f64,
}

impl Saturation {
    /// The product SE(u)·u (pu): B·(u − A)² for u > A, else 0.
    pub fn se_times_u(&self, u: f64) -> f64 {
        if u > self.a {
            self.b * (u - self.a) * (u - self.a)
        } else {
            0.0
        }
    }

    /// The saturation function SE(u) itself (0 for u ≤ 0).
    pub fn se(&self, u: f64) -> f64 {
        if u > 0.0 { self.se_times_u(u) / u } else { 0.0 }
    }
}

/// Fit `SE(u)·u = B·(u − A)²` through (E1, SE(E1)) and (E2, SE(E2)).
///
/// With Pi = SEi·Ei, both points on the branch u > A give sqrt(P1/P2) = r = (E1 − A)/(E2 − A), so
///
/// ```text
/// A = (r·E2 − E1)/(r − 1),   B = P1/(E1 − A)²
/// ```
///
/// (the scaled-quadratic form used for AC exciters in PSS/E-style tools). Special cases: SE1 = SE2 = 0
/// is no saturation (A = B = 0, and E1 = E2 is then allowed); a single zero, at the lower voltage,
/// puts the threshold there (A = that E); the products must grow with the voltage (P at the larger E
/// strictly greater) and E1 ≠ E2, else an error naming the field.
pub fn saturation_from_points(
    e1: f64,
    se1: f64,
    e2: f64,
    se2: f64,
) -> Result<Saturation, Esac1aError> {
    if se1 < 0.0 {
        return Err(bad("se1", format!("must be ≥ 0, is {se1}")));
    }
    if se2 < 0.0 {
        return Err(bad("se2", format!("must be ≥ 0, is {se2}")));
    }
    if se1 == 0.0 && se2 == 0.0 {
        return Ok(Saturation::default());
    }
    if e1 == e2 {
        return Err(bad(
            "e2",
            format!("E1 = E2 = {e1}: two distinct saturation points are needed"),
        ));
    }
    // Order the points so that (lo) has the smaller voltage.
    let ((elo, selo, nlo), (ehi, sehi, nhi)) = if e1 < e2 {
        ((e1, se1, "se1"), (e2, se2, "se2"))
    } else {
        ((e2, se2, "se2"), (e1, se1, "se1"))
    };
    if elo <= 0.0 {
        let f = if e1 < e2 { "e1" } else { "e2" };
        return Err(bad(f, format!("saturation voltages must be > 0, is {elo}")));
    }
    let (plo, phi) = (selo * elo, sehi * ehi);
    if phi <= plo {
        return Err(bad(
            nhi,
            format!(
                "SE·E must grow with E: {phi} at E = {ehi} is not above {plo} at E = {elo} (`{nlo}`)"
            ),
        ));
    }
    if plo == 0.0 {
        return Ok(Saturation {
            a: elo,
            b: phi / ((ehi - elo) * (ehi - elo)),
        });
    }
    let r = (phi / plo).sqrt(); // = (ehi − A)/(elo − A) > 1
    let a = (r * elo - ehi) / (r - 1.0);
    Ok(Saturation {
        a,
        b: phi / ((ehi - a) * (ehi - a)),
    })
}

/// The transducer output in use: the state, or Vt itself when TR = 0.
fn sensed_voltage(p: &Esac1aParams, x: &Esac1aState, vt: f64) -> f64 {
    if p.tr > 0.0 { x.vm } else { vt }
}

/// VFE = KE·VE + SE(VE)·VE + KD·IFD (VE taken ≥ 0).
pub fn exciter_field_current(p: &Esac1aParams, sat: &Saturation, ve: f64, ifd: f64) -> f64 {
    let ve = ve.max(0.0);
    p.ke * ve + sat.se_times_u(ve) + p.kd * ifd
}

/// Every algebraic signal for the state and inputs. `p` must have passed [`Esac1aParams::validate`].
pub fn signals(p: &Esac1aParams, x: &Esac1aState, u: &Esac1aInputs) -> Esac1aSignals {
    let sat = p.saturation().unwrap_or_default();
    signals_with(p, &sat, x, u)
}

fn signals_with(
    p: &Esac1aParams,
    sat: &Saturation,
    x: &Esac1aState,
    inp: &Esac1aInputs,
) -> Esac1aSignals {
    let vm = sensed_voltage(p, x, inp.vt);
    let vfe = exciter_field_current(p, sat, x.ve, inp.ifd);
    let vf = p.kf / p.tf * (vfe - x.xf);
    let u = inp.vref - vm + inp.vs - vf;
    let y = if p.tb > 0.0 {
        x.x_ll + p.tc / p.tb * (u - x.x_ll)
    } else {
        u
    };
    let va = if p.ta > 0.0 { x.va } else { p.ka * y }.clamp(p.vamin, p.vamax);
    let vr = va.clamp(p.vrmin, p.vrmax);
    let ve = x.ve.max(0.0);
    let in_ = if ve > 0.0 {
        p.kc * inp.ifd / ve
    } else {
        f64::INFINITY
    };
    Esac1aSignals {
        vm,
        vf,
        u,
        y,
        va,
        vr,
        vfe,
        in_,
        efd: efd_of(p.kc, ve, inp.ifd),
    }
}

/// Field voltage EFD = VE·FEX(KC·IFD/VE) (pu) for the state and field current `ifd`.
pub fn field_voltage(p: &Esac1aParams, x: &Esac1aState, ifd: f64) -> f64 {
    efd_of(p.kc, x.ve, ifd)
}

/// Time derivatives of the five states (per second). `p` must have passed [`Esac1aParams::validate`].
///
/// Non-windup limits: dVA/dt = 0 when VA ≥ VAMAX and the derivative points up, or VA ≤ VAMIN and it
/// points down; likewise dVE/dt = 0 when VE ≤ 0 and it points down, so VE stays ≥ 0. Bypassed blocks
/// (TR = 0, TB = 0, TA = 0) have derivative 0.
pub fn derivatives(p: &Esac1aParams, x: &Esac1aState, inp: &Esac1aInputs) -> Esac1aState {
    let sat = p.saturation().unwrap_or_default();
    let s = signals_with(p, &sat, x, inp);
    let d_vm = if p.tr > 0.0 {
        (inp.vt - x.vm) / p.tr
    } else {
        0.0
    };
    let d_xll = if p.tb > 0.0 {
        (s.u - x.x_ll) / p.tb
    } else {
        0.0
    };
    let d_va = if p.ta > 0.0 {
        let d = (p.ka * s.y - x.va) / p.ta;
        if (x.va >= p.vamax && d > 0.0) || (x.va <= p.vamin && d < 0.0) {
            0.0
        } else {
            d
        }
    } else {
        0.0
    };
    let d_ve = {
        let d = (s.vr - s.vfe) / p.te;
        if x.ve <= 0.0 && d < 0.0 { 0.0 } else { d }
    };
    let d_xf = (s.vfe - x.xf) / p.tf;
    Esac1aState {
        vm: d_vm,
        x_ll: d_xll,
        va: d_va,
        ve: d_ve,
        xf: d_xf,
    }
}

/// Rate (1/s) with which the ESAC1A of the plant (and of the baseline FMU) pushes VE back at its lower limit 0 (see
/// [`derivatives_continuous`]): the bound −K·VE binds only below VE ≈ 0.1 pu (the fastest free decline,
/// (VRMIN − VFE)/TE, is about −15 pu/s with the sample data), and h·K/2 = 0.5 at the 5 ms step.
pub const VE_FLOOR_RATE: f64 = 200.0;

/// The ESAC1A derivatives as the plant and the baseline FMU integrate them: [`derivatives`] (IEEE 421.5 AC1A)
/// for VM, x_LL and xF, with the two non-windup limits written as continuous functions of the
/// state, because the implicit trapezoidal rule has no solution when dx/dt jumps at a limit (the
/// standard's "derivative 0 on the limit" makes VA⁺ < VAMAX call for a large rise and VA⁺ ≥ VAMAX
/// for none: a 150-ms fault at bus 16 stopped the integrator in its first step):
/// - VA: `TA·dVA/dt = clamp(KA·y, VAMIN, VAMAX) − VA` (the lag's input clamped). From inside the
///   limits VA never leaves them, sits on a limit while KA·y is beyond it and leaves it as soon as
///   KA·y comes back, as the non-windup limit does; it approaches a limit exponentially (time
///   constant TA) instead of at the free rate, e.g. 6 ms instead of 0.5 ms to carry VR from its
///   operating value to VRMAX on a deep fault. TA = 0: as the device (VA algebraic).
/// - VE ≥ 0: `dVE/dt = max((VR − VFE)/TE, −K·VE)`, K = [`VE_FLOOR_RATE`]: equal to the free
///   derivative except within ~0.1 pu of 0, and 0 at VE = 0.
pub fn derivatives_continuous(
    p: &Esac1aParams,
    x: &Esac1aState,
    inputs: &Esac1aInputs,
) -> [f64; STATES] {
    let mut d = derivatives(p, x, inputs);
    let s = signals(p, x, inputs);
    if p.ta > 0.0 {
        d.va = ((p.ka * s.y).clamp(p.vamin, p.vamax) - x.va) / p.ta;
    }
    d.ve = ((s.vr - s.vfe) / p.te).max(-VE_FLOOR_RATE * x.ve);
    d.to_array()
}

/// Steady state holding field voltage `efd0` (> 0) at field current `ifd0` (≥ 0) and terminal
/// voltage `vt0` (> 0), and the reference Vref that keeps it.
///
/// VE0 from EFD0 = VE0·FEX(KC·IFD0/VE0) ([`ve_for_efd`], exact); VFE0 from VE0; VR0 = VA0 = VFE0
/// (dVE/dt = 0), which must lie strictly inside [VRMIN, VRMAX] and [VAMIN, VAMAX]; xF0 = VFE0 (VF = 0);
/// VM0 = Vt0; the lead-lag has unit DC gain, so y0 = u0 = x_LL0 = VA0/KA and Vref = VM0 + VA0/KA
/// (with Vs = 0). Needs KA > 0.
pub fn initialise(
    p: &Esac1aParams,
    efd0: f64,
    ifd0: f64,
    vt0: f64,
) -> Result<(Esac1aState, f64), Esac1aError> {
    p.validate()?;
    if !(efd0.is_finite() && efd0 > 0.0) {
        return Err(bad_op("efd0", format!("EFD0 must be > 0, is {efd0}")));
    }
    if !(ifd0.is_finite() && ifd0 >= 0.0) {
        return Err(bad_op("ifd0", format!("IFD0 must be ≥ 0, is {ifd0}")));
    }
    if !(vt0.is_finite() && vt0 > 0.0) {
        return Err(bad_op("vt0", format!("Vt0 must be > 0, is {vt0}")));
    }
    if p.ka <= 0.0 {
        return Err(bad_op(
            "ka",
            "KA = 0 cannot hold a field voltage: no Vref exists",
        ));
    }
    let sat = p.saturation()?;
    let ve0 = ve_for_efd(p.kc, efd0, ifd0);
    let vfe0 = exciter_field_current(p, &sat, ve0, ifd0);
    let va0 = vfe0;
    if !(va0 > p.vrmin && va0 < p.vrmax) {
        return Err(bad_op(
            "vr0",
            format!(
                "VR0 = VFE0 = {va0} lies outside ({}, {}) (VRMIN, VRMAX)",
                p.vrmin, p.vrmax
            ),
        ));
    }
    if !(va0 > p.vamin && va0 < p.vamax) {
        return Err(bad_op(
            "va0",
            format!(
                "VA0 = {va0} lies outside ({}, {}) (VAMIN, VAMAX)",
                p.vamin, p.vamax
            ),
        ));
    }
    let u0 = va0 / p.ka;
    let state = Esac1aState {
        vm: vt0,
        x_ll: u0,
        va: va0,
        ve: ve0,
        xf: vfe0,
    };
    Ok((state, vt0 + u0))
}

/// The ESAC1A as a plant device ([`Device`]): validated parameters and the reference Vref that
/// holds its operating point.
#[derive(Debug, Clone, PartialEq)]
pub struct Esac1a {
    /// Parameters (validated).
    pub p: Esac1aParams,
    /// Voltage reference Vref (pu) ([`initialise`]).
    pub vref: f64,
}

/// The operating point an ESAC1A must hold (pu).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Esac1aOperatingPoint {
    /// Field voltage EFD0 (> 0).
    pub efd0: f64,
    /// Field current IFD0 (≥ 0).
    pub ifd0: f64,
    /// Terminal voltage Vt0 (> 0).
    pub vt0: f64,
}

/// What the ESAC1A reads at one instant (absolute values, pu).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Esac1aTerminal {
    /// Terminal voltage magnitude Vt.
    pub vt: f64,
    /// Field current IFD.
    pub ifd: f64,
    /// Stabiliser signal Vs.
    pub vs: f64,
}

impl Esac1a {
    /// Field voltage EFD (pu) of the states `x` at field current `ifd` ([`field_voltage`]).
    #[inline]
    pub fn output(&self, x: &[f64], ifd: f64) -> f64 {
        field_voltage(&self.p, &Esac1aState::from_slice(x), ifd)
    }
}

impl Device for Esac1a {
    type Params = Esac1aParams;
    type OperatingPoint = Esac1aOperatingPoint;
    type Inputs = Esac1aTerminal;
    type Error = Esac1aError;

    /// [`initialise`]: the steady state and Vref.
    fn initialise(
        p: Esac1aParams,
        at: &Esac1aOperatingPoint,
    ) -> Result<Initialised<Self>, Esac1aError> {
        let (st, vref) = initialise(&p, at.efd0, at.ifd0, at.vt0)?;
        Ok(Initialised {
            device: Self { p, vref },
            x0: st.to_array().to_vec(),
        })
    }

    fn state_names(&self) -> Vec<String> {
        ["VM", "xLL", "VA", "VE", "xF"]
            .map(|s| format!("esac1a.{s}"))
            .to_vec()
    }

    fn state_count(&self) -> usize {
        STATES
    }

    /// [`derivatives_continuous`], the form the implicit integrator needs.
    #[inline]
    fn derivatives(&self, x: &[f64], u: &Esac1aTerminal, dx: &mut [f64]) {
        let inputs = Esac1aInputs {
            vt: u.vt,
            ifd: u.ifd,
            vs: u.vs,
            vref: self.vref,
        };
        let st = Esac1aState::from_slice(x);
        dx[..STATES].copy_from_slice(&derivatives_continuous(&self.p, &st, &inputs));
    }
}

/// The CONs of PSS/E's ESAC1A record, in the order of its model library (ACTIVSg2000's records
/// read this way: KA 326, TA 0.1 s, VAMAX/VAMIN ±15.2, TE 0.94 s, …).
const DYR_NAMES: [&str; 19] = [
    "TR", "TB", "TC", "KA", "TA", "VAMAX", "VAMIN", "TE", "KF", "TF", "KC", "KD", "KE", "E1",
    "SE(E1)", "E2", "SE(E2)", "VRMAX", "VRMIN",
];

impl Esac1aParams {
    /// The parameters of a PSS/E `.dyr` ESAC1A record (the 19 values after the model name and
    /// ID): TR TB TC KA TA VAMAX VAMIN TE KF TF KC KD KE E1 SE(E1) E2 SE(E2) VRMAX VRMIN, checked
    /// by [`Esac1aParams::validate`].
    pub fn from_dyr(p: &[f64]) -> Result<Self, ParamError> {
        slot::expect_params("ESAC1A", p, 19, 19)?;
        super::exciter_slot::check_finite("ESAC1A", &DYR_NAMES, p)?;
        let q = Self {
            tr: p[0],
            tb: p[1],
            tc: p[2],
            ka: p[3],
            ta: p[4],
            vamax: p[5],
            vamin: p[6],
            te: p[7],
            kf: p[8],
            tf: p[9],
            kc: p[10],
            kd: p[11],
            ke: p[12],
            e1: p[13],
            se1: p[14],
            e2: p[15],
            se2: p[16],
            vrmax: p[17],
            vrmin: p[18],
        };
        q.validate().map_err(|e| ParamError {
            message: e.to_string(),
        })?;
        Ok(q)
    }
}

impl Esac1a {
    /// The exciter of a PSS/E `.dyr` record ([`Esac1aParams::from_dyr`]); its Vref is set by
    /// [`slot::SlotDevice::initialise`].
    pub fn from_dyr(p: &[f64]) -> Result<Self, ParamError> {
        Ok(Self {
            p: Esac1aParams::from_dyr(p)?,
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

    fn slot_inputs(&self, s: &MachineSignals) -> Esac1aInputs {
        Esac1aInputs {
            vt: s.vt,
            ifd: s.xadifd,
            vs: s.vs,
            vref: self.vref,
        }
    }
}

/// ESAC1A in an imported grid's exciter slot: IFD is the machine's XadIfd; the derivatives are
/// the standard's non-windup form ([`derivatives`]; the grid's RK4 holds VA and VE inside their
/// limits after each step, [`SlotDevice::enforce_limits`]), not the continuous form the 39-bus
/// plant's implicit integrator needs.
impl slot::SlotDevice for Esac1a {
    fn model(&self) -> &'static str {
        "ESAC1A"
    }

    fn state_names(&self) -> Vec<&'static str> {
        vec!["VM", "xLL", "VA", "VE", "xF"]
    }

    fn initialise(
        &mut self,
        efd0: f64,
        s: &MachineSignals,
        x: &mut [f64],
    ) -> Result<(), SlotInitError> {
        let (st, vref) = initialise(&self.p, efd0, s.xadifd, s.vt).map_err(|e| SlotInitError {
            model: "ESAC1A",
            message: e.to_string(),
        })?;
        x[..STATES].copy_from_slice(&st.to_array());
        // Vref holds the state with the stabiliser's output at rest (0).
        self.vref = vref;
        Ok(())
    }

    fn output(&self, x: &[f64], s: &MachineSignals) -> f64 {
        field_voltage(&self.p, &Esac1aState::from_slice(x), s.xadifd)
    }

    fn derivatives(&self, x: &[f64], s: &MachineSignals, dx: &mut [f64]) {
        let d = derivatives(&self.p, &Esac1aState::from_slice(x), &self.slot_inputs(s));
        dx[..STATES].copy_from_slice(&d.to_array());
    }

    fn enforce_limits(&self, x: &mut [f64]) {
        if self.p.ta > 0.0 {
            x[2] = x[2].clamp(self.p.vamin, self.p.vamax);
        }
        x[3] = x[3].max(0.0);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// ACTIVSg2000_dynamics.dyr, the ESAC1A of bus 4026 (TR = TB = TC = 0).
    const ACTIVSG2000_4026: [f64; 19] = [
        0.0, 0.0, 0.0, 325.988, 0.1, 15.2173, -15.2173, 0.9361, 0.0243, 1.0, 0.2, 1.0, 1.0, 4.181,
        0.0615, 5.5747, 0.5533, 9.0, -9.0,
    ];

    fn at(vt: f64, xadifd: f64) -> MachineSignals {
        MachineSignals {
            omega: 1.0,
            vt,
            xadifd,
            ..MachineSignals::default()
        }
    }

    #[test]
    fn a_dyr_record_reads_in_psse_order_and_rests_at_its_operating_point() {
        use super::super::exciter_slot::test_support::max_abs_derivative;
        use super::super::slot::SlotDevice;
        let mut d = Esac1a::from_dyr(&ACTIVSG2000_4026).unwrap();
        assert_eq!(
            (d.p.ka, d.p.ta, d.p.vamax, d.p.te),
            (325.988, 0.1, 15.2173, 0.9361)
        );
        assert_eq!(
            (d.p.kf, d.p.tf, d.p.kc, d.p.kd, d.p.ke),
            (0.0243, 1.0, 0.2, 1.0, 1.0)
        );
        assert_eq!(
            (d.p.e1, d.p.se1, d.p.e2, d.p.se2),
            (4.181, 0.0615, 5.5747, 0.5533)
        );
        assert_eq!((d.p.vrmax, d.p.vrmin), (9.0, -9.0));
        let s = at(1.02, 1.8);
        let mut x = [0.0; STATES];
        SlotDevice::initialise(&mut d, 2.1, &s, &mut x).unwrap();
        assert!(max_abs_derivative(&d, &x, &s) < 1e-12);
        assert!((SlotDevice::output(&d, &x, &s) - 2.1).abs() < 1e-12);
        // TR = 0: Vref = Vt0 + VA0/KA.
        assert!((d.vref() - (1.02 + x[2] / 325.988)).abs() < 1e-15);
    }

    #[test]
    fn in_the_slot_a_deep_voltage_dip_drives_va_to_its_limit_without_windup() {
        use super::super::exciter_slot::test_support::simulate;
        use super::super::slot::SlotDevice;
        let mut d = Esac1a::from_dyr(&ACTIVSG2000_4026).unwrap();
        let s = at(1.0, 1.8);
        let mut x = [0.0; STATES];
        SlotDevice::initialise(&mut d, 2.1, &s, &mut x).unwrap();
        simulate(&d, &mut x, &at(0.5, 1.8), 1e-4, 0.3);
        assert_eq!(x[2], 15.2173, "VA sits at VAMAX");
        // The regulator output VR is VA clamped to VRMAX: VE rises at (VRMAX − VFE)/TE.
        let mut dx = [0.0; STATES];
        SlotDevice::derivatives(&d, &x, &at(0.5, 1.8), &mut dx);
        let sat = d.p.saturation().unwrap();
        let vfe = exciter_field_current(&d.p, &sat, x[3], 1.8);
        assert!((dx[3] - (9.0 - vfe) / 0.9361).abs() < 1e-9, "{}", dx[3]);
        // Voltage back: VA leaves its limit at once (non-windup), at the free rate.
        SlotDevice::derivatives(&d, &x, &at(1.1, 1.8), &mut dx);
        assert!(dx[2] < -100.0, "{}", dx[2]);
    }

    #[test]
    fn a_bad_dyr_record_is_refused_naming_the_parameter() {
        let e = Esac1a::from_dyr(&ACTIVSG2000_4026[..18]).unwrap_err();
        assert!(e.message.contains("ESAC1A takes 19"), "{}", e.message);
        let mut p = ACTIVSG2000_4026;
        p[7] = 0.0; // TE
        let e = Esac1a::from_dyr(&p).unwrap_err();
        assert!(e.message.contains("`te`"), "{}", e.message);
        p = ACTIVSG2000_4026;
        p[4] = f64::NAN;
        let e = Esac1a::from_dyr(&p).unwrap_err();
        assert!(e.message.contains("TA"), "{}", e.message);
    }

    #[test]
    fn defaults_are_valid_and_saturation_fits_both_points() {
        let p = Esac1aParams::default();
        p.validate().unwrap();
        let s = p.saturation().unwrap();
        assert!((s.se(p.e1) - 0.10).abs() < 1e-12);
        assert!((s.se(p.e2) - 0.03).abs() < 1e-12);
    }

    #[test]
    fn ve_inversion_is_exact_on_every_arc() {
        for &(efd, ifd) in &[(2.0, 2.0), (0.3, 2.0), (0.1, 2.0), (0.02, 2.0), (1.0, 0.0)] {
            let ve = ve_for_efd(0.2, efd, ifd);
            assert!((efd_of(0.2, ve, ifd) - efd).abs() < 1e-14, "{efd} {ifd}");
        }
    }

    #[test]
    fn device_rests_at_its_operating_point() {
        let at = Esac1aOperatingPoint {
            efd0: 2.1,
            ifd0: 2.0,
            vt0: 1.03,
        };
        let init = Esac1a::initialise(Esac1aParams::default(), &at).expect("holds");
        let u = Esac1aTerminal {
            vt: at.vt0,
            ifd: at.ifd0,
            vs: 0.0,
        };
        let mut dx = [1.0; STATES];
        init.device.derivatives(&init.x0, &u, &mut dx);
        assert!(dx.iter().all(|d| d.abs() < 1e-9), "{dx:?}");
        assert!((init.device.output(&init.x0, at.ifd0) - at.efd0).abs() < 1e-12);
        let low = Esac1aOperatingPoint { efd0: -1.0, ..at };
        assert!(Esac1a::initialise(Esac1aParams::default(), &low).is_err());
    }

    /// FEX of IEEE Std 421.5 (rectifier-regulation annex) at one point of each arc, written
    /// from the standard's formulas, and continuity at the breakpoints √3/4 and 0.75.
    #[test]
    fn fex_follows_the_standard_on_each_arc() {
        let r3 = 3f64.sqrt();
        for (i, want) in [
            (-0.5, 1.0),
            (0.0, 1.0),
            (0.2, 1.0 - 0.2 / r3),
            (0.5, (0.75f64 - 0.25).sqrt()),
            (0.9, r3 * 0.1),
            (1.0, 0.0),
            (1.5, 0.0),
        ] {
            assert!(
                (fex(i) - want).abs() < 1e-15,
                "FEX({i}) = {}, not {want}",
                fex(i)
            );
        }
        for b in [r3 / 4.0, 0.75] {
            let (lo, hi) = (fex(b - 1e-12), fex(b + 1e-12));
            assert!((lo - hi).abs() < 1e-11, "jump at {b}: {lo} {hi}");
        }
        // Strictly decreasing on (0, 1).
        let v: Vec<f64> = (0..=100).map(|k| fex(k as f64 / 100.0)).collect();
        assert!(v.windows(2).all(|w| w[1] < w[0]));
        // EFD = VE·FEX(KC·IFD/VE); the rectifier blocks at VE ≤ 0.
        assert!((efd_of(0.2, 2.0, 2.5) - 2.0 * fex(0.25)).abs() < 1e-15);
        assert_eq!(efd_of(0.2, 0.0, 1.0), 0.0);
        assert_eq!(efd_of(0.2, -1.0, 1.0), 0.0);
    }

    /// B·(u − A)² through both points, whichever is given first; a zero at the lower voltage
    /// puts the threshold there; bad points are refused with the field named.
    #[test]
    #[allow(clippy::approx_constant)] // E = 3.14 pu is the standard's sample value, not π.
    fn saturation_fits_and_refuses() {
        for (e1, se1, e2, se2) in [
            (4.18, 0.10, 3.14, 0.03),
            (3.14, 0.03, 4.18, 0.10),
            (2.0, 0.2, 5.0, 0.9),
        ] {
            let s = saturation_from_points(e1, se1, e2, se2).unwrap();
            for (e, se) in [(e1, se1), (e2, se2)] {
                assert!(
                    (s.b * (e - s.a).powi(2) - se * e).abs() < 1e-12,
                    "{s:?} at {e}"
                );
                assert!((s.se(e) - se).abs() < 1e-12);
            }
            assert!(s.a < e1.min(e2));
            assert_eq!(s.se_times_u(s.a - 0.1), 0.0);
            assert!((s.se_times_u(s.a + 0.5) - s.b * 0.25).abs() < 1e-15);
        }
        // A zero at the lower voltage: A there, B from the other point (P = 0.3·5 at E = 5).
        let s = saturation_from_points(2.0, 0.0, 5.0, 0.3).unwrap();
        assert_eq!(s.a, 2.0);
        assert!((s.b - 1.5 / 9.0).abs() < 1e-15);
        assert_eq!(
            saturation_from_points(1.0, 0.0, 1.0, 0.0).unwrap(),
            Saturation::default()
        );
        assert_eq!(Saturation::default().se(1.0), 0.0);
        assert_eq!(Saturation { a: 1.0, b: 2.0 }.se(0.0), 0.0);
        let field = |r: Result<Saturation, Esac1aError>| match r {
            Err(Esac1aError::Parameter { field, .. }) => field,
            other => panic!("{other:?}"),
        };
        assert_eq!(field(saturation_from_points(4.0, -0.1, 3.0, 0.03)), "se1");
        assert_eq!(field(saturation_from_points(4.0, 0.1, 3.0, -0.03)), "se2");
        assert_eq!(field(saturation_from_points(4.0, 0.1, 4.0, 0.03)), "e2");
        // The product must grow with E: 0.02·4 < 0.03·3.
        assert_eq!(field(saturation_from_points(4.0, 0.02, 3.0, 0.03)), "se1");
        assert_eq!(field(saturation_from_points(3.0, 0.03, 4.0, 0.02)), "se2");
        assert_eq!(field(saturation_from_points(0.0, 0.1, 3.0, 0.2)), "e1");
        assert_eq!(field(saturation_from_points(3.0, 0.2, -1.0, 0.1)), "e2");
    }

    /// Every block active (TR, TB, TC, TA > 0), off the operating point and inside all limits:
    /// the derivatives of the block diagram in the module header, evaluated here by hand.
    #[test]
    fn derivatives_follow_the_block_diagram() {
        let p = Esac1aParams {
            tc: 0.5,
            tb: 2.0,
            ..Esac1aParams::default()
        };
        p.validate().unwrap();
        let x = Esac1aState {
            vm: 1.01,
            x_ll: 0.004,
            va: 2.5,
            ve: 3.0,
            xf: 2.9,
        };
        let u = Esac1aInputs {
            vt: 1.02,
            ifd: 2.2,
            vs: 0.01,
            vref: 1.015,
        };
        let sat = p.saturation().unwrap();
        let vfe = p.ke * 3.0 + sat.b * (3.0 - sat.a).powi(2) + p.kd * 2.2;
        let vf = p.kf / p.tf * (vfe - 2.9);
        let uj = 1.015 - 1.01 + 0.01 - vf;
        let y = 0.004 + 0.5 / 2.0 * (uj - 0.004);
        let want = [
            (1.02 - 1.01) / p.tr,
            (uj - 0.004) / 2.0,
            (p.ka * y - 2.5) / p.ta,
            (2.5 - vfe) / p.te,
            (vfe - 2.9) / p.tf,
        ];
        let got = derivatives(&p, &x, &u).to_array();
        for k in 0..STATES {
            assert!(
                (got[k] - want[k]).abs() < 1e-12 * want[k].abs().max(1.0),
                "{k}: {got:?} {want:?}"
            );
        }
        let s = signals(&p, &x, &u);
        assert!(
            (s.vfe - vfe).abs() < 1e-12 && (s.vf - vf).abs() < 1e-12 && (s.y - y).abs() < 1e-12
        );
        assert!((s.in_ - p.kc * 2.2 / 3.0).abs() < 1e-15);
        assert!((s.efd - 3.0 * fex(p.kc * 2.2 / 3.0)).abs() < 1e-15);
        // Inside every limit the continuous form is the same.
        let c = derivatives_continuous(&p, &x, &u);
        for k in 0..STATES {
            assert!(
                (c[k] - want[k]).abs() < 1e-12 * want[k].abs().max(1.0),
                "{k}: {c:?}"
            );
        }
        // Bypassed blocks: TR = 0 (VM = Vt), TB = 0 (y = u), TA = 0 (VA = clamp(KA·y)).
        let q = Esac1aParams {
            tr: 0.0,
            tb: 0.0,
            tc: 0.0,
            ta: 0.0,
            ..p.clone()
        };
        let d = derivatives(&q, &x, &u);
        assert_eq!((d.vm, d.x_ll, d.va), (0.0, 0.0, 0.0));
        let s = signals(&q, &x, &u);
        let uj = 1.015 - 1.02 + 0.01 - vf;
        assert!((s.vm - 1.02).abs() < 1e-15 && (s.y - uj).abs() < 1e-12);
        assert!((s.va - (p.ka * uj).clamp(p.vamin, p.vamax)).abs() < 1e-12);
        assert!((s.vr - s.va.clamp(p.vrmin, p.vrmax)).abs() < 1e-15);
    }

    #[test]
    fn the_limits_hold_and_the_continuous_form_approaches_them() {
        let p = Esac1aParams::default();
        let u = Esac1aInputs {
            vt: 0.5,
            ifd: 2.0,
            vs: 0.0,
            vref: 1.0,
        };
        // VA at VAMAX with a large error pushing up: held (non-windup).
        let x = Esac1aState {
            vm: 0.5,
            x_ll: 0.0,
            va: p.vamax,
            ve: 3.0,
            xf: 3.0,
        };
        assert_eq!(derivatives(&p, &x, &u).va, 0.0);
        // The continuous form: TA·dVA/dt = clamp(KA·y) − VA = 0 there too.
        assert_eq!(derivatives_continuous(&p, &x, &u)[2], 0.0);
        // At VAMIN pushing down: held; VR is VA within the VR limits.
        let down = Esac1aInputs { vt: 1.5, ..u };
        let x = Esac1aState {
            vm: 1.5,
            va: p.vamin,
            ..x
        };
        assert_eq!(derivatives(&p, &x, &down).va, 0.0);
        assert_eq!(signals(&p, &x, &down).vr, p.vrmin);
        // Just inside VAMAX pushing up: free, (KA·y − VA)/TA; continuous: (VAMAX − VA)/TA.
        let x = Esac1aState {
            vm: 0.5,
            va: p.vamax - 0.1,
            ..x
        };
        let y = signals(&p, &x, &u).y;
        assert!((derivatives(&p, &x, &u).va - (p.ka * y - x.va) / p.ta).abs() < 1e-9);
        assert!((derivatives_continuous(&p, &x, &u)[2] - 0.1 / p.ta).abs() < 1e-9);
        // VE at 0 pushed down: held at 0 (both forms); near 0, the floor −K·VE binds.
        let x = Esac1aState {
            vm: 1.5,
            va: p.vamin,
            ve: 0.0,
            xf: 0.0,
            x_ll: 0.0,
        };
        assert_eq!(derivatives(&p, &x, &down).ve, 0.0);
        assert_eq!(derivatives_continuous(&p, &x, &down)[3], 0.0);
        let x = Esac1aState { ve: 0.01, ..x };
        let free = derivatives(&p, &x, &down).ve;
        assert!(free < -VE_FLOOR_RATE * 0.01, "{free}");
        assert!((derivatives_continuous(&p, &x, &down)[3] + VE_FLOOR_RATE * 0.01).abs() < 1e-12);
    }

    #[test]
    fn bad_parameters_and_operating_points_are_named() {
        let field = |p: Esac1aParams| match p.validate() {
            Err(Esac1aError::Parameter { field, .. }) => field,
            other => panic!("{other:?}"),
        };
        let d = Esac1aParams::default;
        assert_eq!(
            field(Esac1aParams {
                ka: f64::NAN,
                ..d()
            }),
            "ka"
        );
        assert_eq!(field(Esac1aParams { kd: -0.1, ..d() }), "kd");
        assert_eq!(field(Esac1aParams { tr: -0.1, ..d() }), "tr");
        assert_eq!(field(Esac1aParams { te: 0.0, ..d() }), "te");
        assert_eq!(field(Esac1aParams { tf: 0.0, ..d() }), "tf");
        assert_eq!(
            field(Esac1aParams {
                tc: 1.0,
                tb: 0.0,
                ..d()
            }),
            "tc"
        );
        assert_eq!(field(Esac1aParams { vamin: 14.5, ..d() }), "vamin");
        assert_eq!(field(Esac1aParams { vrmin: 6.03, ..d() }), "vrmin");
        // SE·E must grow with E: 0.01·4.18 is below 0.03·3.14 (E1 is the higher voltage).
        assert_eq!(field(Esac1aParams { se1: 0.01, ..d() }), "se1");
        // Equal limits are refused; nearly equal ones pass.
        Esac1aParams {
            vamin: 14.4,
            vrmin: 6.0,
            ..d()
        }
        .validate()
        .unwrap();
        // The operating point: Vref = Vt0 + VA0/KA with VA0 = VFE0.
        let p = d();
        let (x, vref) = initialise(&p, 2.1, 2.0, 1.03).unwrap();
        let sat = p.saturation().unwrap();
        let vfe = p.ke * x.ve + sat.se_times_u(x.ve) + p.kd * 2.0;
        assert!((x.va - vfe).abs() < 1e-12 && (x.xf - vfe).abs() < 1e-12);
        assert!((vref - (1.03 + vfe / p.ka)).abs() < 1e-12 && (x.x_ll - vfe / p.ka).abs() < 1e-15);
        let op = |efd0, ifd0, vt0, p: &Esac1aParams| match initialise(p, efd0, ifd0, vt0) {
            Err(Esac1aError::OperatingPoint { field, .. }) => field,
            other => panic!("{other:?}"),
        };
        assert_eq!(op(0.0, 2.0, 1.0, &p), "efd0");
        assert_eq!(op(2.0, -1.0, 1.0, &p), "ifd0");
        assert_eq!(op(2.0, 2.0, 0.0, &p), "vt0");
        assert_eq!(op(2.0, 2.0, 1.0, &Esac1aParams { ka: 0.0, ..d() }), "ka");
        // VFE0 ≈ 2.9 pu needs VR0 above VRMAX = 2 and VA0 above VAMAX = 2.5.
        assert_eq!(
            op(2.1, 2.0, 1.03, &Esac1aParams { vrmax: 2.0, ..d() }),
            "vr0"
        );
        assert_eq!(
            op(2.1, 2.0, 1.03, &Esac1aParams { vamax: 2.5, ..d() }),
            "va0"
        );
        let init = Esac1a::initialise(
            p,
            &Esac1aOperatingPoint {
                efd0: 2.1,
                ifd0: 2.0,
                vt0: 1.03,
            },
        )
        .unwrap();
        assert_eq!(init.device.state_names().len(), init.device.state_count());
        assert_eq!(init.x0.len(), STATES);
    }
}
