//! The single integration-test binary; one module per feature.

mod frames;
mod outofplane;
