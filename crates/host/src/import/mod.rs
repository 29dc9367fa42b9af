//! The importer: loads any FMI 2.0 or FMI 3.0 co-simulation FMU the way other tools do — unzip,
//! parse modelDescription.xml (its `fmiVersion` picks the parser), `dlopen` the binary, resolve
//! the version's functions (FMI 2.0: all 34; FMI 3.0: [`FMI3_FUNCTIONS`]), instantiate with
//! callbacks — and wraps its calls in safe methods returning [`ImportError`]s with the FMU's
//! own log messages. One [`Instance`] type serves both versions.

use std::cell::Cell;
use std::collections::HashMap;
use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering as AtomicOrdering};
use std::sync::{Arc, Mutex};

use libloading::Library;

use gridfmu_fmi::fmi3::model_description::{
    Fmi3Type, ModelDescription as Fmi3Description, Variable as Fmi3Variable,
};
pub use gridfmu_fmi::instance::FmiVersion;
use gridfmu_fmi::model_description::{ModelDescription, ScalarVariable, root_fmi_version};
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
    /// fmi2Instantiate or fmi3InstantiateCoSimulation returned NULL.
    #[error("{func} of `{instance}` failed{log}")]
    Instantiate {
        /// Function.
        func: &'static str,
        /// Instance.
        instance: String,
        /// Log messages.
        log: String,
    },
    /// A call returned fmi2Error or fmi2Fatal (fmi3Error, fmi3Fatal).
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

/// The FMI 3.0 functions gridfmu's importer resolves at load (a missing one refuses the FMU):
/// those it calls, and GetVersion and SetDebugLogging.
pub const FMI3_FUNCTIONS: [&str; 23] = [
    "fmi3GetVersion",
    "fmi3SetDebugLogging",
    "fmi3InstantiateCoSimulation",
    "fmi3FreeInstance",
    "fmi3EnterInitializationMode",
    "fmi3ExitInitializationMode",
    "fmi3Terminate",
    "fmi3Reset",
    "fmi3GetFloat64",
    "fmi3GetInt32",
    "fmi3GetBoolean",
    "fmi3GetString",
    "fmi3SetFloat64",
    "fmi3SetInt32",
    "fmi3SetBoolean",
    "fmi3SetString",
    "fmi3GetFMUState",
    "fmi3SetFMUState",
    "fmi3FreeFMUState",
    "fmi3SerializedFMUStateSize",
    "fmi3SerializeFMUState",
    "fmi3DeserializeFMUState",
    "fmi3DoStep",
];

/// The FMI 3.0 functions of [`FMI3_FUNCTIONS`], resolved.
#[allow(missing_docs)]
#[derive(Clone, Copy)]
pub struct Api3 {
    pub get_version: fmi3_fn::GetVersion,
    pub set_debug_logging: fmi3_fn::SetDebugLogging,
    pub instantiate_co_simulation: fmi3_fn::InstantiateCoSimulation,
    pub free_instance: fmi3_fn::FreeInstance,
    pub enter_initialization_mode: fmi3_fn::EnterInitializationMode,
    pub exit_initialization_mode: fmi3_fn::Unary,
    pub terminate: fmi3_fn::Unary,
    pub reset: fmi3_fn::Unary,
    pub get_float64: fmi3_fn::GetFloat64,
    pub get_int32: fmi3_fn::GetInt32,
    pub get_boolean: fmi3_fn::GetBoolean,
    pub get_string: fmi3_fn::GetString,
    pub set_float64: fmi3_fn::SetFloat64,
    pub set_int32: fmi3_fn::SetInt32,
    pub set_boolean: fmi3_fn::SetBoolean,
    pub set_string: fmi3_fn::SetString,
    pub get_fmu_state: fmi3_fn::GetFmuState,
    pub set_fmu_state: fmi3_fn::SetFmuState,
    pub free_fmu_state: fmi3_fn::GetFmuState,
    pub serialized_fmu_state_size: fmi3_fn::SerializedFmuStateSize,
    pub serialize_fmu_state: fmi3_fn::SerializeFmuState,
    pub deserialize_fmu_state: fmi3_fn::DeserializeFmuState,
    pub do_step: fmi3_fn::DoStep,
}

/// An FMI 2.0 FMU's description and functions.
pub struct Fmi2 {
    /// Parsed modelDescription.xml.
    pub description: ModelDescription,
    /// Resolved functions.
    pub api: Api,
}

/// An FMI 3.0 FMU's description and functions.
pub struct Fmi3 {
    /// Parsed modelDescription.xml.
    pub description: Fmi3Description,
    /// Resolved functions.
    pub api: Api3,
}

enum Kind {
    Fmi2(Fmi2),
    Fmi3(Fmi3),
}

/// A variable of an FMU of either version, as the importer and the master see it.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    /// Name.
    pub name: String,
    /// Value reference.
    pub value_reference: u32,
    /// The type the importer reads it as: FMI 2.0's Real, Integer (and Enumeration), Boolean,
    /// String; FMI 3.0's Float64, Int32, Boolean, String. `None`: another type (FMI 3.0's
    /// Float32, Int8 … UInt64, Binary, Enumeration, Clock), which the importer does not read.
    pub ty: Option<VarType>,
    /// The type's name in the FMU's version (`Real`, `Float64`, `UInt64`, …).
    pub type_name: &'static str,
    /// Causality (`local` when not given).
    pub causality: String,
    /// Variability (as given, `None` when not).
    pub variability: Option<String>,
    /// The start value(s) as written: one for a scalar, an array's in order.
    pub start: Vec<String>,
    /// How many dimensions it has (an FMI 3.0 array's; 0 for a scalar).
    pub dimensions: usize,
    /// How many values it holds (1 for a scalar; the product of the extents for an array).
    pub count: usize,
}

impl Variable {
    /// Whether it is an array variable (FMI 3.0).
    pub fn is_array(&self) -> bool {
        self.dimensions > 0
    }
}

