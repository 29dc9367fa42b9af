//! `gridfmu robustness`: the robustness study ([`gridfmu::studies::robustness`], docs/design.md
//! "Robustness"): arguments, progress bar, the CSV and the summary of wins, ties and losses.

use std::fmt::Write as _;
use std::path::PathBuf;
use std::time::Instant;

use anyhow::Context;
use gridfmu::power::plant::config::Configuration;
use gridfmu::studies::robustness::{self, CRITERIA, Row};
use indicatif::{ProgressBar, ProgressStyle};

/// Arguments of `gridfmu robustness`.
#[derive(Debug, Clone, clap::Args)]
pub struct RobustnessArgs {
    /// Output folder (robustness.csv, robustness.md).
    #[arg(long)]
    pub out: PathBuf,
    /// Built-in case name (ne39-paper, ne39-paper-a, ne39-paper-cgmes, ne39-pai) or a case file.
    #[arg(long, default_value = "ne39-paper")]
    pub case: String,
    /// Design file with an `enhanced` section (gridfmu design --enhanced); default: computed.
    #[arg(long)]
    pub design: Option<PathBuf>,
}

/// Run `gridfmu robustness`.
pub fn run(a: &RobustnessArgs) -> anyhow::Result<()> {
    let started = Instant::now();
    super::output_folder("--out", &a.out)?;
    let case = gridfmu::studies::error::load_case(&a.case)?;
    let (points, bridges) = robustness::operating_points(&case);
    let mut configs = Vec::new();
    for c in robustness::CONFIGS {
        configs.push(
            super::design::plant_config(&case, c, a.design.as_deref())
                .with_context(|| format!("the controllers of `{c}`"))?,
        );
    }
    let bar = ProgressBar::new((points.len() * configs.len()) as u64);
    bar.set_style(
        ProgressStyle::with_template(
            "{bar:40} {pos}/{len} operating points × configurations, {elapsed} elapsed",
        )
        .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let rows = robustness::run(&case, &configs, &points, &|| bar.inc(1))?;
    bar.finish_and_clear();
    let csv = a.out.join("robustness.csv");
    robustness::write_csv(&csv, &rows)?;
    let text = summary_text(&rows, points.len(), &bridges)?;
    let md = a.out.join("robustness.md");
    std::fs::write(&md, &text).with_context(|| format!("writing {}", md.display()))?;
    out!("{text}");
    outln!(
        "{} operating points × {} configurations × {} experiments in {:.1} s -> {}, {}",
        points.len(),
        configs.len(),
        gridfmu::studies::experiments::EXPERIMENTS.len(),
        started.elapsed().as_secs_f64(),
        csv.display(),
        md.display()
    );
    Ok(())
}

/// The summary: the points, then per reference configuration the wins, ties and losses of
/// `enhanced` (and of Design A) criterion by criterion, and where a reference rides through and
/// the designed one does not.
pub fn summary_text(rows: &[Row], points: usize, bridges: &[(u32, u32)]) -> anyhow::Result<String> {
    use gridfmu::studies::experiments::resolution as res;
    let mut s = String::new();
    writeln!(
        s,
        "Robustness: {points} operating points (nominal; system load 80, 90, 110, 120 %; bus 20's \
         motor share 25, 37.5, 62.5, 75 %; each line out in turn{}), the paper's four experiments \
         and the CCT of the bus-20 fault at each, inside the plant (the controllers as designed at \
         the nominal point). Resolutions: CCT {} ms (the grid), voltage {} pu, time {} s, ζ {}.\n",
        if bridges.is_empty() {
            String::new()
        } else {
            format!(
                ", except {} whose loss islands part of the network",
                bridges
                    .iter()
                    .map(|(f, t)| format!("{f}-{t}"))
                    .collect::<Vec<_>>()
                    .join(", ")
            )
        },
        res::CCT_S * 1e3,
        res::VOLTAGE_PU,
        res::TIME_S,
        res::DAMPING
    )?;
    let runs = |c: Configuration| {
        let r: Vec<&Row> = rows
            .iter()
            .filter(|r| r.config == c && r.skipped.is_none())
            .collect();
        (r.iter().filter(|r| r.rode_through).count(), r.len())
    };
    writeln!(s, "| configuration | runs riding through |\n|---|---|")?;
    for c in robustness::CONFIGS {
        let (ok, n) = runs(c);
        writeln!(s, "| {c} | {ok} of {n} |")?;
    }
    writeln!(s)?;
    for first in [Configuration::Enhanced, Configuration::Designed] {
        for other in robustness::CONFIGS
            .iter()
            .copied()
            .filter(|&o| o != first && o != Configuration::Designed)
        {
            let (tallies, lost) = robustness::summary(rows, first, other);
            writeln!(
                s,
                "**{first} against {other}** (wins / ties / losses per criterion):\n"
            )?;
            writeln!(s, "| criterion | wins | ties | losses |\n|---|---|---|---|")?;
            for (name, t) in CRITERIA.iter().zip(tallies.iter()) {
                writeln!(s, "| {name} | {} | {} | {} |", t.wins, t.ties, t.losses)?;
            }
            if lost.is_empty() {
                writeln!(s, "\n{first} rides through wherever {other} does.\n")?;
            } else {
                writeln!(
                    s,
                    "\n{other} rides through and {first} does not at: {}.\n",
                    lost.iter()
                        .map(|(p, x)| format!("{p} `{x}`"))
                        .collect::<Vec<_>>()
                        .join(", ")
                )?;
            }
        }
    }
    Ok(s)
}
