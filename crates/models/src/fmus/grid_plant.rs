//! `GridPlant.fmu`: the plant of an imported case (a PSS/E `.raw` or MATPOWER `.m` network with
//! its `.dyr`), the grid of [`crate::power::grid`] integrated inside `fmi2DoStep` by a
//! [`GridStepper`].
//!
//! The FMU carries the text of the user's files, not a built grid: `fmi2Instantiate` parses and
//! builds it (a bad file is an instantiation error naming the file, line and record), and the
//! variable table is built from the case (docs/cases.md, "The plant FMU of an imported case"):
//! per generator (`G<bus>`, or `G<bus>_<id>` where a bus has several) the outputs `.delta`,
//! `.omega`, `.Vt`, `.Pe`, `.Qe`, `.Efd`, `.Tm`, `.VsTotal` (`gridfmu simulate`'s `.Vs`: the
//! name `.Vs` is the input's) and the inputs `.Vs`, `.dEfd` (0 at the operating point); per bus `V<bus>`; the flag `lossOfSynchronism`; parameters: [`EVENT_SLOTS`]
//! event slots with the codes of `NewEngland39.fmu`, the integrator step and the
//! loss-of-synchronism angle.

use std::sync::Arc;

use serde::{Deserialize, Serialize};

use super::new_england39::event_kind;
use crate::power::disturbance::{Disturbance, FaultKind, Scenario};
use crate::power::grid::{self, Conventions, Grid, GridOptions, GridStepper, UnitInputs};
use crate::power::import;
use gridfmu_fmi::model::{Messages, Model, ModelBundle, ModelError, StepOutcome};
use gridfmu_fmi::variables::{ModelInfo, TableBuilder, UnitDef, Values, VariableTable};

/// The modelIdentifier.
pub const MODEL_IDENTIFIER: &str = "GridPlant";

/// Number of event slots.
pub const EVENT_SLOTS: usize = 4;

/// What the plant FMU of an imported case is built from (carried in `resources/gridfmu.json`).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct GridFmuConfig {
    /// The network file's name (its extension, `.raw` or `.m`, says how to read it).
    pub network_file: String,
    /// The network file's text.
    pub network_text: String,
    /// The dynamic data file's name.
    pub dyr_file: String,
    /// The dynamic data file's text.
    pub dyr_text: String,
    /// `psse` or `andes` ([`Conventions`]).
    pub conventions: String,
    /// Drop the records of models gridfmu lacks (each reported in the FMU's log).
    pub drop_unsupported: bool,
    /// Integrator step (s), the start value of `integratorStep`.
    pub integrator_step: f64,
    /// Disturbances written as the event slots' start values (at most [`EVENT_SLOTS`]).
    pub scenario: Scenario,
}

impl GridFmuConfig {
    /// A configuration from the files' names and texts, with the default options (PSS/E's
    /// conventions, no record dropped, step 1/240 s) and no event.
    pub fn new(network_file: &str, network_text: &str, dyr_file: &str, dyr_text: &str) -> Self {
        Self {
            network_file: network_file.into(),
            network_text: network_text.into(),
            dyr_file: dyr_file.into(),
            dyr_text: dyr_text.into(),
            conventions: "psse".into(),
            drop_unsupported: false,
            integrator_step: GridOptions::default().step_s,
            scenario: Scenario::flat(),
        }
    }

    /// The grid options of this configuration.
    pub fn options(&self) -> Result<GridOptions, String> {
        let conventions: Conventions = self.conventions.parse()?;
        Ok(GridOptions {
            conventions,
            drop_unsupported: self.drop_unsupported,
            step_s: self.integrator_step,
            ..GridOptions::default()
        })
    }

    /// Parses the files and builds the grid; the build report's lines (notes, netted, dropped).
    pub fn build(&self) -> Result<(Grid, Vec<String>), String> {
        if self.scenario.disturbances.len() > EVENT_SLOTS {
            return Err(format!(
                "scenario `{}` has {} disturbances; the FMU has {EVENT_SLOTS} event slots",
                self.scenario.name,
                self.scenario.disturbances.len()
            ));
        }
        let options = self.options()?;
        let case = import::parse_network(&self.network_text, &self.network_file)
            .map_err(|e| e.to_string())?;
        let dyr = import::dyr::parse(&self.dyr_text, &self.dyr_file).map_err(|e| e.to_string())?;
        let (g, report) = grid::build(&case, &dyr, &options).map_err(|e| e.to_string())?;
        let mut lines: Vec<String> = report.notes.iter().map(|n| format!("note: {n}")).collect();
        lines.extend(report.netted.iter().map(|n| format!("netted: {n}")));
        lines.extend(report.dropped.iter().map(|n| format!("dropped: {n}")));
        Ok((g, lines))
    }
}

