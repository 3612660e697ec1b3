//! The shared numerics against independent references: root counts against fine sign
//! scans and textbook roots, integrators against the matrix exponential, mode-shape
//! derivatives against finite differences.

use gyrobeam::campbell::natural_frequencies;
use gyrobeam::pde::functions::clamped_free_count;
use gyrobeam::pde::{Characteristic, ModeShape, Model};
use gyrobeam_fe::out_of_plane::OutOfPlaneModel;
use gyrobeam_hybrid::modes::cantilever_root;
use gyrobeam_numerics::{expm, integrate_linear, LinearIntegrator};
use gyrobeam_outofplane::tip_beam::{ModeKind, TipLoadedBeam};
use nalgebra::{DMatrix, DVector};

use crate::common::scan_roots;

/// Free-free roots of $\cos x\cosh x = 1$ (Blevins, Formulas for Natural Frequency and Mode
/// Shape, table 8-1; high-precision values).
const FREE_FREE: [f64; 5] = [
    4.730_040_744_862_704,
    7.853_204_624_095_838,
    10.995_607_838_001_671,
    14.137_165_491_257_464,
    17.278_759_657_399_48,
];
/// Clamped-free roots of $1 + \cos x\cosh x = 0$ (same table).
const CANTILEVER: [f64; 5] = [
    1.875_104_068_711_961,
    4.694_091_132_974_175,
    7.854_757_438_237_613,
    10.995_540_734_875_467,
    14.137_168_391_046_47,
];

fn tip_beam(mu: f64, j: f64) -> TipLoadedBeam {
    let (l, m) = (2.0, 3.0);
    TipLoadedBeam {
        length_m: l,
        mass_per_length_kg_m: m,
        ei_n_m2: 7.0,
        tip_mass_kg: mu * m * l,
        tip_inertia_kg_m2: j * m * l.powi(3),
    }
}

/// Bare beam: the count's roots are the textbook free-free roots.
#[test]
fn tip_beam_roots_without_tip_load_are_the_free_free_roots() {
    let modes = tip_beam(0.0, 0.0).modes(5).unwrap();
    assert_eq!(modes[0].kind, ModeKind::Translation);
    assert_eq!(modes[1].kind, ModeKind::Rotation);
    for (m, want) in modes[2..].iter().zip(FREE_FREE) {
        assert!(
            (m.beta_l - want).abs() < 1e-12 * want,
            "{} vs {want}",
            m.beta_l
        );
    }
}

/// A huge tip mass and tip inertia clamp the tip: the roots tend to the cantilever's
/// (the error is O(1/(j x^3)) = O(1e-10) here).
#[test]
fn tip_beam_roots_with_a_rigid_tip_are_the_cantilever_roots() {
    let modes = tip_beam(1e10, 1e10).modes(5).unwrap();
    for (m, want) in modes[2..].iter().zip(CANTILEVER) {
        assert!(
            (m.beta_l - want).abs() < 1e-8 * want,
            "{} vs {want}",
            m.beta_l
        );
    }
}

/// The Wittrick-Williams count against an independent route: the sign changes of the
/// boundary-matrix determinant on a grid 100 times finer than the old 0.01 scan (plus the
/// two rigid modes), at every grid point not within rounding of a root.
#[test]
fn tip_beam_count_matches_a_fine_sign_scan() {
    for (mu, j) in [
        (0.0, 0.0),
        (0.0349, 0.0013),
        (1.0, 0.0),
        (0.0, 1.0),
        (5.0, 2.0),
    ] {
        let beam = tip_beam(mu, j);
        let (a, b) = (0.01, 40.0);
        let roots = scan_roots(|x| beam.characteristic(x), a, b, 400_000);
        assert!(roots.len() >= 10, "mu {mu} j {j}: {roots:?}");
        for i in 0..2000 {
            let x = a + (b - a) * (i as f64 + 0.5) / 2000.0;
            if roots.iter().any(|r| (r - x).abs() < 1e-9) {
                continue;
            }
            let below = roots.iter().filter(|&&r| r < x).count();
            assert_eq!(beam.count(x), 2 + below, "mu {mu} j {j} x {x}");
        }
        // And the modes are the scanned roots, in order.
        let modes = beam.modes(roots.len().min(10)).unwrap();
        for (m, r) in modes[2..].iter().zip(&roots) {
            assert!(
                (m.beta_l - r).abs() < 1e-12 * r,
                "mu {mu} j {j}: {} vs {r}",
                m.beta_l
            );
        }
    }
}

