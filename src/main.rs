//! The `gyrobeam` command line: a thin layer over the `gyrobeam` library that parses
//! arguments and prints reports.
#![deny(clippy::float_cmp)]

mod cli_args;
mod cli_campbell;
mod cli_config;
mod cli_fe;
mod cli_fe_text;
mod cli_figures;
mod cli_frames;
mod cli_hybrid;
mod cli_io;
mod cli_outofplane;
mod cli_response;
mod cli_structure;
mod cli_validate;

use std::process::ExitCode;

use clap::{Parser, Subcommand};
use gyrobeam::campbell::SpinSpec;
use gyrobeam::pde::Model;

pub(crate) use cli_args::{Format, Io, Output};

/// Vibration of a free-free beam with a spinning tip rotor (Canavin 1976).
#[derive(Parser, Debug)]
#[command(name = "gyrobeam", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Natural frequencies against spin rate (a Campbell diagram).
    Campbell {
        /// Spin rate(s) [rad/s]: W, or START:STOP:COUNT (COUNT values, STOP included), of
        /// the parts --rotor names. Structure models without --spin: every rotor and CMG at
        /// its file speed (one row). Required for the beam model.
        #[arg(long, value_parser = cli_args::parse_spin, allow_hyphen_values = true)]
        spin: Option<SpinSpec>,
        /// Number of modes (mode 1 is the nutation branch).
        #[arg(long, value_parser = clap::value_parser!(u32).range(1..=gyrobeam::campbell::MAX_MODES as i64))]
        modes: u32,
        /// Excitation orders h, comma separated (fractional allowed): adds the critical
        /// speeds, where a listed mode meets the line h x spin, to the table and JSON (needs an
        /// ascending --spin grid).
        #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
        orders: Vec<f64>,
        #[command(flatten)]
        io: Io,
        #[command(flatten)]
        structure: cli_structure::StructureFlags,
    },
    /// Complex mode shapes, whirl and tip amplitudes at one spin rate.
    Modes {
        /// Spin rate [rad/s] of the parts --rotor names. Structure models without --spin:
        /// every rotor and CMG at its file speed. Required for the beam model.
        #[arg(long, value_parser = cli_args::finite, allow_hyphen_values = true)]
        spin: Option<f64>,
        /// Number of modes (at most `gyrobeam::MAX_SHAPE_MODES`).
        #[arg(long, value_parser = clap::value_parser!(u32).range(1..=gyrobeam::MAX_SHAPE_MODES as i64),
            help = format!("Number of modes (at most {}: each needs its own root search and null vector)", gyrobeam::MAX_SHAPE_MODES))]
        modes: u32,
        /// Sample points along the beam, z = 0 to L.
        #[arg(long, default_value_t = 21, value_parser = clap::value_parser!(u32).range(2..=gyrobeam::MAX_SHAPE_POINTS as i64))]
        points: u32,
        #[command(flatten)]
        io: Io,
        #[command(flatten)]
        structure: cli_structure::StructureFlags,
    },
    /// Regenerate the thesis' figures as SVG and PNG.
    Figures(cli_figures::FiguresArgs),
    /// Finite-element models (thesis chapters 4 and 6).
    Fe {
        #[command(subcommand)]
        cmd: cli_fe::FeCommand,
    },
    /// FE natural frequencies against the closed form, or for a structure file against the
    /// exact method (exit 1 if --tol is exceeded).
    Validate(cli_validate::ValidateArgs),
    /// Print a model file.
    Model {
        /// Print the thesis' section 5.4 model (the default model).
        #[arg(long)]
        default: bool,
        /// Validate and print this model file instead.
        #[arg(long, conflicts_with = "default")]
        config: Option<String>,
        /// Print a ready structure model: thesis-beam, l-frame, tripod, cantilever-rotor.
        #[arg(long, conflicts_with_all = ["default", "config"])]
        example: Option<String>,
        /// Print the JSON Schema of every model file (beam model, structure, imported
        /// matrices): keys, units, ranges (docs/model-format.md).
        #[arg(long, conflicts_with_all = ["default", "config", "example"])]
        schema: bool,
    },
    /// Floating reference frames of a deformable body (thesis ch. 2-3).
    Frames(cli_frames::FramesArgs),
    /// Out-of-plane bending under a rotor spin-rate change (thesis section 5.3).
    Outofplane(cli_outofplane::OutofplaneArgs),
    /// Hub + flexible appendage in hybrid coordinates with assumed modes (appendix D).
    Hybrid(cli_hybrid::HybridArgs),
    #[command(flatten)]
    Response(cli_response::ResponseCommand),
    /// Write a structure's assembled M, K, G per rotor (Matrix Market) and dofs.csv.
    Matrices(cli_structure::MatricesArgs),
    /// Time response of a structure to rotor speed profiles and CMG gimbal-rate commands (momentum kept).
    Simulate(cli_structure::SimulateArgs),
}

