//! `gridfmu cct`: critical clearing times of a 3-phase fault at the middle of every line (and, with
//! `--buses`, at buses), by bisection, per configuration (docs/cct.md).
//!
//! For each in-service line (a branch with `ratio == 0`) of the case, a 3-phase fault at its middle
//! (the case's 3-phase fault shunt, j1e-4 pu) at `t_fault = 1.0 s` is cleared either by tripping the
//! line, where the remaining in-service branches still connect every bus (a breadth-first search),
//! or by removing the fault, where the line is a bridge (16–19 in the New England system). A fault
//! at a bus (the same shunt, as `simulate`'s bus faults) is removed at the clearing time. A run is
//! stable iff `simulate` does not terminate (loss of synchronism, or a network or integrator that
//! no longer solves) before `t_fault + clearing + window`. The clearing time is bisected in the
//! bracket to the tolerance; the table always has `ne39-pai` in configuration `none` as an extra
//! reference (the published system without controllers).

use std::collections::{BTreeMap, BTreeSet, VecDeque};
use std::path::Path;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use gridfmu_models::power::case::Case;
use gridfmu_models::power::disturbance::{Clearing, Disturbance, FaultKind, Scenario};
use gridfmu_models::power::plant::config::Configuration;
use gridfmu_models::power::plant::{
    Plant, PlantConfig, PlantError, PlantInputs, StepReport, Termination, TerminationReason,
};

use crate::error::{StudyError, load_case};

/// A request that is wrong: return it as [`StudyError::Request`].
macro_rules! request {
    ($($t:tt)*) => {
        return Err(StudyError::Request(format!($($t)*)))
    };
}

/// A plant error with what was being done.
fn plant_err(what: impl FnOnce() -> String) -> impl FnOnce(PlantError) -> StudyError {
    move |source| StudyError::Plant {
        what: what(),
        source,
    }
}

/// Fault instant (s).
pub const T_FAULT: f64 = 1.0;
/// Output sampling step of each run (s): only the termination matters.
pub const SAMPLE_STEP: f64 = 0.05;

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

/// Where a fault is applied.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Site {
    /// At the middle of a line, cleared as the line says.
    Line(Line),
    /// At a bus (the case's 3-phase fault shunt), removed at the clearing time.
    Bus(u32),
}

impl Site {
    /// The CSV's `site` column: `line` or `bus`.
    pub fn kind(&self) -> &'static str {
        match self {
            Self::Line(_) => "line",
            Self::Bus(_) => "bus",
        }
    }

    /// How tables and messages name it: `16-19` or `bus 20`.
    pub fn label(&self) -> String {
        match self {
            Self::Line(l) => format!("{}-{}", l.from, l.to),
            Self::Bus(b) => format!("bus {b}"),
        }
    }

    /// How the fault is cleared.
    pub fn clearing(&self) -> Clearing {
        match self {
            Self::Line(l) => l.clearing,
            Self::Bus(_) => Clearing::RemoveFault,
        }
    }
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
    /// Index of `lower` on the clearing grid ([`clearing_grid`]), if it was run.
    pub lower_index: Option<usize>,
    /// Index of `upper` on the clearing grid.
    pub upper_index: Option<usize>,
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
pub fn select_lines(case: &Case, spec: &str) -> Result<Vec<Line>, StudyError> {
    let all = case_lines(case);
    if spec.trim() == "all" {
        return Ok(all);
    }
    let mut out = Vec::new();
    for item in spec.split(',').map(str::trim).filter(|s| !s.is_empty()) {
        let (a, b) = item
            .split_once('-')
            .and_then(|(a, b)| Some((a.trim().parse::<u32>().ok()?, b.trim().parse::<u32>().ok()?)))
            .ok_or_else(|| {
                StudyError::Request(format!(
                    "--lines: `{item}` is not a line FROM-TO (e.g. 16-19)"
                ))
            })?;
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
                    request!(
                        "--lines: {item} is a transformer of `{}`, not a line (a fault along a transformer is not supported)",
                        case.name
                    );
                }
                let names: Vec<String> =
                    all.iter().map(|l| format!("{}-{}", l.from, l.to)).collect();
                request!(
                    "--lines: unknown line {item} in `{}` (in-service lines: {})",
                    case.name,
                    names.join(", ")
                );
            }
        }
    }
    if out.is_empty() {
        request!("--lines: no line given");
    }
    Ok(out)
}

