//! The C boundary: implementations of the 34 FMI 2.0 co-simulation functions over raw
//! arguments, and the [`export_fmi2!`](crate::export_fmi2) macro whose table states each C
//! signature once and defines the unprefixed `extern "C"` symbol forwarding to its
//! implementation. The four getters and four setters are [`get`] and [`set`] over a
//! [`ValueType`]. Every function here
//! - refuses a component pointer that is not a live instance of this library (a registry of
//!   addresses, so a stale or foreign pointer is never dereferenced),
//! - checks every pointer argument for NULL,
//! - catches panics (they become fmi2Fatal with a log message; none unwinds into the host).

use std::borrow::Cow;
use std::collections::HashSet;
use std::ffi::{CStr, CString, c_char, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::Path;
use std::sync::{LazyLock, RwLock};

use super::instance::{Instance, Op};
use super::logging::Logger;
use super::model::ModelBundle;
use super::state::SavedState;
use super::types::*;
use super::uri::resource_path;
use super::variables::{Values, VarType};

/// Builds the model for an FMU from its unpacked `resources/` folder.
pub type Factory = fn(resources: &Path) -> Result<ModelBundle, String>;

/// Addresses of live instances (and nothing else: no model state is global).
static LIVE: LazyLock<RwLock<HashSet<usize>>> = LazyLock::new(|| RwLock::new(HashSet::new()));

fn is_live(c: Fmi2Component) -> bool {
    LIVE.read()
        .map(|s| s.contains(&(c as usize)))
        .unwrap_or(false)
}

/// Run `f` on the instance behind `c`, with the panic guard.
pub(crate) fn with_instance(
    c: Fmi2Component,
    func: &str,
    f: impl FnOnce(&mut Instance) -> Result<Fmi2Status, Fmi2Status>,
) -> Fmi2Status {
    if c.is_null() || !is_live(c) {
        // No instance, so no logger to tell: the status is all the host gets.
        return Fmi2Status::Error;
    }
    // SAFETY: `c` is in the registry, so it is a live `Box<Instance>` made by `instantiate`; the
    // standard forbids concurrent calls on one instance.
    let inst = unsafe { &mut *(c as *mut Instance) };
    match catch_unwind(AssertUnwindSafe(|| f(inst))) {
        Ok(Ok(s)) | Ok(Err(s)) => {
            if s == Fmi2Status::Error {
                inst.after_error();
            }
            s
        }
        Err(p) => {
            let what = p
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| p.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown panic".into());
            inst.set_fatal();
            let func = inst.func_name(func).into_owned();
            inst.logger.log(
                Fmi2Status::Fatal,
                super::logging::Category::Fatal,
                &format!("{func}: internal error ({what}); the instance can only be freed"),
            );
            Fmi2Status::Fatal
        }
    }
}

/// A guard for functions that have no instance yet.
pub(crate) fn guard<T>(default: T, f: impl FnOnce() -> T) -> T {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or(default)
}

/// Borrow a C array; `None` if the pointer is NULL while `n > 0`.
pub(crate) unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: the host promises `n` elements at `p`.
        Some(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

pub(crate) unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: as above.
        Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

pub(crate) unsafe fn cstr<'a>(p: *const c_char) -> Option<&'a str> {
    if p.is_null() {
        None
    } else {
        // SAFETY: the host passes NUL-terminated strings.
        unsafe { CStr::from_ptr(p) }.to_str().ok()
    }
}

/// `fmi2Instantiate`.
///
/// # Safety
/// Arguments as the FMI 2.0 standard defines them.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate(
    factory: Factory,
    instance_name: Fmi2String,
    fmu_type: Fmi2Type,
    guid: Fmi2String,
    resource_location: Fmi2String,
    functions: *const Fmi2CallbackFunctions,
    _visible: Fmi2Boolean,
    logging_on: Fmi2Boolean,
) -> Fmi2Component {
    guard(std::ptr::null_mut(), || {
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        // SAFETY: non-NULL, points to the host's struct; we keep a copy.
        let cb = unsafe { *functions };
        let name = unsafe { cstr(instance_name) }.unwrap_or("");
        let logger = Logger::new(cb, name, logging_on != 0);
        const F: &str = "fmi2Instantiate";
        if cb.logger.is_none() {
            return std::ptr::null_mut();
        }
        if name.is_empty() {
            logger.error(&format!("{F}: instanceName must be a non-empty string"));
            return std::ptr::null_mut();
        }
        if fmu_type != FMI2_CO_SIMULATION {
            logger.error(&format!(
                "{F}: this FMU supports only co-simulation (fmi2CoSimulation), not fmuType {fmu_type}"
            ));
            return std::ptr::null_mut();
        }
        let Some(guid) = (unsafe { cstr(guid) }) else {
            logger.error(&format!("{F}: fmuGUID is NULL or not UTF-8"));
            return std::ptr::null_mut();
        };
        let Some(loc) = (unsafe { cstr(resource_location) }) else {
            logger.error(&format!(
                "{F}: fmuResourceLocation is NULL; this FMU reads its interface from resources/"
            ));
            return std::ptr::null_mut();
        };
        let Some(dir) = resource_path(loc) else {
            logger.error(&format!(
                "{F}: fmuResourceLocation `{loc}` is not a local file URI"
            ));
            return std::ptr::null_mut();
        };
        let bundle = match factory(&dir) {
            Ok(b) => b,
            Err(e) => {
                logger.error(&format!("{F}: {e}"));
                return std::ptr::null_mut();
            }
        };
        let expected = bundle.guid();
        if guid != expected {
            logger.error(&format!(
                "{F}: GUID mismatch: the host passed {guid}, the FMU in {} is {expected}",
                dir.display()
            ));
            return std::ptr::null_mut();
        }
        register(Instance::new(bundle, logger))
    })
}

/// Box an instance and enter it in the registry of live instances; its address is the handle
/// the host gets (FMI 2.0's component, FMI 3.0's instance).
pub(crate) fn register(inst: Instance) -> *mut c_void {
    let inst = Box::into_raw(Box::new(inst));
    if let Ok(mut live) = LIVE.write() {
        live.insert(inst as usize);
    }
    inst as *mut c_void
}

/// `fmi2FreeInstance`.
///
/// # Safety
/// `c` from `instantiate` (anything else is ignored).
pub unsafe fn free_instance(c: Fmi2Component) {
    guard((), || {
        let removed = LIVE
            .write()
            .map(|mut s| {
                let r = s.remove(&(c as usize));
                if s.is_empty() {
                    // Hold no heap while no instance lives, so that a host unloading the
                    // library after freeing every instance loses nothing.
                    s.shrink_to_fit();
                }
                r
            })
            .unwrap_or(false);
        if removed {
            // SAFETY: it was live, so it is our Box; removed from the registry first.
            let inst = unsafe { Box::from_raw(c as *mut Instance) };
            for &s in &inst.states {
                // SAFETY: states in this set were made by `get_fmu_state` and not yet freed.
                drop(unsafe { Box::from_raw(s as *mut SavedState) });
            }
            drop(inst);
        }
    })
}

/// `fmi2SetDebugLogging`.
///
/// # Safety
/// FMI 2.0 arguments.
pub unsafe fn set_debug_logging(
    c: Fmi2Component,
    on: Fmi2Boolean,
    n: usize,
    categories: *const Fmi2String,
) -> Fmi2Status {
    with_instance(c, "fmi2SetDebugLogging", |i| {
        const F: &str = "fmi2SetDebugLogging";
        i.check(F, Op::SetDebugLogging)?;
        let Some(cats) = (unsafe { slice(categories, n) }) else {
            return i.fail(F, "categories is NULL while nCategories > 0");
        };
        let mut names = Vec::with_capacity(n);
        for &p in cats {
            match unsafe { cstr(p) } {
                Some(s) => names.push(s.to_string()),
                None => return i.fail(F, "a category name is NULL"),
            }
        }
        match i.logger.set_debug_logging(on != 0, &names) {
            Ok(()) => Ok(Fmi2Status::Ok),
            Err(bad) => i.fail(F, &format!("unknown log category `{bad}`")),
        }
    })
}

/// `fmi2SetupExperiment`.
///
/// # Safety
/// FMI 2.0 arguments.
pub unsafe fn setup_experiment(
    c: Fmi2Component,
    _tol_defined: Fmi2Boolean,
    _tol: Fmi2Real,
    start: Fmi2Real,
    stop_defined: Fmi2Boolean,
    stop: Fmi2Real,
) -> Fmi2Status {
    with_instance(c, "fmi2SetupExperiment", |i| {
        i.setup_experiment(start, (stop_defined != 0).then_some(stop))
            .map(|_| Fmi2Status::Ok)
    })
}

/// `fmi2EnterInitializationMode`.
///
/// # Safety
/// FMI 2.0 arguments.
pub unsafe fn enter_initialization_mode(c: Fmi2Component) -> Fmi2Status {
    with_instance(c, "fmi2EnterInitializationMode", |i| {
        i.enter_initialization_mode().map(|_| Fmi2Status::Ok)
    })
}

/// `fmi2ExitInitializationMode`.
///
/// # Safety
/// FMI 2.0 arguments.
pub unsafe fn exit_initialization_mode(c: Fmi2Component) -> Fmi2Status {
    with_instance(c, "fmi2ExitInitializationMode", |i| {
        i.exit_initialization_mode()
    })
}

/// `fmi2Terminate`.
///
/// # Safety
/// FMI 2.0 arguments.
pub unsafe fn terminate(c: Fmi2Component) -> Fmi2Status {
    with_instance(c, "fmi2Terminate", |i| {
        i.terminate().map(|_| Fmi2Status::Ok)
    })
}

/// `fmi2Reset`.
///
/// # Safety
/// FMI 2.0 arguments.
pub unsafe fn reset(c: Fmi2Component) -> Fmi2Status {
    with_instance(c, "fmi2Reset", |i| i.reset().map(|_| Fmi2Status::Ok))
}

/// One FMI 2.0 value type (Real, Integer, Boolean, String): its C type, where its values are
/// stored, and how values cross the boundary. [`get`] and [`set`] are written once over it, so
/// the four getters and the four setters check and log alike; what differs per type is here.
pub trait ValueType {
    /// The C type of one value (`fmi2Real`, …).
    type C: Copy;
    /// The stored type of one value.
    type Stored: Clone;
    /// The variable type the value references are checked against.
    const TYPE: VarType;
    /// The getter's name, for messages.
    const GET: &'static str;
    /// The setter's name, for messages.
    const SET: &'static str;
    /// The values of this type.
    fn column(values: &mut Values) -> &mut Vec<Self::Stored>;
    /// Write the values at `vrs` (checked) to `out`.
    fn write_out(inst: &mut Instance, vrs: &[u32], out: &mut [Self::C]);
    /// The values as Reals for the finiteness and range checks of a set (`None`: no such checks).
    fn as_reals(_vals: &[Self::C]) -> Option<Cow<'_, [f64]>> {
        None
    }
    /// The values to store; an error message if one cannot be read.
    ///
    /// # Safety
    /// `vals` as the host passed them (pointer values must be what the standard allows).
    unsafe fn stored(
        vals: &[Self::C],
    ) -> Result<impl ExactSizeIterator<Item = Self::Stored>, &'static str>;
}

