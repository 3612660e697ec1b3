//! The Campbell diagram of a discretisation, in the report type of the closed form
//! ([`gyrobeam_campbell::CampbellReport`]), so both are printed, compared and plotted the
//! same way.
//!
//! The frozen modes are computed once; each spin is then the rank-two gyroscopic count of
//! [`crate::spinning`] over all of them (the full discretised model, modal coordinates).
//! Branch events are found by the closed form's rule
//! ([`gyrobeam_campbell::branch_events`]).

use gyrobeam_campbell::{CampbellReport, NaturalFrequency};

use crate::{FeError, FrozenModes, GyroscopicModalModel, Keep, StructuralModel};

/// The full modal model of `s` (all frozen modes kept) and a check that it has `modes`
/// natural frequencies: the nutation branch plus one per elastic frozen mode; more cannot
/// be bracketed ([`FeError::TooManyModes`]).
pub fn full_modal_model(
    s: &StructuralModel,
    modes: usize,
) -> Result<GyroscopicModalModel, FeError> {
    full_modal_model_of(s, &FrozenModes::new(s)?, modes)
}

/// [`full_modal_model`] from frozen modes already computed for `s`.
pub fn full_modal_model_of(
    s: &StructuralModel,
    fm: &FrozenModes,
    modes: usize,
) -> Result<GyroscopicModalModel, FeError> {
    if modes == 0 {
        return Err(FeError::InvalidArgument {
            name: "modes",
            value: 0.0,
            requirement: ">= 1",
        });
    }
    let gm = GyroscopicModalModel::new(fm, s.model.rotor().spin_inertia_kg_m2, Keep::ALL);
    let available = gm.frequency_count();
    if modes > available {
        return Err(FeError::TooManyModes {
            requested: modes,
            available,
            bending: fm.bending.eigenvalues.len() - fm.bending.rigid,
            torsion: fm.torsion.eigenvalues.len() - fm.torsion.rigid,
            dofs: s.bending_dofs() + s.torsion_dofs(),
        });
    }
    Ok(gm)
}

/// The first `modes` natural frequencies of `s` at each of `spins_rad_s`, with whirl and
/// branch events.
///
/// ```
/// use gyrobeam_fe::{campbell, lumped_model};
/// use gyrobeam_pde::Model;
/// let s = lumped_model(&Model::thesis(), 15).unwrap();
/// let r = campbell(&s, &[0.0, 500.0, 1000.0], 3).unwrap();
/// assert_eq!(r.frequency_hz[0][0], 0.0); // the rigid rotation at zero spin
/// assert_eq!(r.whirl[2][0], gyrobeam_pde::Whirl::Forward);
/// ```
pub fn campbell(
    s: &StructuralModel,
    spins_rad_s: &[f64],
    modes: usize,
) -> Result<CampbellReport, FeError> {
    campbell_of(s, &FrozenModes::new(s)?, spins_rad_s, modes)
}

/// The most modes one FE Campbell diagram lists (`gyrobeam fe campbell --modes`,
/// `FeModel.campbell` in Python).
pub const MAX_CAMPBELL_MODES: usize = 10_000;

/// [`campbell()`] from frozen modes already computed for `s` (e.g. shared by several
/// figures).
pub fn campbell_of(
    s: &StructuralModel,
    frozen: &FrozenModes,
    spins_rad_s: &[f64],
    modes: usize,
) -> Result<CampbellReport, FeError> {
    let gm = full_modal_model_of(s, frozen, modes)?;
    let rows = spins_rad_s
        .iter()
        .map(|&spin| campbell_row(&gm, spin, modes))
        .collect::<Result<Vec<Vec<_>>, FeError>>()?;
    Ok(CampbellReport::from_rows(&s.model, spins_rad_s, &rows))
}

/// One spin's row of a Campbell diagram of `gm`: its first `modes` natural frequencies
/// with whirl, in the closed form's report type (simple roots: the count separates them).
pub fn campbell_row(
    gm: &GyroscopicModalModel,
    spin_rad_s: f64,
    modes: usize,
) -> Result<Vec<NaturalFrequency>, FeError> {
    Ok(gm
        .modes(spin_rad_s, modes)?
        .iter()
        .map(|m| NaturalFrequency {
            index: m.index,
            omega_rad_s: m.omega_rad_s,
            frequency_hz: m.frequency_hz,
            whirl: m.whirl,
            multiplicity: 1,
        })
        .collect())
}
