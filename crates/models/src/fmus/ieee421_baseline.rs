//! `Ieee421Baseline.fmu`: the conventional comparison of docs/model.md §D2 as a co-simulation
//! FMU, an IEEE Std 421.5 **ESAC1A** exciter for G4 and an **IEEEST** stabiliser for G2, to be
//! connected to `NewEngland39.fmu` in configuration `baseline-fmu` (G4 `external_efd`, G2 `avr`
//! with its PSS outside).
//!
//! Like every coupling signal of the project, its inputs and outputs are deviations from the
//! operating point (0 there):
//!
//! | causality | variable | meaning |
//! |---|---|---|
//! | input | `G4.dVt` | Vt − Vt0 of G4 (pu) |
//! | input | `G4.dIfd` | Ifd − Ifd0 of G4 (pu) |
//! | input | `G2.dOmega` | ω − 1 of G2 (pu) |
//! | output | `G4.dEfd` | Efd − Efd0, Efd = VE·FEX(KC·IFD/VE) of the ESAC1A (pu); depends on `G4.dIfd` directly |
//! | output | `G2.Vs` | IEEEST output on dOmega, clamped to [LSMIN, LSMAX] (pu); direct feedthrough when the IEEEST has it (the default set does) |
//!
//! The FMU holds the operating point (`Vt0`, `Ifd0`, `Efd0`, written at export from the plant's
//! t = 0 state) and rebuilds the absolute values its nonlinear blocks need: Vt = Vt0 + dVt,
//! IFD = Ifd0 + dIfd; at initialisation [`esac1a::initialise`] gives the ESAC1A's steady state and
//! the reference Vref that holds it (Vref = Vt0 + VA0/KA), so that everything rests at 0 inputs.
//! The ESAC1A's stabiliser input is 0 (the baseline gives G4 no PSS).
//!
//! # Integration
//! Inside `fmi2DoStep` the ESAC1A's five states and the IEEEST's states are integrated by the
//! classical explicit Runge–Kutta method (RK4) with the inputs held over the communication step, in
//! n = ⌈h/integratorStep⌉ equal substeps (the last one lands exactly on the communication point).
//! The ESAC1A derivatives are those of the plant's mode `esac1a` (its non-windup limits written as
//! continuous functions of the state, [`esac1a::derivatives_continuous`]). The fastest
//! eigenvalues of the blocks with the default data are about −50 1/s (TR, TA), −25 ± j13 1/s (the
//! rate-feedback loop) and −200 1/s (the VE ≥ 0 floor, active only near VE = 0), so h·|λ| ≤ 0.2 at
//! the default 1 ms substep, well inside RK4's stability region (|hλ| < 2.78 on the real axis).
//! The plant's integrator ([`crate::power::plant::integrator`], implicit trapezoidal) is not used
//! here: a second-order scheme in place of RK4 would move the FMU's trajectories by its
//! truncation error, not by round-off.
//!
//! # Parameters (defaults of the export from `ne39-pai`/`ne39-paper`)
//!
//! | parameter | value | source |
//! |---|---|---|
//! | `TR` | 0.02 s | IEEE 421.5 AC1A sample data (range 0–0.02 s; the project uses 0.02 s) |
//! | `TC`, `TB` | 0, 0 s | IEEE 421.5 AC1A sample data |
//! | `KA`, `TA` | 400, 0.02 s | IEEE 421.5 AC1A sample data |
//! | `VAMAX`, `VAMIN` | 14.5, −14.5 pu | IEEE 421.5 AC1A sample data |
//! | `VRMAX`, `VRMIN` | 6.03, −5.43 pu | IEEE 421.5 AC1A sample data |
//! | `TE` | 0.8 s | IEEE 421.5 AC1A sample data |
//! | `KF`, `TF` | 0.03, 1.0 s | IEEE 421.5 AC1A sample data |
//! | `KC`, `KD`, `KE` | 0.20, 0.38, 1.0 | IEEE 421.5 AC1A sample data |
//! | `E1`, `SE1`, `E2`, `SE2` | 4.18, 0.10, 3.14, 0.03 | IEEE 421.5 AC1A sample data |
//! | `A1`..`A6` | 0 | [`baseline_ieeest`](crate::power::plant::config::baseline_ieeest): no torsional filter |
//! | `T1` = `T3` | 0.247 s | `baseline_ieeest`: phase compensation at G2's mode (7.447 rad/s) |
//! | `T2` = `T4` | 0.0731 s | `baseline_ieeest` |
//! | `T5` = `T6` | 10 s | `baseline_ieeest`: washout |
//! | `KS` | 6.5 | `baseline_ieeest`: G2's mode at ζ = 0.15 |
//! | `LSMIN`, `LSMAX` | −0.1, 0.1 pu | `baseline_ieeest` (tunable) |
//! | `Vt0`, `Ifd0`, `Efd0` | from the case | G4's operating point ([`Plant::generator_operating_point`]) |
//! | `integratorStep` | 0.001 s | internal RK4 substep (tunable) |
//!
//! The ESAC1A values are those of the case's G4 `esac1a` table when it gives one (neither built-in
//! case does). Every parameter except `LSMIN`, `LSMAX` and `integratorStep` is fixed; the
//! dependencies of the outputs are declared for the exported values.

