//! Convergence of the finite elements of a structure to the exact (dynamic-stiffness)
//! frequencies against elements per member, for the four example models.

use gyrobeam_exact::{ExactModel, Frame};
use gyrobeam_structure::{examples, FeOptions, StructureAnalysis, StructureModel};

use crate::convergence::{convergence_figure, ConvergenceCurve, ConvergenceFamily};
use crate::error::FiguresError;
use crate::layout::BuiltFigure;
use crate::structure_data::{exact_err, structure_err};

/// Elements per member of the convergence study.
pub const STRUCTURE_MESHES: [usize; 7] = [2, 3, 4, 6, 8, 12, 16];
/// Nonzero modes per example.
pub const STRUCTURE_CONVERGENCE_MODES: usize = 5;
/// Frozen modes of the reduced gyroscopic problem. Measured on the four examples at 2-16
/// elements per member: 60 and 150 agree to about 1e-11 relative on the drawn modes (the
/// truncation error), while keeping every mode lets the highest axial frequencies of short
/// elements (about 1e7 rad/s) into the reduced eigenproblem, whose rounding
/// ($\varepsilon\lVert A\rVert$) then reaches 1e-8 relative on the lowest modes and bends the
/// curves.
pub const FROZEN_MODES: usize = 60;
/// Errors below this are rounding, not discretisation: no order is read from them.
const ROUNDING_FLOOR: f64 = 1e-10;

/// Relative errors of the first [`STRUCTURE_CONVERGENCE_MODES`] nonzero finite-element
/// frequencies of example `example` (at its file spins) against the exact method, one
/// curve per mode over [`STRUCTURE_MESHES`], with [`FROZEN_MODES`] frozen modes in the
/// reduced gyroscopic problem.
pub fn example_curves(figure: &str, example: &str) -> Result<Vec<ConvergenceCurve>, FiguresError> {
    let text = examples::example(example).ok_or_else(|| FiguresError::Data {
        figure: figure.into(),
        message: format!("no example {example:?}"),
    })?;
    let model = StructureModel::from_json_str(text).map_err(structure_err(figure))?;
    let frame = Frame::from_structure(&model).map_err(exact_err(figure))?;
    let exact = ExactModel::new(&frame).map_err(exact_err(figure))?;
    let z0 = exact.zero_frequency_rule().listed_zeros;
    // The nutation branch may be listed at a positive frequency: take the first nonzero.
    let listed = exact
        .natural_frequencies(z0 + STRUCTURE_CONVERGENCE_MODES + 1)
        .map_err(exact_err(figure))?;
    let chosen: Vec<(usize, f64)> = listed
        .iter()
        .enumerate()
        .filter(|(_, r)| r.omega_rad_s > 0.0)
        .map(|(i, r)| (i, r.omega_rad_s))
        .take(STRUCTURE_CONVERGENCE_MODES)
        .collect();
    let count = chosen.last().map_or(0, |c| c.0 + 1);
    let mut errors = vec![Vec::new(); chosen.len()];
    for &n in &STRUCTURE_MESHES {
        let mut spec = model.spec().clone();
        for b in &mut spec.beams {
            b.elements = n;
        }
        let m = StructureModel::new(spec).map_err(structure_err(figure))?;
        let fe = StructureAnalysis::new(&m, count, &FeOptions::default().keep(FROZEN_MODES))
            .map_err(structure_err(figure))?;
        let s = fe.reduced.spectrum_first(&m.file_spins_rad_s(), count);
        if s.zero_listed != z0 || s.omega_rad_s.len() < count {
            return Err(FiguresError::Data {
                figure: figure.into(),
                message: format!(
                    "{example} at {n} elements per member: {} frequencies with {} listed zeros, the exact method lists {z0}",
                    s.omega_rad_s.len(),
                    s.zero_listed
                ),
            });
        }
        for (c, &(i, w)) in chosen.iter().enumerate() {
            errors[c].push(((s.omega_rad_s[i] - w) / w).abs());
        }
    }
    let sizes: Vec<f64> = STRUCTURE_MESHES.iter().map(|&n| n as f64).collect();
    Ok(chosen
        .iter()
        .zip(errors)
        .map(|(&(i, _), e)| {
            // Order of the finest pair above the rounding floor.
            let observed_order = (1..e.len()).rev().find_map(|j| {
                (e[j] > ROUNDING_FLOOR && e[j - 1] > e[j])
                    .then(|| (e[j - 1] / e[j]).ln() / (sizes[j] / sizes[j - 1]).ln())
            });
            ConvergenceCurve {
                mode: i + 1,
                sizes: sizes.clone(),
                relative_error: e,
                observed_order,
            }
        })
        .collect())
}

/// The structure convergence figure: the four examples on a 2 x 2 grid.
pub fn convergence(name: &str) -> Result<BuiltFigure, FiguresError> {
    let mut families = Vec::new();
    for example in examples::NAMES {
        families.push(ConvergenceFamily {
            title: format!("{example} (file spins)"),
            size_label: "elements per member".into(),
            key: example.into(),
            curves: example_curves(name, example)?,
        });
    }
    let mut built = convergence_figure(
        name,
        &format!(
            "Finite elements against the exact dynamic-stiffness method: first {STRUCTURE_CONVERGENCE_MODES} nonzero modes of each example"
        ),
        &families,
    );
    for p in &mut built.figure.panels {
        p.y_axis.label = "relative frequency error |ω − ω_{ex}| / ω_{ex}".into();
    }
    let cols = 2;
    let rows = built.figure.panels.len().div_ceil(cols);
    built.figure.grid = (rows, cols);
    built.figure.width_px = 760 * cols as u32;
    built.figure.height_px = 760 * rows as u32;
    Ok(built)
}
