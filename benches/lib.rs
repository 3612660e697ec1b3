//! Criterion benchmarks of gyrobeam (`cargo bench --bench NAME` from the top, one
//! target per file in this folder) and, beside them, the numpy/scipy scripts they are
//! measured against. A package of its own so that criterion is built only for benchmarks,
//! never by `cargo test --workspace`.
