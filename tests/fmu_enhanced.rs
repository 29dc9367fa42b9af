//! The enhanced controller (docs/design.md, "The enhanced controller") as RobustExcitation.fmu
//! and inside the plant: the pair of exported FMUs in gridfmu's master against the plant running
//! the same controller as a sampled device (configuration `enhanced`), figure by figure within the
//! comparisons' resolutions (`studies::experiments::resolution`, which this test stands behind);
//! the supervision's states in the FMU state; the linear part the plant linearises with; the
//! plant's full state with a sampled controller in it.

use crate::common;

use gridfmu::control::metrics::response_metrics;
use gridfmu::fmi::import::{Fmu, Instance, InstantiateOptions};
use gridfmu::fmi::master::{Experiment, Master, Ordering, RunEnd};
use gridfmu::fmus::new_england39::PlantFmuConfig;
use gridfmu::fmus::{self, FmuConfig};
use gridfmu::power::case::{LinearVoltageController, load_case};
use gridfmu::power::devices::supervised_vc::{SupervisedVcParams, Supervision};
use gridfmu::power::disturbance::Scenario;
use gridfmu::power::plant::config::{Enhanced, StudyGenerators};
use gridfmu::power::plant::{Configuration, Plant, PlantConfig, PlantInputs, StepReport, simulate};
use gridfmu::studies::experiments::{disturbance_end, resolution};
use gridfmu::studies::pairs::pairing_with;

/// The plant of `enhanced` with the default design's controllers inside.
fn enhanced_config() -> PlantConfig {
    let mut pc = PlantConfig::new(Configuration::Enhanced);
    pc.supplementary = Some(
        gridfmu::control::design::supplementary_from_file(&common::default_design_file()).unwrap(),
    );
    pc
}

