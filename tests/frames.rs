//! Floating frames (thesis chapter 2-3): generic mass-element code against closed forms
//! derived independently in `gyrobeam_frames::hinge`, and invariants by proptest.

use gyrobeam_frames::body::mass_properties;
use gyrobeam_frames::hinge::{self, HingeExample, KAPPA};
use gyrobeam_frames::{
    first_order_rates, frame_history, tisserand, BodyFile, DeformationPath, FramesError,
    MassElement, PiecewiseLinearPath, PlanarBody,
};
use proptest::prelude::*;

const SQRT2: f64 = std::f64::consts::SQRT_2;

fn alphas() -> Vec<f64> {
    (1..=20).map(|i| 0.05 * i as f64).collect()
}

#[test]
fn hinge_first_order_rates_are_two_minus_sqrt2_for_all_three_frames() {
    // Reference: J1/(J1+J2) = (1/3)/(1/3 + 1/(3 sqrt2)) = 2 - sqrt2, derived by hand.
    let ex = HingeExample::unit();
    let r = first_order_rates(&ex.body(), &ex.path(1.0), &ex.body_two()).unwrap();
    let exact = 2.0 - SQRT2;
    assert!((r.tisserand - exact).abs() < 1e-14);
    assert!((r.buckens - exact).abs() < 1e-14);
    assert!((r.principal_axis - exact).abs() < 1e-14);
    assert!((r.rigid_body_mode - exact).abs() < 1e-14);
    assert!(r.locally_attached.abs() < 1e-15);
    // The thesis prints 0.586 (eqs. 2.31, 2.36, 2.41): agrees to its 3 digits.
    assert!((r.tisserand - 0.586).abs() < 5e-4);
    // The thesis prints 0.476 for the principal axes (eq. 2.40): wrong; its own eq. 2.39
    // linearises to 0.5856, within rounding of its 4-digit coefficients of 2 - sqrt2.
    assert!((r.principal_axis - 0.476).abs() > 0.1);
    assert!((hinge::thesis_eq_2_39_first_order() - exact).abs() < 5e-4);
}

#[test]
fn hinge_finite_angles_match_closed_forms() {
    // Reference: closed forms in hinge.rs (integral of the re-derived Pfaffian 2.30,
    // tan form of 2.35, atan2 form of 2.39), a derivation independent of the generic
    // mass-element code it is compared with.
    let ex = HingeExample::unit();
    let a = alphas();
    let h = frame_history(&ex.body(), &ex.path(1.0), &ex.body_two(), &a).unwrap();
    for (k, &al) in a.iter().enumerate() {
        assert!((h.tisserand_beta_rad[k] - ex.tisserand_closed_form(al)).abs() < 1e-12);
        assert!((h.buckens_beta_rad[k] - ex.buckens_closed_form(al)).abs() < 1e-12);
        assert!((h.principal_axis_beta_rad[k] - ex.principal_closed_form(al)).abs() < 1e-12);
        assert!((h.rigid_body_mode_beta_rad[k] - h.buckens_beta_rad[k]).abs() < 1e-12);
        assert!(h.locally_attached_beta_rad[k].abs() < 1e-14);
    }
    // Ordering at finite alpha (measured, then explained in hinge.rs docs): the
    // principal-axis frame turns MORE than Tisserand, contrary to the thesis' sentence
    // after eq. 2.41. At alpha = 1: 0.6006 vs 0.5913.
    let last = a.len() - 1;
    assert!(h.principal_axis_beta_rad[last] > h.buckens_beta_rad[last]);
    assert!(h.buckens_beta_rad[last] > h.tisserand_beta_rad[last]);
}

#[test]
fn hinge_centre_of_mass_offset_is_kappa_not_quarter() {
    // Reference: the centre of mass of the Gauss-point body, computed directly.
    let ex = HingeExample::unit();
    let body = ex.body();
    let path = ex.path(1.0);
    let mut u = vec![[0.0; 2]; body.len()];
    for &al in &[0.3, 1.0] {
        path.displacement(al, &mut u);
        let c = body.mass_properties(&body.positions(&u)).centre_m;
        let r = ex.hinge_from_centre_m(al);
        assert!((c[0] + r[0]).abs() < 1e-15 && (c[1] + r[1]).abs() < 1e-15);
        // The thesis' eq. 2.25 (kappa = 1/4) misplaces it by (1/4 - kappa) l sin(alpha).
        let thesis_y = -0.25 * al.sin();
        assert!((thesis_y + c[1]).abs() > 0.04 * al.sin());
    }
    assert!((KAPPA - 1.0 / (2.0 * (1.0 + SQRT2))).abs() < 1e-16);
}

