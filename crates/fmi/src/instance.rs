//! The generic FMU instance: the FMI 2.0 co-simulation state machine around a [`Model`],
//! value-reference validation, and FMU states. Safe Rust; the C boundary is in `export` (FMI
//! 2.0) and `fmi3::export` (FMI 3.0, whose co-simulation state machine without event mode maps
//! onto this one: Instantiated, InitializationMode, StepMode = StepComplete, Terminated, and the
//! error states). Messages name the function of the instance's FMI version.

use std::collections::HashSet;
use std::sync::Arc;

use super::logging::{Category, Logger};
use super::model::{Messages, Model, ModelBundle, Severity, StepOutcome};
use super::state::SavedState;
use super::types::Fmi2Status;
use super::variables::{Causality, ModelInfo, Values, VarType, Variability, VariableTable};

/// The phases of the co-simulation state machine (FMI 2.0 standard, section 4.2.4).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    /// After fmi2Instantiate or fmi2Reset.
    Instantiated,
    /// Between Enter- and ExitInitializationMode.
    InitializationMode,
    /// Ready for the next step.
    StepComplete,
    /// An asynchronous step runs (never: steps are synchronous).
    StepInProgress,
    /// A step returned fmi2Discard.
    StepFailed,
    /// A step was cancelled (never).
    StepCanceled,
    /// After fmi2Terminate.
    Terminated,
    /// A call failed with fmi2Error.
    Error,
    /// A call failed with fmi2Fatal: only fmi2FreeInstance is allowed.
    Fatal,
}

impl Phase {
    /// Code in serialised states.
    pub fn code(self) -> u8 {
        self as u8
    }
    /// From a code.
    pub fn from_code(c: u8) -> Option<Self> {
        use Phase::*;
        [
            Instantiated,
            InitializationMode,
            StepComplete,
            StepInProgress,
            StepFailed,
            StepCanceled,
            Terminated,
            Error,
            Fatal,
        ]
        .get(c as usize)
        .copied()
    }
}

/// Families of FMI functions that share a row of the state table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Op {
    /// fmi2SetDebugLogging
    SetDebugLogging,
    /// fmi2SetupExperiment
    SetupExperiment,
    /// fmi2EnterInitializationMode
    EnterInitializationMode,
    /// fmi2ExitInitializationMode
    ExitInitializationMode,
    /// fmi2Terminate
    Terminate,
    /// fmi2Reset
    Reset,
    /// fmi2Get{Real,Integer,Boolean,String}, fmi2GetDirectionalDerivative
    Get,
    /// fmi2Set{Real,Integer,Boolean,String}
    Set,
    /// fmi2GetFMUstate and the other FMU-state functions
    FmuState,
    /// fmi2SetRealInputDerivatives
    SetInputDerivatives,
    /// fmi2GetRealOutputDerivatives
    GetOutputDerivatives,
    /// fmi2DoStep
    DoStep,
    /// fmi2CancelStep
    CancelStep,
    /// fmi2Get*Status
    GetStatus,
}

/// Whether `op` may be called in `phase` (the table of docs/model.md §F, after the Reference FMUs).
/// FMI 3.0 differs in two rows: it lets a host read the start values in Instantiated (§2.3.3),
/// and it has no StepFailed state: a step that returned fmi3Discard leaves the FMU in Step Mode
/// (§2.2.4: "the FMU is in the same state as before the call"), where inputs and tunable
/// parameters may be set and a step called (which, the model having stopped, is discarded
/// again: [`Instance::do_step`]). The third difference, an fmi3Error terminating the instance,
/// is [`Instance::after_error`].
pub fn allowed(op: Op, phase: Phase, version: FmiVersion) -> bool {
    use Op as O;
    use Phase as P;
    if phase == P::Fatal {
        return false;
    }
    match op {
        O::SetDebugLogging | O::Reset | O::FmuState => true,
        O::SetupExperiment | O::EnterInitializationMode => phase == P::Instantiated,
        O::ExitInitializationMode => phase == P::InitializationMode,
        O::Terminate => matches!(phase, P::StepComplete | P::StepFailed),
        O::Get if version == FmiVersion::Fmi3 && phase == P::Instantiated => true,
        O::Get => matches!(
            phase,
            P::InitializationMode
                | P::StepComplete
                | P::StepFailed
                | P::StepCanceled
                | P::Terminated
                | P::Error
        ),
        O::Set if version == FmiVersion::Fmi3 && phase == P::StepFailed => true,
        O::Set | O::SetInputDerivatives => matches!(
            phase,
            P::Instantiated | P::InitializationMode | P::StepComplete
        ),
        O::GetOutputDerivatives => matches!(
            phase,
            P::StepComplete | P::StepFailed | P::StepCanceled | P::Terminated | P::Error
        ),
        O::DoStep if version == FmiVersion::Fmi3 => {
            matches!(phase, P::StepComplete | P::StepFailed)
        }
        O::DoStep => phase == P::StepComplete,
        O::CancelStep => phase == P::StepInProgress,
        O::GetStatus => matches!(
            phase,
            P::StepComplete | P::StepInProgress | P::StepFailed | P::Terminated
        ),
    }
}

/// The FMI version an instance was made by (its messages name that version's functions).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FmiVersion {
    /// FMI 2.0: `fmi2DoStep`, …
    Fmi2,
    /// FMI 3.0: `fmi3DoStep`, …
    Fmi3,
}

/// Relative tolerance on communication-point continuity.
const TIME_TOL: f64 = 1e-9;

