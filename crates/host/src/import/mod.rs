//! The importer: loads any FMI 2.0 co-simulation FMU the way other tools do — unzip, parse
//! modelDescription.xml, `dlopen` the binary, resolve all 34 functions, instantiate with
//! callbacks — and wraps its calls in safe methods returning [`ImportError`]s with the FMU's
//! own log messages.

use std::collections::HashMap;
use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering as AtomicOrdering};
use std::sync::{Arc, Mutex};

use libloading::Library;

use gridfmu_fmi::model_description::{ModelDescription, ScalarVariable};
use gridfmu_fmi::package::extract_zip;
use gridfmu_fmi::platform::Platform;
use gridfmu_fmi::types::*;
use gridfmu_fmi::uri::file_uri;
use gridfmu_fmi::variables::VarType;

/// Importer failures.
#[derive(Debug, thiserror::Error)]
pub enum ImportError {
    /// File-system or archive problem.
    #[error("{0}")]
    Archive(String),
    /// modelDescription problem.
    #[error("{path}: {msg}")]
    Description {
        /// FMU.
        path: String,
        /// Problem.
        msg: String,
    },
    /// The binary cannot be loaded or lacks a symbol.
    #[error("{0}")]
    Binary(String),
    /// fmi2Instantiate returned NULL.
    #[error("fmi2Instantiate of `{instance}` failed{log}")]
    Instantiate {
        /// Instance.
        instance: String,
        /// Log messages.
        log: String,
    },
    /// A call returned fmi2Error or fmi2Fatal.
    #[error("{func} on `{instance}` returned {status}{log}")]
    Call {
        /// Function.
        func: &'static str,
        /// Instance.
        instance: String,
        /// Status name.
        status: &'static str,
        /// Log messages.
        log: String,
    },
    /// A variable that the FMU does not have, or of the wrong kind.
    #[error("FMU `{fmu}` has no variable `{name}`{hint}")]
    NoVariable {
        /// FMU.
        fmu: String,
        /// Name.
        name: String,
        /// Hint.
        hint: String,
    },
}

type FnInstantiate = unsafe extern "C" fn(
    Fmi2String,
    Fmi2Type,
    Fmi2String,
    Fmi2String,
    *const Fmi2CallbackFunctions,
    Fmi2Boolean,
    Fmi2Boolean,
) -> Fmi2Component;
type FnC = unsafe extern "C" fn(Fmi2Component) -> c_int;
type FnFree = unsafe extern "C" fn(Fmi2Component);
type FnSetup =
    unsafe extern "C" fn(Fmi2Component, Fmi2Boolean, f64, f64, Fmi2Boolean, f64) -> c_int;
type FnGetR = unsafe extern "C" fn(Fmi2Component, *const u32, usize, *mut f64) -> c_int;
type FnGetI = unsafe extern "C" fn(Fmi2Component, *const u32, usize, *mut c_int) -> c_int;
type FnGetS = unsafe extern "C" fn(Fmi2Component, *const u32, usize, *mut Fmi2String) -> c_int;
type FnSetR = unsafe extern "C" fn(Fmi2Component, *const u32, usize, *const f64) -> c_int;
type FnSetI = unsafe extern "C" fn(Fmi2Component, *const u32, usize, *const c_int) -> c_int;
type FnSetS = unsafe extern "C" fn(Fmi2Component, *const u32, usize, *const Fmi2String) -> c_int;
type FnDoStep = unsafe extern "C" fn(Fmi2Component, f64, f64, Fmi2Boolean) -> c_int;
type FnGetState = unsafe extern "C" fn(Fmi2Component, *mut Fmi2FmuState) -> c_int;
type FnSetState = unsafe extern "C" fn(Fmi2Component, Fmi2FmuState) -> c_int;
type FnStateSize = unsafe extern "C" fn(Fmi2Component, Fmi2FmuState, *mut usize) -> c_int;
type FnSerialize = unsafe extern "C" fn(Fmi2Component, Fmi2FmuState, *mut c_char, usize) -> c_int;
type FnDeserialize =
    unsafe extern "C" fn(Fmi2Component, *const c_char, usize, *mut Fmi2FmuState) -> c_int;
