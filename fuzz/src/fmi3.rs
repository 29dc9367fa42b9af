//! The `fmi3` target: instantiate one of the FMI 3.0 FMUs (sometimes wrongly) and issue up to 40
//! random calls among its FMI 3.0 functions (all 75 symbols of a co-simulation FMU: the ones the
//! FMU serves with random and hostile arguments, the ones it refuses with NULL/zero arguments),
//! through the raw symbols of the library, loaded with libloading.
//!
//! Invariants, beside the driver's (no abort, no sanitizer report): every status is an
//! fmi3Status (0..=4); a Float64 read back with fmi3OK/fmi3Warning is finite; and the state rule
//! of FMI 3.0 §2.3.1: after a call on the instance returned fmi3Error, the instance is
//! Terminated, so until fmi3Reset or fmi3SetFMUState succeeds, fmi3EnterInitializationMode,
//! fmi3ExitInitializationMode, fmi3DoStep and every fmi3Set* return fmi3Error.

use std::ffi::{CString, c_char, c_void};
use std::path::Path;

use arbitrary::{Arbitrary, Unstructured};
use gridfmu_fmi::types::fmi3_fn::*;
use gridfmu_fmi::types::*;

use crate::{Trace, real, step_size};

/// What the fuzzer knows of one variable of the description: value reference and number of
/// values (1 for a scalar, the product of the dimensions for an array).
#[derive(Clone, Copy, Debug)]
struct Var3 {
    vr: u32,
    len: usize,
}

/// A loaded FMI 3.0 FMU.
pub struct Target3 {
    lib: libloading::Library,
    name: String,
    token: CString,
    resources: CString,
    floats: Vec<Var3>,
    ints: Vec<Var3>,
    bools: Vec<Var3>,
    strings: Vec<Var3>,
    max_vr: u32,
}

fn attr<'a>(line: &'a str, name: &str) -> Option<&'a str> {
    let key = format!(" {name}=\"");
    let at = line.find(&key)? + key.len();
    line[at..].split('"').next()
}

/// The variables of a modelDescription.xml written by gridfmu (one variable per line, an
/// array's `<Dimension start="N"/>` on the lines that follow it).
fn scan_variables(xml: &str) -> Vec<(String, Var3)> {
    let mut out: Vec<(String, Var3)> = Vec::new();
    let mut open: Option<usize> = None; // index in `out` of an array element being read
    for line in xml.lines() {
        let l = line.trim_start();
        if let Some(k) = open {
            if l.starts_with("<Dimension") {
                let d: usize = attr(l, "start").and_then(|s| s.parse().ok()).unwrap_or(1);
                out[k].1.len = if out[k].1.len == 0 {
                    d
                } else {
                    out[k].1.len * d
                };
                continue;
            }
            if out[k].1.len == 0 {
                out[k].1.len = 1;
            }
            open = None;
        }
        let Some(ty) = l
            .strip_prefix('<')
            .and_then(|r| r.split([' ', '>', '/']).next())
        else {
            continue;
        };
        if !matches!(ty, "Float64" | "Int32" | "Boolean" | "String") {
            continue;
        }
        let Some(vr) = attr(l, "valueReference").and_then(|s| s.parse().ok()) else {
            continue;
        };
        let array = !l.trim_end().ends_with("/>") && ty != "String";
        out.push((
            ty.to_string(),
            Var3 {
                vr,
                len: if array { 0 } else { 1 },
            },
        ));
        if array {
            open = Some(out.len() - 1);
        }
    }
    out
}

