//! Truncation guidance (thesis section 6.3 and chapter 7, future work item 4): which
//! frozen modes the spin couples, which must be kept or dropped together, and what a
//! truncation costs in Campbell frequencies and in the simulated response.
//!
//! # Coupling measures
//!
//! In mass-normalised frozen modes the gyroscopic matrix is
//! $\hat G = \phi^TG\phi = h(ab^T - ba^T)$, $h = I_S\Omega$ (eq. 4.54, [`crate::spinning`]):
//! bending mode $i$ (tip slope $a_i$) and torsion mode $j$ (tip twist $b_j$) are coupled by
//! $g_{ij} = h a_i b_j$ [1/s], and two bending (or two torsion) modes not at all. The coupling
//! to the Tisserand rotations is $\Delta = \phi^TR = [\,hb\;\; -ha\,]$ (4.55); in the
//! normalised rotations $\sqrt{I_2}\theta_2$, $\sqrt{I_3}\theta_3$ it is $g_{i\theta_3} =
//! h a_i/\sqrt{I_3}$ for bending mode $i$ and $g_{j\theta_2} = -h b_j/\sqrt{I_2}$ for torsion
//! mode $j$ (rigid $\lambda = 0$).
//!
//! For the pair alone, $H(\omega) = \begin{pmatrix}\lambda_i - \omega^2 & i\omega g\\ -i\omega g &
//! \lambda_j - \omega^2\end{pmatrix}$; for weak coupling second-order perturbation at
//! $\omega \approx \omega_i$ gives the relative frequency shift of mode $i$ caused by mode $j$
//!
//! $$\varepsilon_{ij} = \frac{\delta\omega_i}{\omega_i} = \frac{g_{ij}^2}{2(\lambda_i - \lambda_j)},$$
//!
//! equal and opposite for mode $j$ (the pair repels), and the first-order participation of
//! mode $j$ in the complex mode $i$, $\kappa_{ij} = \omega_i|g_{ij}|/|\lambda_i - \lambda_j|$.
//! $|\varepsilon_{ij}|$ is what dropping $j$ costs mode $i$'s Campbell frequency (to second
//! order), so it is the ranking and grouping measure:
//!
//! * **ranking**: each elastic mode's predicted spin shift $s_i = \sum_j \varepsilon_{ij}$
//!   over all other modes, the rigid rotations included ([`ModeCoupling`]);
//! * **grouping** (criterion): modes $i$ and $j$ belong to the same group iff
//!   $|\varepsilon_{ij}| \ge \tau$ or $\kappa_{ij} \ge 1$ (perturbation theory has failed:
//!   the pair forms one complex mode), closed transitively ([`CouplingAnalysis::groups`]).
//!   Truncating inside a group costs more than $\tau$ in relative frequency; the thesis'
//!   "strongly coupled modes must be truncated or incorporated as a unit".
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
//! # Findings (15-body model, first 8 Campbell frequencies; tests in `tests/fe.rs`)
//!
//! * At the thesis' 10 rad/s only one pair is strongly coupled: bending 7 (27.741 Hz) and
//!   torsion 6 (27.727 Hz), $\kappa = 1.3$; all others have $\kappa < 0.04$. Keeping B7
//!   without T6 puts the two complex modes near 27.73 Hz off; adding T6 removes that
//!   error, adding T7 instead does not.
//! * Once the target range is kept, the error is set by the nutation branch: each dropped
//!   bending mode $j$ raises it by $\varepsilon_{j,\mathrm{rigid}}$ (the rotor's tip
//!   compliance), so the error falls slowly with the high bending modes (1.4e-6 with 16
//!   modes kept, 1.8e-9 with 27 of 28 at 10 rad/s; 5e-3 and 6.5e-6 at 1000 rad/s). The
//!   prediction matches the exact error to 0.05 % at 10 rad/s and 5 % at 100 rad/s, and
//!   overestimates it (up to 2.8x) at 1000 rad/s, where most pairs have $\kappa > 1$ and
//!   every mode falls into one group.
//! * The response with every mode kept equals the physical-coordinate integration to
//!   $\sim 10^{-10}$ relative.

use nalgebra::{DMatrix, DVector};

