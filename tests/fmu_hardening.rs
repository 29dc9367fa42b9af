//! The FMUs cannot hurt their host (issue 6, items 3–6): instances on several threads agree bit
//! for bit with a lone one; instantiate/free churn does not grow the resident set; a plant state
//! restored in another process continues bit for bit and bad states are refused with the
//! instance untouched; a coupled plant + controller soak keeps its equilibrium; and inputs that
//! collapse the plant end in fmi2Discard + fmi2Terminated + `lossOfSynchronism`, never NaN, never
//! a hang, and the CLI says so.
//!
//! Measurements that must not be disturbed by the other tests of this binary (RSS) run in a
//! child process: this test binary re-run with `--exact NAME --ignored` and
//! `GRIDFMU_HARDENING_CHILD` set.

use crate::common;

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::{Arc, OnceLock};

use gridfmu::fmi::import::{Fmu, Instance, InstantiateOptions};
use gridfmu::fmi::types::Fmi2Status;
use gridfmu::fmi::variables::VarType;
use gridfmu::fmus::new_england39::PlantFmuConfig;
use gridfmu::fmus::{self, FmuConfig};
use gridfmu::power::case::load_case;
use gridfmu::power::disturbance::Scenario;
use gridfmu::power::plant::config::Configuration;

/// Allowed growth of the resident set between the early and the late measurement (KiB).
const RSS_GROWTH_BOUND_KIB: u64 = 1024;

