//! Steady-state response against wheel speed ("jitter"), its RMS, worst case and the
//! waterfall.
//!
//! At wheel speed $\Omega$ (the swept rotor; the others at their file speeds, the
//! gyroscopic matrix following $\Omega$), harmonic $i$ drives at $\omega_i = h_i|\Omega|$; the
//! modal equations $Z(\omega_i)x = [R\ \Phi]^Tf$ ([`crate::ModalModel::dynamic_stiffness`]),
//! quadratic in the speed, are linearised in it and put in Schur form once per harmonic
//! (`SpeedOperator`), so that each speed costs one triangular solve; the static residual of
//! the modes not kept is added. Amplitude of output $y$ for harmonic $i$:
//! $A_i = \Omega^2\sqrt{|y_F|^2C_i^2 + |y_T|^2T_i^2 + |y_A|^2A_i^2}$ (unit-load responses of the
//! three independent-phase components); the RMS over time of the sum of harmonics at
//! distinct frequencies is $r(\Omega) = \sqrt{\sum_iA_i^2/2}$. An undamped resonance exactly
//! on the grid gives an infinite amplitude.
//!
//! The summary ([`JitterSweep::summary`]) does not read the grid (a resonance at 0.5 %
//! damping is narrower than most grids): on the band $[\Omega_a, \Omega_b]$ from the least
//! to the largest speed of the grid,
//!
//! * the **worst RMS** is $\max r(\Omega)$ over the band, the largest of $r$ at the band's
//!   ends and of its local maxima located by [`crate::peaks::locate_peaks`], to
//!   [`crate::peaks::AMPLITUDE_RTOL`] relative: each harmonic's amplitude is searched from
//!   the poles of its response in the speed (the eigenvalues of its speed operator, i.e.
//!   the damped critical speeds of its order), the RMS from those located maxima (its
//!   narrow peaks), and both from the grid's own maxima (its broad ones); an undamped
//!   resonance in the band makes it infinite;
//! * the **RMS over speeds** is that of a speed uniformly distributed on the band,
//!   $\sqrt{\frac1{\Omega_b - \Omega_a}\int_{\Omega_a}^{\Omega_b} r(\Omega)^2\,d\Omega}$, by
//!   adaptive Gauss-Kronrod ([`crate::peaks::integrate`]) with breakpoints at the located
//!   peaks (at one speed, $r$ there);
//! * the grid's own largest sample and trapezoidal mean are kept beside them
//!   (`grid_worst_rms`, `grid_worst_speed_rad_s`, `grid_rms_over_speeds`).
//!
//! [`JitterSweep::peaks`] lists the located local maxima of the RMS and of each harmonic's
//! amplitude (which peaks at its own order's resonances), for figures to draw the true
//! peaks between grid points.

use nalgebra::DVector;
use num_complex::Complex64;
use rayon::prelude::*;

use crate::disturbance::WheelDisturbance;
use crate::frf::input_load;
use crate::modal::ModalModel;
use crate::peaks::Resonance;
use crate::ResponseError;

mod located;

/// Amplitudes against wheel speed.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct JitterSweep {
    /// Rotor swept.
    pub rotor: String,
    /// Wheel speeds \[rad/s\].
    pub speed_rad_s: Vec<f64>,
    /// Orders of the harmonics.
    pub orders: Vec<f64>,
    /// Output names.
    pub outputs: Vec<String>,
    /// `amplitude[o][i][s]`: output `o`, harmonic `i`, speed `s` (output units).
    pub amplitude: Vec<Vec<Vec<f64>>>,
    /// `rms[o][s]`: $\sqrt{\sum_iA_i^2/2}$.
    pub rms: Vec<Vec<f64>>,
    /// `peaks[o]`: the located local maxima of output `o`'s RMS and harmonic amplitudes
    /// on the band, by position within each curve (module docs).
    pub peaks: Vec<Vec<JitterPeak>>,
    /// The located summary per output (module docs).
    #[serde(skip)]
    pub located: Vec<JitterSummary>,
}

/// A located local maximum of one curve of a sweep.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct JitterPeak {
    /// The harmonic's order whose amplitude peaks; `None` for the RMS.
    pub order: Option<f64>,
    /// Speed of the maximum \[rad/s\].
    pub speed_rad_s: f64,
    /// The curve's value there (output units; infinite at an undamped resonance).
    pub value: f64,
}

