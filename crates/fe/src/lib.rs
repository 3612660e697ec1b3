//! # gyrobeam-fe: finite-element models of Canavin (1976), chapters 4 and 6
//!
//! * [`lumped`]: the thesis' chain of rigid bodies joined by massless beams (section 6.2),
//!   with its compatibility matrices and both stiffness constructions.
//! * [`consistent`]: Hermite-cubic elements with consistent mass, rotor at $z = L$, which
//!   converge to the closed form of `gyrobeam_pde`.
//! * [`frozen`]: frozen-rotor real modes, rigid modes, system inertia.
//! * [`spinning`]: the spinning eigenproblem on the frozen modes (full or truncated),
//!   complex modes and whirl; [`full`]: the same in physical coordinates, banded.
//! * [`out_of_plane`]: out-of-plane bending with tip mass and tip inertia under the
//!   spin-acceleration moment (section 5.3), integrated in time.
//! * [`coupling`]: gyroscopic coupling ranking and grouping of the frozen modes;
//!   [`truncation`]: the truncation error study built on it.
//! * [`campbell()`]: the Campbell diagram of a discretisation, in the closed form's report
//!   type; [`validation`]: FE frequencies (ours or read from a file) against the closed form.
//! * Every mode type implements [`gyrobeam_pde::NaturalMode`].
//!
//! Conventions are those of `gyrobeam_pde`: $u_1$ along the rotor axis $\hat b_1$, spin
//! $\Omega > 0$ right-handed about $+\hat b_1$, $e^{+i\omega t}$, mode 1 the nutation branch.
#![warn(missing_docs)]
#![deny(clippy::float_cmp)]
// Index loops mirror the matrix formulas (band offsets, element maps).
#![allow(clippy::needless_range_loop)]

pub mod campbell;
pub mod consistent;
pub mod convergence;
pub mod coupling;
mod error;
pub mod experiment;
mod experiment_options;
pub mod frozen;
pub mod full;
pub mod integrate;
pub mod lumped;
mod mode_trait;
pub mod out_of_plane;
pub mod spinning;
pub mod structure;
pub mod tisserand;
pub mod truncation;
pub mod validation;

pub use campbell::{
    campbell, campbell_of, campbell_row, full_modal_model, full_modal_model_of, MAX_CAMPBELL_MODES,
};
pub use consistent::{consistent_model, MAX_ELEMENTS};
pub use error::FeError;
pub use experiment_options::MAX_EXPERIMENT_STEPS;
pub use frozen::{FrozenModes, RealModes};
pub use full::BandedGyroscopicModel;
pub use lumped::{lumped_model, MAX_BODIES, MIN_BODIES};
pub use spinning::{GyroscopicModalModel, Keep, SpinningMode};
pub use structure::{Discretisation, MatrixPair, StructuralModel};
pub use truncation::check_steps;
