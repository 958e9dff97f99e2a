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
    /// Forces, activations and masses for the finite-element stage (LS-DYNA curves or JSON).
    ExportFe {
        /// A prediction request or a prediction response, or - for stdin.
        #[arg(long)]
        input: PathBuf,
        #[arg(long, default_value = "lsdyna")]
        format: String,
        #[arg(long)]
        model: Option<PathBuf>,
    },
    /// Regenerate the validation report (Table 4-4, the 144 trials, tuning) into DIR.
    Validate {
        #[arg(long, default_value = "docs/validation")]
        out: PathBuf,
        /// The study's subject files.
        #[arg(long, default_value = "subjects")]
        subjects: PathBuf,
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
    /// The HTTP service (API v1) on an embedded SQLite database.
    Serve {
        #[arg(long, default_value = "127.0.0.1:8080")]
        addr: std::net::SocketAddr,
        /// Database file (default: $LEGFORCE_DB, then ./legforce.db).
        #[arg(long)]
        db: Option<PathBuf>,
        /// Load the study's 12 subjects into an empty database.
        #[arg(long)]
        seed_subjects: bool,
        /// Per-request time limit, seconds.
        #[arg(long, default_value_t = 60)]
        request_timeout_secs: u64,
    },
    /// Re-tune every subject with a session newer than its current strength profile.
    Retune {
        #[arg(long)]
        db: Option<PathBuf>,
    },
    /// API tokens.
    #[command(subcommand)]
    Token(TokenCommand),
    /// Print the service's OpenAPI document (openapi.yaml).
    Openapi,
    /// EMG recordings to activation levels.
    Emg {
        #[command(subcommand)]
        command: EmgCommand,
    },
}

#[derive(Subcommand)]
enum EmgCommand {
    /// Process a session manifest (C3D/CSV recordings) and print the processed session as JSON.
    Process {
        #[arg(long)]
        manifest: PathBuf,
    },
}

#[derive(Subcommand)]
enum TokenCommand {
    /// Create a token and print it (only this once; the database keeps its hash).
    Create {
        #[arg(long)]
        scope: String,
        #[arg(long)]
        db: Option<PathBuf>,
        #[arg(long)]
        label: Option<String>,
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
        Command::ExportFe { input, format, model } => cli::load_model(model.as_deref())
            .and_then(|m| cli::read_input(&input).and_then(|t| cli::export_fe::run(&m, &t, &format).map_err(|e| e.to_string()))),
        Command::Validate { out, subjects, model } => cli::load_model(model.as_deref()).and_then(|m| {
            let mut progress = |line: &str| eprintln!("validate: {line}");
            legforce::validation::run(&m, &subjects, &out, &mut progress).map(|_| format!("wrote {}", out.join("REPORT.md").display()))
        }),
        Command::Emg { command: EmgCommand::Process { manifest } } => legforce::emg::process_manifest(&manifest)
            .map_err(|e| e.to_string())
            .map(|s| serde_json::to_string_pretty(&s).expect("JSON values serialize")),
        Command::Tune { subject, model } => cli::load_model(model.as_deref())
            .and_then(|m| cli::read_input(&subject).and_then(|t| cli::tune::run(&m, &t).map_err(|e| e.to_string()))),
        Command::Serve { addr, db, seed_subjects, request_timeout_secs } => cli::service::serve(cli::service::ServeOptions {
            addr,
            db: cli::service::db_path(db.as_deref()),
            seed_subjects,
            request_timeout: std::time::Duration::from_secs(request_timeout_secs),
        }),
        Command::Retune { db } => cli::service::retune(&cli::service::db_path(db.as_deref())),
        Command::Token(TokenCommand::Create { scope, db, label }) => {
            cli::service::token_create(&cli::service::db_path(db.as_deref()), &scope, label.as_deref())
        }
        Command::Openapi => cli::service::openapi(),
    };
    match result {
        Ok(out) => {
            if !out.is_empty() {
                println!("{out}");
            }
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("legforce: {}", e.lines().next().unwrap_or(""));
            ExitCode::FAILURE
        }
    }
}
