//! The sparse $LDL^T$ factor ([`gyrobeam_structure::SparseLdlt`]) against dense
//! factorisations of the same matrices: solves, inertia (the Sturm count of the frozen
//! modes) and the fill of its minimum-degree ordering.

use gyrobeam_structure::{CsrMatrix, SparseLdlt};
use nalgebra::DMatrix;

/// Deterministic pseudo-random numbers in [0, 1) (a 64-bit LCG's high bits).
fn lcg(state: &mut u64) -> f64 {
    *state = state
        .wrapping_mul(6_364_136_223_846_793_005)
        .wrapping_add(1_442_695_040_888_963_407);
    (*state >> 11) as f64 / (1u64 << 53) as f64
}

/// A sparse symmetric matrix of order `n`: a tridiagonal chain, `extra` random couplings
/// and one hub coordinate (0) coupled to every tenth coordinate, plus `shift` on the
/// diagonal. Returns the sparse and the dense form.
fn random_sparse(n: usize, extra: usize, shift: f64, seed: u64) -> (CsrMatrix, DMatrix<f64>) {
    let mut s = seed;
    let mut dense = DMatrix::<f64>::zeros(n, n);
    let put = |d: &mut DMatrix<f64>, i: usize, j: usize, v: f64| {
        d[(i, j)] += v;
        if i != j {
            d[(j, i)] += v;
        }
    };
    for i in 0..n {
        put(&mut dense, i, i, 4.0 * lcg(&mut s) - 2.0 + shift);
        if i + 1 < n {
            put(&mut dense, i, i + 1, 2.0 * lcg(&mut s) - 1.0);
        }
        if i % 10 == 5 {
            put(&mut dense, 0, i, lcg(&mut s) - 0.5);
        }
    }
    for _ in 0..extra {
        let i = (lcg(&mut s) * n as f64) as usize % n;
        let j = (lcg(&mut s) * n as f64) as usize % n;
        if i != j {
            put(&mut dense, i, j, lcg(&mut s) - 0.5);
        }
    }
    let t = (0..n)
        .flat_map(|i| (0..n).map(move |j| (i, j)))
        .filter(|&(i, j)| dense[(i, j)] != 0.0)
        .map(|(i, j)| (i, j, dense[(i, j)]))
        .collect();
    (CsrMatrix::from_triplets(n, t), dense)
}

/// Solves agree with the dense LU to a backward error of a few ulps times the growth of
/// an unpivoted factor on these diagonally shifted matrices, and the inertia is the number
/// of negative eigenvalues from the dense symmetric eigen-solver (matrices whose smallest
/// eigenvalue magnitude is at least 1e-3 of the largest, so that count is not in doubt).
#[test]
fn sparse_ldlt_solves_and_counts_like_the_dense_factors() {
    let mut checked = 0;
    for seed in 0..40u64 {
        let n = 30 + 7 * seed as usize;
        let shift = [6.0, 0.0, 1.0, -1.5][seed as usize % 4];
        let (a, dense) = random_sparse(n, n / 3, shift, seed + 1);
        let eig = dense.clone().symmetric_eigen();
        let big = eig.eigenvalues.amax();
        if eig.eigenvalues.iter().any(|l| l.abs() < 1e-3 * big) {
            continue;
        }
        let negative = eig.eigenvalues.iter().filter(|&&l| l < 0.0).count();
        let f = SparseLdlt::factor_indefinite(&a, 0.0).unwrap();
        assert_eq!(f.inertia(), (negative, n - negative), "seed {seed}");
        let mut s = seed + 100;
        let b: Vec<f64> = (0..n).map(|_| lcg(&mut s) - 0.5).collect();
        let mut x = b.clone();
        f.solve_in_place(&mut x);
        let xv = nalgebra::DVector::from_column_slice(&x);
        let r = &dense * &xv - nalgebra::DVector::from_column_slice(&b);
        let backward = r.norm() / (dense.norm() * xv.norm());
        assert!(backward < 1e-12, "seed {seed}: backward error {backward:e}");
        if negative == 0 {
            assert!(SparseLdlt::factor(&a).is_some(), "seed {seed}");
        } else {
            assert!(SparseLdlt::factor(&a).is_none(), "seed {seed}");
        }
        checked += 1;
    }
    assert!(
        checked >= 20,
        "only {checked} matrices were well separated from singular"
    );
}

/// A star (a hub coordinate coupled to every other, the others to nothing else): the
/// minimum-degree ordering eliminates the leaves first and the hub last, so $L$ has exactly
/// the strictly lower entries of $A$ and no fill (the band factor this replaced stored the
/// full triangle of such a matrix).
#[test]
fn a_star_factors_without_fill() {
    let n = 2000;
    let mut t = vec![(0, 0, n as f64)];
    for i in 1..n {
        t.extend([(i, i, 2.0), (0, i, 1.0), (i, 0, 1.0)]);
    }
    let a = CsrMatrix::from_triplets(n, t);
    let f = SparseLdlt::factor(&a).unwrap();
    assert_eq!(f.factor_nonzeros(), n - 1);
    // Solve against the closed form: with x_i = (b_i - x_0)/2 for the leaves,
    // n x_0 + sum_i (b_i - x_0)/2 = b_0, so x_0 = (b_0 - sum b_i / 2) / (n - (n-1)/2).
    let b: Vec<f64> = (0..n).map(|i| 1.0 + i as f64 * 1e-3).collect();
    let mut x = b.clone();
    f.solve_in_place(&mut x);
    let sum: f64 = b[1..].iter().sum();
    let x0 = (b[0] - sum / 2.0) / (n as f64 - (n - 1) as f64 / 2.0);
    assert!((x[0] - x0).abs() <= 1e-14 * x0.abs(), "{} vs {x0}", x[0]);
    for i in [1, n / 2, n - 1] {
        let xi = (b[i] - x0) / 2.0;
        assert!((x[i] - xi).abs() <= 1e-14 * xi.abs(), "{i}");
    }
}

/// A pivot that breaks positive definiteness is reported at the coordinate of the
/// matrix's own order, whatever the elimination order.
#[test]
fn a_breakdown_names_the_coordinate_in_the_matrix_order() {
    // Diagonal: every ordering meets the negative entry at coordinate 2.
    let a = CsrMatrix::from_triplets(4, vec![(0, 0, 1.0), (1, 1, 2.0), (2, 2, -1.0), (3, 3, 3.0)]);
    assert_eq!(SparseLdlt::factor_checked(&a, 0.0).unwrap_err(), 2);
    let f = SparseLdlt::factor_indefinite(&a, 0.0).unwrap();
    assert_eq!(f.inertia(), (1, 3));
    // An exactly singular pivot is refused even as indefinite.
    let z = CsrMatrix::from_triplets(2, vec![(0, 0, 1.0), (1, 1, 0.0)]);
    assert_eq!(
        SparseLdlt::factor_indefinite(&z, 0.0)
            .unwrap_err()
            .coordinate,
        1
    );
}
