//! The frame description the exact method solves: joints, uniform members, rigid bodies,
//! rotors and supports, in global axes and SI units (the model-file conventions).

use crate::error::{invalid, ExactError};
use crate::member::Section;

/// A joint (node) of the frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Joint {
    /// Position in global axes \[m\].
    pub position_m: [f64; 3],
}

/// A uniform straight member between two joints.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Member {
    /// Index of the joint at local $x = 0$.
    pub from: usize,
    /// Index of the joint at local $x = L$.
    pub to: usize,
    /// Section direction; local $y$ is this made orthogonal to the member.
    pub section_y: [f64; 3],
    /// Section properties.
    pub section: Section,
}

/// A rigid body attached to a joint, its centre of mass offset from the joint.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigidBody {
    /// Joint index.
    pub joint: usize,
    /// Mass \[kg\].
    pub mass_kg: f64,
    /// Inertia tensor about the centre of mass, global axes [kg m^2].
    pub inertia_kg_m2: [[f64; 3]; 3],
    /// Centre of mass minus joint position \[m\].
    pub offset_m: [f64; 3],
}

/// An axisymmetric balanced rotor at a joint, spin held relative to the joint.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rotor {
    /// Joint index.
    pub joint: usize,
    /// Spin axis (normalised on validation).
    pub axis: [f64; 3],
    /// Mass \[kg\].
    pub mass_kg: f64,
    /// Spin inertia $I_S$ [kg m^2].
    pub spin_inertia_kg_m2: f64,
    /// Transverse inertia $I_T$ [kg m^2].
    pub transverse_inertia_kg_m2: f64,
    /// Spin rate $\Omega$ about `axis` [rad/s].
    pub spin_rad_s: f64,
}

/// A single-gimbal control moment gyro at a joint: its gimbal angle $\delta$ about the
/// gimbal axis $g$ (fixed in the joint) is an extra coordinate held by a servo of stiffness
/// $k_g$; the rotor spins at $\Omega$ about $s_0 \perp g$. Linearised equations as in the
/// finite-element assembly of the structures crate: mass $M_{\theta\theta} \mathrel{+}=
/// I_T(1 - s_0s_0^T) + I_Ss_0s_0^T + J_g gg^T$, $M_{\theta\delta} = (I_T + J_g)g$,
/// $M_{\delta\delta} = I_T + J_g$, $K_{\delta\delta} = k_g$, gyroscopic
/// $-I_S\Omega\[s_0\]_\times$ on $\theta$, $G_{\theta\delta} = I_S\Omega\,c$,
/// $G_{\delta\theta} = -I_S\Omega\,c^T$ with $c = g\times s_0$. The exact method takes an
/// undamped servo with $k_g > 0$ (damping would make $D(\omega)$ non-Hermitian).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cmg {
    /// Joint index.
    pub joint: usize,
    /// Gimbal axis $g$ (normalised on use).
    pub gimbal_axis: [f64; 3],
    /// Spin axis $s_0$ at zero gimbal angle (made orthogonal to $g$ and normalised on use).
    pub spin_axis: [f64; 3],
    /// Mass \[kg\].
    pub mass_kg: f64,
    /// Rotor spin inertia $I_S$ [kg m^2].
    pub spin_inertia_kg_m2: f64,
    /// Rotor transverse inertia $I_T$ [kg m^2].
    pub transverse_inertia_kg_m2: f64,
    /// Gimbal frame inertia about $g$, $J_g$ [kg m^2].
    pub gimbal_inertia_kg_m2: f64,
    /// Servo stiffness $k_g$ [N m/rad] (> 0).
    pub gimbal_stiffness_n_m_rad: f64,
    /// Rotor spin $\Omega$ [rad/s].
    pub spin_rad_s: f64,
}

impl Cmg {
    /// Unit $g$, unit $s_0 \perp g$ and $c = g \times s_0$.
    pub fn axes(&self) -> ([f64; 3], [f64; 3], [f64; 3]) {
        let gn = norm(&self.gimbal_axis);
        let g = self.gimbal_axis.map(|v| v / gn);
        let p = dot(&self.spin_axis, &g);
        let s = [
            self.spin_axis[0] - p * g[0],
            self.spin_axis[1] - p * g[1],
            self.spin_axis[2] - p * g[2],
        ];
        let sn = norm(&s);
        let s = s.map(|v| v / sn);
        (g, s, cross(&g, &s))
    }
}

/// Fixed degrees of freedom of one joint, in the order `ux uy uz rx ry rz` (global axes).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Support {
    /// Joint index.
    pub joint: usize,
    /// Which of the six global dofs are fixed.
    pub fixed: [bool; 6],
}

