//! The FMI 2.0 conformance matrix (issue 6, item 1).
//!
//! `cargo run --release --example conformance -- DIR` loads every gridfmu `*.fmu` in DIR (others
//! are skipped with a note) through gridfmu's libloading importer and, for every state a host can
//! reach, calls each of the 34 functions on a fresh instance with valid arguments, then a list of
//! NULL / out-of-range arguments. Each status is compared with the table of
//! `docs/model.md §F` (restated independently below, not taken from gridfmu's `allowed()`),
//! every fmi2Error/fmi2Fatal must come with a log message, and after a refused call the instance
//! must still do what its state allows. Prints the matrix and
//! `conformance: N calls tried, M mismatches, K errors without a log message`; exits non-zero if
//! M + K > 0. `tests/fmi_conformance.rs` runs the same code on freshly exported FMUs.

use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::io::Read;
use std::path::{Path, PathBuf};
use std::ptr::{null, null_mut};
use std::sync::Arc;

use gridfmu::fmi::import::{Api, Fmu, Instance, InstantiateOptions};
use gridfmu::fmi::model_description::ModelDescription;
use gridfmu::fmi::types::*;
use gridfmu::fmi::variables::VarType;

/// The host-reachable states of the co-simulation state machine (StepInProgress and
/// StepCanceled need asynchronous steps, Fatal an internal failure: no host can reach them).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum St {
    /// After fmi2Instantiate.
    Instantiated,
    /// Between Enter- and ExitInitializationMode.
    InitializationMode,
    /// After a successful step.
    StepComplete,
    /// After a step returned fmi2Discard.
    StepFailed,
    /// After fmi2Terminate.
    Terminated,
    /// After ExitInitializationMode failed with fmi2Error.
    Error,
    /// After fmi2Reset (from StepComplete): Instantiated again.
    AfterReset,
}

/// The columns of the matrix.
pub const STATES: [St; 7] = [
    St::Instantiated,
    St::InitializationMode,
    St::StepComplete,
    St::StepFailed,
    St::Terminated,
    St::Error,
    St::AfterReset,
];

impl St {
    fn short(self) -> &'static str {
        match self {
            St::Instantiated => "Instantiated",
            St::InitializationMode => "InitMode",
            St::StepComplete => "StepComplete",
            St::StepFailed => "StepFailed",
            St::Terminated => "Terminated",
            St::Error => "Error",
            St::AfterReset => "AfterReset",
        }
    }
}

/// The 34 functions, in the order of the matrix rows (the importer's list).
pub use gridfmu::fmi::import::ALL_FUNCTIONS as FUNCTIONS;

/// What a call should return: a status, or nothing (void functions).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Expect {
    /// This status.
    Status(Fmi2Status),
    /// fmi2FreeInstance returns nothing.
    Void,
}

/// The expected status of `func` called with valid arguments in state `s`: the table of
/// docs/model.md §F, completed from the FMI 2.0 standard's table (section 4.2.4) where docs/model.md §F
/// has no row or column (SetDebugLogging: every state; the Error state: get functions, Reset,
/// FreeInstance and the FMU-state functions only).
pub fn expected(func: &str, s: St, can_state: bool) -> Expect {
    use Fmi2Status::{Discard, Ok};
    use St::*;
    let s = if s == AfterReset { Instantiated } else { s };
    let ok = |yes: bool| Expect::Status(if yes { Ok } else { Fmi2Status::Error });
    let status_family = matches!(s, StepComplete | StepFailed | Terminated);
    match func {
        "fmi2FreeInstance" => Expect::Void,
        "fmi2GetTypesPlatform" | "fmi2GetVersion" | "fmi2Instantiate" => ok(true),
        "fmi2SetDebugLogging" | "fmi2Reset" => ok(true),
        "fmi2GetFMUstate"
        | "fmi2SetFMUstate"
        | "fmi2FreeFMUstate"
        | "fmi2SerializedFMUstateSize"
        | "fmi2SerializeFMUstate"
        | "fmi2DeSerializeFMUstate" => ok(can_state),
        "fmi2SetupExperiment" | "fmi2EnterInitializationMode" => ok(s == Instantiated),
        "fmi2ExitInitializationMode" => ok(s == InitializationMode),
        "fmi2Terminate" => ok(matches!(s, StepComplete | StepFailed)),
        "fmi2GetReal" | "fmi2GetInteger" | "fmi2GetBoolean" | "fmi2GetString" => ok(matches!(
            s,
            InitializationMode | StepComplete | StepFailed | Terminated | Error
        )),
        "fmi2SetReal" | "fmi2SetInteger" | "fmi2SetBoolean" | "fmi2SetString" => ok(matches!(
            s,
            Instantiated | InitializationMode | StepComplete
        )),
        "fmi2DoStep" => ok(s == StepComplete),
        // Capability flags false: fmi2Error in every state.
        "fmi2GetDirectionalDerivative"
        | "fmi2SetRealInputDerivatives"
        | "fmi2GetRealOutputDerivatives"
        | "fmi2CancelStep" => ok(false),
        // Synchronous steps: no DoStep/Pending status to report.
        "fmi2GetStatus" | "fmi2GetIntegerStatus" | "fmi2GetStringStatus" => {
            Expect::Status(if status_family {
                Discard
            } else {
                Fmi2Status::Error
            })
        }
        "fmi2GetRealStatus" | "fmi2GetBooleanStatus" => ok(status_family),
        other => panic!("no such function {other}"),
    }
}

/// The figures of a run.
#[derive(Debug, Default, Clone)]
pub struct Report {
    /// Calls whose status was compared.
    pub calls: usize,
    /// Wrong statuses, plus instances unusable after a refused call.
    pub mismatches: usize,
    /// fmi2Error/fmi2Fatal with no log message.
    pub unlogged: usize,
    /// One line per problem.
    pub problems: Vec<String>,
}

impl Report {
    fn add(&mut self, o: Report) {
        self.calls += o.calls;
        self.mismatches += o.mismatches;
        self.unlogged += o.unlogged;
        self.problems.extend(o.problems);
    }
    /// The summary line.
    pub fn summary(&self) -> String {
        format!(
            "conformance: {} calls tried, {} mismatches, {} errors without a log message",
            self.calls, self.mismatches, self.unlogged
        )
    }
}

type FnDirDer = unsafe extern "C" fn(
    Fmi2Component,
    *const u32,
    usize,
    *const u32,
    usize,
    *const f64,
    *mut f64,
) -> c_int;
type FnInDer =
    unsafe extern "C" fn(Fmi2Component, *const u32, usize, *const c_int, *mut f64) -> c_int;
type FnStatus = unsafe extern "C" fn(Fmi2Component, c_int, *mut c_void) -> c_int;

/// The six functions the importer resolves only as addresses, typed.
struct Extra {
    dir_der: FnDirDer,
    set_in_der: FnInDer,
    get_out_der: FnInDer,
    get_status: FnStatus,
    get_integer_status: FnStatus,
    get_string_status: FnStatus,
}

