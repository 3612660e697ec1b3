//! `gyrobeam frf | jitter | statespace | critical-speeds | complex-modes`: forced response of
//! the thesis beam's FE model or of a structure model file (`gyrobeam_response`). Parses and
//! prints only.

use clap::{Args, Subcommand, ValueEnum};
use gyrobeam::campbell::SpinSpec;
use gyrobeam_response::critical::check_orders;
use gyrobeam_response::frf::{check_ascending, input_load, log_grid};
use gyrobeam_response::{
    closed_form_critical_speeds, frequency_response, frf_peaks, jitter_sweep,
    modal_critical_speeds, request, state_space, FrfMethod, LinearGyroscopicSystem, ModalModel,
    StateModel, WheelDisturbance, WheelHarmonic,
};

mod model;
use gyrobeam_response::limits::*;
use model::*;

/// Output format.
#[derive(Clone, Copy, Debug, ValueEnum, PartialEq, Eq)]
pub enum Format {
    /// Aligned text.
    Table,
    /// JSON.
    Json,
    /// Comma-separated values (not `statespace`).
    Csv,
}

/// The model and damping every response command takes.
#[derive(Args, Debug)]
pub struct ModelArgs {
    /// Model file: a beam model (see `gyrobeam model --default`) or a structure model (see
    /// `gyrobeam model --example l-frame`); the thesis' beam if absent.
    #[arg(long)]
    config: Option<String>,
    /// Beam models: consistent Hermite elements of the FE model.
    #[arg(long, default_value_t = 20, value_parser = clap::value_parser!(u32).range(1..=MAX_RESPONSE_ELEMENTS as i64),
        help = format!("Beam models: consistent Hermite elements of the FE model (at most {MAX_RESPONSE_ELEMENTS})"))]
    elements: u32,
    /// Elastic modes kept, at most the model's (beam: all if absent; structure: 60, or all
    /// if fewer, if absent); the rest enter as a static correction.
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=gyrobeam_structure::MAX_KEEP as i64))]
    modes: Option<u32>,
    /// Structure models: the rotor whose speed --spin sets (default the first); the others
    /// keep their file speeds.
    #[arg(long)]
    rotor: Option<String>,
    /// Modal damping ratio of every elastic mode, in [0, 1) (default 0, or the model
    /// file's `damping`; any damping flag replaces the file's damping).
    #[arg(long, allow_hyphen_values = true)]
    damping: Option<f64>,
    /// Rayleigh mass coefficient alpha [1/s] (D = alpha M + beta K).
    #[arg(long, allow_hyphen_values = true)]
    rayleigh_alpha: Option<f64>,
    /// Rayleigh stiffness coefficient beta [s].
    #[arg(long, allow_hyphen_values = true)]
    rayleigh_beta: Option<f64>,
    /// A line of sight NAME=OUTPUT:WEIGHT,OUTPUT:WEIGHT (outputs `node.kind`, e.g. tip.ry).
    #[arg(long = "los")]
    los: Vec<String>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    format: Format,
    /// Write to this file instead of standard output.
    #[arg(long)]
    out: Option<String>,
}

/// The wheel disturbance (Masterson-Miller).
#[derive(Args, Debug)]
pub struct DisturbanceArgs {
    /// Static imbalance [kg m] (order-1 radial force U_s Omega^2).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    static_imbalance: f64,
    /// Dynamic imbalance [kg m^2] (order-1 radial torque U_d Omega^2).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    dynamic_imbalance: f64,
    /// A harmonic ORDER:RADIAL_FORCE:RADIAL_TORQUE:AXIAL_FORCE (coefficients per (rad/s)^2).
    #[arg(long = "harmonic", allow_hyphen_values = true)]
    harmonics: Vec<String>,
}

