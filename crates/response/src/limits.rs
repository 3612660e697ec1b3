//! Request limits of the response analyses (`frf`, `jitter`, `statespace`,
//! `critical-speeds`, `complex-modes` on the command line), each checked before the work
//! it bounds and each sized so that a request just inside it finishes within about 10 s in
//! a release build on a 2-core machine (README: Input domain). `n` is the size of the modal
//! model (rigid plus kept elastic modes), `N` the number of coordinates of the full model.

use crate::{Param, ResponseError};

/// Largest structure model solved densely for `--direct` (the dense reduction and solves
/// grow with the cube of the coordinates: 1,495 coordinates took more than 20 s of CPU
/// under load for one frequency, so 600 should take about 1.3 s).
pub const DIRECT_LIMIT: usize = 600;

/// Most elements of the beam's FE model (`--elements`): every elastic mode is kept by
/// default, and the dense reduction grows with the cube of the mesh (64 elements took 2.3 s
/// CPU under load, 128 took 16.5 s).
pub const MAX_RESPONSE_ELEMENTS: usize = 80;

/// Most points of one `--freq` or `--spin` grid (COUNT), checked before the grid exists.
pub const MAX_GRID_POINTS: usize = gyrobeam_campbell::sweep::MAX_SPIN_COUNT;

/// Largest modal `frf` or `jitter` sweep: points x n^2 (`jitter`: speeds x (harmonics + 1)
/// x n^2), one triangular solve of order n per point (9,500 frequencies of the 80-element
/// beam, n = 324, 1e9, took 8.9 s on the idle machine; the jitter benchmark, 3001 speeds x
/// 5 harmonics x 3 outputs of the 3,006-dof L-frame at 100 modes, 5.65e8, 2.4 s before the
/// parallel Schur sweep, 1.1 s whole process idle in 2026-12).
pub const MAX_SWEEP_WORK: f64 = 6e8;

/// Largest `frf --direct` sweep: frequencies x N^3, one dense complex LU per frequency (4
/// frequencies of a 595-coordinate L-frame, 8.4e8, took 2.3 s CPU under load).
pub const MAX_DIRECT_WORK: f64 = 1e9;

/// Largest `complex-modes` eigenproblem: (2n)^3, a dense non-symmetric eigenproblem with
/// vectors (the tripod with 200 modes, 8e7, took 1.5 s CPU under load).
pub const MAX_EIGEN_WORK: f64 = 1e8;

/// Largest `critical-speeds` scan of a modal model: grid points x (2n)^3, Hermitian
/// eigenvalues at each grid point (60 points of the tripod, 2e8, took 0.9 s CPU under
/// load).
pub const MAX_SCAN_WORK: f64 = 1.5e9;

/// Most closed-form roots of one `critical-speeds` scan: grid points x --branches.
pub const MAX_SCAN_ROOTS: usize = 2_000_000;

/// Refuses `work` above `limit`, naming `option` and what was counted.
pub fn check_work(
    option: impl Into<Param>,
    what: String,
    work: f64,
    limit: f64,
) -> Result<(), ResponseError> {
    if work <= limit {
        Ok(())
    } else {
        Err(ResponseError::TooMuchWork {
            option: option.into(),
            what,
            work,
            limit,
        })
    }
}

/// Refuses a `START:STOP:COUNT` grid of more than [`MAX_GRID_POINTS`] before it is built.
pub fn check_grid(option: impl Into<Param>, text: &str) -> Result<(), ResponseError> {
    let parts: Vec<&str> = text.split(':').collect();
    if let [_, _, n] = parts.as_slice() {
        if let Ok(n) = n.trim().parse::<u128>() {
            if n > MAX_GRID_POINTS as u128 {
                return Err(ResponseError::GridTooLarge {
                    option: option.into(),
                    count: n.to_string(),
                    limit: MAX_GRID_POINTS,
                });
            }
        }
    }
    Ok(())
}