impl Extra {
    fn new(api: &Api) -> Self {
        let o = api.others;
        // SAFETY: the importer resolved these six symbols in this order
        // (ALL_FUNCTIONS[28..]); the types are those of the FMI 2.0 headers (SetRealInput-
        // Derivatives takes a const value array, the same ABI as the mutable one; the status
        // getters all take a pointer to their value).
        unsafe {
            Self {
                dir_der: std::mem::transmute::<*const c_void, FnDirDer>(o[0]),
                set_in_der: std::mem::transmute::<*const c_void, FnInDer>(o[1]),
                get_out_der: std::mem::transmute::<*const c_void, FnInDer>(o[2]),
                get_status: std::mem::transmute::<*const c_void, FnStatus>(o[3]),
                get_integer_status: std::mem::transmute::<*const c_void, FnStatus>(o[4]),
                get_string_status: std::mem::transmute::<*const c_void, FnStatus>(o[5]),
            }
        }
    }
}

#[derive(Debug, Clone)]
struct Var {
    name: String,
    vr: u32,
    ty: VarType,
    causality: String,
    variability: String,
    start: Option<String>,
}

/// Parameter settings that drive an FMU into a state; the first whose variables all exist is
/// used, so a new FMU with the same parameters is covered by itself.
type Recipe = &'static [(&'static str, f64)];

/// An uncleared fault: the plant loses synchronism, DoStep returns fmi2Discard.
const DISCARD_RECIPES: &[Recipe] = &[&[
    ("event[1].kind", 1.0),
    ("event[1].bus", 16.0),
    ("event[1].time", 0.05),
    ("event[1].clearTime", 1000.0),
]];

/// Parameters accepted by SetX but refused when the model initialises.
const ERROR_RECIPES: &[Recipe] = &[
    &[("T2", 0.0)],
    &[("event[1].kind", 1.0), ("event[1].bus", 9999.0)],
];

/// Communication step of the checks.
const H: f64 = 0.01;
/// Step while driving an FMU to a Discard, and the longest it may take.
const H_DISCARD: f64 = 0.05;
const MAX_DISCARD_TIME: f64 = 30.0;

struct Ctx {
    fmu: Arc<Fmu>,
    /// Its FMI 2.0 functions (the matrix is FMI 2.0's).
    api: Api,
    x: Extra,
    vars: Vec<Var>,
    can_state: bool,
    discard: Option<Recipe>,
    error: Option<Recipe>,
    /// A serialized state of another FMU, if there is one.
    foreign_state: Option<Vec<u8>>,
}

fn opts() -> InstantiateOptions {
    InstantiateOptions {
        logging_on: true,
        echo: false,
    }
}

fn st(r: c_int) -> Fmi2Status {
    Fmi2Status::from_raw(r)
}

/// A live instance in a state, and its current time.
struct Reached {
    inst: Instance,
    time: f64,
}

enum Reach {
    Ok(Reached),
    NotReachable(&'static str),
    Failed(String),
}

impl Ctx {
    fn new(path: &Path, foreign: Option<&Path>) -> Result<Self, String> {
        let fmu = Fmu::load(path).map_err(|e| e.to_string())?;
        let fmi2 = fmu.fmi2().ok_or_else(|| {
            format!(
                "{}: an FMI 3.0 FMU; the conformance matrix covers FMI 2.0's functions",
                path.display()
            )
        })?;
        let api = fmi2.api;
        let vars = fmi2
            .description
            .model_variables
            .variables
            .iter()
            .filter_map(|v| {
                let (ty, a) = v.type_and_attrs()?;
                Some(Var {
                    name: v.name.clone(),
                    vr: v.value_reference,
                    ty,
                    causality: v.causality.clone().unwrap_or_else(|| "local".into()),
                    variability: v.variability.clone().unwrap_or_else(|| "continuous".into()),
                    start: a.start.clone(),
                })
            })
            .collect::<Vec<_>>();
        let cs = fmi2.description.co_simulation.as_ref();
        let can_state = cs
            .and_then(|c| c.can_get_and_set_fmu_state)
            .unwrap_or(false)
            && cs.and_then(|c| c.can_serialize_fmu_state).unwrap_or(false);
        let has = |r: &Recipe| r.iter().all(|(n, _)| vars.iter().any(|v| v.name == *n));
        let discard = DISCARD_RECIPES.iter().copied().find(|r| has(r));
        let error = ERROR_RECIPES.iter().copied().find(|r| has(r));
        let foreign_state = match foreign {
            Some(p) => {
                let f = Fmu::load(p).map_err(|e| e.to_string())?;
                let i = Instance::new(&f, "foreign", opts()).map_err(|e| e.to_string())?;
                i.setup_experiment(0.0, None).map_err(|e| e.to_string())?;
                i.enter_initialization_mode().map_err(|e| e.to_string())?;
                i.exit_initialization_mode().map_err(|e| e.to_string())?;
                Some(i.serialize_state().map_err(|e| e.to_string())?)
            }
            None => None,
        };
        Ok(Self {
            x: Extra::new(&api),
            api,
            fmu,
            vars,
            can_state,
            discard,
            error,
            foreign_state,
        })
    }

    fn apply(&self, i: &Instance, r: Recipe) -> Result<(), String> {
        for (n, v) in r {
            i.set_by_name(n, *v).map_err(|e| e.to_string())?;
        }
        Ok(())
    }

    fn init(&self, i: &Instance) -> Result<(), String> {
        i.setup_experiment(0.0, None).map_err(|e| e.to_string())?;
        i.enter_initialization_mode().map_err(|e| e.to_string())?;
        i.exit_initialization_mode().map_err(|e| e.to_string())?;
        Ok(())
    }

    /// A fresh instance driven into `s`.
    fn reach(&self, s: St) -> Reach {
        let inst = match Instance::new(&self.fmu, "conf", opts()) {
            Ok(i) => i,
            Err(e) => return Reach::Failed(e.to_string()),
        };
        let r = (|| -> Result<Option<f64>, String> {
            let e = |e: gridfmu::fmi::import::ImportError| e.to_string();
            match s {
                St::Instantiated => Ok(Some(0.0)),
                St::InitializationMode => {
                    inst.setup_experiment(0.0, None).map_err(e)?;
                    inst.enter_initialization_mode().map_err(e)?;
                    Ok(Some(0.0))
                }
                St::StepComplete | St::Terminated | St::AfterReset => {
                    self.init(&inst)?;
                    inst.do_step(0.0, H).map_err(e)?;
                    if s == St::Terminated {
                        inst.terminate().map_err(e)?;
                    }
                    if s == St::AfterReset {
                        inst.reset().map_err(e)?;
                        return Ok(Some(0.0));
                    }
                    Ok(Some(H))
                }
                St::StepFailed => {
                    let Some(r) = self.discard else {
                        return Ok(None);
                    };
                    self.apply(&inst, r)?;
                    self.init(&inst)?;
                    let mut t = 0.0;
                    while t < MAX_DISCARD_TIME {
                        if inst.do_step(t, H_DISCARD).map_err(e)? == Fmi2Status::Discard {
                            if !inst.terminated().map_err(e)? {
                                return Err("fmi2Discard without the terminated flag".into());
                            }
                            return Ok(Some(inst.last_successful_time().map_err(e)?));
                        }
                        t += H_DISCARD;
                    }
                    Err(format!("no fmi2Discard within {MAX_DISCARD_TIME} s"))
                }
                St::Error => {
                    let Some(r) = self.error else {
                        return Ok(None);
                    };
                    self.apply(&inst, r)?;
                    inst.setup_experiment(0.0, None).map_err(e)?;
                    inst.enter_initialization_mode().map_err(e)?;
                    let raw = unsafe { (self.api.exit_initialization_mode)(inst.raw()) };
                    if st(raw) != Fmi2Status::Error {
                        return Err(format!(
                            "ExitInitializationMode with {r:?} returned {} instead of fmi2Error",
                            st(raw).name()
                        ));
                    }
                    Ok(Some(0.0))
                }
            }
        })();
        match r {
            Ok(Some(time)) => {
                inst.clear_log();
                Reach::Ok(Reached { inst, time })
            }
            Ok(None) => Reach::NotReachable(match s {
                St::StepFailed => "no parameters known that make this FMU discard a step",
                _ => "no parameter known whose invalid value fails initialisation",
            }),
            Err(e) => Reach::Failed(format!("reaching {}: {e}", s.short())),
        }
    }

