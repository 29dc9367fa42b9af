//! The FMI 3.0 C boundary (standard 3.0, `fmi3FunctionTypes.h`) over the same generic
//! [`Instance`] as FMI 2.0: the co-simulation functions gridfmu's FMUs serve, and every other
//! function of the API returning fmi3Error with a log message that says why. The
//! [`export_fmi3!`](crate::export_fmi3) macro defines the unprefixed symbols.
//!
//! What maps onto FMI 2.0's machinery: fmi3EnterInitializationMode is fmi2SetupExperiment then
//! fmi2EnterInitializationMode; Float64, Int32, Boolean and String values are FMI 2.0's Real,
//! Integer, Boolean and String (value references translated, [`super::description`]); the FMU
//! state functions are FMI 2.0's with FMI 3.0 names. An array variable's value reference
//! stands for its elements, row-major, so nValues counts elements (§2.2.6.1). Event mode,
//! clocks, configuration mode and model exchange are not offered, as modelDescription.xml
//! declares.

use std::path::PathBuf;

use crate::export::{
    self as fmi2, BooleanValue, Factory, RealValue, ValueType, cstr, guard, register, slice,
    slice_mut, with_instance,
};
use crate::instance::{Instance, Op};
use crate::logging::Logger;
use crate::types::*;
use crate::variables::VarType;

use super::description::{Fmi3Ref, resolve, type_name};

/// `fmi3InstantiateCoSimulation`. `resourcePath` is a native absolute path (FMI 3.0 §2.3.1),
/// not a URI.
///
/// # Safety
/// Arguments as the FMI 3.0 standard defines them.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate_co_simulation(
    factory: Factory,
    instance_name: Fmi3String,
    token: Fmi3String,
    resource_path: Fmi3String,
    logging_on: Fmi3Boolean,
    event_mode_used: Fmi3Boolean,
    early_return_allowed: Fmi3Boolean,
    environment: Fmi3InstanceEnvironment,
    log_message: Fmi3LogMessageCallback,
) -> Fmi3Instance {
    guard(std::ptr::null_mut(), || {
        const F: &str = "fmi3InstantiateCoSimulation";
        let name = unsafe { cstr(instance_name) }.unwrap_or("");
        let logger = Logger::new_fmi3(environment, log_message, name, logging_on);
        // §2.3.1: "must have at least one character that is not a white space".
        if name.trim().is_empty() {
            logger.error(&format!(
                "{F}: instanceName must have a character that is not white space, got {name:?}"
            ));
            return std::ptr::null_mut();
        }
        if event_mode_used {
            logger.error(&format!(
                "{F}: eventModeUsed is true, but this FMU has no event mode (hasEventMode = false)"
            ));
            return std::ptr::null_mut();
        }
        let Some(token) = (unsafe { cstr(token) }) else {
            logger.error(&format!("{F}: instantiationToken is NULL or not UTF-8"));
            return std::ptr::null_mut();
        };
        let Some(res) = (unsafe { cstr(resource_path) }) else {
            logger.error(&format!(
                "{F}: resourcePath is NULL; this FMU reads its interface from resources/"
            ));
            return std::ptr::null_mut();
        };
        let dir = PathBuf::from(res);
        let bundle = match factory(&dir) {
            Ok(b) => b,
            Err(e) => {
                logger.error(&format!("{F}: {e}"));
                return std::ptr::null_mut();
            }
        };
        let expected = bundle.guid();
        if token != expected {
            logger.error(&format!(
                "{F}: instantiationToken mismatch: the host passed {token}, the FMU in {} is \
                 {expected}",
                dir.display()
            ));
            return std::ptr::null_mut();
        }
        register(Instance::new_fmi3(bundle, logger, early_return_allowed))
    })
}

/// `fmi3InstantiateModelExchange` and `fmi3InstantiateScheduledExecution`: NULL, with a message.
///
/// # Safety
/// FMI 3.0 arguments.
pub unsafe fn instantiate_other(
    func: &str,
    instance_name: Fmi3String,
    environment: Fmi3InstanceEnvironment,
    log_message: Fmi3LogMessageCallback,
) -> Fmi3Instance {
    guard(std::ptr::null_mut(), || {
        let name = unsafe { cstr(instance_name) }.unwrap_or("");
        Logger::new_fmi3(environment, log_message, name, true)
            .error(&format!("{func}: this FMU supports co-simulation only"));
        std::ptr::null_mut()
    })
}

/// `fmi3SetDebugLogging`.
///
/// # Safety
/// FMI 3.0 arguments.
pub unsafe fn set_debug_logging(
    c: Fmi3Instance,
    on: Fmi3Boolean,
    n: usize,
    categories: *const Fmi3String,
) -> Fmi3Status {
    unsafe { fmi2::set_debug_logging(c, on as Fmi2Boolean, n, categories) as Fmi3Status }
}

