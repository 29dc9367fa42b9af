//! The FMI 3.0 conformance matrix (issue 15; the FMI 3.0 twin of `examples/conformance.rs`).
//!
//! `cargo run --release --example conformance3 -- DIR` loads every `*.fmu` in DIR whose
//! modelDescription.xml says `fmiVersion="3.0"` (others are skipped with a note) with libloading,
//! as an FMI 3.0 host does (gridfmu's importer reads FMI 2.0 only), and, for every state of the
//! FMI 3.0 co-simulation state machine a host can reach, calls each of the 75 functions of
//! `fmi3FunctionTypes.h` on a fresh instance with valid arguments, then a list of NULL /
//! out-of-range arguments. Each status is compared with [`expected`], a table written from the
//! FMI 3.0 standard (docs/2_2_common_mechanisms.adoc, docs/2_3_common_states.adoc,
//! docs/4_2_co-simulation_api.adoc of modelica/fmi-standard; each row group cites its section)
//! and the capability flags the FMU declares, not from gridfmu's own state table. Every status
//! other than fmi3OK must come with a log message of that status (§2.3 "Super State: FMU State
//! Settable", `logMessage`), and after every fmi3Error the instance must behave as Terminated
//! (§2.3: "If any function called in super state FMUStateSettable returns fmi3Error, the FMU
//! enters state Terminated"): a getter still works, a call the previous state allowed and
//! Terminated does not is refused, and fmi3Reset brings the instance back. Prints the matrix and
//! `conformance (FMI 3.0): N calls tried, M mismatches, K errors without a log message`; exits
//! non-zero if M + K > 0. `tests/fmi3_conformance.rs` runs the same code on freshly exported
//! FMUs.
//!
//! Value references, types, causalities and capability flags are read from the FMU's
//! modelDescription.xml at run time (a light scan, no FMI 3.0 parser); array variables (with
//! `<Dimension>` children) are never taken for scalars.

use std::collections::HashMap;
use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::io::Read;
use std::path::{Path, PathBuf};
use std::ptr::{null, null_mut};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

use gridfmu::fmi::types::fmi3_fn::{
    DeserializeFmuState, DoStep, EnterInitializationMode, FreeInstance, GetFmuState,
    InstantiateCoSimulation, SerializeFmuState, SerializedFmuStateSize, SetFmuState, Unary,
};

/// `fmi3Status` (fmi3FunctionTypes.h).
pub const OK: i32 = 0;
/// fmi3Warning.
pub const WARNING: i32 = 1;
/// fmi3Discard.
pub const DISCARD: i32 = 2;
/// fmi3Error.
pub const ERROR: i32 = 3;
/// fmi3Fatal.
pub const FATAL: i32 = 4;

fn status_name(s: i32) -> String {
    match s {
        OK => "OK".into(),
        WARNING => "Warning".into(),
        DISCARD => "Discard".into(),
        ERROR => "Error".into(),
        FATAL => "Fatal".into(),
        x => format!("status {x}"),
    }
}

/// The 75 functions of fmi3FunctionTypes.h, in its order: the rows of the matrix.
pub const FUNCTIONS: [&str; 75] = [
    "fmi3GetVersion",
    "fmi3SetDebugLogging",
    "fmi3InstantiateModelExchange",
    "fmi3InstantiateCoSimulation",
    "fmi3InstantiateScheduledExecution",
    "fmi3FreeInstance",
    "fmi3EnterInitializationMode",
    "fmi3ExitInitializationMode",
    "fmi3EnterEventMode",
    "fmi3Terminate",
    "fmi3Reset",
    "fmi3GetFloat32",
    "fmi3GetFloat64",
    "fmi3GetInt8",
    "fmi3GetUInt8",
    "fmi3GetInt16",
    "fmi3GetUInt16",
    "fmi3GetInt32",
    "fmi3GetUInt32",
    "fmi3GetInt64",
    "fmi3GetUInt64",
    "fmi3GetBoolean",
    "fmi3GetString",
    "fmi3GetBinary",
    "fmi3GetClock",
    "fmi3SetFloat32",
    "fmi3SetFloat64",
    "fmi3SetInt8",
    "fmi3SetUInt8",
    "fmi3SetInt16",
    "fmi3SetUInt16",
    "fmi3SetInt32",
    "fmi3SetUInt32",
    "fmi3SetInt64",
    "fmi3SetUInt64",
    "fmi3SetBoolean",
    "fmi3SetString",
    "fmi3SetBinary",
    "fmi3SetClock",
    "fmi3GetNumberOfVariableDependencies",
    "fmi3GetVariableDependencies",
    "fmi3GetFMUState",
    "fmi3SetFMUState",
    "fmi3FreeFMUState",
    "fmi3SerializedFMUStateSize",
    "fmi3SerializeFMUState",
    "fmi3DeserializeFMUState",
    "fmi3GetDirectionalDerivative",
    "fmi3GetAdjointDerivative",
    "fmi3EnterConfigurationMode",
    "fmi3ExitConfigurationMode",
    "fmi3GetIntervalDecimal",
    "fmi3GetIntervalFraction",
    "fmi3GetShiftDecimal",
    "fmi3GetShiftFraction",
    "fmi3SetIntervalDecimal",
    "fmi3SetIntervalFraction",
    "fmi3SetShiftDecimal",
    "fmi3SetShiftFraction",
    "fmi3EvaluateDiscreteStates",
    "fmi3UpdateDiscreteStates",
    "fmi3EnterContinuousTimeMode",
    "fmi3CompletedIntegratorStep",
    "fmi3SetTime",
    "fmi3SetContinuousStates",
    "fmi3GetContinuousStateDerivatives",
    "fmi3GetEventIndicators",
    "fmi3GetContinuousStates",
    "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfEventIndicators",
    "fmi3GetNumberOfContinuousStates",
    "fmi3EnterStepMode",
    "fmi3GetOutputDerivatives",
    "fmi3DoStep",
    "fmi3ActivateModelPartition",
];

// ---------------------------------------------------------------------------------------------
// The C signatures of fmi3FunctionTypes.h not in gridfmu::fmi::types::fmi3_fn.

type Inst3 = *mut c_void;
type LogCb = gridfmu::fmi::types::Fmi3LogMessageCallback;
type GetVersion = unsafe extern "C" fn() -> *const c_char;
type SetDebugLogging = unsafe extern "C" fn(Inst3, bool, usize, *const *const c_char) -> i32;
type InstantiateMe = unsafe extern "C" fn(
    *const c_char,
    *const c_char,
    *const c_char,
    bool,
    bool,
    *mut c_void,
    LogCb,
) -> Inst3;
type InstantiateSe = unsafe extern "C" fn(
    *const c_char,
    *const c_char,
    *const c_char,
    bool,
    bool,
    *mut c_void,
    LogCb,
    *const c_void,
    *const c_void,
    *const c_void,
) -> Inst3;
type Getter<T> = unsafe extern "C" fn(Inst3, *const u32, usize, *mut T, usize) -> i32;
type Setter<T> = unsafe extern "C" fn(Inst3, *const u32, usize, *const T, usize) -> i32;
type GetBinary =
    unsafe extern "C" fn(Inst3, *const u32, usize, *mut usize, *mut *const u8, usize) -> i32;
type SetBinary =
    unsafe extern "C" fn(Inst3, *const u32, usize, *const usize, *const *const u8, usize) -> i32;
type GetClock = unsafe extern "C" fn(Inst3, *const u32, usize, *mut bool) -> i32;
type SetClock = unsafe extern "C" fn(Inst3, *const u32, usize, *const bool) -> i32;
type NumberOfDependencies = unsafe extern "C" fn(Inst3, u32, *mut usize) -> i32;
type Dependencies =
    unsafe extern "C" fn(Inst3, u32, *mut usize, *mut u32, *mut usize, *mut c_int, usize) -> i32;
type Derivative = unsafe extern "C" fn(
    Inst3,
    *const u32,
    usize,
    *const u32,
    usize,
    *const f64,
    usize,
    *mut f64,
    usize,
) -> i32;
type GetIntervalDecimal =
    unsafe extern "C" fn(Inst3, *const u32, usize, *mut f64, *mut c_int) -> i32;
type GetIntervalFraction =
    unsafe extern "C" fn(Inst3, *const u32, usize, *mut u64, *mut u64, *mut c_int) -> i32;
type GetShiftDecimal = unsafe extern "C" fn(Inst3, *const u32, usize, *mut f64) -> i32;
type GetShiftFraction = unsafe extern "C" fn(Inst3, *const u32, usize, *mut u64, *mut u64) -> i32;
type SetDecimal = unsafe extern "C" fn(Inst3, *const u32, usize, *const f64) -> i32;
type SetFraction = unsafe extern "C" fn(Inst3, *const u32, usize, *const u64, *const u64) -> i32;
type UpdateDiscreteStates = unsafe extern "C" fn(
    Inst3,
    *mut bool,
    *mut bool,
    *mut bool,
    *mut bool,
    *mut bool,
    *mut f64,
) -> i32;
type CompletedIntegratorStep = unsafe extern "C" fn(Inst3, bool, *mut bool, *mut bool) -> i32;
type SetTime = unsafe extern "C" fn(Inst3, f64) -> i32;
type SetStates = unsafe extern "C" fn(Inst3, *const f64, usize) -> i32;
type GetStates = unsafe extern "C" fn(Inst3, *mut f64, usize) -> i32;
type GetCount = unsafe extern "C" fn(Inst3, *mut usize) -> i32;
type OutputDerivatives =
    unsafe extern "C" fn(Inst3, *const u32, usize, *const i32, *mut f64, usize) -> i32;
type ActivateModelPartition = unsafe extern "C" fn(Inst3, u32, f64) -> i32;

// ---------------------------------------------------------------------------------------------
// Log messages, tagged with the instanceEnvironment of their instance.

static LOG: Mutex<Vec<(usize, i32, String)>> = Mutex::new(Vec::new());
static NEXT_ENV: AtomicUsize = AtomicUsize::new(1);

unsafe extern "C" fn log_message(
    env: *mut c_void,
    status: i32,
    _category: *const c_char,
    message: *const c_char,
) {
    let m = if message.is_null() {
        String::new()
    } else {
        // SAFETY: the FMU passes a NUL-terminated message.
        unsafe { CStr::from_ptr(message) }
            .to_string_lossy()
            .into_owned()
    };
    if let Ok(mut l) = LOG.lock() {
        l.push((env as usize, status, m));
    }
}

fn new_env() -> usize {
    NEXT_ENV.fetch_add(1, Ordering::Relaxed)
}

fn messages(env: usize) -> Vec<(i32, String)> {
    LOG.lock()
        .map(|l| {
            l.iter()
                .filter(|(e, _, _)| *e == env)
                .map(|(_, s, m)| (*s, m.clone()))
                .collect()
        })
        .unwrap_or_default()
}

fn clear_messages(env: usize) {
    if let Ok(mut l) = LOG.lock() {
        l.retain(|(e, _, _)| *e != env);
    }
}

// ---------------------------------------------------------------------------------------------
// A light scan of an FMI 3.0 modelDescription.xml.

/// One variable of the description.
#[derive(Debug, Clone)]
pub struct Var {
    /// Its name.
    pub name: String,
    /// Its FMI 3.0 value reference.
    pub vr: u32,
    /// Its element name: Float64, Int32, Boolean, String, …
    pub ty: String,
    /// causality (default local).
    pub causality: String,
    /// variability (default continuous for floats, discrete otherwise).
    pub variability: String,
    /// initial, if stated.
    pub initial: Option<String>,
    /// The start attribute, if any.
    pub start: Option<String>,
    /// None for a scalar; for an array the number of elements (None inside when a dimension
    /// is set by a structural parameter).
    pub elements: Option<Option<usize>>,
}

/// The capability flags of `<CoSimulation>` and what else decides the expected table.
#[derive(Debug, Clone, Copy, Default)]
pub struct Caps {
    /// canGetAndSetFMUState.
    pub can_get_set_state: bool,
    /// canSerializeFMUState.
    pub can_serialize_state: bool,
    /// hasEventMode (the matrix instantiates with eventModeUsed = false regardless).
    pub has_event_mode: bool,
    /// providesDirectionalDerivatives.
    pub directional: bool,
    /// providesAdjointDerivatives.
    pub adjoint: bool,
    /// providesPerElementDependencies.
    pub per_element_dependencies: bool,
    /// maxOutputDerivativeOrder > 0.
    pub output_derivatives: bool,
    /// A `<ModelExchange>` element.
    pub model_exchange: bool,
    /// A `<ScheduledExecution>` element.
    pub scheduled_execution: bool,
    /// A variable of causality structuralParameter.
    pub structural: bool,
    /// A structural parameter of variability tunable.
    pub tunable_structural: bool,
}

/// What the matrix reads from modelDescription.xml.
#[derive(Debug, Clone)]
pub struct Desc {
    /// fmiVersion.
    pub fmi_version: String,
    /// modelName.
    pub model_name: String,
    /// The modelIdentifier of `<CoSimulation>`.
    pub model_identifier: String,
    /// instantiationToken.
    pub token: String,
    /// Capability flags.
    pub caps: Caps,
    /// The variables, in document order.
    pub vars: Vec<Var>,
}

fn unescape(s: &str) -> String {
    s.replace("&quot;", "\"")
        .replace("&apos;", "'")
        .replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&amp;", "&")
}

/// The end of the tag starting at `s` (after its '<'): the index of its '>' outside quotes.
fn tag_end(s: &str) -> Option<usize> {
    let mut quote = None;
    for (k, c) in s.char_indices() {
        match (quote, c) {
            (None, '"' | '\'') => quote = Some(c),
            (Some(q), c) if c == q => quote = None,
            (None, '>') => return Some(k),
            _ => {}
        }
    }
    None
}

