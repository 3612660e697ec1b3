//! Unit tests of gyrobeam-structure, moved out of the crate so that a test build compiles the
//! crate once (its own test harness would compile it a second time at opt-level 2).

/// `crates/structure/src/import.rs`
mod import {
    use gyrobeam_structure::{read_dof_table, read_matrix_market};

    const HEAD: &str = "%%MatrixMarket matrix coordinate real symmetric\n";

    fn err(text: &str) -> String {
        read_matrix_market(text, "imported.mass_matrix", "M.mtx")
            .unwrap_err()
            .to_string()
    }

    #[test]
    fn malformed_matrix_market_names_the_line() {
        assert_eq!(
            err(""),
            "imported.mass_matrix: M.mtx line 1: empty file (expected a %%MatrixMarket header)"
        );
        assert_eq!(
            err("%%MatrixMarket matrix array real general\n2 2\n"),
            "imported.mass_matrix: M.mtx line 1: format \"array\": only coordinate is read"
        );
        assert_eq!(
            err(&format!("{HEAD}2 3 1\n1 1 1\n")),
            "imported.mass_matrix: M.mtx line 2: 2 x 3 is not square"
        );
        assert_eq!(
            err(&format!("{HEAD}% comment\n2 2 1\n3 1 1\n")),
            "imported.mass_matrix: M.mtx line 4: row index \"3\" outside 1..=2"
        );
        assert_eq!(
            err(&format!("{HEAD}2 2 1\n1 1 abc\n")),
            "imported.mass_matrix: M.mtx line 3: value \"abc\" is not a finite number"
        );
        assert_eq!(
            err(&format!("{HEAD}2 2 2\n1 1 1\n")),
            "imported.mass_matrix: M.mtx line 3: 1 entries, the size line declares 2"
        );
        assert_eq!(
            err(&format!("{HEAD}2 2 1\n1 1 1\n2 2 1\n")),
            "imported.mass_matrix: M.mtx line 4: more entries than the 1 the size line declares"
        );
    }

    #[test]
    fn symmetric_storage_is_mirrored_and_general_is_checked() {
        let a =
            read_matrix_market(&format!("{HEAD}3 3 2\n1 3 4.5\n2 2 1\n"), "K", "K.mtx").unwrap();
        assert_eq!((a.get(0, 2), a.get(2, 0), a.get(1, 1)), (4.5, 4.5, 1.0));
        // A general file symmetric within the tolerance (relative 1e-12 < 1e-10) is read.
        let g = "%%MatrixMarket matrix coordinate real general\n2 2 3\n1 2 1.0\n2 1 1.000000000001\n1 1 5\n";
        assert!(read_matrix_market(g, "K", "K.mtx").unwrap().get(1, 0) > 1.0);
        // A missing mirror counts as zero.
        let g = "%%MatrixMarket matrix coordinate real general\n2 2 2\n1 1 1\n1 2 1e-3\n";
        assert_eq!(
            read_matrix_market(g, "K", "K.mtx").unwrap_err().to_string(),
            "K: K.mtx line 4: entry (1, 2) = 1e-3 but (2, 1) = 0e0: not symmetric"
        );
    }

    #[test]
    fn dof_table_errors() {
        let e = |t: &str| {
            read_dof_table(t, "imported.dofs", "dofs.csv")
                .unwrap_err()
                .to_string()
        };
        assert_eq!(
            e("node,dof\n"),
            "imported.dofs: dofs.csv line 1: header \"node,dof\", expected node,dof,x_m,y_m,z_m"
        );
        assert_eq!(
            e("node,dof,x_m,y_m,z_m\na,uw,0,0,0\n"),
            "imported.dofs: dofs.csv line 2: unknown dof \"uw\" (one of ux uy uz rx ry rz)"
        );
        assert_eq!(
            e("node,dof,x_m,y_m,z_m\na,ux,0,0,0\na,uy,0,1,0\n"),
            "imported.dofs: dofs.csv line 3: node a at [0.0, 1.0, 0.0], but at [0.0, 0.0, 0.0] on line 2"
        );
        assert_eq!(
            e("node,dof,x_m,y_m,z_m\na,ux,0,nan,0\n"),
            "imported.dofs: dofs.csv line 2: y_m \"nan\" is not a finite number"
        );
    }

    #[test]
    fn the_export_reads_back_exactly() {
        // `{:e}` prints the shortest decimal that parses back to the same f64, so the
        // export is lossless and the reader must return the assembled matrices bit for bit.
        let text = gyrobeam_structure::examples::example("thesis-beam").unwrap();
        let model = gyrobeam_structure::StructureModel::from_json_str(text).unwrap();
        let sys = gyrobeam_structure::AssembledSystem::new(&model);
        let files = gyrobeam_structure::export_files(&model, &sys);
        // Bit for bit, except that a stored zero of either sign is not written.
        let same =
            |x: f64, y: f64| x.to_bits() == y.to_bits() || (x.abs() + y.abs()).to_bits() == 0;
        let get = |name: &str| &files.iter().find(|f| f.0 == name).unwrap().1;
        for (name, a) in [("M.mtx", &sys.mass), ("K.mtx", &sys.stiffness)] {
            let b = read_matrix_market(get(name), "m", name).unwrap();
            assert_eq!(b.dim(), a.dim());
            for (r, c, v) in a.triplets() {
                assert!(same(b.get(r, c), v), "{name} ({r}, {c})");
            }
            assert!(b.triplets().all(|(r, c, v)| same(a.get(r, c), v)));
        }
        let rows = read_dof_table(get("dofs.csv"), "d", "dofs.csv").unwrap();
        assert_eq!(rows.len(), sys.coordinates.len());
    }
}

/// `crates/structure/src/inertia.rs`: a private module without dependencies on the rest of
/// the crate, compiled here from the crate's own file together with its tests (they reach
/// its private factorisation).
#[path = "../../crates/structure/src/inertia.rs"]
mod inertia;