/// The response commands.
#[derive(Subcommand, Debug)]
pub enum ResponseCommand {
    /// Frequency response (transfer functions) at one wheel speed.
    Frf {
        #[command(flatten)]
        model: ModelArgs,
        /// Wheel speed [rad/s] of the --rotor rotor; structure models without --spin: every
        /// rotor and CMG at its file speed. Required for the beam model.
        #[arg(long, allow_hyphen_values = true)]
        spin: Option<f64>,
        /// Inputs: ROTOR.radial_force|radial_torque|axial_force|motor_torque, NODE.fx..tz.
        #[arg(long, value_delimiter = ',', required = true)]
        input: Vec<String>,
        /// Outputs: NODE.ux|ry|rz (the model's dofs) or a --los name.
        #[arg(long, value_delimiter = ',', required = true)]
        output: Vec<String>,
        /// Frequencies [Hz]: START:STOP:COUNT (log spacing) or one value.
        #[arg(long, default_value = "0.01:100:2000")]
        freq: String,
        /// Direct solve of the full damped system instead of modal superposition.
        #[arg(long)]
        direct: bool,
    },
    /// Steady-state harmonic response against wheel speed.
    Jitter {
        #[command(flatten)]
        model: ModelArgs,
        #[command(flatten)]
        disturbance: DisturbanceArgs,
        /// Wheel speeds [rad/s] of the --rotor rotor: W or START:STOP:COUNT; structure
        /// models without --spin: every rotor and CMG at its file speed (one speed).
        /// Required for the beam model.
        #[arg(long, allow_hyphen_values = true)]
        spin: Option<String>,
        /// Outputs (as for frf).
        #[arg(long, value_delimiter = ',', required = true)]
        output: Vec<String>,
    },
    /// State-space model A, B, C, D (modal coordinates plus rigid frame coordinates).
    Statespace {
        #[command(flatten)]
        model: ModelArgs,
        /// Wheel speed [rad/s] of the --rotor rotor; structure models without --spin: every
        /// rotor and CMG at its file speed. Required for the beam model.
        #[arg(long, allow_hyphen_values = true)]
        spin: Option<f64>,
        /// Inputs (as for frf).
        #[arg(long, value_delimiter = ',', required = true)]
        inputs: Vec<String>,
        /// Outputs (as for frf).
        #[arg(long, value_delimiter = ',', required = true)]
        outputs: Vec<String>,
        /// Also write a NumPy .npz archive here.
        #[arg(long)]
        npz: Option<String>,
    },
    /// Critical wheel speeds: crossings of the Campbell branches with order lines.
    CriticalSpeeds {
        #[command(flatten)]
        model: ModelArgs,
        /// Scan grid [rad/s]: START:STOP:COUNT (roots polished between grid points).
        #[arg(long, allow_hyphen_values = true)]
        spin: String,
        /// Orders h (fractional allowed), comma separated.
        #[arg(
            long,
            value_delimiter = ',',
            allow_hyphen_values = true,
            default_value = "1"
        )]
        orders: Vec<f64>,
        /// Branches searched.
        #[arg(long, default_value_t = 6, value_parser = parse_branches,
            help = format!("Branches searched (at most {})", gyrobeam::campbell::MAX_MODES))]
        branches: usize,
        /// Branches from the FE model instead of the closed form.
        #[arg(long)]
        fe: bool,
    },
    /// Damped complex modes and the stability check at one wheel speed.
    ComplexModes {
        #[command(flatten)]
        model: ModelArgs,
        /// Wheel speed [rad/s] of the --rotor rotor; structure models without --spin: every
        /// rotor and CMG at its file speed. Required for the beam model.
        #[arg(long, allow_hyphen_values = true)]
        spin: Option<f64>,
    },
}

/// Writes through the command line's one output path: no NaN or infinity as a success,
/// and a failed write to stdout or `--out` named (exit 1).
fn emit(out: &Option<String>, text: &str) -> Result<(), String> {
    crate::emit(out, text).map_err(|f| f.0)
}

/// The largest speed magnitude of a list.
fn top(speeds: &[f64]) -> f64 {
    speeds.iter().fold(0.0f64, |a, w| a.max(w.abs()))
}

/// A library error's one line as the command line shows it (its parameter as a flag).
pub(crate) fn cli_text<E: std::fmt::Display + 'static>(e: E) -> String {
    crate::Failure::from(e).0
}

fn json<T: serde::Serialize>(v: &T) -> String {
    crate::cli_io::json_text(v, true)
}

fn speeds(text: &str) -> Result<Vec<f64>, String> {
    SpinSpec::parse(text)
        .map(|s| s.values().to_vec())
        .map_err(|e| format!("--spin: {e}"))
}

/// Runs one response command.
pub fn run(cmd: ResponseCommand) -> Result<(), String> {
    match cmd {
        ResponseCommand::Frf {
            model,
            spin,
            input,
            output,
            freq,
            direct,
        } => frf(model, spin, input, output, freq, direct),
        ResponseCommand::Jitter {
            model,
            disturbance,
            spin,
            output,
        } => jitter(model, disturbance, spin, output),
        ResponseCommand::Statespace {
            model,
            spin,
            inputs,
            outputs,
            npz,
        } => statespace(model, spin, inputs, outputs, npz),
        ResponseCommand::CriticalSpeeds {
            model,
            spin,
            orders,
            branches,
            fe,
        } => critical_speeds(model, spin, orders, branches, fe),
        ResponseCommand::ComplexModes { model, spin } => complex_modes(model, spin),
    }
}