use crate::experiment::{closed_form_initial_state, ClosedFormInitialState};
use crate::frozen::FrozenModes;
use crate::integrate::{integrate, Integrator};
use crate::spinning::GyroscopicModalModel;
use crate::structure::StructuralModel;
use crate::tisserand::TisserandSystem;
use crate::FeError;

/// Which family a frozen mode belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Family {
    /// In-plane bending.
    Bending,
    /// Torsion.
    Torsion,
}

/// One elastic frozen mode.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ModeRef {
    /// Bending or torsion.
    pub family: Family,
    /// Index into [`FrozenModes::bending`] or [`FrozenModes::torsion`] (rigid modes first).
    pub index: usize,
    /// 1-based elastic mode number within its family (Table 6.1's row).
    pub number: usize,
    /// Frozen natural frequency \[Hz\].
    pub frequency_hz: f64,
}

/// The coupling of one pair of elastic modes.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct PairCoupling {
    /// The bending mode.
    pub bending: ModeRef,
    /// The torsion mode.
    pub torsion: ModeRef,
    /// $g = (\phi^TG\phi)_{ij} = h a_i b_j$ [1/s].
    pub gyroscopic_per_s: f64,
    /// $\varepsilon = g^2/(2(\lambda_i - \lambda_j))$: relative shift of the bending mode's
    /// frequency caused by the torsion mode (the torsion mode's is $-\varepsilon$ relative to
    /// its own frequency).
    pub frequency_shift: f64,
    /// $\kappa = \max(\omega_i, \omega_j)|g|/|\lambda_i - \lambda_j|$, first-order participation.
    pub participation: f64,
}

/// Coupling summary of one elastic mode.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ModeCoupling {
    /// The mode.
    pub mode: ModeRef,
    /// Its row of $\Delta = \phi^TR$: coupling to $(\dot\theta_2, \dot\theta_3)$ [kg^{1/2} m/s].
    pub delta: [f64; 2],
    /// $\varepsilon$ with the Tisserand rotations (the rigid mode it couples to).
    pub rigid_frequency_shift: f64,
    /// $s_i = \sum_j\varepsilon_{ij}$, the predicted relative Campbell shift \[1\].
    pub predicted_shift: f64,
    /// The elastic mode with the largest $|\varepsilon|$ and that value.
    pub strongest_partner: Option<(ModeRef, f64)>,
}

/// Gyroscopic coupling of the frozen modes at one spin.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct CouplingAnalysis {
    /// Spin [rad/s].
    pub spin_rad_s: f64,
    /// $h = I_S\Omega$ [kg m^2/s].
    pub rotor_momentum_kg_m2_s: f64,
    /// Elastic modes ranked by $|s_i|$, descending.
    pub ranking: Vec<ModeCoupling>,
    /// Every bending-torsion pair, by $|\varepsilon|$ descending.
    pub pairs: Vec<PairCoupling>,
}

fn elastic_refs(frozen: &FrozenModes) -> (Vec<ModeRef>, Vec<ModeRef>) {
    let make = |m: &crate::frozen::RealModes, family| {
        let f = m.elastic_frequencies_hz();
        (m.rigid..m.eigenvalues.len())
            .map(|j| ModeRef {
                family,
                index: j,
                number: j - m.rigid + 1,
                frequency_hz: f[j - m.rigid],
            })
            .collect::<Vec<_>>()
    };
    (
        make(&frozen.bending, Family::Bending),
        make(&frozen.torsion, Family::Torsion),
    )
}

