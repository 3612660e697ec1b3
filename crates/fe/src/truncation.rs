//! Truncation error study (thesis section 6.3 and chapter 7, future work item 4): what a
//! truncation of the frozen modes costs in Campbell frequencies and in the simulated
//! response. The coupling measures that choose the kept set are in [`crate::coupling`]
//! (re-exported here).
//!
//! # Error study
//!
//! [`study`] adds modes in ascending frozen frequency, one at a time
//! ([`Ordering::Frequency`]) or a whole group at a time ([`Ordering::Groups`]), and for
//! each kept set reports the relative error of the first Campbell frequencies against the
//! all-mode modal model (= the full discretised model, [`crate::spinning`]), and
//! optionally the error of the simulated response (rotor-station $u_1$ and $\psi$,
//! inertial, the closed-form mode of [`crate::experiment`] as initial state, implicit
//! midpoint) against the full model integrated in *physical* coordinates
//! ([`physical_response`]), which uses no modes at all. Each row also carries the error
//! *predicted* from the coupling measures alone
//! ([`CouplingAnalysis::predicted_truncation_error`]), which is the formal truncation
//! procedure: choose the kept set from $\phi^TG\phi$ and $\Delta$ before solving anything.
//!

use nalgebra::{DMatrix, DVector};

pub use crate::coupling::{CouplingAnalysis, Family, ModeCoupling, ModeRef, PairCoupling};
use crate::experiment::{closed_form_initial_state, ClosedFormInitialState};
use crate::frozen::FrozenModes;
use crate::integrate::{integrate, Integrator};
use crate::spinning::GyroscopicModalModel;
use crate::structure::StructuralModel;
use crate::tisserand::TisserandSystem;
use crate::FeError;

/// How [`study`] grows the kept set.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Ordering {
    /// One mode at a time, ascending frozen frequency.
    Frequency,
    /// One group ([`CouplingAnalysis::groups`]) at a time, by its lowest frequency.
    Groups,
}

/// Options of [`study`]; the default is the 15-body study of the README (10 rad/s, first
/// 8 Campbell frequencies, $\tau = 10^{-4}$, up to 40 kept modes, response of mode 2).
///
/// ```
/// use gyrobeam_fe::truncation::{Ordering, StudyOptions};
/// let o = StudyOptions::default().spin_rad_s(100.0).ordering(Ordering::Groups).response(None);
/// assert_eq!(o.target_modes, 8);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
#[non_exhaustive]
pub struct StudyOptions {
    /// Spin \[rad/s\], nonzero.
    pub spin_rad_s: f64,
    /// Campbell frequencies compared: modes 1..=`target_modes` of the full model.
    pub target_modes: usize,
    /// How the kept set grows.
    pub ordering: Ordering,
    /// Grouping tolerance $\tau$ on $|\varepsilon|$.
    pub tolerance: f64,
    /// Largest number of kept elastic modes studied.
    pub max_kept: usize,
    /// Simulated-response comparison, if wanted.
    pub response: Option<ResponseOptions>,
}

impl Default for StudyOptions {
    fn default() -> Self {
        StudyOptions {
            spin_rad_s: 10.0,
            target_modes: 8,
            ordering: Ordering::Frequency,
            tolerance: 1e-4,
            max_kept: 40,
            response: Some(ResponseOptions::default()),
        }
    }
}

impl StudyOptions {
    /// Sets [`StudyOptions::spin_rad_s`].
    pub fn spin_rad_s(mut self, v: f64) -> Self {
        self.spin_rad_s = v;
        self
    }
    /// Sets [`StudyOptions::target_modes`].
    pub fn target_modes(mut self, v: usize) -> Self {
        self.target_modes = v;
        self
    }
    /// Sets [`StudyOptions::ordering`].
    pub fn ordering(mut self, v: Ordering) -> Self {
        self.ordering = v;
        self
    }
    /// Sets [`StudyOptions::tolerance`].
    pub fn tolerance(mut self, v: f64) -> Self {
        self.tolerance = v;
        self
    }
    /// Sets [`StudyOptions::max_kept`].
    pub fn max_kept(mut self, v: usize) -> Self {
        self.max_kept = v;
        self
    }
    /// Sets [`StudyOptions::response`] (`None`: frequencies only).
    pub fn response(mut self, v: Option<ResponseOptions>) -> Self {
        self.response = v;
        self
    }
}

