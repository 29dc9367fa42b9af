//! The `gridfmu` command line.

mod cli;

use clap::{Parser, Subcommand};

/// gridfmu: a robust excitation controller and the New England 39-bus plant as FMI 2.0
/// co-simulation FMUs.
#[derive(Parser)]
#[command(name = "gridfmu", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Write the FMUs (.fmu archives) to a folder.
    Export(cli::export::ExportArgs),
    /// Co-simulate FMUs with gridfmu's own master.
    Cosim(cli::cosim::CosimArgs),
    /// The main job: everything that exists so far, end to end, into one folder.
    Reproduce(cli::reproduce::ReproduceArgs),
    /// Solve the power flow of a case.
    Powerflow(cli::powerflow::PowerflowArgs),
    /// Run a scenario on the plant (library, no FMU) and write the outputs as CSV.
    Simulate(cli::simulate::SimulateArgs),
    /// The paper's design pipeline: design model, uncertainty bound, minimax LQG, PSS tuning.
    Design(cli::design::DesignArgs),
    /// Modal analysis of the linearised plant: eigenvalues, damping, participation factors, and
    /// the paper's critical modes beside the project's.
    Modes(cli::modes::ModesArgs),
    /// Critical clearing times of a 3-phase fault at the middle of every line, by bisection.
    Cct(cli::cct::CctArgs),
    /// Regenerate the checked-in modelDescription/ files of the default export.
    ModelDescriptions(cli::export::ModelDescriptionsArgs),
}

fn main() {
    let cli = Cli::parse();
    let r = match &cli.command {
        Command::Export(a) => cli::export::run(a),
        Command::Cosim(a) => cli::cosim::run(a),
        Command::Reproduce(a) => cli::reproduce::run(a),
        Command::Powerflow(a) => cli::powerflow::run(a),
        Command::Simulate(a) => cli::simulate::run(a),
        Command::Design(a) => cli::design::run(a),
        Command::Modes(a) => cli::modes::run(a),
        Command::Cct(a) => cli::cct::run(a),
        Command::ModelDescriptions(a) => cli::export::run_model_descriptions(a),
    };
    if let Err(e) = r {
        eprintln!("error: {e:#}");
        std::process::exit(1);
    }
}
