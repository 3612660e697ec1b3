//! # gyrobeam-frames: floating reference frames (Canavin 1976, chapters 2-3)
//!
//! For a planar deformable body given as mass elements and a deformation path, this crate
//! computes the orientation $\beta$ (from body axes $\hat b$) of the five floating frames of
//! section 2.3, each in its own module:
//!
//! * [`attached`]: locally attached frame (follows a chosen sub-body);
//! * [`principal`]: principal-axis frame, zero product of inertia (eq. 2.7);
//! * [`tisserand`]: Tisserand frame, zero internal angular momentum, the Pfaffian
//!   (eq. 2.16-2.18) integrated along the path;
//! * [`buckens`]: Buckens frame, the first-order constraint (eq. 2.19), integrated exactly
//!   to the holonomic best-fit condition $\sum m\,\bar\rho\times\rho = 0$;
//! * [`rigid_body_mode`]: zero rotational rigid-body modal coordinate (eq. 3.23).
//!
//! [`hinge`] is the section 2.4 example with closed forms derived independently of the
//! generic code, [`mode_shape_constraint`] its section 3.3 free-free modes, and [`figure`]
//! plain data for plots. The API is planar (the thesis' example is planar); a 3-D version
//! would replace the angle by a rotation (Kabsch fit for Buckens, a rotation ODE for
//! Tisserand) and is not provided.
//!
//! ```
//! use gyrobeam_frames::{hinge::HingeExample, frame_history};
//! let ex = HingeExample::unit();
//! let h = frame_history(&ex.body(), &ex.path(1.0), &ex.body_two(), &[0.5, 1.0]).unwrap();
//! assert!((h.buckens_beta_rad[1] - ex.buckens_closed_form(1.0)).abs() < 1e-12);
//! ```
#![warn(missing_docs)]
#![deny(clippy::float_cmp)]

pub mod attached;
pub mod body;
pub mod buckens;
mod error;
pub mod figure;
pub mod hinge;
mod history;
pub mod mode_shape_constraint;
pub mod principal;
pub mod rigid_body_mode;
pub mod tisserand;
mod track;

pub use body::{BodyFile, DeformationPath, MassElement, PiecewiseLinearPath, PlanarBody};
pub use error::FramesError;
pub use history::{first_order_rates, frame_history, FirstOrderRates, FrameHistory};