/// Copy stored values to the host, converted by `to_c`.
fn copy_out<T: ValueType>(
    inst: &mut Instance,
    vrs: &[u32],
    out: &mut [T::C],
    to_c: impl Fn(&T::Stored) -> T::C,
) {
    let column = T::column(&mut inst.values);
    for (o, &k) in out.iter_mut().zip(vrs) {
        *o = to_c(&column[k as usize]);
    }
}

/// `fmi2Real`: inputs are checked finite and within the variable's bounds.
pub struct RealValue;
/// `fmi2Integer`: inputs are checked within the variable's bounds.
pub struct IntegerValue;
/// `fmi2Boolean`: any non-zero `int` is true; true is returned as 1.
pub struct BooleanValue;
/// `fmi2String`: returned strings stay valid until the next call on the instance.
pub struct StringValue;

impl ValueType for RealValue {
    type C = Fmi2Real;
    type Stored = f64;
    const TYPE: VarType = VarType::Real;
    const GET: &'static str = "fmi2GetReal";
    const SET: &'static str = "fmi2SetReal";
    fn column(values: &mut Values) -> &mut Vec<f64> {
        &mut values.reals
    }
    fn write_out(inst: &mut Instance, vrs: &[u32], out: &mut [Fmi2Real]) {
        copy_out::<Self>(inst, vrs, out, |&x| x);
    }
    fn as_reals(vals: &[Fmi2Real]) -> Option<Cow<'_, [f64]>> {
        Some(Cow::Borrowed(vals))
    }
    unsafe fn stored(
        vals: &[Fmi2Real],
    ) -> Result<impl ExactSizeIterator<Item = f64>, &'static str> {
        Ok(vals.iter().copied())
    }
}

