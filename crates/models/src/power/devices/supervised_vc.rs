//! The supervised voltage controller of configuration `enhanced` (docs/design.md, "The enhanced
//! controller"): a linear output-feedback controller on the transducer deviation with a direct
//! term, anti-windup, a conditionally integrated voltage-error integral and fault supervision.
//! It is a **sampled** device: the controller FMU (`RobustExcitation.fmu`) and the plant (which
//! runs it at its internal step, [`crate::power::plant`]) call the same [`SupervisedVc::step`].
//!
//! ```text
//! Vc_cmd = Dc·dVtr + Cc·x                                       (command, pu; Cc·x clamped to
//!                                                                ±authority if one is given)
//! Vc     = clamp(Vc_cmd, VcMin, VcMax)                          (Normal)
//!        = VcMax                                                 (Forcing, Holding: the field ceiling)
//!        = clamp(w·VcMax + (1 − w)·Vc_cmd, VcMin, VcMax)         (Ramping, w from 1 to 0 over ramp_s)
//! dx/dt  = Ac·x + Bc·dVtr + Bw·(Vc − Vc_cmd)                     (Normal, Ramping; frozen otherwise)
//! ```
//!
//! - **Anti-windup**: `Bw` is the design model's input column, so the observer inside `Ac` is
//!   driven by the output actually applied (`Vc`), not by the command (Åström and Hägglund's
//!   observer form); with `Bw = 0` the controller is the paper's Fig. 1 form.
//! - **Integral**: the state `integrator` (if any) is ∫dVtr dt; it is held while the output is not
//!   the command (on a limit or overridden by the supervision): conditional integration.
//! - **Supervision** (all thresholds on dVtr in pu, times in s): a dip `dVtr < −dip_pu` forces the
//!   ceiling and freezes the states (Forcing); once `dVtr > −recover_pu` the ceiling is held for
//!   `hold_s` more (Holding), or until `dVtr > overvoltage_pu`; then the states are reset to the
//!   operating point (0) and the output ramps from the ceiling to the command over `ramp_s`
//!   (Ramping, bumpless: the output is continuous), then Normal. A new dip forces again from any mode.
//!
//! Each [`SupervisedVc::step`] of `h` with `dVtr` held: the supervision decides the mode from
//! `dVtr` at the step's start, the states advance by the exact zero-order-hold discretisation
//! (`Φ = e^{Ac·h}`, cached per step size), and the output after the step is returned (what a
//! co-simulation master gives the plant for that step: Gauss–Seidel, controller first).

use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

use crate::numeric::lti::{ByStep, Discrete, StateSpace};

/// Fault supervision settings (docs/design.md, "Supervision").
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Supervision {
    /// Supervision on.
    pub enabled: bool,
    /// A transducer voltage below Vtr0 − dip_pu starts Forcing (pu).
    pub dip_pu: f64,
    /// Forcing ends once the voltage is above Vtr0 − recover_pu (pu).
    pub recover_pu: f64,
    /// Time the ceiling is held after the voltage has recovered (s).
    pub hold_s: f64,
    /// Time of the ramp from the ceiling back to the controller's command (s).
    pub ramp_s: f64,
    /// A voltage above Vtr0 + overvoltage_pu ends Holding early (pu).
    pub overvoltage_pu: f64,
    /// At the hand-back, reset the states to the operating point (else they continue from
    /// their values frozen at the dip).
    pub reset: bool,
}

impl Default for Supervision {
    fn default() -> Self {
        Self {
            enabled: true,
            dip_pu: 0.2,
            recover_pu: 0.1,
            hold_s: 0.3,
            ramp_s: 0.5,
            overvoltage_pu: 0.1,
            reset: true,
        }
    }
}

impl Supervision {
    /// Supervision off (the controller is its linear part with limits and anti-windup).
    pub fn off() -> Self {
        Self {
            enabled: false,
            ..Self::default()
        }
    }
}

