//! Imported cases (`--case FILE.raw|FILE.m` with `--dyr FILE.dyr`) in `gridfmu simulate`: the
//! grid built from role slots (`gridfmu::power::grid`), its report, the CSV.

use std::time::Instant;

use anyhow::{Context, bail};
use gridfmu::power::grid::{self, GridOptions};
use gridfmu::power::import;
use gridfmu::power::plant::config::Configuration;

use super::simulate::SimulateArgs;

/// The grid of an imported case and its `.dyr`, with the build report printed.
pub fn load(
    case: &str,
    dyr: Option<&std::path::Path>,
    options: &GridOptions,
) -> anyhow::Result<grid::Grid> {
    let Some(dyr) = dyr else {
        bail!(
            "an imported case needs its dynamic data: --dyr FILE.dyr (the machines, exciters, \
             stabilisers and governors of its generators)"
        );
    };
    let imported = import::read_network(std::path::Path::new(case))?;
    let dyn_data = import::dyr::read(dyr)?;
    let (g, report) = grid::build(&imported, &dyn_data, options)?;
    // On stderr: stdout may carry a report (`modes --json`).
    for n in &report.notes {
        eprintln!("note: {n}");
    }
    for n in &report.netted {
        eprintln!("netted: {n}");
    }
    for d in &report.dropped {
        eprintln!("dropped: {d}");
    }
    Ok(g)
}

/// `gridfmu simulate` on an imported case.
pub fn simulate(a: &SimulateArgs, step: f64) -> anyhow::Result<super::Outcome> {
    if !matches!(a.config, Configuration::None | Configuration::AsCase) {
        bail!(
            "--config {}: an imported case runs as its .dyr gives it (--config case, the \
             default for imported cases)",
            a.config
        );
    }
    if a.design.is_some() {
        bail!("--design is for the 39-bus configurations, not for imported cases");
    }
    if !(a.angle_limit.is_finite() && a.angle_limit > 0.0) {
        bail!(
            "--angle-limit {}: must be a positive number of degrees",
            a.angle_limit
        );
    }
    // The integrator step: the longest divisor of the sampling step not above 1/240 s, or the
    // one given (then the sampling step must be a multiple of it).
    let (h, every) = match a.integrator_step {
        Some(h) => {
            let n = (step / h).round();
            if !(h.is_finite() && h > 0.0 && n >= 1.0 && (n * h - step).abs() <= 1e-9 * step) {
                bail!(
                    "--integrator-step {h} s: the sampling step {step} s must be a whole multiple of it"
                );
            }
            (h, n as usize)
        }
        None => {
            let n = (step * 240.0 - 1e-9).ceil().max(1.0);
            (step / n, n as usize)
        }
    };
    let options = GridOptions {
        drop_unsupported: a.drop_unsupported,
        conventions: a.conventions,
        step_s: h,
        angle_limit_rad: a.angle_limit.to_radians(),
        ..GridOptions::default()
    };
    let g = load(&a.case, a.dyr.as_deref(), &options)?;
    let scenario = super::simulate::load_scenario(&a.scenario)?;
    let stop = a.stop_time.unwrap_or(scenario.default_stop);
    let started = Instant::now();
    let run = grid::simulate(&g, &scenario.disturbances, stop, every, a.bus_voltages)
        .with_context(|| format!("simulating `{}` on {}", scenario.name, a.case))?;
    let wall = started.elapsed().as_secs_f64();
    let cols: Vec<usize> = if a.outputs.is_empty() {
        (0..run.names.len()).collect()
    } else {
        a.outputs
            .iter()
            .map(|o| {
                run.names.iter().position(|n| n == o).with_context(|| {
                    format!(
                        "--outputs: no output `{o}` (outputs look like G1.delta, G1.Vt, G1.Efd)"
                    )
                })
            })
            .collect::<anyhow::Result<_>>()?
    };
    let mut w =
        csv::Writer::from_path(&a.out).with_context(|| format!("creating {}", a.out.display()))?;
    w.write_record(std::iter::once("time").chain(cols.iter().map(|&k| run.names[k].as_str())))?;
    for (t, row) in run.time.iter().zip(&run.rows) {
        w.write_record(
            std::iter::once(format!("{t}")).chain(cols.iter().map(|&k| format!("{}", row[k]))),
        )?;
    }
    w.flush()?;
    let end = run.time.last().copied().unwrap_or(0.0);
    outln!(
        "{} on {} ({} generators, {} states, step {:.6} s): {} samples to {:.3} s in {:.3} s wall ({:.0}× real time) -> {}",
        scenario.name,
        a.case,
        g.units.len(),
        g.x0.len(),
        h,
        run.time.len(),
        end,
        wall,
        end / wall.max(1e-9),
        a.out.display()
    );
    if let Some(reason) = &run.ended_early {
        outln!("the run ended early: {reason}");
        return Ok(super::Outcome::EndedEarly);
    }
    Ok(super::Outcome::Completed)
}
