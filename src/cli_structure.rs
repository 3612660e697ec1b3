//! The structure-model side of the command line: `model --example`, and `campbell` /
//! `modes` when `--config` names a structure file. Parsing and printing only; the work
//! is in `gyrobeam_structure`.

use gyrobeam::structure_request::{CampbellRequest, ModesRequest, ValidCampbell, ValidModes};
use gyrobeam_structure as st;

pub(crate) use crate::cli_config::structure_config;
use crate::{Failure, Format};

/// Flags that only structure models use.
#[derive(clap::Args, Debug, Default)]
pub(crate) struct StructureFlags {
    /// Structure models: the rotors/CMGs that --spin drives (comma separated; default all,
    /// the others keep their file speed).
    #[arg(long, value_delimiter = ',')]
    rotor: Vec<String>,
    /// Structure models: the solver, `exact` (dynamic stiffness, every root certified by
    /// the count; the default where the model allows it) or `fe` (finite elements; the
    /// default for imported matrices, a damped or free CMG gimbal, or with --keep).
    #[arg(long, value_enum)]
    method: Option<Method>,
    /// Structure models, --method fe: frozen modes kept in the reduced problem (default 3x
    /// --modes, at least 60).
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=st::MAX_KEEP as i64))]
    keep: Option<u32>,
}

#[derive(Clone, Copy, Debug, clap::ValueEnum, PartialEq, Eq)]
enum Method {
    /// Exact dynamic stiffness of the uniform members.
    Exact,
    /// Finite elements.
    Fe,
}

/// The example model of that name as JSON text.
pub(crate) fn example(name: &str) -> Result<String, Failure> {
    st::examples::example(name)
        .map(str::to_string)
        .ok_or_else(|| {
            Failure(format!(
                "--example: unknown example \"{name}\" (one of: {})",
                st::examples::NAMES.join(", ")
            ))
        })
}

/// Says on stderr which kind of file was read (after success, so that a failure stays a
/// single line).
pub(crate) fn say_read(model: &st::StructureModel) {
    eprintln!(
        "gyrobeam: read a structure model ({} nodes, {} beams, {} rigid bodies, {} rotors, {} CMGs)",
        model.nodes().len(),
        model.beams().len(),
        model.rigid_bodies().len(),
        model.rotors().len(),
        model.cmgs().len()
    );
}

/// The speeds a structure command runs at: the parts `--rotor` names (all by default) at
/// each `--spin` value, or, without `--spin`, every rotor and CMG at its file speed (no part
/// driven; one speed, reported as the first part's file speed).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Speeds {
    /// The driven parts' spin at each row [rad/s] (the first part's file speed when
    /// `file` is true; 0 for a model without spinning parts).
    pub(crate) spins_rad_s: Vec<f64>,
    /// True without `--spin`: no part is driven, all run at their file speeds.
    pub(crate) file: bool,
}

impl Speeds {
    /// What the table's footer says drives the rows.
    fn drives(&self, model: &st::StructureModel, driven: &[String]) -> String {
        if !self.file {
            return format!("spin drives: {}", driven.join(", "));
        }
        let parts: Vec<String> = model
            .spinner_names()
            .iter()
            .zip(model.file_spins_rad_s())
            .map(|(n, w)| format!("{n} {} rad/s", gyrobeam::numerics::compact(w)))
            .collect();
        format!(
            "no --spin: every rotor and CMG at its file speed ({})",
            if parts.is_empty() {
                "none in the model".to_string()
            } else {
                parts.join(", ")
            }
        )
    }
}

impl StructureFlags {
    fn method(&self) -> Option<gyrobeam::structure_solver::Method> {
        use gyrobeam::structure_solver::Method as M;
        self.method.map(|m| match m {
            Method::Exact => M::Exact,
            Method::Fe => M::Fe,
        })
    }

    /// The library's Campbell request of these flags at `spin` (`None`: the file speeds),
    /// validated against `model`; `orders`: with a critical-speed search.
    pub(crate) fn campbell_request(
        &self,
        model: &st::StructureModel,
        spin: Option<&[f64]>,
        modes: usize,
        orders: bool,
    ) -> Result<ValidCampbell, Failure> {
        let mut req = CampbellRequest::new(modes)
            .parts(&self.rotor)
            .method(self.method())
            .keep(self.keep.map(|k| k as usize))
            .with_orders(orders);
        if let Some(v) = spin {
            req = req.spins(v);
        }
        Ok(req.validate(model)?)
    }

