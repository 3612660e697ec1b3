//! The forced response: normal-mode sum with the convolution of eq. 5.38 done exactly.
//!
//! Both models reduce to $\ddot q_n + \omega_n^2 q_n = g_n'(L)\,I_S\dot\Omega(t)$: the tip
//! moment $I_S\dot\Omega$ does virtual work $I_S\dot\Omega\,\delta u_2'(L)$ (eq. 5.27), and
//! the modes are orthonormal in the inner product of [`crate::tip_beam`] (which for the
//! full model carries $M_R$ and $I_S$, so expanding in these eigenfunctions solves the
//! time-dependent, eigenvalue-dependent tip conditions exactly). For
//! $\dot\Omega = \sum_k\Delta a_k H(t-t_k)$ the convolution is closed-form:
//! $$q_n(t) = g_n'(L)\,I_S\sum_k \Delta a_k\,\frac{1-\cos\omega_n(t-t_k)}{\omega_n^2}
//!   \quad(\tfrac12(t-t_k)^2 \text{ for rigid modes}).$$
//!
//! Signs (thesis, eq. 5.27): the structure's rotation about the spin axis is
//! $\theta = -u_2'$, the rotor's absolute spin rate $\Omega - \dot u_2'(L)$, so the
//! angular momentum about that axis is
//! $H = -\bigl[\int m z\dot u_2 + M_R L\dot u_2(L) + I_S\dot u_2'(L)\bigr] + I_S\Omega$
//! (simplified model: without the tip terms), which the boundary conditions conserve:
//! $\dot H = -EI u_2''(L) - I_S\ddot u_2'(L) + I_S\dot\Omega = 0$.

use serde::Serialize;

use crate::correction::Correction;
use crate::profile::SpinProfile;
use crate::tip_beam::{Mode, ModeKind, TipLoadedBeam};
use crate::OutOfPlaneError;
use gyrobeam_numerics::integrate_gauss;
use gyrobeam_pde::Model;

/// Which model of section 5.3.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ModelKind {
    /// Eqs. 5.28-5.29: beam and rotor as one uniform beam of mass per length
    /// $m + M_R/L$, tip moment $I_S\dot\Omega$ only.
    Simplified,
    /// Eqs. 5.26-5.27: tip mass $M_R$ and tip rotary inertia $I_S$.
    Full,
}

/// A solved out-of-plane problem: modes and forcing.
#[derive(Debug, Clone, PartialEq)]
pub struct OutOfPlane {
    /// The structure whose modes are used.
    pub beam: TipLoadedBeam,
    /// $I_S$ in the forcing $I_S\dot\Omega$ [kg m^2].
    pub forcing_inertia_kg_m2: f64,
    /// Rigid modes first, then `elastic` deformational modes.
    pub modes: Vec<Mode>,
    /// The optional $S$ of eq. 5.30 (simplified model) and its $c_n$.
    pub correction: Option<(Correction, Vec<f64>)>,
    /// $\langle z, g_n\rangle$, the angular-momentum weights of each mode [kg m^2].
    pub momentum_weights: Vec<f64>,
    /// Which model.
    pub kind: ModelKind,
}

/// Time histories of the response.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Histories {
    /// Times \[s\].
    pub t_s: Vec<f64>,
    /// Spin rate relative to the tip $\Omega$ [rad/s].
    pub spin_rad_s: Vec<f64>,
    /// Tip deflection $u_2(L)$ \[m\].
    pub tip_deflection_m: Vec<f64>,
    /// Tip rotation about the spin axis $-u_2'(L)$ \[rad\].
    pub tip_rotation_rad: Vec<f64>,
    /// Structure rotation: the rigid-body-mode (= Tisserand, eq. 3.23) frame angle \[rad\].
    pub structure_rotation_rad: Vec<f64>,
    /// Its rate [rad/s].
    pub structure_rate_rad_s: Vec<f64>,
    /// Angular momentum about the spin axis $H$ [kg m^2/s], by quadrature of the modal
    /// velocity field (all modes, so orthogonality errors would show).
    pub angular_momentum_kg_m2_s: Vec<f64>,
}

/// A deflected shape at one time.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Shape {
    /// Time \[s\].
    pub t_s: f64,
    /// Stations \[m\].
    pub z_m: Vec<f64>,
    /// $u_2(z, t)$ \[m\].
    pub deflection_m: Vec<f64>,
    /// $u_2$ minus its rigid-body part: the deformation seen from the floating frame \[m\].
    pub elastic_m: Vec<f64>,
}

