//! `RobustExcitation.fmu`: the designed controller of the paper, as a co-simulation FMU.
//!
//! - voltage controller (paper eqs 28–29 with y = ΔVtr): `dx/dt = Ac·x + Bc·dVtr`,
//!   `Vc = clamp(Cc·x, VcMin, VcMax)`;
//! - PSS (paper Fig. 4): `Vs = clamp(Kstab·sTw/(1+sTw)·(1+sT1)/(1+sT2)·(1+sT3)/(1+sT4)·dOmega,
//!   VsMin, VsMax)`.
//!
//! Both parts are linear, so each communication step is integrated exactly for inputs held over
//! the step (zero-order hold, matrix exponential): the answer does not depend on the master's step
//! beyond the hold itself. Limits act on the outputs only (no state windup). States start at 0:
//! the controller is meant to start at its design operating point, where every coupling signal
//! is 0. `enableVc` / `enablePss` switch either output to 0 (tunable: the states keep running).
//!
//! A design file with an `enhanced` section (docs/design.md, "The enhanced controller") makes the
//! voltage part the supervised controller of [`crate::power::devices::supervised_vc`] instead —
//! the same code the plant runs for configuration `enhanced`: `Vc = clamp(Dc·dVtr +
//! clamp(Cc·x, ±VcAuthority), VcMin, VcMax)`, anti-windup through `Bw`, the integral state
//! `integratorState` held on a limit, and the fault supervision (`supervision`, `dipThreshold`,
//! `recoverThreshold`, `holdTime`, `rampTime`, `overvoltage`, `resetOnHandback`). Its output `Vc`
//! then depends on `dVtr` at the same instant (Dc); the four connections of the pair are the same,
//! and its states, supervision mode and timer are in the FMU state.

use std::sync::Arc;

use nalgebra::DVector;

use crate::control::design_file::DesignFile;
use crate::control::lti::{ByStep, Discrete, StateSpace};
use crate::control::pss::{self, LeadLagPss};
use crate::power::devices::supervised_vc::{SupervisedVc, SupervisedVcParams, Supervision};
use gridfmu_fmi::model::{Messages, Model, ModelBundle, ModelError, StepOutcome};
use gridfmu_fmi::variables::{ModelInfo, TableBuilder, UnitDef, Values, VariableTable};

/// The modelIdentifier.
pub const MODEL_IDENTIFIER: &str = "RobustExcitation";

/// Value references of the variables the model reads and writes.
#[derive(Debug, Clone)]
struct Layout {
    n: usize,
    dvtr: usize,
    domega: usize,
    vc: usize,
    vs: usize,
    ac: usize, // first of n·n, row-major
    bc: usize, // first of n
    cc: usize, // first of n
    vc_min: usize,
    vc_max: usize,
    pss: [usize; 8], // Kstab, Tw, T1, T2, T3, T4, VsMin, VsMax
    enable_vc: usize,
    enable_pss: usize,
    /// The enhanced controller's extra parameters (a design with an `enhanced` section).
    enhanced: Option<EnhancedLayout>,
}

/// Value references of the enhanced controller's parameters.
#[derive(Debug, Clone)]
struct EnhancedLayout {
    dc: usize,
    bw: usize, // first of n
    authority: usize,
    integrator: usize,      // Integer
    supervision: usize,     // Boolean
    thresholds: [usize; 5], // dip, recover, hold, ramp, overvoltage
    reset: usize,           // Boolean
}