    fn first(&self, ty: VarType) -> Option<&Var> {
        self.vars.iter().find(|v| v.ty == ty)
    }

    fn settable(&self, ty: VarType, s: St) -> Option<&Var> {
        let before_init = matches!(
            s,
            St::Instantiated | St::InitializationMode | St::AfterReset
        );
        self.vars.iter().find(|v| {
            v.ty == ty
                && v.variability != "constant"
                && (v.causality == "input"
                    || (v.causality == "parameter" && (v.variability == "tunable" || before_init)))
        })
    }

    fn output(&self, ty: VarType) -> Option<&Var> {
        self.vars
            .iter()
            .find(|v| v.ty == ty && v.causality == "output")
    }

    /// Whether the instance still does what its state allows (after a refused call).
    fn usable(&self, r: &Reached, s: St) -> Result<(), String> {
        let i = &r.inst;
        let e = |e: gridfmu::fmi::import::ImportError| e.to_string();
        match s {
            St::Instantiated | St::AfterReset => self.init(i),
            St::InitializationMode => i.exit_initialization_mode().map(|_| ()).map_err(e),
            St::StepComplete => {
                let s = i.do_step(r.time, H).map_err(e)?;
                if s == Fmi2Status::Ok {
                    Ok(())
                } else {
                    Err(format!("DoStep returned {}", s.name()))
                }
            }
            St::StepFailed => {
                if !i.terminated().map_err(e)? {
                    return Err("the terminated flag is gone".into());
                }
                i.terminate().map(|_| ()).map_err(e)
            }
            St::Terminated => {
                if let Some(v) = self.first(VarType::Real) {
                    i.get_real(&[v.vr]).map_err(e)?;
                }
                i.reset().map_err(e)?;
                self.init(i)
            }
            St::Error => {
                i.reset().map_err(e)?;
                self.init(i)
            }
        }
    }