impl CouplingAnalysis {
    /// The coupling measures of the module docs for `frozen` of `s` at `spin_rad_s`.
    pub fn new(s: &StructuralModel, frozen: &FrozenModes, spin_rad_s: f64) -> Self {
        let h = s.model.rotor.spin_inertia_kg_m2 * spin_rad_s;
        // Tip slope / twist of the unit-modal-mass rigid rotation and twist:
        // 1/sqrt(I_2) and 1/sqrt(I_3).
        let (a_rot, b_twist) = (frozen.tip_slope[1], frozen.tip_twist[0]);
        let (bref, tref) = elastic_refs(frozen);
        let lb = &frozen.bending.eigenvalues;
        let lt = &frozen.torsion.eigenvalues;
        let mut pairs = Vec::with_capacity(bref.len() * tref.len());
        for b in &bref {
            for t in &tref {
                let g = h * frozen.tip_slope[b.index] * frozen.tip_twist[t.index];
                let (li, lj) = (lb[b.index], lt[t.index]);
                let d = li - lj;
                let wmax = li.max(lj).max(0.0).sqrt();
                pairs.push(PairCoupling {
                    bending: *b,
                    torsion: *t,
                    gyroscopic_per_s: g,
                    frequency_shift: g * g / (2.0 * d),
                    participation: if d == 0.0 {
                        f64::INFINITY
                    } else {
                        wmax * g.abs() / d.abs()
                    },
                });
            }
        }
        let mut ranking = Vec::new();
        for m in bref.iter().chain(&tref) {
            let (lam, delta, g_rigid) = match m.family {
                Family::Bending => {
                    let a = frozen.tip_slope[m.index];
                    (lb[m.index], [0.0, -h * a], h * a * b_twist)
                }
                Family::Torsion => {
                    let b = frozen.tip_twist[m.index];
                    (lt[m.index], [h * b, 0.0], -h * b * a_rot)
                }
            };
            let rigid = g_rigid * g_rigid / (2.0 * lam);
            let mut shift = rigid;
            let mut best: Option<(ModeRef, f64)> = None;
            for p in &pairs {
                let (other, e) = match m.family {
                    Family::Bending if p.bending.index == m.index => (p.torsion, p.frequency_shift),
                    Family::Torsion if p.torsion.index == m.index => {
                        (p.bending, -p.frequency_shift)
                    }
                    _ => continue,
                };
                shift += e;
                if best.is_none_or(|(_, v)| e.abs() > v.abs()) {
                    best = Some((other, e));
                }
            }
            ranking.push(ModeCoupling {
                mode: *m,
                delta,
                rigid_frequency_shift: rigid,
                predicted_shift: shift,
                strongest_partner: best,
            });
        }
        ranking.sort_by(|x, y| y.predicted_shift.abs().total_cmp(&x.predicted_shift.abs()));
        pairs.sort_by(|x, y| y.frequency_shift.abs().total_cmp(&x.frequency_shift.abs()));
        CouplingAnalysis {
            spin_rad_s,
            rotor_momentum_kg_m2_s: h,
            ranking,
            pairs,
        }
    }

    /// Second-order prediction of the relative Campbell-frequency error of keeping only
    /// `kept` (plus the rigid modes), over the kept modes up to `max_frequency_hz` and the
    /// nutation branch:
    ///
    /// $$e = \max\Big(\max_{i\in K,\ f_i \le f_{max}}\Big|\sum_{j\notin K}\varepsilon_{ij}\Big|,\
    ///   \Big|\sum_{j\notin K}\varepsilon_{j,\mathrm{rigid}}\Big|\Big).$$
    ///
    /// The second term is the nutation mode's: with $P_a \approx -a_0^2/\omega^2 + \sum a_j^2/
    /// \lambda_j$ (and $P_b$ alike) in $P_aP_b = 1/(\omega h)^2$ ([`crate::spinning`]), each elastic
    /// mode lowers the nutation frequency $\omega_N \approx h/\sqrt{I_2I_3}$ by the relative
    /// amount $g_{j,\mathrm{rigid}}^2/(2\lambda_j) = \varepsilon_{j,\mathrm{rigid}}$, so dropping it
    /// raises $\omega_N$ by that much. Valid while every dropped pair is weak ($\kappa \ll 1$).
    pub fn predicted_truncation_error(&self, kept: &[ModeRef], max_frequency_hz: f64) -> f64 {
        let is_kept = |m: &ModeRef| {
            kept.iter()
                .any(|k| k.family == m.family && k.index == m.index)
        };
        let nutation: f64 = self
            .ranking
            .iter()
            .filter(|m| !is_kept(&m.mode))
            .map(|m| m.rigid_frequency_shift)
            .sum();
        let mut worst = nutation.abs();
        for m in kept.iter().filter(|m| m.frequency_hz <= max_frequency_hz) {
            let e: f64 = self
                .pairs
                .iter()
                .filter_map(|p| match m.family {
                    Family::Bending if p.bending.index == m.index && !is_kept(&p.torsion) => {
                        Some(p.frequency_shift)
                    }
                    Family::Torsion if p.torsion.index == m.index && !is_kept(&p.bending) => {
                        Some(-p.frequency_shift)
                    }
                    _ => None,
                })
                .sum();
            worst = worst.max(e.abs());
        }
        worst
    }