/// The controller's data (the `enhanced` section of a design file; docs/model.md §Product).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SupervisedVcParams {
    /// Ac (N×N, rows) (1/s).
    pub ac: Vec<Vec<f64>>,
    /// Bc (N) on dVtr (1/s per pu).
    pub bc: Vec<f64>,
    /// Cc (N) (pu of Vc per unit state).
    pub cc: Vec<f64>,
    /// Direct term Dc on dVtr (pu/pu).
    pub dc: f64,
    /// Anti-windup input Bw (N) on Vc − Vc_cmd (1/s per pu).
    pub bw: Vec<f64>,
    /// Index of the state that is ∫dVtr dt (held while the output is not the command), if any.
    #[serde(default)]
    pub integrator: Option<usize>,
    /// Authority of the state feedback: `Cc·x` clamped to ±this (pu) before `Dc·dVtr` is added
    /// (a robust signal on a regulator, limited like a PSS's output); none if absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub authority: Option<f64>,
    /// Lower output limit (pu).
    pub vc_min: f64,
    /// Upper output limit (pu): the ceiling the supervision forces.
    pub vc_max: f64,
    /// Fault supervision.
    #[serde(default)]
    pub supervision: Supervision,
}

/// What is wrong with a controller's data.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SupervisedVcError {
    /// Sizes disagree.
    #[error("supervised controller: {0}")]
    Shape(String),
    /// A value out of range.
    #[error("supervised controller: {0}")]
    Value(String),
}

/// The supervision's mode.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Mode {
    /// The linear controller with limits.
    Normal,
    /// A voltage dip: field ceiling, states frozen.
    Forcing,
    /// The voltage has recovered: ceiling held, states frozen.
    Holding,
    /// Handing back: from the ceiling to the command.
    Ramping,
}

impl Mode {
    fn code(self) -> f64 {
        match self {
            Self::Normal => 0.0,
            Self::Forcing => 1.0,
            Self::Holding => 2.0,
            Self::Ramping => 3.0,
        }
    }

    fn from_code(c: f64) -> Option<Self> {
        match c {
            0.0 => Some(Self::Normal),
            1.0 => Some(Self::Forcing),
            2.0 => Some(Self::Holding),
            3.0 => Some(Self::Ramping),
            _ => None,
        }
    }
}

/// Slack of the timers' comparisons (s): sums of steps land a few ulps off their targets.
const TIME_TOL: f64 = 1e-9;

/// How many step sizes to keep discretisations for.
const DISC_CACHE: usize = 8;

/// The running controller.
#[derive(Debug, Clone)]
pub struct SupervisedVc {
    p: SupervisedVcParams,
    sys: StateSpace,
    bw: DVector<f64>,
    aw: bool,
    x: DVector<f64>,
    scratch: DVector<f64>,
    mode: Mode,
    /// Time in the present Holding or Ramping mode (s).
    timer: f64,
    /// The output after the last step (pu).
    out: f64,
    /// Discretisations by exact step size, each (Φ with Γ of Bc, Γ of Bw).
    disc: ByStep<(Discrete, DVector<f64>)>,
}

impl SupervisedVcParams {
    /// Check sizes and values.
    pub fn validate(&self) -> Result<(), SupervisedVcError> {
        let n = self.bc.len();
        if n == 0 {
            return Err(SupervisedVcError::Shape("order must be at least 1".into()));
        }
        if self.ac.len() != n || self.ac.iter().any(|r| r.len() != n) {
            return Err(SupervisedVcError::Shape(format!(
                "Ac must be {n}×{n} (Bc has {n} entries)"
            )));
        }
        if self.cc.len() != n || self.bw.len() != n {
            return Err(SupervisedVcError::Shape(format!(
                "Cc has {}, Bw {} entries; Bc has {n}",
                self.cc.len(),
                self.bw.len()
            )));
        }
        let finite = self.ac.iter().flatten().all(|v| v.is_finite())
            && self
                .bc
                .iter()
                .chain(&self.cc)
                .chain(&self.bw)
                .all(|v| v.is_finite())
            && self.dc.is_finite();
        if !finite {
            return Err(SupervisedVcError::Value("a non-finite matrix entry".into()));
        }
        if let Some(a) = self.authority {
            if !(a.is_finite() && a > 0.0) {
                return Err(SupervisedVcError::Value(format!(
                    "authority {a} must be a positive number of pu"
                )));
            }
        }
        if let Some(i) = self.integrator {
            if i >= n {
                return Err(SupervisedVcError::Shape(format!(
                    "integrator state {i} beyond the order {n}"
                )));
            }
        }
        if !(self.vc_min.is_finite() && self.vc_max.is_finite() && self.vc_min < self.vc_max) {
            return Err(SupervisedVcError::Value(format!(
                "limits [{}, {}] must be finite with min < max",
                self.vc_min, self.vc_max
            )));
        }
        let s = &self.supervision;
        let ok = s.dip_pu.is_finite()
            && s.recover_pu.is_finite()
            && s.dip_pu > 0.0
            && s.recover_pu >= 0.0
            && s.recover_pu <= s.dip_pu
            && s.hold_s.is_finite()
            && s.hold_s >= 0.0
            && s.ramp_s.is_finite()
            && s.ramp_s >= 0.0
            && s.overvoltage_pu.is_finite()
            && s.overvoltage_pu > 0.0;
        if !ok {
            return Err(SupervisedVcError::Value(format!(
                "supervision needs 0 ≤ recover_pu ≤ dip_pu, 0 < dip_pu, 0 < overvoltage_pu, hold_s ≥ 0, \
                 ramp_s ≥ 0 (got {s:?})"
            )));
        }
        Ok(())
    }

