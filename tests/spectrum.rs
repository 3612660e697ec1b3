//! The root finder and the sweep: certified counts, continuation against cold starts,
//! mode 1 behaviour, the thesis' Table 6.2 period, bad input.

use gyrobeam::campbell::{
    natural_frequencies, sweep, CampbellError, Spectrum, SpinSpec, SweepOptions,
};
use gyrobeam::pde::{Characteristic, Model, Whirl};
use proptest::prelude::*;

use crate::common::{rel, scaled};

#[test]
fn every_root_is_certified_by_the_count() {
    let m = Model::thesis();
    for &spin in &[1e-3, 10.0, 1000.0, 3000.0] {
        let ch = Characteristic::new(&m, spin).unwrap();
        let f = natural_frequencies(&m, spin, 60).unwrap();
        for r in &f {
            let w = r.omega_rad_s;
            assert_eq!(ch.evaluate(w * (1.0 - 1e-13)).count, r.index - 1, "{r:?}");
            assert_eq!(ch.evaluate(w * (1.0 + 1e-13)).count, r.index, "{r:?}");
            // and Delta changes sign across it (simple roots)
            let a = ch.value(w * (1.0 - 1e-13));
            let b = ch.value(w * (1.0 + 1e-13));
            assert!(a * b <= 0.0, "{r:?}");
        }
    }
}

#[test]
fn below_returns_exactly_the_counted_roots() {
    let m = Model::thesis();
    let s = Spectrum::new(&m, 1000.0).unwrap();
    let all = s.below(2.0 * std::f64::consts::PI * 50.0).unwrap();
    let first = s.first(all.len()).unwrap();
    assert_eq!(all.len(), first.len());
    for (a, b) in all.iter().zip(&first) {
        assert!(rel(a.omega_rad_s, b.omega_rad_s) < 1e-15);
    }
    assert!(all.last().unwrap().frequency_hz < 50.0);
}

#[test]
fn mode_1_is_forward_nutation_at_every_positive_spin() {
    let m = Model::thesis();
    let mut prev = 0.0;
    for i in 0..=40 {
        let spin = 1e-4 * 10f64.powf(i as f64 * 0.2); // 1e-4 .. 1e4 rad/s
        let f = natural_frequencies(&m, spin, 1).unwrap()[0];
        assert_eq!(f.whirl, Whirl::Forward, "spin {spin}");
        assert!(f.omega_rad_s > prev, "mode 1 rises with spin");
        prev = f.omega_rad_s;
    }
    let f0 = natural_frequencies(&m, 0.0, 2).unwrap();
    assert_eq!(f0[0].omega_rad_s, 0.0);
    assert_eq!(f0[0].whirl, Whirl::None);
}

#[test]
fn thesis_table_6_2_period_at_10_rad_s() {
    // Table 6.2: the closed-form normal mode used for the initial conditions has period
    // 1.06 s (two decimals) at spin 10 rad/s; it is mode 2 (first bending branch).
    let f = natural_frequencies(&Model::thesis(), 10.0, 2).unwrap();
    let period = 1.0 / f[1].frequency_hz;
    assert!((period - 1.06).abs() < 0.005, "{period}");
}

#[test]
fn sweep_matches_cold_starts_and_handles_descending_ranges() {
    let m = Model::thesis();
    let spins = SpinSpec::parse("1000:0:301").unwrap();
    let d = sweep(&m, spins.values(), 10, SweepOptions::default()).unwrap();
    assert_eq!(d.spin_rad_s.len(), 301);
    assert_eq!(d.spin_rad_s[0], 1000.0);
    assert_eq!(*d.spin_rad_s.last().unwrap(), 0.0);
    for j in (0..301).step_by(37).chain([300]) {
        let cold = natural_frequencies(&m, d.spin_rad_s[j], 10).unwrap();
        for (a, b) in d.frequencies[j].iter().zip(&cold) {
            assert!(
                rel(a.omega_rad_s, b.omega_rad_s) < 1e-13
                    || (a.omega_rad_s == 0.0 && b.omega_rad_s == 0.0),
                "spin {} mode {}: {} vs {}",
                d.spin_rad_s[j],
                a.index,
                a.omega_rad_s,
                b.omega_rad_s
            );
            assert_eq!(a.whirl, b.whirl);
        }
    }
    // Serial and parallel sweeps continue from different starting spins, so they agree to
    // the root tolerance, not bit for bit.
    let serial = SweepOptions::default().parallel_threshold(usize::MAX);
    let e = sweep(&m, spins.values(), 10, serial).unwrap();
    for (a, b) in d
        .frequency_hz()
        .iter()
        .flatten()
        .zip(e.frequency_hz().iter().flatten())
    {
        assert!(rel(*a, *b) < 1e-13 || *a == *b, "{a} {b}");
    }
}

