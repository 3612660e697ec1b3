//! Bringing one's own model: the structure-only export, the `imported` key reading it back
//! with the attachments, and the errors on bad imported files.

use std::path::{Path, PathBuf};

use gyrobeam_structure::{
    campbell, examples, export_structure_files, FeOptions, SpinSelection, StructureAnalysis,
    StructureModel,
};

fn dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("gyrobeam-import-{}-{tag}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Writes the structure-only export of `model` into a fresh directory.
fn export(model: &StructureModel, tag: &str) -> PathBuf {
    let d = dir(tag);
    for (name, text) in export_structure_files(model).unwrap() {
        std::fs::write(d.join(name), text).unwrap();
    }
    d
}

fn frequencies(model: &StructureModel, spins: &[f64], modes: usize) -> Vec<Vec<f64>> {
    let a = StructureAnalysis::new(model, modes, &FeOptions::default()).unwrap();
    let sel = SpinSelection::new(&a, &[]).unwrap();
    campbell(&a, &sel, spins, modes).unwrap().frequency_hz
}

fn smaller(text: &str) -> String {
    text.replace("\"elements\": 200", "\"elements\": 24")
}

/// Provenance: the same system two ways: assembled from the model file, and re-imported
/// from its structure-only export (lossless `{:e}` decimals) with the attachments named
/// again. Only the dof ordering and the summation order of the attachments differ, so the
/// Campbell diagrams agree to the eigensolvers' round-off.
#[test]
fn round_trip_gives_the_same_campbell_diagram() {
    for name in examples::NAMES {
        let original =
            StructureModel::from_json_str(&smaller(examples::example(name).unwrap())).unwrap();
        let d = export(&original, name);
        let again = StructureModel::from_file(&d.join("model.json")).unwrap();
        assert!(again.imported().is_some());
        assert!(again.spec().beams.is_empty() && again.spec().nodes.is_empty());
        assert_eq!(again.rotors().len(), original.rotors().len());
        let spins = [0.0, 250.0, 700.0];
        let (a, b) = (
            frequencies(&original, &spins, 8),
            frequencies(&again, &spins, 8),
        );
        let mut worst = 0.0f64;
        for (ra, rb) in a.iter().zip(&b) {
            for (x, y) in ra.iter().zip(rb) {
                worst = worst.max((x - y).abs() / x.abs().max(1e-3));
            }
        }
        eprintln!("{name}: round trip, largest relative difference {worst:.2e}");
        // Measured: thesis-beam 1.4e-12, l-frame 9.6e-12, tripod 1.1e-11, cantilever-rotor
        // 2.0e-10. A dense symmetric eigensolver resolves lambda = omega^2 to about
        // eps lambda_max, so a low frequency to about eps (f_max / f)^2 / 2: ~1e-9 for the
        // clamped cantilever (axial element modes near 2e4 Hz against 5.7 Hz).
        assert!(worst < 1e-9, "{name}: {worst}");
        std::fs::remove_dir_all(&d).unwrap();
    }
}

/// Provenance: a structure-only export carries no rotor, so re-importing it and attaching
/// one changes the export exactly by the attachment: the re-imported bare structure has
/// the frozen frequencies of the original with its rotors, rigid bodies and CMGs removed.
#[test]
fn the_structure_only_export_excludes_the_attachments() {
    let original = StructureModel::from_json_str(examples::l_frame()).unwrap();
    let d = export(&original, "bare");
    let mut spec: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(d.join("model.json")).unwrap()).unwrap();
    let o = spec.as_object_mut().unwrap();
    for key in ["rigid_bodies", "rotors", "cmgs", "supports"] {
        o.remove(key);
    }
    let bare_import = StructureModel::from_json_str_in(&spec.to_string(), &d).unwrap();
    let bare = original.without_attachments().unwrap();
    let (a, b) = (
        frequencies(&bare, &[0.0], 6),
        frequencies(&bare_import, &[0.0], 6),
    );
    for (x, y) in a[0].iter().zip(&b[0]) {
        approx::assert_relative_eq!(x, y, max_relative = 1e-10);
    }
    // And they differ from the full model's (the attachments are not in M).
    let full = frequencies(&original, &[0.0], 6);
    assert!(full[0]
        .iter()
        .zip(&a[0])
        .any(|(x, y)| (x - y).abs() > 1e-3 * y.abs().max(1e-3)));
    std::fs::remove_dir_all(&d).unwrap();
}

