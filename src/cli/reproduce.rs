//! `gridfmu reproduce`: the main job. It exports the FMUs, checks the controller FMU against
//! closed forms, solves the shipped cases' power flows, runs the plant FMU, computes Designs A and
//! B, runs the paper's four experiments and the communication-step study through the exported
//! FMUs, and writes `report.md`, which opens with the table of verdicts on the paper's claims.
//! The steps compute in `gridfmu::studies::reproduce` (and `studies::experiments`); here are the
//! progress lines, the report's text and the files written from the steps' data.

use std::fmt::Write as _;
use std::path::PathBuf;
use std::time::Instant;

use anyhow::Context;
use gridfmu::fmi::master::RunEnd;
use gridfmu::power::disturbance::Scenario;
use gridfmu::power::modal::Mode;
use gridfmu::power::plant::config::Configuration;
use gridfmu::studies::experiments::{self as exps, EXPERIMENTS, RunContext};
use gridfmu::studies::pairs::Controllers;
use gridfmu::studies::reproduce as steps;

use gridfmu::control::design::{DesignOrder, dominant};

use super::experiments::{
    ending, experiment_section, step_figure, step_table, verdict_cells, versus_section,
};

/// Arguments of `gridfmu reproduce`.
#[derive(Debug, Clone, clap::Args)]
pub struct ReproduceArgs {
    /// Output folder.
    #[arg(long, value_name = "DIR", default_value = "results")]
    pub out: PathBuf,
    /// The built libgridfmu_models.so to package (default: next to this executable).
    #[arg(long, value_name = "FILE")]
    pub library: Option<PathBuf>,
}

const STEPS: usize = 10;

fn progress(k: usize, what: &str) -> std::io::Result<()> {
    outln!("[{k}/{STEPS}] {what}");
    Ok(())
}

