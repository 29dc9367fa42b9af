//! Robustness over the operating region (docs/design.md, "Robustness"): the minimax design's
//! selling point is a controller that holds over a large region, so the paper's faults are run at
//! operating points away from the one designed at, for the enhanced controller, Design A and the
//! conventional excitation, inside the plant (the controllers fixed, the plant initialised at each
//! point): the system load scaled from 80 % to 120 % (every listed load, every terminal motor and
//! every generator's dispatch, the swing bus taking the losses), the motor share of bus 20's load
//! from 25 % to 75 % (the paper's 50 % ± 50 %; the constant-impedance share takes the difference),
//! and each line out in turn (those whose loss keeps the network connected; the bridge 16–19 is
//! listed as skipped). At each point: the four experiments of [`crate::experiments::EXPERIMENTS`]
//! (whether each rides through, G4's minimum voltage after the disturbance, its settling, ζ of
//! G4.P, the load step's offset) and the critical clearing time of the bus-20 fault. The summary
//! counts wins, ties and losses per criterion at the resolutions of
//! [`crate::experiments::resolution`].

use std::path::Path;

use gridfmu_models::control::metrics::response_metrics;
use gridfmu_models::power::case::{BusMotorShare, Case};
use gridfmu_models::power::disturbance::{Disturbance, Scenario};
use gridfmu_models::power::plant::{Configuration, PlantConfig, simulate};

use crate::cct::{self, Site};
use crate::error::StudyError;
use crate::experiments::{EXPERIMENTS, Margin, Outcome, disturbance_end, resolution};

/// The configurations of the study.
pub const CONFIGS: [Configuration; 4] = [
    Configuration::Enhanced,
    Configuration::Designed,
    Configuration::Baseline,
    Configuration::Avr,
];

/// Load levels (fractions of the case's).
pub const LOAD_LEVELS: [f64; 4] = [0.8, 0.9, 1.1, 1.2];
/// Motor shares of bus 20's load (the case's is 0.5).
pub const MOTOR_SHARES: [f64; 4] = [0.25, 0.375, 0.625, 0.75];
/// The bus whose motor share is varied (the paper's load-step and fault bus).
pub const MOTOR_BUS: u32 = 20;
/// Output step of the runs (s): the figures' resolution in time.
pub const STEP: f64 = 0.01;

/// One operating point.
#[derive(Debug, Clone, PartialEq)]
pub struct OperatingPoint {
    /// Its name in the CSV: `nominal`, `load 80%`, `motor share 25%`, `line 4-5 out`.
    pub name: String,
    /// Scale of every load and dispatch.
    pub load_scale: f64,
    /// Bus 20's motor share, if not the case's.
    pub motor_share: Option<f64>,
    /// The line out of service (from, to), if any.
    pub line_out: Option<(u32, u32)>,
}

impl OperatingPoint {
    fn nominal() -> Self {
        Self {
            name: "nominal".into(),
            load_scale: 1.0,
            motor_share: None,
            line_out: None,
        }
    }
}

/// The operating points of the study on `case`, and the lines left out because their loss
/// islands part of the network.
pub fn operating_points(case: &Case) -> (Vec<OperatingPoint>, Vec<(u32, u32)>) {
    let mut ops = vec![OperatingPoint::nominal()];
    for s in LOAD_LEVELS {
        ops.push(OperatingPoint {
            name: format!("load {:.0}%", s * 100.0),
            load_scale: s,
            ..OperatingPoint::nominal()
        });
    }
    for m in MOTOR_SHARES {
        ops.push(OperatingPoint {
            name: format!("motor share {:.1}%", m * 100.0),
            motor_share: Some(m),
            ..OperatingPoint::nominal()
        });
    }
    let mut bridges = Vec::new();
    for l in cct::case_lines(case) {
        if l.clearing == gridfmu_models::power::disturbance::Clearing::RemoveFault {
            bridges.push((l.from, l.to));
            continue;
        }
        ops.push(OperatingPoint {
            name: format!("line {}-{} out", l.from, l.to),
            line_out: Some((l.from, l.to)),
            ..OperatingPoint::nominal()
        });
    }
    (ops, bridges)
}

