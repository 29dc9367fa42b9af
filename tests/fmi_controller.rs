//! RobustExcitation.fmu loaded as a real shared library from a real zip by gridfmu's importer
//! and master: closed-form responses, step independence, switches and limits, FMU states (same
//! process and another process), reset, and instances on several threads.

use crate::common;

use std::sync::Arc;

use gridfmu::control::pss::{LeadLagPss, step_response};
use gridfmu::fmi::import::{Fmu, Instance, InstantiateOptions};
use gridfmu::fmi::master::{Experiment, InputSeries, Master, Ordering, RunEnd};
use gridfmu::fmi::types::Fmi2Status;

fn vc_closed_form(du: f64, tau: f64) -> f64 {
    // Test design: Ac = −diag(1..7), Bc = Cc = 1.
    if tau < 0.0 {
        return 0.0;
    }
    du * (1..=7)
        .map(|k| (1.0 - (-(k as f64) * tau).exp()) / k as f64)
        .sum::<f64>()
}

fn run_steps(step: f64, stop: f64) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let mut m = Master::new();
    m.add_fmu(
        "c",
        &common::controller_fmu(),
        InstantiateOptions::default(),
    )
    .unwrap();
    m.drive(InputSeries {
        target: "c.G4.dVtr".into(),
        times: vec![0.0, 0.1],
        values: vec![0.0, 0.02],
    })
    .unwrap();
    m.drive(InputSeries {
        target: "c.G2.dOmega".into(),
        times: vec![0.0, 0.2],
        values: vec![0.0, 1e-3],
    })
    .unwrap();
    m.record("c.G4.Vc").unwrap();
    m.record("c.G2.Vs").unwrap();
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
    (
        rec.column("time").unwrap(),
        rec.column("c.G4.Vc").unwrap(),
        rec.column("c.G2.Vs").unwrap(),
    )
}

#[test]
fn step_responses_match_closed_forms_at_every_communication_point() {
    let pss = LeadLagPss::default();
    for step in [1e-3, 1e-2] {
        let (t, vc, vs) = run_steps(step, 3.0);
        assert_eq!(t.len(), (3.0 / step).round() as usize + 1);
        for k in 0..t.len() {
            let want_vc = vc_closed_form(0.02, t[k] - 0.1 + 1e-12);
            let tw = t[k] - 0.2;
            let want_vs = if tw > -1e-12 {
                (1e-3 * step_response(&pss, tw.max(0.0))).clamp(pss.VsMin, pss.VsMax)
            } else {
                0.0
            };
            assert!(
                (vc[k] - want_vc).abs() < 1e-12,
                "Vc at {} (h {step}): {} vs {want_vc}",
                t[k],
                vc[k]
            );
            assert!(
                (vs[k] - want_vs).abs() < 1e-12,
                "Vs at {} (h {step}): {} vs {want_vs}",
                t[k],
                vs[k]
            );
        }
    }
}

#[test]
fn the_answer_does_not_depend_on_the_communication_step() {
    let (t1, vc1, _) = run_steps(1e-3, 2.0);
    let (t2, vc2, _) = run_steps(5e-3, 2.0);
    for (k, &t) in t2.iter().enumerate() {
        let j = (t / 1e-3).round() as usize;
        assert!((t1[j] - t).abs() < 1e-12);
        assert!(
            (vc1[j] - vc2[k]).abs() < 1e-14,
            "at {t}: {} vs {}",
            vc1[j],
            vc2[k]
        );
    }
}

