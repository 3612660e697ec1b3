//! Campbell diagrams of a structure: natural frequencies against the spin of chosen
//! rotors, each speed certified by the root count, modes tracked across speeds by shape
//! correlation (MAC) of their state vectors.

use std::collections::BTreeMap;

use gyrobeam_campbell::{BranchEvent, EventKind};
use gyrobeam_pde::Whirl;
use num_complex::Complex64;
use serde::Serialize;

use crate::analysis::StructureAnalysis;
use crate::spec::StructureSpec;
use crate::spinning::SpinSpectrum;
use crate::StructureError;

/// Which spinning parts a sweep drives; the others keep their file speed.
#[derive(Debug, Clone, PartialEq)]
pub struct SpinSelection {
    /// Indices into [`crate::StructureModel::spinner_names`].
    pub driven: Vec<usize>,
}

impl SpinSelection {
    /// The parts named (all if `names` is empty); errors name the unknown one.
    pub fn new(analysis: &StructureAnalysis, names: &[String]) -> Result<Self, StructureError> {
        Self::named(&analysis.model, names)
    }

    /// The parts of `model` named (all if `names` is empty), in the order of
    /// [`crate::StructureModel::spinner_names`]; an unknown name is refused naming
    /// [`Param::Rotor`](crate::Param::Rotor). One rule for every solver.
    pub fn named(model: &crate::StructureModel, names: &[String]) -> Result<Self, StructureError> {
        let all = model.spinner_names();
        if names.is_empty() {
            return Ok(SpinSelection {
                driven: (0..all.len()).collect(),
            });
        }
        let mut driven = Vec::new();
        for n in names {
            let i = all
                .iter()
                .position(|a| a == n)
                .ok_or_else(|| StructureError::Request {
                    param: crate::Param::Rotor,
                    reason: format!(
                        "no rotor or CMG named \"{n}\" (the model has: {})",
                        if all.is_empty() {
                            "none".to_string()
                        } else {
                            all.join(", ")
                        }
                    ),
                })?;
            if !driven.contains(&i) {
                driven.push(i);
            }
        }
        Ok(SpinSelection { driven })
    }

    /// No part driven: every rotor and CMG at its file speed (a request without spins,
    /// as the command line without `--spin` and Python without `spins`).
    pub fn file_speeds() -> Self {
        SpinSelection { driven: Vec::new() }
    }

    /// `self`, or [`SpinSelection::file_speeds`] when `file` is true.
    pub fn or_file_speeds(self, file: bool) -> Self {
        if file {
            Self::file_speeds()
        } else {
            self
        }
    }

    /// Refuses a speed of the driven parts above their
    /// [`StructureModel::spin_limit_rad_s`](crate::StructureModel::spin_limit_rad_s),
    /// naming `option` (the analyses check it themselves, so that no front end can skip
    /// the limit the command line's `--spin` obeys; the file speeds were checked when the
    /// model was read).
    pub fn check_speeds(
        &self,
        model: &crate::StructureModel,
        param: impl Into<crate::Param>,
        spins_rad_s: &[f64],
    ) -> Result<(), StructureError> {
        if self.driven.is_empty() {
            return Ok(());
        }
        let all = model.spinner_names();
        let names: Vec<String> = self.driven.iter().map(|&i| all[i].to_string()).collect();
        let top = spins_rad_s.iter().fold(0.0f64, |a, w| a.max(w.abs()));
        model.check_spin(param, &names, top)
    }

    /// The spins of all parts when the driven ones run at `spin_rad_s`.
    pub fn spins(&self, analysis: &StructureAnalysis, spin_rad_s: f64) -> Vec<f64> {
        let mut s = analysis.model.file_spins_rad_s();
        for &i in &self.driven {
            s[i] = spin_rad_s;
        }
        s
    }
}

