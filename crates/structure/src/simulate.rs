//! Time response of a structure to rotor speed profiles and CMG gimbal-rate commands: the
//! spin-up torques and the CMG output torques drive it (the thesis' section 5.3,
//! generalised to any structure and any number of rotors and CMGs).
//!
//! # Equations
//! On the physical finite-element coordinates $q$ (see [`crate::AssembledSystem`]),
//! $M q'' + (D + G(\Omega(t))) q' + K q = f$, $G(\Omega) = \sum_r \Omega_r G_r$ with
//! $G_r = -I_S\[a_r\]_\times$ on rotor $r$'s node rotations. The motor that changes the
//! relative spin puts the reaction torque $f_r = -I_S\Omega_r'\,(a_r + \theta_r\times a_r)$
//! on the node ($a_r + \theta_r\times a_r$ is the spin axis carried by the node's small
//! rotation $\theta_r$). CMG rotors run at their file speed.
//!
//! **Gimbal-rate commands.** A CMG's servo holds its gimbal angle $\delta$ (relative to
//! its node) about a reference: the servo torque $-k_g(\delta - \delta_{ref}) - c_g(\delta' - \delta_{ref}')$
//! acts between node and gimbal frame, so it is a generalised force on $\delta$ alone; a
//! gimbal-rate command $\delta_{ref}'(t)$ (a [`SpinProfile`], $\delta_{ref}(0) = 0$) adds
//! $f_\delta = k_g\delta_{ref} + c_g\delta_{ref}'$ to the right side. The output torque on
//! the structure is not an input: it follows from the coupling of $\delta$ with the node
//! rotations, the gyroscopic $G_{\theta\delta} = I_S\Omega c$ ($-I_S\Omega\,\delta' c$ on
//! the node: the CMG's output torque $-\delta' g\times h$, $h = I_S\Omega s_0$) and the inertia
//! $M_{\theta\delta} = (I_T + J_g) g$ (the reaction to the gimbal's acceleration). The
//! equations are linear in $\delta$: a command must keep the gimbal angle small.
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
//! a sparse matrix (symmetric positive definite part $2M/h + h K/2 + D$ plus a skew part),
//! factored by sparse LU without pivoting in minimum-degree order (every leading block has
//! $x^T A x = x^T A_{sym} x > 0$, so no pivot vanishes), refactored only when the speeds
//! change.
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
//!   on both sides; a gimbal command's $f_\delta$ lies on the gimbal angle, where $R$ and
//!   $T$ vanish.) The centre-of-mass correction $x_c\times P$ is constant with $P$.
//!
//! # Round-off: the stiffness never sees the rigid motion
//! The balance above needs $R^T K = 0$, and the assembled floating-point $K$ only has
//! $\|R^T K\| \approx \varepsilon\|K\|\|R\|$ (rounded element matrices and their rotation to
//! global axes). In a spin-up the rigid displacement in $q$ grows without bound, so the
//! plain product $K q$ carries a spurious net moment of order $\varepsilon\|K\|\,|q_{rigid}|\,L$
//! every step, largest for stiff fine meshes (the 200-element thesis beam: $\|K\| \approx 10^9$):
//! the measured drift was $1.5\times10^{-11}$ (thesis beam) and $1.0\times10^{-11}$ (free-free
//! cantilever) of the rotor momentum over 100 steps. The products with $K$ (the right side
//! and the residual of the iterative refinement) therefore use the identical operator
//! $P^T K P$, $P = 1 - V V^T M$ ($V$ the $M$-orthonormal rigid motions of [`crate::RigidModes`]):
//! $P$ removes the rigid part before the product, so the rounded $K$ multiplies only the
//! elastic deformation, and $P^T$ removes the net force and moment that the rounding of
//! the product leaves (the net moment of the elastic forces is otherwise
//! $\varepsilon\|K\|\,|q_{elastic}|$, where $\|K\|$ is $(L/l_e)^4$ times the force level).
//! Mathematically $KV = 0$, so the scheme is unchanged; the LU still factors the plain
//! $K$ (it only preconditions the refinement). Measured with $P$ only: $6.6\times10^{-12}$
//! (thesis beam), $1.2\times10^{-13}$ (cantilever); with $P^T K P$: below $2\times10^{-14}$ on
//! every example.
//!
//! # Outputs
//! The mean-axis (Tisserand) frame rotation is the rotational part of
//! $(\hat R^T M \hat R)^{-1}\hat R^T M q$, $\hat R = [T, R]$; node displacements are the
//! translations of the model nodes.

