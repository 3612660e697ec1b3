//! A structure's finite-element frequencies against the exact ones: every beam meshed with
//! the same number of elements, the first natural frequencies compared speed by speed (the
//! structure counterpart of the beam's `gyrobeam_fe::validation`).

use gyrobeam_structure::{FeOptions, SpinSelection, StructureAnalysis, StructureModel};
use serde::Serialize;

use crate::error::{invalid, ExactError};
use crate::structure::ExactStructure;

/// One compared frequency.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MeshValidationRow {
    /// Spin of the driven parts \[rad/s\].
    pub spin_rad_s: f64,
    /// Mode number, 1-based.
    pub mode: usize,
    /// Finite-element frequency \[Hz\].
    pub fe_hz: f64,
    /// Exact frequency \[Hz\].
    pub exact_hz: f64,
    /// $|f_{FE} - f|/f$, or $|f_{FE}|$ \[Hz\] where the exact frequency is 0 Hz.
    pub rel_error: f64,
}

/// The comparison, in the JSON contract of `gyrobeam validate --config STRUCTURE`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MeshValidation {
    /// Which kind of model file was read: `"structure"`.
    pub model_kind: &'static str,
    /// Elements per beam of the finite-element mesh.
    pub elements: usize,
    /// Frozen modes kept in the reduced finite-element problem.
    pub frozen_modes: usize,
    /// Every compared frequency.
    pub rows: Vec<MeshValidationRow>,
    /// The largest relative error.
    pub max_rel_error: f64,
    /// The tolerance checked, if any.
    pub tol: Option<f64>,
    /// Whether `max_rel_error <= tol` (true without a tolerance).
    pub pass: bool,
}

/// A refused element count, naming the request's elements parameter.
fn bad_elements(reason: String) -> ExactError {
    gyrobeam_structure::StructureError::request(gyrobeam_structure::Param::Elements, reason).into()
}

/// `model` with every beam meshed by `elements` finite elements.
pub fn remeshed(model: &StructureModel, elements: usize) -> Result<StructureModel, ExactError> {
    let mut spec = model.spec().clone();
    for b in spec.beams.iter_mut() {
        b.elements = elements;
    }
    StructureModel::new(spec).map_err(|e| bad_elements(e.to_string()))
}

/// Compares the first `modes` frequencies of the finite-element model with `elements`
/// elements per beam (frozen-mode options `options`) with the exact ones, all parts spun
/// at each of `spins_rad_s`.
pub fn validate_mesh(
    model: &StructureModel,
    elements: usize,
    spins_rad_s: &[f64],
    modes: usize,
    options: &FeOptions,
    tol: Option<f64>,
) -> Result<MeshValidation, ExactError> {
    if let Some(t) = tol {
        if !(t.is_finite() && t >= 0.0) {
            return Err(ExactError::InvalidArgument {
                name: "tol",
                value: t,
                requirement: "finite and >= 0",
            });
        }
    }
    if elements == 0 {
        return Err(bad_elements("must be >= 1".into()));
    }
    let exact = ExactStructure::new(model)?;
    let selection = exact.selection(&[])?;
    let reference = exact.frequencies(&selection, spins_rad_s, modes)?;
    let fe_model = remeshed(model, elements)?;
    let fe_err = |e: gyrobeam_structure::StructureError| invalid("finite elements", e.to_string());
    let analysis = StructureAnalysis::new(&fe_model, modes, options).map_err(fe_err)?;
    let fe_sel = SpinSelection {
        driven: selection.driven.clone(),
    };
    let fe =
        gyrobeam_structure::campbell(&analysis, &fe_sel, spins_rad_s, modes).map_err(fe_err)?;
    let mut rows = Vec::with_capacity(spins_rad_s.len() * modes);
    for (j, &spin) in spins_rad_s.iter().enumerate() {
        for k in 0..modes {
            let (f, e) = (fe.frequency_hz[j][k], reference[j][k].frequency_hz);
            rows.push(MeshValidationRow {
                spin_rad_s: spin,
                mode: k + 1,
                fe_hz: f,
                exact_hz: e,
                rel_error: if e > 0.0 { (f - e).abs() / e } else { f.abs() },
            });
        }
    }
    let max = rows.iter().map(|r| r.rel_error).fold(0.0, f64::max);
    Ok(MeshValidation {
        model_kind: "structure",
        elements,
        frozen_modes: fe.frozen_modes,
        rows,
        max_rel_error: max,
        tol,
        pass: tol.is_none_or(|t| max <= t),
    })
}
