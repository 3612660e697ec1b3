//! Mode shapes: boundary-condition residuals, the thesis' R1/R2 constants, the whirl rule,
//! the tip ellipse and the gyroscopic orthogonality of the complex modes.

use gyrobeam::campbell::natural_frequencies;
use gyrobeam::pde::{field_residuals, Characteristic, ModeShape, Model, Whirl};
use proptest::prelude::*;

use crate::common::{integrate, rel, scaled};

fn shapes(m: &Model, spin: f64, n: usize) -> Vec<ModeShape> {
    natural_frequencies(m, spin, n)
        .unwrap()
        .iter()
        .filter(|f| f.omega_rad_s > 0.0)
        .map(|f| ModeShape::new(m, spin, f.omega_rad_s).unwrap())
        .collect()
}

#[test]
fn shapes_satisfy_every_boundary_condition() {
    let m = Model::thesis();
    for &spin in &[1e-300, 1e-3, 0.0, 10.0, 1000.0, -3000.0] {
        for s in shapes(&m, spin, 40) {
            let r = field_residuals(&m, &s);
            assert!(r.max() < 1e-9, "spin {spin} w {}: {r:?}", s.omega_rad_s());
        }
    }
}

#[test]
fn thesis_constants_r1_r2_reproduce_the_shapes() {
    // Eq. (5.64)-(5.65), re-derived: f = C1[sin + sinh + R1 (cos + cosh)], g = C1 R2 cos.
    let m = Model::thesis();
    for s in shapes(&m, 1000.0, 6) {
        let w = s.omega_rad_s();
        let (r1, r2) = ModeShape::thesis_constants(&m, 1000.0, w);
        let ch = Characteristic::new(&m, 1000.0).unwrap();
        let (x, _) = ch.wavenumbers(w);
        let beta = x / m.beam().length_m;
        let thesis_f = |z: f64| {
            let bz = beta * z;
            bz.sin() + bz.sinh() + r1 * (bz.cos() + bz.cosh())
        };
        let c1 = s.bending(m.beam().length_m) / thesis_f(m.beam().length_m);
        for k in 0..=10 {
            let z = k as f64;
            let scale = s.bending(10.0).abs().max(1e-3);
            assert!(
                (c1 * thesis_f(z) - s.bending(z)).abs() < 1e-9 * scale,
                "w {w} z {z}"
            );
            let g = c1 * r2 * (w * (2.5f64 / 25000.0).sqrt() * z).cos();
            assert!(
                (g - s.torsion(z)).abs() < 1e-9 * s.torsion(0.0).abs().max(1e-6),
                "w {w} z {z}"
            );
        }
        // The moment-condition form of R2 agrees at a root.
        let (b, r) = (&m.beam(), &m.rotor());
        let (sn, cs, sh, chh) = (x.sin(), x.cos(), x.sinh(), x.cosh());
        let y = w * (b.polar_inertia_per_length_kg_m / b.gj_n_m2).sqrt() * b.length_m;
        let r2_moment = -(b.ei_in_plane_n_m2 * beta * beta * (sh - sn + r1 * (chh - cs))
            - w * w * r.transverse_inertia_kg_m2 * beta * (cs + chh + r1 * (sh - sn)))
            / (w * r.spin_inertia_kg_m2 * 1000.0 * y.cos());
        assert!(rel(r2_moment, r2) < 1e-8, "{r2_moment} vs {r2}");
    }
}

#[test]
fn whirl_from_shape_agrees_with_the_characteristic_formula_and_the_tip_path() {
    let m = Model::thesis();
    for &spin in &[0.1, 10.0, 1000.0, -1000.0] {
        let ch = Characteristic::new(&m, spin).unwrap();
        for s in shapes(&m, spin, 25) {
            let w = ch.whirl(s.omega_rad_s());
            assert_eq!(s.whirl(), w, "spin {spin} w {}", s.omega_rad_s());
            // Direct geometric check: the tip moves from t = 0 to a small dt; the sense of
            // rotation about +b1 (b2 -> b3 counter-clockwise) is the sign of the cross product.
            let dt = 1e-3 * s.period_s();
            let (a2, a3) = s.tip_path(0.0);
            let (b2, b3) = s.tip_path(dt);
            let cross = a2 * b3 - a3 * b2;
            let geometric = if cross > 0.0 {
                Whirl::Forward
            } else {
                Whirl::Backward
            };
            assert_eq!(geometric, w);
            // Semi-axes are |g(L)| and |f'(L)|.
            let (q2, q3) = s.tip_path(0.25 * s.period_s());
            assert!((q2.abs() - s.tip_twist().abs()).abs() < 1e-12 * q2.abs().max(1e-12));
            assert!((a3.abs() - s.tip_slope().abs()).abs() < 1e-15 + 1e-12 * a3.abs());
            assert!(q3.abs() < 1e-9 * a3.abs().max(1e-9));
        }
    }
}