    /// The order N.
    pub fn order(&self) -> usize {
        self.bc.len()
    }

    /// The unlimited linear part (`dx/dt = Ac·x + Bc·dVtr`, `Vc = Cc·x + Dc·dVtr`): what modal
    /// analysis and the PSS tuning see at the operating point.
    pub fn linear(&self) -> StateSpace {
        let n = self.order();
        StateSpace {
            a: DMatrix::from_fn(n, n, |i, j| self.ac[i][j]),
            b: DVector::from_vec(self.bc.clone()),
            c: DVector::from_vec(self.cc.clone()),
            d: self.dc,
        }
    }
}

impl SupervisedVcParams {
    /// The largest real part of the eigenvalues of `Ac` without the integral's own pole at 0
    /// (its row of `Ac` is zero: the integral's dynamics are dVtr alone, so the other
    /// eigenvalues are those of the block without it) (1/s).
    pub fn abscissa_without_integral(&self) -> f64 {
        let n = self.order();
        let keep: Vec<usize> = (0..n)
            .filter(|&i| Some(i) != self.integrator || self.ac[i].iter().any(|v| *v != 0.0))
            .collect();
        let m = keep.len();
        if m == 0 {
            return f64::NEG_INFINITY;
        }
        DMatrix::from_fn(m, m, |r, c| self.ac[keep[r]][keep[c]])
            .complex_eigenvalues()
            .iter()
            .map(|l| l.re)
            .fold(f64::NEG_INFINITY, f64::max)
    }

    /// The largest real part of the eigenvalues of the dynamics the states follow while the
    /// output is on a limit: `Ac − Bw·Cc` with the integral state held (1/s). Below 0 the
    /// controller cannot wind up, whatever `Ac` (unstable on its own, as an LQG controller may be).
    pub fn saturated_abscissa(&self) -> f64 {
        let n = self.order();
        let keep: Vec<usize> = (0..n).filter(|&i| Some(i) != self.integrator).collect();
        let m = keep.len();
        if m == 0 {
            return f64::NEG_INFINITY;
        }
        let f = DMatrix::from_fn(m, m, |r, c| {
            let (i, j) = (keep[r], keep[c]);
            self.ac[i][j] - self.bw[i] * self.cc[j]
        });
        f.complex_eigenvalues()
            .iter()
            .map(|l| l.re)
            .fold(f64::NEG_INFINITY, f64::max)
    }
}

impl SupervisedVc {
    /// The controller at its operating point (every state 0, mode Normal).
    pub fn new(p: SupervisedVcParams) -> Result<Self, SupervisedVcError> {
        p.validate()?;
        let n = p.order();
        let sys = p.linear();
        let bw = DVector::from_vec(p.bw.clone());
        let aw = bw.iter().any(|v| *v != 0.0);
        Ok(Self {
            sys,
            bw,
            aw,
            x: DVector::zeros(n),
            scratch: DVector::zeros(n),
            mode: Mode::Normal,
            timer: 0.0,
            out: 0.0,
            disc: ByStep::new(DISC_CACHE),
            p,
        })
    }

    /// The data.
    pub fn params(&self) -> &SupervisedVcParams {
        &self.p
    }

    /// The supervision's mode.
    pub fn mode(&self) -> Mode {
        self.mode
    }

    /// The states.
    pub fn states(&self) -> &[f64] {
        self.x.as_slice()
    }

    /// The output after the last step (pu).
    pub fn last_output(&self) -> f64 {
        self.out
    }

    /// The unlimited command `Dc·dVtr + Cc·x` (pu): what the linear part asks for.
    fn command(&self, dvtr: f64) -> f64 {
        self.sys.c.dot(&self.x) + self.p.dc * dvtr
    }