use std::sync::Arc;

use serde::{Deserialize, Serialize};

use crate::power::case::{Case, Pss};
use crate::power::devices::Device;
use crate::power::devices::esac1a::{
    self, Esac1a, Esac1aOperatingPoint, Esac1aParams, Esac1aTerminal,
};
use crate::power::devices::ieeest::{self, Ieeest, IeeestParams};
use crate::power::plant::config::{Configuration, StudyGenerators, baseline_ieeest};
use crate::power::plant::{Plant, PlantConfig};
use gridfmu_fmi::model::{Messages, Model, ModelBundle, ModelError, StepOutcome};
use gridfmu_fmi::variables::{ModelInfo, TableBuilder, UnitDef, Values, VariableTable};

/// The modelIdentifier.
pub const MODEL_IDENTIFIER: &str = "Ieee421Baseline";

/// Default internal substep (s).
pub const DEFAULT_INTEGRATOR_STEP: f64 = 1e-3;

/// What the baseline FMU is built from (carried in `resources/gridfmu.json`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BaselineConfig {
    /// The case the operating point comes from (for the record).
    pub case: String,
    /// Generator carrying the ESAC1A (4).
    pub esac1a_generator: u32,
    /// Generator carrying the IEEEST (2).
    pub pss_generator: u32,
    /// ESAC1A data.
    pub esac1a: Esac1aParams,
    /// IEEEST data.
    pub ieeest: IeeestParams,
    /// Terminal voltage at the operating point (pu).
    pub vt0: f64,
    /// Field current at the operating point (pu).
    pub ifd0: f64,
    /// Field voltage at the operating point (pu).
    pub efd0: f64,
    /// Internal substep (s).
    pub integrator_step: f64,
}

impl BaselineConfig {
    /// From a case: the plant of configuration `baseline` gives G4's operating point, its ESAC1A
    /// data and G2's IEEEST.
    pub fn new(case: &Case) -> Result<Self, String> {
        Self::with_generators(case, StudyGenerators::default())
    }

    /// As [`Self::new`], the ESAC1A on `generators.vc` and the IEEEST on `generators.pss`.
    pub fn with_generators(case: &Case, generators: StudyGenerators) -> Result<Self, String> {
        let config = PlantConfig {
            generators,
            ..PlantConfig::new(Configuration::Baseline)
        };
        let plant = Plant::new(case, &config)
            .map_err(|e| format!("baseline plant of `{}`: {e}", case.name))?;
        let (g4, g2) = (generators.vc, generators.pss);
        let op = plant
            .generator_operating_point(g4)
            .ok_or_else(|| format!("case `{}` has no G{g4}", case.name))?;
        let machine = |n: u32| plant.case().machines.iter().find(|m| m.generator == n);
        let esac1a = machine(g4)
            .map(|m| m.esac1a_params())
            .ok_or_else(|| format!("case `{}` has no machine G{g4}", case.name))?;
        let ieeest = match machine(g2).map(|m| &m.pss) {
            Some(Pss::Ieeest(p)) => p.clone(),
            _ => baseline_ieeest(),
        };
        Ok(Self {
            case: case.name.clone(),
            esac1a_generator: g4,
            pss_generator: g2,
            esac1a,
            ieeest,
            vt0: op.vt0,
            ifd0: op.ifd0,
            efd0: op.efd0,
            integrator_step: DEFAULT_INTEGRATOR_STEP,
        })
    }
}

