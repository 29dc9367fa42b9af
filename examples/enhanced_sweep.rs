//! The sweep that chose the enhanced controller's settings (docs/design.md, "The enhanced
//! controller"): for each variant of `[enhanced]` settings, the controller is synthesised on
//! Design A's voltage design and run inside the plant (configuration `enhanced`), and the figures
//! the goals name are printed: the critical clearing times of the line 16–19 and bus-20 faults
//! (and of any lines given), G4's voltage offset after the bus-20 load step, ζ of G4.P in the
//! four experiments and the time Efd spends on a limit after the first swing.
//!
//! `cargo run --release --example enhanced_sweep -- DESIGN.json [VARIANTS.toml] [--lines 16-19,2-3]`
//!
//! DESIGN.json is Design A's file (`gridfmu design --out d.json`); VARIANTS.toml a list of
//! `[[variant]]` tables with a `name` and any keys of `[enhanced]` (default: the built-in list).

use std::path::Path;

use gridfmu::control::design::supplementary_from_file;
use gridfmu::control::design_file::DesignFile;
use gridfmu::control::enhanced::{self, Basis, EnhancedSettings};
use gridfmu::control::metrics::response_metrics;
use gridfmu::control::minimax_lqg::{DesignModel, MinimaxOptions, Weights};
use gridfmu::power::case::load_case;
use gridfmu::power::disturbance::Scenario;
use gridfmu::power::plant::{Configuration, PlantConfig, TerminationReason, simulate};
use gridfmu::studies::cct::{Site, bisect, fault_scenario, prefault_plant, select_lines};
use nalgebra::DMatrix;

fn matrix(v: &serde_json::Value) -> DMatrix<f64> {
    let rows: Vec<Vec<f64>> = serde_json::from_value(v.clone()).expect("matrix rows");
    let (r, c) = (rows.len(), rows.first().map_or(0, Vec::len));
    DMatrix::from_fn(r, c, |i, j| rows[i][j])
}

#[derive(serde::Deserialize)]
struct Variants {
    variant: Vec<Variant>,
}

#[derive(serde::Deserialize)]
struct Variant {
    name: String,
    #[serde(flatten)]
    settings: EnhancedSettings,
}

/// "lower–upper (who is lost, when)" per site.
fn cct_cells(
    case: &gridfmu::power::case::Case,
    cfg: &PlantConfig,
    base: &gridfmu::power::plant::Plant,
    sites: &[Site],
) -> Vec<String> {
    gridfmu_models::parallel::map(sites, |s| {
        match bisect(base, s, (0.0, 1.0), 0.005, 5.0, None) {
            Ok((r, _)) => {
                let compact = std::env::var_os("COMPACT").is_some();
                let lost = r.upper.filter(|_| !compact).map_or(String::new(), |u| {
                    let sc = fault_scenario(s, u, 5.0);
                    match simulate(case, cfg, &sc, 1.0 + u + 5.0, 0.05) {
                        Ok(ts) => ts.termination.map_or("?".into(), |t| {
                            let why = match t.reason {
                                TerminationReason::LossOfSynchronism { generator, .. } => {
                                    format!("G{generator}")
                                }
                                other => format!("{other}").chars().take(20).collect(),
                            };
                            format!(" ({why} @{:.2})", t.time)
                        }),
                        Err(e) => format!(" ({e})"),
                    }
                });
                if std::env::var_os("COMPACT").is_some() {
                    return format!("{:.3}", r.lower);
                }
                format!(
                    "{:.3}–{}{lost}",
                    r.lower,
                    r.upper.map_or("".into(), |u| format!("{u:.3}"))
                )
            }
            Err(e) => format!("error {e}"),
        }
    })
}