type FnRealStatus = unsafe extern "C" fn(Fmi2Component, c_int, *mut f64) -> c_int;
type FnBoolStatus = unsafe extern "C" fn(Fmi2Component, c_int, *mut c_int) -> c_int;
type FnDebug = unsafe extern "C" fn(Fmi2Component, Fmi2Boolean, usize, *const Fmi2String) -> c_int;
type FnVersion = unsafe extern "C" fn() -> Fmi2String;

/// The 34 functions, resolved. Those gridfmu's master does not call are resolved anyway: a
/// missing one means a broken FMU, as fmpy also reports.
#[allow(missing_docs)]
#[derive(Clone, Copy)]
pub struct Api {
    pub get_types_platform: FnVersion,
    pub get_version: FnVersion,
    pub set_debug_logging: FnDebug,
    pub instantiate: FnInstantiate,
    pub free_instance: FnFree,
    pub setup_experiment: FnSetup,
    pub enter_initialization_mode: FnC,
    pub exit_initialization_mode: FnC,
    pub terminate: FnC,
    pub reset: FnC,
    pub get_real: FnGetR,
    pub get_integer: FnGetI,
    pub get_boolean: FnGetI,
    pub get_string: FnGetS,
    pub set_real: FnSetR,
    pub set_integer: FnSetI,
    pub set_boolean: FnSetI,
    pub set_string: FnSetS,
    pub get_fmu_state: FnGetState,
    pub set_fmu_state: FnSetState,
    pub free_fmu_state: FnGetState,
    pub serialized_fmu_state_size: FnStateSize,
    pub serialize_fmu_state: FnSerialize,
    pub deserialize_fmu_state: FnDeserialize,
    pub do_step: FnDoStep,
    pub cancel_step: FnC,
    pub get_real_status: FnRealStatus,
    pub get_boolean_status: FnBoolStatus,
    /// The remaining six, resolved only to check they exist.
    pub others: [*const c_void; 6],
}

unsafe impl Send for Api {}
unsafe impl Sync for Api {}

/// The 34 symbol names of an FMI 2.0 co-simulation FMU.
pub const ALL_FUNCTIONS: [&str; 34] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetRealStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2GetStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetStringStatus",
];

static UNPACK_COUNTER: AtomicU64 = AtomicU64::new(0);

/// A loaded FMU: unpacked files, parsed description, opened library.
pub struct Fmu {
    /// Parsed modelDescription.xml.
    pub description: ModelDescription,
    /// Resolved functions.
    pub api: Api,
    /// The archive it came from.
    pub path: PathBuf,
    /// Where it is unpacked.
    pub dir: PathBuf,
    by_name: HashMap<String, usize>,
    // Dropped before the directory is removed.
    _lib: Option<Library>,
    owns_dir: bool,
}

impl Drop for Fmu {
    fn drop(&mut self) {
        self._lib.take();
        if self.owns_dir {
            let _ = std::fs::remove_dir_all(&self.dir);
        }
    }
}

/// The largest modelDescription.xml the importer reads (64 MiB; one of a large model with
/// thousands of variables is a few MB).
pub const MAX_DESCRIPTION_BYTES: u64 = 64 << 20;

