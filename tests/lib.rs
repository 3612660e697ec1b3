//! The single integration-test binary of the workspace (one link, one module per area).
// Tests compare values that are exact by construction (parsed spins, JSON round trips,
// identical computations): exact float equality is the point there.
#![allow(clippy::float_cmp)]

mod characteristic;
mod cli;
mod common;
mod exact;
mod fe;
mod figures;
mod figures_look;
mod file_speeds;
mod frames;
mod fuzz;
mod highprec;
mod hostile;
mod hostile_files;
mod hostile_inputs;
mod hostile_sizes;
mod hybrid;
mod model;
mod model_schema;
mod modes;
mod numerics;
mod outofplane;
mod params;
mod readme;
mod response;
mod spectrum;
mod structure;
mod structure_cli;
mod structure_figures;
mod structure_import;
mod structure_light;
mod structure_sim;
mod structure_stars;
mod unit;
mod whirl;
