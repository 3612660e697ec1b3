//! Time response of a structure to rotor speed profiles: the spin-up torques drive it
//! (the thesis' section 5.3, generalised to any structure and any number of rotors).
//!
//! # Equations
//! On the physical finite-element coordinates $q$ (see [`crate::AssembledSystem`]),
//! $M q'' + (D + G(\Omega(t))) q' + K q = f$, $G(\Omega) = \sum_r \Omega_r G_r$ with
//! $G_r = -I_S\[a_r\]_\times$ on rotor $r$'s node rotations. The motor that changes the
//! relative spin puts the reaction torque $f_r = -I_S\Omega_r'\,(a_r + \theta_r\times a_r)$
//! on the node ($a_r + \theta_r\times a_r$ is the spin axis carried by the node's small
//! rotation $\theta_r$). CMG rotors run at their file speed; gimbal-rate commands are not
//! modelled (a profile that names a CMG is refused).
//!
//! # Integrator
//! Implicit midpoint on the first-order form, with the rotor speeds averaged over the
//! step: with $\Delta\Omega = \Omega_{n+1} - \Omega_n$, $\bar\Omega = (\Omega_n + \Omega_{n+1})/2$,
//! $q_m = (q_n + q_{n+1})/2$, $v_m = (v_n + v_{n+1})/2$,
//! $$q_{n+1} - q_n = h v_m,\qquad M(v_{n+1} - v_n)/h + (D + G(\bar\Omega)) v_m + K q_m = f_m,$$
//! $f_m = -\sum_r I_S(\Delta\Omega_r/h)(a_r + \theta_{r,m}\times a_r)$. As
//! $G_r\theta = -I_S\, a\times\theta = I_S\,\theta\times a$, the $\theta_m$ part of $f_m$ is
//! $-\sum_r (\Delta\Omega_r/h) G_r q_m$, so one step ($q_m = q_n + h v_m/2$) solves
//! $$\big(2M/h + D + G(\bar\Omega) + \tfrac h2 K + \tfrac12 G(\Delta\Omega)\big) v_m
//!   = 2Mv_n/h - (K + G(\Delta\Omega)/h) q_n - \sum_r I_S(\Delta\Omega_r/h) a_r,$$
//! a band matrix (symmetric positive definite part $2M/h + h K/2 + D$ plus a skew part), factored
//! by band LU without pivoting (every leading block has $x^T A x = x^T A_{sym} x > 0$, so no
//! pivot vanishes), refactored only when the speeds change.
//!
//! **Why this scheme.** It is second order, A-stable and symplectic, it adds no numerical
//! damping to the undamped modes, and it conserves the linearised momenta exactly (to
//! round-off), which is the physical invariant of a free-free spacecraft:
//! * Linear momentum $P = T^T M q'$ ($T$: rigid translations) — $T^T K = 0$, $T^T G = 0$,
//!   $T^T D = 0$ and $T^T f = 0$, so $T^T M (v_{n+1} - v_n) = 0$.
//! * Angular momentum about the centre of mass
//!   $H = R^T M q' + \sum_r I_S\Omega_r(a_r + \theta_r\times a_r)$ (+ each CMG's
//!   $I_S\Omega(s_0 + \theta\times s_0 + \delta c)$), $R$ the rigid rotations about the centre
//!   of mass ($u = e_j\times(x - x_c)$, $\theta = e_j$). $R^T K = 0$, $R^T D = 0$, and
//!   $R^T G_r v = I_S\,\theta'\times a_r$ summed over the rotor nodes, so
//!   $R^T M(v_{n+1} - v_n) = -\sum_r I_S\big[(\bar\Omega_r h\theta'_{r,m} + \Delta\Omega_r\theta_{r,m})\times a_r + \Delta\Omega_r a_r\big]$.
//!   With $h\theta'_m = \Delta\theta$ (the midpoint rule) and the identity
//!   $\Omega_{n+1}\theta_{n+1} - \Omega_n\theta_n = \bar\Omega\,\Delta\theta + \Delta\Omega\,\theta_m$,
//!   the right side is $-\Delta\sum_r I_S\Omega_r(a_r + \theta_r\times a_r)$: $H_{n+1} = H_n$
//!   exactly. (A CMG at constant speed adds $I_S\Omega(\Delta\theta\times s_0 + \Delta\delta\, c)$
//!   on both sides.) The centre-of-mass correction $x_c\times P$ is constant with $P$.
//!
//! # Outputs
//! The mean-axis (Tisserand) frame rotation is the rotational part of
//! $(\hat R^T M \hat R)^{-1}\hat R^T M q$, $\hat R = [T, R]$; node displacements are the
//! translations of the model nodes.