    /// The command with the state feedback's authority applied (pu).
    fn limited_command(&self, dvtr: f64) -> f64 {
        let v = self.sys.c.dot(&self.x);
        let v = match self.p.authority {
            Some(a) => v.clamp(-a, a),
            None => v,
        };
        v + self.p.dc * dvtr
    }

    /// The output for the present states and mode with `dvtr` at the input (pu).
    pub fn output(&self, dvtr: f64) -> f64 {
        let (lo, hi) = (self.p.vc_min, self.p.vc_max);
        match self.mode {
            Mode::Normal => self.limited_command(dvtr).clamp(lo, hi),
            Mode::Forcing | Mode::Holding => hi,
            Mode::Ramping => {
                let w = self.ramp_weight();
                (w * hi + (1.0 - w) * self.limited_command(dvtr)).clamp(lo, hi)
            }
        }
    }

    fn ramp_weight(&self) -> f64 {
        if self.p.supervision.ramp_s > 0.0 {
            (1.0 - self.timer / self.p.supervision.ramp_s).clamp(0.0, 1.0)
        } else {
            0.0
        }
    }

    /// The supervision's transitions for the input at a step's start.
    fn supervise(&mut self, dvtr: f64) {
        let s = &self.p.supervision;
        if !s.enabled {
            return;
        }
        if dvtr < -s.dip_pu {
            self.mode = Mode::Forcing;
            self.timer = 0.0;
            return;
        }
        match self.mode {
            Mode::Normal => {}
            Mode::Forcing => {
                if dvtr > -s.recover_pu {
                    self.mode = Mode::Holding;
                    self.timer = 0.0;
                }
            }
            Mode::Holding => {
                if self.timer + TIME_TOL >= s.hold_s || dvtr > s.overvoltage_pu {
                    // Hand back from the operating point: the states' values from before the dip
                    // (frozen during it) no longer describe the plant.
                    if s.reset {
                        self.x.fill(0.0);
                    }
                    self.mode = Mode::Ramping;
                    self.timer = 0.0;
                }
            }
            Mode::Ramping => {
                if self.timer + TIME_TOL >= s.ramp_s {
                    self.mode = Mode::Normal;
                    self.timer = 0.0;
                }
            }
        }
        // A zero ramp hands back at once.
        if self.mode == Mode::Ramping && s.ramp_s == 0.0 {
            self.mode = Mode::Normal;
        }
    }

    /// Advance by `h` (s) with `dvtr` (pu) held; returns the output after the step (pu). A
    /// non-positive or non-finite `h` or a non-finite `dvtr` changes nothing and returns the last
    /// output (the callers refuse them first).
    pub fn step(&mut self, h: f64, dvtr: f64) -> f64 {
        if !(h.is_finite() && h > 0.0 && dvtr.is_finite()) {
            return self.out;
        }
        self.supervise(dvtr);
        if matches!(self.mode, Mode::Normal | Mode::Ramping) {
            let cmd = self.command(dvtr);
            let applied = self.output(dvtr);
            let deficit = applied - cmd;
            let held = self.p.integrator.map(|i| (i, self.x[i]));
            let (sys, bw, aw) = (&self.sys, &self.bw, self.aw);
            let (d, gw) = self.disc.get_or_make(h, || discretise(sys, bw, aw, h));
            d.advance(&mut self.x, dvtr, &mut self.scratch);
            if self.aw && deficit != 0.0 {
                self.x.axpy(deficit, gw, 1.0);
            }
            // Conditional integration: the integral moves only while the command is applied.
            if let Some((i, v)) = held {
                if deficit != 0.0 {
                    self.x[i] = v;
                }
            }
        }
        if matches!(self.mode, Mode::Holding | Mode::Ramping) {
            self.timer += h;
        }
        self.out = self.output(dvtr);
        self.out
    }

    /// New output limits (tunable in the FMU), the states kept.
    pub fn set_limits(&mut self, vc_min: f64, vc_max: f64) -> Result<(), SupervisedVcError> {
        let mut p = self.p.clone();
        p.vc_min = vc_min;
        p.vc_max = vc_max;
        p.validate()?;
        self.p = p;
        Ok(())
    }

    /// Whether a state has overflowed (an unstable controller run open loop).
    pub fn overflowed(&self) -> bool {
        !self.x.iter().all(|v| v.is_finite())
    }

    /// Back to the operating point.
    pub fn reset(&mut self) {
        self.x.fill(0.0);
        self.mode = Mode::Normal;
        self.timer = 0.0;
        self.out = 0.0;
    }

