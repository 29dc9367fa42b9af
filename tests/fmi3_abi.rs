//! The FMI 3.0 functions of the real shared library, called as an FMI 3.0 host calls them (the
//! symbols of an exported FMI 3.0 FMU's binary, loaded with libloading): the co-simulation
//! sequence, value references of FMI 3.0 (`time` = 0, unique across types), misuse answered
//! with fmi3Error and a message naming the fmi3 function, after which the instance is
//! Terminated), array variables, and the plant's loss of synchronism ending a step with
//! terminateSimulation (an early return where allowed).

use crate::common;

use std::ffi::{CStr, CString, c_char, c_void};
use std::path::{Path, PathBuf};
use std::ptr::{null, null_mut};
use std::sync::Mutex;

use gridfmu::fmi::fmi3::description::{TIME_VR, value_reference};
use gridfmu::fmi::instance::FmiVersion;
use gridfmu::fmus::{self, FmuConfig};
use gridfmu::power::disturbance::Scenario;
use gridfmu::power::plant::config::Configuration;

use gridfmu::fmi::types::fmi3_fn::{
    DoStep, EnterInitializationMode as EnterInit, FreeInstance as Free, GetFloat64 as GetF64,
    InstantiateCoSimulation as Instantiate, SetFloat64 as SetF64, SetInt32 as SetI32, Unary,
};

const OK: i32 = 0;
const DISCARD: i32 = 2;
const ERROR: i32 = 3;

/// Messages the FMUs logged, tagged with the environment pointer of their instance.
static LOG: Mutex<Vec<(usize, i32, String)>> = Mutex::new(Vec::new());

unsafe extern "C" fn log(env: *mut c_void, status: i32, _cat: *const c_char, msg: *const c_char) {
    // SAFETY: the FMU passes a NUL-terminated message.
    let m = unsafe { CStr::from_ptr(msg) }
        .to_string_lossy()
        .into_owned();
    LOG.lock().unwrap().push((env as usize, status, m));
}

fn messages(env: usize) -> Vec<String> {
    LOG.lock()
        .unwrap()
        .iter()
        .filter(|(e, _, _)| *e == env)
        .map(|(_, _, m)| m.clone())
        .collect()
}

/// An FMI 3.0 FMU unpacked: its library, resources folder and instantiation token.
struct Unpacked {
    lib: libloading::Library,
    resources: CString,
    token: CString,
    xml: String,
}

fn unpack(fmu: &Path, tag: &str) -> Unpacked {
    let dir = common::temp_dir(tag);
    gridfmu::fmi::package::extract_zip(fmu, &dir).unwrap();
    let xml = std::fs::read_to_string(dir.join("modelDescription.xml")).unwrap();
    let token = xml
        .split("instantiationToken=\"")
        .nth(1)
        .and_then(|s| s.split('"').next())
        .unwrap()
        .to_string();
    let id = fmu.file_stem().unwrap().to_string_lossy().into_owned();
    let so: PathBuf = dir.join(format!("binaries/x86_64-linux/{id}.so"));
    // SAFETY: loading the FMU's own library, as an importer does.
    let lib = unsafe { libloading::Library::new(&so) }.unwrap();
    let mut res = dir.join("resources").display().to_string();
    res.push('/');
    Unpacked {
        lib,
        resources: CString::new(res).unwrap(),
        token: CString::new(token).unwrap(),
        xml,
    }
}

impl Unpacked {
    fn sym<T: Copy>(&self, name: &str) -> T {
        // SAFETY: the symbol has the FMI 3.0 type the caller names.
        unsafe { *self.lib.get::<T>(format!("{name}\0").as_bytes()).unwrap() }
    }

    fn instantiate(&self, env: usize, token: &CStr, event_mode: bool) -> *mut c_void {
        self.instantiate_with(env, token, event_mode, false)
    }

    fn instantiate_with(
        &self,
        env: usize,
        token: &CStr,
        event_mode: bool,
        early_return_allowed: bool,
    ) -> *mut c_void {
        let f: Instantiate = self.sym("fmi3InstantiateCoSimulation");
        let name = CString::new("i3").unwrap();
        // SAFETY: FMI 3.0 arguments; the environment is a tag, never dereferenced by the FMU.
        unsafe {
            f(
                name.as_ptr(),
                token.as_ptr(),
                self.resources.as_ptr(),
                false,
                false,
                event_mode,
                early_return_allowed,
                null(),
                0,
                env as *mut c_void,
                Some(log),
                null(),
            )
        }
    }
}

