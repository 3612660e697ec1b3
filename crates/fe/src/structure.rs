//! The frozen-rotor structural matrices common to both discretisations.
//!
//! With the rotor not spinning, in-plane bending ($u_1$) and torsion ($\psi$) decouple,
//! so a [`StructuralModel`] holds two symmetric pairs $(M, K)$ and the indices of the rotor
//! degrees of freedom through which the spin couples them (chapter 4, eq. 4.42):
//! the gyroscopic matrix is $G = I_S\Omega\,(e_\theta e_\psi^T - e_\psi e_\theta^T)$, see
//! [`crate::spinning`].

use nalgebra::{DMatrix, DVector};

/// Which discretisation produced a [`StructuralModel`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Discretisation {
    /// Hermite-cubic elements with consistent mass, rotor at $z = L$ ([`crate::consistent`]).
    Consistent {
        /// Number of elements.
        elements: usize,
    },
    /// The thesis' chapter-6 chain of rigid bodies ([`crate::lumped`]).
    Lumped {
        /// Number of bodies.
        bodies: usize,
    },
}

/// A symmetric mass/stiffness pair.
#[derive(Debug, Clone, PartialEq)]
pub struct MatrixPair {
    /// Mass matrix $M$ (kg, kg m, kg m^2 entries by degree of freedom).
    pub mass: DMatrix<f64>,
    /// Stiffness matrix $K$.
    pub stiffness: DMatrix<f64>,
}

/// Frozen-rotor matrices of one discretisation, plus the maps from the generalised
/// coordinates to physical quantities.
#[derive(Debug, Clone, PartialEq)]
pub struct StructuralModel {
    /// The continuum model discretised.
    pub model: gyrobeam_pde::Model,
    /// Which discretisation.
    pub discretisation: Discretisation,
    /// In-plane bending.
    pub bending: MatrixPair,
    /// Torsion.
    pub torsion: MatrixPair,
    /// Index of the rotor's bending rotation $\theta_2 = u_1'$ in the bending coordinates.
    pub tip_slope_dof: usize,
    /// Index of the rotor's twist $\psi$ in the torsion coordinates.
    pub tip_twist_dof: usize,
    /// Axial stations $z_k$ \[m\] where displacements are reported (nodes or body centres).
    pub stations_m: Vec<f64>,
    /// `displacement_map * q` gives $u_1$ \[m\] at the stations.
    pub displacement_map: DMatrix<f64>,
    /// `slope_map * q` gives $u_1'$ (or the body rotation $\beta_2$) \[rad\] at the stations.
    pub slope_map: DMatrix<f64>,
    /// `twist_map * q_t` gives $\psi$ \[rad\] at the stations.
    pub twist_map: DMatrix<f64>,
    /// Rigid bending translation ($u_1 = 1$ m everywhere) in bending coordinates.
    pub rigid_translation: DVector<f64>,
    /// Rigid bending rotation about $z = 0$ ($u_1 = z$, slope 1 rad) in bending coordinates.
    pub rigid_rotation: DVector<f64>,
    /// Rigid twist ($\psi = 1$ rad) in torsion coordinates.
    pub rigid_twist: DVector<f64>,
    /// `bending_projection * q_phys` is $M q$ for a physical bending state sampled at the
    /// stations, $q_{phys} = (u_1(z_1), u_1'(z_1), u_1(z_2), \dots)$: the mass matrix for
    /// the consistent model, $C^TM$ for the lumped one (where the body values need not
    /// satisfy the hinge constraints). Modal coordinates are $\eta = \phi^T M q$ (6.38).
    pub bending_projection: DMatrix<f64>,
    /// The same for torsion: $q_{phys} = (\psi(z_1), \psi'(z_1), \dots)$ when
    /// [`StructuralModel::torsion_slopes`] is set (consistent model), else $(\psi(z_k))$.
    pub torsion_projection: DMatrix<f64>,
    /// Whether torsion coordinates include $\psi'$ at each station.
    pub torsion_slopes: bool,
    /// Axial position of the rotor \[m\] ($L$ for the consistent model, the last body's
    /// centre for the lumped one).
    pub rotor_position_m: f64,
}

impl StructuralModel {
    /// Number of bending coordinates.
    pub fn bending_dofs(&self) -> usize {
        self.bending.mass.nrows()
    }

    /// Number of torsion coordinates.
    pub fn torsion_dofs(&self) -> usize {
        self.torsion.mass.nrows()
    }

    /// The bending coordinates that carry no mass, found from the model (never from the
    /// eigenvalues of $M$): the lumped chain's bodies have translational mass only, so
    /// without rotor transverse inertia ($I_T = 0$) its zig-zag rotation
    /// $\beta^k = (-1)^{k-1}$, $u^1 = 0$ (every body displacement zero by the hinge
    /// constraint 6.4) has no kinetic energy. `None` when $M$ is positive definite (the
    /// consistent model always, the lumped one with $I_T > 0$). [`crate::FrozenModes`]
    /// eliminates this direction exactly by static condensation.
    pub fn massless_bending(&self) -> Option<DVector<f64>> {
        match self.discretisation {
            Discretisation::Lumped { bodies }
                if self.model.rotor().transverse_inertia_kg_m2 == 0.0 =>
            {
                let mut z = DVector::zeros(bodies + 1);
                for k in 1..=bodies {
                    z[k] = if k % 2 == 1 { 1.0 } else { -1.0 };
                }
                Some(z)
            }
            _ => None,
        }
    }