use nalgebra::{DMatrix, DVector, Vector3};

use crate::assembly::AssembledSystem;
use crate::error::{Param, StructureError};
use crate::lu::SparseLu;
use crate::model::StructureModel;
use crate::profile::SpinProfile;
use crate::rigid::RigidModes;
use crate::sparse::CsrMatrix;

/// Default limit on steps x coordinates (see [`SimulationParams::max_work`]).
pub const WORK_LIMIT: f64 = 2.0e8;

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
    /// Gimbal-rate commands by CMG name \[rad/s\]; CMGs not named hold their gimbal
    /// reference at zero.
    pub gimbal_rates: Vec<(String, SpinProfile)>,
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
            gimbal_rates: Vec::new(),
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
    /// Adds a CMG's gimbal-rate command.
    pub fn gimbal_rate(mut self, cmg: impl Into<String>, p: SpinProfile) -> Self {
        self.gimbal_rates.push((cmg.into(), p));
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
    /// CMG gimbal angles $\delta$ \[rad\], by CMG name.
    pub gimbal_angle_rad: Vec<(String, Vec<f64>)>,
    /// The final coordinates $q$ and rates $q'$.
    pub final_state: (Vec<f64>, Vec<f64>),
}

fn rot_of(sys: &AssembledSystem, q: &[f64], point: usize) -> Vector3<f64> {
    let idx = &sys.index[point];
    Vector3::new(
        idx[3].map_or(0.0, |i| q[i]),
        idx[4].map_or(0.0, |i| q[i]),
        idx[5].map_or(0.0, |i| q[i]),
    )
}

/// $y = K(x - V V^T M x)$: the stiffness applied to the elastic part of `x` only (`V` the
/// M-orthonormal rigid motions, `mv` = $MV$). Mathematically $KV = 0$ and this is $Kx$; in
/// floating point it keeps the rigid displacement, which grows without bound in a
/// spin-up, out of the product (see the module docs, "Round-off").
struct ElasticStiffness<'a> {
    k: &'a CsrMatrix,
    v: DMatrix<f64>,
    mv: DMatrix<f64>,
}

impl ElasticStiffness<'_> {
    fn apply(&self, x: &[f64], y: &mut [f64]) {
        if self.v.ncols() == 0 {
            self.k.mul_vec(x, y);
            return;
        }
        let xv = DVector::from_column_slice(x);
        let c = self.mv.transpose() * &xv;
        let d = xv - &self.v * c;
        self.k.mul_vec(d.as_slice(), y);
        let yv = DVector::from_column_slice(y);
        let r = self.v.transpose() * &yv;
        let f = yv - &self.mv * r;
        y.copy_from_slice(f.as_slice());
    }
}

/// Profiles by part name: `None` where the part keeps its default.
fn by_name<'a>(
    list: &'a [(String, SpinProfile)],
    names: &[&str],
    param: Param,
    other: &[&str],
    other_hint: &str,
) -> Result<Vec<Option<&'a SpinProfile>>, StructureError> {
    let req = |reason: String| StructureError::Request {
        param: param.clone(),
        reason,
    };
    let mut out: Vec<Option<&SpinProfile>> = vec![None; names.len()];
    for (name, p) in list {
        if let Some(i) = names.iter().position(|r| r == name) {
            if out[i].is_some() {
                return Err(req(format!("\"{name}\" given twice")));
            }
            out[i] = Some(p);
        } else if other.contains(&name.as_str()) {
            return Err(req(format!("\"{name}\" {other_hint}")));
        } else {
            return Err(req(format!(
                "no {} named \"{name}\"",
                if param == Param::Profile {
                    "rotor"
                } else {
                    "CMG"
                }
            )));
        }
    }
    Ok(out)
}

