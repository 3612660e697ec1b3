//! # gyrobeam-exact: exact natural frequencies of frames with rotors
//!
//! Frames of uniform straight members ([`member`]: axial and torsion waves, Euler-Bernoulli
//! bending in two planes) joined at joints that carry rigid bodies and spinning rotors.
//! The assembled dynamic matrix $D(\omega)$ is Hermitian ([`dynamic`]); its inertia from a
//! Bunch-Kaufman $LDL^H$ ([`ldlh`]; by node blocks for large frames, [`block_ldlh`]) plus
//! the clamped-member counts gives the exact number
//! of natural frequencies below any $\omega$ (Wittrick-Williams, with the gyroscopic proof
//! in [`dynamic`] and the rule at $\omega \to 0^+$ in [`rigid`]), so none is missed.
//!
//! Structure model files ([`gyrobeam_structure::StructureModel`]) go through
//! [`ExactStructure`]: Campbell diagrams and complex modes (with the motion inside every
//! member) in the contract of the finite-element reports, and [`validate_mesh`], a
//! finite-element mesh against the exact frequencies.
//!
//! # Performance
//!
//! `cargo bench --bench exact` (criterion, 10 samples, release) on 2 cores shared with other
//! jobs, so times are upper bounds. The first two columns are the code before the last
//! round of changes (at two loads), the third after it:
//!
//! | benchmark | before, load 7-9 | before, load 19-26 | now, load 11-14 | evaluations per root |
//! |---|---|---|---|---|
//! | `l-frame`, 1001 speeds x 20 modes, sequential continuation | 1.7-2.6 s | 5.3 s | 2.2 s | 7.0 -> 5.0 |
//! | the same, one chunk of speeds per core ([`ExactModel::campbell_sweep`]) | 1.1-1.8 s | 5.1 s | 2.2 s | 7.0 -> 5.0 |
//! | 20-member chain (126 dofs), 200 modes at one speed | 1.2-1.3 s | 2.9 s | 1.8 s | 11.0 -> 9.25 |
//!
//! The whole `gyrobeam campbell --method exact` of the `l-frame` (1001 speeds, 20 modes,
//! shapes and whirl included) took 2.2-2.3 s CPU before the last round and 1.1-1.3 s CPU
//! after it, measured one after the other at load 12-14. Shapes for the diagram without the
//! member end forces (only joint amplitudes, gimbals and ellipses are needed, so no member
//! is evaluated again after the factorisation at a root) then took it from 1.12-1.13 s to
//! 1.01-1.04 s CPU (back to back, load 9-11), the output identical.
//!
//! Since then each Campbell mode shape is found on the factorisation its root's polish
//! already made (none of its own), and the continuation extrapolates cubically from four
//! speeds ([`continuation`]): 5.02 -> 4.18 factorisations per root in the `l-frame` search,
//! the whole process 1.08-1.83 s -> 0.83-0.95 s CPU (back to back, load 6-8), roots within
//! their rounding band (at most $8\cdot10^{-12}$ relative, the flickering second root).
//!
//! The gains: the projection on the rigid basis runs over the nonzeros of $R$ only
//! (assembly of the chain 1.17 -> 0.35 ms), continuation brackets each root around its
//! extrapolated position ([`continuation`]), independent speeds and isolated roots are
//! solved in parallel, and then: the polish stops once an interpolation step is below
//! [`STEP_RTOL`] ([`spectrum`]: 7.0 -> 5.0 evaluations a root on the sweep; roots move
//! within their rounding band, at most $8\cdot10^{-12}$ relative on the `l-frame`, whose
//! second root's count flickers over $10^{-11}$), the pivot search of the $LDL^H$ without
//! `hypot` and its updates by columns, and one factorisation per mode shape instead of two
//! assemblies. The factorisation is the dense Bunch-Kaufman $LDL^H$; an unpivoted banded
//! $LDL^H$ in reverse Cuthill-McKee order was
//! tried and rejected: on the chain its growth test (backward error within $\tau$ of a
//! pivoted factorisation) fails at 96 % of the evaluations for $\tau = 4$, 80 % for
//! $\tau = 64$ and 12 % for $\tau = 10^3$, and with $\tau = 10^3$ the thesis beam at
//! $10^6$ rad/s loses digits ($4\cdot10^{-11}$ against $10^{-12}$).
#![warn(missing_docs)]
#![deny(clippy::float_cmp)]
#![allow(clippy::needless_range_loop)]

pub mod block_ldlh;
mod blocks;
pub mod continuation;
mod dd;
pub mod dynamic;
mod error;
pub mod frame;
pub mod ldlh;
pub mod member;
mod model;
pub mod modes;
mod pattern;
pub mod rigid;
mod series;
pub mod spectrum;
mod structure;
mod structure_modes;
mod sweep;
mod validation;

pub use block_ldlh::BlockLdl;
pub use continuation::{extrapolate_roots, RootGuess};
pub use dynamic::{
    DynamicFactor, Evaluation, ExactModel, Factorisation, DENSE_ORDER, MAX_DENSE_ORDER,
};
pub use error::ExactError;
pub use frame::{Cmg, Frame, Joint, Member, RigidBody, Rotor, Support};
pub use gyrobeam_structure::ShaftEllipse;
pub use ldlh::{HermitianLdl, HermitianMatrix, Inertia};
pub use member::{MemberStiffness, Section};
pub use modes::ExactMode;
pub use rigid::ZeroFrequencyRule;
pub use spectrum::{
    NaturalFrequency, SearchStats, CLUSTER_RTOL, CONTINUATION_WIDTH, ROOT_RTOL, STEP_RTOL,
};
pub use structure::ExactStructure;
pub use structure_modes::{ExactStructureModes, MemberShape};
pub use validation::{remeshed, validate_mesh, MeshValidation, MeshValidationRow};