fn ready(fmu: &Arc<Fmu>) -> Instance {
    let i = Instance::new(fmu, "ctrl", InstantiateOptions::default()).unwrap();
    i.setup_experiment(0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    i
}

fn refs(fmu: &Fmu, names: &[&str]) -> Vec<u32> {
    names.iter().map(|n| fmu.reference(n).unwrap().1).collect()
}

#[test]
fn limits_switches_and_feedthrough() {
    let fmu = Fmu::load(&common::controller_fmu()).unwrap();
    let i = ready(&fmu);
    let [dvtr, domega, vc, vs] = refs(&fmu, &["G4.dVtr", "G2.dOmega", "G4.Vc", "G2.Vs"])[..] else {
        unreachable!()
    };
    // A large dVtr drives Vc into VcMax = 0.5 (the design's limit).
    i.set_real(&[dvtr], &[1.0]).unwrap();
    let mut t = 0.0;
    for _ in 0..3000 {
        i.do_step(t, 1e-3).unwrap();
        t += 1e-3;
    }
    assert_eq!(i.get_real(&[vc]).unwrap()[0], 0.5);
    // Vs responds to dOmega at the same instant (direct feedthrough, declared in the XML).
    i.set_real(&[domega], &[1e-4]).unwrap();
    let pss = LeadLagPss::default();
    let hf = pss.Kstab * pss.T1 / pss.T2 * pss.T3 / pss.T4;
    assert!((i.get_real(&[vs]).unwrap()[0] - hf * 1e-4).abs() < 1e-15);
    // Switches are tunable: off means exactly 0.
    i.set_by_name("enableVc", 0.0).unwrap();
    i.set_by_name("enablePss", 0.0).unwrap();
    assert_eq!(i.get_real(&[vc, vs]).unwrap(), vec![0.0, 0.0]);
    // The limits are tunable too.
    i.set_by_name("enableVc", 1.0).unwrap();
    i.set_by_name("VcMax", 0.25).unwrap();
    assert_eq!(i.get_real(&[vc]).unwrap()[0], 0.25);
    let vcs = fmu.variable("G2.Vs").unwrap();
    assert_eq!(vcs.causality, "output");
}

fn trajectory(i: &Instance, t0: f64, n: usize, vrs: &[u32]) -> Vec<f64> {
    let dvtr = i.fmu.reference("G4.dVtr").unwrap().1;
    let domega = i.fmu.reference("G2.dOmega").unwrap().1;
    let mut out = Vec::new();
    let mut t = t0;
    for k in 0..n {
        let u = 0.01 * ((t0 + k as f64) * 0.37).sin();
        i.set_real(&[dvtr, domega], &[u, 0.1 * u]).unwrap();
        i.do_step(t, 2e-3).unwrap();
        t += 2e-3;
        out.extend(i.get_real(vrs).unwrap());
    }
    out
}

#[test]
fn serialized_state_reproduces_the_trajectory_bit_for_bit() {
    let fmu = Fmu::load(&common::controller_fmu()).unwrap();
    let vrs = refs(&fmu, &["G4.Vc", "G2.Vs"]);
    let a = ready(&fmu);
    trajectory(&a, 0.0, 500, &vrs);
    let bytes = a.serialize_state().unwrap();
    let t_save = a.last_successful_time().unwrap();
    let rest_a = trajectory(&a, t_save, 300, &vrs);
    // Another instance, restored from the bytes, continues identically.
    let b = ready(&fmu);
    b.restore_serialized(&bytes).unwrap();
    let rest_b = trajectory(&b, t_save, 300, &vrs);
    assert_eq!(
        rest_a.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
        rest_b.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
    );
    // And in another process: this test binary re-run as a child restores from a file.
    let dir = common::temp_dir("state");
    std::fs::write(dir.join("state.bin"), &bytes).unwrap();
    std::fs::write(dir.join("t"), format!("{t_save}")).unwrap();
    // The test's full name in this binary: `fmi_controller::child_restores_state`.
    let name = format!(
        "{}::child_restores_state",
        module_path!().split_once("::").map_or("", |m| m.1)
    );
    let out = std::process::Command::new(std::env::current_exe().unwrap())
        .args(["--exact", &name, "--ignored", "--nocapture"])
        .env("GRIDFMU_STATE_DIR", &dir)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "child failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let child: Vec<u64> = std::fs::read_to_string(dir.join("out"))
        .unwrap()
        .split_whitespace()
        .map(|s| s.parse().unwrap())
        .collect();
    assert_eq!(
        child,
        rest_a.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
    );
}

/// Run only as the child of the test above.
#[test]
#[ignore]
fn child_restores_state() {
    let Ok(dir) = std::env::var("GRIDFMU_STATE_DIR") else {
        return;
    };
    let dir = std::path::PathBuf::from(dir);
    let bytes = std::fs::read(dir.join("state.bin")).unwrap();
    let t: f64 = std::fs::read_to_string(dir.join("t"))
        .unwrap()
        .parse()
        .unwrap();
    let fmu = Fmu::load(&common::controller_fmu()).unwrap();
    let vrs = refs(&fmu, &["G4.Vc", "G2.Vs"]);
    let i = ready(&fmu);
    i.restore_serialized(&bytes).unwrap();
    let rest = trajectory(&i, t, 300, &vrs);
    let text: Vec<String> = rest.iter().map(|x| x.to_bits().to_string()).collect();
    std::fs::write(dir.join("out"), text.join(" ")).unwrap();
}

#[test]
fn reset_returns_to_a_fresh_instance() {
    let fmu = Fmu::load(&common::controller_fmu()).unwrap();
    let vrs = refs(&fmu, &["G4.Vc", "G2.Vs"]);
    let a = ready(&fmu);
    let first = trajectory(&a, 0.0, 200, &vrs);
    a.set_by_name("VcMax", 0.01).unwrap();
    a.reset().unwrap();
    a.setup_experiment(0.0, None).unwrap();
    a.enter_initialization_mode().unwrap();
    a.exit_initialization_mode().unwrap();
    assert_eq!(
        a.get_by_name("VcMax").unwrap(),
        0.5,
        "reset restores start values"
    );
    assert_eq!(trajectory(&a, 0.0, 200, &vrs), first);
}

#[test]
fn instances_on_several_threads_agree_with_a_lone_one() {
    let fmu = Fmu::load(&common::controller_fmu()).unwrap();
    let vrs = refs(&fmu, &["G4.Vc", "G2.Vs"]);
    let lone = trajectory(&ready(&fmu), 0.0, 2000, &vrs);
    let handles: Vec<_> = (0..4)
        .map(|_| {
            let fmu = fmu.clone();
            let vrs = vrs.clone();
            std::thread::spawn(move || {
                let insts: Vec<Instance> = (0..3).map(|_| ready(&fmu)).collect();
                insts
                    .iter()
                    .map(|i| trajectory(i, 0.0, 2000, &vrs))
                    .collect::<Vec<_>>()
            })
        })
        .collect();
    for h in handles {
        for t in h.join().unwrap() {
            assert_eq!(t, lone);
        }
    }
}

#[test]
fn an_unstable_controller_is_exported_with_a_warning_not_refused() {
    let dir = common::temp_dir("unstable");
    let path = common::export_controller(&common::first_order_design(-0.5, 1.0, 1.0), &dir);
    let fmu = Fmu::load(&path).unwrap();
    let opts = InstantiateOptions {
        logging_on: true,
        echo: false,
    };
    let i = Instance::new(&fmu, "u", opts).unwrap();
    i.setup_experiment(0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    assert_eq!(i.exit_initialization_mode().unwrap(), Fmi2Status::Warning);
    let log = i.log();
    assert!(
        log.iter().any(|m| m.message.contains("not Hurwitz")),
        "{log:?}"
    );
}

#[test]
fn guid_follows_the_interface_not_the_numbers() {
    let dir = common::temp_dir("guid");
    let g = |d: &gridfmu::control::design_file::DesignFile, sub: &str| {
        let p = common::export_controller(d, &dir.join(sub));
        Fmu::load(&p).unwrap().instantiation_token().to_string()
    };
    let a = g(&common::first_order_design(1.0, 2.0, 3.0), "a");
    let b = g(&common::first_order_design(4.0, 5.0, 6.0), "b");
    let c = g(&common::test_design(), "c");
    assert_eq!(a, b);
    assert_ne!(a, c);
}
