//! `NewEngland39.fmu`: the reference plant (the 39-bus system of the case, with its machines,
//! exciters, motors, loads and disturbances) integrated inside `fmi2DoStep`.
//!
//! Interface (docs/model.md §Product, "Interface"): inputs `G<i>.Vc`, `G<i>.Vs`, `G<i>.dEfd` (deviations,
//! 0 at the operating point; which one a generator uses follows its excitation mode); outputs per
//! generator, motor and bus, and the flags `lossOfSynchronism`, `motorStalled`; parameters: the
//! excitation mode and exciter gain per generator, [`EVENT_SLOTS`] disturbance slots, the
//! integrator step and the loss-of-synchronism angle.

use std::sync::Arc;

use serde::{Deserialize, Serialize};

use crate::power::case::{Case, ExcitationMode};
use crate::power::disturbance::{Clearing, Disturbance, FaultKind, Scenario};
use crate::power::plant::config::{Configuration, StudyGenerators, apply_configuration};
use crate::power::plant::{Plant, PlantConfig, PlantInputs, StepReport, TerminationReason};
use gridfmu_fmi::model::{Messages, Model, ModelBundle, ModelError, StepOutcome};
use gridfmu_fmi::variables::{ModelInfo, TableBuilder, UnitDef, Values, VariableTable};

/// The modelIdentifier.
pub const MODEL_IDENTIFIER: &str = "NewEngland39";

/// Number of disturbance slots (each one event: a fault with its clearing, a trip or a step).
pub const EVENT_SLOTS: usize = 4;

/// Codes of `event[k].kind`.
pub mod event_kind {
    /// Unused slot.
    pub const NONE: i32 = 0;
    /// 3-phase fault at `bus`, removed at `clearTime`.
    pub const BUS_FAULT_3PH: i32 = 1;
    /// 2-line-to-ground fault at `bus`, removed at `clearTime`.
    pub const BUS_FAULT_2LG: i32 = 2;
    /// 3-phase fault at `fraction` along `from`–`to`, cleared at `clearTime` (`tripLine`).
    pub const LINE_FAULT_3PH: i32 = 3;
    /// 2-line-to-ground fault along a line.
    pub const LINE_FAULT_2LG: i32 = 4;
    /// Trip of the line `from`–`to`.
    pub const LINE_TRIP: i32 = 5;
    /// Load at `bus` scaled by 1 + `fraction`.
    pub const LOAD_STEP: i32 = 6;
}

/// Codes of `G<i>.excitationMode` (docs/model.md §D2).
pub fn mode_code(m: ExcitationMode) -> i32 {
    match m {
        ExcitationMode::Fixed => 0,
        ExcitationMode::Avr => 1,
        ExcitationMode::ExternalVc => 2,
        ExcitationMode::ExternalEfd => 3,
        ExcitationMode::Esac1a => 4,
    }
}

fn mode_of(code: i32) -> Option<ExcitationMode> {
    Some(match code {
        0 => ExcitationMode::Fixed,
        1 => ExcitationMode::Avr,
        2 => ExcitationMode::ExternalVc,
        3 => ExcitationMode::ExternalEfd,
        4 => ExcitationMode::Esac1a,
        _ => return None,
    })
}

/// What the plant FMU is built from (carried in `resources/gridfmu.json`).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct PlantFmuConfig {
    /// The case (its configuration already applied).
    pub case: Box<Case>,
    /// The configuration name it was exported with (for the record).
    pub configuration: String,
    /// Disturbances written as the event slots' start values (at most [`EVENT_SLOTS`]).
    pub scenario: Scenario,
    /// Integrator step (s).
    pub integrator_step: f64,
}

impl PlantFmuConfig {
    /// A configuration from a case, a named configuration and a scenario, the study's
    /// controllers on the default generators ([`StudyGenerators::default`]).
    pub fn new(
        case: Case,
        configuration: Configuration,
        scenario: Scenario,
    ) -> Result<Self, String> {
        Self::with_generators(case, configuration, StudyGenerators::default(), scenario)
    }

