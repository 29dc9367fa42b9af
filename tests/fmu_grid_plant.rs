//! GridPlant.fmu (the plant FMU of an imported case) through the project's importer: a 3-bus
//! PSS/E v33 case with two GENROU machines, EXDC2 exciters and TGOV1 governors, typed in. At rest
//! it stays at rest; a bus fault set through the event slots gives the trajectory of
//! `gridfmu simulate` (`grid::simulate` on the same texts); bad text is an instantiation error
//! naming the file, line and record; a restored state continues bit for bit; FMI 3.0 the same.

use crate::common;

use std::path::{Path, PathBuf};
use std::sync::Arc;

use gridfmu::fmi::import::{Fmu, Instance, InstantiateOptions};
use gridfmu::fmi::instance::FmiVersion;
use gridfmu::fmi::master::{Experiment, Master, Ordering, RunEnd};
use gridfmu::fmi::package::{Binaries, FmuContents, write_fmu};
use gridfmu::fmi::types::Fmi2Status;
use gridfmu::fmi::variables::VarType;
use gridfmu::fmus::grid_plant::GridFmuConfig;
use gridfmu::fmus::{self, FmuConfig, RESOURCE_FILE, RESOURCE_FORMAT, ResourceFile};
use gridfmu::power::disturbance::{Disturbance, FaultKind};
use gridfmu::power::grid::{self, GridOptions};
use gridfmu::power::import;

use common::{THREE_BUS_DYR as DYR, THREE_BUS_RAW as RAW};

/// Communication step: 6 integrator steps of 1/240 s.
const H: f64 = 0.025;

fn config() -> GridFmuConfig {
    GridFmuConfig::new("three.raw", RAW, "three.dyr", DYR)
}

fn export_as(version: FmiVersion, tag: &str) -> PathBuf {
    fmus::export_as(
        version,
        &FmuConfig::GridPlant {
            plant: Box::new(config()),
        },
        common::library(),
        &common::temp_dir(tag),
        "test",
    )
    .unwrap()
}

fn fmu2() -> PathBuf {
    static P: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    P.get_or_init(|| export_as(FmiVersion::Fmi2, "grid2"))
        .clone()
}

fn ready(path: &Path, params: &[(&str, f64)]) -> (Arc<Fmu>, Instance) {
    let fmu = Fmu::load(path).unwrap();
    let i = Instance::new(&fmu, "plant", InstantiateOptions::default()).unwrap();
    i.setup_experiment(0.0, None).unwrap();
    for (n, v) in params {
        i.set_by_name(n, *v).unwrap();
    }
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    (fmu, i)
}

fn real_outputs(fmu: &Fmu) -> (Vec<String>, Vec<u32>) {
    let names: Vec<String> = fmu
        .variables()
        .iter()
        .filter(|v| v.causality == "output" && v.ty == Some(VarType::Real))
        .map(|v| v.name.clone())
        .collect();
    let vrs = names.iter().map(|n| fmu.reference(n).unwrap().1).collect();
    (names, vrs)
}

/// The fault of the trajectory test: bus 2, 0.5 s to 0.6 s.
const FAULT: [(&str, f64); 4] = [
    ("event[1].kind", 1.0),
    ("event[1].bus", 2.0),
    ("event[1].time", 0.5),
    ("event[1].clearTime", 0.6),
];

#[test]
fn the_variable_table_follows_the_case() {
    let fmu = Fmu::load(&fmu2()).unwrap();
    let (names, _) = real_outputs(&fmu);
    let mut expect = Vec::new();
    for g in ["G1", "G3"] {
        for q in ["delta", "omega", "Vt", "Pe", "Qe", "Efd", "Tm", "VsTotal"] {
            expect.push(format!("{g}.{q}"));
        }
    }
    expect.extend(["V1", "V2", "V3"].map(String::from));
    assert_eq!(names, expect);
    for n in ["G1.Vs", "G1.dEfd", "G3.Vs", "G3.dEfd"] {
        let v = fmu.variables().iter().find(|v| v.name == n).unwrap();
        assert_eq!(v.causality, "input", "{n}");
    }
    for n in [
        "lossOfSynchronism",
        "event[4].kind",
        "integratorStep",
        "lossOfSynchronismAngle",
    ] {
        assert!(fmu.reference(n).is_ok(), "{n}");
    }
}

