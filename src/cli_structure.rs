//! The structure-model side of the command line: `model --example`, and `campbell` /
//! `modes` when `--config` names a structure file. Parsing and printing only; the work
//! is in `gyrobeam_structure`.

use gyrobeam_structure as st;

use crate::{Failure, Format};

/// Flags that only structure models use.
#[derive(clap::Args, Debug, Default)]
pub(crate) struct StructureFlags {
    /// Structure models: the rotors/CMGs that --spin drives (comma separated; default all,
    /// the others keep their file speed).
    #[arg(long, value_delimiter = ',')]
    rotor: Vec<String>,
    /// Structure models: the solver (`fe`, the finite-element method).
    #[arg(long, value_enum)]
    method: Option<Method>,
    /// Structure models: frozen modes kept in the reduced problem (default 3x --modes, at
    /// least 60).
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=100_000))]
    keep: Option<u32>,
}

#[derive(Clone, Copy, Debug, clap::ValueEnum, PartialEq, Eq)]
enum Method {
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

/// `Some(model)` if `--config` names a structure file (said on stderr), `None` for a beam
/// model file or no file.
pub(crate) fn structure_config(
    config: &Option<String>,
) -> Result<Option<st::StructureModel>, Failure> {
    let Some(path) = config else { return Ok(None) };
    let Ok(text) = std::fs::read_to_string(path) else {
        return Ok(None); // the beam path reports the I/O error
    };
    if st::detect_kind(&text).ok() != Some(st::ModelKind::Structure) {
        return Ok(None);
    }
    let model = st::StructureModel::from_json_str(&text)
        .map_err(|e| Failure(format!("--config {path}: {e}")))?;
    Ok(Some(model))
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

impl StructureFlags {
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

    fn analysis(
        &self,
        model: &st::StructureModel,
        modes: usize,
    ) -> Result<(st::StructureAnalysis, st::SpinSelection), Failure> {
        let _ = self.method; // `fe` is the only solver for structures
        let mut opts = st::FeOptions::default();
        if let Some(k) = self.keep {
            opts = opts.keep(k as usize);
        }
        let a = st::StructureAnalysis::new(model, modes, &opts)?;
        let sel = st::SpinSelection::new(&a, &self.rotor)?;
        Ok((a, sel))
    }
}

fn mark(w: gyrobeam::pde::Whirl) -> char {
    match w {
        gyrobeam::pde::Whirl::Forward => 'F',
        gyrobeam::pde::Whirl::Backward => 'B',
        gyrobeam::pde::Whirl::None => ' ',
    }
}

/// `gyrobeam campbell` on a structure.
pub(crate) fn campbell(
    model: &st::StructureModel,
    flags: &StructureFlags,
    spins: &[f64],
    modes: usize,
    format: Format,
) -> Result<String, Failure> {
    let (a, sel) = flags.analysis(model, modes)?;
    let r = st::campbell(&a, &sel, spins, modes)?;
    say_read(model);
    let mut s = String::new();
    match format {
        Format::Json => {
            s = serde_json::to_string(&r).expect("report serialises");
            s.push('\n');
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
            s.push_str(&format!(
                "spin drives: {}; F/B = forward/backward whirl about the axis of {} (counter-clockwise/clockwise seen from +axis)\n",
                r.driven.join(", "),
                r.driven.first().map_or("-", String::as_str)
            ));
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
    Ok(s)
}

/// `gyrobeam modes` on a structure.
pub(crate) fn modes(
    model: &st::StructureModel,
    flags: &StructureFlags,
    spin: f64,
    modes: usize,
    format: Format,
) -> Result<String, Failure> {
    let (a, sel) = flags.analysis(model, modes)?;
    let r = st::modes(&a, &sel, spin, modes)?;
    say_read(model);
    let mut s = String::new();
    let c = |z: &st::Complex64| format!("{:e},{:e}", z.re, z.im);
    match format {
        Format::Json => {
            s = serde_json::to_string(&r).expect("report serialises");
            s.push('\n');
        }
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
            s.push_str(&format!(
                "spin {} rad/s; shapes: {}\n",
                r.spin_rad_s, r.normalisation
            ));
            for m in &r.modes {
                s.push_str(&format!(
                    "\nmode {}: {:.6} Hz, period {:.4} s, whirl {}\n",
                    m.index, m.frequency_hz, m.period_s, m.whirl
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
}

/// Writes M.mtx, K.mtx, G_<part>.mtx, dofs.csv into `--out`.
pub(crate) fn matrices(args: MatricesArgs) -> Result<(), Failure> {
    let config = Some(args.config.clone());
    let model = structure_config(&config)?
        .ok_or_else(|| Failure(format!("--config {}: not a structure model (a beam model has no matrices to export; see `gyrobeam model --example`)", args.config)))?;
    let sys = st::AssembledSystem::new(&model);
    std::fs::create_dir_all(&args.out).map_err(|e| Failure(format!("--out {}: {e}", args.out)))?;
    for (name, text) in st::export_files(&model, &sys) {
        let p = std::path::Path::new(&args.out).join(&name);
        std::fs::write(&p, text).map_err(|e| Failure(format!("--out {}: {e}", p.display())))?;
    }
    say_read(&model);
    eprintln!("gyrobeam: wrote {} coordinates to {}", sys.dim(), args.out);
    Ok(())
}