use nalgebra::{DMatrix, DVector, Vector3};

use crate::assembly::{AssembledSystem, Coordinate};
use crate::error::StructureError;
use crate::model::StructureModel;
use crate::sparse::CsrMatrix;

/// Default limit on steps x coordinates (see [`SimulationParams::max_work`]).
pub const WORK_LIMIT: f64 = 2.0e8;

/// A rotor's relative spin as a function of time \[rad/s\].
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum SpinProfile {
    /// `from_rad_s` before `at_s`, `to_rad_s` from `at_s` on.
    Step {
        /// Speed before.
        from_rad_s: f64,
        /// Speed after.
        to_rad_s: f64,
        /// Time of the step \[s\].
        at_s: f64,
    },
    /// Linear from `from_rad_s` at $t = 0$ to `to_rad_s` at `end_s`, held after.
    Ramp {
        /// Start speed.
        from_rad_s: f64,
        /// End speed.
        to_rad_s: f64,
        /// End of the ramp \[s\] (positive).
        end_s: f64,
    },
    /// $\Omega = \bar\Omega + A\sin(2\pi f t)$.
    Sine {
        /// Mean speed.
        mean_rad_s: f64,
        /// Amplitude.
        amplitude_rad_s: f64,
        /// Frequency \[Hz\].
        frequency_hz: f64,
    },
    /// Piecewise linear through `(t_s, spin_rad_s)` points (increasing times), held
    /// constant outside.
    Table(Vec<(f64, f64)>),
}

fn num(field: &str, s: &str) -> Result<f64, StructureError> {
    s.trim()
        .parse::<f64>()
        .ok()
        .filter(|v| v.is_finite())
        .ok_or_else(|| StructureError::Request {
            option: field.into(),
            reason: format!("\"{s}\" is not a finite number"),
        })
}

impl SpinProfile {
    /// Parses `step:FROM:TO:AT_S`, `ramp:FROM:TO:END_S`, `sine:MEAN:AMP:FREQ_HZ` or
    /// `csv:PATH` (a file of `t_s,spin_rad_s` lines; a first line that is not numeric is a
    /// header). `field` names the option in errors.
    pub fn parse(field: &str, text: &str) -> Result<Self, StructureError> {
        let bad = |reason: String| StructureError::Request {
            option: field.into(),
            reason,
        };
        if let Some(path) = text.strip_prefix("csv:") {
            let body = std::fs::read_to_string(path).map_err(|e| StructureError::Io {
                field: field.into(),
                path: path.into(),
                message: e.to_string(),
            })?;
            let mut pts: Vec<(f64, f64)> = Vec::new();
            for (i, line) in body.lines().enumerate() {
                let line = line.trim();
                if line.is_empty() {
                    continue;
                }
                let cols: Vec<&str> = line.split(',').collect();
                let parsed = (cols.len() == 2)
                    .then(|| (num(field, cols[0]), num(field, cols[1])))
                    .and_then(|(a, b)| a.ok().zip(b.ok()));
                match parsed {
                    Some(p) => pts.push(p),
                    None if i == 0 => continue,
                    None => {
                        return Err(bad(format!(
                            "{path} line {}: expected t_s,spin_rad_s",
                            i + 1
                        )))
                    }
                }
            }
            if pts.is_empty() {
                return Err(bad(format!("{path}: no data lines")));
            }
            if pts.windows(2).any(|w| w[1].0 <= w[0].0) {
                return Err(bad(format!("{path}: times must increase")));
            }
            return Ok(SpinProfile::Table(pts));
        }
        let parts: Vec<&str> = text.split(':').collect();
        if parts.len() != 4 {
            return Err(bad(format!(
                "\"{text}\": expected step:FROM:TO:AT_S, ramp:FROM:TO:END_S, sine:MEAN:AMP:FREQ_HZ or csv:PATH"
            )));
        }
        let (a, b, c) = (
            num(field, parts[1])?,
            num(field, parts[2])?,
            num(field, parts[3])?,
        );
        match parts[0] {
            "step" => Ok(SpinProfile::Step {
                from_rad_s: a,
                to_rad_s: b,
                at_s: c,
            }),
            "ramp" if c > 0.0 => Ok(SpinProfile::Ramp {
                from_rad_s: a,
                to_rad_s: b,
                end_s: c,
            }),
            "ramp" => Err(bad("ramp end time must be positive".into())),
            "sine" => Ok(SpinProfile::Sine {
                mean_rad_s: a,
                amplitude_rad_s: b,
                frequency_hz: c,
            }),
            other => Err(bad(format!(
                "unknown profile kind \"{other}\" (step, ramp, sine, csv)"
            ))),
        }
    }