#[test]
fn at_rest_the_outputs_stay_constant_for_2_s() {
    for path in [fmu2(), export_as(FmiVersion::Fmi3, "grid3")] {
        let (fmu, i) = ready(&path, &[]);
        let (names, vrs) = real_outputs(&fmu);
        let y0 = i.get_real(&vrs).unwrap();
        let mut t = 0.0;
        for _ in 0..80 {
            assert_eq!(i.do_step(t, H).unwrap(), Fmi2Status::Ok);
            t += H;
        }
        let y = i.get_real(&vrs).unwrap();
        for ((n, a), b) in names.iter().zip(&y0).zip(&y) {
            assert!((a - b).abs() < 1e-9, "{}: {n} {a} -> {b}", path.display());
        }
        assert_eq!(i.get_by_name("lossOfSynchronism").unwrap(), 0.0);
    }
}

#[test]
fn a_fault_through_the_event_slots_gives_the_trajectory_of_simulate() {
    // `gridfmu simulate --case three.raw --dyr three.dyr --step 0.025 --bus-voltages` does this.
    let case = import::raw::parse(RAW, "three.raw").unwrap();
    let dyr = import::dyr::parse(DYR, "three.dyr").unwrap();
    let (g, _) = grid::build(&case, &dyr, &GridOptions::default()).unwrap();
    let fault = Disturbance::BusFault {
        bus: 2,
        fault: FaultKind::ThreePhase,
        at: 0.5,
        clear_at: 0.6,
    };
    let stop = 3.0;
    let run = grid::simulate(&g, &[fault], stop, 6, true).unwrap();
    assert!(run.ended_early.is_none());
    let (fmu, i) = ready(&fmu2(), &FAULT);
    let (names, vrs) = real_outputs(&fmu);
    // The FMU's `G.VsTotal` is simulate's `G.Vs` (the input has the name `G.Vs`).
    let as_simulate: Vec<String> = names.iter().map(|n| n.replace(".VsTotal", ".Vs")).collect();
    assert_eq!(as_simulate, run.names);
    let mut t = 0.0;
    let mut rows = vec![(0.0, i.get_real(&vrs).unwrap())];
    for _ in 0..(stop / H).round() as usize {
        assert_eq!(i.do_step(t, H).unwrap(), Fmi2Status::Ok);
        t += H;
        rows.push((t, i.get_real(&vrs).unwrap()));
    }
    let mut compared = 0;
    let (mut swing, mut worst) = (0.0f64, 0.0f64);
    for (t, y) in &rows {
        let Some(k) = run.time.iter().position(|s| (s - t).abs() < 1e-9) else {
            continue;
        };
        for (c, n) in names.iter().enumerate() {
            let d = (y[c] - run.rows[k][c]).abs();
            worst = worst.max(d);
            assert!(
                d < 1e-9,
                "{n} at {t} s: FMU {} simulate {}",
                y[c],
                run.rows[k][c]
            );
        }
        swing = swing.max((y[1] - run.rows[0][1]).abs());
        compared += 1;
    }
    assert_eq!(
        compared,
        rows.len(),
        "every communication point is an instant of the run"
    );
    eprintln!("GridPlant.fmu against grid::simulate, bus 2 fault: max |diff| {worst:.3e}");
    assert!(
        swing > 1e-4,
        "the fault swings the machines (omega {swing})"
    );
}

#[test]
fn the_scenario_s_events_as_start_values_run_in_gridfmus_master() {
    // Exported with the fault as the default events (`gridfmu export --scenario FILE`).
    let fault = Disturbance::BusFault {
        bus: 2,
        fault: FaultKind::ThreePhase,
        at: 0.5,
        clear_at: 0.6,
    };
    let mut cfg = config();
    cfg.scenario.disturbances = vec![fault.clone()];
    let path = fmus::export(
        &FmuConfig::GridPlant {
            plant: Box::new(cfg),
        },
        common::library(),
        &common::temp_dir("gridmaster"),
        "test",
    )
    .unwrap();
    let mut m = Master::new();
    m.add_fmu("plant", &path, InstantiateOptions::default())
        .unwrap();
    let signals = ["G1.delta", "G3.omega", "G3.Efd", "V2"];
    for s in signals {
        m.record(&format!("plant.{s}")).unwrap();
    }
    let stop = 2.0;
    let (rec, end) = m
        .run(&Experiment {
            start: 0.0,
            stop,
            step: H,
            ordering: Ordering::GaussSeidel,
            record_every: 1,
        })
        .unwrap();
    assert_eq!(end, RunEnd::Completed);
    let case = import::raw::parse(RAW, "three.raw").unwrap();
    let dyr = import::dyr::parse(DYR, "three.dyr").unwrap();
    let (g, _) = grid::build(&case, &dyr, &GridOptions::default()).unwrap();
    let run = grid::simulate(&g, &[fault], stop, 6, true).unwrap();
    let times = rec.column("time").unwrap();
    for s in signals {
        let a = rec.column(&format!("plant.{s}")).unwrap();
        let b = run.column(s).unwrap();
        for (t, x) in times.iter().zip(&a) {
            let k = run.time.iter().position(|u| (u - t).abs() < 1e-9).unwrap();
            assert!((x - b[k]).abs() < 1e-9, "{s} at {t}: {x} vs {}", b[k]);
        }
    }
}

