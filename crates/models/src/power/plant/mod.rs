//! The dynamic plant: the machines, exciters, stabilisers, motors and loads of a case on the
//! network, initialised in equilibrium from the power flow and integrated in time with the
//! disturbances of [`crate::power::disturbance`]. FMI-free: the plant FMU wraps this.
//!
//! - [`model`](self) assembly, initialisation and `f(x, u)`: see the `model` module docs;
//! - [`integrator`]: implicit trapezoidal rule with quasi-Newton (why: see there);
//! - [`config`]: the named configurations `none`, `avr`, `manual`, `baseline` (docs/model.md §D2).
//!
//! # Use
//! ```no_run
//! use gridfmu_models::power::case::load_case;
//! use gridfmu_models::power::disturbance::Scenario;
//! use gridfmu_models::power::plant::{Configuration, PlantConfig, simulate};
//! let case = load_case("ne39-pai").unwrap();
//! let config = PlantConfig::new(Configuration::None);
//! let run = simulate(&case, &config, &Scenario::fault_bus16(), 5.0, 0.01).unwrap();
//! println!("{} samples, terminated: {:?}", run.time.len(), run.termination);
//! ```
//!
//! # Inputs and outputs (docs/model.md §Product "Interface")
//! Inputs per generator (G1..G10 order): `Vc`, `Vs`, `dEfd`, all 0 at the operating point. `Vs` is
//! added to the output of the machine's own lead-lag PSS, if it has one. Outputs: see
//! [`PlantOutputs`]. Loss of synchronism: a generator's angle from the centre of inertia
//! `δ_COI = Σ Hᵢδᵢ / Σ Hᵢ` beyond `stability.loss_of_synchronism_deg` (default 180°), or a network or
//! integrator that no longer solves, terminates the run ([`StepReport::Terminated`]). A motor whose
//! slip exceeds [`PlantConfig::stall_slip`] (default 0.5) sets `motor_stalled`; the run goes on.
//!
//! # Measured (tests/power_plant_modes.rs, tests/power_plant_runs.rs)
//! Small-signal stability at the operating point (finite-difference Jacobian, Schur eigenvalues;
//! the double zero eigenvalue of the common angle and common speed — constant Pm, D = 0 — is left
//! out):
//!
//! | case | configuration | rightmost mode | flat-tested |
//! |---|---|---|---|
//! | `ne39-pai` | `none` | −0.100 (PSS washouts); every oscillatory mode damped | yes, 60 s |
//! | `ne39-pai` | `avr` | −0.100 | yes, 60 s |
//! | `ne39-pai` | `manual` | −0.0259 ± j9.630 (ζ = 0.0027), as the independent model of docs/model.md §D2 (−0.026 ± j9.63) | yes, 60 s |
//! | `ne39-pai` | `baseline` | −0.100 (washouts); least damped −0.183 ± j9.146 (ζ = 0.020, G4 on its ESAC1A without PSS); G2's mode −1.198 ± j7.873 (ζ = 0.150, the IEEEST's tuning target) | yes, 60 s |
//! | `ne39-paper` | `none` | **+0.243 ± j7.045** (unstable): G2's electromechanical mode (participation Δδ2 = Δω2 = 1, ΔE'q2 0.17, Δδ3 0.16, Δω3 0.14 — the pattern of the paper's Table 1, but negatively damped) | no |
//! | `ne39-paper` | `avr` | **+0.241 ± j7.035** (unstable), the same mode | no |
//! | `ne39-paper` | `baseline` | −0.100 (washouts): **stable**; least damped −0.311 ± j9.096 (ζ = 0.034, G4's), G2's mode −0.911 ± j6.350 (ζ = 0.142) | yes, 60 s |
//! | `ne39-paper` | `manual` | **+0.123** real (unstable): a monotonic motor mode (E'd, E'q of the motors at buses 20 (1.0), 4 (0.67), 8 (0.66)) — the kind of mode of the paper's +0.45, but at load-bus motors, not at G4/IM4 | no |
//!
//! With the interim motor data (50 MW terminal motors, set (a), constant torque) `ne39-paper` is
//! small-signal unstable in all three configurations (the paper's open loop is meant to be); the
//! design issue calibrates the motors. Transient behaviour of `fault-bus16` (150 ms): `ne39-pai`
//! `none`, `avr` and `baseline` ride through; `ne39-pai` `manual` loses synchronism at 2.3 s (docs/model.md
//! §D2.3: critical clearing time ≈ 0.125 s at fixed field); `ne39-paper` loses synchronism within a few
//! seconds in every configuration (`baseline`: G5 at 1.8 s). The calibrated case (25-MW terminal
//! motors) with the default motor set (b): docs/plant.md ("Measured modes", "Motor data").

pub mod config;
mod feedthrough;
mod initialisation;
pub mod integrator;
pub mod local;
mod model;

use crate::numeric::math;
use serde::Serialize;
use thiserror::Error;

pub use config::{
    Configuration, StudyGenerators, Supplementary, apply_configuration, apply_supplementary,
    conventional_pss,
};
pub use integrator::IntegratorOptions;

use super::case::{Case, CaseError, FaultDefaults, SequenceAssumptions};
use super::disturbance::{Action, ActionKind, DisturbanceError, FaultKind, Scenario, expand};
use super::network::{
    Complex64, FaultNode, FaultShunt, NetworkError, NetworkOptions, Split, driving_point_impedance,
};
use super::powerflow::PowerFlowError;
use integrator::{StepFailure, Trapezoid};
use model::Model;

/// Options of a plant.
#[derive(Debug, Clone, PartialEq)]
pub struct PlantConfig {
    /// Configuration applied to the case's excitation modes and PSSs.
    pub configuration: Configuration,
    /// Integrator options (internal step, tolerance).
    pub integrator: IntegratorOptions,
    /// Network solution options.
    pub network: NetworkOptions,
    /// Slip above which a motor counts as stalled (pu).
    pub stall_slip: f64,
    /// Designed controllers run inside the plant (configurations `vc`, `designed`, `design-b`);
    /// without them those configurations leave Vc and G2's Vs to the inputs.
    pub supplementary: Option<Supplementary>,
    /// The generators of the study's controllers (G4 and G2 by default); with
    /// [`Self::supplementary`], its generators instead (see [`Self::study_generators`]).
    pub generators: StudyGenerators,
}