/// The attributes of a tag's text (`Float64 name="x" …`).
fn attrs(tag: &str) -> HashMap<String, String> {
    let mut out = HashMap::new();
    let mut rest = tag;
    while let Some(eq) = rest.find('=') {
        let name = rest[..eq]
            .rsplit(|c: char| c.is_whitespace())
            .next()
            .unwrap_or("")
            .to_string();
        let after = rest[eq + 1..].trim_start();
        let Some(q) = after.chars().next().filter(|c| *c == '"' || *c == '\'') else {
            break;
        };
        let body = &after[1..];
        let Some(end) = body.find(q) else { break };
        out.insert(name, unescape(&body[..end]));
        rest = &body[end + 1..];
    }
    out
}

/// The attributes of the first `<name …>` element of `xml`.
fn element_attrs(xml: &str, name: &str) -> Option<HashMap<String, String>> {
    let open = format!("<{name}");
    let mut from = 0;
    while let Some(p) = xml[from..].find(&open) {
        let s = &xml[from + p + 1..];
        let next = s[name.len()..].chars().next();
        if matches!(next, Some(c) if c.is_whitespace() || c == '>' || c == '/') {
            let end = tag_end(s)?;
            return Some(attrs(&s[name.len()..end]));
        }
        from += p + 1;
    }
    None
}

const VAR_TYPES: [&str; 15] = [
    "Float32",
    "Float64",
    "Int8",
    "UInt8",
    "Int16",
    "UInt16",
    "Int32",
    "UInt32",
    "Int64",
    "UInt64",
    "Boolean",
    "String",
    "Binary",
    "Enumeration",
    "Clock",
];

impl Desc {
    /// Scan a modelDescription.xml.
    pub fn parse(xml: &str) -> Result<Self, String> {
        let root = element_attrs(xml, "fmiModelDescription").ok_or("no <fmiModelDescription>")?;
        let get = |m: &HashMap<String, String>, k: &str| m.get(k).cloned().unwrap_or_default();
        let cs = element_attrs(xml, "CoSimulation").unwrap_or_default();
        let flag = |k: &str| cs.get(k).is_some_and(|v| v == "true");
        let mut caps = Caps {
            can_get_set_state: flag("canGetAndSetFMUState"),
            can_serialize_state: flag("canSerializeFMUState"),
            has_event_mode: flag("hasEventMode"),
            directional: flag("providesDirectionalDerivatives"),
            adjoint: flag("providesAdjointDerivatives"),
            per_element_dependencies: flag("providesPerElementDependencies"),
            output_derivatives: cs
                .get("maxOutputDerivativeOrder")
                .and_then(|v| v.parse::<u32>().ok())
                .is_some_and(|n| n > 0),
            model_exchange: element_attrs(xml, "ModelExchange").is_some(),
            scheduled_execution: element_attrs(xml, "ScheduledExecution").is_some(),
            ..Caps::default()
        };
        let mut vars = Vec::new();
        let mv_start = xml.find("<ModelVariables").unwrap_or(xml.len());
        let mv_end = xml.find("</ModelVariables>").unwrap_or(xml.len());
        let mut rest = &xml[mv_start..mv_end.max(mv_start)];
        while let Some(p) = rest.find('<') {
            rest = &rest[p + 1..];
            let ty = rest
                .split(|c: char| c.is_whitespace() || c == '>' || c == '/')
                .next()
                .unwrap_or("");
            if !VAR_TYPES.contains(&ty) {
                continue;
            }
            let Some(end) = tag_end(rest) else { break };
            let tag = &rest[ty.len()..end];
            let a = attrs(tag);
            let mut elements = None;
            if !tag.trim_end().ends_with('/') {
                let close = format!("</{ty}>");
                let body_end = rest.find(&close).unwrap_or(rest.len());
                let body = &rest[end + 1..body_end.max(end + 1)];
                let mut n = Some(1usize);
                let mut dims = 0;
                let mut b = body;
                while let Some(d) = b.find("<Dimension") {
                    b = &b[d + 1..];
                    let de = tag_end(b).unwrap_or(b.len());
                    let da = attrs(&b["Dimension".len()..de]);
                    dims += 1;
                    n = match (n, da.get("start").and_then(|s| s.parse::<usize>().ok())) {
                        (Some(n), Some(k)) => Some(n * k),
                        _ => None,
                    };
                }
                if dims > 0 {
                    elements = Some(n);
                }
                rest = &rest[body_end.max(end)..];
            } else {
                rest = &rest[end..];
            }
            let causality = a.get("causality").cloned().unwrap_or("local".into());
            let default_variability = if ty.starts_with("Float") {
                "continuous"
            } else {
                "discrete"
            };
            let variability = a
                .get("variability")
                .cloned()
                .unwrap_or(default_variability.into());
            if causality == "structuralParameter" {
                caps.structural = true;
                caps.tunable_structural |= variability == "tunable";
            }
            let Some(vr) = a.get("valueReference").and_then(|v| v.parse().ok()) else {
                continue;
            };
            vars.push(Var {
                name: get(&a, "name"),
                vr,
                ty: ty.to_string(),
                causality,
                variability,
                initial: a.get("initial").cloned(),
                start: a.get("start").cloned(),
                elements,
            });
        }
        Ok(Self {
            fmi_version: get(&root, "fmiVersion"),
            model_name: get(&root, "modelName"),
            model_identifier: get(&cs, "modelIdentifier"),
            token: get(&root, "instantiationToken"),
            caps,
            vars,
        })
    }

    fn scalars<'a>(&'a self, ty: &str) -> impl Iterator<Item = &'a Var> + use<'a> {
        let ty = ty.to_string();
        self.vars
            .iter()
            .filter(move |v| v.ty == ty && v.elements.is_none())
    }

    fn by_name(&self, name: &str) -> Option<&Var> {
        self.vars.iter().find(|v| v.name == name)
    }
}

// ---------------------------------------------------------------------------------------------
// An FMI 3.0 FMU unpacked and its library loaded.

static NEXT_DIR: AtomicUsize = AtomicUsize::new(0);

/// An FMI 3.0 FMU: its description, its library and its 75 symbols.
pub struct Fmu3 {
    /// The archive.
    pub path: PathBuf,
    /// What modelDescription.xml says.
    pub desc: Desc,
    token: CString,
    resources: CString,
    syms: HashMap<&'static str, *const c_void>,
    lib: Option<libloading::Library>,
    dir: PathBuf,
}

impl Drop for Fmu3 {
    fn drop(&mut self) {
        drop(self.lib.take());
        let _ = std::fs::remove_dir_all(&self.dir);
    }
}

/// modelDescription.xml of an archive, read without unpacking it.
fn read_description(path: &Path) -> Result<String, String> {
    let f = std::fs::File::open(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut z = zip::ZipArchive::new(f).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut xml = String::new();
    z.by_name("modelDescription.xml")
        .map_err(|e| format!("{}: {e}", path.display()))?
        .read_to_string(&mut xml)
        .map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(xml)
}

impl Fmu3 {
    /// Unpack and load.
    pub fn load(path: &Path) -> Result<Self, String> {
        let dir = std::env::temp_dir().join(format!(
            "gridfmu-conf3-{}-{}",
            std::process::id(),
            NEXT_DIR.fetch_add(1, Ordering::Relaxed)
        ));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
        gridfmu::fmi::package::extract_zip(path, &dir)
            .map_err(|e| format!("{}: {e}", path.display()))?;
        let xml = std::fs::read_to_string(dir.join("modelDescription.xml"))
            .map_err(|e| format!("{}: {e}", path.display()))?;
        let desc = Desc::parse(&xml)?;
        let so = dir.join(format!(
            "binaries/x86_64-linux/{}.so",
            desc.model_identifier
        ));
        // SAFETY: the FMU's own library, loaded as an FMI 3.0 importer loads it.
        let lib = unsafe { libloading::Library::new(&so) }
            .map_err(|e| format!("{}: {e}", so.display()))?;
        let mut syms = HashMap::new();
        for f in FUNCTIONS {
            // SAFETY: only the address is read; each call site gives it its C type.
            let p = unsafe { lib.get::<*const c_void>(format!("{f}\0").as_bytes()) }
                .map_err(|e| format!("{}: {f}: {e}", path.display()))?;
            syms.insert(f, *p);
        }
        let mut res = dir.join("resources").display().to_string();
        res.push(std::path::MAIN_SEPARATOR);
        Ok(Self {
            path: path.to_path_buf(),
            token: CString::new(desc.token.clone()).map_err(|e| e.to_string())?,
            resources: CString::new(res).map_err(|e| e.to_string())?,
            desc,
            syms,
            lib: Some(lib),
            dir,
        })
    }

    /// The model's name.
    pub fn name(&self) -> &str {
        &self.desc.model_name
    }

    /// Symbol `name` as the function type `T`.
    fn f<T: Copy>(&self, name: &str) -> T {
        let p = self.syms[name];
        assert_eq!(
            std::mem::size_of::<T>(),
            std::mem::size_of::<*const c_void>()
        );
        // SAFETY: `T` is the fmi3FunctionTypes.h type of symbol `name` (every call site).
        unsafe { std::mem::transmute_copy::<*const c_void, T>(&p) }
    }

    /// fmi3InstantiateCoSimulation with the arguments of a plain host (no event mode, no early
    /// return, no intermediate update), logging on.
    fn instantiate_raw(
        &self,
        name: &CStr,
        token: *const c_char,
        event_mode: bool,
    ) -> (Inst3, usize) {
        let env = new_env();
        let f: InstantiateCoSimulation = self.f("fmi3InstantiateCoSimulation");
        // SAFETY: FMI 3.0 arguments; the environment is a tag the FMU never dereferences.
        let i = unsafe {
            f(
                name.as_ptr(),
                token,
                self.resources.as_ptr(),
                false,
                true,
                event_mode,
                false,
                null(),
                0,
                env as *mut c_void,
                Some(log_message),
                null(),
            )
        };
        (i, env)
    }

    fn instantiate(&self) -> Result<Inst<'_>, String> {
        let (raw, env) = self.instantiate_raw(c"conf3", self.token.as_ptr(), false);
        if raw.is_null() {
            let m = messages(env);
            clear_messages(env);
            return Err(format!(
                "fmi3InstantiateCoSimulation returned NULL: {:?}",
                m.last().map(|m| &m.1)
            ));
        }
        Ok(Inst {
            fmu: self,
            raw,
            env,
            time: 0.0,
            freed: std::cell::Cell::new(false),
        })
    }
}

/// A live instance.
pub struct Inst<'a> {
    fmu: &'a Fmu3,
    raw: Inst3,
    env: usize,
    /// The current communication point.
    time: f64,
    freed: std::cell::Cell<bool>,
}

impl Drop for Inst<'_> {
    fn drop(&mut self) {
        if !self.freed.get() {
            let free: FreeInstance = self.fmu.f("fmi3FreeInstance");
            // SAFETY: a live instance of this FMU, freed once.
            unsafe { free(self.raw) };
        }
        clear_messages(self.env);
    }
}

/// fmi3DoStep's output arguments.
#[derive(Debug, Clone, Copy, Default)]
struct StepOut {
    event_handling_needed: bool,
    terminate_simulation: bool,
    early_return: bool,
    last_successful_time: f64,
}

impl Inst<'_> {
    fn log(&self) -> Vec<(i32, String)> {
        messages(self.env)
    }
    fn clear_log(&self) {
        clear_messages(self.env)
    }
    fn unary(&self, name: &str) -> i32 {
        let f: Unary = self.fmu.f(name);
        // SAFETY: a live instance.
        unsafe { f(self.raw) }
    }
    fn enter_init(&self, start: f64, stop: Option<f64>) -> i32 {
        let f: EnterInitializationMode = self.fmu.f("fmi3EnterInitializationMode");
        // SAFETY: a live instance.
        unsafe {
            f(
                self.raw,
                false,
                0.0,
                start,
                stop.is_some(),
                stop.unwrap_or(0.0),
            )
        }
    }
    fn do_step(&self, t: f64, h: f64) -> (i32, StepOut) {
        let f: DoStep = self.fmu.f("fmi3DoStep");
        let mut o = StepOut::default();
        // SAFETY: a live instance, four valid output pointers.
        let s = unsafe {
            f(
                self.raw,
                t,
                h,
                true,
                &mut o.event_handling_needed,
                &mut o.terminate_simulation,
                &mut o.early_return,
                &mut o.last_successful_time,
            )
        };
        (s, o)
    }
    fn get_f64(&self, vrs: &[u32]) -> i32 {
        let f: Getter<f64> = self.fmu.f("fmi3GetFloat64");
        let mut b = vec![0.0; vrs.len().max(1)];
        // SAFETY: buffers of the lengths passed.
        unsafe { f(self.raw, vrs.as_ptr(), vrs.len(), b.as_mut_ptr(), vrs.len()) }
    }
    /// Set a scalar by name, in the setter of its type.
    fn set_by_name(&self, name: &str, x: f64) -> Result<(), String> {
        let v = self
            .fmu
            .desc
            .by_name(name)
            .ok_or_else(|| format!("no variable {name}"))?;
        // SAFETY: one value reference, one value.
        let s = unsafe {
            match v.ty.as_str() {
                "Float64" => self.fmu.f::<Setter<f64>>("fmi3SetFloat64")(self.raw, &v.vr, 1, &x, 1),
                "Int32" => {
                    self.fmu.f::<Setter<i32>>("fmi3SetInt32")(self.raw, &v.vr, 1, &(x as i32), 1)
                }
                "Boolean" => {
                    self.fmu.f::<Setter<bool>>("fmi3SetBoolean")(self.raw, &v.vr, 1, &(x != 0.0), 1)
                }
                t => return Err(format!("{name}: type {t} not handled")),
            }
        };
        if s == OK {
            Ok(())
        } else {
            Err(format!(
                "setting {name} = {x} returned {}: {:?}",
                status_name(s),
                self.log().last().map(|m| m.1.clone())
            ))
        }
    }
}

// ---------------------------------------------------------------------------------------------
// States and the expected table.