    /// Call `func` with valid arguments; `None` for a void function.
    fn call(&self, func: &str, r: Reached, s: St) -> (Option<Fmi2Status>, Option<Reached>) {
        let i = &r.inst;
        let c = i.raw();
        let api = &self.api;
        let mut buf_r = [0.0f64; 1];
        let mut buf_i = [0 as c_int; 1];
        let mut buf_s: [Fmi2String; 1] = [null()];
        let get_vr = |ty| self.first(ty).map(|v| v.vr);
        let n_of = |o: &Option<u32>| o.is_some() as usize;
        let vr_ptr = |o: &Option<u32>| o.as_ref().map_or(null(), |v| v as *const u32);
        // SAFETY (all calls below): `c` is a live instance of this FMU and every pointer points
        // to a buffer of the length passed.
        let status = unsafe {
            match func {
                "fmi2GetTypesPlatform" => {
                    let p = (api.get_types_platform)();
                    let good = !p.is_null() && CStr::from_ptr(p).to_bytes() == b"default";
                    if good {
                        Fmi2Status::Ok
                    } else {
                        Fmi2Status::Error
                    }
                }
                "fmi2GetVersion" => {
                    let p = (api.get_version)();
                    let good = !p.is_null() && CStr::from_ptr(p).to_bytes() == b"2.0";
                    if good {
                        Fmi2Status::Ok
                    } else {
                        Fmi2Status::Error
                    }
                }
                "fmi2SetDebugLogging" => st((api.set_debug_logging)(c, 1, 0, null())),
                "fmi2Instantiate" => match Instance::new(&self.fmu, "second", opts()) {
                    Ok(_) => Fmi2Status::Ok,
                    Err(_) => Fmi2Status::Error,
                },
                "fmi2FreeInstance" => {
                    drop(r);
                    return (None, None);
                }
                "fmi2SetupExperiment" => st((api.setup_experiment)(c, 0, 0.0, 0.0, 0, 0.0)),
                "fmi2EnterInitializationMode" => st((api.enter_initialization_mode)(c)),
                "fmi2ExitInitializationMode" => st((api.exit_initialization_mode)(c)),
                "fmi2Terminate" => st((api.terminate)(c)),
                "fmi2Reset" => st((api.reset)(c)),
                "fmi2GetReal" => {
                    let v = get_vr(VarType::Real);
                    st((api.get_real)(c, vr_ptr(&v), n_of(&v), buf_r.as_mut_ptr()))
                }
                "fmi2GetInteger" => {
                    let v = get_vr(VarType::Integer);
                    st((api.get_integer)(
                        c,
                        vr_ptr(&v),
                        n_of(&v),
                        buf_i.as_mut_ptr(),
                    ))
                }
                "fmi2GetBoolean" => {
                    let v = get_vr(VarType::Boolean);
                    st((api.get_boolean)(
                        c,
                        vr_ptr(&v),
                        n_of(&v),
                        buf_i.as_mut_ptr(),
                    ))
                }
                "fmi2GetString" => {
                    let v = get_vr(VarType::String);
                    st((api.get_string)(
                        c,
                        vr_ptr(&v),
                        n_of(&v),
                        buf_s.as_mut_ptr(),
                    ))
                }
                "fmi2SetReal" | "fmi2SetInteger" | "fmi2SetBoolean" | "fmi2SetString" => {
                    let ty = match func {
                        "fmi2SetReal" => VarType::Real,
                        "fmi2SetInteger" => VarType::Integer,
                        "fmi2SetBoolean" => VarType::Boolean,
                        _ => VarType::String,
                    };
                    // A variable settable in this state, set to its start value; where none is
                    // settable (or the state allows no set at all) the call is made with n = 0.
                    let v = self.settable(ty, s);
                    let vr = v.map(|v| v.vr);
                    let n = n_of(&vr);
                    let start = v.and_then(|v| v.start.clone()).unwrap_or_default();
                    match ty {
                        VarType::Real => {
                            let x = [start.parse::<f64>().unwrap_or(0.0)];
                            st((api.set_real)(c, vr_ptr(&vr), n, x.as_ptr()))
                        }
                        VarType::Integer => {
                            let x = [start.parse::<c_int>().unwrap_or(0)];
                            st((api.set_integer)(c, vr_ptr(&vr), n, x.as_ptr()))
                        }
                        VarType::Boolean => {
                            let x = [(start == "true" || start == "1") as c_int];
                            st((api.set_boolean)(c, vr_ptr(&vr), n, x.as_ptr()))
                        }
                        VarType::String => {
                            let cs = CString::new(start).unwrap_or_default();
                            let x = [cs.as_ptr()];
                            st((api.set_string)(c, vr_ptr(&vr), n, x.as_ptr()))
                        }
                    }
                }
                "fmi2GetFMUstate" => {
                    let mut p: Fmi2FmuState = null_mut();
                    let s = st((api.get_fmu_state)(c, &mut p));
                    (api.free_fmu_state)(c, &mut p);
                    s
                }
                "fmi2SetFMUstate"
                | "fmi2FreeFMUstate"
                | "fmi2SerializedFMUstateSize"
                | "fmi2SerializeFMUstate"
                | "fmi2DeSerializeFMUstate" => {
                    // A state of this instance in this state, made first (not the call checked).
                    let mut p: Fmi2FmuState = null_mut();
                    (api.get_fmu_state)(c, &mut p);
                    let mut size = 0usize;
                    let mut bytes = Vec::new();
                    if func == "fmi2SerializeFMUstate" || func == "fmi2DeSerializeFMUstate" {
                        (api.serialized_fmu_state_size)(c, p, &mut size);
                        bytes = vec![0u8; size];
                    }
                    if func == "fmi2DeSerializeFMUstate" {
                        (api.serialize_fmu_state)(c, p, bytes.as_mut_ptr() as *mut c_char, size);
                    }
                    i.clear_log();
                    let s = match func {
                        "fmi2SetFMUstate" => st((api.set_fmu_state)(c, p)),
                        "fmi2FreeFMUstate" => st((api.free_fmu_state)(c, &mut p)),
                        "fmi2SerializedFMUstateSize" => {
                            st((api.serialized_fmu_state_size)(c, p, &mut size))
                        }
                        "fmi2SerializeFMUstate" => st((api.serialize_fmu_state)(
                            c,
                            p,
                            bytes.as_mut_ptr() as *mut c_char,
                            size,
                        )),
                        _ => {
                            let mut q: Fmi2FmuState = null_mut();
                            let s = st((api.deserialize_fmu_state)(
                                c,
                                bytes.as_ptr() as *const c_char,
                                size,
                                &mut q,
                            ));
                            (api.free_fmu_state)(c, &mut q);
                            s
                        }
                    };
                    (api.free_fmu_state)(c, &mut p);
                    s
                }
                "fmi2GetDirectionalDerivative" => {
                    let v = get_vr(VarType::Real);
                    let dv = [1.0];
                    st((self.x.dir_der)(
                        c,
                        vr_ptr(&v),
                        n_of(&v),
                        vr_ptr(&v),
                        n_of(&v),
                        dv.as_ptr(),
                        buf_r.as_mut_ptr(),
                    ))
                }
                "fmi2SetRealInputDerivatives" | "fmi2GetRealOutputDerivatives" => {
                    let v = get_vr(VarType::Real);
                    let order = [1 as c_int];
                    let f = if func == "fmi2SetRealInputDerivatives" {
                        self.x.set_in_der
                    } else {
                        self.x.get_out_der
                    };
                    st(f(
                        c,
                        vr_ptr(&v),
                        n_of(&v),
                        order.as_ptr(),
                        buf_r.as_mut_ptr(),
                    ))
                }
                "fmi2DoStep" => st((api.do_step)(c, r.time, H, 1)),
                "fmi2CancelStep" => st((api.cancel_step)(c)),
                "fmi2GetStatus" => st((self.x.get_status)(
                    c,
                    FMI2_DO_STEP_STATUS,
                    buf_i.as_mut_ptr() as *mut c_void,
                )),
                "fmi2GetIntegerStatus" => st((self.x.get_integer_status)(
                    c,
                    FMI2_DO_STEP_STATUS,
                    buf_i.as_mut_ptr() as *mut c_void,
                )),
                "fmi2GetStringStatus" => st((self.x.get_string_status)(
                    c,
                    FMI2_PENDING_STATUS,
                    buf_s.as_mut_ptr() as *mut c_void,
                )),
                "fmi2GetRealStatus" => st((api.get_real_status)(
                    c,
                    FMI2_LAST_SUCCESSFUL_TIME,
                    buf_r.as_mut_ptr(),
                )),
                "fmi2GetBooleanStatus" => st((api.get_boolean_status)(
                    c,
                    FMI2_TERMINATED,
                    buf_i.as_mut_ptr(),
                )),
                other => panic!("no such function {other}"),
            }
        };
        (Some(status), Some(r))
    }
}

/// One check of the outcome of a call: status, log, usability. Returns the cell text.
#[allow(clippy::too_many_arguments)]
fn judge(
    ctx: &Ctx,
    rep: &mut Report,
    what: &str,
    s: St,
    want: Expect,
    got: Option<Fmi2Status>,
    r: Option<&Reached>,
    needs_log: bool,
) -> String {
    rep.calls += 1;
    let mut cell = String::new();
    let got_e = got.map_or(Expect::Void, Expect::Status);
    if got_e != want {
        let name = |e: Expect| match e {
            Expect::Status(s) => s.name().trim_start_matches("fmi2").to_string(),
            Expect::Void => "void".into(),
        };
        rep.mismatches += 1;
        cell = format!("MISMATCH(expected {} got {})", name(want), name(got_e));
        let said = r
            .and_then(|r| r.inst.log().last().map(|m| m.message.clone()))
            .map(|m| format!(" (log: {m})"))
            .unwrap_or_default();
        rep.problems.push(format!(
            "{}: {what} in {}: expected {} got {}{said}",
            ctx.fmu.name(),
            s.short(),
            name(want),
            name(got_e)
        ));
    }
    if let (Some(g), Some(r)) = (got, r) {
        if matches!(g, Fmi2Status::Error | Fmi2Status::Fatal)
            && needs_log
            && !r.inst.log().iter().any(|m| m.status == g)
        {
            rep.unlogged += 1;
            rep.problems.push(format!(
                "{}: {what} in {}: {} without a log message",
                ctx.fmu.name(),
                s.short(),
                g.name()
            ));
            cell.push_str(" NOLOG");
        }
        if g != Fmi2Status::Ok
            && let Err(e) = ctx.usable(r, s)
        {
            rep.mismatches += 1;
            rep.problems.push(format!(
                "{}: after {what} in {} the instance is unusable: {e}",
                ctx.fmu.name(),
                s.short()
            ));
            cell.push_str(" UNUSABLE");
        }
    }
    if cell.is_empty() {
        match got {
            Some(Fmi2Status::Ok) | None => "ok".into(),
            Some(g) => g.name().trim_start_matches("fmi2").to_string(),
        }
    } else {
        cell.trim().to_string()
    }
}

type Misuse = fn(&Ctx, &Reached) -> c_int;

/// Bad arguments, each in a state where the function is otherwise allowed: fmi2Error expected.
/// The flag says whether a log message is possible (not without an instance).
fn misuses(ctx: &Ctx) -> Vec<(String, St, bool, Misuse)> {
    let mut v: Vec<(String, St, bool, Misuse)> = Vec::new();
    let mut add = |n: &str, s: St, log: bool, f: Misuse| v.push((n.to_string(), s, log, f));
    use St::*;
    // SAFETY (every closure): a live instance; the bad pointers are NULL or point to
    // memory the FMU must not use; every other pointer points to a buffer of the length passed.
    add(
        "GetReal(vr = NULL, n = 1)",
        StepComplete,
        true,
        |c, r| unsafe {
            let mut b = [0.0];
            (c.api.get_real)(r.inst.raw(), null(), 1, b.as_mut_ptr())
        },
    );
    add(
        "GetReal(value = NULL, n = 1)",
        StepComplete,
        true,
        |c, r| unsafe { (c.api.get_real)(r.inst.raw(), &0, 1, null_mut()) },
    );
    add("GetReal(unknown vr)", StepComplete, true, |c, r| unsafe {
        let mut b = [0.0];
        (c.api.get_real)(r.inst.raw(), &u32::MAX, 1, b.as_mut_ptr())
    });
    add(
        "GetInteger(unknown vr)",
        StepComplete,
        true,
        |c, r| unsafe {
            let mut b = [0];
            (c.api.get_integer)(r.inst.raw(), &u32::MAX, 1, b.as_mut_ptr())
        },
    );
    add(
        "GetInteger(vr = NULL, n = 1)",
        StepComplete,
        true,
        |c, r| unsafe {
            let mut b = [0];
            (c.api.get_integer)(r.inst.raw(), null(), 1, b.as_mut_ptr())
        },
    );
    add(
        "GetBoolean(unknown vr)",
        StepComplete,
        true,
        |c, r| unsafe {
            let mut b = [0];
            (c.api.get_boolean)(r.inst.raw(), &u32::MAX, 1, b.as_mut_ptr())
        },
    );
    add(
        "GetBoolean(value = NULL, n = 1)",
        StepComplete,
        true,
        |c, r| unsafe { (c.api.get_boolean)(r.inst.raw(), &0, 1, null_mut()) },
    );
    add("GetString(unknown vr)", StepComplete, true, |c, r| unsafe {
        let mut b = [null()];
        (c.api.get_string)(r.inst.raw(), &u32::MAX, 1, b.as_mut_ptr())
    });
    add(
        "GetString(vr = NULL, n = 1)",
        StepComplete,
        true,
        |c, r| unsafe {
            let mut b = [null()];
            (c.api.get_string)(r.inst.raw(), null(), 1, b.as_mut_ptr())
        },
    );
    add(
        "SetReal(vr = NULL, n = 1)",
        StepComplete,
        true,
        |c, r| unsafe { (c.api.set_real)(r.inst.raw(), null(), 1, [0.0].as_ptr()) },
    );
    add(
        "SetReal(value = NULL, n = 1)",
        StepComplete,
        true,
        |c, r| unsafe {
            let vr = c.settable(VarType::Real, StepComplete).map_or(0, |v| v.vr);
            (c.api.set_real)(r.inst.raw(), &vr, 1, null())
        },
    );
    add("SetReal(unknown vr)", StepComplete, true, |c, r| unsafe {
        (c.api.set_real)(r.inst.raw(), &u32::MAX, 1, [0.0].as_ptr())
    });
    if ctx.settable(VarType::Real, StepComplete).is_some() {
        let nan: Misuse = |c, r| unsafe {
            let vr = c.settable(VarType::Real, StepComplete).map_or(0, |v| v.vr);
            (c.api.set_real)(r.inst.raw(), &vr, 1, [f64::NAN].as_ptr())
        };
        let pinf: Misuse = |c, r| unsafe {
            let vr = c.settable(VarType::Real, StepComplete).map_or(0, |v| v.vr);
            (c.api.set_real)(r.inst.raw(), &vr, 1, [f64::INFINITY].as_ptr())
        };
        let ninf: Misuse = |c, r| unsafe {
            let vr = c.settable(VarType::Real, StepComplete).map_or(0, |v| v.vr);
            (c.api.set_real)(r.inst.raw(), &vr, 1, [f64::NEG_INFINITY].as_ptr())
        };
        for (name, f) in [
            ("SetReal(NaN)", nan),
            ("SetReal(+inf)", pinf),
            ("SetReal(-inf)", ninf),
        ] {
            add(name, StepComplete, true, f);
            add(&format!("{name} before init"), Instantiated, true, f);
        }
    }
    if ctx.output(VarType::Real).is_some() {
        add("SetReal(an output)", StepComplete, true, |c, r| unsafe {
            let vr = c.output(VarType::Real).map_or(0, |v| v.vr);
            (c.api.set_real)(r.inst.raw(), &vr, 1, [0.0].as_ptr())
        });
    }
    if ctx
        .vars
        .iter()
        .any(|v| v.ty == VarType::Real && v.causality == "parameter" && v.variability == "fixed")
    {
        add(
            "SetReal(fixed parameter after init)",
            StepComplete,
            true,
            |c, r| unsafe {
                let v = c
                    .vars
                    .iter()
                    .find(|v| {
                        v.ty == VarType::Real
                            && v.causality == "parameter"
                            && v.variability == "fixed"
                    })
                    .expect("checked");
                let x = [v
                    .start
                    .as_deref()
                    .and_then(|s| s.parse().ok())
                    .unwrap_or(0.0)];
                (c.api.set_real)(r.inst.raw(), &v.vr, 1, x.as_ptr())
            },
        );
    }
    add(
        "SetInteger(unknown vr)",
        Instantiated,
        true,
        |c, r| unsafe { (c.api.set_integer)(r.inst.raw(), &u32::MAX, 1, [0].as_ptr()) },
    );
    add(
        "SetInteger(vr = NULL, n = 1)",
        Instantiated,
        true,
        |c, r| unsafe { (c.api.set_integer)(r.inst.raw(), null(), 1, [0].as_ptr()) },
    );
    add(
        "SetBoolean(unknown vr)",
        Instantiated,
        true,
        |c, r| unsafe { (c.api.set_boolean)(r.inst.raw(), &u32::MAX, 1, [0].as_ptr()) },
    );
    add(
        "SetBoolean(value = NULL, n = 1)",
        Instantiated,
        true,
        |c, r| unsafe { (c.api.set_boolean)(r.inst.raw(), &0, 1, null()) },
    );
    add("SetString(unknown vr)", Instantiated, true, |c, r| unsafe {
        (c.api.set_string)(r.inst.raw(), &u32::MAX, 1, [c"x".as_ptr()].as_ptr())
    });
    add(
        "SetString(vr = NULL, n = 1)",
        Instantiated,
        true,
        |c, r| unsafe { (c.api.set_string)(r.inst.raw(), null(), 1, [c"x".as_ptr()].as_ptr()) },
    );
    add(
        "SetDebugLogging(categories = NULL, n = 1)",
        StepComplete,
        true,
        |c, r| unsafe { (c.api.set_debug_logging)(r.inst.raw(), 1, 1, null()) },
    );
    add(
        "SetDebugLogging(unknown category)",
        StepComplete,
        true,
        |c, r| unsafe {
            let cats = [c"logNoSuchCategory".as_ptr()];
            (c.api.set_debug_logging)(r.inst.raw(), 1, 1, cats.as_ptr())
        },
    );
    add(
        "SetDebugLogging(category NULL)",
        StepComplete,
        true,
        |c, r| unsafe {
            let cats = [null()];
            (c.api.set_debug_logging)(r.inst.raw(), 1, 1, cats.as_ptr())
        },
    );
    add(
        "SetupExperiment(startTime NaN)",
        Instantiated,
        true,
        |c, r| unsafe { (c.api.setup_experiment)(r.inst.raw(), 0, 0.0, f64::NAN, 0, 0.0) },
    );
    add(
        "SetupExperiment(stopTime < startTime)",
        Instantiated,
        true,
        |c, r| unsafe { (c.api.setup_experiment)(r.inst.raw(), 0, 0.0, 1.0, 1, 0.5) },
    );
    add(
        "SetupExperiment(stopTime inf)",
        Instantiated,
        true,
        |c, r| unsafe { (c.api.setup_experiment)(r.inst.raw(), 0, 0.0, 0.0, 1, f64::INFINITY) },
    );
    add("DoStep(h = 0)", StepComplete, true, |c, r| unsafe {
        (c.api.do_step)(r.inst.raw(), r.time, 0.0, 1)
    });
    add("DoStep(h < 0)", StepComplete, true, |c, r| unsafe {
        (c.api.do_step)(r.inst.raw(), r.time, -H, 1)
    });
    add("DoStep(h NaN)", StepComplete, true, |c, r| unsafe {
        (c.api.do_step)(r.inst.raw(), r.time, f64::NAN, 1)
    });
    add("DoStep(h inf)", StepComplete, true, |c, r| unsafe {
        (c.api.do_step)(r.inst.raw(), r.time, f64::INFINITY, 1)
    });
    add(
        "DoStep(t ahead: discontinuous)",
        StepComplete,
        true,
        |c, r| unsafe { (c.api.do_step)(r.inst.raw(), r.time + 1.0, H, 1) },
    );
    add(
        "DoStep(t behind: discontinuous)",
        StepComplete,
        true,
        |c, r| unsafe { (c.api.do_step)(r.inst.raw(), r.time - H, H, 1) },
    );
    add("DoStep(t NaN)", StepComplete, true, |c, r| unsafe {
        (c.api.do_step)(r.inst.raw(), f64::NAN, H, 1)
    });
    add(
        "GetFMUstate(FMUstate* = NULL)",
        StepComplete,
        true,
        |c, r| unsafe { (c.api.get_fmu_state)(r.inst.raw(), null_mut()) },
    );
    add("SetFMUstate(NULL)", StepComplete, true, |c, r| unsafe {
        (c.api.set_fmu_state)(r.inst.raw(), null_mut())
    });
    add(
        "SetFMUstate(foreign pointer)",
        StepComplete,
        true,
        |c, r| unsafe {
            let mut junk = [0u64; 32];
            (c.api.set_fmu_state)(r.inst.raw(), junk.as_mut_ptr() as Fmi2FmuState)
        },
    );
    add(
        "SetFMUstate(state of another instance)",
        StepComplete,
        true,
        |c, r| unsafe {
            let Ok(other) = Instance::new(&c.fmu, "other", opts()) else {
                return Fmi2Status::Ok as c_int; // reported as a mismatch
            };
            let mut p: Fmi2FmuState = null_mut();
            (c.api.get_fmu_state)(other.raw(), &mut p);
            let s = (c.api.set_fmu_state)(r.inst.raw(), p);
            (c.api.free_fmu_state)(other.raw(), &mut p);
            s
        },
    );
    add(
        "FreeFMUstate(FMUstate* = NULL)",
        StepComplete,
        true,
        |c, r| unsafe { (c.api.free_fmu_state)(r.inst.raw(), null_mut()) },
    );
    add(
        "FreeFMUstate(foreign pointer)",
        StepComplete,
        true,
        |c, r| unsafe {
            let mut junk = [0u64; 32];
            let mut p = junk.as_mut_ptr() as Fmi2FmuState;
            (c.api.free_fmu_state)(r.inst.raw(), &mut p)
        },
    );
    add(
        "SerializedFMUstateSize(size = NULL)",
        StepComplete,
        true,
        |c, r| unsafe {
            let mut p: Fmi2FmuState = null_mut();
            (c.api.get_fmu_state)(r.inst.raw(), &mut p);
            r.inst.clear_log();
            let s = (c.api.serialized_fmu_state_size)(r.inst.raw(), p, null_mut());
            (c.api.free_fmu_state)(r.inst.raw(), &mut p);
            s
        },
    );
    add(
        "SerializedFMUstateSize(foreign pointer)",
        StepComplete,
        true,
        |c, r| unsafe {
            let mut junk = [0u64; 32];
            let mut n = 0usize;
            (c.api.serialized_fmu_state_size)(
                r.inst.raw(),
                junk.as_mut_ptr() as Fmi2FmuState,
                &mut n,
            )
        },
    );
    add(
        "SerializeFMUstate(buffer too small)",
        StepComplete,
        true,
        |c, r| unsafe {
            let mut p: Fmi2FmuState = null_mut();
            let api = &c.api;
            (api.get_fmu_state)(r.inst.raw(), &mut p);
            let mut n = 0usize;
            (api.serialized_fmu_state_size)(r.inst.raw(), p, &mut n);
            let mut b = vec![0u8; n];
            r.inst.clear_log();
            let s = (api.serialize_fmu_state)(
                r.inst.raw(),
                p,
                b.as_mut_ptr() as *mut c_char,
                n.saturating_sub(1),
            );
            (api.free_fmu_state)(r.inst.raw(), &mut p);
            s
        },
    );
    add(
        "SerializeFMUstate(buffer NULL)",
        StepComplete,
        true,
        |c, r| unsafe {
            let mut p: Fmi2FmuState = null_mut();
            let api = &c.api;
            (api.get_fmu_state)(r.inst.raw(), &mut p);
            r.inst.clear_log();
            let s = (api.serialize_fmu_state)(r.inst.raw(), p, null_mut(), 1 << 20);
            (api.free_fmu_state)(r.inst.raw(), &mut p);
            s
        },
    );
    add(
        "SerializeFMUstate(foreign pointer)",
        StepComplete,
        true,
        |c, r| unsafe {
            let mut junk = [0u64; 32];
            let mut b = [0u8; 64];
            (c.api.serialize_fmu_state)(
                r.inst.raw(),
                junk.as_mut_ptr() as Fmi2FmuState,
                b.as_mut_ptr() as *mut c_char,
                b.len(),
            )
        },
    );
    fn deser(c: &Ctx, r: &Reached, bytes: &[u8]) -> c_int {
        let mut q: Fmi2FmuState = null_mut();
        // SAFETY: live instance, `bytes` valid for its length.
        unsafe {
            let s = (c.api.deserialize_fmu_state)(
                r.inst.raw(),
                if bytes.is_empty() {
                    null()
                } else {
                    bytes.as_ptr() as *const c_char
                },
                bytes.len(),
                &mut q,
            );
            if !q.is_null() {
                (c.api.free_fmu_state)(r.inst.raw(), &mut q);
            }
            s
        }
    }
    fn good_bytes(r: &Reached) -> Vec<u8> {
        let b = r.inst.serialize_state().unwrap_or_default();
        r.inst.clear_log();
        b
    }
    add(
        "DeSerializeFMUstate(random bytes)",
        StepComplete,
        true,
        |c, r| {
            let b: Vec<u8> = (0..300u32).map(|k| (k * 37 % 251) as u8).collect();
            deser(c, r, &b)
        },
    );
    add(
        "DeSerializeFMUstate(truncated)",
        StepComplete,
        true,
        |c, r| {
            let b = good_bytes(r);
            deser(c, r, &b[..b.len() / 2])
        },
    );
    add(
        "DeSerializeFMUstate(one bit flipped)",
        StepComplete,
        true,
        |c, r| {
            let mut b = good_bytes(r);
            let k = b.len() / 2;
            if let Some(x) = b.get_mut(k) {
                *x ^= 0x10;
            }
            deser(c, r, &b)
        },
    );
    add(
        "DeSerializeFMUstate(NULL bytes, size 0)",
        StepComplete,
        true,
        |c, r| deser(c, r, &[]),
    );
    add(
        "DeSerializeFMUstate(NULL bytes, size 100)",
        StepComplete,
        true,
        |c, r| unsafe {
            let mut q: Fmi2FmuState = null_mut();
            (c.api.deserialize_fmu_state)(r.inst.raw(), null(), 100, &mut q)
        },
    );
    add(
        "DeSerializeFMUstate(FMUstate* = NULL)",
        StepComplete,
        true,
        |c, r| unsafe {
            let b = good_bytes(r);
            (c.api.deserialize_fmu_state)(
                r.inst.raw(),
                b.as_ptr() as *const c_char,
                b.len(),
                null_mut(),
            )
        },
    );
    if ctx.foreign_state.is_some() {
        add(
            "DeSerializeFMUstate(state of another FMU)",
            StepComplete,
            true,
            |c, r| deser(c, r, c.foreign_state.as_deref().unwrap_or_default()),
        );
    }
    add(
        "GetRealStatus(fmi2DoStepStatus)",
        StepComplete,
        true,
        |c, r| unsafe {
            let mut x = 0.0;
            (c.api.get_real_status)(r.inst.raw(), FMI2_DO_STEP_STATUS, &mut x)
        },
    );
    add(
        "GetRealStatus(kind 99)",
        StepComplete,
        true,
        |c, r| unsafe {
            let mut x = 0.0;
            (c.api.get_real_status)(r.inst.raw(), 99, &mut x)
        },
    );
    add(
        "GetRealStatus(value = NULL)",
        StepComplete,
        true,
        |c, r| unsafe {
            (c.api.get_real_status)(r.inst.raw(), FMI2_LAST_SUCCESSFUL_TIME, null_mut())
        },
    );
    add(
        "GetBooleanStatus(fmi2LastSuccessfulTime)",
        StepComplete,
        true,
        |c, r| unsafe {
            let mut x = 0;
            (c.api.get_boolean_status)(r.inst.raw(), FMI2_LAST_SUCCESSFUL_TIME, &mut x)
        },
    );
    add(
        "GetBooleanStatus(value = NULL)",
        StepFailed,
        true,
        |c, r| unsafe { (c.api.get_boolean_status)(r.inst.raw(), FMI2_TERMINATED, null_mut()) },
    );
    add(
        "GetStatus(value = NULL)",
        StepComplete,
        true,
        |c, r| unsafe { (c.x.get_status)(r.inst.raw(), FMI2_DO_STEP_STATUS, null_mut()) },
    );
    add(
        "GetIntegerStatus(value = NULL)",
        StepComplete,
        true,
        |c, r| unsafe { (c.x.get_integer_status)(r.inst.raw(), FMI2_DO_STEP_STATUS, null_mut()) },
    );
    add(
        "GetStringStatus(value = NULL)",
        StepComplete,
        true,
        |c, r| unsafe { (c.x.get_string_status)(r.inst.raw(), FMI2_PENDING_STATUS, null_mut()) },
    );
    // No instance: fmi2Error, and no logger to tell.
    add(
        "DoStep(component = NULL)",
        StepComplete,
        false,
        |c, _| unsafe { (c.api.do_step)(null_mut(), 0.0, H, 1) },
    );
    add(
        "GetReal(component = NULL)",
        StepComplete,
        false,
        |c, _| unsafe {
            let mut b = [0.0];
            (c.api.get_real)(null_mut(), &0, 1, b.as_mut_ptr())
        },
    );
    add(
        "Reset(component = NULL)",
        StepComplete,
        false,
        |c, _| unsafe { (c.api.reset)(null_mut()) },
    );
    add(
        "GetFMUstate(component = NULL)",
        StepComplete,
        false,
        |c, _| unsafe {
            let mut p: Fmi2FmuState = null_mut();
            (c.api.get_fmu_state)(null_mut(), &mut p)
        },
    );
    add(
        "DoStep(component = foreign pointer)",
        StepComplete,
        false,
        |c, _| unsafe {
            let mut junk = [0u64; 64];
            (c.api.do_step)(junk.as_mut_ptr() as Fmi2Component, 0.0, H, 1)
        },
    );
    add(
        "Terminate(component = freed instance)",
        StepComplete,
        false,
        |c, _| unsafe {
            let Ok(i) = Instance::new(&c.fmu, "gone", opts()) else {
                return Fmi2Status::Ok as c_int;
            };
            let raw = i.raw();
            drop(i);
            (c.api.terminate)(raw)
        },
    );
    v
}

/// Instantiate with bad arguments: NULL and a log message expected.
fn instantiate_misuse(ctx: &Ctx, rep: &mut Report, lines: &mut Vec<String>) {
    let f = &ctx.fmu;
    let guid = f.instantiation_token().to_string();
    let cases: [(&str, Result<Instance, gridfmu::fmi::import::ImportError>); 3] = [
        (
            "Instantiate(wrong GUID)",
            Instance::with_guid(f, "x", "{00000000-0000-0000-0000-000000000000}", opts()),
        ),
        ("Instantiate(empty name)", Instance::new(f, "", opts())),
        (
            "Instantiate(fmi2ModelExchange)",
            Instance::instantiate_as(f, "me", &guid, FMI2_MODEL_EXCHANGE, opts()),
        ),
    ];
    for (what, r) in cases {
        rep.calls += 1;
        let cell = match r {
            Ok(_) => {
                rep.mismatches += 1;
                rep.problems.push(format!(
                    "{}: {what}: expected NULL got an instance",
                    f.name()
                ));
                "MISMATCH(expected NULL got an instance)".to_string()
            }
            Err(e) => {
                // The importer appends the FMU's log messages to the error (": <message>").
                let msg = e.to_string();
                if msg.ends_with("failed") {
                    rep.unlogged += 1;
                    rep.problems
                        .push(format!("{}: {what}: NULL without a log message", f.name()));
                    "NULL NOLOG".to_string()
                } else {
                    "NULL ok".to_string()
                }
            }
        };
        lines.push(format!("  {what:<48} {:<14} {cell}", "-"));
    }
    // Still instantiable afterwards.
    rep.calls += 1;
    if Instance::new(f, "after", opts()).is_err() {
        rep.mismatches += 1;
        rep.problems
            .push(format!("{}: cannot instantiate after refusals", f.name()));
    }
}

/// The matrix of one FMU; `foreign` is another FMU whose states must be refused.
pub fn check_fmu(path: &Path, foreign: Option<&Path>) -> Result<Report, String> {
    let ctx = Ctx::new(path, foreign)?;
    let mut rep = Report::default();
    println!("\n== {} ({})", ctx.fmu.name(), path.display());
    // Columns: which states are reachable.
    let mut reachable = Vec::new();
    for s in STATES {
        match ctx.reach(s) {
            Reach::Ok(_) => reachable.push(true),
            Reach::NotReachable(why) => {
                println!("   {}: not reachable ({why}); skipped", s.short());
                reachable.push(false);
            }
            Reach::Failed(e) => {
                rep.mismatches += 1;
                rep.problems.push(format!("{}: {e}", ctx.fmu.name()));
                println!("   {}: FAILED to reach: {e}", s.short());
                reachable.push(false);
            }
        }
    }
    let w = 15;
    let mut header = format!("{:<30}", "function");
    for s in STATES {
        header.push_str(&format!(" {:<w$}", s.short()));
    }
    println!(
        "cells: ok = fmi2OK as expected; Error/Discard = that status, as expected; n/r = state not \
         reachable; MISMATCH(expected X got Y); NOLOG = no log message; UNUSABLE = the instance \
         no longer did what its state allows"
    );
    println!("{header}");
    for func in FUNCTIONS {
        let mut line = format!("{func:<30}");
        for (k, s) in STATES.iter().copied().enumerate() {
            let cell = if !reachable[k] {
                "n/r".to_string()
            } else {
                match ctx.reach(s) {
                    Reach::Ok(r) => {
                        let want = expected(func, s, ctx.can_state);
                        r.inst.clear_log();
                        let (got, r) = ctx.call(func, r, s);
                        judge(&ctx, &mut rep, func, s, want, got, r.as_ref(), true)
                    }
                    Reach::NotReachable(_) => "n/r".into(),
                    Reach::Failed(e) => {
                        rep.mismatches += 1;
                        rep.problems.push(e);
                        "REACH FAILED".into()
                    }
                }
            };
            line.push_str(&format!(" {cell:<w$}"));
        }
        println!("{line}");
    }
    println!("bad arguments (fmi2Error expected, instance usable afterwards):");
    let mut lines = Vec::new();
    instantiate_misuse(&ctx, &mut rep, &mut lines);
    for (what, s, log, f) in misuses(&ctx) {
        let k = STATES.iter().position(|x| *x == s).unwrap_or(0);
        if !reachable[k] {
            lines.push(format!("  {what:<48} {:<14} n/r", s.short()));
            continue;
        }
        let cell = match ctx.reach(s) {
            Reach::Ok(r) => {
                r.inst.clear_log();
                let got = st(f(&ctx, &r));
                judge(
                    &ctx,
                    &mut rep,
                    &what,
                    s,
                    Expect::Status(Fmi2Status::Error),
                    Some(got),
                    Some(&r),
                    log,
                )
            }
            Reach::NotReachable(_) => "n/r".into(),
            Reach::Failed(e) => {
                rep.mismatches += 1;
                rep.problems.push(e);
                "REACH FAILED".into()
            }
        };
        lines.push(format!("  {what:<48} {:<14} {cell}", s.short()));
    }
    for l in lines {
        println!("{l}");
    }
    Ok(rep)
}

/// The generationTool of an FMU archive, read without loading its binary.
fn generation_tool(path: &Path) -> Result<Option<String>, String> {
    let f = std::fs::File::open(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut z = zip::ZipArchive::new(f).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut xml = String::new();
    z.by_name("modelDescription.xml")
        .map_err(|e| format!("{}: {e}", path.display()))?
        .read_to_string(&mut xml)
        .map_err(|e| format!("{}: {e}", path.display()))?;
    let md = ModelDescription::from_xml(&xml).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(md.generation_tool)
}

/// The gridfmu FMUs of a folder, sorted; others are skipped with a note.
pub fn gridfmu_fmus(dir: &Path) -> Result<Vec<PathBuf>, String> {
    let mut all: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(|e| format!("{}: {e}", dir.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "fmu"))
        .collect();
    all.sort();
    let mut out = Vec::new();
    for p in all {
        match generation_tool(&p) {
            Ok(Some(t)) if t.starts_with("gridfmu") => out.push(p),
            Ok(t) => println!(
                "skipping {}: generationTool {:?} is not gridfmu",
                p.display(),
                t.unwrap_or_default()
            ),
            Err(e) => println!("skipping {}: {e}", p.display()),
        }
    }
    Ok(out)
}

/// The matrix of every gridfmu FMU in `dir` (each also serves as the "other FMU" of the next).
pub fn check_dir(dir: &Path) -> Result<Report, String> {
    let fmus = gridfmu_fmus(dir)?;
    if fmus.is_empty() {
        return Err(format!("no gridfmu FMU in {}", dir.display()));
    }
    let mut rep = Report::default();
    for (k, p) in fmus.iter().enumerate() {
        let other = (fmus.len() > 1).then(|| fmus[(k + 1) % fmus.len()].as_path());
        rep.add(check_fmu(p, other)?);
    }
    if !rep.problems.is_empty() {
        println!("\nproblems:");
        for p in &rep.problems {
            println!("  {p}");
        }
    }
    Ok(rep)
}

fn main() {
    let Some(dir) = std::env::args().nth(1) else {
        eprintln!("usage: conformance DIR   (checks every gridfmu *.fmu in DIR)");
        std::process::exit(2);
    };
    let t0 = std::time::Instant::now();
    match check_dir(Path::new(&dir)) {
        Ok(rep) => {
            println!("{}", rep.summary());
            println!("run time {:.2} s", t0.elapsed().as_secs_f64());
            if rep.mismatches + rep.unlogged > 0 {
                std::process::exit(1);
            }
        }
        Err(e) => {
            eprintln!("conformance: {e}");
            std::process::exit(2);
        }
    }
}