/// `gyrobeam frf`.
fn frf(
    model: ModelArgs,
    spin: Option<f64>,
    input: Vec<String>,
    output: Vec<String>,
    freq: String,
    direct: bool,
) -> Result<(), String> {
    check_grid("--freq", &freq).map_err(cli_text)?;
    let (built, spin) = build_at(&model, spin, direct)?;
    let modal = &built.modal;
    check_names(&modal.system, &input, &output, "--input", "--output")?;
    let f = log_grid("--freq", &freq).map_err(cli_text)?;
    check_ascending("--freq", &f).map_err(cli_text)?;
    request::check_frf(modal, f.len(), input.len(), output.len(), direct).map_err(cli_text)?;
    let method = if direct {
        FrfMethod::Direct
    } else {
        FrfMethod::Modal
    };
    let r = frequency_response(modal, &built.spins(spin), &input, &output, &f, method)
        .map_err(cli_text)?;
    let mut rows = Vec::new();
    for (i, o) in output.iter().enumerate() {
        for (j, n) in input.iter().enumerate() {
            for (k, hz) in f.iter().enumerate() {
                let z = r.values[i][j][k];
                rows.push((
                    o.clone(),
                    n.clone(),
                    *hz,
                    z.norm(),
                    z.arg().to_degrees(),
                    z.re,
                    z.im,
                ));
            }
        }
    }
    let text = match model.format {
        Format::Json => {
            let mut v = serde_json::json!({
                "spin_rad_s": spin,
                "method": if direct { "direct" } else { "modal" },
                "rows": rows.iter().map(|r| serde_json::json!({
                    "output": r.0, "input": r.1, "frequency_hz": r.2,
                    "magnitude": r.3, "phase_deg": r.4, "re": r.5, "im": r.6})).collect::<Vec<_>>(),
            });
            if !direct {
                // The peaks of |H| on the band, located between the grid points.
                let band = (f[0], f[f.len() - 1]);
                let peaks = frf_peaks(
                    modal,
                    &built.spins(spin),
                    &input,
                    &output,
                    band,
                    true,
                    Some(&r),
                )
                .map_err(cli_text)?;
                // An undamped resonance has no finite peak: it is not listed (the
                // grid's values stay finite; give damping to locate its height).
                let peaks: Vec<_> = peaks
                    .into_iter()
                    .filter(|p| p.magnitude.is_finite())
                    .collect();
                v["peaks"] = serde_json::json!(peaks);
            }
            json(&v)
        }
        Format::Csv => {
            let mut s = String::from("output,input,frequency_hz,magnitude,phase_deg,re,im\n");
            for r in &rows {
                s += &format!(
                    "{},{},{:e},{:e},{:.6},{:e},{:e}\n",
                    r.0, r.1, r.2, r.3, r.4, r.5, r.6
                );
            }
            s
        }
        Format::Table => {
            let mut s = format!(
                "{:<14} {:<22} {:>12} {:>13} {:>10}\n",
                "output", "input", "f [Hz]", "|H|", "phase [deg]"
            );
            for r in &rows {
                s += &format!(
                    "{:<14} {:<22} {:>12.6} {:>13.6e} {:>10.3}\n",
                    r.0, r.1, r.2, r.3, r.4
                );
            }
            s
        }
    };
    emit(&model.out, &text)
}