/// Load every FMI 3.0 `.fmu` of `dir` (none if it does not exist).
/// Load the unpacked FMI 3.0 FMUs of `dir` (none when it does not exist).
pub fn load_targets3(dir: &Path) -> Result<Vec<Target3>, String> {
    if !dir.is_dir() {
        return Ok(vec![]);
    }
    let mut out = Vec::new();
    for d in crate::unpacked_fmus(dir)? {
        let p = d.clone();
        let name = d
            .file_name()
            .and_then(|s| s.to_str())
            .unwrap_or("fmu")
            .to_string();
        let xml = std::fs::read_to_string(d.join("modelDescription.xml"))
            .map_err(|e| format!("{}: {e}", p.display()))?;
        let token = attr(&xml, "instantiationToken").ok_or("no instantiationToken")?;
        let ident = attr(&xml, "modelIdentifier").ok_or("no modelIdentifier")?;
        let so = d.join(format!("binaries/x86_64-linux/{ident}.so"));
        // SAFETY: our own FMU's library; its initialisers do nothing unusual.
        let lib = unsafe { libloading::Library::new(&so) }
            .map_err(|e| format!("{}: {e}", so.display()))?;
        let (mut floats, mut ints, mut bools, mut strings) = (vec![], vec![], vec![], vec![]);
        let mut max_vr = 0;
        for (ty, v) in scan_variables(&xml) {
            max_vr = max_vr.max(v.vr);
            match ty.as_str() {
                "Float64" => floats.push(v),
                "Int32" => ints.push(v),
                "Boolean" => bools.push(v),
                _ => strings.push(v),
            }
        }
        let res = format!("{}/", d.join("resources").display());
        out.push(Target3 {
            lib,
            name,
            token: CString::new(token).map_err(|e| e.to_string())?,
            resources: CString::new(res).map_err(|e| e.to_string())?,
            floats,
            ints,
            bools,
            strings,
            max_vr,
        });
    }
    Ok(out)
}

unsafe extern "C" fn log3(_env: *mut c_void, _status: i32, cat: *const c_char, msg: *const c_char) {
    // Touch every byte, so that ASan sees a message that is not a valid C string.
    unsafe {
        if !cat.is_null() {
            let _ = std::ffi::CStr::from_ptr(cat).to_bytes().len();
        }
        if !msg.is_null() {
            let _ = std::ffi::CStr::from_ptr(msg).to_bytes().len();
        }
    }
}

/// Value references and the nValues to pass: mostly right (a pool's variables, their lengths
/// summed), sometimes wrong (unknown, another type's, an array's element, a wrong count).
fn vrs3(u: &mut Unstructured, t: &Target3, pool: &[Var3]) -> arbitrary::Result<(Vec<u32>, usize)> {
    let n = u.int_in_range(0..=5)?;
    let (mut v, mut nv) = (Vec::with_capacity(n), 0);
    for _ in 0..n {
        match u.int_in_range(0..=11)? {
            0 => v.push(u32::MAX),
            1 => v.push(t.max_vr + 1 + u.int_in_range(0..=3)?),
            2 => v.push(u32::arbitrary(u)?),
            3 => v.push(0), // time
            4 => {
                let all = [t.floats.as_slice(), &t.ints, &t.bools].concat();
                if let Ok(x) = u.choose(&all) {
                    v.push(x.vr);
                    nv += x.len;
                }
            }
            5 => {
                // The second element of an array (no value reference of its own).
                if let Some(x) = t.floats.iter().find(|x| x.len > 1) {
                    v.push(x.vr + 1);
                    nv += 1;
                }
            }
            _ => {
                if let Ok(x) = u.choose(pool) {
                    v.push(x.vr);
                    nv += x.len;
                }
            }
        }
    }
    if u.ratio(1, 12)? {
        nv = u.int_in_range(0..=60)?;
    }
    Ok((v, nv))
}

fn ptr_or_null<T>(u: &mut Unstructured, v: &[T]) -> arbitrary::Result<*const T> {
    Ok(if u.ratio(1, 12)? {
        std::ptr::null()
    } else {
        v.as_ptr()
    })
}

/// A refused function called as one of nine integer/pointer arguments (all zero).
type NineArgs = unsafe extern "C" fn(
    Fmi3Instance,
    usize,
    usize,
    usize,
    usize,
    usize,
    usize,
    usize,
    usize,
) -> i32;

