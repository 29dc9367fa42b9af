//! NewEngland39.fmu through the real importer and master: the same numbers as the plant library,
//! truthful feedthrough, loss of synchronism as fmi2Discard with the terminated flag, FMU states.

use crate::common;

use std::path::PathBuf;
use std::sync::OnceLock;

use gridfmu::fmi::import::{Fmu, Instance, InstantiateOptions};
use gridfmu::fmi::master::{Experiment, Master, Ordering, RunEnd};
use gridfmu::fmi::types::Fmi2Status;
use gridfmu::fmi::variables::VarType;
use gridfmu::fmus::new_england39::PlantFmuConfig;
use gridfmu::fmus::{self, FmuConfig};
use gridfmu::power::case::load_case;
use gridfmu::power::disturbance::Scenario;
use gridfmu::power::plant::config::Configuration;
use gridfmu::power::plant::{PlantConfig, simulate};

fn export(case: &str, config: Configuration, scenario: Scenario, tag: &str) -> PathBuf {
    let cfg = PlantFmuConfig::new(load_case(case).unwrap(), config, scenario).unwrap();
    fmus::export(
        &FmuConfig::NewEngland39 {
            plant: Box::new(cfg),
        },
        common::library(),
        &common::temp_dir(tag),
        "test",
    )
    .unwrap()
}

fn pai_fault16() -> PathBuf {
    static P: OnceLock<PathBuf> = OnceLock::new();
    P.get_or_init(|| {
        export(
            "ne39-pai",
            Configuration::None,
            Scenario::fault_bus16(),
            "pai16",
        )
    })
    .clone()
}

#[test]
fn the_fmu_gives_the_library_numbers() {
    let stop = 5.0;
    let mut m = Master::new();
    m.add_fmu("plant", &pai_fault16(), InstantiateOptions::default())
        .unwrap();
    let signals = ["G4.Vt", "G2.delta", "G9.P", "Bus16.Vm", "G4.Efd"];
    for s in signals {
        m.record(&format!("plant.{s}")).unwrap();
    }
    let (rec, end) = m
        .run(&Experiment {
            start: 0.0,
            stop,
            step: 0.01,
            ordering: Ordering::GaussSeidel,
            record_every: 1,
        })
        .unwrap();
    assert_eq!(end, RunEnd::Completed);
    let case = load_case("ne39-pai").unwrap();
    let lib = simulate(
        &case,
        &PlantConfig::new(Configuration::None),
        &Scenario::fault_bus16(),
        stop,
        0.01,
    )
    .unwrap();
    assert_eq!(lib.time.len(), rec.rows.len());
    let mut worst: f64 = 0.0;
    for s in signals {
        let a = rec.column(&format!("plant.{s}")).unwrap();
        let b = lib.column(s).unwrap();
        for (x, y) in a.iter().zip(&b) {
            worst = worst.max((x - y).abs() / y.abs().max(1.0));
        }
    }
    assert!(
        worst < 1e-12,
        "FMU vs library: worst relative difference {worst:e}"
    );
    // The fault is really there: bus 16 collapses while it lasts.
    let v16 = rec.column("plant.Bus16.Vm").unwrap();
    assert!(
        v16[105] < 0.05 && v16[0] > 0.9,
        "V16 during the fault {} (before {})",
        v16[105],
        v16[0]
    );
}