    /// The speed at time `t_s`.
    pub fn at(&self, t_s: f64) -> f64 {
        match self {
            SpinProfile::Step {
                from_rad_s,
                to_rad_s,
                at_s,
            } => {
                if t_s < *at_s {
                    *from_rad_s
                } else {
                    *to_rad_s
                }
            }
            SpinProfile::Ramp {
                from_rad_s,
                to_rad_s,
                end_s,
            } => {
                let s = (t_s / end_s).clamp(0.0, 1.0);
                from_rad_s + (to_rad_s - from_rad_s) * s
            }
            SpinProfile::Sine {
                mean_rad_s,
                amplitude_rad_s,
                frequency_hz,
            } => {
                mean_rad_s
                    + amplitude_rad_s * (2.0 * std::f64::consts::PI * frequency_hz * t_s).sin()
            }
            SpinProfile::Table(p) => {
                let (first, last) = (p[0], p[p.len() - 1]);
                if t_s <= first.0 {
                    return first.1;
                }
                if t_s >= last.0 {
                    return last.1;
                }
                let k = p.partition_point(|x| x.0 <= t_s);
                let (a, b) = (p[k - 1], p[k]);
                a.1 + (b.1 - a.1) * (t_s - a.0) / (b.0 - a.0)
            }
        }
    }
}

/// Options of [`simulate`].
#[derive(Debug, Clone)]
#[non_exhaustive]
pub struct SimulationParams {
    /// End time \[s\].
    pub duration_s: f64,
    /// Time step $h$ \[s\].
    pub step_s: f64,
    /// Record every `every`-th step (1: all).
    pub every: usize,
    /// Speed profiles by rotor name; rotors not named hold their file speed.
    pub profiles: Vec<(String, SpinProfile)>,
    /// Initial coordinates $q(0)$ (default zero), in [`AssembledSystem`] order.
    pub initial_displacement: Option<Vec<f64>>,
    /// Initial rates $q'(0)$ (default zero).
    pub initial_velocity: Option<Vec<f64>>,
    /// Refuse runs with steps x coordinates above this.
    pub max_work: f64,
}

impl Default for SimulationParams {
    fn default() -> Self {
        SimulationParams {
            duration_s: 1.0,
            step_s: 1e-3,
            every: 1,
            profiles: Vec::new(),
            initial_displacement: None,
            initial_velocity: None,
            max_work: WORK_LIMIT,
        }
    }
}

impl SimulationParams {
    /// Sets the end time.
    pub fn duration_s(mut self, v: f64) -> Self {
        self.duration_s = v;
        self
    }
    /// Sets the step.
    pub fn step_s(mut self, v: f64) -> Self {
        self.step_s = v;
        self
    }
    /// Sets the output decimation.
    pub fn every(mut self, v: usize) -> Self {
        self.every = v;
        self
    }
    /// Adds a rotor's profile.
    pub fn profile(mut self, rotor: impl Into<String>, p: SpinProfile) -> Self {
        self.profiles.push((rotor.into(), p));
        self
    }
    /// Sets the initial state.
    pub fn initial_state(mut self, q: Vec<f64>, v: Vec<f64>) -> Self {
        self.initial_displacement = Some(q);
        self.initial_velocity = Some(v);
        self
    }
    /// Sets the work limit.
    pub fn max_work(mut self, v: f64) -> Self {
        self.max_work = v;
        self
    }
}