/// Every profile evaluable ([`SpinProfile::defect`]), every rotor profile within the
/// rotor's [`StructureModel::spin_limit_rad_s`], the limit its file speed obeys, and every
/// gimbal-rate command within [`MAX_GYROSCOPIC_RATIO`](crate::limits::MAX_GYROSCOPIC_RATIO)
/// times [`StructureModel::frequency_scale_rad_s`] (each value the profile names,
/// [`SpinProfile::speed_above`]).
fn check_profiles(
    model: &StructureModel,
    prof: &[Option<&SpinProfile>],
    gimbal: &[Option<&SpinProfile>],
) -> Result<(), StructureError> {
    let rotors = model.rotors();
    let named = |list: Param, name: &str, reason: String| StructureError::Request {
        param: list,
        reason: format!("{name}: {reason}"),
    };
    let parts = rotors.iter().map(|r| (Param::Profile, r.name.as_str()));
    let parts = parts.chain(
        model
            .cmgs()
            .iter()
            .map(|c| (Param::GimbalRate, c.name.as_str())),
    );
    for ((option, name), p) in parts.zip(prof.iter().chain(gimbal)) {
        if let Some(why) = p.and_then(SpinProfile::defect) {
            return Err(named(option, name, why));
        }
    }
    for (part, (r, p)) in rotors.iter().zip(prof).enumerate() {
        let limit = model.spin_limit_rad_s(part);
        if let Some((place, w)) = p.and_then(|p| p.speed_above(limit)) {
            return Err(named(
                Param::Profile,
                &r.name,
                format!(
                    "{place}: |{}| rad/s exceeds the limit of {limit:.3e} rad/s that its \
                     spin_inertia_kg_m2 = {} over transverse_inertia_kg_m2 = {} allows, as for \
                     its file speed (I_S |W| / I_T at most {:e} x the structure's frequency \
                     scale; README: Input domain)",
                    gyrobeam_numerics::compact(w),
                    gyrobeam_numerics::compact(r.spin_inertia_kg_m2),
                    gyrobeam_numerics::compact(r.transverse_inertia_kg_m2),
                    crate::limits::MAX_GYROSCOPIC_RATIO
                ),
            ));
        }
    }
    // A gimbal rate turns the rotor's axis: above the same ratio to the structure's highest
    // frequency scale no term of the response is resolved (1e300 rad/s gave 1e290 outputs).
    let rate_limit = model
        .frequency_scale_rad_s()
        .map_or(f64::INFINITY, |w| crate::limits::MAX_GYROSCOPIC_RATIO * w);
    for (c, g) in model.cmgs().iter().zip(gimbal) {
        if let Some((place, w)) = g.and_then(|p| p.speed_above(rate_limit)) {
            return Err(named(
                Param::GimbalRate,
                &c.name,
                format!(
                    "{place}: |{}| rad/s exceeds the limit of {rate_limit:.3e} rad/s ({:e} x the \
                     structure's frequency scale; README: Input domain)",
                    gyrobeam_numerics::compact(w),
                    crate::limits::MAX_GYROSCOPIC_RATIO
                ),
            ));
        }
    }
    Ok(())
}

/// What one recorded step needs: the assembly, $M B$ and the inverse Gram matrix of the
/// rigid motions $B$ about the centre of mass (none if singular), and the model's parts.
struct Recorder<'a> {
    sys: &'a AssembledSystem,
    mb: &'a DMatrix<f64>,
    gram_inv: Option<&'a DMatrix<f64>>,
    model: &'a StructureModel,
}

