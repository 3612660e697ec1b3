//! # gyrobeam-numerics: the numerical building blocks shared by the gyrobeam crates
//!
//! One algorithm per module, everything re-exported at the crate root:
//!
//! * roots: [`zeroin()`] (Brent's method with a *relative* bracket tolerance, for functions
//!   whose magnitude spans hundreds of decades; [`zeroin_with`] and [`ZeroinParams`] add an
//!   early stop on a small interpolation step); [`isolate_root`] and [`first_roots`]
//!   (root isolation certified by an exact root count, multiplicity reported);
//!   [`bisect_sign`];
//! * quadrature: [`gauss_legendre`] ($n$-point rule), [`composite_rule`],
//!   [`integrate_gauss`], [`integrate_gauss_n`];
//! * grids: [`linspace`];
//! * time integration of $\dot y = Ay$: [`integrate_linear`] with
//!   [`LinearIntegrator::Rk4`] or [`LinearIntegrator::ImplicitMidpoint`], [`step_matrix`];
//!   the exact propagator [`expm`] (scaling and squaring with Padé), the integrators'
//!   independent reference;
//! * finite elements: the Hermite-cubic beam element ([`shape_functions`],
//!   [`bending_stiffness`], [`consistent_mass`], [`derivative_gram`]) and its assembly
//!   ([`assemble_line`], [`scatter_elements`]);
//! * the whirl rule [`ellipse_sense`] (forward = counter-clockwise about $+\hat b_1$),
//!   [`orbit_sense`], the same rule for a point moving in space seen from an axis, and
//!   [`tilt_ellipse`], the whirl of a rotor in a structure's mode (every analysis calls it);
//! * messages: [`Compact`], a number short at any magnitude;
//! * model files: [`duplicate_key`], the path of a key given twice in one JSON object;
//!   reports: [`first_non_finite`], the path of a NaN or infinity about to be written;
//! * linear algebra: [`BandedHermitian`] and its $LDL^H$ factorisation [`BandedLdlh`],
//!   whose negative pivots count negative eigenvalues (Sylvester's law of inertia).
//!
//! The physics crates use these: the thesis' FE chapter 6 (`gyrobeam-fe`), the
//! out-of-plane section 5.3 (`gyrobeam-outofplane`), appendix D (`gyrobeam-hybrid`) and the
//! closed form of chapter 5 (`gyrobeam-pde`, `gyrobeam-campbell`).
#![warn(missing_docs)]
#![deny(clippy::float_cmp)]
// Index loops mirror the matrix formulas (band offsets, element maps).
#![allow(clippy::needless_range_loop)]

mod banded;
mod compact;
pub mod eft;
mod error;
mod expm;
mod finite;
mod graph;
mod hermite;
mod integrate;
mod isolate;
mod json_keys;
mod linspace;
mod quadrature;
mod whirl;
mod zeroin;

pub use banded::{BandedHermitian, BandedLdlh};
pub use compact::{compact, Compact};
pub use error::NumericsError;
pub use expm::expm;
pub use finite::{first_non_finite, infinite_as_none};
pub use graph::first_unconnected;
pub use hermite::{
    assemble_line, bending_stiffness, consistent_mass, derivative_gram, scatter_elements,
    shape_functions, ElementMatrix,
};
pub use integrate::{integrate_linear, step_matrix, LinearIntegrator};
pub use isolate::{bisect_sign, first_roots, isolate_root, CountedRoot, IsolationParams, Polish};
pub use json_keys::duplicate_key;
pub use linspace::linspace;
pub use quadrature::{composite_rule, gauss_legendre, integrate_gauss, integrate_gauss_n};
pub use whirl::{
    ellipse_sense, largest_rotation, orbit_sense, tilt_ellipse, whirls, EllipseSense, TiltEllipse,
    WHIRL_MIN_MINOR, WHIRL_MIN_TILT,
};
pub use zeroin::{zeroin, zeroin_with, Bracketed, StepStop, ZeroinParams};
