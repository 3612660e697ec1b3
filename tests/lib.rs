//! Integration tests of the `gyrobeam` workspace, gathered in one test binary.

mod highprec;