impl Recorder<'_> {
    /// Appends the state at `t` (`q`, `v`, the parts' speeds `w`) to `out`: the total
    /// angular and linear momentum, the frame rotation, node displacements, speeds and
    /// gimbal angles.
    fn record(&self, out: &mut Simulation, t: f64, q: &[f64], v: &[f64], w: &[f64]) {
        let (sys, mb) = (self.sys, self.mb);
        let (rotors, cmgs) = (self.model.rotors(), self.model.cmgs());
        let pm = mb.transpose() * DVector::from_column_slice(v);
        let mut hv = Vector3::new(pm[3], pm[4], pm[5]);
        for (r, rot) in rotors.iter().enumerate() {
            let a = Vector3::from(rot.axis);
            let th = rot_of(sys, q, rot.node);
            hv += rot.spin_inertia_kg_m2 * w[r] * (a + th.cross(&a));
        }
        for (c, cmg) in cmgs.iter().enumerate() {
            let s0 = Vector3::from(cmg.spin_axis);
            let g = Vector3::from(cmg.gimbal_axis);
            let th = rot_of(sys, q, cmg.node);
            let delta = q[sys.gimbal_index[c]];
            hv += cmg.spin_inertia_kg_m2
                * w[rotors.len() + c]
                * (s0 + th.cross(&s0) + delta * g.cross(&s0));
        }
        out.t_s.push(t);
        out.angular_momentum_kg_m2_s.push([hv.x, hv.y, hv.z]);
        out.linear_momentum_kg_m_s.push([pm[0], pm[1], pm[2]]);
        let rot = self
            .gram_inv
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
        for (c, (_, series)) in out.gimbal_angle_rad.iter_mut().enumerate() {
            series.push(q[sys.gimbal_index[c]]);
        }
    }
}

impl Simulation {
    /// No step recorded yet: a series per node, rotor and CMG of `model`.
    fn empty(model: &StructureModel) -> Self {
        Simulation {
            t_s: Vec::new(),
            angular_momentum_kg_m2_s: Vec::new(),
            linear_momentum_kg_m_s: Vec::new(),
            frame_rotation_rad: Vec::new(),
            node_displacement_m: model
                .nodes()
                .iter()
                .map(|nd| (nd.name.clone(), Vec::new()))
                .collect(),
            spin_rad_s: model
                .rotors()
                .iter()
                .map(|r| (r.name.clone(), Vec::new()))
                .collect(),
            gimbal_angle_rad: model
                .cmgs()
                .iter()
                .map(|c| (c.name.clone(), Vec::new()))
                .collect(),
            final_state: (Vec::new(), Vec::new()),
        }
    }
}

/// The step matrix without its stiffness part, $S = 2M/h + D + G(\bar w) + G(\Delta w)/2$,
/// and the LU factors of its full form $A = S + hK/2$, at the step's mean speeds `avg` and
/// speed change `dw`; refused if $A$ is singular (at `t1`).
fn step_matrices(
    sys: &AssembledSystem,
    h: f64,
    avg: &[f64],
    dw: &[f64],
    t1: f64,
) -> Result<(SparseLu, CsrMatrix), StructureError> {
    let g = sys.gyroscopic_at(avg);
    let gd = sys.gyroscopic_at(dw);
    let s = sys
        .mass
        .combine(2.0 / h, &sys.damping, 1.0)
        .combine(1.0, &g, 1.0)
        .combine(1.0, &gd, 0.5);
    let a = s.combine(1.0, &sys.stiffness, 0.5 * h);
    let lu = SparseLu::factor(&a).ok_or_else(|| StructureError::Numerical {
        what: "simulate".into(),
        reason: format!("step matrix singular at t = {t1} s"),
    })?;
    Ok((lu, s))
}

