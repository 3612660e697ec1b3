//! Unit tests of gyrobeam-numerics, moved out of the crate so that a test build compiles the
//! crate once (its own test harness would compile it a second time at opt-level 2).

/// `crates/numerics/src/banded.rs`
mod banded {
    use gyrobeam_numerics::*;
    use nalgebra::{DMatrix, SymmetricEigen};
    use num_complex::Complex64;
    use proptest::prelude::*;

    /// The real symmetric $2n$ embedding $[[B, -C], [C, B]]$ of $H = B + iC$: its spectrum
    /// is that of $H$ with every eigenvalue doubled.
    fn embedding(h: &BandedHermitian) -> DMatrix<f64> {
        let n = h.dim();
        let mut big = DMatrix::zeros(2 * n, 2 * n);
        for i in 0..n {
            for j in 0..n {
                let v = h.get(i, j);
                big[(i, j)] = v.re;
                big[(i + n, j + n)] = v.re;
                big[(i, j + n)] = -v.im;
                big[(i + n, j)] = v.im;
            }
        }
        big
    }

    fn banded(n: usize, bw: usize, entries: &[(f64, f64)], shift: f64) -> BandedHermitian {
        let mut h = BandedHermitian::zeros(n, bw);
        let mut it = entries.iter().cycle();
        for i in 0..n {
            for d in 0..=bw.min(i) {
                let &(re, im) = it.next().expect("cycle");
                *h.lower_mut(i, d) = if d == 0 {
                    Complex64::new(re * 3.0 - shift, 0.0)
                } else {
                    Complex64::new(re, im)
                };
            }
        }
        h
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(200))]
        /// Inertia of the factorisation = inertia of a dense symmetric eigen-decomposition
        /// (an independent algorithm) on random Hermitian banded matrices.
        #[test]
        fn negative_pivots_equal_negative_eigenvalues(
            n in 1usize..14,
            bw in 0usize..5,
            entries in proptest::collection::vec((-1.0f64..1.0, -1.0f64..1.0), 1..80),
            shift in -2.0f64..2.0,
        ) {
            let h = banded(n, bw, &entries, shift);
            let eig = SymmetricEigen::new(embedding(&h)).eigenvalues;
            let scale = eig.amax().max(1.0);
            // Skip matrices with an eigenvalue at rounding distance from zero, where the
            // count is legitimately either.
            prop_assume!(eig.iter().all(|e| e.abs() > 1e-9 * scale));
            let want = eig.iter().filter(|&&e| e < 0.0).count() / 2;
            let f = h.clone().factor();
            prop_assert_eq!(f.negative_pivots(), want);
            // And the factors solve H x = b.
            let b: Vec<[Complex64; 1]> =
                (0..n).map(|i| [Complex64::new(1.0 + i as f64, -0.5)]).collect();
            let mut x = b.clone();
            f.solve_in_place(&mut x);
            let cond_guard = eig.iter().map(|e| e.abs()).fold(f64::INFINITY, f64::min);
            prop_assume!(cond_guard > 1e-4 * scale);
            for (i, bi) in b.iter().enumerate() {
                let hx: Complex64 = (0..n).map(|j| h.get(i, j) * x[j][0]).sum();
                prop_assert!((hx - bi[0]).norm() < 1e-8 * (n as f64) * scale / cond_guard);
            }
        }
    }

    #[test]
    fn tridiagonal_second_difference_counts_eigenvalues_below_a_shift() {
        // Eigenvalues of the n x n second difference [-1, 2, -1]: 2 - 2cos(k pi/(n+1))
        // (closed form); shifting by s counts those below s.
        let n = 20;
        // Shifts that keep every leading minor nonzero (1.0 would make the second exactly 0).
        for s in [0.1, 0.37, 1.13, 2.5, 3.9] {
            let mut h = BandedHermitian::zeros(n, 1);
            for i in 0..n {
                *h.lower_mut(i, 0) = Complex64::new(2.0 - s, 0.0);
                if i > 0 {
                    *h.lower_mut(i, 1) = Complex64::new(-1.0, 0.0);
                }
            }
            let want = (1..=n)
                .filter(|&k| {
                    2.0 - 2.0 * (k as f64 * std::f64::consts::PI / (n + 1) as f64).cos() < s
                })
                .count();
            assert_eq!(h.factor().negative_pivots(), want, "shift {s}");
        }
    }
}

