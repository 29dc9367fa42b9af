//! The FMI 2.0 C types, written by hand (FMI 2.0.x standard, `fmi2TypesPlatform.h` and
//! `fmi2FunctionTypes.h`). Only the few aliases and structs the exported functions and the
//! importer need.

use std::ffi::{c_char, c_int, c_uint, c_void};

/// `fmi2Component`: the opaque instance handle.
pub type Fmi2Component = *mut c_void;
/// `fmi2ComponentEnvironment`: the host's opaque pointer handed back to the logger.
pub type Fmi2ComponentEnvironment = *mut c_void;
/// `fmi2FMUstate`: an opaque saved state.
pub type Fmi2FmuState = *mut c_void;
/// `fmi2ValueReference`.
pub type Fmi2ValueReference = c_uint;
/// `fmi2Real`.
pub type Fmi2Real = f64;
/// `fmi2Integer`.
pub type Fmi2Integer = c_int;
/// `fmi2Boolean` (an `int`: 0 false, 1 true).
pub type Fmi2Boolean = c_int;
/// `fmi2Char`.
pub type Fmi2Char = c_char;
/// `fmi2String`.
pub type Fmi2String = *const c_char;
/// `fmi2Byte`.
pub type Fmi2Byte = c_char;

/// `fmi2True`.
pub const FMI2_TRUE: Fmi2Boolean = 1;
/// `fmi2False`.
pub const FMI2_FALSE: Fmi2Boolean = 0;

/// `fmi2Status`.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Fmi2Status {
    /// fmi2OK
    Ok = 0,
    /// fmi2Warning
    Warning = 1,
    /// fmi2Discard
    Discard = 2,
    /// fmi2Error
    Error = 3,
    /// fmi2Fatal
    Fatal = 4,
    /// fmi2Pending
    Pending = 5,
}

impl Fmi2Status {
    /// Interpret a raw status returned by a foreign FMU (unknown values count as fatal).
    pub fn from_raw(v: c_int) -> Self {
        match v {
            0 => Self::Ok,
            1 => Self::Warning,
            2 => Self::Discard,
            3 => Self::Error,
            5 => Self::Pending,
            _ => Self::Fatal,
        }
    }

    /// The name the standard gives the status.
    pub fn name(self) -> &'static str {
        match self {
            Self::Ok => "fmi2OK",
            Self::Warning => "fmi2Warning",
            Self::Discard => "fmi2Discard",
            Self::Error => "fmi2Error",
            Self::Fatal => "fmi2Fatal",
            Self::Pending => "fmi2Pending",
        }
    }
}

/// `fmi2Type` (the interface requested in `fmi2Instantiate`).
pub type Fmi2Type = c_int;
/// `fmi2ModelExchange`.
pub const FMI2_MODEL_EXCHANGE: Fmi2Type = 0;
/// `fmi2CoSimulation`.
pub const FMI2_CO_SIMULATION: Fmi2Type = 1;

/// `fmi2StatusKind`.
pub type Fmi2StatusKind = c_int;
/// `fmi2DoStepStatus`.
pub const FMI2_DO_STEP_STATUS: Fmi2StatusKind = 0;
/// `fmi2PendingStatus`.
pub const FMI2_PENDING_STATUS: Fmi2StatusKind = 1;
/// `fmi2LastSuccessfulTime`.
pub const FMI2_LAST_SUCCESSFUL_TIME: Fmi2StatusKind = 2;
/// `fmi2Terminated`.
pub const FMI2_TERMINATED: Fmi2StatusKind = 3;

/// `fmi2CallbackLogger`: C-variadic (`printf`-style message followed by its arguments).
pub type Fmi2CallbackLogger = Option<
    unsafe extern "C" fn(Fmi2ComponentEnvironment, Fmi2String, c_int, Fmi2String, Fmi2String, ...),
>;
/// `fmi2CallbackAllocateMemory`.
pub type Fmi2CallbackAllocateMemory = Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>;
/// `fmi2CallbackFreeMemory`.
pub type Fmi2CallbackFreeMemory = Option<unsafe extern "C" fn(*mut c_void)>;
/// `fmi2StepFinished`.
pub type Fmi2StepFinished = Option<unsafe extern "C" fn(Fmi2ComponentEnvironment, c_int)>;

