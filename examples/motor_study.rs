//! The motor-data study behind the choice of `ne39-paper`'s induction-motor parameter set
//! (docs/plant.md, "Motor data"): for each case given (default the three built-in variants, one per
//! parameter set), per configuration, the critical clearing times of the paper's two 3-phase
//! faults (line 16–19, the fault removed; bus 20), whether the paper's 150-ms runs
//! (`line16-19-3ph`, `bus20-3ph`) ride through and which motors stall, then G2's lightly damped
//! mode in `none` beside the paper's Table 1, the rightmost modes, the loading factor and the
//! bus-20 motor's operating and pull-out slips. Prints markdown.
//!
//! ```sh
//! cargo run --release --example motor_study [-- CASE ...]
//! ```
//!
//! The clearing times come from the CCT study of the library (`gridfmu::studies::cct`, what
//! `gridfmu cct --lines 16-19 --buses 20` runs); everything else from the library too, the designed
//! configurations with the controllers of the default design pipeline (computed per case, as
//! `simulate` and `cct` do). About 20 s on two cores.

use std::collections::BTreeMap;
use std::time::Instant;

use gridfmu::control::design::{self, DesignOrder, DesignSettings};
use gridfmu::power::case::{Case, load_case};
use gridfmu::power::devices::induction_motor::{self, MotorConstants};
use gridfmu::power::disturbance::Scenario;
use gridfmu::power::modal::{self, ModalOptions, Mode, PAPER_ELECTROMECHANICAL};
use gridfmu::power::plant::config::Configuration;
use gridfmu::power::plant::{PlantConfig, Supplementary, TerminationReason, TimeSeries, simulate};
use gridfmu::studies::cct::{self, Bound, CctRequest};
use nalgebra::Complex;

/// The configurations of the study, in the order of the tables.
const CONFIGS: [Configuration; 6] = [
    Configuration::None,
    Configuration::Avr,
    Configuration::Vc,
    Configuration::Designed,
    Configuration::DesignB,
    Configuration::Baseline,
];

/// The default cases: one per parameter set.
const DEFAULT_CASES: [&str; 3] = ["ne39-paper-a", "ne39-paper", "ne39-paper-cgmes"];

/// The bus of the large aggregate motor (340 MW) whose stalling decides the close-in faults.
const MOTOR_BUS: u32 = 20;

/// Output sampling of the 150-ms runs (s).
const SAMPLE: f64 = 0.01;

type Error = Box<dyn std::error::Error>;

fn main() -> Result<(), Error> {
    let started = Instant::now();
    let args: Vec<String> = std::env::args().skip(1).collect();
    let cases: Vec<String> = if args.is_empty() {
        DEFAULT_CASES.iter().map(|s| s.to_string()).collect()
    } else {
        args
    };
    let mut studies = Vec::new();
    for name in &cases {
        eprintln!("motor study: {name}");
        let case = load_case(name)?;
        let cct = clearing_times(name, &case.name)?;
        studies.push(study(case, cct)?);
    }
    print!("{}", transient_table(&studies));
    println!();
    print!("{}", small_signal_table(&studies));
    println!();
    println!(
        "Cases: {}. CCT: `gridfmu cct --case C --lines 16-19 --buses 20 --configs none,avr,vc,designed,design-b,baseline` (window 5 s, bracket [0, 1] s, tolerance 5 ms; stable–unstable clearing times); runs: `simulate --scenario line16-19-3ph | bus20-3ph` (fault at 1 s, removed after 150 ms; 10 s and 20 s); modes: `modes --config none`. {:.0} s.",
        cases.join(", "),
        started.elapsed().as_secs_f64()
    );
    Ok(())
}

/// One row of cct.csv: the bounds as text (`lower–upper`, `>1.000`, `<0.005`).
type CctCells = BTreeMap<(String, String), String>;

/// The CCT study on the two faults for every configuration of the study: (configuration, site)
/// → bounds as cct.csv writes them (4 decimals), for the case's own rows (not the `ne39-pai`
/// reference the study adds).
fn clearing_times(case: &str, case_name: &str) -> Result<CctCells, Error> {
    let req = CctRequest {
        case: case.to_string(),
        configs: CONFIGS.to_vec(),
        lines: "16-19".into(),
        buses: "20".into(),
        ..CctRequest::default()
    };
    let outcome = cct::run(&req, &|| {})?;
    let mut out = BTreeMap::new();
    for (&(t, l), r) in outcome.tasks.iter().zip(&outcome.results) {
        let tab = &outcome.tables[t];
        if tab.case.name != case_name {
            continue;
        }
        let upper = r.upper.map(|u| format!("{u:.4}")).unwrap_or_default();
        let cell = match r.bound {
            Bound::AboveBracket => format!(">{:.4}", r.lower),
            Bound::BelowTolerance => format!("<{upper}"),
            _ => format!("{:.4}–{upper}", r.lower),
        };
        out.insert(
            (tab.config.to_string(), tab.sites[l].kind().to_string()),
            cell,
        );
    }
    Ok(out)
}