#[test]
fn an_input_moves_the_field_voltage_at_once() {
    let (_, i) = ready(&fmu2(), &[]);
    let efd0 = i.get_by_name("G3.Efd").unwrap();
    i.set_by_name("G3.dEfd", 0.05).unwrap();
    let efd1 = i.get_by_name("G3.Efd").unwrap();
    assert!((efd1 - efd0 - 0.05).abs() < 1e-12, "{efd0} -> {efd1}");
    let vt0 = i.get_by_name("G3.Vt").unwrap();
    i.do_step(0.0, H).unwrap();
    assert!(
        i.get_by_name("G3.Vt").unwrap() > vt0,
        "more field, more voltage"
    );
}

#[test]
fn a_restored_state_continues_bit_for_bit() {
    let (fmu, a) = ready(&fmu2(), &FAULT);
    let (_, vrs) = real_outputs(&fmu);
    let mut t = 0.0;
    for _ in 0..22 {
        a.do_step(t, H).unwrap();
        t += H;
    }
    let bytes = a.serialize_state().unwrap();
    let run = |i: &Instance, mut t: f64| {
        let mut out = Vec::new();
        for _ in 0..20 {
            i.do_step(t, H).unwrap();
            t += H;
            out.extend(i.get_real(&vrs).unwrap().into_iter().map(f64::to_bits));
        }
        out
    };
    let rest_a = run(&a, t);
    let (_, b) = ready(&fmu2(), &FAULT);
    b.restore_serialized(&bytes).unwrap();
    assert_eq!(run(&b, t), rest_a, "restored trajectory differs");
}

/// An FMU whose resources carry `bad` (its description that of the good case).
fn fmu_with(bad: GridFmuConfig, tag: &str) -> PathBuf {
    let good = FmuConfig::GridPlant {
        plant: Box::new(config()),
    };
    let dir = common::temp_dir(tag);
    let path = dir.join("GridPlant.fmu");
    let resource = serde_json::to_string(&ResourceFile {
        format: RESOURCE_FORMAT,
        config: FmuConfig::GridPlant {
            plant: Box::new(bad),
        },
    })
    .unwrap();
    write_fmu(
        &path,
        &FmuContents {
            fmi_version: FmiVersion::Fmi2,
            model_identifier: "GridPlant".into(),
            model_description: fmus::model_description(&good).unwrap().to_xml(),
            binaries: Binaries::from(common::library()),
            resources: vec![(RESOURCE_FILE.into(), resource.into_bytes())],
            documentation: vec![],
        },
    )
    .unwrap();
    path
}

#[test]
fn bad_text_is_an_instantiation_error_naming_file_line_and_record() {
    let mut bad_dyr = config();
    bad_dyr.dyr_text = DYR.replace("6.5 0.0 1.8", "-1.0 0.0 1.8");
    let mut bad_raw = config();
    bad_raw.network_text = RAW.replace("2,'1 ',1, 1, 1, 200.0", "2,'1 ',1, 1, 1, x200.0");
    for (cfg, expect) in [
        (bad_dyr, "three.dyr:1: GENROU at bus 1 id '1'"),
        (bad_raw, "three.raw:8:"),
    ] {
        let fmu = Fmu::load(&fmu_with(cfg, "gridbad")).unwrap();
        let e = Instance::new(&fmu, "plant", InstantiateOptions::default())
            .err()
            .expect("a bad file must refuse instantiation");
        let m = e.to_string();
        assert!(m.contains(expect), "{m}");
    }
    // An event kind an imported grid cannot run: an error at initialisation, no panic.
    let fmu = Fmu::load(&fmu2()).unwrap();
    let i = Instance::new(&fmu, "plant", InstantiateOptions::default()).unwrap();
    i.setup_experiment(0.0, None).unwrap();
    i.set_by_name("event[1].kind", 2.0).unwrap();
    i.enter_initialization_mode().unwrap();
    let e = i.exit_initialization_mode().expect_err("kind 2 refused");
    assert!(e.to_string().contains("no sequence networks"), "{e}");
}