/// `gyrobeam jitter`.
fn jitter(
    model: ModelArgs,
    disturbance: DisturbanceArgs,
    spin: Option<String>,
    output: Vec<String>,
) -> Result<(), String> {
    let sp = match &spin {
        Some(spin) => {
            check_grid("--spin", spin).map_err(cli_text)?;
            speeds(spin)?
        }
        None => Vec::new(),
    };
    let built = build(&model, sp.first().copied().unwrap_or(0.0), top(&sp), false)?;
    let sp = if sp.is_empty() {
        vec![built.speed(None)?]
    } else {
        sp
    };
    let modal = &built.modal;
    check_names(&modal.system, &[], &output, "--output", "--output")?;
    let mut harmonics = Vec::new();
    for (k, h) in disturbance.harmonics.iter().enumerate() {
        let v: Vec<f64> = h
            .split(':')
            .map(|x| x.trim().parse::<f64>())
            .collect::<Result<_, _>>()
            .map_err(|_| {
                format!("--harmonic[{k}]: expected ORDER:RADIAL_FORCE:RADIAL_TORQUE:AXIAL_FORCE")
            })?;
        if v.len() != 4 {
            return Err(format!(
                "--harmonic[{k}]: expected 4 numbers, got {}",
                v.len()
            ));
        }
        check(&format!("--harmonic[{k}] order"), v[0], v[0] > 0.0, "> 0")?;
        for (name, x) in [
            ("radial force", v[1]),
            ("radial torque", v[2]),
            ("axial force", v[3]),
        ] {
            check(&format!("--harmonic[{k}] {name}"), x, true, "finite")?;
        }
        harmonics.push(WheelHarmonic {
            order: v[0],
            radial_force_n_s2: v[1],
            radial_torque_n_m_s2: v[2],
            axial_force_n_s2: v[3],
        });
    }
    let dist = WheelDisturbance {
        harmonics,
        static_imbalance_kg_m: disturbance.static_imbalance,
        dynamic_imbalance_kg_m2: disturbance.dynamic_imbalance,
    };
    // The sweep's work, and each load (its coefficient times the squared speed)
    // finite at the top speed.
    request::check_jitter(modal, &sp, &dist, output.len()).map_err(cli_text)?;
    dist.validate("--disturbance").map_err(cli_text)?;
    // CSV prints the grid alone; the table's last lines and JSON's summary take the
    // located peaks and the band integrals.
    let sweep = if model.format == Format::Csv {
        gyrobeam_response::jitter_sweep_on_grid
    } else {
        jitter_sweep
    };
    let r = sweep(modal, built.rotor, &dist, &output, &sp).map_err(cli_text)?;
    let summary = r.summary(None);
    if let Some(m) = summary.iter().find(|m| !m.worst_rms.is_finite()) {
        return Err(format!(
            "--damping: {} is unbounded at {} rad/s (an undamped resonance in the sweep); give damping",
            m.output, m.worst_speed_rad_s
        ));
    }
    let text = match model.format {
        Format::Json => {
            crate::cli_io::check_report(&r);
            crate::cli_io::check_report(&summary);
            let v = serde_json::json!({"sweep": r, "summary": summary});
            crate::cli_io::json_unchecked(&v, true)
        }
        Format::Csv | Format::Table => {
            let sep = if model.format == Format::Csv {
                ","
            } else {
                " "
            };
            let mut s = String::from("speed_rad_s");
            for o in &r.outputs {
                for h in &r.orders {
                    s += &format!("{sep}{o}@h{h}");
                }
                s += &format!("{sep}{o}_rms");
            }
            s.push('\n');
            for (k, w) in r.speed_rad_s.iter().enumerate() {
                s += &format!("{w}");
                for o in 0..r.outputs.len() {
                    for i in 0..r.orders.len() {
                        s += &format!("{sep}{:e}", r.amplitude[o][i][k]);
                    }
                    s += &format!("{sep}{:e}", r.rms[o][k]);
                }
                s.push('\n');
            }
            if model.format == Format::Table {
                for m in &summary {
                    s += &format!(
                        "# {}: worst RMS {:e} at {} rad/s; RMS over uniform speeds {:e}\n",
                        m.output, m.worst_rms, m.worst_speed_rad_s, m.rms_over_speeds
                    );
                }
            }
            s
        }
    };
    emit(&model.out, &text)
}

/// `gyrobeam statespace`.
fn statespace(
    model: ModelArgs,
    spin: Option<f64>,
    inputs: Vec<String>,
    outputs: Vec<String>,
    npz: Option<String>,
) -> Result<(), String> {
    // A state-space model has no rows to separate: csv printed the table (issue 22).
    if model.format == Format::Csv {
        return Err("--format csv: `statespace` writes table or json".into());
    }
    let (built, spin) = build_at(&model, spin, false)?;
    let modal = &built.modal;
    check_names(&modal.system, &inputs, &outputs, "--inputs", "--outputs")?;
    let ss = state_space(modal, &built.spins(spin), &inputs, &outputs, true).map_err(cli_text)?;
    if let Some(p) = &npz {
        ss.write_npz(p).map_err(|e| format!("--npz {e}"))?;
    }
    let text = match model.format {
        Format::Json => json(&ss),
        _ => {
            let mut s = format!(
                "# {} states, {} inputs, {} outputs at {spin} rad/s\n",
                ss.states.len(),
                ss.inputs.len(),
                ss.outputs.len()
            );
            s += &format!("{:>6} {:>12} {:>14}", "mode", "f [Hz]", "gyro coupling");
            for i in &ss.inputs {
                s += &format!(" ctrl:{i}");
            }
            for o in &ss.outputs {
                s += &format!(" obs:{o}");
            }
            s.push('\n');
            for m in &ss.modes {
                s += &format!(
                    "{:>6} {:>12.6} {:>14.6e}",
                    m.mode, m.frequency_hz, m.gyroscopic_coupling
                );
                for c in m.controllability.iter().chain(&m.observability) {
                    s += &format!(" {c:.6e}");
                }
                s.push('\n');
            }
            s
        }
    };
    emit(&model.out, &text)
}