    /// The bending coordinates with the massless direction condensed out: the columns
    /// span the motions $q = Tp + z\,s(p)$, $s(p) = -z^TKTp / z^TKz$, where $z$ is
    /// [`StructuralModel::massless_bending`] and $T$ the identity without the column of
    /// $z$'s largest entry; the identity when there is no massless direction. In this
    /// basis the mass matrix is positive definite and the condensed stiffness is exact for
    /// every motion in which the massless coordinate is in static equilibrium.
    pub fn bending_basis(&self) -> DMatrix<f64> {
        let n = self.bending_dofs();
        let Some(z) = self.massless_bending() else {
            return DMatrix::identity(n, n);
        };
        let j = z.iamax();
        let k = &self.bending.stiffness;
        let kz = k * &z;
        let kzz = z.dot(&kz);
        let mut b = DMatrix::zeros(n, n - 1);
        for (c, i) in (0..n).filter(|&i| i != j).enumerate() {
            // Column of T (unit vector e_i) plus z s(e_i), s(e_i) = -(z^T K e_i) / z^T K z.
            b[(i, c)] = 1.0;
            let s = -kz[i] / kzz;
            for r in 0..n {
                b[(r, c)] += z[r] * s;
            }
        }
        b
    }

    /// Total mass $m^T M m$ of the rigid translation \[kg\].
    pub fn total_mass_kg(&self) -> f64 {
        quad(&self.bending.mass, &self.rigid_translation)
    }

    /// Axial centre of mass \[m\] from the mass matrix.
    pub fn centre_of_mass_m(&self) -> f64 {
        let t = &self.rigid_translation;
        let r = &self.rigid_rotation;
        (t.transpose() * &self.bending.mass * r)[(0, 0)] / self.total_mass_kg()
    }

    /// System moments of inertia $(I_1, I_2, I_3)$ [kg m^2] about the centre of mass:
    /// $I_2$ is the bending rigid rotation $u_1 = z - z_c$ through the mass matrix (so the
    /// rotor contributes $I_T$), $I_1$ the same rigid rotation in the other plane, where
    /// the rotor contributes its spin inertia $I_S$ instead, and $I_3$ the rigid twist.
    ///
    /// # The thesis' printed values
    ///
    /// Section 6.2 prints 1262.8, 1263.1, 25.6 kg m^2 for the 15-body model; this gives
    /// 1354.92, 1355.21, 25.58. $I_3 = I_PL + I_T = 25.58$ agrees. For $I_{1,2}$ no reading
    /// of the 15-body model (bodies at $(i-1)\Delta z$, $(i-\tfrac12)\Delta z$ or $i\Delta z$,
    /// rotor at 9.333 m or 10 m, about the centre of mass, the beam's centre or $z = 0$)
    /// comes within 0.5 kg m^2 *while keeping the rotor's mass*. The one reading that
    /// reproduces both printed values to their digits drops the rotor's mass and adds the
    /// rotary inertia of each body as a solid $1\times1\times\tfrac23$ m block,
    /// $m_k(a^2 + \Delta z^2)/12 = 1.2037$ kg m^2: $I_2 = 1244.44 + 15(1.2037) + I_T = 1263.08$,
    /// $I_1 = 1262.50 + I_S = 1262.79$. That is exactly the solid continuum beam about its own
    /// centre, $m(L^2 + a^2)/12 = 1262.5$, plus the rotor's own inertia; the rotor's offset
    /// $M_R d^2$ (about 106 kg m^2 with the rotor 4.5 m from the centre of mass) is omitted,
    /// whatever the position. The thesis' text, however, zeroes the bodies' rotary
    /// inertia ("in order to eliminate rotary inertia effects") and lumps the rotor's mass on
    /// body $n$, and its Table 6.1 frequencies (which we reproduce to 0.05 %) need both, so
    /// the printed inertias describe the solid beam, not the model, and the model is kept.
    pub fn system_inertia_kg_m2(&self) -> [f64; 3] {
        let zc = self.centre_of_mass_m();
        let r = &self.rigid_rotation - &self.rigid_translation * zc;
        let i2 = quad(&self.bending.mass, &r);
        let rotor = &self.model.rotor();
        let i1 = i2 - rotor.transverse_inertia_kg_m2 + rotor.spin_inertia_kg_m2;
        let i3 = quad(&self.torsion.mass, &self.rigid_twist);
        [i1, i2, i3]
    }
}

/// $v^T A v$.
pub(crate) fn quad(a: &DMatrix<f64>, v: &DVector<f64>) -> f64 {
    (v.transpose() * a * v)[(0, 0)]
}