/// One FMU instance.
pub struct Instance {
    /// Facts of the FMU.
    pub info: Arc<ModelInfo>,
    /// Its variables.
    pub table: Arc<VariableTable>,
    guid: String,
    model: Box<dyn Model>,
    /// Current values of all variables.
    pub values: Values,
    /// The logger.
    pub logger: Logger,
    phase: Phase,
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    last_successful_time: f64,
    terminated: bool,
    outputs_stale: bool,
    /// FMU states handed out and not yet freed (addresses), so foreign pointers are refused.
    pub states: HashSet<usize>,
    /// Backing store for strings returned by fmi2GetString (valid until the next call).
    pub string_buf: Vec<std::ffi::CString>,
    version: FmiVersion,
    early_return_allowed: bool,
}

/// The result of an instance call: a status, with the message already logged.
pub type CallResult<T = ()> = Result<T, Fmi2Status>;

impl Instance {
    /// Wrap a model bundle.
    pub fn new(bundle: ModelBundle, logger: Logger) -> Self {
        let guid = bundle.guid();
        let values = bundle.table.initial_values();
        Self {
            info: bundle.info,
            table: bundle.table,
            guid,
            model: bundle.model,
            values,
            logger,
            phase: Phase::Instantiated,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            last_successful_time: 0.0,
            terminated: false,
            outputs_stale: true,
            states: HashSet::new(),
            string_buf: Vec::new(),
            version: FmiVersion::Fmi2,
            early_return_allowed: false,
        }
    }

    /// Wrap a model bundle for an FMI 3.0 host, which says in `fmi3InstantiateCoSimulation`
    /// whether a step may return before its end (`earlyReturnAllowed`).
    pub fn new_fmi3(bundle: ModelBundle, logger: Logger, early_return_allowed: bool) -> Self {
        Self {
            version: FmiVersion::Fmi3,
            early_return_allowed,
            ..Self::new(bundle, logger)
        }
    }

    /// Whether the FMI 3.0 host allowed steps to return early (false for FMI 2.0).
    pub fn early_return_allowed(&self) -> bool {
        self.early_return_allowed
    }

    /// What a call that returned fmi2Error/fmi3Error leaves behind. FMI 2.0 keeps the state
    /// the call found (or the Error state the call set); FMI 3.0 (§2.3.1, super state FMU
    /// State Settable: "If any function … returns fmi3Error, the FMU enters state
    /// Terminated") terminates the instance, from which fmi3Get*, the FMU-state functions,
    /// fmi3Reset and fmi3FreeInstance remain.
    pub fn after_error(&mut self) {
        if self.version == FmiVersion::Fmi3 && self.phase != Phase::Fatal {
            self.phase = Phase::Terminated;
        }
    }

    /// The FMI version of this instance.
    pub fn version(&self) -> FmiVersion {
        self.version
    }

