//! `gyrobeam outofplane`: out-of-plane bending under rotor acceleration (section 5.3).

use clap::{Args, ValueEnum};
use gyrobeam_outofplane::correction::{Correction, ShapeKind};
use gyrobeam_outofplane::profile::SpinProfile;
use gyrobeam_outofplane::response::{ModelKind, OutOfPlane};
use serde_json::json;

use crate::cli_args::{finite, history_csv, positive};
use crate::cli_campbell::unsigned_zero as z;
use crate::{emit, load_model, Failure, Format, Output};

/// The most modal evaluations (`--samples` x `--modes`) of one `outofplane` run: at 10^7 the
/// run took more than 10 s of CPU under load, at 2 x 10^6 about 1.5 s.
pub(crate) const MAX_OUTOFPLANE_EVALUATIONS: usize = 2_000_000;

/// The most deformational modes (`--modes`) of one `outofplane` run: the setup grows
/// faster than linearly with the modes (1000 modes took 1.5 s of CPU under load, 5000 more
/// than 13.6 s).
pub(crate) const MAX_OUTOFPLANE_MODES: usize = 1500;

#[derive(Clone, Debug, PartialEq)]
pub(crate) enum ProfileArg {
    Step,
    Ramp,
    Sine,
    File(String),
}

fn parse_profile(s: &str) -> Result<ProfileArg, String> {
    Ok(match s {
        "step" => ProfileArg::Step,
        "ramp" => ProfileArg::Ramp,
        "sine" => ProfileArg::Sine,
        "" => return Err("expected step, ramp, sine or a CSV file".into()),
        f => ProfileArg::File(f.to_string()),
    })
}

#[derive(Clone, Copy, Debug, ValueEnum, PartialEq, Eq)]
pub(crate) enum ModelArg {
    /// Eqs. 5.28-5.29: uniform beam (mass m + M_R/L), tip moment only.
    Simplified,
    /// Eq. 5.27: tip mass and tip spin-axis inertia.
    Full,
}

#[derive(Clone, Copy, Debug, ValueEnum, PartialEq, Eq)]
pub(crate) enum SShape {
    /// No S term (plain modal sum).
    None,
    /// Eq. 5.31, S = z^2/2EI on [L - eps, L].
    Thesis,
    /// S = (z - L + eps)^2/2EI on [L - eps, L].
    Quadratic,
    /// S'' = smoothstep over [L - eps, L] (eps = L: mode acceleration).
    Smoothstep,
}

