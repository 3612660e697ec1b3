//! The thesis' lumped model (chapter 6, section 6.2): $n$ equal rigid bodies joined by
//! massless elastic beams.
//!
//! Body $k = 1..n$ has mass $mL/n$ and polar inertia $I_P L/n$ (10 kg and 1.6667 kg m^2
//! for the thesis' $n = 15$), its centre at $z_k = (k - 1)\Delta z$, $\Delta z = L/n$;
//! its other inertias are zero. The rotor's mass and inertias sit on body $n$, at
//! $z = L - \Delta z$ (9.333 m in the thesis instead of 10 m).
//!
//! ## Bending
//! Each body has $u_1^k$ and $\beta_2^k$. The hinge (compatibility) constraints (6.2-6.4)
//! $u^{k+1} = u^k + \tfrac{\Delta z}{2}(\beta^k + \beta^{k+1})$ leave the coordinates
//! $q' = (u^1, \beta^1, \dots, \beta^n)$ and $q = C q'$ (6.6); the mass is
//! $M' = C^T M C$ (6.8) with $M = \mathrm{diag}(m_k; J_2^k)$, $J_2^k = 0$ except $I_T$ on
//! body $n$. The stiffness is assembled from Hermite beam elements of length $\Delta z$
//! between body centres, $K' = (C'C)^T K (C'C)$ (6.14-6.17), [`element_stiffness`].
//!
//! The finite-difference route (6.18-6.23) gives the same matrix, [`finite_difference_stiffness`].
//! The thesis prints the scale factor $EI/(\Delta z)^2$ in (6.21) and (6.23); the strain energy
//! it approximates, $\tfrac12\int EI(\beta')^2 dz \approx \tfrac12\sum EI\,
//! \big((\beta^{k+1} - \beta^k)/\Delta z\big)^2 \Delta z$, has the scale $EI/\Delta z$
//! (N m, an energy per rad^2). Independently, a Hermite element whose end values satisfy the
//! hinge constraint has $d = (w_2 - w_1)/h = (\theta_1 + \theta_2)/2$, and its energy
//! $\tfrac{2EI}{h}\big[\theta_1^2 + \theta_1\theta_2 + \theta_2^2 -
//! 3d(\theta_1 + \theta_2) + 3d^2\big]$ collapses to $\tfrac12\tfrac{EI}{h}(\theta_2 - \theta_1)^2$: again
//! $EI/\Delta z$. The same holds for torsion, (6.31) and (6.33): $GJ/\Delta z$.
//!
//! ## The highest bending mode (Table 6.1: 723.839 Hz, here 722.33 Hz)
//!
//! All other Table 6.1 frequencies agree to 0.05 %, the highest bending mode is 0.21 %
//! low. It is the zig-zag mode of the chain (alternating body displacements, $\beta$ from
//! 6.4 at body 1 to 0.34 at the rotor): 93 % of its kinetic energy is body translation
//! spread along the beam, 6.8 % the rotor's $I_T$ rotation and 2.3 % the rotor's mass, so
//! by Rayleigh's quotient $\partial\ln f/\partial\ln I_T = -0.034$ and
//! $\partial\ln f/\partial\ln M_R = -0.012$ (measured: $I_T$ 1 % lower raises it 0.034 %). It
//! is not governed by $I_T$ alone: matching 723.839 Hz through $I_T$ needs $I_T = 0.5482$
//! (-5.8 %), which moves mode 13 to 236.93 Hz against the printed 236.365 (ours 236.396),
//! and through $M_R$ needs about -18 %, which moves the low modes; a global $EI$ or mass
//! change shifts every mode alike. The exact cylinder value $I_T = m(3r^2 + h^2)/12 =
//! 0.58178$ ($r = 1/3$ m, $h = 1$ m, also giving $I_S = mr^2/2 = 0.29089$) moves it by
//! 0.0001 %. We found no parameter reading that explains the difference; it is the mode
//! most sensitive to how the chain's end is modelled and to rounding in the eigen-solve.
//!
//! ## Torsion
//! $M' = \mathrm{diag}(I_3^k)$ (6.28) with $I_T$ added on body $n$, and
//! $K' = (GJ/\Delta z)\,\mathrm{tridiag}(-1, 2, -1)$ with 1 in the corners (6.33, corrected).

use nalgebra::{DMatrix, DVector};

use gyrobeam_numerics::scatter_elements;

use crate::structure::{Discretisation, MatrixPair, StructuralModel};
use crate::FeError;
use gyrobeam_numerics::bending_stiffness;

