//! The `gyrobeam` command line: a thin layer over the `gyrobeam` library.
#![deny(clippy::float_cmp)]

mod cli_args;
mod cli_figures;

use std::io::{IsTerminal, Write};
use std::process::ExitCode;
use std::sync::atomic::{AtomicUsize, Ordering};

use clap::{Parser, Subcommand, ValueEnum};
use gyrobeam::campbell::SpinSpec;
use gyrobeam::pde::Model;
use gyrobeam::{CampbellReport, ModesReport};

mod cli_fe;
mod cli_frames;
mod cli_hybrid;
mod cli_outofplane;
mod cli_structure;

/// Vibration of a free-free beam with a spinning tip rotor (Canavin 1976).
#[derive(Parser, Debug)]
#[command(name = "gyrobeam", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Clone, Copy, Debug, ValueEnum, PartialEq, Eq)]
enum Format {
    Table,
    Json,
    Csv,
}

/// The options every computing subcommand shares.
#[derive(clap::Args, Debug)]
struct Io {
    /// Model file (JSON, see `gyrobeam model --default`); the thesis' model if absent.
    #[arg(long)]
    config: Option<String>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    format: Format,
    /// Write to this file instead of standard output.
    #[arg(long)]
    out: Option<String>,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Natural frequencies against spin rate (a Campbell diagram).
    Campbell {
        /// Spin rate(s) [rad/s]: W, or START:STOP:COUNT (COUNT values, STOP included).
        #[arg(long, value_parser = parse_spin, allow_hyphen_values = true)]
        spin: SpinSpec,
        /// Number of modes (mode 1 is the nutation branch).
        #[arg(long, value_parser = clap::value_parser!(u32).range(1..=100_000))]
        modes: u32,
        #[command(flatten)]
        io: Io,
        #[command(flatten)]
        structure: cli_structure::StructureFlags,
    },
    /// Complex mode shapes, whirl and tip amplitudes at one spin rate.
    Modes {
        /// Spin rate [rad/s].
        #[arg(long, value_parser = cli_args::finite, allow_hyphen_values = true)]
        spin: f64,
        /// Number of modes.
        #[arg(long, value_parser = clap::value_parser!(u32).range(1..=10_000))]
        modes: u32,
        /// Sample points along the beam, z = 0 to L.
        #[arg(long, default_value_t = 21, value_parser = clap::value_parser!(u32).range(2..=1_000_000))]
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
    /// FE natural frequencies against the closed form (exit 1 if --tol is exceeded).
    Validate(cli_fe::ValidateArgs),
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
    },
    /// Floating reference frames of a deformable body (thesis ch. 2-3).
    Frames(cli_frames::FramesArgs),
    /// Out-of-plane bending under a rotor spin-rate change (thesis section 5.3).
    Outofplane(cli_outofplane::OutofplaneArgs),
    /// Hub + flexible appendage in hybrid coordinates with assumed modes (appendix D).
    Hybrid(cli_hybrid::HybridArgs),
    /// Write a structure's assembled M, K, G per rotor (Matrix Market) and dofs.csv.
    Matrices(cli_structure::MatricesArgs),
}

fn parse_spin(s: &str) -> Result<SpinSpec, String> {
    SpinSpec::parse(s).map_err(|e| e.to_string())
}

struct Failure(String);

impl<E: std::fmt::Display> From<E> for Failure {
    fn from(e: E) -> Self {
        Failure(e.to_string())
    }
}

fn load_model(config: &Option<String>) -> Result<Model, Failure> {
    match config {
        None => Ok(Model::thesis()),
        Some(path) => gyrobeam::read_model_file(path).map_err(|e| match e {
            gyrobeam::Error::Io { .. } => Failure(format!("--config {e}")),
            other => Failure(format!("--config {path}: {other}")),
        }),
    }
}

fn emit(out: &Option<String>, text: &str) -> Result<(), Failure> {
    match out {
        None => {
            let mut stdout = std::io::stdout().lock();
            // A closed pipe (e.g. `| head`) is not an error worth a message.
            let _ = stdout.write_all(text.as_bytes());
            Ok(())
        }
        Some(path) => std::fs::write(path, text).map_err(|e| Failure(format!("--out {path}: {e}"))),
    }
}

/// A number for a terminal table: fixed point in the ordinary range, exponential outside it
/// (so 1e-300 does not print as 0.0000 and 1e300 not as 300 digits).
fn num(v: f64, width: usize, decimals: usize) -> String {
    let a = v.abs();
    if v == 0.0 || (1e-3..1e7).contains(&a) {
        format!("{v:>width$.decimals$}")
    } else {
        format!("{v:>width$.prec$e}", prec = decimals.clamp(3, 6))
    }
}

