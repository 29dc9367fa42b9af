//! `gridfmu modes`: the modes of the plant linearised at its operating point (eigenvalues,
//! frequency, damping, participation factors), and the paper's two critical modes (docs/model.md §P3,
//! Table 1) beside the project's.

use std::fmt::Write as _;
use std::path::PathBuf;

use anyhow::Context;
use gridfmu::power::case::load_case;
use gridfmu::power::modal::{self, CriticalMode, GridModalReport, ModalOptions, ModalReport, Mode};
use gridfmu::power::plant::config::Configuration;

/// Arguments of `gridfmu modes`.
#[derive(Debug, Clone, clap::Args)]
pub struct ModesArgs {
    /// Built-in case name (ne39-paper, ne39-paper-a, ne39-paper-cgmes, ne39-pai) or a case file.
    #[arg(long, default_value = "ne39-paper")]
    pub case: String,
    /// Configuration, as for `simulate` (none, avr, manual, baseline, case, …).
    #[arg(long, default_value = "none")]
    pub config: Configuration,
    /// Design file for the designed configurations (vc, designed, design-b; enhanced: a file with
    /// an `enhanced` section); default: computed by `gridfmu design` with default settings.
    #[arg(long)]
    pub design: Option<PathBuf>,
    /// Print the report as JSON instead of tables.
    #[arg(long)]
    pub json: bool,
    /// Also write the JSON report to this file.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Participation factors listed per mode.
    #[arg(long, default_value_t = 5)]
    pub top: usize,
    /// List both members of every complex-conjugate pair (default: once, im > 0).
    #[arg(long)]
    pub all: bool,
    /// PSS/E dynamic data of an imported case (`--case FILE.raw` or `FILE.m`).
    #[arg(long, value_name = "FILE.dyr")]
    pub dyr: Option<PathBuf>,
    /// Imported cases: run without the `.dyr` records of models gridfmu lacks (each reported).
    #[arg(long)]
    pub drop_unsupported: bool,
    /// Imported cases: psse (default) or andes definitions where they differ (docs/cases.md).
    #[arg(long, default_value = "psse")]
    pub conventions: gridfmu::power::grid::Conventions,
}

/// Run `gridfmu modes`.
pub fn run(a: &ModesArgs) -> anyhow::Result<()> {
    if gridfmu::power::import::is_network_file(&a.case) {
        return run_imported(a);
    }
    if a.dyr.is_some() || a.drop_unsupported {
        anyhow::bail!(
            "--dyr and --drop-unsupported are for imported cases (--case FILE.raw or FILE.m)"
        );
    }
    let case = load_case(&a.case).with_context(|| format!("loading case `{}`", a.case))?;
    let cfg = super::design::plant_config(&case, a.config, a.design.as_deref())?;
    let mut plant = gridfmu::power::plant::Plant::new(&case, &cfg)
        .with_context(|| format!("building the plant `{}` ({})", case.name, a.config))?;
    let report = modal::analyse_plant(&mut plant, &modal_options(a))
        .with_context(|| format!("modal analysis of `{}` ({})", case.name, a.config))?;
    emit(a, &report, &text(&report))
}

/// `gridfmu modes` on an imported case: every mode at its power-flow operating point, the case as
/// its `.dyr` gives it.
fn run_imported(a: &ModesArgs) -> anyhow::Result<()> {
    if !matches!(a.config, Configuration::None | Configuration::AsCase) {
        anyhow::bail!(
            "--config {}: an imported case runs as its .dyr gives it (--config case)",
            a.config
        );
    }
    if a.design.is_some() {
        anyhow::bail!("--design is for the 39-bus configurations, not for imported cases");
    }
    let options = gridfmu::power::grid::GridOptions {
        drop_unsupported: a.drop_unsupported,
        conventions: a.conventions,
        ..Default::default()
    };
    let grid = super::grid::load(&a.case, a.dyr.as_deref(), &options)?;
    let report = modal::analyse_grid(&grid, &modal_options(a))
        .with_context(|| format!("modal analysis of `{}`", a.case))?;
    emit(a, &report, &grid_text(&report))
}

fn modal_options(a: &ModesArgs) -> ModalOptions {
    ModalOptions {
        top: a.top.max(1),
        conjugates: a.all,
        ..ModalOptions::default()
    }
}

/// The report as JSON (to `--out`, and on stdout with `--json`) or as its text.
fn emit(a: &ModesArgs, report: &impl serde::Serialize, text: &str) -> anyhow::Result<()> {
    let json = serde_json::to_string_pretty(report)?;
    if let Some(p) = &a.out {
        std::fs::write(p, format!("{json}\n"))
            .with_context(|| format!("writing {}", p.display()))?;
    }
    if a.json {
        outln!("{json}");
    } else {
        out!("{text}");
    }
    Ok(())
}