/// The states of the FMI 3.0 co-simulation state machine a host of an FMU without event mode,
/// clocks or intermediate update can reach (§2.3, §4.2): the columns of the matrix.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum St {
    /// After fmi3InstantiateCoSimulation.
    Instantiated,
    /// After fmi3EnterConfigurationMode (only with structural parameters).
    ConfigurationMode,
    /// After fmi3EnterInitializationMode.
    InitializationMode,
    /// After fmi3ExitInitializationMode and a successful fmi3DoStep.
    StepMode,
    /// Step Mode after a step was discarded: the plant asked to stop (terminateSimulation, at
    /// its loss of synchronism) and the next fmi3DoStep returned fmi3Discard.
    StepDiscard,
    /// After fmi3Terminate.
    Terminated,
    /// After a function returned fmi3Error (fmi3ExitInitializationMode refusing invalid
    /// parameters, or a refused call).
    TerminatedAfterError,
    /// After fmi3Reset (from Step Mode): Instantiated again.
    AfterReset,
    /// Step Mode before the first fmi3DoStep (not a column: for bad-argument rows only).
    StepModeFirst,
}

/// The columns of the matrix.
pub const STATES: [St; 8] = [
    St::Instantiated,
    St::ConfigurationMode,
    St::InitializationMode,
    St::StepMode,
    St::StepDiscard,
    St::Terminated,
    St::TerminatedAfterError,
    St::AfterReset,
];

impl St {
    fn short(self) -> &'static str {
        match self {
            St::Instantiated => "Instantiated",
            St::ConfigurationMode => "ConfigMode",
            St::InitializationMode => "InitMode",
            St::StepMode => "StepMode",
            St::StepDiscard => "StepDiscard",
            St::Terminated => "Terminated",
            St::TerminatedAfterError => "TermAfterError",
            St::AfterReset => "AfterReset",
            St::StepModeFirst => "StepMode(0)",
        }
    }
    /// The state of the standard's state machine.
    fn base(self) -> St {
        match self {
            St::AfterReset => St::Instantiated,
            St::TerminatedAfterError => St::Terminated,
            St::StepModeFirst => St::StepMode,
            s => s,
        }
    }
}

/// What a call should give.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Expect {
    /// This status (for the instantiation functions: OK = an instance, Error = NULL).
    Status(i32),
    /// Either of these statuses.
    Either(i32, i32),
    /// fmi3FreeInstance returns nothing.
    Void,
}

impl Expect {
    fn accepts(self, got: Option<i32>) -> bool {
        match (self, got) {
            (Expect::Status(a), Some(g)) => a == g,
            (Expect::Either(a, b), Some(g)) => g == a || g == b,
            (Expect::Void, None) => true,
            _ => false,
        }
    }
    fn name(self) -> String {
        match self {
            Expect::Status(s) => status_name(s),
            Expect::Either(a, b) => format!("{}|{}", status_name(a), status_name(b)),
            Expect::Void => "void".into(),
        }
    }
}

/// The expected status of `func`, called with valid arguments in state `s`, for an FMU with
/// capabilities `caps` instantiated by fmi3InstantiateCoSimulation with eventModeUsed = false.
/// Written from the FMI 3.0 standard (modelica/fmi-standard, docs/*.adoc), section by section;
/// "§2.3" is docs/2_3_common_states.adoc, "§4.2" docs/4_2_co-simulation_api.adoc, "§2.2"
/// docs/2_2_common_mechanisms.adoc, "§2.4" docs/2_4_common_schema.adoc. A call the state
/// machine does not allow must return fmi3Error (§2.2 "Status Returned by Functions",
/// fmi3Error: "When detecting illegal arguments or a function call not allowed in the current
/// state according to the respective state machine, the FMU must return fmi3Error").
pub fn expected(func: &str, s: St, caps: &Caps) -> Expect {
    use St::*;
    let s = s.base();
    let ok = |yes: bool| Expect::Status(if yes { OK } else { ERROR });
    match func {
        // §2.2 "Inquire Version Number of Header Files": callable at any time, no instance.
        "fmi3GetVersion" => ok(true),
        // §2.3 "Super State: FMU State Settable": "It is allowed to call this function only if
        // modelDescription.xml includes a <CoSimulation> element" (resp. <ModelExchange>,
        // <ScheduledExecution>); otherwise instantiation fails (NULL, counted as fmi3Error, with
        // a log message). canBeInstantiatedOnlyOncePerProcess = false: another instance may be
        // made in any state of this one.
        "fmi3InstantiateCoSimulation" => ok(true),
        "fmi3InstantiateModelExchange" => ok(caps.model_exchange),
        "fmi3InstantiateScheduledExecution" => ok(caps.scheduled_execution),
        // §2.3 "Super State: FMU State Settable", Allowed Function Calls: fmi3SetDebugLogging,
        // fmi3Reset, fmi3FreeInstance in every state of the super state.
        "fmi3FreeInstance" => Expect::Void,
        "fmi3SetDebugLogging" | "fmi3Reset" => ok(true),
        // §2.3 FMU State Settable lists the six FMU-state functions as allowed in every state;
        // §2.2 "Getting and Setting the Complete FMU State": only if canGetAndSetFMUState (and
        // canSerializeFMUState for the three serialization functions).
        "fmi3GetFMUState" | "fmi3SetFMUState" | "fmi3FreeFMUState" => ok(caps.can_get_set_state),
        "fmi3SerializedFMUStateSize" | "fmi3SerializeFMUState" | "fmi3DeserializeFMUState" => {
            ok(caps.can_get_set_state && caps.can_serialize_state)
        }
        // §2.3 "State: Instantiated": fmi3EnterInitializationMode "Changes state to
        // InitializationMode"; fmi3EnterConfigurationMode moves to ConfigurationMode, and §2.3
        // "State: Configuration Mode": it "must not be called if the FMU contains no structural
        // parameter". §4.2 "State: Step Mode": from Step Mode to Reconfiguration Mode only with
        // tunable structural parameters.
        "fmi3EnterInitializationMode" => ok(s == Instantiated),
        "fmi3EnterConfigurationMode" => ok(match s {
            Instantiated => caps.structural,
            StepMode => caps.tunable_structural,
            _ => false,
        }),
        // §2.3 "State: Configuration Mode" / "Reconfiguration Mode": fmi3ExitConfigurationMode.
        "fmi3ExitConfigurationMode" => ok(s == ConfigurationMode),
        // §2.3 "State: Initialization Mode": fmi3ExitInitializationMode (to Step Mode, as
        // eventModeUsed = false).
        "fmi3ExitInitializationMode" => ok(s == InitializationMode),
        // §2.3 "Super State: Initialized": fmi3Terminate "Changes state to Terminated"; Step
        // Mode (also after a step returned fmi3Discard) is in Initialized, Initialization Mode
        // and Terminated are not.
        "fmi3Terminate" => ok(matches!(s, StepMode | StepDiscard)),
        // fmi3Get{VariableType} (one value reference per variable of the type, none where the
        // FMU has no variable of it): §2.3 "State: Instantiated" ("Returns the current start
        // values"), "State: Initialization Mode", §4.2 "State: Step Mode" ("returns values for
        // all variables at t"), §2.3 "State: Terminated"; not in Configuration Mode (only
        // fmi3Set{VariableType} of structural parameters). fmi3GetClock is one of the
        // fmi3Get{VariableType} (§2.2 "Getting and Setting Variable Values"); called with no
        // value reference it reads no clock.
        "fmi3GetFloat32" | "fmi3GetFloat64" | "fmi3GetInt8" | "fmi3GetUInt8" | "fmi3GetInt16"
        | "fmi3GetUInt16" | "fmi3GetInt32" | "fmi3GetUInt32" | "fmi3GetInt64" | "fmi3GetUInt64"
        | "fmi3GetBoolean" | "fmi3GetString" | "fmi3GetBinary" | "fmi3GetClock" => ok(matches!(
            s,
            Instantiated | InitializationMode | StepMode | StepDiscard | Terminated
        )),
        // fmi3Set{VariableType} of a variable settable in the state (none: no value reference):
        // §2.3 "State: Instantiated" (variability != constant, initial exact or approx),
        // "State: Initialization Mode" (initial exact, inputs), §4.2 "State: Step Mode"
        // (inputs, tunable parameters), §2.3 "State: Configuration Mode" (structural
        // parameters); Terminated allows no set.
        "fmi3SetFloat32" | "fmi3SetFloat64" | "fmi3SetInt8" | "fmi3SetUInt8" | "fmi3SetInt16"
        | "fmi3SetUInt16" | "fmi3SetInt32" | "fmi3SetUInt32" | "fmi3SetInt64" | "fmi3SetUInt64"
        | "fmi3SetBoolean" | "fmi3SetString" | "fmi3SetBinary" | "fmi3SetClock" => ok(matches!(
            s,
            Instantiated | ConfigurationMode | InitializationMode | StepMode | StepDiscard
        )),
        // §4.2 "State: Step Mode": fmi3DoStep. After a step returned fmi3Discard the FMU is "in
        // the same state as before the call ... the computation may continue" (§2.2
        // fmi3Discard; §4.2 fmi3DoStep "Alternatively, the function can return with
        // fmi3Discard, if the FMU is in the same state as before the call"): still Step Mode,
        // so the step may be tried again and may discard again; it must not be refused.
        "fmi3DoStep" => match s {
            StepMode => ok(true),
            StepDiscard => Expect::Either(OK, DISCARD),
            _ => ok(false),
        },
        // §2.2 "Dependencies of Variables": only with providesPerElementDependencies (§2.4);
        // §2.3 lists them in Instantiated, Initialization Mode, Terminated, §4.2 in Step Mode.
        "fmi3GetNumberOfVariableDependencies" | "fmi3GetVariableDependencies" => ok(caps
            .per_element_dependencies
            && matches!(
                s,
                Instantiated | InitializationMode | StepMode | StepDiscard | Terminated
            )),
        // §2.2 "Getting Partial Derivatives", §2.4 providesDirectionalDerivatives /
        // providesAdjointDerivatives; listed in Initialization Mode, Step Mode, Terminated.
        "fmi3GetDirectionalDerivative" => ok(caps.directional
            && matches!(s, InitializationMode | StepMode | StepDiscard | Terminated)),
        "fmi3GetAdjointDerivative" => {
            ok(caps.adjoint
                && matches!(s, InitializationMode | StepMode | StepDiscard | Terminated))
        }
        // §4.2 "State: Step Mode" and §2.3 "State: Terminated": fmi3GetOutputDerivatives, up to
        // maxOutputDerivativeOrder (docs/4_4_co-simulation_schema.adoc).
        "fmi3GetOutputDerivatives" => {
            ok(caps.output_derivatives && matches!(s, StepMode | StepDiscard | Terminated))
        }
        // §4.2 fmi3EnterEventMode: "This function must not be called, if
        // fmi3InstantiateCoSimulation signaled eventModeUsed = fmi3False"; fmi3EnterStepMode,
        // fmi3EvaluateDiscreteStates and fmi3UpdateDiscreteStates belong to Event Mode (§2.3
        // "State: Event Mode"), never entered here.
        "fmi3EnterEventMode"
        | "fmi3EnterStepMode"
        | "fmi3EvaluateDiscreteStates"
        | "fmi3UpdateDiscreteStates" => ok(false),
        // §2.2 "Clocks specific API": the interval and shift functions are for Clock variables
        // (Initialization Mode, Event Mode); without clocks they are never allowed.
        "fmi3GetIntervalDecimal"
        | "fmi3GetIntervalFraction"
        | "fmi3GetShiftDecimal"
        | "fmi3GetShiftFraction"
        | "fmi3SetIntervalDecimal"
        | "fmi3SetIntervalFraction"
        | "fmi3SetShiftDecimal"
        | "fmi3SetShiftFraction" => ok(false),
        // Model Exchange only: §2.3 ("This function can only be called in Model Exchange",
        // "Not allowed in Co-Simulation and Scheduled Execution"), §3.2.
        "fmi3EnterContinuousTimeMode"
        | "fmi3CompletedIntegratorStep"
        | "fmi3SetTime"
        | "fmi3SetContinuousStates"
        | "fmi3GetContinuousStateDerivatives"
        | "fmi3GetEventIndicators"
        | "fmi3GetContinuousStates"
        | "fmi3GetNominalsOfContinuousStates"
        | "fmi3GetNumberOfEventIndicators"
        | "fmi3GetNumberOfContinuousStates" => ok(false),
        // Scheduled Execution only (§5.2).
        "fmi3ActivateModelPartition" => ok(false),
        other => panic!("no such function {other}"),
    }
}

/// The call the state before an fmi3Error allowed and Terminated does not (§2.3): refused after
/// the error if the FMU entered Terminated.
fn forbidden_in_terminated(s: St) -> &'static str {
    match s {
        St::Instantiated | St::AfterReset => "fmi3EnterInitializationMode",
        St::ConfigurationMode => "fmi3ExitConfigurationMode",
        St::InitializationMode => "fmi3ExitInitializationMode",
        // fmi3Terminate rather than fmi3DoStep: a step may be refused for its own arguments.
        St::StepMode | St::StepModeFirst | St::StepDiscard => "fmi3Terminate",
        St::Terminated | St::TerminatedAfterError => "fmi3Terminate",
    }
}

// ---------------------------------------------------------------------------------------------
// The run.

/// The figures of a run.
#[derive(Debug, Default, Clone)]
pub struct Report {
    /// Calls whose status was compared (follow-up calls included).
    pub calls: usize,
    /// Wrong statuses (follow-up calls included).
    pub mismatches: usize,
    /// Of the mismatches: follow-up calls after an fmi3Error that show the instance did not
    /// behave as Terminated.
    pub not_terminated: usize,
    /// Statuses other than fmi3OK without a log message of that status.
    pub unlogged: usize,
    /// One line per problem.
    pub problems: Vec<String>,
}

