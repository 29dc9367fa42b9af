//! `gridfmu cct`: critical clearing times of a 3-phase fault at the middle of every line, by
//! bisection, per configuration (docs/cct.md).
//!
//! For each in-service line (a branch with `ratio == 0`) of the case, a 3-phase fault at its middle
//! (the case's 3-phase fault shunt, j1e-4 pu) at `t_fault = 1.0 s` is cleared either by tripping the
//! line, where the remaining in-service branches still connect every bus (a breadth-first search),
//! or by removing the fault, where the line is a bridge (16–19 in the New England system). A run is
//! stable iff `simulate` does not terminate (loss of synchronism, or a network or integrator that
//! no longer solves) before `t_fault + clearing + window`. The clearing time is bisected in the
//! bracket to the tolerance; the table always has `ne39-pai` in configuration `none` as an extra
//! reference (the published system without controllers).

use std::collections::{BTreeSet, VecDeque};
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, bail};
use gridfmu::power::case::{Case, load_case};
use gridfmu::power::disturbance::{Clearing, Disturbance, FaultKind, Scenario};
use gridfmu::power::plant::config::Configuration;
use gridfmu::power::plant::{Plant, PlantConfig, PlantInputs, StepReport};
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;

/// Fault instant (s).
pub const T_FAULT: f64 = 1.0;
/// Output sampling step of each run (s): only the termination matters.
pub const SAMPLE_STEP: f64 = 0.05;

/// Arguments of `gridfmu cct`.
#[derive(Debug, Clone, clap::Args)]
pub struct CctArgs {
    /// Output folder (cct.csv, cct.png).
    #[arg(long)]
    pub out: PathBuf,
    /// Built-in case name (ne39-paper, ne39-pai) or a case file.
    #[arg(long, default_value = "ne39-paper")]
    pub case: String,
    /// Comma-separated configurations (none, avr, manual, baseline, vc, designed, design-b, case).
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
    /// Design file for the designed configurations (vc, designed, design-b); default: computed.
    #[arg(long)]
    pub design: Option<PathBuf>,
    /// Worker threads (default: all cores).
    #[arg(long)]
    pub jobs: Option<usize>,
    /// `all`, or comma-separated lines `FROM-TO` (either order), e.g. `16-19,5-6`.
    #[arg(long, default_value = "all")]
    pub lines: String,
}

/// One line of a case with its clearing kind.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Line {
    /// From bus (as in the branch table).
    pub from: u32,
    /// To bus.
    pub to: u32,
    /// Trip where that leaves the network connected, else remove the fault (a bridge).
    pub clearing: Clearing,
}

/// Where the bisection ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Bound {
    /// `lower` stable, `upper` unstable, within the tolerance.
    Bracketed,
    /// Stable at the bracket's upper end: CCT ≥ upper end.
    AboveBracket,
    /// Unstable already at the lower end + tolerance.
    BelowTolerance,
}

impl Bound {
    fn name(self) -> &'static str {
        match self {
            Self::Bracketed => "ok",
            Self::AboveBracket => "above_bracket",
            Self::BelowTolerance => "below_tolerance",
        }
    }
}

/// The bisection result for one line.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CctResult {
    /// Estimate (s): midpoint of `[lower, upper]`, or the bracket end.
    pub cct: f64,
    /// Largest clearing time seen stable (s) (the bracket's lower end if none).
    pub lower: f64,
    /// Smallest clearing time seen unstable (s); `None` when stable at the upper end.
    pub upper: Option<f64>,
    /// Simulations run.
    pub runs: usize,
    /// Where it ended.
    pub bound: Bound,
}

fn clearing_name(c: Clearing) -> &'static str {
    match c {
        Clearing::TripLine => "trip",
        Clearing::RemoveFault => "remove",
    }
}

/// Number of buses reachable from `start` over the in-service branches, skipping `skip`.
fn reachable(case: &Case, start: u32, skip: Option<usize>) -> usize {
    let mut seen = BTreeSet::from([start]);
    let mut queue = VecDeque::from([start]);
    while let Some(b) = queue.pop_front() {
        for (k, br) in case.branches.iter().enumerate() {
            if Some(k) == skip || !br.in_service() {
                continue;
            }
            let other = if br.from == b {
                br.to
            } else if br.to == b {
                br.from
            } else {
                continue;
            };
            if seen.insert(other) {
                queue.push_back(other);
            }
        }
    }
    seen.len()
}