/// Run `gridfmu reproduce`.
pub fn run(a: &ReproduceArgs) -> anyhow::Result<()> {
    let t0 = Instant::now();
    super::output_folder("--out", &a.out)?;
    super::library_path(a.library.as_ref())?;
    // The report's body; its head (title, what it holds, the verdicts) is written at the end,
    // from the claims the steps judged on the way.
    let mut report = String::new();
    let mut claims: Vec<Claim> = Vec::new();
    let lib = super::library_path(a.library.as_ref())?;
    let fmu_dir = a.out.join("fmus");

    progress(
        1,
        "exporting RobustExcitation.fmu from the built-in test design",
    )?;
    let ctrl = steps::controller_fmu(&lib, &fmu_dir)?;
    controller_section(&mut report, &ctrl)?;

    progress(
        2,
        "running it in gridfmu's master: steps of dVtr and dOmega, 10 s at 1 ms",
    )?;
    let sr = steps::controller_step_response(&ctrl)?;
    let csv = a.out.join("controller_step_response.csv");
    sr.rec.write_csv(&csv)?;
    step_response_section(&mut report, &sr, &csv)?;
    anyhow::ensure!(
        sr.agrees(),
        "the controller FMU disagrees with its closed form (Vc {:e}, Vs {:e})",
        sr.max_deviation[0],
        sr.max_deviation[1]
    );

    progress(3, "power flow of the shipped cases")?;
    let flows = steps::power_flows()?;
    for (name, r) in &flows {
        std::fs::write(
            a.out.join(format!("powerflow_{name}.json")),
            serde_json::to_string_pretty(r)?,
        )?;
    }
    power_flow_section(&mut report, &flows)?;
    if let Some((_, r)) = flows.iter().find(|(name, _)| *name == "ne39-pai") {
        let d = r.total_generation_mw - PAPER_GENERATION_MW;
        claims.push(Claim {
            section: "3",
            claim: "the published system's generation is 6193.41 MW".into(),
            verdict: if d.abs() <= 1.0 { HOLDS } else { DOES_NOT_HOLD },
            deciding: format!(
                "{:.2} MW on `ne39-pai` ({d:+.2} MW; holds within ±1 MW)",
                r.total_generation_mw
            ),
        });
    }

    progress(
        4,
        "plant FMU: fault-bus16 on ne39-pai (configuration none) through gridfmu's master",
    )?;
    let pr = steps::plant_fmu_run(&lib, &fmu_dir.join("ne39-pai-fault-bus16"))?;
    let csv = a.out.join("plant_ne39-pai_fault-bus16.csv");
    pr.rec.write_csv(&csv)?;
    plant_section(&mut report, &pr, &csv)?;

    progress(
        5,
        "the design pipeline: Design A, Design B and the enhanced controller on ne39-paper",
    )?;
    let ds = steps::designs()?;
    writeln!(report, "## 5. The design pipeline (docs/design.md)\n")?;
    writeln!(
        report,
        "**Designs A and B share one voltage controller by construction**: the local design model \
         of G4 (docs/model.md §D6) holds neither G2 nor its PSS, so the minimax LQG voltage \
         controller is the same in both orders; only the PSS differs (tuned with the voltage \
         controller in the loop for A, with G4 at fixed field for B). Every difference between \
         the two in the experiments comes from the PSS.\n"
    )?;
    for (order, d, file) in &ds.designs {
        let name = format!("design-{order:?}.json");
        std::fs::write(a.out.join(&name), format!("{}\n", file.to_json()))?;
        writeln!(report, "Design {order:?} (`{name}`):\n\n```text")?;
        write!(report, "{}", super::design::summary(d, &ds.settings))?;
        writeln!(report, "```\n")?;
    }
    let enhanced_path = a.out.join("design-enhanced.json");
    std::fs::write(&enhanced_path, format!("{}\n", ds.enhanced.1.to_json()))?;
    writeln!(
        report,
        "The enhanced controller (beyond the paper; docs/design.md, \"The enhanced controller\"), \
         on the same voltage design (`design-enhanced.json`: Design A's file with its `enhanced` \
         section, which `RobustExcitation.fmu` runs):\n\n```text"
    )?;
    write!(
        report,
        "{}",
        super::design::enhanced_summary(&ds.enhanced.0, &ds.settings)
    )?;
    writeln!(report, "```\n")?;
    design_claims(&mut claims, &ds);
    let case = ds.case.clone();
    let (file_a, file_b, file_e) = (&ds.designs[0].2, &ds.designs[1].2, &ds.enhanced.1);

    progress(
        6,
        "the paper's experiments through the exported FMUs (gridfmu's master, 5 ms, Gauss–Seidel)",
    )?;
    let exp_dir = a.out.join("experiments");
    std::fs::create_dir_all(&exp_dir)?;
    let ctrls = Controllers::export(
        file_a,
        file_b,
        file_e,
        "ne39-paper",
        &lib,
        &exp_dir.join("fmus").join("RobustExcitation"),
    )?;
    let cx = RunContext {
        case: &case,
        ctrls: &ctrls,
        lib: &lib,
        out: &exp_dir,
        step: 0.005,
    };
    let versus = experiments_section(&mut report, &mut claims, &cx, &a.out)?;
    excursions_section(&mut report, &ds, &versus)?;

    progress(
        7,
        "the title's claims: critical clearing times of every line and of buses 16 and 20, every configuration",
    )?;
    title_section(
        &mut report,
        &mut claims,
        &case,
        &enhanced_path,
        &versus,
        &a.out,
    )?;

    progress(
        8,
        "robustness: the paper's faults over load, motor share and each line out",
    )?;
    robustness_section(&mut report, &mut claims, &case, &enhanced_path, &a.out)?;

    progress(
        9,
        "communication-step study (20, 10, 5, 2, 1 ms; Gauss–Seidel and Jacobi)",
    )?;
    writeln!(
        report,
        "## 9. The communication step is part of the loop\n\nThe designed run of each experiment at \
         every step and ordering, against the same run at 1 ms Gauss–Seidel (10 s).\n"
    )?;
    let mut studies = Vec::new();
    for e in &EXPERIMENTS {
        writeln!(report, "### `{}` ({})\n", e.scenario, e.configs[0])?;
        let runs = exps::step_study(e, &case, &ctrls, &lib, &exp_dir)?;
        report.push_str(&step_table(e, &runs)?);
        writeln!(report)?;
        studies.push((e, runs));
    }
    let figure = step_figure(&studies, &exp_dir)?;
    writeln!(
        report,
        "All four in one figure: `experiments/{figure}` (max |ΔV| over the step, log scale).\n"
    )?;

    progress(10, "writing report.md")?;
    writeln!(report, "Total time: {:.2} s.", t0.elapsed().as_secs_f64())?;
    let path = a.out.join("report.md");
    std::fs::write(&path, format!("{}{report}", report_head(&claims)?))?;
    outln!(
        "wrote {} ({:.2} s)",
        path.display(),
        t0.elapsed().as_secs_f64()
    );
    Ok(())
}

/// The paper's generation of the published 39-bus system (MW; docs/model.md §P3).
const PAPER_GENERATION_MW: f64 = 6193.41;

const HOLDS: &str = "holds";
const DOES_NOT_HOLD: &str = "does not hold";
/// The verdict of a reference row (a conventional configuration's own numbers, no claim).
const REFERENCE: &str = "reference";

/// A claim of the paper as the report's verdict table states it.
struct Claim {
    /// The report's section with the details.
    section: &'static str,
    /// The claim, in short.
    claim: String,
    /// "holds", "does not hold" or "cannot be judged".
    verdict: &'static str,
    /// The numbers that decide it.
    deciding: String,
}