/// `fmi3EnterInitializationMode`: the experiment's start and stop, then initialisation mode.
///
/// # Safety
/// FMI 3.0 arguments.
pub unsafe fn enter_initialization_mode(
    c: Fmi3Instance,
    _tolerance_defined: Fmi3Boolean,
    _tolerance: Fmi3Float64,
    start: Fmi3Float64,
    stop_defined: Fmi3Boolean,
    stop: Fmi3Float64,
) -> Fmi3Status {
    with_instance(c, "fmi3EnterInitializationMode", |i| {
        i.setup_experiment(start, stop_defined.then_some(stop))?;
        i.enter_initialization_mode().map(|_| Fmi2Status::Ok)
    }) as Fmi3Status
}

/// A function this FMU does not offer: fmi3Error and a message (or the state table's answer
/// in the fatal state).
///
/// # Safety
/// `c` as the host passed it.
pub unsafe fn unsupported(c: Fmi3Instance, func: &str, what: &str) -> Fmi3Status {
    unsafe { fmi2::unsupported(c, func, Op::SetDebugLogging, what) as Fmi3Status }
}

/// Translate FMI 3.0 value references of one type to the FMI 2.0 ones of the table, one per
/// value (an array gives its elements); `time` (value reference 0) is allowed where `time_ok`,
/// and comes back as `None`.
fn translate(
    i: &Instance,
    func: &str,
    ty: VarType,
    vrs: &[u32],
    time_ok: bool,
) -> Result<Vec<Option<u32>>, Fmi2Status> {
    let mut out = Vec::with_capacity(vrs.len());
    for &vr in vrs {
        let (t, first, len) = match resolve(&i.table, vr) {
            Some(Fmi3Ref::Time) if time_ok => {
                out.push(None);
                continue;
            }
            Some(Fmi3Ref::Time) => {
                return i.fail(
                    func,
                    "value reference 0 is `time`, the independent variable: it cannot be set",
                );
            }
            Some(Fmi3Ref::Table(t, vr2)) => (t, vr2, 1),
            Some(Fmi3Ref::Array(t, first, len)) => (t, first, len),
            None => {
                return i.fail(
                    func,
                    &format!(
                        "unknown value reference {vr} (value references of this FMU: its \
                         modelDescription.xml; an array's elements have none of their own)"
                    ),
                );
            }
        };
        if t != ty {
            return i.fail(
                func,
                &format!(
                    "value reference {vr} is a {} variable, not {}",
                    type_name(t),
                    type_name(ty)
                ),
            );
        }
        out.extend((first..first + len as u32).map(Some));
    }
    Ok(out)
}

/// What every FMI 3.0 getter and setter checks first: non-NULL arrays, value references of
/// type `ty` (`time` where `time_ok`), and nValues equal to the number of values they stand
/// for (one per scalar, an array's elements). Returns, per value, the table's (FMI 2.0) value
/// reference or `None` for `time`, and the table's ones alone.
///
/// # Safety
/// `vr` holds `nvr` value references (or is NULL); `values_null` says whether the values are.
#[allow(clippy::too_many_arguments)]
unsafe fn prologue(
    i: &Instance,
    func: &str,
    ty: VarType,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    nvalues: usize,
    values_null: bool,
    time_ok: bool,
) -> Result<(Vec<Option<u32>>, Vec<u32>), Fmi2Status> {
    let vrs = match unsafe { slice(vr, nvr) } {
        Some(v) if !(values_null && nvalues > 0) => v,
        _ => {
            return i.fail(
                func,
                "valueReferences or values is NULL while nValueReferences or nValues > 0",
            );
        }
    };
    let refs = translate(i, func, ty, vrs, time_ok)?;
    if refs.len() != nvalues {
        let arrays = if refs.len() == nvr {
            "each of them a scalar".to_string()
        } else {
            "arrays count their elements".to_string()
        };
        return i.fail(
            func,
            &format!(
                "nValues ({nvalues}) must be {}, the number of values of the {nvr} value \
                 references ({arrays})",
                refs.len()
            ),
        );
    }
    let table_vrs = refs.iter().flatten().copied().collect();
    Ok((refs, table_vrs))
}