fn fmi2_variable(v: &ScalarVariable) -> Variable {
    let (ty, type_name, start) = match v.type_and_attrs() {
        Some((t, a)) => {
            let name = if v.enumeration.is_some() {
                "Enumeration"
            } else {
                match t {
                    VarType::Real => "Real",
                    VarType::Integer => "Integer",
                    VarType::Boolean => "Boolean",
                    VarType::String => "String",
                }
            };
            (Some(t), name, a.start.iter().cloned().collect())
        }
        None => (None, "no type element", vec![]),
    };
    Variable {
        name: v.name.clone(),
        value_reference: v.value_reference,
        ty,
        type_name,
        causality: v.causality.clone().unwrap_or_else(|| "local".into()),
        variability: v.variability.clone(),
        start,
        dimensions: 0,
        count: 1,
    }
}

fn fmi3_variable(md: &Fmi3Description, v: &Fmi3Variable) -> Result<Variable, String> {
    let ty = match v.ty {
        Fmi3Type::Float64 => Some(VarType::Real),
        Fmi3Type::Int32 => Some(VarType::Integer),
        Fmi3Type::Boolean => Some(VarType::Boolean),
        Fmi3Type::String => Some(VarType::String),
        _ => None,
    };
    Ok(Variable {
        name: v.name.clone(),
        value_reference: v.value_reference,
        ty,
        type_name: v.ty.name(),
        causality: v.causality().to_string(),
        variability: v.variability.clone(),
        start: v.start_values(),
        dimensions: v.dimensions.len(),
        count: md.value_count(v).map_err(|e| e.to_string())?,
    })
}

// Short-lived: the sizes of the two do not matter.
#[allow(clippy::large_enum_variant)]
enum Parsed {
    Fmi2(ModelDescription),
    Fmi3(Fmi3Description),
}

/// A modelDescription.xml of FMI 2.0 or 3.0 read as the importer reads it, before it looks for
/// the binary: the version decides the parser, a co-simulation interface must be there, every
/// variable must map to the importer's view of it.
pub struct Description {
    parsed: Parsed,
    /// The co-simulation `modelIdentifier` (the binary's name).
    pub model_identifier: String,
    /// The variables, as [`Fmu::variables`] gives them.
    pub variables: Vec<Variable>,
}

impl Description {
    /// Read a modelDescription.xml's text; the error says what is wrong with it.
    pub fn read(xml: &str) -> Result<Self, String> {
        // Without an fmiVersion the FMI 2.0 parser says what is missing.
        let fmi3 = match root_fmi_version(xml) {
            None | Some("2.0") => false,
            Some(v) if is_fmi3(v) => true,
            Some(v) => {
                return Err(format!(
                    "fmiVersion is `{v}`: gridfmu's importer reads FMI 2.0 and FMI 3.0 FMUs"
                ));
            }
        };
        let no_cs = || "the FMU does not support co-simulation (no <CoSimulation> element)";
        if fmi3 {
            let d = Fmi3Description::from_xml(xml).map_err(|e| e.to_string())?;
            let model_identifier = d
                .co_simulation
                .as_ref()
                .ok_or_else(no_cs)?
                .model_identifier
                .clone();
            let variables = d
                .model_variables
                .variables
                .iter()
                .map(|v| fmi3_variable(&d, v))
                .collect::<Result<Vec<_>, _>>()?;
            Ok(Self {
                parsed: Parsed::Fmi3(d),
                model_identifier,
                variables,
            })
        } else {
            let d = ModelDescription::from_xml(xml).map_err(|e| e.to_string())?;
            let model_identifier = d
                .co_simulation
                .as_ref()
                .ok_or_else(no_cs)?
                .model_identifier
                .clone();
            let variables = d
                .model_variables
                .variables
                .iter()
                .map(fmi2_variable)
                .collect();
            Ok(Self {
                parsed: Parsed::Fmi2(d),
                model_identifier,
                variables,
            })
        }
    }

    /// The FMI version it declares ("2.0" or "3.0").
    pub fn fmi_version(&self) -> &'static str {
        match self.parsed {
            Parsed::Fmi2(_) => "2.0",
            Parsed::Fmi3(_) => "3.0",
        }
    }
}

static UNPACK_COUNTER: AtomicU64 = AtomicU64::new(0);

