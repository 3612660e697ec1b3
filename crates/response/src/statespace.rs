//! State-space export $\dot x = Ax + Bu$, $y = Cx + Du$ for control design.
//!
//! States $x = (a, \dot a, \eta, \dot\eta)$: the physical rigid amplitudes $a = T\rho$
//! (labelled `rigid.<label>`), their rates (`rigid.<label>.rate`), and the kept elastic
//! modal coordinates (`mode<j>.q`, `mode<j>.v`, unit modal mass).
//!
//! # Convention (stated once)
//!
//! $q = R_ga + \Phi\eta$, with $R_g$ the system's rigid motions in physical units
//! ([`crate::LinearGyroscopicSystem::rigid_motions`]) and $R = R_gT$ the M-orthonormal basis
//! of [`crate::modal`]. For a free structure $R_g$ holds the unit translations and the unit
//! small rotations about the centre of mass, so $a = (x_{cm}, y_{cm}, z_{cm}, \theta_x,
//! \theta_y, \theta_z)$ \[m, rad\] are the coordinates of the Tisserand frame of eq. 4.54,
//! $a = (R_g^TMR_g)^{-1}R_g^TMq$ (the elastic part $\Phi\eta$ has none, eq. 4.52); the beam
//! model's are `translation_x`, `rotation_y`, `rotation_z` about its centre of mass. With
//! $R^TMR = 1$, $TT^T = (R_g^TMR_g)^{-1}$, and from [`crate::modal`] with $\rho = T^{-1}a$
//! ($\mathcal B = D + \sum_r\Omega_rG_r$ in the modal damping's form):
//! $\ddot a = (R_g^TMR_g)^{-1}R_g^T(f - \mathcal BR_g\dot a - \mathcal B\Phi\dot\eta)$,
//! i.e. $-TB_{RR}T^{-1}\dot a - TB_{Re}\dot\eta + TR^Tf$;
//! $\ddot\eta = -B_{eR}T^{-1}\dot a - B_{ee}\dot\eta - \Lambda\eta + \Phi^Tf$;
//! $y = c^TR_ga + c^T\Phi\eta$ (+ the static residual of the modes not kept in $D$). For a
//! free structure $R_g^TMR_g = \mathrm{diag}(m1, I_c)$ (total mass, inertia about the
//! centre of mass, rotors included), so a force $F$ at $x$ enters as $F/m$ on the
//! centre-of-mass rates and $I_c^{-1}((x - x_c)\times F)$ on the angle rates, a torque
//! $\tau$ as $I_c^{-1}\tau$, and the wheels' momentum $h = \sum_rI_{S,r}\Omega_ra_r$ gives
//! the rigid block $I_c\ddot\theta - h\times\dot\theta = \tau$ (the assembly's
//! $G_r = -I_S\[a\]_\times$; eq. 4.54 without damping).
//!
//! Inputs are real load patterns: a rotating load's two components are exported as
//! `NAME.radial_force.u` and `.v` (unit loads along $u$ and $v$ of
//! [`crate::system::plane_basis`]).

use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

use crate::frf::input_load;
use crate::modal::ModalModel;
use crate::ResponseError;

/// A labelled state-space model.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct StateSpace {
    /// Rotor speeds \[rad/s\].
    pub spins_rad_s: Vec<f64>,
    /// State labels.
    pub states: Vec<String>,
    /// Input labels.
    pub inputs: Vec<String>,
    /// Output labels.
    pub outputs: Vec<String>,
    /// $A$, row-major.
    pub a: Vec<Vec<f64>>,
    /// $B$.
    pub b: Vec<Vec<f64>>,
    /// $C$.
    pub c: Vec<Vec<f64>>,
    /// $D$.
    pub d: Vec<Vec<f64>>,
    /// Per elastic mode: frequency \[Hz\], $|\phi^Tf_j|$ per input (controllability) and
    /// $|c_i^T\phi|$ per output (observability), and the gyroscopic coupling
    /// $\sum_r|\Omega_r|\,\|\hat G_{r,k\cdot}\|/\omega_k$.
    pub modes: Vec<ModeRanking>,
}

