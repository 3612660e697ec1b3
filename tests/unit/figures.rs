//! Unit tests of gyrobeam-figures, moved out of the crate so that a test build compiles the
//! crate once (its own test harness would compile it a second time at opt-level 2).

/// `crates/figures/src/chapter6/lumped_model.rs`
mod lumped_model {
    use gyrobeam_figures::chapter6::lumped_model::*;
    use gyrobeam_pde::Model;

    #[test]
    fn lumped_model_matches_section_6_2() {
        // Section 6.2: 15 bodies of 10 kg (15 kg/m times dz = 10 m / 15), the last at
        // 14 dz = 9.333 m; I3 = 2.5 kg m (polar inertia per length) times dz = 1.6667 kg m^2.
        let g = LumpedModelGeometry::equal_bodies(&Model::thesis(), 15);
        assert_eq!(g.body_z_m.len(), 15);
        assert!((g.body_mass_kg - 10.0).abs() < 1e-12);
        assert!((g.body_z_m[14] - 9.333_333).abs() < 1e-5);
        assert!((g.body_inertia_3_kg_m2 - 1.666_667).abs() < 1e-5);
    }
}

/// `crates/figures/src/campbell.rs`
mod campbell {
    use gyrobeam_figures::campbell::*;
    use gyrobeam_pde::Whirl;

    #[test]
    fn whirl_runs_join_and_absorb_zero_spin() {
        let b = FrequencyBranch {
            mode: 1,
            spin_rad_s: vec![0.0, 1.0, 2.0, 3.0],
            frequency_hz: vec![0.0, 1.0, 2.0, 3.0],
            whirl: vec![
                Whirl::None,
                Whirl::Forward,
                Whirl::Backward,
                Whirl::Backward,
            ],
        };
        let runs = b.whirl_runs();
        assert_eq!(runs.len(), 2);
        assert_eq!(runs[0].0, Whirl::Forward);
        assert_eq!(runs[0].1, vec![0.0, 1.0]);
        assert_eq!(runs[1].1, vec![1.0, 2.0, 3.0]);
    }
}

/// `crates/figures/src/catalogue.rs`
mod catalogue {
    use gyrobeam_figures::catalogue::*;

    #[test]
    fn names_round_trip_and_are_unique() {
        for f in FigureId::all() {
            assert_eq!(FigureId::parse(f.name()).unwrap(), f);
        }
        let mut v = names();
        v.sort_unstable();
        v.dedup();
        assert_eq!(v.len(), CATALOGUE.len());
        let ids: std::collections::HashSet<FigureId> = FigureId::all().into_iter().collect();
        assert_eq!(ids.len(), CATALOGUE.len(), "each figure listed once");
        let e = FigureId::parse("fig9_9").unwrap_err();
        assert!(e.to_string().contains("fig5_10"), "{e}");
    }

    #[test]
    fn the_index_has_one_row_per_figure() {
        let index = index_markdown();
        assert!(index.starts_with(INDEX_BEGIN) && index.ends_with(&format!("{INDEX_END}\n")));
        for e in CATALOGUE {
            let row = format!("| [{0}.png]({0}.png) ", e.name);
            assert_eq!(index.matches(&row).count(), 1, "{}", e.name);
        }
    }
}

/// `crates/figures/src/matching.rs`
mod matching {
    use gyrobeam_figures::shape_correlation;

    #[test]
    fn correlation_ignores_scale_and_sign() {
        let a = [1.0, 2.0, -1.0];
        assert!((shape_correlation(&a, &[-2.0, -4.0, 2.0]) - 1.0).abs() < 1e-15);
        assert!(shape_correlation(&[1.0, 0.0], &[0.0, 1.0]).abs() < 1e-15);
        assert!(shape_correlation(&[0.0, 0.0], &[1.0, 0.0]).abs() < 1e-300);
    }
}

/// `crates/figures/src/structure.rs`
mod structure {
    use gyrobeam_figures::structure::*;

    #[test]
    fn the_structure_index_has_one_row_per_figure() {
        let index = structure_index_markdown();
        assert!(index.starts_with(STRUCTURE_INDEX_BEGIN));
        assert!(index.ends_with(&format!("{STRUCTURE_INDEX_END}\n")));
        for e in STRUCTURE_CATALOGUE {
            assert!(e.name.starts_with("structure_"), "{}", e.name);
            let row = format!("| [{0}.png]({0}.png) ", e.name);
            assert_eq!(index.matches(&row).count(), 1, "{}", e.name);
        }
        let err = structure_entry("structure_nothing").expect_err("unknown");
        assert!(err.to_string().contains("structure_orbits"), "{err}");
    }
}