impl ValueType for IntegerValue {
    type C = Fmi2Integer;
    type Stored = i32;
    const TYPE: VarType = VarType::Integer;
    const GET: &'static str = "fmi2GetInteger";
    const SET: &'static str = "fmi2SetInteger";
    fn column(values: &mut Values) -> &mut Vec<i32> {
        &mut values.integers
    }
    fn write_out(inst: &mut Instance, vrs: &[u32], out: &mut [Fmi2Integer]) {
        copy_out::<Self>(inst, vrs, out, |&x| x);
    }
    fn as_reals(vals: &[Fmi2Integer]) -> Option<Cow<'_, [f64]>> {
        Some(Cow::Owned(vals.iter().map(|&x| x as f64).collect()))
    }
    unsafe fn stored(
        vals: &[Fmi2Integer],
    ) -> Result<impl ExactSizeIterator<Item = i32>, &'static str> {
        Ok(vals.iter().copied())
    }
}

impl ValueType for BooleanValue {
    type C = Fmi2Boolean;
    type Stored = bool;
    const TYPE: VarType = VarType::Boolean;
    const GET: &'static str = "fmi2GetBoolean";
    const SET: &'static str = "fmi2SetBoolean";
    fn column(values: &mut Values) -> &mut Vec<bool> {
        &mut values.booleans
    }
    fn write_out(inst: &mut Instance, vrs: &[u32], out: &mut [Fmi2Boolean]) {
        copy_out::<Self>(inst, vrs, out, |&x| x as Fmi2Boolean);
    }
    unsafe fn stored(
        vals: &[Fmi2Boolean],
    ) -> Result<impl ExactSizeIterator<Item = bool>, &'static str> {
        Ok(vals.iter().map(|&x| x != 0))
    }
}

impl ValueType for StringValue {
    type C = Fmi2String;
    type Stored = String;
    const TYPE: VarType = VarType::String;
    const GET: &'static str = "fmi2GetString";
    const SET: &'static str = "fmi2SetString";
    fn column(values: &mut Values) -> &mut Vec<String> {
        &mut values.strings
    }
    /// The instance owns copies (a C string holds no NUL, so any is dropped) until its next call.
    fn write_out(inst: &mut Instance, vrs: &[u32], out: &mut [Fmi2String]) {
        inst.string_buf = vrs
            .iter()
            .map(|&k| {
                CString::new(inst.values.strings[k as usize].replace('\0', "")).unwrap_or_default()
            })
            .collect();
        for (o, s) in out.iter_mut().zip(&inst.string_buf) {
            *o = s.as_ptr();
        }
    }
    /// Copies every string before any is stored, so a bad one changes nothing.
    unsafe fn stored(
        vals: &[Fmi2String],
    ) -> Result<impl ExactSizeIterator<Item = String>, &'static str> {
        let mut strs = Vec::with_capacity(vals.len());
        for &p in vals {
            match unsafe { cstr(p) } {
                Some(s) => strs.push(s.to_string()),
                None => return Err("a string value is NULL or not UTF-8"),
            }
        }
        Ok(strs.into_iter())
    }
}

