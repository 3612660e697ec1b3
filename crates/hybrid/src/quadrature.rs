//! The shared composite Gauss-Legendre rule of `gyrobeam-pde`.
pub use gyrobeam_pde::quadrature::rule;
