//! gridfmu's own importer and master on FMI 3.0 FMUs: the paper's experiment pairs exported in
//! FMI 2.0 and FMI 3.0 and run through the same master give bit-identical recordings (every
//! column, every row), in either ordering and with the versions mixed; the plant's loss of
//! synchronism (fmi3Discard with terminateSimulation) ends the run as fmi2Discard does; state
//! serialisation and reset work through the importer; a partial FMI 3.0 ABI and another FMI
//! version are refused by name.

use crate::common;

use std::path::{Path, PathBuf};

use gridfmu::fmi::import::{FMI3_FUNCTIONS, FmiVersion, Fmu, Instance, InstantiateOptions};
use gridfmu::fmi::master::{Experiment, Master, Ordering, Recording, RunEnd};
use gridfmu::fmi::package::Binaries;
use gridfmu::power::case::load_case;
use gridfmu::power::disturbance::Scenario;
use gridfmu::power::plant::Configuration;
use gridfmu::power::plant::config::StudyGenerators;
use gridfmu::studies::pairs::{export_controller, export_plant_as, pairing_with, signals};

/// The designed pair of `scenario` (plant side `designed`, the default design's controller),
/// exported as FMUs of `version`: (plant, controller).
fn pair(scenario: &Scenario, version: FmiVersion, tag: &str) -> (PathBuf, PathBuf) {
    let case = load_case("ne39-paper").unwrap();
    let lib = Binaries::host(common::library());
    let dir = common::temp_dir(&format!("fmi3-host-{tag}-{version:?}"));
    let plant = export_plant_as(
        &case,
        Configuration::Designed,
        scenario,
        &lib,
        version,
        &dir.join("plant"),
    )
    .unwrap();
    let ctrl = export_controller(
        &common::default_design_file(),
        &lib,
        version,
        &dir.join("ctrl"),
    )
    .unwrap();
    (plant, ctrl)
}

/// The experiment of tests/fmu_designed_pair.rs: 10 s at a 5 ms step, the pair's one wiring,
/// the study's plant signals recorded beside the controller's outputs.
fn run(plant: &Path, ctrl: &Path, ordering: Ordering) -> (Recording, RunEnd) {
    let mut m = Master::new();
    m.add_fmu("plant", plant, InstantiateOptions::default())
        .unwrap();
    pairing_with(Configuration::Designed, ctrl, StudyGenerators::default())
        .wire(&mut m)
        .unwrap();
    for s in signals(StudyGenerators::default()) {
        m.record(&format!("plant.{s}")).unwrap();
    }
    m.run(&Experiment {
        start: 0.0,
        stop: 10.0,
        step: 0.005,
        ordering,
        record_every: 1,
    })
    .unwrap()
}

/// Every column and every row the same bits.
fn assert_bit_identical(a: &Recording, b: &Recording, what: &str) {
    assert_eq!(a.columns, b.columns, "{what}: columns");
    assert_eq!(a.rows.len(), b.rows.len(), "{what}: rows");
    for (k, (ra, rb)) in a.rows.iter().zip(&b.rows).enumerate() {
        for (c, (x, y)) in ra.iter().zip(rb).enumerate() {
            assert_eq!(
                x.to_bits(),
                y.to_bits(),
                "{what}: row {k}, column {}: {x} vs {y}",
                a.columns[c]
            );
        }
    }
}