/// The report's title, what it holds, and the verdict table.
fn report_head(claims: &[Claim]) -> anyhow::Result<String> {
    let mut h = String::new();
    writeln!(h, "# gridfmu reproduce — report\n")?;
    writeln!(
        h,
        "The paper: J. Hossain, A. Mahmud, N. K. Roy and H. R. Pota, \"Enhancement of Transient \
         Stability Limit and Voltage Regulation with Dynamic Loads Using Robust Excitation \
         Control\", *International Journal of Emerging Electric Power Systems* 14(6), 561–570, \
         2013, doi:10.1515/ijeeps-2013-0037.\n"
    )?;
    writeln!(h, "## Verdicts\n")?;
    writeln!(
        h,
        "Each claim of the paper this run can test, and the numbers that decide it (✓/✗ per \
         criterion; in the experiments the designed configuration comes first). A claim that \
         needs both configurations to ride through cannot be judged where one loses synchronism; \
         such an experiment is judged again, as a labelled supplement, at the longest fault \
         duration both survive.\n"
    )?;
    writeln!(h, "| § | the paper's claim | here | deciding numbers |")?;
    writeln!(h, "|---|---|---|---|")?;
    for c in claims {
        writeln!(
            h,
            "| {} | {} | **{}** | {} |",
            c.section, c.claim, c.verdict, c.deciding
        )?;
    }
    writeln!(
        h,
        "\nA **reference** row gives a conventional configuration's own numbers, against which the \
         designed ones are judged. The sections: 1–2 the controller FMU against closed forms (with \
         the closed-form **test design**, not the paper's controller), 3 the power flows, 4 the \
         plant FMU against the plant library, 5 the design pipeline (Designs A and B computed from \
         the plant, beside the paper's numbers, and the enhanced controller beyond the paper), 6 \
         the paper's four experiments through the exported FMUs, the comparison with conventional \
         excitation (time on limits, Efd and Vc figures) and the same runs in fmpy and SSP tools, \
         7 the title's two claims (critical clearing times of every line and of buses 16 and 20, \
         voltage regulation) for every configuration, 8 robustness over the operating region, 9 \
         the communication-step study.\n"
    )?;
    Ok(h)
}

/// The design pipeline's claims: the paper's uncertainty bound, the existence of its controller,
/// and the dominant closed-loop modes of Designs A and B.
fn design_claims(claims: &mut Vec<Claim>, ds: &steps::Designs) {
    let vc = &ds.designs[0].1.vc;
    if let Some(paper) = vc.descriptions.iter().find(|r| r.spec.name == "paper") {
        let sampled = paper
            .at_full
            .iter()
            .find(|e| !e.certified)
            .and_then(|e| e.channels.first())
            .map(|c| c.alpha);
        if let Some(alpha) = sampled {
            claims.push(Claim {
                section: "5",
                claim: "α = 0.925 bounds the nonlinearity over the paper's Ω (one IQC)".into(),
                verdict: if alpha <= 0.925 { HOLDS } else { DOES_NOT_HOLD },
                deciding: format!("sampled α = {alpha:.1} at the paper's Ω (a lower bound)"),
            });
        }
    }
    let pc = &vc.paper_conditions;
    claims.push(Claim {
        section: "5",
        claim: "a minimax LQG controller exists at the paper's Ω and α".into(),
        verdict: if pc.feasible_points > 0 {
            HOLDS
        } else {
            DOES_NOT_HOLD
        },
        deciding: pc.summary.clone(),
    });
    for (order, d, _) in &ds.designs {
        // The paper's dominant closed-loop modes (docs/model.md §P7).
        let (paper, (p_re, p_im)) = match order {
            DesignOrder::A => ("−0.51 ± j0.326", (-0.51, 0.326)),
            DesignOrder::B => ("−0.0091 ± j3.04", (-0.0091, 3.04)),
        };
        let (right, osc) = dominant(&d.closed_loop);
        let (verdict, deciding) = match osc {
            Some(m) => {
                let near = |x: f64, p: f64| (x - p).abs() <= MODE_TOLERANCE * p.abs();
                let stable = right.is_some_and(|r| r.re < 0.0);
                (
                    if near(m.re, p_re) && near(m.im, p_im) {
                        HOLDS
                    } else {
                        DOES_NOT_HOLD
                    },
                    format!(
                        "{:+.4} ± j{:.4} 1/s (within 20 % of both parts to hold); {}",
                        m.re,
                        m.im,
                        if stable {
                            "every mode of the full plant is stable"
                        } else {
                            "**a mode of the full plant is unstable**"
                        }
                    ),
                )
            }
            None => ("cannot be judged", "no oscillatory mode".into()),
        };
        claims.push(Claim {
            section: "5",
            claim: format!("Design {order:?}'s dominant closed-loop mode is {paper} 1/s"),
            verdict,
            deciding,
        });
    }
}

/// Relative tolerance on each part of a dominant mode for the paper's value to hold.
const MODE_TOLERANCE: f64 = 0.2;

/// Section 1: the controller FMU.
fn controller_section(report: &mut String, c: &steps::ControllerFmu) -> anyhow::Result<()> {
    writeln!(report, "## 1. Controller FMU\n")?;
    writeln!(
        report,
        "- `{}`, from the **test design** `data/designs/test-diagonal-7.json` (not the paper's controller: Ac = −diag(1..7) 1/s, Bc = Cc = 1; the PSS carries the paper's constants Kstab 0.43, Tw 5 s, T1 0.25 s, T2 0.02 s, T3 0.252 s, T4 0.039 s).\n",
        c.fmu.display()
    )?;
    Ok(())
}