/// A structure's Campbell diagram in the JSON contract of `gyrobeam campbell`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StructureCampbell {
    /// Which kind of model file was read: `"structure"`.
    pub model_kind: &'static str,
    /// The model.
    pub model: StructureSpec,
    /// The solver: `"fe"`.
    pub method: &'static str,
    /// The spinning parts driven by the sweep (the others keep their file speed).
    pub driven: Vec<String>,
    /// Spin rates of the driven parts [rad/s].
    pub spin_rad_s: Vec<f64>,
    /// `frequency_hz[j][k]`: mode `k + 1` (ascending) at spin `j` \[Hz\].
    pub frequency_hz: Vec<Vec<f64>>,
    /// Whirl about the first driven part's axis (or the first part's).
    pub whirl: Vec<Vec<Whirl>>,
    /// `whirl_by_rotor[name][j][k]`: whirl about that part's own axis.
    pub whirl_by_rotor: BTreeMap<String, Vec<Vec<Whirl>>>,
    /// `branch[j][k]`: identity of mode `k + 1` at spin `j`, carried across speeds by
    /// shape correlation (equal numbers = the same mode).
    pub branch: Vec<Vec<usize>>,
    /// Veerings and crossings between neighbouring modes.
    pub events: Vec<BranchEvent>,
    /// Frozen elastic modes kept in the reduced problem.
    pub frozen_modes: usize,
}

/// A structure Campbell diagram built speed by speed, as the finite-element and exact
/// sweeps both do: each speed's frequencies, branch identities and whirl about each
/// spinning part's axis; a crossing wherever two neighbouring modes exchange identities
/// between consecutive speeds; the veerings ([`gyrobeam_campbell::add_veerings`]) when
/// [`CampbellTable::finish`] closes it.
#[derive(Debug, Clone)]
pub struct CampbellTable {
    modes: usize,
    main: usize,
    spin_rad_s: Vec<f64>,
    frequency_hz: Vec<Vec<f64>>,
    whirl: Vec<Vec<Whirl>>,
    by_part: Vec<Vec<Vec<Whirl>>>,
    branch: Vec<Vec<usize>>,
    events: Vec<BranchEvent>,
}

impl CampbellTable {
    /// An empty table of `modes` modes for `parts` spinning parts; the `whirl` column is
    /// taken about part `main`'s axis.
    pub fn new(parts: usize, modes: usize, main: usize) -> Self {
        CampbellTable {
            modes,
            main,
            spin_rad_s: Vec::new(),
            frequency_hz: Vec::new(),
            whirl: Vec::new(),
            by_part: vec![Vec::new(); parts],
            branch: Vec::new(),
            events: Vec::new(),
        }
    }

    /// The branch identities of the last speed pushed.
    pub fn last_branch(&self) -> Option<&[usize]> {
        self.branch.last().map(Vec::as_slice)
    }

    /// Adds speed `spin_rad_s`: `frequency_hz[k]` and `branch[k]` of mode `k + 1`,
    /// `whirl_by_part[p][k]` its whirl about part `p`'s axis.
    pub fn push(
        &mut self,
        spin_rad_s: f64,
        frequency_hz: Vec<f64>,
        branch: Vec<usize>,
        whirl_by_part: Vec<Vec<Whirl>>,
    ) {
        let (modes, fw, ids) = (self.modes, &frequency_hz, &branch);
        if let (Some(last_f), Some(last_ids)) = (self.frequency_hz.last(), self.branch.last()) {
            for k in 0..modes.saturating_sub(1) {
                if ids[k] == last_ids[k + 1] && ids[k + 1] == last_ids[k] {
                    self.events.push(BranchEvent {
                        kind: EventKind::Crossing,
                        lower: k + 1,
                        spin_rad_s,
                        gap_hz: (fw[k + 1] - fw[k]).min(last_f[k + 1] - last_f[k]).abs(),
                        relative_gap: ((fw[k + 1] - fw[k]) / fw[k + 1]).abs(),
                    });
                }
            }
        }
        let main = whirl_by_part.get(self.main);
        self.whirl.push(
            (0..modes)
                .map(|k| main.map_or(Whirl::None, |v| v[k]))
                .collect(),
        );
        for (p, v) in whirl_by_part.into_iter().enumerate() {
            self.by_part[p].push(v);
        }
        self.spin_rad_s.push(spin_rad_s);
        self.frequency_hz.push(frequency_hz);
        self.branch.push(branch);
    }