#[derive(Debug, Clone)]
struct Slot {
    kind: usize,
    time: usize,
    bus: usize,
    from: usize,
    to: usize,
    fraction: usize,
    clear_time: usize,
}

#[derive(Debug, Clone)]
struct Layout {
    vs: Vec<usize>,
    d_efd: Vec<usize>,
    /// Real vrs of the stepper's outputs, in `GridStepper::output_names(true)` order (`.Vs`
    /// named `.VsTotal`).
    outputs: Vec<usize>,
    los: usize,
    slots: Vec<Slot>,
    integrator_step: usize,
    los_angle: usize,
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
            name: "rad".into(),
            base: vec![("rad", 1)],
            factor: 1.0,
            display: vec![],
        }
        .with_display("deg", 180.0 / std::f64::consts::PI, 0.0),
        UnitDef {
            name: "deg".into(),
            base: vec![("rad", 1)],
            factor: std::f64::consts::PI / 180.0,
            display: vec![],
        },
    ]
}

fn describe(quantity: &str) -> &'static str {
    match quantity {
        "delta" => "rotor angle (rad), in the frame of the power flow's reference angle",
        "omega" => "rotor speed (pu)",
        "Vt" => "terminal voltage magnitude (pu)",
        "Pe" => "electrical active power (pu, system base)",
        "Qe" => "electrical reactive power (pu, system base)",
        "Efd" => "field voltage (pu), the exciter's output plus the input dEfd",
        "Tm" => "mechanical torque (pu, machine base)",
        "Vs" => "stabiliser signal at the exciter (pu), the stabiliser's output plus the input Vs",
        _ => "",
    }
}

/// Whether `name` is a valid FMI structured name made of identifiers (`G1_2.delta`, `V14`).
fn is_structured_identifier(name: &str) -> bool {
    name.split('.').all(|p| {
        let mut c = p.chars();
        matches!(c.next(), Some(ch) if ch.is_ascii_alphabetic() || ch == '_')
            && c.all(|ch| ch.is_ascii_alphanumeric() || ch == '_')
    })
}