/// Section 2: the controller FMU's step responses against their closed forms.
fn step_response_section(
    report: &mut String,
    sr: &steps::ControllerStepResponse,
    csv: &std::path::Path,
) -> anyhow::Result<()> {
    let ((du, t_u), (dw, t_w)) = (sr.dvtr_step, sr.domega_step);
    writeln!(report, "## 2. The controller FMU in gridfmu's master\n")?;
    writeln!(
        report,
        "Step of dVtr = {du} pu at t = {t_u} s and of dOmega = {dw} pu at t = {t_w} s; 10 s at a 1 ms communication step ({} rows, `{}`).\n",
        sr.rec.rows.len(),
        csv.display()
    )?;
    writeln!(
        report,
        "| signal | final value (pu) | max abs. deviation from the closed form (pu) |"
    )?;
    writeln!(report, "|---|---|---|")?;
    writeln!(
        report,
        "| G4.Vc | {:.6} | {:.2e} |",
        sr.final_values[0], sr.max_deviation[0]
    )?;
    writeln!(
        report,
        "| G2.Vs | {:.6} | {:.2e} |\n",
        sr.final_values[1], sr.max_deviation[1]
    )?;
    let wall = sr.wall.as_secs_f64();
    writeln!(
        report,
        "Wall time of the 10 000-step run: {:.1} ms ({:.2} µs per communication step, including recording).\n",
        wall * 1e3,
        wall * 1e6 / 10_000.0
    )?;
    Ok(())
}

/// Section 3: the power flows.
fn power_flow_section(
    report: &mut String,
    flows: &[(&str, gridfmu::power::powerflow::PowerFlowReport)],
) -> anyhow::Result<()> {
    writeln!(report, "## 3. Power flow\n")?;
    writeln!(
        report,
        "| case | generation (MW) | load (MW) | losses (MW) | iterations |"
    )?;
    writeln!(report, "|---|---|---|---|---|")?;
    for (name, r) in flows {
        writeln!(
            report,
            "| {name} | {:.2} | {:.2} | {:.2} | {} |",
            r.total_generation_mw, r.total_load_mw, r.losses_mw, r.iterations
        )?;
    }
    writeln!(
        report,
        "\nThe paper quotes 6193.41 MW of generation for the published system (`ne39-pai`).\n"
    )?;
    Ok(())
}

/// Section 4: the plant FMU against the plant library.
fn plant_section(
    report: &mut String,
    pr: &steps::PlantFmuRun,
    csv: &std::path::Path,
) -> anyhow::Result<()> {
    writeln!(report, "## 4. The plant FMU in gridfmu's master\n")?;
    let v16 = pr.signal("Bus16.Vm");
    let vt4 = pr.signal("G4.Vt");
    let t_end = pr.end_time();
    writeln!(
        report,
        "`NewEngland39.fmu` (case `ne39-pai`, configuration `none`: G4 at fixed field, G2 on its AVR without PSS, the other machines on AVR + conventional PSS), 3-phase fault at bus 16 from 1.0 s to 1.15 s, {} s at a 10 ms communication step (`{}`).\n",
        pr.scenario.default_stop,
        csv.display()
    )?;
    writeln!(report, "| figure | value |\n|---|---|")?;
    writeln!(
        report,
        "| run end | {} |",
        match &pr.end {
            RunEnd::Completed => format!("completed at {t_end:.2} s"),
            RunEnd::Terminated { time, reason, .. } =>
                format!("terminated at {time:.3} s: {reason}"),
        }
    )?;
    writeln!(
        report,
        "| min V(bus 16) during the fault | {:.4} pu |",
        v16.iter().copied().fold(f64::INFINITY, f64::min)
    )?;
    writeln!(
        report,
        "| min / final Vt of G4 | {:.4} / {:.4} pu |",
        vt4.iter().copied().fold(f64::INFINITY, f64::min),
        vt4.last().copied().unwrap_or(f64::NAN)
    )?;
    writeln!(
        report,
        "| FMU vs plant library (same run), max relative difference | {:.2e} |",
        pr.max_relative_difference
    )?;
    writeln!(
        report,
        "| wall time through the FMU | {:.1} ms ({:.0}× real time) |\n",
        pr.wall * 1e3,
        t_end / pr.wall.max(1e-9)
    )?;
    Ok(())
}