fn export(cfg: &FmuConfig, tag: &str) -> PathBuf {
    fmus::export_as(
        FmiVersion::Fmi3,
        cfg,
        common::library(),
        &common::temp_dir(tag),
        "test",
    )
    .unwrap()
}

#[test]
fn the_controller_runs_the_fmi3_sequence_and_answers_misuse_in_fmi3_words() {
    let cfg = FmuConfig::RobustExcitation {
        design: Box::new(common::test_design()),
    };
    let u = unpack(&export(&cfg, "fmi3-ctrl"), "fmi3-ctrl-x");
    let table = cfg.bundle().unwrap().table;
    let vr = |n: &str| value_reference(&table, n).unwrap();
    assert!(u.xml.contains(&format!(
        "name=\"G4.Vc\" valueReference=\"{}\"",
        vr("G4.Vc")
    )));

    // Refused at instantiation: another token, event mode.
    let bad = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
    assert!(u.instantiate(11, &bad, false).is_null());
    assert!(messages(11)[0].contains("instantiationToken mismatch"));
    assert!(u.instantiate(12, &u.token, true).is_null());
    assert!(messages(12)[0].contains("no event mode"));

    let i = u.instantiate(13, &u.token, false);
    assert!(!i.is_null());
    let do_step: DoStep = u.sym("fmi3DoStep");
    let (mut ev, mut term, mut early, mut last) = (true, true, true, -1.0);
    // SAFETY: every call below passes a live instance and buffers of the stated lengths.
    unsafe {
        // A step before initialisation: the state machine's answer, in FMI 3.0 words.
        let s = do_step(
            i, 0.0, 0.01, true, &mut ev, &mut term, &mut early, &mut last,
        );
        assert_eq!(s, ERROR);
        assert!(
            messages(13)
                .iter()
                .any(|m| m == "fmi3DoStep: Illegal call sequence."),
            "{:?}",
            messages(13)
        );
        // The error terminated the instance (§2.3.1): values can be read, nothing set, until
        // fmi3Reset.
        let get: GetF64 = u.sym("fmi3GetFloat64");
        let set: SetF64 = u.sym("fmi3SetFloat64");
        let reset: Unary = u.sym("fmi3Reset");
        let mut start = [f64::NAN; 2];
        assert_eq!(
            set(i, [vr("G4.dVtr")].as_ptr(), 1, [0.02].as_ptr(), 1),
            ERROR
        );
        assert_eq!(get(i, [vr("Kstab")].as_ptr(), 1, start.as_mut_ptr(), 1), OK);
        assert_eq!(reset(i), OK);
        // FMI 3.0 lets a host read start values in Instantiated (FMI 2.0 does not).
        let kstab = [vr("Kstab"), vr("G4.dVtr")];
        assert_eq!(set(i, [vr("G4.dVtr")].as_ptr(), 1, [0.02].as_ptr(), 1), OK);
        assert_eq!(get(i, kstab.as_ptr(), 2, start.as_mut_ptr(), 2), OK);
        assert_eq!(
            start[0],
            common::test_design().pss.Kstab,
            "Kstab's start value"
        );
        assert_eq!(start[1], 0.02, "the value set since");

        let enter: EnterInit = u.sym("fmi3EnterInitializationMode");
        assert_eq!(enter(i, false, 0.0, 0.0, true, 10.0), OK);
        let exit: Unary = u.sym("fmi3ExitInitializationMode");
        assert_eq!(exit(i), OK);

        let input = [vr("G4.dVtr")];
        assert_eq!(set(i, input.as_ptr(), 1, [0.01].as_ptr(), 1), OK);
        let s = do_step(
            i, 0.0, 0.01, true, &mut ev, &mut term, &mut early, &mut last,
        );
        assert_eq!(s, OK);
        assert!(!ev && !term && !early);
        assert_eq!(last, 0.01);
        let mut y = [f64::NAN; 2];
        let refs = [TIME_VR, vr("G4.Vc")];
        assert_eq!(get(i, refs.as_ptr(), 2, y.as_mut_ptr(), 2), OK);
        assert_eq!(y[0], 0.01, "time is value reference 0");
        assert!(
            y[1].is_finite() && y[1] != 0.0,
            "the controller answered: {}",
            y[1]
        );

        let terminate: Unary = u.sym("fmi3Terminate");
        assert_eq!(terminate(i), OK);
        let free: Free = u.sym("fmi3FreeInstance");
        free(i);

        // Misuse, each on a fresh instance after one step: refused with a message that names
        // it, after which the instance is Terminated (a step is refused, values can be read)
        // until fmi3Reset, after which it runs again.
        let set_i32: SetI32 = u.sym("fmi3SetInt32");
        let get_f32: unsafe extern "C" fn(*mut c_void, *const u32, usize, *mut f32, usize) -> i32 =
            u.sym("fmi3GetFloat32");
        let event: Unary = u.sym("fmi3EnterEventMode");
        type Misuse<'a> = Box<dyn Fn(*mut c_void) -> i32 + 'a>;
        let (vc, dvtr, order) = (vr("G4.Vc"), vr("G4.dVtr"), vr("order"));
        let cases: Vec<(&str, Misuse)> = vec![
            (
                "independent variable",
                Box::new(|i| set(i, [TIME_VR].as_ptr(), 1, [1.0].as_ptr(), 1)),
            ),
            (
                "nValues (3) must be 2",
                Box::new(|i| {
                    let mut y = [0.0; 3];
                    get(i, [TIME_VR, vc].as_ptr(), 2, y.as_mut_ptr(), 3)
                }),
            ),
            (
                "is a Int32 variable, not Float64",
                Box::new(|i| get(i, [order].as_ptr(), 1, [0.0].as_mut_ptr(), 1)),
            ),
            (
                "unknown value reference 99999",
                Box::new(|i| get(i, [99_999].as_ptr(), 1, [0.0].as_mut_ptr(), 1)),
            ),
            (
                "must be finite",
                Box::new(|i| set(i, [dvtr].as_ptr(), 1, [f64::NAN].as_ptr(), 1)),
            ),
            (
                "is NULL",
                Box::new(|i| get(i, null(), 1, [0.0].as_mut_ptr(), 1)),
            ),
            (
                "cannot be set",
                Box::new(|i| set_i32(i, [order].as_ptr(), 1, [3].as_ptr(), 1)),
            ),
            (
                "this FMU has no Float32 variables",
                Box::new(|i| get_f32(i, [vc].as_ptr(), 1, [0f32].as_mut_ptr(), 1)),
            ),
            ("fmi3EnterEventMode: not supported", Box::new(|i| event(i))),
            (
                "eventHandlingNeeded, terminateSimulation, earlyReturn or lastSuccessfulTime",
                Box::new(|i| {
                    let (mut t, mut e, mut l) = (false, false, 0.0);
                    do_step(i, 0.01, 0.01, true, null_mut(), &mut t, &mut e, &mut l)
                }),
            ),
        ];
        for (k, (text, call)) in cases.iter().enumerate() {
            let env = 100 + k;
            let i = u.instantiate(env, &u.token, false);
            assert!(!i.is_null());
            assert_eq!(enter(i, false, 0.0, 0.0, true, 10.0), OK);
            assert_eq!(exit(i), OK);
            let step = |i, t| {
                let (mut ev, mut term, mut early, mut last) = (false, false, false, 0.0);
                do_step(i, t, 0.01, true, &mut ev, &mut term, &mut early, &mut last)
            };
            assert_eq!(step(i, 0.0), OK);
            assert_eq!(call(i), ERROR, "{text}");
            let m = messages(env);
            assert!(m.last().unwrap().contains(text), "{text}: {m:?}");
            assert_eq!(step(i, 0.01), ERROR, "{text}: terminated");
            assert_eq!(
                messages(env).last().unwrap(),
                "fmi3DoStep: Illegal call sequence.",
                "{text}"
            );
            let mut y = [f64::NAN];
            assert_eq!(get(i, [vc].as_ptr(), 1, y.as_mut_ptr(), 1), OK, "{text}");
            assert!(y[0].is_finite(), "{text}: the last value of Vc");
            assert_eq!(reset(i), OK, "{text}");
            assert_eq!(enter(i, false, 0.0, 0.0, true, 10.0), OK, "{text}");
            assert_eq!(exit(i), OK, "{text}");
            assert_eq!(step(i, 0.0), OK, "{text}: runs again after fmi3Reset");
            free(i);
        }
    }
}

