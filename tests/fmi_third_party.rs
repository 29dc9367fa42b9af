//! gridfmu's importer and master run an FMU they did not make: a first-order lag written in C
//! (tests/fixtures/c_fmu), compiled here with gcc and zipped into a real .fmu.

use crate::common;

use std::path::PathBuf;
use std::process::Command;

use gridfmu::fmi::import::{Fmu, InstantiateOptions};
use gridfmu::fmi::master::{Experiment, InputSeries, Master, Ordering, RunEnd};
use gridfmu::fmi::package::write_zip;

fn build_c_fmu() -> Option<PathBuf> {
    let src = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/c_fmu");
    let dir = common::temp_dir("cfmu");
    let so = dir.join("FirstOrderLag.so");
    let status = Command::new("gcc")
        .args([
            "-shared", "-fPIC", "-O2", "-Wall", "-Wextra", "-Werror", "-o",
        ])
        .arg(&so)
        .arg(src.join("first_order_lag.c"))
        .arg("-lm")
        .status();
    match status {
        Ok(s) if s.success() => {}
        other => {
            eprintln!("gcc unavailable or failed ({other:?}): skipping");
            return None;
        }
    }
    let fmu = dir.join("FirstOrderLag.fmu");
    write_zip(
        &fmu,
        &[
            (
                "modelDescription.xml".into(),
                std::fs::read(src.join("modelDescription.xml")).unwrap(),
            ),
            (
                "binaries/linux64/FirstOrderLag.so".into(),
                std::fs::read(&so).unwrap(),
            ),
        ],
    )
    .unwrap();
    Some(fmu)
}

#[test]
fn master_runs_a_c_fmu_built_with_gcc() {
    let Some(path) = build_c_fmu() else { return };
    let fmu = Fmu::load(&path).unwrap();
    assert_eq!(fmu.name(), "FirstOrderLag");
    let mut m = Master::new();
    m.add_instance("lag", &fmu, InstantiateOptions::default())
        .unwrap();
    m.set_parameter("lag.K", 3.0).unwrap();
    m.set_parameter("lag.T", 0.25).unwrap();
    m.drive(InputSeries {
        target: "lag.u".into(),
        times: vec![0.0, 0.5],
        values: vec![0.0, 1.0],
    })
    .unwrap();
    m.record("lag.y").unwrap();
    m.record("lag.steps").unwrap();
    let (rec, end) = m
        .run(&Experiment {
            start: 0.0,
            stop: 2.0,
            step: 0.01,
            ordering: Ordering::GaussSeidel,
            record_every: 1,
        })
        .unwrap();
    assert_eq!(end, RunEnd::Completed);
    let t = rec.column("time").unwrap();
    let y = rec.column("lag.y").unwrap();
    for k in 0..t.len() {
        let want = if t[k] < 0.5 - 1e-9 {
            0.0
        } else {
            3.0 * (1.0 - (-(t[k] - 0.5) / 0.25).exp())
        };
        assert!((y[k] - want).abs() < 1e-9, "t {}: {} vs {want}", t[k], y[k]);
    }
    assert_eq!(*rec.column("lag.steps").unwrap().last().unwrap(), 200.0);
}

#[test]
fn controller_and_c_fmu_coupled_in_both_orderings() {
    // The C lag turns the controller's Vc into the controller's own dVtr input: a closed loop
    // across two FMUs from two exporters. Gauss–Seidel and Jacobi differ by one step of delay,
    // so they agree closely but not exactly.
    let Some(path) = build_c_fmu() else { return };
    let mut results = Vec::new();
    for ord in [Ordering::GaussSeidel, Ordering::Jacobi] {
        let mut m = Master::new();
        m.add_fmu("ctrl", &common::controller_fmu(), Default::default())
            .unwrap();
        m.add_fmu("lag", &path, Default::default()).unwrap();
        m.set_parameter("lag.K", -0.5).unwrap();
        m.set_parameter("lag.y0", 0.05).unwrap();
        m.connect("ctrl.G4.Vc", "lag.u").unwrap();
        m.connect("lag.y", "ctrl.G4.dVtr").unwrap();
        m.record("ctrl.G4.Vc").unwrap();
        let (rec, end) = m
            .run(&Experiment {
                start: 0.0,
                stop: 5.0,
                step: 1e-3,
                ordering: ord,
                record_every: 10,
            })
            .unwrap();
        assert_eq!(end, RunEnd::Completed);
        results.push(rec.column("ctrl.G4.Vc").unwrap());
    }
    let (gs, j) = (&results[0], &results[1]);
    let peak = gs.iter().fold(0.0f64, |a, &b| a.max(b.abs()));
    assert!(peak > 1e-3, "the loop is excited");
    let diff = gs
        .iter()
        .zip(j)
        .fold(0.0f64, |a, (x, y)| a.max((x - y).abs()));
    assert!(
        diff > 0.0 && diff < 0.05 * peak,
        "GS vs Jacobi differ by {diff} (peak {peak})"
    );
}

#[test]
fn wiring_errors_name_what_is_wrong() {
    let mut m = Master::new();
    m.add_fmu("ctrl", &common::controller_fmu(), Default::default())
        .unwrap();
    let e = m
        .connect("ctrl.G4.Vc", "ctrl.G9.dVtr")
        .unwrap_err()
        .to_string();
    assert!(e.contains("G9.dVtr"), "{e}");
    let e = m
        .connect("ctrl.G4.dVtr", "ctrl.G2.dOmega")
        .unwrap_err()
        .to_string();
    assert!(e.contains("not an output"), "{e}");
    let e = m
        .connect("plant.G4.Vc", "ctrl.G4.dVtr")
        .unwrap_err()
        .to_string();
    assert!(e.contains("no instance `plant`"), "{e}");
    let e = m
        .add_fmu(
            "x",
            std::path::Path::new("/nonexistent.fmu"),
            Default::default(),
        )
        .unwrap_err()
        .to_string();
    assert!(e.contains("not found"), "{e}");
}