/// Section 6: the paper's experiments, the comparison with conventional excitation, the
/// supplementary runs, the files for other tools, the uncontrolled configurations and their modes.
fn experiments_section(
    report: &mut String,
    claims: &mut Vec<Claim>,
    cx: &RunContext,
    root: &std::path::Path,
) -> anyhow::Result<Vec<exps::VersusExperiment>> {
    let out = cx.out;
    writeln!(
        report,
        "## 6. The paper's experiments through the FMUs\n\nEach run: `NewEngland39.fmu` (ne39-paper; the \
         designed configurations read Vc and G2's Vs from `RobustExcitation.fmu` of Design A or B; \
         `baseline` reads G4's dEfd and G2's Vs from `Ieee421Baseline.fmu`) in gridfmu's master at a 5 ms \
         communication step, Gauss–Seidel. CSVs in `experiments/`. Settling: the time after the \
         disturbance (1 s) from which the signal stays within ±2 % of its final value; damping ratio: \
         of the dominant oscillation (0.1–3 Hz) in the power (or angle) signal after 1.5 s, by the \
         logarithmic decrement of its swings (turning points with reversals under 5 % of the \
         range ignored; a least-squares line through ln(swing); `crates/models/src/control/metrics.rs`).\n"
    )?;
    let mut lost = Vec::new();
    for e in &EXPERIMENTS {
        let x = exps::experiment(e, cx).with_context(|| format!("experiment `{}`", e.scenario))?;
        report.push_str(&experiment_section(e, &x, out)?);
        let (verdict, deciding) = verdict_cells(&x);
        claims.push(Claim {
            section: "6",
            claim: format!("{} (`{}`): {}", e.figures, e.scenario, e.claim),
            verdict,
            deciding,
        });
        if x.results.iter().any(|r| !r.completed()) {
            lost.push(e);
        }
    }
    let efd_limits = g4_efd_limits(cx.case)?;
    let versus = exps::versus_conventional(cx, efd_limits)?;
    report.push_str(&versus_section(&versus, efd_limits, cx.ctrls, out)?);
    // Where the paper's 150 ms loses synchronism, the claim judged at the longest fault duration
    // (10 ms grid) both configurations survive: supplementary, labelled as such.
    if !lost.is_empty() {
        writeln!(
            report,
            "### Supplementary: the lost experiments at a fault duration they survive\n\n\
             The paper clears these faults after 150 ms; here that loses synchronism (above). \
             Below, each such experiment at the longest fault duration on a 10 ms grid at which \
             both configurations ride through (searched through the FMUs, 5 ms, Gauss–Seidel). \
             This is not the paper's experiment; it shows whether the paper's comparison holds \
             where a comparison can be made.\n"
        )?;
    }
    for e in lost {
        match exps::survivable_clearing(e, cx, 0.01)? {
            Some(d) => {
                let sc = exps::with_clearing(&Scenario::named(e.scenario)?, d);
                let x = exps::experiment_with(e, &sc, &sc.name, cx)?;
                let section = experiment_section(e, &x, out)?;
                let (verdict, deciding) = verdict_cells(&x);
                claims.push(Claim {
                    section: "6",
                    claim: format!(
                        "{} at a {:.0} ms fault (supplementary; the paper: 150 ms)",
                        e.figures,
                        d * 1e3
                    ),
                    verdict,
                    deciding,
                });
                writeln!(
                    report,
                    "Fault duration {:.0} ms (paper: 150 ms).\n",
                    d * 1e3
                )?;
                report.push_str(&section.replacen("### ", "#### ", 1));
            }
            None => writeln!(
                report,
                "`{}`: no fault duration on the 10 ms grid below 150 ms lets both \
                 configurations ride through.\n",
                e.scenario
            )?,
        }
    }
    // The same runs for other tools: SSP packages (written with each experiment) and the FMI
    // cross-check files of the three FMUs.
    let flat_plant = gridfmu::studies::pairs::export_plant(
        cx.case,
        Configuration::Designed,
        &Scenario::named("flat")?,
        cx.lib,
        &out.join("fmus").join("flat-designed"),
    )?;
    let xc_root = root.join("cross-check");
    gridfmu::studies::cross_check::write_all(
        &[
            ("RobustExcitation".into(), cx.ctrls.design_a.clone()),
            ("Ieee421Baseline".into(), cx.ctrls.baseline.clone()),
            ("NewEngland39".into(), flat_plant),
        ],
        &xc_root,
    )?;
    writeln!(
        report,
        "### The same runs in other tools\n\n\
         - `experiments/ssp/<scenario>-<configuration>.ssp`: each run above as an SSP 1.0 package \
         (the plant FMU, its controller FMU, the connections, `enablePss = false` for `vc` as a \
         parameter binding, the scenario's stop time as the default experiment). \
         `validation/test_ssp.py` runs such packages in `fmpy.ssp.simulation.simulate_ssp` and \
         compares them with gridfmu's master (Jacobi, same step): every plant signal within \
         1e-9 relative.\n\
         - `validation/test_experiment_fmpy.py` runs the eight runs of the paper's experiments, \
         full length, in an fmpy FMU2Slave master and in gridfmu's (both orderings): every \
         recorded signal within 1e-9 relative, and the same loss-of-synchronism time.\n\
         - `cross-check/fmus/2.0/cs/linux64/gridfmu/{ver}/<Model>/`: the FMI cross-check files \
         of RobustExcitation.fmu (Design A), Ieee421Baseline.fmu and NewEngland39.fmu (plant side \
         of `designed`, flat scenario): `_in.csv`, `_ref.csv` (gridfmu's master), `_ref.opt`, \
         ReadMe.md; `validation/test_cross_check.py` validates them with fmpy's cross-check \
         tools and re-runs each FMU in `fmpy.simulate_fmu`.\n",
        ver = env!("CARGO_PKG_VERSION")
    )?;
    // What the uncontrolled configurations do (the reader must see what the controllers buy).
    writeln!(report, "### Without the designed controllers\n")?;
    writeln!(
        report,
        "| scenario | configuration | run | G4.Vt min (pu) | G4.P damping ratio |"
    )?;
    writeln!(report, "|---|---|---|---|---|")?;
    for u in exps::uncontrolled(cx)? {
        let (sc, c) = (u.scenario, u.run.config);
        u.run.rec.write_csv(&out.join(format!("{sc}_{c}.csv")))?;
        writeln!(
            report,
            "| {sc} | {c} | {} | {:.4} | {} |",
            ending(&u.run.end),
            u.vt_min,
            u.damping_p4.map_or("—".into(), |z| format!("{z:.4}"))
        )?;
    }
    writeln!(report)?;
    modes_section(report, claims, &steps::linearised_modes(cx.case)?)?;
    Ok(versus)
}