/// A 150-ms run: its termination, the motors that stalled and the bus-20 motor's largest slip.
struct Run {
    termination: Option<(f64, TerminationReason)>,
    stalls: Vec<(f64, u32)>,
    max_slip: f64,
}

impl Run {
    fn of(ts: &TimeSeries) -> Self {
        let slip = ts
            .column(&format!("IM{MOTOR_BUS}.slip"))
            .unwrap_or_default();
        Self {
            termination: ts.termination.as_ref().map(|t| (t.time, t.reason.clone())),
            stalls: ts.stalls.clone(),
            max_slip: slip.iter().copied().fold(f64::NAN, f64::max),
        }
    }

    fn verdict(&self) -> String {
        match &self.termination {
            None => "rides through".into(),
            Some((t, TerminationReason::LossOfSynchronism { generator, .. })) => {
                format!("loses G{generator} at {t:.2} s")
            }
            Some((t, reason)) => format!("ends at {t:.2} s: {reason:?}"),
        }
    }

    fn stalled(&self) -> String {
        if self.stalls.is_empty() {
            return "none".into();
        }
        self.stalls
            .iter()
            .map(|(t, b)| format!("IM{b} at {t:.2} s"))
            .collect::<Vec<_>>()
            .join(", ")
    }
}

/// The bus-20 motor at the operating point.
struct MotorPoint {
    loading_factor: f64,
    rating_mva: f64,
    voltage: f64,
    slip: f64,
    pull_out_slip: f64,
    torque_margin: f64,
}

/// Everything measured on one case.
struct Study {
    case: Case,
    cct: CctCells,
    runs: Vec<(Configuration, Run, Run)>,
    g2: Option<Mode>,
    g2_paper_factors: Vec<(String, Option<f64>)>,
    rightmost: Option<Mode>,
    rightmost_real: Option<Mode>,
    motor: MotorPoint,
}

/// The designed controllers of the default pipeline (order A for `vc` and `designed`, B for
/// `design-b`), as `gridfmu simulate` computes them.
fn designs(case: &Case) -> Result<(Supplementary, Supplementary), Error> {
    let settings = DesignSettings::default();
    let mut sup = Vec::new();
    for order in [DesignOrder::A, DesignOrder::B] {
        let d = design::design(case, &settings, order)?;
        sup.push(design::supplementary(&d.vc, &d.pss, &settings));
    }
    let b = sup.pop().ok_or("no design B")?;
    let a = sup.pop().ok_or("no design A")?;
    Ok((a, b))
}

fn study(case: Case, cct: CctCells) -> Result<Study, Error> {
    let (design_a, design_b) = designs(&case)?;
    let mut runs = Vec::new();
    for config in CONFIGS {
        let mut pc = PlantConfig::new(config);
        pc.supplementary = match config {
            Configuration::Vc | Configuration::Designed => Some(design_a.clone()),
            Configuration::DesignB => Some(design_b.clone()),
            _ => None,
        };
        let one = |sc: Scenario| -> Result<Run, Error> {
            let ts = simulate(&case, &pc, &sc, sc.default_stop, SAMPLE)?;
            Ok(Run::of(&ts))
        };
        let line = one(Scenario::line16_19_3ph())?;
        let bus = one(Scenario::bus20_3ph())?;
        runs.push((config, line, bus));
    }
    let report = modal::analyse(&case, Configuration::None, &ModalOptions::default())?;
    let pc = &report.paper_comparison;
    let g2_paper_factors = pc
        .electromechanical
        .paper_participation
        .iter()
        .map(|p| (p.paper.clone(), p.project_factor))
        .collect();
    Ok(Study {
        motor: motor_point(&case)?,
        g2: pc.electromechanical.project.clone(),
        g2_paper_factors,
        rightmost: pc.rightmost.clone(),
        rightmost_real: pc.real.project.clone(),
        runs,
        cct,
        case,
    })
}

