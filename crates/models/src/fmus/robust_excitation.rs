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

use std::sync::Arc;

use nalgebra::DVector;

use crate::control::design_file::DesignFile;
use crate::control::lti::{Discrete, StateSpace};
use crate::control::pss::{self, LeadLagPss};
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
}

/// The variable table of a design (names follow its generators), and its layout.
fn table(design: &DesignFile) -> Result<(VariableTable, Layout), String> {
    let n = design.order;
    let ctrl = design.controller().map_err(|e| e.to_string())?;
    let g = &design.vc_generator;
    let p = &design.pss_generator;
    let mut b = TableBuilder::new();
    let u = |b: &mut TableBuilder, name: String| b.real_input(&name, 0.0).unit("pu").vr() as usize;
    let dvtr = u(&mut b, format!("{g}.dVtr"));
    let domega = u(&mut b, format!("{p}.dOmega"));
    let vc = b
        .real_output(&format!("{g}.Vc"))
        .unit("pu")
        .describe("supplementary excitation signal of the voltage controller (eq. 29), limited")
        .vr() as usize;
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
                .real_parameter(
                    &format!("Ac[{},{}]", i + 1, j + 1),
                    ctrl.vc.a[(i, j)],
                    false,
                )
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
        &ctrl.vc.b,
        "observer gain acting on dVtr (Bc = L, eq. 28)",
    );
    b.array("Bc", &[n]);
    let cc = first(
        &mut b,
        "Cc",
        &ctrl.vc.c,
        "state feedback giving Vc (Cc = K, eq. 29)",
    );
    b.array("Cc", &[n]);
    let vc_min = b
        .real_parameter("VcMin", ctrl.vc_limits[0], true)
        .unit("pu")
        .describe("lower limit of Vc")
        .vr() as usize;
    let vc_max = b
        .real_parameter("VcMax", ctrl.vc_limits[1], true)
        .unit("pu")
        .describe("upper limit of Vc")
        .vr() as usize;
    let ps = &ctrl.pss;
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
    pss_sys: Option<StateSpace>,
    x: DVector<f64>,
    xp: DVector<f64>,
    scratch: DVector<f64>,
    scratch_p: DVector<f64>,
    /// Discretisations by exact step size: masters that compute h = t_next − t see a few values
    /// one ulp apart, and each must get its own exact Φ(h) (a restored state then reproduces the
    /// trajectory bit for bit whatever was cached before).
    disc: Vec<(u64, Discrete, Discrete)>,
    next_slot: usize,
}

/// How many step sizes to keep discretisations for.
const DISC_CACHE: usize = 8;

impl RobustExcitation {
    fn new(l: Layout) -> Self {
        let n = l.n;
        Self {
            l,
            vc_sys: None,
            pss_sys: None,
            x: DVector::zeros(n),
            xp: DVector::zeros(3),
            scratch: DVector::zeros(n),
            scratch_p: DVector::zeros(3),
            disc: Vec::new(),
            next_slot: 0,
        }
    }

    fn read_params(&self, v: &Values) -> Result<(StateSpace, StateSpace), ModelError> {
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
        Ok((vc, pss))
    }

    fn write_outputs(&self, v: &mut Values) {
        let l = &self.l;
        let (Some(vc_sys), Some(pss_sys)) = (&self.vc_sys, &self.pss_sys) else {
            return;
        };
        let vc = if v.booleans[l.enable_vc] {
            vc_sys
                .c
                .dot(&self.x)
                .clamp(v.reals[l.vc_min], v.reals[l.vc_max])
        } else {
            0.0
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
        let (vc, pss) = self.read_params(v)?;
        let sa = vc.spectral_abscissa();
        if sa >= 0.0 {
            msgs.warning(format!(
                "Ac is not Hurwitz (largest real part of its eigenvalues {sa:.4} 1/s): the \
                 controller is unstable on its own, which an LQG controller may be; it must be \
                 run in closed loop"
            ));
        }
        self.vc_sys = Some(vc);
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
        let key = h.to_bits();
        let slot = match self.disc.iter().position(|(k, _, _)| *k == key) {
            Some(s) => s,
            None => {
                let entry = (key, vc_sys.zoh(h), pss_sys.zoh(h));
                if self.disc.len() < DISC_CACHE {
                    self.disc.push(entry);
                    self.disc.len() - 1
                } else {
                    let s = self.next_slot;
                    self.disc[s] = entry;
                    self.next_slot = (s + 1) % DISC_CACHE;
                    s
                }
            }
        };
        let (_, dv, dp) = &self.disc[slot];
        dv.advance(&mut self.x, v.reals[self.l.dvtr], &mut self.scratch);
        dp.advance(&mut self.xp, v.reals[self.l.domega], &mut self.scratch_p);
        if !(self.x.iter().all(|x| x.is_finite()) && self.xp.iter().all(|x| x.is_finite())) {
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
        Ok(())
    }

    fn save_state(&self) -> Vec<f64> {
        self.x.iter().chain(self.xp.iter()).copied().collect()
    }

    fn restore_state(&mut self, data: &[f64], values: &Values) -> Result<(), ModelError> {
        if data.len() != self.l.n + 3 {
            return Err(ModelError(format!(
                "expected {} controller states, got {}",
                self.l.n + 3,
                data.len()
            )));
        }
        // The systems follow the (restored) parameters. A state taken after a failed
        // initialisation (invalid parameters, Error phase) is still restorable: it then has no
        // systems, and the state machine allows no step from it anyway.
        match self.read_params(values) {
            Ok((vc, pss)) => {
                self.vc_sys = Some(vc);
                self.pss_sys = Some(pss);
            }
            Err(_) => {
                self.vc_sys = None;
                self.pss_sys = None;
            }
        }
        self.disc.clear();
        self.x.copy_from_slice(&data[..self.l.n]);
        self.xp.copy_from_slice(&data[self.l.n..]);
        Ok(())
    }

    fn reset(&mut self) {
        self.vc_sys = None;
        self.pss_sys = None;
        self.disc.clear();
        self.x.fill(0.0);
        self.xp.fill(0.0);
    }
}
