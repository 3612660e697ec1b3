//! Unit tests of the gyrobeam facade, moved out of the library so that a test build does not
//! compile it a second time in a test harness of its own.

/// `src/structure_solver.rs`
mod structure_solver {
    use gyrobeam::structure_solver::*;
    use gyrobeam_exact::ExactError;
    use gyrobeam_structure::ParamError;

    fn unsupported() -> Result<(), ExactError> {
        Err(ExactError::Unsupported {
            field: "imported".into(),
            reason: "imported matrices".into(),
        })
    }

    #[test]
    fn the_default_falls_back_to_fe_only_for_a_missing_feature() {
        assert_eq!(choose(None, false, || Ok(1)), Ok(Some(1)));
        assert_eq!(choose(None, true, || Ok(1)), Ok(None));
        assert_eq!(choose(None, false, unsupported), Ok(None));
        assert_eq!(choose(Some(Method::Fe), false, || Ok(1)), Ok(None));
        // The library names the parameter (`method`, as Python's argument); a front end
        // renders it (the command line's `--method`).
        let flag = |p: &gyrobeam_structure::Param| format!("--{p}");
        let e = choose(Some(Method::Exact), false, unsupported).unwrap_err();
        assert_eq!(
            e.to_string(),
            "method exact: imported: imported matrices (not supported by the exact method)"
        );
        assert_eq!(
            e.render(&flag),
            "--method exact: imported: imported matrices (not supported by the exact method)"
        );
        let e = choose(Some(Method::Exact), true, || Ok(1)).unwrap_err();
        assert_eq!(e, SolverError::KeepWithExact);
        assert_eq!(
            e.render(&flag),
            "--keep: only for --method fe (the exact method has no frozen modes)"
        );
        assert_eq!(Method::parse("fe"), Ok(Method::Fe));
        let e = Method::parse("x").unwrap_err();
        assert_eq!(
            e.to_string(),
            "method: unknown method \"x\" (one of: exact, fe)"
        );
        assert_eq!(
            e.render(&flag),
            "--method: unknown method \"x\" (one of: exact, fe)"
        );
    }
}