impl Fmu {
    /// Unpack and load an `.fmu` archive (within [`gridfmu_fmi::package::ExtractLimits`]'s
    /// defaults; hostile entries are refused, see [`gridfmu_fmi::package::extract_zip_within`]).
    pub fn load(path: &Path) -> Result<Arc<Self>, ImportError> {
        if !path.is_file() {
            return Err(ImportError::Archive(format!(
                "FMU file {} not found",
                path.display()
            )));
        }
        let dir = std::env::temp_dir().join(format!(
            "gridfmu-{}-{}",
            std::process::id(),
            UNPACK_COUNTER.fetch_add(1, AtomicOrdering::Relaxed)
        ));
        std::fs::create_dir_all(&dir)
            .map_err(|e| ImportError::Archive(format!("{}: {e}", dir.display())))?;
        if let Err(e) = extract_zip(path, &dir) {
            let _ = std::fs::remove_dir_all(&dir);
            // The package error names the archive and says what is wrong with it.
            return Err(ImportError::Archive(e.to_string()));
        }
        let r = Self::load_dir(&dir, path);
        match r {
            Ok(mut f) => {
                f.owns_dir = true;
                Ok(Arc::new(f))
            }
            Err(e) => {
                let _ = std::fs::remove_dir_all(&dir);
                Err(e)
            }
        }
    }

    /// Load an already unpacked FMU directory (not removed on drop).
    pub fn load_unpacked(dir: &Path) -> Result<Arc<Self>, ImportError> {
        Self::load_dir(dir, dir).map(Arc::new)
    }

    fn load_dir(dir: &Path, origin: &Path) -> Result<Self, ImportError> {
        let desc_err = |msg: String| ImportError::Description {
            path: origin.display().to_string(),
            msg,
        };
        let md_path = dir.join("modelDescription.xml");
        let size = std::fs::metadata(&md_path)
            .map_err(|e| desc_err(format!("no readable modelDescription.xml ({e})")))?
            .len();
        if size > MAX_DESCRIPTION_BYTES {
            return Err(desc_err(format!(
                "modelDescription.xml is {size} bytes, beyond the limit of {MAX_DESCRIPTION_BYTES}"
            )));
        }
        let xml = std::fs::read_to_string(&md_path)
            .map_err(|e| desc_err(format!("no readable modelDescription.xml ({e})")))?;
        let description = ModelDescription::from_xml(&xml).map_err(|e| desc_err(e.to_string()))?;
        let Some(cs) = &description.co_simulation else {
            return Err(desc_err(
                "the FMU does not support co-simulation (no <CoSimulation> element)".into(),
            ));
        };
        // The binary of the platform this importer runs on (FMI 2.0 §2.1: binaries/<platform>/).
        let Some(platform) = Platform::host() else {
            return Err(ImportError::Binary(format!(
                "{}: this machine is none of the platforms gridfmu's importer knows ({})",
                origin.display(),
                Platform::ALL.map(|p| p.folder()).join(", ")
            )));
        };
        let entry = platform.binary_entry(&cs.model_identifier);
        let lib_path = dir.join(&entry);
        if !lib_path.is_file() {
            let mut present: Vec<String> = std::fs::read_dir(dir.join("binaries"))
                .map(|d| {
                    d.filter_map(|e| e.ok())
                        .filter(|e| e.path().is_dir())
                        .map(|e| e.file_name().to_string_lossy().into_owned())
                        .collect()
                })
                .unwrap_or_default();
            present.sort();
            let present = if present.is_empty() {
                "none".to_string()
            } else {
                present.join(", ")
            };
            return Err(ImportError::Binary(format!(
                "{}: no binary for {platform} (expected {entry}; binaries for: {present})",
                origin.display(),
            )));
        }
        // SAFETY: loading a shared library runs its initialisers; that is what importing an FMU means.
        let lib = unsafe { Library::new(&lib_path) }
            .map_err(|e| ImportError::Binary(format!("cannot load {}: {e}", lib_path.display())))?;
        let api = resolve(&lib, &lib_path)?;
        let by_name = description
            .model_variables
            .variables
            .iter()
            .enumerate()
            .map(|(i, v)| (v.name.clone(), i))
            .collect();
        Ok(Self {
            description,
            api,
            path: origin.to_path_buf(),
            dir: dir.to_path_buf(),
            by_name,
            _lib: Some(lib),
            owns_dir: false,
        })
    }

    /// The model name.
    pub fn name(&self) -> &str {
        &self.description.model_name
    }