/// A rotor profile or gimbal-rate command per part (`None`: its default).
type Profiles<'a> = Vec<Option<&'a SpinProfile>>;

/// The time step, duration and reporting of `params` checked, and its rotor profiles and
/// gimbal-rate commands by part: named parts of the right kind, each once, within their
/// limits ([`check_profiles`]), every commanded CMG with a servo.
fn checked_profiles<'a>(
    model: &StructureModel,
    params: &'a SimulationParams,
) -> Result<(Profiles<'a>, Profiles<'a>), StructureError> {
    let req = |param: Param, reason: String| StructureError::Request { param, reason };
    let h = params.step_s;
    if h <= 0.0 || !h.is_finite() {
        return Err(req(Param::Step, "must be positive".into()));
    }
    if params.duration_s <= 0.0 || !params.duration_s.is_finite() {
        return Err(req(Param::Duration, "must be positive".into()));
    }
    if params.every == 0 {
        return Err(req(Param::Every, "must be at least 1".into()));
    }
    let cmgs = model.cmgs();
    let rotor_names: Vec<&str> = model.rotors().iter().map(|r| r.name.as_str()).collect();
    let cmg_names: Vec<&str> = cmgs.iter().map(|c| c.name.as_str()).collect();
    let prof = by_name(
        &params.profiles,
        &rotor_names,
        Param::Profile,
        &cmg_names,
        "is a CMG: its rotor runs at its file speed; command its gimbal with a gimbal-rate profile",
    )?;
    let gimbal = by_name(
        &params.gimbal_rates,
        &cmg_names,
        Param::GimbalRate,
        &rotor_names,
        "is a rotor, not a CMG: give it a speed profile",
    )?;
    check_profiles(model, &prof, &gimbal)?;
    for (c, g) in cmgs.iter().zip(&gimbal) {
        if g.is_some() && c.gimbal_stiffness_n_m_rad == 0.0 && c.gimbal_damping_n_m_s_rad == 0.0 {
            return Err(req(
                Param::GimbalRate,
                format!(
                    "CMG \"{}\" has no servo (gimbal stiffness and damping zero): a command cannot act on its gimbal",
                    c.name
                ),
            ));
        }
    }
    Ok((prof, gimbal))
}