/// G4's static-exciter limits in the case (pu).
fn g4_efd_limits(case: &gridfmu::power::case::Case) -> anyhow::Result<[f64; 2]> {
    let m = case
        .machines
        .iter()
        .find(|m| m.generator == 4)
        .context("the case has no G4")?;
    Ok([m.exciter.efd_min, m.exciter.efd_max])
}

/// Each experiment's excursions of G4 beside the region the design certified.
fn excursions_section(
    report: &mut String,
    ds: &steps::Designs,
    versus: &[exps::VersusExperiment],
) -> anyhow::Result<()> {
    let vc = &ds.designs[0].1.vc;
    let half = vc.polytope.half_widths(vc.local.n(), vc.scale);
    let names = vc.local.state_names();
    let at = |n: &str| names.iter().position(|x| x == n).map(|i| half[i]);
    let (d_delta, d_vtr) = (
        at("delta").unwrap_or(f64::NAN),
        at("Vtr").unwrap_or(f64::NAN),
    );
    writeln!(
        report,
        "### The experiments beside the certified region\n\n\
         The minimax LQG design certifies its bound on the nonlinearity over Ω at the design scale \
         {:.4} of the paper's polytope: |Δδ| ≤ {:.2}° and |ΔVtr| ≤ {:.4} pu around the operating \
         point (docs/design.md; the other states likewise). Outside it the guarantee says nothing. \
         Each experiment's largest excursions of G4 in the runs above (Δδ of G4 from the centre of \
         inertia, ΔVt of its terminal voltage, from their initial values):\n",
        vc.scale,
        d_delta.to_degrees(),
        d_vtr
    )?;
    writeln!(
        report,
        "| experiment | configuration | max |Δδ4| (°) | × certified | max |ΔVt4| (pu) | × certified |\n|---|---|---|---|---|---|"
    )?;
    for x in versus {
        for r in x.rows.iter().filter(|r| r.config.is_designed()) {
            let dmax = |y: &[f64]| {
                let y0 = y.first().copied().unwrap_or(0.0);
                y.iter().fold(0.0f64, |m, v| m.max((v - y0).abs()))
            };
            let dd = dmax(&r.run.signal("G4.delta")).to_degrees();
            let dv = dmax(&r.run.signal("G4.Vt"));
            writeln!(
                report,
                "| `{}` | {} | {dd:.1} | {:.1} | {dv:.3} | {:.1} |",
                x.scenario,
                r.config,
                dd / d_delta.to_degrees(),
                dv / d_vtr
            )?;
        }
    }
    writeln!(report)?;
    Ok(())
}

