//! The characteristic function: agreement with the direct determinant of eq. (5.61), the
//! Hermitian dynamic stiffness, the uncoupled textbook limits and the root-count invariants.

use approx::assert_relative_eq;
use gyrobeam::campbell::natural_frequencies;
use gyrobeam::pde::{boundary_matrix, dynamic_stiffness, Characteristic, Model, Rotor};
use nalgebra::Matrix4;
use proptest::prelude::*;

use crate::common::{bare_beam, rel, scaled, scan_roots};

#[test]
fn closed_form_equals_direct_complex_determinant() {
    // Independent: nalgebra's LU determinant of the raw 3x3 complex boundary matrix.
    // det = 2 beta Delta (derivation in gyrobeam_pde::characteristic). Compared where the
    // raw matrix is well conditioned (beta L < 20) and away from roots.
    let m = Model::thesis();
    for &spin in &[0.0, 10.0, 1000.0, -700.0] {
        let ch = Characteristic::new(&m, spin).unwrap();
        for i in 0..200 {
            let w = 0.05 * 1.04_f64.powi(i);
            let (x, _) = ch.wavenumbers(w);
            if x > 20.0 {
                break;
            }
            let det = boundary_matrix(&m, spin, w).determinant();
            let beta = x / m.beam().length_m;
            let closed = 2.0 * beta * ch.delta_unscaled(w);
            // The imaginary part vanishes: the determinant is real for real w.
            assert!(det.im.abs() <= 1e-12 * det.norm(), "w {w}: {det}");
            // Rounding bound of the raw determinant: a few eps times the sum of the magnitudes
            // of its expansion terms (which cancel down to Delta by a factor ~cosh x).
            let (b, r) = (&m.beam(), &m.rotor());
            let ch_x = x.cosh();
            let beta2 = w * (b.polar_inertia_per_length_kg_m / b.gj_n_m2).sqrt();
            let g = w * r.spin_inertia_kg_m2 * spin.abs();
            let row1 = (b.ei_in_plane_n_m2 * beta * beta
                + w * w * r.transverse_inertia_kg_m2 * beta)
                * ch_x;
            let row2 = (b.ei_in_plane_n_m2 * beta.powi(3) + w * w * r.mass_kg) * ch_x;
            let row3 = b.gj_n_m2 * beta2 + w * w * r.transverse_inertia_kg_m2;
            let scale = row1 * row2 * row3 + g * g * beta * ch_x * row2;
            let err = (det.re - closed).abs();
            assert!(
                err <= 1e-9 * closed.abs() || err <= 64.0 * f64::EPSILON * scale,
                "spin {spin} w {w}: direct {} closed {closed}",
                det.re
            );
        }
    }
}

#[test]
fn dynamic_stiffness_is_hermitian_and_its_determinant_matches() {
    // det H = -Delta / ((1 + cos x cosh x) cos y) (Schur complement of the boundary matrix).
    let m = Model::thesis();
    let ch = Characteristic::new(&m, 1000.0).unwrap();
    for &w in &[0.3, 2.0, 7.7, 25.0, 60.0] {
        let h = dynamic_stiffness(&m, 1000.0, w);
        assert!((h - h.adjoint()).norm() <= 1e-12 * h.norm());
        let (x, y) = ch.wavenumbers(w);
        let expected = -ch.delta_unscaled(w) / ((1.0 + x.cos() * x.cosh()) * y.cos());
        assert_relative_eq!(h.determinant().re, expected, max_relative = 1e-8);
    }
}

/// Textbook frequency equation of a uniform free beam with tip mass `mr` and tip rotary
/// inertia `jt` at z = L: the 4x4 real determinant of the boundary conditions in the basis
/// (sin, cos, sinh, cosh)(beta z). Independent of the crate's algebra.
fn tip_mass_beam_det(m: &Model, w: f64) -> f64 {
    let b = &m.beam();
    let beta = (b.mass_per_length_kg_m * w * w / b.ei_in_plane_n_m2).powf(0.25);
    let l = b.length_m;
    let x = beta * l;
    let (s, c, sh, ch) = (x.sin(), x.cos(), x.sinh(), x.cosh());
    let ei = b.ei_in_plane_n_m2;
    let (mr, jt) = (m.rotor().mass_kg, m.rotor().transverse_inertia_kg_m2);
    // rows: f''(0), f'''(0), EI f''(L) - w^2 J f'(L), EI f'''(L) + w^2 M f(L)
    let f = [s, c, sh, ch];
    let f1 = [beta * c, -beta * s, beta * ch, beta * sh];
    let f2 = [
        -beta * beta * s,
        -beta * beta * c,
        beta * beta * sh,
        beta * beta * ch,
    ];
    let f3 = [
        -beta.powi(3) * c,
        beta.powi(3) * s,
        beta.powi(3) * ch,
        beta.powi(3) * sh,
    ];
    let mut a = Matrix4::zeros();
    for k in 0..4 {
        a[(0, k)] = [0.0, -1.0, 0.0, 1.0][k];
        a[(1, k)] = [-1.0, 0.0, 1.0, 0.0][k];
        a[(2, k)] = ei * f2[k] - w * w * jt * f1[k];
        a[(3, k)] = ei * f3[k] + w * w * mr * f[k];
    }
    a.determinant()
}

