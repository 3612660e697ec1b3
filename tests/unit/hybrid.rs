//! Unit tests of gyrobeam-hybrid, moved out of the crate so that a test build compiles the
//! crate once (its own test harness would compile it a second time at opt-level 2).

/// `crates/hybrid/src/modes.rs`
mod modes {
    use gyrobeam_hybrid::modes::*;

    #[test]
    fn roots_and_boundary_conditions() {
        // References: beta_n l = 1.875104068711961, 4.694091132974175, 7.854757438237613
        // (Blevins, Formulas for Natural Frequency and Mode Shape, table 8-1).
        let want = [
            1.875_104_068_711_961,
            4.694_091_132_974_175,
            7.854_757_438_237_613,
        ];
        for (n, w) in want.iter().enumerate() {
            assert!((cantilever_root(n + 1) - w).abs() < 1e-13);
        }
        for n in [1, 2, 5, 20, 40] {
            let m = CantileverMode::new(n, 3.0);
            let (a, b) = (m.eval(0.0), m.eval(3.0));
            let scale = m.beta().powi(3);
            assert!(a[0].abs() < 1e-12 && a[1].abs() < 1e-12 * m.beta(), "n {n}");
            assert!(
                b[2].abs() < 1e-10 * scale && b[3].abs() < 1e-10 * scale,
                "n {n}"
            );
            assert!((b[0].abs() - 2.0).abs() < 1e-10, "n {n}: tip {}", b[0]);
        }
    }
}

/// `crates/hybrid/src/system.rs`
mod system {
    use gyrobeam_hybrid::system::*;

    #[test]
    fn errors_name_the_field() {
        let e = HubAppendage::from_json_str(
            r#"{"hub": {"mass_kg": 1, "inertia_kg_m2": -2, "attachment_radius_m": 0},
                "appendage": {"length_m": 1, "mass_per_length_kg_m": 1, "ei_n_m2": 1}}"#,
        )
        .unwrap_err();
        assert_eq!(
            e.to_string(),
            "hub.inertia_kg_m2 must be finite and > 0, got -2"
        );
        let e = HubAppendage::from_json_str(r#"{"hub": {"mass_kg": 1}}"#).unwrap_err();
        assert!(e.to_string().contains("missing field"), "{e}");
        let json = serde_json::to_string(&HubAppendage::default_system()).unwrap();
        assert_eq!(
            HubAppendage::from_json_str(&json).unwrap(),
            HubAppendage::default_system()
        );
    }

    #[test]
    fn parallel_axis_inertia() {
        // Independent route: inertia about the hub centre minus M c^2 (parallel axes).
        let s = HubAppendage::default_system();
        let (m, l, r): (f64, f64, f64) = (15.0, 10.0, 1.0);
        let about_b = 50.0 + m * ((r + l).powi(3) - r.powi(3)) / 3.0;
        let c = s.centre_of_mass_m();
        let want = about_b - s.total_mass_kg() * c * c;
        assert!((s.inertia_star_kg_m2() - want).abs() < 1e-9 * want);
    }
}