impl Report {
    fn add(&mut self, o: Report) {
        self.calls += o.calls;
        self.mismatches += o.mismatches;
        self.not_terminated += o.not_terminated;
        self.unlogged += o.unlogged;
        self.problems.extend(o.problems);
    }
    /// The summary line.
    pub fn summary(&self) -> String {
        format!(
            "conformance (FMI 3.0): {} calls tried, {} mismatches, {} errors without a log message",
            self.calls, self.mismatches, self.unlogged
        )
    }
}

/// Parameter settings that drive an FMU into a state; the first whose variables all exist is
/// used.
type Recipe = &'static [(&'static str, f64)];

/// An uncleared fault: the plant loses synchronism, fmi3DoStep returns fmi3Discard.
const DISCARD_RECIPES: &[Recipe] = &[&[
    ("event[1].kind", 1.0),
    ("event[1].bus", 16.0),
    ("event[1].time", 0.05),
    ("event[1].clearTime", 1000.0),
]];

/// Parameters accepted by fmi3Set but refused when the model initialises.
const ERROR_RECIPES: &[Recipe] = &[
    &[("T2", 0.0)],
    &[("event[1].kind", 1.0), ("event[1].bus", 9999.0)],
];

/// Communication step of the checks.
const H: f64 = 0.01;
/// Step while driving an FMU to a discard, and the longest it may take.
const H_DISCARD: f64 = 0.05;
const MAX_DISCARD_TIME: f64 = 30.0;

enum Reach<'a> {
    Ok(Inst<'a>),
    NotReachable(String),
    Failed(String),
}

struct Ctx {
    fmu: Fmu3,
    discard: Option<Recipe>,
    error: Option<Recipe>,
    /// A serialized state of another FMU, if there is one.
    foreign_state: Option<Vec<u8>>,
}

fn first_array_of(d: &Desc, ty: &str) -> Option<(Var, usize)> {
    d.vars
        .iter()
        .find(|v| v.ty == ty && matches!(v.elements, Some(Some(_))))
        .map(|v| (v.clone(), v.elements.flatten().unwrap_or(0)))
}

impl Ctx {
    fn new(path: &Path, foreign: Option<&Path>) -> Result<Self, String> {
        let fmu = Fmu3::load(path)?;
        let has = |r: &Recipe| r.iter().all(|(n, _)| fmu.desc.by_name(n).is_some());
        let discard = DISCARD_RECIPES.iter().copied().find(|r| has(r));
        let error = ERROR_RECIPES.iter().copied().find(|r| has(r));
        let foreign_state = match foreign {
            Some(p) => {
                let f = Fmu3::load(p)?;
                let i = f.instantiate()?;
                if i.enter_init(0.0, None) != OK || i.unary("fmi3ExitInitializationMode") != OK {
                    return Err(format!("{}: initialisation failed", p.display()));
                }
                Some(serialize(&i).ok_or("serialising the other FMU's state failed")?)
            }
            None => None,
        };
        Ok(Self {
            fmu,
            discard,
            error,
            foreign_state,
        })
    }

    fn desc(&self) -> &Desc {
        &self.fmu.desc
    }

    fn init(&self, i: &Inst) -> Result<(), String> {
        let s = i.enter_init(0.0, None);
        if s != OK {
            return Err(format!(
                "fmi3EnterInitializationMode returned {}",
                status_name(s)
            ));
        }
        let s = i.unary("fmi3ExitInitializationMode");
        if s != OK {
            return Err(format!(
                "fmi3ExitInitializationMode returned {}",
                status_name(s)
            ));
        }
        Ok(())
    }

    fn apply(&self, i: &Inst, r: Recipe) -> Result<(), String> {
        for (n, v) in r {
            i.set_by_name(n, *v)?;
        }
        Ok(())
    }