/// `case` at the operating point `op`.
pub fn apply(case: &Case, op: &OperatingPoint) -> Case {
    let mut c = case.clone();
    if op.load_scale != 1.0 {
        let s = op.load_scale;
        for b in &mut c.buses {
            b.pd_mw *= s;
            b.qd_mvar *= s;
        }
        for g in &mut c.generators {
            g.pg_mw *= s;
        }
        for t in &mut c.motors.terminal {
            t.p_mw *= s;
        }
    }
    if let Some(m) = op.motor_share {
        c.loads.motor_at.push(BusMotorShare {
            bus: MOTOR_BUS,
            motor: m,
        });
    }
    if let Some((f, t)) = op.line_out {
        for br in &mut c.branches {
            if (br.from, br.to) == (f, t) || (br.from, br.to) == (t, f) {
                br.status = 0;
            }
        }
    }
    c.name = format!("{} ({})", case.name, op.name);
    c
}

/// One (operating point, configuration, experiment) of the study.
#[derive(Debug, Clone)]
pub struct Row {
    /// The operating point's name.
    pub point: String,
    /// The configuration.
    pub config: Configuration,
    /// The experiment's scenario.
    pub scenario: &'static str,
    /// Why it was not run (the faulted line is the one out, or the point has no power flow).
    pub skipped: Option<String>,
    /// It reached its stop time.
    pub rode_through: bool,
    /// Where it ended (s).
    pub end: f64,
    /// G4's minimum voltage after the disturbance (pu).
    pub vt_min_after: f64,
    /// G4.Vt settling ±2 % (s).
    pub settling: Option<f64>,
    /// ζ of G4.P.
    pub zeta_p4: Option<f64>,
    /// G4.Vt(end) − G4.Vt(0) (pu).
    pub offset: f64,
    /// The bus-20 fault's CCT bracket at this point and configuration (s): (lower, upper).
    pub cct_bus20: Option<(f64, Option<f64>)>,
}

/// Whether the scenario faults the line that is out.
fn faults_line_out(sc: &Scenario, out: Option<(u32, u32)>) -> bool {
    let Some((f, t)) = out else { return false };
    sc.disturbances.iter().any(|d| match d {
        Disturbance::LineFault { from, to, .. } => (*from, *to) == (f, t) || (*from, *to) == (t, f),
        _ => false,
    })
}

fn skipped(point: &str, config: Configuration, scenario: &'static str, why: String) -> Row {
    Row {
        point: point.to_string(),
        config,
        scenario,
        skipped: Some(why),
        rode_through: false,
        end: f64::NAN,
        vt_min_after: f64::NAN,
        settling: None,
        zeta_p4: None,
        offset: f64::NAN,
        cct_bus20: None,
    }
}

/// One task: every experiment and the bus-20 CCT at one point in one configuration.
fn task(case: &Case, op: &OperatingPoint, cfg: &PlantConfig) -> Result<Vec<Row>, StudyError> {
    let c = apply(case, op);
    let config = cfg.configuration;
    // The bus-20 CCT first: a point without an equilibrium skips everything.
    let cct_bus20 = match cct::prefault_plant(&c, cfg) {
        Ok(base) => {
            let (r, _) = cct::bisect(
                &base,
                &Site::Bus(20),
                (0.0, 1.0),
                resolution::CCT_S,
                5.0,
                None,
            )?;
            Some((r.lower, r.upper))
        }
        Err(e) => {
            let why = format!("no equilibrium: {e}");
            return Ok(EXPERIMENTS
                .iter()
                .map(|x| skipped(&op.name, config, x.scenario, why.clone()))
                .collect());
        }
    };
    let mut rows = Vec::new();
    for x in &EXPERIMENTS {
        let sc = Scenario::named(x.scenario)?;
        if faults_line_out(&sc, op.line_out) {
            rows.push(skipped(
                &op.name,
                config,
                x.scenario,
                "the faulted line is the one out".into(),
            ));
            continue;
        }
        let ts =
            simulate(&c, cfg, &sc, sc.default_stop, STEP).map_err(|source| StudyError::Plant {
                what: format!("`{}` at {} in {config}", x.scenario, op.name),
                source,
            })?;
        let t = &ts.time;
        let vt = ts.column("G4.Vt").unwrap_or_default();
        let p = ts.column("G4.P").unwrap_or_default();
        let t_end = disturbance_end(&sc);
        let k = t.partition_point(|&x| x < t_end - 1e-9);
        let mv = response_metrics(t, &vt, 1.0, 0.02, 0.0, 1.5);
        let mp = response_metrics(t, &p, 1.0, 0.02, 5.0, 1.5);
        let done = ts.termination.is_none();
        rows.push(Row {
            point: op.name.clone(),
            config,
            scenario: x.scenario,
            skipped: None,
            rode_through: done,
            end: t.last().copied().unwrap_or(0.0),
            vt_min_after: vt[k.min(vt.len())..]
                .iter()
                .copied()
                .fold(f64::INFINITY, f64::min),
            settling: if done { mv.settling_time } else { None },
            zeta_p4: if done { mp.damping } else { None },
            offset: if done {
                vt.last().copied().unwrap_or(f64::NAN) - vt[0]
            } else {
                f64::NAN
            },
            cct_bus20,
        });
    }
    Ok(rows)
}