/// `fmi3GetFloat64`: FMI 2.0's Real values, and the current time for `time`.
///
/// # Safety
/// FMI 3.0 arguments.
pub unsafe fn get_float64(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    value: *mut Fmi3Float64,
    nvalues: usize,
) -> Fmi3Status {
    const F: &str = "fmi3GetFloat64";
    with_instance(c, F, |i| {
        let (refs, table_vrs) =
            unsafe { prologue(i, F, VarType::Real, vr, nvr, nvalues, value.is_null(), true)? };
        i.prepare_get(F, VarType::Real, &table_vrs)?;
        let mut vals = vec![0.0; table_vrs.len()];
        RealValue::write_out(i, &table_vrs, &mut vals);
        let out = unsafe { slice_mut(value, nvalues) }.expect("checked non-NULL");
        let mut it = vals.into_iter();
        for (o, r) in out.iter_mut().zip(&refs) {
            *o = match r {
                Some(_) => it.next().expect("one value per table reference"),
                None => i.time(),
            };
        }
        Ok(Fmi2Status::Ok)
    }) as Fmi3Status
}

/// `fmi3GetInt32`, `fmi3GetString` over FMI 2.0's getter of the same C type (strings stay
/// valid until the next call on the instance).
///
/// # Safety
/// FMI 3.0 arguments.
pub unsafe fn get<T: ValueType>(
    func: &'static str,
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    value: *mut T::C,
    nvalues: usize,
) -> Fmi3Status {
    with_instance(c, func, |i| {
        let (_, table_vrs) =
            unsafe { prologue(i, func, T::TYPE, vr, nvr, nvalues, value.is_null(), false)? };
        i.prepare_get(func, T::TYPE, &table_vrs)?;
        let out = unsafe { slice_mut(value, nvalues) }.expect("checked non-NULL");
        T::write_out(i, &table_vrs, out);
        Ok(Fmi2Status::Ok)
    }) as Fmi3Status
}

/// `fmi3Set{Float64,Int32,String}`: the whole call is validated before any value is stored.
///
/// # Safety
/// FMI 3.0 arguments.
pub unsafe fn set<T: ValueType>(
    func: &'static str,
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    value: *const T::C,
    nvalues: usize,
) -> Fmi3Status {
    with_instance(c, func, |i| {
        let (_, table_vrs) =
            unsafe { prologue(i, func, T::TYPE, vr, nvr, nvalues, value.is_null(), false)? };
        let vals = unsafe { slice(value, nvalues) }.expect("checked non-NULL");
        i.prepare_set(func, T::TYPE, &table_vrs, T::as_reals(vals).as_deref())?;
        let stored = match unsafe { T::stored(vals) } {
            Ok(s) => s,
            Err(m) => return i.fail(func, m),
        };
        i.apply_set(func, T::TYPE, &table_vrs, stored, T::column)
            .map(|_| Fmi2Status::Ok)
    }) as Fmi3Status
}

/// `fmi3GetBoolean` (C `bool`, where FMI 2.0's is an `int`).
///
/// # Safety
/// FMI 3.0 arguments.
pub unsafe fn get_boolean(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    value: *mut Fmi3Boolean,
    nvalues: usize,
) -> Fmi3Status {
    const F: &str = "fmi3GetBoolean";
    with_instance(c, F, |i| {
        let (_, table_vrs) = unsafe {
            prologue(
                i,
                F,
                VarType::Boolean,
                vr,
                nvr,
                nvalues,
                value.is_null(),
                false,
            )?
        };
        i.prepare_get(F, VarType::Boolean, &table_vrs)?;
        let mut ints = vec![0; table_vrs.len()];
        BooleanValue::write_out(i, &table_vrs, &mut ints);
        let out = unsafe { slice_mut(value, nvalues) }.expect("checked non-NULL");
        for (o, x) in out.iter_mut().zip(ints) {
            *o = x != 0;
        }
        Ok(Fmi2Status::Ok)
    }) as Fmi3Status
}

/// `fmi3SetBoolean`.
///
/// # Safety
/// FMI 3.0 arguments.
pub unsafe fn set_boolean(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    value: *const Fmi3Boolean,
    nvalues: usize,
) -> Fmi3Status {
    const F: &str = "fmi3SetBoolean";
    with_instance(c, F, |i| {
        let (_, table_vrs) = unsafe {
            prologue(
                i,
                F,
                VarType::Boolean,
                vr,
                nvr,
                nvalues,
                value.is_null(),
                false,
            )?
        };
        let vals = unsafe { slice(value, nvalues) }.expect("checked non-NULL");
        i.prepare_set(F, VarType::Boolean, &table_vrs, None)?;
        i.apply_set(
            F,
            VarType::Boolean,
            &table_vrs,
            vals.iter().copied(),
            BooleanValue::column,
        )
        .map(|_| Fmi2Status::Ok)
    }) as Fmi3Status
}