/// Summary of one output over the sweep's band (module docs).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct JitterSummary {
    /// Output name.
    pub output: String,
    /// Speed of the largest RMS on the band \[rad/s\] (located).
    pub worst_speed_rad_s: f64,
    /// That RMS.
    pub worst_rms: f64,
    /// RMS over a speed uniform on the band (an integral), or over the weights given to
    /// [`JitterSweep::summary`].
    pub rms_over_speeds: f64,
    /// Speed of the grid's largest RMS sample \[rad/s\].
    pub grid_worst_speed_rad_s: f64,
    /// The grid's largest RMS sample.
    pub grid_worst_rms: f64,
    /// The grid's trapezoidal RMS over speeds (the grid's weights when given).
    pub grid_rms_over_speeds: f64,
}

/// The sweep of `rotor` over `speeds_rad_s` with disturbance `dist`, for named outputs:
/// the grid's amplitudes, and the located peaks and band integrals of the summary (module
/// docs).
pub fn jitter_sweep(
    modal: &ModalModel,
    rotor: usize,
    dist: &WheelDisturbance,
    outputs: &[String],
    speeds_rad_s: &[f64],
) -> Result<JitterSweep, ResponseError> {
    let (mut sweep, model) = grid_sweep(modal, rotor, dist, outputs, speeds_rad_s)?;
    if !speeds_rad_s.is_empty() {
        sweep.peaks = model.peaks(&sweep);
        sweep.located = model.located_summary(&sweep);
    }
    Ok(sweep)
}

/// [`jitter_sweep`] on the grid alone: no located peaks (`peaks` and `located` empty), so
/// [`JitterSweep::summary`] gives the grid's sample maximum and trapezoidal mean (what a
/// caller that prints only the grid needs).
pub fn jitter_sweep_on_grid(
    modal: &ModalModel,
    rotor: usize,
    dist: &WheelDisturbance,
    outputs: &[String],
    speeds_rad_s: &[f64],
) -> Result<JitterSweep, ResponseError> {
    Ok(grid_sweep(modal, rotor, dist, outputs, speeds_rad_s)?.0)
}

/// The grid sweep and the model that computed it.
fn grid_sweep<'a>(
    modal: &'a ModalModel,
    rotor: usize,
    dist: &WheelDisturbance,
    outputs: &[String],
    speeds_rad_s: &[f64],
) -> Result<(JitterSweep, JitterModel<'a>), ResponseError> {
    for &speed in speeds_rad_s {
        crate::error::check_range("speed_rad_s", speed, f64::MIN, f64::MAX, "finite")?;
    }
    let (lo, hi) = band_of(speeds_rad_s);
    let model = JitterModel::new(modal, rotor, dist, outputs, (lo.min(hi), hi.max(lo)))?;
    let (amplitude, rms) = model.evaluate(speeds_rad_s);
    let sweep = JitterSweep {
        rotor: model.name.clone(),
        speed_rad_s: speeds_rad_s.to_vec(),
        orders: model.harmonics.iter().map(|h| h.order).collect(),
        outputs: outputs.to_vec(),
        amplitude,
        rms,
        peaks: Vec::new(),
        located: Vec::new(),
    };
    Ok((sweep, model))
}

/// The prepared response of one swept wheel: unit loads, their modal loads and static
/// residuals, and one speed operator per harmonic and sense, so that any speed in the
/// band it was built for costs triangular solves.
pub struct JitterModel<'a> {
    modal: &'a ModalModel,
    rotor: usize,
    name: String,
    harmonics: Vec<crate::disturbance::WheelHarmonic>,
    unit: UnitLoads,
    cm: Vec<DVector<Complex64>>,
    ops: Vec<[Option<SpeedOperator>; 2]>,
    outputs: usize,
}

