//! The paper's title's two claims, judged for every configuration (docs/experiments.md, "The
//! title's claims"): the **transient stability limit** — the critical clearing time of a 3-phase
//! fault at the middle of every line and at the experiments' buses 16 and 20 ([`crate::cct`]) —
//! and **voltage regulation** — G4's offset after the bus-20 load step and its recovery after the
//! paper's faults ([`crate::experiments::versus_conventional`]). Comparisons at the resolutions of
//! [`crate::experiments::resolution`]; a difference within one is a tie.

use std::path::Path;

use gridfmu_models::power::plant::Configuration;

use crate::cct::{Bound, CctOutcome, CctRequest};
use crate::experiments::{CONVENTIONAL, Outcome, VersusExperiment, resolution};

/// The configurations of the title's claims: the open loop, the conventional excitation, the
/// paper's Designs A and B, and the enhanced controller.
pub const CONFIGS: [Configuration; 6] = [
    Configuration::None,
    Configuration::Avr,
    Configuration::Baseline,
    Configuration::Designed,
    Configuration::DesignB,
    Configuration::Enhanced,
];

/// The designed configurations whose claims are judged (the others are their references).
pub const DESIGNED: [Configuration; 3] = [
    Configuration::Enhanced,
    Configuration::Designed,
    Configuration::DesignB,
];

/// The bus faults of the title's CCT table: the plant FMU's `fault-bus16` and Figs. 11–12's bus 20.
pub const CCT_BUSES: &str = "16,20";

/// The largest offset of G4's voltage after the load step that counts as regulated (pu): the
/// issue's goal of zero offset, at the resolution a 20-s run can show against the AVR's 0.004.
pub const OFFSET_GOAL_PU: f64 = 0.002;

/// The CCT study of the title: `ne39-paper`, every line and buses 16 and 20, the configurations
/// of [`CONFIGS`], the designed controllers from `design` (Design A's file with an `enhanced`
/// section) and `design_b` (Design B's, for `design-b`).
pub fn cct_request(design: &Path, design_b: &Path) -> CctRequest {
    CctRequest {
        configs: CONFIGS.to_vec(),
        buses: CCT_BUSES.into(),
        design: Some(design.to_path_buf()),
        design_for: vec![(Configuration::DesignB, design_b.to_path_buf())],
        // Each configuration bisected on its own: where stability is not monotone in the clearing
        // time, a warm start from another configuration's bracket can end elsewhere.
        cold: true,
        ..CctRequest::default()
    }
}

/// One configuration's CCTs against another's, fault site by fault site.
#[derive(Debug, Clone)]
pub struct CctVersus {
    /// The configuration judged.
    pub config: Configuration,
    /// The one it is compared with.
    pub against: Configuration,
    /// Sites where it rides through a clearing time the other does not: (site, its CCT − the
    /// other's, s).
    pub higher: Vec<(String, f64)>,
    /// Sites with the same bracket (a difference below the 5-ms grid).
    pub ties: usize,
    /// Sites where the other rides through a clearing time it does not.
    pub lower: Vec<(String, f64)>,
    /// Σ CCT of each over the sites (s).
    pub sums: (f64, f64),
}

impl CctVersus {
    /// The claim "raises the limit above `against`": lower nowhere and higher in sum.
    pub fn raises(&self) -> bool {
        self.lower.is_empty() && self.sums.0 > self.sums.1 + resolution::CCT_S / 2.0
    }
}

/// The CCT rows of `config` in the table of case `case`, by site label.
fn rows<'a>(
    out: &'a CctOutcome,
    case: &str,
    config: Configuration,
) -> Vec<(String, &'a crate::cct::CctResult)> {
    out.tasks
        .iter()
        .zip(&out.results)
        .filter(|((t, _), _)| {
            let tab = &out.tables[*t];
            tab.case.name == case && tab.config == config
        })
        .map(|((t, s), r)| (out.tables[*t].sites[*s].label(), r))
        .collect()
}

/// `a` against `b` on case `case` of the study; `None` if either is missing.
pub fn cct_versus(
    out: &CctOutcome,
    case: &str,
    a: Configuration,
    b: Configuration,
) -> Option<CctVersus> {
    let (ra, rb) = (rows(out, case, a), rows(out, case, b));
    if ra.is_empty() || ra.len() != rb.len() {
        return None;
    }
    let mut v = CctVersus {
        config: a,
        against: b,
        higher: Vec::new(),
        ties: 0,
        lower: Vec::new(),
        sums: (0.0, 0.0),
    };
    for ((site, x), (_, y)) in ra.iter().zip(&rb) {
        v.sums.0 += x.cct;
        v.sums.1 += y.cct;
        // On the grid, a larger lower bound is a clearing time one rode through and the other not
        // (the other's upper bound is at most it); equal lower bounds, or both above the bracket,
        // are the same bracket.
        let both_above = x.bound == Bound::AboveBracket && y.bound == Bound::AboveBracket;
        let d = x.lower - y.lower;
        if both_above || d.abs() < resolution::CCT_S / 2.0 {
            v.ties += 1;
        } else if d > 0.0 {
            v.higher.push((site.clone(), x.cct - y.cct));
        } else {
            v.lower.push((site.clone(), x.cct - y.cct));
        }
    }
    Some(v)
}

