//! `gyrobeam hybrid`: hub + cantilevered appendage in hybrid coordinates with assumed
//! modes (thesis appendix D), optionally against the finite-element model.

use clap::{Args, ValueEnum};
use gyrobeam_hybrid::{AssumedModesModel, FeModel, HubAppendage, MassModel, TorqueProfile};
use serde_json::json;

use crate::cli_args::{finite, history_csv, positive};
use crate::cli_campbell::unsigned_zero as z;
use crate::{emit, Failure, Format, Output};

/// The most elements of `--fe-elements` (a dense eigensolve of the whole mesh; 500 elements
/// take well under a second).
pub(crate) const MAX_FE_ELEMENTS: u32 = 500;

#[derive(Clone, Copy, Debug, ValueEnum, PartialEq, Eq)]
pub(crate) enum ProfileArg {
    /// T0 on [0, duration), then zero.
    Pulse,
    /// T0 from t = 0 on.
    Step,
    /// +T0 on [0, duration), -T0 on [duration, 2 duration), then zero (rest-to-rest slew).
    BangBang,
}

/// Hub attitude and appendage tip under a hub torque.
#[derive(Args, Debug)]
pub(crate) struct HybridArgs {
    /// System file (JSON: hub.mass_kg, hub.inertia_kg_m2, hub.attachment_radius_m,
    /// appendage.length_m, appendage.mass_per_length_kg_m, appendage.ei_n_m2); the
    /// documented default hub + thesis beam if absent.
    #[arg(long)]
    config: Option<String>,
    /// Number of assumed (cantilever) modes.
    #[arg(long, default_value_t = 8, value_parser = clap::value_parser!(u32).range(1..=200))]
    modes: u32,
    /// Torque history on the hub.
    #[arg(long, value_enum)]
    torque_profile: ProfileArg,
    /// Torque amplitude T0 [N m].
    #[arg(long, default_value_t = 10.0, value_parser = finite, allow_hyphen_values = true)]
    torque_n_m: f64,
    /// Pulse length (bang-bang: each half) [s].
    #[arg(long, default_value_t = 1.0, value_parser = positive, allow_hyphen_values = true)]
    duration_s: f64,
    /// End of the histories [s].
    #[arg(long, default_value_t = 10.0, value_parser = positive, allow_hyphen_values = true)]
    t_end_s: f64,
    /// Number of output times, 0 to t_end.
    #[arg(long, default_value_t = 101, value_parser = clap::value_parser!(u32).range(2..=1_000_000))]
    samples: u32,
    /// Also report the free-free frequencies of the consistent FE model with this many
    /// elements (at most [`MAX_FE_ELEMENTS`]).
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=MAX_FE_ELEMENTS as i64),
        help = format!("Also report the free-free frequencies of the consistent FE model with this many elements (at most {MAX_FE_ELEMENTS})"))]
    fe_elements: Option<u32>,
    #[command(flatten)]
    output: Output,
}

pub(crate) fn run(a: HybridArgs) -> Result<(), Failure> {
    let sys = match &a.config {
        None => HubAppendage::default_system(),
        Some(path) => {
            let text = std::fs::read_to_string(path)
                .map_err(|e| Failure(format!("--config {path}: {e}")))?;
            HubAppendage::from_json_str(&text)
                .map_err(|e| Failure(format!("--config {path}: {e}")))?
        }
    };
    let torque = match a.torque_profile {
        ProfileArg::Pulse => TorqueProfile::pulse(a.torque_n_m, a.duration_s),
        ProfileArg::Step => TorqueProfile::step(a.torque_n_m),
        ProfileArg::BangBang => TorqueProfile::bang_bang(a.torque_n_m, a.duration_s),
    }
    .map_err(|e| Failure(format!("--torque-profile: {e}")))?;
    let am = AssumedModesModel::new(&sys, a.modes as usize)?;
    am.check_horizon(&torque, a.t_end_s).map_err(|e| {
        let flag = if e.to_string().starts_with("t_end_s") {
            "--t-end-s"
        } else {
            "--torque-n-m"
        };
        Failure(format!("{flag}: {e}"))
    })?;
    let freq = am.matrices.free_free_frequencies_hz()?;
    let fe_freq = match a.fe_elements {
        None => None,
        Some(n) => Some(
            FeModel::new(&sys, n as usize, MassModel::Consistent)?.free_free_frequencies_hz()?,
        ),
    };
    let n = a.samples as usize;
    let t: Vec<f64> = (0..n)
        .map(|i| a.t_end_s * i as f64 / (n - 1) as f64)
        .collect();
    let h = am.histories(&torque, &t);
    let x = &am.matrices;
    let text = match a.output.format {
        Format::Json => {
            let v = json!({
                "system": sys, "modes": a.modes, "torque_profile": torque,
                "total_mass_kg": x.total_mass_kg, "inertia_star_kg_m2": x.inertia_star_kg_m2,
                "root_from_centre_of_mass_m": sys.root_from_centre_m(),
                "x1": x.x1.as_slice(), "x3": x.x3.as_slice(), "delta": x.delta.as_slice(),
                "free_free_frequency_hz": freq,
                "fe_elements": a.fe_elements, "fe_free_free_frequency_hz": fe_freq,
                "histories": h,
            });
            format!("{v}\n")
        }
        Format::Csv => history_csv(
            "t_s,torque_n_m,hub_angle_rad,hub_rate_rad_s,tip_deflection_m,root_moment_n_m,angular_momentum_n_m_s",
            &[&h.t_s, &h.torque_n_m],
            &[&h.hub_angle_rad, &h.hub_rate_rad_s, &h.tip_deflection_m, &h.root_moment_n_m, &h.angular_momentum_n_m_s],
        ),
        Format::Table => {
            let mut s = format!(
                "hub + appendage, {} assumed modes: M = {:.4} kg, I* = {:.6e} kg m^2, root at {:.6} m from the centre of mass\n",
                a.modes, x.total_mass_kg, x.inertia_star_kg_m2, sys.root_from_centre_m()
            );
            s.push_str("free-free frequencies [Hz]:");
            for f in freq.iter().take(6) {
                s.push_str(&format!(" {f:.6}"));
            }
            s.push('\n');
            if let (Some(ne), Some(ff)) = (a.fe_elements, &fe_freq) {
                s.push_str(&format!("FE ({ne} elements)       :"));
                for f in ff.iter().take(6.min(freq.len())) {
                    s.push_str(&format!(" {f:.6}"));
                }
                s.push('\n');
            }
            s.push_str(&format!(
                "{:>9} {:>10} {:>14} {:>14} {:>14} {:>14} {:>14}\n",
                "t [s]",
                "T [N m]",
                "theta [rad]",
                "rate [rad/s]",
                "tip w [m]",
                "root M [N m]",
                "H [N m s]"
            ));
            for k in 0..n {
                s.push_str(&format!(
                    "{:>9.4} {:>10.4} {:>14.6e} {:>14.6e} {:>14.6e} {:>14.6e} {:>14.6e}\n",
                    z(h.t_s[k]),
                    z(h.torque_n_m[k]),
                    z(h.hub_angle_rad[k]),
                    z(h.hub_rate_rad_s[k]),
                    z(h.tip_deflection_m[k]),
                    z(h.root_moment_n_m[k]),
                    z(h.angular_momentum_n_m_s[k])
                ));
            }
            s
        }
    };
    emit(&a.output.out, &text)
}