    /// Number of values [`Self::save`] writes.
    pub fn saved_len(&self) -> usize {
        self.x.len() + 3
    }

    /// `[states…, mode, timer, output]`, for FMU states and the plant's full state.
    pub fn save(&self, out: &mut Vec<f64>) {
        out.extend(self.x.iter());
        out.extend([self.mode.code(), self.timer, self.out]);
    }

    /// Restore a [`Self::save`]; the discretisations are recomputed on demand.
    pub fn restore(&mut self, s: &[f64]) -> Result<(), SupervisedVcError> {
        let n = self.x.len();
        if s.len() != n + 3 {
            return Err(SupervisedVcError::Shape(format!(
                "saved controller state has {} values, expected {}",
                s.len(),
                n + 3
            )));
        }
        let mode = Mode::from_code(s[n]).ok_or_else(|| {
            SupervisedVcError::Value(format!("saved supervision mode {} is not 0–3", s[n]))
        })?;
        if !s.iter().all(|v| v.is_finite()) || s[n + 1] < 0.0 {
            return Err(SupervisedVcError::Value(
                "saved controller state has a non-finite value or a negative timer".into(),
            ));
        }
        self.x.copy_from_slice(&s[..n]);
        self.mode = mode;
        self.timer = s[n + 1];
        self.out = s[n + 2];
        Ok(())
    }
}

