//! The `gyrobeam fe ...` subcommands (finite-element crate): arguments and dispatch; the
//! tables are in `cli_fe_text`.

use clap::{Args, Subcommand, ValueEnum};
use gyrobeam::campbell::SpinSpec;
use gyrobeam::fe::experiment::{run as run_experiment, ExperimentOptions};
use gyrobeam::fe::integrate::Integrator;
use gyrobeam::fe::truncation::{study, study_kept_set, Ordering, ResponseOptions, StudyOptions};
use gyrobeam::fe::StructuralModel;
use gyrobeam::fe::{consistent_model, lumped_model, FeError, FrozenModes, Keep};
use gyrobeam::numerics::compact;

use crate::cli_args::{finite, parse_spin};
use crate::cli_fe_text::{self, ModesOut};
use crate::{emit, load_model, no_csv, Failure, Io};

/// Subcommands of `gyrobeam fe`.
#[derive(Subcommand, Debug)]
pub enum FeCommand {
    /// Frozen-rotor natural frequencies and system inertia of a discretisation.
    Modes {
        #[command(flatten)]
        mesh: Mesh,
        #[command(flatten)]
        io: Io,
    },
    /// The thesis' section 6.3 experiment (defaults), or a variant of it.
    Simulate {
        /// Number of rigid bodies of the lumped model (at most `gyrobeam::fe::MAX_BODIES`).
        #[arg(long, default_value_t = 15, value_parser = clap::value_parser!(u32).range(gyrobeam::fe::MIN_BODIES as i64..=gyrobeam::fe::MAX_BODIES as i64),
            help = format!("Number of rigid bodies of the lumped model (at most {})", gyrobeam::fe::MAX_BODIES))]
        bodies: u32,
        /// Spin [rad/s], nonzero.
        #[arg(long, default_value_t = 10.0, value_parser = finite, allow_hyphen_values = true)]
        spin: f64,
        /// Kept elastic modes: BENDING,TORSION (e.g. 1,1) or `all`.
        #[arg(long, default_value = "1,1", value_parser = parse_keep)]
        keep: Keep,
        /// Integrator.
        #[arg(long, value_enum, default_value_t = IntegratorArg::Rk4)]
        integrator: IntegratorArg,
        /// Step [s].
        #[arg(long = "dt-s", alias = "dt", default_value_t = 0.01, value_parser = finite, allow_hyphen_values = true)]
        dt_s: f64,
        /// End time [s].
        #[arg(long = "t-end-s", alias = "t-end", default_value_t = 1.06, value_parser = finite, allow_hyphen_values = true)]
        t_end_s: f64,
        /// Modal damping ratio ZETA of every elastic mode (the 2 zeta omega_n term of eq. 4.54).
        #[arg(long, default_value_t = 0.0, value_parser = finite, allow_hyphen_values = true)]
        damping: f64,
        #[command(flatten)]
        io: Io,
    },
    /// Truncation guidance: gyroscopic coupling ranking, groups of strongly coupled modes,
    /// and the error of Campbell frequencies and simulated response vs kept modes.
    Truncation {
        #[command(flatten)]
        mesh: Mesh,
        /// Spin [rad/s], nonzero.
        #[arg(long, default_value_t = 10.0, value_parser = finite, allow_hyphen_values = true)]
        spin: f64,
        /// Campbell frequencies compared (modes 1..=N of the full model).
        #[arg(long, default_value_t = 8, value_parser = clap::value_parser!(u32).range(1..=1000))]
        modes: u32,
        /// Grouping tolerance on the predicted relative frequency shift |epsilon|.
        #[arg(long, default_value_t = 1e-4, value_parser = finite, allow_hyphen_values = true)]
        tolerance: f64,
        /// How the kept set grows: one mode or one group at a time.
        #[arg(long, value_enum, default_value_t = OrderingArg::Frequency)]
        ordering: OrderingArg,
        /// Largest number of kept elastic modes studied.
        #[arg(long, default_value_t = 40, value_parser = clap::value_parser!(u32).range(1..=2000))]
        max_kept: u32,
        /// Study only this kept set, e.g. B1..B7,T1..T6 (B = bending, T = torsion, numbered
        /// as in `fe modes`; ranges and single modes, comma separated).
        #[arg(long, value_parser = parse_kept_set)]
        keep: Option<KeptSet>,
        /// Skip the simulated-response comparison (frequencies only).
        #[arg(long)]
        no_response: bool,
        /// Implicit-midpoint step of the response comparison [s].
        #[arg(long = "dt-s", alias = "dt", default_value_t = 1e-3, value_parser = finite, allow_hyphen_values = true)]
        dt_s: f64,
        /// End time of the response comparison [s].
        #[arg(long = "t-end-s", alias = "t-end", default_value_t = 1.1, value_parser = finite, allow_hyphen_values = true)]
        t_end_s: f64,
        #[command(flatten)]
        io: Io,
    },
    /// Campbell diagram of a discretisation (modal reduction over all frozen modes); the
    /// same output as `gyrobeam campbell`.
    Campbell {
        #[command(flatten)]
        mesh: Mesh,
        /// Spin rate(s) [rad/s]: W, or START:STOP:COUNT (COUNT values, STOP included).
        #[arg(long, value_parser = parse_spin, allow_hyphen_values = true)]
        spin: SpinSpec,
        /// Number of modes (mode 1 is the nutation branch).
        #[arg(long, value_parser = clap::value_parser!(u32).range(1..=gyrobeam::fe::MAX_CAMPBELL_MODES as i64))]
        modes: u32,
        #[command(flatten)]
        io: Io,
    },
}

