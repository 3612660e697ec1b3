//! The thesis' numerical experiment (section 6.3, Tables 6.1-6.2, Figures 6.4-6.9).
//!
//! The closed-form normal mode of `gyrobeam_pde` at spin $\Omega$ (mode 2, period 1.063 s
//! at 10 rad/s; the thesis rounds to 1.06 s) gives the initial state. The thesis starts
//! where bending is at zero displacement and torsion at rest (its Table 6.1 lists bending
//! *velocities* and torsion *coordinates*), so the reference motion is the mode a quarter
//! period on: $u_1 = A f(z)\sin\omega t$, $\psi = -A g(z)\cos\omega t$, with the amplitude $A$
//! chosen so that the initial Tisserand twist equals the thesis' $\theta_3 = -1.7515\times10^{-5}$
//! rad (sign included); without spin momentum ($I_S\Omega = 0$, e.g. no rotor) a bending
//! mode carries no twist and is scaled so that its tip slope $Af'(L)$ has that value. The closed-form values are sampled at the stations of the
//! discretisation, projected with $\eta = \phi^TMq$, $\dot\eta = \phi^TM\dot q$ (6.36-6.38), and
//! the Tisserand variables are the momentum-weighted means
//! $\theta_2 = r_2^TMq/I_2$, $\theta_3 = r_3^TMq/I_3$ (the rigid-mode projections).
//!
//! Two findings about the thesis' numbers (its initial $\dot\theta_2$, and the inertial
//! drift of the 15-body chain, which is the slow nutation mode) are derived in
//! `docs/fe-experiment.md`, with the tests that check them.
//!
//! # Quarter-cycle times
//!
//! Measured on the inertial displacement $u_1$ (resp. twist $\psi$) at the rotor station,
//! rigid motion included, as the closed form's $u_1$ is inertial: the quarter-cycle points
//! are the successive zeros of the signal and of its rate after $t = 0$ (for $\sin$:
//! extremum at 90 degrees, zero at 180, extremum at 270, zero at 360), each located inside
//! its step by a cubic Hermite interpolant of the signal and its first two time derivatives
//! (from the state and $\dot y = Ay$), so they do not snap to the step grid.

use nalgebra::DVector;

use crate::frozen::FrozenModes;
use crate::integrate::{integrate, Integrator};
use crate::spinning::Keep;
use crate::structure::StructuralModel;
use crate::tisserand::TisserandSystem;
use crate::FeError;

/// The thesis' initial Tisserand twist, section 6.3 text after Table 6.1 \[rad\].
pub const THESIS_INITIAL_THETA3_RAD: f64 = -1.7515e-5;
/// The thesis' initial Tisserand rate $\dot\theta_2$ [rad/s] (same place).
pub const THESIS_INITIAL_THETA2_RATE_RAD_S: f64 = -1.7337e-4;

/// Options of the experiment; [`ExperimentOptions::thesis`] (= `Default`) is section 6.3;
/// change fields with the setters, e.g. `ExperimentOptions::default().dt_s(1e-3)`.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
#[non_exhaustive]
pub struct ExperimentOptions {
    /// Spin [rad/s].
    pub spin_rad_s: f64,
    /// Closed-form mode used for the initial state (2 = first bending branch).
    pub mode: usize,
    /// Kept elastic modes.
    pub keep: Keep,
    /// Integrator.
    pub integrator: Integrator,
    /// Step \[s\].
    pub dt_s: f64,
    /// End time \[s\].
    pub t_end_s: f64,
    /// Modal damping ratio.
    pub damping_ratio: f64,
}

impl ExperimentOptions {
    /// Spin 10 rad/s, mode 2, first bending + first torsion kept, RK4, 0.01 s, 1.06 s.
    pub fn thesis() -> Self {
        ExperimentOptions {
            spin_rad_s: 10.0,
            mode: 2,
            keep: Keep {
                bending: 1,
                torsion: 1,
            },
            integrator: Integrator::Rk4,
            dt_s: 0.01,
            t_end_s: 1.06,
            damping_ratio: 0.0,
        }
    }
}

