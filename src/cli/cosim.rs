//! `gridfmu cosim`: run FMUs (any FMI 2.0 or FMI 3.0 CS FMUs, versions mixed as they come)
//! together in gridfmu's master.

use std::path::PathBuf;

use anyhow::{Context, bail};
use gridfmu::fmi::import::InstantiateOptions;
use gridfmu::fmi::master::{Experiment, Master, Ordering, RunEnd, read_input_csv};

/// Arguments of `gridfmu cosim`.
#[derive(Debug, Clone, clap::Args)]
pub struct CosimArgs {
    /// An FMU to load (FMI 2.0 or 3.0), as NAME=PATH (NAME is the instance name used in signal
    /// names).
    #[arg(long = "fmu", value_name = "NAME=PATH", required = true)]
    pub fmus: Vec<String>,
    /// Connect an output to an input: --connect FROM TO, e.g. --connect plant.G4.dVtr ctrl.G4.dVtr.
    #[arg(long, num_args = 2, value_names = ["FROM", "TO"])]
    pub connect: Vec<String>,
    /// Set a parameter or start value before initialisation: INSTANCE.VARIABLE=VALUE; an FMI 3.0
    /// array variable whole: INSTANCE.VARIABLE='V1 V2 …' (its values in order).
    #[arg(long = "param", value_name = "SIGNAL=VALUE")]
    pub params: Vec<String>,
    /// Drive inputs from a CSV file (time column, then INSTANCE.VARIABLE columns; held between rows).
    #[arg(long, value_name = "FILE")]
    pub input: Option<PathBuf>,
    /// Record these signals (default: every output of every instance).
    #[arg(long = "record", value_name = "SIGNAL")]
    pub record: Vec<String>,
    /// Start time (s).
    #[arg(long, default_value_t = 0.0)]
    pub start_time: f64,
    /// Stop time (s).
    #[arg(long, default_value_t = 10.0)]
    pub stop_time: f64,
    /// Communication step (s).
    #[arg(long, default_value_t = 1e-3)]
    pub step: f64,
    /// gauss-seidel or jacobi.
    #[arg(long, default_value = "gauss-seidel")]
    pub ordering: Ordering,
    /// Record every N-th communication point.
    #[arg(long, default_value_t = 1)]
    pub record_every: usize,
    /// Output CSV.
    #[arg(long, value_name = "FILE")]
    pub out: PathBuf,
    /// Print the FMUs' log messages as they come (and turn their debug logging on).
    #[arg(long)]
    pub verbose: bool,
}

/// Run `gridfmu cosim`.
pub fn run(a: &CosimArgs) -> anyhow::Result<()> {
    super::output_file("--out", &a.out)?;
    let mut m = Master::new();
    let opts = InstantiateOptions {
        logging_on: a.verbose,
        echo: a.verbose,
    };
    for spec in &a.fmus {
        let Some((name, path)) = spec.split_once('=') else {
            bail!("--fmu `{spec}` must read NAME=PATH");
        };
        m.add_fmu(name, &PathBuf::from(path), opts)
            .with_context(|| format!("loading FMU `{name}` from {path}"))?;
    }
    for pair in a.connect.chunks(2) {
        m.connect(&pair[0], &pair[1])?;
    }
    for p in &a.params {
        let Some((sig, val)) = p.rsplit_once('=') else {
            bail!("--param `{p}` must read INSTANCE.VARIABLE=VALUE");
        };
        let values = val
            .split_ascii_whitespace()
            .map(|x| match x {
                "true" => Ok(1.0),
                "false" => Ok(0.0),
                x => x
                    .parse::<f64>()
                    .with_context(|| format!("--param {p}: `{x}` is not a number")),
            })
            .collect::<anyhow::Result<Vec<f64>>>()?;
        if values.is_empty() {
            bail!("--param `{p}` has no value");
        }
        // One value sets a scalar; an array takes all of its values.
        m.set_parameter_array(sig, &values)?;
    }
    if let Some(f) = &a.input {
        for s in read_input_csv(f)? {
            m.drive(s)?;
        }
    }
    if a.record.is_empty() {
        m.record_all_outputs()?;
    } else {
        for r in &a.record {
            m.record(r)?;
        }
    }
    let exp = Experiment {
        start: a.start_time,
        stop: a.stop_time,
        step: a.step,
        ordering: a.ordering,
        record_every: a.record_every,
    };
    let (rec, end) = m.run(&exp)?;
    rec.write_csv(&a.out)?;
    match end {
        RunEnd::Completed => outln!(
            "ran {} s to {} s at a {} s step ({} rows) -> {}",
            a.start_time,
            a.stop_time,
            a.step,
            rec.rows.len(),
            a.out.display()
        ),
        RunEnd::Terminated {
            instance,
            time,
            reason,
        } => outln!(
            "stopped at t = {time} s: `{instance}` terminated the run ({reason}); {} rows -> {}",
            rec.rows.len(),
            a.out.display()
        ),
    }
    Ok(())
}