/// Out-of-plane bending histories under a rotor spin-rate change.
#[derive(Args, Debug)]
pub(crate) struct OutofplaneArgs {
    /// Model file (JSON); the thesis' model if absent.
    #[arg(long)]
    config: Option<String>,
    /// Spin-rate history: step, ramp, sine, or a CSV file of `t_s,spin_rad_s`.
    #[arg(long, value_parser = parse_profile)]
    profile: ProfileArg,
    /// Step: spin acceleration [rad/s^2].
    #[arg(long = "accel-rad-s2", alias = "accel", default_value_t = 1.0, value_parser = finite, allow_hyphen_values = true)]
    accel: f64,
    /// Ramp: initial spin [rad/s].
    #[arg(long, default_value_t = 0.0, value_parser = finite, allow_hyphen_values = true)]
    from: f64,
    /// Ramp: final spin [rad/s].
    #[arg(long, default_value_t = 100.0, value_parser = finite, allow_hyphen_values = true)]
    to: f64,
    /// Ramp: spin-up time [s].
    #[arg(long = "duration-s", alias = "duration", default_value_t = 2.0, value_parser = positive, allow_hyphen_values = true)]
    duration: f64,
    /// Sine: mean spin [rad/s].
    #[arg(long, default_value_t = 100.0, value_parser = finite, allow_hyphen_values = true)]
    mean: f64,
    /// Sine: amplitude [rad/s].
    #[arg(long, default_value_t = 10.0, value_parser = finite, allow_hyphen_values = true)]
    amplitude: f64,
    /// Sine: frequency [Hz].
    #[arg(long, default_value_t = 0.1, value_parser = positive, allow_hyphen_values = true)]
    frequency_hz: f64,
    /// End of the histories [s].
    #[arg(long = "t-end-s", alias = "t-end", default_value_t = 10.0, value_parser = positive, allow_hyphen_values = true)]
    t_end: f64,
    /// Number of output times, 0 to t_end.
    #[arg(long, default_value_t = 101, value_parser = clap::value_parser!(u32).range(2..=1_000_000))]
    samples: u32,
    /// Which model.
    #[arg(long, value_enum, default_value_t = ModelArg::Full)]
    model: ModelArg,
    /// Number of deformational modes (at most [`MAX_OUTOFPLANE_MODES`]).
    #[arg(long, default_value_t = 20, value_parser = clap::value_parser!(u32).range(1..=MAX_OUTOFPLANE_MODES as i64),
        help = format!("Number of deformational modes (at most {MAX_OUTOFPLANE_MODES})"))]
    modes: u32,
    /// The homogenising S of eq. 5.30 (simplified model only).
    #[arg(long, value_enum, default_value_t = SShape::None)]
    s_shape: SShape,
    /// Width epsilon of S [m] (default: L for smoothstep, L/10 otherwise).
    #[arg(long = "epsilon-m", alias = "epsilon", value_parser = positive, allow_hyphen_values = true)]
    epsilon: Option<f64>,
    /// Times [s] at which to output shapes, comma separated.
    #[arg(long = "shape-times-s", alias = "shape-times", value_delimiter = ',', value_parser = finite)]
    shape_times: Vec<f64>,
    /// Stations per shape.
    #[arg(long, default_value_t = 21, value_parser = clap::value_parser!(u32).range(2..=100_000))]
    points: u32,
    #[command(flatten)]
    output: Output,
}