/// Quarter-cycle times \[s\].
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct QuarterTimes {
    /// Closed form: $kT/4$.
    pub closed_form: Vec<f64>,
    /// Rotor-station in-plane bending $u_1$ of the simulation, relative to the floating
    /// (Modified Tisserand) frame: elastic modes only.
    pub bending: Vec<f64>,
    /// Rotor-station twist $\psi$ relative to the floating frame.
    pub torsion: Vec<f64>,
    /// Rotor-station $u_1$ measured inertially (frame rotation included).
    pub bending_inertial: Vec<f64>,
    /// Rotor-station $\psi$ measured inertially.
    pub torsion_inertial: Vec<f64>,
}

/// Initial state in modal form (Table 6.1's columns).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct InitialConditions {
    /// $(\theta_2, \theta_3)$ \[rad\].
    pub theta_rad: [f64; 2],
    /// $(\dot\theta_2, \dot\theta_3)$ [rad/s].
    pub theta_rate_rad_s: [f64; 2],
    /// Elastic bending modal velocities $\dot\eta$ (all modes, ascending).
    pub bending_velocity: Vec<f64>,
    /// Elastic bending modal coordinates (zero up to projection residue).
    pub bending_coordinate: Vec<f64>,
    /// Elastic torsion modal coordinates $\eta$ (all modes, ascending).
    pub torsion_coordinate: Vec<f64>,
    /// Elastic torsion modal velocities.
    pub torsion_velocity: Vec<f64>,
}

/// Displacements along the beam at one instant: simulation against closed form.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Snapshot {
    /// Time \[s\] (the step nearest the nominal instant).
    pub t_s: f64,
    /// Stations \[m\].
    pub z_m: Vec<f64>,
    /// Simulated $u_1$ \[m\] (inertial).
    pub bending_m: Vec<f64>,
    /// Simulated $\psi$ \[rad\].
    pub torsion_rad: Vec<f64>,
    /// Closed-form $u_1$ at the same stations.
    pub closed_form_bending_m: Vec<f64>,
    /// Closed-form $\psi$.
    pub closed_form_torsion_rad: Vec<f64>,
}

/// Everything the experiment produces (the data behind Figures 6.4-6.9).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ExperimentResult {
    /// Options used.
    pub options: ExperimentOptions,
    /// Closed-form frequency of the mode \[Hz\].
    pub closed_form_frequency_hz: f64,
    /// Closed-form period \[s\].
    pub closed_form_period_s: f64,
    /// Amplitude $A$ of the closed-form reference motion (see [`reference_motion`]).
    pub amplitude: f64,
    /// Quarter-cycle times.
    pub quarter_times_s: QuarterTimes,
    /// The projected initial state.
    pub initial: InitialConditions,
    /// Amplitude-free ratio: first bending modal velocity over first torsion coordinate [1/s].
    pub ratio_bending_velocity_to_torsion_coordinate_per_s: f64,
    /// Amplitude-free ratio $\dot\theta_2/\theta_3$ [1/s].
    pub ratio_theta2_rate_to_theta3_per_s: f64,
    /// Snapshots at 0, T/4, T/2, 3T/4, T (Figures 6.4-6.8).
    pub snapshots: Vec<Snapshot>,
    /// Rotor-shaft tip path $(\psi_R, -\theta_R)$ in $(\hat b_2, \hat b_3)$ \[rad\] per step
    /// (Figure 6.9): `[t, fe_b2, fe_b3, closed_b2, closed_b3]`.
    pub tip_path: Vec<[f64; 5]>,
    /// Largest $|E - E_0|/E_0$ over the run.
    pub energy_drift: f64,
    /// Largest $|H - H_0|/|H_0|$ over the run ($H = (H_2, H_3)$).
    pub momentum_drift: f64,
}

/// The closed-form reference motion of the experiment at station `z_m` and time `t_s`:
/// $(u_1, \dot u_1, \psi)$ = $(A f(z)\sin\omega t,\ A\omega f(z)\cos\omega t,\ -A g(z)\cos\omega t)$
/// [m, m/s, rad], with `shape` the closed-form mode of [`ExperimentOptions::mode`] at the
/// experiment's spin and `amplitude` [`ExperimentResult::amplitude`]. The snapshots'
/// closed-form columns are this function at the stations.
pub fn reference_motion(
    shape: &gyrobeam_pde::ModeShape,
    amplitude: f64,
    t_s: f64,
    z_m: f64,
) -> [f64; 3] {
    let w = shape.omega_rad_s();
    let (sn, cs) = (w * t_s).sin_cos();
    let (f, g) = (shape.bending(z_m), shape.torsion(z_m));
    [
        amplitude * f * sn,
        amplitude * w * f * cs,
        -amplitude * g * cs,
    ]
}