/// A loaded FMU of FMI 2.0 or 3.0: unpacked files, parsed description, opened library.
pub struct Fmu {
    /// The archive it came from.
    pub path: PathBuf,
    /// Where it is unpacked.
    pub dir: PathBuf,
    kind: Kind,
    variables: Vec<Variable>,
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

/// Whether an `fmiVersion` is one of FMI 3.0 (3.0, or a later 3.x).
fn is_fmi3(v: &str) -> bool {
    v == "3.0" || v.starts_with("3.")
}

impl Fmu {
    /// Unpack and load an `.fmu` archive of FMI 2.0 or 3.0 (within
    /// [`gridfmu_fmi::package::ExtractLimits`]'s defaults; hostile entries are refused, see
    /// [`gridfmu_fmi::package::extract_zip_within`]).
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
        let Description {
            parsed: description,
            model_identifier,
            variables,
        } = Description::read(&xml).map_err(desc_err)?;
        let fmi3 = matches!(description, Parsed::Fmi3(_));
        // The binary of the platform this importer runs on (FMI 2.0 §2.1: binaries/<platform>/;
        // FMI 3.0 §2.5.1.4: binaries/<arch>-<sys>/).
        let Some(platform) = Platform::host() else {
            return Err(ImportError::Binary(format!(
                "{}: this machine is none of the platforms gridfmu's importer knows ({})",
                origin.display(),
                Platform::ALL.map(|p| p.folder()).join(", ")
            )));
        };
        let entry = if fmi3 {
            platform.fmi3_binary_entry(&model_identifier)
        } else {
            platform.binary_entry(&model_identifier)
        };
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
            let platform = if fmi3 {
                platform.fmi3_folder()
            } else {
                platform.folder()
            };
            return Err(ImportError::Binary(format!(
                "{}: no binary for {platform} (expected {entry}; binaries for: {present})",
                origin.display(),
            )));
        }
        // SAFETY: loading a shared library runs its initialisers; that is what importing an FMU means.
        let lib = unsafe { Library::new(&lib_path) }
            .map_err(|e| ImportError::Binary(format!("cannot load {}: {e}", lib_path.display())))?;
        let kind = match description {
            Parsed::Fmi2(description) => Kind::Fmi2(Fmi2 {
                description,
                api: resolve(&lib, &lib_path)?,
            }),
            Parsed::Fmi3(description) => Kind::Fmi3(Fmi3 {
                description,
                api: resolve3(&lib, &lib_path)?,
            }),
        };
        let by_name = variables
            .iter()
            .enumerate()
            .map(|(i, v)| (v.name.clone(), i))
            .collect();
        Ok(Self {
            path: origin.to_path_buf(),
            dir: dir.to_path_buf(),
            kind,
            variables,
            by_name,
            _lib: Some(lib),
            owns_dir: false,
        })
    }

    /// The FMI version of its description.
    pub fn version(&self) -> FmiVersion {
        match self.kind {
            Kind::Fmi2(_) => FmiVersion::Fmi2,
            Kind::Fmi3(_) => FmiVersion::Fmi3,
        }
    }

    /// Its FMI 2.0 description and functions (`None` for an FMI 3.0 FMU).
    pub fn fmi2(&self) -> Option<&Fmi2> {
        match &self.kind {
            Kind::Fmi2(f) => Some(f),
            Kind::Fmi3(_) => None,
        }
    }

    /// Its FMI 3.0 description and functions (`None` for an FMI 2.0 FMU).
    pub fn fmi3(&self) -> Option<&Fmi3> {
        match &self.kind {
            Kind::Fmi3(f) => Some(f),
            Kind::Fmi2(_) => None,
        }
    }

    /// The model name.
    pub fn name(&self) -> &str {
        match &self.kind {
            Kind::Fmi2(f) => &f.description.model_name,
            Kind::Fmi3(f) => &f.description.model_name,
        }
    }

    /// The GUID (FMI 2.0) or instantiation token (FMI 3.0) its instantiation checks.
    pub fn instantiation_token(&self) -> &str {
        match &self.kind {
            Kind::Fmi2(f) => &f.description.guid,
            Kind::Fmi3(f) => &f.description.instantiation_token,
        }
    }

    /// Whether it declares both FMU-state get/set and serialisation.
    pub fn can_serialize_state(&self) -> bool {
        match &self.kind {
            Kind::Fmi2(f) => f.description.co_simulation.as_ref().is_some_and(|c| {
                c.can_get_and_set_fmu_state == Some(true) && c.can_serialize_fmu_state == Some(true)
            }),
            Kind::Fmi3(f) => f.description.co_simulation.as_ref().is_some_and(|c| {
                c.can_get_and_set_fmu_state == Some(true) && c.can_serialize_fmu_state == Some(true)
            }),
        }
    }

    /// Its variables, in the order of the description.
    pub fn variables(&self) -> &[Variable] {
        &self.variables
    }

    /// A variable by name.
    pub fn variable(&self, name: &str) -> Result<&Variable, ImportError> {
        self.by_name
            .get(name)
            .map(|&i| &self.variables[i])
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

    /// The type the importer reads a variable as, or why it cannot.
    fn typed(&self, v: &Variable) -> Result<VarType, ImportError> {
        v.ty.ok_or_else(|| ImportError::NoVariable {
            fmu: self.name().to_string(),
            name: v.name.clone(),
            hint: format!(
                " of a type the importer reads (it is a {}; gridfmu's importer reads FMI 2.0's \
                 Real, Integer, Boolean and String, FMI 3.0's Float64, Int32, Boolean and String)",
                v.type_name
            ),
        })
    }

    /// Type and value reference of a scalar variable (an array is refused: connections,
    /// inputs and recordings are scalar).
    pub fn reference(&self, name: &str) -> Result<(VarType, u32), ImportError> {
        let v = self.variable(name)?;
        let t = self.typed(v)?;
        if v.is_array() {
            return Err(ImportError::NoVariable {
                fmu: self.name().to_string(),
                name: name.into(),
                hint: format!(
                    " as a scalar (it is an array of {} values: only scalar variables are \
                     connected, driven or recorded; an array parameter is set whole)",
                    v.count
                ),
            });
        }
        Ok((t, v.value_reference))
    }

    /// The `file://` URI of the unpacked `resources/` folder (FMI 2.0's `fmuResourceLocation`).
    pub fn resource_uri(&self) -> String {
        let mut u = file_uri(&self.dir.join("resources"));
        u.push('/');
        u
    }

    /// The native absolute path of the unpacked `resources/` folder with a trailing separator
    /// (FMI 3.0's `resourcePath`).
    pub fn resource_path(&self) -> String {
        let dir = self.dir.join("resources");
        let dir = std::path::absolute(&dir).unwrap_or(dir);
        let mut p = dir.display().to_string();
        if !p.ends_with(std::path::MAIN_SEPARATOR) {
            p.push(std::path::MAIN_SEPARATOR);
        }
        p
    }
}

fn resolve3(lib: &Library, path: &Path) -> Result<Api3, ImportError> {
    fn sym<T: Copy>(lib: &Library, path: &Path, name: &str) -> Result<T, ImportError> {
        let cname = format!("{name}\0");
        // SAFETY: the symbol is an FMI 3.0 function of the type the standard gives it.
        unsafe { lib.get::<T>(cname.as_bytes()) }
            .map(|s| *s)
            .map_err(|e| {
                ImportError::Binary(format!(
                    "{}: undefined symbol {name} (an FMI 3.0 FMU must export it; {e})",
                    path.display()
                ))
            })
    }
    let f = &FMI3_FUNCTIONS;
    Ok(Api3 {
        get_version: sym(lib, path, f[0])?,
        set_debug_logging: sym(lib, path, f[1])?,
        instantiate_co_simulation: sym(lib, path, f[2])?,
        free_instance: sym(lib, path, f[3])?,
        enter_initialization_mode: sym(lib, path, f[4])?,
        exit_initialization_mode: sym(lib, path, f[5])?,
        terminate: sym(lib, path, f[6])?,
        reset: sym(lib, path, f[7])?,
        get_float64: sym(lib, path, f[8])?,
        get_int32: sym(lib, path, f[9])?,
        get_boolean: sym(lib, path, f[10])?,
        get_string: sym(lib, path, f[11])?,
        set_float64: sym(lib, path, f[12])?,
        set_int32: sym(lib, path, f[13])?,
        set_boolean: sym(lib, path, f[14])?,
        set_string: sym(lib, path, f[15])?,
        get_fmu_state: sym(lib, path, f[16])?,
        set_fmu_state: sym(lib, path, f[17])?,
        free_fmu_state: sym(lib, path, f[18])?,
        serialized_fmu_state_size: sym(lib, path, f[19])?,
        serialize_fmu_state: sym(lib, path, f[20])?,
        deserialize_fmu_state: sym(lib, path, f[21])?,
        do_step: sym(lib, path, f[22])?,
    })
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
    /// The instance's name (FMI 3.0's logger is not given it).
    name: String,
}