/// Run the study on `case` with the plant configurations `configs` (each with its designed
/// controllers; [`crate::designs::plant_config`]) at `points`, on all cores; `progress` is called
/// after each (point, configuration).
pub fn run(
    case: &Case,
    configs: &[PlantConfig],
    points: &[OperatingPoint],
    progress: &(dyn Fn() + Sync),
) -> Result<Vec<Row>, StudyError> {
    let tasks: Vec<(&OperatingPoint, &PlantConfig)> = points
        .iter()
        .flat_map(|op| configs.iter().map(move |c| (op, c)))
        .collect();
    let results = gridfmu_models::parallel::map(&tasks, |(op, cfg)| {
        let r = task(case, op, cfg);
        progress();
        r
    });
    let mut rows = Vec::new();
    for r in results {
        rows.extend(r?);
    }
    Ok(rows)
}

/// Wins, ties and losses of one configuration against another on one criterion.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Tally {
    /// Better beyond the resolution.
    pub wins: usize,
    /// Within it.
    pub ties: usize,
    /// Worse beyond it.
    pub losses: usize,
}

impl Tally {
    fn add(&mut self, o: Outcome) {
        match o {
            Outcome::Better => self.wins += 1,
            Outcome::Tie => self.ties += 1,
            Outcome::Worse => self.losses += 1,
        }
    }
}

/// The criteria of the summary, in order.
pub const CRITERIA: [&str; 6] = [
    "ride-through",
    "CCT of the bus-20 fault",
    "minimum voltage after the disturbance",
    "voltage settling",
    "damping of G4.P",
    "load-step offset",
];

