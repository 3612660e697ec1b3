//! # gyrobeam-campbell: natural frequencies against spin rate
//!
//! Solves the characteristic equation of [`gyrobeam_pde`] for any number of modes at any
//! spin, with a guarantee that no root is missed or counted twice ([`Spectrum`]), and sweeps
//! spin ranges by continuation ([`sweep()`]). Frequencies are even in the spin; whirl labels
//! flip with its sign.
#![warn(missing_docs)]
#![deny(clippy::float_cmp)]

pub mod critical;
mod error;
pub mod report;
pub mod spectrum;
pub mod sweep;
pub mod zeroin;

pub use critical::{critical_speeds, crossings, CriticalSpeed, Crossing, ExcitationLine};
pub use error::CampbellError;
pub use report::{campbell_report, campbell_report_with_progress, CampbellReport};
pub use spectrum::{natural_frequencies, NaturalFrequency, SearchStats, Spectrum, ROOT_RTOL};
pub use sweep::{
    add_veerings, branch_events, sweep, sweep_with_progress, BranchEvent, CampbellDiagram,
    EventKind, SpinSpec, SweepOptions, MAX_MODES, VEERING_GAP,
};
pub use zeroin::{zeroin, Bracketed, RelativeConvergency};