/// The compatibility matrix $C$ of eq. (6.5)-(6.6): $q = Cq'$ with the physical coordinates
/// interleaved as $q = (u^1, \beta^1, u^2, \beta^2, \dots)$ and
/// $q' = (u^1, \beta^1, \dots, \beta^n)$.
pub fn compatibility_matrix(bodies: usize, dz_m: f64) -> DMatrix<f64> {
    let n = bodies;
    let mut c = DMatrix::zeros(2 * n, n + 1);
    // u^1 = q'_0; u^{k+1} = u^k + dz/2 (beta^k + beta^{k+1}).
    let mut u_row = DVector::<f64>::zeros(n + 1);
    u_row[0] = 1.0;
    for k in 0..n {
        if k > 0 {
            u_row[k] += 0.5 * dz_m;
            u_row[k + 1] += 0.5 * dz_m;
        }
        c.row_mut(2 * k).copy_from(&u_row.transpose());
        c[(2 * k + 1, k + 1)] = 1.0;
    }
    c
}

/// The element-assembly stiffness $K' = (C'C)^T K (C'C)$ (6.14-6.17) in $q'$.
pub fn element_stiffness(bodies: usize, dz_m: f64, ei_n_m2: f64) -> DMatrix<f64> {
    let n = bodies;
    let c = compatibility_matrix(n, dz_m);
    let ne = n.saturating_sub(1);
    // C': element e's end values (u^e, beta^e, u^{e+1}, beta^{e+1}).
    let mut cp = DMatrix::zeros(4 * ne, 2 * n);
    let mut k = DMatrix::zeros(4 * ne, 4 * ne);
    let ke = bending_stiffness(ei_n_m2, dz_m);
    for e in 0..ne {
        for i in 0..4 {
            cp[(4 * e + i, 2 * e + i)] = 1.0;
        }
    }
    // Unassembled: element e alone in its own 4x4 block (the assembly is C'C).
    scatter_elements(
        ne,
        &ke,
        |e| [4 * e, 4 * e + 1, 4 * e + 2, 4 * e + 3],
        |p, q, v| k[(p, q)] += v,
    );
    let t = cp * c;
    t.transpose() * k * t
}

/// The finite-difference stiffness of eqs. (6.18)-(6.23) in $q'$, with the derived scale
/// factor $EI/\Delta z$ (see the module docs): a zero first row and column ($u^1$ does not
/// strain the beam) and $\frac{EI}{\Delta z}\mathrm{tridiag}(-1, 2, -1)$ on the rotations.
pub fn finite_difference_stiffness(bodies: usize, dz_m: f64, ei_n_m2: f64) -> DMatrix<f64> {
    let mut k = DMatrix::zeros(bodies + 1, bodies + 1);
    let c = ei_n_m2 / dz_m;
    for i in 1..bodies {
        k[(i, i)] += c;
        k[(i + 1, i + 1)] += c;
        k[(i, i + 1)] -= c;
        k[(i + 1, i)] -= c;
    }
    k
}

/// The smallest rotor transverse inertia, relative to $mL^3$, that the lumped chain
/// resolves: its tip rotation carries $I_T$ alone, and the Cholesky pivot of that direction
/// is $I_T$ plus rounding of order $\epsilon\, mL^3$. Measured on the thesis model with 15
/// bodies against the exactly condensed $I_T = 0$ chain, where the elastic frequencies move
/// by $O(I_T)$: at $I_T/(mL^3) = 6.7\times10^{-9}$ they follow that first-order law to
/// $10^{-9}$, at $6.7\times10^{-11}$ mode 1 is off by $1.4\times10^{-7}$ and at
/// $6.7\times10^{-13}$ by 0.3 %.
pub const MIN_ROTOR_TILT_RATIO: f64 = 1e-9;

/// The rotor's tilt inertia in the domain of the lumped chain: zero (condensed exactly,
/// [`StructuralModel::massless_bending`]) or at least [`MIN_ROTOR_TILT_RATIO`] $mL^3$; zero
/// only with no spin inertia either (an axisymmetric rotor has $I_T \ge I_S/2$, and a
/// gyroscopic moment on a massless rotation has no static condensation).
fn check_rotor_tilt(model: &gyrobeam_pde::Model) -> Result<(), FeError> {
    let b = model.beam();
    let r = model.rotor();
    let it = r.transverse_inertia_kg_m2;
    let scale = b.mass_per_length_kg_m * b.length_m.powi(3);
    if it == 0.0 && r.spin_inertia_kg_m2 > 0.0 {
        return Err(FeError::InvalidArgument {
            name: "rotor.transverse_inertia_kg_m2 (0 with rotor.spin_inertia_kg_m2 > 0)",
            value: it,
            requirement: "> 0 in the lumped model (an axisymmetric rotor has I_T >= I_S/2)",
        });
    }
    if it > 0.0 && it < MIN_ROTOR_TILT_RATIO * scale {
        return Err(FeError::RotorTiltUnresolved {
            transverse_inertia_kg_m2: it,
            ratio: it / scale,
            limit: MIN_ROTOR_TILT_RATIO,
        });
    }
    Ok(())
}