fn table(cfg: &GridFmuConfig, st: &GridStepper) -> Result<(VariableTable, Layout), String> {
    let mut b = TableBuilder::new();
    let (mut vs, mut d_efd) = (vec![], vec![]);
    let units = &st.grid().units;
    for u in units {
        if !is_structured_identifier(&u.name) {
            return Err(format!(
                "generator at bus {} id '{}': its name `{}` is not a valid FMI variable name",
                u.bus, u.id, u.name
            ));
        }
        vs.push(
            b.real_input(&format!("{}.Vs", u.name), 0.0)
                .unit("pu")
                .describe("added to the stabiliser's output at the exciter's summing junction")
                .vr() as usize,
        );
        d_efd.push(
            b.real_input(&format!("{}.dEfd", u.name), 0.0)
                .unit("pu")
                .describe("added to the exciter's output Efd")
                .vr() as usize,
        );
    }
    let mut outputs = Vec::new();
    for name in st.output_names(true) {
        let (g, q) = name.rsplit_once('.').unwrap_or(("", name.as_str()));
        // The input `G.Vs` takes the name; the signal at the exciter is the output `G.VsTotal`.
        let name = if q == "Vs" {
            format!("{g}.VsTotal")
        } else {
            name.clone()
        };
        let v = if g.is_empty() {
            b.real_output(&name)
                .unit("pu")
                .describe("bus voltage magnitude (pu)")
        } else {
            let mut v = b
                .real_output(&name)
                .unit(if q == "delta" { "rad" } else { "pu" });
            v = v.describe(describe(q));
            if q == "delta" {
                v = v.display_unit("deg");
            }
            let (i_vs, i_efd) = (format!("{g}.Vs"), format!("{g}.dEfd"));
            match q {
                "Efd" => v.depends_on(&[i_vs.as_str(), i_efd.as_str()]),
                "Vs" => v.depends_on(&[i_vs.as_str()]),
                _ => v,
            }
        };
        outputs.push(v.vr() as usize);
    }
    let los = b
        .boolean_output("lossOfSynchronism")
        .describe(
            "two rotor angles are further apart than lossOfSynchronismAngle, or the states are \
             no longer finite: the run is over",
        )
        .vr() as usize;
    let mut slots = Vec::new();
    for k in 0..EVENT_SLOTS {
        let s = slot_starts(cfg.scenario.disturbances.get(k));
        let p = |n: &str| format!("event[{}].{n}", k + 1);
        slots.push(Slot {
            kind: b
                .integer_parameter(&p("kind"), s.kind, false)
                .range(Some(0.0), Some(6.0))
                .describe(
                    "0 none, 1 bus 3-phase fault, 5 line trip, 6 load step (the codes of \
                     NewEngland39.fmu; 2, 3, 4 are refused: an imported grid has no sequence \
                     networks, faults along a line are not yet run)",
                )
                .vr() as usize,
            time: b
                .real_parameter(&p("time"), s.time, false)
                .unit("s")
                .describe("instant of the event")
                .vr() as usize,
            bus: b
                .integer_parameter(&p("bus"), s.bus, false)
                .describe("bus (number of the case) of a bus fault or load step")
                .vr() as usize,
            from: b
                .integer_parameter(&p("from"), s.from, false)
                .describe("one end of the tripped line (bus number)")
                .vr() as usize,
            to: b
                .integer_parameter(&p("to"), s.to, false)
                .describe("other end of the tripped line (bus number)")
                .vr() as usize,
            fraction: b
                .real_parameter(&p("fraction"), s.fraction, false)
                .describe("relative load step: the load's admittance scaled by 1 + fraction")
                .vr() as usize,
            clear_time: b
                .real_parameter(&p("clearTime"), s.clear_time, false)
                .unit("s")
                .describe("instant the bus fault is removed")
                .vr() as usize,
        });
    }
    let integrator_step = b
        .real_parameter("integratorStep", cfg.integrator_step, false)
        .unit("s")
        .range(Some(1e-6), Some(0.1))
        .describe("step of the fourth-order Runge-Kutta integrator (shortened to land on every event and communication point)")
        .vr() as usize;
    let los_angle = b
        .real_parameter(
            "lossOfSynchronismAngle",
            st.grid().options.angle_limit_rad.to_degrees(),
            false,
        )
        .unit("deg")
        .range(Some(1.0), None)
        .describe("rotor-angle separation that counts as loss of synchronism")
        .vr() as usize;
    let t = b.build(&self::units()).map_err(|e| e.to_string())?;
    Ok((
        t,
        Layout {
            vs,
            d_efd,
            outputs,
            los,
            slots,
            integrator_step,
            los_angle,
        },
    ))
}

struct SlotStarts {
    kind: i32,
    time: f64,
    bus: i32,
    from: i32,
    to: i32,
    fraction: f64,
    clear_time: f64,
}

fn slot_starts(d: Option<&Disturbance>) -> SlotStarts {
    use event_kind::*;
    let mut s = SlotStarts {
        kind: NONE,
        time: 1.0,
        bus: 0,
        from: 0,
        to: 0,
        fraction: 0.0,
        clear_time: 1.1,
    };
    match d {
        None => {}
        Some(Disturbance::BusFault {
            bus,
            fault,
            at,
            clear_at,
        }) => {
            s.kind = if *fault == FaultKind::ThreePhase {
                BUS_FAULT_3PH
            } else {
                BUS_FAULT_2LG
            };
            (s.bus, s.time, s.clear_time) = (*bus as i32, *at, *clear_at);
        }
        Some(Disturbance::LineFault {
            from,
            to,
            at,
            fault,
            ..
        }) => {
            s.kind = if *fault == FaultKind::ThreePhase {
                LINE_FAULT_3PH
            } else {
                LINE_FAULT_2LG
            };
            (s.from, s.to, s.time) = (*from as i32, *to as i32, *at);
        }
        Some(Disturbance::LineTrip { from, to, at }) => {
            s.kind = LINE_TRIP;
            (s.from, s.to, s.time) = (*from as i32, *to as i32, *at);
        }
        Some(Disturbance::LoadStep { bus, fraction, at }) => {
            s.kind = LOAD_STEP;
            (s.bus, s.fraction, s.time) = (*bus as i32, *fraction, *at);
        }
    }
    s
}

