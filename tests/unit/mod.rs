//! Unit tests of the library crates that need only their public API.

mod campbell;
mod hybrid;
mod numerics;