/// A computed time response.
#[derive(Debug, Clone, PartialEq)]
pub struct Simulation {
    /// Output times \[s\].
    pub t_s: Vec<f64>,
    /// Total angular momentum about the centre of mass, inertial axes \[kg m^2/s\].
    pub angular_momentum_kg_m2_s: Vec<[f64; 3]>,
    /// Total linear momentum \[kg m/s\].
    pub linear_momentum_kg_m_s: Vec<[f64; 3]>,
    /// Mean-axis frame rotation \[rad\].
    pub frame_rotation_rad: Vec<[f64; 3]>,
    /// Model node translations \[m\], by node name (file order).
    pub node_displacement_m: Vec<(String, Vec<[f64; 3]>)>,
    /// Rotor speeds \[rad/s\], by rotor name.
    pub spin_rad_s: Vec<(String, Vec<f64>)>,
    /// The final coordinates $q$ and rates $q'$.
    pub final_state: (Vec<f64>, Vec<f64>),
}

/// Band LU without pivoting of a matrix whose symmetric part is positive definite.
struct BandLu {
    n: usize,
    w: usize,
    a: Vec<f64>, // row i, column j at i * (2w+1) + (j + w - i)
}

impl BandLu {
    fn factor(m: &CsrMatrix) -> Option<Self> {
        let n = m.dim();
        let w = m.half_bandwidth();
        let s = 2 * w + 1;
        let mut a = vec![0.0; n * s];
        for (r, c, v) in m.triplets() {
            a[r * s + (c + w - r)] += v;
        }
        for k in 0..n {
            let p = a[k * s + w];
            if !p.is_normal() {
                return None;
            }
            for i in (k + 1)..n.min(k + w + 1) {
                let l = a[i * s + (k + w - i)] / p;
                a[i * s + (k + w - i)] = l;
                if l != 0.0 {
                    for j in (k + 1)..n.min(k + w + 1) {
                        a[i * s + (j + w - i)] -= l * a[k * s + (j + w - k)];
                    }
                }
            }
        }
        Some(BandLu { n, w, a })
    }
    fn solve(&self, b: &mut [f64]) {
        let (n, w, s) = (self.n, self.w, 2 * self.w + 1);
        for i in 0..n {
            let mut x = b[i];
            for k in i.saturating_sub(w)..i {
                x -= self.a[i * s + (k + w - i)] * b[k];
            }
            b[i] = x;
        }
        for i in (0..n).rev() {
            let mut x = b[i];
            for j in (i + 1)..n.min(i + w + 1) {
                x -= self.a[i * s + (j + w - i)] * b[j];
            }
            b[i] = x / self.a[i * s + w];
        }
    }
}

fn cross(a: Vector3<f64>, b: Vector3<f64>) -> Vector3<f64> {
    a.cross(&b)
}

/// The rigid basis $[T, R]$ (translations, rotations about the centre of mass) on the free
/// coordinates, and the centre of mass.
fn rigid_basis(sys: &AssembledSystem) -> (DMatrix<f64>, Vector3<f64>) {
    let n = sys.dim();
    let build = |centre: Vector3<f64>| {
        let mut b = DMatrix::zeros(n, 6);
        for (i, c) in sys.coordinates.iter().enumerate() {
            if let Coordinate::Node { point, dof } = c {
                let x = Vector3::from(sys.points[*point].position_m) - centre;
                let k = dof.index();
                for j in 0..3 {
                    let e = Vector3::ith(j, 1.0);
                    if k < 3 {
                        b[(i, j)] = if k == j { 1.0 } else { 0.0 };
                        b[(i, 3 + j)] = cross(e, x)[k];
                    } else {
                        b[(i, 3 + j)] = if k - 3 == j { 1.0 } else { 0.0 };
                    }
                }
            }
        }
        b
    };
    let b0 = build(Vector3::zeros());
    let mb = mul_cols(&sys.mass, &b0);
    let g = b0.transpose() * &mb;
    // R_j^T M T_k = m [x_c]x_{jk}; a structure with no free translation keeps the origin.
    let m = g[(0, 0)];
    let centre = if m > 0.0 && g[(1, 1)] > 0.0 && g[(2, 2)] > 0.0 {
        let s = g.view((3, 0), (3, 3)) / m;
        Vector3::new(s[(2, 1)], s[(0, 2)], s[(1, 0)])
    } else {
        Vector3::zeros()
    };
    (build(centre), centre)
}

fn mul_cols(m: &CsrMatrix, b: &DMatrix<f64>) -> DMatrix<f64> {
    let mut out = DMatrix::zeros(b.nrows(), b.ncols());
    let mut y = vec![0.0; b.nrows()];
    for j in 0..b.ncols() {
        m.mul_vec(b.column(j).as_slice(), &mut y);
        out.set_column(j, &DVector::from_column_slice(&y));
    }
    out
}