impl PlantConfig {
    /// Defaults with a configuration.
    pub fn new(configuration: Configuration) -> Self {
        Self {
            configuration,
            integrator: IntegratorOptions::default(),
            network: NetworkOptions::default(),
            stall_slip: 0.5,
            supplementary: None,
            generators: StudyGenerators::default(),
        }
    }

    /// The generators the configuration puts the study's controllers on: the designed
    /// controllers' if there are any, else [`Self::generators`].
    pub fn study_generators(&self) -> StudyGenerators {
        self.supplementary
            .as_ref()
            .map_or(self.generators, Supplementary::generators)
    }
}

impl Default for PlantConfig {
    fn default() -> Self {
        Self::new(Configuration::AsCase)
    }
}

/// Errors of building or driving a plant (a physical instability is not an error: it is a
/// [`StepReport::Terminated`]).
#[derive(Debug, Error)]
pub enum PlantError {
    /// The case is invalid.
    #[error(transparent)]
    Case(#[from] CaseError),
    /// The power flow failed.
    #[error(transparent)]
    PowerFlow(#[from] PowerFlowError),
    /// The initial network could not be solved or factorised.
    #[error("network: {0}")]
    Network(#[from] NetworkError),
    /// A disturbance is invalid.
    #[error(transparent)]
    Disturbance(#[from] DisturbanceError),
    /// An in-service generator without machine data.
    #[error("generator at bus {bus}: no machine data")]
    MissingMachine {
        /// Bus.
        bus: u32,
    },
    /// A regulated machine whose operating-point field voltage lies outside its limits.
    #[error("G{generator}: Efd0 = {efd0:.3} pu lies outside exciter.efd_min..efd_max")]
    FieldVoltageOutsideLimits {
        /// Generator number.
        generator: u32,
        /// Efd0.
        efd0: f64,
    },
    /// A governor whose operating point lies outside its valve limits.
    #[error("G{generator}: Pm0 = {pm0:.3} pu lies outside governor.v_min..v_max")]
    GovernorOutsideLimits {
        /// Generator number.
        generator: u32,
        /// Pm0.
        pm0: f64,
    },
    /// A motor that cannot be initialised at its bus.
    #[error("motor at bus {bus}: {error}")]
    Motor {
        /// Bus.
        bus: u32,
        /// What went wrong.
        error: String,
    },
    /// An ESAC1A exciter that cannot hold its machine's operating point, or bad ESAC1A data.
    #[error("G{generator}: {error}")]
    Esac1a {
        /// Generator number.
        generator: u32,
        /// The device's error (names the field).
        error: crate::power::devices::esac1a::Esac1aError,
    },
    /// Bad data of the supervised voltage controller.
    #[error("G{generator}: {error}")]
    SupervisedVc {
        /// Generator number.
        generator: u32,
        /// The device's error.
        error: crate::power::devices::supervised_vc::SupervisedVcError,
    },
    /// Bad IEEEST data.
    #[error("G{generator}: {error}")]
    Ieeest {
        /// Generator number.
        generator: u32,
        /// The device's error (names the field).
        error: crate::power::devices::ieeest::IeeestError,
    },
    /// A feature the plant does not model (yet).
    #[error("not supported: {what}")]
    Unsupported {
        /// What.
        what: String,
    },
    /// `step` called at another time than the plant's.
    #[error("step starts at {got} s but the plant is at {expected} s")]
    TimeMismatch {
        /// The plant's time.
        expected: f64,
        /// The given start.
        got: f64,
    },
    /// A step size that is not positive and finite.
    #[error("invalid step size {0} s")]
    InvalidStep(f64),
    /// A vector of the wrong length.
    #[error("{what}: expected {expected} numbers, got {got}")]
    Length {
        /// What.
        what: &'static str,
        /// Expected length.
        expected: usize,
        /// Given length.
        got: usize,
    },
    /// A NaN or infinite number given to the plant.
    #[error("{what}[{index}] is not finite")]
    NonFinite {
        /// What.
        what: &'static str,
        /// Position.
        index: usize,
    },
}

/// Inputs of the plant, one entry per generator in G1..G10 order; all 0 at the operating point.
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct PlantInputs {
    /// Supplementary voltage-controller signal (mode `external_vc`) (pu).
    pub vc: Vec<f64>,
    /// Stabiliser signal added to the internal PSS (modes `avr`, `external_vc`) (pu).
    pub vs: Vec<f64>,
    /// Field-voltage deviation (mode `external_efd`) (pu).
    pub d_efd: Vec<f64>,
}

impl PlantInputs {
    /// All zero for `n` generators.
    pub fn zeros(n: usize) -> Self {
        Self {
            vc: vec![0.0; n],
            vs: vec![0.0; n],
            d_efd: vec![0.0; n],
        }
    }
}

/// One of the plant's per-generator inputs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InputKind {
    /// Supplementary voltage-controller signal Vc.
    Vc,
    /// Stabiliser signal Vs.
    Vs,
    /// Field-voltage deviation dEfd.
    DEfd,
}

impl InputKind {
    fn slot(self, u: &mut PlantInputs, g: usize) -> &mut f64 {
        match self {
            Self::Vc => &mut u.vc[g],
            Self::Vs => &mut u.vs[g],
            Self::DEfd => &mut u.d_efd[g],
        }
    }
}

/// Why a run stopped.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub enum TerminationReason {
    /// A generator's angle from the centre of inertia exceeded the threshold.
    LossOfSynchronism {
        /// Generator number.
        generator: u32,
        /// Its angle from the COI (deg).
        angle_deg: f64,
    },
    /// The network no longer solves.
    NetworkUnsolvable(String),
    /// The implicit integration did not converge (usually the system is collapsing).
    IntegratorFailed {
        /// Residual at the last iterate.
        residual: f64,
    },
    /// Restored from a saved state that was already terminated.
    Restored,
}

impl std::fmt::Display for TerminationReason {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::LossOfSynchronism {
                generator,
                angle_deg,
            } => write!(
                f,
                "G{generator} lost synchronism (rotor angle {angle_deg:.1}° from the centre of inertia)"
            ),
            Self::NetworkUnsolvable(why) => write!(f, "the network no longer solves: {why}"),
            Self::IntegratorFailed { residual } => write!(
                f,
                "the integration did not converge (residual {residual:.3e}; the system is collapsing)"
            ),
            Self::Restored => write!(f, "restored from the state of a run that had already ended"),
        }
    }
}