#[test]
fn loss_of_synchronism_ends_the_fmi3_step_with_terminate_simulation() {
    let case = gridfmu::power::case::load_case("ne39-paper").unwrap();
    let plant = gridfmu::fmus::new_england39::PlantFmuConfig::new(
        case,
        Configuration::Avr,
        Scenario::flat(),
    )
    .unwrap();
    let cfg = FmuConfig::NewEngland39 {
        plant: Box::new(plant),
    };
    let u = unpack(&export(&cfg, "fmi3-plant"), "fmi3-plant-x");
    let table = cfg.bundle().unwrap().table;
    let vr = |n: &str| value_reference(&table, n).unwrap();
    let set: SetF64 = u.sym("fmi3SetFloat64");
    let get: GetF64 = u.sym("fmi3GetFloat64");
    let set_i32: SetI32 = u.sym("fmi3SetInt32");
    let enter: EnterInit = u.sym("fmi3EnterInitializationMode");
    let exit: Unary = u.sym("fmi3ExitInitializationMode");
    let do_step: DoStep = u.sym("fmi3DoStep");
    let terminate: Unary = u.sym("fmi3Terminate");
    let free: Free = u.sym("fmi3FreeInstance");
    // The step ends at the loss of synchronism with fmi3OK and terminateSimulation, an early
    // return where the host allows one; the step after it is discarded.
    let mut ends = Vec::new();
    for (env, early_allowed) in [(21, false), (22, true)] {
        let i = u.instantiate_with(env, &u.token, false, early_allowed);
        assert!(!i.is_null());
        let debug: unsafe extern "C" fn(*mut c_void, bool, usize, *const *const c_char) -> i32 =
            u.sym("fmi3SetDebugLogging");
        let warn = CString::new("logStatusWarning").unwrap();
        // SAFETY: a live instance, one category name.
        assert_eq!(unsafe { debug(i, true, 1, &warn.as_ptr()) }, OK);
        let (mut ev, mut term, mut early, mut last) = (false, false, false, 0.0);
        // SAFETY: as in the test above.
        unsafe {
            // A 3-phase fault at bus 16 from 0.1 s that is never cleared in time (5 s).
            assert_eq!(
                set_i32(i, [vr("event[1].kind")].as_ptr(), 1, [1].as_ptr(), 1),
                OK
            );
            assert_eq!(
                set_i32(i, [vr("event[1].bus")].as_ptr(), 1, [16].as_ptr(), 1),
                OK
            );
            let when = [vr("event[1].time"), vr("event[1].clearTime")];
            assert_eq!(set(i, when.as_ptr(), 2, [0.1, 5.0].as_ptr(), 2), OK);
            assert_eq!(enter(i, false, 0.0, 0.0, true, 10.0), OK);
            assert_eq!(exit(i), OK);
            let h = 0.01;
            let mut t = 0.0;
            let mut status = OK;
            while t < 5.0 && status == OK && !term {
                status = do_step(i, t, h, true, &mut ev, &mut term, &mut early, &mut last);
                t += h;
            }
            assert_eq!(status, OK, "the plant lost synchronism before 5 s");
            assert!(term, "terminateSimulation");
            assert!(!ev, "no event handling is ever asked for");
            assert_eq!(early, early_allowed, "earlyReturn only where allowed");
            assert!(
                last > 0.1 && last < t && last > t - h,
                "lastSuccessfulTime {last} inside the last step, before {t}"
            );
            let m = messages(env);
            assert!(
                m.iter()
                    .any(|m| m.starts_with("fmi3DoStep: simulation terminated")
                        && m.contains("loss of synchronism")),
                "{m:?}"
            );
            // A further step changes nothing: fmi3Discard, terminateSimulation again.
            let (mut ev2, mut term2, mut early2, mut last2) = (true, false, true, f64::NAN);
            let s = do_step(
                i,
                last,
                h,
                true,
                &mut ev2,
                &mut term2,
                &mut early2,
                &mut last2,
            );
            assert_eq!(s, DISCARD);
            assert!(term2 && !ev2 && !early2 && last2 == last);
            // The time reached can be read.
            let mut now = [f64::NAN];
            assert_eq!(get(i, [TIME_VR].as_ptr(), 1, now.as_mut_ptr(), 1), OK);
            assert_eq!(now[0], last, "time is lastSuccessfulTime");
            ends.push(last);
            assert_eq!(terminate(i), OK);
            free(i);
        }
    }
    assert_eq!(ends[0], ends[1], "the same end either way");
}