/// `crates/numerics/src/compact.rs`
mod compact {
    use gyrobeam_numerics::Compact;

    /// The two notations and their boundaries ($10^{-4}$ plain, $10^{16}$ scientific), the
    /// signed zero, the extremes of `f64` and the non-finite values, each written by hand
    /// from the rule in the type's docs (Rust's shortest round-trip digits).
    #[test]
    fn short_at_every_magnitude() {
        for (x, s) in [
            (0.0, "0"),
            (-0.0, "-0"),
            (1.5, "1.5"),
            (1e-4, "0.0001"),
            (9.9e-5, "9.9e-5"),
            (1e15, "1000000000000000"),
            (1e16, "1e16"),
            (5e-324, "5e-324"),
            (f64::MAX, "1.7976931348623157e308"),
            (f64::INFINITY, "inf"),
            (f64::NEG_INFINITY, "-inf"),
        ] {
            assert_eq!(Compact(x).to_string(), s);
        }
    }
}

/// `crates/numerics/src/expm.rs`
mod expm {
    use gyrobeam_numerics::*;
    use nalgebra::DMatrix;

    #[test]
    fn rotation_generator_gives_cos_and_sin() {
        // e^{[[0, w], [-w, 0]] t} = [[cos wt, sin wt], [-sin wt, cos wt]] (closed form).
        for wt in [0.3, 2.0, 40.0] {
            let a = DMatrix::from_row_slice(2, 2, &[0.0, wt, -wt, 0.0]);
            let e = expm(&a);
            let want = DMatrix::from_row_slice(2, 2, &[wt.cos(), wt.sin(), -wt.sin(), wt.cos()]);
            assert!((e - want).amax() < 1e-14 * wt.max(1.0), "wt {wt}");
        }
    }

    #[test]
    fn nilpotent_and_diagonal_are_exact() {
        // e^N = I + N + N^2/2 for a 3x3 nilpotent shift (N^3 = 0).
        let nmat = DMatrix::from_row_slice(3, 3, &[0.0, 2.0, 0.0, 0.0, 0.0, 3.0, 0.0, 0.0, 0.0]);
        let want = DMatrix::identity(3, 3) + &nmat + &nmat * &nmat * 0.5;
        assert!((expm(&nmat) - want).amax() < 1e-14);
        let d = DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![-5.0, 0.1, 3.0]));
        let e = expm(&d);
        for (i, v) in [-5.0f64, 0.1, 3.0].iter().enumerate() {
            // Four squarings (|A| = 5) each double the relative rounding error.
            assert!((e[(i, i)] - v.exp()).abs() < 1e-14 * v.exp().max(1.0));
        }
    }
}

/// `crates/numerics/src/graph.rs`
mod graph {
    use gyrobeam_numerics::first_unconnected;

    #[test]
    fn finds_the_first_piece_apart() {
        assert_eq!(first_unconnected(0, []), None);
        assert_eq!(first_unconnected(1, []), None);
        assert_eq!(first_unconnected(2, []), Some(1));
        // A chain 0-1-2 in any edge order and direction.
        assert_eq!(first_unconnected(3, [(2, 1), (0, 1)]), None);
        // 0-1 and 2-3: vertex 2 is the first apart.
        assert_eq!(first_unconnected(4, [(0, 1), (3, 2)]), Some(2));
        // A long reversed chain (path halving keeps this linear).
        let n = 100_000;
        assert_eq!(first_unconnected(n, (1..n).rev().map(|i| (i, i - 1))), None);
        assert_eq!(
            first_unconnected(n + 1, (1..n).map(|i| (i, i - 1))),
            Some(n)
        );
    }
}