/// The summary of `first` against `other`: one [`Tally`] per criterion of [`CRITERIA`] over the
/// (point, experiment) pairs both ran (figures only where both rode through; the CCT once per
/// point), and the points and experiments where `other` rode through and `first` did not.
pub fn summary(
    rows: &[Row],
    first: Configuration,
    other: Configuration,
) -> ([Tally; 6], Vec<(String, &'static str)>) {
    let mut t = [Tally::default(); 6];
    let mut lost = Vec::new();
    let find = |c: Configuration, p: &str, s: &str| {
        rows.iter()
            .find(|r| r.config == c && r.point == p && r.scenario == s)
    };
    let mut cct_done = std::collections::BTreeSet::new();
    for a in rows
        .iter()
        .filter(|r| r.config == first && r.skipped.is_none())
    {
        let Some(b) = find(other, &a.point, a.scenario).filter(|b| b.skipped.is_none()) else {
            continue;
        };
        t[0].add(match (a.rode_through, b.rode_through) {
            (true, false) => Outcome::Better,
            (false, true) => Outcome::Worse,
            _ => Outcome::Tie,
        });
        if b.rode_through && !a.rode_through {
            lost.push((a.point.clone(), a.scenario));
        }
        if cct_done.insert(a.point.clone()) {
            if let (Some((la, _)), Some((lb, _))) = (a.cct_bus20, b.cct_bus20) {
                // On the 5-ms grid: equal lower bounds are the same bracket.
                t[1].add(Margin::larger(la, lb, resolution::CCT_S / 2.0).outcome);
            }
        }
        if !(a.rode_through && b.rode_through) {
            continue;
        }
        t[2].add(Margin::larger(a.vt_min_after, b.vt_min_after, resolution::VOLTAGE_PU).outcome);
        let time = |x: Option<f64>| x.unwrap_or(f64::INFINITY);
        t[3].add(Margin::smaller(time(a.settling), time(b.settling), resolution::TIME_S).outcome);
        let z = |x: Option<f64>| x.unwrap_or(1.0);
        t[4].add(Margin::larger(z(a.zeta_p4), z(b.zeta_p4), resolution::DAMPING).outcome);
        if a.scenario == "bus20-load-step" {
            t[5].add(
                Margin::smaller(a.offset.abs(), b.offset.abs(), resolution::VOLTAGE_PU).outcome,
            );
        }
    }
    (t, lost)
}

fn opt(v: Option<f64>) -> String {
    v.map_or(String::new(), |x| format!("{x:.4}"))
}

/// Write the rows as CSV: `point, configuration, scenario, skipped, rode_through, end_s,
/// vt_min_after_pu, settling_s, zeta_p4, offset_pu, cct_bus20_lower_s, cct_bus20_upper_s`.
pub fn write_csv(path: &Path, rows: &[Row]) -> Result<(), StudyError> {
    let mut w = csv::Writer::from_path(path).map_err(|e| StudyError::Invalid {
        what: path.display().to_string(),
        reason: e.to_string(),
    })?;
    let io = |e: csv::Error| StudyError::Invalid {
        what: path.display().to_string(),
        reason: e.to_string(),
    };
    w.write_record([
        "point",
        "configuration",
        "scenario",
        "skipped",
        "rode_through",
        "end_s",
        "vt_min_after_pu",
        "settling_s",
        "zeta_p4",
        "offset_pu",
        "cct_bus20_lower_s",
        "cct_bus20_upper_s",
    ])
    .map_err(io)?;
    for r in rows {
        let f = |x: f64| {
            if x.is_finite() {
                format!("{x:.6}")
            } else {
                String::new()
            }
        };
        w.write_record([
            r.point.clone(),
            r.config.to_string(),
            r.scenario.to_string(),
            r.skipped.clone().unwrap_or_default(),
            r.rode_through.to_string(),
            f(r.end),
            f(r.vt_min_after),
            opt(r.settling),
            opt(r.zeta_p4),
            f(r.offset),
            r.cct_bus20.map_or(String::new(), |c| format!("{:.4}", c.0)),
            r.cct_bus20
                .and_then(|c| c.1)
                .map_or(String::new(), |u| format!("{u:.4}")),
        ])
        .map_err(io)?;
    }
    w.flush().map_err(|e| StudyError::Invalid {
        what: path.display().to_string(),
        reason: e.to_string(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use gridfmu_models::power::case::load_case;

    #[test]
    fn operating_points_scale_shift_and_open_what_they_say() {
        let case = load_case("ne39-paper").unwrap();
        let (ops, bridges) = operating_points(&case);
        assert_eq!(bridges, vec![(16, 19)]);
        // nominal, 4 load levels, 4 motor shares, 33 lines (34 less the bridge).
        assert_eq!(ops.len(), 1 + 4 + 4 + 33);
        let l = ops.iter().find(|o| o.name == "load 120%").unwrap();
        let c = apply(&case, l);
        let sum = |c: &Case| c.buses.iter().map(|b| b.pd_mw).sum::<f64>();
        assert!((sum(&c) / sum(&case) - 1.2).abs() < 1e-12);
        let m = ops.iter().find(|o| o.name == "motor share 75.0%").unwrap();
        let c = apply(&case, m);
        assert_eq!(c.loads.at(20).motor, 0.75);
        assert!((c.loads.at(20).constant_impedance - 0.10).abs() < 1e-12);
        assert_eq!(c.loads.at(21).motor, 0.5);
        c.validate().unwrap();
        let o = ops.iter().find(|o| o.name == "line 4-5 out").unwrap();
        let c = apply(&case, o);
        let br = c
            .branches
            .iter()
            .find(|b| (b.from, b.to) == (4, 5))
            .unwrap();
        assert_eq!(br.status, 0);
        let sc = Scenario::named("line5-6-2lg").unwrap();
        assert!(!faults_line_out(&sc, o.line_out));
        assert!(faults_line_out(&sc, Some((6, 5))));
    }

    #[test]
    fn the_summary_counts_ties_and_losses() {
        let row = |c: Configuration, rode: bool, zeta: f64| Row {
            point: "p".into(),
            config: c,
            scenario: "bus20-3ph",
            skipped: None,
            rode_through: rode,
            end: 20.0,
            vt_min_after: 0.9,
            settling: Some(2.0),
            zeta_p4: Some(zeta),
            offset: 0.0,
            cct_bus20: Some((0.18, Some(0.185))),
        };
        let (e, b) = (Configuration::Enhanced, Configuration::Baseline);
        let (t, lost) = summary(&[row(e, true, 0.10), row(b, true, 0.095)], e, b);
        assert_eq!(
            t[0],
            Tally {
                wins: 0,
                ties: 1,
                losses: 0
            }
        );
        assert_eq!(t[1].ties, 1);
        assert_eq!(t[4].ties, 1, "0.005 apart is within the damping resolution");
        assert!(lost.is_empty());
        let (t, lost) = summary(&[row(e, false, 0.1), row(b, true, 0.0)], e, b);
        assert_eq!(t[0].losses, 1);
        assert_eq!(lost, vec![("p".to_string(), "bus20-3ph")]);
    }
}
