//! `gyrobeam frf | jitter | statespace | critical-speeds | complex-modes`: forced response of
//! the thesis beam's FE model or of a structure model file (`gyrobeam_response`). Parses and
//! prints only.

use clap::{Args, Subcommand, ValueEnum};
use gyrobeam::campbell::SpinSpec;
use gyrobeam_response::critical::check_orders;
use gyrobeam_response::frf::{check_ascending, input_load, log_grid};
use gyrobeam_response::{
    closed_form_critical_speeds, frequency_response, jitter_sweep, modal_critical_speeds,
    state_space, Damping, FrfMethod, LinearGyroscopicSystem, ModalModel, StateModel,
    WheelDisturbance, WheelHarmonic,
};

/// Output format.
#[derive(Clone, Copy, Debug, ValueEnum, PartialEq, Eq)]
pub enum Format {
    /// Aligned text.
    Table,
    /// JSON.
    Json,
    /// Comma-separated values.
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
    /// Elastic modes kept (beam: all if absent; structure: 60 if absent); the rest enter as
    /// a static correction.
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
        /// Wheel speed [rad/s].
        #[arg(long, allow_hyphen_values = true)]
        spin: f64,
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
        /// Wheel speeds [rad/s]: W or START:STOP:COUNT.
        #[arg(long, allow_hyphen_values = true)]
        spin: String,
        /// Outputs (as for frf).
        #[arg(long, value_delimiter = ',', required = true)]
        output: Vec<String>,
    },
    /// State-space model A, B, C, D (modal coordinates plus rigid frame coordinates).
    Statespace {
        #[command(flatten)]
        model: ModelArgs,
        /// Wheel speed [rad/s].
        #[arg(long, allow_hyphen_values = true)]
        spin: f64,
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
        /// Wheel speed [rad/s].
        #[arg(long, allow_hyphen_values = true)]
        spin: f64,
    },
}

fn parse_branches(s: &str) -> Result<usize, String> {
    let max = gyrobeam::campbell::MAX_MODES;
    match s.trim().parse::<usize>() {
        Ok(n) if (1..=max).contains(&n) => Ok(n),
        _ => Err(format!("must be an integer in 1..={max}, got {s:?}")),
    }
}

fn check(name: &str, v: f64, ok: bool, req: &str) -> Result<(), String> {
    if ok && v.is_finite() {
        Ok(())
    } else {
        Err(format!(
            "{name}: must be {req}, got {}",
            gyrobeam::numerics::compact(v)
        ))
    }
}

/// The model a response command works on.
struct Built {
    modal: ModalModel,
    /// The closed-form beam (`None` for a structure model).
    beam: Option<gyrobeam::pde::Model>,
    /// Index of the rotor `--spin` drives.
    rotor: usize,
}

impl Built {
    /// The rotor speeds with the driven rotor at `spin`.
    fn spins(&self, spin: f64) -> Vec<f64> {
        self.modal.system.spins_with(Some(self.rotor), spin)
    }
}

/// Largest structure model solved densely for `--direct` (the dense reduction and solves
/// grow with the cube of the coordinates: 1,495 coordinates took more than 20 s of CPU
/// under load for one frequency, so 600 should take about 1.3 s).
const DIRECT_LIMIT: usize = 600;

// Work limits of the response commands, each checked before the work it bounds and each
// sized so that a request just inside it finishes within about 10 s in a release build on a
// 2-core machine (README: Input domain). `n` is the size of the modal model (rigid plus
// kept elastic modes), `N` the number of coordinates of the full model.

/// Most elements of the beam's FE model (`--elements`): every elastic mode is kept by
/// default, and the dense reduction grows with the cube of the mesh (64 elements took 2.3 s
/// CPU under load, 128 took 16.5 s).
pub(crate) const MAX_RESPONSE_ELEMENTS: usize = 80;

/// Most points of one `--freq` or `--spin` grid (COUNT), checked before the grid exists.
pub(crate) const MAX_GRID_POINTS: usize = gyrobeam::campbell::sweep::MAX_SPIN_COUNT;

/// Largest modal `frf` or `jitter` sweep: points x n^2 (`jitter`: speeds x (harmonics + 1)
/// x n^2), one triangular solve of order n per point (9,500 frequencies of the 80-element
/// beam, n = 324, 1e9, took 8.9 s on the idle machine; the jitter benchmark, 3001 speeds x
/// 5 harmonics x 3 outputs of the 3,006-dof L-frame at 100 modes, 5.65e8, 2.4 s).
pub(crate) const MAX_SWEEP_WORK: f64 = 6e8;