/// `crates/numerics/src/hermite.rs`
mod hermite {
    use gyrobeam_numerics::*;

    /// 5-point Gauss-Legendre on [0, h]: exact for the degree-6 products here.
    fn gauss(h: f64, f: impl Fn(f64) -> f64) -> f64 {
        gyrobeam_numerics::integrate_gauss_n(f, 0.0, h, 1, 5)
    }

    #[test]
    fn closed_form_matrices_equal_quadrature_of_shape_functions() {
        let h = 0.7;
        let (km, mm, gm) = (
            bending_stiffness(3.0, h),
            consistent_mass(2.0, h),
            derivative_gram(5.0, h),
        );
        for i in 0..4 {
            for j in 0..4 {
                let k = gauss(h, |x| {
                    let s = shape_functions(x, h);
                    3.0 * s[2][i] * s[2][j]
                });
                let m = gauss(h, |x| {
                    let s = shape_functions(x, h);
                    2.0 * s[0][i] * s[0][j]
                });
                let g = gauss(h, |x| {
                    let s = shape_functions(x, h);
                    5.0 * s[1][i] * s[1][j]
                });
                assert!((k - km[i][j]).abs() < 1e-10 * km[0][0].abs(), "K {i}{j}");
                assert!((m - mm[i][j]).abs() < 1e-12 * mm[0][0].abs(), "M {i}{j}");
                assert!((g - gm[i][j]).abs() < 1e-12 * gm[0][0].abs(), "G {i}{j}");
            }
        }
    }

    #[test]
    fn assembly_sums_overlapping_corners() {
        let ke = bending_stiffness(2.0, 0.5);
        let k = assemble_line(3, &ke);
        assert_eq!(k.nrows(), 8);
        // Interior node: sum of the (2,2) corner of one element and the (0,0) of the next.
        assert_eq!(k[(2, 2)].to_bits(), (ke[2][2] + ke[0][0]).to_bits());
        assert_eq!(k[(0, 0)].to_bits(), ke[0][0].to_bits());
        assert_eq!(k[(7, 7)].to_bits(), ke[3][3].to_bits());
        assert_eq!(k[(0, 4)].to_bits(), 0f64.to_bits());
        // Rigid motions w = 1 and w = z cost no strain energy.
        let z: Vec<f64> = (0..8)
            .map(|i| if i % 2 == 0 { 0.25 * i as f64 } else { 1.0 })
            .collect();
        let one: Vec<f64> = (0..8).map(|i| if i % 2 == 0 { 1.0 } else { 0.0 }).collect();
        for v in [z, one] {
            let kv = &k * nalgebra::DVector::from_vec(v);
            assert!(kv.amax() < 1e-12 * ke[0][0], "{kv}");
        }
    }

    #[test]
    fn shape_function_derivatives_match_finite_differences() {
        let (h, x, e) = (1.3, 0.41, 1e-6);
        let s = shape_functions(x, h);
        let (p, m) = (shape_functions(x + e, h), shape_functions(x - e, h));
        for i in 0..4 {
            assert!((s[1][i] - (p[0][i] - m[0][i]) / (2.0 * e)).abs() < 1e-8);
            assert!((s[2][i] - (p[1][i] - m[1][i]) / (2.0 * e)).abs() < 1e-7);
        }
    }
}

/// `crates/numerics/src/integrate.rs`
mod integrate {
    use gyrobeam_numerics::expm;
    use gyrobeam_numerics::*;
    use nalgebra::DMatrix;
    use nalgebra::DVector;

    /// A damped gyroscopic pair: $\ddot q + C\dot q + (G\dot q) + Kq = 0$ in first-order
    /// form, with distinct frequencies and a skew coupling.
    fn gyroscopic() -> DMatrix<f64> {
        DMatrix::from_row_slice(
            4,
            4,
            &[
                0.0, 0.0, 1.0, 0.0, //
                0.0, 0.0, 0.0, 1.0, //
                -9.0, 0.0, -0.05, -2.0, //
                0.0, -25.0, 2.0, -0.1,
            ],
        )
    }