/// A frame of uniform members with lumped joint bodies and rotors.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Frame {
    /// Joints.
    pub joints: Vec<Joint>,
    /// Members.
    pub members: Vec<Member>,
    /// Rigid bodies.
    pub rigid_bodies: Vec<RigidBody>,
    /// Rotors.
    pub rotors: Vec<Rotor>,
    /// Control moment gyros.
    pub cmgs: Vec<Cmg>,
    /// Supports.
    pub supports: Vec<Support>,
}

pub(crate) fn norm(a: &[f64; 3]) -> f64 {
    (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt()
}

pub(crate) fn sub(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

pub(crate) fn cross(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

pub(crate) fn dot(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn finite3(field: &str, v: &[f64; 3]) -> Result<(), ExactError> {
    if v.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(invalid(field, "not finite"))
    }
}

fn positive(field: String, v: f64) -> Result<(), ExactError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(invalid(
            field,
            format!("must be > 0, got {}", gyrobeam_numerics::compact(v)),
        ))
    }
}

fn non_negative(field: String, v: f64) -> Result<(), ExactError> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(invalid(
            field,
            format!("must be >= 0, got {}", gyrobeam_numerics::compact(v)),
        ))
    }
}

impl Frame {
    /// Local axes (rows $x$, $y$, $z$) and length of member `i`.
    pub fn member_axes(&self, i: usize) -> Result<([[f64; 3]; 3], f64), ExactError> {
        let m = &self.members[i];
        let a = self.joints[m.from].position_m;
        let b = self.joints[m.to].position_m;
        let d = sub(&b, &a);
        let l = norm(&d);
        if !(l.is_finite() && l > 0.0) {
            return Err(invalid(format!("members[{i}]"), "zero length"));
        }
        let ex = [d[0] / l, d[1] / l, d[2] / l];
        let sy = m.section_y;
        let ny = norm(&sy);
        if !(ny.is_finite() && ny > 0.0) {
            return Err(invalid(format!("members[{i}].section_y"), "zero vector"));
        }
        let p = dot(&sy, &ex);
        let y = [sy[0] - p * ex[0], sy[1] - p * ex[1], sy[2] - p * ex[2]];
        let n = norm(&y);
        if n <= 1e-9 * ny {
            return Err(invalid(
                format!("members[{i}].section_y"),
                "parallel to the member axis",
            ));
        }
        let ey = [y[0] / n, y[1] / n, y[2] / n];
        let ez = cross(&ex, &ey);
        Ok(([ex, ey, ez], l))
    }

