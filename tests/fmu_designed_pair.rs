//! The computed design exported as RobustExcitation.fmu, coupled with NewEngland39.fmu (plant side
//! of configuration `designed`) through our master: the paper's disturbances that the plant rides
//! through run to the end, and the trajectories agree with the library plant running the same
//! controllers inside (configuration `designed`).

use crate::common;

use gridfmu::control::design::{self, supplementary_from_file};
use gridfmu::fmi::import::InstantiateOptions;
use gridfmu::fmi::master::{Experiment, Master, Ordering, RunEnd};
use gridfmu::fmus::new_england39::PlantFmuConfig;
use gridfmu::fmus::{self, FmuConfig};
use gridfmu::power::case::load_case;
use gridfmu::power::disturbance::Scenario;
use gridfmu::power::plant::config::StudyGenerators;
use gridfmu::power::plant::{Configuration, PlantConfig, simulate};
use gridfmu::studies::pairs::pairing_with;

#[test]
fn the_designed_pair_rides_through_and_matches_the_library() {
    let case = load_case("ne39-paper").unwrap();
    let file = common::design_a_file();
    let dir = common::temp_dir("designed-pair");
    let ctrl = common::export_controller(&file, &dir);
    let (stop, step) = (10.0, 0.005);
    for scenario in [Scenario::line5_6_2lg(), Scenario::bus20_load_step()] {
        let cfg =
            PlantFmuConfig::new(case.clone(), Configuration::Designed, scenario.clone()).unwrap();
        let plant = fmus::export(
            &FmuConfig::NewEngland39 {
                plant: Box::new(cfg),
            },
            common::library(),
            &common::temp_dir(&format!("designed-{}", scenario.name)),
            "test",
        )
        .unwrap();
        let mut m = Master::new();
        m.add_fmu("plant", &plant, InstantiateOptions::default())
            .unwrap();
        // The pair's one wiring (it also records the controller's outputs).
        pairing_with(Configuration::Designed, &ctrl, StudyGenerators::default())
            .wire(&mut m)
            .unwrap();
        for s in ["plant.G4.Vt", "plant.G2.delta"] {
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
        assert_eq!(end, RunEnd::Completed, "{}", scenario.name);
        let mut pc = PlantConfig::new(Configuration::Designed);
        pc.supplementary = Some(supplementary_from_file(&file).unwrap());
        let lib = simulate(&case, &pc, &scenario, stop, step).unwrap();
        assert!(lib.termination.is_none(), "{}", scenario.name);
        let a = rec.column("plant.G4.Vt").unwrap();
        let b = lib.column("G4.Vt").unwrap();
        let worst = a
            .iter()
            .zip(&b)
            .fold(0.0f64, |w, (x, y)| w.max((x - y).abs()));
        let swing = b.iter().fold(0.0f64, |w, y| w.max((y - b[0]).abs()));
        println!(
            "{}: G4.Vt co-simulation vs library max |diff| {worst:.3e} pu (swing {swing:.3e} pu)",
            scenario.name
        );
        // The co-simulation holds Vc and Vs over each 5 ms step (one step behind the plant in
        // Gauss–Seidel order): a small difference, well under the disturbance's own swing.
        assert!(
            worst < 0.05 * swing,
            "{}: {worst} vs swing {swing}",
            scenario.name
        );
        // The controller acts.
        let vc = rec.column("ctrl.G4.Vc").unwrap();
        assert!(
            vc.iter().any(|v| v.abs() > 1e-4),
            "{}: Vc stayed 0",
            scenario.name
        );
        // It ends near its operating point (well damped, no drift of G4's voltage).
        let last = *a.last().unwrap();
        assert!(
            (last - a[0]).abs() < 0.05,
            "{}: G4.Vt ends at {last}",
            scenario.name
        );
    }
}

#[test]
fn the_pairs_pulse_response_carries_the_closed_loop_modes() {
    // A 0.01 pu, 0.1 s pulse in G3's Vs (its AVR summing junction) at t = 1 s, the pair of
    // exported FMUs in closed loop through our master (5 ms steps); G2's speed fitted by the matrix
    // pencil from the end of the pulse; its strongest oscillatory modes against the modes of the
    // full plant linearised with the same controllers inside (configuration `designed`).
    use gridfmu::control::identification::{PencilOptions, matrix_pencil};
    use gridfmu::fmi::master::InputSeries;
    let case = load_case("ne39-paper").unwrap();
    let d = &common::default_designs().0;
    let file = common::design_a_file();
    let ctrl = common::export_controller(&file, &common::temp_dir("pulse-pair-ctrl"));
    let pcfg =
        PlantFmuConfig::new(case.clone(), Configuration::Designed, Scenario::flat()).unwrap();
    let plant = fmus::export(
        &FmuConfig::NewEngland39 {
            plant: Box::new(pcfg),
        },
        common::library(),
        &common::temp_dir("pulse-pair-plant"),
        "test",
    )
    .unwrap();
    let (step, stop, start, length) = (0.005, 16.0, 1.0, 0.1);
    let mut m = Master::new();
    m.add_fmu("plant", &plant, InstantiateOptions::default())
        .unwrap();
    // The pair's one wiring (it also records the controller's outputs).
    pairing_with(Configuration::Designed, &ctrl, StudyGenerators::default())
        .wire(&mut m)
        .unwrap();
    m.drive(InputSeries {
        target: "plant.G3.Vs".into(),
        times: vec![0.0, start, start + length],
        values: vec![0.0, 0.01, 0.0],
    })
    .unwrap();
    m.record("plant.G4.dOmega").unwrap();
    let (rec, end) = m
        .run(&Experiment {
            start: 0.0,
            stop,
            step,
            ordering: Ordering::GaussSeidel,
            record_every: 1,
        })
        .unwrap();
    assert_eq!(end, RunEnd::Completed);
    let time = rec.column("time").unwrap();
    let y = rec.column("plant.G4.dOmega").unwrap();
    let k0 = time
        .iter()
        .position(|&t| t >= start + length - 1e-9)
        .unwrap();
    let every = 10; // 0.05 s samples
    let ys: Vec<f64> = y[k0..].iter().step_by(every).copied().collect();
    // Model order by singular values down to 1e-5 of the largest: the response holds a dozen
    // modes of similar damping, and an order that leaves most of them out biases the one fitted.
    let opts = PencilOptions {
        order: gridfmu::control::identification::ModelOrder::Threshold(1e-5),
        pencil: None,
    };
    let id = matrix_pencil(&ys, step * every as f64, &opts).unwrap();
    // The least-damped oscillatory mode of the linearised closed loop that stands apart in
    // frequency (no other oscillatory mode of ζ < 0.5 within 1 rad/s): one signal separates such a
    // mode. With the default design every oscillatory mode has ζ ≥ 0.13 and most lie in a cluster
    // between 6 and 10 rad/s, which the pencil blends (as in fmu_pulse_modes.rs); the 0.55 Hz
    // inter-area mode (G1 against the rest, with G4's controller) stands apart.
    let lin = design::nonzero(&d.closed_loop);
    let osc: Vec<(f64, f64, f64)> = lin
        .iter()
        .filter(|l| l.im > 0.5 && l.damping < 0.5)
        .map(|l| (l.re, l.im, l.damping))
        .collect();
    let &(re, im, damping) = osc
        .iter()
        .filter(|l| osc.iter().filter(|o| (o.1 - l.1).abs() <= 1.0).count() == 1)
        .min_by(|a, b| a.2.total_cmp(&b.2))
        .expect("an isolated oscillatory mode");
    struct Target {
        re: f64,
        im: f64,
        damping: f64,
    }
    let target = Target { re, im, damping };
    let m = id.nearest(target.re, target.im).expect("identified modes");
    println!(
        "identified {:+.4} ± j{:.4} (ζ {:.4}) — linearised {:+.4} ± j{:.4} (ζ {:.4})",
        m.re, m.im, m.damping, target.re, target.im, target.damping
    );
    assert!((m.im - target.im).abs() < 0.01 * target.im, "frequency");
    assert!((m.damping - target.damping).abs() < 0.005, "damping");
}