#[test]
fn the_paper_pairs_run_bit_identical_in_fmi2_and_fmi3() {
    for scenario in [Scenario::line5_6_2lg(), Scenario::bus20_load_step()] {
        let (p2, c2) = pair(&scenario, FmiVersion::Fmi2, &scenario.name);
        let (p3, c3) = pair(&scenario, FmiVersion::Fmi3, &scenario.name);
        assert_eq!(Fmu::load(&p3).unwrap().version(), FmiVersion::Fmi3);
        assert_eq!(Fmu::load(&c2).unwrap().version(), FmiVersion::Fmi2);
        let (r2, e2) = run(&p2, &c2, Ordering::GaussSeidel);
        let (r3, e3) = run(&p3, &c3, Ordering::GaussSeidel);
        assert_eq!(e2, RunEnd::Completed, "{}", scenario.name);
        assert_eq!(e3, RunEnd::Completed, "{}", scenario.name);
        assert_eq!(r2.rows.len(), 2001);
        assert_eq!(
            r2.columns.len(),
            1 + 2 + 8,
            "time, ctrl's 2 outputs, 8 plant signals"
        );
        // The disturbance moved the plant (the comparison is not one of constants).
        let vt = r3.column("plant.G4.Vt").unwrap();
        assert!(
            vt.iter().any(|v| (v - vt[0]).abs() > 1e-3),
            "{}",
            scenario.name
        );
        assert_bit_identical(&r2, &r3, &format!("{} gauss-seidel", scenario.name));
        println!(
            "{}: FMI 2.0 and FMI 3.0 pairs bit-identical over {} rows × {} columns",
            scenario.name,
            r3.rows.len(),
            r3.columns.len()
        );
        if scenario.name == Scenario::line5_6_2lg().name {
            let (j2, _) = run(&p2, &c2, Ordering::Jacobi);
            let (j3, _) = run(&p3, &c3, Ordering::Jacobi);
            assert_bit_identical(&j2, &j3, "line 5-6 jacobi");
            // The versions mixed: an FMI 3.0 plant with the FMI 2.0 controller, and back.
            let (m1, _) = run(&p3, &c2, Ordering::GaussSeidel);
            assert_bit_identical(&r2, &m1, "FMI 3.0 plant, FMI 2.0 controller");
            let (m2, _) = run(&p2, &c3, Ordering::GaussSeidel);
            assert_bit_identical(&r2, &m2, "FMI 2.0 plant, FMI 3.0 controller");
        }
    }
}

#[test]
fn loss_of_synchronism_ends_the_fmi3_run_as_it_ends_the_fmi2_one() {
    // A 3-phase fault at bus 16 from 0.1 s that is never cleared in time: the plant alone
    // (configuration avr) loses synchronism; FMI 2.0 says so with fmi2Discard, FMI 3.0 with
    // fmi3Discard and terminateSimulation.
    let case = load_case("ne39-paper").unwrap();
    let lib = Binaries::host(common::library());
    let mut results = vec![];
    for version in [FmiVersion::Fmi2, FmiVersion::Fmi3] {
        let dir = common::temp_dir(&format!("fmi3-host-los-{version:?}"));
        let plant = export_plant_as(
            &case,
            Configuration::Avr,
            &Scenario::flat(),
            &lib,
            version,
            &dir,
        )
        .unwrap();
        let mut m = Master::new();
        m.add_fmu("plant", &plant, InstantiateOptions::default())
            .unwrap();
        for (p, v) in [
            ("plant.event[1].kind", 1.0),
            ("plant.event[1].bus", 16.0),
            ("plant.event[1].time", 0.1),
            ("plant.event[1].clearTime", 5.0),
        ] {
            m.set_parameter(p, v).unwrap();
        }
        m.record_all_outputs().unwrap();
        let (rec, end) = m
            .run(&Experiment {
                start: 0.0,
                stop: 10.0,
                step: 0.01,
                ordering: Ordering::GaussSeidel,
                record_every: 1,
            })
            .unwrap();
        let RunEnd::Terminated {
            instance,
            time,
            reason,
        } = &end
        else {
            panic!("{version:?}: the run completed: {end:?}");
        };
        assert_eq!(instance, "plant");
        assert!(*time > 0.1 && *time < 5.0, "{version:?}: {time}");
        assert!(
            reason.contains("loss of synchronism"),
            "{version:?}: {reason}"
        );
        let los = rec.column("plant.lossOfSynchronism").unwrap();
        assert_eq!(*los.last().unwrap(), 1.0, "{version:?}");
        println!("{version:?}: terminated at t = {time} s: {reason}");
        results.push((rec, *time));
    }
    assert_eq!(
        results[0].1.to_bits(),
        results[1].1.to_bits(),
        "the same end time"
    );
    assert_bit_identical(&results[0].0, &results[1].0, "loss of synchronism");
}

