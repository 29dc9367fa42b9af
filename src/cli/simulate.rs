//! `gridfmu simulate`: run a scenario on the plant library (no FMU, no master) and write CSV.

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Context, bail};
use gridfmu::power::case::load_case;
use gridfmu::power::disturbance::Scenario;
use gridfmu::power::plant::config::Configuration;
use gridfmu::power::plant::simulate;

/// Arguments of `gridfmu simulate`.
#[derive(Debug, Clone, clap::Args)]
pub struct SimulateArgs {
    /// A named scenario (flat, fault-bus16, line16-19-3ph, line5-6-2lg, bus20-load-step,
    /// bus20-3ph) or a scenario file (JSON or TOML: `name`, `default_stop`, `disturbances`).
    #[arg(long, default_value = "flat")]
    pub scenario: String,
    /// Built-in case name (ne39-paper, ne39-paper-a, ne39-paper-cgmes, ne39-pai) or a case file.
    #[arg(long, default_value = "ne39-paper")]
    pub case: String,
    /// Configuration: none (the paper's open loop), avr (G2, G4 on their AVRs), manual (fixed
    /// field everywhere), baseline (G4 ESAC1A, G2 AVR + IEEEST, inside the plant), vc, designed,
    /// design-b (the designed controllers inside the plant), enhanced (the enhanced controller
    /// inside the plant, sampled at the integrator's step), or case (the modes as the case file
    /// has them). baseline-fmu, the plant side of the Ieee421Baseline.fmu pair, is refused here: its
    /// exciter and PSS are outside the plant (run the pair with `gridfmu cosim`, or use baseline).
    #[arg(long, default_value = "none")]
    pub config: Configuration,
    /// Design file for the designed configurations (vc, designed, design-b; enhanced: a file with
    /// an `enhanced` section); default: computed by `gridfmu design` with default settings.
    #[arg(long)]
    pub design: Option<PathBuf>,
    /// Stop time (s); default: the scenario's.
    #[arg(long)]
    pub stop_time: Option<f64>,
    /// Sampling interval of the CSV (s).
    #[arg(long, default_value_t = 0.01)]
    pub step: f64,
    /// Internal integrator step (s).
    #[arg(long)]
    pub integrator_step: Option<f64>,
    /// Comma-separated outputs to write (default: all).
    #[arg(long, value_delimiter = ',')]
    pub outputs: Vec<String>,
    /// Output CSV.
    #[arg(long)]
    pub out: PathBuf,
    /// PSS/E dynamic data of an imported case (`--case FILE.raw` or `FILE.m`): the machines,
    /// exciters, stabilisers and governors of its generators.
    #[arg(long, value_name = "FILE.dyr")]
    pub dyr: Option<PathBuf>,
    /// Run an imported case without the `.dyr` records of models gridfmu lacks (each dropped
    /// record is reported) instead of refusing it.
    #[arg(long)]
    pub drop_unsupported: bool,
    /// Imported cases: where PSS/E's and ANDES's definitions of a model differ, follow psse
    /// (default) or andes (docs/cases.md).
    #[arg(long, default_value = "psse")]
    pub conventions: gridfmu::power::grid::Conventions,
    /// Imported cases: loss of synchronism when two rotor angles are more than this apart (deg;
    /// default 180, ANDES's criterion; a large grid whose power flow already spreads its rotor
    /// angles further needs more).
    #[arg(long, default_value_t = 180.0)]
    pub angle_limit: f64,
    /// Imported cases: also write every bus's voltage magnitude (`V<bus>`).
    #[arg(long)]
    pub bus_voltages: bool,
}

/// Help after the options: the exit status.
pub const AFTER_HELP: &str = "Exit status: 0 when the run reached its stop time; 3 when it ended \
early (loss of synchronism, a network that no longer solves), with the CSV written up to the end \
and the reason printed; 1 on an error (nothing written); 2 on a usage error.";

pub(super) fn load_scenario(s: &str) -> anyhow::Result<Scenario> {
    let p = std::path::Path::new(s);
    if p.extension().is_some() && p.is_file() {
        let text =
            std::fs::read_to_string(p).with_context(|| format!("reading {}", p.display()))?;
        return if s.ends_with(".toml") {
            toml::from_str(&text).with_context(|| format!("scenario file {}", p.display()))
        } else {
            serde_json::from_str(&text).with_context(|| format!("scenario file {}", p.display()))
        };
    }
    Ok(Scenario::named(s)?)
}