/// Select buses by a `--buses` value (`20,16`; empty: none), each once, in the given order.
pub fn select_buses(case: &Case, spec: &str) -> Result<Vec<u32>, StudyError> {
    let mut out = Vec::new();
    for item in spec.split(',').map(str::trim).filter(|s| !s.is_empty()) {
        let bus: u32 = item.parse().ok().ok_or_else(|| {
            StudyError::Request(format!("--buses: `{item}` is not a bus number (e.g. 20)"))
        })?;
        if !case.buses.iter().any(|b| b.bus == bus) {
            let first = case.buses.iter().map(|b| b.bus).min().unwrap_or(0);
            let last = case.buses.iter().map(|b| b.bus).max().unwrap_or(0);
            request!(
                "--buses: unknown bus {bus} in `{}` (buses {first}..{last})",
                case.name
            );
        }
        if !out.contains(&bus) {
            out.push(bus);
        }
    }
    Ok(out)
}

/// The fault sites of a table: the lines of `--lines` (`none`: no line), then the buses of
/// `--buses`; at least one.
pub fn select_sites(case: &Case, lines: &str, buses: &str) -> Result<Vec<Site>, StudyError> {
    let mut sites: Vec<Site> = if lines.trim() == "none" {
        Vec::new()
    } else {
        select_lines(case, lines)?
            .into_iter()
            .map(Site::Line)
            .collect()
    };
    sites.extend(select_buses(case, buses)?.into_iter().map(Site::Bus));
    if sites.is_empty() {
        request!("--lines none and no --buses: no fault to study");
    }
    Ok(sites)
}

/// The scenario: a 3-phase fault at `site` (the middle of a line, or a bus) at [`T_FAULT`],
/// cleared after `clearing` s.
pub fn fault_scenario(site: &Site, clearing: f64, window: f64) -> Scenario {
    let (name, disturbance) = match site {
        Site::Line(line) => (
            format!("cct-{}-{}", line.from, line.to),
            Disturbance::LineFault {
                from: line.from,
                to: line.to,
                fraction: 0.5,
                fault: FaultKind::ThreePhase,
                at: T_FAULT,
                clear_at: T_FAULT + clearing,
                clearing: line.clearing,
            },
        ),
        Site::Bus(bus) => (
            format!("cct-bus{bus}"),
            Disturbance::BusFault {
                bus: *bus,
                fault: FaultKind::ThreePhase,
                at: T_FAULT,
                clear_at: T_FAULT + clearing,
            },
        ),
    };
    Scenario {
        name,
        disturbances: vec![disturbance],
        default_stop: T_FAULT + clearing + window,
    }
}

/// Index of the last output sample strictly before [`T_FAULT`]: the pre-fault plant is there, and
/// every run continues from it on the [`SAMPLE_STEP`] grid (its step `k` ends at
/// `(k + 1)·SAMPLE_STEP`).
fn prefault_samples() -> usize {
    (T_FAULT / SAMPLE_STEP - 1e-9).ceil() as usize - 1
}