/// `gyrobeam critical-speeds`.
fn critical_speeds(
    model: ModelArgs,
    spin: String,
    orders: Vec<f64>,
    branches: usize,
    fe: bool,
) -> Result<(), String> {
    check_orders("--orders", &orders).map_err(cli_text)?;
    check_grid("--spin", &spin).map_err(cli_text)?;
    let sp = speeds(&spin)?;
    request::check_scan_grid(&sp).map_err(cli_text)?;
    // The closed form (the beam without --fe) takes any speed; a modal scan is bounded.
    let modal_top = if fe || !is_beam(&model) {
        top(&sp)
    } else {
        0.0
    };
    let built = build(&model, 0.0, modal_top, false)?;
    let fe = fe || built.beam.is_none();
    request::check_scan(&sp, fe.then(|| built.modal.size()), branches).map_err(cli_text)?;
    let rows = match &built.beam {
        Some(beam) if !fe => closed_form_critical_speeds(beam, &orders, &sp, branches),
        _ => modal_critical_speeds(&built.modal, built.rotor, &orders, &sp, branches),
    }
    .map_err(cli_text)?;
    let text = match model.format {
        Format::Json => {
            crate::cli_io::check_report(&rows);
            let v = serde_json::json!({"method": if fe {"fe"} else {"closed_form"}, "critical_speeds": rows});
            crate::cli_io::json_unchecked(&v, true)
        }
        _ => {
            let sep = if model.format == Format::Csv {
                ","
            } else {
                " "
            };
            critical_table(&rows, sep)
        }
    };
    emit(&model.out, &text)
}

/// `gyrobeam complex-modes`.
fn complex_modes(model: ModelArgs, spin: Option<f64>) -> Result<(), String> {
    let (built, spin) = build_at(&model, spin, false)?;
    let modal = &built.modal;
    request::check_complex_modes(modal).map_err(cli_text)?;
    let cm = StateModel::new(modal, &built.spins(spin))
        .map_err(cli_text)?
        .complex_modes(modal);
    let text = match model.format {
        Format::Json => json(&cm),
        _ => {
            let sep = if model.format == Format::Csv {
                ","
            } else {
                " "
            };
            let mut s = [
                "mode",
                "frequency_hz",
                "natural_frequency_hz",
                "damping_ratio",
                "whirl",
            ]
            .join(sep)
                + "\n";
            for m in &cm.modes {
                s += &[
                    m.index.to_string(),
                    format!("{:.9e}", m.frequency_hz),
                    format!("{:.9e}", m.natural_frequency_hz),
                    format!("{:.6e}", m.damping_ratio),
                    m.whirl_by_rotor
                        .get(built.rotor)
                        .map_or("none".into(), |w| w.to_string()),
                ]
                .join(sep);
                s.push('\n');
            }
            if model.format == Format::Table {
                s += &format!(
                    "# {}: max real part {:e} 1/s at {spin} rad/s\n",
                    if cm.unstable { "UNSTABLE" } else { "stable" },
                    cm.max_real_per_s
                );
            }
            s
        }
    };
    emit(&model.out, &text)
}

/// Critical-speed rows as a table with `sep` between columns (header first), as
/// `critical-speeds` and `campbell --orders` print them.
pub(crate) fn critical_table(rows: &[gyrobeam_response::CriticalSpeed], sep: &str) -> String {
    let mut s = [
        "rotor",
        "order",
        "mode",
        "speed_rad_s",
        "frequency_hz",
        "whirl",
        "radial_force_share",
        "radial_torque_share",
        "axial_force_share",
        "excited",
        "excited_by_imbalance",
    ]
    .join(sep)
        + "\n";
    // A share absent (the closed form has no shapes) prints as `-`.
    let share = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{v:.3e}"));
    for r in rows {
        s += &[
            r.rotor.clone(),
            r.order.to_string(),
            r.mode.to_string(),
            format!("{:.12e}", r.speed_rad_s),
            format!("{:.12e}", r.frequency_hz),
            r.whirl.to_string(),
            share(r.radial_force_share),
            share(r.radial_torque_share),
            share(r.axial_force_share),
            r.excited.to_string(),
            r.excited_by_imbalance.to_string(),
        ]
        .join(sep);
        s.push('\n');
    }
    s
}
