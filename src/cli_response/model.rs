//! The model a response command works on, built from its arguments, and the work limits
//! checked before each command starts.

use super::*;

pub(super) fn parse_branches(s: &str) -> Result<usize, String> {
    let max = gyrobeam::campbell::MAX_MODES;
    match s.trim().parse::<usize>() {
        Ok(n) if (1..=max).contains(&n) => Ok(n),
        _ => Err(format!("must be an integer in 1..={max}, got {s:?}")),
    }
}

pub(super) fn check(name: &str, v: f64, ok: bool, req: &str) -> Result<(), String> {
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
pub(super) struct Built {
    pub(super) modal: ModalModel,
    /// The closed-form beam (`None` for a structure model).
    pub(super) beam: Option<gyrobeam::pde::Model>,
    /// Index of the rotor `--spin` drives.
    pub(super) rotor: usize,
}

impl Built {
    /// The speed of a one-speed command: `--spin`, else the driven rotor's file speed
    /// (a structure file's rotors run at their file speeds without `--spin`; the beam
    /// model has none).
    pub(super) fn speed(&self, spin: Option<f64>) -> Result<f64, String> {
        match spin {
            Some(w) => Ok(w),
            None if self.beam.is_some() => Err(crate::spin_required().0),
            None => Ok(self
                .modal
                .system
                .rotors()
                .get(self.rotor)
                .map_or(0.0, |r| r.spin_rad_s)),
        }
    }

    /// The rotor speeds with the driven rotor at `spin`.
    pub(super) fn spins(&self, spin: f64) -> Vec<f64> {
        self.modal.system.spins_with(Some(self.rotor), spin)
    }
}

/// Whether `m.config` is a beam model (or absent: the thesis beam), decided as [`build`]
/// decides it.
pub(super) fn is_beam(m: &ModelArgs) -> bool {
    m.config.as_ref().is_none_or(|p| {
        std::fs::read_to_string(p).map_or(true, |text| {
            gyrobeam_structure::detect_kind(&text).ok()
                != Some(gyrobeam_structure::ModelKind::Structure)
        })
    })
}

/// [`build`] for a one-speed command: the model and its speed, `--spin` or, without it,
/// the driven rotor's file speed ([`Built::speed`]).
pub(super) fn build_at(
    m: &ModelArgs,
    spin: Option<f64>,
    dense: bool,
) -> Result<(Built, f64), String> {
    let built = build(m, spin.unwrap_or(0.0), spin.map_or(0.0, f64::abs), dense)?;
    let speed = built.speed(spin)?;
    Ok((built, speed))
}

pub(super) fn build(m: &ModelArgs, spin: f64, top_spin: f64, dense: bool) -> Result<Built, String> {
    let asked = request::DampingRequest::new(m.damping, m.rayleigh_alpha, m.rayleigh_beta);
    let damping = asked.validate().map_err(cli_text)?;
    request::check_value(gyrobeam_structure::Param::Spin, spin, true, "finite")
        .map_err(cli_text)?;
    let damping_given = asked.given();
    // The one structure-file reader of the command line: `imported` paths are relative
    // to the model file, not to the working directory.
    let structure = crate::cli_config::structure_config(&m.config).map_err(|e| e.0)?;
    // A structure is assembled once: its system here, its reduction below from the same
    // assembly.
    let mut parts = None;
    let (mut sys, beam, sm) = match structure {
        Some(sm) => {
            if sm.rotors().is_empty() && sm.cmgs().is_empty() {
                return Err("--config: the structure has no rotor or CMG to drive".into());
            }
            let p = gyrobeam_response::StructureParts::new(&sm)
                .map_err(|e| format!("--config: {e}"))?;
            let sys = p.system.clone();
            parts = Some(p);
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
            gyrobeam::check_beam_spin(&model, gyrobeam_structure::Param::Spin, top_spin)
                .map_err(cli_text)?;
            let sys = gyrobeam_response::thesis_beam_system(&model, m.elements as usize, spin)
                .map_err(|e| format!("--config: {e}"))?;
            (sys, Some(model), None)
        }
    };
    let rotor = match &m.rotor {
        Some(name) => sys.rotor_index("--rotor", name).map_err(cli_text)?,
        None => 0,
    };
    if let Some(model) = &sm {
        let name = sys.rotors()[rotor].name.clone();
        model
            .check_spin(gyrobeam_structure::Param::Spin, &[name], top_spin)
            .map_err(cli_text)?;
    }
    if damping_given || beam.is_some() {
        sys.damping = damping;
    }
    sys.damping
        .validate("--config: damping")
        .map_err(cli_text)?;
    for (k, text) in m.los.iter().enumerate() {
        let field = format!("--los[{k}]");
        let (name, terms) = text
            .split_once('=')
            .ok_or_else(|| format!("{field}: expected NAME=OUTPUT:WEIGHT,..."))?;
        // The model file's name rule: a line of sight can never be named like an output
        // (`NODE.ux`), which would shadow it.
        gyrobeam_structure::check_name(&field, name.trim()).map_err(cli_text)?;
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
            .map_err(cli_text)?;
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
            let keep = match &parts {
                Some(p) => p.modes_to_keep(modes).map_err(cli_text)?,
                None => modes.unwrap_or(gyrobeam_response::STRUCTURE_MODES),
            };
            ModalModel::new(&sys, Some(keep)).map_err(cli_text)?
        }
        Some(model) => {
            let parts = match parts {
                Some(p) => p,
                None => gyrobeam_response::StructureParts::new(model)
                    .map_err(|e| format!("--config: {e}"))?,
            };
            let keep = parts.modes_to_keep(modes).map_err(cli_text)?;
            let mut modal = parts
                .modal_model(model, keep)
                .map_err(|e| format!("--config: {e}"))?;
            // The reduction copies the file's system: carry the flags' damping and lines of
            // sight over by rebuilding from the same reduction.
            if damping_given || !m.los.is_empty() {
                modal = modal.with_system(&sys).map_err(cli_text)?;
            }
            modal
        }
        None => ModalModel::new(&sys, modes).map_err(cli_text)?,
    };
    Ok(Built { modal, beam, rotor })
}

pub(super) fn check_names(
    sys: &LinearGyroscopicSystem,
    inputs: &[String],
    outputs: &[String],
    fi: &str,
    fo: &str,
) -> Result<(), String> {
    for i in inputs {
        input_load(sys, fi, i, &[1.0]).map_err(cli_text)?;
    }
    for o in outputs {
        sys.output(fo, o).map_err(cli_text)?;
    }
    Ok(())
}