#[test]
fn the_controller_matrices_are_fmi3_arrays_read_and_written_whole() {
    let cfg = FmuConfig::RobustExcitation {
        design: Box::new(common::test_design()),
    };
    let u = unpack(&export(&cfg, "fmi3-arrays"), "fmi3-arrays-x");
    let table = cfg.bundle().unwrap().table;
    let ac = table.array_by_name("Ac").expect("Ac is an array").clone();
    let n = ac.dims[0];
    assert_eq!(ac.dims, [n, n]);
    let vr_ac = value_reference(&table, "Ac").unwrap();
    let vr_bc = value_reference(&table, "Bc").unwrap();
    assert!(
        u.xml
            .contains(&format!("<Float64 name=\"Ac\" valueReference=\"{vr_ac}\""))
    );
    assert!(!u.xml.contains("Ac[1,1]"), "no scalar elements in FMI 3.0");
    let get: GetF64 = u.sym("fmi3GetFloat64");
    let set: SetF64 = u.sym("fmi3SetFloat64");
    let i = u.instantiate(41, &u.token, false);
    assert!(!i.is_null());
    // SAFETY: a live instance, buffers of the stated lengths.
    unsafe {
        // Ac and Bc in one call: n² + n values, row-major as the FMI 2.0 scalars Ac[i,j].
        let mut v = vec![f64::NAN; n * n + n];
        assert_eq!(
            get(i, [vr_ac, vr_bc].as_ptr(), 2, v.as_mut_ptr(), n * n + n),
            OK
        );
        let start = |name: &str| match table.by_name(name).unwrap().start {
            Some(gridfmu::fmi::variables::Start::Real(x)) => x,
            ref s => panic!("{name}: {s:?}"),
        };
        for r in 0..n {
            for c in 0..n {
                let name = format!("Ac[{},{}]", r + 1, c + 1);
                assert_eq!(v[r * n + c], start(&name), "{name}");
            }
            assert_eq!(
                v[n * n + r],
                start(&format!("Bc[{}]", r + 1)),
                "Bc[{}]",
                r + 1
            );
        }
        // An element of an array has no value reference; nValues counts elements.
        assert_eq!(get(i, [vr_ac + 1].as_ptr(), 1, v.as_mut_ptr(), 1), ERROR);
        assert!(
            messages(41)
                .last()
                .unwrap()
                .contains("unknown value reference")
        );
        let free: Free = u.sym("fmi3FreeInstance");
        free(i);
        let i = u.instantiate(42, &u.token, false);
        assert_eq!(get(i, [vr_ac].as_ptr(), 1, v.as_mut_ptr(), n), ERROR);
        assert!(
            messages(42)
                .last()
                .unwrap()
                .contains(&format!("nValues ({n}) must be {}", n * n)),
            "{:?}",
            messages(42)
        );
        free(i);
        // A whole array set before initialisation reads back as set.
        let i = u.instantiate(43, &u.token, false);
        let mut a2: Vec<f64> = v[..n * n].iter().map(|x| 2.0 * x).collect();
        a2[0] -= 1.0;
        assert_eq!(set(i, [vr_ac].as_ptr(), 1, a2.as_ptr(), n * n), OK);
        let mut back = vec![f64::NAN; n * n];
        assert_eq!(get(i, [vr_ac].as_ptr(), 1, back.as_mut_ptr(), n * n), OK);
        assert_eq!(back, a2);
        free(i);
    }
}
