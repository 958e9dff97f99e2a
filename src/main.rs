//! The `legforce` command: thin argument parsing over `legforce::cli`.

use clap::{Parser, Subcommand};
use legforce::cli;
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[cfg(unix)]
fn reset_sigpipe() {
    // SAFETY: setting a signal's disposition to its default has no preconditions.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
}

#[cfg(not(unix))]
fn reset_sigpipe() {}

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
        /// The OpenSim model file (.osim, OpenSim 4 format), e.g. gait2392_thelen2003muscle.osim.
        #[arg(long)]
        osim: PathBuf,
        /// The muscle map (musculoskeletal/map.json): Table A1 muscles, their OpenSim paths, strengths and groups.
        #[arg(long)]
        map: PathBuf,
        /// Output directory for model.urdf, muscles.json and NOTICE (created if missing).
        #[arg(long)]
        out: PathBuf,
    },
    /// Muscle lengths and moment arms (JSON in, JSON on stdout; docs/requests.md), or OpenSim storage files of them.
    MomentArms {
        /// Request file (JSON), or - for stdin.
        #[arg(long)]
        input: PathBuf,
        /// json (stdout), sto (lengths and moment arms, m) or mot (the postures, degrees) files in --out.
        #[arg(long, value_enum, default_value_t = cli::opensim::MomentArmsFormat::Json)]
        format: cli::opensim::MomentArmsFormat,
        /// Directory for the sto/mot files (created if missing).
        #[arg(long, required_if_eq_any = [("format", "sto"), ("format", "mot")])]
        out: Option<PathBuf>,
        /// File-name stem of the sto/mot files.
        #[arg(long, default_value = "legforce")]
        name: String,
        /// Time of row k in the sto/mot files: k x DT seconds (the rows are the postures in order).
        #[arg(long, default_value_t = 1.0)]
        dt: f64,
        /// Model directory written by import-osim (default: the embedded musculoskeletal/delp1990).
        #[arg(long)]
        model: Option<PathBuf>,
    },
    /// Muscle forces for a braking/bracing task or a generic load case (JSON in, JSON on stdout; docs/requests.md).
    Predict {
        /// Request file (JSON), or - for stdin.
        #[arg(long)]
        input: PathBuf,
        /// Model directory written by import-osim (default: the embedded musculoskeletal/delp1990).
        #[arg(long)]
        model: Option<PathBuf>,
    },
    /// OpenSim storage files of one or more predictions: muscle forces and activations (.sto) or postures (.mot).
    Export {
        /// A prediction or request, or a JSON array of them (one row each, in order), or - for stdin.
        #[arg(long)]
        input: PathBuf,
        /// sto: NAME_force.sto (N) and NAME_activation.sto; mot: NAME_posture.mot (degrees).
        #[arg(long, value_enum)]
        format: cli::opensim::Format,
        /// Directory for the files (created if missing).
        #[arg(long)]
        out: PathBuf,
        /// File-name stem.
        #[arg(long, default_value = "legforce")]
        name: String,
        /// Time of row k: k x DT seconds.
        #[arg(long, default_value_t = 1.0)]
        dt: f64,
        /// Model directory written by import-osim (default: the embedded musculoskeletal/delp1990).
        #[arg(long)]
        model: Option<PathBuf>,
    },
    /// Forces, activations and masses for the finite-element stage (LS-DYNA curves or JSON).
    ExportFe {
        /// A prediction request or a prediction response (JSON), or - for stdin.
        #[arg(long)]
        input: PathBuf,
        /// Output format.
        #[arg(long, value_enum, default_value_t = cli::export_fe::Format::Lsdyna)]
        format: cli::export_fe::Format,
        /// Legs written: both (a leg not solved, one-foot braking's left, gets the solved leg's forces, as the study applied them) or the solved legs only.
        #[arg(long, value_enum, default_value_t = cli::export_fe::Legs::Both)]
        legs: cli::export_fe::Legs,
        /// Length the muscle masses are computed from: path (muscle-tendon path at the posture), fibre (OpenSim optimal fibre length) or path-minus-tendon (path less OpenSim tendon slack length).
        #[arg(long, value_enum, default_value_t = legforce::tasks::MassBasis::Path)]
        mass_basis: legforce::tasks::MassBasis,
        /// Unit system of the LS-DYNA file: s-N (s, N, kg, m; stress Pa) or mm-ms-kg-kN (THUMS, GHBMC: ms, kN, kg, mm; stress GPa).
        #[arg(long, value_enum, default_value_t = cli::export_fe::Units::SN)]
        units: cli::export_fe::Units,
        /// Id offset: muscle k (Table A1 row, right 1..35, left 36..70) gets activation curve and material id OFFSET+k, force curve OFFSET+70+k.
        #[arg(long, default_value_t = cli::export_fe::DEFAULT_ID_OFFSET)]
        id_offset: u32,
        /// JSON file mapping "NAME_SIDE" to the host model's ids, {"Soleus_right": {"part": 81035}}: writes *ELEMENT_MASS_PART for those parts.
        #[arg(long)]
        id_map: Option<PathBuf>,
        /// Activation start, ms (pre-activation before impact): activation 0 until then.
        #[arg(long, default_value_t = 0.0)]
        t0: f64,
        /// Ramp duration from 0 to the target activation, ms (Figure 5-2: 30).
        #[arg(long, default_value_t = 30.0)]
        ramp: f64,
        /// Write one *MAT_MUSCLE (*MAT_156) card per muscle referencing its activation curve.
        #[arg(long)]
        mat_muscle: bool,
        /// Write a force curve (*DEFINE_CURVE of force) beside each activation curve.
        #[arg(long)]
        force_curves: bool,
        /// Model directory written by import-osim (default: the embedded musculoskeletal/delp1990).
        #[arg(long)]
        model: Option<PathBuf>,
    },
    /// Knee, hip and femur injury risk from FE peaks (the study's equations 5-1 to 5-3; JSON in, JSON on stdout).
    InjuryRisk {
        /// Request file (JSON: cases of peak knee force kN, hip force kN, femur moment N m, or FE output files to read them from, relative to the request file; docs/requests.md), or - for stdin.
        #[arg(long, required_unless_present = "compare", conflicts_with = "compare")]
        input: Option<PathBuf>,
        /// Compare two case sets with the same case ids: without and with muscle tension (JSON on stdout; with --out, a table and SVG plots).
        #[arg(long, num_args = 2, value_names = ["WITHOUT", "WITH"])]
        compare: Option<Vec<PathBuf>>,
        /// With --compare: directory for compare.md and compare_{knee,hip,femur}.svg.
        #[arg(long, requires = "compare")]
        out: Option<PathBuf>,
    },
    /// Regenerate the validation report (Table 4-4, the 144 trials, tuning) into DIR.
    Validate {
        /// Output directory (REPORT.md, TUNING.md, SVG figures, CSV and JSON).
        #[arg(long, default_value = "docs/validation")]
        out: PathBuf,
        /// Directory of the study's subject files (subjectNN.json, average.json, study_tables.json).
        #[arg(long, default_value = "subjects")]
        subjects: PathBuf,
        /// Model directory written by import-osim (default: the embedded musculoskeletal/delp1990).
        #[arg(long)]
        model: Option<PathBuf>,
    },
    /// Strength factors for one subject from its MVC tests and EMG (subjects/ file in, JSON on stdout).
    Tune {
        /// Subject file (the subjects/subjectNN.json shape, docs/requests.md), or - for stdin.
        #[arg(long)]
        subject: PathBuf,
        /// Model directory written by import-osim (default: the embedded musculoskeletal/delp1990).
        #[arg(long)]
        model: Option<PathBuf>,
    },
    /// The HTTP service (API v1) on an embedded SQLite database or a shared PostgreSQL server.
    Serve {
        /// Address and port to listen on.
        #[arg(long, default_value = "127.0.0.1:8080")]
        addr: std::net::SocketAddr,
        /// SQLite database file, created and migrated if missing, or a postgres://user@host/db URL of a
        /// PostgreSQL server shared by replicas (default: $LEGFORCE_DB, then ./legforce.db).
        #[arg(long)]
        db: Option<PathBuf>,
        /// Load the study's 12 subjects into an empty database.
        #[arg(long)]
        seed_subjects: bool,
        /// Per-request time limit, seconds (past it the request answers 503).
        #[arg(long, default_value_t = 60)]
        request_timeout_secs: u64,
        /// A connection must send a complete request head within this many seconds, and may
        /// idle this long between keep-alive requests; otherwise it is closed.
        #[arg(long, default_value_t = 10, value_parser = clap::value_parser!(u64).range(1..=3600))]
        header_timeout_secs: u64,
        /// Most client connections open at once; at the cap a new client replaces the oldest connection with no request in flight
        /// (lowered to fit the file-descriptor limit, which is raised to its hard limit at start).
        #[arg(long, default_value_t = 512, value_parser = clap::value_parser!(u64).range(1..=1_000_000))]
        max_connections: u64,
        /// After SIGTERM: seconds for a started request to arrive before connections without a request being handled are closed.
        #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u64).range(0..=600))]
        shutdown_drain_secs: u64,
        /// After SIGTERM: the longest wait, seconds, for requests being handled; then the process exits.
        #[arg(long, default_value_t = 30, value_parser = clap::value_parser!(u64).range(1..=3600))]
        shutdown_grace_secs: u64,
        /// Let pages from this origin call the API from a browser (CORS): `scheme://host[:port]`, repeatable, or `*` for any.
        /// Off by default: then browsers let only pages served by this server (`/`, `/docs`) read its answers.
        #[arg(long = "cors-origin", value_name = "ORIGIN")]
        cors_origin: Vec<String>,
    },
    /// Re-tune every subject with a session newer than its current strength profile (the nightly job).
    /// A subject that failed is held back until its data change; exit 1 only for failures new in this run.
    Retune {
        /// SQLite database file, or a postgres:// URL (default: $LEGFORCE_DB, then ./legforce.db).
        #[arg(long)]
        db: Option<PathBuf>,
        /// Work on the newest running run beside its other workers (start one if none runs):
        /// N `retune --join` processes share one run, each subject claimed with a lease.
        #[arg(long)]
        join: bool,
        /// Lease of a claimed subject, seconds (default 120): after it, another worker takes the
        /// subject over from a worker that died.
        #[arg(long)]
        lease_secs: Option<f64>,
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
        /// The session manifest (JSON, docs/emg.md): date, channel labels, recordings; file paths relative to it.
        #[arg(long)]
        manifest: PathBuf,
    },
}

