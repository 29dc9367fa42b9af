//! The report of the paper's experiments (computed by `gridfmu::studies::experiments`): per
//! experiment its CSVs, SSP packages, the two figures and the section's text; the comparison with
//! conventional excitation; the communication-step table.

use std::fmt::Write as _;
use std::path::Path;

use gridfmu::fmi::master::{Ordering, RunEnd};
use gridfmu::studies::experiments::{
    Comparison, ExperimentRuns, LIMIT_FROM_S, Measure, Outcome, PAPER_DESIGN_B_DIP,
    PaperExperiment, RECOVERY_BAND_PU, StepRun, Verdict, VersusExperiment, resolution,
};
use gridfmu::studies::pairs::RunResult;

pub(crate) fn fmt_opt(v: Option<f64>, digits: usize) -> String {
    v.map_or("—".to_string(), |x| format!("{x:.digits$}"))
}

/// How a run ended, for the report.
pub fn ending(end: &RunEnd) -> String {
    match end {
        RunEnd::Completed => "rode through".to_string(),
        RunEnd::Terminated { time, reason, .. } => {
            // The FMU's message after its "terminated at t = … s: " prefix.
            let why = reason.rsplit_once(" s: ").map_or(reason.as_str(), |x| x.1);
            let short: String = why.chars().take(100).collect();
            if why.contains("lost synchronism") {
                format!("**lost synchronism** at t = {time:.2} s ({short})")
            } else {
                format!("**ended early** at t = {time:.2} s ({short})")
            }
        }
    }
}

/// The unit of an experiment's power (or angle) signal in the report's tables and figures.
fn power_unit(signal: &str) -> &'static str {
    match signal.rsplit('.').next() {
        Some("P") => "MW",
        Some("Q") => "Mvar",
        _ => "°",
    }
}

/// Two traces whose largest difference is at most this fraction of the first one's range are
/// drawn as they are (both visible) and said to coincide.
const COINCIDENT: f64 = 0.01;

/// Write an experiment's files into `out`: the SSP packages (`ssp/<tag>-<configuration>.ssp`),
/// one CSV per run (`<tag>_<configuration>.csv`) and the two figures; returns the figures' names.
pub fn write_files(
    e: &PaperExperiment,
    x: &ExperimentRuns,
    out: &Path,
) -> anyhow::Result<Vec<String>> {
    let tag = &x.tag;
    for (sys, r) in x.ssp.iter().zip(&x.results) {
        gridfmu::fmi::ssp::write_ssp(sys, &out.join("ssp").join(format!("{}.ssp", sys.name)))?;
        r.rec
            .write_csv(&out.join(format!("{tag}_{}.csv", r.config)))?;
    }
    // The two figures, like the paper's: both configurations on one plot.
    let results = &x.results;
    let t: Vec<Vec<f64>> = results
        .iter()
        .map(|r| r.rec.column("time").unwrap_or_default())
        .collect();
    let mut figure_files = Vec::new();
    for (k, sig) in [e.voltage, e.power].iter().enumerate() {
        let ys: Vec<Vec<f64>> = results
            .iter()
            .map(|r| {
                let y = r.signal(sig);
                if sig.ends_with("delta") {
                    y.iter().map(|v| v.to_degrees()).collect()
                } else {
                    y
                }
            })
            .collect();
        let labels: Vec<String> = results.iter().map(|r| r.config.to_string()).collect();
        let curves: Vec<super::figures::Curve> = (0..results.len())
            .map(|i| super::figures::Curve {
                label: &labels[i],
                x: &t[i],
                y: &ys[i],
                ended: match &results[i].end {
                    RunEnd::Completed => None,
                    RunEnd::Terminated { time, .. } => Some(format!(
                        "lost synchronism at t\u{a0}=\u{a0}{time:.2}\u{a0}s"
                    )),
                },
            })
            .collect();
        let name = format!("fig{:02}_{tag}_{sig}.png", e.figure_numbers[k]);
        let (unit, short) = match sig.rsplit('.').next() {
            Some("Vt") => ("pu", "pu"),
            Some("P") => ("MW", "MW"),
            Some("Q") => ("Mvar", "Mvar"),
            _ => ("degrees from the centre of inertia", "°"),
        };
        // Traces that lie on top of each other are said to, with by how much they differ.
        let mut notes = Vec::new();
        if let [a, b] = &ys[..]
            && a.len() == b.len()
        {
            let diff = a
                .iter()
                .zip(b)
                .map(|(p, q)| (p - q).abs())
                .fold(0.0, f64::max);
            let range = a.iter().copied().fold(f64::NEG_INFINITY, f64::max)
                - a.iter().copied().fold(f64::INFINITY, f64::min);
            if diff <= COINCIDENT * range {
                notes.push(format!(
                    "{} and {} coincide: they differ by at most {diff:.1e} {short}",
                    labels[0], labels[1]
                ));
            }
        }
        super::figures::line_figure(
            &out.join(&name),
            &format!("Fig. {}: {sig}, {tag} ({})", e.figure_numbers[k], e.figures),
            "time (s)",
            &format!("{sig} ({unit})"),
            &curves,
            &notes,
        )?;
        figure_files.push(name);
    }
    Ok(figure_files)
}

