//! # gyrobeam-pde: the continuum model of Canavin (1976), chapter 5
//!
//! A uniform free-free Bernoulli-Euler beam along $z \in [0, L]$ carries at $z = L$ an
//! axisymmetric rotor spinning at $\Omega$ about $\hat b_1$, normal to the beam. The rotor's
//! gyroscopic moments couple in-plane bending $u_1$ and torsion $\psi$ through the tip
//! conditions; out-of-plane bending $u_2$ is driven only by changes of spin rate.
//!
//! ## Governing equations (eqs. 5.22-5.27, 5.40), re-derived from the kinetic energy (5.18)
//!
//! The rotor term of (5.18), $I_S\Omega\,\psi\,\dot u_1'$ at $z = L$, yields
//!
//! $$m\ddot u_1 + EI_1 u_1'''' = 0,\qquad I_P\ddot\psi - GJ\psi'' = 0,\qquad
//!   m\ddot u_2 + EI_2 u_2'''' = 0,$$
//! $$u_1''(0) = u_1'''(0) = 0,\quad EI_1 u_1''(L) = -I_T\ddot u_1'(L) - I_S\Omega\dot\psi(L),\quad
//!   EI_1 u_1'''(L) = M_R\ddot u_1(L),$$
//! $$\psi'(0) = 0,\quad GJ\psi'(L) = -I_T\ddot\psi(L) + I_S\Omega\dot u_1'(L),$$
//! $$u_2''(0) = u_2'''(0) = 0,\quad EI_2u_2''(L) = -I_S\ddot u_2'(L) + I_S\dot\Omega,\quad
//!   EI_2u_2'''(L) = M_R\ddot u_2(L).$$
//!
//! (The OCR of (5.23) prints $\ddot u_1(L)$ for $\ddot u_1'(L)$.) [`field_residuals`]
//! evaluates these for a separated solution so a reader can check them term by term.
//!
//! ## Sign conventions (stated once, tested in `tests/`)
//!
//! * Inertial axes $\hat i$: $\hat i_3$ along the undeformed beam, $u_1$ along $\hat i_1$ (the
//!   rotor axis $\hat b_1$), $u_2$ along $\hat i_2$. Spin $\Omega > 0$ is right-handed about
//!   $+\hat b_1$; negative spin is the rotor turning the other way.
//! * Time dependence $e^{+i\omega t}$, $\omega > 0$; the real motion is $u_1 = f\cos\omega t$,
//!   $\psi = g\sin\omega t$ ([`ModeShape`]).
//! * Tip small rotations: $\theta_2 = u_1'(L)$ about $\hat b_2$, $\psi(L)$ about $\hat b_3$; the
//!   shaft tip moves by $(\psi(L), -u_1'(L))$ in $(\hat b_2, \hat b_3)$.
//! * Whirl is forward when the shaft tip travels its ellipse counter-clockwise about
//!   $+\hat b_1$ ($\hat b_2 \to \hat b_3$), the sense of a positive spin. The axis is fixed,
//!   so the labels flip with the sign of the spin: at negative spin a mode that whirls with
//!   the rotor is labelled backward (multiply by $\mathrm{sign}\,\Omega$ for the sense
//!   relative to the rotor).
//! * Mode numbering: mode 1 is the nutation branch (0 Hz at zero spin, from the rigid
//!   rotations; thesis Fig. 5.3), then ascending frequency. The rigid translation and the
//!   zero-frequency rigid rotation are not counted.
#![warn(missing_docs)]
#![deny(clippy::float_cmp)]

pub mod boundary;
pub mod characteristic;
mod error;
pub mod functions;
pub mod model;
pub mod modes;
pub mod natural_mode;
pub mod residuals;

pub use boundary::{boundary_matrix, dynamic_stiffness};
pub use characteristic::{Characteristic, Sample, Whirl};
pub use error::PdeError;
pub use model::{
    flexural_rigidity_for_frequency, torsional_stiffness_for_frequency, Beam, FreeFreeCoefficient,
    Model, Rotor, FREE_FREE_BETA_L_1, THESIS_FREE_FREE_COEFFICIENT,
};
pub use modes::ModeShape;
pub use natural_mode::{NaturalMode, SampledShape};
pub use residuals::{field_residuals, FieldResiduals};