    /// A variable by name.
    pub fn variable(&self, name: &str) -> Result<&ScalarVariable, ImportError> {
        self.by_name
            .get(name)
            .map(|&i| &self.description.model_variables.variables[i])
            .ok_or_else(|| {
                let close: Vec<&str> = self
                    .by_name
                    .keys()
                    .filter(|k| {
                        k.to_lowercase().contains(&name.to_lowercase())
                            || name.to_lowercase().contains(&k.to_lowercase())
                    })
                    .map(|s| s.as_str())
                    .take(5)
                    .collect();
                ImportError::NoVariable {
                    fmu: self.name().to_string(),
                    name: name.to_string(),
                    hint: if close.is_empty() {
                        String::new()
                    } else {
                        format!(" (similar: {})", close.join(", "))
                    },
                }
            })
    }

    /// Type and value reference of a variable.
    pub fn reference(&self, name: &str) -> Result<(VarType, u32), ImportError> {
        let v = self.variable(name)?;
        let (t, _) = v.type_and_attrs().ok_or_else(|| ImportError::NoVariable {
            fmu: self.name().to_string(),
            name: name.into(),
            hint: " (it has no type element)".into(),
        })?;
        Ok((t, v.value_reference))
    }

    /// The `file://` URI of the unpacked `resources/` folder.
    pub fn resource_uri(&self) -> String {
        let mut u = file_uri(&self.dir.join("resources"));
        u.push('/');
        u
    }
}

fn resolve(lib: &Library, path: &Path) -> Result<Api, ImportError> {
    fn sym<T: Copy>(lib: &Library, path: &Path, name: &str) -> Result<T, ImportError> {
        let cname = format!("{name}\0");
        // SAFETY: the symbol is an FMI function of the type the standard gives it.
        unsafe { lib.get::<T>(cname.as_bytes()) }
            .map(|s| *s)
            .map_err(|e| {
                ImportError::Binary(format!("{}: undefined symbol {name} ({e})", path.display()))
            })
    }
    let mut others = [std::ptr::null(); 6];
    for (k, name) in ALL_FUNCTIONS[28..].iter().enumerate() {
        others[k] = sym::<*const c_void>(lib, path, name)?;
    }
    Ok(Api {
        get_types_platform: sym(lib, path, "fmi2GetTypesPlatform")?,
        get_version: sym(lib, path, "fmi2GetVersion")?,
        set_debug_logging: sym(lib, path, "fmi2SetDebugLogging")?,
        instantiate: sym(lib, path, "fmi2Instantiate")?,
        free_instance: sym(lib, path, "fmi2FreeInstance")?,
        setup_experiment: sym(lib, path, "fmi2SetupExperiment")?,
        enter_initialization_mode: sym(lib, path, "fmi2EnterInitializationMode")?,
        exit_initialization_mode: sym(lib, path, "fmi2ExitInitializationMode")?,
        terminate: sym(lib, path, "fmi2Terminate")?,
        reset: sym(lib, path, "fmi2Reset")?,
        get_real: sym(lib, path, "fmi2GetReal")?,
        get_integer: sym(lib, path, "fmi2GetInteger")?,
        get_boolean: sym(lib, path, "fmi2GetBoolean")?,
        get_string: sym(lib, path, "fmi2GetString")?,
        set_real: sym(lib, path, "fmi2SetReal")?,
        set_integer: sym(lib, path, "fmi2SetInteger")?,
        set_boolean: sym(lib, path, "fmi2SetBoolean")?,
        set_string: sym(lib, path, "fmi2SetString")?,
        get_fmu_state: sym(lib, path, "fmi2GetFMUstate")?,
        set_fmu_state: sym(lib, path, "fmi2SetFMUstate")?,
        free_fmu_state: sym(lib, path, "fmi2FreeFMUstate")?,
        serialized_fmu_state_size: sym(lib, path, "fmi2SerializedFMUstateSize")?,
        serialize_fmu_state: sym(lib, path, "fmi2SerializeFMUstate")?,
        deserialize_fmu_state: sym(lib, path, "fmi2DeSerializeFMUstate")?,
        do_step: sym(lib, path, "fmi2DoStep")?,
        cancel_step: sym(lib, path, "fmi2CancelStep")?,
        get_real_status: sym(lib, path, "fmi2GetRealStatus")?,
        get_boolean_status: sym(lib, path, "fmi2GetBooleanStatus")?,
        others,
    })
}