/// The end of a run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Termination {
    /// Time of the last accepted state (s).
    pub time: f64,
    /// Why.
    pub reason: TerminationReason,
}

/// Outcome of [`Plant::step`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub enum StepReport {
    /// Reached the end of the step.
    Completed {
        /// Time reached (s).
        time: f64,
        /// Buses of motors that stalled during this step.
        newly_stalled: Vec<u32>,
    },
    /// The run is over (loss of synchronism or a network that no longer solves); the outputs hold
    /// the last accepted (finite) state.
    Terminated(Termination),
}

/// A generator's operating point ([`Plant::generator_operating_point`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct GeneratorOperatingPoint {
    /// Generator number.
    pub generator: u32,
    /// Terminal voltage Vt0 = Vtr0 (pu).
    pub vt0: f64,
    /// Field current Ifd0 (pu; = Efd0 for the one-axis machine in steady state).
    pub ifd0: f64,
    /// Field voltage Efd0 (pu).
    pub efd0: f64,
}

/// Outputs of one generator.
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct GeneratorOutputs {
    /// Generator number.
    pub generator: u32,
    /// Rotor angle relative to the centre of inertia (rad).
    pub delta: f64,
    /// Speed (pu).
    pub omega: f64,
    /// Terminal voltage (pu).
    pub vt: f64,
    /// Transducer output (pu).
    pub vtr: f64,
    /// Field voltage (pu).
    pub efd: f64,
    /// Field current Ifd = E'q + (Xd − X'd)·Id (pu).
    pub ifd: f64,
    /// E'q (pu).
    pub eqp: f64,
    /// Active output (MW).
    pub p_mw: f64,
    /// Reactive output (Mvar).
    pub q_mvar: f64,
    /// Vtr − Vtr0 (pu).
    pub d_vtr: f64,
    /// Vt − Vt0 (pu).
    pub d_vt: f64,
    /// ω − 1 (pu).
    pub d_omega: f64,
    /// Ifd − Ifd0 (pu).
    pub d_ifd: f64,
}

/// Outputs of one motor.
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct MotorOutputs {
    /// Bus.
    pub bus: u32,
    /// Slip (pu).
    pub slip: f64,
    /// Electrical power drawn (MW).
    pub p_mw: f64,
}

/// Every output of the plant (docs/model.md §Product "Interface").
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct PlantOutputs {
    /// Time (s).
    pub time: f64,
    /// Per generator, G1..G10.
    pub generators: Vec<GeneratorOutputs>,
    /// Per motor, in bus-table order.
    pub motors: Vec<MotorOutputs>,
    /// Bus voltage magnitudes in bus-table order (pu).
    pub bus_vm: Vec<f64>,
    /// Voltage at the node of a line fault while it exists, else 0 (pu).
    pub fault_node_vm: f64,
    /// Loss of synchronism (the run is over).
    pub loss_of_synchronism: bool,
    /// Some motor has stalled.
    pub motor_stalled: bool,
}

impl PlantOutputs {
    /// Flat values in the order of [`Plant::output_names`].
    pub fn values(&self) -> Vec<f64> {
        let mut v = Vec::new();
        for g in &self.generators {
            v.extend([
                g.delta, g.omega, g.vt, g.vtr, g.efd, g.ifd, g.eqp, g.p_mw, g.q_mvar, g.d_vtr,
                g.d_vt, g.d_omega, g.d_ifd,
            ]);
        }
        for m in &self.motors {
            v.extend([m.slip, m.p_mw]);
        }
        v.extend(&self.bus_vm);
        v.push(self.fault_node_vm);
        v.push(f64::from(u8::from(self.loss_of_synchronism)));
        v.push(f64::from(u8::from(self.motor_stalled)));
        v
    }
}

/// The dynamic plant.
#[derive(Debug, Clone)]
pub struct Plant {
    case: Case,
    config: PlantConfig,
    model: Model,
    initial: Model,
    integrator: Trapezoid,
    x: Vec<f64>,
    /// Work: the state at the start of an internal step (for the retries in substeps).
    x_start: Vec<f64>,
    time: f64,
    actions: Vec<Action>,
    next_action: usize,
    scheduled: usize,
    inputs: PlantInputs,
    stalled: Vec<bool>,
    terminated: Option<Termination>,
    outputs: PlantOutputs,
    los_rad: f64,
    h_total: f64,
}

impl Plant {
    /// Build and initialise the plant of `case` under `config` (the configuration is applied to a
    /// copy of the case), at t = 0 in equilibrium.
    pub fn new(case: &Case, config: &PlantConfig) -> Result<Self, PlantError> {
        let mut case = case.clone();
        apply_configuration(&mut case, config.configuration, config.study_generators());
        if let Some(sup) = &config.supplementary {
            apply_supplementary(&mut case, config.configuration, sup);
        }
        case.validate()?;
        if !(config.integrator.step.is_finite() && config.integrator.step > 0.0) {
            return Err(PlantError::InvalidStep(config.integrator.step));
        }
        let model = Model::new(&case, config.network)?;
        let n = model.n_states;
        let x = model.x0.clone();
        let n_gen = model.gens.len();
        let n_motor = model.motors.len();
        let h_total: f64 = model.gens.iter().map(|g| g.p().h).sum();
        let mut plant = Self {
            los_rad: case.stability.loss_of_synchronism_deg.to_radians(),
            case,
            config: config.clone(),
            initial: model.clone(),
            model,
            integrator: Trapezoid::new(n, config.integrator),
            x_start: x.clone(),
            x,
            time: 0.0,
            actions: Vec::new(),
            next_action: 0,
            scheduled: 0,
            inputs: PlantInputs::zeros(n_gen),
            stalled: vec![false; n_motor],
            terminated: None,
            outputs: PlantOutputs::default(),
            h_total,
        };
        plant.refresh_outputs()?;
        Ok(plant)
    }

