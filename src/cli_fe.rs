//! The `gyrobeam fe ...` and `gyrobeam validate` subcommands (finite-element crate).

use clap::{Args, Subcommand, ValueEnum};
use gyrobeam::campbell::SpinSpec;
use gyrobeam::pde::{Model, Whirl};
use gyrobeam_fe::experiment::{run as run_experiment, ExperimentOptions};
use gyrobeam_fe::integrate::Integrator;
use gyrobeam_fe::truncation::{
    study, Family, ModeRef, Ordering, ResponseOptions, StudyOptions, TruncationStudy,
};
use gyrobeam_fe::{
    consistent_model, lumped_model, FrozenModes, GyroscopicModalModel, Keep, StructuralModel,
};
use serde::Serialize;

use crate::{emit, load_model, parse_spin, Failure};

/// Output format of the FE subcommands.
#[derive(Clone, Copy, Debug, ValueEnum, PartialEq, Eq)]
pub enum FeFormat {
    /// Human-readable table.
    Table,
    /// JSON.
    Json,
}

/// Subcommands of `gyrobeam fe`.
#[derive(Subcommand, Debug)]
pub enum FeCommand {
    /// Frozen-rotor natural frequencies and system inertia of a discretisation.
    Modes {
        #[command(flatten)]
        mesh: Mesh,
        /// Model file (JSON); the thesis' model if absent.
        #[arg(long)]
        config: Option<String>,
        /// Output format.
        #[arg(long, value_enum, default_value_t = FeFormat::Table)]
        format: FeFormat,
    },
    /// The thesis' section 6.3 experiment (defaults), or a variant of it.
    Simulate {
        /// Number of rigid bodies of the lumped model.
        #[arg(long, default_value_t = 15, value_parser = clap::value_parser!(u32).range(2..=2000))]
        bodies: u32,
        /// Spin [rad/s].
        #[arg(long, default_value_t = 10.0, allow_hyphen_values = true)]
        spin: f64,
        /// Kept elastic modes: BENDING,TORSION (e.g. 1,1) or `all`.
        #[arg(long, default_value = "1,1", value_parser = parse_keep)]
        keep: Keep,
        /// Integrator.
        #[arg(long, value_enum, default_value_t = IntegratorArg::Rk4)]
        integrator: IntegratorArg,
        /// Step \[s\].
        #[arg(long, default_value_t = 0.01, allow_hyphen_values = true)]
        dt: f64,
        /// End time \[s\].
        #[arg(long, default_value_t = 1.06, allow_hyphen_values = true)]
        t_end: f64,
        /// Modal damping ratio ZETA of every elastic mode (eq. 4.54's $2\zeta\omega_n$ term).
        #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
        damping: f64,
        /// Model file (JSON); the thesis' model if absent.
        #[arg(long)]
        config: Option<String>,
        /// Output format.
        #[arg(long, value_enum, default_value_t = FeFormat::Table)]
        format: FeFormat,
    },
    /// Truncation guidance: gyroscopic coupling ranking, groups of strongly coupled modes,
    /// and the error of Campbell frequencies and simulated response vs kept modes.
    Truncation {
        #[command(flatten)]
        mesh: Mesh,
        /// Spin [rad/s], nonzero.
        #[arg(long, default_value_t = 10.0, allow_hyphen_values = true)]
        spin: f64,
        /// Campbell frequencies compared (modes 1..=N of the full model).
        #[arg(long, default_value_t = 8, value_parser = clap::value_parser!(u32).range(1..=1000))]
        modes: u32,
        /// Grouping tolerance on the predicted relative frequency shift |epsilon|.
        #[arg(long, default_value_t = 1e-4, allow_hyphen_values = true)]
        tolerance: f64,
        /// How the kept set grows: one mode or one group at a time.
        #[arg(long, value_enum, default_value_t = OrderingArg::Frequency)]
        ordering: OrderingArg,
        /// Largest number of kept elastic modes studied.
        #[arg(long, default_value_t = 40, value_parser = clap::value_parser!(u32).range(1..=2000))]
        max_kept: u32,
        /// Skip the simulated-response comparison (frequencies only).
        #[arg(long)]
        no_response: bool,
        /// Implicit-midpoint step of the response comparison \[s\].
        #[arg(long, default_value_t = 1e-3, allow_hyphen_values = true)]
        dt: f64,
        /// End time of the response comparison \[s\].
        #[arg(long, default_value_t = 1.1, allow_hyphen_values = true)]
        t_end: f64,
        /// Model file (JSON); the thesis' model if absent.
        #[arg(long)]
        config: Option<String>,
        /// Output format.
        #[arg(long, value_enum, default_value_t = FeFormat::Table)]
        format: FeFormat,
    },
    /// Campbell diagram of a discretisation (modal reduction over all frozen modes).
    Campbell {
        #[command(flatten)]
        mesh: Mesh,
        /// Spin rate(s) [rad/s]: W or START:STOP:COUNT.
        #[arg(long, value_parser = parse_spin)]
        spin: SpinSpec,
        /// Number of modes (mode 1 is the nutation branch).
        #[arg(long, value_parser = clap::value_parser!(u32).range(1..=10_000))]
        modes: u32,
        /// Model file (JSON); the thesis' model if absent.
        #[arg(long)]
        config: Option<String>,
        /// Output format.
        #[arg(long, value_enum, default_value_t = FeFormat::Table)]
        format: FeFormat,
    },
}

