//! gridfmu's fuzz harness: what the libFuzzer targets of `fuzz_targets/` run (see ../README.md).
//!
//! - [`run_fmi`]: instantiate one of the loaded FMI 2.0 FMUs (sometimes wrongly) and issue up to
//!   40 calls among the 34 FMI functions, with hostile arguments, through the raw function
//!   pointers of the importer's `Api`; [`fmi3::run_fmi3`]: the same for FMI 3.0 and its 75
//!   functions. Invariants: every returned status is a valid status, every Real read back with
//!   OK/Warning is finite, FMI 3.0's Terminated-after-error rule; a broken one is a [`Trace`]
//!   failure, which the target turns into a panic (libFuzzer reports it as a crash).
//! - [`parse_state`], [`parse_case_text`], [`parse_design_text`], [`read_description`],
//!   [`open_archive`]: the parsers, as the FMUs and the importer call them;
//!   [`parse_psse_raw`], [`parse_psse_dyr`], [`parse_matpower_m`]: the readers of users' grids.
//!
//! The bytes decide everything: libFuzzer's input replays exactly (`cargo fuzz run T FILE`).

pub mod fmi3;

use std::ffi::{CString, c_char, c_int, c_void};
use std::path::{Path, PathBuf};
use std::sync::Arc;

use arbitrary::{Arbitrary, Unstructured};
use gridfmu_fmi::state::SavedState;
use gridfmu_fmi::types::*;
use gridfmu_fmi::variables::VarType;
use gridfmu_host::import::{Fmu, Instance, InstantiateOptions};

/// Where the FMI targets find the unpacked FMUs (`fmi2/<Name>/`, `fmi3/<Name>/`):
/// `$GRIDFMU_FUZZ_FMUS`, else `fuzz/target/fuzz-fmus` (where run.sh puts them).
pub fn fmu_dir() -> PathBuf {
    std::env::var_os("GRIDFMU_FUZZ_FMUS")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("target/fuzz-fmus"))
}

/// Turn a broken invariant into a panic, which libFuzzer reports as a crash with the input.
pub fn check(tr: arbitrary::Result<Trace>) {
    if let Ok(Trace {
        failure: Some(f),
        calls,
    }) = tr
    {
        panic!("{f}\ncall sequence:\n  {}", calls.join("\n  "));
    }
}

/// FNV-1a, the checksum of gridfmu's serialized FMU states (`gridfmu_fmi::state`).
pub fn fnv1a(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= b as u64;
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    h
}

// ------------------------------------------------------------------------- the FMU side ----

type FnDirDer = unsafe extern "C" fn(
    Fmi2Component,
    *const u32,
    usize,
    *const u32,
    usize,
    *const f64,
    *mut f64,
) -> c_int;
type FnSetInDer =
    unsafe extern "C" fn(Fmi2Component, *const u32, usize, *const c_int, *const f64) -> c_int;
type FnGetOutDer =
    unsafe extern "C" fn(Fmi2Component, *const u32, usize, *const c_int, *mut f64) -> c_int;
type FnStatus = unsafe extern "C" fn(Fmi2Component, c_int, *mut c_void) -> c_int;

/// A loaded FMU and what the fuzzer needs of it.
pub struct Target {
    fmu: Arc<Fmu>,
    reals: Vec<u32>,
    integers: Vec<u32>,
    booleans: Vec<u32>,
    strings: Vec<u32>,
    max_vr: u32,
    /// A real serialized state of a freshly initialised instance (seed for `state` inputs).
    state_seed: Vec<u8>,
}

