//! # gyrobeam-response: what the wheels do to pointing
//!
//! Forced response of any linear gyroscopic model
//! $M\ddot q + (D + \sum_r\Omega_rG_r)\dot q + Kq = f$ ([`LinearGyroscopicSystem`]):
//!
//! * [`damping`]: modal ratios and Rayleigh damping; [`state`]: damped complex modes,
//!   whirl and the stability check, with the exact zero eigenvalues of free rigid motion
//!   deflated from geometry.
//! * [`critical`]: harmonic order lines and critical wheel speeds by root finding, for the
//!   closed-form thesis beam and for any modal model; [`participation`]: how much a
//!   rotor's rotating loads drive each mode (the excitation shares of a critical speed).
//! * [`disturbance`]: the Masterson-Miller wheel model; [`frf`]: transfer functions by
//!   modal superposition with static correction, and the direct solve that checks them;
//!   [`jitter`]: response against wheel speed, RMS, worst case, waterfall.
//! * [`statespace`]: $A, B, C, D$ with the rigid frame coordinates as states, JSON and `.npz`.
//! * [`thesis`] and [`structure`]: the thesis beam's consistent FE model and any structure
//!   model file as a system; [`continuum`]: the
//!   exact forced response of the continuum beam, the independent reference.
//!
//! Data flow: system -> [`ModalModel`] -> [`StateModel`] -> analyses.
#![warn(missing_docs)]
#![deny(clippy::float_cmp)]
#![allow(clippy::needless_range_loop)]

pub mod continuum;
pub mod critical;
pub mod damping;
pub mod disturbance;
pub mod eigen;
mod error;
pub mod frf;
pub mod hermitian;
pub mod jitter;
pub mod limits;
pub mod modal;
pub mod npz;
pub mod participation;
pub mod peaks;
pub mod request;
pub mod schur;
pub mod state;
pub mod statespace;
pub mod structure;
pub mod system;
pub mod thesis;

pub use critical::{
    closed_form_critical_speeds, find_critical_speeds, modal_branches, modal_critical_speeds,
    modal_modes, shares_near, CriticalSpeed,
};
pub use damping::{Damping, ModalDamping};
pub use disturbance::{WheelDisturbance, WheelHarmonic};
pub use error::{Param, ParamError, ResponseError};
pub use frf::{frequency_response, frf_peaks, FrequencyResponse, FrfMethod, FrfPeak};
pub use jitter::{
    jitter_sweep, jitter_sweep_on_grid, JitterModel, JitterPeak, JitterSummary, JitterSweep,
};
pub use modal::{Flexibility, ModalModel};
pub use participation::{load_shares, LoadShares, EXCITED_SHARE};
pub use state::{ComplexModes, DampedMode, StateModel};
pub use statespace::{state_space, StateSpace};
pub use structure::{
    inertia_relief, structure_modal_model, structure_system, StructureParts, STRUCTURE_MODES,
};
pub use system::{DofLabel, LinearGyroscopicSystem, Output, RotorPort, SystemMatrix};
pub use thesis::thesis_beam_system;