/// Which discretisation: `--elements N` (consistent) or `--bodies N` (lumped).
#[derive(Args, Debug)]
#[group(required = false, multiple = false)]
pub struct Mesh {
    /// Consistent Hermite elements (at most `gyrobeam::fe::MAX_ELEMENTS`).
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=gyrobeam::fe::MAX_ELEMENTS as i64),
        help = format!("Consistent Hermite elements (at most {}: dense eigensolves of the whole mesh)", gyrobeam::fe::MAX_ELEMENTS))]
    elements: Option<u32>,
    /// Rigid bodies of the thesis' lumped model (default 15 if neither is given; at most
    /// `gyrobeam::fe::MAX_BODIES`).
    #[arg(long, value_parser = clap::value_parser!(u32).range(gyrobeam::fe::MIN_BODIES as i64..=gyrobeam::fe::MAX_BODIES as i64),
        help = format!("Rigid bodies of the thesis' lumped model (default 15 if neither is given; at most {})", gyrobeam::fe::MAX_BODIES))]
    bodies: Option<u32>,
}

/// `--ordering` values of `fe truncation`.
#[derive(Clone, Copy, Debug, ValueEnum, PartialEq, Eq)]
pub enum OrderingArg {
    /// One mode at a time, ascending frozen frequency.
    Frequency,
    /// One group of strongly coupled modes at a time.
    Groups,
}

/// `--integrator` values.
#[derive(Clone, Copy, Debug, ValueEnum, PartialEq, Eq)]
pub enum IntegratorArg {
    /// Fixed-step classical Runge-Kutta (the thesis').
    Rk4,
    /// Implicit midpoint (symplectic, A-stable).
    Midpoint,
}

/// A kept set by elastic mode numbers.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct KeptSet {
    bending: Vec<usize>,
    torsion: Vec<usize>,
}

fn parse_kept_set(s: &str) -> Result<KeptSet, String> {
    let bad = |part: &str| format!("{part:?} is not Bn, Tn, Bn..Bm or Tn..Tm");
    let mut set = KeptSet {
        bending: Vec::new(),
        torsion: Vec::new(),
    };
    for part in s.split(',').map(str::trim) {
        let (first, last) = part.split_once("..").unwrap_or((part, part));
        let family = |t: &str| t.chars().next().map(|c| c.to_ascii_uppercase());
        let number = |t: &str| -> Result<usize, String> {
            t.get(1..)
                .and_then(|n| n.parse().ok())
                .filter(|&n| n >= 1)
                .ok_or_else(|| bad(part))
        };
        let (fa, fb) = (family(first), family(last));
        if fa != fb || !matches!(fa, Some('B' | 'T')) {
            return Err(bad(part));
        }
        let (a, b) = (number(first)?, number(last)?);
        if b < a || b - a > 10_000 {
            return Err(bad(part));
        }
        let list = if fa == Some('B') {
            &mut set.bending
        } else {
            &mut set.torsion
        };
        list.extend(a..=b);
    }
    Ok(set)
}

fn parse_keep(s: &str) -> Result<Keep, String> {
    if s.trim() == "all" {
        return Ok(Keep::ALL);
    }
    let parts: Vec<&str> = s.split(',').collect();
    let bad = || format!("{s:?} is not BENDING,TORSION (two counts) or `all`");
    if parts.len() != 2 {
        return Err(bad());
    }
    let b = parts[0].trim().parse().map_err(|_| bad())?;
    let t = parts[1].trim().parse().map_err(|_| bad())?;
    Ok(Keep {
        bending: b,
        torsion: t,
    })
}

/// The flag a library argument name stands for.
fn flag(name: &str) -> String {
    match name {
        "dt_s" | "dt" => "--dt-s".into(),
        "t_end_s" | "t_end" => "--t-end-s".into(),
        "spin" | "spin_rad_s" => "--spin".into(),
        other => format!("--{}", other.replace('_', "-")),
    }
}