/// Which discretisation: `--elements N` (consistent) or `--bodies N` (lumped).
#[derive(Args, Debug)]
#[group(required = false, multiple = false)]
pub struct Mesh {
    /// Consistent Hermite elements.
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=4096))]
    elements: Option<u32>,
    /// Rigid bodies of the thesis' lumped model (default 15 if neither is given).
    #[arg(long, value_parser = clap::value_parser!(u32).range(2..=2000))]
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

fn structural(model: &Model, mesh: &Mesh) -> Result<StructuralModel, Failure> {
    Ok(match (mesh.elements, mesh.bodies) {
        (Some(e), _) => consistent_model(model, e as usize)?,
        (None, b) => lumped_model(model, b.unwrap_or(15) as usize)?,
    })
}

#[derive(Serialize)]
struct ModesOut {
    discretisation: gyrobeam_fe::Discretisation,
    bending_hz: Vec<f64>,
    torsion_hz: Vec<f64>,
    system_inertia_kg_m2: [f64; 3],
    mode_shape_constraint_residual: f64,
}

#[derive(Serialize)]
struct CampbellOut {
    discretisation: gyrobeam_fe::Discretisation,
    spin_rad_s: Vec<f64>,
    frequency_hz: Vec<Vec<f64>>,
    whirl: Vec<Vec<Whirl>>,
}

fn json<T: Serialize>(v: &T) -> String {
    serde_json::to_string(v).expect("report serialises") + "\n"
}

/// `frequency_hz[j][k]` and `whirl[j][k]` of an FE Campbell diagram.
type CampbellTables = (Vec<Vec<f64>>, Vec<Vec<Whirl>>);

/// The FE Campbell diagram: frozen modes once, the rank-2 gyroscopic count per spin.
fn fe_campbell(
    s: &StructuralModel,
    spins: &[f64],
    modes: usize,
) -> Result<CampbellTables, Failure> {
    let fm = FrozenModes::new(s)?;
    let gm = GyroscopicModalModel::new(&fm, s.model.rotor.spin_inertia_kg_m2, Keep::ALL);
    // The model's natural frequencies: the nutation branch plus one per elastic frozen
    // mode (degrees of freedom less the rigid modes); more cannot be bracketed.
    let available = gm.frequency_count();
    if modes > available {
        return Err(Failure(format!(
            "--modes {modes}: this model has only {available} modes (nutation, {} bending, {} torsion, from its {} degrees of freedom)",
            fm.bending.eigenvalues.len() - fm.bending.rigid,
            fm.torsion.eigenvalues.len() - fm.torsion.rigid,
            s.bending_dofs() + s.torsion_dofs(),
        )));
    }
    let (mut f, mut w) = (Vec::new(), Vec::new());
    for &spin in spins {
        let m = gm.modes(spin, modes)?;
        f.push(m.iter().map(|x| x.frequency_hz).collect());
        w.push(m.iter().map(|x| x.whirl).collect());
    }
    Ok((f, w))
}