/// The simulated-response part of a [`study`]; the default is mode 2, implicit midpoint at
/// 1 ms for 1.1 s.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
#[non_exhaustive]
pub struct ResponseOptions {
    /// Closed-form mode used as initial state (2 = the thesis').
    pub mode: usize,
    /// Implicit-midpoint step \[s\].
    pub dt_s: f64,
    /// End time \[s\].
    pub t_end_s: f64,
}

impl Default for ResponseOptions {
    fn default() -> Self {
        ResponseOptions {
            mode: 2,
            dt_s: 1e-3,
            t_end_s: 1.1,
        }
    }
}

impl ResponseOptions {
    /// Sets [`ResponseOptions::mode`].
    pub fn mode(mut self, v: usize) -> Self {
        self.mode = v;
        self
    }
    /// Sets [`ResponseOptions::dt_s`].
    pub fn dt_s(mut self, v: f64) -> Self {
        self.dt_s = v;
        self
    }
    /// Sets [`ResponseOptions::t_end_s`].
    pub fn t_end_s(mut self, v: f64) -> Self {
        self.t_end_s = v;
        self
    }
}

/// One kept set of a [`study`].
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct StudyRow {
    /// Number of kept elastic modes.
    pub kept: usize,
    /// The modes added in this row.
    pub added: Vec<ModeRef>,
    /// Relative error of each target Campbell frequency: $|\omega_t - \omega_k|/\omega_k$
    /// with $\omega_t$ the truncated model's root nearest to $\omega_k$.
    pub frequency_error: Vec<f64>,
    /// The largest of `frequency_error`.
    pub max_frequency_error: f64,
    /// [`CouplingAnalysis::predicted_truncation_error`] of the kept set over the kept modes
    /// up to 1.01 times the highest target frequency (the margin covers the spin shift of
    /// the top target; a wider one would admit kept modes that are not targets): the same
    /// quantity predicted from $\phi^TG\phi$ and $\Delta$ alone.
    pub predicted_error: f64,
    /// Response error: $\max_t|u - u_{full}|/\max_t|u_{full}|$ for the rotor-station
    /// $u_1$ and $\psi$ (inertial), if requested.
    pub response_error: Option<[f64; 2]>,
}

/// The result of [`study`].
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct TruncationStudy {
    /// Options used.
    pub options: StudyOptions,
    /// The coupling analysis at the study's spin.
    pub coupling: CouplingAnalysis,
    /// The groups at the study's tolerance.
    pub groups: Vec<Vec<ModeRef>>,
    /// Full-model Campbell frequencies \[Hz\] (all frozen modes kept).
    pub reference_frequencies_hz: Vec<f64>,
    /// One row per kept set, growing.
    pub rows: Vec<StudyRow>,
}

/// Relative errors of the first `target.len()` roots against the nearest roots of `m`
/// (a zero target, the rigid mode 1 without spin momentum, relative to the largest target).
pub fn frequency_errors(
    m: &GyroscopicModalModel,
    spin_rad_s: f64,
    target_rad_s: &[f64],
) -> Result<Vec<f64>, FeError> {
    let top = target_rad_s.iter().copied().fold(0.0, f64::max);
    let n = m
        .count(spin_rad_s, 1.5 * top + 1.0)
        .min(m.frequency_count());
    let roots = m.modes(spin_rad_s, n)?;
    Ok(target_rad_s
        .iter()
        .map(|&w| {
            roots
                .iter()
                .map(|r| (r.omega_rad_s - w).abs() / if w > 0.0 { w } else { top })
                .fold(f64::INFINITY, f64::min)
        })
        .collect())
}

/// Rotor-station inertial $(u_1, \psi)$ histories of a Tisserand run.
fn tisserand_signals(
    s: &StructuralModel,
    frozen: &FrozenModes,
    sys: &TisserandSystem,
    init: &ClosedFormInitialState,
    r: &ResponseOptions,
) -> Result<Vec<[f64; 2]>, FeError> {
    let y0 = init.state_of(sys);
    let steps = (r.t_end_s / r.dt_s).round() as usize;
    let ys = integrate(
        &sys.state_matrix,
        &y0,
        r.dt_s,
        steps,
        Integrator::ImplicitMidpoint,
    )?;
    let tip = s.stations_m.len() - 1;
    let twist_row = if s.torsion_slopes { 2 * tip } else { tip };
    Ok(ys
        .iter()
        .map(|y| {
            let (qb, qt) = sys.physical(frozen, y, false, true);
            [
                s.displacement_map.row(tip).dot(&qb.transpose()),
                qt[twist_row],
            ]
        })
        .collect())
}

