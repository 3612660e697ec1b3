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
//! `cargo bench --bench exact` (criterion): the `l-frame` Campbell sweep (1001 speeds x 20
//! modes) and a 20-member chain's 200 modes; the measurements, their history and the
//! alternatives tried (a banded $LDL^H$ in reverse Cuthill-McKee order, rejected for its
//! growth) are in the repository's docs/performance.md. The factorisation is the dense
//! Bunch-Kaufman $LDL^H$; continuation brackets each root around its extrapolated position
//! ([`continuation`]), and the polish stops once an interpolation step is below
//! [`STEP_RTOL`] ([`spectrum`]).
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
mod pivoted;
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
