//! Gyroscopic coupling of the frozen modes (thesis section 6.3 and chapter 7, future
//! work item 4): which frozen modes the spin couples, and which must be kept or dropped
//! together.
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

use crate::frozen::FrozenModes;
use crate::structure::StructuralModel;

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
        let h = s.model.rotor().spin_inertia_kg_m2 * spin_rad_s;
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