#[test]
fn fmi3_instances_serialise_restore_and_reset_through_the_importer() {
    let lib = Binaries::host(common::library());
    let dir = common::temp_dir("fmi3-host-state");
    let ctrl = export_controller(&common::test_design(), &lib, FmiVersion::Fmi3, &dir).unwrap();
    let fmu = Fmu::load(&ctrl).unwrap();
    assert!(fmu.can_serialize_state());
    assert!(fmu.fmi3().is_some() && fmu.fmi2().is_none());
    // `time` is the independent variable, value reference 0, and no output.
    let time = fmu.variable("time").unwrap();
    assert_eq!(
        (time.value_reference, time.causality.as_str()),
        (0, "independent")
    );
    let i = Instance::new(&fmu, "c3", InstantiateOptions::default()).unwrap();
    // Start values are readable before initialisation (FMI 3.0).
    assert_eq!(
        i.get_by_name("Kstab").unwrap(),
        common::test_design().pss.Kstab
    );
    i.setup_experiment(0.0, Some(10.0)).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    assert!(i.last_successful_time().is_err(), "no step yet");
    let step = |t: f64| {
        i.set_by_name("G4.dVtr", 0.01).unwrap();
        i.do_step(t, 0.01).unwrap();
        assert!(!i.terminated().unwrap());
        assert_eq!(i.last_successful_time().unwrap(), t + 0.01);
        i.get_by_name("G4.Vc").unwrap()
    };
    step(0.0);
    let saved = i.serialize_state().unwrap();
    let after: Vec<f64> = (1..4).map(|k| step(k as f64 * 0.01)).collect();
    i.restore_serialized(&saved).unwrap();
    let again: Vec<f64> = (1..4).map(|k| step(k as f64 * 0.01)).collect();
    assert_eq!(after, again, "the restored state steps the same");
    let t = i.get_real(&[0]).unwrap()[0];
    assert!((t - 0.04).abs() < 1e-12, "time, value reference 0: {t}");
    i.terminate().unwrap();
    i.reset().unwrap();
    // Wrong use is reported in FMI 3.0's words.
    let e = i.do_step(0.0, 0.01).unwrap_err().to_string();
    assert!(
        e.starts_with("fmi3DoStep on `c3` returned fmi3Error"),
        "{e}"
    );
    let e = Fmu::load(&ctrl)
        .map(|f| Instance::with_guid(&f, "x", "{nope}", InstantiateOptions::default()))
        .unwrap()
        .err()
        .unwrap()
        .to_string();
    assert!(
        e.starts_with("fmi3InstantiateCoSimulation of `x` failed"),
        "{e}"
    );
}

/// The files of an unpacked FMU, relative to `dir`.
fn files(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut out = vec![];
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else {
                let rel = p.strip_prefix(dir).unwrap().to_string_lossy().into_owned();
                out.push((rel, std::fs::read(&p).unwrap()));
            }
        }
    }
    out
}

#[test]
fn a_partial_fmi3_abi_and_other_versions_are_refused_by_name() {
    let lib = Binaries::host(common::library());
    let dir = common::temp_dir("fmi3-host-hostile");
    let ctrl = export_controller(&common::test_design(), &lib, FmiVersion::Fmi3, &dir).unwrap();
    let x = dir.join("x");
    gridfmu::fmi::package::extract_zip(&ctrl, &x).unwrap();
    let original = files(&x);
    let load_error = |name: &str, files: &[(String, Vec<u8>)]| {
        let p = dir.join(name);
        gridfmu::fmi::package::write_zip(&p, files).unwrap();
        Fmu::load(&p).err().expect("refused").to_string()
    };
    // A library with one of the FMI 3.0 functions the importer needs.
    let c = dir.join("partial.c");
    std::fs::write(&c, "const char* fmi3GetVersion(void) { return \"3.0\"; }\n").unwrap();
    let so = dir.join("partial.so");
    let ok = std::process::Command::new("gcc")
        .args(["-shared", "-fPIC", "-o"])
        .arg(&so)
        .arg(&c)
        .status()
        .expect("gcc");
    assert!(ok.success());
    let partial: Vec<_> = original
        .iter()
        .map(|(n, b)| {
            if n.starts_with("binaries/x86_64-linux/") {
                (n.clone(), std::fs::read(&so).unwrap())
            } else {
                (n.clone(), b.clone())
            }
        })
        .collect();
    let e = load_error("partial.fmu", &partial);
    assert!(
        e.contains(&format!("undefined symbol {}", FMI3_FUNCTIONS[1])),
        "{e}"
    );
    // No binary in FMI 3.0's folder (an FMI 2.0 folder name does not count).
    let moved: Vec<_> = original
        .iter()
        .map(|(n, b)| {
            (
                n.replace("binaries/x86_64-linux/", "binaries/linux64/"),
                b.clone(),
            )
        })
        .collect();
    let e = load_error("moved.fmu", &moved);
    assert!(
        e.contains("no binary for x86_64-linux (expected binaries/x86_64-linux/RobustExcitation.so; binaries for: linux64)"),
        "{e}"
    );
    // Another version of the standard, and a broken FMI 3.0 description.
    let with_xml = |f: &dyn Fn(&str) -> String| -> Vec<(String, Vec<u8>)> {
        original
            .iter()
            .map(|(n, b)| {
                if n == "modelDescription.xml" {
                    (n.clone(), f(std::str::from_utf8(b).unwrap()).into_bytes())
                } else {
                    (n.clone(), b.clone())
                }
            })
            .collect()
    };
    let e = load_error(
        "v1.fmu",
        &with_xml(&|x| x.replace("fmiVersion=\"3.0\"", "fmiVersion=\"1.0\"")),
    );
    assert!(
        e.ends_with("fmiVersion is `1.0`: gridfmu's importer reads FMI 2.0 and FMI 3.0 FMUs"),
        "{e}"
    );
    let e = load_error(
        "twice.fmu",
        &with_xml(&|x| x.replace("valueReference=\"4\"", "valueReference=\"3\"")),
    );
    assert!(e.contains("share the value reference 3"), "{e}");
}