/// The variable table of a design (names follow its generators), and its layout.
fn table(design: &DesignFile) -> Result<(VariableTable, Layout), String> {
    let paper = design.controller().map_err(|e| e.to_string())?;
    let enhanced = design.enhanced.as_ref();
    // The voltage part the FMU runs: the enhanced controller if the design has one.
    let (a_m, b_v, c_v, limits, ps) = match enhanced {
        Some(e) => {
            let lin = e.controller.linear();
            (
                lin.a,
                lin.b,
                lin.c,
                [e.controller.vc_min, e.controller.vc_max],
                e.pss.clone(),
            )
        }
        None => (
            paper.vc.a.clone(),
            paper.vc.b.clone(),
            paper.vc.c.clone(),
            paper.vc_limits,
            paper.pss.clone(),
        ),
    };
    let n = a_m.nrows();
    let g = &design.vc_generator;
    let p = &design.pss_generator;
    let mut b = TableBuilder::new();
    let u = |b: &mut TableBuilder, name: String| b.real_input(&name, 0.0).unit("pu").vr() as usize;
    let dvtr_name = format!("{g}.dVtr");
    let dvtr = u(&mut b, dvtr_name.clone());
    let domega = u(&mut b, format!("{p}.dOmega"));
    let vc = {
        let v = b.real_output(&format!("{g}.Vc")).unit("pu");
        let v = if enhanced.is_some() {
            v.depends_on(&[dvtr_name.as_str()]).describe(
                "excitation signal of the enhanced controller (regulator term Dc·dVtr plus the robust signal), limited",
            )
        } else {
            v.describe(
                "supplementary excitation signal of the voltage controller (eq. 29), limited",
            )
        };
        v.vr() as usize
    };
    let dom = format!("{p}.dOmega");
    let vs = b
        .real_output(&format!("{p}.Vs"))
        .unit("pu")
        .depends_on(&[dom.as_str()])
        .describe("PSS output, limited")
        .vr() as usize;
    b.integer_constant("order", n as i32)
        .describe("controller order n (structural: export another design to change it)");
    let mut ac = usize::MAX;
    for i in 0..n {
        for j in 0..n {
            let vr = b
                .real_parameter(&format!("Ac[{},{}]", i + 1, j + 1), a_m[(i, j)], false)
                .unit("1/s")
                .vr() as usize;
            if i == 0 && j == 0 {
                ac = vr;
            }
        }
    }
    b.array("Ac", &[n, n]);
    let first = |b: &mut TableBuilder, name: &str, v: &DVector<f64>, d: &str| {
        let mut f = usize::MAX;
        for (i, &x) in v.iter().enumerate() {
            let vr = b
                .real_parameter(&format!("{name}[{}]", i + 1), x, false)
                .describe(d)
                .vr() as usize;
            if i == 0 {
                f = vr;
            }
        }
        f
    };
    let bc = first(
        &mut b,
        "Bc",
        &b_v,
        "observer gain acting on dVtr (Bc = L, eq. 28)",
    );
    b.array("Bc", &[n]);
    let cc = first(
        &mut b,
        "Cc",
        &c_v,
        "state feedback giving Vc (Cc = K, eq. 29)",
    );
    b.array("Cc", &[n]);
    let enhanced_layout = match enhanced {
        None => None,
        Some(e) => {
            let c = &e.controller;
            let dc = b
                .real_parameter("Dc", c.dc, false)
                .describe("direct term on dVtr: the regulator (Dc = −kp)")
                .vr() as usize;
            let bw = first(
                &mut b,
                "Bw",
                &DVector::from_vec(c.bw.clone()),
                "anti-windup input on Vc − Vc_cmd (the design model's input column)",
            );
            b.array("Bw", &[n]);
            let authority = b
                .real_parameter("VcAuthority", c.authority.unwrap_or(0.0), false)
                .unit("pu")
                .describe("limit of the robust signal Cc·x (0: none)")
                .vr() as usize;
            let integrator = b
                .integer_constant("integratorState", c.integrator.map_or(0, |i| i as i32 + 1))
                .describe("which state is ∫dVtr dt, held on a limit (1-based; 0: none)")
                .vr() as usize;
            let sv = &c.supervision;
            let supervision = b
                .boolean_parameter("supervision", sv.enabled, false)
                .describe("fault supervision on: a deep dip forces the field ceiling")
                .vr() as usize;
            let entries: [(&str, f64, &str, &str); 5] = [
                (
                    "dipThreshold",
                    sv.dip_pu,
                    "pu",
                    "dVtr below −this starts forcing",
                ),
                (
                    "recoverThreshold",
                    sv.recover_pu,
                    "pu",
                    "dVtr above −this ends forcing",
                ),
                (
                    "holdTime",
                    sv.hold_s,
                    "s",
                    "ceiling held after the recovery",
                ),
                (
                    "rampTime",
                    sv.ramp_s,
                    "s",
                    "ramp from the ceiling back to the command",
                ),
                (
                    "overvoltage",
                    sv.overvoltage_pu,
                    "pu",
                    "dVtr above this ends the hold",
                ),
            ];
            let mut thresholds = [0usize; 5];
            for (k, (name, v, unit, d)) in entries.into_iter().enumerate() {
                thresholds[k] =
                    b.real_parameter(name, v, false).unit(unit).describe(d).vr() as usize;
            }
            let reset = b
                .boolean_parameter("resetOnHandback", sv.reset, false)
                .describe("states reset to the operating point at the hand-back")
                .vr() as usize;
            Some(EnhancedLayout {
                dc,
                bw,
                authority,
                integrator,
                supervision,
                thresholds,
                reset,
            })
        }
    };
    let vc_min = b
        .real_parameter("VcMin", limits[0], true)
        .unit("pu")
        .describe("lower limit of Vc")
        .vr() as usize;
    let vc_max = b
        .real_parameter("VcMax", limits[1], true)
        .unit("pu")
        .describe("upper limit of Vc")
        .vr() as usize;
    let ps = &ps;
    let entries: [(&str, f64, Option<&str>, bool, &str); 8] = [
        ("Kstab", ps.Kstab, Some("pu"), false, "PSS gain"),
        ("Tw", ps.Tw, Some("s"), false, "washout time constant"),
        ("T1", ps.T1, Some("s"), false, "first lead time constant"),
        ("T2", ps.T2, Some("s"), false, "first lag time constant"),
        ("T3", ps.T3, Some("s"), false, "second lead time constant"),
        ("T4", ps.T4, Some("s"), false, "second lag time constant"),
        ("VsMin", ps.VsMin, Some("pu"), true, "lower limit of Vs"),
        ("VsMax", ps.VsMax, Some("pu"), true, "upper limit of Vs"),
    ];
    let mut pss = [0usize; 8];
    for (k, (name, v, unit, tunable, d)) in entries.into_iter().enumerate() {
        let mut vb = b.real_parameter(name, v, tunable).describe(d);
        if let Some(u) = unit {
            vb = vb.unit(u);
        }
        pss[k] = vb.vr() as usize;
    }
    let enable_vc = b
        .boolean_parameter("enableVc", true, true)
        .describe("voltage controller on (else Vc = 0)")
        .vr() as usize;
    let enable_pss = b
        .boolean_parameter("enablePss", true, true)
        .describe("PSS on (else Vs = 0)")
        .vr() as usize;
    let t = b.build(&units()).map_err(|e| e.to_string())?;
    Ok((
        t,
        Layout {
            n,
            dvtr,
            domega,
            vc,
            vs,
            ac,
            bc,
            cc,
            vc_min,
            vc_max,
            pss,
            enable_vc,
            enable_pss,
            enhanced: enhanced_layout,
        },
    ))
}