/// Integrates the structure's response to the rotor speed profiles and CMG gimbal-rate
/// commands of `params` (see the module docs for the scheme and its exact momentum
/// conservation).
pub fn simulate(
    model: &StructureModel,
    params: &SimulationParams,
) -> Result<Simulation, StructureError> {
    let req = |param: Param, reason: String| StructureError::Request { param, reason };
    let (prof, gimbal) = checked_profiles(model, params)?;
    let h = params.step_s;
    let steps_f = (params.duration_s / h).round();
    let (rotors, cmgs) = (model.rotors(), model.cmgs());
    let sys = AssembledSystem::new(model);
    sys.check_factor_size()?;
    let n = sys.dim();
    let work = steps_f * n as f64;
    if work > params.max_work {
        return Err(req(
            Param::Step,
            format!(
                "{steps_f:.0} steps x {n} coordinates = {work:.3e} exceeds the limit {:.1e} (raise the time step dt, shorten the duration or raise max_work)",
                params.max_work
            ),
        ));
    }
    let steps = steps_f.max(1.0) as usize;
    let spins = |t: f64| -> Vec<f64> {
        rotors
            .iter()
            .zip(&prof)
            .map(|(r, p)| p.map_or(r.spin_rad_s, |p| p.at(t)))
            .chain(cmgs.iter().map(|c| c.spin_rad_s))
            .collect()
    };
    // Commanded gimbal angles delta_ref(t) (zero without a command).
    let reference = |t: f64| -> Vec<f64> {
        gimbal
            .iter()
            .map(|p| p.map_or(0.0, |p| p.integral(t)))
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
        return Err(req(
            Param::Field("initial_state".into()),
            format!("expected {n} coordinates"),
        ));
    }
    let (basis, _centre) = crate::rigid::motions_about_centre(&sys);
    let mb = crate::rigid::mass_times(&sys.mass, &basis);
    let gram = basis.transpose() * &mb;
    let gram_inv = gram.clone().try_inverse();
    let rigid = RigidModes::new(model, &sys);
    let stiffness = ElasticStiffness {
        k: &sys.stiffness,
        mv: crate::rigid::mass_times(&sys.mass, &rigid.vectors),
        v: rigid.vectors,
    };
    let recorder = Recorder {
        sys: &sys,
        mb: &mb,
        gram_inv: gram_inv.as_ref(),
        model,
    };
    let mut out = Simulation::empty(model);
    let mut w0 = spins(0.0);
    let mut d0 = reference(0.0);
    recorder.record(&mut out, 0.0, &q, &v, &w0);
    // The step matrix without its stiffness part S = 2M/h + D + G(avg) + G(dw)/2, its
    // full form A = S + hK/2 factored, for the speeds they were built at.
    let mut cache: Option<(Vec<f64>, Vec<f64>, SparseLu, CsrMatrix)> = None;
    let (mut mv, mut kq, mut gq) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let (mut sx, mut kx) = (vec![0.0; n], vec![0.0; n]);
    for step in 1..=steps {
        let t1 = step as f64 * h;
        let w1 = spins(t1);
        let d1 = reference(t1);
        let avg: Vec<f64> = w0.iter().zip(&w1).map(|(a, b)| 0.5 * (a + b)).collect();
        let dw: Vec<f64> = w0.iter().zip(&w1).map(|(a, b)| b - a).collect();
        let fresh = cache
            .as_ref()
            .is_none_or(|(a, d, _, _)| a != &avg || d != &dw);
        if fresh {
            let (lu, s) = step_matrices(&sys, h, &avg, &dw, t1)?;
            cache = Some((avg, dw.clone(), lu, s));
        }
        let (_, _, lu, smat) = cache.as_ref().expect("factored above");
        sys.mass.mul_vec(&v, &mut mv);
        stiffness.apply(&q, &mut kq);
        let gd = sys.gyroscopic_at(&dw);
        gd.mul_vec(&q, &mut gq);
        let mut rhs: Vec<f64> = (0..n)
            .map(|i| 2.0 / h * mv[i] - kq[i] - gq[i] / h)
            .collect();
        for (r, rot) in rotors.iter().enumerate() {
            let idx = &sys.index[rot.node];
            for k in 0..3 {
                if let Some(i) = idx[3 + k] {
                    rhs[i] -= rot.spin_inertia_kg_m2 * dw[r] / h * rot.axis[k];
                }
            }
        }
        // Servo of a commanded gimbal: k_g (delta_ref)_m + c_g (delta_ref)'_m on the gimbal
        // angle only (an internal torque between node and gimbal frame).
        for (c, cmg) in cmgs.iter().enumerate() {
            if gimbal[c].is_some() {
                rhs[sys.gimbal_index[c]] += cmg.gimbal_stiffness_n_m_rad * 0.5 * (d0[c] + d1[c])
                    + cmg.gimbal_damping_n_m_s_rad * (d1[c] - d0[c]) / h;
            }
        }
        // Two rounds of iterative refinement, the residual with the elastic stiffness
        // product, keep the solve's residual at round-off of the elastic forces.
        let b = rhs.clone();
        lu.solve(&mut rhs);
        let mut r = vec![0.0; n];
        for _ in 0..2 {
            smat.mul_vec(&rhs, &mut sx);
            stiffness.apply(&rhs, &mut kx);
            for i in 0..n {
                r[i] = b[i] - sx[i] - 0.5 * h * kx[i];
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
        d0 = d1;
        if step % params.every == 0 || step == steps {
            recorder.record(&mut out, t1, &q, &v, &w0);
        }
    }
    out.final_state = (q, v);
    Ok(out)
}