/// A third-party FMI 3.0 FMU in C (built with gcc): `y = k[0]·u + k[1] + k[2]·time` with `k` a
/// Float64 array parameter of 3 values (fixed dimension) and `w` one whose extent is the
/// structural parameter `n`; it ends the simulation at `stopAt` with fmi3OK and
/// terminateSimulation = true.
const GAIN3_C: &str = r#"
#include <stdbool.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>
typedef struct { double time, k[3], w[2], u, y, stop_at; } M;
typedef void (*Log)(void *, int, const char *, const char *);
typedef struct { M m; void *env; Log log; } I;
const char *fmi3GetVersion(void) { return "3.0"; }
int fmi3SetDebugLogging(void *i, bool on, size_t n, const char *const c[]) { return 0; }
void *fmi3InstantiateCoSimulation(const char *name, const char *token, const char *res,
    bool visible, bool logging, bool event, bool early, const unsigned *req, size_t nreq,
    void *env, Log log, void *update) {
    if (strcmp(token, "{gain3}") != 0 || res == NULL || res[strlen(res) - 1] != '/') {
        if (log) log(env, 3, "logStatusError", "bad token or resource path");
        return NULL;
    }
    I *i = calloc(1, sizeof(I));
    i->m.k[0] = 1; i->m.w[0] = 1; i->m.w[1] = 2; i->m.stop_at = 1e9;
    i->env = env; i->log = log;
    return i;
}
void fmi3FreeInstance(void *i) { free(i); }
int fmi3EnterInitializationMode(void *i, bool td, double tol, double start, bool sd, double stop) {
    ((I *)i)->m.time = start; return 0;
}
static void out(M *m) { m->y = m->k[0] * m->u + m->k[1] + m->k[2] * m->time; }
int fmi3ExitInitializationMode(void *i) { out(&((I *)i)->m); return 0; }
int fmi3Terminate(void *i) { return 0; }
int fmi3Reset(void *i) { return 0; }
static double *slot(M *m, unsigned vr, size_t *n) {
    *n = 1;
    switch (vr) {
    case 0: return &m->time;
    case 1: *n = 3; return m->k;
    case 3: *n = 2; return m->w;
    case 4: return &m->u;
    case 5: return &m->y;
    case 6: return &m->stop_at;
    default: return NULL;
    }
}
int fmi3GetFloat64(void *i, const unsigned vr[], size_t nvr, double v[], size_t nv) {
    size_t at = 0, n;
    for (size_t k = 0; k < nvr; k++) {
        double *s = slot(&((I *)i)->m, vr[k], &n);
        if (s == NULL || at + n > nv) return 3;
        memcpy(v + at, s, n * sizeof(double)); at += n;
    }
    return at == nv ? 0 : 3;
}
int fmi3SetFloat64(void *i, const unsigned vr[], size_t nvr, const double v[], size_t nv) {
    size_t at = 0, n;
    for (size_t k = 0; k < nvr; k++) {
        double *s = slot(&((I *)i)->m, vr[k], &n);
        if (s == NULL || vr[k] == 0 || vr[k] == 5 || at + n > nv) return 3;
        memcpy(s, v + at, n * sizeof(double)); at += n;
    }
    if (at != nv) return 3;
    out(&((I *)i)->m);
    return 0;
}
int fmi3GetInt32(void *i, const unsigned vr[], size_t nvr, int v[], size_t nv) { return 3; }
int fmi3SetInt32(void *i, const unsigned vr[], size_t nvr, const int v[], size_t nv) { return 3; }
int fmi3GetBoolean(void *i, const unsigned vr[], size_t nvr, bool v[], size_t nv) { return 3; }
int fmi3SetBoolean(void *i, const unsigned vr[], size_t nvr, const bool v[], size_t nv) { return 3; }
int fmi3GetString(void *i, const unsigned vr[], size_t nvr, const char *v[], size_t nv) { return 3; }
int fmi3SetString(void *i, const unsigned vr[], size_t nvr, const char *const v[], size_t nv) { return 3; }
int fmi3GetFMUState(void *i, void **s) {
    M *c = malloc(sizeof(M)); *c = ((I *)i)->m; *s = c; return 0;
}
int fmi3SetFMUState(void *i, void *s) { ((I *)i)->m = *(M *)s; return 0; }
int fmi3FreeFMUState(void *i, void **s) { free(*s); *s = NULL; return 0; }
int fmi3SerializedFMUStateSize(void *i, void *s, size_t *n) { *n = sizeof(M); return 0; }
int fmi3SerializeFMUState(void *i, void *s, unsigned char b[], size_t n) {
    memcpy(b, s, sizeof(M)); return 0;
}
int fmi3DeserializeFMUState(void *i, const unsigned char b[], size_t n, void **s) {
    if (n != sizeof(M)) return 3;
    M *c = malloc(sizeof(M)); memcpy(c, b, n); *s = c; return 0;
}
int fmi3DoStep(void *i, double t, double h, bool noSet, bool *ev, bool *term, bool *early,
    double *last) {
    M *m = &((I *)i)->m;
    m->time = t + h; out(m);
    *ev = false; *early = false; *last = m->time;
    *term = m->time >= m->stop_at - 1e-12;
    return 0;
}
"#;