/// The bus-20 motor at t = 0 of a flat run (configuration `none`): its terminal voltage and slip,
/// its rating from the loading factor, and the pull-out point at that voltage.
fn motor_point(case: &Case) -> Result<MotorPoint, Error> {
    let ts = simulate(
        case,
        &PlantConfig::new(Configuration::None),
        &Scenario::flat(),
        SAMPLE,
        SAMPLE,
    )?;
    let at0 = |name: &str| -> Result<f64, Error> {
        Ok(ts.column(name).ok_or(format!("no output {name}"))?[0])
    };
    let voltage = at0(&format!("Bus{MOTOR_BUS}.Vm"))?;
    let slip = at0(&format!("IM{MOTOR_BUS}.slip"))?;
    let p_mw = at0(&format!("IM{MOTOR_BUS}.P"))?;
    let lf = case.motors.loading_factor;
    let params = case.motor_parameters().ok_or("no motor parameter set")?;
    let c = MotorConstants::new(params, case.frequency_hz);
    let v = Complex::new(voltage, 0.0);
    let init = induction_motor::initialise(&c, v, lf)?;
    let po = induction_motor::pull_out(&c, v);
    Ok(MotorPoint {
        loading_factor: lf,
        rating_mva: p_mw / lf,
        voltage,
        slip,
        pull_out_slip: po.slip,
        torque_margin: po.torque / init.torque,
    })
}

fn eigenvalue(m: &Mode) -> String {
    if m.im == 0.0 {
        format!("{:+.4}", m.re)
    } else {
        format!("{:+.4} ± j{:.3}", m.re, m.im.abs())
    }
}

fn top(m: &Mode, n: usize) -> String {
    m.participation
        .iter()
        .take(n)
        .map(|p| format!("{} {:.2}", p.state, p.factor))
        .collect::<Vec<_>>()
        .join(", ")
}

fn set_name(case: &Case) -> String {
    format!("{} ({})", case.motors.parameter_set, case.name)
}

fn transient_table(studies: &[Study]) -> String {
    let mut s = String::from(
        "| set (case) | configuration | CCT line 16-19 (s) | CCT bus 20 (s) | line16-19-3ph, 150 ms | bus20-3ph, 150 ms | motors stalled (line / bus run) | IM20 max slip (line / bus run) |\n|---|---|---|---|---|---|---|---|\n",
    );
    for st in studies {
        for (config, line, bus) in &st.runs {
            let cct = |site: &str| {
                st.cct
                    .get(&(config.name().to_string(), site.to_string()))
                    .cloned()
                    .unwrap_or_else(|| "—".into())
            };
            s += &format!(
                "| {} | {} | {} | {} | {} | {} | {} / {} | {:.3} / {:.3} |\n",
                set_name(&st.case),
                config.name(),
                cct("line"),
                cct("bus"),
                line.verdict(),
                bus.verdict(),
                line.stalled(),
                bus.stalled(),
                line.max_slip,
                bus.max_slip
            );
        }
    }
    s
}

fn small_signal_table(studies: &[Study]) -> String {
    let mut s = String::from(
        "| set (case) | G2's mode in `none` (1/s, rad/s) | ζ | f (Hz) | Δω2, Δδ2, Δω3 (paper 1, 0.99, 0.26) | top participants | rightmost mode | rightmost real mode | loading factor (IM20 rating) | IM20: V (pu), slip, pull-out slip, Tmax/T0 |\n|---|---|---|---|---|---|---|---|---|---|\n",
    );
    let (re, im, z) = PAPER_ELECTROMECHANICAL;
    s += &format!(
        "| paper (Table 1) | {re:+.4} ± j{im:.1} | {z:.4} | {:.2} | 1, 0.99, 0.26 | Δω2, Δδ2, Δω3 | — | +0.45 | — | — |\n",
        im / (2.0 * std::f64::consts::PI)
    );
    for st in studies {
        let g2 = st.g2.as_ref();
        let factors: Vec<String> = st
            .g2_paper_factors
            .iter()
            .map(|(_, f)| f.map_or("—".into(), |f| format!("{f:.2}")))
            .collect();
        let m = &st.motor;
        s += &format!(
            "| {} | {} | {} | {} | {} | {} | {} | {} | {:.2} ({:.1} MVA) | {:.4}, {:.5}, {:.4}, {:.2} |\n",
            set_name(&st.case),
            g2.map_or("—".into(), eigenvalue),
            g2.map_or("—".into(), |m| format!("{:.4}", m.damping)),
            g2.map_or("—".into(), |m| format!("{:.3}", m.freq_hz)),
            factors.join(", "),
            g2.map_or("—".into(), |m| top(m, 3)),
            st.rightmost.as_ref().map_or("—".into(), |m| format!(
                "{} ({})",
                eigenvalue(m),
                top(m, 1)
            )),
            st.rightmost_real.as_ref().map_or("—".into(), |m| format!(
                "{} ({})",
                eigenvalue(m),
                top(m, 1)
            )),
            m.loading_factor,
            m.rating_mva,
            m.voltage,
            m.slip,
            m.pull_out_slip,
            m.torque_margin
        );
    }
    s
}