fn campbell_text(r: &CampbellReport, format: Format) -> String {
    let modes = r.frequency_hz.first().map_or(0, Vec::len);
    let mut s = String::new();
    match format {
        Format::Json => {
            s = serde_json::to_string(r).expect("report serialises");
            s.push('\n');
        }
        Format::Csv => {
            s.push_str("spin_rad_s,mode,frequency_hz,whirl\n");
            for (j, spin) in r.spin_rad_s.iter().enumerate() {
                for k in 0..modes {
                    s.push_str(&format!(
                        "{spin},{},{:e},{}\n",
                        k + 1,
                        r.frequency_hz[j][k],
                        r.whirl[j][k]
                    ));
                }
            }
        }
        Format::Table => {
            s.push_str(&format!("{:>12}", "spin [rad/s]"));
            for k in 1..=modes {
                s.push_str(&format!(" {:>13}", format!("mode {k} [Hz]")));
            }
            s.push('\n');
            for (j, spin) in r.spin_rad_s.iter().enumerate() {
                s.push_str(&num(*spin, 12, 4));
                for k in 0..modes {
                    let mark = match r.whirl[j][k] {
                        gyrobeam::pde::Whirl::Forward => 'F',
                        gyrobeam::pde::Whirl::Backward => 'B',
                        gyrobeam::pde::Whirl::None => ' ',
                    };
                    s.push_str(&format!(" {} {mark}", num(r.frequency_hz[j][k], 11, 6)));
                }
                s.push('\n');
            }
            s.push_str("F/B = forward/backward whirl: the shaft tip travels counter-clockwise/clockwise about +b1 (the sense of a positive spin)\n");
            for e in &r.events {
                s.push_str(&format!(
                    "{:?} of modes {} and {} near spin {} rad/s: gap {:.4e} Hz ({:.2e} relative)\n",
                    e.kind,
                    e.lower,
                    e.lower + 1,
                    e.spin_rad_s,
                    e.gap_hz,
                    e.relative_gap
                ));
            }
        }
    }
    s
}

fn modes_text(r: &ModesReport, format: Format) -> String {
    let mut s = String::new();
    match format {
        Format::Json => {
            s = serde_json::to_string(r).expect("report serialises");
            s.push('\n');
        }
        Format::Csv => {
            s.push_str("mode,frequency_hz,whirl,z_m,bending_m,torsion_rad\n");
            for m in &r.modes {
                for i in 0..m.z_m.len() {
                    s.push_str(&format!(
                        "{},{:e},{},{},{:e},{:e}\n",
                        m.index, m.frequency_hz, m.whirl, m.z_m[i], m.bending[i], m.torsion[i]
                    ));
                }
            }
        }
        Format::Table => {
            s.push_str(&format!(
                "spin {} rad/s; shapes: {}\n",
                r.spin_rad_s, r.normalisation
            ));
            s.push_str(&format!(
                "{:>4} {:>14} {:>10} {:>8} {:>14} {:>14}\n",
                "mode", "frequency [Hz]", "period [s]", "whirl", "tip slope", "tip twist"
            ));
            for m in &r.modes {
                s.push_str(&format!(
                    "{:>4} {:>14.6} {:>10.4} {:>8} {:>14.6e} {:>14.6e}\n",
                    m.index, m.frequency_hz, m.period_s, m.whirl, m.tip.slope, m.tip.twist
                ));
            }
            s.push_str(&format!("\n{:>8}", "z [m]"));
            for m in &r.modes {
                s.push_str(&format!(
                    " {:>12} {:>12}",
                    format!("f{} [m]", m.index),
                    format!("g{} [rad]", m.index)
                ));
            }
            s.push('\n');
            if let Some(first) = r.modes.first() {
                for i in 0..first.z_m.len() {
                    s.push_str(&format!("{:>8.4}", first.z_m[i]));
                    for m in &r.modes {
                        s.push_str(&format!(" {:>12.4e} {:>12.4e}", m.bending[i], m.torsion[i]));
                    }
                    s.push('\n');
                }
            }
        }
    }
    s
}

fn run(cli: Cli) -> Result<(), Failure> {
    match cli.command {
        Command::Fe { cmd } => cli_fe::run_fe(cmd),
        Command::Validate(args) => {
            if cli_fe::run_validate(args)? {
                Ok(())
            } else {
                std::process::exit(1)
            }
        }
        Command::Campbell {
            spin,
            modes,
            io:
                Io {
                    config,
                    format,
                    out,
                },
            structure,
        } => {
            if let Some(m) = cli_structure::structure_config(&config)? {
                let text =
                    cli_structure::campbell(&m, &structure, spin.values(), modes as usize, format)?;
                return emit(&out, &text);
            }
            structure.check_beam()?;
            let model = load_model(&config)?;
            let spins = spin.values();
            let show = std::io::stderr().is_terminal() && spins.len() >= 200;
            let done = AtomicUsize::new(0);
            let total = spins.len();
            let progress = |n: usize| {
                if show {
                    let d = done.fetch_add(n, Ordering::Relaxed) + n;
                    if d % (total / 20).max(1) == 0 || d == total {
                        eprint!("\rcampbell: {d}/{total} spins");
                        if d == total {
                            eprintln!();
                        }
                    }
                }
            };
            let report =
                gyrobeam::campbell_report_with_progress(&model, spins, modes as usize, &progress)?;
            emit(&out, &campbell_text(&report, format))
        }
        Command::Modes {
            spin,
            modes,
            points,
            io:
                Io {
                    config,
                    format,
                    out,
                },
            structure,
        } => {
            if let Some(m) = cli_structure::structure_config(&config)? {
                return emit(
                    &out,
                    &cli_structure::modes(&m, &structure, spin, modes as usize, format)?,
                );
            }
            structure.check_beam()?;
            let model = load_model(&config)?;
            let report = gyrobeam::modes_report(&model, spin, modes as usize, points as usize)?;
            emit(&out, &modes_text(&report, format))
        }
        Command::Figures(args) => cli_figures::run(args),
        Command::Model {
            default,
            config,
            example,
        } => {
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
        Command::Matrices(args) => cli_structure::matrices(args),
    }
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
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
            let text = e.render().to_string();
            let line = text
                .lines()
                .find(|l| !l.trim().is_empty())
                .unwrap_or("invalid arguments")
                .trim_start_matches("error: ");
            eprintln!("gyrobeam: {line}");
            return ExitCode::from(2);
        }
    };
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure(msg)) => {
            eprintln!("gyrobeam: {}", msg.lines().next().unwrap_or(""));
            ExitCode::from(2)
        }
    }
}