/// The full model $M\ddot q + G\dot q + Kq = 0$ integrated in physical coordinates
/// (bending then torsion, $G = h(e_\theta e_\psi^T - e_\psi e_\theta^T)$, chapter 4 eq. 4.42)
/// by the implicit midpoint rule from $q_0 = \Phi x_0$, $\dot q_0 = \Phi\dot x_0$, where
/// $(x_0, \dot x_0)$ is `init` on every mode but the rigid translation (as the Tisserand
/// runs). Returns the rotor-station inertial $(u_1, \psi)$ at each step. Independent of
/// the frozen eigen-solve apart from the initial state, so it checks the modal path; the
/// midpoint rule commutes with linear changes of coordinates, so with every mode kept the
/// two agree to rounding.
pub fn physical_response(
    s: &StructuralModel,
    frozen: &FrozenModes,
    spin_rad_s: f64,
    init: &ClosedFormInitialState,
    dt_s: f64,
    t_end_s: f64,
) -> Result<Vec<[f64; 2]>, FeError> {
    // Bending in the condensed basis B (the identity unless a massless direction is
    // eliminated, StructuralModel::bending_basis): q_b = B p.
    let basis = s.bending_basis();
    let nbf = s.bending_dofs();
    let nb = basis.ncols();
    let nt = s.torsion_dofs();
    let n = nb + nt;
    let mut m = DMatrix::zeros(n, n);
    let mut k = DMatrix::zeros(n, n);
    m.view_mut((0, 0), (nb, nb))
        .copy_from(&(basis.transpose() * &s.bending.mass * &basis));
    m.view_mut((nb, nb), (nt, nt)).copy_from(&s.torsion.mass);
    k.view_mut((0, 0), (nb, nb))
        .copy_from(&(basis.transpose() * &s.bending.stiffness * &basis));
    k.view_mut((nb, nb), (nt, nt))
        .copy_from(&s.torsion.stiffness);
    let h = s.model.rotor().spin_inertia_kg_m2 * spin_rad_s;
    let ps = nb + s.tip_twist_dof;
    let mut g = DMatrix::zeros(n, n);
    for c in 0..nb {
        let v = h * basis[(s.tip_slope_dof, c)];
        g[(c, ps)] = v;
        g[(ps, c)] = -v;
    }
    // Bending shapes in the basis' coordinates (B has full column rank: least squares is
    // exact on its span, where every frozen shape lies).
    let sb_full = &frozen.bending.shapes;
    let sb = if nb == nbf {
        sb_full.clone()
    } else {
        basis
            .clone()
            .svd(true, true)
            .solve(sb_full, 0.0)
            .map_err(|_| FeError::SingularMass { which: "full" })?
    };
    let disp_row: Vec<f64> = {
        let tip = s.stations_m.len() - 1;
        (0..nb)
            .map(|c| {
                (0..nbf)
                    .map(|r| s.displacement_map[(tip, r)] * basis[(r, c)])
                    .sum()
            })
            .collect()
    };
    let chol = nalgebra::Cholesky::new(m).ok_or(FeError::SingularMass { which: "full" })?;
    let mk = chol.solve(&k);
    let mg = chol.solve(&g);
    let mut a = DMatrix::zeros(2 * n, 2 * n);
    a.view_mut((0, n), (n, n)).fill_with_identity();
    a.view_mut((n, 0), (n, n)).copy_from(&(-mk));
    a.view_mut((n, n), (n, n)).copy_from(&(-mg));
    let mut y0 = DVector::zeros(2 * n);
    let st = &frozen.torsion.shapes;
    for j in 1..sb.ncols() {
        for r in 0..nb {
            y0[r] += sb[(r, j)] * init.bending_coordinate[j];
            y0[n + r] += sb[(r, j)] * init.bending_velocity[j];
        }
    }
    for j in 0..st.ncols() {
        for r in 0..nt {
            y0[nb + r] += st[(r, j)] * init.torsion_coordinate[j];
            y0[n + nb + r] += st[(r, j)] * init.torsion_velocity[j];
        }
    }
    let steps = (t_end_s / dt_s).round() as usize;
    let ys = integrate(&a, &y0, dt_s, steps, Integrator::ImplicitMidpoint)?;
    let tip = s.stations_m.len() - 1;
    let twist_row = nb + if s.torsion_slopes { 2 * tip } else { tip };
    Ok(ys
        .iter()
        .map(|y| {
            let u: f64 = (0..nb).map(|c| disp_row[c] * y[c]).sum();
            [u, y[twist_row]]
        })
        .collect())
}

