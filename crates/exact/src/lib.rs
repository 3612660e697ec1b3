//! # gyrobeam-exact: exact natural frequencies of frames with rotors
//!
//! Frames of uniform straight members ([`member`]: axial and torsion waves, Euler-Bernoulli
//! bending in two planes) joined at joints that carry rigid bodies and spinning rotors.
//! The assembled dynamic matrix $D(\omega)$ is Hermitian ([`dynamic`]); its inertia from a
//! Bunch-Kaufman $LDL^H$ ([`ldlh`]) plus the clamped-member counts gives the exact number
//! of natural frequencies below any $\omega$ (Wittrick-Williams, with the gyroscopic proof
//! in [`dynamic`] and the rule at $\omega \to 0^+$ in [`rigid`]), so none is missed.
#![warn(missing_docs)]
#![deny(clippy::float_cmp)]
#![allow(clippy::needless_range_loop)]

mod blocks;
pub mod continuation;
pub mod dynamic;
mod error;
pub mod frame;
pub mod ldlh;
pub mod member;
mod model;
pub mod modes;
pub mod rigid;
mod series;
pub mod spectrum;
mod sweep;

pub use continuation::{extrapolate_roots, RootGuess};
pub use dynamic::{Evaluation, ExactModel};
pub use error::ExactError;
pub use frame::{Cmg, Frame, Joint, Member, RigidBody, Rotor, Support};
pub use gyrobeam_structure::ShaftEllipse;
pub use ldlh::{HermitianLdl, HermitianMatrix, Inertia};
pub use member::{MemberStiffness, Section};
pub use modes::ExactMode;
pub use rigid::ZeroFrequencyRule;
pub use spectrum::{NaturalFrequency, SearchStats, CLUSTER_RTOL, CONTINUATION_WIDTH, ROOT_RTOL};
