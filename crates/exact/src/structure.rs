//! Structure model files through the exact method: spin selection by name and Campbell
//! diagrams in the JSON contract of the finite-element report
//! ([`gyrobeam_structure::StructureCampbell`]), so that either method gives the same keys.
//!
//! At each speed the roots come from [`ExactModel::sweep_with`] (every one certified by the
//! count), the shapes from the null vectors ([`ExactModel::modes_at`]). Whirl follows the
//! finite-element report's rule: the shaft-tip ellipse of each spinning part
//! ([`ShaftEllipse`]), no whirl when nothing spins, when the ellipse is a line (minor axis
//! below $10^{-8}$ of the mode's largest joint rotation) or for a 0 Hz entry. Modes are
//! carried across speeds by shape correlation (MAC) of their joint amplitudes, which gives
//! the `branch` identities and the crossings; veerings are local minima of a neighbour gap
//! below 2 % with no exchange of identity.

use gyrobeam_pde::Whirl;
use gyrobeam_structure::{
    CampbellTable, ShaftEllipse, SpinSelection, StructureCampbell, StructureModel,
};
use num_complex::Complex64 as C64;

use crate::dynamic::ExactModel;
use crate::error::ExactError;
use crate::frame::Frame;
use crate::spectrum::{NaturalFrequency, RootFactor};

/// A structure model prepared for the exact method.
#[derive(Debug, Clone)]
pub struct ExactStructure {
    model: StructureModel,
    exact: ExactModel,
}

/// One listed frequency with its shape at one speed.
pub(crate) struct Shaped {
    /// Joint amplitudes (6 per joint), gimbal angles, then one indicator slot per listed
    /// entry (1 at its own index for a 0 Hz entry, else 0).
    pub(crate) shape: Vec<C64>,
    /// Ellipse of each spinning part (rotors, then CMGs).
    pub(crate) ellipses: Vec<ShaftEllipse>,
}

impl ExactStructure {
    /// Converts and prepares `model`; a model the exact method cannot take is refused with
    /// the field that carries the feature ([`ExactError::Unsupported`]).
    pub fn new(model: &StructureModel) -> Result<Self, ExactError> {
        let frame = Frame::from_structure(model)?;
        Ok(ExactStructure {
            model: model.clone(),
            exact: ExactModel::new(&frame)?,
        })
    }

    /// The structure model.
    pub fn structure(&self) -> &StructureModel {
        &self.model
    }

    /// The exact model at the file spins.
    pub fn exact(&self) -> &ExactModel {
        &self.exact
    }

    /// The spinning parts named (all if `names` is empty), in the order of
    /// [`StructureModel::spinner_names`]; an unknown name is refused naming the rotor
    /// parameter ([`SpinSelection::named`], the finite-element method's rule).
    pub fn selection(&self, names: &[String]) -> Result<SpinSelection, ExactError> {
        Ok(SpinSelection::named(&self.model, names)?)
    }

    /// Sets the driven parts of `model` to `spin_rad_s` (the others keep their file spin),
    /// refused above their limit ([`SpinSelection::check_speeds`]).
    pub fn set_driven(
        &self,
        model: &mut ExactModel,
        selection: &SpinSelection,
        spin_rad_s: f64,
    ) -> Result<(), ExactError> {
        // The limit the command line's --spin obeys, checked here for every caller.
        selection.check_speeds(&self.model, gyrobeam_structure::Param::Spin, &[spin_rad_s])?;
        let nr = self.model.rotors().len();
        for &i in &selection.driven {
            if i < nr {
                model.set_spin(i, spin_rad_s)?;
            } else {
                model.set_cmg_spin(i - nr, spin_rad_s)?;
            }
        }
        Ok(())
    }

    /// The exact model with the driven parts at `spin_rad_s`.
    pub fn at_spin(
        &self,
        selection: &SpinSelection,
        spin_rad_s: f64,
    ) -> Result<ExactModel, ExactError> {
        let mut m = self.exact.clone();
        self.set_driven(&mut m, selection, spin_rad_s)?;
        Ok(m)
    }