impl<'a> JitterModel<'a> {
    /// The model of `rotor` with disturbance `dist` for named outputs, for speeds in
    /// `band_rad_s` (forward operators if it reaches above 0, backward below).
    pub fn new(
        modal: &'a ModalModel,
        rotor: usize,
        dist: &WheelDisturbance,
        outputs: &[String],
        band_rad_s: (f64, f64),
    ) -> Result<Self, ResponseError> {
        dist.validate("disturbance")?;
        let sys = &modal.system;
        let harmonics = dist.effective_harmonics();
        let rows: Vec<DVector<f64>> = outputs
            .iter()
            .map(|n| sys.output("output", n).map(|o| o.row))
            .collect::<Result<_, _>>()?;
        let cm: Vec<DVector<Complex64>> = rows
            .iter()
            .map(|c| modal.project_output(c).map(|x| Complex64::new(x, 0.0)))
            .collect();
        let name = sys.rotors()[rotor].name.clone();
        let kinds = ["radial_force", "radial_torque", "axial_force"];
        // Unit loads for forward and backward sense, their modal loads and static residuals.
        let mut unit = Vec::new();
        for sense in [1.0, -1.0] {
            let spins = vec![sense; sys.rotors().len()];
            let mut per_kind = Vec::new();
            for k in kinds {
                let f = input_load(sys, "rotor", &format!("{name}.{k}"), &spins)?;
                let bm = modal.project_load(&f);
                let res: Vec<Complex64> = match modal.residual_response(&f) {
                    Some(r) => rows
                        .iter()
                        .map(|c| c.iter().zip(r.iter()).map(|(a, b)| *b * *a).sum())
                        .collect(),
                    None => vec![Complex64::default(); rows.len()],
                };
                per_kind.push((bm, res));
            }
            unit.push(per_kind);
        }
        let nh = harmonics.len();
        // One operator per harmonic and sense present (forward for positive speeds, backward
        // for negative ones), the Schur forms built in parallel; `None` where the operator is
        // ill-conditioned, and those speeds are solved directly.
        let present = [band_rad_s.1 > 0.0, band_rad_s.0 < 0.0];
        let tasks: Vec<(usize, usize)> = (0..nh)
            .flat_map(|i| (0..2).map(move |b| (i, b)))
            .filter(|&(_, b)| present[b])
            .collect();
        let built: Vec<Option<SpeedOperator>> = tasks
            .par_iter()
            .map(|&(i, b)| {
                let bms: Vec<&DVector<Complex64>> = unit[b].iter().map(|l| &l.0).collect();
                let sense = [1.0, -1.0][b];
                SpeedOperator::new(modal, rotor, harmonics[i].order, sense, &bms, &cm).ok()
            })
            .collect();
        let mut ops: Vec<[Option<SpeedOperator>; 2]> = vec![[None, None]; nh];
        for (&(i, b), op) in tasks.iter().zip(built) {
            ops[i][b] = op;
        }
        Ok(JitterModel {
            modal,
            rotor,
            name,
            harmonics,
            unit,
            cm,
            ops,
            outputs: rows.len(),
        })
    }

    /// `(amplitude[o][i][s], rms[o][s])` at `speeds_rad_s`, as in [`JitterSweep`]: the
    /// speeds in one contiguous chunk per thread (each speed's numbers do not depend on
    /// the chunking).
    pub fn evaluate(&self, speeds_rad_s: &[f64]) -> (Vec<Vec<Vec<f64>>>, Vec<Vec<f64>>) {
        let (no, nh, ns) = (self.outputs, self.harmonics.len(), speeds_rad_s.len());
        let threads = rayon::current_num_threads().max(1);
        let chunk = ns.div_ceil(threads).max(1);
        let parts: Vec<Amplitudes> = speeds_rad_s
            .par_chunks(chunk)
            .map(|sp| self.run(sp, None))
            .collect();
        let mut amplitude = vec![vec![Vec::with_capacity(ns); nh]; no];
        let mut rms = vec![Vec::with_capacity(ns); no];
        for (a, r) in parts {
            for o in 0..no {
                for i in 0..nh {
                    amplitude[o][i].extend_from_slice(&a[o][i]);
                }
                rms[o].extend_from_slice(&r[o]);
            }
        }
        (amplitude, rms)
    }

    /// The poles of harmonic `i`'s response in the speed (all harmonics' if `None`), from
    /// the eigenvalues $w$ of its speed operators: centre $\pm\mathrm{Re}\,w$ (forward,
    /// backward), half-width $|\mathrm{Im}\,w|$; a harmonic solved directly (no operator)
    /// takes the frozen natural frequencies over its order, each its modal damping wide.
    pub fn resonances(&self, i: Option<usize>) -> Vec<Resonance> {
        let mut out = Vec::new();
        for (k, h) in self.harmonics.iter().enumerate() {
            if i.is_some_and(|i| i != k) {
                continue;
            }
            for (b, sense) in [1.0, -1.0].into_iter().enumerate() {
                match &self.ops[k][b] {
                    Some(op) => out.extend(
                        op.schur
                            .eigenvalues()
                            .iter()
                            .filter(|w| w.re > 0.0 && w.re.is_finite())
                            .map(|w| Resonance {
                                centre: sense * w.re,
                                half_width: w.im.abs(),
                            }),
                    ),
                    None => {
                        let lam = &self.modal.eigenvalues;
                        let coef = self.modal.system.damping.modal_coefficients(0, lam);
                        out.extend(lam.iter().zip(coef).filter(|(l, _)| **l > 0.0).map(
                            |(l, c)| Resonance {
                                centre: sense * l.sqrt() / h.order,
                                half_width: (0.5 * c).max(1e-3 * l.sqrt()) / h.order,
                            },
                        ));
                    }
                }
            }
        }
        out
    }
}

