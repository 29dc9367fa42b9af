//! `gridfmu cct`: the command line of the critical-clearing-time study
//! ([`gridfmu::studies::cct`], docs/cct.md): arguments, progress bar, the summary table and the
//! figure.

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::Context;
use gridfmu::power::plant::config::Configuration;
use gridfmu::studies::cct::{self, Bound, CctOutcome, CctRequest, CctResult, CctTable, Site};
use indicatif::{ProgressBar, ProgressStyle};

/// Arguments of `gridfmu cct`.
#[derive(Debug, Clone, clap::Args)]
pub struct CctArgs {
    /// Output folder (cct.csv, cct.png).
    #[arg(long)]
    pub out: PathBuf,
    /// Built-in case name (ne39-paper, ne39-paper-a, ne39-paper-cgmes, ne39-pai) or a case file.
    #[arg(long, default_value = "ne39-paper")]
    pub case: String,
    /// Comma-separated configurations (none, avr, manual, baseline, vc, designed, design-b, enhanced, case).
    /// `ne39-pai` in `none` is always added as a reference.
    #[arg(long, value_delimiter = ',', default_value = "vc,baseline,designed")]
    pub configs: Vec<String>,
    /// Seconds after clearing over which the run must not lose synchronism.
    #[arg(long, default_value_t = 5.0)]
    pub window: f64,
    /// Bisection bracket of the clearing time, `LOW,HIGH` (s).
    #[arg(long, default_value = "0,1")]
    pub bracket: String,
    /// Bisection tolerance (s).
    #[arg(long, default_value_t = 0.005)]
    pub tolerance: f64,
    /// Design file for the designed configurations (vc, designed, design-b; enhanced: a file with an `enhanced` section); default: computed.
    #[arg(long)]
    pub design: Option<PathBuf>,
    /// Worker threads (default: all cores).
    #[arg(long)]
    pub jobs: Option<usize>,
    /// `all`, `none`, or comma-separated lines `FROM-TO` (either order), e.g. `16-19,5-6`.
    #[arg(long, default_value = "all")]
    pub lines: String,
    /// Comma-separated buses with a 3-phase fault each (removed at the clearing time), as rows
    /// beside the lines, e.g. `20,16`.
    #[arg(long, default_value = "")]
    pub buses: String,
    /// Bisect every configuration from the whole bracket (default: the second and later
    /// configurations of a case start around the results of the earlier ones on the same line).
    #[arg(long)]
    pub cold: bool,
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

fn parse_bracket(s: &str) -> anyhow::Result<(f64, f64)> {
    let (a, b) = s
        .split_once(',')
        .and_then(|(a, b)| Some((a.trim().parse::<f64>().ok()?, b.trim().parse::<f64>().ok()?)))
        .with_context(|| format!("--bracket `{s}`: expected LOW,HIGH in seconds, e.g. 0,1"))?;
    // The range (0 <= LOW < HIGH) is the study's to check (`cct::run`).
    Ok((a, b))
}

/// Run `gridfmu cct`.
pub fn run(a: &CctArgs) -> anyhow::Result<()> {
    let started = Instant::now();
    super::output_folder("--out", &a.out)?;
    let bracket = parse_bracket(&a.bracket)?;
    if gridfmu::power::import::is_network_file(&a.case) {
        return run_imported(a, bracket, started);
    }
    if a.dyr.is_some() || a.drop_unsupported {
        anyhow::bail!(
            "--dyr and --drop-unsupported are for imported cases (--case FILE.raw or FILE.m)"
        );
    }
    let mut configs = Vec::new();
    for c in &a.configs {
        let c: Configuration = c
            .trim()
            .parse()
            .map_err(anyhow::Error::msg)
            .context("--configs")?;
        configs.push(c);
    }
    let req = CctRequest {
        case: a.case.clone(),
        configs,
        window: a.window,
        bracket,
        tolerance: a.tolerance,
        design: a.design.clone(),
        design_for: Vec::new(),
        jobs: a.jobs,
        lines: a.lines.clone(),
        buses: a.buses.clone(),
        cold: a.cold,
    };
    // The number of fault sites is known only once the study has loaded its cases: a counter.
    let bar = ProgressBar::no_length();
    bar.set_style(
        ProgressStyle::with_template(
            "{spinner} {pos} fault sites × configurations done, {elapsed} elapsed",
        )
        .unwrap_or_else(|_| ProgressStyle::default_spinner()),
    );
    let out = cct::run(&req, &|| bar.inc(1))?;
    bar.finish_and_clear();
    let csv = a.out.join("cct.csv");
    cct::write_csv(&csv, &out)?;
    let png = a.out.join("cct.png");
    plot(&png, &out, bracket).with_context(|| format!("drawing {}", png.display()))?;
    print_summary(&out, bracket, a.tolerance)?;
    let wall = started.elapsed().as_secs_f64();
    let stats = &out.stats;
    outln!(
        "{} fault sites × configurations, {} simulations ({} of them lost synchronism during the shared fault-on run), {:.0} s of plant time integrated, {:.1} ms wall per simulation and thread, {} threads, wall time {wall:.1} s -> {}, {}",
        out.tasks.len(),
        stats.runs,
        stats.shared,
        stats.simulated_s,
        1e3 * stats.wall_s / stats.runs.max(1) as f64,
        out.jobs,
        csv.display(),
        png.display()
    );
    Ok(())
}

/// `gridfmu cct` on an imported case: its own lines and buses, the case as its `.dyr` gives it.
fn run_imported(a: &CctArgs, bracket: (f64, f64), started: Instant) -> anyhow::Result<()> {
    use gridfmu::studies::grid_cct::{self, GridCctRequest};
    // `--configs` left at its (39-bus) default, or `case`: the case as its .dyr gives it.
    let configs: Vec<&str> = a.configs.iter().map(|c| c.trim()).collect();
    if configs != ["case"] && configs != ["vc", "baseline", "designed"] {
        anyhow::bail!("--configs: an imported case runs as its .dyr gives it (--configs case)");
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
    let req = GridCctRequest {
        window: a.window,
        bracket,
        tolerance: a.tolerance,
        lines: a.lines.clone(),
        buses: a.buses.clone(),
    };
    let bar = ProgressBar::no_length();
    bar.set_style(
        ProgressStyle::with_template("{spinner} {pos} fault sites done, {elapsed} elapsed")
            .unwrap_or_else(|_| ProgressStyle::default_spinner()),
    );
    let rows = grid_cct::run(&grid, &req, &|| bar.inc(1))?;
    bar.finish_and_clear();
    let csv = a.out.join("cct.csv");
    std::fs::write(&csv, grid_cct::csv_text(&rows))
        .with_context(|| format!("writing {}", csv.display()))?;
    outln!("| fault site | clearing | CCT (s) | runs |");
    outln!("|---|---|---|---|");
    for r in &rows {
        let clearing = match r.site.clearing() {
            gridfmu::power::disturbance::Clearing::TripLine => "trip line",
            gridfmu::power::disturbance::Clearing::RemoveFault => "remove fault",
        };
        outln!(
            "| {} | {clearing} | {} | {} |",
            r.site.label(),
            show(&r.result, bracket, a.tolerance),
            r.result.runs
        );
    }
    outln!(
        "{} fault sites of {}, {} simulations, wall time {:.1} s -> {}",
        rows.len(),
        a.case,
        rows.iter().map(|r| r.result.runs).sum::<usize>(),
        started.elapsed().as_secs_f64(),
        csv.display()
    );
    Ok(())
}

fn label(tab: &CctTable) -> String {
    format!("{} {}", tab.case.name, tab.config)
}

fn show(r: &CctResult, bracket: (f64, f64), tol: f64) -> String {
    match r.bound {
        Bound::Bracketed => format!("{:.3}", r.cct),
        Bound::AboveBracket => format!(">{:.3}", bracket.1),
        Bound::BelowTolerance => format!("<{tol:.3}"),
    }
}

fn print_summary(out: &CctOutcome, bracket: (f64, f64), tol: f64) -> std::io::Result<()> {
    let (tables, tasks, results) = (&out.tables, &out.tasks, &out.results);
    outln!(
        "| case | configuration | faults | min CCT (s) | median CCT (s) | > bracket | weakest (CCT s) |"
    );
    outln!("|---|---|---|---|---|---|---|");
    for (t, tab) in tables.iter().enumerate() {
        let mut rows: Vec<(&Site, &CctResult)> = tasks
            .iter()
            .zip(results)
            .filter(|((tt, _), _)| *tt == t)
            .map(|(&(_, l), r)| (&tab.sites[l], r))
            .collect();
        if rows.is_empty() {
            continue;
        }
        rows.sort_by(|a, b| a.1.cct.total_cmp(&b.1.cct));
        let n = rows.len();
        let median = if n % 2 == 1 {
            rows[n / 2].1.cct
        } else {
            0.5 * (rows[n / 2 - 1].1.cct + rows[n / 2].1.cct)
        };
        let above = rows
            .iter()
            .filter(|(_, r)| r.bound == Bound::AboveBracket)
            .count();
        let weakest: Vec<String> = rows
            .iter()
            .take(3)
            .map(|(site, r)| format!("{} ({})", site.label(), show(r, bracket, tol)))
            .collect();
        outln!(
            "| {} | {} | {n} | {} | {median:.3} | {above} | {} |",
            tab.case.name,
            tab.config,
            show(rows[0].1, bracket, tol),
            weakest.join(", ")
        );
    }
    Ok(())
}

/// The x-axis label of a site: a line as `low-high` bus (either direction is the same line), a bus
/// as `bus N`.
fn axis_label(site: &Site) -> String {
    match site {
        Site::Line(l) => format!("{}-{}", l.from.min(l.to), l.from.max(l.to)),
        Site::Bus(b) => format!("bus {b}"),
    }
}

pub(crate) fn plot(path: &Path, out: &CctOutcome, bracket: (f64, f64)) -> anyhow::Result<()> {
    let (tables, tasks, results) = (&out.tables, &out.tasks, &out.results);
    use plotters::prelude::*;
    use plotters::style::FontStyle;

    static FONT: std::sync::Once = std::sync::Once::new();
    FONT.call_once(|| {
        let _ = plotters::style::register_font(
            "sans-serif",
            FontStyle::Normal,
            dejavu::sans::regular(),
        );
    });
    // The x axis: every fault site of any table, in first-seen order.
    let mut names: Vec<String> = Vec::new();
    for &(t, l) in tasks {
        let key = axis_label(&tables[t].sites[l]);
        if !names.contains(&key) {
            names.push(key);
        }
    }
    let n = names.len();
    let width = (220 + 48 * n as u32).max(700);
    let root = BitMapBackend::new(path, (width, 620)).into_drawing_area();
    root.fill(&WHITE)?;
    let y_max = bracket.1 * 1.05;
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "Critical clearing time, 3-phase fault at mid-line or at a bus (t = 1 s)",
            ("sans-serif", 22),
        )
        .margin(14)
        .x_label_area_size(46)
        .y_label_area_size(64)
        .build_cartesian_2d(-0.5f64..(n as f64 - 0.5), bracket.0..y_max)?;
    let names_fmt = names.clone();
    chart
        .configure_mesh()
        .x_labels(n.max(1))
        .x_label_formatter(&move |x| {
            let k = x.round();
            if (x - k).abs() < 1e-6 && k >= 0.0 && (k as usize) < names_fmt.len() {
                names_fmt[k as usize].clone()
            } else {
                String::new()
            }
        })
        .x_desc(
            "line (from-to bus; bridge 16-19 cleared by removing the fault, others by tripping) or bus (fault removed)",
        )
        .y_desc("CCT (s)")
        .label_style(("sans-serif", 12))
        .axis_desc_style(("sans-serif", 15))
        .disable_x_mesh()
        .draw()?;
    let palette = [
        RGBColor(31, 119, 180),
        RGBColor(214, 39, 40),
        RGBColor(44, 160, 44),
        RGBColor(148, 103, 189),
        RGBColor(255, 127, 14),
        RGBColor(23, 190, 207),
        RGBColor(140, 86, 75),
        RGBColor(127, 127, 127),
    ];
    let series = tables.len().max(1) as f64;
    for (t, tab) in tables.iter().enumerate() {
        let color = palette[t % palette.len()];
        let offset = (t as f64 - (series - 1.0) / 2.0) * (0.7 / series);
        let points: Vec<(f64, f64)> = tasks
            .iter()
            .zip(results)
            .filter(|((tt, _), _)| *tt == t)
            .filter_map(|(&(_, l), r)| {
                let key = axis_label(&tab.sites[l]);
                let x = names.iter().position(|k| *k == key)? as f64 + offset;
                Some((x, r.cct))
            })
            .collect();
        chart
            .draw_series(
                points
                    .iter()
                    .map(|&(x, y)| Circle::new((x, y), 4, color.filled())),
            )?
            .label(label(tab))
            .legend(move |(x, y)| Circle::new((x + 8, y), 4, color.filled()));
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 14))
        .draw()?;
    root.present()?;
    Ok(())
}