/// Roots in $(0, \Delta t]$ of the cubic Hermite interpolant of $(p_0, d_0), (p_1, d_1)$.
fn hermite_roots(t0: f64, dt: f64, p0: f64, d0: f64, p1: f64, d1: f64) -> Option<f64> {
    let eval = |s: f64| {
        let (h00, h10, h01, h11) = (
            2.0 * s.powi(3) - 3.0 * s * s + 1.0,
            s.powi(3) - 2.0 * s * s + s,
            -2.0 * s.powi(3) + 3.0 * s * s,
            s.powi(3) - s * s,
        );
        h00 * p0 + h10 * dt * d0 + h01 * p1 + h11 * dt * d1
    };
    // Sample the interval finely enough for one sign change per sub-interval.
    let n = 16;
    let mut prev = eval(0.0);
    for k in 1..=n {
        let s1 = k as f64 / n as f64;
        let cur = eval(s1);
        let s0 = (k - 1) as f64 / n as f64;
        if (prev > 0.0 && cur <= 0.0) || (prev < 0.0 && cur >= 0.0) {
            if k == 1 && prev.abs() < 1e-300 {
                prev = cur;
                continue;
            }
            let s = gyrobeam_numerics::bisect_sign(&eval, s0, prev, s1, 60);
            return Some(t0 + s * dt);
        }
        prev = cur;
    }
    None
}

/// Quarter-cycle times of a sampled signal with its first two derivatives.
fn quarter_times(dt: f64, s: &[[f64; 3]], count: usize) -> Vec<f64> {
    let mut events = Vec::new();
    for k in 0..s.len() - 1 {
        let t0 = k as f64 * dt;
        // Skip a root at the very start (t = 0 is the reference instant, not an event).
        if let Some(t) = hermite_roots(t0, dt, s[k][0], s[k][1], s[k + 1][0], s[k + 1][1]) {
            if t > 0.5 * dt {
                events.push(t);
            }
        }
        if let Some(t) = hermite_roots(t0, dt, s[k][1], s[k][2], s[k + 1][1], s[k + 1][2]) {
            if t > 0.5 * dt {
                events.push(t);
            }
        }
    }
    events.sort_by(f64::total_cmp);
    events.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
    events.truncate(count);
    events
}

/// The closed-form normal mode used as the initial state, projected on every frozen mode
/// (eqs. 6.36-6.38) and scaled to the thesis' initial $\theta_3$ (module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct ClosedFormInitialState {
    /// Closed-form natural frequency $\omega$ [rad/s].
    pub omega_rad_s: f64,
    /// The closed-form mode (unit amplitude).
    pub shape: gyrobeam_pde::ModeShape,
    /// Amplitude $A$ applied to the closed-form mode.
    pub amplitude: f64,
    /// $\eta_j = \phi_j^TMq$ for every bending mode $j$ (rigid ones included, unnormalised
    /// by $\sqrt{I}$: $x$-coordinates of [`TisserandSystem`]).
    pub bending_coordinate: Vec<f64>,
    /// $\dot\eta_j$ for every bending mode.
    pub bending_velocity: Vec<f64>,
    /// $\zeta_j$ for every torsion mode.
    pub torsion_coordinate: Vec<f64>,
    /// $\dot\zeta_j$ for every torsion mode.
    pub torsion_velocity: Vec<f64>,
}

impl ClosedFormInitialState {
    /// The initial state $y_0$ of `sys` (whose modes index into the same [`FrozenModes`]).
    pub fn state_of(&self, sys: &TisserandSystem) -> DVector<f64> {
        let n = sys.coordinates();
        let mut y0 = DVector::zeros(2 * n);
        for (i, &j) in sys.bending_modes.iter().enumerate() {
            y0[i] = self.bending_coordinate[j];
            y0[n + i] = self.bending_velocity[j];
        }
        let k = sys.twist_index();
        for (i, &j) in sys.torsion_modes.iter().enumerate() {
            y0[k + i] = self.torsion_coordinate[j];
            y0[n + k + i] = self.torsion_velocity[j];
        }
        y0
    }