fn response_error(a: &[[f64; 2]], reference: &[[f64; 2]]) -> [f64; 2] {
    let mut out = [0.0; 2];
    for c in 0..2 {
        let scale = reference.iter().map(|r| r[c].abs()).fold(0.0, f64::max);
        let e = a
            .iter()
            .zip(reference)
            .map(|(x, r)| (x[c] - r[c]).abs())
            .fold(0.0, f64::max);
        out[c] = if scale > 0.0 { e / scale } else { e };
    }
    out
}

/// What every row of a study shares: the frozen modes, couplings, reference frequencies
/// and reference response.
struct Prepared {
    frozen: FrozenModes,
    coupling: CouplingAnalysis,
    groups: Vec<Vec<ModeRef>>,
    reference: Vec<crate::SpinningMode>,
    target: Vec<f64>,
    response: Option<(ResponseOptions, ClosedFormInitialState, Vec<[f64; 2]>)>,
}

fn prepare(s: &StructuralModel, options: &StudyOptions) -> Result<Prepared, FeError> {
    let spin = options.spin_rad_s;
    if !(spin.is_finite() && spin != 0.0) {
        return Err(FeError::InvalidArgument {
            name: "spin",
            value: spin,
            requirement: "finite and nonzero",
        });
    }
    if !(options.tolerance.is_finite() && options.tolerance > 0.0) {
        return Err(FeError::InvalidArgument {
            name: "tolerance",
            value: options.tolerance,
            requirement: "finite and > 0",
        });
    }
    if options.target_modes == 0 {
        return Err(FeError::InvalidArgument {
            name: "modes",
            value: 0.0,
            requirement: ">= 1",
        });
    }
    if let Some(r) = &options.response {
        check_steps(r.dt_s, r.t_end_s, MAX_RESPONSE_STEPS)?;
    }
    let frozen = FrozenModes::new(s)?;
    let is = s.model.rotor().spin_inertia_kg_m2;
    let coupling = CouplingAnalysis::new(s, &frozen, spin);
    let groups = coupling.groups(options.tolerance);
    let full = GyroscopicModalModel::new(&frozen, is, crate::Keep::ALL);
    let available = full.frequency_count();
    if options.target_modes > available {
        return Err(FeError::TooManyModes {
            requested: options.target_modes,
            available,
            bending: frozen.bending.eigenvalues.len() - frozen.bending.rigid,
            torsion: frozen.torsion.eigenvalues.len() - frozen.torsion.rigid,
            dofs: s.bending_dofs() + s.torsion_dofs(),
        });
    }
    let reference = full.modes(spin, options.target_modes)?;
    let target: Vec<f64> = reference.iter().map(|m| m.omega_rad_s).collect();
    let response = match &options.response {
        Some(r) => {
            let init = closed_form_initial_state(s, &frozen, spin, r.mode)?;
            let reference = physical_response(s, &frozen, spin, &init, r.dt_s, r.t_end_s)?;
            Some((*r, init, reference))
        }
        None => None,
    };
    Ok(Prepared {
        frozen,
        coupling,
        groups,
        reference,
        target,
        response,
    })
}

impl Prepared {
    /// The row of the kept set `kept` (the last `added` of them new).
    fn row(
        &self,
        s: &StructuralModel,
        spin: f64,
        kept: &[ModeRef],
        added: Vec<ModeRef>,
    ) -> Result<StudyRow, FeError> {
        let pick = |family| -> Vec<usize> {
            kept.iter()
                .filter(|m| m.family == family)
                .map(|m| m.index)
                .collect()
        };
        let (kb, kt) = (pick(Family::Bending), pick(Family::Torsion));
        let f_top = self.reference.last().map_or(0.0, |m| m.frequency_hz);
        let predicted_error = self.coupling.predicted_truncation_error(kept, 1.01 * f_top);
        let is = s.model.rotor().spin_inertia_kg_m2;
        let model = GyroscopicModalModel::with_modes(&self.frozen, is, &kb, &kt)?;
        let frequency_error = frequency_errors(&model, spin, &self.target)?;
        let response_error = match &self.response {
            Some((r, init, reference)) => {
                let sys = TisserandSystem::with_modes(s, &self.frozen, spin, &kb, &kt, 0.0);
                let sig = tisserand_signals(s, &self.frozen, &sys, init, r)?;
                Some(response_error(&sig, reference))
            }
            None => None,
        };
        Ok(StudyRow {
            kept: kept.len(),
            added,
            max_frequency_error: frequency_error.iter().copied().fold(0.0, f64::max),
            frequency_error,
            predicted_error,
            response_error,
        })
    }