/// `[min, max]` of a list of speeds.
fn band_of(s: &[f64]) -> (f64, f64) {
    let lo = s.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = s.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    (lo, hi)
}

/// Right-hand sides solved together by one [`crate::schur::ShiftedSchur::solve_block`]:
/// each speed's three load components and the next speeds' share one pass over the Schur
/// factor.
const BLOCK: usize = 4;

/// Unit-load modal loads and static residuals per sense (forward, backward) and load
/// component (radial force, radial torque, axial force).
type UnitLoads = Vec<Vec<(DVector<Complex64>, Vec<Complex64>)>>;

/// `(amplitude[o][i][s], rms[o][s])` of a run of speeds, as in [`JitterSweep`].
type Amplitudes = (Vec<Vec<Vec<f64>>>, Vec<Vec<f64>>);

impl JitterModel<'_> {
    /// `(amplitude[o][i][s], rms[o][s])` over the speeds `speeds`; with `only = Some(i)`
    /// harmonic `i` alone (the others' amplitudes and the RMS are then left out).
    fn run(&self, speeds: &[f64], only: Option<usize>) -> Amplitudes {
        let (no, nh, ns) = (self.outputs, self.harmonics.len(), speeds.len());
        let sys = &self.modal.system;
        let mut amplitude = vec![vec![vec![0.0; ns]; nh]; no];
        let mut rms = vec![vec![0.0; ns]; no];
        // |y| per speed, load component and output.
        let mut norms = vec![0.0; ns * 3 * no];
        let size = 2 * self.modal.size();
        let (mut zr, mut zi) = (vec![[0.0; BLOCK]; size], vec![[0.0; BLOCK]; size]);
        let (mut ar, mut ai) = (vec![[0.0; BLOCK]; no], vec![[0.0; BLOCK]; no]);
        for (i, h) in self.harmonics.iter().enumerate() {
            if only.is_some_and(|k| k != i) {
                continue;
            }
            let coef = [
                h.radial_force_n_s2,
                h.radial_torque_n_m_s2,
                h.axial_force_n_s2,
            ];
            for back in 0..2 {
                let Some(op) = &self.ops[i][back] else {
                    continue;
                };
                let loads = &self.unit[back];
                // (speed, component) pairs of this sense, speed by speed.
                let jobs: Vec<(usize, usize)> = speeds
                    .iter()
                    .enumerate()
                    .filter(|&(_, &v)| v != 0.0 && usize::from(v < 0.0) == back)
                    .flat_map(|(s, _)| (0..3).map(move |kind| (s, kind)))
                    .filter(|&(_, kind)| coef[kind] != 0.0)
                    .collect();
                for block in jobs.chunks(BLOCK) {
                    // A short last block repeats its last entry (solved, not used).
                    let job = |k: usize| block[k.min(block.len() - 1)];
                    let shifts =
                        std::array::from_fn(|k| Complex64::new(speeds[job(k).0].abs(), 0.0));
                    let inputs = std::array::from_fn(|k| op.inputs[job(k).1].as_slice());
                    op.schur
                        .solve_block::<BLOCK>(shifts, inputs, &mut zr, &mut zi);
                    // y = c . z summed from zero in index order (as `Iterator::sum`), each
                    // product and sum as Complex64 computes them.
                    for o in 0..no {
                        ar[o] = [0.0; BLOCK];
                        ai[o] = [0.0; BLOCK];
                    }
                    for (x, (xr, xi)) in zr.iter().zip(&zi).enumerate() {
                        for ((a_r, a_i), c) in ar.iter_mut().zip(ai.iter_mut()).zip(&op.outputs) {
                            let c = c[x];
                            for k in 0..BLOCK {
                                a_r[k] += c.re * xr[k] - c.im * xi[k];
                                a_i[k] += c.re * xi[k] + c.im * xr[k];
                            }
                        }
                    }
                    for (k, &(s, kind)) in block.iter().enumerate() {
                        let res = &loads[kind].1;
                        for o in 0..no {
                            norms[(s * 3 + kind) * no + o] =
                                (Complex64::new(ar[o][k], ai[o][k]) + res[o]).norm();
                        }
                    }
                }
            }
            for (s, &speed) in speeds.iter().enumerate() {
                if speed == 0.0 {
                    continue;
                }
                let back = usize::from(speed < 0.0);
                let loads = &self.unit[back];
                let mut ms = vec![0.0; no];
                if self.ops[i][back].is_some() {
                    for kind in 0..3 {
                        if coef[kind] == 0.0 {
                            continue;
                        }
                        for o in 0..no {
                            ms[o] += (norms[(s * 3 + kind) * no + o] * coef[kind]).powi(2);
                        }
                    }
                } else {
                    let w = h.order * speed.abs();
                    let spins = sys.spins_with(Some(self.rotor), speed);
                    let lu = self.modal.dynamic_stiffness(w, &spins).lu();
                    for (kind, (bm, res)) in loads.iter().enumerate() {
                        if coef[kind] == 0.0 {
                            continue;
                        }
                        match lu.solve(bm) {
                            Some(x) => {
                                for o in 0..no {
                                    let y = self.cm[o].dot(&x) + res[o];
                                    ms[o] += (y.norm() * coef[kind]).powi(2);
                                }
                            }
                            None => ms.iter_mut().for_each(|v| *v = f64::INFINITY),
                        }
                    }
                }
                for o in 0..no {
                    let a = speed * speed * ms[o].sqrt();
                    amplitude[o][i][s] = a;
                    rms[o][s] += 0.5 * a * a;
                }
            }
        }
        for r in rms.iter_mut() {
            for (s, v) in r.iter_mut().enumerate() {
                if speeds[s] != 0.0 {
                    *v = v.sqrt();
                }
            }
        }
        (amplitude, rms)
    }
}