/// The disturbances the event slots describe (times shifted by `-t0`).
fn disturbances_from_slots(
    l: &Layout,
    v: &Values,
    t0: f64,
) -> Result<Vec<Disturbance>, ModelError> {
    use event_kind::*;
    let mut ds = Vec::new();
    for (k, s) in l.slots.iter().enumerate() {
        let kind = v.integers[s.kind];
        let at = v.reals[s.time] - t0;
        let bus_of = |vr: usize, what: &str| {
            u32::try_from(v.integers[vr]).map_err(|_| {
                ModelError(format!(
                    "event[{}].{what} = {}: not a bus number",
                    k + 1,
                    v.integers[vr]
                ))
            })
        };
        let d = match kind {
            NONE => continue,
            BUS_FAULT_3PH => Disturbance::BusFault {
                bus: bus_of(s.bus, "bus")?,
                fault: FaultKind::ThreePhase,
                at,
                clear_at: v.reals[s.clear_time] - t0,
            },
            LINE_TRIP => Disturbance::LineTrip {
                from: bus_of(s.from, "from")?,
                to: bus_of(s.to, "to")?,
                at,
            },
            LOAD_STEP => Disturbance::LoadStep {
                bus: bus_of(s.bus, "bus")?,
                fraction: v.reals[s.fraction],
                at,
            },
            BUS_FAULT_2LG | LINE_FAULT_3PH | LINE_FAULT_2LG => {
                return Err(ModelError(format!(
                    "event[{}].kind = {kind}: an imported grid runs bus 3-phase faults (1), line \
                     trips (5) and load steps (6); it has no sequence networks, and faults along \
                     a line are not yet run (use a bus fault at one end and a line trip)",
                    k + 1
                )));
            }
            other => {
                return Err(ModelError(format!(
                    "event[{}].kind = {other} is not a known event kind (0, 1, 5, 6)",
                    k + 1
                )));
            }
        };
        ds.push(d);
    }
    Ok(ds)
}

/// The facts of the FMU of a grid.
fn info(cfg: &GridFmuConfig, g: &Grid) -> ModelInfo {
    let h = cfg.integrator_step;
    let n = (0.02 / h).round().max(1.0);
    ModelInfo {
        model_name: MODEL_IDENTIFIER.into(),
        model_identifier: MODEL_IDENTIFIER.into(),
        description: format!(
            "The plant of the imported case {} with {} ({} generators, {} buses, {} states; \
             {} conventions): generated from the case by gridfmu export",
            cfg.network_file,
            cfg.dyr_file,
            g.units.len(),
            g.bus_numbers.len(),
            g.x0.len(),
            cfg.conventions
        ),
        default_experiment: Some((0.0, cfg.scenario.default_stop.max(1.0), n * h)),
        units: units(),
        can_get_set_state: true,
    }
}

/// The FMU's model for a configuration: the files parsed and the grid built.
pub fn bundle(cfg: &GridFmuConfig) -> Result<ModelBundle, String> {
    let (g, report) = cfg.build()?;
    let grid = Arc::new(g);
    let template = GridStepper::new(grid.clone(), &[]).map_err(|e| e.to_string())?;
    let (table, layout) = table(cfg, &template)?;
    let info = info(cfg, &grid);
    let n = grid.units.len();
    Ok(ModelBundle {
        info: Arc::new(info),
        table: Arc::new(table),
        model: Box::new(GridPlant {
            layout,
            grid,
            report,
            template,
            stepper: None,
            inputs: vec![UnitInputs::default(); n],
            t0: 0.0,
        }),
    })
}

struct GridPlant {
    layout: Layout,
    /// The grid as exported.
    grid: Arc<Grid>,
    /// The build report's lines, logged at initialisation.
    report: Vec<String>,
    /// A stepper at the operating point (the outputs before initialisation).
    template: GridStepper<'static>,
    stepper: Option<GridStepper<'static>>,
    inputs: Vec<UnitInputs>,
    t0: f64,
}

impl GridPlant {
    fn read_inputs(&mut self, v: &Values) {
        for (k, u) in self.inputs.iter_mut().enumerate() {
            u.vs = v.reals[self.layout.vs[k]];
            u.d_efd = v.reals[self.layout.d_efd[k]];
        }
    }