    /// Checks every field; errors name it (`members[2].section_y: parallel to the member axis`).
    pub fn validate(&self) -> Result<(), ExactError> {
        if self.joints.is_empty() {
            return Err(invalid("joints", "at least one joint is needed"));
        }
        let nj = self.joints.len();
        for (i, j) in self.joints.iter().enumerate() {
            finite3(&format!("joints[{i}].position_m"), &j.position_m)?;
        }
        let joint = |field: String, k: usize| {
            if k < nj {
                Ok(())
            } else {
                Err(invalid(field, format!("no joint {k}")))
            }
        };
        for (i, m) in self.members.iter().enumerate() {
            joint(format!("members[{i}].from"), m.from)?;
            joint(format!("members[{i}].to"), m.to)?;
            finite3(&format!("members[{i}].section_y"), &m.section_y)?;
            let s = &m.section;
            positive(format!("members[{i}].ea_n"), s.ea_n)?;
            positive(format!("members[{i}].ei_y_n_m2"), s.ei_y_n_m2)?;
            positive(format!("members[{i}].ei_z_n_m2"), s.ei_z_n_m2)?;
            positive(format!("members[{i}].gj_n_m2"), s.gj_n_m2)?;
            positive(
                format!("members[{i}].mass_per_length_kg_m"),
                s.mass_per_length_kg_m,
            )?;
            non_negative(
                format!("members[{i}].polar_inertia_per_length_kg_m"),
                s.polar_inertia_per_length_kg_m,
            )?;
            self.member_axes(i)?;
        }
        for (i, b) in self.rigid_bodies.iter().enumerate() {
            joint(format!("rigid_bodies[{i}].joint"), b.joint)?;
            non_negative(format!("rigid_bodies[{i}].mass_kg"), b.mass_kg)?;
            finite3(&format!("rigid_bodies[{i}].offset_m"), &b.offset_m)?;
            let t = &b.inertia_kg_m2;
            let field = format!("rigid_bodies[{i}].inertia_kg_m2");
            for r in 0..3 {
                finite3(&field, &t[r])?;
                for c in 0..3 {
                    if (t[r][c] - t[c][r]).abs() > 1e-12 * (t[r][c].abs() + t[c][r].abs()) {
                        return Err(invalid(field, "not symmetric"));
                    }
                }
            }
            // Positive semidefinite: principal minors of a 3x3 (Sylvester on the closure).
            let m1 = t[0][0];
            let m2 = t[0][0] * t[1][1] - t[0][1] * t[1][0];
            let m3 = t[0][0] * (t[1][1] * t[2][2] - t[1][2] * t[2][1])
                - t[0][1] * (t[1][0] * t[2][2] - t[1][2] * t[2][0])
                + t[0][2] * (t[1][0] * t[2][1] - t[1][1] * t[2][0]);
            let scale = t[0][0].abs() + t[1][1].abs() + t[2][2].abs();
            if m1 < 0.0
                || t[1][1] < 0.0
                || t[2][2] < 0.0
                || m2 < -1e-12 * scale * scale
                || m3 < -1e-12 * scale.powi(3)
            {
                return Err(invalid(field, "not positive semidefinite"));
            }
        }
        for (i, r) in self.rotors.iter().enumerate() {
            joint(format!("rotors[{i}].joint"), r.joint)?;
            finite3(&format!("rotors[{i}].axis"), &r.axis)?;
            if norm(&r.axis) == 0.0 {
                return Err(invalid(format!("rotors[{i}].axis"), "zero vector"));
            }
            non_negative(format!("rotors[{i}].mass_kg"), r.mass_kg)?;
            non_negative(
                format!("rotors[{i}].spin_inertia_kg_m2"),
                r.spin_inertia_kg_m2,
            )?;
            non_negative(
                format!("rotors[{i}].transverse_inertia_kg_m2"),
                r.transverse_inertia_kg_m2,
            )?;
            if !r.spin_rad_s.is_finite() {
                return Err(invalid(format!("rotors[{i}].spin_rad_s"), "not finite"));
            }
        }
        for (i, c) in self.cmgs.iter().enumerate() {
            joint(format!("cmgs[{i}].joint"), c.joint)?;
            finite3(&format!("cmgs[{i}].gimbal_axis"), &c.gimbal_axis)?;
            finite3(&format!("cmgs[{i}].spin_axis"), &c.spin_axis)?;
            let gn = norm(&c.gimbal_axis);
            if gn == 0.0 {
                return Err(invalid(format!("cmgs[{i}].gimbal_axis"), "zero vector"));
            }
            let sn = norm(&c.spin_axis);
            if sn == 0.0 {
                return Err(invalid(format!("cmgs[{i}].spin_axis"), "zero vector"));
            }
            if dot(&c.gimbal_axis, &c.spin_axis).abs() > 1e-6 * gn * sn {
                return Err(invalid(
                    format!("cmgs[{i}].spin_axis"),
                    "not normal to the gimbal axis",
                ));
            }
            non_negative(format!("cmgs[{i}].mass_kg"), c.mass_kg)?;
            non_negative(
                format!("cmgs[{i}].spin_inertia_kg_m2"),
                c.spin_inertia_kg_m2,
            )?;
            non_negative(
                format!("cmgs[{i}].transverse_inertia_kg_m2"),
                c.transverse_inertia_kg_m2,
            )?;
            non_negative(
                format!("cmgs[{i}].gimbal_inertia_kg_m2"),
                c.gimbal_inertia_kg_m2,
            )?;
            positive(
                format!("cmgs[{i}].gimbal_stiffness_n_m_rad"),
                c.gimbal_stiffness_n_m_rad,
            )?;
            if c.transverse_inertia_kg_m2 + c.gimbal_inertia_kg_m2 <= 0.0 {
                return Err(invalid(
                    format!("cmgs[{i}].gimbal_inertia_kg_m2"),
                    "the gimbal coordinate needs inertia (I_T + J_g > 0)",
                ));
            }
            if !c.spin_rad_s.is_finite() {
                return Err(invalid(format!("cmgs[{i}].spin_rad_s"), "not finite"));
            }
        }
        for (i, s) in self.supports.iter().enumerate() {
            joint(format!("supports[{i}].joint"), s.joint)?;
        }
        self.check_connected()
    }

    fn check_connected(&self) -> Result<(), ExactError> {
        let edges = self.members.iter().map(|m| (m.from, m.to));
        match gyrobeam_numerics::first_unconnected(self.joints.len(), edges) {
            Some(i) => Err(invalid(
                format!("joints[{i}]"),
                "not connected to joint 0 by members (the frame is in several pieces)",
            )),
            None => Ok(()),
        }
    }

    /// Total angular momentum of the rotors' and CMGs' relative spin,
    /// $h = \sum I_S\Omega\,a$ [kg m^2/s].
    pub fn rotor_momentum_kg_m2_s(&self) -> [f64; 3] {
        let mut h = [0.0; 3];
        for c in &self.cmgs {
            let (_, s, _) = c.axes();
            for k in 0..3 {
                h[k] += c.spin_inertia_kg_m2 * c.spin_rad_s * s[k];
            }
        }
        for r in &self.rotors {
            let n = norm(&r.axis);
            for k in 0..3 {
                h[k] += r.spin_inertia_kg_m2 * r.spin_rad_s * r.axis[k] / n;
            }
        }
        h
    }
}