    /// A fresh instance driven into `s`.
    fn reach(&self, s: St) -> Reach<'_> {
        let mut inst = match self.fmu.instantiate() {
            Ok(i) => i,
            Err(e) => return Reach::Failed(e),
        };
        let r = (|| -> Result<Option<f64>, String> {
            match s {
                St::Instantiated => Ok(Some(0.0)),
                St::ConfigurationMode => {
                    if !self.desc().caps.structural {
                        return Ok(None);
                    }
                    let st = inst.unary("fmi3EnterConfigurationMode");
                    if st != OK {
                        return Err(format!(
                            "fmi3EnterConfigurationMode returned {}",
                            status_name(st)
                        ));
                    }
                    Ok(Some(0.0))
                }
                St::InitializationMode => {
                    let st = inst.enter_init(0.0, None);
                    if st != OK {
                        return Err(format!(
                            "fmi3EnterInitializationMode returned {}",
                            status_name(st)
                        ));
                    }
                    Ok(Some(0.0))
                }
                St::StepModeFirst => self.init(&inst).map(|_| Some(0.0)),
                St::StepMode | St::Terminated | St::AfterReset => {
                    self.init(&inst)?;
                    let (st, _) = inst.do_step(0.0, H);
                    if st != OK {
                        return Err(format!("fmi3DoStep returned {}", status_name(st)));
                    }
                    if s == St::Terminated {
                        let st = inst.unary("fmi3Terminate");
                        if st != OK {
                            return Err(format!("fmi3Terminate returned {}", status_name(st)));
                        }
                    }
                    if s == St::AfterReset {
                        let st = inst.unary("fmi3Reset");
                        if st != OK {
                            return Err(format!("fmi3Reset returned {}", status_name(st)));
                        }
                        return Ok(Some(0.0));
                    }
                    Ok(Some(H))
                }
                St::StepDiscard => {
                    let Some(r) = self.discard else {
                        return Ok(None);
                    };
                    self.apply(&inst, r)?;
                    self.init(&inst)?;
                    // §4.2 fmi3DoStep: the plant asks to stop (terminateSimulation) at the
                    // time it lost synchronism; the step after that cannot change anything and
                    // is discarded ("the FMU is in the same state as before the call").
                    let mut t = 0.0;
                    while t < MAX_DISCARD_TIME {
                        match inst.do_step(t, H_DISCARD) {
                            (OK, o) if o.terminate_simulation => {
                                let last = o.last_successful_time;
                                return match inst.do_step(last, H_DISCARD).0 {
                                    DISCARD => Ok(Some(last)),
                                    x => Err(format!(
                                        "fmi3DoStep after terminateSimulation returned {}",
                                        status_name(x)
                                    )),
                                };
                            }
                            (OK, _) => t += H_DISCARD,
                            (x, _) => {
                                return Err(format!("fmi3DoStep returned {}", status_name(x)));
                            }
                        }
                    }
                    Err(format!(
                        "no terminateSimulation within {MAX_DISCARD_TIME} s"
                    ))
                }
                St::TerminatedAfterError => {
                    let Some(r) = self.error else {
                        return Ok(None);
                    };
                    self.apply(&inst, r)?;
                    let st = inst.enter_init(0.0, None);
                    if st != OK {
                        return Err(format!(
                            "fmi3EnterInitializationMode returned {}",
                            status_name(st)
                        ));
                    }
                    let st = inst.unary("fmi3ExitInitializationMode");
                    if st != ERROR {
                        return Err(format!(
                            "fmi3ExitInitializationMode with {r:?} returned {} instead of fmi3Error",
                            status_name(st)
                        ));
                    }
                    Ok(Some(0.0))
                }
            }
        })();
        match r {
            Ok(Some(time)) => {
                inst.time = time;
                inst.clear_log();
                Reach::Ok(inst)
            }
            Ok(None) => Reach::NotReachable(
                match s {
                    St::ConfigurationMode => {
                        "no structural parameter: fmi3EnterConfigurationMode must be refused \
                         (its row checks that)"
                    }
                    St::StepDiscard => "no parameters known that make this FMU discard a step",
                    _ => "no parameter known whose invalid value fails initialisation",
                }
                .to_string(),
            ),
            Err(e) => Reach::Failed(format!("{}: reaching {}: {e}", self.fmu.name(), s.short())),
        }
    }

    /// The value references a valid fmi3Get{ty} reads: for Float64 the independent variable and
    /// the first scalar output, otherwise the first scalar output (or variable) of the type.
    fn get_vrs(&self, ty: &str) -> Vec<u32> {
        let d = self.desc();
        let mut v = Vec::new();
        if ty == "Float64"
            && let Some(t) = d.scalars(ty).find(|v| v.causality == "independent")
        {
            v.push(t.vr);
        }
        let pick = d
            .scalars(ty)
            .find(|v| v.causality == "output")
            .or_else(|| d.scalars(ty).find(|v| v.causality != "independent"));
        if let Some(p) = pick {
            v.push(p.vr);
        }
        v
    }

    /// A scalar variable of type `ty` the standard lets a host set in `s` (§2.3, §4.2); in a
    /// state that allows no set, one Step Mode would (so that the refusal is the state's).
    fn settable(&self, ty: &str, s: St) -> Option<&Var> {
        let d = self.desc();
        let param = |v: &&Var, initial_ok: &[&str]| {
            v.causality == "parameter"
                && v.variability != "constant"
                && initial_ok.contains(&v.initial.as_deref().unwrap_or("exact"))
        };
        let step = || {
            d.scalars(ty).find(|v| {
                v.causality == "input" || (v.causality == "parameter" && v.variability == "tunable")
            })
        };
        match s.base() {
            St::Instantiated => d
                .scalars(ty)
                .find(|v| param(v, &["exact", "approx"]))
                .or_else(|| d.scalars(ty).find(|v| v.causality == "input")),
            St::InitializationMode => d
                .scalars(ty)
                .find(|v| param(v, &["exact"]))
                .or_else(|| d.scalars(ty).find(|v| v.causality == "input")),
            St::ConfigurationMode => d.scalars(ty).find(|v| v.causality == "structuralParameter"),
            St::StepMode | St::StepDiscard => step(),
            _ => step().or_else(|| d.scalars(ty).find(|v| param(v, &["exact", "approx"]))),
        }
    }

    fn output(&self, ty: &str) -> Option<&Var> {
        self.desc().scalars(ty).find(|v| v.causality == "output")
    }

    fn input_vr(&self) -> u32 {
        self.desc()
            .scalars("Float64")
            .find(|v| v.causality == "input")
            .or_else(|| self.desc().scalars("Float64").next())
            .map_or(0, |v| v.vr)
    }

    fn output_vr(&self) -> u32 {
        self.output("Float64")
            .or_else(|| self.desc().scalars("Float64").next())
            .map_or(0, |v| v.vr)
    }

    /// Call `func` with valid arguments on `i` (in state `s`). Returns the status (None: void)
    /// and a violation of the standard beyond the status, if any.
    fn call(&self, func: &str, i: &Inst, s: St) -> (Option<i32>, Option<String>) {
        let f = &self.fmu;
        let c = i.raw;
        let mut note = None;
        let mut bf = [0.0f64; 4];
        let mut bsz = [0usize; 4];
        let one = [self.output_vr()];
        // SAFETY (every call below): `c` is a live instance of this FMU, each symbol has the
        // type of fmi3FunctionTypes.h named at its call, and every pointer points to a buffer
        // of at least the length passed.
        let status = unsafe {
            match func {
                "fmi3GetVersion" => {
                    let p = f.f::<GetVersion>(func)();
                    if !p.is_null() && CStr::from_ptr(p).to_bytes() == b"3.0" {
                        OK
                    } else {
                        note = Some("fmi3GetVersion did not return \"3.0\" (fmi3Version)".into());
                        ERROR
                    }
                }
                "fmi3SetDebugLogging" => f.f::<SetDebugLogging>(func)(c, true, 0, null()),
                "fmi3InstantiateCoSimulation" => {
                    let (j, env) = f.instantiate_raw(c"second", f.token.as_ptr(), false);
                    clear_messages(env);
                    if j.is_null() {
                        ERROR
                    } else {
                        f.f::<FreeInstance>("fmi3FreeInstance")(j);
                        OK
                    }
                }
                "fmi3InstantiateModelExchange" | "fmi3InstantiateScheduledExecution" => {
                    let env = new_env();
                    let j = if func == "fmi3InstantiateModelExchange" {
                        f.f::<InstantiateMe>(func)(
                            c"me".as_ptr(),
                            f.token.as_ptr(),
                            f.resources.as_ptr(),
                            false,
                            true,
                            env as *mut c_void,
                            Some(log_message),
                        )
                    } else {
                        f.f::<InstantiateSe>(func)(
                            c"se".as_ptr(),
                            f.token.as_ptr(),
                            f.resources.as_ptr(),
                            false,
                            true,
                            env as *mut c_void,
                            Some(log_message),
                            null(),
                            null(),
                            null(),
                        )
                    };
                    let logged = messages(env).iter().any(|m| m.0 == ERROR);
                    clear_messages(env);
                    if j.is_null() {
                        if !logged {
                            note = Some("NOLOG".into());
                        }
                        ERROR
                    } else {
                        f.f::<FreeInstance>("fmi3FreeInstance")(j);
                        OK
                    }
                }
                "fmi3FreeInstance" => {
                    f.f::<FreeInstance>(func)(c);
                    i.freed.set(true);
                    return (None, None);
                }
                "fmi3EnterInitializationMode" => i.enter_init(0.0, None),
                "fmi3ExitInitializationMode"
                | "fmi3EnterEventMode"
                | "fmi3Terminate"
                | "fmi3Reset"
                | "fmi3EnterConfigurationMode"
                | "fmi3ExitConfigurationMode"
                | "fmi3EvaluateDiscreteStates"
                | "fmi3EnterContinuousTimeMode"
                | "fmi3EnterStepMode" => i.unary(func),
                "fmi3GetFloat32" => self.get_n::<f32>(i, func, "Float32"),
                "fmi3GetFloat64" => self.get_n::<f64>(i, func, "Float64"),
                "fmi3GetInt8" => self.get_n::<i8>(i, func, "Int8"),
                "fmi3GetUInt8" => self.get_n::<u8>(i, func, "UInt8"),
                "fmi3GetInt16" => self.get_n::<i16>(i, func, "Int16"),
                "fmi3GetUInt16" => self.get_n::<u16>(i, func, "UInt16"),
                "fmi3GetInt32" => self.get_n::<i32>(i, func, "Int32"),
                "fmi3GetUInt32" => self.get_n::<u32>(i, func, "UInt32"),
                "fmi3GetInt64" => self.get_n::<i64>(i, func, "Int64"),
                "fmi3GetUInt64" => self.get_n::<u64>(i, func, "UInt64"),
                "fmi3GetBoolean" => self.get_n::<bool>(i, func, "Boolean"),
                "fmi3GetString" => self.get_n::<*const c_char>(i, func, "String"),
                "fmi3GetBinary" => {
                    let v = self.get_vrs("Binary");
                    let mut vals = [null::<u8>(); 4];
                    f.f::<GetBinary>(func)(
                        c,
                        v.as_ptr(),
                        v.len(),
                        bsz.as_mut_ptr(),
                        vals.as_mut_ptr(),
                        v.len(),
                    )
                }
                "fmi3GetClock" => {
                    let v = self.get_vrs("Clock");
                    let mut b = [false; 4];
                    f.f::<GetClock>(func)(c, v.as_ptr(), v.len(), b.as_mut_ptr())
                }
                "fmi3SetFloat32" => {
                    self.set_n::<f32>(i, func, "Float32", s, |t| t.parse().unwrap_or(0.0))
                }
                "fmi3SetFloat64" => {
                    self.set_n::<f64>(i, func, "Float64", s, |t| t.parse().unwrap_or(0.0))
                }
                "fmi3SetInt8" => self.set_n::<i8>(i, func, "Int8", s, |t| t.parse().unwrap_or(0)),
                "fmi3SetUInt8" => self.set_n::<u8>(i, func, "UInt8", s, |t| t.parse().unwrap_or(0)),
                "fmi3SetInt16" => {
                    self.set_n::<i16>(i, func, "Int16", s, |t| t.parse().unwrap_or(0))
                }
                "fmi3SetUInt16" => {
                    self.set_n::<u16>(i, func, "UInt16", s, |t| t.parse().unwrap_or(0))
                }
                "fmi3SetInt32" => {
                    self.set_n::<i32>(i, func, "Int32", s, |t| t.parse().unwrap_or(0))
                }
                "fmi3SetUInt32" => {
                    self.set_n::<u32>(i, func, "UInt32", s, |t| t.parse().unwrap_or(0))
                }
                "fmi3SetInt64" => {
                    self.set_n::<i64>(i, func, "Int64", s, |t| t.parse().unwrap_or(0))
                }
                "fmi3SetUInt64" => {
                    self.set_n::<u64>(i, func, "UInt64", s, |t| t.parse().unwrap_or(0))
                }
                "fmi3SetBoolean" => {
                    self.set_n::<bool>(i, func, "Boolean", s, |t| t == "true" || t == "1")
                }
                "fmi3SetString" => {
                    let v: Vec<u32> = self
                        .settable("String", s)
                        .map(|v| v.vr)
                        .into_iter()
                        .collect();
                    let x = [c"".as_ptr()];
                    f.f::<Setter<*const c_char>>(func)(c, v.as_ptr(), v.len(), x.as_ptr(), v.len())
                }
                "fmi3SetBinary" => {
                    let v: Vec<u32> = self
                        .settable("Binary", s)
                        .map(|v| v.vr)
                        .into_iter()
                        .collect();
                    let byte = [0u8];
                    let vals = [byte.as_ptr()];
                    let sizes = [1usize];
                    f.f::<SetBinary>(func)(
                        c,
                        v.as_ptr(),
                        v.len(),
                        sizes.as_ptr(),
                        vals.as_ptr(),
                        v.len(),
                    )
                }
                "fmi3SetClock" => {
                    let v: Vec<u32> = self
                        .settable("Clock", s)
                        .map(|v| v.vr)
                        .into_iter()
                        .collect();
                    let b = [false];
                    f.f::<SetClock>(func)(c, v.as_ptr(), v.len(), b.as_ptr())
                }
                "fmi3GetNumberOfVariableDependencies" => {
                    f.f::<NumberOfDependencies>(func)(c, one[0], bsz.as_mut_ptr())
                }
                "fmi3GetVariableDependencies" => {
                    let mut indep = [0u32; 4];
                    let mut kinds = [0 as c_int; 4];
                    let mut e2 = [0usize; 4];
                    f.f::<Dependencies>(func)(
                        c,
                        one[0],
                        bsz.as_mut_ptr(),
                        indep.as_mut_ptr(),
                        e2.as_mut_ptr(),
                        kinds.as_mut_ptr(),
                        0,
                    )
                }
                "fmi3GetFMUState" => {
                    let mut p: *mut c_void = null_mut();
                    let st = f.f::<GetFmuState>(func)(c, &mut p);
                    f.f::<GetFmuState>("fmi3FreeFMUState")(c, &mut p);
                    st
                }
                "fmi3SetFMUState"
                | "fmi3FreeFMUState"
                | "fmi3SerializedFMUStateSize"
                | "fmi3SerializeFMUState"
                | "fmi3DeserializeFMUState" => {
                    // A state of this instance in this state, made first (not the call checked).
                    let mut p: *mut c_void = null_mut();
                    f.f::<GetFmuState>("fmi3GetFMUState")(c, &mut p);
                    let mut size = 0usize;
                    let mut bytes = Vec::new();
                    if func == "fmi3SerializeFMUState" || func == "fmi3DeserializeFMUState" {
                        f.f::<SerializedFmuStateSize>("fmi3SerializedFMUStateSize")(
                            c, p, &mut size,
                        );
                        bytes = vec![0u8; size];
                    }
                    if func == "fmi3DeserializeFMUState" {
                        f.f::<SerializeFmuState>("fmi3SerializeFMUState")(
                            c,
                            p,
                            bytes.as_mut_ptr(),
                            size,
                        );
                    }
                    i.clear_log();
                    let st = match func {
                        "fmi3SetFMUState" => f.f::<SetFmuState>(func)(c, p),
                        "fmi3FreeFMUState" => f.f::<GetFmuState>(func)(c, &mut p),
                        "fmi3SerializedFMUStateSize" => {
                            f.f::<SerializedFmuStateSize>(func)(c, p, &mut size)
                        }
                        "fmi3SerializeFMUState" => {
                            f.f::<SerializeFmuState>(func)(c, p, bytes.as_mut_ptr(), size)
                        }
                        _ => {
                            let mut q: *mut c_void = null_mut();
                            let st =
                                f.f::<DeserializeFmuState>(func)(c, bytes.as_ptr(), size, &mut q);
                            f.f::<GetFmuState>("fmi3FreeFMUState")(c, &mut q);
                            st
                        }
                    };
                    if !p.is_null() {
                        f.f::<GetFmuState>("fmi3FreeFMUState")(c, &mut p);
                    }
                    st
                }
                "fmi3GetDirectionalDerivative" | "fmi3GetAdjointDerivative" => {
                    let known = [self.input_vr()];
                    let seed = [1.0];
                    f.f::<Derivative>(func)(
                        c,
                        one.as_ptr(),
                        1,
                        known.as_ptr(),
                        1,
                        seed.as_ptr(),
                        1,
                        bf.as_mut_ptr(),
                        1,
                    )
                }
                "fmi3GetIntervalDecimal" => {
                    let mut q = [0 as c_int; 4];
                    f.f::<GetIntervalDecimal>(func)(
                        c,
                        one.as_ptr(),
                        0,
                        bf.as_mut_ptr(),
                        q.as_mut_ptr(),
                    )
                }
                "fmi3GetIntervalFraction" => {
                    let (mut a, mut b, mut q) = ([0u64; 4], [0u64; 4], [0 as c_int; 4]);
                    f.f::<GetIntervalFraction>(func)(
                        c,
                        one.as_ptr(),
                        0,
                        a.as_mut_ptr(),
                        b.as_mut_ptr(),
                        q.as_mut_ptr(),
                    )
                }
                "fmi3GetShiftDecimal" => {
                    f.f::<GetShiftDecimal>(func)(c, one.as_ptr(), 0, bf.as_mut_ptr())
                }
                "fmi3GetShiftFraction" => {
                    let (mut a, mut b) = ([0u64; 4], [0u64; 4]);
                    f.f::<GetShiftFraction>(func)(
                        c,
                        one.as_ptr(),
                        0,
                        a.as_mut_ptr(),
                        b.as_mut_ptr(),
                    )
                }
                "fmi3SetIntervalDecimal" | "fmi3SetShiftDecimal" => {
                    f.f::<SetDecimal>(func)(c, one.as_ptr(), 0, bf.as_ptr())
                }
                "fmi3SetIntervalFraction" | "fmi3SetShiftFraction" => {
                    let (a, b) = ([1u64; 4], [1u64; 4]);
                    f.f::<SetFraction>(func)(c, one.as_ptr(), 0, a.as_ptr(), b.as_ptr())
                }
                "fmi3UpdateDiscreteStates" => {
                    let mut b = [false; 5];
                    let mut t = 0.0;
                    let [b0, b1, b2, b3, b4] = &mut b;
                    f.f::<UpdateDiscreteStates>(func)(c, b0, b1, b2, b3, b4, &mut t)
                }
                "fmi3CompletedIntegratorStep" => {
                    let (mut a, mut b) = (false, false);
                    f.f::<CompletedIntegratorStep>(func)(c, true, &mut a, &mut b)
                }
                "fmi3SetTime" => f.f::<SetTime>(func)(c, i.time),
                "fmi3SetContinuousStates" => f.f::<SetStates>(func)(c, bf.as_ptr(), 0),
                "fmi3GetContinuousStateDerivatives"
                | "fmi3GetEventIndicators"
                | "fmi3GetContinuousStates"
                | "fmi3GetNominalsOfContinuousStates" => {
                    f.f::<GetStates>(func)(c, bf.as_mut_ptr(), 0)
                }
                "fmi3GetNumberOfEventIndicators" | "fmi3GetNumberOfContinuousStates" => {
                    f.f::<GetCount>(func)(c, bsz.as_mut_ptr())
                }
                "fmi3GetOutputDerivatives" => {
                    let order = [1i32];
                    f.f::<OutputDerivatives>(func)(
                        c,
                        one.as_ptr(),
                        1,
                        order.as_ptr(),
                        bf.as_mut_ptr(),
                        1,
                    )
                }
                "fmi3DoStep" => {
                    let (st, o) = i.do_step(i.time, H);
                    // §4.2 fmi3DoStep: "eventHandlingNeeded = fmi3True must not be signalled,
                    // if the importer indicates to not support Event Mode by eventModeUsed =
                    // fmi3False"; "earlyReturn = fmi3True is only allowed if
                    // earlyReturnAllowed = fmi3True".
                    if st == OK && (o.event_handling_needed || o.early_return) {
                        note = Some(format!(
                            "fmi3DoStep returned eventHandlingNeeded = {}, earlyReturn = {} \
                             although eventModeUsed = earlyReturnAllowed = false",
                            o.event_handling_needed, o.early_return
                        ));
                    }
                    st
                }
                "fmi3ActivateModelPartition" => f.f::<ActivateModelPartition>(func)(c, 0, i.time),
                other => panic!("no such function {other}"),
            }
        };
        (Some(status), note)
    }

    /// fmi3Get{ty} of [`Ctx::get_vrs`].
    ///
    /// # Safety
    /// `T` is the C type of `func`'s values.
    unsafe fn get_n<T: Copy + Default>(&self, i: &Inst, func: &str, ty: &str) -> i32 {
        let v = self.get_vrs(ty);
        let mut b = vec![T::default(); v.len().max(1)];
        // SAFETY: buffers of the lengths passed.
        unsafe {
            self.fmu.f::<Getter<T>>(func)(i.raw, v.as_ptr(), v.len(), b.as_mut_ptr(), v.len())
        }
    }

    /// fmi3Set{ty} of [`Ctx::settable`] to its start value (no value reference where none).
    ///
    /// # Safety
    /// `T` is the C type of `func`'s values.
    unsafe fn set_n<T: Copy>(
        &self,
        i: &Inst,
        func: &str,
        ty: &str,
        s: St,
        parse: impl Fn(&str) -> T,
    ) -> i32 {
        let v = self.settable(ty, s);
        let vr: Vec<u32> = v.map(|v| v.vr).into_iter().collect();
        let x = [parse(v.and_then(|v| v.start.as_deref()).unwrap_or("0"))];
        // SAFETY: buffers of the lengths passed.
        unsafe { self.fmu.f::<Setter<T>>(func)(i.raw, vr.as_ptr(), vr.len(), x.as_ptr(), vr.len()) }
    }
}

/// A serialized state of `i`.
fn serialize(i: &Inst) -> Option<Vec<u8>> {
    let f = i.fmu;
    let mut p: *mut c_void = null_mut();
    let mut n = 0usize;
    // SAFETY: a live instance; buffers of the lengths passed.
    unsafe {
        if f.f::<GetFmuState>("fmi3GetFMUState")(i.raw, &mut p) != OK {
            return None;
        }
        f.f::<SerializedFmuStateSize>("fmi3SerializedFMUStateSize")(i.raw, p, &mut n);
        let mut b = vec![0u8; n];
        let s = f.f::<SerializeFmuState>("fmi3SerializeFMUState")(i.raw, p, b.as_mut_ptr(), n);
        f.f::<GetFmuState>("fmi3FreeFMUState")(i.raw, &mut p);
        i.clear_log();
        (s == OK).then_some(b)
    }
}