/// The largest modal phase $\omega_n t$ \[rad\] a history may reach: beyond it `sin` of the
/// phase has lost more than $10^{-6}$ rad to the rounding of $\omega_n t$ itself.
pub const MAX_PHASE_RAD: f64 = 1e10;

/// The largest spin, rotation or response magnitude a history may reach (headroom below
/// `f64::MAX` for the modal sums and the angular momentum).
pub const MAX_MAGNITUDE: f64 = 1e250;

impl OutOfPlane {
    /// Checks that the histories up to `t_end_s` stay computable: the highest mode's phase
    /// within [`MAX_PHASE_RAD`], and the spin $|\Omega|$ and its integral bounded by
    /// [`MAX_MAGNITUDE`] (from the profile's initial rate and acceleration jumps).
    pub fn check_horizon(
        &self,
        profile: &SpinProfile,
        t_end_s: f64,
    ) -> Result<(), OutOfPlaneError> {
        let bad = |name: &str, value: f64, requirement: &'static str| {
            Err(OutOfPlaneError::InvalidArgument {
                name: name.into(),
                value,
                requirement,
            })
        };
        if !(t_end_s.is_finite() && t_end_s >= 0.0) {
            return bad("t_end_s", t_end_s, "finite and >= 0");
        }
        let w_max = self.modes.iter().map(|m| m.omega_rad_s).fold(0.0, f64::max);
        if w_max * t_end_s > MAX_PHASE_RAD {
            return bad(
                "t_end_s",
                t_end_s,
                "at most 1e10 / (highest modal frequency in rad/s), for phase precision",
            );
        }
        let accel: f64 = profile.jumps_rad_s2.iter().map(|a| a.abs()).sum();
        let t = t_end_s.max(1.0);
        let rate = profile.initial_rad_s.abs() + accel * t;
        if rate.is_nan() || rate * t > MAX_MAGNITUDE {
            return bad(
                "spin_rad_s",
                rate,
                "such that |spin| x t_end stays below 1e250 over the history",
            );
        }
        Ok(())
    }

    /// Builds the problem for `model` with `elastic` deformational modes.
    pub fn new(
        model: &Model,
        kind: ModelKind,
        elastic: usize,
        correction: Option<Correction>,
    ) -> Result<Self, OutOfPlaneError> {
        let b = &model.beam();
        let r = &model.rotor();
        let beam = match kind {
            ModelKind::Simplified => TipLoadedBeam {
                length_m: b.length_m,
                mass_per_length_kg_m: b.mass_per_length_kg_m + r.mass_kg / b.length_m,
                ei_n_m2: b.ei_out_of_plane_n_m2,
                tip_mass_kg: 0.0,
                tip_inertia_kg_m2: 0.0,
            },
            ModelKind::Full => TipLoadedBeam {
                length_m: b.length_m,
                mass_per_length_kg_m: b.mass_per_length_kg_m,
                ei_n_m2: b.ei_out_of_plane_n_m2,
                tip_mass_kg: r.mass_kg,
                tip_inertia_kg_m2: r.spin_inertia_kg_m2,
            },
        };
        Self::with_beam(beam, r.spin_inertia_kg_m2, kind, elastic, correction)
    }

    /// Builds the problem for an explicit structure (used for limit studies).
    pub fn with_beam(
        beam: TipLoadedBeam,
        forcing_inertia_kg_m2: f64,
        kind: ModelKind,
        elastic: usize,
        correction: Option<Correction>,
    ) -> Result<Self, OutOfPlaneError> {
        if correction.is_some() && kind == ModelKind::Full {
            return Err(OutOfPlaneError::InvalidArgument {
                name: "s_shape".into(),
                value: f64::NAN,
                requirement: "used with the simplified model only (the full model's tip conditions are not homogenised)",
            });
        }
        let modes = beam.modes(elastic)?;
        let correction = correction.map(|c| {
            let cn = c.coefficients(&beam, &modes);
            (c, cn)
        });
        let l = beam.length_m;
        let m = beam.mass_per_length_kg_m;
        let momentum_weights = modes
            .iter()
            .map(|g| {
                let gl = g.eval(l);
                integrate_gauss(
                    |z| m * z * g.eval(z)[0],
                    0.0,
                    l,
                    TipLoadedBeam::panels_for(g.beta_l.max(1.0)),
                ) + beam.tip_mass_kg * l * gl[0]
                    + beam.tip_inertia_kg_m2 * gl[1]
            })
            .collect();
        Ok(OutOfPlane {
            beam,
            forcing_inertia_kg_m2,
            modes,
            correction,
            momentum_weights,
            kind,
        })
    }

    /// Modal coordinates and rates $(q_n, \dot q_n)$ at `t`.
    pub fn coordinates(&self, profile: &SpinProfile, t: f64) -> Vec<(f64, f64)> {
        let l = self.beam.length_m;
        self.modes
            .iter()
            .map(|g| {
                let f = g.eval(l)[1] * self.forcing_inertia_kg_m2;
                let w = g.omega_rad_s;
                let (mut q, mut qd) = (0.0, 0.0);
                for (tk, a) in profile.jump_times_s.iter().zip(&profile.jumps_rad_s2) {
                    let tau = t - tk;
                    if tau <= 0.0 {
                        continue;
                    }
                    if g.kind == ModeKind::Elastic {
                        q += a * (1.0 - (w * tau).cos()) / (w * w);
                        qd += a * (w * tau).sin() / w;
                    } else {
                        q += a * 0.5 * tau * tau;
                        qd += a * tau;
                    }
                }
                (f * q, f * qd)
            })
            .collect()
    }

    /// $(u_2, u_2')$ at `z` and `t`, including the $S$ term when present.
    pub fn deflection(&self, profile: &SpinProfile, z: f64, t: f64) -> [f64; 2] {
        let q = self.coordinates(profile, t);
        self.deflection_from(&q, profile, z, t)
    }

    fn deflection_from(&self, q: &[(f64, f64)], profile: &SpinProfile, z: f64, t: f64) -> [f64; 2] {
        let mut u = [0.0; 2];
        for (g, (qn, _)) in self.modes.iter().zip(q) {
            let v = g.eval(z);
            u[0] += v[0] * qn;
            u[1] += v[1] * qn;
        }
        if let Some((c, cn)) = &self.correction {
            let tq = self.forcing_inertia_kg_m2 * profile.acceleration(t);
            let s = c.eval(z, self.beam.ei_n_m2, self.beam.length_m);
            let (mut p0, mut p1) = (0.0, 0.0);
            for (g, c) in self.modes.iter().zip(cn) {
                let v = g.eval(z);
                p0 += c * v[0];
                p1 += c * v[1];
            }
            u[0] += tq * (s[0] - p0);
            u[1] += tq * (s[1] - p1);
        }
        u
    }

    /// Histories at the times `t_s`.
    pub fn histories(&self, profile: &SpinProfile, t_s: &[f64]) -> Histories {
        let l = self.beam.length_m;
        let rot = self
            .modes
            .iter()
            .position(|g| g.kind == ModeKind::Rotation)
            .expect("rotation mode present");
        let slope = self.modes[rot].eval(l)[1];
        let is = self.forcing_inertia_kg_m2;
        let mut h = Histories {
            t_s: t_s.to_vec(),
            spin_rad_s: vec![],
            tip_deflection_m: vec![],
            tip_rotation_rad: vec![],
            structure_rotation_rad: vec![],
            structure_rate_rad_s: vec![],
            angular_momentum_kg_m2_s: vec![],
        };
        for &t in t_s {
            let q = self.coordinates(profile, t);
            let u = self.deflection_from(&q, profile, l, t);
            let spin = profile.rate(t);
            h.spin_rad_s.push(spin);
            h.tip_deflection_m.push(u[0]);
            h.tip_rotation_rad.push(-u[1]);
            h.structure_rotation_rad.push(-slope * q[rot].0);
            h.structure_rate_rad_s.push(-slope * q[rot].1);
            let internal: f64 = self
                .momentum_weights
                .iter()
                .zip(&q)
                .map(|(w, (_, qd))| w * qd)
                .sum();
            h.angular_momentum_kg_m2_s.push(-internal + is * spin);
        }
        h
    }

    /// The shape at `t` on `points` equally spaced stations.
    pub fn shape(&self, profile: &SpinProfile, t: f64, points: usize) -> Shape {
        let l = self.beam.length_m;
        let n = points.max(2);
        let q = self.coordinates(profile, t);
        let z_m: Vec<f64> = (0..n).map(|i| l * i as f64 / (n - 1) as f64).collect();
        let mut deflection_m = Vec::with_capacity(n);
        let mut elastic_m = Vec::with_capacity(n);
        for &z in &z_m {
            let u = self.deflection_from(&q, profile, z, t)[0];
            let rigid: f64 = self
                .modes
                .iter()
                .zip(&q)
                .filter(|(g, _)| g.kind != ModeKind::Elastic)
                .map(|(g, (qn, _))| g.eval(z)[0] * qn)
                .sum();
            deflection_m.push(u);
            elastic_m.push(u - rigid);
        }
        Shape {
            t_s: t,
            z_m,
            deflection_m,
            elastic_m,
        }
    }
}