/// One message an FMU logged.
#[derive(Debug, Clone, PartialEq)]
pub struct LogRecord {
    /// Instance name it gave.
    pub instance: String,
    /// Status.
    pub status: Fmi2Status,
    /// Category.
    pub category: String,
    /// Text.
    pub message: String,
}

unsafe extern "C" {
    /// The C shim (logger.c) that formats a variadic log call and forwards it to the sink (public
    /// for the slave crate's tests, which need a real variadic logger).
    pub fn gridfmu_importer_logger(
        env: *mut c_void,
        instance: *const c_char,
        status: c_int,
        category: *const c_char,
        format: *const c_char,
        ...
    );
}

/// The component environment handed to the FMU. `sink` must stay the first field: the C shim
/// reads it from there.
#[repr(C)]
struct LogEnv {
    sink: unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char),
    records: Mutex<Vec<LogRecord>>,
    echo: bool,
}

unsafe extern "C" fn log_sink(
    env: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    let _ = std::panic::catch_unwind(|| {
        // SAFETY: env is the LogEnv we passed; strings are NUL-terminated or NULL.
        let env = unsafe { &*(env as *const LogEnv) };
        let s = |p: *const c_char| {
            if p.is_null() {
                String::new()
            } else {
                unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
            }
        };
        let rec = LogRecord {
            instance: s(instance),
            status: Fmi2Status::from_raw(status),
            category: s(category),
            message: s(message),
        };
        if env.echo {
            eprintln!(
                "[{}] {} {}: {}",
                rec.status.name(),
                rec.instance,
                rec.category,
                rec.message
            );
        }
        if let Ok(mut r) = env.records.lock() {
            if r.len() >= 10_000 {
                r.remove(0);
            }
            r.push(rec);
        }
    });
}

/// A live instance of an FMU.
pub struct Instance {
    /// The FMU.
    pub fmu: Arc<Fmu>,
    /// Instance name.
    pub name: String,
    comp: Fmi2Component,
    env: Box<LogEnv>,
    _callbacks: Box<Fmi2CallbackFunctions>,
}

// An instance is used from one thread at a time (the standard's rule), and may move threads.
unsafe impl Send for Instance {}

impl Drop for Instance {
    fn drop(&mut self) {
        // SAFETY: comp came from this FMU's fmi2Instantiate and is freed once.
        unsafe { (self.fmu.api.free_instance)(self.comp) };
    }
}

/// Options for instantiation.
#[derive(Debug, Clone, Copy, Default)]
pub struct InstantiateOptions {
    /// Pass loggingOn = true.
    pub logging_on: bool,
    /// Print every message to stderr as it arrives.
    pub echo: bool,
}

impl Instance {
    /// `fmi2Instantiate` for co-simulation with the FMU's own GUID and resources.
    pub fn new(fmu: &Arc<Fmu>, name: &str, opts: InstantiateOptions) -> Result<Self, ImportError> {
        let guid = fmu.description.guid.clone();
        Self::with_guid(fmu, name, &guid, opts)
    }

    /// As [`Instance::new`] with a chosen GUID (to test a wrong one).
    pub fn with_guid(
        fmu: &Arc<Fmu>,
        name: &str,
        guid: &str,
        opts: InstantiateOptions,
    ) -> Result<Self, ImportError> {
        Self::instantiate_as(fmu, name, guid, FMI2_CO_SIMULATION, opts)
    }