    /// As [`Self::new`], the study's controllers on the generators `generators`.
    pub fn with_generators(
        mut case: Case,
        configuration: Configuration,
        generators: StudyGenerators,
        scenario: Scenario,
    ) -> Result<Self, String> {
        if scenario.disturbances.len() > EVENT_SLOTS {
            return Err(format!(
                "scenario `{}` has {} disturbances; the FMU has {EVENT_SLOTS} event slots",
                scenario.name,
                scenario.disturbances.len()
            ));
        }
        apply_configuration(&mut case, configuration, generators);
        Ok(Self {
            case: Box::new(case),
            configuration: configuration.name().into(),
            scenario,
            integrator_step: PlantConfig::default().integrator.step,
        })
    }
}

#[derive(Debug, Clone, Default)]
struct Slot {
    kind: usize,
    time: usize,
    bus: usize,
    from: usize,
    to: usize,
    fraction: usize,
    clear_time: usize,
    trip_line: usize,
}

#[derive(Debug, Clone)]
struct Layout {
    vc: Vec<usize>,
    vs: Vec<usize>,
    d_efd: Vec<usize>,
    /// Real vrs of the plant's outputs, in `Plant::output_names` order without the two flags.
    outputs: Vec<usize>,
    los: usize,
    stalled: usize,
    mode: Vec<usize>,
    ka: Vec<usize>,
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
        // Angles in rad, shown in degrees: deg = (180/π) · rad.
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
        UnitDef {
            name: "MW".into(),
            base: vec![("kg", 1), ("m", 2), ("s", -3)],
            factor: 1e6,
            display: vec![],
        },
        UnitDef {
            name: "Mvar".into(),
            base: vec![("kg", 1), ("m", 2), ("s", -3)],
            factor: 1e6,
            display: vec![],
        },
    ]
}

fn unit_of(name: &str) -> &'static str {
    let sig = name.rsplit('.').next().unwrap_or("");
    match sig {
        "delta" => "rad",
        "P" => "MW",
        "Q" => "Mvar",
        _ => "pu",
    }
}

fn describe(name: &str) -> &'static str {
    match name.rsplit('.').next().unwrap_or("") {
        "delta" => "rotor angle relative to the centre of inertia",
        "omega" => "rotor speed",
        "Vt" => "terminal voltage magnitude",
        "Vtr" => "transducer output (measured terminal voltage)",
        "Efd" => "field voltage",
        "Ifd" => "field current, E'q + (Xd - X'd) Id",
        "Eqp" => "q-axis transient emf E'q",
        "P" => "electrical active power",
        "Q" => "electrical reactive power",
        "dVtr" => "Vtr - Vtr0",
        "dVt" => "Vt - Vt0",
        "dOmega" => "omega - 1",
        "dIfd" => "Ifd - Ifd0",
        "slip" => "motor slip",
        "Vm" => "bus voltage magnitude",
        _ => "",
    }
}