    /// Error at $t = 1$ of `steps` steps against $e^{A}y_0$.
    fn error(a: &DMatrix<f64>, method: LinearIntegrator, steps: usize) -> f64 {
        let y0 = DVector::from_vec(vec![1.0, -0.5, 0.2, 0.3]);
        let exact = expm(a) * &y0;
        let y = integrate_linear(a, &y0, 1.0 / steps as f64, steps, method).unwrap();
        (&y[steps] - exact).norm()
    }

    #[test]
    fn orders_against_the_matrix_exponential() {
        let a = gyroscopic();
        for (method, order) in [
            (LinearIntegrator::Rk4, 4.0),
            (LinearIntegrator::ImplicitMidpoint, 2.0),
        ] {
            let e: Vec<f64> = [50, 100, 200]
                .iter()
                .map(|&n| error(&a, method, n))
                .collect();
            for w in e.windows(2) {
                let p = (w[0] / w[1]).log2();
                assert!(
                    (p - order).abs() < 0.1,
                    "{method:?}: order {p}, errors {e:?}"
                );
            }
        }
    }

    #[test]
    fn midpoint_conserves_energy_and_is_a_stable() {
        let w = 1e4;
        let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -w * w, 0.0]);
        let y0 = DVector::from_vec(vec![1.0, 0.0]);
        let y = integrate_linear(&a, &y0, 0.01, 1000, LinearIntegrator::ImplicitMidpoint).unwrap();
        for s in &y {
            let e = 0.5 * s[1] * s[1] + 0.5 * w * w * s[0] * s[0];
            assert!((e - 0.5 * w * w).abs() < 1e-9 * w * w);
        }
        let rk = integrate_linear(&a, &y0, 0.01, 1000, LinearIntegrator::Rk4);
        assert!(matches!(rk, Err(NumericsError::Diverged { .. })));
        assert!(integrate_linear(&a, &y0, 0.0, 1, LinearIntegrator::Rk4).is_err());
    }

    #[test]
    fn rk4_step_matrix_has_fifth_order_local_error() {
        // |P(h) - e^{hA}| = O(h^5): halving h divides it by 32.
        let a = gyroscopic();
        let local =
            |h: f64| (step_matrix(&a, h, LinearIntegrator::Rk4).unwrap() - expm(&(&a * h))).norm();
        let r = local(0.02) / local(0.01);
        assert!((r.log2() - 5.0).abs() < 0.1, "ratio {r}");
    }
}

/// `crates/numerics/src/isolate.rs`
mod isolate {
    use gyrobeam_numerics::*;

    /// Roots of $(x-1)(x-1-10^{-9})(x-2)^2(x-3)$, counted exactly.
    fn count(x: f64) -> usize {
        [1.0, 1.0 + 1e-9, 2.0, 2.0, 3.0]
            .iter()
            .filter(|&&r| r < x)
            .count()
    }
    fn poly(x: f64) -> f64 {
        (x - 1.0) * (x - 1.0 - 1e-9) * (x - 2.0).powi(2) * (x - 3.0)
    }

    #[test]
    fn separates_a_close_pair_that_a_sign_scan_misses() {
        // A 0.01 sign scan sees no change across the pair at 1 and 1 + 1e-9.
        assert!(poly(0.995) * poly(1.005) > 0.0);
        let p = IsolationParams::default();
        let r1 = isolate_root(count, Some(poly), 1, 0.0, 10.0, &p).unwrap();
        let r2 = isolate_root(count, Some(poly), 2, 0.0, 10.0, &p).unwrap();
        assert_eq!((r1.multiplicity, r2.multiplicity), (1, 1));
        assert!((r1.x - 1.0).abs() <= 4e-16, "{r1:?}");
        assert!((r2.x - (1.0 + 1e-9)).abs() <= 4e-16, "{r2:?}");
    }