/// A failure reported as one line on standard error, exit status 2.
pub(crate) struct Failure(pub String);

impl<E: std::fmt::Display + 'static> From<E> for Failure {
    /// The error's one line; a library error that names a request parameter names it as
    /// the command line's flag ([`flag`]).
    fn from(e: E) -> Self {
        Failure(flagged(&e).unwrap_or_else(|| e.to_string()))
    }
}

/// The command line's flag for a request parameter: `--` and its name with `-` for `_`
/// (`rayleigh_alpha` -> `--rayleigh-alpha`, `los[2]` -> `--los[2]`).
pub(crate) fn flag(p: &gyrobeam_structure::Param) -> String {
    format!("--{}", p.to_string().replace('_', "-"))
}

/// The message of a library error that carries a [`gyrobeam_structure::Param`], rendered
/// with [`flag`]; `None` for any other error.
pub(crate) fn flagged(e: &dyn std::any::Any) -> Option<String> {
    use gyrobeam::structure_solver::{OrdersError, SolverError};
    use gyrobeam_structure::{ParamError, StructureError};
    fn r(e: &dyn ParamError) -> String {
        e.render(&flag)
    }
    if let Some(e) = e.downcast_ref::<StructureError>() {
        return Some(r(e));
    }
    if let Some(e) = e.downcast_ref::<gyrobeam_response::ResponseError>() {
        return Some(r(e));
    }
    if let Some(e) = e.downcast_ref::<gyrobeam_exact::ExactError>() {
        return Some(r(e));
    }
    if let Some(e) = e.downcast_ref::<SolverError>() {
        return Some(r(e));
    }
    if let Some(e) = e.downcast_ref::<OrdersError<StructureError>>() {
        return Some(r(e));
    }
    if let Some(e) = e.downcast_ref::<OrdersError<gyrobeam_exact::ExactError>>() {
        return Some(r(e));
    }
    None
}

/// The refusal of a command without `--spin` on the beam model (a structure file's rotors
/// have file speeds; the beam model's rotor has none).
pub(crate) fn spin_required() -> Failure {
    Failure("missing required argument --spin <SPIN> (the beam model has no file speed)".into())
}

pub(crate) fn load_model(config: &Option<String>) -> Result<Model, Failure> {
    match config {
        None => Ok(Model::thesis()),
        Some(path) => {
            cli_io::input(std::path::Path::new(path));
            gyrobeam::read_model_file(path)
        }
        .map_err(|e| match e {
            gyrobeam::Error::Io { .. } => Failure(format!("--config {e}")),
            other => Failure(format!("--config {path}: {other}")),
        }),
    }
}

pub(crate) fn emit(out: &Option<String>, text: &str) -> Result<(), Failure> {
    // The last guard: no NaN or infinity leaves the program as a success (JSON writes
    // them as `null`: its writer records where).
    if let Some(path) = cli_io::non_finite_json() {
        return Err(Failure(format!(
            "the result is not finite ({path} in the output): an input lies outside the range \
             this command computes (README: Input domain)"
        )));
    }
    if let Some(token) = cli_io::non_finite_token(text) {
        return Err(Failure(format!(
            "the result is not finite ({token} in the output): an input lies outside the range \
             this command computes (README: Input domain)"
        )));
    }
    match out {
        None => {
            cli_io::stdout(text);
            Ok(())
        }
        Some(path) => cli_io::file(path, text).map_err(Failure),
    }
}

/// Refuses a format a subcommand cannot write.
pub(crate) fn no_csv(format: Format, command: &str) -> Result<(), Failure> {
    if format == Format::Csv {
        Err(Failure(format!(
            "--format csv: `{command}` writes table or json"
        )))
    } else {
        Ok(())
    }
}