    fn finish(self, options: &StudyOptions, rows: Vec<StudyRow>) -> TruncationStudy {
        TruncationStudy {
            options: *options,
            coupling: self.coupling,
            groups: self.groups,
            reference_frequencies_hz: self.reference.iter().map(|m| m.frequency_hz).collect(),
            rows,
        }
    }
}

/// Largest number of steps of the response comparison.
pub const MAX_RESPONSE_STEPS: f64 = 1e7;

/// Checks a time step against the run length: both finite and positive, at least one
/// step, at most `max_steps`.
pub fn check_steps(dt_s: f64, t_end_s: f64, max_steps: f64) -> Result<(), FeError> {
    if !(dt_s.is_finite() && dt_s > 0.0) {
        return Err(FeError::InvalidArgument {
            name: "dt_s",
            value: dt_s,
            requirement: "finite and > 0",
        });
    }
    if !(t_end_s.is_finite() && t_end_s > 0.0) {
        return Err(FeError::InvalidArgument {
            name: "t_end_s",
            value: t_end_s,
            requirement: "finite and > 0",
        });
    }
    if dt_s > t_end_s {
        return Err(FeError::StepTooLong { dt_s, t_end_s });
    }
    if t_end_s / dt_s > max_steps {
        return Err(FeError::TooManySteps {
            dt_s,
            t_end_s,
            max_steps,
        });
    }
    Ok(())
}

/// The truncation error study of the module docs.
pub fn study(s: &StructuralModel, options: &StudyOptions) -> Result<TruncationStudy, FeError> {
    let spin = options.spin_rad_s;
    let p = prepare(s, options)?;
    let steps: Vec<Vec<ModeRef>> = match options.ordering {
        Ordering::Groups => p.groups.clone(),
        Ordering::Frequency => {
            let mut steps: Vec<Vec<ModeRef>> =
                p.groups.iter().flatten().map(|&m| vec![m]).collect();
            steps.sort_by(|a, b| a[0].frequency_hz.total_cmp(&b[0].frequency_hz));
            steps
        }
    };
    let mut kept_refs: Vec<ModeRef> = Vec::new();
    let mut rows = Vec::new();
    for step in steps {
        if kept_refs.len() + step.len() > options.max_kept && !kept_refs.is_empty() {
            break;
        }
        kept_refs.extend(step.iter().copied());
        rows.push(p.row(s, spin, &kept_refs, step)?);
    }
    Ok(p.finish(options, rows))
}

/// The study of one kept set, named by elastic mode numbers within each family (Table
/// 6.1's rows, 1-based): one row, with every mode in `added`. `options.ordering` and
/// `options.max_kept` are not used.
pub fn study_kept_set(
    s: &StructuralModel,
    options: &StudyOptions,
    bending: &[usize],
    torsion: &[usize],
) -> Result<TruncationStudy, FeError> {
    let p = prepare(s, options)?;
    let all: Vec<ModeRef> = p.groups.iter().flatten().copied().collect();
    let mut kept = Vec::new();
    for (family, numbers, name) in [
        (Family::Bending, bending, "bending mode number"),
        (Family::Torsion, torsion, "torsion mode number"),
    ] {
        for &n in numbers {
            let m = all
                .iter()
                .find(|m| m.family == family && m.number == n)
                .ok_or(FeError::InvalidArgument {
                    name,
                    value: n as f64,
                    requirement: "an elastic mode of the discretisation",
                })?;
            if !kept.contains(m) {
                kept.push(*m);
            }
        }
    }
    kept.sort_by(|a, b| a.frequency_hz.total_cmp(&b.frequency_hz));
    let row = p.row(s, options.spin_rad_s, &kept, kept.clone())?;
    Ok(p.finish(options, vec![row]))
}