    /// The configured case the plant was built from.
    pub fn case(&self) -> &Case {
        &self.case
    }

    /// The options.
    pub fn config(&self) -> &PlantConfig {
        &self.config
    }

    /// Current time (s).
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Number of generators (inputs are per generator, G1..G10 order).
    pub fn generator_count(&self) -> usize {
        self.model.gens.len()
    }

    /// Generator numbers in input/output order.
    pub fn generator_numbers(&self) -> Vec<u32> {
        self.model.gens.iter().map(|g| g.number).collect()
    }

    /// The operating point of generator `number` (t = 0), the reference of its deviation outputs
    /// `dVt = Vt − Vt0` and `dIfd = Ifd − Ifd0`; `None` if there is no such generator.
    pub fn generator_operating_point(&self, number: u32) -> Option<GeneratorOperatingPoint> {
        self.initial
            .gens
            .iter()
            .find(|g| g.number == number)
            .map(|g| GeneratorOperatingPoint {
                generator: g.number,
                vt0: g.vtr0(),
                ifd0: g.ifd0(),
                efd0: g.efd0(),
            })
    }

    /// Buses of the motors in output order.
    pub fn motor_buses(&self) -> Vec<u32> {
        self.model.motors.iter().map(|m| m.bus).collect()
    }

    /// Names of the continuous states, in [`Plant::state`] order.
    pub fn state_names(&self) -> &[String] {
        &self.model.state_names
    }

    /// The continuous states.
    pub fn state(&self) -> &[f64] {
        &self.x
    }

    /// The operating-point states (t = 0).
    pub fn initial_state(&self) -> &[f64] {
        &self.model.x0
    }

    /// The power flow the plant was initialised from.
    pub fn power_flow(&self) -> &crate::power::powerflow::PowerFlowSolution {
        &self.model.pf
    }

    /// Replace the continuous states at the current time (e.g. a perturbation); the network is
    /// re-solved for the outputs.
    pub fn set_state(&mut self, x: &[f64]) -> Result<(), PlantError> {
        check_vector("state", x, self.x.len())?;
        self.x.copy_from_slice(x);
        self.integrator.invalidate();
        self.refresh_outputs()
    }

    /// Everything that defines the plant's future, as plain numbers (for FMU state save/restore):
    /// `[time, terminated (0/1), number of actions applied, number of scheduled disturbances,
    /// stalled flag per motor…, states…, integrator (f, predictor history, Jacobian and the step of
    /// its factorisation)…, network
    /// (warm flag, node count, node voltages re/im…), last inputs (Vc…, Vs…, dEfd…)]`. A plant with
    /// the same case, options and schedule restored from it continues bit for bit. The disturbances
    /// themselves are not in it: restore into a plant with the same schedule.
    pub fn full_state(&self) -> Vec<f64> {
        let mut s = vec![
            self.time,
            f64::from(u8::from(self.terminated.is_some())),
            self.next_action as f64,
            self.scheduled as f64,
        ];
        s.extend(self.stalled.iter().map(|&b| f64::from(u8::from(b))));
        s.extend(&self.x);
        self.integrator.save(&mut s);
        let nodes = self.model.node_count();
        s.push(f64::from(u8::from(self.model.solver.is_warm())));
        s.push(nodes as f64);
        // A fixed number of voltage slots (buses + every split node the schedule can create), so
        // that the saved state has the same length at every instant.
        for k in 0..self.node_capacity() {
            let v = if k < nodes {
                self.model.v[k]
            } else {
                Complex64::new(0.0, 0.0)
            };
            s.push(v.re);
            s.push(v.im);
        }
        s.extend(&self.inputs.vc);
        s.extend(&self.inputs.vs);
        s.extend(&self.inputs.d_efd);
        for c in self.model.gens.iter().filter_map(|g| g.svc.as_ref()) {
            c.save(&mut s);
        }
        s
    }

    /// Buses plus one node per line fault of the schedule (the most nodes the network can have).
    fn node_capacity(&self) -> usize {
        let splits = self
            .actions
            .iter()
            .filter(|a| matches!(a.kind, ActionKind::ApplyFault { split: Some(_), .. }))
            .count();
        self.model.network.n_bus() + splits
    }