    /// The first `modes` natural frequencies at each speed of the driven parts.
    pub fn frequencies(
        &self,
        selection: &SpinSelection,
        spins_rad_s: &[f64],
        modes: usize,
    ) -> Result<Vec<Vec<NaturalFrequency>>, ExactError> {
        self.frequencies_with_progress(selection, spins_rad_s, modes, &|_| {})
    }

    /// [`ExactStructure::frequencies`], calling `progress(0)` before each speed's root
    /// search (from the threads that solve the speeds in parallel).
    fn frequencies_with_progress(
        &self,
        selection: &SpinSelection,
        spins_rad_s: &[f64],
        modes: usize,
        progress: &(dyn Fn(usize) + Sync),
    ) -> Result<Vec<Vec<NaturalFrequency>>, ExactError> {
        let threads = rayon::current_num_threads().max(1);
        let chunk = spins_rad_s.len().div_ceil(threads).max(1);
        let (roots, _) = self.exact.sweep_with(spins_rad_s, modes, chunk, |m, w| {
            progress(0);
            self.set_driven(m, selection, w)
        })?;
        Ok(roots)
    }

    /// Shapes and ellipses of the listed `roots` of `model` (a cluster of multiplicity
    /// $m$ gets $m$ independent shapes); a simple root with a factorisation kept by its
    /// polish (`factors`, one slot per root, or empty) takes its shape from that one.
    pub(crate) fn shapes(
        &self,
        model: &ExactModel,
        roots: &[NaturalFrequency],
        factors: &[Option<RootFactor>],
    ) -> Result<Vec<Shaped>, ExactError> {
        let frame = model.frame();
        // One indicator slot per listed entry, so shapes at every speed have one length.
        let base = 6 * frame.joints.len() + frame.cmgs.len();
        let len = base + roots.len();
        let spinning = frame.rotors.iter().any(|r| r.spin_rad_s != 0.0)
            || frame.cmgs.iter().any(|c| c.spin_rad_s != 0.0);
        let parts = frame.rotors.len() + frame.cmgs.len();
        let mut out = Vec::with_capacity(roots.len());
        let mut k = 0;
        while k < roots.len() {
            let r = roots[k];
            if r.omega_rad_s == 0.0 {
                let mut shape = vec![C64::new(0.0, 0.0); len];
                shape[base + k] = C64::new(1.0, 0.0);
                let none = ShaftEllipse {
                    semi_major_rad: 0.0,
                    semi_minor_rad: 0.0,
                    whirl: Whirl::None,
                };
                out.push(Shaped {
                    shape,
                    ellipses: vec![none; parts],
                });
                k += 1;
                continue;
            }
            let m = r.multiplicity.clamp(1, roots.len() - k);
            // With parts spinning the whirl rule's scale needs the members' motion (the end
            // forces give it, [`ExactModel::largest_rotation`]); without, no label is drawn.
            let modes = match factors.get(k) {
                Some(Some(f)) if m == 1 => model.joint_mode_from(r.omega_rad_s, f, spinning),
                _ => model.joint_modes_at(r.omega_rad_s, m, spinning)?,
            };
            for mode in modes {
                let mut shape: Vec<C64> = mode.joints.iter().flatten().copied().collect();
                shape.extend(&mode.gimbals);
                shape.resize(len, C64::new(0.0, 0.0));
                let largest = model.largest_rotation(&mode)?;
                let ellipses = mode
                    .ellipses
                    .iter()
                    .map(|e| e.classified(largest, spinning))
                    .collect();
                out.push(Shaped { shape, ellipses });
            }
            k += m;
        }
        Ok(out)
    }

    /// The Campbell diagram of the first `modes` natural frequencies at each of
    /// `spins_rad_s` of the driven parts, in the finite-element report's contract
    /// (`method` `"exact"`, `frozen_modes` 0).
    pub fn campbell(
        &self,
        selection: &SpinSelection,
        spins_rad_s: &[f64],
        modes: usize,
    ) -> Result<StructureCampbell, ExactError> {
        self.campbell_with_progress(selection, spins_rad_s, modes, &|_| {})
    }