/// The symbols of the library, looked up once per execution.
struct Api3 {
    instantiate: InstantiateCoSimulation,
    free: FreeInstance,
    enter_init: EnterInitializationMode,
    do_step: DoStep,
    get_f64: GetFloat64,
    set_f64: SetFloat64,
    get_i32: unsafe extern "C" fn(Fmi3Instance, *const u32, usize, *mut i32, usize) -> i32,
    set_i32: SetInt32,
    get_bool: unsafe extern "C" fn(Fmi3Instance, *const u32, usize, *mut bool, usize) -> i32,
    set_bool: unsafe extern "C" fn(Fmi3Instance, *const u32, usize, *const bool, usize) -> i32,
    get_str: unsafe extern "C" fn(Fmi3Instance, *const u32, usize, *mut Fmi3String, usize) -> i32,
    set_str: unsafe extern "C" fn(Fmi3Instance, *const u32, usize, *const Fmi3String, usize) -> i32,
    get_state: GetFmuState,
    set_state: SetFmuState,
    free_state: GetFmuState,
    state_size: SerializedFmuStateSize,
    serialize: SerializeFmuState,
    deserialize: DeserializeFmuState,
    set_debug: unsafe extern "C" fn(Fmi3Instance, bool, usize, *const Fmi3String) -> i32,
    get_version: unsafe extern "C" fn() -> Fmi3String,
    /// Functions of the instance alone (served or refused).
    unary: Vec<(&'static str, Unary)>,
    /// Typed getters/setters of types the FMU has none of: (name, fn with a byte buffer).
    untyped: Vec<(
        &'static str,
        unsafe extern "C" fn(Fmi3Instance, *const u32, usize, *mut c_void, usize) -> i32,
    )>,
    /// Refused functions with pointer arguments, called with NULL and zeros: (name, fn of up to
    /// nine pointer-sized arguments).
    refused: Vec<(&'static str, NineArgs)>,
}

/// Unary functions: the ones served and the ones refused.
const UNARY: [&str; 9] = [
    "fmi3ExitInitializationMode",
    "fmi3Terminate",
    "fmi3Reset",
    "fmi3EnterEventMode",
    "fmi3EnterConfigurationMode",
    "fmi3ExitConfigurationMode",
    "fmi3EvaluateDiscreteStates",
    "fmi3EnterContinuousTimeMode",
    "fmi3EnterStepMode",
];
const UNTYPED: [&str; 18] = [
    "fmi3GetFloat32",
    "fmi3GetInt8",
    "fmi3GetUInt8",
    "fmi3GetInt16",
    "fmi3GetUInt16",
    "fmi3GetUInt32",
    "fmi3GetInt64",
    "fmi3GetUInt64",
    "fmi3GetClock",
    "fmi3SetFloat32",
    "fmi3SetInt8",
    "fmi3SetUInt8",
    "fmi3SetInt16",
    "fmi3SetUInt16",
    "fmi3SetUInt32",
    "fmi3SetInt64",
    "fmi3SetUInt64",
    "fmi3SetClock",
];
/// Functions whose arguments after the instance are pointers or integers, called with a NULL or
/// 0 for each (in the C ABI integer and pointer arguments travel in the same registers;
/// fmi3SetTime's double is not among them): all refused, except Get/SetBinary of no value
/// reference.
const REFUSED: [&str; 23] = [
    "fmi3GetBinary",
    "fmi3SetBinary",
    "fmi3GetNumberOfVariableDependencies",
    "fmi3GetVariableDependencies",
    "fmi3GetDirectionalDerivative",
    "fmi3GetAdjointDerivative",
    "fmi3GetIntervalDecimal",
    "fmi3GetIntervalFraction",
    "fmi3GetShiftDecimal",
    "fmi3GetShiftFraction",
    "fmi3SetIntervalDecimal",
    "fmi3SetIntervalFraction",
    "fmi3SetShiftDecimal",
    "fmi3SetShiftFraction",
    "fmi3UpdateDiscreteStates",
    "fmi3CompletedIntegratorStep",
    "fmi3SetContinuousStates",
    "fmi3GetContinuousStateDerivatives",
    "fmi3GetEventIndicators",
    "fmi3GetContinuousStates",
    "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfEventIndicators",
    "fmi3GetNumberOfContinuousStates",
];

impl Api3 {
    fn load(lib: &libloading::Library) -> Result<Self, String> {
        {
            fn sym<T: Copy>(lib: &libloading::Library, n: &str) -> Result<T, String> {
                // SAFETY: each symbol is declared with its FMI 3.0 C type (or, for `untyped`
                // and `refused`, an ABI-compatible one whose extra arguments the FMU ignores).
                unsafe { lib.get::<T>(n.as_bytes()) }
                    .map(|s| *s)
                    .map_err(|e| format!("{n}: {e}"))
            }
            let mut unary = Vec::new();
            for n in UNARY {
                unary.push((n, sym(lib, n)?));
            }
            let mut untyped = Vec::new();
            for n in UNTYPED {
                untyped.push((n, sym(lib, n)?));
            }
            let mut refused = Vec::new();
            for n in REFUSED {
                refused.push((n, sym(lib, n)?));
            }
            Ok(Self {
                instantiate: sym(lib, "fmi3InstantiateCoSimulation")?,
                free: sym(lib, "fmi3FreeInstance")?,
                enter_init: sym(lib, "fmi3EnterInitializationMode")?,
                do_step: sym(lib, "fmi3DoStep")?,
                get_f64: sym(lib, "fmi3GetFloat64")?,
                set_f64: sym(lib, "fmi3SetFloat64")?,
                get_i32: sym(lib, "fmi3GetInt32")?,
                set_i32: sym(lib, "fmi3SetInt32")?,
                get_bool: sym(lib, "fmi3GetBoolean")?,
                set_bool: sym(lib, "fmi3SetBoolean")?,
                get_str: sym(lib, "fmi3GetString")?,
                set_str: sym(lib, "fmi3SetString")?,
                get_state: sym(lib, "fmi3GetFMUState")?,
                set_state: sym(lib, "fmi3SetFMUState")?,
                free_state: sym(lib, "fmi3FreeFMUState")?,
                state_size: sym(lib, "fmi3SerializedFMUStateSize")?,
                serialize: sym(lib, "fmi3SerializeFMUState")?,
                deserialize: sym(lib, "fmi3DeserializeFMUState")?,
                set_debug: sym(lib, "fmi3SetDebugLogging")?,
                get_version: sym(lib, "fmi3GetVersion")?,
                unary,
                untyped,
                refused,
            })
        }
    }
}

/// Bookkeeping of the state rule: whether an fmi3Error has terminated the instance.
struct Rule {
    terminated_by_error: bool,
}

impl Rule {
    /// Record a call's status on our instance and check the rule for calls it forbids.
    fn after(&mut self, tr: &mut Trace, what: &str, raw: i32, forbidden_when_terminated: bool) {
        if self.terminated_by_error
            && forbidden_when_terminated
            && raw != 3
            && raw != 4
            && tr.failure.is_none()
        {
            {
                tr.failure = Some(format!(
                    "{what} returned {raw} after an fmi3Error had terminated the instance \
                     (FMI 3.0 §2.3.1: Terminated allows no such call)"
                ));
            }
        }
        if raw == 3 {
            self.terminated_by_error = true;
        }
    }
}

/// One FMI 3.0 execution.
pub fn run_fmi3(
    u: &mut Unstructured,
    targets: &[Target3],
    fmi_calls: &mut u64,
) -> arbitrary::Result<Trace> {
    let mut tr = Trace {
        calls: vec![],
        failure: None,
    };
    let t = &targets[u.choose_index(targets.len())?];
    let api = match Api3::load(&t.lib) {
        Ok(a) => a,
        Err(e) => {
            tr.failure = Some(format!("{}: a symbol is missing: {e}", t.name));
            return Ok(tr);
        }
    };
    tr.calls.push(format!("FMU {} (FMI 3.0)", t.name));
    let kind = u.int_in_range(0..=11)?;
    let name = CString::new(if kind == 0 { "" } else { "fz3" }).expect("no NUL");
    let bad_token = CString::new("{00000000-0000-0000-0000-000000000000}").expect("no NUL");
    let token = if kind == 1 { &bad_token } else { &t.token };
    let (np, tp, rp) = (
        if kind == 2 {
            std::ptr::null()
        } else {
            name.as_ptr()
        },
        if kind == 3 {
            std::ptr::null()
        } else {
            token.as_ptr()
        },
        if kind == 4 {
            std::ptr::null()
        } else {
            t.resources.as_ptr()
        },
    );
    let event_mode = kind == 5;
    if kind == 6 {
        // Model exchange is not offered: NULL.
        type Me = unsafe extern "C" fn(
            Fmi3String,
            Fmi3String,
            Fmi3String,
            bool,
            bool,
            Fmi3InstanceEnvironment,
            Fmi3LogMessageCallback,
        ) -> Fmi3Instance;
        // SAFETY: the FMI 3.0 type of fmi3InstantiateModelExchange.
        let me: Result<libloading::Symbol<Me>, _> =
            unsafe { t.lib.get(b"fmi3InstantiateModelExchange") };
        let Ok(me) = me else {
            tr.failure = Some("fmi3InstantiateModelExchange is missing".into());
            return Ok(tr);
        };
        *fmi_calls += 1;
        let c = unsafe { me(np, tp, rp, false, false, std::ptr::null_mut(), Some(log3)) };
        tr.calls
            .push(format!("fmi3InstantiateModelExchange() -> {c:?}"));
        if !c.is_null() {
            tr.failure = Some("fmi3InstantiateModelExchange returned an instance".into());
            unsafe { (api.free)(c) };
        }
        return Ok(tr);
    }
    let early = bool::arbitrary(u)?;
    let logging = u.ratio(1, 3)?;
    *fmi_calls += 1;
    // SAFETY: FMI 3.0 arguments (NULL strings are the misuse under test).
    let c = unsafe {
        (api.instantiate)(
            np,
            tp,
            rp,
            false,
            logging,
            event_mode,
            early,
            std::ptr::null(),
            0,
            std::ptr::null_mut(),
            Some(log3),
            std::ptr::null(),
        )
    };
    tr.calls.push(format!(
        "fmi3InstantiateCoSimulation(kind {kind}, earlyReturnAllowed {early}) -> {c:?}"
    ));
    if kind <= 5 {
        if !c.is_null() {
            tr.failure = Some(format!(
                "fmi3InstantiateCoSimulation accepted a bad argument (case {kind})"
            ));
            unsafe { (api.free)(c) };
        }
        return Ok(tr);
    }
    if c.is_null() {
        tr.failure = Some("fmi3InstantiateCoSimulation refused a correct instantiation".into());
        return Ok(tr);
    }
    let mut zeroed = [0u64; 64];
    let fake = zeroed.as_mut_ptr() as Fmi3Instance;
    let mut rule = Rule {
        terminated_by_error: false,
    };
    let mut states: Vec<Fmi3FmuState> = Vec::new();
    let mut serialized: Vec<Vec<u8>> = Vec::new();
    let mut time = 0.0f64;
    for _ in 0..u.int_in_range(0..=40)? {
        if u.is_empty() || tr.failure.is_some() {
            break;
        }
        let inst = match u.int_in_range(0..=39)? {
            0 => std::ptr::null_mut(),
            1 => fake,
            _ => c,
        };
        let ours = inst == c;
        let cn = if ours {
            "c"
        } else if inst.is_null() {
            "NULL"
        } else {
            "zeroed"
        };
        *fmi_calls += 1;
        let f = u.int_in_range(0..=19)?;
        let mut is_set = false;
        // SAFETY: FMI 3.0 arguments; buffers are as long as the counts passed unless the
        // count is the misuse under test, in which case the pointer passed is NULL or the
        // FMU must refuse before touching the buffer (nValues is checked against the value
        // references first). Buffers are oversized (64 values) to keep a wrong-but-accepted
        // count inside them, and ASan reports any access beyond.
        unsafe {
            let (what, raw, forbidden) = match f {
                0 => {
                    let p = (api.get_version)();
                    if p.is_null() {
                        tr.failure = Some("fmi3GetVersion returned NULL".into());
                    }
                    ("fmi3GetVersion()".to_string(), 0, false)
                }
                1 => {
                    let cats: Vec<CString> = (0..u.int_in_range(0..=3)?)
                        .map(|k| {
                            CString::new(["logAll", "logError", "nonsense", "logEvents"][k % 4])
                                .expect("no NUL")
                        })
                        .collect();
                    let ptrs: Vec<Fmi3String> = cats.iter().map(|s| s.as_ptr()).collect();
                    let p = ptr_or_null(u, &ptrs)?;
                    let n = if p.is_null() {
                        u.int_in_range(0..=2)?
                    } else {
                        ptrs.len()
                    };
                    let on = bool::arbitrary(u)?;
                    let r = (api.set_debug)(inst, on, n, p);
                    (
                        format!("fmi3SetDebugLogging({cn}, {on}, {n}, {p:?})"),
                        r,
                        false,
                    )
                }
                2 => {
                    let (td, tol, sd, stop) =
                        (bool::arbitrary(u)?, real(u)?, bool::arbitrary(u)?, real(u)?);
                    let start = if u.ratio(1, 2)? { 0.0 } else { real(u)? };
                    let r = (api.enter_init)(inst, td, tol, start, sd, stop);
                    if ours && r <= 1 {
                        time = start;
                    }
                    (
                        format!(
                            "fmi3EnterInitializationMode({cn}, {td}, {tol:e}, {start:e}, {sd}, {stop:e})"
                        ),
                        r,
                        true,
                    )
                }
                3 | 4 => {
                    // Unary: ExitInitializationMode and Terminate often, the rest sometimes.
                    let k = if f == 3 {
                        u.int_in_range(0..=1)? as usize
                    } else {
                        u.choose_index(api.unary.len())?
                    };
                    let (n, func) = api.unary[k];
                    let r = func(inst);
                    if ours && n == "fmi3Reset" && r <= 1 {
                        rule.terminated_by_error = false;
                        time = 0.0;
                    }
                    (format!("{n}({cn})"), r, n == "fmi3ExitInitializationMode")
                }
                5 | 6 => {
                    let h = step_size(u)?;
                    let tc = if u.ratio(1, 6)? { real(u)? } else { time };
                    let mut outs = [false; 3];
                    let mut last = f64::NAN;
                    let null_out = u.ratio(1, 20)?;
                    let r = (api.do_step)(
                        inst,
                        tc,
                        h,
                        bool::arbitrary(u)?,
                        if null_out {
                            std::ptr::null_mut()
                        } else {
                            &mut outs[0]
                        },
                        &mut outs[1],
                        &mut outs[2],
                        &mut last,
                    );
                    if ours && r <= 2 {
                        if !last.is_finite() {
                            tr.failure = Some(format!(
                                "fmi3DoStep returned {r} with lastSuccessfulTime {last}"
                            ));
                        }
                        time = last;
                        if outs[2] && !early {
                            tr.failure = Some(
                                "fmi3DoStep returned earlyReturn although the host did not allow it".into(),
                            );
                        }
                        if outs[0] {
                            tr.failure = Some(
                                "fmi3DoStep asked for event handling without event mode".into(),
                            );
                        }
                    }
                    (
                        format!("fmi3DoStep({cn}, {tc:e}, {h:e}) -> outs {outs:?}, last {last:e}"),
                        r,
                        true,
                    )
                }
                7 | 8 => {
                    let (vrs, nv) = vrs3(u, t, &t.floats)?;
                    let mut out = vec![0.0f64; 64];
                    let pv = ptr_or_null(u, &vrs)?;
                    let po = if u.ratio(1, 12)? || nv > 64 {
                        std::ptr::null_mut()
                    } else {
                        out.as_mut_ptr()
                    };
                    let r = (api.get_f64)(inst, pv, vrs.len(), po, nv);
                    if ours
                        && r <= 1
                        && !po.is_null()
                        && let Some(k) = out[..nv].iter().position(|x| !x.is_finite())
                    {
                        {
                            tr.failure = Some(format!(
                                "fmi3GetFloat64({vrs:?}) returned {r} with a non-finite value {} at {k}",
                                out[k]
                            ));
                        }
                    }
                    (
                        format!("fmi3GetFloat64({cn}, {vrs:?} @ {pv:?}, nValues {nv}, {po:?})"),
                        r,
                        false,
                    )
                }
                9 | 10 => {
                    let (vrs, nv) = vrs3(u, t, &t.floats)?;
                    let mut vals = Vec::with_capacity(64);
                    for _ in 0..nv.min(64) {
                        vals.push(if u.ratio(1, 3)? { real(u)? } else { 0.0 });
                    }
                    vals.resize(64, 0.0);
                    let pv = ptr_or_null(u, &vrs)?;
                    let po = if nv > 64 {
                        std::ptr::null()
                    } else {
                        ptr_or_null(u, &vals)?
                    };
                    let r = (api.set_f64)(inst, pv, vrs.len(), po, nv);
                    (
                        format!("fmi3SetFloat64({cn}, {vrs:?}, nValues {nv})"),
                        r,
                        true,
                    )
                }
                11 => {
                    let (vrs, nv) = vrs3(u, t, &t.ints)?;
                    let mut out = vec![0i32; 64];
                    let r = if bool::arbitrary(u)? {
                        let po = if nv > 64 {
                            std::ptr::null_mut()
                        } else {
                            out.as_mut_ptr()
                        };
                        (api.get_i32)(inst, ptr_or_null(u, &vrs)?, vrs.len(), po, nv)
                    } else {
                        for x in out.iter_mut().take(nv.min(64)) {
                            *x = i32::arbitrary(u)?;
                        }
                        let po = if nv > 64 {
                            std::ptr::null()
                        } else {
                            out.as_ptr()
                        };
                        let r = (api.set_i32)(inst, ptr_or_null(u, &vrs)?, vrs.len(), po, nv);
                        is_set = true;
                        r
                    };
                    (
                        format!("fmi3Get/SetInt32({cn}, {vrs:?}, nValues {nv})"),
                        r,
                        is_set,
                    )
                }
                12 => {
                    let (vrs, nv) = vrs3(u, t, &t.bools)?;
                    let mut out = vec![false; 64];
                    let r = if bool::arbitrary(u)? {
                        let po = if nv > 64 {
                            std::ptr::null_mut()
                        } else {
                            out.as_mut_ptr()
                        };
                        (api.get_bool)(inst, ptr_or_null(u, &vrs)?, vrs.len(), po, nv)
                    } else {
                        for x in out.iter_mut().take(nv.min(64)) {
                            *x = bool::arbitrary(u)?;
                        }
                        let po = if nv > 64 {
                            std::ptr::null()
                        } else {
                            out.as_ptr()
                        };
                        let r = (api.set_bool)(inst, ptr_or_null(u, &vrs)?, vrs.len(), po, nv);
                        is_set = true;
                        r
                    };
                    (
                        format!("fmi3Get/SetBoolean({cn}, {vrs:?}, nValues {nv})"),
                        r,
                        is_set,
                    )
                }
                13 => {
                    let (vrs, nv) = vrs3(u, t, &t.strings)?;
                    let r = if bool::arbitrary(u)? {
                        let mut out: Vec<Fmi3String> = vec![std::ptr::null(); 64];
                        let po = if nv > 64 {
                            std::ptr::null_mut()
                        } else {
                            out.as_mut_ptr()
                        };
                        let r = (api.get_str)(inst, ptr_or_null(u, &vrs)?, vrs.len(), po, nv);
                        if r <= 1 && !po.is_null() {
                            for s in out.iter().take(nv) {
                                if !s.is_null() {
                                    let _ = std::ffi::CStr::from_ptr(*s).to_bytes().len();
                                }
                            }
                        }
                        r
                    } else {
                        let s = CString::new("fz").expect("no NUL");
                        let mut vals: Vec<Fmi3String> = vec![s.as_ptr(); 64];
                        if u.ratio(1, 4)? {
                            vals[0] = std::ptr::null();
                        }
                        let po = if nv > 64 {
                            std::ptr::null()
                        } else {
                            vals.as_ptr()
                        };
                        let r = (api.set_str)(inst, ptr_or_null(u, &vrs)?, vrs.len(), po, nv);
                        is_set = true;
                        r
                    };
                    (
                        format!("fmi3Get/SetString({cn}, {vrs:?}, nValues {nv})"),
                        r,
                        is_set,
                    )
                }
                14 => {
                    let (n, func) = api.untyped[u.choose_index(api.untyped.len())?];
                    let (vrs, nv) = vrs3(u, t, &t.floats)?;
                    let mut buf = [0u64; 64];
                    let r = func(
                        inst,
                        ptr_or_null(u, &vrs)?,
                        vrs.len(),
                        buf.as_mut_ptr().cast(),
                        nv.min(64),
                    );
                    (format!("{n}({cn}, {vrs:?})"), r, n.starts_with("fmi3Set"))
                }
                15 => {
                    let (n, func) = api.refused[u.choose_index(api.refused.len())?];
                    let r = func(inst, 0, 0, 0, 0, 0, 0, 0, 0);
                    // Get/SetBinary of no value reference is a valid call (no Binary variable).
                    if ours && r != 3 && r != 4 && !n.ends_with("Binary") {
                        tr.failure = Some(format!("{n} with NULL arguments returned {r}"));
                    }
                    (format!("{n}({cn}, NULL…)"), r, false)
                }
                16 => {
                    let mut s: Fmi3FmuState = std::ptr::null_mut();
                    let null_out = u.ratio(1, 10)?;
                    let r = (api.get_state)(
                        inst,
                        if null_out {
                            std::ptr::null_mut()
                        } else {
                            &mut s
                        },
                    );
                    if ours && r <= 1 && !s.is_null() {
                        states.push(s);
                    }
                    (format!("fmi3GetFMUState({cn})"), r, false)
                }
                17 => {
                    // SetFMUState: one of ours, a freed one, NULL, or a foreign pointer.
                    let s = match u.int_in_range(0..=3)? {
                        0 => std::ptr::null_mut(),
                        1 => fake as Fmi3FmuState,
                        _ => u.choose(&states).copied().unwrap_or(std::ptr::null_mut()),
                    };
                    let r = (api.set_state)(inst, s);
                    if ours && r <= 1 {
                        rule.terminated_by_error = false;
                        time = f64::NAN; // unknown until the next step or a read of `time`
                        let mut now = [0.0];
                        match (api.get_f64)(c, [0u32].as_ptr(), 1, now.as_mut_ptr(), 1) {
                            0 | 1 => time = now[0],
                            3 => rule.terminated_by_error = true,
                            _ => {}
                        }
                    }
                    (format!("fmi3SetFMUState({cn}, {s:?})"), r, false)
                }
                18 => {
                    // Serialize a held state, or deserialise bytes (ours, mutated, or none).
                    if !states.is_empty() && bool::arbitrary(u)? {
                        let s = states[u.choose_index(states.len())?];
                        let mut size = 0usize;
                        let r = (api.state_size)(inst, s, &mut size);
                        if ours && r <= 1 && size < (1 << 24) {
                            let short = u.ratio(1, 8)?;
                            let mut buf = vec![0u8; size];
                            let n = if short { size / 2 } else { size };
                            let r2 = (api.serialize)(inst, s, buf.as_mut_ptr(), n);
                            if r2 <= 1 {
                                if short && n < size {
                                    tr.failure = Some(format!(
                                        "fmi3SerializeFMUState accepted a {n}-byte buffer for {size} bytes"
                                    ));
                                }
                                serialized.push(buf);
                            }
                        }
                        (
                            format!("fmi3SerializedFMUStateSize/SerializeFMUState({cn})"),
                            r,
                            false,
                        )
                    } else {
                        let mut bytes = u.choose(&serialized).cloned().unwrap_or_default();
                        if !bytes.is_empty() && u.ratio(1, 2)? {
                            let k = u.choose_index(bytes.len())?;
                            bytes[k] ^= u8::arbitrary(u)?.max(1);
                        }
                        let mut s: Fmi3FmuState = std::ptr::null_mut();
                        let r = (api.deserialize)(inst, bytes.as_ptr(), bytes.len(), &mut s);
                        if ours && r <= 1 && !s.is_null() {
                            states.push(s);
                        }
                        (
                            format!("fmi3DeserializeFMUState({cn}, {} bytes)", bytes.len()),
                            r,
                            false,
                        )
                    }
                }
                _ => {
                    let k = if states.is_empty() {
                        0
                    } else {
                        u.choose_index(states.len())?
                    };
                    let mut s = states.get(k).copied().unwrap_or(std::ptr::null_mut());
                    let r = (api.free_state)(inst, &mut s);
                    if ours && r <= 1 && k < states.len() {
                        states.remove(k);
                    }
                    (format!("fmi3FreeFMUState({cn})"), r, false)
                }
            };
            tr.calls.push(format!("{what} -> {raw}"));
            if !(0..=4).contains(&raw) && tr.failure.is_none() {
                tr.failure = Some(format!("{what} returned {raw}, not an fmi3Status"));
            }
            if ours {
                rule.after(&mut tr, &what, raw, forbidden);
            }
        }
    }
    if u.ratio(1, 2).unwrap_or(true) {
        for mut s in states.drain(..) {
            // SAFETY: states of this live instance.
            unsafe { (api.free_state)(c, &mut s) };
        }
    }
    *fmi_calls += 1;
    // SAFETY: our instance, freed once; states left over are freed with it.
    unsafe { (api.free)(c) };
    tr.calls.push("fmi3FreeInstance(c)".into());
    Ok(tr)
}