#[test]
fn the_enhanced_pair_matches_the_plant_running_it_inside() {
    let case = load_case("ne39-paper").unwrap();
    let file = common::default_design_file();
    assert!(
        file.enhanced.is_some(),
        "the default design carries the enhanced controller"
    );
    let ctrl = common::export_controller(&file, &common::temp_dir("enhanced-pair-ctrl"));
    let pc = enhanced_config();
    let step = 0.005;
    for name in ["line16-19-3ph", "bus20-load-step", "bus20-3ph"] {
        let scenario = Scenario::named(name).unwrap();
        let stop = scenario.default_stop;
        let cfg =
            PlantFmuConfig::new(case.clone(), Configuration::Enhanced, scenario.clone()).unwrap();
        let plant = fmus::export(
            &FmuConfig::NewEngland39 {
                plant: Box::new(cfg),
            },
            common::library(),
            &common::temp_dir(&format!("enhanced-{name}")),
            "test",
        )
        .unwrap();
        let mut m = Master::new();
        m.add_fmu("plant", &plant, InstantiateOptions::default())
            .unwrap();
        pairing_with(Configuration::Enhanced, &ctrl, StudyGenerators::default())
            .wire(&mut m)
            .unwrap();
        for s in ["plant.G4.Vt", "plant.G4.P", "plant.G4.Efd"] {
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
        assert_eq!(end, RunEnd::Completed, "{name}");
        let lib = simulate(&case, &pc, &scenario, stop, step).unwrap();
        assert!(lib.termination.is_none(), "{name}");
        let t = rec.column("time").unwrap();
        let (va, vb) = (
            rec.column("plant.G4.Vt").unwrap(),
            lib.column("G4.Vt").unwrap(),
        );
        let (pa, pb) = (
            rec.column("plant.G4.P").unwrap(),
            lib.column("G4.P").unwrap(),
        );
        let worst = va
            .iter()
            .zip(&vb)
            .fold(0.0f64, |w, (x, y)| w.max((x - y).abs()));
        // The same controller code at the same step: what differs is G2's PSS (zero-order hold in
        // the FMU, continuous in the plant). The figures the report compares agree within the
        // resolutions it states.
        let t_end = disturbance_end(&scenario);
        let k = t.partition_point(|&x| x < t_end - 1e-9);
        let min_after = |v: &[f64]| v[k..].iter().copied().fold(f64::INFINITY, f64::min);
        let za = response_metrics(&t, &pa, 1.0, 0.02, 5.0, 1.5)
            .damping
            .unwrap();
        let zb = response_metrics(&lib.time, &pb, 1.0, 0.02, 5.0, 1.5)
            .damping
            .unwrap();
        let offset = |v: &[f64]| v.last().unwrap() - v[0];
        println!(
            "{name}: max |ΔG4.Vt| {worst:.2e} pu; min after {:.5} vs {:.5} pu; offset {:+.5} vs \
             {:+.5} pu; ζ of G4.P {za:.4} vs {zb:.4}",
            min_after(&va),
            min_after(&vb),
            offset(&va),
            offset(&vb)
        );
        assert!(worst < resolution::VOLTAGE_PU, "{name}: {worst}");
        assert!((min_after(&va) - min_after(&vb)).abs() < resolution::VOLTAGE_PU / 3.0);
        assert!((offset(&va) - offset(&vb)).abs() < resolution::VOLTAGE_PU / 3.0);
        assert!(
            (za - zb).abs() < resolution::DAMPING,
            "{name}: ζ {za} vs {zb}"
        );
        // The enhanced controller regulates: the load step leaves no offset (goal 0.002 pu).
        if name == "bus20-load-step" {
            assert!(offset(&va).abs() < 0.002, "offset {}", offset(&va));
        }
    }
}

fn ready(fmu: &std::sync::Arc<Fmu>, supervision: bool) -> Instance {
    let i = Instance::new(fmu, "ctrl", InstantiateOptions::default()).unwrap();
    let (_, sup) = fmu.reference("supervision").unwrap();
    i.set_boolean(&[sup], &[supervision]).unwrap();
    i.setup_experiment(0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    i
}

/// A dip of 0.3 pu for 0.1 s from `t0 + 0.05` s, then a recovery, 5 ms steps: Vc and Vs.
fn dip_trajectory(i: &Instance, t0: f64, n: usize) -> Vec<f64> {
    let r = |s: &str| i.fmu.reference(s).unwrap().1;
    let (dvtr, domega, vc, vs) = (r("G4.dVtr"), r("G2.dOmega"), r("G4.Vc"), r("G2.Vs"));
    let mut out = Vec::new();
    for k in 0..n {
        let t = t0 + k as f64 * 0.005;
        let u = if (0.05..0.15).contains(&(t % 1.0)) {
            -0.3
        } else {
            -0.01 * (t * 3.1).sin()
        };
        i.set_real(&[dvtr, domega], &[u, 1e-3 * (t * 7.0).sin()])
            .unwrap();
        i.do_step(t, 0.005).unwrap();
        out.extend(i.get_real(&[vc, vs]).unwrap());
    }
    out
}

#[test]
fn the_supervision_and_the_integral_are_in_the_fmu_state() {
    let ctrl = common::export_controller(
        &common::default_design_file(),
        &common::temp_dir("enhanced-state-ctrl"),
    );
    let fmu = Fmu::load(&ctrl).unwrap();
    // With the supervision on: the dip forces the ceiling, the state is taken while it holds.
    let a = ready(&fmu, true);
    let before = dip_trajectory(&a, 0.0, 24); // to 0.12 s: inside the dip
    let ceiling: f64 = fmu.variable("VcMax").unwrap().start[0].parse().unwrap();
    assert_eq!(
        before[before.len() - 2],
        ceiling,
        "the dip forces the ceiling"
    );
    let bytes = a.serialize_state().unwrap();
    let t = a.last_successful_time().unwrap();
    let rest_a = dip_trajectory(&a, t, 200);
    let b = ready(&fmu, true);
    b.restore_serialized(&bytes).unwrap();
    let rest_b = dip_trajectory(&b, t, 200);
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&rest_a), bits(&rest_b));
    // The hand-back is bumpless: from the end of the dip (0.15 s) to the next (1.05 s) no output
    // step is larger than the ramp's (ceiling to command over rampTime = 0.2 s: 0.0027 pu per
    // 5-ms step) plus the regulator's motion; the dip itself jumps to the ceiling, as it must.
    let vc: Vec<f64> = rest_a.iter().step_by(2).copied().collect();
    let k_end = ((0.15 - t) / 0.005).round() as usize;
    let k_next = ((1.05 - t) / 0.005).round() as usize;
    let steps = vc[k_end..k_next]
        .windows(2)
        .map(|w| (w[1] - w[0]).abs())
        .fold(0.0, f64::max);
    assert!(steps < 0.01, "largest Vc step after the dip {steps}");
    assert!(vc[k_end] == ceiling && vc[k_next - 1] < ceiling - 0.05);
    // Supervision off (the default): in the dip the regulator's own term (−kp·dVtr = 0.3 pu)
    // puts Vc on the ceiling too; after it the observer, which ran through the dip, differs.
    let on = dip_trajectory(&ready(&fmu, true), 0.0, 100);
    let off = dip_trajectory(&ready(&fmu, false), 0.0, 100);
    assert_eq!(off[2 * 23], ceiling);
    assert_ne!(bits(&off), bits(&on));
}