/// Token scopes, as `--scope` takes them.
#[derive(Clone, Copy, clap::ValueEnum)]
enum ScopeArg {
    /// Predictions, inline tuning, and reading subjects, sessions, profiles, runs and metrics.
    Read,
    /// Also creating, replacing and deleting subjects, storing sessions, tuning a subject.
    Write,
    /// Also starting background tuning runs.
    Admin,
}

impl ScopeArg {
    fn as_str(self) -> &'static str {
        match self {
            ScopeArg::Read => "read",
            ScopeArg::Write => "write",
            ScopeArg::Admin => "admin",
        }
    }
}

#[derive(Subcommand)]
enum TokenCommand {
    /// Create a token and print it (only this once; the database keeps its hash).
    Create {
        /// What the token may do: read < write < admin (each includes the ones before).
        #[arg(long, value_enum)]
        scope: ScopeArg,
        /// SQLite database file, or a postgres:// URL (default: $LEGFORCE_DB, then ./legforce.db).
        #[arg(long)]
        db: Option<PathBuf>,
        /// A note kept with the token (who or what it is for).
        #[arg(long)]
        label: Option<String>,
        /// Lifetime, e.g. 30d, 12h, 90m, 3600s (default: never expires); refused (401) after it.
        #[arg(long)]
        expires_in: Option<String>,
    },
    /// List tokens: id, scope, created, last used, expiry, revocation, label (never the token).
    List {
        /// SQLite database file, or a postgres:// URL (default: $LEGFORCE_DB, then ./legforce.db).
        #[arg(long)]
        db: Option<PathBuf>,
    },
    /// Revoke a token by id (from `token list`); refused (401) from its next request on.
    Revoke {
        /// The token's id.
        id: i64,
        /// SQLite database file, or a postgres:// URL (default: $LEGFORCE_DB, then ./legforce.db).
        #[arg(long)]
        db: Option<PathBuf>,
    },
}