/// The in-service lines of a case (branches with ratio 0, in table order) with their clearing:
/// trip if the remaining network stays connected, else remove the fault (a bridge).
pub fn case_lines(case: &Case) -> Vec<Line> {
    case.branches
        .iter()
        .enumerate()
        .filter(|(_, b)| b.in_service() && !b.is_transformer())
        .map(|(k, b)| {
            let whole = reachable(case, b.from, None);
            let without = reachable(case, b.from, Some(k));
            Line {
                from: b.from,
                to: b.to,
                clearing: if without == whole {
                    Clearing::TripLine
                } else {
                    Clearing::RemoveFault
                },
            }
        })
        .collect()
}

/// Select lines by a `--lines` value (`all` or `A-B,C-D`, either order).
pub fn select_lines(case: &Case, spec: &str) -> anyhow::Result<Vec<Line>> {
    let all = case_lines(case);
    if spec.trim() == "all" {
        return Ok(all);
    }
    let mut out = Vec::new();
    for item in spec.split(',').map(str::trim).filter(|s| !s.is_empty()) {
        let (a, b) = item
            .split_once('-')
            .and_then(|(a, b)| Some((a.trim().parse::<u32>().ok()?, b.trim().parse::<u32>().ok()?)))
            .with_context(|| format!("--lines: `{item}` is not a line FROM-TO (e.g. 16-19)"))?;
        let found = all
            .iter()
            .find(|l| (l.from, l.to) == (a, b) || (l.from, l.to) == (b, a));
        match found {
            Some(l) if !out.contains(l) => out.push(*l),
            Some(_) => {}
            None => {
                let transformer = case.branches.iter().any(|br| {
                    ((br.from, br.to) == (a, b) || (br.from, br.to) == (b, a))
                        && br.is_transformer()
                });
                if transformer {
                    bail!(
                        "--lines: {item} is a transformer of `{}`, not a line (a fault along a transformer is not supported)",
                        case.name
                    );
                }
                let names: Vec<String> =
                    all.iter().map(|l| format!("{}-{}", l.from, l.to)).collect();
                bail!(
                    "--lines: unknown line {item} in `{}` (in-service lines: {})",
                    case.name,
                    names.join(", ")
                );
            }
        }
    }
    if out.is_empty() {
        bail!("--lines: no line given");
    }
    Ok(out)
}

/// The scenario: a 3-phase fault at the middle of `line` at [`T_FAULT`], cleared after `clearing` s.
pub fn fault_scenario(line: &Line, clearing: f64, window: f64) -> Scenario {
    Scenario {
        name: format!("cct-{}-{}", line.from, line.to),
        disturbances: vec![Disturbance::LineFault {
            from: line.from,
            to: line.to,
            fraction: 0.5,
            fault: FaultKind::ThreePhase,
            at: T_FAULT,
            clear_at: T_FAULT + clearing,
            clearing: line.clearing,
        }],
        default_stop: T_FAULT + clearing + window,
    }
}

/// The plant of `case` under `config`, run flat from its equilibrium to [`T_FAULT`] on the
/// [`SAMPLE_STEP`] grid: every run of a table starts from a clone of it (the same numbers as
/// `simulate` from t = 0, without rebuilding and re-running the pre-fault second).
pub fn prefault_plant(case: &Case, config: &PlantConfig) -> anyhow::Result<Plant> {
    let mut plant = Plant::new(case, config).with_context(|| {
        format!(
            "building the plant of `{}` ({})",
            case.name, config.configuration
        )
    })?;
    let inputs = PlantInputs::zeros(plant.generator_count());
    let steps = (T_FAULT / SAMPLE_STEP - 1e-9).ceil() as usize;
    for k in 0..steps {
        let t = plant.time();
        let t_next = ((k + 1) as f64 * SAMPLE_STEP).min(T_FAULT);
        if let StepReport::Terminated(term) = plant.step(t, t_next - t, &inputs)? {
            bail!(
                "`{}` ({}) is not in equilibrium: it terminated before the fault at {:.3} s: {:?}",
                case.name,
                config.configuration,
                term.time,
                term.reason
            );
        }
    }
    Ok(plant)
}

/// Whether the run with the fault cleared after `clearing` s rides through `window` s after
/// clearing, starting from a clone of [`prefault_plant`]; the same verdict as
/// `simulate(case, config, &fault_scenario(..), T_FAULT + clearing + window, SAMPLE_STEP)`
/// having no termination.
pub fn is_stable(base: &Plant, line: &Line, clearing: f64, window: f64) -> anyhow::Result<bool> {
    let sc = fault_scenario(line, clearing, window);
    let what = || {
        format!(
            "simulating a fault on {}-{} cleared after {clearing} s ({}, {})",
            line.from,
            line.to,
            base.case().name,
            base.config().configuration
        )
    };
    let mut plant = base.clone();
    plant.schedule(&sc).with_context(what)?;
    let inputs = PlantInputs::zeros(plant.generator_count());
    let stop = sc.default_stop;
    let steps = (stop / SAMPLE_STEP - 1e-9).ceil() as usize;
    let first = (T_FAULT / SAMPLE_STEP - 1e-9).ceil() as usize;
    for k in first..steps {
        let t = plant.time();
        let t_next = ((k + 1) as f64 * SAMPLE_STEP).min(stop);
        if let StepReport::Terminated(_) = plant.step(t, t_next - t, &inputs).with_context(what)? {
            return Ok(false);
        }
    }
    Ok(true)
}