/// A small supervised PI controller (on a limit the integral is held), for the plant's own tests.
fn pi(supervision: Supervision) -> SupervisedVcParams {
    SupervisedVcParams {
        ac: vec![vec![0.0, 0.0], vec![1.0, -5.0]],
        bc: vec![1.0, 0.0],
        cc: vec![0.0, -2.0],
        dc: 0.0,
        bw: vec![0.0, 0.0],
        integrator: Some(0),
        authority: None,
        vc_min: -0.17,
        vc_max: 0.107,
        supervision,
    }
}

fn with_controller(p: SupervisedVcParams) -> PlantConfig {
    let file = common::design_a_file();
    let mut sup = gridfmu::control::design::supplementary_from_file(&file).unwrap();
    sup.enhanced = Some(Enhanced {
        controller: p,
        pss: file.pss.clone(),
    });
    let mut pc = PlantConfig::new(Configuration::Enhanced);
    pc.supplementary = Some(sup);
    pc
}

#[test]
fn the_plant_linearises_a_sampled_controller_as_its_continuous_linear_part() {
    // Dc = 0, Bw = 0: the same controller as the plant's continuous linear controller of
    // configuration `vc`-like placement; the two linearisations have the same eigenvalues.
    let case = load_case("ne39-paper").unwrap();
    let p = pi(Supervision::off());
    let mut sampled = Plant::new(&case, &with_controller(p.clone())).unwrap();
    let j1 = sampled.linearise(1e-6).unwrap();
    assert_eq!(j1.nrows(), sampled.state().len() + 2);
    assert_eq!(sampled.linear_state_names().len(), j1.nrows());
    let mut sup = with_controller(p.clone()).supplementary.unwrap();
    sup.voltage_controller = LinearVoltageController {
        ac: p.ac.clone(),
        bc: p.bc.clone(),
        cc: p.cc.clone(),
        vc_min: p.vc_min,
        vc_max: p.vc_max,
    };
    sup.pss = sup.enhanced.take().unwrap().pss;
    let mut pc = PlantConfig::new(Configuration::Designed);
    pc.supplementary = Some(sup);
    let mut continuous = Plant::new(&case, &pc).unwrap();
    let j2 = continuous.linearise(1e-6).unwrap();
    assert_eq!(j1.nrows(), j2.nrows());
    let eig = |j: &nalgebra::DMatrix<f64>| {
        let mut e: Vec<(f64, f64)> = j
            .complex_eigenvalues()
            .iter()
            .map(|c| (c.re, c.im))
            .collect();
        e.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
        e
    };
    let (e1, e2) = (eig(&j1), eig(&j2));
    let worst = e1
        .iter()
        .zip(&e2)
        .map(|(a, b)| (a.0 - b.0).hypot(a.1 - b.1) / (1.0 + b.0.hypot(b.1)))
        .fold(0.0, f64::max);
    assert!(worst < 1e-6, "eigenvalues differ by {worst:e} (relative)");
}

#[test]
fn a_plant_restored_from_its_full_state_continues_bit_for_bit_with_the_supervision_on() {
    let case = load_case("ne39-paper").unwrap();
    let pc = with_controller(pi(Supervision::default()));
    let mut a = Plant::new(&case, &pc).unwrap();
    a.schedule(&Scenario::bus20_3ph()).unwrap();
    let inputs = PlantInputs::zeros(a.generator_count());
    let mut t = 0.0;
    // To 1.1 s: inside the fault, the supervision forcing.
    for _ in 0..22 {
        assert!(matches!(
            a.step(t, 0.05, &inputs).unwrap(),
            StepReport::Completed { .. }
        ));
        t += 0.05;
    }
    let saved = a.full_state();
    let mut b = Plant::new(&case, &pc).unwrap();
    b.schedule(&Scenario::bus20_3ph()).unwrap();
    b.set_full_state(&saved).unwrap();
    let mut tb = t;
    for _ in 0..60 {
        a.step(t, 0.05, &inputs).unwrap();
        b.step(tb, 0.05, &inputs).unwrap();
        t += 0.05;
        tb += 0.05;
        let (x, y) = (a.outputs().values(), b.outputs().values());
        assert_eq!(
            x.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
            y.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
            "at t = {t}"
        );
    }
    // A full state of another length (a plant without the sampled controller) is refused.
    let mut c = Plant::new(&case, &PlantConfig::new(Configuration::Avr)).unwrap();
    c.schedule(&Scenario::bus20_3ph()).unwrap();
    assert!(c.set_full_state(&saved).is_err());
}
