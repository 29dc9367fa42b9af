//! `gridfmu powerflow`: solve the power flow of a case and print it (table or JSON).

use std::fmt::Write as _;

use anyhow::Context as _;
use gridfmu::power::case::{CaseError, DEFAULT_CASE, load_case};
use gridfmu::power::import::{is_network_file, read_network};
use gridfmu::power::powerflow::{
    PowerFlowOptions, PowerFlowReport, PowerFlowSolution, solve_case, solve_network,
};

/// Arguments of `gridfmu powerflow`.
#[derive(Debug, Clone, clap::Args)]
pub struct PowerflowArgs {
    /// Built-in case name (ne39-paper, ne39-paper-a, ne39-paper-cgmes, ne39-pai), path of a case
    /// file (TOML), or of a network file: PSS/E `.raw` (revisions 32-34) or MATPOWER `.m`.
    #[arg(long, value_name = "NAME|FILE", default_value = DEFAULT_CASE)]
    pub case: String,
    /// Print the report as JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// Solve the case's power flow (listed loads plus its terminal motors) and print the report.
pub fn run(args: &PowerflowArgs) -> anyhow::Result<()> {
    let (report, notes) = if is_network_file(&args.case) {
        imported(&args.case)?
    } else {
        (builtin_or_toml(&args.case)?, Vec::new())
    };
    if args.json {
        outln!("{}", serde_json::to_string_pretty(&report)?);
    } else {
        out!("{}", render_table(&report));
        for n in &notes {
            outln!("note: {n}");
        }
    }
    Ok(())
}

/// The power flow of a PSS/E or MATPOWER network file (no machine data: the network tables are
/// checked, the loads are the imported ones) and the reader's notes.
fn imported(path: &str) -> anyhow::Result<(PowerFlowReport, Vec<String>)> {
    let imported = read_network(std::path::Path::new(path))?;
    let case = &imported.case;
    let solution: PowerFlowSolution = solve_network(case, &[], &PowerFlowOptions::default())
        .with_context(|| format!("power flow of case '{path}'"))?;
    Ok((PowerFlowReport::new(case, &solution), imported.notes))
}

/// The power flow of a built-in case or a TOML case file (as before network files were read).
fn builtin_or_toml(name: &str) -> anyhow::Result<PowerFlowReport> {
    let args_case = name;
    let case = load_case(args_case).map_err(|e| match e {
        // These two name the case themselves.
        CaseError::Parse { .. } | CaseError::NotFound { .. } => anyhow::Error::new(e),
        other => anyhow::Error::new(other).context(format!("invalid case '{args_case}'")),
    })?;
    let solution =
        solve_case(&case).with_context(|| format!("power flow of case '{}'", case.name))?;
    Ok(PowerFlowReport::new(&case, &solution))
}

/// Human-readable table of a report, with units.
pub fn render_table(report: &PowerFlowReport) -> String {
    let mut out = String::new();
    // Writing into a String cannot fail; the results are ignored on purpose.
    let _ = writeln!(
        out,
        "Power flow of case {}: converged in {} iterations (largest mismatch {:.2e} pu)",
        report.case, report.iterations, report.mismatch_pu
    );
    let _ = writeln!(out);
    let _ = writeln!(
        out,
        "{:>5} {:>9} {:>10} {:>11} {:>11}",
        "bus", "Vm [pu]", "Va [deg]", "P [MW]", "Q [Mvar]"
    );
    for b in &report.buses {
        let _ = writeln!(
            out,
            "{:>5} {:>9.4} {:>10.3} {:>11.2} {:>11.2}",
            b.bus, b.vm, b.va_deg, b.p_mw, b.q_mvar
        );
    }
    let _ = writeln!(out);
    let _ = writeln!(
        out,
        "{:>5} {:>5} {:>11} {:>11}",
        "gen", "bus", "P [MW]", "Q [Mvar]"
    );
    for g in &report.generators {
        let name = g
            .generator
            .map_or_else(|| "-".to_string(), |n| format!("G{n}"));
        let _ = writeln!(
            out,
            "{:>5} {:>5} {:>11.2} {:>11.2}",
            name, g.bus, g.p_mw, g.q_mvar
        );
    }
    let _ = writeln!(out);
    let _ = writeln!(
        out,
        "total generation {:.2} MW, total load {:.2} MW, losses {:.2} MW",
        report.total_generation_mw, report.total_load_mw, report.losses_mw
    );
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_has_units_every_bus_and_totals() {
        let case = load_case("ne39-pai").expect("built-in case");
        let solution = solve_case(&case).expect("converges");
        let report = PowerFlowReport::new(&case, &solution);
        let table = render_table(&report);
        for unit in ["Vm [pu]", "Va [deg]", "P [MW]", "Q [Mvar]"] {
            assert!(table.contains(unit), "missing {unit}");
        }
        assert!(table.contains("total generation 6193."), "{table}");
        // Header, blank line, column titles, 39 buses, blank, titles, 10 generators, blank, totals.
        assert_eq!(table.lines().count(), 3 + 39 + 2 + 10 + 2);
    }
}
