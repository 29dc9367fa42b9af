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
// Every subcommand reads `-5` as a value (a negative time or bound), not as an unknown flag.
enum Command {
    /// Write the FMUs (.fmu archives) to a folder.
    #[command(allow_negative_numbers = true)]
    Export(cli::export::ExportArgs),
    /// Co-simulate FMUs with gridfmu's own master.
    #[command(allow_negative_numbers = true)]
    Cosim(cli::cosim::CosimArgs),
    /// The main job: the paper's design and experiments end to end, with the report, into one folder.
    #[command(allow_negative_numbers = true)]
    Reproduce(cli::reproduce::ReproduceArgs),
    /// Solve the power flow of a case.
    #[command(allow_negative_numbers = true)]
    Powerflow(cli::powerflow::PowerflowArgs),
    /// Run a scenario on the plant (library, no FMU) and write the outputs as CSV.
    #[command(after_help = cli::simulate::AFTER_HELP, allow_negative_numbers = true)]
    Simulate(cli::simulate::SimulateArgs),
    /// The paper's design pipeline: design model, uncertainty bound, minimax LQG, PSS tuning.
    #[command(allow_negative_numbers = true)]
    Design(cli::design::DesignArgs),
    /// Modal analysis of the linearised plant: eigenvalues, damping, participation factors, and
    /// the paper's critical modes beside the project's.
    #[command(allow_negative_numbers = true)]
    Modes(cli::modes::ModesArgs),
    /// Critical clearing times of a 3-phase fault at the middle of every line, by bisection.
    #[command(allow_negative_numbers = true)]
    Cct(cli::cct::CctArgs),
    /// The paper's faults over a grid of operating points (load, motor share, each line out) for
    /// the enhanced controller, Design A and conventional excitation: wins, ties and losses.
    #[command(allow_negative_numbers = true)]
    Robustness(cli::robustness::RobustnessArgs),
    /// Regenerate the checked-in modelDescription/ files of the default export.
    #[command(allow_negative_numbers = true)]
    ModelDescriptions(cli::export::ModelDescriptionsArgs),
}

fn main() {
    let cli = Cli::parse();
    let done = |r: anyhow::Result<()>| r.map(|_| cli::Outcome::Completed);
    let r = match &cli.command {
        Command::Export(a) => done(cli::export::run(a)),
        Command::Cosim(a) => done(cli::cosim::run(a)),
        Command::Reproduce(a) => done(cli::reproduce::run(a)),
        Command::Powerflow(a) => done(cli::powerflow::run(a)),
        Command::Simulate(a) => cli::simulate::run(a),
        Command::Design(a) => done(cli::design::run(a)),
        Command::Modes(a) => done(cli::modes::run(a)),
        Command::Cct(a) => done(cli::cct::run(a)),
        Command::Robustness(a) => done(cli::robustness::run(a)),
        Command::ModelDescriptions(a) => done(cli::export::run_model_descriptions(a)),
    };
    match r {
        Ok(cli::Outcome::Completed) => {}
        Ok(cli::Outcome::EndedEarly) => std::process::exit(cli::EXIT_ENDED_EARLY),
        Err(e) if cli::is_broken_pipe(&e) => std::process::exit(141),
        Err(e) => {
            eprintln!("error: {}", cli::error_report(&e));
            std::process::exit(1);
        }
    }
}