/// The unpacked FMUs (folders holding a modelDescription.xml) in `dir`, sorted by name.
pub fn unpacked_fmus(dir: &Path) -> Result<Vec<PathBuf>, String> {
    let mut paths: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(|e| format!("{}: {e}", dir.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.join("modelDescription.xml").is_file())
        .collect();
    paths.sort();
    if paths.is_empty() {
        return Err(format!("no unpacked FMUs in {}", dir.display()));
    }
    Ok(paths)
}

/// Load the unpacked FMI 2.0 FMUs of `dir` (run.sh unpacks them: loading from a fixed folder
/// leaves nothing behind in the temp dir when libFuzzer exits without dropping statics).
pub fn load_targets(dir: &Path) -> Result<Vec<Target>, String> {
    let paths = unpacked_fmus(dir)?;
    let mut out = Vec::new();
    for p in paths {
        let fmu = Fmu::load_unpacked(&p).map_err(|e| e.to_string())?;
        let (mut reals, mut integers, mut booleans, mut strings) = (vec![], vec![], vec![], vec![]);
        let mut max_vr = 0;
        for v in fmu.variables() {
            max_vr = max_vr.max(v.value_reference);
            match v.ty {
                Some(VarType::Real) => reals.push(v.value_reference),
                Some(VarType::Integer) => integers.push(v.value_reference),
                Some(VarType::Boolean) => booleans.push(v.value_reference),
                Some(VarType::String) => strings.push(v.value_reference),
                None => {}
            }
        }
        let inst = Instance::new(&fmu, "seed", InstantiateOptions::default())
            .map_err(|e| e.to_string())?;
        inst.setup_experiment(0.0, None)
            .map_err(|e| e.to_string())?;
        inst.enter_initialization_mode()
            .map_err(|e| e.to_string())?;
        inst.exit_initialization_mode().map_err(|e| e.to_string())?;
        let state_seed = inst.serialize_state().map_err(|e| e.to_string())?;
        drop(inst);
        out.push(Target {
            fmu,
            reals,
            integers,
            booleans,
            strings,
            max_vr,
            state_seed,
        });
    }
    Ok(out)
}

#[derive(Arbitrary, Debug, Clone, Copy)]
enum RealKind {
    Normal(f64),
    Small(i8),
    Nan,
    Inf,
    NegInf,
    Huge,
    Tiny,
    Zero,
    NegZero,
}

pub(crate) fn real(u: &mut Unstructured) -> arbitrary::Result<f64> {
    Ok(match RealKind::arbitrary(u)? {
        RealKind::Normal(x) => x,
        RealKind::Small(k) => k as f64 * 0.125,
        RealKind::Nan => f64::NAN,
        RealKind::Inf => f64::INFINITY,
        RealKind::NegInf => f64::NEG_INFINITY,
        RealKind::Huge => {
            if bool::arbitrary(u)? {
                1e300
            } else {
                -f64::MAX
            }
        }
        RealKind::Tiny => {
            if bool::arbitrary(u)? {
                1e-300
            } else {
                f64::MIN_POSITIVE / 4.0
            }
        }
        RealKind::Zero => 0.0,
        RealKind::NegZero => -0.0,
    })
}

/// A communication step size: tiny, zero, negative, NaN, infinite, random or usual. Finite
/// steps longer than 2 s become 2 s: the FMUs accept any positive step, and the plant
/// integrates about 2 ms of wall time per simulated second (10 times that under ASan), so a
/// step of 1e6 s would hold one execution for hours and tests nothing a 2 s step does not.
pub(crate) fn step_size(u: &mut Unstructured) -> arbitrary::Result<f64> {
    let h = match u.int_in_range(0..=9)? {
        0 => 1e-300,
        1 => 0.0,
        2 => -0.01,
        3 => 1e6,
        4 => f64::NAN,
        5 => f64::INFINITY,
        6 => real(u)?,
        _ => [1e-3, 1e-2, 0.05, 1e-4][u.int_in_range(0..=3)? as usize],
    };
    Ok(if h.is_finite() && h > 2.0 { 2.0 } else { h })
}

/// One FMI execution: what was called, for the report of a failure.
pub struct Trace {
    /// The calls made, with their statuses.
    pub calls: Vec<String>,
    /// The first invariant broken, if any.
    pub failure: Option<String>,
}

impl Trace {
    fn status(&mut self, what: String, raw: c_int) -> bool {
        let ok = (0..=5).contains(&raw);
        self.calls.push(format!("{what} -> {raw}"));
        if !ok && self.failure.is_none() {
            self.failure = Some(format!("{what} returned {raw}, not an fmi2Status"));
        }
        ok
    }
    fn finite(&mut self, what: &str, raw: c_int, vrs: &[u32], vals: &[f64]) {
        if raw <= 1 && self.failure.is_none() {
            if let Some(k) = vals.iter().position(|x| !x.is_finite()) {
                self.failure = Some(format!(
                    "{what} returned {raw} with a non-finite value {} for vr {}",
                    vals[k], vrs[k]
                ));
            }
        }
    }
}

fn vr_list(u: &mut Unstructured, t: &Target, pool: &[u32]) -> arbitrary::Result<Vec<u32>> {
    let n = u.int_in_range(0..=8)?;
    let mut v = Vec::with_capacity(n);
    for _ in 0..n {
        v.push(match u.int_in_range(0..=9)? {
            0 => u32::MAX,
            1 => t.max_vr + 1 + u.int_in_range(0..=3)?,
            2 => u32::arbitrary(u)?,
            3 => *u
                .choose(&[t.reals.as_slice(), &t.integers, &t.booleans].concat())
                .unwrap_or(&0),
            _ => *u.choose(pool).unwrap_or(&0),
        });
    }
    Ok(v)
}

/// Pointer to the data of `v`, or NULL (sometimes, to test NULL arrays).
fn maybe_null<T>(u: &mut Unstructured, v: &[T]) -> arbitrary::Result<*const T> {
    Ok(if u.ratio(1, 10)? {
        std::ptr::null()
    } else {
        v.as_ptr()
    })
}

/// Length passed with an array: its true length, or (when the array pointer is NULL) anything.
fn len_for<T>(u: &mut Unstructured, p: *const T, v: &[T]) -> arbitrary::Result<usize> {
    Ok(if p.is_null() && u.ratio(1, 2)? {
        u.int_in_range(1..=4)?
    } else {
        v.len()
    })
}

/// One FMI 2.0 execution on one of `targets`.
pub fn run_fmi(
    u: &mut Unstructured,
    targets: &[Target],
    fmi_calls: &mut u64,
) -> arbitrary::Result<Trace> {
    let mut tr = Trace {
        calls: vec![],
        failure: None,
    };
    let t = &targets[u.choose_index(targets.len())?];
    let api = t.fmu.fmi2().expect("the harness fuzzes FMI 2.0 FMUs").api;
    let kind = u.int_in_range(0..=19)?;
    let good_guid = t.fmu.instantiation_token().to_string();
    let logging = u.ratio(1, 3)?;
    tr.calls
        .push(format!("FMU {} ({})", t.fmu.name(), t.fmu.path.display()));
    // Refusals through the raw Api: each must return NULL (or, if an instance comes back, it is
    // freed at once).
    if kind >= 16 {
        let name = CString::new(if kind == 16 { "" } else { "x" }).expect("no NUL");
        let guid = CString::new(if kind == 17 {
            "{not-the-guid}".to_string()
        } else {
            good_guid.clone()
        })
        .expect("no NUL");
        let uri = CString::new(t.fmu.resource_uri()).expect("no NUL");
        let ty = if kind == 18 {
            FMI2_MODEL_EXCHANGE
        } else if kind == 19 && u.ratio(1, 2)? {
            7
        } else {
            FMI2_CO_SIMULATION
        };
        let null_cb = Fmi2CallbackFunctions {
            logger: None,
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: std::ptr::null_mut(),
        };
        let cbp: *const Fmi2CallbackFunctions = if kind == 19 && u.ratio(1, 2)? {
            std::ptr::null()
        } else {
            &null_cb
        };
        let (np, gp, rp) = (
            if u.ratio(1, 8)? {
                std::ptr::null()
            } else {
                name.as_ptr()
            },
            if u.ratio(1, 8)? {
                std::ptr::null()
            } else {
                guid.as_ptr()
            },
            if u.ratio(1, 8)? {
                std::ptr::null()
            } else {
                uri.as_ptr()
            },
        );
        *fmi_calls += 1;
        // With a NULL logger the FMU has no way to tell; with a real one we go through Instance.
        let c = unsafe { (api.instantiate)(np, ty, gp, rp, cbp, 0, logging as c_int) };
        tr.calls.push(format!("fmi2Instantiate(kind {kind}, name {np:?}, guid {gp:?}, uri {rp:?}, callbacks {cbp:?}, type {ty}) -> {c:?}"));
        if !c.is_null() {
            tr.failure = Some("fmi2Instantiate accepted a wrong argument (NULL callbacks/logger, wrong type or NULL string)".into());
            unsafe { (api.free_instance)(c) };
        }
        return Ok(tr);
    }
    let (name, guid, ty) = match kind {
        0 => ("", good_guid.clone(), FMI2_CO_SIMULATION),
        1 => (
            "fz",
            "{00000000-0000-0000-0000-000000000000}".to_string(),
            FMI2_CO_SIMULATION,
        ),
        2 => ("fz", good_guid.clone(), FMI2_MODEL_EXCHANGE),
        _ => ("fz", good_guid.clone(), FMI2_CO_SIMULATION),
    };
    *fmi_calls += 1;
    let inst = match Instance::instantiate_as(
        &t.fmu,
        name,
        &guid,
        ty,
        InstantiateOptions {
            logging_on: logging,
            echo: false,
        },
    ) {
        Ok(i) => {
            tr.calls.push(format!(
                "fmi2Instantiate(name {name:?}, guid {guid}, type {ty}) -> instance"
            ));
            if kind <= 2 {
                tr.failure = Some(format!(
                    "fmi2Instantiate accepted a bad argument (case {kind})"
                ));
                return Ok(tr);
            }
            i
        }
        Err(_) => {
            tr.calls.push(format!(
                "fmi2Instantiate(name {name:?}, guid {guid}, type {ty}) -> NULL"
            ));
            if kind > 2 {
                tr.failure = Some("fmi2Instantiate refused a correct instantiation".into());
            }
            return Ok(tr);
        }
    };
    let comp = inst.raw();
    let mut zeroed = [0u64; 64];
    let fake = zeroed.as_mut_ptr() as Fmi2Component;
    let mut states: Vec<Fmi2FmuState> = Vec::new(); // live states handed out by this instance
    let mut serialized: Vec<Vec<u8>> = vec![t.state_seed.clone()];
    let mut time = 0.0f64;
    let n_calls = u.int_in_range(0..=40)?;
    let o = api.others;
    let dir_der: FnDirDer = unsafe { std::mem::transmute(o[0]) };
    let set_in_der: FnSetInDer = unsafe { std::mem::transmute(o[1]) };
    let get_out_der: FnGetOutDer = unsafe { std::mem::transmute(o[2]) };
    let get_status: FnStatus = unsafe { std::mem::transmute(o[3]) };
    let get_int_status: FnStatus = unsafe { std::mem::transmute(o[4]) };
    let get_str_status: FnStatus = unsafe { std::mem::transmute(o[5]) };
    for _ in 0..n_calls {
        if u.is_empty() || tr.failure.is_some() {
            break;
        }
        // The component: almost always ours, sometimes NULL or a zeroed stack buffer.
        let c = match u.int_in_range(0..=39)? {
            0 => std::ptr::null_mut(),
            1 => fake,
            _ => comp,
        };
        let cn = if c == comp {
            "c"
        } else if c.is_null() {
            "NULL"
        } else {
            "zeroed"
        };
        let f = u.int_in_range(0..=33)?;
        *fmi_calls += 1;
        unsafe {
            match f {
                0 => {
                    let p = (api.get_types_platform)();
                    tr.calls.push(format!("fmi2GetTypesPlatform() -> {p:?}"));
                    if p.is_null() {
                        tr.failure = Some("fmi2GetTypesPlatform returned NULL".into());
                    }
                }
                1 => {
                    let p = (api.get_version)();
                    tr.calls.push(format!("fmi2GetVersion() -> {p:?}"));
                    if p.is_null() {
                        tr.failure = Some("fmi2GetVersion returned NULL".into());
                    }
                }
                2 => {
                    let cats: Vec<CString> = (0..u.int_in_range(0..=3)?)
                        .map(|k| {
                            CString::new(
                                ["logAll", "logError", "nonsense", "logStatusWarning"][k % 4],
                            )
                            .expect("no NUL")
                        })
                        .collect();
                    let mut ptrs: Vec<Fmi2String> = cats.iter().map(|s| s.as_ptr()).collect();
                    if u.ratio(1, 6)? && !ptrs.is_empty() {
                        ptrs[0] = std::ptr::null();
                    }
                    let p = maybe_null(u, &ptrs)?;
                    let n = len_for(u, p, &ptrs)?;
                    let on = u.int_in_range(0..=2)? as c_int;
                    let r = (api.set_debug_logging)(c, on, n, p);
                    tr.status(format!("fmi2SetDebugLogging({cn}, {on}, {n}, {p:?})"), r);
                }
                3 => {
                    // A second instance alongside, freed at once.
                    let r = Instance::new(&t.fmu, "second", InstantiateOptions::default()).is_ok();
                    tr.calls.push(format!(
                        "fmi2Instantiate(second) -> {r} ; fmi2FreeInstance(second)"
                    ));
                    *fmi_calls += 1;
                }
                4 => {
                    // FreeInstance on something that is not ours (ours is freed at the end).
                    let x = if u.ratio(1, 2)? {
                        std::ptr::null_mut()
                    } else {
                        fake
                    };
                    (api.free_instance)(x);
                    tr.calls.push(format!(
                        "fmi2FreeInstance({})",
                        if x.is_null() { "NULL" } else { "zeroed" }
                    ));
                }
                5 => {
                    let (td, tol, start, sd, stop) = (
                        u.int_in_range(0..=1)? as c_int,
                        real(u)?,
                        if u.ratio(1, 2)? { 0.0 } else { real(u)? },
                        u.int_in_range(0..=2)? as c_int,
                        real(u)?,
                    );
                    let r = (api.setup_experiment)(c, td, tol, start, sd, stop);
                    if tr.status(
                        format!(
                            "fmi2SetupExperiment({cn}, {td}, {tol:e}, {start:e}, {sd}, {stop:e})"
                        ),
                        r,
                    ) && r <= 1
                        && c == comp
                    {
                        time = start;
                    }
                }
                6 => {
                    let r = (api.enter_initialization_mode)(c);
                    tr.status(format!("fmi2EnterInitializationMode({cn})"), r);
                }
                7 => {
                    let r = (api.exit_initialization_mode)(c);
                    tr.status(format!("fmi2ExitInitializationMode({cn})"), r);
                }
                8 => {
                    let r = (api.terminate)(c);
                    tr.status(format!("fmi2Terminate({cn})"), r);
                }
                9 => {
                    let r = (api.reset)(c);
                    if tr.status(format!("fmi2Reset({cn})"), r) && r <= 1 && c == comp {
                        time = 0.0;
                    }
                }
                10 => {
                    let vrs = vr_list(u, t, &t.reals)?;
                    let mut out = vec![0.0f64; vrs.len()];
                    let pv = maybe_null(u, &vrs)?;
                    let n = len_for(u, pv, &vrs)?;
                    let po = if u.ratio(1, 10)? {
                        std::ptr::null_mut()
                    } else {
                        out.as_mut_ptr()
                    };
                    let n = if po.is_null() { n } else { n.min(out.len()) };
                    let r = (api.get_real)(c, pv, n, po);
                    tr.status(
                        format!("fmi2GetReal({cn}, {vrs:?} @ {pv:?}, {n}, {po:?})"),
                        r,
                    );
                    if !pv.is_null() && !po.is_null() {
                        tr.finite("fmi2GetReal", r, &vrs[..n], &out[..n]);
                    }
                }
                11 | 12 => {
                    let pool = if f == 11 { &t.integers } else { &t.booleans };
                    let vrs = vr_list(u, t, pool)?;
                    let mut out = vec![0 as c_int; vrs.len()];
                    let pv = maybe_null(u, &vrs)?;
                    let n = len_for(u, pv, &vrs)?;
                    let po = if u.ratio(1, 10)? {
                        std::ptr::null_mut()
                    } else {
                        out.as_mut_ptr()
                    };
                    let n = if po.is_null() { n } else { n.min(out.len()) };
                    let r = if f == 11 {
                        (api.get_integer)(c, pv, n, po)
                    } else {
                        (api.get_boolean)(c, pv, n, po)
                    };
                    tr.status(
                        format!(
                            "fmi2Get{}({cn}, {vrs:?} @ {pv:?}, {n}, {po:?})",
                            if f == 11 { "Integer" } else { "Boolean" }
                        ),
                        r,
                    );
                }
                13 => {
                    let vrs = vr_list(u, t, &t.strings)?;
                    let mut out: Vec<Fmi2String> = vec![std::ptr::null(); vrs.len()];
                    let pv = maybe_null(u, &vrs)?;
                    let n = len_for(u, pv, &vrs)?;
                    let po = if u.ratio(1, 10)? {
                        std::ptr::null_mut()
                    } else {
                        out.as_mut_ptr()
                    };
                    let n = if po.is_null() { n } else { n.min(out.len()) };
                    let r = (api.get_string)(c, pv, n, po);
                    tr.status(format!("fmi2GetString({cn}, {vrs:?}, {n})"), r);
                    if r <= 1 && !po.is_null() && !pv.is_null() {
                        for s in &out[..n] {
                            if !s.is_null() {
                                let _ = std::ffi::CStr::from_ptr(*s).to_bytes().len();
                            }
                        }
                    }
                }
                14 => {
                    let vrs = vr_list(u, t, &t.reals)?;
                    let mut vals = Vec::with_capacity(vrs.len());
                    for _ in 0..vrs.len() {
                        vals.push(real(u)?);
                    }
                    let pv = maybe_null(u, &vrs)?;
                    let n = len_for(u, pv, &vrs)?;
                    let px = maybe_null(u, &vals)?;
                    let n = if px.is_null() || pv.is_null() {
                        n
                    } else {
                        n.min(vals.len())
                    };
                    let r = (api.set_real)(c, pv, n, px);
                    tr.status(format!("fmi2SetReal({cn}, {vrs:?}, {n}, {vals:?})"), r);
                }
                15 | 16 => {
                    let pool = if f == 15 { &t.integers } else { &t.booleans };
                    let vrs = vr_list(u, t, pool)?;
                    let mut vals = Vec::with_capacity(vrs.len());
                    for _ in 0..vrs.len() {
                        vals.push(match u.int_in_range(0..=4)? {
                            0 => c_int::MIN,
                            1 => c_int::MAX,
                            2 => -1,
                            3 => c_int::arbitrary(u)?,
                            _ => u.int_in_range(0..=2)?,
                        });
                    }
                    let pv = maybe_null(u, &vrs)?;
                    let n = len_for(u, pv, &vrs)?;
                    let px = maybe_null(u, &vals)?;
                    let n = if px.is_null() || pv.is_null() {
                        n
                    } else {
                        n.min(vals.len())
                    };
                    let r = if f == 15 {
                        (api.set_integer)(c, pv, n, px)
                    } else {
                        (api.set_boolean)(c, pv, n, px)
                    };
                    tr.status(
                        format!(
                            "fmi2Set{}({cn}, {vrs:?}, {n}, {vals:?})",
                            if f == 15 { "Integer" } else { "Boolean" }
                        ),
                        r,
                    );
                }
                17 => {
                    let vrs = vr_list(u, t, &t.strings)?;
                    let s = CString::new("fuzz %s %n").expect("no NUL");
                    let vals: Vec<Fmi2String> = vrs.iter().map(|_| s.as_ptr()).collect();
                    let pv = maybe_null(u, &vrs)?;
                    let n = len_for(u, pv, &vrs)?;
                    let px = maybe_null(u, &vals)?;
                    let n = if px.is_null() || pv.is_null() {
                        n
                    } else {
                        n.min(vals.len())
                    };
                    let r = (api.set_string)(c, pv, n, px);
                    tr.status(format!("fmi2SetString({cn}, {vrs:?}, {n})"), r);
                }
                18 => {
                    // Into a fresh slot, or over one of our live states (the FMU reuses it).
                    let reuse = !states.is_empty() && u.ratio(1, 3)?;
                    let k = if reuse {
                        u.choose_index(states.len())?
                    } else {
                        0
                    };
                    let mut slot: Fmi2FmuState = if reuse {
                        states[k]
                    } else {
                        std::ptr::null_mut()
                    };
                    let null_slot = u.ratio(1, 12)?;
                    let sp: *mut Fmi2FmuState = if null_slot {
                        std::ptr::null_mut()
                    } else {
                        &mut slot
                    };
                    let r = (api.get_fmu_state)(c, sp);
                    tr.status(
                        format!(
                            "fmi2GetFMUstate({cn}, {}) -> {slot:?}",
                            if null_slot { "NULL" } else { "&slot" }
                        ),
                        r,
                    );
                    if r <= 1 && c == comp && !null_slot && !slot.is_null() {
                        if reuse {
                            states[k] = slot
                        } else if states.len() < 8 {
                            states.push(slot)
                        } else {
                            let rf = (api.free_fmu_state)(comp, &mut slot);
                            tr.status("fmi2FreeFMUstate(c, &slot) [cap]".into(), rf);
                        }
                    }
                }
                19 | 21 | 22 => {
                    let (s, sn) = if !states.is_empty() && !u.ratio(1, 5)? {
                        let k = u.choose_index(states.len())?;
                        (states[k], format!("state#{k}"))
                    } else {
                        (std::ptr::null_mut(), "NULL".to_string())
                    };
                    match f {
                        19 => {
                            let r = (api.set_fmu_state)(c, s);
                            tr.status(format!("fmi2SetFMUstate({cn}, {sn})"), r);
                        }
                        21 => {
                            let mut size = 0usize;
                            let sp: *mut usize = if u.ratio(1, 10)? {
                                std::ptr::null_mut()
                            } else {
                                &mut size
                            };
                            let r = (api.serialized_fmu_state_size)(c, s, sp);
                            tr.status(
                                format!(
                                    "fmi2SerializedFMUstateSize({cn}, {sn}, {sp:?}) size {size}"
                                ),
                                r,
                            );
                        }
                        _ => {
                            let mut size = 0usize;
                            let _ = (api.serialized_fmu_state_size)(comp, s, &mut size);
                            let want = match u.int_in_range(0..=3)? {
                                0 => size.saturating_sub(1),
                                1 => 0,
                                _ => size,
                            };
                            let mut buf = vec![0u8; want];
                            let bp: *mut c_char = if u.ratio(1, 10)? {
                                std::ptr::null_mut()
                            } else {
                                buf.as_mut_ptr() as *mut c_char
                            };
                            let r = (api.serialize_fmu_state)(c, s, bp, want);
                            tr.status(format!("fmi2SerializeFMUstate({cn}, {sn}, {bp:?}, {want}) (size {size})"), r);
                            if r <= 1 && want == size && size > 0 && serialized.len() < 8 {
                                serialized.push(buf);
                            }
                        }
                    }
                }
                20 => {
                    if !states.is_empty() && !u.ratio(1, 6)? {
                        let k = u.choose_index(states.len())?;
                        let mut slot = states[k];
                        let r = (api.free_fmu_state)(c, &mut slot);
                        tr.status(format!("fmi2FreeFMUstate({cn}, &state#{k})"), r);
                        if c == comp && r <= 1 {
                            if !slot.is_null() && tr.failure.is_none() {
                                tr.failure = Some(
                                    "fmi2FreeFMUstate returned OK but did not set the slot to NULL"
                                        .into(),
                                );
                            }
                            states.swap_remove(k);
                        }
                    } else {
                        let mut slot: Fmi2FmuState = std::ptr::null_mut();
                        let sp: *mut Fmi2FmuState = if u.ratio(1, 2)? {
                            std::ptr::null_mut()
                        } else {
                            &mut slot
                        };
                        let r = (api.free_fmu_state)(c, sp);
                        tr.status(
                            format!(
                                "fmi2FreeFMUstate({cn}, {})",
                                if sp.is_null() { "NULL" } else { "&NULL" }
                            ),
                            r,
                        );
                    }
                }
                23 => {
                    // Random, mutated or real serialized bytes.
                    let mut bytes = match u.int_in_range(0..=3)? {
                        0 => Vec::<u8>::arbitrary(u)?,
                        _ => serialized[u.choose_index(serialized.len())?].clone(),
                    };
                    mutate_state(u, &mut bytes)?;
                    let mut slot: Fmi2FmuState = std::ptr::null_mut();
                    let bp: *const c_char = if u.ratio(1, 12)? {
                        std::ptr::null()
                    } else {
                        bytes.as_ptr() as *const c_char
                    };
                    let r = (api.deserialize_fmu_state)(c, bp, bytes.len(), &mut slot);
                    tr.status(
                        format!(
                            "fmi2DeSerializeFMUstate({cn}, {} bytes @ {bp:?}) -> {slot:?}",
                            bytes.len()
                        ),
                        r,
                    );
                    if r <= 1 && c == comp && !slot.is_null() {
                        if u.ratio(1, 2)? {
                            let rs = (api.set_fmu_state)(comp, slot);
                            tr.status("fmi2SetFMUstate(c, deserialized)".into(), rs);
                        }
                        if states.len() < 8 {
                            states.push(slot)
                        } else {
                            let rf = (api.free_fmu_state)(comp, &mut slot);
                            tr.status("fmi2FreeFMUstate(c, &deserialized)".into(), rf);
                        }
                    }
                }
                24 => {
                    let cont = u.ratio(3, 4)?;
                    let t0 = if cont {
                        time
                    } else {
                        match u.int_in_range(0..=3)? {
                            0 => time + 1e-3,
                            1 => f64::NAN,
                            2 => -1.0,
                            _ => real(u)?,
                        }
                    };
                    let h = step_size(u)?;
                    let np = u.int_in_range(0..=1)? as c_int;
                    let r = (api.do_step)(c, t0, h, np);
                    tr.status(format!("fmi2DoStep({cn}, {t0:e}, {h:e}, {np})"), r);
                    if c == comp && r <= 1 {
                        time = t0 + h;
                    }
                }
                25 => {
                    let r = (api.cancel_step)(c);
                    tr.status(format!("fmi2CancelStep({cn})"), r);
                }
                26 => {
                    let k = u.int_in_range(-1..=4)?;
                    let mut v = 0.0f64;
                    let vp: *mut f64 = if u.ratio(1, 8)? {
                        std::ptr::null_mut()
                    } else {
                        &mut v
                    };
                    let r = (api.get_real_status)(c, k, vp);
                    tr.status(format!("fmi2GetRealStatus({cn}, {k}, {vp:?}) -> {v}"), r);
                    if !vp.is_null() {
                        tr.finite("fmi2GetRealStatus", r, &[0], &[v]);
                    }
                }
                27 => {
                    let k = u.int_in_range(-1..=4)?;
                    let mut v: c_int = 0;
                    let vp: *mut c_int = if u.ratio(1, 8)? {
                        std::ptr::null_mut()
                    } else {
                        &mut v
                    };
                    let r = (api.get_boolean_status)(c, k, vp);
                    tr.status(format!("fmi2GetBooleanStatus({cn}, {k}, {vp:?}) -> {v}"), r);
                }
                28 => {
                    let a = vr_list(u, t, &t.reals)?;
                    let b = vr_list(u, t, &t.reals)?;
                    let dv = vec![1.0f64; a.len()];
                    let mut dz = vec![0.0f64; b.len()];
                    let (pa, pb) = (maybe_null(u, &a)?, maybe_null(u, &b)?);
                    let r = dir_der(c, pa, a.len(), pb, b.len(), dv.as_ptr(), dz.as_mut_ptr());
                    tr.status(
                        format!("fmi2GetDirectionalDerivative({cn}, {a:?}, {b:?})"),
                        r,
                    );
                }
                29 | 30 => {
                    let vrs = vr_list(u, t, &t.reals)?;
                    let order = vec![1 as c_int; vrs.len()];
                    let mut vals = vec![0.0f64; vrs.len()];
                    let pv = maybe_null(u, &vrs)?;
                    let r = if f == 29 {
                        set_in_der(c, pv, vrs.len(), order.as_ptr(), vals.as_ptr())
                    } else {
                        get_out_der(c, pv, vrs.len(), order.as_ptr(), vals.as_mut_ptr())
                    };
                    tr.status(
                        format!(
                            "fmi2{}({cn}, {vrs:?})",
                            if f == 29 {
                                "SetRealInputDerivatives"
                            } else {
                                "GetRealOutputDerivatives"
                            }
                        ),
                        r,
                    );
                }
                _ => {
                    // GetStatus / GetIntegerStatus / GetStringStatus: out-parameter big enough for any.
                    let k = u.int_in_range(-1..=4)?;
                    let mut v = [0u64; 2];
                    let vp: *mut c_void = if u.ratio(1, 8)? {
                        std::ptr::null_mut()
                    } else {
                        v.as_mut_ptr() as *mut c_void
                    };
                    let (nm, func) = match f {
                        31 => ("GetStatus", get_status),
                        32 => ("GetIntegerStatus", get_int_status),
                        _ => ("GetStringStatus", get_str_status),
                    };
                    let r = func(c, k, vp);
                    tr.status(format!("fmi2{nm}({cn}, {k}, {vp:?})"), r);
                }
            }
        }
    }
    // Free what is left: sometimes the states first, sometimes leave them to FreeInstance.
    if u.ratio(1, 2).unwrap_or(true) {
        for mut s in states.drain(..) {
            let r = unsafe { (api.free_fmu_state)(comp, &mut s) };
            tr.status("fmi2FreeFMUstate(c, &state) [cleanup]".into(), r);
        }
    }
    *fmi_calls += 1;
    tr.calls.push("fmi2FreeInstance(c)".into());
    drop(inst);
    Ok(tr)
}

/// Byte-level mutations of a serialized state; sometimes the checksum is recomputed so that the
/// parser gets past it.
fn mutate_state(u: &mut Unstructured, b: &mut Vec<u8>) -> arbitrary::Result<()> {
    for _ in 0..u.int_in_range(0..=4)? {
        if b.is_empty() {
            break;
        }
        let i = u.choose_index(b.len())?;
        match u.int_in_range(0..=5)? {
            0 => b[i] ^= 1 << u.int_in_range(0..=7)?,
            1 => b[i] = u8::arbitrary(u)?,
            2 => b.truncate(i),
            3 => {
                let x = u8::arbitrary(u)?;
                b.insert(i, x)
            }
            4 => {
                // A length field blown up: 8 bytes of 0xff or of a big number.
                let end = (i + 8).min(b.len());
                for k in i..end {
                    b[k] = if u.ratio(1, 2)? { 0xff } else { 0x7f };
                }
            }
            _ => {
                b.remove(i);
            }
        }
    }
    if b.len() >= 20 && u.ratio(1, 2)? {
        let n = b.len() - 8;
        let h = fnv1a(&b[..n]);
        b[n..].copy_from_slice(&h.to_le_bytes());
    }
    Ok(())
}

// ----------------------------------------------------------------------------- parsers ----

/// `SavedState::from_bytes` on `data`; when the first byte is odd, the rest gets a valid
/// checksum (the FNV-1a of all but its last 8 bytes), so that the parser gets past it.
pub fn parse_state(data: &[u8]) -> bool {
    let Some((&first, rest)) = data.split_first() else {
        return false;
    };
    let mut b = rest.to_vec();
    if first & 1 == 1 && b.len() >= 16 {
        let n = b.len() - 8;
        let h = fnv1a(&b[..n]);
        b[n..].copy_from_slice(&h.to_le_bytes());
    }
    SavedState::from_bytes(&b).is_ok()
}

/// A case file's text through `parse_case` and, if it parses, `Case::validate`.
pub fn parse_case_text(text: &str) -> bool {
    match gridfmu_models::power::case::parse_case(text, "fuzz") {
        Ok(c) => c.validate().is_ok(),
        Err(_) => false,
    }
}

/// A PSS/E `.raw` text through `power::import::raw::parse` and, if it parses, the network check.
pub fn parse_psse_raw(text: &str) -> bool {
    match gridfmu_models::power::import::raw::parse(text, "fuzz.raw") {
        Ok(c) => c.case.validate_network().is_ok(),
        Err(_) => false,
    }
}

/// A PSS/E `.dyr` text through `power::import::dyr::parse`.
pub fn parse_psse_dyr(text: &str) -> bool {
    gridfmu_models::power::import::dyr::parse(text, "fuzz.dyr").is_ok()
}

/// A MATPOWER `.m` text through `power::import::matpower::parse` and, if it parses, the network
/// check.
pub fn parse_matpower_m(text: &str) -> bool {
    match gridfmu_models::power::import::matpower::parse(text, "fuzz.m") {
        Ok(c) => c.case.validate_network().is_ok(),
        Err(_) => false,
    }
}

/// A design file's text through `DesignFile::from_json`.
pub fn parse_design_text(text: &str) -> bool {
    gridfmu_models::control::design_file::DesignFile::from_json(text).is_ok()
}

/// A modelDescription.xml's text, read as the importer reads it (either version).
pub fn read_description(xml: &str) -> bool {
    gridfmu_host::import::Description::read(xml).is_ok()
}

/// Limits of the archive target: small, so that an execution stays fast (the importer's defaults
/// are 2 GiB and 65 536 entries; the checks are the same code).
pub const ARCHIVE_LIMITS: gridfmu_fmi::package::ExtractLimits =
    gridfmu_fmi::package::ExtractLimits {
        max_total_bytes: 8 << 20,
        max_entries: 256,
    };

/// Bytes taken for a whole `.fmu` archive, as the importer takes one before it loads the binary:
/// unpacked into a fresh folder under `scratch` within [`ARCHIVE_LIMITS`], its
/// modelDescription.xml read ([`read_description`]), and the same file read straight from the
/// archive as the SSP writer does (`ssp::read_model_description`). Returns an error when a file
/// was written outside the extraction folder (the invariant), else whether it was accepted.
pub fn open_archive(data: &[u8], scratch: &Path) -> Result<bool, String> {
    let n = ARCHIVE_COUNTER.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let work = scratch.join(format!("a{}-{n}", std::process::id()));
    let _ = std::fs::remove_dir_all(&work);
    let dir = work.join("x");
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let archive = work.join("in.fmu");
    std::fs::write(&archive, data).map_err(|e| format!("{}: {e}", archive.display()))?;
    let mut ok = gridfmu_fmi::package::extract_zip_within(&archive, &dir, ARCHIVE_LIMITS).is_ok();
    if ok {
        ok = match std::fs::read_to_string(dir.join("modelDescription.xml")) {
            Ok(xml) => read_description(&xml),
            Err(_) => false,
        };
    }
    let _ = gridfmu_host::ssp::read_model_description(&archive);
    // Nothing but the archive and the extraction folder may be in `work`.
    let mut extra: Vec<String> = std::fs::read_dir(&work)
        .map_err(|e| e.to_string())?
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n != "x" && n != "in.fmu")
        .collect();
    extra.sort();
    let _ = std::fs::remove_dir_all(&work);
    if extra.is_empty() {
        Ok(ok)
    } else {
        Err(format!(
            "the archive wrote outside its extraction folder: {extra:?}"
        ))
    }
}