    /// [`ExactStructure::campbell`], calling `progress` between speeds: with 0 before each
    /// speed's root search and before its shapes, with 1 when its shapes are done (speeds
    /// run in parallel, so from several threads). A caller can stop a long sweep by
    /// unwinding from `progress`; the unwinding reaches the caller of this function (a
    /// parallel part that has not started a speed yet stops at the call before it).
    pub fn campbell_with_progress(
        &self,
        selection: &SpinSelection,
        spins_rad_s: &[f64],
        modes: usize,
        progress: &(dyn Fn(usize) + Sync),
    ) -> Result<StructureCampbell, ExactError> {
        let names: Vec<String> = self
            .model
            .spinner_names()
            .iter()
            .map(|s| s.to_string())
            .collect();
        let main = selection.driven.first().copied().unwrap_or(0);
        // Shapes at each speed right after its roots, on the same model, from the
        // factorisations the polish kept (no factorisation of their own).
        let threads = rayon::current_num_threads().max(1);
        let chunk = spins_rad_s.len().div_ceil(threads).max(1);
        let (solved, _) = self.exact.sweep_map(
            spins_rad_s,
            modes,
            chunk,
            true,
            |m, w| {
                progress(0);
                self.set_driven(m, selection, w)
            },
            |m, r, factors| {
                progress(0);
                let s = self.shapes(m, r, &factors);
                progress(1);
                s
            },
        )?;
        let (roots, shaped): (Vec<_>, Vec<_>) = solved.into_iter().unzip();
        let mut table = CampbellTable::new(names.len(), modes, main);
        let mut prev: Option<Vec<Shaped>> = None;
        let mut next_id = modes;
        for ((&spin, r), s) in spins_rad_s.iter().zip(&roots).zip(shaped) {
            let ids = match (&prev, table.last_branch()) {
                (Some(p), Some(prev_ids)) => track(&s, p, prev_ids, &mut next_id),
                _ => (0..modes).collect(),
            };
            let fw: Vec<f64> = r.iter().map(|x| x.frequency_hz).collect();
            let mut rotor_whirl = vec![Vec::with_capacity(modes); names.len()];
            for sh in &s {
                for (p, e) in sh.ellipses.iter().enumerate() {
                    rotor_whirl[p].push(e.whirl);
                }
            }
            table.push(spin, fw, ids, rotor_whirl);
            prev = Some(s);
        }
        let driven = selection.driven.iter().map(|&i| names[i].clone()).collect();
        Ok(table.finish(self.model.spec().clone(), "exact", names, driven, 0))
    }
}

fn mac(a: &[C64], b: &[C64]) -> f64 {
    let ab: C64 = a.iter().zip(b).map(|(x, y)| x.conj() * y).sum();
    let d: f64 =
        a.iter().map(|x| x.norm_sqr()).sum::<f64>() * b.iter().map(|x| x.norm_sqr()).sum::<f64>();
    if d > 0.0 {
        ab.norm_sqr() / d
    } else {
        0.0
    }
}

/// Identities of the modes at this speed from the previous speed's by greatest MAC.
fn track(now: &[Shaped], prev: &[Shaped], prev_ids: &[usize], next_id: &mut usize) -> Vec<usize> {
    let n = now.len();
    let mut pairs = Vec::with_capacity(n * prev.len());
    for (a, sa) in now.iter().enumerate() {
        for (b, sb) in prev.iter().enumerate() {
            if sa.shape.len() == sb.shape.len() {
                pairs.push((mac(&sa.shape, &sb.shape), a, b));
            }
        }
    }
    pairs.sort_by(|x, y| y.0.total_cmp(&x.0));
    let mut ids = vec![usize::MAX; n];
    let mut used = vec![false; prev.len()];
    for (m, a, b) in pairs {
        if m < 0.5 || ids[a] != usize::MAX || used[b] {
            continue;
        }
        ids[a] = prev_ids[b];
        used[b] = true;
    }
    for id in ids.iter_mut().filter(|i| **i == usize::MAX) {
        *id = *next_id;
        *next_id += 1;
    }
    ids
}
