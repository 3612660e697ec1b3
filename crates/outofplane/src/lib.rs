//! # gyrobeam-outofplane: out-of-plane bending under rotor acceleration (section 5.3)
//!
//! A change of the rotor's spin rate $\Omega$ (relative to the beam tip) applies the
//! reaction moment $I_S\dot\Omega$ at the tip and excites out-of-plane bending $u_2$
//! (eqs. 5.26-5.27). Modules, one per algorithm:
//!
//! * [`tip_beam`]: free-free eigenfunctions of the beam with tip mass $M_R$ and tip
//!   rotary inertia $I_S$, orthonormal in the inner product that includes them;
//! * [`response`]: the normal-mode response, exact convolution (eq. 5.38) for
//!   piecewise-linear spin histories, for the thesis' simplified model (5.28-5.29) and the
//!   full model (5.27) the thesis did not solve;
//! * [`correction`]: the homogenising function $S$ of eqs. 5.30-5.32 and why the exact
//!   solution cannot depend on it;
//! * [`profile`]: spin-rate histories (step, ramp, sine, CSV);
//! * [`study`]: the $\varepsilon$ / $S$ convergence study and the limit full $\to$
//!   simplified.
//!
//! Structure rotation after a speed change $\Delta\Omega$ (derived in [`response`] and
//! [`study`]): the rigid rotation mode $g = (z - z_c)/\sqrt{J + I_S}$ has $g'(L) =
//! 1/\sqrt{J+I_S}$, so $\dot q = I_S\Delta\Omega/\sqrt{J+I_S}$ and the floating frame turns
//! at $\dot\theta = -I_S\,\Delta\Omega/(J + I_S)$, $J$ the moment of inertia of beam and
//! rotor mass about the system's centre of mass. The simplified model has no $I_S$ in
//! its inertia and gives $-I_S\Delta\Omega/J$.
//!
//! ```
//! use gyrobeam_outofplane::{response::{ModelKind, OutOfPlane}, profile::SpinProfile};
//! let p = OutOfPlane::new(&gyrobeam_pde::Model::thesis(), ModelKind::Full, 10, None).unwrap();
//! let spin = SpinProfile::ramp(0.0, 100.0, 2.0).unwrap();
//! let h = p.histories(&spin, &[0.0, 5.0]);
//! let drift = (h.angular_momentum_kg_m2_s[1] - h.angular_momentum_kg_m2_s[0]).abs();
//! assert!(drift < 1e-9 * 0.2909 * 100.0);
//! ```
#![warn(missing_docs)]
#![deny(clippy::float_cmp)]

pub mod correction;
mod error;
pub mod profile;
pub mod response;
pub mod study;
pub mod tip_beam;

pub use error::OutOfPlaneError;