/// Bisect the critical clearing time in `[lo, hi]` to `tol`. The upper end is tried first (stable
/// there: [`Bound::AboveBracket`]); `lo + tol` is tried only if no midpoint was stable (unstable
/// there: [`Bound::BelowTolerance`]). Otherwise `lower` was run stable and `upper` unstable.
pub fn bisect(
    base: &Plant,
    line: &Line,
    (lo, hi): (f64, f64),
    tol: f64,
    window: f64,
) -> anyhow::Result<CctResult> {
    let mut runs = 1;
    if is_stable(base, line, hi, window)? {
        return Ok(CctResult {
            cct: hi,
            lower: hi,
            upper: None,
            runs,
            bound: Bound::AboveBracket,
        });
    }
    let first = (lo + tol).min(hi);
    let (mut s, mut u) = (first, hi);
    let mut s_tested = false;
    while u - s > tol {
        let mid = 0.5 * (s + u);
        runs += 1;
        if is_stable(base, line, mid, window)? {
            s = mid;
            s_tested = true;
        } else {
            u = mid;
        }
    }
    if !s_tested {
        runs += 1;
        if !is_stable(base, line, first, window)? {
            return Ok(CctResult {
                cct: lo,
                lower: lo,
                upper: Some(first),
                runs,
                bound: Bound::BelowTolerance,
            });
        }
    }
    Ok(CctResult {
        cct: 0.5 * (s + u),
        lower: s,
        upper: Some(u),
        runs,
        bound: Bound::Bracketed,
    })
}

struct Table {
    case: Case,
    config: Configuration,
    base: Plant,
    lines: Vec<Line>,
}

fn parse_bracket(s: &str) -> anyhow::Result<(f64, f64)> {
    let (a, b) = s
        .split_once(',')
        .and_then(|(a, b)| Some((a.trim().parse::<f64>().ok()?, b.trim().parse::<f64>().ok()?)))
        .with_context(|| format!("--bracket `{s}`: expected LOW,HIGH in seconds, e.g. 0,1"))?;
    if !(a.is_finite() && b.is_finite() && a >= 0.0 && b > a) {
        bail!("--bracket `{s}`: need 0 <= LOW < HIGH");
    }
    Ok((a, b))
}

/// Run `gridfmu cct`.
pub fn run(a: &CctArgs) -> anyhow::Result<()> {
    let started = Instant::now();
    let bracket = parse_bracket(&a.bracket)?;
    if !(a.tolerance.is_finite() && a.tolerance > 0.0 && a.tolerance < bracket.1 - bracket.0) {
        bail!(
            "--tolerance {} s must be > 0 and below the bracket's width",
            a.tolerance
        );
    }
    if !(a.window.is_finite() && a.window > 0.0) {
        bail!("--window {} s must be > 0", a.window);
    }
    let mut configs = Vec::new();
    for c in &a.configs {
        let c: Configuration = c
            .trim()
            .parse()
            .map_err(anyhow::Error::msg)
            .context("--configs")?;
        if !configs.contains(&c) {
            configs.push(c);
        }
    }
    if configs.is_empty() {
        bail!("--configs: no configuration given");
    }
    let case = load_case(&a.case).with_context(|| format!("loading case `{}`", a.case))?;
    let mut wanted: Vec<(Case, Configuration)> =
        configs.iter().map(|&c| (case.clone(), c)).collect();
    if !(case.name == "ne39-pai" && configs.contains(&Configuration::None)) {
        let pai = load_case("ne39-pai").context("loading case `ne39-pai`")?;
        wanted.push((pai, Configuration::None));
    }
    let tables: Vec<Table> = wanted
        .into_par_iter()
        .map(|(case, config)| {
            let lines = select_lines(&case, &a.lines)?;
            let plant = super::design::plant_config(&case, config, a.design.as_deref())
                .with_context(|| format!("configuration `{config}` on `{}`", case.name))?;
            let base = prefault_plant(&case, &plant)?;
            Ok(Table {
                case,
                config,
                base,
                lines,
            })
        })
        .collect::<anyhow::Result<_>>()?;
    std::fs::create_dir_all(&a.out).with_context(|| format!("creating {}", a.out.display()))?;

    let tasks: Vec<(usize, usize)> = tables
        .iter()
        .enumerate()
        .flat_map(|(t, tab)| (0..tab.lines.len()).map(move |l| (t, l)))
        .collect();
    let bar = ProgressBar::new(tasks.len() as u64);
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} lines, {elapsed} elapsed, eta {eta}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let work = || {
        tasks
            .par_iter()
            .map(|&(t, l)| {
                let tab = &tables[t];
                let r = bisect(&tab.base, &tab.lines[l], bracket, a.tolerance, a.window);
                bar.inc(1);
                r
            })
            .collect::<anyhow::Result<Vec<_>>>()
    };
    let results = match a.jobs {
        Some(n) => rayon::ThreadPoolBuilder::new()
            .num_threads(n.max(1))
            .build()
            .context("starting the worker threads")?
            .install(work)?,
        None => work()?,
    };
    bar.finish_and_clear();

    let csv = a.out.join("cct.csv");
    write_csv(&csv, &tables, &tasks, &results)?;
    let png = a.out.join("cct.png");
    plot(&png, &tables, &tasks, &results, bracket)
        .with_context(|| format!("drawing {}", png.display()))?;
    print_summary(&tables, &tasks, &results, bracket, a.tolerance);
    let runs: usize = results.iter().map(|r| r.runs).sum();
    println!(
        "{} lines × configurations, {runs} simulations, wall time {:.1} s -> {}, {}",
        tasks.len(),
        started.elapsed().as_secs_f64(),
        csv.display(),
        png.display()
    );
    Ok(())
}