/// The zero-order-hold discretisation of `sys` over `h` and the response Γ of `bw` (zero without
/// anti-windup).
fn discretise(sys: &StateSpace, bw: &DVector<f64>, aw: bool, h: f64) -> (Discrete, DVector<f64>) {
    let gw = if aw {
        StateSpace {
            b: bw.clone(),
            ..sys.clone()
        }
        .zoh(h)
        .gamma
    } else {
        DVector::zeros(bw.len())
    };
    (sys.zoh(h), gw)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A first-order integrating controller: x' = dVtr, Vc = −k·x − kp·dVtr (a PI regulator),
    /// anti-windup on the integral through Bw = 0 (conditional integration only).
    fn pi(k: f64, kp: f64, supervision: Supervision) -> SupervisedVcParams {
        SupervisedVcParams {
            ac: vec![vec![0.0]],
            bc: vec![1.0],
            cc: vec![-k],
            dc: -kp,
            bw: vec![0.0],
            integrator: Some(0),
            authority: None,
            vc_min: -0.17,
            vc_max: 0.11,
            supervision,
        }
    }

    #[test]
    fn integrates_exactly_and_clamps() {
        let mut c = SupervisedVc::new(pi(2.0, 1.0, Supervision::off())).unwrap();
        // dVtr = −0.01 held for 0.1 s: x = −0.001, Vc = 2·0.001 + 0.01 = 0.012.
        let v = c.step(0.1, -0.01);
        assert!((c.states()[0] + 0.001).abs() < 1e-15);
        assert!((v - 0.012).abs() < 1e-15, "{v}");
        // A large error saturates; the integral is held while it is.
        let v = c.step(0.1, -0.5);
        assert_eq!(v, 0.11);
        let x = c.states()[0];
        let v2 = c.step(0.1, -0.5);
        assert_eq!(v2, 0.11);
        assert_eq!(
            c.states()[0],
            x,
            "conditional integration holds the integral"
        );
    }

    #[test]
    fn supervision_forces_holds_and_ramps_back_without_a_bump() {
        let s = Supervision {
            enabled: true,
            dip_pu: 0.2,
            recover_pu: 0.1,
            hold_s: 0.02,
            ramp_s: 0.04,
            overvoltage_pu: 0.1,
            reset: true,
        };
        let mut c = SupervisedVc::new(pi(2.0, 1.0, s)).unwrap();
        let h = 0.005;
        c.step(h, -0.01);
        let x_before = c.states()[0];
        // The dip: ceiling, frozen.
        assert_eq!(c.step(h, -0.5), 0.11);
        assert_eq!(c.mode(), Mode::Forcing);
        assert_eq!(c.states()[0], x_before);
        // Partly recovered (−0.15 is above −0.2 but below −0.1): still forcing.
        assert_eq!(c.step(h, -0.15), 0.11);
        assert_eq!(c.mode(), Mode::Forcing);
        // Recovered: held for hold_s (4 steps of 5 ms), then reset and ramped.
        let mut modes = Vec::new();
        let mut outs = Vec::new();
        for _ in 0..20 {
            outs.push(c.step(h, -0.02));
            modes.push(c.mode());
        }
        assert_eq!(&modes[..4], &[Mode::Holding; 4]);
        assert_eq!(&modes[4..12], &[Mode::Ramping; 8]);
        assert_eq!(modes[12], Mode::Normal);
        assert_eq!(*modes.last().unwrap(), Mode::Normal);
        // Bumpless: no output step larger than the ramp's slope allows (0.11 − 0.02 over 40 ms
        // in 5-ms steps: 0.0113 per step) plus the integral's own motion.
        for w in outs.windows(2) {
            assert!((w[1] - w[0]).abs() < 0.02, "bump {outs:?}");
        }
        // Back in Normal the output is the command from the reset state.
        let cmd = -2.0 * c.states()[0] + 0.02;
        assert!((outs[19] - cmd).abs() < 1e-12);
    }

    #[test]
    fn overvoltage_ends_the_hold_early_and_a_new_dip_forces_again() {
        let mut c = SupervisedVc::new(pi(2.0, 1.0, Supervision::default())).unwrap();
        c.step(0.005, -0.3);
        c.step(0.005, 0.0);
        assert_eq!(c.mode(), Mode::Holding);
        c.step(0.005, 0.15);
        assert_eq!(c.mode(), Mode::Ramping);
        c.step(0.005, -0.25);
        assert_eq!(c.mode(), Mode::Forcing);
    }

    #[test]
    fn anti_windup_drives_the_observer_with_the_applied_output() {
        // x' = −x + Bw·(Vc − Vc_cmd) with Vc_cmd = 10·x + 0: from x = 0.05 (command 0.5, clamped
        // to 0.11) the state moves as if driven by the clamped output.
        let p = SupervisedVcParams {
            ac: vec![vec![-1.0]],
            bc: vec![0.0],
            cc: vec![10.0],
            dc: 0.0,
            bw: vec![1.0],
            integrator: None,
            authority: None,
            vc_min: -0.17,
            vc_max: 0.11,
            supervision: Supervision::off(),
        };
        let mut c = SupervisedVc::new(p.clone()).unwrap();
        c.restore(&[0.05, 0.0, 0.0, 0.0]).unwrap();
        let h = 0.01;
        c.step(h, 0.0);
        // Exact: x(h) = e^{−h}·x0 + (1 − e^{−h})·(0.11 − 0.5).
        let e = crate::numeric::math::exp(-h);
        let want = e * 0.05 + (1.0 - e) * (0.11 - 0.5);
        assert!((c.states()[0] - want).abs() < 1e-15, "{}", c.states()[0]);
        // Without Bw the state ignores the clamp.
        let mut plain = SupervisedVc::new(SupervisedVcParams { bw: vec![0.0], ..p }).unwrap();
        plain.restore(&[0.05, 0.0, 0.0, 0.0]).unwrap();
        plain.step(h, 0.0);
        assert!((plain.states()[0] - e * 0.05).abs() < 1e-15);
    }

    #[test]
    fn saves_and_restores_bit_for_bit_and_refuses_bad_data() {
        let mut a = SupervisedVc::new(pi(2.0, 1.0, Supervision::default())).unwrap();
        for k in 0..30 {
            a.step(0.005, if (5..10).contains(&k) { -0.4 } else { -0.01 });
        }
        let mut s = Vec::new();
        a.save(&mut s);
        assert_eq!(s.len(), a.saved_len());
        let mut b = SupervisedVc::new(pi(2.0, 1.0, Supervision::default())).unwrap();
        b.restore(&s).unwrap();
        for _ in 0..50 {
            assert_eq!(
                a.step(0.005, -0.02).to_bits(),
                b.step(0.005, -0.02).to_bits()
            );
        }
        assert!(b.restore(&s[1..]).is_err());
        let mut bad = s.clone();
        bad[1] = 7.0;
        assert!(b.restore(&bad).is_err());
        let mut p = pi(2.0, 1.0, Supervision::default());
        p.vc_min = 0.2;
        assert!(SupervisedVc::new(p).is_err());
        let mut p = pi(2.0, 1.0, Supervision::default());
        p.integrator = Some(3);
        assert!(SupervisedVc::new(p).is_err());
        let mut p = pi(2.0, 1.0, Supervision::default());
        p.supervision.recover_pu = 0.3;
        assert!(SupervisedVc::new(p).is_err());
    }
}
