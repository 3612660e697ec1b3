//! Finite-element modes matched to closed-form branches by mode shape and whirl, not by
//! index: at each spin every FE mode is compared with every closed-form mode of the same
//! whirl (any whirl at rest) through the shape correlation
//! $c = |\langle a, b\rangle| / (\|a\|\,\|b\|)$ of the stacked profiles
//! $[u_1(z_i);\ \psi(z_i)\cdot 1\,\mathrm{m}]$ at the FE stations, and pairs are taken in
//! decreasing correlation, one to one. A pair with $c <$ [`MIN_CORRELATION`] is left
//! unmatched.

use gyrobeam_fe::{FrozenModes, StructuralModel};
use gyrobeam_pde::{ModeShape, Model, Whirl};

use crate::branch::FrequencyBranch;
use crate::error::{self, FiguresError};

/// Correlation below which a finite-element mode is not matched to any branch.
pub const MIN_CORRELATION: f64 = 0.8;

/// Finite-element modes at a set of spins with the closed-form branch each one matches.
#[derive(Debug, Clone, PartialEq)]
pub struct MatchedFeModes {
    /// The FE modes as branches in FE index order (the CSV's rows).
    pub branches: Vec<FrequencyBranch>,
    /// `matched[k][j]`: the closed-form mode (1-based) FE mode `k + 1` matches at spin `j`,
    /// with its correlation.
    pub matched: Vec<Vec<Option<(usize, f64)>>>,
}

/// $|\langle a, b\rangle| / (\|a\|\|b\|)$, 0 for a zero vector.
pub fn shape_correlation(a: &[f64], b: &[f64]) -> f64 {
    let dot: f64 = a.iter().zip(b).map(|(x, y)| x * y).sum();
    let na: f64 = a.iter().map(|x| x * x).sum::<f64>().sqrt();
    let nb: f64 = b.iter().map(|x| x * x).sum::<f64>().sqrt();
    if na > 0.0 && nb > 0.0 {
        (dot.abs() / (na * nb)).min(1.0)
    } else {
        0.0
    }
}

fn compatible(a: Whirl, b: Whirl) -> bool {
    a == b || a == Whirl::None || b == Whirl::None
}

/// The first `modes` spinning modes of `s` (frozen-rotor modes `frozen`, all kept) at each
/// spin of `spins`, matched to the first `modes + 2` closed-form modes of `model`.
pub fn matched_fe_modes(
    name: &str,
    model: &Model,
    s: &StructuralModel,
    frozen: &FrozenModes,
    spins: &[f64],
    modes: usize,
) -> Result<MatchedFeModes, FiguresError> {
    // The workspace's one full modal model (every frozen mode kept), as behind
    // `gyrobeam_fe::campbell_of`, here for its mode shapes too.
    let gm = gyrobeam_fe::full_modal_model_of(s, frozen, modes).map_err(error::fe(name))?;
    let nb = frozen.bending.shapes.ncols();
    let nt = frozen.torsion.shapes.ncols();
    let u_basis = &s.displacement_map * &frozen.bending.shapes;
    let psi_basis = &s.twist_map * &frozen.torsion.shapes;
    let mut branches: Vec<FrequencyBranch> = (1..=modes)
        .map(|mode| FrequencyBranch {
            mode,
            spin_rad_s: spins.to_vec(),
            frequency_hz: Vec::new(),
            whirl: Vec::new(),
        })
        .collect();
    let mut matched = vec![Vec::with_capacity(spins.len()); modes];
    for &spin in spins {
        let fe = gm.modes(spin, modes).map_err(error::fe(name))?;
        let cf = gyrobeam_campbell::natural_frequencies(model, spin, modes + 2)
            .map_err(error::campbell(name))?;
        // A zero-frequency (rigid, at rest) closed-form mode has no elastic shape: it
        // matches the FE mode of zero frequency.
        let cf_profiles: Vec<Option<Vec<f64>>> = cf
            .iter()
            .map(|f| {
                if f.omega_rad_s <= 0.0 {
                    return Ok(None);
                }
                let shape = ModeShape::new(model, spin, f.omega_rad_s).map_err(error::pde(name))?;
                let u = s.stations_m.iter().map(|&z| shape.bending(z));
                let p = s.stations_m.iter().map(|&z| shape.torsion(z));
                Ok(Some(u.chain(p).collect()))
            })
            .collect::<Result<_, FiguresError>>()?;
        let mut pairs = Vec::new();
        for (k, m) in fe.iter().enumerate() {
            let padded = |v: &[f64], n: usize| {
                let mut x = nalgebra::DVector::zeros(n);
                for (xi, vi) in x.iter_mut().zip(v) {
                    *xi = *vi;
                }
                x
            };
            let eta = padded(&m.bending_coordinates, nb);
            let zeta = padded(&m.torsion_coordinates, nt);
            let profile: Vec<f64> = (&u_basis * eta)
                .iter()
                .chain((&psi_basis * zeta).iter())
                .copied()
                .collect();
            for (c, f) in cf.iter().enumerate() {
                if compatible(m.whirl, f.whirl) {
                    let corr = match &cf_profiles[c] {
                        Some(p) => shape_correlation(&profile, p),
                        None if m.omega_rad_s <= 0.0 => 1.0,
                        None => 0.0,
                    };
                    pairs.push((corr, k, c));
                }
            }
            branches[k].frequency_hz.push(m.frequency_hz);
            branches[k].whirl.push(m.whirl);
        }
        pairs.sort_by(|a, b| b.0.total_cmp(&a.0));
        let mut fe_taken = vec![None; fe.len()];
        let mut cf_taken = vec![false; cf.len()];
        for (corr, k, c) in pairs {
            if corr >= MIN_CORRELATION && fe_taken[k].is_none() && !cf_taken[c] {
                fe_taken[k] = Some((c + 1, corr));
                cf_taken[c] = true;
            }
        }
        for (k, t) in fe_taken.into_iter().enumerate() {
            matched[k].push(t);
        }
    }
    Ok(MatchedFeModes { branches, matched })
}