/// An FE error as one line naming the flag where there is one.
pub(crate) fn fe_failure(e: FeError) -> Failure {
    Failure(match e {
        FeError::InvalidArgument {
            name,
            value,
            requirement,
        } if !name.contains(' ') => format!(
            "{} must be {requirement}, got {}",
            flag(name),
            compact(value)
        ),
        FeError::StepTooLong { dt_s, t_end_s } => format!(
            "--dt-s {} must not exceed --t-end-s {} (no step would be taken)",
            compact(dt_s),
            compact(t_end_s)
        ),
        FeError::TooManySteps {
            dt_s,
            t_end_s,
            max_steps,
        } => format!(
            "--dt-s {dt_s:e} is too small: --t-end-s {} would take more than {max_steps:e} steps",
            compact(t_end_s)
        ),
        e @ FeError::TooManyModes { .. } => format!("--{e}"),
        e @ FeError::DampingTooLarge { .. } => {
            format!("--damping: {e}; use a smaller --dt-s or a smaller --damping")
        }
        e @ FeError::Diverged { .. } => {
            format!("--dt-s: {e}; use a smaller --dt-s or --integrator midpoint")
        }
        other => other.to_string(),
    })
}

pub(crate) fn structural(
    model: &gyrobeam::pde::Model,
    mesh: &Mesh,
) -> Result<StructuralModel, Failure> {
    match (mesh.elements, mesh.bodies) {
        (Some(e), _) => consistent_model(model, e as usize),
        (None, b) => lumped_model(model, b.unwrap_or(15) as usize),
    }
    .map_err(fe_failure)
}

/// Runs `gyrobeam fe ...`.
pub fn run_fe(cmd: FeCommand) -> Result<(), Failure> {
    match cmd {
        FeCommand::Modes { mesh, io } => {
            let model = load_model(&io.config)?;
            let s = structural(&model, &mesh)?;
            let fm = FrozenModes::new(&s).map_err(fe_failure)?;
            let out = ModesOut {
                discretisation: s.discretisation,
                bending_hz: fm.bending.elastic_frequencies_hz(),
                torsion_hz: fm.torsion.elastic_frequencies_hz(),
                system_inertia_kg_m2: fm.system_inertia_kg_m2,
                mode_shape_constraint_residual: fm.mode_shape_constraint_residual(&s),
            };
            emit(&io.output.out, &cli_fe_text::modes(&out, io.output.format))
        }
        FeCommand::Simulate {
            bodies,
            spin,
            keep,
            integrator,
            dt_s,
            t_end_s,
            damping,
            io,
        } => {
            no_csv(io.output.format, "fe simulate")?;
            let opts = ExperimentOptions::default()
                .spin_rad_s(spin)
                .keep(keep)
                .integrator(match integrator {
                    IntegratorArg::Rk4 => Integrator::Rk4,
                    IntegratorArg::Midpoint => Integrator::ImplicitMidpoint,
                })
                .dt_s(dt_s)
                .t_end_s(t_end_s)
                .damping_ratio(damping);
            opts.check().map_err(fe_failure)?;
            let model = load_model(&io.config)?;
            let s = lumped_model(&model, bodies as usize).map_err(fe_failure)?;
            let r = run_experiment(&s, &opts).map_err(|e| match e {
                e @ (FeError::InvalidArgument { .. }
                | FeError::DampingTooLarge { .. }
                | FeError::Diverged { .. }) => fe_failure(e),
                other => Failure(format!("simulate: {other}")),
            })?;
            emit(&io.output.out, &cli_fe_text::simulate(&r, io.output.format))
        }
        FeCommand::Truncation {
            mesh,
            spin,
            modes,
            tolerance,
            ordering,
            max_kept,
            keep,
            no_response,
            dt_s,
            t_end_s,
            io,
        } => {
            no_csv(io.output.format, "fe truncation")?;
            let model = load_model(&io.config)?;
            let s = structural(&model, &mesh)?;
            let opts = StudyOptions::default()
                .spin_rad_s(spin)
                .target_modes(modes as usize)
                .ordering(match ordering {
                    OrderingArg::Frequency => Ordering::Frequency,
                    OrderingArg::Groups => Ordering::Groups,
                })
                .tolerance(tolerance)
                .max_kept(max_kept as usize)
                .response(
                    (!no_response)
                        .then_some(ResponseOptions::default().dt_s(dt_s).t_end_s(t_end_s)),
                );
            let r = match &keep {
                Some(k) => study_kept_set(&s, &opts, &k.bending, &k.torsion),
                None => study(&s, &opts),
            }
            .map_err(|e| match e {
                FeError::InvalidArgument { name, value, .. } if name.ends_with("mode number") => {
                    Failure(format!(
                        "--keep: {name} {value} is not an elastic mode of this discretisation (see `gyrobeam fe modes`)"
                    ))
                }
                e @ (FeError::InvalidArgument { .. }
                | FeError::TooManyModes { .. }
                | FeError::StepTooLong { .. }
                | FeError::TooManySteps { .. }) => fe_failure(e),
                other => Failure(format!("truncation: {other}")),
            })?;
            emit(
                &io.output.out,
                &cli_fe_text::truncation(&r, io.output.format),
            )
        }
        FeCommand::Campbell {
            mesh,
            spin,
            modes,
            io,
        } => {
            let model = load_model(&io.config)?;
            let s = structural(&model, &mesh)?;
            let report =
                gyrobeam::fe::campbell(&s, spin.values(), modes as usize).map_err(fe_failure)?;
            emit(
                &io.output.out,
                &crate::cli_campbell::campbell_text(&report, io.output.format),
            )
        }
    }
}