#[test]
fn spin_spec_parsing() {
    assert_eq!(SpinSpec::parse("1000").unwrap().values(), &[1000.0]);
    assert_eq!(SpinSpec::parse("-5").unwrap().values(), &[-5.0]);
    let s = SpinSpec::parse("0:1000:1001").unwrap();
    assert_eq!(s.values().len(), 1001);
    assert_eq!(s.values()[1000], 1000.0);
    assert!((s.values()[1] - 1.0).abs() < 1e-12);
    for bad in [
        "", "abc", "0:10", "0:10:0", "0:10:2.5", "0:inf:3", "nan", "0:10:-1", "1:2:1",
    ] {
        assert!(
            matches!(SpinSpec::parse(bad), Err(CampbellError::SpinSpec { .. })),
            "{bad}"
        );
    }
    assert_eq!(SpinSpec::parse("3:3:1").unwrap().values(), &[3.0]);
}

#[test]
fn bad_arguments_are_errors_not_panics() {
    let m = Model::thesis();
    assert!(matches!(
        natural_frequencies(&m, 1.0, 0),
        Err(CampbellError::InvalidModeCount { .. })
    ));
    assert!(matches!(
        natural_frequencies(&m, f64::NAN, 3),
        Err(CampbellError::InvalidSpin { .. })
    ));
    assert!(sweep(&m, &[0.0, f64::INFINITY], 3, SweepOptions::default()).is_err());
    assert!(Spectrum::new(&m, 1.0).unwrap().below(-1.0).is_err());
}

#[test]
fn double_root_at_zero_spin_splits_linearly_with_spin() {
    // No rotor mass or transverse inertia, only spin inertia: at zero spin the problem is
    // the free-free beam and the free-free shaft. Choose GJ so that the first torsion root
    // (y = pi) equals the first bending root (beta L = 4.7300407448627): a double root.
    let m = Model::thesis()
        .with_rotor(gyrobeam::pde::Rotor {
            mass_kg: 0.0,
            transverse_inertia_kg_m2: 0.0,
            ..*Model::thesis().rotor()
        })
        .unwrap();
    let b = *m.beam();
    let wb = (gyrobeam::pde::FREE_FREE_BETA_L_1 / b.length_m).powi(2)
        * (b.ei_in_plane_n_m2 / b.mass_per_length_kg_m).sqrt();
    let m = m
        .with_beam(gyrobeam::pde::Beam {
            gj_n_m2: b.polar_inertia_per_length_kg_m
                * (wb * b.length_m / std::f64::consts::PI).powi(2),
            ..b
        })
        .unwrap();
    let f = natural_frequencies(&m, 0.0, 4).unwrap();
    assert!(
        rel(f[1].omega_rad_s, wb) < 1e-13 && rel(f[2].omega_rad_s, wb) < 1e-13,
        "{f:?}"
    );
    assert_eq!(f[1].multiplicity, 2);
    // With spin the pair splits, by first-order perturbation linearly in the spin, into one
    // forward and one backward whirl; both roots are found and certified.
    let split = |spin: f64| {
        let g = natural_frequencies(&m, spin, 4).unwrap();
        let ch = Characteristic::new(&m, spin).unwrap();
        for r in &g[1..3] {
            assert_eq!(
                ch.evaluate(r.omega_rad_s * (1.0 - 1e-14)).count,
                r.index - 1
            );
            assert_eq!(ch.evaluate(r.omega_rad_s * (1.0 + 1e-14)).count, r.index);
        }
        assert_ne!(g[1].whirl, g[2].whirl);
        g[2].omega_rad_s - g[1].omega_rad_s
    };
    let (s1, s2) = (split(1e-4), split(1e-2));
    assert!(s1 > 0.0 && s1 / wb < 1e-4, "{s1}");
    assert!(
        (s2 / s1 / 100.0 - 1.0).abs() < 1e-3,
        "split ratio {}",
        s2 / s1
    );
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 32, .. ProptestConfig::default() })]

    /// On random models the first 15 roots are strictly ordered, each is certified by the
    /// count, and the frequencies are even in the spin.
    #[test]
    fn random_models_have_certified_even_spectra(
        l in 0.3f64..3.0, mm in 0.3f64..3.0, ei in 0.1f64..10.0, gj in 0.1f64..10.0,
        ip in 0.3f64..3.0, mr in 0.0f64..20.0, is in 0.0f64..20.0, it in 0.0f64..20.0,
        spin in 0.0f64..5000.0,
    ) {
        let m = scaled([l, mm, ei, gj, ip, mr, is, it]);
        let p = natural_frequencies(&m, spin, 15).unwrap();
        let q = natural_frequencies(&m, -spin, 15).unwrap();
        let ch = Characteristic::new(&m, spin).unwrap();
        for (a, b) in p.iter().zip(&q) {
            prop_assert!(rel(a.omega_rad_s, b.omega_rad_s) < 1e-13 || a.omega_rad_s == b.omega_rad_s);
            if a.omega_rad_s > 0.0 {
                prop_assert_eq!(ch.evaluate(a.omega_rad_s * (1.0 + 1e-12)).count >= a.index, true);
                prop_assert_eq!(ch.evaluate(a.omega_rad_s * (1.0 - 1e-12)).count < a.index, true);
            }
        }
    }
}