    fn write_outputs(&mut self, v: &mut Values) -> Result<(), ModelError> {
        let st = self.stepper.as_mut().unwrap_or(&mut self.template);
        let out = st
            .outputs(&self.inputs, true)
            .map_err(|e| ModelError(e.to_string()))?;
        for (k, &vr) in self.layout.outputs.iter().enumerate() {
            v.reals[vr] = out[k];
        }
        v.booleans[self.layout.los] = st.ended().is_some();
        Ok(())
    }

    /// A stepper at t0 for the parameters in `v`.
    fn build(&self, v: &Values) -> Result<GridStepper<'static>, ModelError> {
        let l = &self.layout;
        let h = v.reals[l.integrator_step];
        let angle = v.reals[l.los_angle];
        if !(h.is_finite() && h > 0.0) {
            return Err(ModelError(format!(
                "integratorStep = {h}: must be positive"
            )));
        }
        if !(angle.is_finite() && angle > 0.0) {
            return Err(ModelError(format!(
                "lossOfSynchronismAngle = {angle}: must be positive"
            )));
        }
        let angle = angle.to_radians();
        let grid = if h == self.grid.options.step_s && angle == self.grid.options.angle_limit_rad {
            self.grid.clone()
        } else {
            let mut g = (*self.grid).clone();
            g.options.step_s = h;
            g.options.angle_limit_rad = angle;
            Arc::new(g)
        };
        let ds = disturbances_from_slots(l, v, self.t0)?;
        GridStepper::new(grid, &ds).map_err(|e| ModelError(format!("event slots: {e}")))
    }
}

fn state_error(what: &str) -> ModelError {
    ModelError(format!("not a state of this FMU: {what}"))
}

impl Model for GridPlant {
    fn initialize(
        &mut self,
        v: &mut Values,
        t0: f64,
        msgs: &mut Messages,
    ) -> Result<(), ModelError> {
        self.t0 = t0;
        for line in &self.report {
            msgs.event(line.clone());
        }
        let st = self.build(v)?;
        self.stepper = Some(st);
        self.read_inputs(v);
        self.write_outputs(v)
    }

    fn do_step(
        &mut self,
        v: &mut Values,
        t: f64,
        h: f64,
        _msgs: &mut Messages,
    ) -> Result<StepOutcome, ModelError> {
        self.read_inputs(v);
        let t0 = self.t0;
        let st = self
            .stepper
            .as_mut()
            .ok_or_else(|| ModelError("the grid is not initialised".into()))?;
        let limit = t + h - t0;
        let eps = 1e-9 * st.grid().options.step_s;
        let mut outcome = StepOutcome::Completed;
        while st.time() < limit - eps {
            st.step(limit, &self.inputs)
                .map_err(|e| ModelError(e.to_string()))?;
            if let Some(reason) = st.ended() {
                outcome = StepOutcome::Terminated {
                    time: st.time() + t0,
                    reason: reason.to_string(),
                };
                break;
            }
        }
        self.write_outputs(v)?;
        Ok(outcome)
    }

    fn update_outputs(&mut self, v: &mut Values) {
        // Efd and Vs follow the inputs at once.
        self.read_inputs(v);
        // A network that does not solve here has already failed the step that led here.
        let _ = self.write_outputs(v);
    }

    fn save_state(&self) -> Vec<f64> {
        let mut s = vec![self.t0];
        if let Some(st) = &self.stepper {
            let saved = st.save();
            s.push(saved.t);
            s.push(saved.next_event as f64);
            s.extend(saved.x);
        }
        s
    }

    fn restore_state(&mut self, data: &[f64], values: &Values) -> Result<(), ModelError> {
        let Some((&t0, rest)) = data.split_first() else {
            return Err(state_error("empty"));
        };
        self.t0 = t0;
        if rest.is_empty() {
            self.stepper = None;
            return Ok(());
        }
        if rest.len() != 2 + self.grid.x0.len() {
            return Err(state_error("its length differs"));
        }
        let mut st = self.build(values)?;
        let next_event = rest[1];
        if !(next_event >= 0.0 && next_event.fract() == 0.0) {
            return Err(state_error("bad event counter"));
        }
        st.restore(&grid::StepperState {
            t: rest[0],
            x: rest[2..].to_vec(),
            next_event: next_event as usize,
        })
        .map_err(|e| ModelError(e.to_string()))?;
        self.stepper = Some(st);
        Ok(())
    }

    fn reset(&mut self) {
        self.stepper = None;
        self.t0 = 0.0;
        self.inputs = vec![UnitInputs::default(); self.inputs.len()];
    }
}
