//! # gyrobeam-figures: every figure of Canavin (1976) and beyond, computed and laid out
//!
//! The layer above the physics crates: it computes the data of each figure (sweeps, mode
//! shapes, frame histories, finite-element models, convergence) and lays it out as the
//! plain figure data of `gyrobeam-plot`, which draws it. One [`catalogue`] lists every
//! figure once (name, title, the thesis figure it reproduces, what it shows, its builder);
//! it drives `gyrobeam figures` and generates the index of figures/README.md.
//!
//! Where each chapter lives: Chapters 2-3 (floating frames of the hinge example) in
//! [`frames`]; Chapter 5 (closed form: frequencies, mode shapes, tip paths) in [`chapter5`];
//! Chapter 6 (the lumped model, its modes and the section 6.3 experiment) in [`chapter6`];
//! beyond the thesis, the Campbell diagram in [`campbell`] and the finite-element
//! convergence in [`convergence`]; figures of general structure models (Campbell diagram,
//! 3-D mode shapes, rotor-axis orbits, convergence to the exact method, and what a wheel
//! does to pointing: critical speeds, Bode diagram, jitter and its waterfall, in
//! [`structure_response`]) in [`structure`], a family with its own catalogue. Numbers several figures share are computed once per run
//! by [`FigureData`].
//!
//! ```
//! use gyrobeam_figures::{build, FigureData, FigureId};
//! let model = gyrobeam_pde::Model::thesis();
//! let built = build(FigureId::Fig5_10, &mut FigureData::new(&model)).unwrap();
//! let svg = gyrobeam_plot::render::to_svg(&built.figure).unwrap();
//! assert!(svg.contains("b2: ψ(L,t) [rad]"));
//! ```
#![warn(missing_docs)]
#![deny(clippy::float_cmp)]

mod branch;
pub mod campbell;
mod campbell_layout;
pub mod catalogue;
pub mod chapter5;
pub mod chapter6;
pub mod convergence;
mod data;
mod error;
pub mod frames;
mod layout;
mod matching;
pub mod structure;
mod structure_campbell;
pub mod structure_convergence;
mod structure_data;
mod structure_orbits;
pub mod structure_response;
mod structure_shapes;

pub use catalogue::{build, index_markdown, names, Entry, FigureId, CATALOGUE};
pub use data::{FigureData, BODIES, CHAPTER5_SPINS, DEFAULT_ORDERS, MODE_SHAPE_SPIN_RAD_S};
pub use error::FiguresError;
pub use layout::{
    mode_colour, whirl_dash, BuiltFigure, BENDING, CONSISTENT_MARKER, LUMPED_MARKER, RIGID,
    TORSION, Z_LABEL,
};
pub use matching::{matched_fe_modes, shape_correlation, MatchedFeModes, MIN_CORRELATION};