/// `fmi2CallbackFunctions`.
#[repr(C)]
#[derive(Clone, Copy)]
pub struct Fmi2CallbackFunctions {
    /// Logger (required).
    pub logger: Fmi2CallbackLogger,
    /// Memory allocation (gridfmu's FMUs use Rust's allocator and do not call it).
    pub allocate_memory: Fmi2CallbackAllocateMemory,
    /// Memory release.
    pub free_memory: Fmi2CallbackFreeMemory,
    /// Asynchronous step notification (unused: steps are synchronous).
    pub step_finished: Fmi2StepFinished,
    /// The host's pointer, passed back to the logger.
    pub component_environment: Fmi2ComponentEnvironment,
}

/// The value `fmi2GetTypesPlatform` returns.
pub const TYPES_PLATFORM: &std::ffi::CStr = c"default";
/// The value `fmi2GetVersion` returns.
pub const FMI_VERSION: &std::ffi::CStr = c"2.0";

// ---- FMI 3.0 (standard 3.0, `fmi3PlatformTypes.h` and `fmi3FunctionTypes.h`) ----

/// `fmi3Instance`.
pub type Fmi3Instance = *mut c_void;
/// `fmi3InstanceEnvironment`.
pub type Fmi3InstanceEnvironment = *mut c_void;
/// `fmi3FMUState`.
pub type Fmi3FmuState = *mut c_void;
/// `fmi3ValueReference`.
pub type Fmi3ValueReference = u32;
/// `fmi3Float64`.
pub type Fmi3Float64 = f64;
/// `fmi3Int32`.
pub type Fmi3Int32 = i32;
/// `fmi3Boolean` (C `bool`).
pub type Fmi3Boolean = bool;
/// `fmi3String`.
pub type Fmi3String = *const c_char;
/// `fmi3Byte`.
pub type Fmi3Byte = u8;
/// `fmi3Status`: `fmi3OK` … `fmi3Fatal`, the codes of fmi2OK … fmi2Fatal.
pub type Fmi3Status = c_int;
/// `fmi3LogMessageCallback`.
pub type Fmi3LogMessageCallback =
    Option<unsafe extern "C" fn(Fmi3InstanceEnvironment, Fmi3Status, Fmi3String, Fmi3String)>;
/// `fmi3IntermediateUpdateCallback` (never called: providesIntermediateUpdate is false).
pub type Fmi3IntermediateUpdateCallback = *const c_void;
/// The version `fmi3GetVersion` returns.
pub const FMI3_VERSION: &std::ffi::CStr = c"3.0";

/// The C signatures of the FMI 3.0 functions a host calls (`fmi3…TYPE` of
/// `fmi3FunctionTypes.h`), for hosts that load them by name.
pub mod fmi3_fn {
    use super::*;