/// The 1-based matrix row of the last interior beam point's `dof` in the l-frame's
/// structure-only export (no attachment there to give it mass).
fn interior_row(dof: &str) -> usize {
    let original = StructureModel::from_json_str(examples::l_frame()).unwrap();
    let files = export_structure_files(&original).unwrap();
    let table = &files.iter().find(|f| f.0 == "dofs.csv").unwrap().1;
    table
        .lines()
        .skip(1)
        .collect::<Vec<_>>()
        .iter()
        .rposition(|l| {
            let f: Vec<&str> = l.split(',').collect();
            f[0].contains('#') && f[1] == dof
        })
        .unwrap()
        + 1
}

/// Rewrites one exported file with `edit` and returns the error of reading model.json.
fn broken(tag: &str, file: &str, edit: impl Fn(&str) -> String) -> String {
    let original = StructureModel::from_json_str(examples::l_frame()).unwrap();
    let d = export(&original, tag);
    let p = d.join(file);
    let text = std::fs::read_to_string(&p).unwrap();
    std::fs::write(&p, edit(&text)).unwrap();
    let e = StructureModel::from_file(&d.join("model.json"))
        .unwrap_err()
        .to_string();
    std::fs::remove_dir_all(&d).unwrap();
    assert!(!e.contains('\n'), "{e}");
    e
}

/// Drops every entry of matrix row/column `k` (1-based) from Matrix Market text.
fn without_dof(text: &str, k: usize) -> String {
    let mut lines = text.lines();
    let header = lines.next().unwrap();
    let size: Vec<usize> = lines
        .next()
        .unwrap()
        .split_whitespace()
        .map(|x| x.parse().unwrap())
        .collect();
    let kept: Vec<&str> = lines
        .filter(|l| {
            let f: Vec<usize> = l
                .split_whitespace()
                .take(2)
                .map(|x| x.parse().unwrap())
                .collect();
            f[0] != k && f[1] != k
        })
        .collect();
    format!(
        "{header}\n{} {} {}\n{}\n",
        size[0],
        size[1],
        kept.len(),
        kept.join("\n")
    )
}