/// The response to harmonic $h$ as a function of the wheel speed $w = |\Omega|$ with sense
/// $\sigma$: $Z(hw) = \Lambda + wP + w^2Q$, $P = ih(C + G_o)$ ($G_o$ the other rotors at their
/// file speeds), $Q = ih\sigma\hat G_s - h^2$. With $p = S x$, $v = wx$ ($S = \Lambda^{1/2}$, 1 on
/// the rigid coordinates) $Z x = b$ is $(wI - N)(p, v) = (0, Q^{-1}b)$,
/// $N = \begin{pmatrix}0 & S\\ -Q^{-1}\Lambda S^{-1} & -Q^{-1}P\end{pmatrix}$: one Schur form
/// per harmonic and sense, then one triangular solve per speed. Built only when
/// $\mathrm{cond}_1(Q) \le 10^8$ (else each speed is solved directly).
#[derive(Debug, Clone)]
struct SpeedOperator {
    schur: crate::schur::ShiftedSchur,
    inputs: Vec<Vec<Complex64>>,
    outputs: Vec<Vec<Complex64>>,
}

impl SpeedOperator {
    fn new(
        modal: &ModalModel,
        rotor: usize,
        order: f64,
        sense: f64,
        loads: &[&DVector<Complex64>],
        outputs: &[DVector<Complex64>],
    ) -> Result<Self, ResponseError> {
        let m = modal.size();
        let nr = modal.rigid();
        let ih = Complex64::new(0.0, order);
        let spins = modal.system.spins_with(Some(rotor), 0.0);
        let p = modal.velocity_matrix(&spins).map(|x| ih * x);
        let mut q = modal.gyroscopic[rotor].map(|x| ih * (sense * x));
        for k in 0..m {
            q[(k, k)] -= order * order;
        }
        let qinv = q
            .clone()
            .try_inverse()
            .ok_or(ResponseError::Singular { omega_rad_s: 0.0 })?;
        let norm1 = |a: &nalgebra::DMatrix<Complex64>| {
            a.column_iter()
                .map(|c| c.iter().map(|z| z.norm()).sum::<f64>())
                .fold(0.0f64, f64::max)
        };
        let cond = norm1(&q) * norm1(&qinv);
        if cond.is_nan() || cond > 1e8 {
            return Err(ResponseError::Singular { omega_rad_s: 0.0 });
        }
        let lam: Vec<f64> = (0..m)
            .map(|k| {
                if k < nr {
                    0.0
                } else {
                    modal.eigenvalues[k - nr]
                }
            })
            .collect();
        let scale: Vec<f64> = lam
            .iter()
            .map(|&l| if l > 0.0 { l.sqrt() } else { 1.0 })
            .collect();
        let mut n = nalgebra::DMatrix::<Complex64>::zeros(2 * m, 2 * m);
        let qp = &qinv * &p;
        for r in 0..m {
            n[(r, m + r)] = Complex64::new(scale[r], 0.0);
            for c in 0..m {
                n[(m + r, c)] = -qinv[(r, c)] * (lam[c] / scale[c]);
                n[(m + r, m + c)] = -qp[(r, c)];
            }
        }
        let schur = crate::schur::ShiftedSchur::new(n)?;
        let inputs = loads
            .iter()
            .map(|b| {
                let qb = &qinv * *b;
                let mut z = DVector::zeros(2 * m);
                z.rows_mut(m, m).copy_from(&qb);
                schur.input(&z)
            })
            .collect();
        let outputs = outputs
            .iter()
            .map(|c| {
                let mut z = DVector::zeros(2 * m);
                for k in 0..m {
                    z[k] = c[k] / scale[k];
                }
                schur.output(&z)
            })
            .collect();
        Ok(SpeedOperator {
            schur,
            inputs,
            outputs,
        })
    }
}

