//! `fuzz-calls`: a deterministic, coverage-less fuzz driver of gridfmu's FMUs and parsers that
//! runs on the stable toolchain (see ../README.md). Every execution is a byte string (from a
//! seeded splitmix64 generator, or a mutated seed-corpus file) read through
//! `arbitrary::Unstructured`; the same bytes always replay the same execution (`--replay FILE`).
//!
//! Targets (chosen by the first bytes of the input):
//! - `fmi`: instantiate one of the loaded FMUs (sometimes wrongly) and issue up to 40 random
//!   calls among the 34 FMI functions through the raw function pointers of the importer's `Api`;
//! - `state`: bytes into `SavedState::from_bytes` (mutations of real serialized states, with and
//!   without a recomputed checksum);
//! - `design`: mutations of data/designs/test-diagonal-7.json into `DesignFile::from_json`;
//! - `case`: mutations of data/cases/ne39-pai.toml into `parse_case`;
//! - `fmi3`: the FMI 3.0 FMUs of `--fmu-dir`'s `fmi3/` folder, called through their FMI 3.0
//!   symbols ([`fmi3`]).
//!
//! Invariants: no abort (the in-flight input is written to `crashes/inflight.bin` before each
//! execution, so a dying process leaves its reproducer), every returned status is a valid
//! fmi2Status, every Real read back with fmi2OK/fmi2Warning is finite, parsers return Ok or Err
//! and never panic.

mod fmi3;