    /// The general form: any GUID and `fmuType` (to test refusals).
    pub fn instantiate_as(
        fmu: &Arc<Fmu>,
        name: &str,
        guid: &str,
        fmu_type: Fmi2Type,
        opts: InstantiateOptions,
    ) -> Result<Self, ImportError> {
        let env = Box::new(LogEnv {
            sink: log_sink,
            records: Mutex::new(Vec::new()),
            echo: opts.echo,
        });
        let logger: Fmi2CallbackLogger = Some(gridfmu_importer_logger);
        let callbacks = Box::new(Fmi2CallbackFunctions {
            logger,
            allocate_memory: Some(calloc_cb),
            free_memory: Some(free_cb),
            step_finished: None,
            component_environment: &*env as *const LogEnv as *mut c_void,
        });
        let cname = CString::new(name).map_err(|_| ImportError::Instantiate {
            instance: name.into(),
            log: ": instance name contains NUL".into(),
        })?;
        let cguid = CString::new(guid).unwrap_or_default();
        let curi = CString::new(fmu.resource_uri()).unwrap_or_default();
        // SAFETY: all pointers valid for the call; callbacks and env outlive the instance.
        let comp = unsafe {
            (fmu.api.instantiate)(
                cname.as_ptr(),
                fmu_type,
                cguid.as_ptr(),
                curi.as_ptr(),
                &*callbacks,
                FMI2_FALSE,
                opts.logging_on as Fmi2Boolean,
            )
        };
        if comp.is_null() {
            let log = format_log(&env);
            return Err(ImportError::Instantiate {
                instance: name.into(),
                log,
            });
        }
        Ok(Self {
            fmu: fmu.clone(),
            name: name.into(),
            comp,
            env,
            _callbacks: callbacks,
        })
    }

    /// The raw component (for tests that call the API directly).
    pub fn raw(&self) -> Fmi2Component {
        self.comp
    }

    /// Messages logged so far.
    pub fn log(&self) -> Vec<LogRecord> {
        self.env
            .records
            .lock()
            .map(|r| r.clone())
            .unwrap_or_default()
    }

    /// Forget logged messages.
    pub fn clear_log(&self) {
        if let Ok(mut r) = self.env.records.lock() {
            r.clear();
        }
    }

    fn status(&self, func: &'static str, raw: c_int) -> Result<Fmi2Status, ImportError> {
        let s = Fmi2Status::from_raw(raw);
        match s {
            Fmi2Status::Ok | Fmi2Status::Warning | Fmi2Status::Discard | Fmi2Status::Pending => {
                Ok(s)
            }
            _ => Err(ImportError::Call {
                func,
                instance: self.name.clone(),
                status: s.name(),
                log: format_log(&self.env),
            }),
        }
    }