/// The clamped-free count (J0 of both Wittrick-Williams counts, and hybrid's cantilever
/// roots) against the textbook roots and a fine scan of $1 + \cos x\cosh x$.
#[test]
fn clamped_free_count_and_cantilever_roots() {
    for (n, want) in CANTILEVER.iter().enumerate() {
        assert!(
            (cantilever_root(n + 1) - want).abs() < 1e-13,
            "root {}",
            n + 1
        );
        assert_eq!(clamped_free_count(want - 1e-9), n);
        assert_eq!(clamped_free_count(want + 1e-9), n + 1);
    }
    let roots = scan_roots(|x| x.cos() + 1.0 / x.cosh(), 0.0, 60.0, 60_000);
    for i in 0..3000 {
        let x = 60.0 * (i as f64 + 0.5) / 3000.0;
        let below = roots.iter().filter(|&&r| r < x).count();
        assert_eq!(clamped_free_count(x), below, "x {x}");
    }
}

/// First-order form of $M\ddot q + Kq = 0$.
fn state_matrix(m: &DMatrix<f64>, k: &DMatrix<f64>) -> DMatrix<f64> {
    let n = m.nrows();
    let mk = -m.clone().cholesky().unwrap().inverse() * k;
    let mut a = DMatrix::zeros(2 * n, 2 * n);
    for i in 0..n {
        a[(i, n + i)] = 1.0;
        for j in 0..n {
            a[(n + i, j)] = mk[(i, j)];
        }
    }
    a
}

/// RK4 and the implicit midpoint rule on the free-free out-of-plane FE beam (two rigid
/// modes, so $A$ is defective) against the exact propagator $e^{AT}$: the errors fall at
/// the methods' orders, 4 and 2.
#[test]
fn integrators_converge_to_the_matrix_exponential_at_their_orders() {
    let fe = OutOfPlaneModel::new(&Model::thesis(), 3).unwrap();
    let a = state_matrix(&fe.mass, &fe.stiffness);
    let n = a.nrows();
    let mut y0 = DVector::zeros(n);
    y0[n / 2 - 2] = 1e-3; // tip deflection
    y0[n - 1] = 2e-3; // tip slope rate
    let t = 0.05;
    let exact = expm(&(&a * t)) * &y0;
    // The fastest mode of 3 elements: w dt must stay in RK4's asymptotic range.
    let w_max = a.norm().sqrt();
    for (method, order) in [
        (LinearIntegrator::Rk4, 4.0),
        (LinearIntegrator::ImplicitMidpoint, 2.0),
    ] {
        let err: Vec<f64> = [1, 2, 4]
            .iter()
            .map(|&k| {
                // w_max dt <= 0.1 on the coarsest grid: the asymptotic range of both.
                let steps = ((t * w_max * 10.0).ceil() as usize) * k;
                let y = integrate_linear(&a, &y0, t / steps as f64, steps, method).unwrap();
                (&y[steps] - &exact).norm() / exact.norm()
            })
            .collect();
        for w in err.windows(2) {
            let p = (w[0] / w[1]).log2();
            assert!(
                (p - order).abs() < 0.15,
                "{method:?}: order {p}, errors {err:?}"
            );
        }
    }
}

/// The closed-form mode shapes' derivatives against central differences of the shapes
/// themselves: $f'$, $f''$, $f'''$ from $f$, $f'$, $f''$ and $g'$ from $g$. With
/// $h = 10^{-4}L$ the truncation error is $(\beta h)^2/6 < 10^{-6}$ of the derivative's scale.
#[test]
fn mode_shape_derivatives_match_central_differences() {
    let m = Model::thesis();
    let l = m.beam().length_m;
    let h = 1e-4 * l;
    for spin in [10.0, 1000.0, -3000.0] {
        let ch = Characteristic::new(&m, spin).unwrap();
        for f in natural_frequencies(&m, spin, 8).unwrap() {
            if f.omega_rad_s <= 0.0 {
                continue;
            }
            let s = ModeShape::new(&m, spin, f.omega_rad_s).unwrap();
            let (x, y) = ch.wavenumbers(f.omega_rad_s);
            let (kb, kt) = (x / l, (y / l).max(1.0 / l));
            let zs: Vec<f64> = (1..20).map(|i| l * i as f64 / 20.0).collect();
            let fmax = zs.iter().map(|&z| s.bending(z).abs()).fold(0.0, f64::max);
            let gmax = zs.iter().map(|&z| s.torsion(z).abs()).fold(0.0, f64::max);
            let cd = |g: &dyn Fn(f64) -> f64, z: f64| (g(z + h) - g(z - h)) / (2.0 * h);
            for &z in &zs {
                let checks = [
                    (s.bending_slope(z), cd(&|z| s.bending(z), z), kb * fmax),
                    (
                        s.bending_curvature(z),
                        cd(&|z| s.bending_slope(z), z),
                        kb * kb * fmax,
                    ),
                    (
                        s.bending_third_derivative(z),
                        cd(&|z| s.bending_curvature(z), z),
                        kb.powi(3) * fmax,
                    ),
                    (s.torsion_slope(z), cd(&|z| s.torsion(z), z), kt * gmax),
                ];
                for (k, (exact, fd, scale)) in checks.iter().enumerate() {
                    assert!(
                        (exact - fd).abs() <= 1e-5 * scale,
                        "spin {spin} mode {} z {z} derivative {k}: {exact} vs {fd}",
                        f.index
                    );
                }
            }
        }
    }
}

