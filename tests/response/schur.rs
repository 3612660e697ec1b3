//! The Schur forms behind the FRF and jitter sweeps: a real matrix reduced by the real
//! Schur form and complex rotations ([`ShiftedSchur::from_real`]) against the complex QR
//! iteration ([`ShiftedSchur::new`]) and against an LU solve of $(sI - A)z = b$, on
//! matrices with complex pairs, real eigenvalues, a repeated (defective) eigenvalue and a
//! close pair.

use gyrobeam_response::schur::ShiftedSchur;
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

/// A deterministic pseudo-random matrix (entries in [-0.5, 0.5)).
fn matrix(n: usize, seed: u64) -> DMatrix<f64> {
    let mut s = seed;
    DMatrix::from_fn(n, n, |_, _| {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    })
}

/// $\max_s |z_{Schur}(s) - z_{LU}(s)| / |z_{LU}(s)|$ over shifts on the imaginary axis,
/// with the Schur solution mapped back, $x = Uz$.
fn worst_against_lu(a: &DMatrix<f64>, schur: &ShiftedSchur) -> f64 {
    let n = a.nrows();
    let b = DVector::from_fn(n, |i, _| {
        Complex64::new(1.0 + i as f64, 0.5 - i as f64 * 0.1)
    });
    let ac = a.map(|x| Complex64::new(x, 0.0));
    let r = schur.input(&b);
    let mut z = vec![Complex64::default(); n];
    let mut worst = 0.0f64;
    for k in 0..40 {
        let s = Complex64::new(0.0, 0.05 + 0.1 * k as f64);
        let direct = (DMatrix::identity(n, n) * s - &ac).lu().solve(&b).unwrap();
        schur.solve(s, &r, &mut z);
        // x = U z: the output rows e_i give x_i = (U^T e_i) . z.
        let x = DVector::from_fn(n, |i, _| {
            let mut e = DVector::zeros(n);
            e[i] = Complex64::new(1.0, 0.0);
            schur
                .output(&e)
                .iter()
                .zip(&z)
                .map(|(c, v)| *c * *v)
                .sum::<Complex64>()
        });
        worst = worst.max((x - &direct).norm() / direct.norm());
    }
    worst
}

fn check(a: DMatrix<f64>, tol: f64) {
    let real = ShiftedSchur::from_real(a.clone()).unwrap();
    let complex = ShiftedSchur::new(a.map(|x| Complex64::new(x, 0.0))).unwrap();
    let (er, ec) = (worst_against_lu(&a, &real), worst_against_lu(&a, &complex));
    assert!(er < tol, "real Schur + rotations: {er:e}");
    assert!(ec < tol, "complex Schur: {ec:e}");
    // The same spectrum (as a multiset, matched greedily).
    let mut left: Vec<Complex64> = complex.eigenvalues().to_vec();
    for l in real.eigenvalues() {
        let (i, d) = left
            .iter()
            .enumerate()
            .map(|(i, m)| (i, (*m - *l).norm()))
            .fold((0, f64::INFINITY), |b, x| if x.1 < b.1 { x } else { b });
        assert!(
            d < 1e-6 * (1.0 + l.norm()),
            "eigenvalue {l} unmatched ({d:e})"
        );
        left.swap_remove(i);
    }
}

/// Condition-limited tolerance: the shifts stay at least ~0.05 from the spectrum of these
/// well-scaled matrices, so $\kappa(sI - A) \lesssim 10^3$ and both forms (backward
/// stable) solve to $\kappa\,\varepsilon N$, well inside 1e-10.
#[test]
fn real_schur_with_rotations_solves_like_lu_and_the_complex_form() {
    for (n, seed) in [(2, 1), (3, 2), (7, 3), (40, 4), (101, 5)] {
        check(matrix(n, seed), 1e-10);
    }
}

/// A modal state matrix (the FRF's): undamped pairs $\pm i\omega_k$ with light damping, a
/// rigid (zero) block, and two modes 1e-9 apart, rotated by a random orthogonal basis.
#[test]
fn real_schur_with_rotations_handles_close_pairs_and_a_defective_zero() {
    let ne = 6;
    let nr = 2;
    let n = nr + 2 * ne;
    let mut a = DMatrix::<f64>::zeros(n, n);
    // Rigid: u' = 0 (a double zero eigenvalue, one Jordan block with the next line).
    a[(0, 1)] = 1.0;
    let w = [0.3, 0.7, 1.1, 1.1 + 1e-9, 1.9, 2.6];
    for (j, &wj) in w.iter().enumerate() {
        let (p, q) = (nr + 2 * j, nr + 2 * j + 1);
        a[(p, q)] = wj;
        a[(q, p)] = -wj;
        a[(q, q)] = -2.0 * 0.01 * wj;
    }
    let qr = matrix(n, 9).qr();
    let q = qr.q();
    let rotated = &q * a * q.transpose();
    check(rotated, 1e-8);
}