fn units() -> Vec<UnitDef> {
    vec![
        UnitDef::dimensionless("pu"),
        UnitDef {
            name: "s".into(),
            base: vec![("s", 1)],
            factor: 1.0,
            display: vec![],
        },
        UnitDef {
            name: "1/s".into(),
            base: vec![("s", -1)],
            factor: 1.0,
            display: vec![],
        },
    ]
}

/// The facts of the FMU.
pub fn info() -> ModelInfo {
    ModelInfo {
        model_name: MODEL_IDENTIFIER.into(),
        model_identifier: MODEL_IDENTIFIER.into(),
        description: "Robust excitation control (Hossain et al. 2013): minimax LQG voltage \
                      controller and PSS; inputs and outputs are deviations from the operating point"
            .into(),
        default_experiment: Some((0.0, 10.0, 1e-3)),
        units: units(),
        can_get_set_state: true,
    }
}

/// The FMU's model for a design.
pub fn bundle(design: &DesignFile) -> Result<ModelBundle, String> {
    let (table, layout) = table(design)?;
    Ok(ModelBundle {
        info: Arc::new(info()),
        table: Arc::new(table),
        model: Box::new(RobustExcitation::new(layout)),
    })
}

/// The running controller.
struct RobustExcitation {
    l: Layout,
    vc_sys: Option<StateSpace>,
    /// The enhanced controller (designs with an `enhanced` section), instead of `vc_sys`.
    svc: Option<SupervisedVc>,
    pss_sys: Option<StateSpace>,
    x: DVector<f64>,
    xp: DVector<f64>,
    scratch: DVector<f64>,
    scratch_p: DVector<f64>,
    /// Discretisations of the voltage part (none for the enhanced controller, which keeps its
    /// own) and of the PSS, by exact step size.
    disc: ByStep<(Option<Discrete>, Discrete)>,
}

/// How many step sizes to keep discretisations for.
const DISC_CACHE: usize = 8;

impl RobustExcitation {
    fn new(l: Layout) -> Self {
        let n = l.n;
        Self {
            l,
            vc_sys: None,
            svc: None,
            pss_sys: None,
            x: DVector::zeros(n),
            xp: DVector::zeros(3),
            scratch: DVector::zeros(n),
            scratch_p: DVector::zeros(3),
            disc: ByStep::new(DISC_CACHE),
        }
    }

    /// The number of values of the voltage part's state in the FMU state.
    fn vc_state_len(&self) -> usize {
        if self.l.enhanced.is_some() {
            self.l.n + 3
        } else {
            self.l.n
        }
    }