    /// The library's modes request of these flags at `spin` (`None`: the file speeds),
    /// validated against `model`.
    pub(crate) fn modes_request(
        &self,
        model: &st::StructureModel,
        spin: Option<f64>,
        modes: usize,
        points: usize,
    ) -> Result<ValidModes, Failure> {
        let mut req = ModesRequest::new(modes)
            .parts(&self.rotor)
            .method(self.method())
            .keep(self.keep.map(|k| k as usize))
            .points(points);
        if let Some(w) = spin {
            req = req.spin(w);
        }
        Ok(req.validate(model)?)
    }

    /// Rejects structure-only flags with a beam model.
    pub(crate) fn check_beam(&self) -> Result<(), Failure> {
        if !self.rotor.is_empty() {
            return Err(Failure(
                "--rotor: only for structure models (the beam model has one rotor)".into(),
            ));
        }
        if self.keep.is_some() {
            return Err(Failure("--keep: only for structure models".into()));
        }
        Ok(())
    }

    /// The solver: `--method`, else exact where the model allows it and no FE option is
    /// given ([`gyrobeam::structure_solver::choose`]); `None` for finite elements.
    fn solver(
        &self,
        model: &st::StructureModel,
    ) -> Result<Option<Box<gyrobeam_exact::ExactStructure>>, Failure> {
        Ok(gyrobeam::structure_solver::choose_for(
            model,
            self.method(),
            self.keep.is_some(),
        )?)
    }
}

fn mark(w: gyrobeam::pde::Whirl) -> char {
    match w {
        gyrobeam::pde::Whirl::Forward => 'F',
        gyrobeam::pde::Whirl::Backward => 'B',
        gyrobeam::pde::Whirl::None => ' ',
    }
}

/// The critical speeds of `campbell --orders` on the branches of `at` (the solver's report at
/// one speed), swept for the first driven part of `r`; `None` without orders.
fn orders_rows<E: std::error::Error + 'static>(
    model: &st::StructureModel,
    r: &st::StructureCampbell,
    orders: &[f64],
    spins: &[f64],
    modes: usize,
    at: impl FnMut(f64) -> Result<st::StructureCampbell, E>,
) -> Result<Option<Vec<gyrobeam_response::CriticalSpeed>>, Failure> {
    if orders.is_empty() {
        return Ok(None);
    }
    let rotor = r
        .driven
        .first()
        .ok_or_else(|| Failure("--orders: the model has no rotor or CMG to sweep".into()))?;
    let mut rows =
        gyrobeam::structure_solver::structure_critical_speeds(at, rotor, orders, spins, modes)?;
    add_shares(model, r, &mut rows)?;
    Ok(Some(rows))
}

/// The load shares of each row (`gyrobeam_response::participation`) from the structure's
/// modal model (the one `critical-speeds` searches), in the listed mode nearest the
/// crossing's frequency at its speed. Left absent when the sweep drives several parts (a
/// group) or a part the modal model has no rotor for.
fn add_shares(
    model: &st::StructureModel,
    r: &st::StructureCampbell,
    rows: &mut [gyrobeam_response::CriticalSpeed],
) -> Result<(), Failure> {
    let [driven] = r.driven.as_slice() else {
        return Ok(());
    };
    if rows.is_empty() {
        return Ok(());
    }
    let parts =
        gyrobeam_response::StructureParts::new(model).map_err(|e| Failure(e.to_string()))?;
    let Some(rotor) = parts.system.rotors().iter().position(|p| &p.name == driven) else {
        return Ok(());
    };
    let keep = parts
        .modes_to_keep(None)
        .map_err(|e| Failure(e.to_string()))?;
    let modal = parts
        .modal_model(model, keep)
        .map_err(|e| Failure(e.to_string()))?;
    for row in rows.iter_mut() {
        let w = row.frequency_hz * std::f64::consts::TAU;
        if let Some(sh) = gyrobeam_response::shares_near(&modal, rotor, row.speed_rad_s, w)
            .map_err(|e| Failure(e.to_string()))?
        {
            row.set_shares(sh);
        }
    }
    Ok(())
}