/// The plant of `case` under `config`, run flat from its equilibrium on the [`SAMPLE_STEP`] grid
/// to the last output sample before [`T_FAULT`] (0.95 s): every run of a table starts from a
/// clone of it with its fault scheduled, bit for bit the run of `simulate` from t = 0, without
/// rebuilding and re-running the pre-fault second. (Not at `T_FAULT` itself: `simulate` applies
/// an action due at the end of an output step before the outputs are computed, which a plant
/// stopped there and scheduled afterwards would do at the start of the next step instead: the same
/// within the network tolerance, but not bit for bit.)
pub fn prefault_plant(case: &Case, config: &PlantConfig) -> Result<Plant, StudyError> {
    let mut plant = Plant::new(case, config).map_err(plant_err(|| {
        format!(
            "building the plant of `{}` ({})",
            case.name, config.configuration
        )
    }))?;
    let inputs = PlantInputs::zeros(plant.generator_count());
    for k in 0..prefault_samples() {
        let t = plant.time();
        let t_next = ((k + 1) as f64 * SAMPLE_STEP).min(T_FAULT);
        if let StepReport::Terminated(term) = plant
            .step(t, t_next - t, &inputs)
            .map_err(plant_err(|| format!("`{}` before the fault", case.name)))?
        {
            request!(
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

/// The clearing times a bisection may run: `low + k·tol` for k = 1, 2, … below the upper end,
/// then the upper end itself (the bisection works on the indices of this grid, so that every
/// search path, cold or warm-started, lands on the same points).
pub fn clearing_grid((lo, hi): (f64, f64), tol: f64) -> Vec<f64> {
    let n = ((hi - lo) / tol + 1e-9).floor() as usize;
    let mut grid: Vec<f64> = (1..=n)
        .map(|k| lo + k as f64 * tol)
        .filter(|&c| c < hi - 1e-9 * tol)
        .collect();
    grid.push(hi);
    grid
}

/// Counters of the simulations behind one result.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct RunStats {
    /// Clearing times whose verdict was established (each one a full run of the plant).
    pub runs: usize,
    /// Of those, the runs whose plant lost synchronism while the fault was still on, before their
    /// clearing time: they are the shared fault-on run itself up to its termination (bit for bit
    /// the same steps), so nothing beyond it was simulated.
    pub shared: usize,
    /// Plant time actually integrated (s): the shared fault-on run once, plus every run from the
    /// snapshot it starts at.
    pub simulated_s: f64,
    /// Wall time spent (s), on one thread.
    pub wall_s: f64,
}

impl RunStats {
    /// Add another task's figures.
    pub fn add(&mut self, o: &RunStats) {
        self.runs += o.runs;
        self.shared += o.shared;
        self.simulated_s += o.simulated_s;
        self.wall_s += o.wall_s;
    }
}

/// The runs of one (configuration, fault site): the fault held on (its clearing scheduled beyond the
/// bracket) is integrated once, lazily, and its full state is saved at every output sample; a run
/// with clearing time `c` is a plant with the fault cleared at `T_FAULT + c` scheduled, restored
/// from the last saved sample at or before `T_FAULT + c` ([`Plant::set_full_state`]: it continues
/// bit for bit as a run from t = 0 with that schedule, since nothing of the clearing has acted
/// before its instant), then run to `T_FAULT + c + window`. A fault-on run that loses synchronism
/// at `t` before `T_FAULT + c` *is* the run with clearing time `c` (the same steps, the clearing
/// never reached): unstable.
pub struct FaultRuns<'a> {
    base: &'a Plant,
    site: Site,
    window: f64,
    inputs: PlantInputs,
    held: Plant,
    /// Index of the next output sample of `held` (its step ends at `(k + 1)·SAMPLE_STEP`).
    next_k: usize,
    /// `(next sample index, full state)` at every output sample of `held` from [`T_FAULT`] on.
    saved: Vec<(usize, Vec<f64>)>,
    /// Where `held` terminated.
    ended: Option<Termination>,
    /// Counters.
    pub stats: RunStats,
}

impl<'a> FaultRuns<'a> {
    /// Start from the pre-fault plant `base` ([`prefault_plant`]); `latest` is the largest clearing
    /// time that will be asked for.
    pub fn new(base: &'a Plant, site: &Site, latest: f64, window: f64) -> Result<Self, StudyError> {
        let mut held = base.clone();
        held.schedule(&fault_scenario(site, latest + 1.0, window))
            .map_err(plant_err(|| {
                format!("scheduling a fault at {}", site.label())
            }))?;
        Ok(Self {
            base,
            site: *site,
            window,
            inputs: PlantInputs::zeros(base.generator_count()),
            held,
            next_k: prefault_samples(),
            saved: Vec::new(),
            ended: None,
            stats: RunStats::default(),
        })
    }

    fn what(&self, clearing: f64) -> String {
        format!(
            "simulating a fault at {} cleared after {clearing} s ({}, {})",
            self.site.label(),
            self.base.case().name,
            self.base.config().configuration
        )
    }

    /// Advance the fault-on run over every output sample that ends before `t`.
    fn hold_until(&mut self, t: f64) -> Result<(), StudyError> {
        while self.ended.is_none() {
            let t_next = (self.next_k + 1) as f64 * SAMPLE_STEP;
            if t_next >= t - 1e-9 {
                break;
            }
            let t0 = self.held.time();
            let report = self
                .held
                .step(t0, t_next - t0, &self.inputs)
                .map_err(plant_err(|| self.what(t - T_FAULT)))?;
            match report {
                StepReport::Completed { .. } => {
                    self.stats.simulated_s += t_next - t0;
                    self.next_k += 1;
                    self.saved.push((self.next_k, self.held.full_state()));
                }
                StepReport::Terminated(term) => {
                    self.stats.simulated_s += term.time - t0;
                    self.ended = Some(term);
                }
            }
        }
        Ok(())
    }

    /// Whether the run with the fault cleared after `clearing` s rides through `window` s after
    /// clearing: the same verdict as `simulate(case, config, &fault_scenario(..), T_FAULT +
    /// clearing + window, SAMPLE_STEP)` having no termination.
    pub fn is_stable(&mut self, clearing: f64) -> Result<bool, StudyError> {
        let started = Instant::now();
        let verdict = self.run(clearing).map(|(stable, _)| stable);
        self.stats.runs += 1;
        self.stats.wall_s += started.elapsed().as_secs_f64();
        verdict
    }

    /// The run with clearing time `clearing`: its verdict and, unless it was the shared fault-on
    /// run, the plant where it ended.
    fn run(&mut self, clearing: f64) -> Result<(bool, Option<Plant>), StudyError> {
        let t_clear = T_FAULT + clearing;
        self.hold_until(t_clear)?;
        if let Some(term) = &self.ended {
            // The fault-on run stopped before the clearing instant: for a loss of synchronism at
            // `term.time` (the state after the last step) the run with this clearing took exactly
            // the same steps; a failed step started at `term.time` and spanned at most one
            // internal step, so the clearing must lie beyond that too.
            let margin = match term.reason {
                TerminationReason::LossOfSynchronism { .. } => 0.0,
                _ => self.base.config().integrator.step,
            };
            if t_clear > term.time + margin + 1e-9 {
                self.stats.shared += 1;
                return Ok((false, None));
            }
        }
        let what = || self.what(clearing);
        let sc = fault_scenario(&self.site, clearing, self.window);
        let mut plant = self.base.clone();
        plant.schedule(&sc).map_err(plant_err(what))?;
        // The last sample strictly before the clearing: the step that reaches the clearing
        // instant applies it (before its outputs), as in the run from t = 0.
        let start = match self
            .saved
            .iter()
            .rev()
            .find(|(k, _)| (*k as f64 * SAMPLE_STEP) < t_clear - 1e-9)
        {
            Some((k, state)) => {
                plant.set_full_state(state).map_err(plant_err(what))?;
                *k
            }
            None => prefault_samples(),
        };
        let stop = sc.default_stop;
        let steps = (stop / SAMPLE_STEP - 1e-9).ceil() as usize;
        let t_start = plant.time();
        for k in start..steps {
            let t = plant.time();
            let t_next = ((k + 1) as f64 * SAMPLE_STEP).min(stop);
            if let StepReport::Terminated(term) = plant
                .step(t, t_next - t, &self.inputs)
                .map_err(plant_err(what))?
            {
                self.stats.simulated_s += term.time - t_start;
                return Ok((false, Some(plant)));
            }
        }
        self.stats.simulated_s += plant.time() - t_start;
        Ok((true, Some(plant)))
    }
}

/// Where to look first: a clearing-grid index expected stable and one expected unstable (from the
/// results of other configurations of the same case on the same line).
pub type Hint = (usize, usize);

/// The grid search behind [`bisect`]: `test(j)` runs grid point `j`. The upper end (the last
/// point) is run first. With a hint `(a, b)`, `b` is run, then `a` (if still inside), each
/// followed by a doubling search away from the hint if its verdict was not the expected one;
/// then bisection between the largest index run stable and the smallest run unstable. Returns
/// `(largest stable, smallest unstable)`: `(_, None)` stable at the upper end, `(None, Some(0))`
/// unstable already at the first point.
pub fn grid_search(
    points: usize,
    hint: Option<Hint>,
    mut test: impl FnMut(usize) -> Result<bool, StudyError>,
) -> Result<(Option<usize>, Option<usize>), StudyError> {
    let top = points - 1;
    if test(top)? {
        return Ok((Some(top), None));
    }
    // Invariant: `s` run stable (None: the bracket's lower end, not run), `u` run unstable.
    let (mut s, mut u): (Option<usize>, usize) = (None, top);
    if let Some((a, b)) = hint {
        if b < u {
            if test(b)? {
                s = Some(b);
                let mut step = 1;
                while b + step < u {
                    if test(b + step)? {
                        s = Some(b + step);
                        step *= 2;
                    } else {
                        u = b + step;
                        break;
                    }
                }
            } else {
                u = b;
            }
        }
        if s.is_none() && a < u {
            if test(a)? {
                s = Some(a);
            } else {
                u = a;
                let mut step = 1;
                while u > 0 {
                    let j = u.saturating_sub(step);
                    if test(j)? {
                        s = Some(j);
                        break;
                    }
                    u = j;
                    step *= 2;
                }
            }
        }
    }
    loop {
        let low = s.map_or(-1, |j| j as i64);
        if u as i64 - low <= 1 {
            return Ok((s, Some(u)));
        }
        let mid = ((low + u as i64) as f64 / 2.0).floor() as usize;
        let mid = mid.max((low + 1) as usize);
        if test(mid)? {
            s = Some(mid);
        } else {
            u = mid;
        }
    }
}

/// The critical clearing time of a fault at `site` on the plant `base` in `[lo, hi]` to `tol`, on the grid
/// [`clearing_grid`]: the upper end first (stable there: [`Bound::AboveBracket`]), then (with a
/// hint) around the hint, then bisection; unstable at `lo + tol`: [`Bound::BelowTolerance`].
/// Otherwise `lower` was run stable and `upper = lower + tol` unstable.
pub fn bisect(
    base: &Plant,
    site: &Site,
    (lo, hi): (f64, f64),
    tol: f64,
    window: f64,
    hint: Option<Hint>,
) -> Result<(CctResult, RunStats), StudyError> {
    let grid = clearing_grid((lo, hi), tol);
    let mut runs = FaultRuns::new(base, site, hi, window)?;
    let mut seen: BTreeMap<usize, bool> = BTreeMap::new();
    let (s, u) = grid_search(grid.len(), hint, |j| {
        if let Some(&v) = seen.get(&j) {
            return Ok(v);
        }
        let v = runs.is_stable(grid[j])?;
        seen.insert(j, v);
        Ok(v)
    })?;
    let n = runs.stats.runs;
    let result = match (s, u) {
        (_, None) => CctResult {
            cct: hi,
            lower: hi,
            upper: None,
            runs: n,
            bound: Bound::AboveBracket,
            lower_index: s,
            upper_index: None,
        },
        (None, Some(u)) => CctResult {
            cct: lo,
            lower: lo,
            upper: Some(grid[u]),
            runs: n,
            bound: Bound::BelowTolerance,
            lower_index: None,
            upper_index: Some(u),
        },
        (Some(s), Some(u)) => CctResult {
            cct: 0.5 * (grid[s] + grid[u]),
            lower: grid[s],
            upper: Some(grid[u]),
            runs: n,
            bound: Bound::Bracketed,
            lower_index: Some(s),
            upper_index: Some(u),
        },
    };
    Ok((result, runs.stats))
}

/// The hint for a fault site from the results of the configurations already computed on it: from the
/// smallest stable index to the largest unstable one of the bracketed results.
fn hint_from(done: &[CctResult]) -> Option<Hint> {
    let bracketed = done.iter().filter(|r| r.bound == Bound::Bracketed);
    let a = bracketed.clone().filter_map(|r| r.lower_index).min()?;
    let b = bracketed.filter_map(|r| r.upper_index).max()?;
    Some((a, b))
}

/// One table of the study: a case in a configuration, its plant at the fault instant and its
/// fault sites.
pub struct CctTable {
    /// The case.
    pub case: Case,
    /// The configuration.
    pub config: Configuration,
    /// The plant run up to [`T_FAULT`] (every fault run starts from a clone of it).
    pub base: Plant,
    /// The fault sites, in the order of the request.
    pub sites: Vec<Site>,
}

/// What to study (the defaults are `gridfmu cct`'s).
#[derive(Debug, Clone)]
pub struct CctRequest {
    /// Built-in case name or case file.
    pub case: String,
    /// Configurations, in order (duplicates are dropped); `ne39-pai` in `none` is always added.
    pub configs: Vec<Configuration>,
    /// Seconds after clearing over which a run must not lose synchronism.
    pub window: f64,
    /// Bisection bracket of the clearing time (s).
    pub bracket: (f64, f64),
    /// Bisection tolerance (s).
    pub tolerance: f64,
    /// Design file for the designed configurations (computed if `None`).
    pub design: Option<std::path::PathBuf>,
    /// Design files for single configurations, before `design` (e.g. Design B's for `design-b`).
    pub design_for: Vec<(Configuration, std::path::PathBuf)>,
    /// Worker threads (`None`: all cores).
    pub jobs: Option<usize>,
    /// `all`, `none`, or lines `FROM-TO`, comma-separated.
    pub lines: String,
    /// Buses with a fault each, comma-separated (empty: none).
    pub buses: String,
    /// Bisect every configuration from the whole bracket, without the earlier ones' hints.
    pub cold: bool,
}

impl Default for CctRequest {
    fn default() -> Self {
        Self {
            case: "ne39-paper".into(),
            configs: vec![
                Configuration::Vc,
                Configuration::Baseline,
                Configuration::Designed,
            ],
            window: 5.0,
            bracket: (0.0, 1.0),
            tolerance: 0.005,
            design: None,
            design_for: Vec::new(),
            jobs: None,
            lines: "all".into(),
            buses: String::new(),
            cold: false,
        }
    }
}

/// The study's result: the tables, the (table, site) tasks in table order, one result per task.
pub struct CctOutcome {
    /// The tables.
    pub tables: Vec<CctTable>,
    /// `(table, site)` per row, in table then site order.
    pub tasks: Vec<(usize, usize)>,
    /// One result per task.
    pub results: Vec<CctResult>,
    /// What it cost.
    pub stats: RunStats,
    /// Worker threads used.
    pub jobs: usize,
}

/// Run the study: every (table, fault site) bisected, in parallel on `jobs` threads; `progress`
/// is called once per finished task (from the worker threads).
pub fn run(req: &CctRequest, progress: &(dyn Fn() + Sync)) -> Result<CctOutcome, StudyError> {
    let bracket = req.bracket;
    if !(bracket.0.is_finite()
        && bracket.1.is_finite()
        && 0.0 <= bracket.0
        && bracket.0 < bracket.1)
    {
        request!(
            "--bracket {},{}: need 0 <= LOW < HIGH",
            bracket.0,
            bracket.1
        );
    }
    if !(req.tolerance.is_finite() && req.tolerance > 0.0 && req.tolerance < bracket.1 - bracket.0)
    {
        request!(
            "--tolerance {} s must be > 0 and below the bracket's width",
            req.tolerance
        );
    }
    if !(req.window.is_finite() && req.window > 0.0) {
        request!("--window {} s must be > 0", req.window);
    }
    let mut configs = Vec::new();
    for &c in &req.configs {
        if !configs.contains(&c) {
            configs.push(c);
        }
    }
    if configs.is_empty() {
        request!("--configs: no configuration given");
    }
    let case = load_case(&req.case)?;
    let mut wanted: Vec<(Case, Configuration)> =
        configs.iter().map(|&c| (case.clone(), c)).collect();
    if !(case.name == "ne39-pai" && configs.contains(&Configuration::None)) {
        wanted.push((load_case("ne39-pai")?, Configuration::None));
    }
    let tables: Vec<CctTable> = gridfmu_models::parallel::map(&wanted, |(case, config)| {
        let sites = select_sites(case, &req.lines, &req.buses)?;
        let file = req
            .design_for
            .iter()
            .find(|(c, _)| c == config)
            .map(|(_, p)| p.as_path())
            .or(req.design.as_deref());
        let plant = crate::designs::plant_config(case, *config, file)?;
        let base = prefault_plant(case, &plant)?;
        Ok(CctTable {
            case: case.clone(),
            config: *config,
            base,
            sites,
        })
    })
    .into_iter()
    .collect::<Result<_, StudyError>>()?;

    // One task per (case, fault site): the configurations of that case at that site in the listed
    // order, the first bisected cold, each later one around the earlier ones' results (unless
    // `cold`). Deterministic: a task's results depend on nothing another task does.
    let mut groups: Vec<Vec<usize>> = Vec::new();
    for (t, tab) in tables.iter().enumerate() {
        match groups
            .iter_mut()
            .find(|g| tables[g[0]].case.name == tab.case.name && tables[g[0]].sites == tab.sites)
        {
            Some(g) => g.push(t),
            None => groups.push(vec![t]),
        }
    }
    let mut chains: Vec<(usize, usize)> = groups
        .iter()
        .enumerate()
        .flat_map(|(g, group)| (0..tables[group[0]].sites.len()).map(move |l| (g, l)))
        .collect();
    // Longest first (more configurations in the chain), for the balance of the threads.
    chains.sort_by_key(|&(g, _)| std::cmp::Reverse(groups[g].len()));
    let tasks: Vec<(usize, usize)> = tables
        .iter()
        .enumerate()
        .flat_map(|(t, tab)| (0..tab.sites.len()).map(move |l| (t, l)))
        .collect();
    let jobs = req
        .jobs
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
        .max(1)
        .min(chains.len().max(1));
    let next = AtomicUsize::new(0);
    let done: Mutex<BTreeMap<(usize, usize), (CctResult, RunStats)>> = Mutex::new(BTreeMap::new());
    let failure: Mutex<Option<StudyError>> = Mutex::new(None);
    let worker = || {
        loop {
            let i = next.fetch_add(1, Ordering::Relaxed);
            let Some(&(g, l)) = chains.get(i) else { break };
            if failure.lock().map_or(true, |f| f.is_some()) {
                break;
            }
            let mut earlier: Vec<CctResult> = Vec::new();
            for &t in &groups[g] {
                let tab = &tables[t];
                let hint = if req.cold { None } else { hint_from(&earlier) };
                match bisect(
                    &tab.base,
                    &tab.sites[l],
                    bracket,
                    req.tolerance,
                    req.window,
                    hint,
                ) {
                    Ok((r, st)) => {
                        earlier.push(r);
                        if let Ok(mut d) = done.lock() {
                            d.insert((t, l), (r, st));
                        }
                        progress();
                    }
                    Err(e) => {
                        if let Ok(mut f) = failure.lock() {
                            f.get_or_insert(e);
                        }
                        return;
                    }
                }
            }
        }
    };
    std::thread::scope(|scope| {
        for _ in 0..jobs {
            scope.spawn(worker);
        }
    });
    if let Some(e) = failure.into_inner().ok().flatten() {
        return Err(e);
    }
    let done = done
        .into_inner()
        .map_err(|_| StudyError::Request("a worker thread panicked".into()))?;
    let mut results = Vec::with_capacity(tasks.len());
    let mut stats = RunStats::default();
    for key in &tasks {
        let (r, st) = done.get(key).ok_or_else(|| {
            StudyError::Request(format!(
                "no result for task {key:?} (a worker stopped early)"
            ))
        })?;
        results.push(*r);
        stats.add(st);
    }
    Ok(CctOutcome {
        tables,
        tasks,
        results,
        stats,
        jobs,
    })
}

/// Write the table as CSV: `case,configuration,from,to,clearing,cct_s,lower_s,upper_s,runs,bound,site`
/// (one row per fault site and configuration; a bus site has `to` empty). The numbers are
/// formatted here (times to 0.1 ms) and handed to the writer as text.
pub fn write_csv(path: &Path, outcome: &CctOutcome) -> Result<(), StudyError> {
    let err = |source| StudyError::Csv {
        path: path.to_path_buf(),
        source,
    };
    let mut w = csv::Writer::from_path(path).map_err(err)?;
    w.write_record([
        "case",
        "configuration",
        "from",
        "to",
        "clearing",
        "cct_s",
        "lower_s",
        "upper_s",
        "runs",
        "bound",
        "site",
    ])
    .map_err(err)?;
    for (&(t, l), r) in outcome.tasks.iter().zip(&outcome.results) {
        let tab = &outcome.tables[t];
        let site = &tab.sites[l];
        let (from, to) = match site {
            Site::Line(line) => (line.from.to_string(), line.to.to_string()),
            Site::Bus(bus) => (bus.to_string(), String::new()),
        };
        w.write_record([
            tab.case.name.clone(),
            tab.config.to_string(),
            from,
            to,
            clearing_name(site.clearing()).to_string(),
            format!("{:.4}", r.cct),
            format!("{:.4}", r.lower),
            r.upper.map(|u| format!("{u:.4}")).unwrap_or_default(),
            r.runs.to_string(),
            r.bound.name().to_string(),
            site.kind().to_string(),
        ])
        .map_err(err)?;
    }
    w.flush().map_err(StudyError::io(path))
}

#[cfg(test)]
mod tests {
    use super::*;
    use gridfmu_models::power::plant::simulate;

    /// A run restored from the shared fault-on run ends in the same state, bit for bit, as the
    /// run from t = 0 (`Plant::new`, the scenario scheduled, stepped on the output grid), and the
    /// same termination as `simulate`; `clearings` must hold stable and unstable ones.
    fn assert_restored_runs_are_the_runs_from_t0(site: Site, clearings: &[f64]) {
        let case = load_case("ne39-paper").unwrap();
        let config = PlantConfig::new(Configuration::Baseline);
        let base = prefault_plant(&case, &config).unwrap();
        let window = 0.6;
        let mut runs = FaultRuns::new(&base, &site, 1.0, window).unwrap();
        let mut verdicts = BTreeSet::new();
        for &clearing in clearings {
            let (stable, plant) = runs.run(clearing).unwrap();
            verdicts.insert(stable);
            let sc = fault_scenario(&site, clearing, window);
            let stop = sc.default_stop;
            let ts = simulate(&case, &config, &sc, stop, SAMPLE_STEP).unwrap();
            assert_eq!(stable, ts.termination.is_none(), "clearing {clearing}");
            let Some(plant) = plant else {
                assert!(!stable);
                assert!(ts.termination.unwrap().time < T_FAULT + clearing);
                continue;
            };
            let mut fresh = Plant::new(&case, &config).unwrap();
            fresh.schedule(&sc).unwrap();
            let inputs = PlantInputs::zeros(fresh.generator_count());
            let steps = (stop / SAMPLE_STEP - 1e-9).ceil() as usize;
            for k in 0..steps {
                let t = fresh.time();
                let t_next = ((k + 1) as f64 * SAMPLE_STEP).min(stop);
                if let StepReport::Terminated(_) = fresh.step(t, t_next - t, &inputs).unwrap() {
                    break;
                }
            }
            assert_eq!(
                fresh.time().to_bits(),
                plant.time().to_bits(),
                "clearing {clearing}"
            );
            let same = fresh
                .state()
                .iter()
                .zip(plant.state())
                .all(|(a, b)| a.to_bits() == b.to_bits());
            assert!(same, "clearing {clearing}: states differ");
            assert_eq!(
                fresh.termination(),
                plant.termination(),
                "clearing {clearing}"
            );
        }
        assert_eq!(verdicts.len(), 2, "{} stable and unstable", site.label());
        assert!(runs.stats.shared >= 1, "{:?}", runs.stats);
    }

    /// Far above the CCT first (the fault-on run goes to its loss of synchronism), then from
    /// snapshots at and between output samples, stable and unstable.
    #[test]
    fn restored_runs_are_the_runs_from_t0_bit_for_bit() {
        let case = load_case("ne39-paper").unwrap();
        let line = Site::Line(select_lines(&case, "5-6").unwrap()[0]);
        assert_restored_runs_are_the_runs_from_t0(
            line,
            &[1.0, 0.3, 0.1, 0.115, 0.11, 0.0935, 0.05, 0.005],
        );
    }

    /// The same for a fault at a bus (removed at the clearing time).
    #[test]
    fn restored_bus_fault_runs_are_the_runs_from_t0_bit_for_bit() {
        assert_restored_runs_are_the_runs_from_t0(
            Site::Bus(20),
            &[1.0, 0.5, 0.3, 0.2, 0.15, 0.1, 0.0935, 0.05, 0.005],
        );
    }

    #[test]
    fn sites_select_lines_then_buses() {
        let case = load_case("ne39-paper").unwrap();
        let sites = select_sites(&case, "16-19", "20, 16,20").unwrap();
        assert_eq!(sites.len(), 3);
        assert!(matches!(sites[0], Site::Line(l) if (l.from, l.to) == (16, 19)));
        assert_eq!(&sites[1..], &[Site::Bus(20), Site::Bus(16)]);
        assert_eq!(sites[1].clearing(), Clearing::RemoveFault);
        assert_eq!(
            (sites[1].kind(), sites[1].label()),
            ("bus", "bus 20".into())
        );
        let only = select_sites(&case, "none", "20").unwrap();
        assert_eq!(only, vec![Site::Bus(20)]);
        let err = select_sites(&case, "none", "").unwrap_err().to_string();
        assert!(err.contains("no fault"), "{err}");
        let err = select_sites(&case, "all", "20,99").unwrap_err().to_string();
        assert!(err.contains("unknown bus 99"), "{err}");
        let err = select_sites(&case, "all", "x").unwrap_err().to_string();
        assert!(err.contains("`x`"), "{err}");
        let sc = fault_scenario(&Site::Bus(20), 0.15, 2.0);
        assert_eq!(sc.disturbances, Scenario::bus20_3ph().disturbances);
        assert_eq!(sc.default_stop, 1.0 + 0.15 + 2.0);
    }

    #[test]
    fn grid_and_search() {
        let g = clearing_grid((0.0, 1.0), 0.005);
        assert_eq!(g.len(), 200);
        assert_eq!(g[0], 0.005);
        assert_eq!(*g.last().unwrap(), 1.0);
        let g = clearing_grid((0.0, 0.0123), 0.005);
        assert_eq!(g, vec![0.005, 0.01, 0.0123]);
        // A monotone verdict: every search path lands on the same pair.
        for cct in [0usize, 1, 7, 57, 123, 198, 199] {
            for hint in [
                None,
                Some((56, 57)),
                Some((0, 3)),
                Some((150, 199)),
                Some((100, 101)),
            ] {
                let mut n = 0;
                let r = grid_search(200, hint, |j| {
                    n += 1;
                    Ok(j < cct)
                })
                .unwrap();
                let want = if cct == 0 {
                    (None, Some(0))
                } else if cct >= 200 {
                    (Some(199), None)
                } else {
                    (Some(cct - 1), Some(cct))
                };
                assert_eq!(r, want, "cct {cct} hint {hint:?}");
                assert!(n <= 20, "{n} runs");
            }
        }
    }
}