    fn read_params(
        &self,
        v: &Values,
    ) -> Result<(StateSpace, Option<SupervisedVc>, StateSpace), ModelError> {
        let l = &self.l;
        let r = &v.reals;
        let n = l.n;
        let a = nalgebra::DMatrix::from_fn(n, n, |i, j| r[l.ac + i * n + j]);
        let b = DVector::from_fn(n, |i, _| r[l.bc + i]);
        let c = DVector::from_fn(n, |i, _| r[l.cc + i]);
        let vc = StateSpace::new(a, b, c, 0.0).map_err(|e| ModelError(e.to_string()))?;
        let p = LeadLagPss {
            Kstab: r[l.pss[0]],
            Tw: r[l.pss[1]],
            T1: r[l.pss[2]],
            T2: r[l.pss[3]],
            T3: r[l.pss[4]],
            T4: r[l.pss[5]],
            VsMin: r[l.pss[6]],
            VsMax: r[l.pss[7]],
        };
        let pss = pss::state_space(&p).map_err(|e| ModelError(e.to_string()))?;
        if r[l.vc_min] >= r[l.vc_max] {
            return Err(ModelError(format!(
                "VcMin = {} must be below VcMax = {}",
                r[l.vc_min], r[l.vc_max]
            )));
        }
        let svc = match &l.enhanced {
            None => None,
            Some(e) => {
                let authority = r[e.authority];
                let integrator = v.integers[e.integrator];
                let params = SupervisedVcParams {
                    ac: (0..n)
                        .map(|i| (0..n).map(|j| r[l.ac + i * n + j]).collect())
                        .collect(),
                    bc: (0..n).map(|i| r[l.bc + i]).collect(),
                    cc: (0..n).map(|i| r[l.cc + i]).collect(),
                    dc: r[e.dc],
                    bw: (0..n).map(|i| r[e.bw + i]).collect(),
                    integrator: (integrator > 0).then(|| integrator as usize - 1),
                    authority: (authority != 0.0).then_some(authority),
                    vc_min: r[l.vc_min],
                    vc_max: r[l.vc_max],
                    supervision: Supervision {
                        enabled: v.booleans[e.supervision],
                        dip_pu: r[e.thresholds[0]],
                        recover_pu: r[e.thresholds[1]],
                        hold_s: r[e.thresholds[2]],
                        ramp_s: r[e.thresholds[3]],
                        overvoltage_pu: r[e.thresholds[4]],
                        reset: v.booleans[e.reset],
                    },
                };
                Some(SupervisedVc::new(params).map_err(|e| ModelError(e.to_string()))?)
            }
        };
        Ok((vc, svc, pss))
    }

    fn write_outputs(&self, v: &mut Values) {
        let l = &self.l;
        let (Some(vc_sys), Some(pss_sys)) = (&self.vc_sys, &self.pss_sys) else {
            return;
        };
        let vc = if !v.booleans[l.enable_vc] {
            0.0
        } else if let Some(c) = &self.svc {
            // The output for the input now at the FMU (Dc·dVtr is a direct term).
            c.output(v.reals[l.dvtr])
        } else {
            vc_sys
                .c
                .dot(&self.x)
                .clamp(v.reals[l.vc_min], v.reals[l.vc_max])
        };
        let vs = if v.booleans[l.enable_pss] {
            (pss_sys.c.dot(&self.xp) + pss_sys.d * v.reals[l.domega])
                .clamp(v.reals[l.pss[6]], v.reals[l.pss[7]])
        } else {
            0.0
        };
        v.reals[l.vc] = vc;
        v.reals[l.vs] = vs;
    }
}

impl Model for RobustExcitation {
    fn initialize(
        &mut self,
        v: &mut Values,
        _t0: f64,
        msgs: &mut Messages,
    ) -> Result<(), ModelError> {
        let (vc, svc, pss) = self.read_params(v)?;
        if let Some(c) = &svc {
            // With anti-windup what matters is the dynamics on a limit (an unstable Ac is
            // stabilised by the loop while the output follows the command).
            let sa = c.params().saturated_abscissa();
            if sa >= 0.0 {
                msgs.warning(format!(
                    "the controller's dynamics on a limit (Ac − Bw·Cc, integral held) are not \
                     Hurwitz (largest real part {sa:.4} 1/s): its states can wind up"
                ));
            }
        } else if let sa = vc.spectral_abscissa()
            && sa >= 0.0
        {
            msgs.warning(format!(
                "Ac is not Hurwitz (largest real part of its eigenvalues {sa:.4} 1/s): the \
                 controller is unstable on its own, which an LQG controller may be; it must be \
                 run in closed loop"
            ));
        }
        self.vc_sys = Some(vc);
        self.svc = svc;
        self.pss_sys = Some(pss);
        self.disc.clear();
        self.x.fill(0.0);
        self.xp.fill(0.0);
        self.write_outputs(v);
        Ok(())
    }