fn main() -> ExitCode {
    let args = Args::parse();
    if !matches!(args.command, Command::Serve { .. }) {
        // A closed stdout (`legforce predict ... | head`) ends the command like any
        // Unix tool, by SIGPIPE, rather than a panic in a progress line. The server
        // keeps Rust's default (ignored), so a vanished client cannot kill it.
        reset_sigpipe();
    }
    let result = match args.command {
        Command::ImportOsim { osim, map, out } => cli::import_osim::run(&osim, &map, &out),
        Command::MomentArms { input, model, format, out, name, dt } => cli::load_model(model.as_deref()).and_then(|m| {
            cli::read_input(&input).and_then(|t| match (format, out) {
                (cli::opensim::MomentArmsFormat::Json, _) => cli::moment_arms::run(&m, &t).map_err(|e| e.to_string()),
                (f, Some(out)) => {
                    let f = if f == cli::opensim::MomentArmsFormat::Sto { cli::opensim::Format::Sto } else { cli::opensim::Format::Mot };
                    cli::opensim::moment_arms(&m, &t, f, &out, &name, dt)
                }
                (_, None) => Err("--out: is required with --format sto or mot".into()),
            })
        }),
        Command::Export { input, format, out, name, dt, model } => cli::load_model(model.as_deref())
            .and_then(|m| cli::read_input(&input).and_then(|t| cli::opensim::export(&m, &t, format, &out, &name, dt))),
        Command::Predict { input, model } => cli::load_model(model.as_deref())
            .and_then(|m| cli::read_input(&input).and_then(|t| cli::predict::run(&m, &t).map_err(|e| e.to_string()))),
        Command::ExportFe { input, format, legs, mass_basis, units, id_offset, id_map, t0, ramp, mat_muscle, force_curves, model } => cli::load_model(model.as_deref()).and_then(|m| {
            let id_map = match &id_map {
                None => None,
                Some(path) => {
                    let text = std::fs::read_to_string(path).map_err(|e| format!("--id-map: cannot read {}: {e}", path.display()))?;
                    Some(cli::export_fe::parse_id_map(&m, &text).map_err(|e| e.to_string())?)
                }
            };
            let options = cli::export_fe::Options { legs, mass_basis, units, id_offset, t0_ms: t0, ramp_ms: ramp, mat_muscle, force_curves, id_map };
            cli::read_input(&input).and_then(|t| cli::export_fe::run(&m, &t, format, &options).map_err(|e| e.to_string()))
        }),
        Command::InjuryRisk { input: Some(input), .. } => {
            let base = if input == Path::new("-") { PathBuf::from(".") } else { input.parent().map(Path::to_path_buf).unwrap_or_default() };
            cli::read_input(&input).and_then(|t| cli::injury_risk::run(&t, &base).map_err(|e| e.to_string()))
        }
        Command::InjuryRisk { compare: Some(files), out, .. } => cli::injury_risk::compare_files(&files[0], &files[1], out.as_deref()),
        Command::InjuryRisk { .. } => Err("injury-risk: give --input FILE or --compare WITHOUT WITH".into()),
        Command::Validate { out, subjects, model } => cli::load_model(model.as_deref()).and_then(|m| {
            let mut progress = |line: &str| eprintln!("validate: {line}");
            legforce::validation::run(&m, &subjects, &out, &mut progress).map(|_| format!("wrote {}", out.join("REPORT.md").display()))
        }),
        Command::Emg { command: EmgCommand::Process { manifest } } => legforce::emg::process_manifest(&manifest)
            .map_err(|e| e.to_string())
            .map(|s| serde_json::to_string_pretty(&s).expect("JSON values serialize")),
        Command::Tune { subject, model } => cli::load_model(model.as_deref())
            .and_then(|m| cli::read_input(&subject).and_then(|t| cli::tune::run(&m, &t).map_err(|e| e.to_string()))),
        Command::Serve { addr, db, seed_subjects, request_timeout_secs, header_timeout_secs, max_connections, shutdown_drain_secs, shutdown_grace_secs, cors_origin } => {
            let secs = std::time::Duration::from_secs;
            legforce::api::web::CorsOrigins::parse(&cors_origin).and_then(|cors| cli::service::serve(cli::service::ServeOptions {
                cors,
                addr,
                db: cli::service::db_path(db.as_deref()),
                seed_subjects,
                request_timeout: secs(request_timeout_secs),
                conn: legforce::api::ConnLimits {
                    header_timeout: secs(header_timeout_secs),
                    max_connections: max_connections as usize,
                    shutdown_drain: secs(shutdown_drain_secs.min(shutdown_grace_secs)),
                    shutdown_grace: secs(shutdown_grace_secs),
                },
            }))
        }
        Command::Retune { db, join, lease_secs } => cli::service::retune(&cli::service::db_path(db.as_deref()), join, lease_secs),
        Command::Token(TokenCommand::Create { scope, db, label, expires_in }) => {
            cli::service::token_create(&cli::service::db_path(db.as_deref()), scope.as_str(), label.as_deref(), expires_in.as_deref())
        }
        Command::Token(TokenCommand::List { db }) => cli::service::token_list(&cli::service::db_path(db.as_deref())),
        Command::Token(TokenCommand::Revoke { id, db }) => cli::service::token_revoke(&cli::service::db_path(db.as_deref()), id),
        Command::Openapi => cli::service::openapi(),
    };
    match result {
        Ok(out) => {
            if !out.is_empty() {
                let mut stdout = std::io::stdout().lock();
                // A reader that has gone away has what it wanted; that is not a failure.
                if let Err(e) = writeln!(stdout, "{out}").and_then(|_| stdout.flush()) {
                    if e.kind() != std::io::ErrorKind::BrokenPipe {
                        eprintln!("legforce: stdout: {e}");
                        return ExitCode::FAILURE;
                    }
                }
            }
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("legforce: {}", e.lines().next().unwrap_or(""));
            ExitCode::FAILURE
        }
    }
}