    /// `fmi2SetupExperiment`.
    pub fn setup_experiment(
        &self,
        start: f64,
        stop: Option<f64>,
    ) -> Result<Fmi2Status, ImportError> {
        // SAFETY: live component.
        let r = unsafe {
            (self.fmu.api.setup_experiment)(
                self.comp,
                FMI2_FALSE,
                0.0,
                start,
                stop.is_some() as c_int,
                stop.unwrap_or(0.0),
            )
        };
        self.status("fmi2SetupExperiment", r)
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization_mode(&self) -> Result<Fmi2Status, ImportError> {
        let r = unsafe { (self.fmu.api.enter_initialization_mode)(self.comp) };
        self.status("fmi2EnterInitializationMode", r)
    }

    /// `fmi2ExitInitializationMode`.
    pub fn exit_initialization_mode(&self) -> Result<Fmi2Status, ImportError> {
        let r = unsafe { (self.fmu.api.exit_initialization_mode)(self.comp) };
        self.status("fmi2ExitInitializationMode", r)
    }

    /// `fmi2Terminate`.
    pub fn terminate(&self) -> Result<Fmi2Status, ImportError> {
        let r = unsafe { (self.fmu.api.terminate)(self.comp) };
        self.status("fmi2Terminate", r)
    }

    /// `fmi2Reset`.
    pub fn reset(&self) -> Result<Fmi2Status, ImportError> {
        let r = unsafe { (self.fmu.api.reset)(self.comp) };
        self.status("fmi2Reset", r)
    }

    /// `fmi2DoStep`.
    pub fn do_step(&self, t: f64, h: f64) -> Result<Fmi2Status, ImportError> {
        let r = unsafe { (self.fmu.api.do_step)(self.comp, t, h, FMI2_TRUE) };
        self.status("fmi2DoStep", r)
    }

    /// `fmi2GetReal` into a buffer.
    pub fn get_real_into(&self, vrs: &[u32], out: &mut [f64]) -> Result<Fmi2Status, ImportError> {
        assert_eq!(vrs.len(), out.len(), "get_real_into: buffer length");
        let r = unsafe {
            (self.fmu.api.get_real)(self.comp, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
        };
        self.status("fmi2GetReal", r)
    }

    /// `fmi2GetReal`.
    pub fn get_real(&self, vrs: &[u32]) -> Result<Vec<f64>, ImportError> {
        let mut out = vec![0.0; vrs.len()];
        self.get_real_into(vrs, &mut out)?;
        Ok(out)
    }

    /// `fmi2SetReal`.
    pub fn set_real(&self, vrs: &[u32], values: &[f64]) -> Result<Fmi2Status, ImportError> {
        assert_eq!(vrs.len(), values.len(), "set_real: lengths");
        let r =
            unsafe { (self.fmu.api.set_real)(self.comp, vrs.as_ptr(), vrs.len(), values.as_ptr()) };
        self.status("fmi2SetReal", r)
    }

    /// `fmi2GetInteger`.
    pub fn get_integer(&self, vrs: &[u32]) -> Result<Vec<i32>, ImportError> {
        let mut out = vec![0; vrs.len()];
        let r = unsafe {
            (self.fmu.api.get_integer)(self.comp, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
        };
        self.status("fmi2GetInteger", r)?;
        Ok(out)
    }

    /// `fmi2SetInteger`.
    pub fn set_integer(&self, vrs: &[u32], values: &[i32]) -> Result<Fmi2Status, ImportError> {
        assert_eq!(vrs.len(), values.len(), "set_integer: lengths");
        let r = unsafe {
            (self.fmu.api.set_integer)(self.comp, vrs.as_ptr(), vrs.len(), values.as_ptr())
        };
        self.status("fmi2SetInteger", r)
    }

    /// `fmi2GetBoolean`.
    pub fn get_boolean(&self, vrs: &[u32]) -> Result<Vec<bool>, ImportError> {
        let mut out = vec![0; vrs.len()];
        let r = unsafe {
            (self.fmu.api.get_boolean)(self.comp, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
        };
        self.status("fmi2GetBoolean", r)?;
        Ok(out.into_iter().map(|b| b != 0).collect())
    }

    /// `fmi2SetBoolean`.
    pub fn set_boolean(&self, vrs: &[u32], values: &[bool]) -> Result<Fmi2Status, ImportError> {
        let v: Vec<c_int> = values.iter().map(|&b| b as c_int).collect();
        let r =
            unsafe { (self.fmu.api.set_boolean)(self.comp, vrs.as_ptr(), vrs.len(), v.as_ptr()) };
        self.status("fmi2SetBoolean", r)
    }

    /// Set a variable by name from a number (Real, Integer or Boolean ≠ 0).
    pub fn set_by_name(&self, name: &str, value: f64) -> Result<Fmi2Status, ImportError> {
        let (t, vr) = self.fmu.reference(name)?;
        match t {
            VarType::Real => self.set_real(&[vr], &[value]),
            VarType::Integer => self.set_integer(&[vr], &[value as i32]),
            VarType::Boolean => self.set_boolean(&[vr], &[value != 0.0]),
            VarType::String => Err(ImportError::NoVariable {
                fmu: self.fmu.name().into(),
                name: name.into(),
                hint: " as a number (it is a String)".into(),
            }),
        }
    }

    /// Get a variable by name as a number.
    pub fn get_by_name(&self, name: &str) -> Result<f64, ImportError> {
        let (t, vr) = self.fmu.reference(name)?;
        match t {
            VarType::Real => Ok(self.get_real(&[vr])?[0]),
            VarType::Integer => Ok(self.get_integer(&[vr])?[0] as f64),
            VarType::Boolean => Ok(self.get_boolean(&[vr])?[0] as u8 as f64),
            VarType::String => Err(ImportError::NoVariable {
                fmu: self.fmu.name().into(),
                name: name.into(),
                hint: " as a number (it is a String)".into(),
            }),
        }
    }

    /// `fmi2GetBooleanStatus(fmi2Terminated)`.
    pub fn terminated(&self) -> Result<bool, ImportError> {
        let mut v: c_int = 0;
        let r = unsafe { (self.fmu.api.get_boolean_status)(self.comp, FMI2_TERMINATED, &mut v) };
        self.status("fmi2GetBooleanStatus", r)?;
        Ok(v != 0)
    }

    /// `fmi2GetRealStatus(fmi2LastSuccessfulTime)`.
    pub fn last_successful_time(&self) -> Result<f64, ImportError> {
        let mut v = 0.0;
        let r =
            unsafe { (self.fmu.api.get_real_status)(self.comp, FMI2_LAST_SUCCESSFUL_TIME, &mut v) };
        self.status("fmi2GetRealStatus", r)?;
        Ok(v)
    }

    /// `fmi2GetFMUstate` then serialise it; the state is freed.
    pub fn serialize_state(&self) -> Result<Vec<u8>, ImportError> {
        let mut st: Fmi2FmuState = std::ptr::null_mut();
        let api = &self.fmu.api;
        self.status("fmi2GetFMUstate", unsafe {
            (api.get_fmu_state)(self.comp, &mut st)
        })?;
        let mut size = 0usize;
        let r = unsafe { (api.serialized_fmu_state_size)(self.comp, st, &mut size) };
        let out = self.status("fmi2SerializedFMUstateSize", r).and_then(|_| {
            let mut buf = vec![0u8; size];
            let r = unsafe {
                (api.serialize_fmu_state)(self.comp, st, buf.as_mut_ptr() as *mut c_char, size)
            };
            self.status("fmi2SerializeFMUstate", r).map(|_| buf)
        });
        unsafe { (api.free_fmu_state)(self.comp, &mut st) };
        out
    }

    /// Deserialise bytes into a state and set it; the state is freed.
    pub fn restore_serialized(&self, bytes: &[u8]) -> Result<(), ImportError> {
        let api = &self.fmu.api;
        let mut st: Fmi2FmuState = std::ptr::null_mut();
        let r = unsafe {
            (api.deserialize_fmu_state)(
                self.comp,
                bytes.as_ptr() as *const c_char,
                bytes.len(),
                &mut st,
            )
        };
        self.status("fmi2DeSerializeFMUstate", r)?;
        let r = unsafe { (api.set_fmu_state)(self.comp, st) };
        let out = self.status("fmi2SetFMUstate", r).map(|_| ());
        unsafe { (api.free_fmu_state)(self.comp, &mut st) };
        out
    }
}

unsafe extern "C" fn calloc_cb(n: usize, size: usize) -> *mut c_void {
    unsafe extern "C" {
        fn calloc(n: usize, size: usize) -> *mut c_void;
    }
    // SAFETY: libc calloc.
    unsafe { calloc(n, size) }
}

unsafe extern "C" fn free_cb(p: *mut c_void) {
    unsafe extern "C" {
        fn free(p: *mut c_void);
    }
    // SAFETY: libc free of a calloc'd pointer.
    unsafe { free(p) }
}

fn format_log(env: &LogEnv) -> String {
    let r = env.records.lock().map(|r| r.clone()).unwrap_or_default();
    let errs: Vec<String> = r
        .iter()
        .rev()
        .filter(|m| m.status >= Fmi2Status::Discard)
        .take(3)
        .map(|m| m.message.clone())
        .collect();
    if errs.is_empty() {
        String::new()
    } else {
        format!(
            ": {}",
            errs.into_iter().rev().collect::<Vec<_>>().join("; ")
        )
    }
}