/// The title's claims: the CCT table of every configuration and the voltage-regulation figures,
/// with their verdicts.
fn title_section(
    report: &mut String,
    claims: &mut Vec<Claim>,
    case: &gridfmu::power::case::Case,
    design: &std::path::Path,
    versus: &[exps::VersusExperiment],
    root: &std::path::Path,
) -> anyhow::Result<()> {
    use gridfmu::studies::cct;
    use gridfmu::studies::title;
    writeln!(
        report,
        "## 7. The title's claims: transient stability limit and voltage regulation\n\n\
         **Transient stability limit.** The critical clearing time (CCT) of a 3-phase fault at the \
         middle of every line of `ne39-paper` (tripped where the network stays connected, the \
         fault removed on the bridge 16–19) and at buses 16 and 20, by bisection on a 5-ms grid \
         inside the plant (`gridfmu cct`, docs/cct.md; the controllers of `design-enhanced.json`). \
         A configuration's CCT is higher than another's where it rides through a clearing time the \
         other does not; the same bracket is a tie.\n"
    )?;
    let started = Instant::now();
    let out = cct::run(
        &title::cct_request(design, &root.join("design-B.json")),
        &|| {},
    )?;
    let dir = root.join("cct");
    std::fs::create_dir_all(&dir)?;
    cct::write_csv(&dir.join("cct.csv"), &out)?;
    super::cct::plot(&dir.join("cct.png"), &out, (0.0, 1.0))?;
    writeln!(
        report,
        "| configuration | faults | min CCT (s) | median CCT (s) | Σ CCT (s) |\n|---|---|---|---|---|"
    )?;
    for t in out.tables.iter().filter(|t| t.case.name == case.name) {
        let mut v: Vec<f64> = out
            .tasks
            .iter()
            .zip(&out.results)
            .filter(|((k, _), _)| {
                out.tables[*k].config == t.config && out.tables[*k].case.name == t.case.name
            })
            .map(|(_, r)| r.cct)
            .collect();
        v.sort_by(f64::total_cmp);
        let sum: f64 = v.iter().sum();
        writeln!(
            report,
            "| {} | {} | {:.4} | {:.4} | {sum:.3} |",
            t.config,
            v.len(),
            v.first().copied().unwrap_or(f64::NAN),
            v.get(v.len() / 2).copied().unwrap_or(f64::NAN)
        )?;
        if !title::DESIGNED.contains(&t.config) {
            claims.push(Claim {
                section: "7",
                claim: format!("`{}`'s transient stability limit (the reference)", t.config),
                verdict: REFERENCE,
                deciding: format!(
                    "Σ CCT {sum:.3} s over {} faults, min {:.4} s",
                    v.len(),
                    v.first().copied().unwrap_or(f64::NAN)
                ),
            });
        }
    }
    writeln!(
        report,
        "\n{} simulations, {:.1} s wall. Every site and configuration: `cct/cct.csv`, `cct/cct.png`.\n",
        out.stats.runs,
        started.elapsed().as_secs_f64()
    )?;
    push_title_claims(report, claims, title::stability_claims(&out, &case.name))?;
    writeln!(
        report,
        "\n**Voltage regulation.** From the runs of section 6 (through the FMUs): G4's offset after \
         the bus-20 load step (|Vt(20 s) − Vt(0)|; zero offset counts within {} pu) and its \
         recovery into ±{} pu of the pre-fault voltage after each 150-ms fault (table above).\n",
        title::OFFSET_GOAL_PU,
        exps::RECOVERY_BAND_PU
    )?;
    for c in title::CONFIGS {
        let offset = versus
            .iter()
            .find(|x| x.scenario == "bus20-load-step")
            .and_then(|x| x.row(c))
            .map(|r| r.vt_offset);
        let recoveries: Vec<String> = versus
            .iter()
            .filter(|x| x.scenario != "bus20-load-step")
            .filter_map(|x| {
                x.row(c).map(|r| {
                    format!(
                        "`{}` {}",
                        x.scenario,
                        if r.completed() {
                            super::experiments::fmt_opt(r.vt_recovery, 2) + " s"
                        } else {
                            "lost".into()
                        }
                    )
                })
            })
            .collect();
        if !title::DESIGNED.contains(&c) {
            claims.push(Claim {
                section: "7",
                claim: format!("`{c}`'s voltage regulation (the reference)"),
                verdict: REFERENCE,
                deciding: format!(
                    "load-step offset {}; recovery {}",
                    offset.map_or("—".into(), |o| format!("{o:+.4} pu")),
                    recoveries.join(", ")
                ),
            });
        }
    }
    push_title_claims(report, claims, title::regulation_claims(versus))?;
    writeln!(report)?;
    Ok(())
}

/// Each title claim as a line of section 7 and a row of the verdict table.
fn push_title_claims(
    report: &mut String,
    claims: &mut Vec<Claim>,
    title_claims: Vec<gridfmu::studies::title::TitleClaim>,
) -> anyhow::Result<()> {
    for c in title_claims {
        let verdict = if c.holds { HOLDS } else { DOES_NOT_HOLD };
        writeln!(report, "- {}: **{verdict}** — {}", c.claim, c.deciding)?;
        claims.push(Claim {
            section: "7",
            claim: c.claim,
            verdict,
            deciding: c.deciding,
        });
    }
    Ok(())
}

