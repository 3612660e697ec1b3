//! The single integration-test binary of the workspace facade.
mod fe;
