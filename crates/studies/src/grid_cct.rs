//! Critical clearing times of an imported grid (`gridfmu cct --case FILE.raw --dyr FILE.dyr`):
//! the sites and the clearing grid of the 39-bus study ([`crate::cct`]: a 3-phase fault at the
//! middle of every line, cleared by tripping it unless it is a bridge, and at the buses asked
//! for, removed at the clearing time; fault at [`crate::cct::T_FAULT`]), each run on the grid from its
//! initial state (`power::grid::simulate`). A run is stable iff it reaches
//! `T_FAULT + clearing + window` without loss of synchronism and with a network that solves.
//! Parallel circuits give one row per pair of buses: the fault on the first circuit of the file.

use gridfmu_models::parallel;
use gridfmu_models::power::grid::{Grid, GridError, simulate};

use crate::cct::{
    Bound, CctResult, Site, clearing_grid, fault_scenario, grid_search, select_sites,
};
use crate::error::StudyError;

/// What to study.
#[derive(Debug, Clone)]
pub struct GridCctRequest {
    /// Seconds after clearing over which a run must not lose synchronism.
    pub window: f64,
    /// Bisection bracket of the clearing time (s).
    pub bracket: (f64, f64),
    /// Bisection tolerance (s).
    pub tolerance: f64,
    /// `all`, `none`, or lines `FROM-TO`, comma-separated.
    pub lines: String,
    /// Buses with a fault each, comma-separated (empty: none).
    pub buses: String,
}

/// One row: the site and its result.
#[derive(Debug, Clone, PartialEq)]
pub struct GridCctRow {
    /// Where the fault is.
    pub site: Site,
    /// The bisection's result.
    pub result: CctResult,
}

fn is_stable(grid: &Grid, site: &Site, clearing: f64, window: f64) -> Result<bool, StudyError> {
    let sc = fault_scenario(site, clearing, window);
    // Record only the end: the verdict is whether the run got there.
    match simulate(grid, &sc.disturbances, sc.default_stop, usize::MAX, false) {
        Ok(run) => Ok(run.ended_early.is_none()),
        Err(GridError::Network { .. }) => Ok(false),
        Err(source) => Err(StudyError::Grid {
            what: format!("fault at {} cleared after {clearing} s", site.label()),
            source,
        }),
    }
}

/// The critical clearing time at one site.
pub fn bisect_site(
    grid: &Grid,
    site: &Site,
    req: &GridCctRequest,
) -> Result<CctResult, StudyError> {
    let (lo, hi) = req.bracket;
    let points = clearing_grid((lo, hi), req.tolerance);
    let mut runs = 0usize;
    let (s, u) = grid_search(points.len(), None, |j| {
        runs += 1;
        is_stable(grid, site, points[j], req.window)
    })?;
    Ok(match (s, u) {
        (_, None) => CctResult {
            cct: hi,
            lower: hi,
            upper: None,
            runs,
            bound: Bound::AboveBracket,
            lower_index: s,
            upper_index: None,
        },
        (None, Some(u)) => CctResult {
            cct: lo,
            lower: lo,
            upper: Some(points[u]),
            runs,
            bound: Bound::BelowTolerance,
            lower_index: None,
            upper_index: Some(u),
        },
        (Some(s), Some(u)) => CctResult {
            cct: 0.5 * (points[s] + points[u]),
            lower: points[s],
            upper: Some(points[u]),
            runs,
            bound: Bound::Bracketed,
            lower_index: Some(s),
            upper_index: Some(u),
        },
    })
}

/// Every site of the request, in parallel (`parallel::map`, order kept); `progress` once per
/// finished site.
pub fn run(
    grid: &Grid,
    req: &GridCctRequest,
    progress: &(dyn Fn() + Sync),
) -> Result<Vec<GridCctRow>, StudyError> {
    let (lo, hi) = req.bracket;
    if !(lo.is_finite() && hi.is_finite() && 0.0 <= lo && lo < hi) {
        return Err(StudyError::Request(format!(
            "bracket {lo},{hi}: need 0 ≤ LOW < HIGH"
        )));
    }
    if !(req.tolerance > 0.0
        && req.tolerance.is_finite()
        && req.window > 0.0
        && req.window.is_finite())
    {
        return Err(StudyError::Request(format!(
            "tolerance {} s and window {} s must be positive",
            req.tolerance, req.window
        )));
    }
    let mut sites = select_sites(&grid.case, &req.lines, &req.buses)?;
    // Parallel circuits: one row per pair of buses (the fault on the first circuit of the file,
    // which is the one a line disturbance between the two buses names).
    let mut seen = std::collections::BTreeSet::new();
    sites.retain(|s| seen.insert(s.label()));
    if sites.is_empty() {
        return Err(StudyError::Request(
            "no fault site: --lines none and no --buses".into(),
        ));
    }
    let results = parallel::map(&sites, |site| {
        let r = bisect_site(grid, site, req);
        progress();
        r
    });
    sites
        .into_iter()
        .zip(results)
        .map(|(site, r)| r.map(|result| GridCctRow { site, result }))
        .collect()
}

/// The rows as CSV: `site,kind,clearing,cct_s,lower_s,upper_s,bound,runs`.
pub fn csv_text(rows: &[GridCctRow]) -> String {
    let mut out = String::from("site,kind,clearing,cct_s,lower_s,upper_s,bound,runs\n");
    for r in rows {
        let clearing = match r.site.clearing() {
            gridfmu_models::power::disturbance::Clearing::TripLine => "trip",
            gridfmu_models::power::disturbance::Clearing::RemoveFault => "remove",
        };
        let bound = match r.result.bound {
            Bound::Bracketed => "ok",
            Bound::AboveBracket => "above_bracket",
            Bound::BelowTolerance => "below_tolerance",
        };
        out += &format!(
            "{},{},{},{},{},{},{},{}\n",
            r.site.label(),
            r.site.kind(),
            clearing,
            r.result.cct,
            r.result.lower,
            r.result.upper.map(|u| u.to_string()).unwrap_or_default(),
            bound,
            r.result.runs
        );
    }
    out
}