    /// The closed-form physical state at time `t_s` (amplitude included), sampled at the
    /// stations of `s`: bending $(q, \dot q)$ and torsion $(q, \dot q)$ in the physical
    /// layout of [`StructuralModel::bending_projection`].
    pub fn sample(
        &self,
        s: &StructuralModel,
        t_s: f64,
    ) -> (DVector<f64>, DVector<f64>, DVector<f64>, DVector<f64>) {
        let (w, shape, amp) = (self.omega_rad_s, &self.shape, self.amplitude);
        let (sn, cs) = (w * t_s).sin_cos();
        let ns = s.stations_m.len();
        let (mut qb, mut vb) = (DVector::zeros(2 * ns), DVector::zeros(2 * ns));
        let per = if s.torsion_slopes { 2 } else { 1 };
        let (mut qt, mut vt) = (DVector::zeros(per * ns), DVector::zeros(per * ns));
        for (k, &z) in s.stations_m.iter().enumerate() {
            let (f, fp, g, gp) = (
                amp * shape.bending(z),
                amp * shape.bending_slope(z),
                amp * shape.torsion(z),
                amp * shape.torsion_slope(z),
            );
            qb[2 * k] = f * sn;
            qb[2 * k + 1] = fp * sn;
            vb[2 * k] = w * f * cs;
            vb[2 * k + 1] = w * fp * cs;
            qt[per * k] = -g * cs;
            vt[per * k] = w * g * sn;
            if per == 2 {
                qt[2 * k + 1] = -gp * cs;
                vt[2 * k + 1] = w * gp * sn;
            }
        }
        (qb, vb, qt, vt)
    }
}

/// Projects closed-form mode `mode` at `spin_rad_s` onto the frozen modes of `s`, a
/// quarter period on (module docs), with the amplitude of the thesis' $\theta_3$.
pub fn closed_form_initial_state(
    s: &StructuralModel,
    frozen: &FrozenModes,
    spin_rad_s: f64,
    mode: usize,
) -> Result<ClosedFormInitialState, FeError> {
    let model = &s.model;
    if mode == 0 {
        return Err(FeError::InvalidArgument {
            name: "mode",
            value: 0.0,
            requirement: ">= 1",
        });
    }
    let cf = gyrobeam_campbell::natural_frequencies(model, spin_rad_s, mode)?;
    let w = cf[mode - 1].omega_rad_s;
    if w <= 0.0 {
        return Err(FeError::InvalidArgument {
            name: "spin",
            value: spin_rad_s,
            requirement: "nonzero for a periodic closed-form mode",
        });
    }
    let shape = gyrobeam_pde::ModeShape::new(model, spin_rad_s, w)?;
    let mut st = ClosedFormInitialState {
        omega_rad_s: w,
        shape,
        amplitude: 1.0,
        bending_coordinate: Vec::new(),
        bending_velocity: Vec::new(),
        torsion_coordinate: Vec::new(),
        torsion_velocity: Vec::new(),
    };
    let (qb, vb, qt, vt) = st.sample(s, 0.0);
    let (pqb, pvb) = (&s.bending_projection * &qb, &s.bending_projection * &vb);
    let (pqt, pvt) = (&s.torsion_projection * &qt, &s.torsion_projection * &vt);
    let proj = |shapes: &nalgebra::DMatrix<f64>, p: &DVector<f64>| -> Vec<f64> {
        (0..shapes.ncols())
            .map(|j| shapes.column(j).dot(p))
            .collect()
    };
    // Amplitude from the thesis' theta_3 = x_twist / sqrt(I_3).
    let i3 = s.system_inertia_kg_m2()[2];
    let theta3_unit = proj(&frozen.torsion.shapes, &pqt)[0] / i3.sqrt();
    // Without spin momentum (I_S Omega = 0, e.g. no rotor) bending and torsion decouple
    // and a bending mode carries no twist: it is scaled instead so that its tip slope
    // A f'(L) equals the thesis' theta_3.
    let decoupled = model.rotor().spin_inertia_kg_m2 * spin_rad_s == 0.0;
    let amp = if decoupled && st.shape.tip_twist().abs() < st.shape.tip_slope().abs() {
        THESIS_INITIAL_THETA3_RAD / st.shape.tip_slope()
    } else {
        THESIS_INITIAL_THETA3_RAD / theta3_unit
    };
    if !amp.is_finite() {
        return Err(FeError::InvalidArgument {
            name: "mode",
            value: mode as f64,
            requirement: "a closed-form mode with tip motion (this one has none to scale)",
        });
    }
    let scale = |v: Vec<f64>| v.into_iter().map(|x| amp * x).collect::<Vec<f64>>();
    st.bending_coordinate = scale(proj(&frozen.bending.shapes, &pqb));
    st.bending_velocity = scale(proj(&frozen.bending.shapes, &pvb));
    st.torsion_coordinate = scale(proj(&frozen.torsion.shapes, &pqt));
    st.torsion_velocity = scale(proj(&frozen.torsion.shapes, &pvt));
    st.amplitude = amp;
    Ok(st)
}