/// One experiment's files and its report section.
pub fn experiment_section(
    e: &PaperExperiment,
    x: &ExperimentRuns,
    out: &Path,
) -> anyhow::Result<String> {
    let figure_files = write_files(e, x, out)?;
    let tag = &x.tag;
    let mut s = String::new();
    writeln!(
        s,
        "### {} — `{tag}`: {} vs {}\n",
        e.figures, e.configs[0], e.configs[1]
    )?;
    writeln!(
        s,
        "| configuration | run | {v} min (pu) | {v} final (pu) | {v} settling ±2 % (s) | {p} peak deviation ({unit}) | {p} settling (s) | damping ratio (f, Hz) | G2 first swing (°) |",
        v = e.voltage,
        p = e.power,
        unit = power_unit(e.power)
    )?;
    writeln!(s, "|---|---|---|---|---|---|---|---|---|")?;
    // Angles are tabled in degrees, as the figures show them.
    let to_unit = |v: f64| {
        if e.power.ends_with("delta") {
            v.to_degrees()
        } else {
            v
        }
    };
    for (r, f) in x.results.iter().zip(&x.figures) {
        // A run that did not finish has no final value and no settling time.
        let done = |v: String| if r.completed() { v } else { "—".into() };
        match f {
            Some(f) => writeln!(
                s,
                "| {} | {} | {:.4} | {} | {} | {:.3} | {} | {} ({}) | {:.1} |",
                r.config,
                ending(&r.end),
                f.voltage.min,
                done(format!("{:.4}", f.voltage.last)),
                done(fmt_opt(f.voltage.settling_time, 2)),
                to_unit(f.power.peak_deviation),
                done(fmt_opt(f.power.settling_time, 2)),
                fmt_opt(f.power.damping, 3),
                fmt_opt(f.power.frequency_hz, 2),
                f.first_swing_deg
            )?,
            None => writeln!(
                s,
                "| {} | {} | — | — | — | — | — | — | — |",
                r.config,
                ending(&r.end)
            )?,
        }
    }
    writeln!(
        s,
        "\nFigures: {}.",
        figure_files
            .iter()
            .map(|f| format!("[`{f}`](experiments/{f})"))
            .collect::<Vec<_>>()
            .join(", ")
    )?;
    writeln!(s, "\nThe paper: {}.", e.claim)?;
    writeln!(s, "{}\n", verdict_text(&x.verdict, &x.results))?;
    Ok(s)
}