/// Runs `gyrobeam fe ...`.
pub fn run_fe(cmd: FeCommand) -> Result<(), Failure> {
    match cmd {
        FeCommand::Modes {
            mesh,
            config,
            format,
        } => {
            let model = load_model(&config)?;
            let s = structural(&model, &mesh)?;
            let fm = FrozenModes::new(&s)?;
            let out = ModesOut {
                discretisation: s.discretisation,
                bending_hz: fm.bending.elastic_frequencies_hz(),
                torsion_hz: fm.torsion.elastic_frequencies_hz(),
                system_inertia_kg_m2: fm.system_inertia_kg_m2,
                mode_shape_constraint_residual: fm.mode_shape_constraint_residual(&s),
            };
            let text = match format {
                FeFormat::Json => json(&out),
                FeFormat::Table => {
                    let mut t = format!(
                        "{:?}; system inertia I1 I2 I3 = {:.4} {:.4} {:.4} kg m^2\n{:>4} {:>14} {:>14}\n",
                        out.discretisation,
                        out.system_inertia_kg_m2[0],
                        out.system_inertia_kg_m2[1],
                        out.system_inertia_kg_m2[2],
                        "mode",
                        "bending [Hz]",
                        "torsion [Hz]"
                    );
                    for k in 0..out.bending_hz.len().max(out.torsion_hz.len()) {
                        let cell =
                            |v: &[f64]| v.get(k).map_or(String::new(), |x| format!("{x:.6}"));
                        t += &format!(
                            "{:>4} {:>14} {:>14}\n",
                            k + 1,
                            cell(&out.bending_hz),
                            cell(&out.torsion_hz)
                        );
                    }
                    t
                }
            };
            emit(&None, &text)
        }
        FeCommand::Simulate {
            bodies,
            spin,
            keep,
            integrator,
            dt,
            t_end,
            damping,
            config,
            format,
        } => {
            if !(damping.is_finite() && damping >= 0.0) {
                return Err(Failure(format!(
                    "--damping must be finite and >= 0, got {damping}"
                )));
            }
            if !spin.is_finite() || spin == 0.0 {
                return Err(Failure(format!(
                    "--spin must be finite and nonzero, got {spin}"
                )));
            }
            check_steps(dt, t_end, 1e8)?;
            let model = load_model(&config)?;
            let s = lumped_model(&model, bodies as usize)?;
            let opts = ExperimentOptions {
                spin_rad_s: spin,
                keep,
                integrator: match integrator {
                    IntegratorArg::Rk4 => Integrator::Rk4,
                    IntegratorArg::Midpoint => Integrator::ImplicitMidpoint,
                },
                dt_s: dt,
                t_end_s: t_end,
                damping_ratio: damping,
                ..ExperimentOptions::thesis()
            };
            let r = run_experiment(&s, &opts).map_err(|e| Failure(format!("simulate: {e}")))?;
            let text = match format {
                FeFormat::Json => json(&r),
                FeFormat::Table => {
                    let q = &r.quarter_times_s;
                    let row = |v: &[f64]| {
                        v.iter()
                            .map(|t| format!("{t:.4}"))
                            .collect::<Vec<_>>()
                            .join(" ")
                    };
                    format!(
                        "closed-form period {:.4} s\nquarter-cycle times [s]\n  closed form: {}\n  bending (floating frame): {}\n  torsion (floating frame): {}\n  bending (inertial): {}\n  torsion (inertial): {}\nenergy drift {:.2e}, angular momentum drift {:.2e}\n",
                        r.closed_form_period_s,
                        row(&q.closed_form),
                        row(&q.bending),
                        row(&q.torsion),
                        row(&q.bending_inertial),
                        row(&q.torsion_inertial),
                        r.energy_drift,
                        r.momentum_drift
                    )
                }
            };
            emit(&None, &text)
        }
        FeCommand::Truncation {
            mesh,
            spin,
            modes,
            tolerance,
            ordering,
            max_kept,
            no_response,
            dt,
            t_end,
            config,
            format,
        } => {
            if !(spin.is_finite() && spin != 0.0) {
                return Err(Failure(format!(
                    "--spin must be finite and nonzero, got {spin}"
                )));
            }
            if !(tolerance.is_finite() && tolerance > 0.0) {
                return Err(Failure(format!(
                    "--tolerance must be finite and > 0, got {tolerance}"
                )));
            }
            check_steps(dt, t_end, 1e7)?;
            let model = load_model(&config)?;
            let s = structural(&model, &mesh)?;
            let opts = StudyOptions {
                spin_rad_s: spin,
                target_modes: modes as usize,
                ordering: match ordering {
                    OrderingArg::Frequency => Ordering::Frequency,
                    OrderingArg::Groups => Ordering::Groups,
                },
                tolerance,
                max_kept: max_kept as usize,
                response: (!no_response).then_some(ResponseOptions {
                    mode: 2,
                    dt_s: dt,
                    t_end_s: t_end,
                }),
            };
            let r = study(&s, &opts).map_err(|e| Failure(format!("truncation: {e}")))?;
            let text = match format {
                FeFormat::Json => json(&r),
                FeFormat::Table => truncation_table(&r),
            };
            emit(&None, &text)
        }
        FeCommand::Campbell {
            mesh,
            spin,
            modes,
            config,
            format,
        } => {
            let model = load_model(&config)?;
            let s = structural(&model, &mesh)?;
            let spins = spin.values().to_vec();
            let (f, w) = fe_campbell(&s, &spins, modes as usize)?;
            let out = CampbellOut {
                discretisation: s.discretisation,
                spin_rad_s: spins,
                frequency_hz: f,
                whirl: w,
            };
            let text = match format {
                FeFormat::Json => json(&out),
                FeFormat::Table => {
                    let mut t = String::new();
                    for (j, sp) in out.spin_rad_s.iter().enumerate() {
                        t += &format!("{sp:>12.4}");
                        for k in 0..out.frequency_hz[j].len() {
                            t += &format!(
                                " {:>11.6} {}",
                                out.frequency_hz[j][k],
                                out.whirl[j][k].as_str().chars().next().unwrap_or(' ')
                            );
                        }
                        t.push('\n');
                    }
                    t
                }
            };
            emit(&None, &text)
        }
    }
}