    /// `fmi3InstantiateCoSimulationTYPE`.
    pub type InstantiateCoSimulation = unsafe extern "C" fn(
        Fmi3String,
        Fmi3String,
        Fmi3String,
        Fmi3Boolean,
        Fmi3Boolean,
        Fmi3Boolean,
        Fmi3Boolean,
        *const Fmi3ValueReference,
        usize,
        Fmi3InstanceEnvironment,
        Fmi3LogMessageCallback,
        Fmi3IntermediateUpdateCallback,
    ) -> Fmi3Instance;
    /// `fmi3EnterInitializationModeTYPE`.
    pub type EnterInitializationMode =
        unsafe extern "C" fn(Fmi3Instance, Fmi3Boolean, f64, f64, Fmi3Boolean, f64) -> Fmi3Status;
    /// Functions of the instance alone: ExitInitializationMode, Terminate, Reset, EnterEventMode.
    pub type Unary = unsafe extern "C" fn(Fmi3Instance) -> Fmi3Status;
    /// `fmi3FreeInstanceTYPE`.
    pub type FreeInstance = unsafe extern "C" fn(Fmi3Instance);
    /// `fmi3GetFloat64TYPE`.
    pub type GetFloat64 =
        unsafe extern "C" fn(Fmi3Instance, *const u32, usize, *mut f64, usize) -> Fmi3Status;
    /// `fmi3SetFloat64TYPE`.
    pub type SetFloat64 =
        unsafe extern "C" fn(Fmi3Instance, *const u32, usize, *const f64, usize) -> Fmi3Status;
    /// `fmi3SetInt32TYPE`.
    pub type SetInt32 =
        unsafe extern "C" fn(Fmi3Instance, *const u32, usize, *const i32, usize) -> Fmi3Status;
    /// `fmi3GetInt32TYPE`.
    pub type GetInt32 =
        unsafe extern "C" fn(Fmi3Instance, *const u32, usize, *mut i32, usize) -> Fmi3Status;
    /// `fmi3GetBooleanTYPE`.
    pub type GetBoolean = unsafe extern "C" fn(
        Fmi3Instance,
        *const u32,
        usize,
        *mut Fmi3Boolean,
        usize,
    ) -> Fmi3Status;
    /// `fmi3SetBooleanTYPE`.
    pub type SetBoolean = unsafe extern "C" fn(
        Fmi3Instance,
        *const u32,
        usize,
        *const Fmi3Boolean,
        usize,
    ) -> Fmi3Status;
    /// `fmi3GetStringTYPE`.
    pub type GetString =
        unsafe extern "C" fn(Fmi3Instance, *const u32, usize, *mut Fmi3String, usize) -> Fmi3Status;
    /// `fmi3SetStringTYPE`.
    pub type SetString = unsafe extern "C" fn(
        Fmi3Instance,
        *const u32,
        usize,
        *const Fmi3String,
        usize,
    ) -> Fmi3Status;
    /// `fmi3SetDebugLoggingTYPE`.
    pub type SetDebugLogging =
        unsafe extern "C" fn(Fmi3Instance, Fmi3Boolean, usize, *const Fmi3String) -> Fmi3Status;
    /// `fmi3GetVersionTYPE`.
    pub type GetVersion = unsafe extern "C" fn() -> Fmi3String;
    /// `fmi3DoStepTYPE`.
    pub type DoStep = unsafe extern "C" fn(
        Fmi3Instance,
        f64,
        f64,
        Fmi3Boolean,
        *mut Fmi3Boolean,
        *mut Fmi3Boolean,
        *mut Fmi3Boolean,
        *mut f64,
    ) -> Fmi3Status;
    /// `fmi3GetFMUStateTYPE` and `fmi3FreeFMUStateTYPE`.
    pub type GetFmuState = unsafe extern "C" fn(Fmi3Instance, *mut Fmi3FmuState) -> Fmi3Status;
    /// `fmi3SetFMUStateTYPE`.
    pub type SetFmuState = unsafe extern "C" fn(Fmi3Instance, Fmi3FmuState) -> Fmi3Status;
    /// `fmi3SerializedFMUStateSizeTYPE`.
    pub type SerializedFmuStateSize =
        unsafe extern "C" fn(Fmi3Instance, Fmi3FmuState, *mut usize) -> Fmi3Status;
    /// `fmi3SerializeFMUStateTYPE`.
    pub type SerializeFmuState =
        unsafe extern "C" fn(Fmi3Instance, Fmi3FmuState, *mut Fmi3Byte, usize) -> Fmi3Status;
    /// `fmi3DeserializeFMUStateTYPE`.
    pub type DeserializeFmuState =
        unsafe extern "C" fn(Fmi3Instance, *const Fmi3Byte, usize, *mut Fmi3FmuState) -> Fmi3Status;
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn raw_statuses_are_the_standard_codes() {
        // fmi2FunctionTypes.h (FMI 2.0.4): fmi2OK 0, fmi2Warning 1, fmi2Discard 2, fmi2Error 3,
        // fmi2Fatal 4, fmi2Pending 5.
        let codes = [
            (0, Fmi2Status::Ok, "fmi2OK"),
            (1, Fmi2Status::Warning, "fmi2Warning"),
            (2, Fmi2Status::Discard, "fmi2Discard"),
            (3, Fmi2Status::Error, "fmi2Error"),
            (4, Fmi2Status::Fatal, "fmi2Fatal"),
            (5, Fmi2Status::Pending, "fmi2Pending"),
        ];
        for (raw, status, name) in codes {
            assert_eq!(Fmi2Status::from_raw(raw), status, "{raw}");
            assert_eq!(status as c_int, raw);
            assert_eq!(status.name(), name);
        }
        // A value outside the enumeration is treated as the worst.
        for raw in [-1, 6, c_int::MAX] {
            assert_eq!(Fmi2Status::from_raw(raw), Fmi2Status::Fatal, "{raw}");
        }
    }
}