fn rot_of(sys: &AssembledSystem, q: &[f64], point: usize) -> Vector3<f64> {
    let idx = &sys.index[point];
    Vector3::new(
        idx[3].map_or(0.0, |i| q[i]),
        idx[4].map_or(0.0, |i| q[i]),
        idx[5].map_or(0.0, |i| q[i]),
    )
}

/// Integrates the structure's response to the rotor speed profiles of `params` (see the
/// module docs for the scheme and its exact momentum conservation).
pub fn simulate(
    model: &StructureModel,
    params: &SimulationParams,
) -> Result<Simulation, StructureError> {
    let req = |option: &str, reason: String| StructureError::Request {
        option: option.into(),
        reason,
    };
    let h = params.step_s;
    if h <= 0.0 || !h.is_finite() {
        return Err(req("dt", "must be positive".into()));
    }
    if params.duration_s <= 0.0 || !params.duration_s.is_finite() {
        return Err(req("duration", "must be positive".into()));
    }
    if params.every == 0 {
        return Err(req("every", "must be at least 1".into()));
    }
    let steps_f = (params.duration_s / h).round();
    let sys = AssembledSystem::new(model);
    let n = sys.dim();
    let work = steps_f * n as f64;
    if work > params.max_work {
        return Err(req(
            "dt",
            format!(
                "{steps_f:.0} steps x {n} coordinates = {work:.3e} exceeds the limit {:.1e} (raise --dt, shorten --duration or raise --max-work)",
                params.max_work
            ),
        ));
    }
    let steps = steps_f.max(1.0) as usize;
    let rotors = model.rotors();
    let cmgs = model.cmgs();
    let mut prof: Vec<Option<&SpinProfile>> = vec![None; rotors.len()];
    for (name, p) in &params.profiles {
        if let Some(i) = rotors.iter().position(|r| &r.name == name) {
            if prof[i].is_some() {
                return Err(req("profile", format!("rotor \"{name}\" given twice")));
            }
            prof[i] = Some(p);
        } else if cmgs.iter().any(|c| &c.name == name) {
            return Err(req(
                "profile",
                format!("\"{name}\" is a CMG: CMG rotors run at their file speed and gimbal-rate commands are not modelled"),
            ));
        } else {
            return Err(req("profile", format!("no rotor named \"{name}\"")));
        }
    }
    let spins = |t: f64| -> Vec<f64> {
        rotors
            .iter()
            .zip(&prof)
            .map(|(r, p)| p.map_or(r.spin_rad_s, |p| p.at(t)))
            .chain(cmgs.iter().map(|c| c.spin_rad_s))
            .collect()
    };
    let mut q = params
        .initial_displacement
        .clone()
        .unwrap_or_else(|| vec![0.0; n]);
    let mut v = params
        .initial_velocity
        .clone()
        .unwrap_or_else(|| vec![0.0; n]);
    if q.len() != n || v.len() != n {
        return Err(req("initial_state", format!("expected {n} coordinates")));
    }
    let (basis, _centre) = rigid_basis(&sys);
    let mb = mul_cols(&sys.mass, &basis);
    let gram = basis.transpose() * &mb;
    let gram_inv = gram.clone().try_inverse();
    let node_of_rotor: Vec<usize> = rotors.iter().map(|r| r.node).collect();
    let node_of_cmg: Vec<usize> = cmgs.iter().map(|c| c.node).collect();

    let mut out = Simulation {
        t_s: Vec::new(),
        angular_momentum_kg_m2_s: Vec::new(),
        linear_momentum_kg_m_s: Vec::new(),
        frame_rotation_rad: Vec::new(),
        node_displacement_m: model
            .nodes()
            .iter()
            .map(|nd| (nd.name.clone(), Vec::new()))
            .collect(),
        spin_rad_s: rotors
            .iter()
            .map(|r| (r.name.clone(), Vec::new()))
            .collect(),
        final_state: (Vec::new(), Vec::new()),
    };
    let record = |out: &mut Simulation, t: f64, q: &[f64], v: &[f64], w: &[f64]| {
        let pm = mb.transpose() * DVector::from_column_slice(v);
        let mut hv = Vector3::new(pm[3], pm[4], pm[5]);
        for (r, rot) in rotors.iter().enumerate() {
            let a = Vector3::from(rot.axis);
            let th = rot_of(&sys, q, node_of_rotor[r]);
            hv += rot.spin_inertia_kg_m2 * w[r] * (a + th.cross(&a));
        }
        for (c, cmg) in cmgs.iter().enumerate() {
            let s0 = Vector3::from(cmg.spin_axis);
            let g = Vector3::from(cmg.gimbal_axis);
            let th = rot_of(&sys, q, node_of_cmg[c]);
            let delta = q[sys.gimbal_index[c]];
            hv += cmg.spin_inertia_kg_m2
                * w[rotors.len() + c]
                * (s0 + th.cross(&s0) + delta * g.cross(&s0));
        }
        out.t_s.push(t);
        out.angular_momentum_kg_m2_s.push([hv.x, hv.y, hv.z]);
        out.linear_momentum_kg_m_s.push([pm[0], pm[1], pm[2]]);
        let rot = gram_inv
            .as_ref()
            .map(|gi| gi * (mb.transpose() * DVector::from_column_slice(q)))
            .map_or([0.0; 3], |c| [c[3], c[4], c[5]]);
        out.frame_rotation_rad.push(rot);
        for (i, (_, series)) in out.node_displacement_m.iter_mut().enumerate() {
            let idx = &sys.index[i];
            series.push([0, 1, 2].map(|k| idx[k].map_or(0.0, |j| q[j])));
        }
        for (r, (_, series)) in out.spin_rad_s.iter_mut().enumerate() {
            series.push(w[r]);
        }
    };
    let mut w0 = spins(0.0);
    record(&mut out, 0.0, &q, &v, &w0);
    let mut cache: Option<(Vec<f64>, Vec<f64>, BandLu, CsrMatrix)> = None;
    let (mut mv, mut kq, mut gq) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    for step in 1..=steps {
        let t1 = step as f64 * h;
        let w1 = spins(t1);
        let avg: Vec<f64> = w0.iter().zip(&w1).map(|(a, b)| 0.5 * (a + b)).collect();
        let dw: Vec<f64> = w0.iter().zip(&w1).map(|(a, b)| b - a).collect();
        let fresh = cache
            .as_ref()
            .is_none_or(|(a, d, _, _)| a != &avg || d != &dw);
        if fresh {
            let g = sys.gyroscopic_at(&avg);
            let gd = sys.gyroscopic_at(&dw);
            let a = sys
                .mass
                .combine(2.0 / h, &sys.stiffness, 0.5 * h)
                .combine(1.0, &sys.damping, 1.0)
                .combine(1.0, &g, 1.0)
                .combine(1.0, &gd, 0.5);
            let lu = BandLu::factor(&a).ok_or_else(|| StructureError::Numerical {
                what: "simulate".into(),
                reason: format!("step matrix singular at t = {t1} s"),
            })?;
            cache = Some((avg, dw.clone(), lu, a));
        }
        let (_, _, lu, amat) = cache.as_ref().expect("factored above");
        sys.mass.mul_vec(&v, &mut mv);
        sys.stiffness.mul_vec(&q, &mut kq);
        let gd = sys.gyroscopic_at(&dw);
        gd.mul_vec(&q, &mut gq);
        let mut rhs: Vec<f64> = (0..n)
            .map(|i| 2.0 / h * mv[i] - kq[i] - gq[i] / h)
            .collect();
        for (r, rot) in rotors.iter().enumerate() {
            let idx = &sys.index[node_of_rotor[r]];
            for k in 0..3 {
                if let Some(i) = idx[3 + k] {
                    rhs[i] -= rot.spin_inertia_kg_m2 * dw[r] / h * rot.axis[k];
                }
            }
        }
        // Two rounds of iterative refinement keep the solve's residual at round-off, on
        // which the exact momentum balance rests.
        let b = rhs.clone();
        lu.solve(&mut rhs);
        let mut r = vec![0.0; n];
        for _ in 0..2 {
            amat.mul_vec(&rhs, &mut r);
            for i in 0..n {
                r[i] = b[i] - r[i];
            }
            lu.solve(&mut r);
            for i in 0..n {
                rhs[i] += r[i];
            }
        }
        for i in 0..n {
            q[i] += h * rhs[i];
            v[i] = 2.0 * rhs[i] - v[i];
        }
        w0 = w1;
        if step % params.every == 0 || step == steps {
            record(&mut out, t1, &q, &v, &w0);
        }
    }
    out.final_state = (q, v);
    Ok(out)
}