fn mode_name(m: &ModeRef) -> String {
    let f = match m.family {
        Family::Bending => 'B',
        Family::Torsion => 'T',
    };
    format!("{f}{}", m.number)
}

fn truncation_table(r: &TruncationStudy) -> String {
    let c = &r.coupling;
    let mut t = format!(
        "spin {} rad/s, h = I_S spin = {:.4} kg m^2/s\ncoupling ranking (predicted relative Campbell shift s_i; strongest partner and its epsilon)\n",
        c.spin_rad_s, c.rotor_momentum_kg_m2_s
    );
    for m in c.ranking.iter().take(10) {
        let partner = m.strongest_partner.map_or(String::from("-"), |(p, e)| {
            format!("{} {:+.3e}", mode_name(&p), e)
        });
        t += &format!(
            "  {:>4} {:>10.4} Hz  s = {:+.3e}  rigid {:.3e}  partner {}\n",
            mode_name(&m.mode),
            m.mode.frequency_hz,
            m.predicted_shift,
            m.rigid_frequency_shift,
            partner
        );
    }
    t += &format!(
        "groups (|epsilon| >= {:e} or kappa >= 1), more than one mode:\n",
        r.options.tolerance
    );
    for g in r.groups.iter().filter(|g| g.len() > 1) {
        t += &format!(
            "  {}\n",
            g.iter().map(mode_name).collect::<Vec<_>>().join(" ")
        );
    }
    t += &format!(
        "full-model Campbell frequencies [Hz]: {}\n{:>5} {:>10} {:>12} {:>12} {:>12} {:>12}\n",
        r.reference_frequencies_hz
            .iter()
            .map(|f| format!("{f:.6}"))
            .collect::<Vec<_>>()
            .join(" "),
        "kept",
        "added",
        "max freq err",
        "predicted",
        "u1 err",
        "psi err"
    );
    for row in &r.rows {
        let (u, p) = row
            .response_error
            .map_or((String::from("-"), String::from("-")), |e| {
                (format!("{:.3e}", e[0]), format!("{:.3e}", e[1]))
            });
        t += &format!(
            "{:>5} {:>10} {:>12.3e} {:>12.3e} {:>12} {:>12}\n",
            row.kept,
            row.added
                .iter()
                .map(mode_name)
                .collect::<Vec<_>>()
                .join(","),
            row.max_frequency_error,
            row.predicted_error,
            u,
            p
        );
    }
    t
}