    /// Restore a [`Plant::full_state`].
    pub fn set_full_state(&mut self, s: &[f64]) -> Result<(), PlantError> {
        let m = self.stalled.len();
        let n = self.x.len();
        let bad = |got: usize| PlantError::Length {
            what: "full state",
            expected: 4 + m + n,
            got,
        };
        let g = self.inputs.vc.len();
        let capacity = self.node_capacity();
        let total =
            4 + m + n + Trapezoid::saved_len(n) + 2 + 2 * capacity + 3 * g + self.sampled_len();
        if s.len() != total {
            return Err(PlantError::Length {
                what: "full state",
                expected: total,
                got: s.len(),
            });
        }
        if let Some(index) = s.iter().position(|v| !v.is_finite()) {
            return Err(PlantError::NonFinite {
                what: "full state",
                index,
            });
        }
        let applied = s[2] as usize;
        if applied > self.actions.len() || s[3] as usize != self.scheduled {
            return Err(PlantError::Length {
                what: "full state (schedule differs)",
                expected: self.actions.len(),
                got: applied,
            });
        }
        // Replay the applied actions on the initial model; on any failure the plant is unchanged.
        let saved_model = std::mem::replace(&mut self.model, self.initial.clone());
        let saved_next = std::mem::replace(&mut self.next_action, 0);
        let mut replay = Ok(());
        while self.next_action < applied && replay.is_ok() {
            let a = self.actions[self.next_action];
            self.next_action += 1;
            replay = self.apply(a);
        }
        let mut model = std::mem::replace(&mut self.model, saved_model);
        let nodes_ok = s[4 + m + n + Trapezoid::saved_len(n) + 1] as usize
            == model.topology.node_count(model.network.n_bus());
        if let Err(e) = replay.and_then(|()| model.rebuild()) {
            self.next_action = saved_next;
            return Err(PlantError::Network(e));
        }
        if !nodes_ok {
            self.next_action = saved_next;
            return Err(bad(s.len()));
        }
        let mut pos = 4 + m + n;
        let used = self
            .integrator
            .restore(&s[pos..])
            .ok_or_else(|| bad(s.len()))?;
        pos += used;
        let (warm, nodes) = match s.get(pos..pos + 2) {
            Some(&[w, k]) => (w != 0.0, k as usize),
            _ => return Err(bad(s.len())),
        };
        pos += 2;
        debug_assert_eq!(nodes, model.node_count());
        for k in 0..nodes {
            model.v[k] = Complex64::new(s[pos + 2 * k], s[pos + 2 * k + 1]);
        }
        pos += 2 * capacity;
        model.solver.set_warm(warm);
        let mut at = pos + 3 * g;
        for c in model.gens.iter_mut().filter_map(|u| u.svc.as_mut()) {
            let k = c.saved_len();
            if c.restore(&s[at..at + k]).is_err() {
                self.next_action = saved_next;
                return Err(bad(s.len()));
            }
            at += k;
        }
        self.model = model;
        self.inputs.vc.copy_from_slice(&s[pos..pos + g]);
        self.inputs.vs.copy_from_slice(&s[pos + g..pos + 2 * g]);
        self.inputs
            .d_efd
            .copy_from_slice(&s[pos + 2 * g..pos + 3 * g]);
        self.time = s[0];
        for (k, flag) in self.stalled.iter_mut().enumerate() {
            *flag = s[4 + k] != 0.0;
        }
        self.x.copy_from_slice(&s[4 + m..4 + m + n]);
        self.terminated = (s[1] != 0.0).then_some(Termination {
            time: s[0],
            reason: TerminationReason::Restored,
        });
        // The saved voltages are those of the saved outputs: fill the outputs without re-solving,
        // so the network's warm start continues from exactly the same numbers.
        self.fill_outputs();
        Ok(())
    }

    /// Add disturbances (all must lie at or after the current time).
    pub fn schedule(&mut self, scenario: &Scenario) -> Result<(), PlantError> {
        let mut new = expand(
            &scenario.disturbances,
            &self.model.network,
            self.time,
            self.scheduled,
        )?;
        self.scheduled += scenario.disturbances.len();
        let mut rest = self.actions.split_off(self.next_action);
        rest.append(&mut new);
        rest.sort_by(|a, b| a.time.total_cmp(&b.time));
        self.actions.append(&mut rest);
        Ok(())
    }

    /// The outputs at the current time.
    pub fn outputs(&self) -> &PlantOutputs {
        &self.outputs
    }

    /// Names of [`PlantOutputs::values`] (docs/model.md §Product names).
    pub fn output_names(&self) -> Vec<String> {
        let mut names = Vec::new();
        for g in &self.model.gens {
            for s in [
                "delta", "omega", "Vt", "Vtr", "Efd", "Ifd", "Eqp", "P", "Q", "dVtr", "dVt",
                "dOmega", "dIfd",
            ] {
                names.push(format!("G{}.{s}", g.number));
            }
        }
        for m in &self.model.motors {
            names.push(format!("IM{}.slip", m.bus));
            names.push(format!("IM{}.P", m.bus));
        }
        for b in &self.model.network.bus_numbers {
            names.push(format!("Bus{b}.Vm"));
        }
        names.push("BusF.Vm".to_string());
        names.push("lossOfSynchronism".to_string());
        names.push("motorStalled".to_string());
        names
    }

    /// The termination, if the run is over.
    pub fn termination(&self) -> Option<&Termination> {
        self.terminated.as_ref()
    }

    /// Evaluations of f and Jacobians so far (for benchmarks).
    pub fn counters(&self) -> (usize, usize) {
        (self.integrator.evaluations, self.integrator.jacobians)
    }

    /// Linear solves of the network so far (for benchmarks).
    pub fn network_solves(&self) -> usize {
        self.model.linear_solves
    }

    /// `dx/dt` at the current state and inputs.
    pub fn derivatives(&mut self) -> Result<Vec<f64>, PlantError> {
        let mut dx = vec![0.0; self.x.len()];
        self.model.rhs(&self.x, &self.inputs, &mut dx)?;
        Ok(dx)
    }

    /// Central finite-difference Jacobian ∂f/∂x at the current state and inputs (for modal
    /// analysis), perturbation `eps·max(1, |x_j|)`, closed with the continuous-time linear part
    /// of every sampled controller (their states after the plant's, named by
    /// [`Plant::linear_state_names`]): `[[J + b·Dc·e_Vtrᵀ, b·Ccᵀ], [Bc·e_Vtrᵀ, Ac]]`, b = ∂f/∂Vc.
    pub fn linearise(&mut self, eps: f64) -> Result<nalgebra::DMatrix<f64>, PlantError> {
        let j = self.plant_jacobian(eps)?;
        let sampled: Vec<(usize, usize, crate::numeric::lti::StateSpace)> = self
            .model
            .gens
            .iter()
            .enumerate()
            .filter_map(|(i, g)| {
                g.svc
                    .as_ref()
                    .map(|c| (i, g.exciter.offset, c.params().linear()))
            })
            .collect();
        if sampled.is_empty() {
            return Ok(j);
        }
        let n = self.x.len();
        let total = n + sampled.iter().map(|(_, _, s)| s.order()).sum::<usize>();
        let mut big = nalgebra::DMatrix::zeros(total, total);
        big.view_mut((0, 0), (n, n)).copy_from(&j);
        let mut at = n;
        for (gi, vtr, sys) in sampled {
            let b = nalgebra::DVector::from_vec(self.input_column(InputKind::Vc, gi, eps)?);
            let k = sys.order();
            for r in 0..n {
                big[(r, vtr)] += b[r] * sys.d;
                for q in 0..k {
                    big[(r, at + q)] = b[r] * sys.c[q];
                }
            }
            for q in 0..k {
                big[(at + q, vtr)] = sys.b[q];
                for p in 0..k {
                    big[(at + q, at + p)] = sys.a[(q, p)];
                }
            }
            at += k;
        }
        Ok(big)
    }