/// A getter or setter of a type this FMU has no variable of (Float32, Int8 … UInt64, Binary,
/// Clock): zero value references are fine, any other is unknown.
///
/// # Safety
/// FMI 3.0 arguments.
pub unsafe fn no_variables_of(
    func: &'static str,
    type_name: &str,
    get: bool,
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    nvr: usize,
) -> Fmi3Status {
    with_instance(c, func, |i| {
        i.check(func, if get { Op::Get } else { Op::Set })?;
        if nvr == 0 {
            return Ok(Fmi2Status::Ok);
        }
        let Some(vrs) = (unsafe { slice(vr, nvr) }) else {
            return i.fail(func, "valueReferences is NULL while nValueReferences > 0");
        };
        let first = vrs[0];
        let what = match resolve(&i.table, first) {
            Some(Fmi3Ref::Time) => "`time`, a Float64 variable".to_string(),
            Some(Fmi3Ref::Table(t, _) | Fmi3Ref::Array(t, _, _)) => {
                format!("a {} variable", super::description::type_name(t))
            }
            None => "unknown".to_string(),
        };
        i.fail(
            func,
            &format!("value reference {first} is {what}: this FMU has no {type_name} variables"),
        )
    }) as Fmi3Status
}

/// `fmi3DoStep` (§4.2.1). Never asks for event handling. When the model stops inside the step
/// (the plant's loss of synchronism at t* ≤ t + h) the step returns fmi3OK with
/// `terminateSimulation` true ("the FMU requests to stop the simulation") and
/// `lastSuccessfulTime` t*, an early return (`earlyReturn` true when t* < t + h, the standard
/// naming terminateSimulation as a reason) if the host allowed one. Not fmi3Discard: that says
/// the FMU is in the same state as before the call, and the plant has moved on to t*. A step
/// after that is discarded (fmi3Discard, `terminateSimulation` again): nothing can change.
///
/// # Safety
/// FMI 3.0 arguments.
#[allow(clippy::too_many_arguments)]
pub unsafe fn do_step(
    c: Fmi3Instance,
    t: Fmi3Float64,
    h: Fmi3Float64,
    _no_set_fmu_state_prior: Fmi3Boolean,
    event_handling_needed: *mut Fmi3Boolean,
    terminate_simulation: *mut Fmi3Boolean,
    early_return: *mut Fmi3Boolean,
    last_successful_time: *mut Fmi3Float64,
) -> Fmi3Status {
    const F: &str = "fmi3DoStep";
    with_instance(c, F, |i| {
        if event_handling_needed.is_null()
            || terminate_simulation.is_null()
            || early_return.is_null()
            || last_successful_time.is_null()
        {
            i.check(F, Op::DoStep)?;
            return i.fail(
                F,
                "eventHandlingNeeded, terminateSimulation, earlyReturn or lastSuccessfulTime is NULL",
            );
        }
        let was_terminated = i.terminated();
        let r = i.do_step(t, h);
        let stopped = i.terminated() && !was_terminated;
        let last = i.last_successful_time();
        let early = stopped && i.early_return_allowed() && last < t + h;
        // SAFETY: all four checked non-NULL above.
        unsafe {
            *event_handling_needed = false;
            *early_return = early;
            *terminate_simulation = i.terminated();
            *last_successful_time = last;
        }
        match r {
            Ok(Fmi2Status::Discard) if stopped => Ok(Fmi2Status::Ok),
            r => r,
        }
    }) as Fmi3Status
}

/// FMI 2.0's FMU-state functions serve FMI 3.0's (same arguments, names by the instance).
pub use crate::export::{
    deserialize_fmu_state, free_fmu_state, get_fmu_state, serialize_fmu_state,
    serialized_fmu_state_size, set_fmu_state,
};

/// FMI 2.0's functions of the same arguments.
pub use crate::export::{exit_initialization_mode, free_instance, reset, terminate};