fn write_csv(
    path: &Path,
    tables: &[Table],
    tasks: &[(usize, usize)],
    results: &[CctResult],
) -> anyhow::Result<()> {
    let mut f = std::io::BufWriter::new(
        std::fs::File::create(path).with_context(|| format!("creating {}", path.display()))?,
    );
    writeln!(
        f,
        "case,configuration,from,to,clearing,cct_s,lower_s,upper_s,runs,bound"
    )?;
    for (&(t, l), r) in tasks.iter().zip(results) {
        let tab = &tables[t];
        let line = &tab.lines[l];
        writeln!(
            f,
            "{},{},{},{},{},{:.4},{:.4},{},{},{}",
            tab.case.name,
            tab.config,
            line.from,
            line.to,
            clearing_name(line.clearing),
            r.cct,
            r.lower,
            r.upper.map(|u| format!("{u:.4}")).unwrap_or_default(),
            r.runs,
            r.bound.name()
        )?;
    }
    f.flush()?;
    Ok(())
}

fn label(tab: &Table) -> String {
    format!("{} {}", tab.case.name, tab.config)
}

fn show(r: &CctResult, bracket: (f64, f64), tol: f64) -> String {
    match r.bound {
        Bound::Bracketed => format!("{:.3}", r.cct),
        Bound::AboveBracket => format!(">{:.3}", bracket.1),
        Bound::BelowTolerance => format!("<{tol:.3}"),
    }
}

fn print_summary(
    tables: &[Table],
    tasks: &[(usize, usize)],
    results: &[CctResult],
    bracket: (f64, f64),
    tol: f64,
) {
    println!(
        "| case | configuration | lines | min CCT (s) | median CCT (s) | > bracket | weakest lines (CCT s) |"
    );
    println!("|---|---|---|---|---|---|---|");
    for (t, tab) in tables.iter().enumerate() {
        let mut rows: Vec<(&Line, &CctResult)> = tasks
            .iter()
            .zip(results)
            .filter(|((tt, _), _)| *tt == t)
            .map(|(&(_, l), r)| (&tab.lines[l], r))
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
            .map(|(l, r)| format!("{}-{} ({})", l.from, l.to, show(r, bracket, tol)))
            .collect();
        println!(
            "| {} | {} | {n} | {} | {median:.3} | {above} | {} |",
            tab.case.name,
            tab.config,
            show(rows[0].1, bracket, tol),
            weakest.join(", ")
        );
    }
}

fn plot(
    path: &Path,
    tables: &[Table],
    tasks: &[(usize, usize)],
    results: &[CctResult],
    bracket: (f64, f64),
) -> anyhow::Result<()> {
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
    // The x axis: every line of any table, in first-seen order.
    let mut names: Vec<(u32, u32)> = Vec::new();
    for &(t, l) in tasks {
        let line = &tables[t].lines[l];
        let key = (line.from.min(line.to), line.from.max(line.to));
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
            "Critical clearing time, 3-phase fault at mid-line (t = 1 s)",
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
                let (a, b) = names_fmt[k as usize];
                format!("{a}-{b}")
            } else {
                String::new()
            }
        })
        .x_desc(
            "line (from-to bus); bridge 16-19 cleared by removing the fault, others by tripping",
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
                let line = &tab.lines[l];
                let key = (line.from.min(line.to), line.from.max(line.to));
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