fn ready(path: &std::path::Path, params: &[(&str, f64)]) -> (std::sync::Arc<Fmu>, Instance) {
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

#[test]
fn field_voltage_follows_its_inputs_at_once() {
    let (_, i) = ready(&pai_fault16(), &[("G4.excitationMode", 2.0)]);
    let efd0 = i.get_by_name("G4.Efd").unwrap();
    let ka = i.get_by_name("G4.Ka").unwrap();
    i.set_by_name("G4.Vc", 0.01).unwrap();
    let efd1 = i.get_by_name("G4.Efd").unwrap();
    assert!(
        (efd1 - efd0 - ka * 0.01).abs() < 1e-12,
        "Efd {efd0} -> {efd1}, Ka {ka}"
    );
    // Vt does not move until the states do.
    let vt0 = i.get_by_name("G4.Vt").unwrap();
    i.set_by_name("G4.Vc", 0.0).unwrap();
    assert_eq!(i.get_by_name("G4.Vt").unwrap(), vt0);
}

#[test]
fn an_uncleared_fault_ends_in_discard_with_the_terminated_flag_and_no_nan() {
    let (fmu, i) = ready(&pai_fault16(), &[("event[1].clearTime", 1000.0)]);
    let names: Vec<String> = fmu
        .variables()
        .iter()
        .filter(|v| v.causality == "output" && v.ty == Some(VarType::Real))
        .map(|v| v.name.clone())
        .collect();
    let vrs: Vec<u32> = names.iter().map(|n| fmu.reference(n).unwrap().1).collect();
    let mut t = 0.0;
    let mut status = Fmi2Status::Ok;
    for _ in 0..2000 {
        status = i.do_step(t, 0.01).unwrap();
        if status != Fmi2Status::Ok {
            break;
        }
        t += 0.01;
    }
    assert_eq!(
        status,
        Fmi2Status::Discard,
        "a bolted fault at bus 16 held for 20 s must end the run"
    );
    assert!(i.terminated().unwrap());
    assert_eq!(i.get_by_name("lossOfSynchronism").unwrap(), 1.0);
    let vals = i.get_real(&vrs).unwrap();
    assert!(vals.iter().all(|x| x.is_finite()));
    let log = i.log();
    assert!(
        log.iter().any(|m| m.status == Fmi2Status::Discard),
        "{log:?}"
    );
    assert!(i.do_step(t, 0.01).is_err(), "no step after a discard");
}

#[test]
fn a_restored_state_continues_bit_for_bit() {
    let (fmu, a) = ready(&pai_fault16(), &[]);
    let vrs: Vec<u32> = ["G4.Vt", "G2.delta", "Bus16.Vm"]
        .iter()
        .map(|n| fmu.reference(n).unwrap().1)
        .collect();
    let mut t = 0.0;
    for _ in 0..95 {
        a.do_step(t, 0.01).unwrap();
        t += 0.01;
    }
    let bytes = a.serialize_state().unwrap();
    let t_save = t;
    let run = |i: &Instance, mut t: f64| {
        let mut out = Vec::new();
        for _ in 0..60 {
            i.do_step(t, 0.01).unwrap();
            t += 0.01;
            out.extend(i.get_real(&vrs).unwrap().into_iter().map(f64::to_bits));
        }
        out
    };
    let rest_a = run(&a, t_save);
    let (_, b) = ready(&pai_fault16(), &[]);
    b.restore_serialized(&bytes).unwrap();
    assert_eq!(run(&b, t_save), rest_a, "restored trajectory differs");
}

#[test]
fn the_papers_four_disturbances_run_through_the_fmu_as_in_the_library() {
    // ne39-pai in `baseline` (stable, and rides through all of them); 3 s each, 10 ms steps.
    let stop = 3.0;
    for scenario in [
        Scenario::line16_19_3ph(),
        Scenario::line5_6_2lg(),
        Scenario::bus20_load_step(),
        Scenario::bus20_3ph(),
    ] {
        let path = export(
            "ne39-pai",
            Configuration::Baseline,
            scenario.clone(),
            &scenario.name,
        );
        let mut m = Master::new();
        m.add_fmu("plant", &path, InstantiateOptions::default())
            .unwrap();
        for s in ["G4.Vt", "G2.delta", "Bus20.Vm"] {
            m.record(&format!("plant.{s}")).unwrap();
        }
        let (rec, end) = m
            .run(&Experiment {
                start: 0.0,
                stop,
                step: 0.01,
                ordering: Ordering::GaussSeidel,
                record_every: 1,
            })
            .unwrap();
        assert_eq!(end, RunEnd::Completed, "{}", scenario.name);
        let case = load_case("ne39-pai").unwrap();
        let lib = simulate(
            &case,
            &PlantConfig::new(Configuration::Baseline),
            &scenario,
            stop,
            0.01,
        )
        .unwrap();
        let a = rec.column("plant.G4.Vt").unwrap();
        let b = lib.column("G4.Vt").unwrap();
        let worst = a
            .iter()
            .zip(&b)
            .fold(0.0f64, |w, (x, y)| w.max((x - y).abs()));
        assert!(worst < 1e-9, "{}: FMU vs library {worst:e}", scenario.name);
        // The disturbance is visible: G4's terminal voltage leaves its initial value by > 0.5 %
        // (the load step is the mildest: ≈ 0.9 %).
        let dev = a.iter().fold(0.0f64, |w, x| w.max((x - a[0]).abs()));
        assert!(
            dev > 0.005 * a[0],
            "{}: G4.Vt moved only {dev}",
            scenario.name
        );
    }
}