/// Run `gridfmu simulate`: every option checked before the run, the CSV written, and
/// [`super::Outcome::EndedEarly`] for a run that ended before its stop time.
pub fn run(a: &SimulateArgs) -> anyhow::Result<super::Outcome> {
    if a.config == Configuration::BaselineFmu {
        bail!(
            "--config baseline-fmu is the plant side of the Ieee421Baseline.fmu pair: its G4 \
             exciter and G2 PSS are outside the plant, so alone it would run with their inputs at \
             0; run the pair with `gridfmu cosim` (see `gridfmu export --plant-config \
             baseline-fmu`), or use --config baseline (the same devices inside the plant)"
        );
    }
    super::output_file("--out", &a.out)?;
    let step = super::positive_seconds("--step", a.step)?;
    if let Some(t) = a.stop_time {
        super::positive_seconds("--stop-time", t)?;
    }
    if gridfmu::power::import::is_network_file(&a.case) {
        return super::grid::simulate(a, step);
    }
    if a.dyr.is_some() || a.drop_unsupported || a.bus_voltages || a.angle_limit != 180.0 {
        bail!(
            "--dyr, --drop-unsupported, --bus-voltages and --angle-limit are for imported cases (--case FILE.raw \
             or FILE.m); case `{}` is a gridfmu case file",
            a.case
        );
    }
    let case = load_case(&a.case).with_context(|| format!("loading case `{}`", a.case))?;
    let scenario = load_scenario(&a.scenario)?;
    let stop = a.stop_time.unwrap_or(scenario.default_stop);
    let mut cfg = super::design::plant_config(&case, a.config, a.design.as_deref())?;
    if let Some(h) = a.integrator_step {
        if !(h.is_finite() && h > 0.0 && h <= step + 1e-12) {
            bail!(
                "--integrator-step {h} s must be > 0 and not longer than the sampling step {step} s"
            );
        }
        cfg.integrator.step = h;
    }
    let cols = |names: &[String]| -> anyhow::Result<Vec<usize>> {
        if a.outputs.is_empty() {
            return Ok((0..names.len()).collect());
        }
        a.outputs
            .iter()
            .map(|o| {
                names.iter().position(|n| n == o).with_context(|| {
                    format!("--outputs: no output `{o}` (outputs look like G4.Vt, IM33.slip, Bus20.Vm, lossOfSynchronism)")
                })
            })
            .collect()
    };
    // The output names before the run, so that a wrong one costs nothing.
    cols(&gridfmu::power::plant::Plant::new(&case, &cfg)?.output_names())?;
    let started = Instant::now();
    let ts = simulate(&case, &cfg, &scenario, stop, a.step).with_context(|| {
        format!(
            "simulating `{}` on `{}` ({})",
            scenario.name, case.name, a.config
        )
    })?;
    let wall = started.elapsed().as_secs_f64();
    let cols = cols(&ts.names)?;
    let mut w =
        csv::Writer::from_path(&a.out).with_context(|| format!("creating {}", a.out.display()))?;
    w.write_record(std::iter::once("time").chain(cols.iter().map(|&k| ts.names[k].as_str())))?;
    // Numbers as Rust's shortest round-trip `Display` (handed to the writer as text).
    for (t, row) in ts.time.iter().zip(&ts.values) {
        w.write_record(
            std::iter::once(format!("{t}")).chain(cols.iter().map(|&k| format!("{}", row[k]))),
        )?;
    }
    w.flush()?;
    outln!(
        "{} on {} ({}): {} samples to {:.3} s in {:.3} s wall ({:.0}× real time) -> {}",
        scenario.name,
        case.name,
        a.config,
        ts.time.len(),
        ts.time.last().copied().unwrap_or(0.0),
        wall,
        ts.time.last().copied().unwrap_or(0.0) / wall.max(1e-9),
        a.out.display()
    );
    for (t, bus) in &ts.stalls {
        outln!("warning: the motor at bus {bus} stalled at t = {t:.3} s (the run went on)");
    }
    if let Some(term) = &ts.termination {
        outln!(
            "the run ended early at t = {:.3} s: {}",
            term.time,
            term.reason
        );
        return Ok(super::Outcome::EndedEarly);
    }
    Ok(super::Outcome::Completed)
}