/// Build the variable table and its layout from a built plant.
fn table(cfg: &PlantFmuConfig, plant: &Plant) -> Result<(VariableTable, Layout), String> {
    let mut b = TableBuilder::new();
    let gens = plant.generator_numbers();
    let (mut vc, mut vs, mut d_efd) = (vec![], vec![], vec![]);
    for g in &gens {
        vc.push(
            b.real_input(&format!("G{g}.Vc"), 0.0)
                .unit("pu")
                .describe("supplementary voltage-control signal (mode external_vc)")
                .vr() as usize,
        );
        vs.push(
            b.real_input(&format!("G{g}.Vs"), 0.0)
                .unit("pu")
                .describe("stabiliser signal added at the exciter input (modes avr, external_vc)")
                .vr() as usize,
        );
        d_efd.push(
            b.real_input(&format!("G{g}.dEfd"), 0.0)
                .unit("pu")
                .describe("field-voltage deviation (mode external_efd)")
                .vr() as usize,
        );
    }
    let mut outputs = Vec::new();
    let (mut los, mut stalled) = (usize::MAX, usize::MAX);
    for name in plant.output_names() {
        match name.as_str() {
            "lossOfSynchronism" => {
                los = b.boolean_output(&name).describe("a generator lost synchronism, or the network no longer solves: the run is over").vr() as usize
            }
            "motorStalled" => stalled = b.boolean_output(&name).describe("at least one motor has stalled").vr() as usize,
            _ => {
                let unit = unit_of(&name);
                let mut v = b.real_output(&name).unit(unit).describe(describe(&name));
                if unit == "rad" {
                    v = v.display_unit("deg");
                }
                if let Some(g) = name.strip_suffix(".Efd") {
                    let deps = [format!("{g}.Vc"), format!("{g}.Vs"), format!("{g}.dEfd")];
                    let d: Vec<&str> = deps.iter().map(|s| s.as_str()).collect();
                    v = v.depends_on(&d);
                }
                outputs.push(v.vr() as usize);
            }
        }
    }
    let (mut mode, mut ka) = (vec![], vec![]);
    for g in &gens {
        let m = cfg
            .case
            .machines
            .iter()
            .find(|m| m.generator == *g)
            .ok_or_else(|| format!("no machine data for G{g}"))?;
        mode.push(
            b.integer_parameter(
                &format!("G{g}.excitationMode"),
                mode_code(m.excitation),
                false,
            )
            .range(Some(0.0), Some(4.0))
            .describe(
                "0 fixed, 1 avr, 2 external_vc, 3 external_efd, 4 esac1a (IEEE 421.5 ESAC1A inside the plant) (docs/model.md §D2)",
            )
            .vr() as usize,
        );
        ka.push(
            b.real_parameter(&format!("G{g}.Ka"), m.exciter.ka, false)
                .unit("pu")
                .range(Some(0.0), None)
                .describe("static exciter gain")
                .vr() as usize,
        );
    }
    let mut slots = Vec::new();
    for k in 0..EVENT_SLOTS {
        let d = cfg.scenario.disturbances.get(k);
        let s = slot_starts(d);
        let p = |n: &str| format!("event[{}].{n}", k + 1);
        slots.push(Slot {
            kind: b.integer_parameter(&p("kind"), s.kind, false).range(Some(0.0), Some(6.0)).describe("0 none, 1 bus 3-phase fault, 2 bus 2LG fault, 3 line 3-phase fault, 4 line 2LG fault, 5 line trip, 6 load step").vr() as usize,
            time: b.real_parameter(&p("time"), s.time, false).unit("s").describe("instant of the event").vr() as usize,
            bus: b.integer_parameter(&p("bus"), s.bus, false).describe("bus of a bus fault or load step").vr() as usize,
            from: b.integer_parameter(&p("from"), s.from, false).describe("one end of the line").vr() as usize,
            to: b.integer_parameter(&p("to"), s.to, false).describe("other end of the line").vr() as usize,
            fraction: b.real_parameter(&p("fraction"), s.fraction, false).describe("position along the line from `from` (0..1), or the relative load step").vr() as usize,
            clear_time: b.real_parameter(&p("clearTime"), s.clear_time, false).unit("s").describe("instant the fault is cleared").vr() as usize,
            trip_line: b.boolean_parameter(&p("tripLine"), s.trip_line, false).describe("clear a line fault by tripping the line (else the fault is removed, the line kept)").vr() as usize,
        });
    }
    let integrator_step = b
        .real_parameter("integratorStep", cfg.integrator_step, false)
        .unit("s")
        .range(Some(1e-6), Some(0.1))
        .describe("internal step of the implicit trapezoidal integrator")
        .vr() as usize;
    let los_angle = b
        .real_parameter(
            "lossOfSynchronismAngle",
            cfg.case.stability.loss_of_synchronism_deg,
            false,
        )
        .unit("deg")
        .range(Some(1.0), None)
        .describe("angle separation that counts as loss of synchronism")
        .vr() as usize;
    let t = b.build(&units()).map_err(|e| e.to_string())?;
    if los == usize::MAX || stalled == usize::MAX {
        return Err("plant outputs lack the flags".into());
    }
    Ok((
        t,
        Layout {
            vc,
            vs,
            d_efd,
            outputs,
            los,
            stalled,
            mode,
            ka,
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
    trip_line: bool,
}

fn slot_starts(d: Option<&Disturbance>) -> SlotStarts {
    use event_kind::*;
    let mut s = SlotStarts {
        kind: NONE,
        time: 1.0,
        bus: 0,
        from: 0,
        to: 0,
        fraction: 0.5,
        clear_time: 1.15,
        trip_line: false,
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
            fraction,
            fault,
            at,
            clear_at,
            clearing,
        }) => {
            s.kind = if *fault == FaultKind::ThreePhase {
                LINE_FAULT_3PH
            } else {
                LINE_FAULT_2LG
            };
            (s.from, s.to, s.fraction, s.time, s.clear_time) =
                (*from as i32, *to as i32, *fraction, *at, *clear_at);
            s.trip_line = *clearing == Clearing::TripLine;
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
fn scenario_from_slots(l: &Layout, v: &Values, t0: f64) -> Result<Scenario, ModelError> {
    use event_kind::*;
    let mut ds = Vec::new();
    for (k, s) in l.slots.iter().enumerate() {
        let kind = v.integers[s.kind];
        let at = v.reals[s.time] - t0;
        let clear_at = v.reals[s.clear_time] - t0;
        let bus = u32::try_from(v.integers[s.bus]).unwrap_or(0);
        let from = u32::try_from(v.integers[s.from]).unwrap_or(0);
        let to = u32::try_from(v.integers[s.to]).unwrap_or(0);
        let fraction = v.reals[s.fraction];
        let fault = if matches!(kind, BUS_FAULT_2LG | LINE_FAULT_2LG) {
            FaultKind::TwoLineToGround
        } else {
            FaultKind::ThreePhase
        };
        let d = match kind {
            NONE => continue,
            BUS_FAULT_3PH | BUS_FAULT_2LG => Disturbance::BusFault {
                bus,
                fault,
                at,
                clear_at,
            },
            LINE_FAULT_3PH | LINE_FAULT_2LG => Disturbance::LineFault {
                from,
                to,
                fraction,
                fault,
                at,
                clear_at,
                clearing: if v.booleans[s.trip_line] {
                    Clearing::TripLine
                } else {
                    Clearing::RemoveFault
                },
            },
            LINE_TRIP => Disturbance::LineTrip { from, to, at },
            LOAD_STEP => Disturbance::LoadStep { bus, fraction, at },
            other => {
                return Err(ModelError(format!(
                    "event[{}].kind = {other} is not a known event kind (0..6)",
                    k + 1
                )));
            }
        };
        ds.push(d);
    }
    Ok(Scenario {
        name: "event slots".into(),
        disturbances: ds,
        default_stop: 20.0,
    })
}

/// A termination in words, for the host's log.
fn describe_termination(r: &TerminationReason) -> String {
    match r {
        TerminationReason::LossOfSynchronism {
            generator,
            angle_deg,
        } => format!(
            "loss of synchronism: G{generator} is {angle_deg:.1} deg from the centre of inertia \
             (lossOfSynchronismAngle exceeded)"
        ),
        TerminationReason::NetworkUnsolvable(why) => {
            format!("the network equations no longer have a solution (voltage collapse?): {why}")
        }
        TerminationReason::IntegratorFailed { residual } => format!(
            "the implicit integration did not converge (residual {residual:.3e}): the system is \
             collapsing"
        ),
        TerminationReason::Restored => "restored from a state that had already terminated".into(),
    }
}

/// The facts of the FMU.
pub fn info() -> ModelInfo {
    ModelInfo {
        model_name: MODEL_IDENTIFIER.into(),
        model_identifier: MODEL_IDENTIFIER.into(),
        description:
            "New England 39-bus system with induction-motor loads (reference plant of gridfmu): \
                      one-axis generators, static exciters, motors, composite loads, disturbances"
                .into(),
        default_experiment: Some((0.0, 20.0, 0.01)),
        units: units(),
        can_get_set_state: true,
    }
}

/// The FMU's model for a configuration.
pub fn bundle(cfg: &PlantFmuConfig) -> Result<ModelBundle, String> {
    let plant_cfg = PlantConfig::new(Configuration::AsCase);
    let plant =
        Plant::new(&cfg.case, &plant_cfg).map_err(|e| format!("the plant cannot be built: {e}"))?;
    let (table, layout) = table(cfg, &plant)?;
    let n = plant.generator_count();
    Ok(ModelBundle {
        info: Arc::new(info()),
        table: Arc::new(table),
        model: Box::new(NewEngland39 {
            cfg: cfg.clone(),
            layout,
            template: plant,
            plant: None,
            inputs: PlantInputs::zeros(n),
            t0: 0.0,
        }),
    })
}

struct NewEngland39 {
    cfg: PlantFmuConfig,
    layout: Layout,
    /// The plant at its operating point as exported (the outputs before initialisation).
    template: Plant,
    plant: Option<Plant>,
    inputs: PlantInputs,
    t0: f64,
}

impl NewEngland39 {
    fn read_inputs(&mut self, v: &Values) {
        let l = &self.layout;
        for (k, &vr) in l.vc.iter().enumerate() {
            self.inputs.vc[k] = v.reals[vr];
        }
        for (k, &vr) in l.vs.iter().enumerate() {
            self.inputs.vs[k] = v.reals[vr];
        }
        for (k, &vr) in l.d_efd.iter().enumerate() {
            self.inputs.d_efd[k] = v.reals[vr];
        }
    }

    fn write_outputs(&self, v: &mut Values) {
        let p = self.plant.as_ref().unwrap_or(&self.template);
        let out = p.outputs();
        let vals = out.values();
        for (k, &vr) in self.layout.outputs.iter().enumerate() {
            v.reals[vr] = vals[k];
        }
        v.booleans[self.layout.los] = out.loss_of_synchronism;
        v.booleans[self.layout.stalled] = out.motor_stalled;
    }

    fn build(&self, v: &Values) -> Result<Plant, ModelError> {
        let l = &self.layout;
        let mut case = (*self.cfg.case).clone();
        let gens = self.template.generator_numbers();
        for (k, g) in gens.iter().enumerate() {
            let Some(m) = case.machines.iter_mut().find(|m| m.generator == *g) else {
                continue;
            };
            let code = v.integers[l.mode[k]];
            m.excitation = mode_of(code)
                .ok_or_else(|| ModelError(format!("G{g}.excitationMode = {code} is not 0..4")))?;
            m.exciter.ka = v.reals[l.ka[k]];
        }
        case.stability.loss_of_synchronism_deg = v.reals[l.los_angle];
        let mut pc = PlantConfig::new(Configuration::AsCase);
        pc.integrator.step = v.reals[l.integrator_step];
        let mut plant = Plant::new(&case, &pc)
            .map_err(|e| ModelError(format!("the plant cannot be initialised: {e}")))?;
        let sc = scenario_from_slots(l, v, self.t0)?;
        plant
            .schedule(&sc)
            .map_err(|e| ModelError(format!("event slots: {e}")))?;
        Ok(plant)
    }
}

impl Model for NewEngland39 {
    fn initialize(
        &mut self,
        v: &mut Values,
        t0: f64,
        _msgs: &mut Messages,
    ) -> Result<(), ModelError> {
        self.t0 = t0;
        let plant = self.build(v)?;
        self.plant = Some(plant);
        self.read_inputs(v);
        self.write_outputs(v);
        Ok(())
    }

    fn do_step(
        &mut self,
        v: &mut Values,
        t: f64,
        h: f64,
        msgs: &mut Messages,
    ) -> Result<StepOutcome, ModelError> {
        self.read_inputs(v);
        let t0 = self.t0;
        let plant = self
            .plant
            .as_mut()
            .ok_or_else(|| ModelError("plant not initialised".into()))?;
        let report = plant
            .step(t - t0, h, &self.inputs)
            .map_err(|e| ModelError(e.to_string()))?;
        let outcome = match report {
            StepReport::Completed { newly_stalled, .. } => {
                for bus in newly_stalled {
                    msgs.warning(format!("the motor at bus {bus} has stalled (slip beyond the stall threshold); the run goes on"));
                }
                StepOutcome::Completed
            }
            StepReport::Terminated(term) => StepOutcome::Terminated {
                time: term.time + t0,
                reason: describe_termination(&term.reason),
            },
        };
        self.write_outputs(v);
        Ok(outcome)
    }

    fn update_outputs(&mut self, v: &mut Values) {
        // The only outputs with direct feedthrough are the field voltages.
        self.read_inputs(v);
        if let Some(p) = self.plant.as_mut() {
            p.update_field_voltages(&self.inputs);
        }
        self.write_outputs(v);
    }

    fn save_state(&self) -> Vec<f64> {
        let mut s = vec![self.t0];
        if let Some(p) = &self.plant {
            s.extend(p.full_state());
        }
        s
    }

    fn restore_state(&mut self, data: &[f64], values: &Values) -> Result<(), ModelError> {
        let Some((&t0, rest)) = data.split_first() else {
            return Err(ModelError("empty plant state".into()));
        };
        if rest.is_empty() {
            self.plant = None;
            self.t0 = t0;
            return Ok(());
        }
        self.t0 = t0;
        let mut plant = self.build(values)?;
        plant
            .set_full_state(rest)
            .map_err(|e| ModelError(e.to_string()))?;
        self.plant = Some(plant);
        Ok(())
    }

    fn reset(&mut self) {
        self.plant = None;
        self.t0 = 0.0;
        self.inputs = PlantInputs::zeros(self.inputs.vc.len());
    }
}