/// Its description, as another exporter might write it (type definitions, annotations, a
/// Float32 variable the importer does not read).
const GAIN3_XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Gain3" instantiationToken="{gain3}" generationTool="hand">
  <CoSimulation modelIdentifier="Gain3" canGetAndSetFMUState="true" canSerializeFMUState="true" canHandleVariableCommunicationStepSize="true"/>
  <TypeDefinitions><Float64Type name="Gain" unit="1"/></TypeDefinitions>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.1"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <Float64 name="k" valueReference="1" causality="parameter" variability="tunable" start="1 0 0" declaredType="Gain">
      <Dimension start="3"/>
      <Annotations><Annotation type="org.example"><x/></Annotation></Annotations>
    </Float64>
    <UInt64 name="n" valueReference="2" causality="structuralParameter" variability="fixed" start="2"/>
    <Float64 name="w" valueReference="3" causality="parameter" variability="tunable" start="1 2">
      <Dimension valueReference="2"/>
    </Float64>
    <Float64 name="u" valueReference="4" causality="input" start="0"/>
    <Float64 name="y" valueReference="5" causality="output"/>
    <Float64 name="stopAt" valueReference="6" causality="parameter" variability="tunable" start="1e9"/>
    <Float32 name="f" valueReference="7" causality="output"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="5" dependencies="4"/>
    <Output valueReference="7"/>
  </ModelStructure>
</fmiModelDescription>
"#;

