//! The factorisation of one evaluation, dense or by node blocks.

use num_complex::Complex64 as C64;

use crate::block_ldlh::BlockLdl;
use crate::ldlh::{HermitianLdl, Inertia};

/// The factorisation of one evaluation's $T^HD(\omega)T$.
#[derive(Debug, Clone)]
pub enum DynamicFactor {
    /// [`super::Factorisation::Dense`].
    Dense(HermitianLdl),
    /// [`super::Factorisation::Sparse`].
    Sparse(BlockLdl),
}

impl DynamicFactor {
    /// Order of the factorised matrix.
    pub fn order(&self) -> usize {
        match self {
            DynamicFactor::Dense(f) => f.order(),
            DynamicFactor::Sparse(f) => f.order(),
        }
    }

    /// Its inertia.
    pub fn inertia(&self) -> Inertia {
        match self {
            DynamicFactor::Dense(f) => f.inertia(),
            DynamicFactor::Sparse(f) => f.inertia(),
        }
    }

    /// $\ln|\det|$.
    pub fn ln_abs_det(&self) -> f64 {
        match self {
            DynamicFactor::Dense(f) => f.ln_abs_det(),
            DynamicFactor::Sparse(f) => f.ln_abs_det(),
        }
    }

    /// Solves in place.
    pub fn solve(&self, b: &mut [C64]) {
        match self {
            DynamicFactor::Dense(f) => f.solve(b),
            DynamicFactor::Sparse(f) => f.solve(b),
        }
    }
}