/// `gyrobeam campbell` on a structure.
pub(crate) fn campbell(
    model: &st::StructureModel,
    flags: &StructureFlags,
    valid: &ValidCampbell,
    orders: &[f64],
    format: Format,
) -> Result<String, Failure> {
    let speeds = &Speeds {
        spins_rad_s: valid.spins_rad_s().to_vec(),
        file: valid.file_speeds(),
    };
    let spins = valid.spins_rad_s();
    let modes = valid.request().modes;
    let sel = valid.selection().clone();
    let (r, rows) = match flags.solver(model)? {
        Some(e) => {
            valid.check_exact(&e)?;
            let r = e.campbell(&sel, spins, modes)?;
            let rows = orders_rows(model, &r, orders, spins, modes, |s| {
                e.campbell(&sel, &[s], modes)
            })?;
            (r, rows)
        }
        None => {
            let a = st::StructureAnalysis::new(model, modes, &valid.fe_options())?;
            valid.check_fe(&a)?;
            let r = st::campbell(&a, &sel, spins, modes)?;
            let rows = orders_rows(model, &r, orders, spins, modes, |s| {
                st::campbell(&a, &sel, &[s], modes)
            })?;
            (r, rows)
        }
    };
    say_read(model);
    let mut s = String::new();
    match format {
        Format::Json => {
            s = crate::cli_io::json_text(&r, false);
        }
        Format::Csv => {
            s.push_str("spin_rad_s,mode,frequency_hz,whirl,branch");
            for name in r.whirl_by_rotor.keys() {
                s.push_str(&format!(",whirl_{name}"));
            }
            s.push('\n');
            for (j, spin) in r.spin_rad_s.iter().enumerate() {
                for k in 0..modes {
                    s.push_str(&format!(
                        "{spin},{},{:e},{},{}",
                        k + 1,
                        r.frequency_hz[j][k],
                        r.whirl[j][k],
                        r.branch[j][k]
                    ));
                    for w in r.whirl_by_rotor.values() {
                        s.push_str(&format!(",{}", w[j][k]));
                    }
                    s.push('\n');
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
                s.push_str(&crate::cli_campbell::num(*spin, 12, 4));
                for k in 0..modes {
                    s.push_str(&format!(
                        " {} {}",
                        crate::cli_campbell::num(r.frequency_hz[j][k], 11, 6),
                        mark(r.whirl[j][k])
                    ));
                }
                s.push('\n');
            }
            let main = r
                .driven
                .first()
                .cloned()
                .or_else(|| model.spinner_names().first().map(|n| n.to_string()));
            s.push_str(&format!(
                "{}; F/B = forward/backward whirl about the axis of {} (counter-clockwise/clockwise seen from +axis)\n",
                speeds.drives(model, &r.driven),
                main.as_deref().unwrap_or("-")
            ));
            s.push_str(&crate::cli_campbell::event_lines(&r.events));
        }
    }
    Ok(match rows {
        Some(rows) => crate::cli_campbell::with_critical_speeds(s, &rows, format),
        None => s,
    })
}

/// `gyrobeam modes` on a structure.
pub(crate) fn modes(
    model: &st::StructureModel,
    flags: &StructureFlags,
    valid: &ValidModes,
    format: Format,
) -> Result<String, Failure> {
    let spin = valid.spin_rad_s();
    let speeds = &Speeds {
        spins_rad_s: vec![spin],
        file: valid.file_speeds(),
    };
    let (modes, points) = (valid.request().modes, valid.request().points);
    let sel = valid.selection().clone();
    let (r, json) = match flags.solver(model)? {
        Some(e) => {
            valid.check_exact(&e)?;
            let x = e.modes(&sel, spin, modes, points)?;
            let json = crate::cli_io::json_text(&x, false);
            (x.report, json)
        }
        None => {
            let a = st::StructureAnalysis::new(model, modes, &valid.fe_options())?;
            valid.check_fe(&a)?;
            let r = st::modes(&a, &sel, spin, modes)?;
            let json = crate::cli_io::json_text(&r, false);
            (r, json)
        }
    };
    say_read(model);
    let mut s = String::new();
    let c = |z: &st::Complex64| format!("{:e},{:e}", z.re, z.im);
    match format {
        Format::Json => s = json,
        Format::Csv => {
            s.push_str("mode,frequency_hz,whirl,node,ux_re,ux_im,uy_re,uy_im,uz_re,uz_im,rx_re,rx_im,ry_re,ry_im,rz_re,rz_im\n");
            for m in &r.modes {
                for n in &m.nodes {
                    let v: Vec<String> = n
                        .displacement_m
                        .iter()
                        .chain(&n.rotation_rad)
                        .map(c)
                        .collect();
                    s.push_str(&format!(
                        "{},{:e},{},{},{}\n",
                        m.index,
                        m.frequency_hz,
                        m.whirl,
                        n.node,
                        v.join(",")
                    ));
                }
            }
        }
        Format::Table => {
            let at = if speeds.file {
                speeds.drives(model, &[])
            } else {
                format!("spin {} rad/s", gyrobeam::numerics::compact(r.spin_rad_s))
            };
            s.push_str(&format!("{at}; shapes: {}\n", r.normalisation));
            for m in &r.modes {
                // A 0 Hz mode (a rigid motion at zero spin) has no period.
                let period = if m.period_s.is_finite() {
                    format!("{:.4} s", m.period_s)
                } else {
                    "none (0 Hz)".to_string()
                };
                s.push_str(&format!(
                    "\nmode {}: {:.6} Hz, period {period}, whirl {}\n",
                    m.index, m.frequency_hz, m.whirl
                ));
                for (name, e) in &m.ellipses {
                    s.push_str(&format!(
                        "  {name:>14}: shaft-tip ellipse {:.4e} x {:.4e} rad, {}\n",
                        e.semi_major_rad, e.semi_minor_rad, e.whirl
                    ));
                }
                let ke = &m.kinetic_energy_share;
                let shares: Vec<String> = ke
                    .by_member
                    .iter()
                    .chain(&ke.by_rigid_body)
                    .chain(&ke.by_rotor)
                    .map(|(k, v)| format!("{k} {:.1}%", 100.0 * v))
                    .collect();
                s.push_str(&format!("  kinetic energy: {}\n", shares.join(", ")));
                s.push_str(&format!(
                    "  {:>14} {:>26} {:>26}\n",
                    "node", "|u| [m] (x, y, z)", "|theta| [rad] (x, y, z)"
                ));
                for n in &m.nodes {
                    let a = n.displacement_m.map(|z| z.norm());
                    let b = n.rotation_rad.map(|z| z.norm());
                    s.push_str(&format!(
                        "  {:>14} {:>8.2e} {:>8.2e} {:>8.2e} {:>8.2e} {:>8.2e} {:>8.2e}\n",
                        n.node, a[0], a[1], a[2], b[0], b[1], b[2]
                    ));
                }
            }
        }
    }
    Ok(s)
}

/// `gyrobeam matrices`: write the assembled matrices of a structure model.
#[derive(clap::Args, Debug)]
pub(crate) struct MatricesArgs {
    /// Structure model file.
    #[arg(long)]
    config: String,
    /// Output directory (created if absent).
    #[arg(long)]
    out: String,
    /// Write the structure alone (beams and imported matrices: no rigid bodies, rotors,
    /// CMGs, supports) plus a model.json that imports it and attaches them again.
    #[arg(long)]
    structure_only: bool,
}

/// Writes M.mtx, K.mtx, G_<part>.mtx, dofs.csv into `--out`.
pub(crate) fn matrices(args: MatricesArgs) -> Result<(), Failure> {
    let config = Some(args.config.clone());
    let model = structure_config(&config)?
        .ok_or_else(|| Failure(format!("--config {}: not a structure model (a beam model has no matrices to export; see `gyrobeam model --example`)", args.config)))?;
    let sys = st::AssembledSystem::new(&model);
    let files = if args.structure_only {
        st::export_structure_files(&model)
            .map_err(|e| Failure(format!("--config {}: {e}", args.config)))?
    } else {
        st::export_files(&model, &sys)
    };
    // The whole set or nothing: staged in the target folder, renamed in when complete.
    let staging = crate::cli_io::Staging::new("--out", std::path::Path::new(&args.out))?;
    for (name, text) in files {
        let p = staging.dir().join(&name);
        std::fs::write(&p, text)
            .map_err(|e| Failure(format!("--out {}: {e}", staging.landed(&p).display())))?;
    }
    staging.commit()?;
    say_read(&model);
    if args.structure_only {
        eprintln!(
            "gyrobeam: wrote the structure alone and model.json (imports it, attaches the rest) to {}",
            args.out
        );
    } else {
        eprintln!("gyrobeam: wrote {} coordinates to {}", sys.dim(), args.out);
    }
    Ok(())
}

/// `gyrobeam simulate`: the time response of a structure to rotor speed profiles and CMG
/// gimbal-rate commands.
#[derive(clap::Args, Debug)]
pub(crate) struct SimulateArgs {
    /// Structure model file.
    #[arg(long)]
    config: String,
    /// A rotor's speed profile, NAME=KIND:... (repeatable), KIND one of
    /// `step:FROM:TO:AT_S` (FROM rad/s before AT_S, TO after), `ramp:FROM:TO:END_S` (linear
    /// from FROM at t = 0 to TO at END_S, held after), `sine:MEAN:AMP:FREQ_HZ`,
    /// `csv:PATH` (lines `t_s,spin_rad_s`, linear between, held outside). Rotors not named
    /// hold their file speed; CMG rotors always do.
    #[arg(long)]
    profile: Vec<String>,
    /// A CMG's gimbal-rate command [rad/s], NAME=KIND:... (repeatable), the kinds of
    /// --profile; the servo tracks the commanded angle (the rate's integral from t = 0).
    /// CMGs not named hold their gimbal at zero.
    #[arg(long)]
    gimbal_rate: Vec<String>,
    /// End time [s].
    #[arg(long, default_value_t = 1.0, value_parser = crate::cli_args::finite)]
    duration: f64,
    /// Time step [s].
    #[arg(long, default_value_t = 1e-3, value_parser = crate::cli_args::finite)]
    dt: f64,
    /// Print every N-th step.
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u64).range(1..=1_000_000_000))]
    every: u64,
    /// Refuse runs with more than this many steps x coordinates.
    #[arg(long, default_value_t = st::WORK_LIMIT, value_parser = crate::cli_args::finite)]
    max_work: f64,
    /// Output format (table or json).
    #[arg(long, value_enum, default_value_t = Format::Table)]
    format: Format,
}