    /// The modes to keep for frequencies up to `cutoff_hz`: every elastic mode at or below
    /// it plus the rest of its group at `tolerance` ([`CouplingAnalysis::groups`]), by
    /// frequency.
    pub fn keep_set(&self, cutoff_hz: f64, tolerance: f64) -> Vec<ModeRef> {
        let mut out: Vec<ModeRef> = self
            .groups(tolerance)
            .into_iter()
            .filter(|g| g.iter().any(|m| m.frequency_hz <= cutoff_hz))
            .flatten()
            .collect();
        out.sort_by(|a, b| a.frequency_hz.total_cmp(&b.frequency_hz));
        out
    }

    /// Groups of strongly coupled elastic modes (criterion in the module docs: $|\varepsilon|
    /// \ge$ `tolerance` or $\kappa \ge 1$), each sorted by frequency, the groups by their
    /// lowest frequency. Modes coupled to nothing form groups of one.
    pub fn groups(&self, tolerance: f64) -> Vec<Vec<ModeRef>> {
        let mut modes: Vec<ModeRef> = self.ranking.iter().map(|m| m.mode).collect();
        modes.sort_by(|a, b| a.frequency_hz.total_cmp(&b.frequency_hz));
        let key = |m: &ModeRef| (m.family, m.index);
        let pos = |m: &ModeRef| modes.iter().position(|x| key(x) == key(m)).unwrap_or(0);
        let mut parent: Vec<usize> = (0..modes.len()).collect();
        fn find(p: &mut [usize], mut i: usize) -> usize {
            while p[i] != i {
                p[i] = p[p[i]];
                i = p[i];
            }
            i
        }
        for p in &self.pairs {
            if p.frequency_shift.abs() >= tolerance || p.participation >= 1.0 {
                let (a, b) = (
                    find(&mut parent, pos(&p.bending)),
                    find(&mut parent, pos(&p.torsion)),
                );
                if a != b {
                    parent[a.max(b)] = a.min(b);
                }
            }
        }
        let mut groups: Vec<Vec<ModeRef>> = Vec::new();
        let mut root_of: Vec<(usize, usize)> = Vec::new();
        for i in 0..modes.len() {
            let r = find(&mut parent, i);
            match root_of.iter().find(|(root, _)| *root == r) {
                Some(&(_, g)) => groups[g].push(modes[i]),
                None => {
                    root_of.push((r, groups.len()));
                    groups.push(vec![modes[i]]);
                }
            }
        }
        groups
    }
}

/// How [`study`] grows the kept set.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Ordering {
    /// One mode at a time, ascending frozen frequency.
    Frequency,
    /// One group ([`CouplingAnalysis::groups`]) at a time, by its lowest frequency.
    Groups,
}