#[test]
fn real_motion_is_bending_then_torsion_a_quarter_period_later() {
    // Eq. (5.68): u1 = f cos wt, psi = g sin wt.
    let m = Model::thesis();
    let s = &shapes(&m, 10.0, 2)[1];
    let t = s.period_s();
    let (u0, p0) = s.displacement(10.0, 0.0);
    let (u1, p1) = s.displacement(10.0, 0.25 * t);
    assert!(p0.abs() < 1e-15 && (u0 - s.bending(10.0)).abs() < 1e-15);
    assert!(u1.abs() < 1e-12 * u0.abs() && (p1 - s.torsion(10.0)).abs() < 1e-15);
    assert!(
        rel(
            t,
            1.0 / natural_frequencies(&m, 10.0, 2).unwrap()[1].frequency_hz
        ) < 1e-15
    );
}

/// Kinetic-energy inner product and gyroscopic term of two real-form modes.
fn products(m: &Model, a: &ModeShape, b: &ModeShape) -> (f64, f64) {
    let (bm, r) = (&m.beam(), &m.rotor());
    let l = bm.length_m;
    let panels = 400;
    let mass = integrate(
        |z| {
            bm.mass_per_length_kg_m * a.bending(z) * b.bending(z)
                + bm.polar_inertia_per_length_kg_m * a.torsion(z) * b.torsion(z)
        },
        l,
        panels,
    ) + r.mass_kg * a.bending(l) * b.bending(l)
        + r.transverse_inertia_kg_m2
            * (a.tip_slope() * b.tip_slope() + a.tip_twist() * b.tip_twist());
    let gyro = r.spin_inertia_kg_m2
        * a.spin_rad_s()
        * (a.tip_slope() * b.tip_twist() + a.tip_twist() * b.tip_slope());
    (mass, gyro)
}

#[test]
fn unit_modal_mass_normalisation() {
    let m = Model::thesis();
    for s in shapes(&m, 1000.0, 12) {
        let (mu, _) = products(&m, &s, &s);
        assert!((mu - 1.0).abs() < 1e-10, "{mu}");
        assert!(s.bending(m.beam().length_m) > 0.0);
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, .. ProptestConfig::default() })]

    /// Gyroscopic orthogonality of distinct modes j, k (from the Hermitian
    /// K - w^2 M + i w G): (w_j + w_k) <q_k, q_j>_M = I_S Omega (f'_k g_j + g_k f'_j)(L).
    #[test]
    fn distinct_modes_are_gyroscopically_orthogonal(
        mr in 0.0f64..20.0, is in 0.1f64..20.0, it in 0.0f64..20.0, spin in -3000.0f64..3000.0,
    ) {
        let m = scaled([1.0, 1.0, 1.0, 1.0, 1.0, mr, is, it]);
        let s = shapes(&m, spin, 8);
        for j in 0..s.len() {
            for k in 0..j {
                let (mass, gyro) = products(&m, &s[k], &s[j]);
                let lhs = (s[j].omega_rad_s() + s[k].omega_rad_s()) * mass;
                let scale = s[j].omega_rad_s() + s[k].omega_rad_s();
                prop_assert!((lhs - gyro).abs() < 1e-8 * scale, "j {} k {}: {} vs {}", j, k, lhs, gyro);
            }
        }
    }
}

#[test]
fn whirl_follows_the_tip_curvature_as_the_thesis_says() {
    // Section 5.4: the coning direction "is determined by the moment applied to the rotor
    // ... a function of the curvature of the mode shape evaluated at the beam tip". From the
    // moment condition EI f''(L) - w^2 I_T f'(L) + w I_S Omega g(L) = 0, forward whirl
    // (f'(L) g(L) > 0) at Omega > 0 is w^2 I_T f'(L)^2 > EI f'(L) f''(L).
    let m = Model::thesis();
    for &spin in &[10.0, 1000.0] {
        for s in shapes(&m, spin, 20) {
            let l = m.beam().length_m;
            let w = s.omega_rad_s();
            let moment_rule = w * w * m.rotor().transverse_inertia_kg_m2 * s.tip_slope().powi(2)
                > m.beam().ei_in_plane_n_m2 * s.tip_slope() * s.bending_curvature(l);
            assert_eq!(
                moment_rule,
                s.whirl() == Whirl::Forward,
                "spin {spin} w {w}"
            );
        }
    }
}