    #[test]
    fn reports_the_multiplicity_of_a_double_root() {
        // (x-2)^2 does not change sign: the count still finds it, twice over.
        let p = IsolationParams::default().polish(Polish::Zeroin { rtol: 1e-15 });
        for k in [3, 4] {
            let r = isolate_root(count, Some(poly), k, 0.0, 10.0, &p).unwrap();
            assert_eq!(r.multiplicity, 2, "{r:?}");
            assert!((r.x - 2.0).abs() <= 8.0 * f64::EPSILON, "{r:?}");
        }
        let r5 = isolate_root(count, Some(poly), 5, 0.0, 10.0, &p).unwrap();
        assert_eq!(r5.multiplicity, 1);
        assert!((r5.x - 3.0).abs() <= 4e-15, "{r5:?}");
        let none: Option<fn(f64) -> f64> = None;
        let c = isolate_root(count, none, 5, 0.0, 10.0, &p).unwrap();
        assert!((c.x - 3.0).abs() <= 8.0 * f64::EPSILON, "{c:?}");
    }

    #[test]
    fn a_count_that_is_not_monotone_near_a_cluster_never_inflates_the_multiplicity() {
        // A triple root at 2 whose computed count is wrong within 1e-10 of it (5 just above,
        // as a rounding-perturbed cluster's inertia can be): the count outside the band is
        // 0 below and 3 above, so the cluster holds 3 roots, never 5.
        let flicker = |x: f64| {
            if (x - 2.0).abs() < 1e-10 {
                if x > 2.0 {
                    5
                } else {
                    0
                }
            } else if x < 2.0 {
                0
            } else {
                3
            }
        };
        let none: Option<fn(f64) -> f64> = None;
        let p = IsolationParams::default();
        for k in 1..=3 {
            let r = isolate_root(flicker, none, k, 0.0, 10.0, &p).unwrap();
            assert_eq!(r.multiplicity, 3, "root {k}: {r:?}");
            assert!((r.x - 2.0).abs() <= 1e-10, "{r:?}");
        }
    }

    #[test]
    fn rejects_a_bracket_without_the_root() {
        let none: Option<fn(f64) -> f64> = None;
        let p = IsolationParams::default();
        assert!(matches!(
            isolate_root(count, none, 5, 0.0, 2.5, &p),
            Err(NumericsError::NoBracket { root: 5, .. })
        ));
        assert!(isolate_root(count, none, 0, 0.0, 2.5, &p).is_err());
        assert!(isolate_root(count, none, 1, 2.0, 1.0, &p).is_err());
    }

    #[test]
    fn first_roots_by_doubling() {
        // sqrt(x) counts the squares below x: roots 1, 4, 9, ... (the count of
        // j^2 < x, j >= 1, is ceil(sqrt x) - 1).
        let c = |x: f64| (x.sqrt().ceil() as usize).saturating_sub(1);
        let r = first_roots(c, 4, false).unwrap();
        for (j, x) in r.iter().enumerate() {
            let want = ((j + 1) * (j + 1)) as f64;
            assert!((x - want).abs() <= 4.0 * f64::EPSILON * want, "{r:?}");
        }
        let z = first_roots(|x: f64| 1 + c(x), 3, true).unwrap();
        assert_eq!(z[0].to_bits(), 0f64.to_bits());
        assert!((z[1] - 1.0).abs() < 1e-15 && (z[2] - 4.0).abs() < 1e-14);
        assert!(matches!(
            first_roots(|_| 0, 1, false),
            Err(NumericsError::NoBracket { root: 1, .. })
        ));
        // Roots hundreds of decades apart (a torsion family far below the bending modes, a
        // root near the top of the range) are bracketed: the doubling may cross the whole
        // `f64` range.
        let spread = [1e-77, 1.0, 1e300];
        let c = |x: f64| spread.iter().filter(|&&r| r < x).count();
        let r = first_roots(c, 3, false).unwrap();
        for (x, want) in r.iter().zip(spread) {
            assert!((x - want).abs() <= 4.0 * f64::EPSILON * want, "{r:?}");
        }
    }

