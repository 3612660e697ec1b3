//! The composite 8-point Gauss-Legendre rule of `gyrobeam_numerics`, under this crate's
//! historical name.
pub use gyrobeam_numerics::composite_rule as rule;