    fn do_step(
        &mut self,
        v: &mut Values,
        _t: f64,
        h: f64,
        _msgs: &mut Messages,
    ) -> Result<StepOutcome, ModelError> {
        let (Some(vc_sys), Some(pss_sys)) = (&self.vc_sys, &self.pss_sys) else {
            return Err(ModelError("controller not initialised".into()));
        };
        let enhanced = self.svc.is_some();
        let (dv, dp) = self
            .disc
            .get_or_make(h, || ((!enhanced).then(|| vc_sys.zoh(h)), pss_sys.zoh(h)));
        match (&mut self.svc, dv) {
            (Some(c), _) => {
                c.step(h, v.reals[self.l.dvtr]);
            }
            (None, Some(dv)) => dv.advance(&mut self.x, v.reals[self.l.dvtr], &mut self.scratch),
            // Not reached: the cache is cleared whenever the voltage part changes kind.
            (None, None) => {
                return Err(ModelError(
                    "the voltage controller has no discretisation".into(),
                ));
            }
        }
        dp.advance(&mut self.xp, v.reals[self.l.domega], &mut self.scratch_p);
        let overflow = self.svc.as_ref().is_some_and(SupervisedVc::overflowed);
        if overflow
            || !(self.x.iter().all(|x| x.is_finite()) && self.xp.iter().all(|x| x.is_finite()))
        {
            return Err(ModelError(
                "controller state overflowed (unstable controller run open loop?)".into(),
            ));
        }
        self.write_outputs(v);
        Ok(StepOutcome::Completed)
    }

    fn update_outputs(&mut self, v: &mut Values) {
        self.write_outputs(v);
    }

    fn parameters_changed(&mut self, v: &Values) -> Result<(), ModelError> {
        // Only limits and switches are tunable; check the limits still make sense.
        let r = &v.reals;
        if r[self.l.vc_min] >= r[self.l.vc_max] || r[self.l.pss[6]] >= r[self.l.pss[7]] {
            return Err(ModelError("output limits must have min < max".into()));
        }
        if let Some(c) = &mut self.svc {
            c.set_limits(r[self.l.vc_min], r[self.l.vc_max])
                .map_err(|e| ModelError(e.to_string()))?;
        }
        Ok(())
    }

    fn save_state(&self) -> Vec<f64> {
        let mut s = Vec::with_capacity(self.vc_state_len() + 3);
        match &self.svc {
            Some(c) => c.save(&mut s),
            // An enhanced FMU saved before its initialisation: the operating point.
            None if self.l.enhanced.is_some() => s.extend(std::iter::repeat_n(0.0, self.l.n + 3)),
            None => s.extend(self.x.iter()),
        }
        s.extend(self.xp.iter());
        s
    }

    fn restore_state(&mut self, data: &[f64], values: &Values) -> Result<(), ModelError> {
        let k = self.vc_state_len();
        if data.len() != k + 3 {
            return Err(ModelError(format!(
                "expected {} controller states, got {}",
                k + 3,
                data.len()
            )));
        }
        // The systems follow the (restored) parameters. A state taken after a failed
        // initialisation (invalid parameters, Error phase) is still restorable: it then has no
        // systems, and the state machine allows no step from it anyway.
        match self.read_params(values) {
            Ok((vc, svc, pss)) => {
                self.vc_sys = Some(vc);
                self.svc = svc;
                self.pss_sys = Some(pss);
            }
            Err(_) => {
                self.vc_sys = None;
                self.svc = None;
                self.pss_sys = None;
            }
        }
        self.disc.clear();
        match &mut self.svc {
            Some(c) => c
                .restore(&data[..k])
                .map_err(|e| ModelError(e.to_string()))?,
            None if self.l.enhanced.is_some() => {}
            None => self.x.copy_from_slice(&data[..k]),
        }
        self.xp.copy_from_slice(&data[k..]);
        Ok(())
    }

    fn reset(&mut self) {
        self.vc_sys = None;
        self.svc = None;
        self.pss_sys = None;
        self.disc.clear();
        self.x.fill(0.0);
        self.xp.fill(0.0);
    }
}
