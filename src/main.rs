//! The `legforce` command: thin argument parsing over `legforce::cli`.

use clap::{Parser, Subcommand};
use legforce::cli;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Parser)]
#[command(name = "legforce", version, about = "Lower-extremity muscle forces in emergency braking and bracing")]
struct Args {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Convert an OpenSim model plus the study's muscle map into the project's model directory.
    ImportOsim {
        #[arg(long)]
        osim: PathBuf,
        #[arg(long)]
        map: PathBuf,
        #[arg(long)]
        out: PathBuf,
    },
    /// Muscle lengths and moment arms (JSON in, JSON on stdout).
    MomentArms {
        /// Request file, or - for stdin.
        #[arg(long)]
        input: PathBuf,
        /// Model directory (default: the embedded musculoskeletal/delp1990).
        #[arg(long)]
        model: Option<PathBuf>,
    },
    /// Muscle forces for a braking/bracing task or a generic load case (JSON in, JSON on stdout).
    Predict {
        /// Request file, or - for stdin.
        #[arg(long)]
        input: PathBuf,
        /// Model directory (default: the embedded musculoskeletal/delp1990).
        #[arg(long)]
        model: Option<PathBuf>,
    },
    /// Strength factors for one subject from its MVC tests and EMG (subjects/ file in, JSON on stdout).
    Tune {
        /// Subject file (subjects/subjectNN.json shape), or - for stdin.
        #[arg(long)]
        subject: PathBuf,
        /// Model directory (default: the embedded musculoskeletal/delp1990).
        #[arg(long)]
        model: Option<PathBuf>,
    },
}

fn main() -> ExitCode {
    let args = Args::parse();
    let result = match args.command {
        Command::ImportOsim { osim, map, out } => cli::import_osim::run(&osim, &map, &out),
        Command::MomentArms { input, model } => cli::load_model(model.as_deref())
            .and_then(|m| cli::read_input(&input).and_then(|t| cli::moment_arms::run(&m, &t).map_err(|e| e.to_string()))),
        Command::Predict { input, model } => cli::load_model(model.as_deref())
            .and_then(|m| cli::read_input(&input).and_then(|t| cli::predict::run(&m, &t).map_err(|e| e.to_string()))),
        Command::Tune { subject, model } => cli::load_model(model.as_deref())
            .and_then(|m| cli::read_input(&subject).and_then(|t| cli::tune::run(&m, &t).map_err(|e| e.to_string()))),
    };
    match result {
        Ok(out) => {
            println!("{out}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("legforce: {}", e.lines().next().unwrap_or(""));
            ExitCode::FAILURE
        }
    }
}