/// Textbook torsion with tip inertia: tan(beta2 L) = -I_T w / sqrt(I_P GJ).
fn tip_inertia_shaft(m: &Model, w: f64) -> f64 {
    let b = &m.beam();
    let y = w * (b.polar_inertia_per_length_kg_m / b.gj_n_m2).sqrt() * b.length_m;
    y.sin() * (b.polar_inertia_per_length_kg_m * b.gj_n_m2).sqrt()
        + m.rotor().transverse_inertia_kg_m2 * w * y.cos()
}

#[test]
fn zero_spin_is_the_union_of_the_uncoupled_textbook_problems() {
    let m = Model::thesis();
    // Reference roots: sign-change scans of the two textbook equations (the grid is far
    // finer than any gap between roots of one family). The raw 4x4 bending determinant
    // loses ~log10(cosh x) digits, so it is used only up to x = beta L = 12 (w = 40 rad/s,
    // ~5 digits lost); the torsion equation has no such loss.
    let wmax = 40.0;
    let mut reference = scan_roots(|w| tip_mass_beam_det(&m, w), 1e-3, wmax, 40_000);
    reference.extend(scan_roots(|w| tip_inertia_shaft(&m, w), 1e-3, wmax, 40_000));
    reference.sort_by(f64::total_cmp);
    let n = reference.len();
    assert!(n >= 4, "{n}");
    let ours = natural_frequencies(&m, 0.0, n + 1).unwrap();
    assert!(
        ours[0].omega_rad_s == 0.0,
        "mode 1 is the 0 Hz rotation at zero spin"
    );
    for (k, r) in reference.iter().enumerate() {
        let w = ours[k + 1].omega_rad_s;
        assert!(rel(w, *r) < 1e-10, "mode {}: {w} vs textbook {r}", k + 2);
    }
}

#[test]
fn rotor_removed_gives_free_free_beam_and_shaft() {
    // Textbook free-free beam roots beta L (e.g. Blevins, Formulas for Natural Frequency
    // and Mode Shape, table 8-1) and free-free shaft y = n pi.
    let bl = [
        4.730_040_7,
        7.853_204_6,
        10.995_607_8,
        14.137_165_5,
        17.278_759_6,
    ];
    let m = bare_beam();
    let b = &m.beam();
    let mut reference: Vec<f64> = bl
        .iter()
        .map(|x| (x / b.length_m).powi(2) * (b.ei_in_plane_n_m2 / b.mass_per_length_kg_m).sqrt())
        .collect();
    let wt = |n: f64| {
        n * std::f64::consts::PI / b.length_m * (b.gj_n_m2 / b.polar_inertia_per_length_kg_m).sqrt()
    };
    reference.extend((1..=4).map(|n| wt(n as f64)));
    reference.sort_by(f64::total_cmp);
    let cutoff = reference[4]; // all modes below this are in the list
    let ours = natural_frequencies(&m, 123.0, 12).unwrap(); // spin is irrelevant with I_S = 0
    assert!(ours[0].omega_rad_s == 0.0);
    for (k, r) in reference.iter().take_while(|r| **r <= cutoff).enumerate() {
        // The table's 8 figures limit the agreement to ~1e-8.
        assert!(
            rel(ours[k + 1].omega_rad_s, *r) < 3e-8,
            "mode {} {:?} vs {r}",
            k + 2,
            ours[k + 1]
        );
    }
}

#[test]
fn frequencies_are_even_in_spin_and_whirl_flips() {
    let m = Model::thesis();
    for &spin in &[0.5, 10.0, 1000.0, 5000.0] {
        let p = natural_frequencies(&m, spin, 12).unwrap();
        let q = natural_frequencies(&m, -spin, 12).unwrap();
        for (a, b) in p.iter().zip(&q) {
            assert!(rel(a.omega_rad_s, b.omega_rad_s) < 1e-14, "{a:?} {b:?}");
            assert_ne!(a.whirl, b.whirl);
        }
    }
}

