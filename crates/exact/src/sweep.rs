//! Campbell sweeps: one common spin of every rotor and CMG, speeds in parallel chunks.

use rayon::prelude::*;

use crate::continuation::extrapolate_roots;
use crate::dynamic::ExactModel;
use crate::error::ExactError;
use crate::spectrum::{NaturalFrequency, RootFactor, SearchStats};

/// The roots at each speed of a sweep and the evaluation counts.
type Sweep = (Vec<Vec<NaturalFrequency>>, SearchStats);

/// The roots at each speed with the result of the per-speed call, and the evaluation counts.
pub(crate) type MappedSweep<T> = (Vec<(Vec<NaturalFrequency>, T)>, SearchStats);

impl ExactModel {
    /// Sets the spin of every rotor and CMG to `spin_rad_s`.
    pub fn set_all_spins(&mut self, spin_rad_s: f64) -> Result<(), ExactError> {
        for i in 0..self.frame().rotors.len() {
            self.set_spin(i, spin_rad_s)?;
        }
        for i in 0..self.frame().cmgs.len() {
            self.set_cmg_spin(i, spin_rad_s)?;
        }
        Ok(())
    }

    /// The first `n` listed natural frequencies at each of `speeds` (every rotor and CMG
    /// at that spin \[rad/s\]): the speeds are split into chunks of `chunk_len` solved in
    /// parallel, each chunk by a cold search at its first speed and continuation from
    /// extrapolated roots ([`crate::continuation`]) along the rest, so every speed is
    /// certified by the count and the result does not depend on `chunk_len` beyond the
    /// polishing tolerance.
    pub fn campbell_sweep(
        &self,
        speeds: &[f64],
        n: usize,
        chunk_len: usize,
    ) -> Result<Sweep, ExactError> {
        self.sweep_with(speeds, n, chunk_len, |m, w| m.set_all_spins(w))
    }

    /// [`ExactModel::campbell_sweep`] with the spins at each speed set by `set` (e.g. only
    /// some rotors driven).
    pub fn sweep_with<F>(
        &self,
        speeds: &[f64],
        n: usize,
        chunk_len: usize,
        set: F,
    ) -> Result<Sweep, ExactError>
    where
        F: Fn(&mut ExactModel, f64) -> Result<(), ExactError> + Sync,
    {
        let (all, stats) = self.sweep_map(speeds, n, chunk_len, false, set, |_, _, _| Ok(()))?;
        Ok((all.into_iter().map(|(r, ())| r).collect(), stats))
    }

    /// [`ExactModel::sweep_with`], with `post` called at each speed on the model at that
    /// speed, its roots and (with `keep`) the factorisations the polish kept
    /// ([`RootFactor`], one slot per root): its results are returned with the roots.
    pub(crate) fn sweep_map<F, P, T>(
        &self,
        speeds: &[f64],
        n: usize,
        chunk_len: usize,
        keep: bool,
        set: F,
        post: P,
    ) -> Result<MappedSweep<T>, ExactError>
    where
        F: Fn(&mut ExactModel, f64) -> Result<(), ExactError> + Sync,
        P: Fn(&ExactModel, &[NaturalFrequency], Vec<Option<RootFactor>>) -> Result<T, ExactError>
            + Sync,
        T: Send,
    {
        type Chunk<T> = (Vec<Vec<NaturalFrequency>>, Vec<T>, SearchStats);
        let chunks: Vec<Result<Chunk<T>, ExactError>> = speeds
            .par_chunks(chunk_len.max(1))
            .map(|chunk| {
                let mut model = self.clone();
                let mut out: Vec<Vec<NaturalFrequency>> = Vec::with_capacity(chunk.len());
                let mut posts = Vec::with_capacity(chunk.len());
                let mut stats = SearchStats::default();
                for (j, &w) in chunk.iter().enumerate() {
                    set(&mut model, w)?;
                    let start = j.saturating_sub(4);
                    let history: Vec<(f64, &[NaturalFrequency])> =
                        (start..j).map(|i| (chunk[i], out[i].as_slice())).collect();
                    let (roots, s, factors) = match extrapolate_roots(&history, w, n) {
                        Some(g) => model.near_keeping(n, &g, keep)?,
                        None => {
                            let (r, s) = model.natural_frequencies_with_stats(n)?;
                            let none = (0..r.len()).map(|_| None).collect();
                            (r, s, none)
                        }
                    };
                    stats.evaluations += s.evaluations;
                    stats.roots += s.roots;
                    posts.push(post(&model, &roots, factors)?);
                    out.push(roots);
                }
                Ok((out, posts, stats))
            })
            .collect();
        let mut all = Vec::with_capacity(speeds.len());
        let mut stats = SearchStats::default();
        for c in chunks {
            let (r, p, s) = c?;
            all.extend(r.into_iter().zip(p));
            stats.evaluations += s.evaluations;
            stats.roots += s.roots;
        }
        Ok((all, stats))
    }
}