/// Value references of the variables the model reads and writes.
#[derive(Debug, Clone)]
struct Layout {
    dvt: usize,
    difd: usize,
    domega: usize,
    defd: usize,
    vs: usize,
    /// ESAC1A constants in [`ESAC1A_NAMES`] order.
    esac1a: [usize; 19],
    /// IEEEST constants in [`IEEEST_NAMES`] order.
    ieeest: [usize; 15],
    vt0: usize,
    ifd0: usize,
    efd0: usize,
    integrator_step: usize,
}

/// ESAC1A parameter names (IEEE 421.5 spelling), units, descriptions.
const ESAC1A_NAMES: [(&str, &str, &str); 19] = [
    ("TR", "s", "ESAC1A transducer time constant"),
    ("TC", "s", "ESAC1A lead time constant"),
    ("TB", "s", "ESAC1A lag time constant"),
    ("KA", "pu", "ESAC1A regulator gain"),
    ("TA", "s", "ESAC1A regulator time constant"),
    ("VAMAX", "pu", "ESAC1A regulator upper (non-windup) limit"),
    ("VAMIN", "pu", "ESAC1A regulator lower (non-windup) limit"),
    ("VRMAX", "pu", "ESAC1A regulator output upper limit"),
    ("VRMIN", "pu", "ESAC1A regulator output lower limit"),
    ("TE", "s", "ESAC1A exciter time constant"),
    ("KF", "pu", "ESAC1A rate-feedback gain"),
    ("TF", "s", "ESAC1A rate-feedback time constant"),
    ("KC", "pu", "ESAC1A rectifier loading factor"),
    ("KD", "pu", "ESAC1A demagnetising factor"),
    ("KE", "pu", "ESAC1A exciter field constant"),
    ("E1", "pu", "ESAC1A first saturation point VE1"),
    ("SE1", "pu", "ESAC1A saturation SE(VE1)"),
    ("E2", "pu", "ESAC1A second saturation point VE2"),
    ("SE2", "pu", "ESAC1A saturation SE(VE2)"),
];

/// IEEEST parameter names, units, descriptions.
const IEEEST_NAMES: [(&str, &str, &str); 15] = [
    ("A1", "s", "IEEEST filter denominator A1"),
    ("A2", "s2", "IEEEST filter denominator A2"),
    ("A3", "s", "IEEEST filter denominator A3"),
    ("A4", "s2", "IEEEST filter denominator A4"),
    ("A5", "s", "IEEEST filter numerator A5"),
    ("A6", "s2", "IEEEST filter numerator A6"),
    ("T1", "s", "IEEEST first lead"),
    ("T2", "s", "IEEEST first lag"),
    ("T3", "s", "IEEEST second lead"),
    ("T4", "s", "IEEEST second lag"),
    ("T5", "s", "IEEEST washout numerator"),
    ("T6", "s", "IEEEST washout denominator"),
    ("KS", "pu", "IEEEST gain"),
    ("LSMIN", "pu", "IEEEST lower output limit"),
    ("LSMAX", "pu", "IEEEST upper output limit"),
];

fn esac1a_values(p: &Esac1aParams) -> [f64; 19] {
    [
        p.tr, p.tc, p.tb, p.ka, p.ta, p.vamax, p.vamin, p.vrmax, p.vrmin, p.te, p.kf, p.tf, p.kc,
        p.kd, p.ke, p.e1, p.se1, p.e2, p.se2,
    ]
}