fn run(cli: Cli) -> Result<(), Failure> {
    match cli.command {
        Command::Fe { cmd } => cli_fe::run_fe(cmd),
        Command::Validate(args) => {
            if cli_validate::run(args)? {
                Ok(())
            } else {
                std::process::exit(1)
            }
        }
        Command::Campbell {
            spin,
            modes,
            orders,
            io,
            structure,
        } => {
            let f = io.output.format;
            if let Some(m) = cli_structure::structure_config(&io.config)? {
                let valid = structure.campbell_request(
                    &m,
                    spin.as_ref().map(SpinSpec::values),
                    modes as usize,
                    !orders.is_empty(),
                )?;
                cli_campbell::check_orders(&orders, valid.spins_rad_s(), f)?;
                let text = cli_structure::campbell(&m, &structure, &valid, &orders, f)?;
                return emit(&io.output.out, &text);
            }
            let spin = spin.ok_or_else(spin_required)?;
            cli_campbell::check_orders(&orders, spin.values(), f)?;
            structure.check_beam()?;
            let model = load_model(&io.config)?;
            let report = cli_campbell::closed_form(&model, spin.values(), modes as usize)?;
            let mut text = cli_campbell::campbell_text(&report, f);
            if !orders.is_empty() {
                let rows = gyrobeam_response::closed_form_critical_speeds(
                    &model,
                    &orders,
                    spin.values(),
                    modes as usize,
                )?;
                text = cli_campbell::with_critical_speeds(text, &rows, f);
            }
            emit(&io.output.out, &text)
        }
        Command::Modes {
            spin,
            modes,
            points,
            io,
            structure,
        } => {
            if let Some(m) = cli_structure::structure_config(&io.config)? {
                let f = io.output.format;
                let valid = structure.modes_request(&m, spin, modes as usize, points as usize)?;
                let text = cli_structure::modes(&m, &structure, &valid, f)?;
                return emit(&io.output.out, &text);
            }
            let spin = spin.ok_or_else(spin_required)?;
            structure.check_beam()?;
            let model = load_model(&io.config)?;
            let samples = modes as usize * points as usize;
            if samples > gyrobeam::MAX_MODE_SAMPLES {
                return Err(Failure(format!(
                    "--modes {modes} x --points {points} = {samples} shape samples exceeds the limit of {}",
                    gyrobeam::MAX_MODE_SAMPLES
                )));
            }
            let report = gyrobeam::modes_report(&model, spin, modes as usize, points as usize)?;
            emit(
                &io.output.out,
                &cli_campbell::modes_text(&report, io.output.format),
            )
        }
        Command::Figures(args) => cli_figures::run(args),
        Command::Model {
            default,
            config,
            example,
            schema,
        } => {
            if schema {
                let text = serde_json::to_string_pretty(&gyrobeam::schema::model_schema())?;
                return emit(&None, &(text + "\n"));
            }
            if let Some(name) = example {
                return emit(&None, &cli_structure::example(&name)?);
            }
            if let Some(m) = cli_structure::structure_config(&config)? {
                cli_structure::say_read(&m);
                return emit(&None, &(m.to_json_pretty() + "\n"));
            }
            let model = if default || config.is_none() {
                Model::thesis()
            } else {
                load_model(&config)?
            };
            emit(&None, &(model.to_json_pretty() + "\n"))
        }
        Command::Frames(args) => cli_frames::run(args),
        Command::Outofplane(args) => cli_outofplane::run(args),
        Command::Hybrid(args) => cli_hybrid::run(args),
        Command::Response(cmd) => cli_response::run(cmd).map_err(Failure),
        Command::Matrices(args) => cli_structure::matrices(args),
        Command::Simulate(args) => cli_structure::simulate(args),
    }
}

/// The one line printed for a command-line parse error; a missing required argument is
/// named (clap's own first line only says that some are missing).
fn usage_line(e: &clap::Error) -> String {
    use clap::error::{ContextKind, ContextValue, ErrorKind};
    if e.kind() == ErrorKind::MissingRequiredArgument {
        if let Some(ContextValue::Strings(args)) = e.get(ContextKind::InvalidArg) {
            return format!("missing required argument {}", args.join(", "));
        }
    }
    let text = e.render().to_string();
    text.lines()
        .find(|l| !l.trim().is_empty())
        .unwrap_or("invalid arguments")
        .trim_start_matches("error: ")
        .to_string()
}

fn main() -> ExitCode {
    cli_io::guarded(real_main)
}

fn parse_cli() -> Result<Cli, clap::Error> {
    use clap::{CommandFactory, FromArgMatches};
    let matches = cli_io::negative_numbers(Cli::command()).try_get_matches()?;
    Cli::from_arg_matches(&matches)
}

fn real_main() -> ExitCode {
    let cli = match parse_cli() {
        Ok(cli) => cli,
        Err(e) => {
            use clap::error::ErrorKind;
            if matches!(
                e.kind(),
                ErrorKind::DisplayHelp
                    | ErrorKind::DisplayVersion
                    | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
            ) {
                let _ = e.print();
                return if e.kind() == ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand {
                    ExitCode::from(2)
                } else {
                    ExitCode::SUCCESS
                };
            }
            cli_io::report(&usage_line(&e));
            return ExitCode::from(2);
        }
    };
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure(msg)) => {
            cli_io::report(msg.lines().next().unwrap_or(""));
            ExitCode::from(2)
        }
    }
}