/// One check of the outcome of a call on an instance in `s`: its status, its log message, and
/// after fmi3Error that the instance behaves as Terminated. Returns the cell text.
#[allow(clippy::too_many_arguments)]
fn judge(
    ctx: &Ctx,
    rep: &mut Report,
    what: &str,
    s: St,
    want: Expect,
    got: Option<i32>,
    inst: Option<&Inst>,
    note: Option<String>,
) -> String {
    rep.calls += 1;
    let name = ctx.fmu.name().to_string();
    let mut cell = String::new();
    let want_ok = want.accepts(got);
    let got_name = got.map_or("void".to_string(), status_name);
    if !want_ok {
        rep.mismatches += 1;
        cell = format!("MISMATCH(expected {} got {got_name})", want.name());
        let said = inst
            .and_then(|i| i.log().last().map(|m| m.1.clone()))
            .map(|m| format!(" (log: {m})"))
            .unwrap_or_default();
        rep.problems.push(format!(
            "{name}: {what} in {}: expected {} got {got_name}{said}",
            s.short(),
            want.name()
        ));
    }
    match note.as_deref() {
        Some("NOLOG") => {
            rep.unlogged += 1;
            rep.problems
                .push(format!("{name}: {what}: NULL without a log message"));
            cell.push_str(" NOLOG");
        }
        Some(n) => {
            rep.mismatches += 1;
            rep.problems
                .push(format!("{name}: {what} in {}: {n}", s.short()));
            cell.push_str(" MISMATCH(outputs)");
        }
        None => {}
    }
    if let (Some(g), Some(i)) = (got, inst) {
        if g != OK && !i.freed.get() && !i.log().iter().any(|m| m.0 == g) {
            rep.unlogged += 1;
            rep.problems.push(format!(
                "{name}: {what} in {}: fmi3{got_name} without a log message of that status",
                s.short()
            ));
            cell.push_str(" NOLOG");
        }
        if g == ERROR && !i.freed.get() {
            let suffix = after_error(ctx, rep, what, s, i);
            if !suffix.is_empty() && cell.is_empty() {
                cell = status_name(g);
            }
            cell.push_str(&suffix);
        }
        if g == FATAL {
            rep.problems.push(format!(
                "{name}: {what} in {}: fmi3Fatal (no other call may follow on this FMU)",
                s.short()
            ));
        }
    }
    if cell.is_empty() {
        match got {
            Some(OK) | None => "ok".into(),
            Some(g) => status_name(g),
        }
    } else {
        cell.trim().to_string()
    }
}

/// After `what` returned fmi3Error in `s`: the FMU must be in Terminated (§2.3 "Super State: FMU
/// State Settable": "If any function called in super state FMUStateSettable returns fmi3Error,
/// the FMU enters state Terminated"). Terminated allows fmi3Get{VariableType} (§2.3 "State:
/// Terminated") and fmi3Reset (§2.3 FMU State Settable; §2.2 fmi3Error: "it is possible ... to
/// reset the instance by calling fmi3Reset"), and refuses what `s` allowed and Terminated does
/// not ([`forbidden_in_terminated`]). Returns the cell suffix.
fn after_error(ctx: &Ctx, rep: &mut Report, what: &str, s: St, i: &Inst) -> String {
    let name = ctx.fmu.name();
    let rule = "FMI 3.0 §2.3: after fmi3Error the FMU is in Terminated";
    let mut suffix = String::new();
    let mut probe = |label: &str, want: i32, got: i32, i: &Inst, nt: bool| {
        rep.calls += 1;
        if got != want {
            rep.mismatches += 1;
            if nt {
                rep.not_terminated += 1;
            }
            rep.problems.push(format!(
                "{name}: after {what} returned fmi3Error in {}: {label} expected {} got {} ({rule})",
                s.short(),
                status_name(want),
                status_name(got)
            ));
            return false;
        }
        if got == ERROR && !i.log().iter().any(|m| m.0 == ERROR) {
            rep.unlogged += 1;
            rep.problems.push(format!(
                "{name}: after {what} in {}: {label}: fmi3Error without a log message",
                s.short()
            ));
        }
        true
    };
    // 1. A getter (Terminated allows it).
    i.clear_log();
    let vrs = ctx.get_vrs("Float64");
    if !probe("fmi3GetFloat64", OK, i.get_f64(&vrs), i, false) {
        suffix.push_str(" NOGET");
    }
    // 2. What the state allowed and Terminated does not.
    let f = forbidden_in_terminated(s);
    i.clear_log();
    let got = match f {
        "fmi3EnterInitializationMode" => i.enter_init(0.0, None),
        "fmi3DoStep" => i.do_step(i.time, H).0,
        u => i.unary(u),
    };
    if !probe(f, ERROR, got, i, true) {
        suffix.push_str(" NOT-TERM");
    }
    // 3. fmi3Reset, then a new run can start.
    i.clear_log();
    let r = i.unary("fmi3Reset");
    let e = if r == OK { i.enter_init(0.0, None) } else { r };
    if !probe("fmi3Reset + fmi3EnterInitializationMode", OK, e, i, false) {
        suffix.push_str(" NORESET");
    }
    suffix
}

type Misuse = fn(&Ctx, &Inst) -> Option<i32>;

/// One row of bad (or borderline) arguments.
struct Row {
    what: String,
    /// The state reached before the closure runs.
    reach: St,
    /// The state the offending call is made in.
    at: St,
    want: Expect,
    /// Whether the call is made on the instance (log message and follow-up expected).
    on_instance: bool,
    f: Misuse,
}