    /// The diagram, with the veerings added: `names` the spinning parts (file order),
    /// `driven` those the sweep drove, `method` the solver, `frozen_modes` the reduced
    /// model's kept modes (0 for the exact method).
    pub fn finish(
        mut self,
        model: StructureSpec,
        method: &'static str,
        names: Vec<String>,
        driven: Vec<String>,
        frozen_modes: usize,
    ) -> StructureCampbell {
        gyrobeam_campbell::add_veerings(
            &mut self.events,
            &self.spin_rad_s,
            &self.frequency_hz,
            self.modes,
        );
        StructureCampbell {
            model_kind: "structure",
            model,
            method,
            driven,
            spin_rad_s: self.spin_rad_s,
            frequency_hz: self.frequency_hz,
            whirl: self.whirl,
            whirl_by_rotor: names.into_iter().zip(self.by_part).collect(),
            branch: self.branch,
            events: self.events,
            frozen_modes,
        }
    }
}

/// Modal assurance criterion $|a^Hb|^2/(|a|^2|b|^2)$ with the squared norms given.
fn mac(a: &nalgebra::DVector<Complex64>, b: &nalgebra::DVector<Complex64>, d: f64) -> f64 {
    let ab = a.dotc(b).norm_sqr();
    if d > 0.0 {
        ab / d
    } else {
        0.0
    }
}

/// Relative gap between neighbouring listed frequencies above which a count is taken
/// between them; closer neighbours are one cluster (a repeated frequency of a symmetric
/// structure, split only by the rounding of the eigensolution).
const GAP_RTOL: f64 = 1e-9;

/// Checks the listed count against the inertia count ([`crate::ReducedSystem::count_below`]).
///
/// Normally at the first clear gap ([`GAP_RTOL`]) at or above mode `modes`: the count there
/// must equal the number listed below it. If the listing ends inside a cluster (a repeated
/// frequency with more copies than were asked for, so no gap follows the last one listed),
/// the cluster is certified from both sides: the count at the last clear gap below it must
/// equal the number listed there, and the count just above its top must be at least the
/// number listed (exactly that number when the spectrum was not cut off): every listed
/// frequency of the cluster is then the root of its index in that interval.
fn certify(
    analysis: &StructureAnalysis,
    spins: &[f64],
    s: &SpinSpectrum,
    modes: usize,
    asked: usize,
) -> Result<(), StructureError> {
    let w = &s.omega_rad_s;
    let z = s.zero_listed;
    let positive_listed = modes - z.min(modes);
    if positive_listed == 0 {
        return Ok(());
    }
    let gap = |j: usize| w[j] - w[j - 1] > GAP_RTOL * w[j];
    let check = |at: f64, expected: usize, at_least: bool| {
        let n = analysis.reduced.count_below(spins, at);
        if n == expected || (at_least && n > expected) {
            Ok(())
        } else {
            Err(StructureError::Numerical {
                what: "root count".into(),
                reason: format!(
                    "{expected} frequencies listed below {at:e} rad/s but the inertia count gives {n}"
                ),
            })
        }
    };
    if let Some(j) = (modes..w.len()).find(|&j| gap(j)) {
        return check(0.5 * (w[j] + w[j - 1]), j - z, false);
    }
    // The listing ends inside its top cluster: certify the cluster from below and above.
    if let Some(j) = (z + 1..modes).rev().find(|&j| gap(j)) {
        check(0.5 * (w[j] + w[j - 1]), j - z, false)?;
    }
    // The positive spectrum is cut off if the solver returned as many as were asked for.
    let cut = w.len() - z >= asked;
    check(w[w.len() - 1] * (1.0 + 1e-6), w.len() - z, cut)
}

/// The first `modes` natural frequencies at each of `spins_rad_s` of the driven parts.
pub fn campbell(
    analysis: &StructureAnalysis,
    selection: &SpinSelection,
    spins_rad_s: &[f64],
    modes: usize,
) -> Result<StructureCampbell, StructureError> {
    campbell_with_progress(analysis, selection, spins_rad_s, modes, &|_| {})
}

