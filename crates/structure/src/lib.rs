//! # gyrobeam-structure
//!
//! General spacecraft structures after Canavin (1976), chapter 4: 3-D frames of uniform
//! Euler-Bernoulli beams, rigid bodies with offset centres of mass, any number of rotors
//! and single-gimbal CMGs on any node and axis, supports. The model file contract is the
//! JSON of [`StructureSpec`]; [`StructureModel`] is its validated form (it cannot exist
//! unvalidated), and [`examples`] holds ready models.
//!
//! Data flow: model -> assembly (sparse $M$, $K$, $G_r$ per unit speed) -> frozen-rotor
//! modes and exact rigid-body modes -> the spinning problem with the rigid motions deflated
//! exactly -> Campbell diagrams and complex modes.
#![warn(missing_docs)]
#![deny(clippy::float_cmp)]
// Dense and banded matrix kernels index several arrays with one loop variable.
#![allow(clippy::needless_range_loop)]

mod analysis;
mod assembly;
mod campbell;
mod element;
mod error;
pub mod examples;
mod export;
mod frozen;
mod geometry;
mod gram;
mod import;
mod imported;
mod inertia;
mod krylov;
mod ldlt;
pub mod limits;
mod lu;
mod model;
mod modes;
mod ordering;
mod parse;
mod profile;
mod response_keys;
mod rigid;
mod ritz;
mod simulate;
mod skew;
mod sparse;
mod spec;
mod spinning;
mod sturm;

pub use analysis::{FeOptions, ShaftEllipse, StructureAnalysis, MAX_KEEP};
pub use assembly::{node_lumped_mass, AssembledSystem, Coordinate, MeshElement, MeshPoint};
pub use campbell::{
    campbell, campbell_with_progress, CampbellTable, SpinSelection, StructureCampbell,
};
pub use error::{render_leading, Param, ParamError, StructureError};
pub use export::{dof_table, export_files, export_structure_files, matrix_market, point_names};
pub use frozen::{FrozenModes, DENSE_LIMIT};
pub use import::{read_dof_table, read_matrix_market, DofRow, SYMMETRY_TOLERANCE};
pub use imported::{ImportedStructure, PIVOT_TOLERANCE, RIGID_STRAIN_TOLERANCE};
pub use krylov::STURM_MARGIN;
pub use ldlt::{PivotBreakdown, SparseLdlt};
pub use model::{
    check_name, Beam, Cmg, Node, RigidBody, Rotor, StructureModel, Support,
    BEAM_FREQUENCY_SCALE_RANGE_RAD_S, MAX_NAME_LEN, MIN_LENGTH_TO_POSITION_RATIO, NAME_RULE,
};
pub use modes::{
    modes, EnergyShares, NodeMotion, StructureMode, StructureModes, IMPORTED_MEMBER, NORMALISATION,
    TIE_RTOL,
};
pub use num_complex::Complex64;
pub use ordering::minimum_degree;
pub use parse::{detect_kind, parse_spec, spec_from_value, ModelKind};
pub use profile::SpinProfile;
pub use response_keys::{DampingSpec, LineOfSightSpec, LineOfSightTerm};
pub use rigid::{MeanAxes, RigidModes};
pub use simulate::{simulate, Simulation, SimulationParams, WORK_LIMIT};
pub use sparse::{reverse_cuthill_mckee, CsrMatrix};
pub use spec::{
    BeamSpec, CmgSpec, Dof, ImportedSpec, NodeSpec, RigidBodySpec, RotorSpec, StructureSpec,
    SupportSpec, NAME_PATTERN,
};
pub use spinning::{ReducedSystem, SpinSpectrum};
pub use sturm::{CLUSTER_RTOL, INVERSE_SHIFT};