/// The robustness study's summary (section 8), its CSV and the claim that `enhanced` rides
/// through wherever `baseline` does.
fn robustness_section(
    report: &mut String,
    claims: &mut Vec<Claim>,
    case: &gridfmu::power::case::Case,
    design: &std::path::Path,
    root: &std::path::Path,
) -> anyhow::Result<()> {
    use gridfmu::studies::robustness;
    let started = Instant::now();
    let (points, bridges) = robustness::operating_points(case);
    let mut configs = Vec::new();
    for c in robustness::CONFIGS {
        configs.push(super::design::plant_config(case, c, Some(design))?);
    }
    let rows = robustness::run(case, &configs, &points, &|| {})?;
    let dir = root.join("robustness");
    std::fs::create_dir_all(&dir)?;
    robustness::write_csv(&dir.join("robustness.csv"), &rows)?;
    let text = super::robustness::summary_text(&rows, points.len(), &bridges)?;
    std::fs::write(dir.join("robustness.md"), &text)?;
    writeln!(
        report,
        "## 8. Robustness over the operating region (`gridfmu robustness`)\n\n{text}\n\
         Every run: `robustness/robustness.csv` ({:.1} s wall).\n",
        started.elapsed().as_secs_f64()
    )?;
    for other in [
        gridfmu::power::plant::Configuration::Baseline,
        gridfmu::power::plant::Configuration::Avr,
    ] {
        let (tallies, lost) =
            robustness::summary(&rows, gridfmu::power::plant::Configuration::Enhanced, other);
        let t = tallies[0];
        claims.push(Claim {
            section: "8",
            claim: format!(
                "`enhanced` rides through wherever `{other}` does, at every operating point of the study"
            ),
            verdict: if lost.is_empty() { HOLDS } else { DOES_NOT_HOLD },
            deciding: format!(
                "ride-through wins / ties / losses {} / {} / {}{}",
                t.wins,
                t.ties,
                t.losses,
                if lost.is_empty() {
                    String::new()
                } else {
                    format!(
                        "; lost where {other} rides through: {}",
                        lost.iter()
                            .map(|(p, x)| format!("{p} `{x}`"))
                            .collect::<Vec<_>>()
                            .join(", ")
                    )
                }
            ),
        });
    }
    Ok(())
}

/// The uncontrolled configurations linearised: the paper's claims about them (Table 1: `none` has
/// a real mode at +0.45 1/s; the AVR adds negative damping to the electromechanical mode).
fn modes_section(
    report: &mut String,
    claims: &mut Vec<Claim>,
    modes: &[steps::LinearisedModes],
) -> anyhow::Result<()> {
    writeln!(
        report,
        "Linearised (ne39-paper, `gridfmu modes`): the paper's critical modes beside the \
         project's (the rightmost real mode; the least-damped oscillatory mode led by G2).\n\n\
         | configuration | rightmost mode | rightmost real mode (paper +0.45) | G2's mode (paper \
         −0.0091 ± j3.1, ζ 0.0029) |\n|---|---|---|---|"
    )?;
    let fmt = |x: Option<&Mode>| {
        x.map_or("—".to_string(), |m| {
            if m.im == 0.0 {
                format!("{:+.4}", m.re)
            } else {
                format!("{:+.4} ± j{:.3} (ζ {:.4})", m.re, m.im.abs(), m.damping)
            }
        })
    };
    for m in modes {
        writeln!(
            report,
            "| {} | {} | {} | {} |",
            m.config,
            fmt(m.rightmost.as_ref()),
            fmt(m.real.as_ref()),
            fmt(m.electromechanical.as_ref())
        )?;
    }
    let g2_damping: Vec<Option<f64>> = modes
        .iter()
        .map(|m| m.electromechanical.as_ref().map(|m| m.damping))
        .collect();
    let unstable_none = modes[0].real.as_ref().is_some_and(|m| m.re > 0.0);
    let avr_verdict = match (g2_damping[0], g2_damping[1]) {
        (Some(n), Some(a)) if a < n => format!(
            "**holds, weakly**: the AVR lowers the damping of G2's mode from ζ {n:.4} to {a:.4}"
        ),
        (Some(n), Some(a)) => format!(
            "**does not hold**: the AVR does not lower the damping of G2's mode (ζ {n:.4} → {a:.4})"
        ),
        _ => "cannot be judged: G2's mode was not found".to_string(),
    };
    claims.push(Claim {
        section: "6",
        claim: "without the designed controllers (`none`) the plant is unstable: a real mode at \
                +0.45 1/s"
            .into(),
        verdict: if unstable_none { HOLDS } else { DOES_NOT_HOLD },
        deciding: match modes[0].real.as_ref() {
            Some(m) => format!("rightmost real mode {:+.4} 1/s", m.re),
            None => "no real mode".into(),
        },
    });
    claims.push(Claim {
        section: "6",
        claim: "the AVR lowers the damping of G2's mode".into(),
        verdict: match (g2_damping[0], g2_damping[1]) {
            (Some(n), Some(a)) if a < n => HOLDS,
            (Some(_), Some(_)) => DOES_NOT_HOLD,
            _ => "cannot be judged",
        },
        deciding: match (g2_damping[0], g2_damping[1]) {
            (Some(n), Some(a)) => format!("ζ {n:.4} (`none`) → {a:.4} (`avr`)"),
            _ => "G2's mode not found".into(),
        },
    });
    writeln!(
        report,
        "\nThe paper's `none` is unstable (+0.45): {}. The AVR's negative damping: {avr_verdict}.\n",
        if unstable_none {
            "**holds**"
        } else {
            "**does not hold** here: no real mode in the right half plane (no motor size gives \
             +0.45, docs/design.md, motor calibration)"
        }
    )?;
    Ok(())
}
