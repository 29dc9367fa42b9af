//! The sweep that chose the enhanced controller's settings (docs/design.md, "The enhanced
//! controller"): the voltage design of the default settings is computed once; for each variant
//! of the `[enhanced]` settings the pipeline's own `finish_enhanced` synthesises the controller
//! and tunes G2's PSS with it, and the figures the goals name are measured inside the plant
//! (configuration `enhanced`): the critical clearing time of every fault site asked for (bisection
//! on the 5-ms grid, from the whole bracket), G4's voltage offset after the bus-20 load step, ζ of
//! G4.P in the paper's four experiments and the time Efd spends on a limit from 1.6 s on in the
//! 150-ms 3-phase faults. With `--reference`, `avr`, `baseline` and `designed` first.
//!
//! `cargo run --release --example enhanced_sweep -- [VARIANTS.toml] [--lines all|16-19,…]
//! [--buses 16,20] [--reference] [--csv OUT.csv]`
//!
//! VARIANTS.toml: `[[variant]]` tables with a `name` and any keys of `[enhanced]` (default: one
//! variant, the default settings). The CSV has one row per (variant, site) with the CCT bracket.

use std::io::Write as _;

use gridfmu::control::design::{self, DesignOrder, DesignSettings, supplementary};
use gridfmu::control::enhanced::EnhancedSettings;
use gridfmu::control::metrics::response_metrics;
use gridfmu::power::case::{Case, load_case};
use gridfmu::power::disturbance::Scenario;
use gridfmu::power::plant::{Configuration, PlantConfig, simulate};
use gridfmu::studies::cct::{Site, bisect, prefault_plant, select_sites};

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

/// (lower, upper) CCT brackets per site.
fn ccts(base: &gridfmu::power::plant::Plant, sites: &[Site]) -> Vec<(f64, Option<f64>)> {
    gridfmu_models::parallel::map(sites, |s| {
        bisect(base, s, (0.0, 1.0), 0.005, 5.0, None)
            .map(|(r, _)| (r.lower, r.upper))
            .unwrap_or((f64::NAN, None))
    })
}

/// (load-step offset of G4.Vt, ζ of G4.P per experiment, Efd on a limit from 1.6 s in the
/// 3-phase faults, minimum G4.Vt after the load step).
fn experiments(
    case: &Case,
    cfg: &PlantConfig,
    efd_max: f64,
) -> (f64, Vec<String>, Vec<String>, f64) {
    let scenarios = [
        "line16-19-3ph",
        "line5-6-2lg",
        "bus20-load-step",
        "bus20-3ph",
    ];
    let runs: Vec<_> = gridfmu_models::parallel::map(&scenarios, |name| {
        let sc = Scenario::named(name).expect("scenario");
        simulate(case, cfg, &sc, 20.0, 0.005)
    });
    let (mut offset, mut dip) = (f64::NAN, f64::NAN);
    let mut zetas = Vec::new();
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
            dip = vt.iter().copied().fold(f64::INFINITY, f64::min);
        }
        if name.ends_with("3ph") {
            let efd = ts.column("G4.Efd").expect("G4.Efd");
            let t = ts
                .time
                .iter()
                .zip(&efd)
                .filter(|(t, e)| **t >= 1.6 && e.abs() >= efd_max - 1e-9)
                .count() as f64
                * 0.005;
            on_limit.push(format!("{t:.2}"));
        }
    }
    (offset, zetas, on_limit, dip)
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (mut lines, mut buses, mut reference, mut variants_path, mut csv_path) =
        ("16-19".to_string(), "16,20".to_string(), false, None, None);
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--lines" => lines = it.next().expect("--lines SPEC").clone(),
            "--buses" => buses = it.next().expect("--buses SPEC").clone(),
            "--reference" => reference = true,
            "--csv" => csv_path = Some(it.next().expect("--csv FILE").clone()),
            other => variants_path = Some(other.to_string()),
        }
    }
    let variants: Vec<Variant> = match &variants_path {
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
    let case = load_case("ne39-paper").expect("case");
    let efd_max = case
        .machines
        .iter()
        .find(|m| m.generator == 4)
        .expect("G4")
        .exciter
        .efd_max;
    let sites = select_sites(&case, &lines, &buses).expect("sites");
    let settings = DesignSettings::default();
    eprintln!("the voltage design (once) …");
    let vd = design::voltage_design(&case, &settings).expect("voltage design");
    let mut csv = csv_path.map(|p| std::fs::File::create(p).expect("csv"));
    if let Some(f) = &mut csv {
        writeln!(f, "variant,site,lower_s,upper_s").unwrap();
    }
    println!(
        "variant | ctrl abscissa / on a limit | Σ CCT | {} | load-step offset (pu) | load-step min G4.Vt | ζ G4.P (F5-6, F7-8, F9-10, F11-12) | Efd on limit from 1.6 s (F5-6/F11-12)",
        sites
            .iter()
            .map(|s| s.label())
            .collect::<Vec<_>>()
            .join(" | ")
    );
    let mut row = |name: &str, head: String, cfg: &PlantConfig| {
        let base = prefault_plant(&case, cfg).expect("equilibrium");
        let c = ccts(&base, &sites);
        let (offset, zetas, on_limit, dip) = experiments(&case, cfg, efd_max);
        if let Some(f) = &mut csv {
            for (s, (lo, up)) in sites.iter().zip(&c) {
                let up = up.map_or(String::new(), |u| format!("{u:.3}"));
                writeln!(f, "\"{name}\",{},{lo:.3},{up}", s.label()).unwrap();
            }
        }
        let sum: f64 = c
            .iter()
            .map(|(lo, up)| up.map_or(*lo, |u| 0.5 * (lo + u)))
            .sum();
        println!(
            "{name} | {head} | {sum:.3} | {} | {offset:+.4} | {dip:.4} | {} | {}",
            c.iter()
                .map(|(lo, _)| format!("{lo:.3}"))
                .collect::<Vec<_>>()
                .join(" | "),
            zetas.join(", "),
            on_limit.join("/")
        );
    };
    if reference {
        let a = design::finish(&case, vd.clone(), DesignOrder::A, &settings).expect("design A");
        for c in [
            Configuration::Avr,
            Configuration::Baseline,
            Configuration::Designed,
        ] {
            let mut cfg = PlantConfig::new(c);
            if c.is_designed() {
                cfg.supplementary = Some(supplementary(&a.vc, &a.pss, &settings));
            }
            row(&format!("[{c}]"), String::new(), &cfg);
        }
    }
    for v in &variants {
        let s = DesignSettings {
            enhanced: v.settings.clone(),
            ..settings.clone()
        };
        let e = match design::finish_enhanced(&case, &vd, &s) {
            Ok(e) => e,
            Err(err) => {
                println!("{} | synthesis failed: {err}", v.name);
                continue;
            }
        };
        let mut sup = supplementary(&vd, &e.pss, &s);
        sup.enhanced = Some(e.controllers());
        let mut cfg = PlantConfig::new(Configuration::Enhanced);
        cfg.supplementary = Some(sup);
        let head = format!(
            "{:+.3} / {:+.3}",
            e.design.controller_abscissa,
            e.design.params.saturated_abscissa()
        );
        row(&v.name, head, &cfg);
    }
}