/// `Spectrum::mode_shape` works for every listed mode, the 0 Hz rigid rotation at zero
/// spin included. Independent checks of the rigid shape: unit modal mass by quadrature
/// (the `products` inner product), a straight line through the centre of mass, and mass
/// orthogonality to every elastic mode (elastic modes carry no angular momentum, the Mode
/// Shape Constraint of chapter 3).
#[test]
fn every_listed_mode_has_a_shape_the_zero_spin_rigid_mode_included() {
    use gyrobeam::campbell::Spectrum;
    let thesis = Model::thesis();
    let no_rotor_spin = thesis
        .with_rotor(gyrobeam::pde::Rotor {
            spin_inertia_kg_m2: 0.0,
            ..*thesis.rotor()
        })
        .unwrap();
    for (m, spin) in [(thesis, 0.0), (no_rotor_spin, 500.0)] {
        let spectrum = Spectrum::new(&m, spin).unwrap();
        let freqs = spectrum.first(6).unwrap();
        let all: Vec<ModeShape> = freqs
            .iter()
            .map(|f| spectrum.mode_shape(f).unwrap())
            .collect();
        let rigid = &all[0];
        assert_eq!(freqs[0].omega_rad_s, 0.0);
        assert_eq!(rigid.omega_rad_s(), 0.0);
        assert_eq!(rigid.whirl(), Whirl::None);
        assert!(rigid.period_s().is_infinite());
        let (mu, _) = products(&m, rigid, rigid);
        assert!((mu - 1.0).abs() < 1e-12, "{mu}");
        let l = m.beam().length_m;
        let zc = m.centre_of_mass_m();
        assert!(rigid.bending(zc).abs() < 1e-15);
        let slope = rigid.tip_slope();
        for k in 0..=10 {
            let z = l * k as f64 / 10.0;
            assert!((rigid.bending(z) - slope * (z - zc)).abs() < 1e-14);
            assert!((rigid.bending_slope(z) - slope).abs() < 1e-15);
            assert_eq!(rigid.torsion(z), 0.0);
        }
        assert!(rigid.bending(l) > 0.0);
        for s in &all[1..] {
            let (mass, _) = products(&m, rigid, s);
            assert!(
                mass.abs() < 1e-9,
                "spin {spin} w {}: {mass}",
                s.omega_rad_s()
            );
        }
    }
}

/// The three mode types answer the `NaturalMode` questions alike: closed form, the
/// modal-coordinate FE model and the physical-coordinate banded FE model (independent
/// solvers, 120 consistent elements) agree on frequency, whirl and the tip-ellipse aspect
/// ratio g(L)/f'(L), which does not depend on the normalisation.
#[test]
fn every_mode_type_offers_the_same_natural_mode_answers() {
    use gyrobeam::fe::{
        consistent_model, BandedGyroscopicModel, FrozenModes, GyroscopicModalModel, Keep,
    };
    use gyrobeam::pde::NaturalMode;
    let m = Model::thesis();
    let spin = 1000.0;
    let n = 5;
    let exact = shapes(&m, spin, n);
    let s = consistent_model(&m, 120).unwrap();
    let fm = FrozenModes::new(&s).unwrap();
    let modal = GyroscopicModalModel::new(&fm, m.rotor().spin_inertia_kg_m2, Keep::ALL)
        .modes(spin, n)
        .unwrap();
    let banded = BandedGyroscopicModel::new(&m, 120)
        .unwrap()
        .modes(spin, n)
        .unwrap();
    fn answers(x: &dyn NaturalMode) -> (f64, Whirl, f64) {
        (x.frequency_hz(), x.whirl(), x.tip_twist() / x.tip_slope())
    }
    for k in 0..n {
        let (f0, w0, r0) = answers(&exact[k]);
        for (name, (f, w, r)) in [
            ("modal", answers(&modal[k])),
            ("banded", answers(&banded[k])),
        ] {
            assert!(rel(f, f0) < 1e-6, "{name} mode {}: {f} vs {f0}", k + 1);
            assert_eq!(w, w0, "{name} mode {}", k + 1);
            assert!(rel(r, r0) < 1e-4, "{name} mode {}: {r} vs {r0}", k + 1);
        }
        // The sampled shape of a discretised mode is its own stations, ending at the rotor.
        let sm = modal[k].sampled_shape(0);
        assert_eq!(sm.z_m.len(), 121);
        assert_eq!(*sm.z_m.last().unwrap(), m.beam().length_m);
        let sb = banded[k].sampled_shape(0);
        assert_eq!(sb.z_m.len(), 121);
        // ... and the tip path is that of the tip values.
        let (b2, b3) = modal[k].tip_path(0.0);
        assert_eq!((b2, b3), (0.0, -modal[k].tip_slope()));
    }
}

#[test]
fn huge_spin_gives_the_tip_constrained_limit() {
    // As I_S Omega -> infinity the rotor holds the tip slope and twist, u_1'(L) = psi(L) = 0.
    // The torsion branch with cos(beta_2 L) = 0 is then the free-clamped shaft,
    // omega = (pi/2) sqrt(GJ/I_P) / L = 5 pi rad/s for the thesis model (textbook closed
    // form), pure torsion g = A cos(beta_2 z) with unit modal mass: I_P A^2 L/2 = 1.
    let m = Model::thesis();
    for spin in [1e20, 1e300, f64::MAX] {
        let w = natural_frequencies(&m, spin, 3).unwrap()[2].omega_rad_s;
        let w_limit = 5.0 * std::f64::consts::PI;
        assert!((w - w_limit).abs() < 1e-12 * w_limit, "{spin}: {w}");
        let s = ModeShape::new(&m, spin, w).unwrap();
        let a = (2.0 / 25.0_f64).sqrt();
        assert!((s.torsion(0.0).abs() - a).abs() < 1e-9, "{spin}");
        for k in 0..=10 {
            assert!(s.bending(k as f64).abs() < 1e-12, "{spin}: z = {k}");
        }
        assert!(s.tip_slope().abs() < 1e-12 && s.tip_twist().abs() < 1e-12);
    }
}