/// An experiment's row of the report's verdict table: "holds" / "does not hold" / "cannot be
/// judged", and the numbers that decide it (each criterion's, designed configuration first).
pub fn verdict_cells(x: &ExperimentRuns) -> (&'static str, String) {
    let (a, b) = (&x.results[0], &x.results[1]);
    match &x.verdict {
        Verdict::CannotJudge => {
            let lost: Vec<String> = [a, b]
                .iter()
                .filter_map(|r| match &r.end {
                    RunEnd::Terminated { time, .. } => {
                        Some(format!("{} lost synchronism at t = {time:.2} s", r.config))
                    }
                    RunEnd::Completed => None,
                })
                .collect();
            ("cannot be judged", lost.join("; "))
        }
        Verdict::NoFigures => ("cannot be judged", "record too short for figures".into()),
        Verdict::Judged {
            criteria,
            damping,
            settling,
            min_voltage,
            difference_after,
        } => {
            let numbers: Vec<String> = criteria
                .iter()
                .map(|c| {
                    // A tie is written as a tie (within the criterion's resolution).
                    let mark = match (c.holds, c.tie) {
                        (_, true) => "= tie:",
                        (true, false) => "✓",
                        (false, false) => "✗",
                    };
                    match c.measure {
                        Measure::PaperDip => format!(
                            "{mark} {} min voltage {:.3} pu (paper: about {PAPER_DESIGN_B_DIP})",
                            b.config, min_voltage[1]
                        ),
                        Measure::Damping => {
                            format!("{mark} ζ {:.3} vs {:.3}", damping[0], damping[1])
                        }
                        Measure::Settling => format!(
                            "{mark} settling {:.2} s vs {:.2} s",
                            settling[0], settling[1]
                        ),
                        Measure::MinVoltage => format!(
                            "{mark} min voltage {:.3} vs {:.3} pu",
                            min_voltage[0], min_voltage[1]
                        ),
                        Measure::Difference => {
                            format!("{mark} max |ΔV| after the clearing {difference_after:.4} pu")
                        }
                    }
                })
                .collect();
            let verdict = if x.verdict.holds() {
                "holds"
            } else {
                "does not hold"
            };
            (
                verdict,
                format!("{} ({} vs {})", numbers.join("; "), a.config, b.config),
            )
        }
    }
}

/// The verdict in words.
fn verdict_text(v: &Verdict, r: &[RunResult]) -> String {
    let (a, b) = (&r[0], &r[1]);
    match v {
        Verdict::CannotJudge => format!(
            "**Cannot be judged as in the paper**: {} {}, {} {}. Both configurations must ride \
             through for the comparison the paper makes.",
            a.config,
            ending(&a.end),
            b.config,
            ending(&b.end)
        ),
        Verdict::NoFigures => "No figures (record too short).".into(),
        Verdict::Judged {
            criteria,
            damping,
            settling,
            min_voltage,
            difference_after,
        } => {
            let list: Vec<String> = criteria
                .iter()
                .map(|c| {
                    let r = match (c.holds, c.tie) {
                        (_, true) => "a tie (within the resolution)",
                        (true, false) => "yes",
                        (false, false) => "no",
                    };
                    format!("{}: {r}", c.what)
                })
                .collect();
            format!(
                "**{}** ({}): damping ratio {} {:.4} vs {} {:.4}; voltage settling {:.2} s vs {:.2} s; minimum voltage {:.4} vs {:.4} pu; largest voltage difference after the clearing {difference_after:.4} pu. Resolutions: ζ {}, time {} s, voltage {} pu.",
                if v.holds() { "Holds" } else { "Does not hold" },
                list.join("; "),
                a.config,
                damping[0],
                b.config,
                damping[1],
                settling[0],
                settling[1],
                min_voltage[0],
                min_voltage[1],
                resolution::DAMPING,
                resolution::TIME_S,
                resolution::VOLTAGE_PU
            )
        }
    }
}