    /// The names of the states of [`Plant::linearise`]: the plant's, then each sampled
    /// controller's (`G4.svc.x1`, …).
    pub fn linear_state_names(&self) -> Vec<String> {
        let mut names = self.model.state_names.clone();
        for g in &self.model.gens {
            if let Some(c) = &g.svc {
                names.extend((1..=c.params().order()).map(|k| format!("G{}.svc.x{k}", g.number)));
            }
        }
        names
    }

    /// ∂f/∂x of the plant's own states (sampled controllers' outputs held).
    fn plant_jacobian(&mut self, eps: f64) -> Result<nalgebra::DMatrix<f64>, PlantError> {
        let n = self.x.len();
        let mut j = nalgebra::DMatrix::zeros(n, n);
        let mut x = self.x.clone();
        let (mut fp, mut fm) = (vec![0.0; n], vec![0.0; n]);
        for c in 0..n {
            let e = eps * x[c].abs().max(1.0);
            x[c] = self.x[c] + e;
            self.model.rhs(&x, &self.inputs, &mut fp)?;
            x[c] = self.x[c] - e;
            self.model.rhs(&x, &self.inputs, &mut fm)?;
            x[c] = self.x[c];
            for r in 0..n {
                j[(r, c)] = (fp[r] - fm[r]) / (2.0 * e);
            }
        }
        Ok(j)
    }

    /// Central finite-difference column ∂f/∂u of one input of generator index `gen` (G1 = 0) at
    /// the current state and inputs, perturbation `eps` (pu).
    pub fn input_column(
        &mut self,
        input: InputKind,
        g: usize,
        eps: f64,
    ) -> Result<Vec<f64>, PlantError> {
        let n = self.x.len();
        if g >= self.inputs.vc.len() {
            return Err(PlantError::Unsupported {
                what: format!(
                    "input column: generator index {g} out of range (0..{})",
                    self.inputs.vc.len()
                ),
            });
        }
        let (mut up, mut um) = (self.inputs.clone(), self.inputs.clone());
        *input.slot(&mut up, g) += eps;
        *input.slot(&mut um, g) -= eps;
        let (mut fp, mut fm) = (vec![0.0; n], vec![0.0; n]);
        self.model.rhs(&self.x, &up, &mut fp)?;
        self.model.rhs(&self.x, &um, &mut fm)?;
        Ok(fp
            .iter()
            .zip(&fm)
            .map(|(a, b)| (a - b) / (2.0 * eps))
            .collect())
    }

    /// Advance from `t` (must be the plant's time) exactly to `t + h` with `inputs` held, in
    /// internal steps of at most `config.integrator.step` that land on every event time.
    pub fn step(&mut self, t: f64, h: f64, inputs: &PlantInputs) -> Result<StepReport, PlantError> {
        if (t - self.time).abs() > 1e-9 * t.abs().max(1.0) {
            return Err(PlantError::TimeMismatch {
                expected: self.time,
                got: t,
            });
        }
        if !(h.is_finite() && h > 0.0) {
            return Err(PlantError::InvalidStep(h));
        }
        let n_gen = self.model.gens.len();
        check_vector("inputs.vc", &inputs.vc, n_gen)?;
        check_vector("inputs.vs", &inputs.vs, n_gen)?;
        check_vector("inputs.d_efd", &inputs.d_efd, n_gen)?;
        if let Some(term) = &self.terminated {
            return Ok(StepReport::Terminated(term.clone()));
        }
        if *inputs != self.inputs {
            self.inputs.clone_from(inputs);
            self.integrator.f_valid = false;
        }
        let t_end = self.time + h;
        let h_int = self.config.integrator.step;
        let eps = 1e-10 * t_end.abs().max(1.0);
        let mut newly_stalled = Vec::new();
        loop {
            if let Some(term) = self.apply_due_actions(eps) {
                return Ok(self.terminate(term));
            }
            if self.time >= t_end - eps {
                break;
            }
            let mut t_next = (self.time + h_int).min(t_end);
            if t_end - t_next < 1e-6 * h_int {
                t_next = t_end;
            }
            if let Some(a) = self.actions.get(self.next_action) {
                if a.time < t_next - eps {
                    t_next = a.time;
                }
            }
            let dt = t_next - self.time;
            self.step_sampled(dt);
            match self.advance(dt) {
                Ok(()) => {}
                Err(failure) => {
                    let reason = match failure {
                        StepFailure::Rhs(e) => TerminationReason::NetworkUnsolvable(e.to_string()),
                        StepFailure::NotConverged { residual } => {
                            TerminationReason::IntegratorFailed { residual }
                        }
                    };
                    let term = Termination {
                        time: self.time,
                        reason,
                    };
                    return Ok(self.terminate(term));
                }
            }
            self.time = t_next;
            if let Some(term) = self.check_synchronism() {
                return Ok(self.terminate(term));
            }
            self.check_stall(&mut newly_stalled);
        }
        self.time = t_end;
        if let Err(e) = self.refresh_outputs() {
            let term = Termination {
                time: self.time,
                reason: TerminationReason::NetworkUnsolvable(e.to_string()),
            };
            return Ok(self.terminate(term));
        }
        Ok(StepReport::Completed {
            time: self.time,
            newly_stalled,
        })
    }

    /// Step the sampled devices (the supervised voltage controllers) over the internal step `dt`
    /// from the present state: their outputs are held over it, as a co-simulation master holds a
    /// controller FMU's (Gauss–Seidel, controller first).
    fn step_sampled(&mut self, dt: f64) {
        for g in &mut self.model.gens {
            let vtr0 = g.vtr0();
            let vtr = self.x[g.exciter.offset];
            if let Some(c) = &mut g.svc {
                let before = c.last_output();
                if c.step(dt, vtr - vtr0).to_bits() != before.to_bits() {
                    self.integrator.f_valid = false;
                }
            }
        }
    }

    /// The sampled controllers' states, in generator order (for the full state).
    fn sampled_len(&self) -> usize {
        self.model
            .gens
            .iter()
            .filter_map(|g| g.svc.as_ref())
            .map(|c| c.saved_len())
            .sum()
    }