fn esac1a_from(v: [f64; 19]) -> Esac1aParams {
    Esac1aParams {
        tr: v[0],
        tc: v[1],
        tb: v[2],
        ka: v[3],
        ta: v[4],
        vamax: v[5],
        vamin: v[6],
        vrmax: v[7],
        vrmin: v[8],
        te: v[9],
        kf: v[10],
        tf: v[11],
        kc: v[12],
        kd: v[13],
        ke: v[14],
        e1: v[15],
        se1: v[16],
        e2: v[17],
        se2: v[18],
    }
}

fn ieeest_values(p: &IeeestParams) -> [f64; 15] {
    [
        p.a1, p.a2, p.a3, p.a4, p.a5, p.a6, p.t1, p.t2, p.t3, p.t4, p.t5, p.t6, p.ks, p.ls_min,
        p.ls_max,
    ]
}

fn ieeest_from(v: [f64; 15]) -> IeeestParams {
    IeeestParams {
        a1: v[0],
        a2: v[1],
        a3: v[2],
        a4: v[3],
        a5: v[4],
        a6: v[5],
        t1: v[6],
        t2: v[7],
        t3: v[8],
        t4: v[9],
        t5: v[10],
        t6: v[11],
        ks: v[12],
        ls_min: v[13],
        ls_max: v[14],
    }
}

/// The IEEEST's direct feedthrough dVs/dΔω at zero state (0: none).
fn ieeest_feedthrough(p: &IeeestParams) -> f64 {
    if p.validate().is_err() {
        return 1.0; // declare the dependency when unsure
    }
    let n = ieeest::state_count(p);
    let mut dx = vec![0.0; n];
    ieeest::derivatives_into(p, &vec![0.0; n], 1.0, &mut dx)
}