#[test]
fn thesis_pfaffian_as_printed_contradicts_its_first_order_result() {
    // Reference: the thesis' own eq. 2.30 coefficients, evaluated at alpha = 0.
    assert!((hinge::thesis_eq_2_30_rate(0.0) - 0.6271).abs() < 1e-4);
    let (a, i) = HingeExample::unit().pfaffian_coefficients(0.0);
    assert!((a / i - (2.0 - SQRT2)).abs() < 1e-15);
}

#[test]
fn tisserand_frame_has_zero_internal_angular_momentum() {
    // Independent check of the quadrature: differentiate the computed beta(s) by a
    // central difference (error O(h^2) ~ 1e-10) and compare with a(s)/I(s).
    let ex = HingeExample::unit();
    let (body, path) = (ex.body(), ex.path(1.0));
    let h = 1e-5;
    for &s in &[0.2, 0.5, 0.9] {
        let b = tisserand::angles(&body, &path, &[s - h, s + h], 16).unwrap();
        let fd = (b[1] - b[0]) / (2.0 * h);
        assert!((fd - tisserand::rate(&body, &path, s).unwrap()).abs() < 1e-8);
    }
    // Refinement: 16 and 64 panels agree.
    let coarse = tisserand::angles(&body, &path, &[1.0], 16).unwrap()[0];
    let fine = tisserand::angles(&body, &path, &[1.0], 64).unwrap()[0];
    assert!((coarse - fine).abs() < 1e-14);
}

#[test]
fn mode_shape_constraint_example() {
    // References: omega^2 = k/I_e (derived from momentum elimination, hinge docs);
    // the deformational mode's theta_1 = J2/(J1+J2) = sqrt2 - 1, theta_2 = -(2 - sqrt2),
    // y_h = -kappa l; int x phi0 dm = (J1+J2)/l = (1 + 1/sqrt2)/3 m l^2.
    let ex = HingeExample {
        length_m: 2.0,
        mass_per_length_kg_m: 3.0,
    };
    let m = ex.free_free_modes(50.0).unwrap();
    let rel = (m.frequency_rad_s[2] - m.frequency_closed_form_rad_s).abs()
        / m.frequency_closed_form_rad_s;
    assert!(rel < 1e-13);
    let (l, mpl) = (2.0, 3.0);
    assert!((m.deformational[0] + KAPPA * l).abs() < 1e-13);
    assert!((m.deformational[1] + (2.0 - SQRT2)).abs() < 1e-13);
    assert!((m.deformational[2] - (SQRT2 - 1.0)).abs() < 1e-13);
    let scale = m.modal_mass[0][0].max(m.modal_mass[1][1]);
    for i in 0..3 {
        for j in 0..3 {
            if i != j {
                assert!(m.modal_mass[i][j].abs() < 1e-13 * scale, "({i},{j})");
            }
        }
    }
    let expected = (1.0 + 1.0 / SQRT2) / 3.0 * mpl * l * l;
    assert!((m.tisserand_coefficients[1] - expected).abs() < 1e-13 * expected);
    assert!(m.tisserand_coefficients[2].abs() < 1e-13 * expected);
    assert!(m.tisserand_coefficients[0].abs() < 1e-13 * expected);
    assert!(m.centre_of_mass_coefficients[1].abs() < 1e-13);
    // The thesis' eq. 3.28 prints 2.218 m l^2 = 26.6 here; the derived value is 6.83.
    assert!((m.tisserand_coefficients[1] - 2.218 * mpl * l * l).abs() > 10.0);
    // The thesis' phi^1 (offset -l/4) is not orthogonal to translation: int phi dm != 0.
    let thesis_mode = [-0.25 * l, -0.586, 0.414];
    let mm = ex.mass_matrix();
    let cm: f64 = (0..3).map(|j| mm[(0, j)] * thesis_mode[j]).sum();
    assert!(cm.abs() > 0.1 * mpl * l * l);
}

#[test]
fn body_file_errors_name_the_field() {
    let bad_mass = r#"{"elements":[{"x_m":0,"y_m":0,"mass_kg":1},{"x_m":1,"y_m":0,"mass_kg":-2}],
        "path":[{"displacements_m":[[0,0],[0,0.1]]}]}"#;
    let e = BodyFile::parse(bad_mass).unwrap_err();
    assert_eq!(
        e.to_string(),
        "elements[1].mass_kg must be finite and > 0, got -2"
    );
    let short = r#"{"elements":[{"x_m":0,"y_m":0,"mass_kg":1},{"x_m":1,"y_m":0,"mass_kg":2}],
        "path":[{"displacements_m":[[0,0]]}]}"#;
    assert!(matches!(
        BodyFile::parse(short).unwrap_err(),
        FramesError::LengthMismatch {
            expected: 2,
            found: 1,
            ..
        }
    ));
}