/// Options of [`study`].
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct StudyOptions {
    /// Spin [rad/s], nonzero.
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

/// The simulated-response part of a [`study`].
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ResponseOptions {
    /// Closed-form mode used as initial state (2 = the thesis').
    pub mode: usize,
    /// Implicit-midpoint step \[s\].
    pub dt_s: f64,
    /// End time \[s\].
    pub t_end_s: f64,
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

/// Relative errors of the first `target.len()` roots against the nearest roots of `m`.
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
                .map(|r| (r.omega_rad_s - w).abs() / w)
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
    let nb = s.bending_dofs();
    let nt = s.torsion_dofs();
    let n = nb + nt;
    let mut m = DMatrix::zeros(n, n);
    let mut k = DMatrix::zeros(n, n);
    m.view_mut((0, 0), (nb, nb)).copy_from(&s.bending.mass);
    m.view_mut((nb, nb), (nt, nt)).copy_from(&s.torsion.mass);
    k.view_mut((0, 0), (nb, nb)).copy_from(&s.bending.stiffness);
    k.view_mut((nb, nb), (nt, nt))
        .copy_from(&s.torsion.stiffness);
    let h = s.model.rotor.spin_inertia_kg_m2 * spin_rad_s;
    let (th, ps) = (s.tip_slope_dof, nb + s.tip_twist_dof);
    let mut g = DMatrix::zeros(n, n);
    g[(th, ps)] = h;
    g[(ps, th)] = -h;
    let chol = nalgebra::Cholesky::new(m).ok_or(FeError::SingularMass { which: "full" })?;
    let mk = chol.solve(&k);
    let mg = chol.solve(&g);
    let mut a = DMatrix::zeros(2 * n, 2 * n);
    a.view_mut((0, n), (n, n)).fill_with_identity();
    a.view_mut((n, 0), (n, n)).copy_from(&(-mk));
    a.view_mut((n, n), (n, n)).copy_from(&(-mg));
    let mut y0 = DVector::zeros(2 * n);
    let sb = &frozen.bending.shapes;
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
            let u: f64 = (0..nb).map(|c| s.displacement_map[(tip, c)] * y[c]).sum();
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

/// The truncation error study of the module docs.
pub fn study(s: &StructuralModel, options: &StudyOptions) -> Result<TruncationStudy, FeError> {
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
        if !(r.dt_s.is_finite() && r.dt_s > 0.0) {
            return Err(FeError::InvalidArgument {
                name: "dt",
                value: r.dt_s,
                requirement: "finite and > 0",
            });
        }
        if !(r.t_end_s.is_finite() && r.t_end_s > 0.0 && r.t_end_s / r.dt_s <= 1e7) {
            return Err(FeError::InvalidArgument {
                name: "t_end",
                value: r.t_end_s,
                requirement: "finite, > 0 and at most 1e7 steps",
            });
        }
    }
    let frozen = FrozenModes::new(s)?;
    let is = s.model.rotor.spin_inertia_kg_m2;
    let coupling = CouplingAnalysis::new(s, &frozen, spin);
    let groups = coupling.groups(options.tolerance);
    let full = GyroscopicModalModel::new(&frozen, is, crate::Keep::ALL);
    let nmax = options.target_modes.min(full.frequency_count());
    let reference = full.modes(spin, nmax)?;
    let target: Vec<f64> = reference.iter().map(|m| m.omega_rad_s).collect();
    let steps: Vec<Vec<ModeRef>> = match options.ordering {
        Ordering::Groups => groups.clone(),
        Ordering::Frequency => groups
            .iter()
            .flatten()
            .copied()
            .fold(Vec::new(), |mut v, m| {
                v.push(vec![m]);
                v
            }),
    };
    let mut steps = steps;
    if matches!(options.ordering, Ordering::Frequency) {
        steps.sort_by(|a, b| a[0].frequency_hz.total_cmp(&b[0].frequency_hz));
    }
    let resp = match &options.response {
        Some(r) => {
            let init = closed_form_initial_state(s, &frozen, spin, r.mode)?;
            let reference = physical_response(s, &frozen, spin, &init, r.dt_s, r.t_end_s)?;
            Some((r, init, reference))
        }
        None => None,
    };
    let (mut kb, mut kt) = (Vec::new(), Vec::new());
    let mut kept_refs: Vec<ModeRef> = Vec::new();
    let f_top = reference.last().map_or(0.0, |m| m.frequency_hz);
    let mut rows = Vec::new();
    let mut kept = 0;
    for step in steps {
        if kept + step.len() > options.max_kept && kept > 0 {
            break;
        }
        for m in &step {
            match m.family {
                Family::Bending => kb.push(m.index),
                Family::Torsion => kt.push(m.index),
            }
        }
        kept += step.len();
        kept_refs.extend(step.iter().copied());
        let predicted_error = coupling.predicted_truncation_error(&kept_refs, 1.01 * f_top);
        let model = GyroscopicModalModel::with_modes(&frozen, is, &kb, &kt)?;
        let frequency_error = frequency_errors(&model, spin, &target)?;
        let response_error = match &resp {
            Some((r, init, reference)) => {
                let sys = TisserandSystem::with_modes(s, &frozen, spin, &kb, &kt, 0.0);
                let sig = tisserand_signals(s, &frozen, &sys, init, r)?;
                Some(response_error(&sig, reference))
            }
            None => None,
        };
        rows.push(StudyRow {
            kept,
            added: step,
            max_frequency_error: frequency_error.iter().copied().fold(0.0, f64::max),
            frequency_error,
            predicted_error,
            response_error,
        });
    }
    Ok(TruncationStudy {
        options: *options,
        coupling,
        groups,
        reference_frequencies_hz: reference.iter().map(|m| m.frequency_hz).collect(),
        rows,
    })
}