    /// The name of `func` (an FMI 2.0 name, `fmi2DoStep`) in this instance's version:
    /// `fmi3DoStep`, `fmi3GetFMUState`, and fmi2SetupExperiment's part of
    /// `fmi3EnterInitializationMode`. Names of other versions are left as they are.
    pub fn func_name<'a>(&self, func: &'a str) -> std::borrow::Cow<'a, str> {
        match (self.version, func.strip_prefix("fmi2")) {
            (FmiVersion::Fmi3, Some(rest)) => {
                let rest = match rest {
                    "SetupExperiment" => "EnterInitializationMode".to_string(),
                    r => r
                        .replace("FMUstate", "FMUState")
                        .replace("DeSerialize", "Deserialize"),
                };
                format!("fmi3{rest}").into()
            }
            _ => func.into(),
        }
    }

    /// The current phase.
    pub fn phase(&self) -> Phase {
        self.phase
    }

    /// The current time (s).
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Fail with fmi2Error and a message.
    pub fn fail<T>(&self, func: &str, msg: &str) -> CallResult<T> {
        self.logger
            .error(&format!("{}: {msg}", self.func_name(func)));
        Err(Fmi2Status::Error)
    }

    /// Check the state table; log "<function>: Illegal call sequence." otherwise.
    pub fn check(&self, func: &str, op: Op) -> CallResult {
        if allowed(op, self.phase, self.version) {
            Ok(())
        } else {
            let status = if self.phase == Phase::Fatal {
                Fmi2Status::Fatal
            } else {
                Fmi2Status::Error
            };
            self.logger.log(
                status,
                Category::Error,
                &format!("{}: Illegal call sequence.", self.func_name(func)),
            );
            Err(status)
        }
    }

    /// Mark the instance as having failed fatally (a caught panic).
    pub fn set_fatal(&mut self) {
        self.phase = Phase::Fatal;
    }

    fn forward(&self, msgs: Messages) -> Fmi2Status {
        let mut status = Fmi2Status::Ok;
        for (sev, m) in msgs.0 {
            match sev {
                Severity::Event => self.logger.log(Fmi2Status::Ok, Category::Events, &m),
                Severity::Warning => {
                    self.logger.log(Fmi2Status::Warning, Category::Warning, &m);
                    status = Fmi2Status::Warning;
                }
            }
        }
        status
    }

    /// fmi2SetupExperiment.
    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> CallResult {
        const F: &str = "fmi2SetupExperiment";
        self.check(F, Op::SetupExperiment)?;
        if !start.is_finite() {
            return self.fail(F, &format!("startTime must be finite, got {start}"));
        }
        if let Some(s) = stop
            && (!s.is_finite() || s < start)
        {
            return self.fail(
                F,
                &format!("stopTime {s} must be finite and not before startTime {start}"),
            );
        }
        self.start_time = start;
        self.time = start;
        self.last_successful_time = start;
        self.stop_time = stop;
        Ok(())
    }

    /// fmi2EnterInitializationMode.
    pub fn enter_initialization_mode(&mut self) -> CallResult {
        self.check("fmi2EnterInitializationMode", Op::EnterInitializationMode)?;
        self.phase = Phase::InitializationMode;
        Ok(())
    }

    /// fmi2ExitInitializationMode: the model initialises.
    pub fn exit_initialization_mode(&mut self) -> CallResult<Fmi2Status> {
        const F: &str = "fmi2ExitInitializationMode";
        self.check(F, Op::ExitInitializationMode)?;
        let mut msgs = Messages::default();
        match self
            .model
            .initialize(&mut self.values, self.start_time, &mut msgs)
        {
            Ok(()) => {
                self.outputs_stale = false;
                self.phase = Phase::StepComplete;
                Ok(self.forward(msgs))
            }
            Err(e) => {
                self.forward(msgs);
                self.phase = Phase::Error;
                self.fail(F, &e.0)
            }
        }
    }

    /// fmi2Terminate.
    pub fn terminate(&mut self) -> CallResult {
        self.check("fmi2Terminate", Op::Terminate)?;
        self.phase = Phase::Terminated;
        Ok(())
    }

    /// fmi2Reset: back to a freshly instantiated state (logging settings kept).
    pub fn reset(&mut self) -> CallResult {
        self.check("fmi2Reset", Op::Reset)?;
        self.model.reset();
        self.values = self.table.initial_values();
        self.phase = Phase::Instantiated;
        self.time = 0.0;
        self.start_time = 0.0;
        self.stop_time = None;
        self.last_successful_time = 0.0;
        self.terminated = false;
        self.outputs_stale = true;
        Ok(())
    }

    /// Validate a list of value references of one type; the message names the first bad one.
    pub fn check_vrs(&self, func: &str, ty: VarType, vrs: &[u32]) -> CallResult {
        for &vr in vrs {
            if self.table.get(ty, vr).is_none() {
                return self.fail(
                    func,
                    &format!(
                        "unknown value reference {vr} for type {} (this FMU has {} {} variables)",
                        ty.xml_name(),
                        self.table.count(ty),
                        ty.xml_name()
                    ),
                );
            }
        }
        Ok(())
    }

    /// Before a get: refresh outputs if inputs changed.
    pub fn prepare_get(&mut self, func: &str, ty: VarType, vrs: &[u32]) -> CallResult {
        self.check(func, Op::Get)?;
        self.check_vrs(func, ty, vrs)?;
        // Before initialisation (FMI 3.0's Instantiated) the values are the start values or those
        // set since: the model has nothing to compute them from.
        if self.outputs_stale
            && !matches!(self.phase, Phase::InitializationMode | Phase::Instantiated)
        {
            self.model.update_outputs(&mut self.values);
            self.outputs_stale = false;
        }
        Ok(())
    }

    /// Whether a variable may be set now; the error message says why not.
    fn settable(&self, ty: VarType, vr: u32) -> Result<(), String> {
        let v = self
            .table
            .get(ty, vr)
            .ok_or_else(|| format!("unknown value reference {vr} for type {}", ty.xml_name()))?;
        let after_init = matches!(self.phase, Phase::StepComplete | Phase::StepFailed);
        let ok = match (v.causality, v.variability) {
            (_, Variability::Constant) => false,
            (Causality::Input, _) => true,
            (Causality::Parameter, Variability::Tunable) => true,
            (Causality::Parameter, Variability::Fixed) => !after_init,
            _ => false,
        };
        if ok {
            Ok(())
        } else if v.causality == Causality::Parameter && v.variability == Variability::Fixed {
            Err(format!(
                "`{}` (vr {vr}) is a fixed parameter and cannot be set after initialisation",
                v.name
            ))
        } else {
            Err(format!(
                "`{}` (vr {vr}) is a {} {} variable and cannot be set",
                v.name,
                v.variability.xml_name(),
                v.causality.xml_name()
            ))
        }
    }

    /// Validate a set call completely before applying any of it (so a refused call changes
    /// nothing). `reals` are checked for finiteness and bounds.
    pub fn prepare_set(
        &self,
        func: &str,
        ty: VarType,
        vrs: &[u32],
        reals: Option<&[f64]>,
    ) -> CallResult {
        self.check(func, Op::Set)?;
        for (i, &vr) in vrs.iter().enumerate() {
            if let Err(m) = self.settable(ty, vr) {
                return self.fail(func, &m);
            }
            let var = self.table.get(ty, vr).expect("checked");
            if let Some(r) = reals {
                let x = r[i];
                if !x.is_finite() {
                    return self.fail(
                        func,
                        &format!(
                            "value of `{}` (vr {vr}) is {x}; values must be finite",
                            var.name
                        ),
                    );
                }
                if var.min.is_some_and(|m| x < m) || var.max.is_some_and(|m| x > m) {
                    return self.fail(
                        func,
                        &format!(
                            "value {x} of `{}` (vr {vr}) is outside [{}, {}]",
                            var.name,
                            var.min.unwrap_or(f64::NEG_INFINITY),
                            var.max.unwrap_or(f64::INFINITY)
                        ),
                    );
                }
            }
        }
        Ok(())
    }

    /// Write validated values (see [`Instance::prepare_set`]) into `store(values)` at `vrs`, mark
    /// the outputs stale, and let the model re-derive what depends on a tunable parameter set after
    /// initialisation; if the model refuses, the old values are put back. Only that last case
    /// keeps a copy of the old values: an input set (every communication step) allocates nothing.
    pub fn apply_set<T: Clone>(
        &mut self,
        func: &str,
        ty: VarType,
        vrs: &[u32],
        vals: impl ExactSizeIterator<Item = T>,
        store: fn(&mut Values) -> &mut Vec<T>,
    ) -> CallResult {
        self.outputs_stale = true;
        let retune = matches!(self.phase, Phase::StepComplete | Phase::StepFailed)
            && vrs.iter().any(|&vr| {
                self.table
                    .get(ty, vr)
                    .is_some_and(|v| v.causality == Causality::Parameter)
            });
        let old: Vec<T> = if retune {
            vrs.iter()
                .map(|&k| store(&mut self.values)[k as usize].clone())
                .collect()
        } else {
            Vec::new()
        };
        for (&k, x) in vrs.iter().zip(vals) {
            store(&mut self.values)[k as usize] = x;
        }
        if retune && let Err(e) = self.model.parameters_changed(&self.values) {
            for (&k, x) in vrs.iter().zip(old) {
                store(&mut self.values)[k as usize] = x;
            }
            return self.fail(func, &e.0);
        }
        Ok(())
    }

    /// fmi2DoStep.
    pub fn do_step(&mut self, t: f64, h: f64) -> CallResult<Fmi2Status> {
        const F: &str = "fmi2DoStep";
        self.check(F, Op::DoStep)?;
        if !(h.is_finite() && h > 0.0) {
            return self.fail(
                F,
                &format!("communicationStepSize must be finite and > 0, got {h}"),
            );
        }
        if !t.is_finite() {
            return self.fail(
                F,
                &format!("currentCommunicationPoint must be finite, got {t}"),
            );
        }
        let tol = TIME_TOL * self.time.abs().max(1.0);
        if (t - self.time).abs() > tol {
            return self.fail(
                F,
                &format!(
                    "currentCommunicationPoint {t} does not continue the last communication point {}",
                    self.time
                ),
            );
        }
        if let Some(stop) = self.stop_time
            && t + h > stop + TIME_TOL * stop.abs().max(1.0)
        {
            return self.fail(
                F,
                &format!("a step from {t} by {h} goes past the stop time {stop}"),
            );
        }
        if self.phase == Phase::StepFailed {
            // FMI 3.0 only (the state table refuses it for FMI 2.0): the model has stopped,
            // so the step is discarded again, changing nothing.
            self.logger.log(
                Fmi2Status::Discard,
                Category::Error,
                &format!(
                    "{}: the simulation ended at t = {} s (terminateSimulation); the step is \
                     discarded",
                    self.func_name(F),
                    self.last_successful_time
                ),
            );
            return Ok(Fmi2Status::Discard);
        }
        // No refresh before the step: the step writes every output at its end.
        let mut msgs = Messages::default();
        let out = self.model.do_step(&mut self.values, t, h, &mut msgs);
        self.outputs_stale = false;
        match out {
            Ok(StepOutcome::Completed) => {
                self.time = t + h;
                self.last_successful_time = self.time;
                if let Some(name) = self.first_non_finite_output() {
                    self.forward(msgs);
                    self.phase = Phase::Error;
                    return self.fail(
                        F,
                        &format!("the model produced a non-finite value of `{name}`"),
                    );
                }
                Ok(self.forward(msgs))
            }
            Ok(StepOutcome::Terminated { time, reason }) => {
                self.forward(msgs);
                self.time = time;
                self.last_successful_time = time;
                self.terminated = true;
                self.phase = Phase::StepFailed;
                // FMI 2.0 returns fmi2Discard; FMI 3.0's glue turns it into fmi3OK with
                // terminateSimulation, so there the message is a warning (logged only where
                // the host enabled logStatusWarning: FMI 3.0 §2.3.1 allows messages with logging
                // off only for fmi3Error and fmi3Fatal).
                let (level, category) = match self.version {
                    FmiVersion::Fmi2 => (Fmi2Status::Discard, Category::Error),
                    FmiVersion::Fmi3 => (Fmi2Status::Warning, Category::Warning),
                };
                self.logger.log(
                    level,
                    category,
                    &format!(
                        "{}: simulation terminated at t = {time} s: {reason}",
                        self.func_name(F)
                    ),
                );
                Ok(Fmi2Status::Discard)
            }
            Err(e) => {
                self.forward(msgs);
                self.phase = Phase::Error;
                self.fail(F, &e.0)
            }
        }
    }

    fn first_non_finite_output(&mut self) -> Option<String> {
        // A scan of the flat value vector (inputs and parameters are checked finite when set, so a
        // non-finite value can only be an output); the table is consulted only on failure.
        let k = self.values.reals.iter().position(|x| !x.is_finite())?;
        let name = self
            .table
            .get(VarType::Real, k as u32)
            .map(|v| v.name.clone())
            .unwrap_or_else(|| format!("Real vr {k}"));
        // Never hand a NaN to the host: zero it and report.
        for x in self.values.reals.iter_mut().skip(k) {
            if !x.is_finite() {
                *x = 0.0;
            }
        }
        Some(name)
    }

    /// fmi2GetRealStatus(fmi2LastSuccessfulTime).
    pub fn last_successful_time(&self) -> f64 {
        self.last_successful_time
    }

    /// fmi2GetBooleanStatus(fmi2Terminated).
    pub fn terminated(&self) -> bool {
        self.terminated
    }

    /// fmi2GetFMUstate.
    pub fn save(&self) -> SavedState {
        SavedState {
            guid: self.guid.clone(),
            phase: self.phase.code(),
            time: self.time,
            start_time: self.start_time,
            last_successful_time: self.last_successful_time,
            stop_time: self.stop_time,
            terminated: self.terminated,
            values: self.values.clone(),
            model: self.model.save_state(),
        }
    }

    /// fmi2SetFMUstate: refuses a state of another interface or shape, leaving the instance
    /// as it was.
    pub fn restore(&mut self, func: &str, s: &SavedState) -> CallResult {
        if s.guid != self.guid {
            return self.fail(
                func,
                &format!(
                    "the state belongs to another FMU (GUID {}, this one is {})",
                    s.guid, self.guid
                ),
            );
        }
        let shape_ok = s.values.reals.len() == self.values.reals.len()
            && s.values.integers.len() == self.values.integers.len()
            && s.values.booleans.len() == self.values.booleans.len()
            && s.values.strings.len() == self.values.strings.len();
        let phase = Phase::from_code(s.phase).filter(|p| *p != Phase::Fatal);
        let (true, Some(phase)) = (shape_ok, phase) else {
            return self.fail(func, "the state does not fit this FMU's variables");
        };
        if let Err(e) = self.model.restore_state(&s.model, &s.values) {
            return self.fail(func, &format!("the state was refused: {}", e.0));
        }
        self.values = s.values.clone();
        self.phase = phase;
        self.time = s.time;
        self.start_time = s.start_time;
        self.last_successful_time = s.last_successful_time;
        self.stop_time = s.stop_time;
        self.terminated = s.terminated;
        self.outputs_stale = true;
        self.logger.log(
            Fmi2Status::Ok,
            Category::Events,
            &format!(
                "{}: state restored at t = {} s",
                self.func_name(func),
                s.time
            ),
        );
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const PHASES: [Phase; 9] = [
        Phase::Instantiated,
        Phase::InitializationMode,
        Phase::StepComplete,
        Phase::StepInProgress,
        Phase::StepFailed,
        Phase::StepCanceled,
        Phase::Terminated,
        Phase::Error,
        Phase::Fatal,
    ];
    const OPS: [Op; 14] = [
        Op::SetDebugLogging,
        Op::SetupExperiment,
        Op::EnterInitializationMode,
        Op::ExitInitializationMode,
        Op::Terminate,
        Op::Reset,
        Op::Get,
        Op::Set,
        Op::FmuState,
        Op::SetInputDerivatives,
        Op::GetOutputDerivatives,
        Op::DoStep,
        Op::CancelStep,
        Op::GetStatus,
    ];

    /// The FMI 2.0 state table, transcribed from docs/model.md §F.2 (which follows the FMI 2.0
    /// standard's §4.2.4 table where it is silent), one string of phase initials per row:
    /// I Instantiated, N InitializationMode, C StepComplete, P StepInProgress, F StepFailed,
    /// X StepCanceled, T Terminated, E Error. Fatal allows none of them (only fmi2FreeInstance).
    fn fmi2_row(op: Op) -> &'static str {
        match op {
            // "Reset, FreeInstance, FMU-state functions: every state after Instantiate";
            // fmi2SetDebugLogging likewise (§4.2.4).
            Op::SetDebugLogging | Op::Reset | Op::FmuState => "INCPFXTE",
            Op::SetupExperiment | Op::EnterInitializationMode => "I",
            Op::ExitInitializationMode => "N",
            Op::Terminate => "CF",
            // §F.2 "not Instantiated"; §4.2.4 also allows fmi2Get* in Error (for diagnosis).
            Op::Get => "NCFXTE",
            Op::Set | Op::SetInputDerivatives => "INC",
            Op::GetOutputDerivatives => "CFXTE",
            Op::DoStep => "C",
            Op::CancelStep => "P",
            Op::GetStatus => "CPFT",
        }
    }

    fn initial(p: Phase) -> char {
        match p {
            Phase::Instantiated => 'I',
            Phase::InitializationMode => 'N',
            Phase::StepComplete => 'C',
            Phase::StepInProgress => 'P',
            Phase::StepFailed => 'F',
            Phase::StepCanceled => 'X',
            Phase::Terminated => 'T',
            Phase::Error => 'E',
            Phase::Fatal => '!',
        }
    }

    #[test]
    fn the_fmi2_state_table_is_the_documented_one() {
        for op in OPS {
            for p in PHASES {
                let expected = fmi2_row(op).contains(initial(p));
                assert_eq!(
                    allowed(op, p, FmiVersion::Fmi2),
                    expected,
                    "{op:?} in {p:?}"
                );
            }
        }
    }

    /// FMI 3.0 differs in three cells (the doc of `allowed`): fmi3Get* in Instantiated
    /// (FMI 3.0 §2.3.3, start values), and, with no StepFailed state (§2.2.4, after fmi3Discard
    /// "the FMU is in the same state as before the call"), set and step there.
    #[test]
    fn the_fmi3_state_table_differs_in_three_cells() {
        let differs = [
            (Op::Get, Phase::Instantiated),
            (Op::Set, Phase::StepFailed),
            (Op::DoStep, Phase::StepFailed),
        ];
        for op in OPS {
            for p in PHASES {
                let fmi2 = allowed(op, p, FmiVersion::Fmi2);
                let fmi3 = allowed(op, p, FmiVersion::Fmi3);
                if differs.contains(&(op, p)) {
                    assert!(!fmi2 && fmi3, "{op:?} in {p:?}");
                } else {
                    assert_eq!(fmi3, fmi2, "{op:?} in {p:?}");
                }
            }
        }
    }

    #[test]
    fn phase_codes_are_distinct_and_round_trip() {
        for (i, p) in PHASES.into_iter().enumerate() {
            assert_eq!(p.code() as usize, i, "{p:?}");
            assert_eq!(Phase::from_code(p.code()), Some(p));
        }
        assert_eq!(Phase::from_code(PHASES.len() as u8), None);
        assert_eq!(Phase::from_code(u8::MAX), None);
    }

    // ---- Instance behaviour, on a model whose results are known in closed form ----

    use crate::model::ModelError;
    use crate::types::Fmi2CallbackFunctions;
    use crate::variables::TableBuilder;

    /// y = x, dx/dt = k·u (Euler over a step is exact for constant u), terminating at
    /// `stop_at` s; `nan` makes the step's output NaN; a negative u gives a warning.
    struct Integrator {
        x: f64,
        stop_at: f64,
        nan: bool,
    }
    const U: u32 = 0; // Real vrs in declaration order: u, y, k
    const Y: u32 = 1;
    const K: u32 = 2;
    const N: u32 = 0; // Integer vr of the fixed parameter n

    impl Model for Integrator {
        fn initialize(
            &mut self,
            v: &mut Values,
            _: f64,
            _: &mut Messages,
        ) -> Result<(), ModelError> {
            v.reals[Y as usize] = self.x;
            Ok(())
        }
        fn do_step(
            &mut self,
            v: &mut Values,
            t: f64,
            h: f64,
            msgs: &mut Messages,
        ) -> Result<StepOutcome, ModelError> {
            if t + h > self.stop_at {
                self.x += v.reals[K as usize] * v.reals[U as usize] * (self.stop_at - t);
                v.reals[Y as usize] = self.x;
                return Ok(StepOutcome::Terminated {
                    time: self.stop_at,
                    reason: "test stop".into(),
                });
            }
            if v.reals[U as usize] < 0.0 {
                msgs.warning("negative input");
            }
            self.x += v.reals[K as usize] * v.reals[U as usize] * h;
            v.reals[Y as usize] = if self.nan { f64::NAN } else { self.x };
            Ok(StepOutcome::Completed)
        }
        fn update_outputs(&mut self, v: &mut Values) {
            v.reals[Y as usize] = self.x;
        }
        fn save_state(&self) -> Vec<f64> {
            vec![self.x]
        }
        fn restore_state(&mut self, d: &[f64], _: &Values) -> Result<(), ModelError> {
            self.x = d[0];
            Ok(())
        }
        fn reset(&mut self) {
            self.x = 0.0;
        }
    }

    fn instance(version: FmiVersion, stop_at: f64, nan: bool) -> Instance {
        instance_with(version, stop_at, nan, false)
    }

    fn instance_with(version: FmiVersion, stop_at: f64, nan: bool, early: bool) -> Instance {
        let mut b = TableBuilder::new();
        b.real_input("u", 0.0).range(Some(-1.0), Some(1.0));
        b.real_output("y");
        b.real_parameter("k", 1.0, true);
        b.integer_parameter("n", 3, false);
        let info = ModelInfo {
            model_name: "I".into(),
            model_identifier: "I".into(),
            description: String::new(),
            default_experiment: None,
            units: vec![],
            can_get_set_state: true,
        };
        let bundle = ModelBundle {
            info: Arc::new(info),
            table: Arc::new(b.build(&[]).unwrap()),
            model: Box::new(Integrator {
                x: 0.0,
                stop_at,
                nan,
            }),
        };
        let cb = Fmi2CallbackFunctions {
            logger: None,
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: std::ptr::null_mut(),
        };
        let logger = Logger::new(cb, "t", false);
        match version {
            FmiVersion::Fmi2 => Instance::new(bundle, logger),
            FmiVersion::Fmi3 => Instance::new_fmi3(bundle, logger, early),
        }
    }

    fn started(version: FmiVersion, start: f64, stop: Option<f64>) -> Instance {
        let mut i = instance(version, f64::INFINITY, false);
        i.setup_experiment(start, stop).unwrap();
        i.enter_initialization_mode().unwrap();
        assert_eq!(i.exit_initialization_mode(), Ok(Fmi2Status::Ok));
        assert_eq!(i.phase(), Phase::StepComplete);
        i
    }

    fn set_real(i: &mut Instance, vr: u32, x: f64) -> CallResult {
        i.prepare_set("fmi2SetReal", VarType::Real, &[vr], Some(&[x]))?;
        i.apply_set("fmi2SetReal", VarType::Real, &[vr], [x].into_iter(), |v| {
            &mut v.reals
        })
    }

    #[test]
    fn setup_experiment_checks_its_times() {
        let mut i = instance(FmiVersion::Fmi2, f64::INFINITY, false);
        for (start, stop) in [
            (f64::NAN, None),
            (f64::INFINITY, None),
            (0.0, Some(f64::NAN)),
            (0.0, Some(f64::INFINITY)),
            (1.0, Some(0.5)),
        ] {
            assert_eq!(
                i.setup_experiment(start, stop),
                Err(Fmi2Status::Error),
                "{start} {stop:?}"
            );
            assert_eq!((i.phase(), i.time()), (Phase::Instantiated, 0.0));
        }
        // A stop time equal to the start time is allowed (an empty experiment).
        assert_eq!(i.setup_experiment(2.0, Some(2.0)), Ok(()));
        assert_eq!(i.setup_experiment(1.5, Some(4.0)), Ok(()));
        assert_eq!((i.time(), i.last_successful_time()), (1.5, 1.5));
    }

    #[test]
    fn do_step_refuses_bad_sizes_and_points_and_integrates() {
        let mut i = started(FmiVersion::Fmi2, 1.0, Some(3.0));
        set_real(&mut i, U, 0.5).unwrap();
        for (t, h) in [
            (1.0, 0.0),
            (1.0, -0.25),
            (1.0, f64::NAN),
            (1.0, f64::INFINITY),
            (f64::NAN, 0.5),
            (1.5, 0.5),   // ahead of the FMU's time
            (0.999, 0.5), // behind it
            (1.0, 2.5),   // past the stop time 3 s
        ] {
            assert_eq!(i.do_step(t, h), Err(Fmi2Status::Error), "t {t} h {h}");
            assert_eq!((i.time(), i.phase()), (1.0, Phase::StepComplete));
        }
        // Within the relative tolerance (1e-9) of the FMU's time: accepted.
        assert_eq!(i.do_step(1.0 + 1e-12, 1.0), Ok(Fmi2Status::Ok));
        assert!((i.time() - 2.0).abs() < 1e-11);
        assert_eq!(i.last_successful_time(), i.time());
        // y = ∫ k·u dt = 1 · 0.5 · 1 s.
        i.prepare_get("fmi2GetReal", VarType::Real, &[Y]).unwrap();
        assert!((i.values.reals[Y as usize] - 0.5).abs() < 1e-12);
        // A model's warning makes the step's status fmi2Warning.
        set_real(&mut i, U, -0.5).unwrap();
        let t = i.time();
        assert_eq!(i.do_step(t, 0.25), Ok(Fmi2Status::Warning));
        set_real(&mut i, U, 0.5).unwrap();
        let t = i.time();
        assert_eq!(i.do_step(t, 0.25), Ok(Fmi2Status::Ok));
        // A step ending exactly at the stop time is allowed.
        let t = i.time();
        assert_eq!(i.do_step(t, 3.0 - t), Ok(Fmi2Status::Ok));
        assert!(!i.terminated());
    }

    /// A master that accumulates 10⁴ steps of 0.1 s reaches 1000 s with a rounding error of
    /// about 1.6e-10 s (0.1 is not a binary fraction); the stop-time check must accept that
    /// last step (its tolerance is relative, 1e-9 of the stop time).
    #[test]
    fn an_accumulated_master_time_reaches_a_large_stop_time() {
        let mut i = started(FmiVersion::Fmi2, 0.0, Some(1000.0));
        let (mut t, h) = (0.0f64, 0.1f64);
        let mut steps = 0;
        while t < 1000.0 - h / 2.0 {
            assert_eq!(
                i.do_step(t, h),
                Ok(Fmi2Status::Ok),
                "step {steps} at t = {t}"
            );
            t += h;
            steps += 1;
        }
        assert_eq!(steps, 10_000);
        assert!(
            t > 1000.0,
            "the rounding this test is about happened: t = {t}"
        );
    }

    /// The continuity tolerance is relative (1e-9 of the FMU's time): at 1000 s a master whose
    /// time differs by 5e-7 s (a product k·h against a sum of h, say) continues; 2e-6 s does not.
    #[test]
    fn the_continuity_tolerance_is_relative_to_the_time() {
        for (offset, ok) in [(5e-7, true), (-5e-7, true), (2e-6, false)] {
            let mut i = started(FmiVersion::Fmi2, 1000.0, None);
            let got = i.do_step(1000.0 + offset, 0.5);
            assert_eq!(got.is_ok(), ok, "offset {offset}: {got:?}");
        }
    }

    #[test]
    fn a_set_is_checked_against_bounds_finiteness_and_variability() {
        let i = instance(FmiVersion::Fmi2, f64::INFINITY, false);
        // Before initialisation a fixed parameter may be set; outputs never.
        i.prepare_set("fmi2SetInteger", VarType::Integer, &[N], None)
            .unwrap();
        assert!(
            i.prepare_set("fmi2SetReal", VarType::Real, &[Y], Some(&[0.0]))
                .is_err()
        );
        let mut i = started(FmiVersion::Fmi2, 0.0, None);
        for x in [1.5, -1.0001, f64::NAN, f64::INFINITY] {
            assert_eq!(set_real(&mut i, U, x), Err(Fmi2Status::Error), "u = {x}");
            assert_eq!(i.values.reals[U as usize], 0.0);
        }
        assert_eq!(set_real(&mut i, U, 1.0), Ok(()));
        assert_eq!(set_real(&mut i, U, -1.0), Ok(()));
        // After initialisation: tunable yes, fixed no, unknown vr no.
        assert_eq!(set_real(&mut i, K, 2.0), Ok(()));
        assert!(
            i.prepare_set("fmi2SetInteger", VarType::Integer, &[N], None)
                .is_err()
        );
        assert!(
            i.prepare_set("fmi2SetReal", VarType::Real, &[7], Some(&[0.0]))
                .is_err()
        );
        assert!(
            i.check_vrs("fmi2GetReal", VarType::Real, &[0, 1, 2])
                .is_ok()
        );
        assert!(i.check_vrs("fmi2GetReal", VarType::Real, &[0, 3]).is_err());
        assert!(
            i.check_vrs("fmi2GetInteger", VarType::Integer, &[1])
                .is_err()
        );
    }

    #[test]
    fn termination_discards_and_fmi3_discards_again_without_moving() {
        for version in [FmiVersion::Fmi2, FmiVersion::Fmi3] {
            let mut i = instance(version, 0.75, false);
            i.setup_experiment(0.0, None).unwrap();
            i.enter_initialization_mode().unwrap();
            i.exit_initialization_mode().unwrap();
            set_real(&mut i, U, 1.0).unwrap();
            assert_eq!(i.do_step(0.0, 0.5), Ok(Fmi2Status::Ok));
            assert_eq!(i.do_step(0.5, 0.5), Ok(Fmi2Status::Discard));
            assert_eq!(i.phase(), Phase::StepFailed);
            assert!(i.terminated());
            assert_eq!((i.time(), i.last_successful_time()), (0.75, 0.75));
            match version {
                FmiVersion::Fmi2 => assert_eq!(i.do_step(0.75, 0.5), Err(Fmi2Status::Error)),
                FmiVersion::Fmi3 => assert_eq!(i.do_step(0.75, 0.5), Ok(Fmi2Status::Discard)),
            }
            assert_eq!(i.time(), 0.75);
            // y = 1 · 1 · 0.75 s, and Terminate is allowed from StepFailed.
            assert!((i.values.reals[Y as usize] - 0.75).abs() < 1e-12);
            assert_eq!(i.terminate(), Ok(()));
        }
    }

    #[test]
    fn a_non_finite_output_is_an_error_and_never_reaches_the_host() {
        let mut i = instance(FmiVersion::Fmi2, f64::INFINITY, true);
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
        assert_eq!(i.do_step(0.0, 0.1), Err(Fmi2Status::Error));
        assert_eq!(i.phase(), Phase::Error);
        assert!(i.values.reals.iter().all(|x| x.is_finite()));
    }

    #[test]
    fn a_saved_state_puts_time_values_and_model_back() {
        let mut i = started(FmiVersion::Fmi2, 0.0, Some(10.0));
        set_real(&mut i, U, 1.0).unwrap();
        i.do_step(0.0, 1.0).unwrap();
        let s = i.save();
        assert_eq!(Phase::from_code(s.phase), Some(Phase::StepComplete));
        i.do_step(1.0, 2.0).unwrap();
        set_real(&mut i, U, -1.0).unwrap();
        i.restore("fmi2SetFMUstate", &s).unwrap();
        assert_eq!((i.time(), i.last_successful_time()), (1.0, 1.0));
        assert_eq!(i.values.reals[U as usize], 1.0);
        // The model's x came back too: one more second at u = 1 gives y = 2.
        i.do_step(1.0, 1.0).unwrap();
        i.prepare_get("fmi2GetReal", VarType::Real, &[Y]).unwrap();
        assert!((i.values.reals[Y as usize] - 2.0).abs() < 1e-12);
        // A state of another interface, or with another shape, is refused and changes nothing.
        let mut other = s.clone();
        other.guid.push('x');
        assert!(i.restore("fmi2SetFMUstate", &other).is_err());
        let mut other = s.clone();
        other.values.reals.pop();
        assert!(i.restore("fmi2SetFMUstate", &other).is_err());
        let mut other = s;
        other.phase = Phase::Fatal.code();
        assert!(i.restore("fmi2SetFMUstate", &other).is_err());
        assert_eq!(i.time(), 2.0);
    }

    #[test]
    fn reset_returns_to_a_fresh_instance() {
        let mut i = started(FmiVersion::Fmi2, 1.0, Some(5.0));
        set_real(&mut i, U, 1.0).unwrap();
        i.do_step(1.0, 1.0).unwrap();
        i.reset().unwrap();
        assert_eq!(i.phase(), Phase::Instantiated);
        assert_eq!(
            (i.time(), i.last_successful_time(), i.terminated()),
            (0.0, 0.0, false)
        );
        assert_eq!(i.values, i.table.initial_values());
        // No stop time is left over: a long step is accepted after a new start.
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
        assert_eq!(i.do_step(0.0, 100.0), Ok(Fmi2Status::Ok));
    }

    #[test]
    fn after_an_error_fmi3_terminates_and_fmi2_keeps_its_state() {
        let mut i = started(FmiVersion::Fmi2, 0.0, None);
        i.after_error();
        assert_eq!(i.phase(), Phase::StepComplete);
        let mut i = started(FmiVersion::Fmi3, 0.0, None);
        i.after_error();
        assert_eq!(i.phase(), Phase::Terminated);
        i.set_fatal();
        i.after_error();
        assert_eq!(i.phase(), Phase::Fatal);
        assert_eq!(i.check("fmi2Reset", Op::Reset), Err(Fmi2Status::Fatal));
    }

    #[test]
    fn fmi3_instances_name_fmi3_functions() {
        let i = instance(FmiVersion::Fmi3, 1.0, false);
        // FMI 3.0 standard names (fmi3Functions.h).
        assert_eq!(i.func_name("fmi2DoStep"), "fmi3DoStep");
        assert_eq!(i.func_name("fmi2GetFMUstate"), "fmi3GetFMUState");
        assert_eq!(
            i.func_name("fmi2DeSerializeFMUstate"),
            "fmi3DeserializeFMUState"
        );
        assert_eq!(
            i.func_name("fmi2SetupExperiment"),
            "fmi3EnterInitializationMode"
        );
        assert_eq!(i.func_name("other"), "other");
        let i = instance(FmiVersion::Fmi2, 1.0, false);
        assert_eq!(i.func_name("fmi2GetFMUstate"), "fmi2GetFMUstate");
        assert!(!i.early_return_allowed());
        // What the FMI 3.0 host said in fmi3InstantiateCoSimulation(earlyReturnAllowed).
        let e = instance_with(FmiVersion::Fmi3, 1.0, false, true);
        assert!(e.early_return_allowed());
        assert_eq!(e.version(), FmiVersion::Fmi3);
        assert_eq!(i.version(), FmiVersion::Fmi2);
    }
}