/// The banded, rigid-deflated $LDL^H$ count of the full consistent model against the
/// inertia of the dense $H(\omega) = K - \omega^2M + i\omega G$ (assembled independently from
/// `consistent_model`'s matrices, no deflation) by a dense symmetric eigen-decomposition
/// of its real $2n$ embedding, at the midpoints between successive certified roots, where
/// the dense eigenvalues are far from zero. $N = \nu(H) - 2$ at nonzero spin.
#[test]
fn banded_count_matches_dense_inertia_on_a_small_mesh() {
    use gyrobeam_fe::{consistent_model, BandedGyroscopicModel};
    let m = Model::thesis();
    let ne = 4;
    let s = consistent_model(&m, ne).unwrap();
    let banded = BandedGyroscopicModel::new(&m, ne).unwrap();
    let (nb, nt) = (s.bending_dofs(), s.torsion_dofs());
    let n = nb + nt;
    for spin in [10.0, 1000.0] {
        let hs = m.rotor().spin_inertia_kg_m2 * spin;
        let roots = banded.frequencies_rad_s(spin, 12).unwrap();
        for k in 1..roots.len() {
            let w = 0.5 * (roots[k - 1] + roots[k]);
            // Real and imaginary parts of H; G couples the tip slope and the tip twist.
            let mut re = DMatrix::zeros(n, n);
            re.view_mut((0, 0), (nb, nb))
                .copy_from(&(&s.bending.stiffness - &s.bending.mass * (w * w)));
            re.view_mut((nb, nb), (nt, nt))
                .copy_from(&(&s.torsion.stiffness - &s.torsion.mass * (w * w)));
            let mut im = DMatrix::zeros(n, n);
            let (a, b) = (s.tip_slope_dof, nb + s.tip_twist_dof);
            im[(a, b)] = w * hs;
            im[(b, a)] = -w * hs;
            let mut big = DMatrix::zeros(2 * n, 2 * n);
            big.view_mut((0, 0), (n, n)).copy_from(&re);
            big.view_mut((n, n), (n, n)).copy_from(&re);
            big.view_mut((0, n), (n, n)).copy_from(&(-&im));
            big.view_mut((n, 0), (n, n)).copy_from(&im);
            let eig = nalgebra::SymmetricEigen::new(big).eigenvalues;
            let scale = eig.amax();
            assert!(
                eig.iter().all(|e| e.abs() > 1e-10 * scale),
                "spin {spin} w {w}: an eigenvalue at rounding from zero"
            );
            let nu = eig.iter().filter(|&&e| e < 0.0).count() / 2;
            assert_eq!(nu - 2, k, "spin {spin} w {w}");
            assert_eq!(banded.count(spin, w), k, "spin {spin} w {w}");
        }
    }
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(24))]
    /// For any tip mass and tip inertia the count is non-decreasing and equals two plus the
    /// sign changes of the boundary determinant (an independent route) below each sample.
    #[test]
    fn tip_beam_count_is_monotone_and_agrees_with_the_determinant(
        mu in 0.0f64..10.0,
        j in 0.0f64..10.0,
    ) {
        let beam = tip_beam(mu, j);
        let (a, b) = (0.01, 25.0);
        let roots = scan_roots(|x| beam.characteristic(x), a, b, 50_000);
        let mut last = 2;
        for i in 0..500 {
            let x = a + (b - a) * (i as f64 + 0.5) / 500.0;
            if roots.iter().any(|r| (r - x).abs() < 1e-9) {
                continue;
            }
            let n = beam.count(x);
            proptest::prop_assert!(n >= last, "x {}: {} after {}", x, n, last);
            proptest::prop_assert_eq!(n, 2 + roots.iter().filter(|&&r| r < x).count());
            last = n;
        }
    }
}