/// Arguments of `gyrobeam validate`.
#[derive(Args, Debug)]
pub struct ValidateArgs {
    /// Consistent elements of the built-in FE model (ignored with --against).
    #[arg(long, default_value_t = 200, value_parser = clap::value_parser!(u32).range(1..=4096))]
    elements: u32,
    /// Spin rate(s) [rad/s] (ignored with --against).
    #[arg(long, default_value = "10:3000:5", value_parser = parse_spin)]
    spin: SpinSpec,
    /// Number of modes (ignored with --against).
    #[arg(long, default_value_t = 6, value_parser = clap::value_parser!(u32).range(1..=1000))]
    modes: u32,
    /// Check these FE results instead: CSV `spin_rad_s,mode,frequency_hz` with header.
    #[arg(long)]
    against: Option<String>,
    /// Exit with status 1 if any relative error exceeds this.
    #[arg(long)]
    tol: Option<f64>,
    /// Model file (JSON); the thesis' model if absent.
    #[arg(long)]
    config: Option<String>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = FeFormat::Table)]
    format: FeFormat,
}

#[derive(Serialize)]
struct ValidateRow {
    spin_rad_s: f64,
    mode: usize,
    fe_hz: f64,
    closed_form_hz: f64,
    rel_error: f64,
}

#[derive(Serialize)]
struct ValidateOut {
    rows: Vec<ValidateRow>,
    max_rel_error: f64,
    tol: Option<f64>,
    pass: bool,
}

fn read_against(path: &str) -> Result<Vec<(f64, usize, f64)>, Failure> {
    let text =
        std::fs::read_to_string(path).map_err(|e| Failure(format!("--against {path}: {e}")))?;
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty());
    let header = lines
        .next()
        .ok_or_else(|| Failure(format!("--against {path}: empty file")))?;
    let cols: Vec<String> = header.1.split(',').map(|c| c.trim().to_string()).collect();
    let find = |name: &str| {
        cols.iter()
            .position(|c| c == name)
            .ok_or_else(|| Failure(format!("--against {path}: header lacks column {name}")))
    };
    let (cs, cm, cf) = (find("spin_rad_s")?, find("mode")?, find("frequency_hz")?);
    let mut out = Vec::new();
    for (i, line) in lines {
        let f: Vec<&str> = line.split(',').map(str::trim).collect();
        let get = |c: usize, name: &str| {
            f.get(c)
                .copied()
                .ok_or_else(|| Failure(format!("--against {path} line {}: missing {name}", i + 1)))
        };
        let spin: f64 = get(cs, "spin_rad_s")?
            .parse()
            .ok()
            .filter(|v: &f64| v.is_finite())
            .ok_or_else(|| Failure(format!("--against {path} line {}: bad spin_rad_s", i + 1)))?;
        let mode: usize = get(cm, "mode")?
            .parse()
            .ok()
            .filter(|m| *m >= 1 && *m <= 100_000)
            .ok_or_else(|| Failure(format!("--against {path} line {}: bad mode", i + 1)))?;
        let hz: f64 = get(cf, "frequency_hz")?
            .parse()
            .ok()
            .filter(|v: &f64| v.is_finite() && *v >= 0.0)
            .ok_or_else(|| Failure(format!("--against {path} line {}: bad frequency_hz", i + 1)))?;
        out.push((spin, mode, hz));
    }
    Ok(out)
}