    #[test]
    fn sign_bisection_reaches_adjacent_doubles() {
        let x = bisect_sign(|x| x * x - 2.0, 1.0, -1.0, 2.0, usize::MAX);
        assert!((x - 2f64.sqrt()).abs() <= f64::EPSILON * 2f64.sqrt());
    }
}

/// `crates/numerics/src/linspace.rs`
mod linspace {
    use gyrobeam_numerics::linspace;

    #[test]
    fn ends_are_exact_and_steps_even() {
        let v = linspace(0.1, 0.7, 7);
        assert_eq!(v.len(), 7);
        assert_eq!(v[0].to_bits(), 0.1f64.to_bits());
        assert_eq!(v[6].to_bits(), 0.7f64.to_bits());
        for w in v.windows(2) {
            assert!((w[1] - w[0] - 0.1).abs() < 1e-15);
        }
        assert_eq!(linspace(3.0, 5.0, 1), vec![3.0]);
        assert_eq!(linspace(3.0, 5.0, 0), vec![3.0]);
        // Descending grids work the same way.
        assert_eq!(linspace(1.0, -1.0, 3), vec![1.0, 0.0, -1.0]);
    }

    #[test]
    fn a_span_beyond_f64_max_stays_finite() {
        // stop - start = 2e308 overflows; the samples are the exact grid -1e308, 0, 1e308.
        assert_eq!(linspace(-1e308, 1e308, 3), vec![-1e308, 0.0, 1e308]);
        let v = linspace(f64::MAX, -f64::MAX, 5);
        assert!(v.iter().all(|x| x.is_finite()));
        assert!(v.windows(2).all(|w| w[1] < w[0]));
    }
}

/// `crates/numerics/src/quadrature.rs`
mod quadrature {
    use gyrobeam_numerics::*;

    #[test]
    fn n_point_rule_is_exact_for_degree_2n_minus_1() {
        // Reference: \int_0^1 x^k dx = 1/(k+1), exact.
        for n in 1..=8 {
            for k in 0..2 * n {
                let v = integrate_gauss_n(|x| x.powi(k as i32), 0.0, 1.0, 1, n);
                assert!((v - 1.0 / (k as f64 + 1.0)).abs() < 1e-14, "n={n} k={k}");
            }
        }
    }

    #[test]
    fn composite_rule_is_exact_to_degree_fifteen() {
        // Reference: \int_0^2 x^15 dx = 2^16/16 = 4096 exactly.
        let s: f64 = composite_rule(0.0, 2.0, 1)
            .iter()
            .map(|(x, w)| w * x.powi(15))
            .sum();
        assert!((s - 4096.0).abs() < 1e-11);
        // Two panels of x^16 on [0, 2]: exact value 2^17/17; the rule is not exact at
        // degree 16, but its error must fall with the panel count (h^16).
        let exact = 2f64.powi(17) / 17.0;
        let e1 = (integrate_gauss(|x| x.powi(16), 0.0, 2.0, 1) - exact).abs();
        let e2 = (integrate_gauss(|x| x.powi(16), 0.0, 2.0, 2) - exact).abs();
        assert!(e1 > 0.0 && e2 < e1 / 1000.0, "{e1} {e2}");
    }

    #[test]
    fn tabulated_eight_point_rule_equals_the_newton_rule() {
        let (x, w) = gauss_legendre(8);
        // One panel on [-1, 1] is the table itself (Abramowitz & Stegun table 25.4).
        let table = composite_rule(-1.0, 1.0, 1);
        let (x8, w8): (Vec<f64>, Vec<f64>) = table.into_iter().unzip();
        for i in 0..8 {
            // gauss_legendre lists nodes descending, the table ascending.
            assert!(
                (x[7 - i] - x8[i]).abs() <= 2e-16,
                "node {i}: {}",
                x[7 - i] - x8[i]
            );
            assert!(
                (w[7 - i] - w8[i]).abs() <= 1e-15,
                "weight {i}: {}",
                w[7 - i] - w8[i]
            );
        }
    }
}

/// `crates/numerics/src/whirl.rs`
mod whirl {
    use gyrobeam_numerics::*;
    use num_complex::Complex64;