/// A C string or "" for NULL.
///
/// # Safety
/// `p` is NULL or NUL-terminated.
unsafe fn c_string(p: *const c_char) -> String {
    if p.is_null() {
        String::new()
    } else {
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

/// Keep one message (the last 10 000), printing it first if asked to.
fn record(env: &LogEnv, instance: String, status: c_int, category: String, message: String) {
    let rec = LogRecord {
        instance,
        status: Fmi2Status::from_raw(status),
        category,
        message,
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
        unsafe {
            record(
                env,
                c_string(instance),
                status,
                c_string(category),
                c_string(message),
            )
        };
    });
}

/// What FMI 3.0's fmi3DoStep said through its out-arguments.
#[derive(Debug, Clone, Copy)]
struct StepEnd {
    terminate_simulation: bool,
    last_successful_time: f64,
}

/// A live instance of an FMU (FMI 2.0 or 3.0: the same methods, each calling its version's
/// function).
pub struct Instance {
    /// The FMU.
    pub fmu: Arc<Fmu>,
    /// Instance name.
    pub name: String,
    comp: *mut c_void,
    env: Box<LogEnv>,
    _callbacks: Option<Box<Fmi2CallbackFunctions>>,
    /// FMI 3.0: start and stop time, given to fmi3EnterInitializationMode (FMI 2.0 gives them to
    /// fmi2SetupExperiment).
    experiment: Cell<(f64, Option<f64>)>,
    /// FMI 3.0: the out-arguments of the last fmi3DoStep.
    step_end: Cell<Option<StepEnd>>,
}

// An instance is used from one thread at a time (the standard's rule), and may move threads.
unsafe impl Send for Instance {}

impl Drop for Instance {
    fn drop(&mut self) {
        // SAFETY: comp came from this FMU's instantiate function and is freed once.
        match &self.fmu.kind {
            Kind::Fmi2(f) => unsafe { (f.api.free_instance)(self.comp) },
            Kind::Fmi3(f) => unsafe { (f.api.free_instance)(self.comp) },
        }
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

/// The name the standard of `version` gives a status.
fn status_name(version: FmiVersion, s: Fmi2Status) -> &'static str {
    match version {
        FmiVersion::Fmi2 => s.name(),
        FmiVersion::Fmi3 => match s {
            Fmi2Status::Ok => "fmi3OK",
            Fmi2Status::Warning => "fmi3Warning",
            Fmi2Status::Discard => "fmi3Discard",
            Fmi2Status::Error => "fmi3Error",
            Fmi2Status::Fatal => "fmi3Fatal",
            // fmi3Status has no Pending (5): a code outside its statuses.
            Fmi2Status::Pending => "a status code outside fmi3Status",
        },
    }
}

/// The FMI 3.0 logger: no varargs, so no C shim; the instance name is the environment's.
unsafe extern "C" fn log_message3(
    env: *mut c_void,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    let _ = std::panic::catch_unwind(|| {
        if env.is_null() {
            return;
        }
        // SAFETY: env is the LogEnv we passed; strings are NUL-terminated or NULL.
        let env = unsafe { &*(env as *const LogEnv) };
        unsafe {
            record(
                env,
                env.name.clone(),
                status,
                c_string(category),
                c_string(message),
            )
        };
    });
}

impl Instance {
    /// Instantiate for co-simulation with the FMU's own GUID (FMI 2.0) or instantiation token
    /// (FMI 3.0) and resources.
    pub fn new(fmu: &Arc<Fmu>, name: &str, opts: InstantiateOptions) -> Result<Self, ImportError> {
        let token = fmu.instantiation_token().to_string();
        Self::with_guid(fmu, name, &token, opts)
    }

    /// As [`Instance::new`] with a chosen GUID or instantiation token (to test a wrong one).
    pub fn with_guid(
        fmu: &Arc<Fmu>,
        name: &str,
        guid: &str,
        opts: InstantiateOptions,
    ) -> Result<Self, ImportError> {
        Self::instantiate_as(fmu, name, guid, FMI2_CO_SIMULATION, opts)
    }

    /// The general form: any GUID and `fmuType` (to test refusals). An FMI 3.0 FMU is
    /// instantiated by `fmi3InstantiateCoSimulation`, so `fmu_type` must be co-simulation.
    pub fn instantiate_as(
        fmu: &Arc<Fmu>,
        name: &str,
        guid: &str,
        fmu_type: Fmi2Type,
        opts: InstantiateOptions,
    ) -> Result<Self, ImportError> {
        let func = match fmu.version() {
            FmiVersion::Fmi2 => "fmi2Instantiate",
            FmiVersion::Fmi3 => "fmi3InstantiateCoSimulation",
        };
        let refused = |log: &str| ImportError::Instantiate {
            func,
            instance: name.into(),
            log: log.into(),
        };
        let env = Box::new(LogEnv {
            sink: log_sink,
            records: Mutex::new(Vec::new()),
            echo: opts.echo,
            name: name.to_string(),
        });
        let cname = CString::new(name).map_err(|_| refused(": instance name contains NUL"))?;
        let cguid = CString::new(guid).unwrap_or_default();
        let env_ptr = &*env as *const LogEnv as *mut c_void;
        let (comp, callbacks) = match &fmu.kind {
            Kind::Fmi2(f) => {
                let callbacks = Box::new(Fmi2CallbackFunctions {
                    logger: Some(gridfmu_importer_logger),
                    allocate_memory: Some(calloc_cb),
                    free_memory: Some(free_cb),
                    step_finished: None,
                    component_environment: env_ptr,
                });
                let curi = CString::new(fmu.resource_uri()).unwrap_or_default();
                // SAFETY: all pointers valid for the call; callbacks and env outlive the instance.
                let comp = unsafe {
                    (f.api.instantiate)(
                        cname.as_ptr(),
                        fmu_type,
                        cguid.as_ptr(),
                        curi.as_ptr(),
                        &*callbacks,
                        FMI2_FALSE,
                        opts.logging_on as Fmi2Boolean,
                    )
                };
                (comp, Some(callbacks))
            }
            Kind::Fmi3(f) => {
                if fmu_type != FMI2_CO_SIMULATION {
                    return Err(refused(
                        ": an FMI 3.0 FMU is instantiated for co-simulation only here \
                         (fmi3InstantiateCoSimulation)",
                    ));
                }
                let cpath = CString::new(fmu.resource_path()).unwrap_or_default();
                // SAFETY: as above; no intermediate update, no event mode, no early return.
                let comp = unsafe {
                    (f.api.instantiate_co_simulation)(
                        cname.as_ptr(),
                        cguid.as_ptr(),
                        cpath.as_ptr(),
                        false,
                        opts.logging_on,
                        false,
                        false,
                        std::ptr::null(),
                        0,
                        env_ptr,
                        Some(log_message3),
                        std::ptr::null(),
                    )
                };
                // With logging off an FMI 3.0 FMU may only log errors (§2.3.1), so a step's
                // warnings, such as why it asked to stop (terminateSimulation), would be lost:
                // where the FMU declares the category logStatusWarning, record it (echoed only
                // with `echo`).
                let warn = CString::new("logStatusWarning").expect("no NUL");
                let declares = f
                    .description
                    .log_categories
                    .as_ref()
                    .is_some_and(|c| c.categories.iter().any(|k| k.name == "logStatusWarning"));
                if !comp.is_null() && !opts.logging_on && declares {
                    // SAFETY: a live instance, one category name.
                    unsafe { (f.api.set_debug_logging)(comp, true, 1, &warn.as_ptr()) };
                }
                (comp, None)
            }
        };
        if comp.is_null() {
            return Err(refused(&format_log(&env)));
        }
        Ok(Self {
            fmu: fmu.clone(),
            name: name.into(),
            comp,
            env,
            _callbacks: callbacks,
            experiment: Cell::new((0.0, None)),
            step_end: Cell::new(None),
        })
    }

    /// The raw component (`fmi2Component` or `fmi3Instance`, for tests that call the API
    /// directly).
    pub fn raw(&self) -> *mut c_void {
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
        let fmi3 = self.fmu.version() == FmiVersion::Fmi3;
        match s {
            Fmi2Status::Ok | Fmi2Status::Warning | Fmi2Status::Discard => Ok(s),
            Fmi2Status::Pending if !fmi3 => Ok(s),
            _ => Err(ImportError::Call {
                func,
                instance: self.name.clone(),
                status: status_name(self.fmu.version(), s),
                log: format_log(&self.env),
            }),
        }
    }

    /// `fmi2SetupExperiment`; for FMI 3.0 the times are kept for `fmi3EnterInitializationMode`.
    pub fn setup_experiment(
        &self,
        start: f64,
        stop: Option<f64>,
    ) -> Result<Fmi2Status, ImportError> {
        match &self.fmu.kind {
            Kind::Fmi2(f) => {
                // SAFETY: live component.
                let r = unsafe {
                    (f.api.setup_experiment)(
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
            Kind::Fmi3(_) => {
                self.experiment.set((start, stop));
                Ok(Fmi2Status::Ok)
            }
        }
    }

    /// `fmi2EnterInitializationMode`, or `fmi3EnterInitializationMode` with the times of
    /// [`Instance::setup_experiment`] (no tolerance).
    pub fn enter_initialization_mode(&self) -> Result<Fmi2Status, ImportError> {
        match &self.fmu.kind {
            Kind::Fmi2(f) => {
                let r = unsafe { (f.api.enter_initialization_mode)(self.comp) };
                self.status("fmi2EnterInitializationMode", r)
            }
            Kind::Fmi3(f) => {
                let (start, stop) = self.experiment.get();
                let r = unsafe {
                    (f.api.enter_initialization_mode)(
                        self.comp,
                        false,
                        0.0,
                        start,
                        stop.is_some(),
                        stop.unwrap_or(0.0),
                    )
                };
                self.status("fmi3EnterInitializationMode", r)
            }
        }
    }

    /// `fmi2ExitInitializationMode` / `fmi3ExitInitializationMode`.
    pub fn exit_initialization_mode(&self) -> Result<Fmi2Status, ImportError> {
        match &self.fmu.kind {
            Kind::Fmi2(f) => {
                let r = unsafe { (f.api.exit_initialization_mode)(self.comp) };
                self.status("fmi2ExitInitializationMode", r)
            }
            Kind::Fmi3(f) => {
                let r = unsafe { (f.api.exit_initialization_mode)(self.comp) };
                self.status("fmi3ExitInitializationMode", r)
            }
        }
    }

    /// `fmi2Terminate` / `fmi3Terminate`.
    pub fn terminate(&self) -> Result<Fmi2Status, ImportError> {
        match &self.fmu.kind {
            Kind::Fmi2(f) => {
                let r = unsafe { (f.api.terminate)(self.comp) };
                self.status("fmi2Terminate", r)
            }
            Kind::Fmi3(f) => {
                let r = unsafe { (f.api.terminate)(self.comp) };
                self.status("fmi3Terminate", r)
            }
        }
    }

    /// `fmi2Reset` / `fmi3Reset`.
    pub fn reset(&self) -> Result<Fmi2Status, ImportError> {
        match &self.fmu.kind {
            Kind::Fmi2(f) => {
                let r = unsafe { (f.api.reset)(self.comp) };
                self.status("fmi2Reset", r)
            }
            Kind::Fmi3(f) => {
                self.step_end.set(None);
                let r = unsafe { (f.api.reset)(self.comp) };
                self.status("fmi3Reset", r)
            }
        }
    }

    /// `fmi2DoStep` / `fmi3DoStep` (noSetFMUStatePriorToCurrentPoint true). FMI 3.0's
    /// out-arguments are kept: [`Instance::terminated`], [`Instance::last_successful_time`].
    pub fn do_step(&self, t: f64, h: f64) -> Result<Fmi2Status, ImportError> {
        match &self.fmu.kind {
            Kind::Fmi2(f) => {
                let r = unsafe { (f.api.do_step)(self.comp, t, h, FMI2_TRUE) };
                self.status("fmi2DoStep", r)
            }
            Kind::Fmi3(f) => {
                let (mut event, mut terminate, mut early, mut last) = (false, false, false, t);
                // SAFETY: live instance, four valid out-pointers.
                let r = unsafe {
                    (f.api.do_step)(
                        self.comp,
                        t,
                        h,
                        true,
                        &mut event,
                        &mut terminate,
                        &mut early,
                        &mut last,
                    )
                };
                self.step_end.set(Some(StepEnd {
                    terminate_simulation: terminate,
                    last_successful_time: last,
                }));
                self.status("fmi3DoStep", r)
            }
        }
    }

    /// Whether the last step asked to end the simulation: FMI 3.0's terminateSimulation of
    /// fmi3DoStep (always false for FMI 2.0, whose FMUs say it with fmi2Discard and the
    /// fmi2Terminated status, [`Instance::terminated`]).
    pub fn step_requested_termination(&self) -> bool {
        self.step_end.get().is_some_and(|s| s.terminate_simulation)
    }

    /// `fmi2GetReal` / `fmi3GetFloat64` into a buffer.
    pub fn get_real_into(&self, vrs: &[u32], out: &mut [f64]) -> Result<Fmi2Status, ImportError> {
        assert_eq!(vrs.len(), out.len(), "get_real_into: buffer length");
        self.get_float_values(vrs, out)
    }

    /// Get Float values: `out` holds every value of `vrs` in order (FMI 3.0 arrays hold
    /// several; FMI 2.0 needs as many values as references).
    fn get_float_values(&self, vrs: &[u32], out: &mut [f64]) -> Result<Fmi2Status, ImportError> {
        match &self.fmu.kind {
            Kind::Fmi2(f) => {
                assert_eq!(vrs.len(), out.len(), "fmi2GetReal: one value per reference");
                let r = unsafe {
                    (f.api.get_real)(self.comp, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
                };
                self.status("fmi2GetReal", r)
            }
            Kind::Fmi3(f) => {
                let r = unsafe {
                    (f.api.get_float64)(
                        self.comp,
                        vrs.as_ptr(),
                        vrs.len(),
                        out.as_mut_ptr(),
                        out.len(),
                    )
                };
                self.status("fmi3GetFloat64", r)
            }
        }
    }

    /// `fmi2GetReal` / `fmi3GetFloat64`.
    pub fn get_real(&self, vrs: &[u32]) -> Result<Vec<f64>, ImportError> {
        let mut out = vec![0.0; vrs.len()];
        self.get_real_into(vrs, &mut out)?;
        Ok(out)
    }

    /// `fmi2SetReal` / `fmi3SetFloat64`.
    pub fn set_real(&self, vrs: &[u32], values: &[f64]) -> Result<Fmi2Status, ImportError> {
        assert_eq!(vrs.len(), values.len(), "set_real: lengths");
        self.set_float_values(vrs, values)
    }

    fn set_float_values(&self, vrs: &[u32], values: &[f64]) -> Result<Fmi2Status, ImportError> {
        match &self.fmu.kind {
            Kind::Fmi2(f) => {
                assert_eq!(
                    vrs.len(),
                    values.len(),
                    "fmi2SetReal: one value per reference"
                );
                let r = unsafe {
                    (f.api.set_real)(self.comp, vrs.as_ptr(), vrs.len(), values.as_ptr())
                };
                self.status("fmi2SetReal", r)
            }
            Kind::Fmi3(f) => {
                let r = unsafe {
                    (f.api.set_float64)(
                        self.comp,
                        vrs.as_ptr(),
                        vrs.len(),
                        values.as_ptr(),
                        values.len(),
                    )
                };
                self.status("fmi3SetFloat64", r)
            }
        }
    }

    fn get_integer_values(&self, vrs: &[u32], out: &mut [i32]) -> Result<Fmi2Status, ImportError> {
        match &self.fmu.kind {
            Kind::Fmi2(f) => {
                assert_eq!(
                    vrs.len(),
                    out.len(),
                    "fmi2GetInteger: one value per reference"
                );
                let r = unsafe {
                    (f.api.get_integer)(self.comp, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
                };
                self.status("fmi2GetInteger", r)
            }
            Kind::Fmi3(f) => {
                let r = unsafe {
                    (f.api.get_int32)(
                        self.comp,
                        vrs.as_ptr(),
                        vrs.len(),
                        out.as_mut_ptr(),
                        out.len(),
                    )
                };
                self.status("fmi3GetInt32", r)
            }
        }
    }

    /// `fmi2GetInteger` / `fmi3GetInt32`.
    pub fn get_integer(&self, vrs: &[u32]) -> Result<Vec<i32>, ImportError> {
        let mut out = vec![0; vrs.len()];
        self.get_integer_values(vrs, &mut out)?;
        Ok(out)
    }

    fn set_integer_values(&self, vrs: &[u32], values: &[i32]) -> Result<Fmi2Status, ImportError> {
        match &self.fmu.kind {
            Kind::Fmi2(f) => {
                assert_eq!(
                    vrs.len(),
                    values.len(),
                    "fmi2SetInteger: one value per reference"
                );
                let r = unsafe {
                    (f.api.set_integer)(self.comp, vrs.as_ptr(), vrs.len(), values.as_ptr())
                };
                self.status("fmi2SetInteger", r)
            }
            Kind::Fmi3(f) => {
                let r = unsafe {
                    (f.api.set_int32)(
                        self.comp,
                        vrs.as_ptr(),
                        vrs.len(),
                        values.as_ptr(),
                        values.len(),
                    )
                };
                self.status("fmi3SetInt32", r)
            }
        }
    }

    /// `fmi2SetInteger` / `fmi3SetInt32`.
    pub fn set_integer(&self, vrs: &[u32], values: &[i32]) -> Result<Fmi2Status, ImportError> {
        assert_eq!(vrs.len(), values.len(), "set_integer: lengths");
        self.set_integer_values(vrs, values)
    }

    fn get_boolean_values(&self, vrs: &[u32], n: usize) -> Result<Vec<bool>, ImportError> {
        match &self.fmu.kind {
            Kind::Fmi2(f) => {
                assert_eq!(vrs.len(), n, "fmi2GetBoolean: one value per reference");
                let mut out = vec![0; n];
                let r = unsafe {
                    (f.api.get_boolean)(self.comp, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
                };
                self.status("fmi2GetBoolean", r)?;
                Ok(out.into_iter().map(|b| b != 0).collect())
            }
            Kind::Fmi3(f) => {
                let mut out = vec![false; n];
                let r = unsafe {
                    (f.api.get_boolean)(self.comp, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), n)
                };
                self.status("fmi3GetBoolean", r)?;
                Ok(out)
            }
        }
    }

    /// `fmi2GetBoolean` / `fmi3GetBoolean`.
    pub fn get_boolean(&self, vrs: &[u32]) -> Result<Vec<bool>, ImportError> {
        self.get_boolean_values(vrs, vrs.len())
    }

    fn set_boolean_values(&self, vrs: &[u32], values: &[bool]) -> Result<Fmi2Status, ImportError> {
        match &self.fmu.kind {
            Kind::Fmi2(f) => {
                assert_eq!(
                    vrs.len(),
                    values.len(),
                    "fmi2SetBoolean: one value per reference"
                );
                let v: Vec<c_int> = values.iter().map(|&b| b as c_int).collect();
                let r =
                    unsafe { (f.api.set_boolean)(self.comp, vrs.as_ptr(), vrs.len(), v.as_ptr()) };
                self.status("fmi2SetBoolean", r)
            }
            Kind::Fmi3(f) => {
                let r = unsafe {
                    (f.api.set_boolean)(
                        self.comp,
                        vrs.as_ptr(),
                        vrs.len(),
                        values.as_ptr(),
                        values.len(),
                    )
                };
                self.status("fmi3SetBoolean", r)
            }
        }
    }

    /// `fmi2SetBoolean` / `fmi3SetBoolean`.
    pub fn set_boolean(&self, vrs: &[u32], values: &[bool]) -> Result<Fmi2Status, ImportError> {
        self.set_boolean_values(vrs, values)
    }

    fn not_a_number(&self, name: &str) -> ImportError {
        ImportError::NoVariable {
            fmu: self.fmu.name().into(),
            name: name.into(),
            hint: " as a number (it is a String)".into(),
        }
    }

    /// Set a scalar variable by name from a number (Real/Float64, Integer/Int32 or Boolean ≠ 0).
    /// An array is refused (set it whole with [`Instance::set_array_by_name`]).
    pub fn set_by_name(&self, name: &str, value: f64) -> Result<Fmi2Status, ImportError> {
        let (t, vr) = self.fmu.reference(name)?;
        match t {
            VarType::Real => self.set_real(&[vr], &[value]),
            VarType::Integer => self.set_integer(&[vr], &[value as i32]),
            VarType::Boolean => self.set_boolean(&[vr], &[value != 0.0]),
            VarType::String => Err(self.not_a_number(name)),
        }
    }

    /// Set every value of a variable by name: an FMI 3.0 array whole (as many values as it
    /// holds, in its order), or a scalar (one value).
    pub fn set_array_by_name(&self, name: &str, values: &[f64]) -> Result<Fmi2Status, ImportError> {
        let v = self.fmu.variable(name)?;
        let t = self.fmu.typed(v)?;
        if values.len() != v.count {
            return Err(ImportError::NoVariable {
                fmu: self.fmu.name().into(),
                name: name.into(),
                hint: format!(
                    " of {} values (it holds {}, {} given)",
                    values.len(),
                    v.count,
                    values.len()
                ),
            });
        }
        let vr = [v.value_reference];
        match t {
            VarType::Real => self.set_float_values(&vr, values),
            VarType::Integer => {
                let x: Vec<i32> = values.iter().map(|&x| x as i32).collect();
                self.set_integer_values(&vr, &x)
            }
            VarType::Boolean => {
                let x: Vec<bool> = values.iter().map(|&x| x != 0.0).collect();
                self.set_boolean_values(&vr, &x)
            }
            VarType::String => Err(self.not_a_number(name)),
        }
    }

    /// Get every value of a variable by name (an FMI 3.0 array whole, or a scalar's one).
    pub fn get_array_by_name(&self, name: &str) -> Result<Vec<f64>, ImportError> {
        let v = self.fmu.variable(name)?;
        let t = self.fmu.typed(v)?;
        let vr = [v.value_reference];
        match t {
            VarType::Real => {
                let mut out = vec![0.0; v.count];
                self.get_float_values(&vr, &mut out)?;
                Ok(out)
            }
            VarType::Integer => {
                let mut out = vec![0; v.count];
                self.get_integer_values(&vr, &mut out)?;
                Ok(out.into_iter().map(f64::from).collect())
            }
            VarType::Boolean => Ok(self
                .get_boolean_values(&vr, v.count)?
                .into_iter()
                .map(|b| b as u8 as f64)
                .collect()),
            VarType::String => Err(self.not_a_number(name)),
        }
    }

    /// Get a scalar variable by name as a number.
    pub fn get_by_name(&self, name: &str) -> Result<f64, ImportError> {
        let (t, vr) = self.fmu.reference(name)?;
        match t {
            VarType::Real => Ok(self.get_real(&[vr])?[0]),
            VarType::Integer => Ok(self.get_integer(&[vr])?[0] as f64),
            VarType::Boolean => Ok(self.get_boolean(&[vr])?[0] as u8 as f64),
            VarType::String => Err(self.not_a_number(name)),
        }
    }

    /// Whether the FMU has ended the simulation: `fmi2GetBooleanStatus(fmi2Terminated)`; for
    /// FMI 3.0, the terminateSimulation out-argument of the last fmi3DoStep.
    pub fn terminated(&self) -> Result<bool, ImportError> {
        match &self.fmu.kind {
            Kind::Fmi2(f) => {
                let mut v: c_int = 0;
                let r = unsafe { (f.api.get_boolean_status)(self.comp, FMI2_TERMINATED, &mut v) };
                self.status("fmi2GetBooleanStatus", r)?;
                Ok(v != 0)
            }
            Kind::Fmi3(_) => Ok(self.step_requested_termination()),
        }
    }

    /// The time the last step reached: `fmi2GetRealStatus(fmi2LastSuccessfulTime)`; for FMI
    /// 3.0, the lastSuccessfulTime out-argument of the last fmi3DoStep (an error before any step).
    pub fn last_successful_time(&self) -> Result<f64, ImportError> {
        match &self.fmu.kind {
            Kind::Fmi2(f) => {
                let mut v = 0.0;
                let r = unsafe {
                    (f.api.get_real_status)(self.comp, FMI2_LAST_SUCCESSFUL_TIME, &mut v)
                };
                self.status("fmi2GetRealStatus", r)?;
                Ok(v)
            }
            Kind::Fmi3(_) => self
                .step_end
                .get()
                .map(|s| s.last_successful_time)
                .ok_or_else(|| ImportError::Call {
                    func: "fmi3DoStep",
                    instance: self.name.clone(),
                    status: "no step yet",
                    log: ": lastSuccessfulTime is an out-argument of fmi3DoStep".into(),
                }),
        }
    }

    /// Get the FMU state and serialise it; the state is freed.
    pub fn serialize_state(&self) -> Result<Vec<u8>, ImportError> {
        match &self.fmu.kind {
            Kind::Fmi2(f) => {
                let api = &f.api;
                let mut st: Fmi2FmuState = std::ptr::null_mut();
                self.status("fmi2GetFMUstate", unsafe {
                    (api.get_fmu_state)(self.comp, &mut st)
                })?;
                let mut size = 0usize;
                let r = unsafe { (api.serialized_fmu_state_size)(self.comp, st, &mut size) };
                let out = self.status("fmi2SerializedFMUstateSize", r).and_then(|_| {
                    let mut buf = vec![0u8; size];
                    let r = unsafe {
                        (api.serialize_fmu_state)(
                            self.comp,
                            st,
                            buf.as_mut_ptr() as *mut c_char,
                            size,
                        )
                    };
                    self.status("fmi2SerializeFMUstate", r).map(|_| buf)
                });
                unsafe { (api.free_fmu_state)(self.comp, &mut st) };
                out
            }
            Kind::Fmi3(f) => {
                let api = &f.api;
                let mut st: Fmi3FmuState = std::ptr::null_mut();
                self.status("fmi3GetFMUState", unsafe {
                    (api.get_fmu_state)(self.comp, &mut st)
                })?;
                let mut size = 0usize;
                let r = unsafe { (api.serialized_fmu_state_size)(self.comp, st, &mut size) };
                let out = self.status("fmi3SerializedFMUStateSize", r).and_then(|_| {
                    let mut buf = vec![0u8; size];
                    let r =
                        unsafe { (api.serialize_fmu_state)(self.comp, st, buf.as_mut_ptr(), size) };
                    self.status("fmi3SerializeFMUState", r).map(|_| buf)
                });
                unsafe { (api.free_fmu_state)(self.comp, &mut st) };
                out
            }
        }
    }

    /// Deserialise bytes into a state and set it; the state is freed.
    pub fn restore_serialized(&self, bytes: &[u8]) -> Result<(), ImportError> {
        match &self.fmu.kind {
            Kind::Fmi2(f) => {
                let api = &f.api;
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
            Kind::Fmi3(f) => {
                let api = &f.api;
                let mut st: Fmi3FmuState = std::ptr::null_mut();
                let r = unsafe {
                    (api.deserialize_fmu_state)(self.comp, bytes.as_ptr(), bytes.len(), &mut st)
                };
                self.status("fmi3DeserializeFMUState", r)?;
                let r = unsafe { (api.set_fmu_state)(self.comp, st) };
                let out = self.status("fmi3SetFMUState", r).map(|_| ());
                unsafe { (api.free_fmu_state)(self.comp, &mut st) };
                out
            }
        }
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

#[cfg(test)]
mod tests {
    use super::*;

    fn checked_in(rel: &str) -> String {
        let p = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../modelDescription")
            .join(rel);
        std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
    }

    #[test]
    fn a_description_of_either_version_is_read_with_its_variables() {
        let d2 = Description::read(&checked_in("RobustExcitation.xml")).unwrap();
        let d3 = Description::read(&checked_in("fmi3/RobustExcitation.xml")).unwrap();
        assert_eq!((d2.fmi_version(), d3.fmi_version()), ("2.0", "3.0"));
        assert_eq!(d2.model_identifier, "RobustExcitation");
        // FMI 3.0 has Ac, Bc, Cc as arrays where FMI 2.0 has their scalars, and `time`.
        let ac = d3.variables.iter().find(|v| v.name == "Ac").unwrap();
        let n = d2
            .variables
            .iter()
            .filter(|v| v.name.starts_with("Ac["))
            .count();
        assert!(
            ac.is_array() && ac.count == n && n > 1,
            "{} vs {n}",
            ac.count
        );
        assert!(d2.variables.iter().all(|v| !v.is_array()));
    }

    #[test]
    fn a_description_the_importer_cannot_take_says_why() {
        let e = Description::read(r#"<fmiModelDescription fmiVersion="1.0"/>"#)
            .err()
            .unwrap();
        assert!(e.contains("fmiVersion is `1.0`"), "{e}");
        let no_cs = checked_in("Ieee421Baseline.xml").replace("<CoSimulation", "<ModelExchange");
        let e = Description::read(&no_cs).err().unwrap();
        assert!(
            e.contains("co-simulation") || e.contains("ModelExchange"),
            "{e}"
        );
    }
}