/// Textbook limit for huge spin: the gyroscopic stiffness pins the tip rotations, so the
/// spectrum tends to the union of a free beam whose tip is guided (f'(L) = 0, tip mass M_R)
/// and a free shaft clamped at the tip (cos(beta2 L) = 0). Reference roots from a sign-change
/// scan of the 4x4 real determinant of the guided beam (independent of the crate's algebra)
/// and the closed form y = (k - 1/2) pi. A root count that
/// overflows gives garbage here (the thesis model at 1e30 rad/s would give 1.2e23 Hz).
#[test]
fn huge_spin_tends_to_the_tip_constrained_limit() {
    let m = Model::thesis();
    let b = &m.beam();
    let guided_det = |w: f64| {
        let beta = (b.mass_per_length_kg_m * w * w / b.ei_in_plane_n_m2).powf(0.25);
        let x = beta * b.length_m;
        let (s, c, sh, ch) = (x.sin(), x.cos(), x.sinh(), x.cosh());
        let ei = b.ei_in_plane_n_m2;
        let mr = m.rotor().mass_kg;
        // basis (sin, cos, sinh, cosh)(beta z); rows f''(0), f'''(0), f'(L)/beta,
        // (EI f'''(L) + w^2 M_R f(L)) / (EI beta^3)
        let k = w * w * mr / (ei * beta.powi(3));
        nalgebra::Matrix4::new(
            0.0,
            -1.0,
            0.0,
            1.0,
            -1.0,
            0.0,
            1.0,
            0.0,
            c,
            -s,
            ch,
            sh,
            -c + k * s,
            s + k * c,
            ch + k * sh,
            sh + k * ch,
        )
        .determinant()
    };
    let mut reference = crate::common::scan_roots(guided_det, 1e-2, 30.0, 30_000);
    let wt = |k: f64| {
        (k - 0.5) * std::f64::consts::PI / b.length_m
            * (b.gj_n_m2 / b.polar_inertia_per_length_kg_m).sqrt()
    };
    reference.extend([wt(1.0)].into_iter().filter(|w| *w < 30.0));
    reference.sort_by(f64::total_cmp);
    for &spin in &[1e12, 1e30, -1e100] {
        let f = natural_frequencies(&m, spin, reference.len()).unwrap();
        for (r, want) in f.iter().zip(&reference) {
            // At 1e12 rad/s the finite-spin correction is O(1/spin^2) ~ 1e-24 relative.
            assert!(
                rel(r.omega_rad_s, *want) < 1e-9,
                "spin {spin}: {r:?} vs {want}"
            );
        }
    }
}

#[test]
fn root_count_is_monotone_far_beyond_any_mode() {
    // An i64 count would overflow at w ~ 1e21 rad/s (a panic in debug builds).
    let ch = Characteristic::new(&Model::thesis(), 0.0).unwrap();
    let mut prev = 0;
    for e in 0..=300 {
        let n = ch.evaluate(10f64.powi(e)).count;
        assert!(n >= prev, "N(1e{e}) = {n} < {prev}");
        prev = n;
    }
}

/// Errors keep their cause: a closed-form failure inside the FE crate arrives as
/// `FeError::Campbell` holding the root finder's own error, not a generic bracket failure.
#[test]
fn fe_errors_keep_the_closed_form_cause() {
    use gyrobeam::campbell::CampbellError;
    use gyrobeam::fe::{experiment::closed_form_initial_state, lumped_model, FeError, FrozenModes};
    let s = lumped_model(&Model::thesis(), 5).unwrap();
    let fm = FrozenModes::new(&s).unwrap();
    let e = closed_form_initial_state(&s, &fm, f64::NAN, 2).unwrap_err();
    match e {
        FeError::Campbell(CampbellError::InvalidSpin { value }) => assert!(value.is_nan()),
        other => panic!("cause lost: {other:?}"),
    }
}