/// Defines the FMI 3.0 functions of the library, with `$factory` (a [`Factory`]) building
/// models in `fmi3InstantiateCoSimulation`. Invoke once per cdylib, beside `export_fmi2!`.
#[macro_export]
macro_rules! export_fmi3 {
    ($factory:path) => {
        mod fmi3_exports {
            #![allow(non_snake_case, unused_unsafe, clippy::missing_safety_doc)]
            use std::ffi::c_void;
            use $crate::fmi3::export::*;
            use $crate::types::*;

            const FACTORY: $crate::export::Factory = $factory;
            type Vr = *const Fmi3ValueReference;
            const NO_EVENTS: &str = "this FMU has no event mode (hasEventMode = false)";
            const NO_CLOCKS: &str = "this FMU has no clocks";
            const CS_ONLY: &str = "this FMU supports co-simulation only";

            $crate::export_fmi3! { @symbols
                fmi3GetVersion() -> Fmi3String => FMI3_VERSION.as_ptr();
                fmi3SetDebugLogging(c: Fmi3Instance, on: Fmi3Boolean, n: usize,
                    cats: *const Fmi3String) -> Fmi3Status => set_debug_logging(c, on, n, cats);
                fmi3InstantiateModelExchange(name: Fmi3String, _token: Fmi3String,
                    _res: Fmi3String, _visible: Fmi3Boolean, _logging: Fmi3Boolean,
                    env: Fmi3InstanceEnvironment, log: Fmi3LogMessageCallback) -> Fmi3Instance
                    => instantiate_other("fmi3InstantiateModelExchange", name, env, log);
                fmi3InstantiateCoSimulation(name: Fmi3String, token: Fmi3String, res: Fmi3String,
                    _visible: Fmi3Boolean, logging: Fmi3Boolean, event_mode: Fmi3Boolean,
                    early_return: Fmi3Boolean, _required: Vr, _n_required: usize,
                    env: Fmi3InstanceEnvironment, log: Fmi3LogMessageCallback,
                    _update: Fmi3IntermediateUpdateCallback) -> Fmi3Instance
                    => instantiate_co_simulation(FACTORY, name, token, res, logging, event_mode,
                        early_return, env, log);
                fmi3InstantiateScheduledExecution(name: Fmi3String, _token: Fmi3String,
                    _res: Fmi3String, _visible: Fmi3Boolean, _logging: Fmi3Boolean,
                    env: Fmi3InstanceEnvironment, log: Fmi3LogMessageCallback,
                    _clock: *const c_void, _lock: *const c_void, _unlock: *const c_void)
                    -> Fmi3Instance
                    => instantiate_other("fmi3InstantiateScheduledExecution", name, env, log);
                fmi3FreeInstance(c: Fmi3Instance) => free_instance(c);
                fmi3EnterInitializationMode(c: Fmi3Instance, td: Fmi3Boolean, tol: Fmi3Float64,
                    start: Fmi3Float64, sd: Fmi3Boolean, stop: Fmi3Float64) -> Fmi3Status
                    => enter_initialization_mode(c, td, tol, start, sd, stop);
                fmi3ExitInitializationMode(c: Fmi3Instance) -> Fmi3Status
                    => exit_initialization_mode(c) as Fmi3Status;
                fmi3EnterEventMode(c: Fmi3Instance) -> Fmi3Status
                    => unsupported(c, "fmi3EnterEventMode", NO_EVENTS);
                fmi3Terminate(c: Fmi3Instance) -> Fmi3Status => terminate(c) as Fmi3Status;
                fmi3Reset(c: Fmi3Instance) -> Fmi3Status => reset(c) as Fmi3Status;
                fmi3GetFloat32(c: Fmi3Instance, vr: Vr, n: usize, _v: *mut f32, _nv: usize)
                    -> Fmi3Status => no_variables_of("fmi3GetFloat32", "Float32", true, c, vr, n);
                fmi3GetFloat64(c: Fmi3Instance, vr: Vr, n: usize, v: *mut f64, nv: usize)
                    -> Fmi3Status => get_float64(c, vr, n, v, nv);
                fmi3GetInt8(c: Fmi3Instance, vr: Vr, n: usize, _v: *mut i8, _nv: usize)
                    -> Fmi3Status => no_variables_of("fmi3GetInt8", "Int8", true, c, vr, n);
                fmi3GetUInt8(c: Fmi3Instance, vr: Vr, n: usize, _v: *mut u8, _nv: usize)
                    -> Fmi3Status => no_variables_of("fmi3GetUInt8", "UInt8", true, c, vr, n);
                fmi3GetInt16(c: Fmi3Instance, vr: Vr, n: usize, _v: *mut i16, _nv: usize)
                    -> Fmi3Status => no_variables_of("fmi3GetInt16", "Int16", true, c, vr, n);
                fmi3GetUInt16(c: Fmi3Instance, vr: Vr, n: usize, _v: *mut u16, _nv: usize)
                    -> Fmi3Status => no_variables_of("fmi3GetUInt16", "UInt16", true, c, vr, n);
                fmi3GetInt32(c: Fmi3Instance, vr: Vr, n: usize, v: *mut i32, nv: usize)
                    -> Fmi3Status
                    => get::<$crate::export::IntegerValue>("fmi3GetInt32", c, vr, n, v, nv);
                fmi3GetUInt32(c: Fmi3Instance, vr: Vr, n: usize, _v: *mut u32, _nv: usize)
                    -> Fmi3Status => no_variables_of("fmi3GetUInt32", "UInt32", true, c, vr, n);
                fmi3GetInt64(c: Fmi3Instance, vr: Vr, n: usize, _v: *mut i64, _nv: usize)
                    -> Fmi3Status => no_variables_of("fmi3GetInt64", "Int64", true, c, vr, n);
                fmi3GetUInt64(c: Fmi3Instance, vr: Vr, n: usize, _v: *mut u64, _nv: usize)
                    -> Fmi3Status => no_variables_of("fmi3GetUInt64", "UInt64", true, c, vr, n);
                fmi3GetBoolean(c: Fmi3Instance, vr: Vr, n: usize, v: *mut bool, nv: usize)
                    -> Fmi3Status => get_boolean(c, vr, n, v, nv);
                fmi3GetString(c: Fmi3Instance, vr: Vr, n: usize, v: *mut Fmi3String, nv: usize)
                    -> Fmi3Status
                    => get::<$crate::export::StringValue>("fmi3GetString", c, vr, n, v, nv);
                fmi3GetBinary(c: Fmi3Instance, vr: Vr, n: usize, _sizes: *mut usize,
                    _v: *mut *const u8, _nv: usize) -> Fmi3Status
                    => no_variables_of("fmi3GetBinary", "Binary", true, c, vr, n);
                fmi3GetClock(c: Fmi3Instance, vr: Vr, n: usize, _v: *mut bool) -> Fmi3Status
                    => no_variables_of("fmi3GetClock", "Clock", true, c, vr, n);
                fmi3SetFloat32(c: Fmi3Instance, vr: Vr, n: usize, _v: *const f32, _nv: usize)
                    -> Fmi3Status => no_variables_of("fmi3SetFloat32", "Float32", false, c, vr, n);
                fmi3SetFloat64(c: Fmi3Instance, vr: Vr, n: usize, v: *const f64, nv: usize)
                    -> Fmi3Status
                    => set::<$crate::export::RealValue>("fmi3SetFloat64", c, vr, n, v, nv);
                fmi3SetInt8(c: Fmi3Instance, vr: Vr, n: usize, _v: *const i8, _nv: usize)
                    -> Fmi3Status => no_variables_of("fmi3SetInt8", "Int8", false, c, vr, n);
                fmi3SetUInt8(c: Fmi3Instance, vr: Vr, n: usize, _v: *const u8, _nv: usize)
                    -> Fmi3Status => no_variables_of("fmi3SetUInt8", "UInt8", false, c, vr, n);
                fmi3SetInt16(c: Fmi3Instance, vr: Vr, n: usize, _v: *const i16, _nv: usize)
                    -> Fmi3Status => no_variables_of("fmi3SetInt16", "Int16", false, c, vr, n);
                fmi3SetUInt16(c: Fmi3Instance, vr: Vr, n: usize, _v: *const u16, _nv: usize)
                    -> Fmi3Status => no_variables_of("fmi3SetUInt16", "UInt16", false, c, vr, n);
                fmi3SetInt32(c: Fmi3Instance, vr: Vr, n: usize, v: *const i32, nv: usize)
                    -> Fmi3Status
                    => set::<$crate::export::IntegerValue>("fmi3SetInt32", c, vr, n, v, nv);
                fmi3SetUInt32(c: Fmi3Instance, vr: Vr, n: usize, _v: *const u32, _nv: usize)
                    -> Fmi3Status => no_variables_of("fmi3SetUInt32", "UInt32", false, c, vr, n);
                fmi3SetInt64(c: Fmi3Instance, vr: Vr, n: usize, _v: *const i64, _nv: usize)
                    -> Fmi3Status => no_variables_of("fmi3SetInt64", "Int64", false, c, vr, n);
                fmi3SetUInt64(c: Fmi3Instance, vr: Vr, n: usize, _v: *const u64, _nv: usize)
                    -> Fmi3Status => no_variables_of("fmi3SetUInt64", "UInt64", false, c, vr, n);
                fmi3SetBoolean(c: Fmi3Instance, vr: Vr, n: usize, v: *const bool, nv: usize)
                    -> Fmi3Status => set_boolean(c, vr, n, v, nv);
                fmi3SetString(c: Fmi3Instance, vr: Vr, n: usize, v: *const Fmi3String, nv: usize)
                    -> Fmi3Status
                    => set::<$crate::export::StringValue>("fmi3SetString", c, vr, n, v, nv);
                fmi3SetBinary(c: Fmi3Instance, vr: Vr, n: usize, _sizes: *const usize,
                    _v: *const *const u8, _nv: usize) -> Fmi3Status
                    => no_variables_of("fmi3SetBinary", "Binary", false, c, vr, n);
                fmi3SetClock(c: Fmi3Instance, vr: Vr, n: usize, _v: *const bool) -> Fmi3Status
                    => no_variables_of("fmi3SetClock", "Clock", false, c, vr, n);
                fmi3GetNumberOfVariableDependencies(c: Fmi3Instance, _vr: Fmi3ValueReference,
                    _n: *mut usize) -> Fmi3Status
                    => unsupported(c, "fmi3GetNumberOfVariableDependencies",
                        "the dependencies are stated in modelDescription.xml");
                fmi3GetVariableDependencies(c: Fmi3Instance, _dependent: Fmi3ValueReference,
                    _element: *mut usize, _independents: *mut Fmi3ValueReference,
                    _elements: *mut usize, _kinds: *mut i32, _n: usize) -> Fmi3Status
                    => unsupported(c, "fmi3GetVariableDependencies",
                        "the dependencies are stated in modelDescription.xml");
                fmi3GetFMUState(c: Fmi3Instance, s: *mut Fmi3FmuState) -> Fmi3Status
                    => get_fmu_state(c, s) as Fmi3Status;
                fmi3SetFMUState(c: Fmi3Instance, s: Fmi3FmuState) -> Fmi3Status
                    => set_fmu_state(c, s) as Fmi3Status;
                fmi3FreeFMUState(c: Fmi3Instance, s: *mut Fmi3FmuState) -> Fmi3Status
                    => free_fmu_state(c, s) as Fmi3Status;
                fmi3SerializedFMUStateSize(c: Fmi3Instance, s: Fmi3FmuState, size: *mut usize)
                    -> Fmi3Status => serialized_fmu_state_size(c, s, size) as Fmi3Status;
                fmi3SerializeFMUState(c: Fmi3Instance, s: Fmi3FmuState, b: *mut Fmi3Byte,
                    size: usize) -> Fmi3Status
                    => serialize_fmu_state(c, s, b as *mut Fmi2Byte, size) as Fmi3Status;
                fmi3DeserializeFMUState(c: Fmi3Instance, b: *const Fmi3Byte, size: usize,
                    s: *mut Fmi3FmuState) -> Fmi3Status
                    => deserialize_fmu_state(c, b as *const Fmi2Byte, size, s) as Fmi3Status;
                fmi3GetDirectionalDerivative(c: Fmi3Instance, _u: Vr, _nu: usize, _k: Vr,
                    _nk: usize, _seed: *const f64, _ns: usize, _sens: *mut f64, _nsens: usize)
                    -> Fmi3Status => unsupported(c, "fmi3GetDirectionalDerivative",
                        "providesDirectionalDerivatives is false");
                fmi3GetAdjointDerivative(c: Fmi3Instance, _u: Vr, _nu: usize, _k: Vr,
                    _nk: usize, _seed: *const f64, _ns: usize, _sens: *mut f64, _nsens: usize)
                    -> Fmi3Status => unsupported(c, "fmi3GetAdjointDerivative",
                        "providesAdjointDerivatives is false");
                fmi3EnterConfigurationMode(c: Fmi3Instance) -> Fmi3Status
                    => unsupported(c, "fmi3EnterConfigurationMode",
                        "this FMU has no structural parameters");
                fmi3ExitConfigurationMode(c: Fmi3Instance) -> Fmi3Status
                    => unsupported(c, "fmi3ExitConfigurationMode",
                        "this FMU has no structural parameters");
                fmi3GetIntervalDecimal(c: Fmi3Instance, _vr: Vr, _n: usize, _i: *mut f64,
                    _q: *mut i32) -> Fmi3Status
                    => unsupported(c, "fmi3GetIntervalDecimal", NO_CLOCKS);
                fmi3GetIntervalFraction(c: Fmi3Instance, _vr: Vr, _n: usize, _k: *mut u64,
                    _r: *mut u64, _q: *mut i32) -> Fmi3Status
                    => unsupported(c, "fmi3GetIntervalFraction", NO_CLOCKS);
                fmi3GetShiftDecimal(c: Fmi3Instance, _vr: Vr, _n: usize, _s: *mut f64)
                    -> Fmi3Status => unsupported(c, "fmi3GetShiftDecimal", NO_CLOCKS);
                fmi3GetShiftFraction(c: Fmi3Instance, _vr: Vr, _n: usize, _k: *mut u64,
                    _r: *mut u64) -> Fmi3Status
                    => unsupported(c, "fmi3GetShiftFraction", NO_CLOCKS);
                fmi3SetIntervalDecimal(c: Fmi3Instance, _vr: Vr, _n: usize, _i: *const f64)
                    -> Fmi3Status => unsupported(c, "fmi3SetIntervalDecimal", NO_CLOCKS);
                fmi3SetIntervalFraction(c: Fmi3Instance, _vr: Vr, _n: usize, _k: *const u64,
                    _r: *const u64) -> Fmi3Status
                    => unsupported(c, "fmi3SetIntervalFraction", NO_CLOCKS);
                fmi3SetShiftDecimal(c: Fmi3Instance, _vr: Vr, _n: usize, _s: *const f64)
                    -> Fmi3Status => unsupported(c, "fmi3SetShiftDecimal", NO_CLOCKS);
                fmi3SetShiftFraction(c: Fmi3Instance, _vr: Vr, _n: usize, _k: *const u64,
                    _r: *const u64) -> Fmi3Status
                    => unsupported(c, "fmi3SetShiftFraction", NO_CLOCKS);
                fmi3EvaluateDiscreteStates(c: Fmi3Instance) -> Fmi3Status
                    => unsupported(c, "fmi3EvaluateDiscreteStates", NO_EVENTS);
                fmi3UpdateDiscreteStates(c: Fmi3Instance, _a: *mut bool, _b: *mut bool,
                    _d: *mut bool, _e: *mut bool, _f: *mut bool, _t: *mut f64) -> Fmi3Status
                    => unsupported(c, "fmi3UpdateDiscreteStates", NO_EVENTS);
                fmi3EnterContinuousTimeMode(c: Fmi3Instance) -> Fmi3Status
                    => unsupported(c, "fmi3EnterContinuousTimeMode", CS_ONLY);
                fmi3CompletedIntegratorStep(c: Fmi3Instance, _no_prior: Fmi3Boolean,
                    _enter: *mut bool, _term: *mut bool) -> Fmi3Status
                    => unsupported(c, "fmi3CompletedIntegratorStep", CS_ONLY);
                fmi3SetTime(c: Fmi3Instance, _t: f64) -> Fmi3Status
                    => unsupported(c, "fmi3SetTime", CS_ONLY);
                fmi3SetContinuousStates(c: Fmi3Instance, _x: *const f64, _n: usize)
                    -> Fmi3Status => unsupported(c, "fmi3SetContinuousStates", CS_ONLY);
                fmi3GetContinuousStateDerivatives(c: Fmi3Instance, _x: *mut f64, _n: usize)
                    -> Fmi3Status => unsupported(c, "fmi3GetContinuousStateDerivatives", CS_ONLY);
                fmi3GetEventIndicators(c: Fmi3Instance, _x: *mut f64, _n: usize) -> Fmi3Status
                    => unsupported(c, "fmi3GetEventIndicators", CS_ONLY);
                fmi3GetContinuousStates(c: Fmi3Instance, _x: *mut f64, _n: usize) -> Fmi3Status
                    => unsupported(c, "fmi3GetContinuousStates", CS_ONLY);
                fmi3GetNominalsOfContinuousStates(c: Fmi3Instance, _x: *mut f64, _n: usize)
                    -> Fmi3Status => unsupported(c, "fmi3GetNominalsOfContinuousStates", CS_ONLY);
                fmi3GetNumberOfEventIndicators(c: Fmi3Instance, _n: *mut usize) -> Fmi3Status
                    => unsupported(c, "fmi3GetNumberOfEventIndicators", CS_ONLY);
                fmi3GetNumberOfContinuousStates(c: Fmi3Instance, _n: *mut usize) -> Fmi3Status
                    => unsupported(c, "fmi3GetNumberOfContinuousStates", CS_ONLY);
                fmi3EnterStepMode(c: Fmi3Instance) -> Fmi3Status
                    => unsupported(c, "fmi3EnterStepMode", NO_EVENTS);
                fmi3GetOutputDerivatives(c: Fmi3Instance, _vr: Vr, _n: usize, _o: *const i32,
                    _v: *mut f64, _nv: usize) -> Fmi3Status
                    => unsupported(c, "fmi3GetOutputDerivatives", "maxOutputDerivativeOrder is 0");
                fmi3DoStep(c: Fmi3Instance, t: f64, h: f64, no_prior: Fmi3Boolean,
                    event: *mut bool, term: *mut bool, early: *mut bool, last: *mut f64)
                    -> Fmi3Status => do_step(c, t, h, no_prior, event, term, early, last);
                fmi3ActivateModelPartition(c: Fmi3Instance, _clock: Fmi3ValueReference,
                    _t: f64) -> Fmi3Status
                    => unsupported(c, "fmi3ActivateModelPartition",
                        "this FMU does not support scheduled execution");
            }
        }
    };
    (@symbols $($name:ident($($arg:ident: $ty:ty),*) $(-> $ret:ty)? => $call:expr;)*) => {
        $(
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn $name($($arg: $ty),*) $(-> $ret)? {
                unsafe { $call }
            }
        )*
    };
}