pub(crate) fn run(a: OutofplaneArgs) -> Result<(), Failure> {
    let model = load_model(&a.config)?;
    let l = model.beam().length_m;
    let profile = match &a.profile {
        ProfileArg::Step => {
            SpinProfile::step(0.0, a.accel).map_err(|e| Failure(format!("--profile: {e}")))?
        }
        ProfileArg::Ramp => SpinProfile::ramp(a.from, a.to, a.duration)
            .map_err(|e| Failure(format!("--profile: {e}")))?,
        ProfileArg::Sine => SpinProfile::sine(a.mean, a.amplitude, a.frequency_hz, a.t_end, 64)
            .map_err(|e| Failure(format!("--profile: {e}")))?,
        ProfileArg::File(f) => {
            let text =
                std::fs::read_to_string(f).map_err(|e| Failure(format!("--profile {f}: {e}")))?;
            SpinProfile::from_csv(&text).map_err(|e| Failure(format!("--profile {f}: {e}")))?
        }
    };
    let kind = match a.model {
        ModelArg::Simplified => ModelKind::Simplified,
        ModelArg::Full => ModelKind::Full,
    };
    let shape = match a.s_shape {
        SShape::None => None,
        SShape::Thesis => Some(ShapeKind::Thesis),
        SShape::Quadratic => Some(ShapeKind::Quadratic),
        SShape::Smoothstep => Some(ShapeKind::Smoothstep),
    };
    if shape.is_some() && kind == ModelKind::Full {
        return Err(Failure("--s-shape needs --model simplified".into()));
    }
    let correction = match shape {
        None => None,
        Some(k) => {
            let eps = a.epsilon.unwrap_or(if k == ShapeKind::Smoothstep {
                l
            } else {
                0.1 * l
            });
            Some(Correction::new(k, eps, l).map_err(|e| Failure(format!("--epsilon-m: {e}")))?)
        }
    };
    // Each output time sums every mode: refuse a product that would run for minutes.
    const MAX_SAMPLE_MODES: usize = MAX_OUTOFPLANE_EVALUATIONS;
    if a.samples as usize * a.modes as usize > MAX_SAMPLE_MODES {
        return Err(Failure(format!(
            "--samples {} x --modes {} exceeds the limit of {MAX_SAMPLE_MODES} modal evaluations",
            a.samples, a.modes
        )));
    }
    let problem = OutOfPlane::new(&model, kind, a.modes as usize, correction)?;
    problem
        .check_horizon(&profile, a.t_end)
        .map_err(|e| Failure(format!("--t-end: {e}")))?;
    let n = a.samples as usize;
    let t: Vec<f64> = (0..n)
        .map(|i| a.t_end * i as f64 / (n - 1) as f64)
        .collect();
    let h = problem.histories(&profile, &t);
    let shapes: Vec<_> = a
        .shape_times
        .iter()
        .map(|&ts| problem.shape(&profile, ts, a.points as usize))
        .collect();
    let is = model.rotor().spin_inertia_kg_m2;
    let j = problem.beam.moment_about_centre_kg_m2() + problem.beam.tip_inertia_kg_m2;
    let d_omega = profile.rate(a.t_end) - profile.initial_rad_s;
    let expected = -is * d_omega / j;
    let text = match a.output.format {
        Format::Json => {
            let v = json!({
                "model": kind, "profile": profile, "modes": a.modes,
                "s_shape": correction,
                "t_s": h.t_s, "spin_rad_s": h.spin_rad_s,
                "tip_deflection_m": h.tip_deflection_m, "tip_rotation_rad": h.tip_rotation_rad,
                "structure_rotation_rad": h.structure_rotation_rad,
                "structure_rate_rad_s": h.structure_rate_rad_s,
                "angular_momentum_kg_m2_s": h.angular_momentum_kg_m2_s,
                "expected_structure_rate_at_t_end_rad_s": expected,
                "shapes": shapes,
            });
            format!("{v}\n")
        }
        Format::Csv => history_csv(
            "t_s,spin_rad_s,tip_deflection_m,tip_rotation_rad,structure_rotation_rad,structure_rate_rad_s,angular_momentum_kg_m2_s",
            &[&h.t_s, &h.spin_rad_s],
            &[&h.tip_deflection_m, &h.tip_rotation_rad, &h.structure_rotation_rad, &h.structure_rate_rad_s, &h.angular_momentum_kg_m2_s],
        ),
        Format::Table => {
            let mut s = format!(
                "{kind:?} model, {} deformational modes; structure rate at t_end {:.6e} rad/s (expected -I_S dOmega/(J + tip inertia) = {:.6e}; simplified: no tip inertia)\n",
                a.modes, h.structure_rate_rad_s[n - 1], expected
            );
            s.push_str(&format!(
                "{:>9} {:>12} {:>14} {:>14} {:>14} {:>16}\n",
                "t [s]",
                "spin [rad/s]",
                "tip defl [m]",
                "tip rot [rad]",
                "struct [rad]",
                "H [kg m^2/s]"
            ));
            for k in 0..n {
                s.push_str(&format!(
                    "{:>9.4} {:>12.4} {:>14.6e} {:>14.6e} {:>14.6e} {:>16.9e}\n",
                    z(h.t_s[k]),
                    z(h.spin_rad_s[k]),
                    z(h.tip_deflection_m[k]),
                    z(h.tip_rotation_rad[k]),
                    z(h.structure_rotation_rad[k]),
                    z(h.angular_momentum_kg_m2_s[k])
                ));
            }
            for sh in &shapes {
                s.push_str(&format!(
                    "\nshape at t = {} s\n{:>9} {:>14} {:>14}\n",
                    sh.t_s, "z [m]", "u2 [m]", "elastic [m]"
                ));
                for i in 0..sh.z_m.len() {
                    s.push_str(&format!(
                        "{:>9.4} {:>14.6e} {:>14.6e}\n",
                        z(sh.z_m[i]),
                        sh.deflection_m[i],
                        sh.elastic_m[i]
                    ));
                }
            }
            s
        }
    };
    emit(&a.output.out, &text)
}