/// The communication-step table of one experiment.
pub fn step_table(e: &PaperExperiment, runs: &[StepRun]) -> anyhow::Result<String> {
    let mut s = String::new();
    writeln!(
        s,
        "| step (ms) | ordering | run | max |Δ{v}| vs 1 ms GS (pu) | damping ratio of {p} |",
        v = e.voltage,
        p = e.power
    )?;
    writeln!(s, "|---|---|---|---|---|")?;
    for r in runs {
        writeln!(
            s,
            "| {:.0} | {} | {} | {:.2e} | {} |",
            r.step * 1e3,
            match r.ordering {
                Ordering::GaussSeidel => "Gauss–Seidel",
                Ordering::Jacobi => "Jacobi",
            },
            ending(&r.end),
            r.max_voltage_difference,
            fmt_opt(r.damping, 4)
        )?;
    }
    Ok(s)
}

/// The communication-step study as one figure, `step_study.png` in `out`: per experiment and
/// ordering, max |ΔV| against the 1 ms Gauss–Seidel run over the step (the reference itself, 0,
/// is left out of the log axis). Returns the file's name.
pub fn step_figure(
    studies: &[(&PaperExperiment, Vec<StepRun>)],
    out: &Path,
) -> anyhow::Result<String> {
    let labels: Vec<String> = studies
        .iter()
        .flat_map(|(e, _)| {
            [
                format!("{} GS", e.scenario),
                format!("{} Jacobi", e.scenario),
            ]
        })
        .collect();
    let mut series = Vec::new();
    for (i, (_, runs)) in studies.iter().enumerate() {
        for (j, ordering) in [Ordering::GaussSeidel, Ordering::Jacobi].iter().enumerate() {
            series.push(super::figures::Points {
                label: &labels[2 * i + j],
                points: runs
                    .iter()
                    .filter(|r| r.ordering == *ordering)
                    .map(|r| (r.step * 1e3, r.max_voltage_difference))
                    .collect(),
            });
        }
    }
    let name = "step_study.png".to_string();
    super::figures::log_figure(
        &out.join(&name),
        "The communication step: designed runs against 1 ms Gauss–Seidel (10 s)",
        "communication step (ms)",
        "max |ΔV| of the experiment's voltage (pu)",
        &series,
        &["GS: Gauss–Seidel (solid, circles); Jacobi: dashed, triangles".to_string()],
    )?;
    Ok(name)
}