/// The text form of an imported grid's report.
fn grid_text(r: &GridModalReport) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{} (as its .dyr gives it): {} states, {} modes; finite-difference Jacobian (eps {:e}) vs eps×10: max |ΔJ| {:.2e}, relative to ‖J‖_F {:.2e}",
        r.case,
        r.states,
        r.modes.len(),
        r.jacobian_error.eps,
        r.jacobian_error.max_abs_difference,
        r.jacobian_error.relative
    );
    if !r.held_at_limits.is_empty() {
        let _ = writeln!(
            out,
            "at a limit at the operating point (linearised on the free side, as ANDES): {}",
            r.held_at_limits.join(", ")
        );
    }
    mode_table(&mut out, &r.modes, &r.state_names, r.zero_tolerance);
    out
}

fn mode_table(out: &mut String, modes: &[Mode], names: &[String], zero_tolerance: f64) {
    let _ = writeln!(
        out,
        "{:>4}  {:>11}  {:>11}  {:>8}  {:>8}  participation (normalised)",
        "#", "re (1/s)", "im (rad/s)", "f (Hz)", "ζ"
    );
    for (k, m) in modes.iter().enumerate() {
        // The zero pair is near-defective: its participation factors mean nothing, so it is
        // labelled from its right eigenvector, which is listed instead.
        let described = if m.magnitude() < zero_tolerance {
            let shape: Vec<String> = m
                .shape(names, 4)
                .iter()
                .map(|p| format!("{} {:.2}", p.state, p.factor))
                .collect();
            format!(
                "[≈ 0{}; right eigenvector: {}]",
                if m.is_common_angle_shift(names) {
                    ", structural: every rotor angle shifted together"
                } else {
                    ""
                },
                shape.join(", ")
            )
        } else {
            participants(m)
        };
        let _ = writeln!(
            out,
            "{:>4}  {:>11.5}  {:>11.5}  {:>8.4}  {:>8.4}  {described}",
            k + 1,
            m.re,
            m.im,
            m.freq_hz,
            m.damping
        );
    }
}

fn participants(m: &Mode) -> String {
    m.participation
        .iter()
        .map(|p| format!("{} {:.2}", p.state, p.factor))
        .collect::<Vec<_>>()
        .join(", ")
}

fn eigenvalue(re: f64, im: f64) -> String {
    if im == 0.0 {
        format!("{re:+.4}")
    } else {
        format!("{re:+.4} ± j{:.4}", im.abs())
    }
}

fn critical(out: &mut String, title: &str, c: &CriticalMode) {
    let paper: Vec<String> = c
        .paper_participation
        .iter()
        .map(|p| format!("{} = {}", p.paper, p.factor))
        .collect();
    let _ = writeln!(out, "{title}");
    let _ = writeln!(
        out,
        "  paper:   {:<22} ζ {:<8.4} {}",
        eigenvalue(c.paper_re, c.paper_im),
        c.paper_damping,
        paper.join(", ")
    );
    match &c.project {
        Some(m) => {
            let _ = writeln!(
                out,
                "  project: {:<22} ζ {:<8.4} {:.3} Hz; {}",
                eigenvalue(m.re, m.im),
                m.damping,
                m.freq_hz,
                participants(m)
            );
            let same: Vec<String> = c
                .paper_participation
                .iter()
                .map(|p| match p.project_factor {
                    Some(f) => format!("{} ({}) {f:.2}", p.state, p.paper),
                    None => format!("{} ({}) no such state", p.state, p.paper),
                })
                .collect();
            let _ = writeln!(
                out,
                "           the paper's participants here: {}",
                same.join(", ")
            );
        }
        None => {
            let _ = writeln!(out, "  project: none ({})", c.selection);
        }
    }
    let _ = writeln!(out, "  ({})", c.selection);
}

/// The text form of a report.
pub fn text(r: &ModalReport) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{} ({}): {} states, {} modes; finite-difference Jacobian (eps {:e}) vs eps×10: max |ΔJ| {:.2e}, relative to ‖J‖_F {:.2e}",
        r.case,
        r.configuration,
        r.states,
        r.modes.len(),
        r.jacobian_error.eps,
        r.jacobian_error.max_abs_difference,
        r.jacobian_error.relative
    );
    mode_table(
        &mut out,
        &r.modes,
        &r.state_names,
        r.paper_comparison.zero_tolerance,
    );
    let pc = &r.paper_comparison;
    let _ = writeln!(
        out,
        "\nThe paper's critical modes (docs/model.md §P3, Table 1) beside the project's (|λ| < {} left out: the structural zeros, labelled above from their eigenvectors):",
        pc.zero_tolerance
    );
    if let Some(p) = pc.real.paper_participation.get(1) {
        let _ = writeln!(
            out,
            "(motors are named by their bus: the paper's IM4, at G4's terminal, is {})",
            p.state.trim_end_matches(".Eqp")
        );
    }
    critical(&mut out, "electromechanical mode", &pc.electromechanical);
    critical(&mut out, "unstable real mode", &pc.real);
    critical(
        &mut out,
        "unstable real mode, G4's and its motor's",
        &pc.real_g4,
    );
    match &pc.rightmost {
        Some(m) => {
            let _ = writeln!(
                out,
                "rightmost mode overall: {} (ζ {:.4}); {}",
                eigenvalue(m.re, m.im),
                m.damping,
                participants(m)
            );
        }
        None => {
            let _ = writeln!(out, "rightmost mode overall: none");
        }
    }
    out
}