/// Largest `frf --direct` sweep: frequencies x N^3, one dense complex LU per frequency (4
/// frequencies of a 595-coordinate L-frame, 8.4e8, took 2.3 s CPU under load).
pub(crate) const MAX_DIRECT_WORK: f64 = 1e9;

/// Largest `complex-modes` eigenproblem: (2n)^3, a dense non-symmetric eigenproblem with
/// vectors (the tripod with 200 modes, 8e7, took 1.5 s CPU under load).
pub(crate) const MAX_EIGEN_WORK: f64 = 1e8;

/// Largest `critical-speeds` scan of a modal model: grid points x (2n)^3, Hermitian
/// eigenvalues at each grid point (60 points of the tripod, 2e8, took 0.9 s CPU under
/// load).
pub(crate) const MAX_SCAN_WORK: f64 = 1.5e9;

/// Most closed-form roots of one `critical-speeds` scan: grid points x --branches.
pub(crate) const MAX_SCAN_ROOTS: usize = 2_000_000;

/// Refuses `work` above `limit`, naming `flag`.
fn check_work(flag: &str, what: String, work: f64, limit: f64) -> Result<(), String> {
    if work <= limit {
        Ok(())
    } else {
        Err(format!(
            "{flag}: {what} = {work:.2e} exceeds the limit of {limit:.1e} (README: Input domain)"
        ))
    }
}

/// Refuses a `START:STOP:COUNT` grid of more than [`MAX_GRID_POINTS`] before it is built.
fn check_grid(flag: &str, text: &str) -> Result<(), String> {
    let parts: Vec<&str> = text.split(':').collect();
    if let [_, _, n] = parts.as_slice() {
        if let Ok(n) = n.trim().parse::<u128>() {
            if n > MAX_GRID_POINTS as u128 {
                return Err(format!(
                    "{flag}: COUNT must be at most {MAX_GRID_POINTS}, got {n}"
                ));
            }
        }
    }
    Ok(())
}

fn build(m: &ModelArgs, spin: f64, top_spin: f64, dense: bool) -> Result<Built, String> {
    let flags = [
        ("--damping", m.damping, "in [0, 1)"),
        ("--rayleigh-alpha", m.rayleigh_alpha, ">= 0"),
        ("--rayleigh-beta", m.rayleigh_beta, ">= 0"),
    ];
    for (name, v, req) in flags {
        if let Some(v) = v {
            let ok = v >= 0.0 && (name != "--damping" || v < 1.0);
            check(name, v, ok, req)?;
        }
    }
    check("--spin", spin, true, "finite")?;
    let damping_given =
        m.damping.is_some() || m.rayleigh_alpha.is_some() || m.rayleigh_beta.is_some();
    let damping = Damping::modal(m.damping.unwrap_or(0.0)).with_rayleigh(
        m.rayleigh_alpha.unwrap_or(0.0),
        m.rayleigh_beta.unwrap_or(0.0),
    );
    let structure = match &m.config {
        Some(p) => match std::fs::read_to_string(p) {
            Ok(text)
                if gyrobeam_structure::detect_kind(&text).ok()
                    == Some(gyrobeam_structure::ModelKind::Structure) =>
            {
                Some(
                    gyrobeam_structure::StructureModel::from_json_str(&text)
                        .map_err(|e| format!("--config {p}: {e}"))?,
                )
            }
            _ => None,
        },
        None => None,
    };
    let (mut sys, beam, sm) = match structure {
        Some(sm) => {
            if sm.rotors().is_empty() && sm.cmgs().is_empty() {
                return Err("--config: the structure has no rotor or CMG to drive".into());
            }
            let sys =
                gyrobeam_response::structure_system(&sm).map_err(|e| format!("--config: {e}"))?;
            (sys, None, Some(sm))
        }
        None => {
            if m.rotor.is_some() {
                return Err(
                    "--rotor: only for structure models (the beam model has one rotor)".into(),
                );
            }
            let model = match &m.config {
                None => gyrobeam::pde::Model::thesis(),
                Some(p) => {
                    gyrobeam::read_model_file(p).map_err(|e| format!("--config {p}: {e}"))?
                }
            };
            let sys = gyrobeam_response::thesis_beam_system(&model, m.elements as usize, spin)
                .map_err(|e| format!("--config: {e}"))?;
            (sys, Some(model), None)
        }
    };
    let rotor = match &m.rotor {
        Some(name) => sys
            .rotor_index("--rotor", name)
            .map_err(|e| e.to_string())?,
        None => 0,
    };
    if let Some(model) = &sm {
        let name = sys.rotors()[rotor].name.clone();
        model
            .check_spin("--spin", &[name], top_spin)
            .map_err(|e| e.to_string())?;
    }
    if damping_given || beam.is_some() {
        sys.damping = damping;
    }
    sys.damping
        .validate("--config: damping")
        .map_err(|e| e.to_string())?;
    for (k, text) in m.los.iter().enumerate() {
        let field = format!("--los[{k}]");
        let (name, terms) = text
            .split_once('=')
            .ok_or_else(|| format!("{field}: expected NAME=OUTPUT:WEIGHT,..."))?;
        let mut parsed = Vec::new();
        for t in terms.split(',').filter(|t| !t.trim().is_empty()) {
            let (o, w) = t.rsplit_once(':').unwrap_or((t, "1"));
            let w: f64 = w
                .trim()
                .parse()
                .map_err(|_| format!("{field}: weight {w:?} is not a number"))?;
            parsed.push((o.trim().to_string(), w));
        }
        sys.add_line_of_sight(&field, name.trim(), &parsed)
            .map_err(|e| e.to_string())?;
    }
    let modes = m.modes.map(|k| k as usize);
    let modal = match &sm {
        Some(_) if dense => {
            if sys.dim() > DIRECT_LIMIT {
                return Err(format!(
                    "--direct: the direct solve is dense; this model has {} degrees of freedom (at most {DIRECT_LIMIT})",
                    sys.dim()
                ));
            }
            ModalModel::new(&sys, Some(modes.unwrap_or(60))).map_err(|e| e.to_string())?
        }
        Some(model) => {
            let mut modal = gyrobeam_response::structure_modal_model(model, modes.unwrap_or(60))
                .map_err(|e| format!("--config: {e}"))?;
            // The reduction copies the file's system: carry the flags' damping and lines of
            // sight over by rebuilding from the same reduction.
            if damping_given || !m.los.is_empty() {
                modal = modal.with_system(&sys).map_err(|e| e.to_string())?;
            }
            modal
        }
        None => ModalModel::new(&sys, modes).map_err(|e| e.to_string())?,
    };
    Ok(Built { modal, beam, rotor })
}