/// [`campbell`], calling `progress` between speeds: with 0 before and 1 after each
/// speed's spectrum (speeds are solved in parallel, so from several threads), then with 0
/// before each speed's whirl and identity tracking (in order, on the calling thread). A
/// caller can stop a long sweep by unwinding from `progress`; the unwinding reaches the
/// caller of this function (a parallel part that has not started a speed yet stops at
/// the call before it).
pub fn campbell_with_progress(
    analysis: &StructureAnalysis,
    selection: &SpinSelection,
    spins_rad_s: &[f64],
    modes: usize,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<StructureCampbell, StructureError> {
    selection.check_speeds(&analysis.model, crate::Param::Spin, spins_rad_s)?;
    let names: Vec<String> = analysis
        .model
        .spinner_names()
        .iter()
        .map(|s| s.to_string())
        .collect();
    let main = selection.driven.first().copied().unwrap_or(0);
    let mut table = CampbellTable::new(names.len(), modes, main);
    let mut prev_states: Option<Vec<nalgebra::DVector<Complex64>>> = None;
    let mut next_id = 0;
    // Spectra and their certification in parallel; identity tracking in order after.
    use rayon::prelude::*;
    let solved: Vec<Result<(Vec<f64>, SpinSpectrum), StructureError>> = spins_rad_s
        .par_iter()
        .map(|&spin| {
            progress(0);
            let spins = selection.spins(analysis, spin);
            let s = analysis.reduced.spectrum_first(&spins, modes + 1);
            if s.omega_rad_s.len() < modes {
                return Err(StructureError::Request {
                    param: crate::Param::Modes,
                    reason: format!(
                        "the reduced model has {} natural frequencies at spin {spin} rad/s; ask for fewer or keep more frozen modes",
                        s.omega_rad_s.len()
                    ),
                });
            }
            certify(analysis, &spins, &s, modes, modes + 1)?;
            progress(1);
            Ok((spins, s))
        })
        .collect();
    for (&spin, item) in spins_rad_s.iter().zip(solved) {
        progress(0);
        let (spins, s) = item?;
        let ids = match &prev_states {
            None => {
                next_id = modes;
                (0..modes).collect::<Vec<_>>()
            }
            Some(prev) => {
                let prev_ids = table.last_branch().expect("previous speed");
                let mut pairs = Vec::with_capacity(modes * modes);
                let prev_norms: Vec<f64> = prev.iter().map(|v| v.norm_squared()).collect();
                for (a, sa) in s.states.iter().take(modes).enumerate() {
                    let na = sa.norm_squared();
                    for (b, sb) in prev.iter().enumerate().take(modes) {
                        pairs.push((mac(sa, sb, na * prev_norms[b]), a, b));
                    }
                }
                pairs.sort_by(|x, y| y.0.total_cmp(&x.0));
                let mut ids = vec![usize::MAX; modes];
                let mut used = vec![false; modes];
                for (m, a, b) in pairs {
                    if m < 0.5 || ids[a] != usize::MAX || used[b] {
                        continue;
                    }
                    ids[a] = prev_ids[b];
                    used[b] = true;
                }
                for id in ids.iter_mut().filter(|i| **i == usize::MAX) {
                    *id = next_id;
                    next_id += 1;
                }
                ids
            }
        };
        let mut fw = Vec::with_capacity(modes);
        let mut rotor_whirl = vec![Vec::with_capacity(modes); names.len()];
        for k in 0..modes {
            fw.push(s.omega_rad_s[k] / (2.0 * std::f64::consts::PI));
            let zero = k < s.zero_listed;
            let spinning = spins.iter().any(|&w| w != 0.0);
            for (r, e) in analysis
                .ellipses_reduced(&s.shapes[k], spinning)
                .iter()
                .enumerate()
            {
                rotor_whirl[r].push(if zero { Whirl::None } else { e.whirl });
            }
        }
        table.push(spin, fw, ids, rotor_whirl);
        prev_states = Some(s.states.into_iter().take(modes).collect());
    }
    let driven = selection.driven.iter().map(|&i| names[i].clone()).collect();
    Ok(table.finish(
        analysis.model.spec().clone(),
        "fe",
        names,
        driven,
        analysis.frozen.count(),
    ))
}