    /// Sense of a sampled orbit: the sign of the shoelace area of one period.
    fn sampled(a: Complex64, b: Complex64) -> f64 {
        let n = 64;
        let pts: Vec<(f64, f64)> = (0..n)
            .map(|k| {
                let e = Complex64::from_polar(1.0, std::f64::consts::TAU * k as f64 / n as f64);
                ((a * e).re, (b * e).re)
            })
            .collect();
        (0..n)
            .map(|k| {
                let (p, q) = (pts[k], pts[(k + 1) % n]);
                p.0 * q.1 - q.0 * p.1
            })
            .sum()
    }

    #[test]
    fn agrees_with_the_sampled_orbit_and_the_real_rule() {
        let i = Complex64::new(0.0, 1.0);
        // (cos wt, sin wt): counter-clockwise.
        assert_eq!(
            ellipse_sense(Complex64::new(1.0, 0.0), -i),
            EllipseSense::CounterClockwise
        );
        for (a, b) in [
            (Complex64::new(0.3, -1.2), Complex64::new(-0.7, 0.4)),
            (Complex64::new(-2.0, 0.1), Complex64::new(0.5, 0.9)),
            (Complex64::new(0.0, 1.0), Complex64::new(3.0, 0.0)),
        ] {
            let s = sampled(a, b);
            let want = if s > 0.0 {
                EllipseSense::CounterClockwise
            } else {
                EllipseSense::Clockwise
            };
            assert_eq!(ellipse_sense(a, b), want, "{a} {b}");
        }
        // The rotor-shaft tip: forward iff f'(L) g(L) > 0.
        for (fp, g) in [(0.4, 2.0), (-0.4, 2.0), (0.4, -2.0), (-1.0, -1.0)] {
            let sense = ellipse_sense(-i * g, Complex64::new(-fp, 0.0));
            let forward = fp * g > 0.0;
            assert_eq!(sense == EllipseSense::CounterClockwise, forward, "{fp} {g}");
        }
        // In phase: a line.
        assert_eq!(
            ellipse_sense(Complex64::new(1.0, 0.0), Complex64::new(2.0, 0.0)),
            EllipseSense::Degenerate
        );
    }

    #[test]
    fn orbit_sense_is_the_plane_rule_about_any_axis() {
        let i = Complex64::new(0.0, 1.0);
        let one = Complex64::new(1.0, 0.0);
        let zero = Complex64::new(0.0, 0.0);
        // (cos wt, sin wt, 0): counter-clockwise about +z, clockwise about -z.
        let p = [one, -i, zero];
        assert_eq!(
            orbit_sense(p, [0.0, 0.0, 1.0]),
            EllipseSense::CounterClockwise
        );
        assert_eq!(orbit_sense(p, [0.0, 0.0, -2.0]), EllipseSense::Clockwise);
        // The same circle about +x in the (y, z) plane: ellipse_sense directly.
        for (a, b) in [
            (Complex64::new(0.3, -1.2), Complex64::new(-0.7, 0.4)),
            (Complex64::new(-2.0, 0.1), Complex64::new(0.5, 0.9)),
        ] {
            assert_eq!(
                orbit_sense([zero, a, b], [3.0, 0.0, 0.0]),
                ellipse_sense(a, b)
            );
        }
        // A tilted axis: the sign of -a.(Re p x Im p).
        let axis = [0.6, -0.48, 0.64];
        for p in [
            [
                Complex64::new(0.2, 0.9),
                Complex64::new(-0.4, 0.1),
                Complex64::new(1.0, -0.3),
            ],
            [
                Complex64::new(-0.7, 0.2),
                Complex64::new(0.5, 0.5),
                Complex64::new(0.1, -1.1),
            ],
        ] {
            let (re, im) = (p.map(|z| z.re), p.map(|z| z.im));
            let c = [
                re[1] * im[2] - re[2] * im[1],
                re[2] * im[0] - re[0] * im[2],
                re[0] * im[1] - re[1] * im[0],
            ];
            let s = -(axis[0] * c[0] + axis[1] * c[1] + axis[2] * c[2]);
            let want = if s > 0.0 {
                EllipseSense::CounterClockwise
            } else {
                EllipseSense::Clockwise
            };
            assert_eq!(orbit_sense(p, axis), want);
        }
        // Motion along the axis only, or a zero axis: degenerate.
        assert_eq!(
            orbit_sense([zero, zero, one], [0.0, 0.0, 1.0]),
            EllipseSense::Degenerate
        );
        assert_eq!(orbit_sense(p, [0.0; 3]), EllipseSense::Degenerate);
    }
}