/// (load-step offset of G4.Vt, ζ of G4.P per experiment, Efd on a limit after 1.6 s in the 3-phase faults).
fn experiments(
    case: &gridfmu::power::case::Case,
    cfg: &PlantConfig,
    efd_max: f64,
) -> (f64, Vec<String>, Vec<String>) {
    let exciter_max = efd_max;
        let scenarios = ["line16-19-3ph", "line5-6-2lg", "bus20-load-step", "bus20-3ph"];
        let runs: Vec<_> = gridfmu_models::parallel::map(&scenarios, |name| {
            let sc = Scenario::named(name).expect("scenario");
            simulate(&case, &cfg, &sc, 20.0, 0.005)
        });
        let mut zetas = Vec::new();
        let mut offset = f64::NAN;
        let mut on_limit = Vec::new();
        for (name, run) in scenarios.iter().zip(&runs) {
            let Ok(ts) = run else {
                zetas.push("err".to_string());
                continue;
            };
            if ts.termination.is_some() {
                zetas.push(format!("LOST@{:.2}", ts.time.last().unwrap()));
                continue;
            }
            let p = ts.column("G4.P").expect("G4.P");
            let m = response_metrics(&ts.time, &p, 1.0, 0.02, 5.0, 1.5);
            zetas.push(m.damping.map_or("–".into(), |z| format!("{z:.3}")));
            if *name == "bus20-load-step" {
                let vt = ts.column("G4.Vt").expect("G4.Vt");
                offset = vt.last().unwrap() - vt[0];
            }
            if name.ends_with("3ph") {
                let efd = ts.column("G4.Efd").expect("G4.Efd");
                let dt = 0.005;
                let t = ts
                    .time
                    .iter()
                    .zip(&efd)
                    .filter(|(t, e)| **t >= 1.6 && (e.abs() >= exciter_max - 1e-9))
                    .count() as f64
                    * dt;
                on_limit.push(format!("{t:.2}"));
            }
        }
    (offset, zetas, on_limit)
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let design_path = args.first().expect("usage: enhanced_sweep DESIGN.json [VARIANTS.toml]");
    let mut lines_spec = String::from("16-19");
    let mut variants_path = None;
    let mut it = args.iter().skip(1);
    while let Some(a) = it.next() {
        if a == "--lines" {
            lines_spec = it.next().expect("--lines SPEC").clone();
        } else {
            variants_path = Some(a.clone());
        }
    }
    let file = DesignFile::load(Path::new(design_path)).expect("design file");
    let dm = &file.extra["design_model"];
    let model = DesignModel {
        a: matrix(&dm["A"]),
        b1: matrix(&dm["B1"]),
        b2: matrix(&dm["B2"]),
        c1: matrix(&dm["C1"]),
        c2: matrix(&dm["C2"]),
        d2: matrix(&dm["D2"]),
    };
    let w = &file.extra["weights"];
    let weights = Weights {
        r: matrix(&w["R"]),
        g: matrix(&w["G"]),
    };
    let tau = file.extra["tau"].as_f64().expect("tau");
    let case = load_case(&file.case).expect("case");
    let g4 = case.machines.iter().find(|m| m.generator == 4).expect("G4");
    let exciter = g4.exciter.clone();
    let plant0 = gridfmu::power::plant::Plant::new(&case, &PlantConfig::new(Configuration::None))
        .expect("plant");
    let efd0 = plant0.generator_operating_point(4).expect("G4").efd0;
    let variants: Vec<Variant> = match variants_path {
        Some(p) => {
            toml::from_str::<Variants>(&std::fs::read_to_string(p).expect("variants"))
                .expect("variants toml")
                .variant
        }
        None => vec![Variant {
            name: "default".into(),
            settings: EnhancedSettings::default(),
        }],
    };
    let mut base_sup = supplementary_from_file(&file).expect("supplementary");
    if let Some(p) = std::env::var_os("PSS") {
        // Kstab,Tw,T1,T2 (T3 = T1, T4 = T2): another PSS on G2 for every row.
        let v: Vec<f64> = p
            .to_str()
            .unwrap()
            .split(',')
            .map(|x| x.parse().unwrap())
            .collect();
        base_sup.pss.Kstab = v[0];
        base_sup.pss.Tw = v[1];
        base_sup.pss.T1 = v[2];
        base_sup.pss.T2 = v[3];
        base_sup.pss.T3 = v[2];
        base_sup.pss.T4 = v[3];
    }
    let lines = select_lines(&case, &lines_spec).expect("lines");
    let mut sites: Vec<Site> = lines.into_iter().map(Site::Line).collect();
    sites.push(Site::Bus(16));
    sites.push(Site::Bus(20));
    println!(
        "variant | ctrl abscissa | {} | load-step offset (pu) | ζ G4.P (F5-6, F7-8, F9-10, F11-12) | Efd on limit after 1.6 s (s, F5-6/F11-12)",
        sites
            .iter()
            .map(|s| format!("CCT {}", s.label()))
            .collect::<Vec<_>>()
            .join(" | ")
    );
    if std::env::var_os("REFERENCE").is_some() {
        for c in [
            Configuration::Avr,
            Configuration::Baseline,
            Configuration::Designed,
        ] {
            let mut cfg = PlantConfig::new(c);
            if c.is_designed() {
                cfg.supplementary = Some(base_sup.clone());
            }
            let base = prefault_plant(&case, &cfg).expect("prefault");
            if let Some(cl) = std::env::var_os("DUMP") {
                let cl: f64 = cl.to_str().unwrap().parse().unwrap();
                let sc = fault_scenario(&sites[0], cl, 5.0);
                let ts = simulate(&case, &cfg, &sc, 8.0, 0.005).unwrap();
                let cols = ["G4.Vt", "G4.Efd", "G4.Eqp", "G4.delta", "G5.delta", "G5.Vt", "G4.P", "G5.Efd", "G9.delta", "G2.delta", "G9.Vt"];
                let mut out = format!("time,{}\n", cols.join(","));
                let data: Vec<Vec<f64>> = cols.iter().map(|n| ts.column(n).unwrap()).collect();
                for (k, t) in ts.time.iter().enumerate() {
                    out += &format!("{t}");
                    for d in &data {
                        out += &format!(",{}", d[k]);
                    }
                    out += "\n";
                }
                std::fs::write(format!("/tmp/dump_{c}.csv"), out).unwrap();
            }
            let (offset, zetas, on_limit) = experiments(&case, &cfg, exciter.efd_max);
            println!(
                "[{c}] | | {} | {offset:+.4} | {} | {}",
                cct_cells(&case, &cfg, &base, &sites).join(" | "),
                zetas.join(", "),
                on_limit.join("/")
            );
        }
    }
    for v in &variants {
        let on = Basis {
            model: &model,
            weights: &weights,
            tau,
            scale: 1.0,
            exciter: &exciter,
            efd0,
        };
        let ed = match enhanced::synthesise_on(&on, &v.settings, &MinimaxOptions::default()) {
            Ok(e) => e,
            Err(e) => {
                println!("{} | synthesis failed: {e}", v.name);
                continue;
            }
        };
        let mut sup = base_sup.clone();
        sup.enhanced = Some(gridfmu::power::plant::config::Enhanced {
            controller: ed.params.clone(),
            pss: base_sup.pss.clone(),
        });
        let mut cfg = PlantConfig::new(Configuration::Enhanced);
        cfg.supplementary = Some(sup);
        let base = match prefault_plant(&case, &cfg) {
            Ok(b) => b,
            Err(e) => {
                println!("{} | not in equilibrium: {e}", v.name);
                continue;
            }
        };
        if let Some(c) = std::env::var_os("DUMP") {
            let c: f64 = c.to_str().unwrap().parse().unwrap();
            let sc = fault_scenario(&sites[0], c, 5.0);
            let ts = simulate(&case, &cfg, &sc, 8.0, 0.005).unwrap();
            let cols = ["G4.Vt", "G4.Efd", "G4.Eqp", "G4.delta", "G5.delta", "G5.Vt", "G4.P", "G5.Efd", "G9.delta", "G2.delta", "G9.Vt"];
            let mut out = format!("time,{}\n", cols.join(","));
            let data: Vec<Vec<f64>> = cols.iter().map(|n| ts.column(n).unwrap()).collect();
            for (k, t) in ts.time.iter().enumerate() {
                out += &format!("{t}");
                for d in &data {
                    out += &format!(",{}", d[k]);
                }
                out += "\n";
            }
            std::fs::write(format!("/tmp/dump_{}.csv", v.name), out).unwrap();
        }
        let ccts = cct_cells(&case, &cfg, &base, &sites);
        let (offset, zetas, on_limit) = experiments(&case, &cfg, exciter.efd_max);
        println!(
            "{} | {:+.3} | {} | {:+.4} | {} | {}",
            v.name,
            ed.controller_abscissa,
            ccts.join(" | "),
            offset,
            zetas.join(", "),
            on_limit.join("/")
        );
    }
}