#[test]
fn nutation_root_matches_rigid_gyroscope_at_low_spin() {
    // Closed form for a rigid body with a rotor: w = I_S Omega / sqrt(J_2 J_3); the beam's
    // flexibility corrects it by O((w/w_elastic)^2), below 1e-12 at these spins.
    let m = Model::thesis();
    for &spin in &[1e-300, 1e-100, 1e-9, 1e-3] {
        let f = natural_frequencies(&m, spin, 2).unwrap();
        let rigid = m.rigid_nutation_rad_s(spin);
        assert!(
            rel(f[0].omega_rad_s, rigid) < 1e-10,
            "spin {spin}: {} vs {rigid}",
            f[0].omega_rad_s
        );
    }
    // The flexible correction grows as spin^2 (measured ~5e-9 at 0.1 rad/s): check the
    // scaling, which an error in the root would not follow.
    let d = |spin: f64| {
        rel(
            natural_frequencies(&m, spin, 1).unwrap()[0].omega_rad_s,
            m.rigid_nutation_rad_s(spin),
        )
    };
    let ratio = d(0.1) / d(0.01);
    assert!(
        (ratio / 100.0 - 1.0).abs() < 0.05,
        "correction ratio {ratio}"
    );
    // The figure: about 2.5e-7 Hz at 1e-3 rad/s.
    let hz = natural_frequencies(&m, 1e-3, 1).unwrap()[0].frequency_hz;
    assert!((2.4e-7..2.6e-7).contains(&hz), "{hz}");
}

#[test]
fn high_modes_are_finite_and_ordered() {
    // beta L reaches ~700 (cosh overflows in the raw form) without trouble.
    let m = Model::thesis();
    let f = natural_frequencies(&m, 1000.0, 2000).unwrap();
    let ch = Characteristic::new(&m, 1000.0).unwrap();
    assert!(ch.wavenumbers(f[1999].omega_rad_s).0 > 150.0);
    for w in f.windows(2) {
        assert!(w[0].omega_rad_s < w[1].omega_rad_s, "{w:?}");
    }
    // The count certifies the total: exactly 2000 roots below the last one (plus a hair).
    let last = f[1999].omega_rad_s;
    assert_eq!(ch.evaluate(last * (1.0 + 1e-12)).count, 2000);
    assert_eq!(ch.evaluate(last * (1.0 - 1e-12)).count, 1999);
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, .. ProptestConfig::default() })]

    /// Wittrick-Williams invariants on random models: the count never decreases, and
    /// sign(Delta) * (-1)^N is constant (Delta changes sign exactly where N jumps by an
    /// odd number).
    #[test]
    fn count_is_monotone_and_tracks_sign_changes(
        l in 0.3f64..3.0, mm in 0.3f64..3.0, ei in 0.1f64..10.0, gj in 0.1f64..10.0,
        ip in 0.3f64..3.0, mr in 0.0f64..20.0, is in 0.0f64..20.0, it in 0.0f64..20.0,
        spin in -3000.0f64..3000.0,
    ) {
        let m = scaled([l, mm, ei, gj, ip, mr, is, it]);
        let ch = Characteristic::new(&m, spin).unwrap();
        let w1 = natural_frequencies(&m, spin, 12).unwrap()[11].omega_rad_s;
        let mut prev = ch.evaluate(w1 * 1e-9);
        let parity = |s: &gyrobeam::pde::Sample| (s.value > 0.0) ^ (s.count % 2 == 1);
        let p0 = parity(&prev);
        for i in 1..=4000 {
            let w = w1 * 1.2 * i as f64 / 4000.0;
            let s = ch.evaluate(w);
            prop_assert!(s.count >= prev.count, "count fell at {} ({} -> {})", w, prev.count, s.count);
            if s.value != 0.0 {
                prop_assert_eq!(parity(&s), p0, "parity broke at w = {}", w);
            }
            prev = s;
        }
    }
}

#[test]
fn zero_rotor_terms_are_allowed() {
    let mut r = *Model::thesis().rotor();
    r.transverse_inertia_kg_m2 = 0.0;
    let m = Model::new(*Model::thesis().beam(), r).unwrap();
    let f = natural_frequencies(&m, 1000.0, 5).unwrap();
    assert!(f
        .iter()
        .all(|x| x.omega_rad_s.is_finite() && x.omega_rad_s > 0.0));
    let m = Model::new(*Model::thesis().beam(), Rotor { mass_kg: 0.0, ..r }).unwrap();
    assert!(natural_frequencies(&m, 1000.0, 5).is_ok());
}
