//! Ieee421Baseline.fmu (ESAC1A for G4, IEEEST for G2) coupled with NewEngland39.fmu in
//! configuration `baseline-fmu` through our master, against the library plant running the same
//! devices inside (configuration `baseline`); and the baseline FMU on its own: at rest at zero
//! inputs, NaN inputs refused.

use crate::common;

use std::path::PathBuf;

use gridfmu::fmi::import::{Fmu, Instance, InstantiateOptions};
use gridfmu::fmi::master::{Experiment, Master, Ordering, RunEnd};
use gridfmu::fmus::ieee421_baseline::BaselineConfig;
use gridfmu::fmus::new_england39::PlantFmuConfig;
use gridfmu::fmus::{self, FmuConfig};
use gridfmu::power::case::{Case, load_case};
use gridfmu::power::disturbance::Scenario;
use gridfmu::power::plant::{Configuration, PlantConfig, simulate};

fn export_baseline(case: &Case, tag: &str) -> PathBuf {
    fmus::export(
        &FmuConfig::Ieee421Baseline {
            baseline: Box::new(BaselineConfig::new(case).unwrap()),
        },
        common::library(),
        &common::temp_dir(tag),
        "test",
    )
    .unwrap()
}

fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .fold(0.0f64, |w, (x, y)| w.max((x - y).abs()))
}

#[test]
fn the_baseline_pair_matches_the_library_baseline() {
    let case = load_case("ne39-pai").unwrap();
    let scenario = Scenario::line5_6_2lg();
    let base = export_baseline(&case, "baseline-pair-base");
    let cfg =
        PlantFmuConfig::new(case.clone(), Configuration::BaselineFmu, scenario.clone()).unwrap();
    let plant = fmus::export(
        &FmuConfig::NewEngland39 {
            plant: Box::new(cfg),
        },
        common::library(),
        &common::temp_dir("baseline-pair-plant"),
        "test",
    )
    .unwrap();
    let stop = 10.0;
    let mut worst = Vec::new();
    for step in [0.001, 0.005] {
        let mut m = Master::new();
        m.add_fmu("plant", &plant, InstantiateOptions::default())
            .unwrap();
        m.add_fmu("base", &base, InstantiateOptions::default())
            .unwrap();
        m.connect("plant.G4.dVt", "base.G4.dVt").unwrap();
        m.connect("plant.G4.dIfd", "base.G4.dIfd").unwrap();
        m.connect("plant.G2.dOmega", "base.G2.dOmega").unwrap();
        m.connect("base.G4.dEfd", "plant.G4.dEfd").unwrap();
        m.connect("base.G2.Vs", "plant.G2.Vs").unwrap();
        for s in [
            "plant.G4.Vt",
            "plant.G2.delta",
            "plant.G4.Efd",
            "base.G2.Vs",
        ] {
            m.record(s).unwrap();
        }
        let (rec, end) = m
            .run(&Experiment {
                start: 0.0,
                stop,
                step,
                ordering: Ordering::GaussSeidel,
                record_every: 1,
            })
            .unwrap();
        assert_eq!(end, RunEnd::Completed, "step {step}");
        let lib = simulate(
            &case,
            &PlantConfig::new(Configuration::Baseline),
            &scenario,
            stop,
            step,
        )
        .unwrap();
        assert!(lib.termination.is_none());
        let vt = max_diff(
            &rec.column("plant.G4.Vt").unwrap(),
            &lib.column("G4.Vt").unwrap(),
        );
        let delta = max_diff(
            &rec.column("plant.G2.delta").unwrap(),
            &lib.column("G2.delta").unwrap(),
        );
        let efd = max_diff(
            &rec.column("plant.G4.Efd").unwrap(),
            &lib.column("G4.Efd").unwrap(),
        );
        let b = lib.column("G4.Vt").unwrap();
        let swing = b.iter().fold(0.0f64, |w, y| w.max((y - b[0]).abs()));
        println!(
            "{} at {} ms: max |diff| G4.Vt {vt:.3e} pu (swing {swing:.3e}), G2.delta {delta:.3e} rad, \
             G4.Efd {efd:.3e} pu",
            scenario.name,
            step * 1e3
        );
        // The stabiliser acts.
        let vs = rec.column("base.G2.Vs").unwrap();
        assert!(vs.iter().any(|v| v.abs() > 1e-4), "Vs stayed 0");
        worst.push((vt, delta));
    }
    let ((vt1, d1), (vt5, d5)) = (worst[0], worst[1]);
    // The coupling holds the exciter's inputs over a step (zero-order hold, one step behind in
    // Gauss–Seidel order): the difference shrinks with the step.
    // Measured (line 5–6 2LG, ne39-pai): G4.Vt 4.1e-5 pu at 1 ms, 2.2e-4 pu at 5 ms (swing
    // 0.092 pu); G2.delta 1.3e-3 rad at 1 ms, 7.2e-3 rad at 5 ms: first order in the step.
    assert!(vt1 < 2e-4 && d1 < 5e-3, "1 ms: {vt1} pu, {d1} rad");
    assert!(
        vt1 < 0.5 * vt5 && d1 < 0.5 * d5,
        "1 ms ({vt1}, {d1}) vs 5 ms ({vt5}, {d5})"
    );
}

#[test]
fn the_baseline_rests_at_zero_inputs_and_refuses_nan() {
    let case = load_case("ne39-pai").unwrap();
    let path = export_baseline(&case, "baseline-flat");
    let f = Fmu::load(&path).unwrap();
    let i = Instance::new(&f, "flat", InstantiateOptions::default()).unwrap();
    i.setup_experiment(0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    let outs = [
        f.reference("G4.dEfd").unwrap().1,
        f.reference("G2.Vs").unwrap().1,
    ];
    let (h, mut t) = (0.02, 0.0);
    let mut worst = 0.0f64;
    while t < 5.0 - 1e-9 {
        i.do_step(t, h).unwrap();
        t += h;
        for v in i.get_real(&outs).unwrap() {
            worst = worst.max(v.abs());
        }
    }
    println!("flat 5 s: max |output| {worst:.3e} pu");
    assert!(worst < 1e-10, "{worst}");
    // The operating point is the plant's.
    let op = BaselineConfig::new(&case).unwrap();
    assert_eq!(i.get_by_name("Efd0").unwrap(), op.efd0);
    assert!(op.efd0 > 0.5 && (op.vt0 - 1.0).abs() < 0.2);
    // NaN and infinite inputs are refused and leave the old value.
    let difd = f.reference("G4.dIfd").unwrap().1;
    i.set_real(&[difd], &[0.01]).unwrap();
    for bad in [f64::NAN, f64::INFINITY] {
        assert!(i.set_real(&[difd], &[bad]).is_err());
    }
    assert_eq!(i.get_real(&[difd]).unwrap()[0], 0.01);
    // dEfd follows dIfd at once (direct feedthrough through FEX): more field current, more
    // rectifier drop.
    assert!(i.get_real(&outs).unwrap()[0] < 0.0);
    i.do_step(t, h).unwrap();
}