fn table(cfg: &BaselineConfig) -> Result<(VariableTable, Layout), String> {
    let g = cfg.esac1a_generator;
    let p = cfg.pss_generator;
    let mut b = TableBuilder::new();
    let dvt_name = format!("G{g}.dVt");
    let difd_name = format!("G{g}.dIfd");
    let domega_name = format!("G{p}.dOmega");
    let dvt = b
        .real_input(&dvt_name, 0.0)
        .unit("pu")
        .describe("terminal voltage deviation Vt - Vt0")
        .vr() as usize;
    let difd = b
        .real_input(&difd_name, 0.0)
        .unit("pu")
        .describe("field current deviation Ifd - Ifd0")
        .vr() as usize;
    let domega = b
        .real_input(&domega_name, 0.0)
        .unit("pu")
        .describe("speed deviation omega - 1")
        .vr() as usize;
    let defd = b
        .real_output(&format!("G{g}.dEfd"))
        .unit("pu")
        .depends_on(&[difd_name.as_str()])
        .describe("ESAC1A field voltage deviation Efd - Efd0, Efd = VE*FEX(KC*IFD/VE)")
        .vr() as usize;
    let mut vs_b = b
        .real_output(&format!("G{p}.Vs"))
        .unit("pu")
        .describe("IEEEST output, limited to [LSMIN, LSMAX]");
    if ieeest_feedthrough(&cfg.ieeest) != 0.0 {
        vs_b = vs_b.depends_on(&[domega_name.as_str()]);
    }
    let vs = vs_b.vr() as usize;
    let mut esac1a = [0usize; 19];
    for (k, ((name, unit, d), v)) in ESAC1A_NAMES
        .iter()
        .zip(esac1a_values(&cfg.esac1a))
        .enumerate()
    {
        esac1a[k] = b.real_parameter(name, v, false).unit(unit).describe(d).vr() as usize;
    }
    let mut ieeest = [0usize; 15];
    for (k, ((name, unit, d), v)) in IEEEST_NAMES
        .iter()
        .zip(ieeest_values(&cfg.ieeest))
        .enumerate()
    {
        let tunable = matches!(*name, "LSMIN" | "LSMAX");
        ieeest[k] = b
            .real_parameter(name, v, tunable)
            .unit(unit)
            .describe(d)
            .vr() as usize;
    }
    let vt0 = b
        .real_parameter("Vt0", cfg.vt0, false)
        .unit("pu")
        .describe(&format!("G{g} terminal voltage at the operating point"))
        .vr() as usize;
    let ifd0 = b
        .real_parameter("Ifd0", cfg.ifd0, false)
        .unit("pu")
        .describe(&format!("G{g} field current at the operating point"))
        .vr() as usize;
    let efd0 = b
        .real_parameter("Efd0", cfg.efd0, false)
        .unit("pu")
        .describe(&format!("G{g} field voltage at the operating point"))
        .vr() as usize;
    let integrator_step = b
        .real_parameter("integratorStep", cfg.integrator_step, true)
        .unit("s")
        .range(Some(0.0), None)
        .describe("internal RK4 substep (s); the last substep lands on the communication point")
        .vr() as usize;
    let t = b.build(&units()).map_err(|e| e.to_string())?;
    Ok((
        t,
        Layout {
            dvt,
            difd,
            domega,
            defd,
            vs,
            esac1a,
            ieeest,
            vt0,
            ifd0,
            efd0,
            integrator_step,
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
            name: "s2".into(),
            base: vec![("s", 2)],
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
        description: "Conventional baseline (IEEE Std 421.5): ESAC1A exciter and IEEEST \
                      stabiliser; inputs and outputs are deviations from the operating point"
            .into(),
        default_experiment: Some((0.0, 10.0, 1e-3)),
        units: units(),
        can_get_set_state: true,
    }
}

/// The FMU's model for a configuration.
pub fn bundle(cfg: &BaselineConfig) -> Result<ModelBundle, String> {
    let (table, layout) = table(cfg)?;
    Ok(ModelBundle {
        info: Arc::new(info()),
        table: Arc::new(table),
        model: Box::new(Baseline {
            l: layout,
            run: None,
        }),
    })
}

/// The validated parameters and the states of an initialised baseline.
#[derive(Debug, Clone)]
struct Running {
    /// The plant's ESAC1A device, with the Vref that holds the operating point.
    esac1a: Esac1a,
    /// The plant's IEEEST device.
    ieeest: Ieeest,
    vt0: f64,
    ifd0: f64,
    efd0: f64,
    xe: [f64; esac1a::STATES],
    xp: Vec<f64>,
}

struct Baseline {
    l: Layout,
    run: Option<Running>,
}

impl Baseline {
    /// The parameters in `v`, validated, and the steady state they give.
    fn read(&self, v: &Values) -> Result<Running, ModelError> {
        let l = &self.l;
        let r = &v.reals;
        let e = esac1a_from(l.esac1a.map(|k| r[k]));
        let p = ieeest_from(l.ieeest.map(|k| r[k]));
        let ieeest = Ieeest::initialise(p, &()).map_err(|e| ModelError(e.to_string()))?;
        let (vt0, ifd0, efd0) = (r[l.vt0], r[l.ifd0], r[l.efd0]);
        let at = Esac1aOperatingPoint { efd0, ifd0, vt0 };
        let esac1a = Esac1a::initialise(e, &at).map_err(|e| ModelError(e.to_string()))?;
        check_step(r[l.integrator_step])?;
        let mut xe = [0.0; esac1a::STATES];
        xe.copy_from_slice(&esac1a.x0);
        Ok(Running {
            esac1a: esac1a.device,
            vt0,
            ifd0,
            efd0,
            xe,
            xp: ieeest.x0,
            ieeest: ieeest.device,
        })
    }

    fn write_outputs(&self, v: &mut Values) {
        let l = &self.l;
        let Some(run) = &self.run else {
            return;
        };
        let ifd = run.ifd0 + v.reals[l.difd];
        v.reals[l.defd] = run.esac1a.output(&run.xe, ifd) - run.efd0;
        v.reals[l.vs] = run.ieeest.output(&run.xp, v.reals[l.domega]);
    }
}

fn check_step(h: f64) -> Result<(), ModelError> {
    if h.is_finite() && h > 0.0 {
        Ok(())
    } else {
        Err(ModelError(format!(
            "integratorStep must be finite and > 0, is {h}"
        )))
    }
}

/// Number of states of the combined system (ESAC1A + IEEEST).
const NX: usize = esac1a::STATES + ieeest::MAX_STATES;

impl Running {
    /// Derivatives of `[ESAC1A (5), IEEEST (n)]` for the held inputs.
    fn rhs(&self, x: &[f64], terminal: &Esac1aTerminal, dw: f64, dx: &mut [f64]) {
        let (e, m) = (esac1a::STATES, esac1a::STATES + self.ieeest.n);
        self.esac1a.derivatives(&x[..e], terminal, &mut dx[..e]);
        self.ieeest.derivatives(&x[e..m], &dw, &mut dx[e..m]);
    }

    /// Advance by `h` in `n` RK4 substeps with the inputs held.
    fn advance(&mut self, h: f64, n: usize, dvt: f64, difd: f64, dw: f64) {
        let m = esac1a::STATES + self.xp.len();
        let inputs = Esac1aTerminal {
            vt: self.vt0 + dvt,
            ifd: self.ifd0 + difd,
            vs: 0.0,
        };
        let mut x = [0.0; NX];
        x[..esac1a::STATES].copy_from_slice(&self.xe);
        x[esac1a::STATES..m].copy_from_slice(&self.xp);
        let dt = h / n as f64;
        let (mut k1, mut k2, mut k3, mut k4, mut y) =
            ([0.0; NX], [0.0; NX], [0.0; NX], [0.0; NX], [0.0; NX]);
        for _ in 0..n {
            self.rhs(&x[..m], &inputs, dw, &mut k1[..m]);
            for i in 0..m {
                y[i] = x[i] + 0.5 * dt * k1[i];
            }
            self.rhs(&y[..m], &inputs, dw, &mut k2[..m]);
            for i in 0..m {
                y[i] = x[i] + 0.5 * dt * k2[i];
            }
            self.rhs(&y[..m], &inputs, dw, &mut k3[..m]);
            for i in 0..m {
                y[i] = x[i] + dt * k3[i];
            }
            self.rhs(&y[..m], &inputs, dw, &mut k4[..m]);
            for i in 0..m {
                x[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
        }
        self.xe.copy_from_slice(&x[..esac1a::STATES]);
        self.xp.copy_from_slice(&x[esac1a::STATES..m]);
    }
}

impl Model for Baseline {
    fn initialize(
        &mut self,
        v: &mut Values,
        _t0: f64,
        _msgs: &mut Messages,
    ) -> Result<(), ModelError> {
        self.run = None;
        self.run = Some(self.read(v)?);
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
        let l = self.l.clone();
        let hi = v.reals[l.integrator_step];
        check_step(hi)?;
        let Some(run) = &mut self.run else {
            return Err(ModelError("baseline not initialised".into()));
        };
        // Substeps: ⌈h/hi⌉, with a relative slack so that h = k·hi gives exactly k.
        let n = ((h / hi) * (1.0 - 1e-12)).ceil().max(1.0);
        if n > 1e9 {
            return Err(ModelError(format!(
                "communication step {h} s needs {n} substeps of integratorStep = {hi} s"
            )));
        }
        let saved = (run.xe, run.xp.clone());
        run.advance(
            h,
            n as usize,
            v.reals[l.dvt],
            v.reals[l.difd],
            v.reals[l.domega],
        );
        if !(run.xe.iter().all(|x| x.is_finite()) && run.xp.iter().all(|x| x.is_finite())) {
            (run.xe, run.xp) = saved;
            return Err(ModelError(
                "baseline state overflowed (integratorStep too large?)".into(),
            ));
        }
        self.write_outputs(v);
        Ok(StepOutcome::Completed)
    }

    fn update_outputs(&mut self, v: &mut Values) {
        self.write_outputs(v);
    }

    fn parameters_changed(&mut self, v: &Values) -> Result<(), ModelError> {
        let r = &v.reals;
        check_step(r[self.l.integrator_step])?;
        let (lo, hi) = (r[self.l.ieeest[13]], r[self.l.ieeest[14]]);
        if lo >= hi {
            return Err(ModelError(format!(
                "LSMIN = {lo} must be below LSMAX = {hi}"
            )));
        }
        if let Some(run) = &mut self.run {
            run.ieeest.p.ls_min = lo;
            run.ieeest.p.ls_max = hi;
        }
        Ok(())
    }

    /// `[1, ESAC1A (5), IEEEST (n)]` once initialised, `[0]` before.
    fn save_state(&self) -> Vec<f64> {
        match &self.run {
            None => vec![0.0],
            Some(run) => std::iter::once(1.0)
                .chain(run.xe.iter().copied())
                .chain(run.xp.iter().copied())
                .collect(),
        }
    }

    fn restore_state(&mut self, data: &[f64], values: &Values) -> Result<(), ModelError> {
        match data.first() {
            Some(&0.0) if data.len() == 1 => {
                self.run = None;
                Ok(())
            }
            Some(&1.0) => {
                // The parameters are those of the restored values; the states must fit them.
                let mut run = self.read(values)?;
                let n = run.xp.len();
                if data.len() != 1 + esac1a::STATES + n {
                    return Err(ModelError(format!(
                        "expected {} baseline states, got {}",
                        esac1a::STATES + n,
                        data.len() - 1
                    )));
                }
                run.xe.copy_from_slice(&data[1..1 + esac1a::STATES]);
                run.xp.copy_from_slice(&data[1 + esac1a::STATES..]);
                self.run = Some(run);
                Ok(())
            }
            _ => Err(ModelError("not a baseline FMU state".into())),
        }
    }

    fn reset(&mut self) {
        self.run = None;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cfg() -> BaselineConfig {
        BaselineConfig {
            case: "test".into(),
            esac1a_generator: 4,
            pss_generator: 2,
            esac1a: Esac1aParams::default(),
            ieeest: baseline_ieeest(),
            vt0: 1.0,
            ifd0: 2.0,
            efd0: 2.0,
            integrator_step: 1e-3,
        }
    }

    #[test]
    fn rests_at_zero_inputs_and_integrates_a_step() {
        let b = bundle(&cfg()).unwrap();
        let mut m = b.model;
        let mut v = b.table.initial_values();
        let mut msgs = Messages::default();
        m.initialize(&mut v, 0.0, &mut msgs).unwrap();
        let (defd, vs) = (
            b.table.vr("G4.dEfd").unwrap() as usize,
            b.table.vr("G2.Vs").unwrap() as usize,
        );
        for k in 0..100 {
            m.do_step(&mut v, k as f64 * 0.02, 0.02, &mut msgs).unwrap();
        }
        assert!(v.reals[defd].abs() < 1e-12 && v.reals[vs].abs() < 1e-12);
        // A voltage drop raises the field voltage.
        let dvt = b.table.vr("G4.dVt").unwrap() as usize;
        v.reals[dvt] = -0.01;
        for k in 0..10 {
            m.do_step(&mut v, k as f64 * 0.02, 0.02, &mut msgs).unwrap();
        }
        assert!(v.reals[defd] > 0.1, "{}", v.reals[defd]);
        // Save/restore round trip.
        let s = m.save_state();
        m.do_step(&mut v, 0.2, 0.02, &mut msgs).unwrap();
        let after = v.reals[defd];
        m.restore_state(&s, &v).unwrap();
        m.do_step(&mut v, 0.2, 0.02, &mut msgs).unwrap();
        assert_eq!(v.reals[defd], after);
    }

    #[test]
    fn feedthrough_of_the_default_ieeest() {
        // KS·(T1/T2)·(T3/T4)·(T5/T6).
        let p = baseline_ieeest();
        let d = ieeest_feedthrough(&p);
        assert!((d - 6.5 * (0.247f64 / 0.0731).powi(2)).abs() < 1e-9, "{d}");
    }
}
