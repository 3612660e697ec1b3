//! # gyrobeam-hybrid: hybrid coordinates with assumed modes (Canavin 1976, appendix D)
//!
//! A rigid hub (mass $M_{hub}$, inertia $I_{hub}$ about its centre $B$) carries a uniform
//! cantilevered beam (length $l$, mass per length $m$, $EI$) whose root $Q$ is at
//! $R_{hub}$ from $B$. **Planar model**: the hub translates in the plane and turns by
//! $\theta$ about $\hat b_3$; the beam bends in the same plane, $u = w(r,t)\,\hat b_2$,
//! $w = \sum_{j=1}^n\phi_j(r)\eta_j(t)$ with the cantilever modes of [`modes`]. Rotary
//! inertia of the beam sections is neglected, as in the appendix.
//!
//! ## Derivation (checked against the appendix)
//! Let $O$ be the undeformed system's centre of mass ($c$ from $B$, so the root is at
//! $R = R_{hub} - c$ from $O$), $z$ its inertial position, $\rho = R + r$. To second order
//! the inertial velocity of a beam element is
//! $\dot z + \dot\theta\,\hat b_3\times\rho\,\hat b_1 + \dot w\,\hat b_2$ (the term $-\dot\theta w\,\hat b_1$ only contributes at third order),
//! and the hub's $\dot z_B = \dot z - \dot\theta\,\hat b_3\times c\,\hat b_1$. Summing,
//! the $\dot z\,\dot\theta$ terms cancel by the definition of $O$ and
//! $$T = \tfrac12\mathcal M\dot z^2 + \tfrac12I^*\dot\theta^2 + \dot z_2\!\int\!\dot w\,dm +
//!   \dot\theta\!\int\!(R + r)\dot w\,dm + \tfrac12\!\int\!\dot w^2dm,\qquad
//!   U = \tfrac12\!\int\! EI w''^2dr,$$
//! $I^* = I_{hub} + M_{hub}c^2 + \int\rho^2dm$ the undeformed inertia about $O$ (the
//! appendix' $\mathrm I^*$, its reference-point transfer). With $w = \phi\eta$ this is the
//! appendix' Lagrangian with $\dot\theta^T(\tilde RX_1 + X_3)\dot\eta = -\dot\theta\,\delta^T
//! \dot\eta$, and Lagrange's equations give
//! $$\mathcal M\ddot z_2 + X_1\ddot\eta = 0,\quad I^*\ddot\theta - \delta^T\ddot\eta = T,\quad
//!   X_2\ddot\eta + X_4\eta = -X_1^T\ddot z_2 + \delta\ddot\theta,$$
//! $\delta = X_1^T\tilde R - X_3^T$ (using $\tilde R^T = -\tilde R$,
//! $(\tilde RX_1 + X_3)^T = -\delta$); eliminating $\ddot z_2$,
//! $$I^*\ddot\theta - \delta^T\ddot\eta = T,\qquad
//!   \Bigl(X_2 - \tfrac1{\mathcal M}X_1^TX_1\Bigr)\ddot\eta + X_4\eta = \delta\,\ddot\theta.$$
//! **These agree with the appendix' section IV**, signs included. Physical check of the
//! sign: $\delta_j = -\int m\rho\phi_j\,dr$, so a positive hub acceleration loads the
//! beam with the inertial force $-m\rho\ddot\theta$ per length, as it must.
//!
//! Two misprints found on the way (the equations above are unaffected):
//! * $X_4 = \int EI\phi''^T\phi''\,dm$ should read $dr$ (the strain energy is per length);
//! * section V's "compatible" mass matrix writes $+\iint\frac{m(r)m(r')}{\mathcal M}
//!   \phi^{iT}\phi^j\,dr\,dr'$, the finite-element sum likewise with $+$; both must be
//!   $-\frac1{\mathcal M}\bigl(\int m\phi^i\bigr)^T\bigl(\int m\phi^j\bigr)$ (the Schur
//!   complement of the translation is a *reduction* of the mass, $X_2 - X_1^TX_1/\mathcal M$,
//!   and the double integral is over $\phi^i(r)\phi^j(r')$, not one point).
//!
//! ## Modules
//! * [`system`]: the hub + appendage and its JSON configuration (the default system);
//! * [`modes`]: the assumed modes;
//! * [`matrices`]: $X_1..X_4$, $\delta$, $I^*$, the reduced equations and frequencies;
//! * [`lumped`]: the finite-element model built independently in hub-centre coordinates,
//!   its projection on the assumed modes (the appendix' section V claim, tested), its
//!   frequencies and its time integration;
//! * [`response`]: torque profiles and the exact modal response.
//!
//! ```
//! use gyrobeam_hybrid::{system::HubAppendage, response::{AssumedModesModel, TorqueProfile}};
//! let sys = HubAppendage::default_system();
//! let am = AssumedModesModel::new(&sys, 6).unwrap();
//! let pulse = TorqueProfile::pulse(10.0, 1.0).unwrap();
//! let h = am.histories(&pulse, &[0.5, 3.0]);
//! // Angular momentum about O equals the impulse delivered, 10 N m s after the pulse.
//! assert!((h.angular_momentum_n_m_s[1] - 10.0).abs() < 1e-9);
//! ```
#![warn(missing_docs)]
#![deny(clippy::float_cmp)]
#![allow(clippy::needless_range_loop)]

mod error;
pub mod lumped;
pub mod matrices;
pub mod modes;
pub mod response;
pub mod system;

pub use error::HybridError;
pub use lumped::{FeModel, MassModel};
pub use matrices::{HybridMatrices, MatrixErrors};
pub use modes::CantileverMode;
pub use response::{AssumedModesModel, TorqueProfile};
pub use system::HubAppendage;
