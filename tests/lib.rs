//! The single integration-test binary: one module per area (`cargo test --test lib NAME`).

mod figures;