fn export_plant(case: &str, config: Configuration, tag: &str) -> PathBuf {
    let cfg = PlantFmuConfig::new(load_case(case).unwrap(), config, Scenario::flat()).unwrap();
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

/// ne39-pai in `none`, no built-in disturbance (the tests arm the event slots).
fn pai_none() -> PathBuf {
    static P: OnceLock<PathBuf> = OnceLock::new();
    P.get_or_init(|| export_plant("ne39-pai", Configuration::None, "h-pai-none"))
        .clone()
}

fn pai_baseline() -> PathBuf {
    static P: OnceLock<PathBuf> = OnceLock::new();
    P.get_or_init(|| export_plant("ne39-pai", Configuration::Baseline, "h-pai-base"))
        .clone()
}

fn paper_baseline() -> PathBuf {
    static P: OnceLock<PathBuf> = OnceLock::new();
    P.get_or_init(|| export_plant("ne39-paper", Configuration::Baseline, "h-paper-base"))
        .clone()
}

/// Slot settings of a 3-phase fault at bus 16 from 1.0 s to 1.15 s.
const FAULT16: &[(&str, f64)] = &[
    ("event[1].kind", 1.0),
    ("event[1].bus", 16.0),
    ("event[1].time", 1.0),
    ("event[1].clearTime", 1.15),
];

fn ready(fmu: &Arc<Fmu>, params: &[(&str, f64)]) -> Instance {
    let i = Instance::new(fmu, "plant", InstantiateOptions::default()).unwrap();
    i.setup_experiment(0.0, None).unwrap();
    for (n, v) in params {
        i.set_by_name(n, *v).unwrap();
    }
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    i
}

fn refs(fmu: &Fmu, names: &[&str]) -> Vec<u32> {
    names.iter().map(|n| fmu.reference(n).unwrap().1).collect()
}

/// Value references of every Real output.
fn real_outputs(fmu: &Fmu) -> Vec<u32> {
    fmu.variables()
        .iter()
        .filter(|v| v.causality == "output" && v.ty == Some(VarType::Real))
        .map(|v| v.value_reference)
        .collect()
}

const WATCH: &[&str] = &[
    "G4.Vt", "G2.delta", "Bus16.Vm", "G9.P", "G4.Efd", "G1.omega",
];

/// `n` steps of 10 ms from `t`, the watched signals as bits after each.
fn bits(i: &Instance, mut t: f64, n: usize, vrs: &[u32]) -> Vec<u64> {
    let mut out = Vec::with_capacity(n * vrs.len());
    for _ in 0..n {
        assert_eq!(i.do_step(t, 0.01).unwrap(), Fmi2Status::Ok);
        t += 0.01;
        out.extend(i.get_real(vrs).unwrap().into_iter().map(f64::to_bits));
    }
    out
}

/// Resident set size of this process (KiB), from /proc/self/statm (pages × page size).
fn rss_kib() -> u64 {
    let s = std::fs::read_to_string("/proc/self/statm").unwrap();
    let pages: u64 = s.split_whitespace().nth(1).unwrap().parse().unwrap();
    // The page size: statm counts pages; /proc/self/status has VmRSS in kB. Use both to
    // derive it rather than assume 4 KiB.
    let status = std::fs::read_to_string("/proc/self/status").unwrap();
    let kb: u64 = status
        .lines()
        .find_map(|l| l.strip_prefix("VmRSS:"))
        .and_then(|v| v.split_whitespace().next())
        .and_then(|v| v.parse().ok())
        .unwrap_or(pages * 4);
    let page_kib = if pages > 0 {
        (kb as f64 / pages as f64).round().max(1.0) as u64
    } else {
        4
    };
    pages * page_kib
}

/// Run an ignored test of this binary as a child process; its stdout on success.
fn child(test: &str, envs: &[(&str, &Path)]) -> String {
    // The test's full name in this binary: `fmu_hardening::<test>`.
    let name = format!(
        "{}::{test}",
        module_path!().split_once("::").map_or("", |m| m.1)
    );
    let mut c = Command::new(std::env::current_exe().unwrap());
    c.args([
        "--exact",
        &name,
        "--ignored",
        "--nocapture",
        "--test-threads=1",
    ])
    .env("GRIDFMU_HARDENING_CHILD", "1");
    for (k, v) in envs {
        c.env(k, v);
    }
    let out = c.output().unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    assert!(
        out.status.success(),
        "child {test} failed:\n{stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    stdout
}

fn is_child() -> bool {
    std::env::var_os("GRIDFMU_HARDENING_CHILD").is_some()
}

// ---------------------------------------------------------------------------------------------
// 3. Concurrency

#[test]
fn plant_instances_on_several_threads_agree_bit_for_bit_with_a_lone_one() {
    let fmu = Fmu::load(&pai_none()).unwrap();
    let vrs = refs(&fmu, WATCH);
    let steps = 300; // 3 s at 10 ms, through the bus-16 fault
    let lone = bits(&ready(&fmu, FAULT16), 0.0, steps, &vrs);
    let handles: Vec<_> = (0..3)
        .map(|_| {
            let fmu = fmu.clone();
            let vrs = vrs.clone();
            std::thread::spawn(move || {
                // Two instances per thread, stepped interleaved.
                let insts: Vec<Instance> = (0..2).map(|_| ready(&fmu, FAULT16)).collect();
                let mut outs = vec![Vec::new(); insts.len()];
                let mut t = 0.0;
                for _ in 0..steps {
                    for (i, o) in insts.iter().zip(&mut outs) {
                        assert_eq!(i.do_step(t, 0.01).unwrap(), Fmi2Status::Ok);
                        o.extend(i.get_real(&vrs).unwrap().into_iter().map(f64::to_bits));
                    }
                    t += 0.01;
                }
                outs
            })
        })
        .collect();
    let mut n = 0;
    for h in handles {
        for t in h.join().unwrap() {
            assert!(
                t == lone,
                "a concurrent plant instance differs from the lone one"
            );
            n += 1;
        }
    }
    assert_eq!(n, 6);
    // The fault is really in the trajectory: Bus16.Vm (index 2) collapses at ≈ 1.05 s.
    let v16 = f64::from_bits(lone[104 * vrs.len() + 2]);
    assert!(v16 < 0.05, "V16 during the fault {v16}");
}

/// Instantiate / set up / initialise / a few steps (inputs moving) / save+restore / free.
fn churn(fmu: &Arc<Fmu>, cycles: usize, params: &[(&str, f64)]) {
    let inputs: Vec<u32> = fmu
        .variables()
        .iter()
        .filter(|v| v.causality == "input" && v.ty == Some(VarType::Real))
        .map(|v| v.value_reference)
        .collect();
    for k in 0..cycles {
        let opts = InstantiateOptions {
            logging_on: k % 2 == 0,
            echo: false,
        };
        let i = Instance::new(fmu, &format!("churn{k}"), opts).unwrap();
        i.setup_experiment(0.0, None).unwrap();
        for (n, v) in params {
            i.set_by_name(n, *v).unwrap();
        }
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
        let mut t = 0.0;
        for s in 0..5 {
            let u = vec![1e-4 * s as f64; inputs.len()];
            i.set_real(&inputs, &u).unwrap();
            i.do_step(t, 0.01).unwrap();
            t += 0.01;
        }
        let st = i.serialize_state().unwrap();
        i.restore_serialized(&st).unwrap();
        assert!(i.do_step(t + 1.0, 0.01).is_err(), "a wrong time is refused");
        drop(i);
    }
}

#[test]
fn instantiate_free_churn_does_not_grow_the_resident_set() {
    let out = child("churn_child", &[]);
    print!("{out}");
    assert!(out.contains("churn ok"), "{out}");
}

/// The measurement, in a process of its own. Controller: 1 000 cycles, RSS, then to 10 000.
/// Plant: 100 warm-up cycles, RSS, then to 1 000 (a plant cycle — build, initialise, 5 steps,
/// save/restore — costs ≈ 8 ms in release on the shared CI machine, so 10 000 would take over a
/// minute).
#[test]
#[ignore]
fn churn_child() {
    if !is_child() {
        return;
    }
    let t0 = std::time::Instant::now();
    let ctrl = Fmu::load(&common::controller_fmu()).unwrap();
    churn(&ctrl, 1000, &[]);
    let c1 = rss_kib();
    churn(&ctrl, 9000, &[]);
    let c2 = rss_kib();
    let tc = t0.elapsed().as_secs_f64();
    let plant = Fmu::load(&pai_none()).unwrap();
    churn(&plant, 100, FAULT16);
    let p1 = rss_kib();
    churn(&plant, 900, FAULT16);
    let p2 = rss_kib();
    let tp = t0.elapsed().as_secs_f64() - tc;
    println!(
        "churn: RobustExcitation RSS {c1} KiB after 1000 cycles, {c2} KiB after 10000 \
         (growth {} KiB, {tc:.2} s)",
        c2 as i64 - c1 as i64
    );
    println!(
        "churn: NewEngland39 RSS {p1} KiB after 100 cycles, {p2} KiB after 1000 \
         (growth {} KiB, {tp:.2} s)",
        p2 as i64 - p1 as i64
    );
    assert!(
        c2.saturating_sub(c1) < RSS_GROWTH_BOUND_KIB,
        "controller churn grew RSS by {} KiB",
        c2 - c1
    );
    assert!(
        p2.saturating_sub(p1) < RSS_GROWTH_BOUND_KIB,
        "plant churn grew RSS by {} KiB",
        p2 - p1
    );
    println!("churn ok");
}

// ---------------------------------------------------------------------------------------------
// 4. State (plant)

const SAVE_AFTER: usize = 95; // 0.95 s: just before the bus-16 fault
const CONTINUE: usize = 60;

#[test]
fn a_plant_state_restored_in_another_process_continues_bit_for_bit() {
    let path = pai_none();
    let fmu = Fmu::load(&path).unwrap();
    let vrs = refs(&fmu, WATCH);
    let a = ready(&fmu, FAULT16);
    bits(&a, 0.0, SAVE_AFTER, &vrs);
    let t_save = a.last_successful_time().unwrap();
    let bytes = a.serialize_state().unwrap();
    let rest = bits(&a, t_save, CONTINUE, &vrs);
    let dir = common::temp_dir("h-state");
    std::fs::write(dir.join("state.bin"), &bytes).unwrap();
    std::fs::write(dir.join("t"), t_save.to_bits().to_string()).unwrap();
    std::fs::write(dir.join("fmu"), path.to_str().unwrap()).unwrap();
    child("plant_state_child", &[("GRIDFMU_STATE_DIR", &dir)]);
    let theirs: Vec<u64> = std::fs::read_to_string(dir.join("out"))
        .unwrap()
        .split_whitespace()
        .map(|s| s.parse().unwrap())
        .collect();
    assert_eq!(theirs.len(), rest.len());
    assert!(
        theirs == rest,
        "the restored trajectory differs in the child process"
    );
}

#[test]
#[ignore]
fn plant_state_child() {
    let Ok(dir) = std::env::var("GRIDFMU_STATE_DIR") else {
        return;
    };
    let dir = PathBuf::from(dir);
    let bytes = std::fs::read(dir.join("state.bin")).unwrap();
    let t = f64::from_bits(
        std::fs::read_to_string(dir.join("t"))
            .unwrap()
            .parse()
            .unwrap(),
    );
    let path = PathBuf::from(std::fs::read_to_string(dir.join("fmu")).unwrap());
    let fmu = Fmu::load(&path).unwrap();
    let vrs = refs(&fmu, WATCH);
    // A fresh instance, initialised with the same parameters, then the state.
    let i = ready(&fmu, FAULT16);
    i.restore_serialized(&bytes).unwrap();
    assert_eq!(i.last_successful_time().unwrap().to_bits(), t.to_bits());
    let out = bits(&i, t, CONTINUE, &vrs);
    let text: Vec<String> = out.iter().map(|x| x.to_string()).collect();
    std::fs::write(dir.join("out"), text.join(" ")).unwrap();
}

fn fnv1a(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= b as u64;
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    h
}

#[test]
fn truncated_foreign_and_future_states_are_refused_and_the_instance_is_left_as_it_was() {
    let fmu = Fmu::load(&pai_none()).unwrap();
    let vrs = refs(&fmu, WATCH);
    let opts = InstantiateOptions {
        logging_on: true,
        echo: false,
    };
    let a = Instance::new(&fmu, "plant", opts).unwrap();
    a.setup_experiment(0.0, None).unwrap();
    for (n, v) in FAULT16 {
        a.set_by_name(n, *v).unwrap();
    }
    a.enter_initialization_mode().unwrap();
    a.exit_initialization_mode().unwrap();
    bits(&a, 0.0, 50, &vrs);
    let t_good = a.last_successful_time().unwrap();
    let good = a.serialize_state().unwrap();
    // Move on, so that a wrongly accepted state would show.
    bits(&a, t_good, 20, &vrs);
    let before = a.serialize_state().unwrap();

    let ctrl = Fmu::load(&common::controller_fmu()).unwrap();
    let c = Instance::new(&ctrl, "ctrl", InstantiateOptions::default()).unwrap();
    c.setup_experiment(0.0, None).unwrap();
    c.enter_initialization_mode().unwrap();
    c.exit_initialization_mode().unwrap();
    c.do_step(0.0, 0.01).unwrap();
    let foreign = c.serialize_state().unwrap();

    let mut future = good.clone();
    future[8..12].copy_from_slice(&2u32.to_le_bytes());
    let n = future.len();
    let check = fnv1a(&future[..n - 8]);
    future[n - 8..].copy_from_slice(&check.to_le_bytes());

    let mut flipped = good.clone();
    let mid = flipped.len() / 2;
    flipped[mid] ^= 0x40;

    let cases: Vec<(&str, Vec<u8>)> = vec![
        ("empty", Vec::new()),
        ("truncated to 11 bytes", good[..11].to_vec()),
        ("truncated by half", good[..good.len() / 2].to_vec()),
        ("truncated by one byte", good[..good.len() - 1].to_vec()),
        ("the controller's state", foreign),
        ("format version 2", future),
        ("one bit flipped", flipped),
    ];
    for (what, bytes) in cases {
        a.clear_log();
        let r = a.restore_serialized(&bytes);
        assert!(r.is_err(), "{what}: accepted");
        let log = a.log();
        assert!(
            log.iter().any(|m| m.status == Fmi2Status::Error),
            "{what}: no error message in {log:?}"
        );
        assert_eq!(
            a.serialize_state().unwrap(),
            before,
            "{what}: the instance changed"
        );
        println!(
            "refused {what}: {}",
            log.iter()
                .find(|m| m.status == Fmi2Status::Error)
                .map(|m| m.message.as_str())
                .unwrap_or("")
        );
    }
    // Still usable, and the good state still restores.
    let t_now = a.last_successful_time().unwrap();
    bits(&a, t_now, 5, &vrs);
    a.restore_serialized(&good).unwrap();
    assert_eq!(a.last_successful_time().unwrap(), t_good);
}

// ---------------------------------------------------------------------------------------------
// 5. Soak (short version of examples/soak.rs)

struct Soak {
    plant: Instance,
    ctrl: Instance,
    /// (plant output, controller input) and (controller output, plant input) pairs.
    to_ctrl: (Vec<u32>, Vec<u32>),
    to_plant: (Vec<u32>, Vec<u32>),
    buses: Vec<u32>,
    domegas: Vec<u32>,
    all_out: Vec<u32>,
}

fn soak_pair(faults: &[(f64, &[(&str, f64)])]) -> (Arc<Fmu>, Arc<Fmu>, Soak) {
    let pf = Fmu::load(&pai_baseline()).unwrap();
    let cf = Fmu::load(&common::controller_fmu()).unwrap();
    let plant = Instance::new(&pf, "plant", InstantiateOptions::default()).unwrap();
    let ctrl = Instance::new(&cf, "ctrl", InstantiateOptions::default()).unwrap();
    plant.setup_experiment(0.0, None).unwrap();
    ctrl.setup_experiment(0.0, None).unwrap();
    for (k, (at, slot)) in faults.iter().enumerate() {
        plant
            .set_by_name(&format!("event[{}].time", k + 1), *at)
            .unwrap();
        for (n, v) in *slot {
            let v = if *n == "clearTime" { at + v } else { *v };
            plant
                .set_by_name(&format!("event[{}].{n}", k + 1), v)
                .unwrap();
        }
    }
    ctrl.set_by_name("enableVc", 0.0).unwrap();
    for i in [&plant, &ctrl] {
        i.enter_initialization_mode().unwrap();
    }
    let to_ctrl = (
        refs(&pf, &["G2.dOmega", "G4.dVtr"]),
        refs(&cf, &["G2.dOmega", "G4.dVtr"]),
    );
    let to_plant = (refs(&cf, &["G2.Vs"]), refs(&pf, &["G2.Vs"]));
    for i in [&plant, &ctrl] {
        i.exit_initialization_mode().unwrap();
    }
    let names: Vec<String> = (1..=39).map(|b| format!("Bus{b}.Vm")).collect();
    let names: Vec<&str> = names.iter().map(|s| s.as_str()).collect();
    let buses = refs(&pf, &names);
    let gens: Vec<String> = (1..=10).map(|g| format!("G{g}.dOmega")).collect();
    let gens: Vec<&str> = gens.iter().map(|s| s.as_str()).collect();
    let domegas = refs(&pf, &gens);
    let all_out = real_outputs(&pf);
    (
        pf.clone(),
        cf.clone(),
        Soak {
            plant,
            ctrl,
            to_ctrl,
            to_plant,
            buses,
            domegas,
            all_out,
        },
    )
}

/// The soak's disturbances, each cleared without a lasting change of the network: the
/// equilibrium after each is the one before (the load step is left out on purpose: it moves
/// the equilibrium).
const SOAK_FAULT_BUS16: &[(&str, f64)] = &[("kind", 1.0), ("bus", 16.0), ("clearTime", 0.1)];
const SOAK_FAULT_LINE16_17: &[(&str, f64)] = &[
    ("kind", 3.0),
    ("from", 16.0),
    ("to", 17.0),
    ("fraction", 0.5),
    ("clearTime", 0.1),
    ("tripLine", 0.0),
];
const SOAK_FAULT_BUS3: &[(&str, f64)] = &[("kind", 1.0), ("bus", 3.0), ("clearTime", 0.1)];
const SOAK_FAULT_LINE5_6_2LG: &[(&str, f64)] = &[
    ("kind", 4.0),
    ("from", 5.0),
    ("to", 6.0),
    ("fraction", 0.5),
    ("clearTime", 0.1),
    ("tripLine", 0.0),
];

#[test]
fn a_short_soak_of_plant_and_controller_keeps_its_equilibrium() {
    let out = child("soak_child", &[]);
    print!("{out}");
    assert!(out.contains("soak ok"), "{out}");
}

/// 5 simulated minutes at 10 ms, faults at 50, 100, 150, 200 s; drift measured before the
/// first fault (|dOmega|, |V − V(0)|) and over the last 50 s (|V − V(0)|, speeds relative to
/// their mean, change of the mean speed: see examples/soak.rs).
#[test]
#[ignore]
fn soak_child() {
    if !is_child() {
        return;
    }
    let wall = std::time::Instant::now();
    let faults: [(f64, &[(&str, f64)]); 4] = [
        (50.0, SOAK_FAULT_BUS16),
        (100.0, SOAK_FAULT_LINE16_17),
        (150.0, SOAK_FAULT_BUS3),
        (200.0, SOAK_FAULT_LINE5_6_2LG),
    ];
    let (_pf, _cf, s) = soak_pair(&faults);
    let h = 0.01;
    let steps = 30_000usize;
    let v0 = s.plant.get_real(&s.buses).unwrap();
    let mut buf_c = vec![0.0; s.to_ctrl.0.len()];
    let mut buf_p = vec![0.0; s.to_plant.0.len()];
    let mut all = vec![0.0; s.all_out.len()];
    let mut vb = vec![0.0; s.buses.len()];
    let mut dw = vec![0.0; s.domegas.len()];
    let (mut pre_dw, mut pre_dv, mut end_rel, mut end_dv) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    let (mut end_first, mut end_common_change, mut end_common) = (None, 0.0f64, 0.0f64);
    let mut max_vs = 0.0f64;
    let mut rss = Vec::new();
    for k in 0..steps {
        let t = k as f64 * h;
        // Gauss–Seidel: plant first, then the controller with the fresh plant outputs, then
        // the controller outputs into the plant for the next step.
        assert_eq!(
            s.plant.do_step(t, h).unwrap(),
            Fmi2Status::Ok,
            "plant at {t}"
        );
        s.plant.get_real_into(&s.to_ctrl.0, &mut buf_c).unwrap();
        s.ctrl.set_real(&s.to_ctrl.1, &buf_c).unwrap();
        assert_eq!(s.ctrl.do_step(t, h).unwrap(), Fmi2Status::Ok, "ctrl at {t}");
        s.ctrl.get_real_into(&s.to_plant.0, &mut buf_p).unwrap();
        s.plant.set_real(&s.to_plant.1, &buf_p).unwrap();
        max_vs = max_vs.max(buf_p[0].abs());
        let tn = t + h;
        if k % 100 == 0 {
            s.plant.get_real_into(&s.all_out, &mut all).unwrap();
            assert!(
                all.iter().all(|x| x.is_finite()),
                "non-finite output at {tn}"
            );
        }
        let pre = tn < 50.0;
        let end = tn >= 250.0;
        if pre || end {
            s.plant.get_real_into(&s.buses, &mut vb).unwrap();
            s.plant.get_real_into(&s.domegas, &mut dw).unwrap();
            let v = vb
                .iter()
                .zip(&v0)
                .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
            if pre {
                pre_dw = dw.iter().fold(pre_dw, |m, x| m.max(x.abs()));
                pre_dv = pre_dv.max(v);
            } else {
                // No governors: each fault leaves a common speed offset (a neutral mode), so
                // the settled check is on speeds relative to their mean and on the mean's change.
                let mean = dw.iter().sum::<f64>() / dw.len() as f64;
                end_rel = dw.iter().fold(end_rel, |m, x| m.max((x - mean).abs()));
                let first = *end_first.get_or_insert(mean);
                end_common_change = end_common_change.max((mean - first).abs());
                end_common = mean;
                end_dv = end_dv.max(v);
            }
        }
        if (k + 1) % 6000 == 0 {
            rss.push(rss_kib());
        }
    }
    let growth = rss.last().unwrap().saturating_sub(rss[0]);
    let drift = end_dv.max(end_rel).max(end_common_change);
    println!(
        "soak (short): 300 s simulated in {:.2} s wall; RSS after each simulated minute {rss:?} KiB \
         (growth {growth} KiB); before the first fault max |dOmega| {pre_dw:.3e}, max |dV| \
         {pre_dv:.3e}; last 50 s max |dV| {end_dv:.3e}, max |dOmega - mean| {end_rel:.3e}, \
         change of the mean {end_common_change:.3e} (mean {end_common:.3e}); max |Vs| from the \
         controller {max_vs:.3e}",
        wall.elapsed().as_secs_f64()
    );
    assert!(max_vs > 0.0, "the controller's Vs never moved: not coupled");
    assert!(growth < RSS_GROWTH_BOUND_KIB, "RSS grew by {growth} KiB");
    assert!(
        pre_dw < 1e-6 && pre_dv < 1e-5,
        "not at equilibrium before the first fault"
    );
    assert!(drift < 1e-5, "the equilibrium drifted: {drift:e}");
    println!("soak ok");
}

// ---------------------------------------------------------------------------------------------
// 6. Numerical faults

/// Step until the run ends or `max_steps`; every Real output finite after every step.
/// Returns (last status, time reached, terminated flag).
fn drive_to_the_end(fmu: &Fmu, i: &Instance, max_steps: usize) -> (Fmi2Status, f64, bool) {
    let outs = real_outputs(fmu);
    let mut vals = vec![0.0; outs.len()];
    let mut t = 0.0;
    let mut status = Fmi2Status::Ok;
    for _ in 0..max_steps {
        status = i.do_step(t, 0.01).unwrap();
        i.get_real_into(&outs, &mut vals).unwrap();
        if let Some(k) = vals.iter().position(|x| !x.is_finite()) {
            panic!("output vr {} is {} at t = {t}", outs[k], vals[k]);
        }
        if status != Fmi2Status::Ok {
            break;
        }
        t += 0.01;
    }
    (status, t, i.terminated().unwrap())
}

fn logged(fmu: &Arc<Fmu>, params: &[(&str, f64)]) -> Instance {
    let opts = InstantiateOptions {
        logging_on: true,
        echo: false,
    };
    let i = Instance::new(fmu, "plant", opts).unwrap();
    i.setup_experiment(0.0, None).unwrap();
    for (n, v) in params {
        i.set_by_name(n, *v).unwrap();
    }
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    i
}

/// The run must have ended properly: Discard, terminated, flag, a log line, no more steps.
fn assert_collapse(what: &str, fmu: &Fmu, i: &Instance, end: (Fmi2Status, f64, bool)) {
    let (status, t, terminated) = end;
    assert_eq!(
        status,
        Fmi2Status::Discard,
        "{what}: ran to {t} s without ending"
    );
    assert!(terminated, "{what}: Discard without fmi2Terminated");
    assert_eq!(
        i.get_by_name("lossOfSynchronism").unwrap(),
        1.0,
        "{what}: flag not set"
    );
    let log = i.log();
    let line = log
        .iter()
        .find(|m| m.status == Fmi2Status::Discard)
        .unwrap_or_else(|| panic!("{what}: no log line: {log:?}"));
    println!("{what}: ended at t = {t:.2} s: {}", line.message);
    assert!(i.do_step(t, 0.01).is_err(), "{what}: a step after the end");
    let _ = fmu;
}

/// `gridfmu cosim` on the same FMU and parameters: the run ends in words, the CSV has no NaN.
fn cli_reports_the_end(what: &str, path: &Path, params: &[(&str, f64)], stop: f64) {
    let dir = common::temp_dir("h-cli");
    let out = dir.join("out.csv");
    let mut c = Command::new(env!("CARGO_BIN_EXE_gridfmu"));
    c.env("GRIDFMU_LIBRARY", common::library());
    c.args(["cosim", "--fmu"])
        .arg(format!("plant={}", path.display()))
        .args(["--stop-time", &stop.to_string(), "--step", "0.01"])
        .args(["--record-every", "10", "--out"])
        .arg(&out);
    for (n, v) in params {
        c.arg("--param").arg(format!("plant.{n}={v}"));
    }
    let o = c.output().unwrap();
    let stdout = String::from_utf8_lossy(&o.stdout);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{what}: cosim failed: {stderr}");
    assert!(
        stdout.contains("terminated the run"),
        "{what}: cosim says {stdout}"
    );
    let text = std::fs::read_to_string(&out).unwrap();
    assert!(
        !text.to_ascii_lowercase().contains("nan"),
        "{what}: NaN in the CSV"
    );
    println!("{what}: cosim: {}", stdout.trim());
}

#[test]
fn an_uncleared_fault_collapses_ne39_paper_cleanly() {
    let path = paper_baseline();
    let fmu = Fmu::load(&path).unwrap();
    let p: Vec<(&str, f64)> = FAULT16
        .iter()
        .map(|&(n, v)| {
            if n == "event[1].clearTime" {
                (n, 1e3)
            } else {
                (n, v)
            }
        })
        .collect();
    let i = logged(&fmu, &p);
    let end = drive_to_the_end(&fmu, &i, 3000);
    assert_collapse("ne39-paper, bus-16 fault never cleared", &fmu, &i, end);
    cli_reports_the_end("ne39-paper, bus-16 fault never cleared", &path, &p, 30.0);
}

#[test]
fn a_saturated_vc_ends_with_the_flag_or_not_at_all_and_never_in_nan() {
    let path = pai_none();
    let fmu = Fmu::load(&path).unwrap();
    for vc in [1e3, -1e3] {
        let what = format!("G4 external_vc, Vc = {vc:e} held");
        let i = logged(&fmu, &[("G4.excitationMode", 2.0)]);
        i.set_by_name("G4.Vc", vc).unwrap();
        let efd = i.get_by_name("G4.Efd").unwrap();
        assert!(
            efd.is_finite() && efd.abs() <= 7.0 + 1e-9,
            "{what}: Efd {efd}"
        );
        let end = drive_to_the_end(&fmu, &i, 2000);
        let efd = i.get_by_name("G4.Efd").unwrap();
        match end.0 {
            Fmi2Status::Ok => {
                assert!(!end.2 && i.get_by_name("lossOfSynchronism").unwrap() == 0.0);
                println!("{what}: rode through 20 s, Efd clamped at {efd}");
            }
            _ => assert_collapse(&what, &fmu, &i, end),
        }
    }
}

/// Voltage collapse: the loads at buses 20 and 4 doubled, then doubled again, a second apart.
const LOAD_RAMP: &[(&str, f64)] = &[
    ("event[1].kind", 6.0),
    ("event[1].bus", 20.0),
    ("event[1].time", 1.0),
    ("event[1].fraction", 1.0),
    ("event[2].kind", 6.0),
    ("event[2].bus", 4.0),
    ("event[2].time", 2.0),
    ("event[2].fraction", 1.0),
    ("event[3].kind", 6.0),
    ("event[3].bus", 20.0),
    ("event[3].time", 3.0),
    ("event[3].fraction", 1.0),
    ("event[4].kind", 6.0),
    ("event[4].bus", 4.0),
    ("event[4].time", 4.0),
    ("event[4].fraction", 1.0),
];

#[test]
fn a_load_ramp_to_voltage_collapse_ends_cleanly() {
    let path = pai_none();
    let fmu = Fmu::load(&path).unwrap();
    let i = logged(&fmu, LOAD_RAMP);
    let end = drive_to_the_end(&fmu, &i, 3000);
    assert_collapse("load ramp at buses 20 and 4", &fmu, &i, end);
    cli_reports_the_end("load ramp at buses 20 and 4", &path, LOAD_RAMP, 30.0);
    // One huge step: the load at bus 20 (680 MW) multiplied by 11.
    let huge: &[(&str, f64)] = &[
        ("event[1].kind", 6.0),
        ("event[1].bus", 20.0),
        ("event[1].time", 1.0),
        ("event[1].fraction", 10.0),
    ];
    let i = logged(&fmu, huge);
    let end = drive_to_the_end(&fmu, &i, 3000);
    assert_collapse("load at bus 20 x 11", &fmu, &i, end);
    cli_reports_the_end("load at bus 20 x 11", &path, huge, 30.0);
}