/// The largest $|z| = |\lambda|\,\Delta t$ of a real decay $e^{\lambda t}$ that classical
/// RK4 keeps bounded: the negative real root of $1 + z + z^2/2 + z^3/6 + z^4/24 = 1$
/// (scipy `brentq` on that polynomial).
pub const RK4_REAL_STABILITY: f64 = 2.785293563405282;

/// The largest $|z|$ of a real decay that the implicit midpoint rule follows: its step
/// factor $(1 + z/2)/(1 - z/2)$ falls from 1 to 0 over $z \in [-2, 0]$ and turns negative
/// beyond, a decay turned into a sign-flipping oscillation.
pub const MIDPOINT_REAL_DECAY: f64 = 2.0;

/// Refuses a damping ratio whose fastest decay the step cannot follow. With modal damping
/// $\zeta \ge 1$ a mode of natural frequency $\omega_n$ has the real root
/// $-\omega_n(\zeta + \sqrt{\zeta^2 - 1})$; its product with the step must stay within
/// [`RK4_REAL_STABILITY`] (RK4) or [`MIDPOINT_REAL_DECAY`] (implicit midpoint). The
/// largest admissible ratio is $(x + 1/x)/2$ with $x$ = bound / ($\omega_n\Delta t$), for
/// the stiffest of the elastic `eigenvalues` ($\omega_n^2$) kept.
pub fn check_damping(
    eigenvalues: &[f64],
    damping_ratio: f64,
    dt_s: f64,
    integrator: Integrator,
) -> Result<(), FeError> {
    if damping_ratio < 1.0 {
        return Ok(());
    }
    let (bound, name) = match integrator {
        Integrator::Rk4 => (RK4_REAL_STABILITY, "rk4"),
        Integrator::ImplicitMidpoint => (MIDPOINT_REAL_DECAY, "midpoint"),
    };
    let w = eigenvalues
        .iter()
        .map(|l| l.max(0.0).sqrt())
        .fold(0.0, f64::max);
    // zeta + sqrt(zeta^2 - 1) without squaring a huge zeta.
    let z = damping_ratio;
    let rate = w * (z + (z - 1.0).sqrt() * (z + 1.0).sqrt());
    if rate * dt_s <= bound {
        return Ok(());
    }
    let x = bound / (w * dt_s);
    Err(FeError::DampingTooLarge {
        damping_ratio,
        dt_s,
        integrator: name,
        omega_rad_s: w,
        rate_rad_s: rate,
        bound,
        max_damping_ratio: if x >= 1.0 { 0.5 * (x + 1.0 / x) } else { 1.0 },
    })
}