/// `fmi2GetReal`, `fmi2GetInteger`, `fmi2GetBoolean`, `fmi2GetString`.
///
/// # Safety
/// FMI 2.0 arguments.
pub unsafe fn get<T: ValueType>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    value: *mut T::C,
) -> Fmi2Status {
    with_instance(c, T::GET, |i| {
        let (Some(vrs), Some(out)) = (unsafe { slice(vr, n) }, unsafe { slice_mut(value, n) })
        else {
            return i.fail(T::GET, "vr or value is NULL while nvr > 0");
        };
        i.prepare_get(T::GET, T::TYPE, vrs)?;
        T::write_out(i, vrs, out);
        Ok(Fmi2Status::Ok)
    })
}

/// `fmi2SetReal`, `fmi2SetInteger`, `fmi2SetBoolean`, `fmi2SetString`: the whole call is
/// validated before any value is stored.
///
/// # Safety
/// FMI 2.0 arguments.
pub unsafe fn set<T: ValueType>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    value: *const T::C,
) -> Fmi2Status {
    with_instance(c, T::SET, |i| {
        let (Some(vrs), Some(vals)) = (unsafe { slice(vr, n) }, unsafe { slice(value, n) }) else {
            return i.fail(T::SET, "vr or value is NULL while nvr > 0");
        };
        i.prepare_set(T::SET, T::TYPE, vrs, T::as_reals(vals).as_deref())?;
        let stored = match unsafe { T::stored(vals) } {
            Ok(s) => s,
            Err(m) => return i.fail(T::SET, m),
        };
        i.apply_set(T::SET, T::TYPE, vrs, stored, T::column)
            .map(|_| Fmi2Status::Ok)
    })
}

/// `fmi2GetFMUstate`: a new state, or an update of `*state` if it is one of ours.
///
/// # Safety
/// FMI 2.0 arguments.
pub unsafe fn get_fmu_state(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    const F: &str = "fmi2GetFMUstate";
    with_instance(c, F, |i| {
        i.check(F, Op::FmuState)?;
        if state.is_null() {
            return i.fail(F, "FMUstate is NULL");
        }
        let saved = i.save();
        // SAFETY: non-NULL pointer to the host's slot.
        let slot = unsafe { &mut *state };
        if !slot.is_null() && i.states.contains(&(*slot as usize)) {
            // SAFETY: one of ours, not freed.
            unsafe { *(*slot as *mut SavedState) = saved };
        } else {
            let p = Box::into_raw(Box::new(saved));
            i.states.insert(p as usize);
            *slot = p as Fmi2FmuState;
        }
        Ok(Fmi2Status::Ok)
    })
}

/// `fmi2SetFMUstate`.
///
/// # Safety
/// FMI 2.0 arguments.
pub unsafe fn set_fmu_state(c: Fmi2Component, state: Fmi2FmuState) -> Fmi2Status {
    const F: &str = "fmi2SetFMUstate";
    with_instance(c, F, |i| {
        i.check(F, Op::FmuState)?;
        if state.is_null() || !i.states.contains(&(state as usize)) {
            return i.fail(F, "FMUstate is NULL or not a state of this instance");
        }
        // SAFETY: one of ours.
        let saved = unsafe { (*(state as *const SavedState)).clone() };
        i.restore(F, &saved).map(|_| Fmi2Status::Ok)
    })
}

/// `fmi2FreeFMUstate`.
///
/// # Safety
/// FMI 2.0 arguments.
pub unsafe fn free_fmu_state(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    const F: &str = "fmi2FreeFMUstate";
    with_instance(c, F, |i| {
        i.check(F, Op::FmuState)?;
        if state.is_null() {
            return i.fail(F, "FMUstate is NULL");
        }
        // SAFETY: non-NULL slot.
        let slot = unsafe { &mut *state };
        if slot.is_null() {
            return Ok(Fmi2Status::Ok); // freeing nothing is allowed
        }
        if !i.states.remove(&(*slot as usize)) {
            return i.fail(F, "FMUstate is not a state of this instance");
        }
        // SAFETY: removed from our set, so ours and freed once.
        drop(unsafe { Box::from_raw(*slot as *mut SavedState) });
        *slot = std::ptr::null_mut();
        Ok(Fmi2Status::Ok)
    })
}

/// `fmi2SerializedFMUstateSize`.
///
/// # Safety
/// FMI 2.0 arguments.
pub unsafe fn serialized_fmu_state_size(
    c: Fmi2Component,
    state: Fmi2FmuState,
    size: *mut usize,
) -> Fmi2Status {
    const F: &str = "fmi2SerializedFMUstateSize";
    with_instance(c, F, |i| {
        i.check(F, Op::FmuState)?;
        if size.is_null() || state.is_null() || !i.states.contains(&(state as usize)) {
            return i.fail(
                F,
                "size is NULL, or FMUstate is not a state of this instance",
            );
        }
        // SAFETY: ours; size non-NULL.
        unsafe { *size = (*(state as *const SavedState)).to_bytes().len() };
        Ok(Fmi2Status::Ok)
    })
}