impl JitterSweep {
    /// Worst case and RMS over speeds of each output (module docs). `weights` (one per
    /// speed, $\ge 0$) replaces the uniform distribution on the band by a distribution on
    /// the grid: the RMS over speeds is then the weighted grid mean.
    pub fn summary(&self, weights: Option<&[f64]>) -> Vec<JitterSummary> {
        let grid = self.grid_summary(weights);
        if self.located.len() != grid.len() {
            return grid;
        }
        self.located
            .iter()
            .zip(grid)
            .map(|(l, g)| JitterSummary {
                rms_over_speeds: if weights.is_some() {
                    g.grid_rms_over_speeds
                } else {
                    l.rms_over_speeds
                },
                ..l.clone()
            })
            .collect()
    }

    /// The grid's worst sample and weighted mean (uniform: trapezoidal in speed) in every
    /// field.
    fn grid_summary(&self, weights: Option<&[f64]>) -> Vec<JitterSummary> {
        let s = &self.speed_rad_s;
        let w: Vec<f64> = match weights {
            Some(w) => w.to_vec(),
            None => (0..s.len())
                .map(|k| {
                    let lo = if k > 0 { s[k] - s[k - 1] } else { 0.0 };
                    let hi = if k + 1 < s.len() {
                        s[k + 1] - s[k]
                    } else {
                        0.0
                    };
                    0.5 * (lo + hi)
                })
                .collect(),
        };
        let total: f64 = w.iter().sum();
        self.outputs
            .iter()
            .enumerate()
            .map(|(o, name)| {
                let r = &self.rms[o];
                let (kw, worst) =
                    r.iter()
                        .enumerate()
                        .fold(
                            (0, f64::NEG_INFINITY),
                            |a, (k, &v)| if v > a.1 { (k, v) } else { a },
                        );
                let ms: f64 = r.iter().zip(&w).map(|(v, w)| v * v * w).sum::<f64>()
                    / if total > 0.0 { total } else { 1.0 };
                let speed = s.get(kw).copied().unwrap_or(0.0);
                JitterSummary {
                    output: name.clone(),
                    worst_speed_rad_s: speed,
                    worst_rms: worst,
                    rms_over_speeds: ms.sqrt(),
                    grid_worst_speed_rad_s: speed,
                    grid_worst_rms: worst,
                    grid_rms_over_speeds: ms.sqrt(),
                }
            })
            .collect()
    }

    /// The waterfall of output `o`: power spectral density \[unit^2/Hz\] on `bins` equal
    /// frequency bins from 0 to `f_max_hz`, each harmonic's power $A_i^2/2$ placed in the bin
    /// of $h_i|\Omega|/2\pi$; `psd[speed][bin]`.
    pub fn waterfall(&self, o: usize, f_max_hz: f64, bins: usize) -> Vec<Vec<f64>> {
        let df = f_max_hz / bins as f64;
        self.speed_rad_s
            .iter()
            .enumerate()
            .map(|(s, &speed)| {
                let mut row = vec![0.0; bins];
                for (i, &h) in self.orders.iter().enumerate() {
                    let f = h * speed.abs() / std::f64::consts::TAU;
                    let b = (f / df).floor();
                    if b >= 0.0 && (b as usize) < bins {
                        let a = self.amplitude[o][i][s];
                        row[b as usize] += 0.5 * a * a / df;
                    }
                }
                row
            })
            .collect()
    }
}