/// Modal controllability, observability and gyroscopic coupling of one elastic mode.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ModeRanking {
    /// Mode number (1-based elastic).
    pub mode: usize,
    /// Frozen frequency \[Hz\].
    pub frequency_hz: f64,
    /// Per input.
    pub controllability: Vec<f64>,
    /// Per output.
    pub observability: Vec<f64>,
    /// Dimensionless coupling.
    pub gyroscopic_coupling: f64,
}

fn rows(m: &DMatrix<f64>) -> Vec<Vec<f64>> {
    (0..m.nrows())
        .map(|i| m.row(i).iter().copied().collect())
        .collect()
}

/// Builds the state-space model of `modal` at `spins_rad_s` for named inputs and outputs;
/// `static_correction` puts the static residual of the modes not kept in $D$.
pub fn state_space(
    modal: &ModalModel,
    spins_rad_s: &[f64],
    inputs: &[String],
    outputs: &[String],
    static_correction: bool,
) -> Result<StateSpace, ResponseError> {
    let sys = &modal.system;
    let (nr, ne) = (modal.rigid(), modal.elastic());
    let n = 2 * nr + 2 * ne;
    let t = &modal.rigid_scale;
    let tinv = t.clone().try_inverse().ok_or(ResponseError::SingularMass)?;
    let bv = modal.velocity_matrix(spins_rad_s);
    let brr = bv.view((0, 0), (nr, nr)).into_owned();
    let bre = bv.view((0, nr), (nr, ne)).into_owned();
    let ber = bv.view((nr, 0), (ne, nr)).into_owned();
    let bee = bv.view((nr, nr), (ne, ne)).into_owned();
    let mut a = DMatrix::zeros(n, n);
    a.view_mut((0, nr), (nr, nr)).fill_with_identity();
    a.view_mut((nr, nr), (nr, nr))
        .copy_from(&(-(t * &brr * &tinv)));
    a.view_mut((nr, 2 * nr + ne), (nr, ne))
        .copy_from(&(-(t * &bre)));
    a.view_mut((2 * nr, 2 * nr + ne), (ne, ne))
        .fill_with_identity();
    a.view_mut((2 * nr + ne, nr), (ne, nr))
        .copy_from(&(-(&ber * &tinv)));
    for j in 0..ne {
        a[(2 * nr + ne + j, 2 * nr + j)] = -modal.eigenvalues[j];
    }
    a.view_mut((2 * nr + ne, 2 * nr + ne), (ne, ne))
        .copy_from(&(-bee));
    // Inputs: real patterns.
    let mut labels = Vec::new();
    let mut loads: Vec<DVector<f64>> = Vec::new();
    for name in inputs {
        let f = input_load(sys, "inputs", name, spins_rad_s)?;
        let im = f.map(|z: Complex64| z.im);
        if im.amax() > 0.0 {
            labels.push(format!("{name}.u"));
            loads.push(f.map(|z| z.re));
            labels.push(format!("{name}.v"));
            // f = u - i s v: the v pattern is -im / s; export +v.
            let s = if spins_rad_s.iter().any(|w| *w < 0.0) {
                -1.0
            } else {
                1.0
            };
            loads.push(-im / s);
        } else {
            labels.push(name.clone());
            loads.push(f.map(|z| z.re));
        }
    }
    let mut b = DMatrix::zeros(n, loads.len());
    let basis = modal.basis();
    for (j, f) in loads.iter().enumerate() {
        let m = basis.transpose() * f;
        let br = t * m.rows(0, nr);
        b.view_mut((nr, j), (nr, 1)).copy_from(&br);
        b.view_mut((2 * nr + ne, j), (ne, 1))
            .copy_from(&m.rows(nr, ne));
    }
    let out_rows: Vec<DVector<f64>> = outputs
        .iter()
        .map(|o| sys.output("outputs", o).map(|x| x.row))
        .collect::<Result<_, _>>()?;
    let mut c = DMatrix::zeros(out_rows.len(), n);
    let mut d = DMatrix::zeros(out_rows.len(), loads.len());
    for (i, row) in out_rows.iter().enumerate() {
        let cm = basis.transpose() * row;
        let cr = tinv.transpose() * cm.rows(0, nr);
        c.view_mut((i, 0), (1, nr)).copy_from(&cr.transpose());
        c.view_mut((i, 2 * nr), (1, ne))
            .copy_from(&cm.rows(nr, ne).transpose());
        if static_correction {
            for (j, f) in loads.iter().enumerate() {
                if let Some(r) = modal.residual_response(&f.map(|x| Complex64::new(x, 0.0))) {
                    d[(i, j)] = row.iter().zip(r.iter()).map(|(a, b)| a * b.re).sum();
                }
            }
        }
    }
    let mut states: Vec<String> = sys
        .rigid_labels()
        .iter()
        .map(|l| format!("rigid.{l}"))
        .collect();
    states.extend(sys.rigid_labels().iter().map(|l| format!("rigid.{l}.rate")));
    states.extend((1..=ne).map(|j| format!("mode{j}.q")));
    states.extend((1..=ne).map(|j| format!("mode{j}.v")));
    let modes = (0..ne)
        .map(|k| {
            let phi = modal.shapes.column(k);
            let mut g = 0.0;
            for (gr, &w) in modal.gyroscopic.iter().zip(spins_rad_s) {
                g += w.abs() * gr.row(nr + k).norm();
            }
            let om = modal.eigenvalues[k].max(0.0).sqrt();
            ModeRanking {
                mode: k + 1,
                frequency_hz: om / std::f64::consts::TAU,
                controllability: loads.iter().map(|f| phi.dot(f).abs()).collect(),
                observability: out_rows.iter().map(|c| phi.dot(c).abs()).collect(),
                gyroscopic_coupling: if om > 0.0 { g / om } else { f64::INFINITY },
            }
        })
        .collect();
    Ok(StateSpace {
        spins_rad_s: spins_rad_s.to_vec(),
        states,
        inputs: labels,
        outputs: outputs.to_vec(),
        a: rows(&a),
        b: rows(&b),
        c: rows(&c),
        d: rows(&d),
        modes,
    })
}