/// `fmi2SerializeFMUstate`.
///
/// # Safety
/// FMI 2.0 arguments.
pub unsafe fn serialize_fmu_state(
    c: Fmi2Component,
    state: Fmi2FmuState,
    bytes: *mut Fmi2Byte,
    size: usize,
) -> Fmi2Status {
    const F: &str = "fmi2SerializeFMUstate";
    with_instance(c, F, |i| {
        i.check(F, Op::FmuState)?;
        if state.is_null() || !i.states.contains(&(state as usize)) {
            return i.fail(F, "FMUstate is not a state of this instance");
        }
        // SAFETY: ours.
        let data = unsafe { (*(state as *const SavedState)).to_bytes() };
        if data.len() > size {
            return i.fail(
                F,
                &format!("buffer of {size} bytes is too small, {} needed", data.len()),
            );
        }
        let Some(out) = (unsafe { slice_mut(bytes as *mut u8, data.len()) }) else {
            return i.fail(F, "serializedState is NULL");
        };
        out.copy_from_slice(&data);
        Ok(Fmi2Status::Ok)
    })
}

/// `fmi2DeSerializeFMUstate`: checks format, version, checksum and interface before making a
/// state; the instance itself is untouched.
///
/// # Safety
/// FMI 2.0 arguments.
pub unsafe fn deserialize_fmu_state(
    c: Fmi2Component,
    bytes: *const Fmi2Byte,
    size: usize,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    const F: &str = "fmi2DeSerializeFMUstate";
    with_instance(c, F, |i| {
        i.check(F, Op::FmuState)?;
        if state.is_null() {
            return i.fail(F, "FMUstate is NULL");
        }
        let Some(data) = (unsafe { slice(bytes as *const u8, size) }) else {
            return i.fail(F, "serializedState is NULL");
        };
        let saved = match SavedState::from_bytes(data) {
            Ok(s) => s,
            Err(e) => return i.fail(F, &e.to_string()),
        };
        let mine = i.save();
        if saved.guid != mine.guid {
            return i.fail(
                F,
                &format!("the state belongs to another FMU (GUID {})", saved.guid),
            );
        }
        if saved.values.reals.len() != mine.values.reals.len()
            || saved.values.integers.len() != mine.values.integers.len()
            || saved.values.booleans.len() != mine.values.booleans.len()
            || saved.model.len() != mine.model.len()
        {
            return i.fail(F, "the state does not fit this FMU's variables");
        }
        // SAFETY: non-NULL slot.
        let slot = unsafe { &mut *state };
        if !slot.is_null() && i.states.contains(&(*slot as usize)) {
            unsafe { *(*slot as *mut SavedState) = saved };
        } else {
            let p = Box::into_raw(Box::new(saved));
            i.states.insert(p as usize);
            *slot = p as Fmi2FmuState;
        }
        Ok(Fmi2Status::Ok)
    })
}

/// Functions whose capability is false: log and return fmi2Error.
///
/// # Safety
/// FMI 2.0 arguments.
pub unsafe fn unsupported(c: Fmi2Component, func: &str, op: Op, what: &str) -> Fmi2Status {
    with_instance(c, func, |i| {
        i.check(func, op)?;
        i.fail(func, &format!("not supported: {what}"))
    })
}

/// `fmi2DoStep`.
///
/// # Safety
/// FMI 2.0 arguments.
pub unsafe fn do_step(c: Fmi2Component, t: Fmi2Real, h: Fmi2Real) -> Fmi2Status {
    with_instance(c, "fmi2DoStep", |i| i.do_step(t, h))
}

/// `fmi2GetStatus` (fmi2DoStepStatus/fmi2PendingStatus exist only for asynchronous steps).
///
/// # Safety
/// FMI 2.0 arguments.
pub unsafe fn get_status(c: Fmi2Component, kind: Fmi2StatusKind, value: *mut c_void) -> Fmi2Status {
    const F: &str = "fmi2GetStatus";
    with_instance(c, F, |i| {
        i.check(F, Op::GetStatus)?;
        if value.is_null() {
            return i.fail(F, "value is NULL");
        }
        i.logger.log(
            Fmi2Status::Discard,
            super::logging::Category::Error,
            &format!("{F}: status kind {kind} is not available (steps are synchronous)"),
        );
        Ok(Fmi2Status::Discard)
    })
}

/// `fmi2GetRealStatus`: fmi2LastSuccessfulTime.
///
/// # Safety
/// FMI 2.0 arguments.
pub unsafe fn get_real_status(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Real,
) -> Fmi2Status {
    const F: &str = "fmi2GetRealStatus";
    with_instance(c, F, |i| {
        i.check(F, Op::GetStatus)?;
        if value.is_null() {
            return i.fail(F, "value is NULL");
        }
        if kind != FMI2_LAST_SUCCESSFUL_TIME {
            return i.fail(F, &format!("status kind {kind} has no Real value"));
        }
        // SAFETY: non-NULL.
        unsafe { *value = i.last_successful_time() };
        Ok(Fmi2Status::Ok)
    })
}