use std::ffi::{CString, c_char, c_int, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::{Path, PathBuf};
use std::sync::Arc;

use arbitrary::{Arbitrary, Unstructured};
use gridfmu_fmi::state::SavedState;
use gridfmu_fmi::types::*;
use gridfmu_fmi::variables::VarType;
use gridfmu_host::import::{Fmu, Instance, InstantiateOptions};
use gridfmu_models::control::design_file::DesignFile;
use gridfmu_models::power::case::parse_case;

// ---------------------------------------------------------------- deterministic generator ----

struct SplitMix(u64);
impl SplitMix {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    fn bytes(&mut self, n: usize) -> Vec<u8> {
        (0..n).map(|_| self.next() as u8).collect()
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

fn fnv1a(bytes: &[u8]) -> u64 {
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
struct Target {
    fmu: Arc<Fmu>,
    reals: Vec<u32>,
    integers: Vec<u32>,
    booleans: Vec<u32>,
    strings: Vec<u32>,
    max_vr: u32,
    /// A real serialized state of a freshly initialised instance (seed for `state` inputs).
    state_seed: Vec<u8>,
}

fn load_targets(dir: &Path) -> Result<Vec<Target>, String> {
    let mut paths: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(|e| format!("--fmu-dir {}: {e}", dir.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "fmu"))
        .collect();
    paths.sort();
    if paths.is_empty() {
        return Err(format!("no .fmu files in {}", dir.display()));
    }
    let mut out = Vec::new();
    for p in paths {
        let fmu = Fmu::load(&p).map_err(|e| e.to_string())?;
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

fn real(u: &mut Unstructured) -> arbitrary::Result<f64> {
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
fn step_size(u: &mut Unstructured) -> arbitrary::Result<f64> {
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
struct Trace {
    calls: Vec<String>,
    failure: Option<String>,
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

fn run_fmi(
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

fn mutate_text(u: &mut Unstructured, text: &str, is_toml: bool) -> arbitrary::Result<String> {
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    for _ in 0..u.int_in_range(1..=6)? {
        if lines.is_empty() {
            break;
        }
        let i = u.choose_index(lines.len())?;
        match u.int_in_range(0..=7)? {
            0 => {
                lines.remove(i);
            }
            1 => {
                // Replace one number of the line.
                let l = &lines[i];
                let starts: Vec<usize> = l
                    .char_indices()
                    .filter(|(k, ch)| {
                        (ch.is_ascii_digit() || *ch == '-')
                            && (*k == 0
                                || !l.as_bytes()[k - 1].is_ascii_alphanumeric()
                                    && l.as_bytes()[k - 1] != b'.')
                    })
                    .map(|(k, _)| k)
                    .collect();
                if let Some(&s) = u.choose(&starts).ok() {
                    let e = l[s + 1..]
                        .find(|ch: char| {
                            !(ch.is_ascii_digit()
                                || ch == '.'
                                || ch == 'e'
                                || ch == 'E'
                                || ch == '-'
                                || ch == '+')
                        })
                        .map_or(l.len(), |k| s + 1 + k);
                    let rep = *u.choose(if is_toml {
                        &[
                            "nan",
                            "-nan",
                            "inf",
                            "-inf",
                            "-1.0",
                            "1e308",
                            "-1e308",
                            "0",
                            "-0.0",
                            "1e-320",
                            "99999999999999999999",
                            "4294967296",
                            "-7",
                            "0.5",
                        ][..]
                    } else {
                        &[
                            "NaN",
                            "null",
                            "-1.0",
                            "1e308",
                            "-1e308",
                            "0",
                            "1e999",
                            "1e-320",
                            "99999999999999999999",
                            "-7",
                            "\"x\"",
                            "[]",
                            "{}",
                        ][..]
                    })?;
                    lines[i] = format!("{}{}{}", &l[..s], rep, &l[e..]);
                }
            }
            2 => {
                let l = lines[i].clone();
                let k = u.choose_index(lines.len())?;
                lines.insert(k, l);
            }
            3 => {
                // Duplicate a block (a section / a run of lines).
                let n = u.int_in_range(1..=20)?.min(lines.len() - i);
                let block: Vec<String> = lines[i..i + n].to_vec();
                let k = u.choose_index(lines.len())?;
                for (j, l) in block.into_iter().enumerate() {
                    lines.insert(k + j, l);
                }
            }
            4 => {
                let l = &mut lines[i];
                let cut = u.choose_index(l.len().max(1))?.min(l.len());
                while !l.is_char_boundary(cut.min(l.len())) {
                    l.pop();
                }
                l.truncate(cut.min(l.len()));
            }
            5 => {
                let n = u.int_in_range(1..=40)?.min(lines.len() - i);
                lines.drain(i..i + n);
            }
            6 => lines[i] = String::from_utf8_lossy(&Vec::<u8>::arbitrary(u)?).into_owned(),
            _ => {
                let j = u.choose_index(lines.len())?;
                lines.swap(i, j);
            }
        }
    }
    Ok(lines.join("\n"))
}

enum ParserInput {
    State(Vec<u8>),
    Design(String),
    Case(String),
}

fn parser_input(
    u: &mut Unstructured,
    data: &Data,
    targets: &[Target],
    which: u8,
) -> arbitrary::Result<ParserInput> {
    Ok(match which {
        0 => {
            let mut b = if targets.is_empty() || u.ratio(1, 4)? {
                Vec::<u8>::arbitrary(u)?
            } else {
                targets[u.choose_index(targets.len())?].state_seed.clone()
            };
            mutate_state(u, &mut b)?;
            ParserInput::State(b)
        }
        1 => ParserInput::Design(if u.ratio(1, 10)? {
            String::arbitrary(u)?
        } else {
            mutate_text(u, &data.design, false)?
        }),
        _ => ParserInput::Case(if u.ratio(1, 20)? {
            String::arbitrary(u)?
        } else {
            mutate_text(u, &data.case, true)?
        }),
    })
}

/// Run one parser input: `Ok` with a coarse signature of the outcome (for the corpus), `Err`
/// with the panic message if it panicked.
fn run_parser(p: &ParserInput) -> Result<String, String> {
    fn sig(prefix: &str, e: Option<String>) -> String {
        format!(
            "{prefix}:{}",
            e.map_or("ok".to_string(), |e| e
                .chars()
                .filter(|c| c.is_alphabetic() || *c == ' ')
                .take(24)
                .collect::<String>())
        )
    }
    catch_unwind(AssertUnwindSafe(|| match p {
        ParserInput::State(b) => sig(
            "state",
            SavedState::from_bytes(b).err().map(|e| e.to_string()),
        ),
        ParserInput::Design(s) => sig(
            "design",
            DesignFile::from_json(s).err().map(|e| e.to_string()),
        ),
        ParserInput::Case(s) => match parse_case(s, "fuzz") {
            Ok(c) => sig("case-valid", c.validate().err().map(|e| e.to_string())),
            Err(e) => sig("case", Some(e.to_string())),
        },
    }))
    .map_err(|e| {
        e.downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| e.downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "panic".into())
    })
}

struct Data {
    design: String,
    case: String,
}

// -------------------------------------------------------------------------------- driver ----

struct Stats {
    execs: u64,
    fmi_calls: u64,
    parser_inputs: u64,
    failures: u64,
}

/// Execute one input (the whole input is the execution: replaying it repeats it). Outcome
/// signatures (function and status of every FMI call, parser result kinds) go into `sigs`.
fn execute(
    input: &[u8],
    targets: &[Target],
    targets3: &[fmi3::Target3],
    data: &Data,
    st: &mut Stats,
    sigs: &mut Vec<String>,
) -> Option<String> {
    let mut u = Unstructured::new(input);
    let sel = u.int_in_range(0u8..=9).unwrap_or(0);
    st.execs += 1;
    if sel < 6 && !targets.is_empty() {
        // Two in six FMI executions go to the FMI 3.0 FMUs, where there are any.
        let run = if sel >= 4 && !targets3.is_empty() {
            fmi3::run_fmi3(&mut u, targets3, &mut st.fmi_calls)
        } else {
            run_fmi(&mut u, targets, &mut st.fmi_calls)
        };
        match run {
            Ok(tr) => {
                for c in &tr.calls {
                    let f = c.split('(').next().unwrap_or("");
                    let r = c.rsplit("-> ").next().unwrap_or("");
                    let r = if r.len() <= 2 {
                        r
                    } else if r.starts_with("0x0") || r == "NULL" {
                        "null"
                    } else {
                        "ptr"
                    };
                    sigs.push(format!("{f}->{r}"));
                }
                tr.failure
                    .map(|f| format!("{f}\ncall sequence:\n  {}", tr.calls.join("\n  ")))
            }
            Err(_) => None,
        }
    } else {
        let which = (sel % 3) as u8;
        let p = parser_input(&mut u, data, targets, which).ok()?;
        st.parser_inputs += 1;
        let r = run_parser(&p);
        if let Ok(sg) = &r {
            sigs.push(sg.clone())
        }
        r.err().map(|m| {
            let what = match p {
                ParserInput::State(_) => "SavedState::from_bytes",
                ParserInput::Design(_) => "DesignFile::from_json",
                ParserInput::Case(_) => "parse_case",
            };
            format!("{what} panicked: {m}")
        })
    }
}

fn usage() -> ! {
    eprintln!(
        "usage: fuzz-calls [--execs N] [--seed S] [--fmu-dir DIR] [--corpus DIR] [--crashes DIR] [--data DIR] [--replay FILE] [--save-corpus DIR] [--asan-selftest]"
    );
    std::process::exit(2)
}

fn main() {
    let here = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let mut execs: u64 = 2000;
    let mut seed: u64 = 1;
    let mut fmu_dir: Option<PathBuf> = None;
    let mut corpus = here.join("corpus");
    let mut crashes = here.join("crashes");
    let mut data_dir = here.join("../data");
    let mut replay: Option<PathBuf> = None;
    let mut save_corpus: Option<PathBuf> = None;
    let mut selftest = false;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut val = || args.next().unwrap_or_else(|| usage());
        match a.as_str() {
            "--execs" => execs = val().parse().unwrap_or_else(|_| usage()),
            "--seed" => seed = val().parse().unwrap_or_else(|_| usage()),
            "--fmu-dir" => fmu_dir = Some(val().into()),
            "--corpus" => corpus = val().into(),
            "--crashes" => crashes = val().into(),
            "--data" => data_dir = val().into(),
            "--replay" => replay = Some(val().into()),
            "--save-corpus" => save_corpus = Some(val().into()),
            "--asan-selftest" => selftest = true,
            _ => usage(),
        }
    }
    let read = |p: PathBuf| {
        std::fs::read_to_string(&p).unwrap_or_else(|e| {
            eprintln!("fuzz: {}: {e}", p.display());
            std::process::exit(2)
        })
    };
    let data = Data {
        design: read(data_dir.join("designs/test-diagonal-7.json")),
        case: read(data_dir.join("cases/ne39-pai.toml")),
    };
    let targets = match &fmu_dir {
        Some(d) => load_targets(d).unwrap_or_else(|e| {
            eprintln!("fuzz: {e}");
            std::process::exit(2)
        }),
        None => {
            eprintln!("fuzz: no --fmu-dir: fuzzing the parsers only");
            vec![]
        }
    };
    let targets3 = match &fmu_dir {
        Some(d) => fmi3::load_targets3(&d.join("fmi3")).unwrap_or_else(|e| {
            eprintln!("fuzz: {e}");
            std::process::exit(2)
        }),
        None => vec![],
    };
    if selftest {
        // Proof that ASan watches the FMU library: lie to fmi2SerializeFMUstate about the size of
        // the buffer (a host bug); under ASan this must die with a heap-buffer-overflow report.
        let t = targets.first().unwrap_or_else(|| {
            eprintln!("fuzz: --asan-selftest needs --fmu-dir");
            std::process::exit(2)
        });
        let inst =
            Instance::new(&t.fmu, "selftest", InstantiateOptions::default()).expect("instantiate");
        let api = t.fmu.fmi2().expect("the harness fuzzes FMI 2.0 FMUs").api;
        let mut s: Fmi2FmuState = std::ptr::null_mut();
        let mut size = 0usize;
        unsafe {
            (api.get_fmu_state)(inst.raw(), &mut s);
            (api.serialized_fmu_state_size)(inst.raw(), s, &mut size);
            let mut buf = vec![0u8; size / 2];
            let r = (api.serialize_fmu_state)(inst.raw(), s, buf.as_mut_ptr() as *mut c_char, size);
            println!(
                "fuzz: selftest NOT caught (status {r}, {} bytes into a {}-byte buffer): no ASan?",
                size,
                buf.len()
            );
            (api.free_fmu_state)(inst.raw(), &mut s);
        }
        std::process::exit(3);
    }
    let mut st = Stats {
        execs: 0,
        fmi_calls: 0,
        parser_inputs: 0,
        failures: 0,
    };

    if let Some(f) = replay {
        let input = std::fs::read(&f).unwrap_or_else(|e| {
            eprintln!("fuzz: {}: {e}", f.display());
            std::process::exit(2)
        });
        let r = execute(&input, &targets, &targets3, &data, &mut st, &mut Vec::new());
        match r {
            Some(m) => {
                println!("replay {}: FAILURE\n{m}", f.display());
                std::process::exit(1)
            }
            None => {
                println!(
                    "replay {}: ok ({} FMI calls, {} parser inputs)",
                    f.display(),
                    st.fmi_calls,
                    st.parser_inputs
                );
                return;
            }
        }
    }

    let mut seeds: Vec<Vec<u8>> = std::fs::read_dir(&corpus)
        .map(|rd| {
            let mut v: Vec<PathBuf> = rd
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| p.is_file())
                .collect();
            v.sort();
            v.into_iter()
                .filter_map(|p| std::fs::read(p).ok())
                .collect()
        })
        .unwrap_or_default();
    seeds.retain(|s| !s.is_empty());
    let _ = std::fs::create_dir_all(&crashes);
    let inflight = crashes.join("inflight.bin");
    let mut rng = SplitMix(seed);
    let start = std::time::Instant::now();
    // Seed-corpus files first, as they are (regressions), then generated and mutated inputs.
    let total = execs.max(seeds.len() as u64);
    let n_seeds = seeds.len();
    let mut pool = seeds.clone();
    let mut seen = std::collections::HashSet::new();
    if let Some(d) = &save_corpus {
        let _ = std::fs::create_dir_all(d);
    }
    for k in 0..total {
        let input: Vec<u8> = if (k as usize) < seeds.len() {
            seeds[k as usize].clone()
        } else if !pool.is_empty() && rng.below(2) == 0 {
            let mut b = pool[rng.below(pool.len())].clone();
            for _ in 0..1 + rng.below(8) {
                let i = rng.below(b.len());
                b[i] = rng.next() as u8;
            }
            let extra = rng.below(64);
            b.extend(rng.bytes(extra));
            b
        } else {
            let n = 64 + rng.below(2048);
            rng.bytes(n)
        };
        let _ = std::fs::write(&inflight, &input);
        let mut sigs = Vec::new();
        let res = execute(&input, &targets, &targets3, &data, &mut st, &mut sigs);
        // Coverage-less feedback: an input that produced an outcome never seen before (a function
        // returning a status it had not returned, a new parser error kind) joins the corpus.
        let mut new = false;
        for sg in sigs {
            new |= seen.insert(sg);
        }
        if new && res.is_none() && (k as usize) >= n_seeds && pool.len() < 400 {
            if let Some(d) = &save_corpus {
                let _ = std::fs::write(d.join(format!("{:016x}", fnv1a(&input))), &input);
            }
            pool.push(input.clone());
        }
        if let Some(msg) = res {
            st.failures += 1;
            let name = format!("crash-{:016x}.bin", fnv1a(&input));
            let path = crashes.join(&name);
            let _ = std::fs::write(&path, &input);
            let _ = std::fs::write(crashes.join(format!("{name}.txt")), &msg);
            eprintln!("fuzz: FAILURE in execution {k}: {msg}");
            eprintln!(
                "fuzz: saved {}; replay with: fuzz-calls --replay {} {}",
                path.display(),
                path.display(),
                fmu_dir
                    .as_ref()
                    .map(|d| format!("--fmu-dir {}", d.display()))
                    .unwrap_or_default()
            );
        }
    }
    let _ = std::fs::remove_file(&inflight);
    println!(
        "fuzz: {} executions, {} FMI calls, {} parser inputs, corpus of {} saved inputs, {} failures ({:.1} s, {} FMI 2.0 + {} FMI 3.0 FMUs, seed {seed}, {} seed files, {} distinct outcomes)",
        st.execs,
        st.fmi_calls,
        st.parser_inputs,
        pool.len(),
        st.failures,
        start.elapsed().as_secs_f64(),
        targets.len(),
        targets3.len(),
        n_seeds,
        seen.len()
    );
    if st.failures > 0 {
        std::process::exit(1);
    }
}