/// Runs `gyrobeam validate`; returns whether the tolerance (if any) held.
pub fn run_validate(a: ValidateArgs) -> Result<bool, Failure> {
    if let Some(t) = a.tol {
        if !(t.is_finite() && t >= 0.0) {
            return Err(Failure(format!("--tol must be finite and >= 0, got {t}")));
        }
    }
    let model = load_model(&a.config)?;
    let mut rows = Vec::new();
    let rel = |fe: f64, cf: f64| {
        if cf > 0.0 {
            (fe - cf).abs() / cf
        } else {
            fe.abs()
        }
    };
    if let Some(path) = &a.against {
        let data = read_against(path)?;
        let mut spins: Vec<f64> = data.iter().map(|d| d.0).collect();
        spins.sort_by(f64::total_cmp);
        spins.dedup();
        for spin in spins {
            let nmax = data
                .iter()
                .filter(|d| d.0.total_cmp(&spin).is_eq())
                .map(|d| d.1)
                .max()
                .unwrap_or(0);
            let cf = gyrobeam::campbell::natural_frequencies(&model, spin, nmax)?;
            for d in data.iter().filter(|d| d.0.total_cmp(&spin).is_eq()) {
                let c = cf[d.1 - 1].frequency_hz;
                rows.push(ValidateRow {
                    spin_rad_s: spin,
                    mode: d.1,
                    fe_hz: d.2,
                    closed_form_hz: c,
                    rel_error: rel(d.2, c),
                });
            }
        }
    } else {
        let s = consistent_model(&model, a.elements as usize)?;
        let spins = a.spin.values().to_vec();
        let (f, _) = fe_campbell(&s, &spins, a.modes as usize)?;
        for (j, &spin) in spins.iter().enumerate() {
            let cf = gyrobeam::campbell::natural_frequencies(&model, spin, a.modes as usize)?;
            for k in 0..a.modes as usize {
                rows.push(ValidateRow {
                    spin_rad_s: spin,
                    mode: k + 1,
                    fe_hz: f[j][k],
                    closed_form_hz: cf[k].frequency_hz,
                    rel_error: rel(f[j][k], cf[k].frequency_hz),
                });
            }
        }
    }
    let max = rows.iter().map(|r| r.rel_error).fold(0.0, f64::max);
    let pass = a.tol.is_none_or(|t| max <= t);
    let out = ValidateOut {
        rows,
        max_rel_error: max,
        tol: a.tol,
        pass,
    };
    let text = match a.format {
        FeFormat::Json => json(&out),
        FeFormat::Table => {
            let mut t = format!(
                "{:>12} {:>5} {:>16} {:>16} {:>10}\n",
                "spin [rad/s]", "mode", "FE [Hz]", "closed [Hz]", "rel error"
            );
            for r in &out.rows {
                t += &format!(
                    "{:>12.4} {:>5} {:>16.9} {:>16.9} {:>10.2e}\n",
                    r.spin_rad_s, r.mode, r.fe_hz, r.closed_form_hz, r.rel_error
                );
            }
            t += &format!(
                "max relative error {:.3e}{}\n",
                max,
                match a.tol {
                    Some(tol) => format!(" (tol {tol:e}: {})", if pass { "pass" } else { "FAIL" }),
                    None => String::new(),
                }
            );
            t
        }
    };
    emit(&None, &text)?;
    Ok(pass)
}

/// Validates a time step against the run length: both finite and positive, at least one
/// step, at most `max_steps`.
fn check_steps(dt: f64, t_end: f64, max_steps: f64) -> Result<(), Failure> {
    if !(dt.is_finite() && dt > 0.0) {
        return Err(Failure(format!("--dt must be finite and > 0, got {dt}")));
    }
    if !(t_end.is_finite() && t_end > 0.0) {
        return Err(Failure(format!(
            "--t-end must be finite and > 0, got {t_end}"
        )));
    }
    if dt > t_end {
        return Err(Failure(format!(
            "--dt {dt} must not exceed --t-end {t_end} (no step would be taken)"
        )));
    }
    if t_end / dt > max_steps {
        return Err(Failure(format!(
            "--dt {dt:e} is too small: --t-end {t_end} would take more than {max_steps:e} steps"
        )));
    }
    Ok(())
}