/// `crates/numerics/src/zeroin.rs`
mod zeroin {
    use gyrobeam_numerics::*;

    #[test]
    fn finds_tiny_root_of_tiny_function_to_relative_precision() {
        // f(x) = 1e-300 (x - 3e-7): |f| is below any absolute tolerance everywhere.
        let r = zeroin(
            |x| 1e-300 * (x - 3e-7),
            1e-7,
            -2e-307,
            1e-6,
            7e-307,
            1e-15,
            200,
        )
        .unwrap();
        assert!((r.x - 3e-7).abs() <= 1e-15 * 3e-7, "{r:?}");
    }

    #[test]
    fn rejects_non_bracket() {
        assert!(zeroin(|x| x * x + 1.0, -1.0, 2.0, 1.0, 2.0, 1e-15, 100).is_none());
    }

    #[test]
    fn default_params_are_the_plain_iteration_and_the_step_stop_saves_evaluations() {
        // exp(x) - 3 on [0, 2]: the root ln 3 (a smooth, strongly curved function).
        let f = |x: f64| x.exp() - 3.0;
        let plain = zeroin(f, 0.0, f(0.0), 2.0, f(2.0), 1e-15, 200).unwrap();
        let with = zeroin_with(f, 0.0, f(0.0), 2.0, f(2.0), &ZeroinParams::default()).unwrap();
        assert_eq!(plain, with);
        let params = ZeroinParams::default().step_stop(1e-14, 1e-6);
        let early = zeroin_with(f, 0.0, f(0.0), 2.0, f(2.0), &params).unwrap();
        assert!(early.converged);
        assert!(early.evaluations < plain.evaluations, "{early:?} {plain:?}");
        assert!(
            (early.x - 3f64.ln()).abs() <= 1e-14 * 3f64.ln(),
            "{early:?}"
        );
        assert!(early.bracket.0 <= early.x && early.x <= early.bracket.1);
    }

    #[test]
    fn cubic_converges_superlinearly() {
        let f = |x: f64| x * x * x - 2.0;
        let r = zeroin(f, 1.0, f(1.0), 2.0, f(2.0), 1e-15, 100).unwrap();
        assert!((r.x - 2f64.cbrt()).abs() < 4e-16 * 2.0);
        assert!(r.evaluations < 15, "{r:?}");
    }
}

mod eft {
    use gyrobeam_numerics::eft::{quick_two_sum, two_prod, two_sum};

    /// The errors are exact: $1 + 2^{-60}$ rounds to 1 with error $2^{-60}$;
    /// $(1 + 2^{-30})^2 = 1 + 2^{-29} + 2^{-60}$ rounds to $1 + 2^{-29}$ with error
    /// $2^{-60}$; $3 + 2^{-55}$ to 3 with error $2^{-55}$.
    #[test]
    #[allow(clippy::float_cmp)]
    fn errors_are_exact() {
        let (s, e) = two_sum(1.0, 2f64.powi(-60));
        assert_eq!((s, e), (1.0, 2f64.powi(-60)));
        let (p, e) = two_prod(1.0 + 2f64.powi(-30), 1.0 + 2f64.powi(-30));
        assert_eq!(p, 1.0 + 2f64.powi(-29));
        assert_eq!(e, 2f64.powi(-60));
        let (s, e) = quick_two_sum(3.0, 2f64.powi(-55));
        assert_eq!((s, e), (3.0, 2f64.powi(-55)));
    }
}