/// The section "Does a designed controller beat conventional excitation?", with the G4.Efd and
/// Vc figures of every experiment (limits drawn) written into `out`.
pub fn versus_section(
    experiments: &[VersusExperiment],
    efd_limits: [f64; 2],
    ctrls: &gridfmu::studies::pairs::Controllers,
    out: &Path,
) -> anyhow::Result<String> {
    let mut s = String::new();
    writeln!(
        s,
        "### Does a designed controller beat conventional excitation?\n\n\
         Each experiment at the paper's fault duration, through the FMUs (5 ms, Gauss–Seidel): \
         `enhanced` (the supervised minimax LQG controller with integral action on G4's regulator \
         + the PSS tuned with it on G2; beyond the paper), `designed` and `design-b` (the paper's \
         Designs A and B), against `baseline` (IEEE 421.5 ESAC1A on G4 + IEEEST on G2) and `avr` \
         (G4 and G2 on the proportional static AVR, Ka = 50, no PSS on G2); `none` (G4 at fixed \
         field) for reference. The other machines are the same in every configuration. Better is: \
         a higher minimum G4.Vt **after** the disturbance (during a fault the fault sets it), a \
         faster recovery into ±{RECOVERY_BAND_PU} pu of the pre-disturbance voltage, a shorter \
         settling (±2 % of the final value), a smaller final offset |G4.Vt(end) − G4.Vt(0)|, \
         larger damping ratios of G4.P and G2.delta (logarithmic decrement from 1.5 s; — where no \
         oscillation is left to measure, which counts as the better damping). A difference within \
         the resolution (voltage {} pu, time {} s, ζ {}) is a **tie**. Time on limits: G4's field \
         voltage at the static exciter's limits ({:.0} / {:.0} pu) and the controller FMU's Vc at \
         its own, from {LIMIT_FROM_S} s after the end of the disturbance on (after the first \
         swing).\n",
        resolution::VOLTAGE_PU,
        resolution::TIME_S,
        resolution::DAMPING,
        efd_limits[0],
        efd_limits[1]
    )?;
    writeln!(
        s,
        "| experiment | configuration | run | G4.Vt min after (pu) | recovery (s) | settling (s) | offset (pu) | ζ of G4.P | ζ of G2.delta | Efd on limit (s) | Vc on limit (s) |"
    )?;
    writeln!(s, "|---|---|---|---|---|---|---|---|---|---|---|")?;
    let mut verdicts = Vec::new();
    for x in experiments {
        for v in &x.rows {
            // A run that did not finish has no settling time and no final error.
            let done = matches!(v.end, RunEnd::Completed);
            let if_done = |t: String| if done { t } else { "—".into() };
            writeln!(
                s,
                "| `{}` | {} | {} | {:.4} | {} | {} | {} | {} | {} | {} | {} |",
                x.scenario,
                v.config,
                ending(&v.end),
                v.vt_min_after,
                if_done(fmt_opt(v.vt_recovery, 2)),
                if_done(fmt_opt(v.vt_settling, 2)),
                if_done(format!("{:+.4}", v.vt_offset)),
                fmt_opt(v.zeta_p4, 3),
                fmt_opt(v.zeta_d2, 3),
                fmt_opt(v.efd_on_limit, 2),
                fmt_opt(v.vc_on_limit, 2)
            )?;
        }
        for (d, o, c) in &x.comparisons {
            verdicts.push(match c {
                Some(c) => comparison_text(x.scenario, *d, *o, c),
                None => format!(
                    "`{}`, {d} vs {o}: cannot be compared (a run lost synchronism)",
                    x.scenario
                ),
            });
        }
    }
    writeln!(s)?;
    for v in verdicts {
        writeln!(s, "- {v}")?;
    }
    writeln!(s)?;
    let figures = limit_figures(experiments, efd_limits, ctrls, out)?;
    writeln!(
        s,
        "G4's field voltage and the controllers' Vc with their limits, per experiment: {}.\n",
        figures
            .iter()
            .map(|f| format!("[`{f}`](experiments/{f})"))
            .collect::<Vec<_>>()
            .join(", ")
    )?;
    Ok(s)
}