impl StateSpace {
    /// The four matrices as nalgebra matrices.
    pub fn matrices(&self) -> [DMatrix<f64>; 4] {
        let to = |v: &Vec<Vec<f64>>, cols: usize| DMatrix::from_fn(v.len(), cols, |i, j| v[i][j]);
        let (n, m, p) = (self.states.len(), self.inputs.len(), self.outputs.len());
        let _ = p;
        [
            to(&self.a, n),
            to(&self.b, m),
            to(&self.c, n),
            to(&self.d, m),
        ]
    }

    /// $C(i\omega - A)^{-1}B + D$ at `frequency_hz` (output `i`, input `j` entries).
    pub fn transfer(&self, frequency_hz: f64) -> Option<DMatrix<Complex64>> {
        let [a, b, c, d] = self.matrices();
        let n = a.nrows();
        let s = Complex64::new(0.0, frequency_hz * std::f64::consts::TAU);
        let z = DMatrix::<Complex64>::identity(n, n) * s - a.map(|x| Complex64::new(x, 0.0));
        let x = z.lu().solve(&b.map(|x| Complex64::new(x, 0.0)))?;
        Some(c.map(|x| Complex64::new(x, 0.0)) * x + d.map(|x| Complex64::new(x, 0.0)))
    }

    /// Writes `A`, `B`, `C`, `D` and the labels (`states`, `inputs`, `outputs`) as a NumPy
    /// `.npz` archive.
    pub fn write_npz(&self, path: &str) -> Result<(), ResponseError> {
        let [a, b, c, d] = self.matrices();
        let mut z = crate::npz::NpzWriter::default();
        z.add_f64("A", &a);
        z.add_f64("B", &b);
        z.add_f64("C", &c);
        z.add_f64("D", &d);
        z.add_strings("states", &self.states);
        z.add_strings("inputs", &self.inputs);
        z.add_strings("outputs", &self.outputs);
        std::fs::write(path, z.finish()).map_err(|e| ResponseError::Io {
            path: path.to_string(),
            message: e.to_string(),
        })
    }
}