/// `fmi2GetBooleanStatus`: fmi2Terminated.
///
/// # Safety
/// FMI 2.0 arguments.
pub unsafe fn get_boolean_status(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    const F: &str = "fmi2GetBooleanStatus";
    with_instance(c, F, |i| {
        i.check(F, Op::GetStatus)?;
        if value.is_null() {
            return i.fail(F, "value is NULL");
        }
        if kind != FMI2_TERMINATED {
            return i.fail(F, &format!("status kind {kind} has no Boolean value"));
        }
        // SAFETY: non-NULL.
        unsafe { *value = i.terminated() as Fmi2Boolean };
        Ok(Fmi2Status::Ok)
    })
}

/// Defines the 34 unprefixed FMI 2.0 co-simulation functions of the library, with `$factory`
/// (a [`Factory`]) building models in `fmi2Instantiate`. Invoke once per cdylib.
///
/// The table in the `@table` arm is the one statement of each C signature: a line
/// `name(arguments) -> status => implementation;` becomes a `#[no_mangle] extern "C"` symbol
/// forwarding to the implementation in this module (which does the checks, the logging and the
/// panic guard). A new function is one line here and, if it is new behaviour, one function above.
#[macro_export]
macro_rules! export_fmi2 {
    ($factory:path) => {
        mod fmi2_exports {
            #![allow(non_snake_case, unused_unsafe, clippy::missing_safety_doc)]
            use std::ffi::c_void;
            use $crate::export::*;
            use $crate::instance::Op;
            use $crate::types::*;

            const FACTORY: Factory = $factory;

            $crate::export_fmi2!(@table);
        }
    };
    (@table) => {
        $crate::export_fmi2! { @symbols
            fmi2GetTypesPlatform() -> Fmi2String => TYPES_PLATFORM.as_ptr();
            fmi2GetVersion() -> Fmi2String => FMI_VERSION.as_ptr();
            fmi2SetDebugLogging(c: Fmi2Component, on: Fmi2Boolean, n: usize, cats: *const Fmi2String)
                -> Fmi2Status => set_debug_logging(c, on, n, cats);
            fmi2Instantiate(name: Fmi2String, ty: Fmi2Type, guid: Fmi2String, res: Fmi2String,
                f: *const Fmi2CallbackFunctions, visible: Fmi2Boolean, logging: Fmi2Boolean)
                -> Fmi2Component => instantiate(FACTORY, name, ty, guid, res, f, visible, logging);
            fmi2FreeInstance(c: Fmi2Component) => free_instance(c);
            fmi2SetupExperiment(c: Fmi2Component, td: Fmi2Boolean, tol: Fmi2Real, start: Fmi2Real,
                sd: Fmi2Boolean, stop: Fmi2Real)
                -> Fmi2Status => setup_experiment(c, td, tol, start, sd, stop);
            fmi2EnterInitializationMode(c: Fmi2Component) -> Fmi2Status
                => enter_initialization_mode(c);
            fmi2ExitInitializationMode(c: Fmi2Component) -> Fmi2Status
                => exit_initialization_mode(c);
            fmi2Terminate(c: Fmi2Component) -> Fmi2Status => terminate(c);
            fmi2Reset(c: Fmi2Component) -> Fmi2Status => reset(c);
            fmi2GetReal(c: Fmi2Component, vr: *const Fmi2ValueReference, n: usize, v: *mut Fmi2Real)
                -> Fmi2Status => get::<RealValue>(c, vr, n, v);
            fmi2GetInteger(c: Fmi2Component, vr: *const Fmi2ValueReference, n: usize,
                v: *mut Fmi2Integer) -> Fmi2Status => get::<IntegerValue>(c, vr, n, v);
            fmi2GetBoolean(c: Fmi2Component, vr: *const Fmi2ValueReference, n: usize,
                v: *mut Fmi2Boolean) -> Fmi2Status => get::<BooleanValue>(c, vr, n, v);
            fmi2GetString(c: Fmi2Component, vr: *const Fmi2ValueReference, n: usize,
                v: *mut Fmi2String) -> Fmi2Status => get::<StringValue>(c, vr, n, v);
            fmi2SetReal(c: Fmi2Component, vr: *const Fmi2ValueReference, n: usize,
                v: *const Fmi2Real) -> Fmi2Status => set::<RealValue>(c, vr, n, v);
            fmi2SetInteger(c: Fmi2Component, vr: *const Fmi2ValueReference, n: usize,
                v: *const Fmi2Integer) -> Fmi2Status => set::<IntegerValue>(c, vr, n, v);
            fmi2SetBoolean(c: Fmi2Component, vr: *const Fmi2ValueReference, n: usize,
                v: *const Fmi2Boolean) -> Fmi2Status => set::<BooleanValue>(c, vr, n, v);
            fmi2SetString(c: Fmi2Component, vr: *const Fmi2ValueReference, n: usize,
                v: *const Fmi2String) -> Fmi2Status => set::<StringValue>(c, vr, n, v);
            fmi2GetFMUstate(c: Fmi2Component, s: *mut Fmi2FmuState) -> Fmi2Status
                => get_fmu_state(c, s);
            fmi2SetFMUstate(c: Fmi2Component, s: Fmi2FmuState) -> Fmi2Status
                => set_fmu_state(c, s);
            fmi2FreeFMUstate(c: Fmi2Component, s: *mut Fmi2FmuState) -> Fmi2Status
                => free_fmu_state(c, s);
            fmi2SerializedFMUstateSize(c: Fmi2Component, s: Fmi2FmuState, size: *mut usize)
                -> Fmi2Status => serialized_fmu_state_size(c, s, size);
            fmi2SerializeFMUstate(c: Fmi2Component, s: Fmi2FmuState, b: *mut Fmi2Byte, size: usize)
                -> Fmi2Status => serialize_fmu_state(c, s, b, size);
            fmi2DeSerializeFMUstate(c: Fmi2Component, b: *const Fmi2Byte, size: usize,
                s: *mut Fmi2FmuState) -> Fmi2Status => deserialize_fmu_state(c, b, size, s);
            fmi2GetDirectionalDerivative(c: Fmi2Component, _u: *const Fmi2ValueReference,
                _nu: usize, _z: *const Fmi2ValueReference, _nz: usize, _dv: *const Fmi2Real,
                _dz: *mut Fmi2Real) -> Fmi2Status => unsupported(c, "fmi2GetDirectionalDerivative",
                Op::Get, "providesDirectionalDerivative is false");
            fmi2SetRealInputDerivatives(c: Fmi2Component, _vr: *const Fmi2ValueReference,
                _n: usize, _order: *const Fmi2Integer, _v: *const Fmi2Real) -> Fmi2Status
                => unsupported(c, "fmi2SetRealInputDerivatives", Op::SetInputDerivatives,
                "canInterpolateInputs is false");
            fmi2GetRealOutputDerivatives(c: Fmi2Component, _vr: *const Fmi2ValueReference,
                _n: usize, _order: *const Fmi2Integer, _v: *mut Fmi2Real) -> Fmi2Status
                => unsupported(c, "fmi2GetRealOutputDerivatives", Op::GetOutputDerivatives,
                "maxOutputDerivativeOrder is 0");
            fmi2DoStep(c: Fmi2Component, t: Fmi2Real, h: Fmi2Real, _no_prior: Fmi2Boolean)
                -> Fmi2Status => do_step(c, t, h);
            fmi2CancelStep(c: Fmi2Component) -> Fmi2Status
                => unsupported(c, "fmi2CancelStep", Op::CancelStep, "steps are synchronous");
            fmi2GetStatus(c: Fmi2Component, k: Fmi2StatusKind, v: *mut c_void) -> Fmi2Status
                => get_status(c, k, v);
            fmi2GetRealStatus(c: Fmi2Component, k: Fmi2StatusKind, v: *mut Fmi2Real) -> Fmi2Status
                => get_real_status(c, k, v);
            fmi2GetIntegerStatus(c: Fmi2Component, k: Fmi2StatusKind, v: *mut Fmi2Integer)
                -> Fmi2Status => get_status(c, k, v as *mut c_void);
            fmi2GetBooleanStatus(c: Fmi2Component, k: Fmi2StatusKind, v: *mut Fmi2Boolean)
                -> Fmi2Status => get_boolean_status(c, k, v);
            fmi2GetStringStatus(c: Fmi2Component, k: Fmi2StatusKind, v: *mut Fmi2String)
                -> Fmi2Status => get_status(c, k, v as *mut c_void);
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Messages, Model, ModelError, StepOutcome};
    use crate::variables::{ModelInfo, TableBuilder, Values};
    use std::sync::Arc;

    /// A model that panics when stepped.
    struct Panicky;
    impl Model for Panicky {
        fn initialize(
            &mut self,
            _: &mut Values,
            _: f64,
            _: &mut Messages,
        ) -> Result<(), ModelError> {
            Ok(())
        }
        fn do_step(
            &mut self,
            _: &mut Values,
            _: f64,
            _: f64,
            _: &mut Messages,
        ) -> Result<StepOutcome, ModelError> {
            panic!("deliberate test panic")
        }
        fn update_outputs(&mut self, _: &mut Values) {}
        fn save_state(&self) -> Vec<f64> {
            vec![]
        }
        fn restore_state(&mut self, _: &[f64], _: &Values) -> Result<(), ModelError> {
            Ok(())
        }
        fn reset(&mut self) {}
    }

    fn factory(_: &Path) -> Result<ModelBundle, String> {
        let mut b = TableBuilder::new();
        b.real_input("u", 0.0).range(Some(-1.0), Some(1.0));
        b.integer_parameter("n", 3, true)
            .range(Some(0.0), Some(10.0));
        b.boolean_parameter("on", false, true);
        b.boolean_parameter("off", true, true);
        let info = ModelInfo {
            model_name: "P".into(),
            model_identifier: "P".into(),
            description: String::new(),
            default_experiment: None,
            units: vec![],
            can_get_set_state: true,
        };
        Ok(ModelBundle {
            info: Arc::new(info),
            table: Arc::new(b.build(&[]).map_err(|e| e.to_string())?),
            model: Box::new(Panicky),
        })
    }

    /// A live instance of the test factory, named `p`.
    fn instantiated() -> Fmi2Component {
        let guid = CString::new(factory(Path::new("/")).unwrap().guid()).unwrap();
        let cb = Fmi2CallbackFunctions {
            logger: Some(gridfmu_host::import::gridfmu_importer_logger),
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: std::ptr::null_mut(),
        };
        let c = unsafe {
            instantiate(
                factory,
                c"p".as_ptr(),
                FMI2_CO_SIMULATION,
                guid.as_ptr(),
                c"file:///tmp/".as_ptr(),
                &cb,
                0,
                0,
            )
        };
        assert!(!c.is_null());
        c
    }

    #[test]
    fn an_fmi3_instance_names_fmi3_functions() {
        let b = factory(Path::new("/")).unwrap();
        let logger = Logger::new_fmi3(std::ptr::null_mut(), None, "p", false);
        let i = Instance::new_fmi3(b, logger, false);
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
        assert_eq!(i.func_name("fmi3GetFloat64"), "fmi3GetFloat64");
        let b = factory(Path::new("/")).unwrap();
        let i2 = Instance::new(b, Logger::new_fmi3(std::ptr::null_mut(), None, "q", false));
        assert_eq!(i2.func_name("fmi2DoStep"), "fmi2DoStep");
    }

    #[test]
    fn get_and_set_keep_the_rules_of_each_type() {
        let c = instantiated();
        unsafe {
            assert_eq!(setup_experiment(c, 0, 0.0, 0.0, 0, 0.0), Fmi2Status::Ok);
            assert_eq!(enter_initialization_mode(c), Fmi2Status::Ok);
            let vr = [0u32];
            let real = |x: f64| set::<RealValue>(c, vr.as_ptr(), 1, &x);
            let read_real = || {
                let mut x = f64::NAN;
                assert_eq!(get::<RealValue>(c, vr.as_ptr(), 1, &mut x), Fmi2Status::Ok);
                x
            };
            // A non-finite or out-of-range Real is refused and changes nothing.
            assert_eq!(real(f64::NAN), Fmi2Status::Error);
            assert_eq!(real(2.0), Fmi2Status::Error);
            assert_eq!(read_real(), 0.0);
            assert_eq!(real(0.5), Fmi2Status::Ok);
            assert_eq!(read_real(), 0.5);
            // Any non-zero int is true, returned as 1.
            assert_eq!(set::<BooleanValue>(c, vr.as_ptr(), 1, &2), Fmi2Status::Ok);
            let mut b = 0;
            assert_eq!(
                get::<BooleanValue>(c, vr.as_ptr(), 1, &mut b),
                Fmi2Status::Ok
            );
            assert_eq!(b, 1);
            assert_eq!(set::<IntegerValue>(c, vr.as_ptr(), 1, &7), Fmi2Status::Ok);
            let mut n = 0;
            assert_eq!(
                get::<IntegerValue>(c, vr.as_ptr(), 1, &mut n),
                Fmi2Status::Ok
            );
            assert_eq!(n, 7);
            // Integers are checked against their bounds, [0, 10] here.
            for bad in [11, -1] {
                assert_eq!(
                    set::<IntegerValue>(c, vr.as_ptr(), 1, &bad),
                    Fmi2Status::Error
                );
            }
            assert_eq!(
                get::<IntegerValue>(c, vr.as_ptr(), 1, &mut n),
                Fmi2Status::Ok
            );
            assert_eq!(n, 7);
            // Two Booleans in one call (no bounds: nothing indexes past them).
            let vrs = [1u32, 0];
            assert_eq!(
                set::<BooleanValue>(c, vrs.as_ptr(), 2, [0, -5].as_ptr()),
                Fmi2Status::Ok
            );
            let mut bs = [7, 7];
            assert_eq!(
                get::<BooleanValue>(c, [0u32, 1].as_ptr(), 2, bs.as_mut_ptr()),
                Fmi2Status::Ok
            );
            assert_eq!(bs, [1, 0]);
            // This FMU has no String variable; NULL arrays are refused.
            let s = c"x".as_ptr();
            assert_eq!(set::<StringValue>(c, vr.as_ptr(), 1, &s), Fmi2Status::Error);
            assert_eq!(
                set::<RealValue>(c, vr.as_ptr(), 1, std::ptr::null()),
                Fmi2Status::Error
            );
            assert_eq!(
                get::<IntegerValue>(c, std::ptr::null(), 1, &mut n),
                Fmi2Status::Error
            );
            free_instance(c);
        }
    }

    #[test]
    fn a_panic_becomes_fatal_and_the_instance_can_only_be_freed() {
        let c = instantiated();
        unsafe {
            assert_eq!(setup_experiment(c, 0, 0.0, 0.0, 0, 0.0), Fmi2Status::Ok);
            assert_eq!(enter_initialization_mode(c), Fmi2Status::Ok);
            assert_eq!(exit_initialization_mode(c), Fmi2Status::Ok);
            let hook = std::panic::take_hook();
            std::panic::set_hook(Box::new(|_| {}));
            let s = do_step(c, 0.0, 1.0);
            std::panic::set_hook(hook);
            assert_eq!(s, Fmi2Status::Fatal);
            assert_eq!(do_step(c, 0.0, 1.0), Fmi2Status::Fatal);
            assert_eq!(reset(c), Fmi2Status::Fatal);
            free_instance(c);
            // Freed: the handle is no longer accepted (and never dereferenced).
            assert_eq!(do_step(c, 0.0, 1.0), Fmi2Status::Error);
        }
    }
}