/// Runs `gyrobeam simulate`.
pub(crate) fn simulate(args: SimulateArgs) -> Result<(), Failure> {
    crate::no_csv(args.format, "simulate")?;
    let config = Some(args.config.clone());
    let model = structure_config(&config)?.ok_or_else(|| {
        Failure(format!(
            "--config {}: not a structure model (see `gyrobeam model --example`)",
            args.config
        ))
    })?;
    let mut params = st::SimulationParams::default()
        .duration_s(args.duration)
        .step_s(args.dt)
        .every(args.every as usize)
        .max_work(args.max_work);
    for p in &args.profile {
        let (name, spec) = p
            .split_once('=')
            .ok_or_else(|| Failure(format!("--profile {p}: expected NAME=KIND:...")))?;
        let prof = st::SpinProfile::parse(st::Param::Profile, spec)?;
        params = params.profile(name, prof);
    }
    for p in &args.gimbal_rate {
        let (name, spec) = p
            .split_once('=')
            .ok_or_else(|| Failure(format!("--gimbal-rate {p}: expected NAME=KIND:...")))?;
        let prof = st::SpinProfile::parse(st::Param::GimbalRate, spec)?;
        params = params.gimbal_rate(name, prof);
    }
    let sim = st::simulate(&model, &params)?;
    say_read(&model);
    let mut s = String::new();
    match args.format {
        Format::Json => {
            let nodes: serde_json::Map<String, serde_json::Value> = sim
                .node_displacement_m
                .iter()
                .map(|(n, v)| (n.clone(), serde_json::json!(v)))
                .collect();
            let spins: serde_json::Map<String, serde_json::Value> = sim
                .spin_rad_s
                .iter()
                .map(|(n, v)| (n.clone(), serde_json::json!(v)))
                .collect();
            let gimbals: serde_json::Map<String, serde_json::Value> = sim
                .gimbal_angle_rad
                .iter()
                .map(|(n, v)| (n.clone(), serde_json::json!(v)))
                .collect();
            let v = serde_json::json!({
                "t_s": sim.t_s,
                "angular_momentum_kg_m2_s": sim.angular_momentum_kg_m2_s,
                "frame_rotation_rad": sim.frame_rotation_rad,
                "node_displacement_m": nodes,
                "spin_rad_s": spins,
                "gimbal_angle_rad": gimbals,
            });
            s = crate::cli_io::json_text(&v, false);
        }
        _ => {
            s.push_str(&format!(
                "{:>10} {:>14} {:>14} {:>14} {:>14} {:>14} {:>14}\n",
                "t_s",
                "hx_kg_m2_s",
                "hy_kg_m2_s",
                "hz_kg_m2_s",
                "rot_x_rad",
                "rot_y_rad",
                "rot_z_rad"
            ));
            for (k, t) in sim.t_s.iter().enumerate() {
                let h = sim.angular_momentum_kg_m2_s[k];
                let r = sim.frame_rotation_rad[k];
                s.push_str(&format!(
                    "{t:>10.4} {:>14.6e} {:>14.6e} {:>14.6e} {:>14.6e} {:>14.6e} {:>14.6e}\n",
                    h[0], h[1], h[2], r[0], r[1], r[2]
                ));
            }
        }
    }
    crate::emit(&None, &s)
}