static ARCHIVE_COUNTER: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);

// ---------------------------------------------------------------------- the ASan self-test ----

/// Proof that ASan watches the FMU library: lie to fmi2SerializeFMUstate about the size of the
/// buffer (a host bug); under ASan this dies with a heap-buffer-overflow report inside the FMU.
pub fn asan_selftest(t: &Target) -> String {
    let inst = match Instance::new(&t.fmu, "selftest", InstantiateOptions::default()) {
        Ok(i) => i,
        Err(e) => return format!("selftest: cannot instantiate: {e}"),
    };
    let Some(api) = t.fmu.fmi2().map(|f| f.api) else {
        return "selftest: not an FMI 2.0 FMU".into();
    };
    let mut s: Fmi2FmuState = std::ptr::null_mut();
    let mut size = 0usize;
    // SAFETY: deliberately wrong (a buffer half the size passed); ASan must stop the process.
    unsafe {
        (api.get_fmu_state)(inst.raw(), &mut s);
        (api.serialized_fmu_state_size)(inst.raw(), s, &mut size);
        let mut buf = vec![0u8; size / 2];
        let r = (api.serialize_fmu_state)(inst.raw(), s, buf.as_mut_ptr() as *mut c_char, size);
        (api.free_fmu_state)(inst.raw(), &mut s);
        format!(
            "selftest NOT caught (status {r}, {size} bytes into a {}-byte buffer): no ASan?",
            buf.len()
        )
    }
}