#[test]
fn bad_imported_files_name_the_field_file_and_line() {
    // Malformed Matrix Market.
    let e = broken("mm", "K.mtx", |t| t.replacen("\n1 1 ", "\n1 1 x", 1));
    assert!(
        e.starts_with("imported.stiffness_matrix: K.mtx line 3: value \""),
        "{e}"
    );
    // Dimension mismatch: one dof row too few.
    let e = broken("rows", "dofs.csv", |t| {
        let mut l: Vec<&str> = t.lines().collect();
        l.pop();
        l.join("\n") + "\n"
    });
    assert!(e.starts_with("imported.dofs: dofs.csv line "), "{e}");
    assert!(e.contains("rows, but the matrices are"), "{e}");
    // Asymmetric general file.
    // (Declared general, the stored lower triangle has no mirror entries.)
    let e = broken("asym", "K.mtx", |t| t.replacen("symmetric", "general", 1));
    assert!(
        e.starts_with("imported.stiffness_matrix: K.mtx line "),
        "{e}"
    );
    assert!(e.ends_with("not symmetric"), "{e}");
    // Singular mass: one dof without any mass.
    let k = interior_row("rx");
    let e = broken("mass", "M.mtx", |t| without_dof(t, k));
    assert!(
        e.starts_with("imported.mass_matrix: M.mtx: the mass"),
        "{e}"
    );
    assert!(e.contains(&format!("dofs.csv line {}", k + 1)), "{e}");
    // A mechanism: an extra dof with mass but no stiffness (the rigid motions stay free
    // of strain, so only the supported factorisation can find it).
    let dim = |t: &str| -> (String, usize, usize) {
        let l: Vec<&str> = t.lines().collect();
        let size: Vec<usize> = l[1]
            .split_whitespace()
            .map(|x| x.parse().unwrap())
            .collect();
        (l[0].to_string(), size[0], size[2])
    };
    let grow = |t: &str, extra: &str| -> String {
        let (head, n, nnz) = dim(t);
        let body: Vec<&str> = t.lines().skip(2).collect();
        let add = usize::from(!extra.is_empty());
        format!(
            "{head}\n{} {} {}\n{}\n{extra}",
            n + 1,
            n + 1,
            nnz + add,
            body.join("\n")
        )
    };
    let original = StructureModel::from_json_str(examples::l_frame()).unwrap();
    let d = export(&original, "mech");
    let edit = |name: &str, f: &dyn Fn(&str) -> String| {
        let p = d.join(name);
        let t = std::fs::read_to_string(&p).unwrap();
        std::fs::write(&p, f(&t)).unwrap();
    };
    let rows = std::fs::read_to_string(d.join("dofs.csv"))
        .unwrap()
        .lines()
        .count();
    edit("M.mtx", &|t| {
        let n = dim(t).1;
        grow(t, &format!("{} {} 1.0\n", n + 1, n + 1))
    });
    edit("K.mtx", &|t| grow(t, ""));
    edit("dofs.csv", &|t| format!("{t}loose,ux,9,9,9\n"));
    let e = StructureModel::from_file(&d.join("model.json"))
        .unwrap_err()
        .to_string();
    std::fs::remove_dir_all(&d).unwrap();
    assert!(
        e.starts_with("imported.stiffness_matrix: K.mtx: singular"),
        "{e}"
    );
    assert!(
        e.contains(&format!("dof (loose, ux), dofs.csv line {}", rows + 1)),
        "{e}"
    );
    // A constrained (grounded) stiffness: a spring to ground on the first dof.
    let e = broken("ground", "K.mtx", |t| {
        let mut l: Vec<String> = t.lines().map(str::to_string).collect();
        let size: Vec<usize> = l[1]
            .split_whitespace()
            .map(|x| x.parse().unwrap())
            .collect();
        l[1] = format!("{} {} {}", size[0], size[1], size[2] + 1);
        l.push("1 1 1e6".into());
        l.join("\n") + "\n"
    });
    assert!(
        e.starts_with("imported.stiffness_matrix: K.mtx: the rigid "),
        "{e}"
    );
    assert!(e.contains("strains the structure"), "{e}");
    // An attachment at a node the dof table does not have.
    let e = broken("node", "model.json", |t| {
        t.replacen("\"node\": \"tip\"", "\"node\": \"nowhere\"", 1)
    });
    assert_eq!(e, "rotors[1].node: unknown node \"nowhere\"");
    // A gimbal row (the full export's) is not structure.
    let e = broken("gimbal", "dofs.csv", |t| {
        t.to_string() + "cmg_bus,gimbal,0,0,0\n"
    });
    assert!(e.contains("is a CMG's gimbal angle, not structure"), "{e}");
    // A missing file.
    let e = broken("io", "model.json", |t| {
        t.replace("\"K.mtx\"", "\"nope.mtx\"")
    });
    assert!(e.starts_with("imported.stiffness_matrix: "), "{e}");
    assert!(
        Path::new(e.split(": ").nth(1).unwrap()).ends_with("nope.mtx"),
        "{e}"
    );
}