/// Bad arguments, each in a state where the function is otherwise allowed: fmi3Error expected
/// (§2.2 fmi3Error: "When detecting illegal arguments ... the FMU must return fmi3Error"),
/// unless the row says otherwise.
fn misuses(ctx: &Ctx) -> Vec<Row> {
    use St::*;
    let mut v: Vec<Row> = Vec::new();
    let mut add = |what: &str, reach: St, at: St, want: Expect, on_instance: bool, f: Misuse| {
        v.push(Row {
            what: what.to_string(),
            reach,
            at,
            want,
            on_instance,
            f,
        })
    };
    let err = Expect::Status(ERROR);
    let d = ctx.desc();
    // SAFETY (every closure): a live instance; the bad pointers are NULL or point to memory the
    // FMU must not use; every other pointer points to a buffer of the length passed.
    // §2.2 "Getting and Setting Variable Values": valueReferences / values are vectors of
    // nValueReferences / nValues elements; nValues is the number of serialized values.
    add(
        "GetFloat64(vr = NULL, n = 1)",
        StepMode,
        StepMode,
        err,
        true,
        |c, i| unsafe {
            let mut b = [0.0];
            Some(c.fmu.f::<Getter<f64>>("fmi3GetFloat64")(
                i.raw,
                null(),
                1,
                b.as_mut_ptr(),
                1,
            ))
        },
    );
    add(
        "GetFloat64(values = NULL, n = 1)",
        StepMode,
        StepMode,
        err,
        true,
        |c, i| unsafe {
            let vr = [c.output_vr()];
            Some(c.fmu.f::<Getter<f64>>("fmi3GetFloat64")(
                i.raw,
                vr.as_ptr(),
                1,
                null_mut(),
                1,
            ))
        },
    );
    add(
        "GetFloat64(unknown vr)",
        StepMode,
        StepMode,
        err,
        true,
        |c, i| unsafe {
            let mut b = [0.0];
            Some(c.fmu.f::<Getter<f64>>("fmi3GetFloat64")(
                i.raw,
                &u32::MAX,
                1,
                b.as_mut_ptr(),
                1,
            ))
        },
    );
    add(
        "GetFloat64(scalar, nValues = 2)",
        StepMode,
        StepMode,
        err,
        true,
        |c, i| unsafe {
            let vr = [c.output_vr()];
            let mut b = [0.0; 2];
            Some(c.fmu.f::<Getter<f64>>("fmi3GetFloat64")(
                i.raw,
                vr.as_ptr(),
                1,
                b.as_mut_ptr(),
                2,
            ))
        },
    );
    // §2.2: "The variable type defined in the modelDescription.xml determines the function
    // fmi3Get/Set{VariableType} that must be used".
    if d.scalars("Int32").next().is_some() {
        add(
            "GetFloat64(vr of an Int32)",
            StepMode,
            StepMode,
            err,
            true,
            |c, i| unsafe {
                let vr = c.desc().scalars("Int32").next().map_or(0, |v| v.vr);
                let mut b = [0.0];
                Some(c.fmu.f::<Getter<f64>>("fmi3GetFloat64")(
                    i.raw,
                    &vr,
                    1,
                    b.as_mut_ptr(),
                    1,
                ))
            },
        );
    }
    add(
        "GetFloat32(vr of a Float64)",
        StepMode,
        StepMode,
        err,
        true,
        |c, i| unsafe {
            let vr = [c.output_vr()];
            let mut b = [0f32];
            Some(c.fmu.f::<Getter<f32>>("fmi3GetFloat32")(
                i.raw,
                vr.as_ptr(),
                1,
                b.as_mut_ptr(),
                1,
            ))
        },
    );
    add(
        "GetInt64(vr of a Float64)",
        StepMode,
        StepMode,
        err,
        true,
        |c, i| unsafe {
            let vr = [c.output_vr()];
            let mut b = [0i64];
            Some(c.fmu.f::<Getter<i64>>("fmi3GetInt64")(
                i.raw,
                vr.as_ptr(),
                1,
                b.as_mut_ptr(),
                1,
            ))
        },
    );
    add(
        "GetInt32(unknown vr)",
        StepMode,
        StepMode,
        err,
        true,
        |c, i| unsafe {
            let mut b = [0i32];
            Some(c.fmu.f::<Getter<i32>>("fmi3GetInt32")(
                i.raw,
                &u32::MAX,
                1,
                b.as_mut_ptr(),
                1,
            ))
        },
    );
    if d.scalars("Boolean").next().is_some() {
        add(
            "GetBoolean(values = NULL, n = 1)",
            StepMode,
            StepMode,
            err,
            true,
            |c, i| unsafe {
                let vr = c.desc().scalars("Boolean").next().map_or(0, |v| v.vr);
                Some(c.fmu.f::<Getter<bool>>("fmi3GetBoolean")(
                    i.raw,
                    &vr,
                    1,
                    null_mut(),
                    1,
                ))
            },
        );
    }
    add(
        "GetString(unknown vr)",
        StepMode,
        StepMode,
        err,
        true,
        |c, i| unsafe {
            let mut b = [null::<c_char>()];
            Some(c.fmu.f::<Getter<*const c_char>>("fmi3GetString")(
                i.raw,
                &u32::MAX,
                1,
                b.as_mut_ptr(),
                1,
            ))
        },
    );
    add(
        "GetBinary(vr of a Float64)",
        StepMode,
        StepMode,
        err,
        true,
        |c, i| unsafe {
            let vr = [c.output_vr()];
            let mut sz = [0usize];
            let mut b = [null::<u8>()];
            Some(c.fmu.f::<GetBinary>("fmi3GetBinary")(
                i.raw,
                vr.as_ptr(),
                1,
                sz.as_mut_ptr(),
                b.as_mut_ptr(),
                1,
            ))
        },
    );
    add(
        "SetFloat64(vr = NULL, n = 1)",
        StepMode,
        StepMode,
        err,
        true,
        |c, i| unsafe {
            Some(c.fmu.f::<Setter<f64>>("fmi3SetFloat64")(
                i.raw,
                null(),
                1,
                [0.0].as_ptr(),
                1,
            ))
        },
    );
    add(
        "SetFloat64(values = NULL, n = 1)",
        StepMode,
        StepMode,
        err,
        true,
        |c, i| unsafe {
            let vr = [c.input_vr()];
            Some(c.fmu.f::<Setter<f64>>("fmi3SetFloat64")(
                i.raw,
                vr.as_ptr(),
                1,
                null(),
                1,
            ))
        },
    );
    add(
        "SetFloat64(unknown vr)",
        StepMode,
        StepMode,
        err,
        true,
        |c, i| unsafe {
            Some(c.fmu.f::<Setter<f64>>("fmi3SetFloat64")(
                i.raw,
                &u32::MAX,
                1,
                [0.0].as_ptr(),
                1,
            ))
        },
    );
    add(
        "SetFloat64(scalar, nValues = 2)",
        StepMode,
        StepMode,
        err,
        true,
        |c, i| unsafe {
            let vr = [c.input_vr()];
            Some(c.fmu.f::<Setter<f64>>("fmi3SetFloat64")(
                i.raw,
                vr.as_ptr(),
                1,
                [0.0, 0.0].as_ptr(),
                2,
            ))
        },
    );
    // §4.2 "State: Step Mode": fmi3Set{VariableType} only for inputs and tunable parameters;
    // the independent variable, outputs, fixed parameters are refused.
    if d.scalars("Float64").any(|v| v.causality == "independent") {
        add(
            "SetFloat64(the independent variable)",
            StepMode,
            StepMode,
            err,
            true,
            |c, i| unsafe {
                let vr = c
                    .desc()
                    .scalars("Float64")
                    .find(|v| v.causality == "independent")
                    .map_or(0, |v| v.vr);
                Some(c.fmu.f::<Setter<f64>>("fmi3SetFloat64")(
                    i.raw,
                    &vr,
                    1,
                    [1.0].as_ptr(),
                    1,
                ))
            },
        );
        add(
            "SetFloat64(the independent variable) before init",
            Instantiated,
            Instantiated,
            err,
            true,
            |c, i| unsafe {
                let vr = c
                    .desc()
                    .scalars("Float64")
                    .find(|v| v.causality == "independent")
                    .map_or(0, |v| v.vr);
                Some(c.fmu.f::<Setter<f64>>("fmi3SetFloat64")(
                    i.raw,
                    &vr,
                    1,
                    [1.0].as_ptr(),
                    1,
                ))
            },
        );
    }
    if ctx.output("Float64").is_some() {
        add(
            "SetFloat64(an output)",
            StepMode,
            StepMode,
            err,
            true,
            |c, i| unsafe {
                let vr = [c.output_vr()];
                Some(c.fmu.f::<Setter<f64>>("fmi3SetFloat64")(
                    i.raw,
                    vr.as_ptr(),
                    1,
                    [0.0].as_ptr(),
                    1,
                ))
            },
        );
    }
    if d.scalars("Float64")
        .any(|v| v.causality == "parameter" && v.variability == "fixed")
    {
        add(
            "SetFloat64(fixed parameter) in StepMode",
            StepMode,
            StepMode,
            err,
            true,
            |c, i| unsafe {
                let v = c
                    .desc()
                    .scalars("Float64")
                    .find(|v| v.causality == "parameter" && v.variability == "fixed")
                    .expect("checked");
                let x = [v
                    .start
                    .as_deref()
                    .and_then(|s| s.parse().ok())
                    .unwrap_or(0.0)];
                Some(c.fmu.f::<Setter<f64>>("fmi3SetFloat64")(
                    i.raw,
                    &v.vr,
                    1,
                    x.as_ptr(),
                    1,
                ))
            },
        );
    }
    // §2.2 fmi3Error NOTE: "when setting a constant with a call to fmi3Set{VariableType}, then
    // the function must return with an error"; §2.3 Instantiated: variability != constant.
    if let Some(k) = d
        .vars
        .iter()
        .find(|v| v.variability == "constant" && v.elements.is_none())
    {
        if k.ty == "Int32" {
            add(
                "SetInt32(a constant) before init",
                Instantiated,
                Instantiated,
                err,
                true,
                |c, i| unsafe {
                    let v = c
                        .desc()
                        .vars
                        .iter()
                        .find(|v| v.variability == "constant" && v.elements.is_none())
                        .expect("checked");
                    let x = [v.start.as_deref().and_then(|s| s.parse().ok()).unwrap_or(0)];
                    Some(c.fmu.f::<Setter<i32>>("fmi3SetInt32")(
                        i.raw,
                        &v.vr,
                        1,
                        x.as_ptr(),
                        1,
                    ))
                },
            );
        } else if k.ty == "Float64" {
            add(
                "SetFloat64(a constant) before init",
                Instantiated,
                Instantiated,
                err,
                true,
                |c, i| unsafe {
                    let v = c
                        .desc()
                        .vars
                        .iter()
                        .find(|v| v.variability == "constant" && v.elements.is_none())
                        .expect("checked");
                    let x = [v
                        .start
                        .as_deref()
                        .and_then(|s| s.parse().ok())
                        .unwrap_or(0.0)];
                    Some(c.fmu.f::<Setter<f64>>("fmi3SetFloat64")(
                        i.raw,
                        &v.vr,
                        1,
                        x.as_ptr(),
                        1,
                    ))
                },
            );
        }
    }
    add(
        "SetInt32(unknown vr)",
        Instantiated,
        Instantiated,
        err,
        true,
        |c, i| unsafe {
            Some(c.fmu.f::<Setter<i32>>("fmi3SetInt32")(
                i.raw,
                &u32::MAX,
                1,
                [0].as_ptr(),
                1,
            ))
        },
    );
    add(
        "SetInt32(vr = NULL, n = 1)",
        Instantiated,
        Instantiated,
        err,
        true,
        |c, i| unsafe {
            Some(c.fmu.f::<Setter<i32>>("fmi3SetInt32")(
                i.raw,
                null(),
                1,
                [0].as_ptr(),
                1,
            ))
        },
    );
    add(
        "SetBoolean(unknown vr)",
        Instantiated,
        Instantiated,
        err,
        true,
        |c, i| unsafe {
            Some(c.fmu.f::<Setter<bool>>("fmi3SetBoolean")(
                i.raw,
                &u32::MAX,
                1,
                [false].as_ptr(),
                1,
            ))
        },
    );
    add(
        "SetString(unknown vr)",
        Instantiated,
        Instantiated,
        err,
        true,
        |c, i| unsafe {
            Some(c.fmu.f::<Setter<*const c_char>>("fmi3SetString")(
                i.raw,
                &u32::MAX,
                1,
                [c"x".as_ptr()].as_ptr(),
                1,
            ))
        },
    );
    add(
        "SetFloat32(vr of a Float64)",
        Instantiated,
        Instantiated,
        err,
        true,
        |c, i| unsafe {
            let vr = [c.input_vr()];
            Some(c.fmu.f::<Setter<f32>>("fmi3SetFloat32")(
                i.raw,
                vr.as_ptr(),
                1,
                [0f32].as_ptr(),
                1,
            ))
        },
    );
    // Array variables (§2.2 "Serialization of Array Variables"): one value reference, nValues =
    // the number of elements.
    if first_array_of(d, "Float64").is_some() {
        add(
            "GetFloat64(an array, nValues = its elements)",
            StepMode,
            StepMode,
            Expect::Status(OK),
            true,
            |c, i| unsafe {
                let (a, n) = first_array_of(c.desc(), "Float64").expect("checked");
                let mut b = vec![0.0; n];
                Some(c.fmu.f::<Getter<f64>>("fmi3GetFloat64")(
                    i.raw,
                    &a.vr,
                    1,
                    b.as_mut_ptr(),
                    n,
                ))
            },
        );
        add(
            "GetFloat64(an array, nValues = 1)",
            StepMode,
            StepMode,
            err,
            true,
            |c, i| unsafe {
                let (a, n) = first_array_of(c.desc(), "Float64").expect("checked");
                let mut b = vec![0.0; n];
                Some(c.fmu.f::<Getter<f64>>("fmi3GetFloat64")(
                    i.raw,
                    &a.vr,
                    1,
                    b.as_mut_ptr(),
                    1,
                ))
            },
        );
        add(
            "SetFloat64(an array, its start values) before init",
            Instantiated,
            Instantiated,
            Expect::Status(OK),
            true,
            |c, i| unsafe {
                let (a, n) = first_array_of(c.desc(), "Float64").expect("checked");
                let mut x: Vec<f64> = a
                    .start
                    .as_deref()
                    .unwrap_or("")
                    .split_whitespace()
                    .filter_map(|t| t.parse().ok())
                    .collect();
                x.resize(n, 0.0);
                Some(c.fmu.f::<Setter<f64>>("fmi3SetFloat64")(
                    i.raw,
                    &a.vr,
                    1,
                    x.as_ptr(),
                    n,
                ))
            },
        );
    }
    // §2.3 fmi3SetDebugLogging: "The importer must only use values specified in the
    // modelDescription.xml via element <LogCategories>"; nCategories elements.
    add(
        "SetDebugLogging(categories = NULL, n = 1)",
        StepMode,
        StepMode,
        err,
        true,
        |c, i| unsafe {
            Some(c.fmu.f::<SetDebugLogging>("fmi3SetDebugLogging")(
                i.raw,
                true,
                1,
                null(),
            ))
        },
    );
    add(
        "SetDebugLogging(unknown category)",
        StepMode,
        StepMode,
        err,
        true,
        |c, i| unsafe {
            let cats = [c"logNoSuchCategory".as_ptr()];
            Some(c.fmu.f::<SetDebugLogging>("fmi3SetDebugLogging")(
                i.raw,
                true,
                1,
                cats.as_ptr(),
            ))
        },
    );
    add(
        "SetDebugLogging(category NULL)",
        StepMode,
        StepMode,
        err,
        true,
        |c, i| unsafe {
            let cats = [null::<c_char>()];
            Some(c.fmu.f::<SetDebugLogging>("fmi3SetDebugLogging")(
                i.raw,
                true,
                1,
                cats.as_ptr(),
            ))
        },
    );
    // §2.3 fmi3EnterInitializationMode: startTime, stopTime the boundaries of the independent
    // variable.
    add(
        "EnterInitializationMode(startTime NaN)",
        Instantiated,
        Instantiated,
        err,
        true,
        |_, i| Some(i.enter_init(f64::NAN, None)),
    );
    add(
        "EnterInitializationMode(stopTime < startTime)",
        Instantiated,
        Instantiated,
        err,
        true,
        |_, i| Some(i.enter_init(1.0, Some(0.5))),
    );
    // §2.3 stopTimeDefined: "If the environment tries to compute past stopTime, the FMU has to
    // return fmi3Error".
    add(
        "DoStep(past stopTime)",
        Instantiated,
        StepModeFirst,
        err,
        true,
        |_, i| {
            if i.enter_init(0.0, Some(0.005)) != OK || i.unary("fmi3ExitInitializationMode") != OK {
                return Some(-1);
            }
            i.clear_log();
            Some(i.do_step(0.0, 0.01).0)
        },
    );
    // §4.2 fmi3DoStep: "At the first call of fmi3DoStep, currentCommunicationPoint must be equal
    // to the argument startTime of fmi3EnterInitializationMode"; "communicationStepSize must be
    // > 0.0".
    add(
        "DoStep(first step, t != startTime)",
        StepModeFirst,
        StepModeFirst,
        err,
        true,
        |_, i| Some(i.do_step(1.0, H).0),
    );
    add("DoStep(h = 0)", StepMode, StepMode, err, true, |_, i| {
        Some(i.do_step(i.time, 0.0).0)
    });
    add("DoStep(h < 0)", StepMode, StepMode, err, true, |_, i| {
        Some(i.do_step(i.time, -H).0)
    });
    add("DoStep(h NaN)", StepMode, StepMode, err, true, |_, i| {
        Some(i.do_step(i.time, f64::NAN).0)
    });
    add("DoStep(t NaN)", StepMode, StepMode, err, true, |_, i| {
        Some(i.do_step(f64::NAN, H).0)
    });
    add(
        "DoStep(eventHandlingNeeded = NULL)",
        StepMode,
        StepMode,
        err,
        true,
        |c, i| unsafe {
            let (mut t, mut e, mut l) = (false, false, 0.0);
            Some(c.fmu.f::<DoStep>("fmi3DoStep")(
                i.raw,
                i.time,
                H,
                true,
                null_mut(),
                &mut t,
                &mut e,
                &mut l,
            ))
        },
    );
    add(
        "DoStep(lastSuccessfulTime = NULL)",
        StepMode,
        StepMode,
        err,
        true,
        |c, i| unsafe {
            let (mut a, mut t, mut e) = (false, false, false);
            Some(c.fmu.f::<DoStep>("fmi3DoStep")(
                i.raw,
                i.time,
                H,
                true,
                &mut a,
                &mut t,
                &mut e,
                null_mut(),
            ))
        },
    );
    // §2.2 "Getting and Setting the Complete FMU State".
    add(
        "GetFMUState(FMUState* = NULL)",
        StepMode,
        StepMode,
        err,
        true,
        |c, i| unsafe { Some(c.fmu.f::<GetFmuState>("fmi3GetFMUState")(i.raw, null_mut())) },
    );
    add(
        "SetFMUState(NULL)",
        StepMode,
        StepMode,
        err,
        true,
        |c, i| unsafe { Some(c.fmu.f::<SetFmuState>("fmi3SetFMUState")(i.raw, null_mut())) },
    );
    add(
        "SetFMUState(foreign pointer)",
        StepMode,
        StepMode,
        err,
        true,
        |c, i| unsafe {
            let mut junk = [0u64; 32];
            Some(c.fmu.f::<SetFmuState>("fmi3SetFMUState")(
                i.raw,
                junk.as_mut_ptr() as *mut c_void,
            ))
        },
    );
    // fmi3FreeFMUState: "If a NULL pointer is provided, the call is ignored."
    add(
        "FreeFMUState(*FMUState = NULL): ignored",
        StepMode,
        StepMode,
        Expect::Status(OK),
        true,
        |c, i| unsafe {
            let mut p: *mut c_void = null_mut();
            Some(c.fmu.f::<GetFmuState>("fmi3FreeFMUState")(i.raw, &mut p))
        },
    );
    add(
        "FreeFMUState(foreign pointer)",
        StepMode,
        StepMode,
        err,
        true,
        |c, i| unsafe {
            let mut junk = [0u64; 32];
            let mut p = junk.as_mut_ptr() as *mut c_void;
            Some(c.fmu.f::<GetFmuState>("fmi3FreeFMUState")(i.raw, &mut p))
        },
    );
    add(
        "SerializedFMUStateSize(size = NULL)",
        StepMode,
        StepMode,
        err,
        true,
        |c, i| unsafe {
            let f = &c.fmu;
            let mut p: *mut c_void = null_mut();
            f.f::<GetFmuState>("fmi3GetFMUState")(i.raw, &mut p);
            i.clear_log();
            let s =
                f.f::<SerializedFmuStateSize>("fmi3SerializedFMUStateSize")(i.raw, p, null_mut());
            f.f::<GetFmuState>("fmi3FreeFMUState")(i.raw, &mut p);
            Some(s)
        },
    );
    add(
        "SerializedFMUStateSize(foreign pointer)",
        StepMode,
        StepMode,
        err,
        true,
        |c, i| unsafe {
            let mut junk = [0u64; 32];
            let mut n = 0usize;
            Some(c
                .fmu
                .f::<SerializedFmuStateSize>("fmi3SerializedFMUStateSize")(
                i.raw,
                junk.as_mut_ptr() as *mut c_void,
                &mut n,
            ))
        },
    );
    add(
        "SerializeFMUState(buffer too small)",
        StepMode,
        StepMode,
        err,
        true,
        |c, i| unsafe {
            let f = &c.fmu;
            let mut p: *mut c_void = null_mut();
            f.f::<GetFmuState>("fmi3GetFMUState")(i.raw, &mut p);
            let mut n = 0usize;
            f.f::<SerializedFmuStateSize>("fmi3SerializedFMUStateSize")(i.raw, p, &mut n);
            let mut b = vec![0u8; n];
            i.clear_log();
            let s = f.f::<SerializeFmuState>("fmi3SerializeFMUState")(
                i.raw,
                p,
                b.as_mut_ptr(),
                n.saturating_sub(1),
            );
            f.f::<GetFmuState>("fmi3FreeFMUState")(i.raw, &mut p);
            Some(s)
        },
    );
    add(
        "SerializeFMUState(buffer NULL)",
        StepMode,
        StepMode,
        err,
        true,
        |c, i| unsafe {
            let f = &c.fmu;
            let mut p: *mut c_void = null_mut();
            f.f::<GetFmuState>("fmi3GetFMUState")(i.raw, &mut p);
            i.clear_log();
            let s =
                f.f::<SerializeFmuState>("fmi3SerializeFMUState")(i.raw, p, null_mut(), 1 << 20);
            f.f::<GetFmuState>("fmi3FreeFMUState")(i.raw, &mut p);
            Some(s)
        },
    );
    add(
        "SerializeFMUState(foreign pointer)",
        StepMode,
        StepMode,
        err,
        true,
        |c, i| unsafe {
            let mut junk = [0u64; 32];
            let mut b = [0u8; 64];
            Some(c.fmu.f::<SerializeFmuState>("fmi3SerializeFMUState")(
                i.raw,
                junk.as_mut_ptr() as *mut c_void,
                b.as_mut_ptr(),
                b.len(),
            ))
        },
    );
    fn deser(c: &Ctx, i: &Inst, bytes: &[u8]) -> Option<i32> {
        let mut q: *mut c_void = null_mut();
        // SAFETY: a live instance, `bytes` valid for its length.
        unsafe {
            let s = c.fmu.f::<DeserializeFmuState>("fmi3DeserializeFMUState")(
                i.raw,
                if bytes.is_empty() {
                    null()
                } else {
                    bytes.as_ptr()
                },
                bytes.len(),
                &mut q,
            );
            if !q.is_null() {
                c.fmu.f::<GetFmuState>("fmi3FreeFMUState")(i.raw, &mut q);
            }
            Some(s)
        }
    }
    fn good_bytes(i: &Inst) -> Vec<u8> {
        serialize(i).unwrap_or_default()
    }
    add(
        "DeserializeFMUState(random bytes)",
        StepMode,
        StepMode,
        err,
        true,
        |c, i| {
            let b: Vec<u8> = (0..300u32).map(|k| (k * 37 % 251) as u8).collect();
            deser(c, i, &b)
        },
    );
    add(
        "DeserializeFMUState(truncated)",
        StepMode,
        StepMode,
        err,
        true,
        |c, i| {
            let b = good_bytes(i);
            deser(c, i, &b[..b.len() / 2])
        },
    );
    add(
        "DeserializeFMUState(one bit flipped)",
        StepMode,
        StepMode,
        err,
        true,
        |c, i| {
            let mut b = good_bytes(i);
            let k = b.len() / 2;
            if let Some(x) = b.get_mut(k) {
                *x ^= 0x10;
            }
            deser(c, i, &b)
        },
    );
    add(
        "DeserializeFMUState(NULL bytes, size 100)",
        StepMode,
        StepMode,
        err,
        true,
        |c, i| unsafe {
            let mut q: *mut c_void = null_mut();
            Some(c.fmu.f::<DeserializeFmuState>("fmi3DeserializeFMUState")(
                i.raw,
                null(),
                100,
                &mut q,
            ))
        },
    );
    add(
        "DeserializeFMUState(FMUState* = NULL)",
        StepMode,
        StepMode,
        err,
        true,
        |c, i| unsafe {
            let b = good_bytes(i);
            Some(c.fmu.f::<DeserializeFmuState>("fmi3DeserializeFMUState")(
                i.raw,
                b.as_ptr(),
                b.len(),
                null_mut(),
            ))
        },
    );
    if ctx.foreign_state.is_some() {
        add(
            "DeserializeFMUState(state of another FMU)",
            StepMode,
            StepMode,
            err,
            true,
            |c, i| deser(c, i, c.foreign_state.as_deref().unwrap_or_default()),
        );
    }
    // No instance: fmi3Error, and no logger to tell. §2.3 fmi3FreeInstance: "If a NULL pointer
    // is provided for argument instance, the function call is ignored".
    add(
        "FreeInstance(NULL): ignored",
        StepMode,
        StepMode,
        Expect::Void,
        false,
        |c, _| unsafe {
            c.fmu.f::<FreeInstance>("fmi3FreeInstance")(null_mut());
            None
        },
    );
    add(
        "DoStep(instance = NULL)",
        StepMode,
        StepMode,
        err,
        false,
        |c, _| unsafe {
            let (mut a, mut t, mut e, mut l) = (false, false, false, 0.0);
            Some(c.fmu.f::<DoStep>("fmi3DoStep")(
                null_mut(),
                0.0,
                H,
                true,
                &mut a,
                &mut t,
                &mut e,
                &mut l,
            ))
        },
    );
    add(
        "GetFloat64(instance = NULL)",
        StepMode,
        StepMode,
        err,
        false,
        |c, _| unsafe {
            let mut b = [0.0];
            Some(c.fmu.f::<Getter<f64>>("fmi3GetFloat64")(
                null_mut(),
                &0,
                1,
                b.as_mut_ptr(),
                1,
            ))
        },
    );
    add(
        "Reset(instance = NULL)",
        StepMode,
        StepMode,
        err,
        false,
        |c, _| unsafe { Some(c.fmu.f::<Unary>("fmi3Reset")(null_mut())) },
    );
    add(
        "GetFMUState(instance = NULL)",
        StepMode,
        StepMode,
        err,
        false,
        |c, _| unsafe {
            let mut p: *mut c_void = null_mut();
            Some(c.fmu.f::<GetFmuState>("fmi3GetFMUState")(
                null_mut(),
                &mut p,
            ))
        },
    );
    add(
        "DoStep(instance = foreign pointer)",
        StepMode,
        StepMode,
        err,
        false,
        |c, _| unsafe {
            let mut junk = [0u64; 64];
            let (mut a, mut t, mut e, mut l) = (false, false, false, 0.0);
            Some(c.fmu.f::<DoStep>("fmi3DoStep")(
                junk.as_mut_ptr() as *mut c_void,
                0.0,
                H,
                true,
                &mut a,
                &mut t,
                &mut e,
                &mut l,
            ))
        },
    );
    add(
        "Terminate(instance = freed instance)",
        StepMode,
        StepMode,
        err,
        false,
        |c, _| unsafe {
            let Ok(i) = c.fmu.instantiate() else {
                return Some(OK);
            };
            let raw = i.raw;
            drop(i);
            Some(c.fmu.f::<Unary>("fmi3Terminate")(raw))
        },
    );
    v
}