/// A claim of the title as the report's verdict table states it.
#[derive(Debug, Clone)]
pub struct TitleClaim {
    /// The configuration.
    pub config: Configuration,
    /// The claim, in short.
    pub claim: String,
    /// Whether it holds.
    pub holds: bool,
    /// The numbers that decide it.
    pub deciding: String,
}

fn sites(v: &[(String, f64)]) -> String {
    v.iter()
        .map(|(s, d)| format!("{s} {:+.0} ms", d * 1e3))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The transient-stability-limit claim of each designed configuration: its CCT at least every
/// conventional one's on every fault site and higher in sum.
pub fn stability_claims(out: &CctOutcome, case: &str) -> Vec<TitleClaim> {
    let mut claims = Vec::new();
    for &c in &DESIGNED {
        let vs: Vec<CctVersus> = CONVENTIONAL
            .iter()
            .filter_map(|&o| cct_versus(out, case, c, o))
            .collect();
        if vs.len() != CONVENTIONAL.len() {
            continue;
        }
        let holds = vs.iter().all(CctVersus::raises);
        let deciding = vs
            .iter()
            .map(|v| {
                let mut s = format!(
                    "vs {}: higher on {}, tie on {}, lower on {} of {} faults (Σ CCT {:.3} s vs {:.3} s)",
                    v.against,
                    v.higher.len(),
                    v.ties,
                    v.lower.len(),
                    v.higher.len() + v.ties + v.lower.len(),
                    v.sums.0,
                    v.sums.1
                );
                if !v.lower.is_empty() {
                    s.push_str(&format!(" — lower at {}", sites(&v.lower)));
                }
                s
            })
            .collect::<Vec<_>>()
            .join("; ");
        claims.push(TitleClaim {
            config: c,
            claim: format!(
                "`{c}` raises the transient stability limit: its CCT ≥ `avr`'s and `baseline`'s on \
                 every line and at buses 16 and 20 (5-ms grid), and higher in sum"
            ),
            holds,
            deciding,
        });
    }
    claims
}

/// The voltage-regulation claim of each designed configuration: G4's offset after the load step
/// within [`OFFSET_GOAL_PU`], and its recovery after each 150-ms fault no slower than both
/// conventional configurations'.
pub fn regulation_claims(versus: &[VersusExperiment]) -> Vec<TitleClaim> {
    let load_step = versus.iter().find(|x| x.scenario == "bus20-load-step");
    let faults: Vec<&VersusExperiment> = versus
        .iter()
        .filter(|x| x.scenario != "bus20-load-step")
        .collect();
    let mut claims = Vec::new();
    for &c in &DESIGNED {
        let Some(ls) = load_step.and_then(|x| x.row(c)) else {
            continue;
        };
        let mut parts = Vec::new();
        let mut holds = ls.completed() && ls.vt_offset.abs() <= OFFSET_GOAL_PU;
        let refs: Vec<String> = load_step
            .map(|x| {
                CONVENTIONAL
                    .iter()
                    .filter_map(|&o| x.row(o))
                    .map(|r| format!("{} {:+.4}", r.config, r.vt_offset))
                    .collect()
            })
            .unwrap_or_default();
        parts.push(format!(
            "load-step offset {:+.4} pu (goal |·| ≤ {OFFSET_GOAL_PU}; {})",
            ls.vt_offset,
            refs.join(", ")
        ));
        for x in &faults {
            for &(d, o, cmp) in &x.comparisons {
                if d != c {
                    continue;
                }
                match cmp {
                    Some(cmp) => {
                        let m = cmp.voltage_recovery;
                        holds &= m.outcome != Outcome::Worse;
                        let word = match m.outcome {
                            Outcome::Better => "faster",
                            Outcome::Tie => "tie",
                            Outcome::Worse => "slower",
                        };
                        parts.push(format!(
                            "`{}` recovery vs {o}: {word} ({:+.2} s)",
                            x.scenario, m.by
                        ));
                    }
                    None => {
                        holds = false;
                        parts.push(format!("`{}` vs {o}: a run lost synchronism", x.scenario));
                    }
                }
            }
        }
        claims.push(TitleClaim {
            config: c,
            claim: format!(
                "`{c}` regulates G4's voltage: offset after the load step within {OFFSET_GOAL_PU} \
                 pu, recovery into ±0.01 pu after each fault no slower than `avr`'s and `baseline`'s"
            ),
            holds,
            deciding: parts.join("; "),
        });
    }
    claims
}