    /// One internal step of `dt`; if the iteration does not converge, the same interval again in
    /// 2, 4, 8 and then 16 equal substeps from the same state (with a fresh Jacobian), before
    /// giving up. The iteration fails when a limiter's kink is crossed within one step (an
    /// ESAC1A's regulator swinging from one limit to the other at a fault clearing); shorter steps
    /// resolve the crossing. Deterministic: the sequence of attempts is fixed.
    fn advance(&mut self, dt: f64) -> Result<(), StepFailure<PlantError>> {
        let mut x_start = std::mem::take(&mut self.x_start);
        x_start.clone_from(&self.x);
        let result = self.advance_from(dt, &x_start);
        self.x_start = x_start;
        result
    }

    fn advance_from(&mut self, dt: f64, x_start: &[f64]) -> Result<(), StepFailure<PlantError>> {
        let mut failure = {
            let (model, inputs) = (&mut self.model, &self.inputs);
            let mut f = |x: &[f64], dx: &mut [f64]| model.rhs(x, inputs, dx);
            match self.integrator.step(&mut self.x, dt, &mut f) {
                Ok(()) => return Ok(()),
                Err(e @ StepFailure::Rhs(_)) => return Err(e),
                Err(e) => e,
            }
        };
        for pieces in [2_u32, 4, 8, 16] {
            self.x.copy_from_slice(x_start);
            self.integrator.invalidate();
            let h = dt / f64::from(pieces);
            let (model, inputs) = (&mut self.model, &self.inputs);
            let mut f = |x: &[f64], dx: &mut [f64]| model.rhs(x, inputs, dx);
            match (0..pieces).try_for_each(|_| self.integrator.step(&mut self.x, h, &mut f)) {
                Ok(()) => return Ok(()),
                Err(e @ StepFailure::Rhs(_)) => return Err(e),
                Err(e) => failure = e,
            }
        }
        self.x.copy_from_slice(x_start);
        Err(failure)
    }

    fn terminate(&mut self, term: Termination) -> StepReport {
        self.terminated = Some(term.clone());
        // Outputs keep the last accepted state; the flag says why.
        let _ = self.refresh_outputs();
        self.outputs.loss_of_synchronism = true;
        StepReport::Terminated(term)
    }

    /// Apply every action due at the current time; a network that cannot be factorised ends the run.
    fn apply_due_actions(&mut self, eps: f64) -> Option<Termination> {
        let mut changed = false;
        while let Some(&a) = self.actions.get(self.next_action) {
            if a.time > self.time + eps {
                break;
            }
            self.next_action += 1;
            if let Err(e) = self.apply(a) {
                return Some(Termination {
                    time: self.time,
                    reason: TerminationReason::NetworkUnsolvable(e.to_string()),
                });
            }
            changed = true;
        }
        if changed {
            if let Err(e) = self.model.rebuild() {
                return Some(Termination {
                    time: self.time,
                    reason: TerminationReason::NetworkUnsolvable(e.to_string()),
                });
            }
            self.integrator.invalidate();
        }
        None
    }

    /// Change the network for one action (the caller refactors).
    fn apply(&mut self, a: Action) -> Result<(), NetworkError> {
        let m = &mut self.model;
        match a.kind {
            ActionKind::ApplyFault { bus, split, fault } => {
                let node = match (bus, split) {
                    (Some(k), _) => FaultNode::Bus(k),
                    (None, Some((branch, fraction))) => {
                        m.topology.splits.push(Split {
                            branch,
                            fraction,
                            id: a.id,
                        });
                        FaultNode::Split(a.id)
                    }
                    (None, None) => return Ok(()),
                };
                let y = fault_admittance(m, node, fault, &self.case.faults, &self.case.sequence)?;
                m.topology.shunts.push(FaultShunt { node, y, id: a.id });
            }
            ActionKind::RemoveFault => remove_fault(m, a.id),
            ActionKind::RemoveFaultAndTrip { branch } => {
                remove_fault(m, a.id);
                m.topology.tripped.push(branch);
            }
            ActionKind::Trip { branch } => m.topology.tripped.push(branch),
            ActionKind::ScaleLoad { bus, factor } => {
                for l in m.loads.iter_mut().filter(|l| l.node == bus) {
                    l.scale *= factor;
                }
                for mo in m.motors.iter_mut().filter(|mo| mo.node == bus) {
                    mo.base_pu *= factor;
                }
            }
        }
        Ok(())
    }

    fn coi(&self) -> f64 {
        self.model
            .gens
            .iter()
            .map(|g| g.p().h * self.x[g.offset])
            .sum::<f64>()
            / self.h_total
    }

    fn check_synchronism(&self) -> Option<Termination> {
        if self.x.iter().any(|v| !v.is_finite()) {
            return Some(Termination {
                time: self.time,
                reason: TerminationReason::IntegratorFailed {
                    residual: f64::INFINITY,
                },
            });
        }
        let coi = self.coi();
        self.model.gens.iter().find_map(|g| {
            let angle = self.x[g.offset] - coi;
            (angle.abs() > self.los_rad).then(|| Termination {
                time: self.time,
                reason: TerminationReason::LossOfSynchronism {
                    generator: g.number,
                    angle_deg: angle.to_degrees(),
                },
            })
        })
    }

    fn check_stall(&mut self, newly: &mut Vec<u32>) {
        for (k, m) in self.model.motors.iter().enumerate() {
            if !self.stalled[k] && self.x[m.motor.offset + 2] > self.config.stall_slip {
                self.stalled[k] = true;
                newly.push(m.bus);
            }
        }
    }

    /// Solve the network at the current state and fill the outputs.
    fn refresh_outputs(&mut self) -> Result<(), PlantError> {
        self.model.solve_network(&self.x)?;
        self.model.expand_voltages();
        self.fill_outputs();
        Ok(())
    }