/// fmi3InstantiateCoSimulation with bad arguments: NULL and a log message expected (§2.3 "Super
/// State: FMU State Settable").
fn instantiate_misuse(ctx: &Ctx, rep: &mut Report, lines: &mut Vec<String>) {
    let f = &ctx.fmu;
    let bad = c"{00000000-0000-0000-0000-000000000000}";
    let cases: [(&str, &CStr, *const c_char, bool); 5] = [
        // "instantiationToken ... must be passed unchanged to the FMU".
        (
            "Instantiate(wrong instantiationToken)",
            c"x",
            bad.as_ptr(),
            false,
        ),
        // "This argument must not be a NULL pointer."
        ("Instantiate(instantiationToken NULL)", c"x", null(), false),
        // "instanceName must be a non empty string (in other words, must have at least one
        // character that is not a white space)".
        (
            "Instantiate(empty instanceName)",
            c"",
            f.token.as_ptr(),
            false,
        ),
        (
            "Instantiate(instanceName of white space)",
            c" \t ",
            f.token.as_ptr(),
            false,
        ),
        // eventModeUsed: "The flag may only be fmi3True, if hasEventMode = true, otherwise the
        // FMU must raise an error."
        (
            "Instantiate(eventModeUsed, hasEventMode false)",
            c"x",
            f.token.as_ptr(),
            true,
        ),
    ];
    for (what, name, token, event_mode) in cases {
        if event_mode && f.desc.caps.has_event_mode {
            continue;
        }
        rep.calls += 1;
        let (i, env) = f.instantiate_raw(name, token, event_mode);
        let logged = messages(env).iter().any(|m| m.0 == ERROR);
        clear_messages(env);
        let cell = if !i.is_null() {
            // SAFETY: the instance just returned.
            unsafe { f.f::<FreeInstance>("fmi3FreeInstance")(i) };
            rep.mismatches += 1;
            rep.problems.push(format!(
                "{}: {what}: expected NULL got an instance",
                f.name()
            ));
            "MISMATCH(expected NULL got an instance)".to_string()
        } else if !logged {
            rep.unlogged += 1;
            rep.problems
                .push(format!("{}: {what}: NULL without a log message", f.name()));
            "NULL NOLOG".to_string()
        } else {
            "NULL ok".to_string()
        };
        lines.push(format!("  {what:<52} {:<14} {cell}", "-"));
    }
    // Still instantiable afterwards.
    rep.calls += 1;
    if f.instantiate().is_err() {
        rep.mismatches += 1;
        rep.problems
            .push(format!("{}: cannot instantiate after refusals", f.name()));
    }
}

/// The matrix of one FMU; `foreign` is another FMU whose states must be refused.
pub fn check_fmu(path: &Path, foreign: Option<&Path>) -> Result<Report, String> {
    let ctx = Ctx::new(path, foreign)?;
    let mut rep = Report::default();
    let caps = ctx.desc().caps;
    println!(
        "\n== {} ({}, FMI {})",
        ctx.fmu.name(),
        path.display(),
        ctx.desc().fmi_version
    );
    println!("   capabilities: {caps:?}");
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
                rep.problems.push(e.clone());
                println!("   {}: FAILED to reach: {e}", s.short());
                reachable.push(false);
            }
        }
    }
    if let Some(r) = ctx.error {
        println!(
            "   {}: reached by fmi3ExitInitializationMode returning fmi3Error with {r:?}",
            St::TerminatedAfterError.short()
        );
    }
    let w = 15;
    println!(
        "cells: ok = fmi3OK as expected; Error/Discard = that status, as expected; n/r = state not \
         reachable; MISMATCH(expected X got Y); NOLOG = no log message of that status; after an \
         fmi3Error: NOT-TERM = a call Terminated refuses was accepted (the FMU did not enter Terminated), NOGET = a getter was \
         refused, NORESET = fmi3Reset did not start a new run"
    );
    let mut header = format!("{:<36}", "function");
    for s in STATES {
        header.push_str(&format!(" {:<w$}", s.short()));
    }
    println!("{header}");
    for func in FUNCTIONS {
        let mut line = format!("{func:<36}");
        for (k, s) in STATES.iter().copied().enumerate() {
            let cell = if !reachable[k] {
                "n/r".to_string()
            } else {
                match ctx.reach(s) {
                    Reach::Ok(i) => {
                        let want = expected(func, s, &caps);
                        i.clear_log();
                        let (got, note) = ctx.call(func, &i, s);
                        // The instantiation functions and fmi3GetVersion act on no instance.
                        let on_instance =
                            !func.starts_with("fmi3Instantiate") && func != "fmi3GetVersion";
                        judge(
                            &ctx,
                            &mut rep,
                            func,
                            s,
                            want,
                            got,
                            on_instance.then_some(&i),
                            note,
                        )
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
        println!("{}", line.trim_end());
    }
    println!("bad arguments (fmi3Error expected unless marked, instance Terminated afterwards):");
    let mut lines = Vec::new();
    instantiate_misuse(&ctx, &mut rep, &mut lines);
    for row in misuses(&ctx) {
        let k = STATES.iter().position(|x| *x == row.reach);
        if k.is_some_and(|k| !reachable[k]) {
            lines.push(format!("  {:<52} {:<14} n/r", row.what, row.at.short()));
            continue;
        }
        let cell = match ctx.reach(row.reach) {
            Reach::Ok(i) => {
                i.clear_log();
                let got = (row.f)(&ctx, &i);
                if got == Some(-1) {
                    rep.mismatches += 1;
                    rep.problems
                        .push(format!("{}: {}: set-up failed", ctx.fmu.name(), row.what));
                    "SETUP FAILED".to_string()
                } else {
                    judge(
                        &ctx,
                        &mut rep,
                        &row.what,
                        row.at,
                        row.want,
                        got,
                        row.on_instance.then_some(&i),
                        None,
                    )
                }
            }
            Reach::NotReachable(_) => "n/r".into(),
            Reach::Failed(e) => {
                rep.mismatches += 1;
                rep.problems.push(e);
                "REACH FAILED".into()
            }
        };
        lines.push(format!("  {:<52} {:<14} {cell}", row.what, row.at.short()));
    }
    for l in lines {
        println!("{l}");
    }
    Ok(rep)
}

/// The FMI 3.0 FMUs of a folder, sorted; others are skipped with a note.
pub fn fmi3_fmus(dir: &Path) -> Result<Vec<PathBuf>, String> {
    let mut all: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(|e| format!("{}: {e}", dir.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "fmu"))
        .collect();
    all.sort();
    let mut out = Vec::new();
    for p in all {
        match read_description(&p).and_then(|x| Desc::parse(&x)) {
            Ok(d) if d.fmi_version.starts_with("3.") => out.push(p),
            Ok(d) => println!(
                "skipping {}: fmiVersion {:?} is not 3.0",
                p.display(),
                d.fmi_version
            ),
            Err(e) => println!("skipping {}: {e}", p.display()),
        }
    }
    Ok(out)
}

/// The matrix of every FMI 3.0 FMU in `dir` (each also serves as the "other FMU" of the next).
pub fn check_dir(dir: &Path) -> Result<Report, String> {
    let fmus = fmi3_fmus(dir)?;
    if fmus.is_empty() {
        return Err(format!("no FMI 3.0 FMU in {}", dir.display()));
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
    println!(
        "of the mismatches, {} are calls accepted after an fmi3Error that Terminated refuses \
         (FMI 3.0 §2.3: after fmi3Error the FMU is in Terminated)",
        rep.not_terminated
    );
    Ok(rep)
}

fn main() {
    let Some(dir) = std::env::args().nth(1) else {
        eprintln!("usage: conformance3 DIR   (checks every FMI 3.0 *.fmu in DIR)");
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
            eprintln!("conformance (FMI 3.0): {e}");
            std::process::exit(2);
        }
    }
}
