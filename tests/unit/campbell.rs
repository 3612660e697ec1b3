//! Unit tests of gyrobeam-campbell, moved out of the crate so that a test build compiles the
//! crate once (its own test harness would compile it a second time at opt-level 2).

/// `crates/campbell/src/critical.rs`
mod critical {
    use gyrobeam_campbell::critical::*;
    use gyrobeam_campbell::{natural_frequencies, CampbellError};
    use gyrobeam_pde::Model;

    #[test]
    fn crossings_solve_the_crossing_equation() {
        let model = Model::thesis();
        let c = critical_speeds(&model, &[1.0, 2.0], 10, (0.0, 1000.0)).unwrap();
        // Modes 2..10 lie between 0.94 and 17.4 Hz at rest and move little with spin (the
        // closed-form sweep of this crate), so 1X (6.28 rad/s per Hz) crosses
        // each of them once below 1000 rad/s, and so does 2X; the nutation branch
        // (0.174 Hz at 1000 rad/s) never meets either.
        for h in [1.0, 2.0] {
            let modes: Vec<usize> = c
                .iter()
                .filter(|x| (x.order - h).abs() < 1e-12)
                .map(|x| x.mode)
                .collect();
            let mut sorted = modes.clone();
            sorted.sort_unstable();
            assert_eq!(sorted, (2..=10).collect::<Vec<_>>(), "order {h}");
        }
        for x in &c {
            // Independent evaluation of the residual at the reported root.
            let w = natural_frequencies(&model, x.spin_rad_s, x.mode).unwrap()[x.mode - 1];
            let rel = (w.omega_rad_s - x.order * x.spin_rad_s).abs() / w.omega_rad_s;
            assert!(rel < 1e-9, "{x:?}: residual {rel:e}");
            assert_eq!(w.whirl, x.whirl);
            assert!((x.frequency_hz - w.frequency_hz).abs() < 1e-9 * w.frequency_hz);
        }
        // 1X below about 110 rad/s for every branch: mode 10 is 17.4 Hz = 109 rad/s.
        assert!(c
            .iter()
            .filter(|x| x.order < 1.5)
            .all(|x| x.spin_rad_s < 115.0));
    }

    #[test]
    fn bad_arguments_are_errors() {
        let model = Model::thesis();
        assert!(matches!(
            critical_speeds(&model, &[1.0], 0, (0.0, 10.0)),
            Err(CampbellError::InvalidModeCount { value: 0 })
        ));
        assert!(matches!(
            critical_speeds(&model, &[1.0], 2, (0.0, f64::NAN)),
            Err(CampbellError::InvalidSpin { .. })
        ));
    }
}

/// `crates/campbell/src/zeroin.rs`
mod zeroin {
    use gyrobeam_campbell::zeroin::*;

    /// Our zeroin against `roots::find_root_brent` on the Dottie number (the fixed point of
    /// cos, 0.7390851332151607, a standard high-precision value) with $|f| \sim 10^{-200}$,
    /// so only a relative bracket criterion can converge.
    ///
    /// Ours must reach the root to 4e-16 within 15 evaluations beyond the two ends (it
    /// converges superlinearly; bisection alone would need about 50). Upstream's behaviour
    /// is documented, not asserted: in roots 0.0.8 `find_root_brent` re-evaluates f at a
    /// bracket end in every iteration (two evaluations per step) and, when
    /// `is_converged(a, b)` fires, returns `c`, the previous iterate, instead of the
    /// bracketed estimate: here it returns 0.7363 (2.8e-3 away) after 98 evaluations. The
    /// comparison is printed, so a fixed upstream keeps this test green.
    #[test]
    fn zeroin_is_correct_where_roots_crate_brent_is_documented() {
        use std::cell::Cell;
        let dottie = 0.739_085_133_215_160_7;
        let n_roots = Cell::new(0usize);
        let f = |x: f64| {
            n_roots.set(n_roots.get() + 1);
            1e-200 * (x.cos() - x)
        };
        let mut conv = RelativeConvergency {
            rtol: 1e-15,
            max_iterations: 100,
        };
        let theirs = roots::find_root_brent(0.0, 1.0, f, &mut conv);
        let g = |x: f64| 1e-200 * (x.cos() - x);
        let ours = zeroin(g, 0.0, g(0.0), 1.0, g(1.0), 1e-15, 100).unwrap();
        assert!(ours.converged, "{ours:?}");
        assert!((ours.x - dottie).abs() <= 4e-16, "{ours:?}");
        assert!(
            ours.bracket.0 <= dottie && dottie <= ours.bracket.1,
            "{ours:?}"
        );
        assert!(ours.evaluations <= 15, "{ours:?}");
        eprintln!(
            "roots 0.0.8 find_root_brent: {theirs:?} (error {:e}) after {} evaluations; \
             zeroin: {} (error {:e}) after {} + 2",
            theirs
                .as_ref()
                .map(|t| (t - dottie).abs())
                .unwrap_or(f64::NAN),
            n_roots.get(),
            ours.x,
            (ours.x - dottie).abs(),
            ours.evaluations
        );
    }
}