#[test]
fn a_third_party_fmi3_fmu_with_array_parameters_runs_in_the_master() {
    use gridfmu::fmi::master::InputSeries;
    let dir = common::temp_dir("fmi3-host-gain3");
    let c = dir.join("gain3.c");
    std::fs::write(&c, GAIN3_C).unwrap();
    let so = dir.join("Gain3.so");
    let ok = std::process::Command::new("gcc")
        .args(["-shared", "-fPIC", "-O1", "-o"])
        .arg(&so)
        .arg(&c)
        .status()
        .expect("gcc");
    assert!(ok.success());
    let fmu = dir.join("Gain3.fmu");
    gridfmu::fmi::package::write_zip(
        &fmu,
        &[
            ("modelDescription.xml".into(), GAIN3_XML.as_bytes().to_vec()),
            (
                "binaries/x86_64-linux/Gain3.so".into(),
                std::fs::read(&so).unwrap(),
            ),
        ],
    )
    .unwrap();
    let f = Fmu::load(&fmu).unwrap();
    let k = f.variable("k").unwrap();
    assert_eq!((k.is_array(), k.count, k.start.len()), (true, 3, 3));
    assert_eq!(f.variable("w").unwrap().count, 2, "extent from `n`");

    let mut m = Master::new();
    m.add_instance("g", &f, InstantiateOptions::default())
        .unwrap();
    // An array where a scalar is needed: refused with its size.
    let e = m.set_parameter("g.k", 1.0).unwrap_err().to_string();
    assert!(
        e.contains("g.k is an array of 3 values: set it whole"),
        "{e}"
    );
    let e = m.record("g.k").unwrap_err().to_string();
    assert!(e.contains("it is an array of 3 values"), "{e}");
    let e = m
        .set_parameter_array("g.k", &[1.0, 2.0])
        .unwrap_err()
        .to_string();
    assert!(e.contains("g.k holds 3 values, 2 given"), "{e}");
    // A type the importer does not read, by name.
    let e = m.record("g.f").unwrap_err().to_string();
    assert!(e.contains("it is a Float32"), "{e}");
    m.set_parameter_array("g.k", &[2.0, 1.0, 0.5]).unwrap();
    m.set_parameter_array("g.w", &[3.0, 4.0]).unwrap();
    m.set_parameter("g.stopAt", 0.55).unwrap();
    m.drive(InputSeries {
        target: "g.u".into(),
        times: vec![0.0, 0.25],
        values: vec![1.0, 3.0],
    })
    .unwrap();
    m.record("g.y").unwrap();
    // Every readable scalar output: y (f is a Float32, left out).
    let mut all = Master::new();
    all.add_instance("g", &f, InstantiateOptions::default())
        .unwrap();
    all.record_all_outputs().unwrap();
    let (r, _) = all
        .run(&Experiment {
            start: 0.0,
            stop: 0.2,
            step: 0.1,
            ordering: Ordering::GaussSeidel,
            record_every: 1,
        })
        .unwrap();
    assert_eq!(r.columns, ["time", "g.y"]);

    let (rec, end) = m
        .run(&Experiment {
            start: 0.0,
            stop: 1.0,
            step: 0.1,
            ordering: Ordering::GaussSeidel,
            record_every: 1,
        })
        .unwrap();
    // fmi3OK with terminateSimulation = true ends the run as fmi3Discard does.
    let RunEnd::Terminated {
        instance,
        time,
        reason,
    } = end
    else {
        panic!("{end:?}");
    };
    assert_eq!(instance, "g");
    assert!((time - 0.6).abs() < 1e-12, "{time}");
    assert!(reason.contains("terminateSimulation = true"), "{reason}");
    let (t, y) = (rec.column("time").unwrap(), rec.column("g.y").unwrap());
    for (t, y) in t.iter().zip(&y) {
        let u = if *t >= 0.25 - 1e-12 { 3.0 } else { 1.0 };
        assert!(
            (y - (2.0 * u + 1.0 + 0.5 * t)).abs() < 1e-12,
            "t = {t}: y = {y}"
        );
    }
    // The array values are the ones set; a state round-trips.
    let i = &m.instances()[0];
    assert_eq!(i.get_array_by_name("k").unwrap(), [2.0, 1.0, 0.5]);
    assert_eq!(i.get_array_by_name("w").unwrap(), [3.0, 4.0]);
    let s = i.serialize_state().unwrap();
    i.set_array_by_name("k", &[0.0, 0.0, 0.0]).unwrap();
    i.restore_serialized(&s).unwrap();
    assert_eq!(i.get_array_by_name("k").unwrap(), [2.0, 1.0, 0.5]);
}