/// Runs the experiment on `s`.
pub fn run(s: &StructuralModel, options: &ExperimentOptions) -> Result<ExperimentResult, FeError> {
    let spin = options.spin_rad_s;
    if !(options.t_end_s.is_finite() && options.t_end_s > 0.0) {
        return Err(FeError::InvalidArgument {
            name: "t_end",
            value: options.t_end_s,
            requirement: "finite and > 0",
        });
    }
    if !(options.damping_ratio.is_finite() && options.damping_ratio >= 0.0) {
        return Err(FeError::InvalidArgument {
            name: "damping",
            value: options.damping_ratio,
            requirement: "finite and >= 0",
        });
    }
    let frozen = FrozenModes::new(s)?;
    let init = closed_form_initial_state(s, &frozen, spin, options.mode)?;
    let (w, shape, amp) = (init.omega_rad_s, init.shape, init.amplitude);
    let period = std::f64::consts::TAU / w;
    let sys = TisserandSystem::new(s, &frozen, spin, options.keep, options.damping_ratio);
    check_damping(
        &sys.eigenvalues,
        options.damping_ratio,
        options.dt_s,
        options.integrator,
    )?;
    let y0 = init.state_of(&sys);
    let (s2, s3) = (sys.inertia_kg_m2[0].sqrt(), sys.inertia_kg_m2[1].sqrt());
    let nb = frozen.bending.eigenvalues.len();
    let nt = frozen.torsion.eigenvalues.len();
    let initial = InitialConditions {
        theta_rad: [
            init.bending_coordinate[1] / s2,
            init.torsion_coordinate[0] / s3,
        ],
        theta_rate_rad_s: [init.bending_velocity[1] / s2, init.torsion_velocity[0] / s3],
        bending_velocity: init.bending_velocity[2..nb].to_vec(),
        bending_coordinate: init.bending_coordinate[2..nb].to_vec(),
        torsion_coordinate: init.torsion_coordinate[1..nt].to_vec(),
        torsion_velocity: init.torsion_velocity[1..nt].to_vec(),
    };
    let steps = (options.t_end_s / options.dt_s).round() as usize;
    let ys = integrate(
        &sys.state_matrix,
        &y0,
        options.dt_s,
        steps,
        options.integrator,
    )?;
    // Signals at the rotor station.
    let tip = s.stations_m.len() - 1;
    let twist_row = if s.torsion_slopes { 2 * tip } else { tip };
    let mut bend_sig = Vec::with_capacity(ys.len());
    let mut tors_sig = Vec::with_capacity(ys.len());
    let mut bend_rel = Vec::with_capacity(ys.len());
    let mut tors_rel = Vec::with_capacity(ys.len());
    let (e0, h0) = (sys.energy_j(&y0), sys.angular_momentum(&y0));
    let h0n = (h0[0] * h0[0] + h0[1] * h0[1]).sqrt();
    let (mut ed, mut hd) = (0.0_f64, 0.0_f64);
    let mut tip_path = Vec::with_capacity(ys.len());
    for (step, y) in ys.iter().enumerate() {
        let yd = sys.derivative(y);
        let (qb, qt) = sys.physical(&frozen, y, false, true);
        let (vb, vt) = sys.physical(&frozen, y, true, true);
        let (ab, at) = sys.physical(&frozen, &yd, true, true);
        let u = |q: &DVector<f64>| s.displacement_map.row(tip).dot(&q.transpose());
        let p = |q: &DVector<f64>| q[twist_row];
        bend_sig.push([u(&qb), u(&vb), u(&ab)]);
        tors_sig.push([p(&qt), p(&vt), p(&at)]);
        let (qb, qt) = sys.physical(&frozen, y, false, false);
        let (vb, vt) = sys.physical(&frozen, y, true, false);
        let (ab, at) = sys.physical(&frozen, &yd, true, false);
        bend_rel.push([u(&qb), u(&vb), u(&ab)]);
        tors_rel.push([p(&qt), p(&vt), p(&at)]);
        let e = sys.energy_j(y);
        let h = sys.angular_momentum(y);
        ed = ed.max((e - e0).abs() / e0);
        hd = hd.max(((h[0] - h0[0]).powi(2) + (h[1] - h0[1]).powi(2)).sqrt() / h0n);
        let t = step as f64 * options.dt_s;
        let (th, ps) = sys.tip_rotations_rad(y);
        let (sn, cs) = (w * t).sin_cos();
        tip_path.push([
            t,
            ps,
            -th,
            -amp * shape.tip_twist() * cs,
            -amp * shape.tip_slope() * sn,
        ]);
    }
    let mut snapshots = Vec::new();
    for q in 0..=4 {
        let t_nom = q as f64 * period / 4.0;
        let idx = ((t_nom / options.dt_s).round() as usize).min(ys.len() - 1);
        let t = idx as f64 * options.dt_s;
        let (qb, qt) = sys.physical(&frozen, &ys[idx], false, true);
        let (cqb, _, cqt, _) = init.sample(s, t);
        let per = if s.torsion_slopes { 2 } else { 1 };
        let ns = s.stations_m.len();
        snapshots.push(Snapshot {
            t_s: t,
            z_m: s.stations_m.clone(),
            bending_m: (&s.displacement_map * &qb).iter().copied().collect(),
            torsion_rad: (0..ns).map(|k| qt[per * k]).collect(),
            closed_form_bending_m: (0..ns).map(|k| cqb[2 * k]).collect(),
            closed_form_torsion_rad: (0..ns).map(|k| cqt[per * k]).collect(),
        });
    }
    let bv1 = initial
        .bending_velocity
        .first()
        .copied()
        .unwrap_or(f64::NAN);
    let tc1 = initial
        .torsion_coordinate
        .first()
        .copied()
        .unwrap_or(f64::NAN);
    Ok(ExperimentResult {
        options: *options,
        closed_form_frequency_hz: w / std::f64::consts::TAU,
        closed_form_period_s: period,
        amplitude: amp,
        quarter_times_s: QuarterTimes {
            closed_form: (1..=4).map(|q| q as f64 * period / 4.0).collect(),
            bending: quarter_times(options.dt_s, &bend_rel, 4),
            torsion: quarter_times(options.dt_s, &tors_rel, 4),
            bending_inertial: quarter_times(options.dt_s, &bend_sig, 4),
            torsion_inertial: quarter_times(options.dt_s, &tors_sig, 4),
        },
        ratio_bending_velocity_to_torsion_coordinate_per_s: bv1 / tc1,
        ratio_theta2_rate_to_theta3_per_s: initial.theta_rate_rad_s[0] / initial.theta_rad[1],
        initial,
        snapshots,
        tip_path,
        energy_drift: ed,
        momentum_drift: hd,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn damping_limit_is_the_fast_root_at_the_stability_bound() {
        // One kept mode at 30 rad/s, step 0.01 s: x = bound / (w dt), the largest ratio
        // (x + 1/x) / 2 puts the fast root w (zeta + sqrt(zeta^2 - 1)) exactly at bound / dt.
        let (w, dt) = (30.0_f64, 0.01);
        for (integrator, bound) in [
            (Integrator::Rk4, RK4_REAL_STABILITY),
            (Integrator::ImplicitMidpoint, MIDPOINT_REAL_DECAY),
        ] {
            let x = bound / (w * dt);
            let max = 0.5 * (x + 1.0 / x);
            let ev = [0.0, w * w];
            assert!(check_damping(&ev, max * (1.0 - 1e-12), dt, integrator).is_ok());
            assert!(check_damping(&ev, 0.99, dt, integrator).is_ok());
            let e = check_damping(&ev, max * (1.0 + 1e-12), dt, integrator).unwrap_err();
            assert!(
                matches!(e, FeError::DampingTooLarge { max_damping_ratio, .. }
                    if (max_damping_ratio - max).abs() <= 1e-12 * max),
                "{e}"
            );
            assert!(check_damping(&ev, 1e300, dt, integrator).is_err());
        }
        // A step too long for critical damping leaves only underdamped ratios.
        let e = check_damping(&[1e6], 1.0, 0.01, Integrator::Rk4).unwrap_err();
        assert!(e.to_string().contains("below 1"), "{e}");
    }

    #[test]
    fn reference_motion_is_the_snapshots_closed_form() {
        let model = gyrobeam_pde::Model::thesis();
        let s = crate::lumped::lumped_model(&model, 15).unwrap();
        let r = run(&s, &ExperimentOptions::thesis()).unwrap();
        let w = gyrobeam_campbell::natural_frequencies(&model, 10.0, 2).unwrap()[1].omega_rad_s;
        let shape = gyrobeam_pde::ModeShape::new(&model, 10.0, w).unwrap();
        for snap in &r.snapshots {
            for (k, &z) in snap.z_m.iter().enumerate() {
                let [u, _, psi] = reference_motion(&shape, r.amplitude, snap.t_s, z);
                let scale = snap
                    .closed_form_bending_m
                    .iter()
                    .fold(1e-300_f64, |a, v| a.max(v.abs()));
                assert!((u - snap.closed_form_bending_m[k]).abs() < 1e-9 * scale.max(1e-12));
                let scale = snap
                    .closed_form_torsion_rad
                    .iter()
                    .fold(1e-300_f64, |a, v| a.max(v.abs()));
                assert!((psi - snap.closed_form_torsion_rad[k]).abs() < 1e-9 * scale);
            }
        }
    }
}
