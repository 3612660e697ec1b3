//! Unit tests of the library crates that need only their public API.

mod campbell;
mod facade;
mod figures;
mod hybrid;
mod ldlt;
mod numerics;
mod response;
mod structure;