    /// Fill the outputs from the states and the node voltages of the last network solution.
    fn fill_outputs(&mut self) {
        let coi = self.coi();
        let base = self.model.base_mva;
        let gens = self
            .model
            .gens
            .iter()
            .enumerate()
            .map(|(i, g)| {
                let s = model::gen_signals(g, &self.x, &self.model.v, &self.inputs, i);
                let o = g.offset;
                let ifd = s.ifd;
                GeneratorOutputs {
                    generator: g.number,
                    delta: self.x[o] - coi,
                    omega: self.x[o + 1],
                    vt: s.vt,
                    vtr: self.x[g.exciter.offset],
                    efd: s.efd,
                    ifd,
                    eqp: self.x[o + 2],
                    p_mw: s.p * base,
                    q_mvar: s.q * base,
                    d_vtr: self.x[g.exciter.offset] - g.vtr0(),
                    d_vt: s.vt - g.vtr0(),
                    d_omega: self.x[o + 1] - 1.0,
                    d_ifd: ifd - g.ifd0(),
                }
            })
            .collect();
        let motors = self
            .model
            .motors
            .iter()
            .map(|m| {
                let v = self.model.v[m.node];
                let o = m.motor.offset;
                let e = Complex64::new(self.x[o], self.x[o + 1]);
                let i = (v - e) * m.y_motor;
                MotorOutputs {
                    bus: m.bus,
                    slip: self.x[o + 2],
                    p_mw: (v * i.conj()).re * m.base_pu * base,
                }
            })
            .collect();
        let n_bus = self.model.network.n_bus();
        let fault_node_vm = if self.model.node_count() > n_bus {
            math::abs(self.model.v[n_bus])
        } else {
            0.0
        };
        self.outputs = PlantOutputs {
            time: self.time,
            generators: gens,
            motors,
            bus_vm: self.model.v[..n_bus].iter().map(math::abs).collect(),
            fault_node_vm,
            loss_of_synchronism: self.terminated.is_some(),
            motor_stalled: self.stalled.iter().any(|&s| s),
        };
    }
}

/// Admittance of the fault shunt at `node` (docs/model.md §D5): 1/Zf for a 3-phase fault;
/// 1/(Z2 ∥ (Z0 + 3Zf)) for a 2-line-to-ground fault, with Z2, Z0 the driving-point impedances of
/// the negative- and zero-sequence networks of the current topology (split included).
fn fault_admittance(
    m: &Model,
    node: FaultNode,
    fault: FaultKind,
    defaults: &FaultDefaults,
    seq: &SequenceAssumptions,
) -> Result<Complex64, NetworkError> {
    let one = Complex64::new(1.0, 0.0);
    match fault {
        FaultKind::ThreePhase => {
            let z = defaults.three_phase_impedance;
            Ok(one / Complex64::new(z.r, z.x))
        }
        FaultKind::TwoLineToGround => {
            let n_bus = m.network.n_bus();
            let k = m
                .topology
                .node_of(node, n_bus)
                .ok_or(NetworkError::Singular)?;
            let z2 = driving_point_impedance(model::negative_sequence(m), k)?;
            let z0 = driving_point_impedance(model::zero_sequence(m, seq), k)?;
            let zf = Complex64::new(defaults.unbalanced_zf.r, defaults.unbalanced_zf.x);
            let z0f = z0 + zf * 3.0;
            let zsh = z2 * z0f / (z2 + z0f);
            Ok(one / zsh)
        }
    }
}

fn remove_fault(m: &mut Model, id: usize) {
    m.topology.shunts.retain(|s| s.id != id);
    m.topology.splits.retain(|s| s.id != id);
}

fn check_vector(what: &'static str, v: &[f64], expected: usize) -> Result<(), PlantError> {
    if v.len() != expected {
        return Err(PlantError::Length {
            what,
            expected,
            got: v.len(),
        });
    }
    match v.iter().position(|x| !x.is_finite()) {
        Some(index) => Err(PlantError::NonFinite { what, index }),
        None => Ok(()),
    }
}

/// A recorded run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TimeSeries {
    /// Output names (columns).
    pub names: Vec<String>,
    /// Sample times (s).
    pub time: Vec<f64>,
    /// One row of output values per sample.
    pub values: Vec<Vec<f64>>,
    /// Set when the run ended early.
    pub termination: Option<Termination>,
    /// Buses of the motors that stalled, with the sample time at which it was seen.
    pub stalls: Vec<(f64, u32)>,
}

impl TimeSeries {
    /// The column of an output, if it exists.
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        let k = self.names.iter().position(|n| n == name)?;
        Some(self.values.iter().map(|row| row[k]).collect())
    }
}

/// Run `scenario` on `case` under `config` to `stop` (s), sampling the outputs every `dt` (s) (the
/// last sample at `stop`); stops early, with [`TimeSeries::termination`] set, on loss of
/// synchronism.
pub fn simulate(
    case: &Case,
    config: &PlantConfig,
    scenario: &Scenario,
    stop: f64,
    dt: f64,
) -> Result<TimeSeries, PlantError> {
    if !(dt.is_finite() && dt > 0.0) {
        return Err(PlantError::InvalidStep(dt));
    }
    if !(stop.is_finite() && stop >= 0.0) {
        return Err(PlantError::InvalidStep(stop));
    }
    let mut plant = Plant::new(case, config)?;
    plant.schedule(scenario)?;
    let inputs = PlantInputs::zeros(plant.generator_count());
    let mut series = TimeSeries {
        names: plant.output_names(),
        time: vec![0.0],
        values: vec![plant.outputs().values()],
        termination: None,
        stalls: Vec::new(),
    };
    let steps = (stop / dt - 1e-9).ceil().max(0.0) as usize;
    for k in 0..steps {
        let t = plant.time();
        let t_next = ((k + 1) as f64 * dt).min(stop);
        match plant.step(t, t_next - t, &inputs)? {
            StepReport::Completed {
                time,
                newly_stalled,
            } => {
                series
                    .stalls
                    .extend(newly_stalled.into_iter().map(|b| (time, b)));
                series.time.push(time);
                series.values.push(plant.outputs().values());
            }
            StepReport::Terminated(term) => {
                series.time.push(term.time);
                series.values.push(plant.outputs().values());
                series.termination = Some(term);
                break;
            }
        }
    }
    Ok(series)
}