/// A rigid rotation by `theta * s` of the whole body as a sampled path.
fn rigid_rotation(body: &PlanarBody, theta: f64, steps: usize) -> PiecewiseLinearPath {
    let st = body.stations();
    let c = mass_properties(&body.masses(), &st).centre_m;
    let states = (1..=steps)
        .map(|k| {
            let a = theta * k as f64 / steps as f64;
            st.iter()
                .map(|p| {
                    let (x, y) = (p[0] - c[0], p[1] - c[1]);
                    [a.cos() * x - a.sin() * y - x, a.sin() * x + a.cos() * y - y]
                })
                .collect()
        })
        .collect();
    PiecewiseLinearPath::new(body.len(), states).unwrap()
}

fn arb_body() -> impl Strategy<Value = PlanarBody> {
    prop::collection::vec((-2.0..2.0f64, -1.0..1.0f64, 0.1..3.0f64), 3..8).prop_map(|v| {
        PlanarBody::new(
            v.into_iter()
                .map(|(x, y, m)| MassElement {
                    x_m: x,
                    y_m: y,
                    mass_kg: m,
                })
                .collect(),
        )
        .unwrap()
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// Every frame follows a rigid rotation exactly. A piecewise-linear rotation path is
    /// not rigid between samples, so only the holonomic frames are exact; the Tisserand
    /// frame's path dependence shrinks as the samples are refined (second order).
    #[test]
    fn frames_follow_rigid_rotation(body in arb_body(), theta in -0.8..0.8f64) {
        let p = body.mass_properties(&body.stations()).second_moments_kg_m2;
        prop_assume!((p[0] - p[1]).abs() + 2.0 * p[2].abs() > 0.05 * (p[0] + p[1]));
        let path = rigid_rotation(&body, theta, 200);
        let all: Vec<usize> = (0..body.len()).collect();
        let h = frame_history(&body, &path, &all, &[path.end()]).unwrap();
        prop_assert!((h.buckens_beta_rad[0] - theta).abs() < 1e-12);
        prop_assert!((h.rigid_body_mode_beta_rad[0] - theta).abs() < 1e-12);
        prop_assert!((h.principal_axis_beta_rad[0] - theta).abs() < 1e-10);
        prop_assert!((h.locally_attached_beta_rad[0] - theta).abs() < 1e-12);
        prop_assert!((h.tisserand_beta_rad[0] - theta).abs() < 1e-4 * theta.abs().max(1e-3));
    }

    /// The modal definition (3.23, secant root) and the integrated Buckens condition
    /// (atan2) agree on arbitrary deformations.
    #[test]
    fn rigid_body_mode_frame_is_buckens(body in arb_body(),
        d in prop::collection::vec((-0.3..0.3f64, -0.3..0.3f64), 8)) {
        let state: Vec<[f64; 2]> = (0..body.len()).map(|i| [d[i].0, d[i].1]).collect();
        let path = PiecewiseLinearPath::new(body.len(), vec![state]).unwrap();
        let all: Vec<usize> = (0..body.len()).collect();
        let h = frame_history(&body, &path, &all, &[1.0]).unwrap();
        prop_assert!((h.rigid_body_mode_beta_rad[0] - h.buckens_beta_rad[0]).abs() < 1e-10);
    }

    /// For collinear stations the principal-axis and Tisserand frames agree to first
    /// order (principal.rs docs), whatever the masses and the deformation.
    #[test]
    fn collinear_bodies_principal_equals_tisserand_first_order(
        xs in prop::collection::vec((-2.0..2.0f64, 0.1..3.0f64), 3..8),
        d in prop::collection::vec((-1.0..1.0f64, -1.0..1.0f64), 8)) {
        let body = PlanarBody::new(xs.iter().map(|&(x, m)| MassElement { x_m: x, y_m: 0.0, mass_kg: m }).collect()).unwrap();
        let spread = body.mass_properties(&body.stations()).second_moments_kg_m2[0];
        prop_assume!(spread > 0.05);
        let state: Vec<[f64; 2]> = (0..body.len()).map(|i| [d[i].0, d[i].1]).collect();
        let path = PiecewiseLinearPath::new(body.len(), vec![state]).unwrap();
        let all: Vec<usize> = (0..body.len()).collect();
        let r = first_order_rates(&body, &path, &all).unwrap();
        prop_assert!((r.principal_axis - r.tisserand).abs() < 1e-12 * (1.0 + r.tisserand.abs()));
    }
}