fn check_names(
    sys: &LinearGyroscopicSystem,
    inputs: &[String],
    outputs: &[String],
    fi: &str,
    fo: &str,
) -> Result<(), String> {
    for i in inputs {
        input_load(sys, fi, i, &[1.0]).map_err(|e| e.to_string())?;
    }
    for o in outputs {
        sys.output(fo, o).map_err(|e| e.to_string())?;
    }
    Ok(())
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

fn json<T: serde::Serialize>(v: &T) -> String {
    serde_json::to_string_pretty(v).unwrap_or_default() + "\n"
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
        } => {
            check_grid("--freq", &freq)?;
            let built = build(&model, spin, spin.abs(), direct)?;
            let modal = &built.modal;
            check_names(&modal.system, &input, &output, "--input", "--output")?;
            let f = log_grid("--freq", &freq).map_err(|e| e.to_string())?;
            check_ascending("--freq", &f).map_err(|e| e.to_string())?;
            let cols = (input.len() * output.len()).max(1) as f64;
            if direct {
                let big = modal.system.dim();
                check_work(
                    "--freq",
                    format!("{} frequencies x {big}^3 coordinates", f.len()),
                    f.len() as f64 * (big as f64).powi(3),
                    MAX_DIRECT_WORK,
                )?;
            } else {
                let n = modal.size();
                check_work(
                    "--freq",
                    format!(
                        "{} frequencies x {} transfer functions x {n}^2",
                        f.len(),
                        cols
                    ),
                    f.len() as f64 * cols * (n as f64).powi(2),
                    MAX_SWEEP_WORK,
                )?;
            }
            let method = if direct {
                FrfMethod::Direct
            } else {
                FrfMethod::Modal
            };
            let r = frequency_response(modal, &built.spins(spin), &input, &output, &f, method)
                .map_err(|e| e.to_string())?;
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
                Format::Json => json(&serde_json::json!({
                    "spin_rad_s": spin,
                    "method": if direct { "direct" } else { "modal" },
                    "rows": rows.iter().map(|r| serde_json::json!({
                        "output": r.0, "input": r.1, "frequency_hz": r.2,
                        "magnitude": r.3, "phase_deg": r.4, "re": r.5, "im": r.6})).collect::<Vec<_>>(),
                })),
                Format::Csv => {
                    let mut s =
                        String::from("output,input,frequency_hz,magnitude,phase_deg,re,im\n");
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
        ResponseCommand::Jitter {
            model,
            disturbance,
            spin,
            output,
        } => {
            check_grid("--spin", &spin)?;
            let sp = speeds(&spin)?;
            let built = build(&model, sp.first().copied().unwrap_or(0.0), top(&sp), false)?;
            let modal = &built.modal;
            check_names(&modal.system, &[], &output, "--output", "--output")?;
            let n = modal.size();
            let terms = (disturbance.harmonics.len() + 1) * output.len().max(1);
            check_work(
                "--spin",
                format!(
                    "{} speeds x {terms} (harmonics + 1) x outputs x {n}^2",
                    sp.len()
                ),
                sp.len() as f64 * terms as f64 * (n as f64).powi(2),
                MAX_SWEEP_WORK,
            )?;
            let mut harmonics = Vec::new();
            for (k, h) in disturbance.harmonics.iter().enumerate() {
                let v: Vec<f64> = h
                    .split(':')
                    .map(|x| x.trim().parse::<f64>())
                    .collect::<Result<_, _>>()
                    .map_err(|_| format!("--harmonic[{k}]: expected ORDER:RADIAL_FORCE:RADIAL_TORQUE:AXIAL_FORCE"))?;
                if v.len() != 4 {
                    return Err(format!(
                        "--harmonic[{k}]: expected 4 numbers, got {}",
                        v.len()
                    ));
                }
                check(&format!("--harmonic[{k}] order"), v[0], v[0] > 0.0, "> 0")?;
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
            dist.validate("--disturbance").map_err(|e| e.to_string())?;
            let r =
                jitter_sweep(modal, built.rotor, &dist, &output, &sp).map_err(|e| e.to_string())?;
            let summary = r.summary(None);
            let text = match model.format {
                Format::Json => json(&serde_json::json!({"sweep": r, "summary": summary})),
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
        ResponseCommand::Statespace {
            model,
            spin,
            inputs,
            outputs,
            npz,
        } => {
            let built = build(&model, spin, spin.abs(), false)?;
            let modal = &built.modal;
            check_names(&modal.system, &inputs, &outputs, "--inputs", "--outputs")?;
            let ss = state_space(modal, &built.spins(spin), &inputs, &outputs, true)
                .map_err(|e| e.to_string())?;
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
        ResponseCommand::CriticalSpeeds {
            model,
            spin,
            orders,
            branches,
            fe,
        } => {
            check_orders("--orders", &orders).map_err(|e| e.to_string())?;
            check_grid("--spin", &spin)?;
            let sp = speeds(&spin)?;
            if sp.windows(2).any(|w| w[1] <= w[0]) {
                return Err("--spin: the scan grid must ascend".into());
            }
            let built = build(&model, 0.0, top(&sp), false)?;
            let fe = fe || built.beam.is_none();
            if fe {
                let n = 2 * built.modal.size();
                check_work(
                    "--spin",
                    format!("{} grid points x {n}^3 (states)", sp.len()),
                    sp.len() as f64 * (n as f64).powi(3),
                    MAX_SCAN_WORK,
                )?;
            } else if sp.len().saturating_mul(branches) > MAX_SCAN_ROOTS {
                return Err(format!(
                    "--spin/--branches: {} grid points x {branches} branches exceeds the limit of {MAX_SCAN_ROOTS} roots (README: Input domain)",
                    sp.len()
                ));
            }
            let rows = match &built.beam {
                Some(beam) if !fe => closed_form_critical_speeds(beam, &orders, &sp, branches),
                _ => modal_critical_speeds(&built.modal, built.rotor, &orders, &sp, branches),
            }
            .map_err(|e| e.to_string())?;
            let text = match model.format {
                Format::Json => json(
                    &serde_json::json!({"method": if fe {"fe"} else {"closed_form"}, "critical_speeds": rows}),
                ),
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
        ResponseCommand::ComplexModes { model, spin } => {
            let built = build(&model, spin, spin.abs(), false)?;
            let modal = &built.modal;
            let n = 2 * modal.size();
            check_work(
                "--modes",
                format!("{n}^3 (states of the complex eigenproblem)"),
                (n as f64).powi(3),
                MAX_EIGEN_WORK,
            )?;
            let cm = StateModel::new(modal, &built.spins(spin))
                .map_err(|e| e.to_string())?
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
    }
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
        "excited_by_imbalance",
    ]
    .join(sep)
        + "\n";
    for r in rows {
        s += &[
            r.rotor.clone(),
            r.order.to_string(),
            r.mode.to_string(),
            format!("{:.12e}", r.speed_rad_s),
            format!("{:.12e}", r.frequency_hz),
            r.whirl.to_string(),
            r.excited_by_imbalance.to_string(),
        ]
        .join(sep);
        s.push('\n');
    }
    s
}