/// Per experiment two figures: G4.Efd of every configuration with the static exciter's limits,
/// and the Vc of every RobustExcitation.fmu with its limits. Returns the files' names.
fn limit_figures(
    experiments: &[VersusExperiment],
    efd_limits: [f64; 2],
    ctrls: &gridfmu::studies::pairs::Controllers,
    out: &Path,
) -> anyhow::Result<Vec<String>> {
    use super::figures::{Curve, Limit, line_figure_with_limits};
    let mut names = Vec::new();
    for x in experiments {
        let t: Vec<Vec<f64>> = x
            .rows
            .iter()
            .map(|r| r.run.rec.column("time").unwrap_or_default())
            .collect();
        let ended = |r: &gridfmu::studies::experiments::Versus| match &r.end {
            RunEnd::Completed => None,
            RunEnd::Terminated { time, .. } => Some(format!(
                "lost synchronism at t\u{a0}=\u{a0}{time:.2}\u{a0}s"
            )),
        };
        let labels: Vec<String> = x.rows.iter().map(|r| r.config.to_string()).collect();
        // Efd of every configuration, the static exciter's limits.
        let efd: Vec<Vec<f64>> = x.rows.iter().map(|r| r.run.signal("G4.Efd")).collect();
        let curves: Vec<Curve> = (0..x.rows.len())
            .map(|i| Curve {
                label: &labels[i],
                x: &t[i],
                y: &efd[i],
                ended: ended(&x.rows[i]),
            })
            .collect();
        let lim_label = format!(
            "exciter limits {:.0} / {:.0} pu",
            efd_limits[0], efd_limits[1]
        );
        let limits = [
            Limit {
                label: &lim_label,
                value: efd_limits[0],
            },
            Limit {
                label: &lim_label,
                value: efd_limits[1],
            },
        ];
        let name = format!("limits_{}_G4.Efd.png", x.scenario);
        line_figure_with_limits(
            &out.join(&name),
            &format!("G4.Efd, {}", x.scenario),
            "time (s)",
            "G4.Efd (pu)",
            &curves,
            &limits,
            &["baseline: its ESAC1A's own limits act inside its FMU".to_string()],
        )?;
        names.push(name);
        // Vc of the controller FMUs, each one's limits.
        let with_vc: Vec<usize> = (0..x.rows.len())
            .filter(|&i| x.rows[i].run.rec.column("ctrl.G4.Vc").is_some())
            .collect();
        let vc: Vec<Vec<f64>> = with_vc
            .iter()
            .map(|&i| x.rows[i].run.rec.column("ctrl.G4.Vc").unwrap_or_default())
            .collect();
        let curves: Vec<Curve> = with_vc
            .iter()
            .zip(&vc)
            .map(|(&i, y)| Curve {
                label: &labels[i],
                x: &t[i],
                y,
                ended: ended(&x.rows[i]),
            })
            .collect();
        let mut lim_labels: Vec<(String, [f64; 2])> = Vec::new();
        for &i in &with_vc {
            let c = x.rows[i].config;
            if let Some(l) = ctrls.vc_limits_of(c) {
                match lim_labels.iter_mut().find(|(_, m)| *m == l) {
                    Some((label, _)) => label.push_str(&format!(", {c}")),
                    None => lim_labels.push((format!("limits: {c}"), l)),
                }
            }
        }
        let notes: Vec<String> = lim_labels
            .iter()
            .map(|(label, l)| format!("{label}: {:.3} / {:.3} pu", l[0], l[1]))
            .collect();
        let limits: Vec<Limit> = lim_labels
            .iter()
            .flat_map(|(label, l)| [Limit { label, value: l[0] }, Limit { label, value: l[1] }])
            .collect();
        let name = format!("limits_{}_G4.Vc.png", x.scenario);
        line_figure_with_limits(
            &out.join(&name),
            &format!("Vc of RobustExcitation.fmu, {}", x.scenario),
            "time (s)",
            "ctrl.G4.Vc (pu)",
            &curves,
            &limits,
            &notes,
        )?;
        names.push(name);
    }
    Ok(names)
}

/// One configuration against another, criterion by criterion, with the margins.
fn comparison_text(
    scenario: &str,
    first: gridfmu::power::plant::Configuration,
    other: gridfmu::power::plant::Configuration,
    c: &Comparison,
) -> String {
    let margin = |what: &str, by: f64| match what {
        "minimum voltage after the disturbance" | "final voltage offset" => format!("{by:+.4} pu"),
        "voltage recovery" | "voltage settling" => format!("{by:+.2} s"),
        _ => format!("{by:+.3}"),
    };
    let crit = c.criteria();
    let (w, t, l) = c.counts();
    format!(
        "`{scenario}`, {first} vs {other}: **better on {w}, tie on {t}, worse on {l} of {}** ({})",
        crit.len(),
        crit.iter()
            .map(|(what, m)| format!(
                "{what} {} ({})",
                match m.outcome {
                    Outcome::Better => "better",
                    Outcome::Tie => "tie",
                    Outcome::Worse => "worse",
                },
                margin(what, m.by)
            ))
            .collect::<Vec<_>>()
            .join("; ")
    )
}
