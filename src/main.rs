//! `rheocal`: the command-line front end. Every error becomes one line on stderr and an
//! exit code (2 bad input, 1 failed run); no panic trace reaches a user.

use clap::{Parser, Subcommand};

mod cli;

/// rheocal turns particle simulations into continuum rheology: DEM scenes → steady
/// rheology records → fitted constitutive laws → standalone modules for your solver.
#[derive(Parser, Debug)]
#[command(name = "rheocal", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// The embedded default job (also what `rheocal` with no arguments runs).
    Demo(cli::demo::Args),
    /// Evaluate a constitutive law at points and print JSON.
    Eval(cli::eval::Args),
    /// Fit a law to a CSV of rheology records.
    Fit(cli::fit::Args),
    /// Write a standalone Rust, C or Fortran module of a fitted law.
    Export(cli::export::Args),
    /// Run one scene and write DIR/summary.json.
    Run(cli::run::Args),
    /// Run a sweep of scenes and append rows to DIR/rheology.csv.
    Sweep(cli::sweep::Args),
    /// Dimensionless numbers of a scene and which physics matter there.
    Plan(cli::plan::Args),
    /// Join the rheology.csv of sweep shards run into separate folders.
    Merge(cli::merge::Args),
    /// Permeability of a fixed packing by the PFV pore network.
    Permeability(cli::permeability::Args),
    /// Speed against accuracy: a ladder of fidelities of one scene, charted and concluded.
    Chart(cli::chart::Args),
    /// The largest stable Δt/t_c of each integration scheme of a scene, by bisection.
    Stability(cli::stability::Args),
}

/// The start of the message `print!`/`println!` panic with when stdout is gone (std's
/// wording: "failed printing to stdout: Broken pipe (os error 32)").
const STDOUT_FAILED: &str = "failed printing to stdout";

/// True if a panic message says stdout's reader went away (`rheocal ... | head`): the
/// reader has all it wanted, so the command ends quietly with exit code 0.
fn is_closed_stdout(msg: &str) -> bool {
    msg.starts_with(STDOUT_FAILED) && msg.contains("Broken pipe")
}

fn main() {
    // Safety net: a bug must still end in one line and exit code 1, not a trace.
    std::panic::set_hook(Box::new(|info| {
        let msg = info
            .payload()
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| info.payload().downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "unknown panic".into());
        if is_closed_stdout(&msg) {
            std::process::exit(0);
        }
        let loc = info
            .location()
            .map(|l| format!(" at {}:{}", l.file(), l.line()))
            .unwrap_or_default();
        eprintln!("error: internal error (please report): {msg}{loc}");
    }));
    let cli = Cli::parse();
    let result = std::panic::catch_unwind(|| match &cli.command {
        None => cli::demo::main(&cli::demo::Args::default()),
        Some(Command::Demo(a)) => cli::demo::main(a),
        Some(Command::Eval(a)) => cli::eval::main(a),
        Some(Command::Fit(a)) => cli::fit::main(a),
        Some(Command::Export(a)) => cli::export::main(a),
        Some(Command::Run(a)) => cli::run::main(a),
        Some(Command::Sweep(a)) => cli::sweep::main(a),
        Some(Command::Plan(a)) => cli::plan::main(a),
        Some(Command::Merge(a)) => cli::merge::main(a),
        Some(Command::Permeability(a)) => cli::permeability::main(a),
        Some(Command::Chart(a)) => cli::chart::main(a),
        Some(Command::Stability(a)) => cli::stability::main(a),
    });
    match result {
        Ok(Ok(())) => {}
        Ok(Err(e)) if e.is_closed_stdout() => {}
        Ok(Err(e)) => {
            eprintln!("error: {e}");
            std::process::exit(e.exit_code());
        }
        Err(_) => std::process::exit(1),
    }
}