/// The fewest rigid bodies of a lumped model: one pair of bodies and its hinge spring.
pub const MIN_BODIES: usize = 2;

/// The most rigid bodies the command line (`--bodies`) and the Python package accept.
pub const MAX_BODIES: usize = 100;

/// Builds the lumped model with `bodies >= 2` bodies.
pub fn lumped_model(
    model: &gyrobeam_pde::Model,
    bodies: usize,
) -> Result<StructuralModel, FeError> {
    if bodies < 2 {
        return Err(FeError::InvalidArgument {
            name: "bodies",
            value: bodies as f64,
            requirement: ">= 2",
        });
    }
    let b = &model.beam();
    let r = &model.rotor();
    check_rotor_tilt(model)?;
    let n = bodies;
    let dz = b.length_m / n as f64;
    let c = compatibility_matrix(n, dz);
    let mut m = DMatrix::zeros(2 * n, 2 * n);
    for k in 0..n {
        m[(2 * k, 2 * k)] = b.mass_per_length_kg_m * dz;
    }
    m[(2 * n - 2, 2 * n - 2)] += r.mass_kg;
    m[(2 * n - 1, 2 * n - 1)] += r.transverse_inertia_kg_m2;
    let mb = c.transpose() * &m * &c;
    let kb = element_stiffness(n, dz, b.ei_in_plane_n_m2);
    let mut mt = DMatrix::zeros(n, n);
    for k in 0..n {
        mt[(k, k)] = b.polar_inertia_per_length_kg_m * dz;
    }
    mt[(n - 1, n - 1)] += r.transverse_inertia_kg_m2;
    let kt = finite_difference_stiffness(n, dz, b.gj_n_m2)
        .view((1, 1), (n, n))
        .into_owned();
    let stations: Vec<f64> = (0..n).map(|k| k as f64 * dz).collect();
    let mut disp = DMatrix::zeros(n, n + 1);
    let mut slope = DMatrix::zeros(n, n + 1);
    for k in 0..n {
        disp.row_mut(k).copy_from(&c.row(2 * k));
        slope.row_mut(k).copy_from(&c.row(2 * k + 1));
    }
    let mut translation = DVector::zeros(n + 1);
    translation[0] = 1.0;
    let mut rotation = DVector::from_element(n + 1, 1.0);
    rotation[0] = stations[0];
    Ok(StructuralModel {
        model: *model,
        discretisation: Discretisation::Lumped { bodies: n },
        bending_projection: c.transpose() * &m,
        torsion_projection: mt.clone(),
        torsion_slopes: false,
        bending: MatrixPair {
            mass: mb,
            stiffness: kb,
        },
        torsion: MatrixPair {
            mass: mt,
            stiffness: kt,
        },
        tip_slope_dof: n,
        tip_twist_dof: n - 1,
        displacement_map: disp,
        slope_map: slope,
        twist_map: DMatrix::identity(n, n),
        stations_m: stations,
        rigid_translation: translation,
        rigid_rotation: rotation,
        rigid_twist: DVector::from_element(n, 1.0),
        rotor_position_m: (n - 1) as f64 * dz,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn element_assembly_equals_finite_differences_as_the_thesis_states() {
        // Thesis, text after eq. (6.23): K' of (6.17) has a zero first row and column and
        // equals K_1 of (6.23); here with the derived scale EI/dz.
        for n in [2, 3, 15, 40] {
            let dz = 10.0 / n as f64;
            let a = element_stiffness(n, dz, 11820.0);
            let f = finite_difference_stiffness(n, dz, 11820.0);
            let scale = 11820.0 / dz;
            assert!((&a - &f).amax() < 1e-11 * scale, "n = {n}");
            assert!(a.row(0).amax() < 1e-11 * scale);
        }
    }

    #[test]
    fn compatibility_satisfies_the_hinge_constraint() {
        let (n, dz) = (5, 0.4);
        let c = compatibility_matrix(n, dz);
        let qp = DVector::from_vec(vec![0.3, -0.1, 0.2, 0.05, -0.4, 0.7]);
        let q = &c * &qp;
        for k in 0..n - 1 {
            // eq. (6.4): u_k + dz/2 beta_k = u_{k+1} - dz/2 beta_{k+1}
            let lhs = q[2 * k] + 0.5 * dz * q[2 * k + 1];
            let rhs = q[2 * k + 2] - 0.5 * dz * q[2 * k + 3];
            assert!((lhs - rhs).abs() < 1e-15);
        }
    }

    fn with_tilt(it: f64) -> gyrobeam_pde::Model {
        gyrobeam_pde::Model::thesis()
            .with_rotor(gyrobeam_pde::Rotor {
                mass_kg: 5.236,
                spin_inertia_kg_m2: 0.0,
                transverse_inertia_kg_m2: it,
            })
            .unwrap()
    }

    #[test]
    fn the_condensed_chain_without_tilt_inertia_is_the_limit_of_small_tilt_inertia() {
        // Second method: the regular (uncondensed) chain with I_T = eps and 2 eps. Its
        // elastic frequencies approach the condensed I_T = 0 chain at first order in eps
        // (Rayleigh: d omega^2 / d I_T is finite), so f(2 eps) - f0 = 2 (f(eps) - f0) to
        // O(eps^2); the extra tilt mode of the regular chain runs off to infinity.
        let f = |it: f64| {
            let s = lumped_model(&with_tilt(it), 15).unwrap();
            crate::FrozenModes::new(&s)
                .unwrap()
                .bending
                .elastic_frequencies_hz()
        };
        let f0 = f(0.0);
        assert_eq!(
            f0.len(),
            13,
            "15 bodies: 16 coordinates, 2 rigid, 1 massless"
        );
        let (f1, f2) = (f(1e-4), f(2e-4));
        assert_eq!(f1.len(), 14);
        for j in 0..13 {
            let (d1, d2) = (f1[j] - f0[j], f2[j] - f0[j]);
            assert!(
                d2 < 0.0 && (d2 - 2.0 * d1).abs() < 0.02 * d2.abs(),
                "mode {j}"
            );
        }
        assert!(f1[13] > 40.0 * f0[12], "the tilt mode leaves the spectrum");
    }

    #[test]
    fn the_condensed_modes_are_mass_orthonormal_and_momentum_free() {
        let s = lumped_model(&with_tilt(0.0), 15).unwrap();
        let fm = crate::FrozenModes::new(&s).unwrap();
        let phi = &fm.bending.shapes;
        assert_eq!(phi.shape(), (16, 15));
        let gram = phi.transpose() * &s.bending.mass * phi;
        assert!((gram - DMatrix::identity(15, 15)).amax() < 1e-9);
        assert!(fm.mode_shape_constraint_residual(&s) < 1e-9);
        // The massless coordinate is in static equilibrium in every mode: z^T K phi = 0.
        let z = s.massless_bending().unwrap();
        let kz = &s.bending.stiffness * &z;
        let scale = s.bending.stiffness.amax() * phi.amax();
        assert!((kz.transpose() * phi).amax() < 1e-10 * scale);
    }

    #[test]
    fn an_unresolvable_tilt_inertia_is_refused_naming_both_fields() {
        let e = lumped_model(&with_tilt(1e-12), 15).unwrap_err().to_string();
        assert!(e.contains("rotor.transverse_inertia_kg_m2"), "{e}");
        assert!(e.contains("beam.mass_per_length_kg_m"), "{e}");
        let spinning = gyrobeam_pde::Model::thesis()
            .with_rotor(gyrobeam_pde::Rotor {
                mass_kg: 0.0,
                spin_inertia_kg_m2: 0.3,
                transverse_inertia_kg_m2: 0.0,
            })
            .unwrap();
        let e = lumped_model(&spinning, 15).unwrap_err().to_string();
        assert!(e.contains("rotor.transverse_inertia_kg_m2"), "{e}");
    }

    #[test]
    fn rigid_rotation_is_strain_free_and_moves_bodies_by_z() {
        let s = lumped_model(&gyrobeam_pde::Model::thesis(), 15).unwrap();
        assert!((&s.bending.stiffness * &s.rigid_rotation).norm() < 1e-9);
        let u = &s.displacement_map * &s.rigid_rotation;
        for (k, z) in s.stations_m.iter().enumerate() {
            assert!((u[k] - z).abs() < 1e-12);
        }
        assert!((s.rotor_position_m - 28.0 / 3.0).abs() < 1e-12);
    }
}
