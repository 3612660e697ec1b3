//! A structure file as written: its rotors and CMGs at their file speeds when no `--spin` is
//! given, its imported matrices read from beside the model file whatever the working
//! directory, and work-limit messages that count what the user asked for.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use gyrobeam_structure::{examples, export_structure_files, StructureModel};

fn dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("gyrobeam-speeds-{}-{tag}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn run_in(cwd: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_gyrobeam"))
        .current_dir(cwd)
        .args(args)
        .output()
        .expect("binary runs")
}

fn ok(cwd: &Path, args: &[&str]) -> String {
    let out = run_in(cwd, args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

/// The one line and exit status 2 of a refusal.
fn refused(cwd: &Path, args: &[&str]) -> String {
    let out = run_in(cwd, args);
    assert_eq!(out.status.code(), Some(2), "{args:?}");
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(err.lines().count(), 1, "{err}");
    err
}

fn json(text: &str) -> serde_json::Value {
    serde_json::from_str(text).unwrap()
}

fn small_l_frame() -> String {
    let text = examples::l_frame().replace("\"elements\": 20", "\"elements\": 4");
    assert_ne!(text, examples::l_frame());
    text
}

/// Two opposed wheels on a cantilever: +3000 and -3000 rad/s in the file.
fn opposed_wheels() -> String {
    r#"{
  "nodes": [
    {"name": "root", "position_m": [0.0, 0.0, 0.0]},
    {"name": "mid", "position_m": [1.0, 0.0, 0.0]},
    {"name": "tip", "position_m": [2.0, 0.0, 0.0]}
  ],
  "beams": [
    {"name": "a", "from": "root", "to": "mid", "mass_per_length_kg_m": 3.0, "ea_n": 1e8,
     "section_y": [0.0, 1.0, 0.0], "ei_y_n_m2": 5e4, "ei_z_n_m2": 3e4, "gj_n_m2": 2e4,
     "polar_inertia_per_length_kg_m": 0.01, "elements": 4},
    {"name": "b", "from": "mid", "to": "tip", "mass_per_length_kg_m": 3.0, "ea_n": 1e8,
     "section_y": [0.0, 1.0, 0.0], "ei_y_n_m2": 5e4, "ei_z_n_m2": 3e4, "gj_n_m2": 2e4,
     "polar_inertia_per_length_kg_m": 0.01, "elements": 4}
  ],
  "rotors": [
    {"name": "wheel_a", "node": "mid", "axis": [1.0, 0.0, 0.0], "mass_kg": 5.0,
     "spin_inertia_kg_m2": 0.2, "transverse_inertia_kg_m2": 0.12, "spin_rad_s": 3000.0},
    {"name": "wheel_b", "node": "tip", "axis": [1.0, 0.0, 0.0], "mass_kg": 5.0,
     "spin_inertia_kg_m2": 0.2, "transverse_inertia_kg_m2": 0.12, "spin_rad_s": -3000.0}
  ],
  "supports": [{"node": "root", "dofs": ["ux", "uy", "uz", "rx", "ry", "rz"]}]
}
"#
    .to_string()
}

fn frequencies(v: &serde_json::Value) -> Vec<Vec<f64>> {
    serde_json::from_value(v["frequency_hz"].clone()).unwrap()
}

/// Provenance: without `--spin` every part runs at its file speed, which is what driving
/// one part at its own file speed with `--rotor` gives (the others keep theirs): the two
/// requests build the same gyroscopic matrix, so the frequencies agree exactly. The
/// opposed wheels differ from both at +3000 (`--spin 3000` drives both), so the file's
/// sign is really used.
#[test]
fn without_spin_every_part_runs_at_its_file_speed() {
    let d = dir("file");
    std::fs::write(d.join("l.json"), small_l_frame()).unwrap();
    std::fs::write(d.join("w.json"), opposed_wheels()).unwrap();
    for method in ["exact", "fe"] {
        let base = ["--config", "l.json", "--modes", "6", "--format", "json"];
        let file = json(&ok(
            &d,
            &[&["campbell"][..], &base, &["--method", method]].concat(),
        ));
        let one = json(&ok(
            &d,
            &[
                &["campbell"][..],
                &base,
                &[
                    "--method",
                    method,
                    "--rotor",
                    "wheel_elbow",
                    "--spin",
                    "300",
                ],
            ]
            .concat(),
        ));
        assert_eq!(frequencies(&file), frequencies(&one), "{method}");
        assert_eq!(file["driven"], serde_json::json!([]));
        assert_eq!(file["spin_rad_s"], serde_json::json!([300.0]));

        let w = ["--config", "w.json", "--modes", "4", "--format", "json"];
        let file = json(&ok(
            &d,
            &[&["campbell"][..], &w, &["--method", method]].concat(),
        ));
        let b = json(&ok(
            &d,
            &[
                &["campbell"][..],
                &w,
                &["--method", method, "--rotor", "wheel_b", "--spin", "-3000"],
            ]
            .concat(),
        ));
        let same = json(&ok(
            &d,
            &[
                &["campbell"][..],
                &w,
                &["--method", method, "--spin", "3000"],
            ]
            .concat(),
        ));
        assert_eq!(frequencies(&file), frequencies(&b), "{method}");
        let (f, s) = (frequencies(&file), frequencies(&same));
        let moved = f[0]
            .iter()
            .zip(&s[0])
            .map(|(a, b)| (a - b).abs() / a)
            .fold(0.0, f64::max);
        assert!(
            moved > 1e-3,
            "{method}: opposed wheels equal co-rotating ones ({moved:e})"
        );

        // modes: the same frequencies as the Campbell row.
        let m = json(&ok(
            &d,
            &[
                "modes", "--config", "w.json", "--modes", "4", "--method", method, "--format",
                "json",
            ],
        ));
        let mf: Vec<f64> = m["modes"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x["frequency_hz"].as_f64().unwrap())
            .collect();
        for (a, b) in mf.iter().zip(&f[0]) {
            assert!(
                (a - b).abs() <= 1e-9 * b,
                "{method}: modes {a} campbell {b}"
            );
        }
    }
    // The response commands: without --spin, the driven rotor (the first) at its file speed.
    for cmd in [
        &[
            "frf",
            "--input",
            "wheel_b.radial_force",
            "--output",
            "tip.uy",
            "--freq",
            "0.5:50:7",
        ][..],
        &[
            "jitter",
            "--output",
            "tip.uy",
            "--static-imbalance",
            "1e-5",
            "--damping",
            "0.01",
        ],
        &[
            "statespace",
            "--inputs",
            "wheel_b.radial_force",
            "--outputs",
            "tip.uy",
        ],
        &["complex-modes"],
    ] {
        let common = ["--config", "w.json", "--format", "json"];
        let file = ok(&d, &[cmd, &common].concat());
        let given = ok(&d, &[cmd, &common, &["--spin", "3000"]].concat());
        assert_eq!(file, given, "{cmd:?}");
        let other = ok(&d, &[cmd, &common, &["--rotor", "wheel_b"]].concat());
        let other_given = ok(
            &d,
            &[cmd, &common, &["--rotor", "wheel_b", "--spin", "-3000"]].concat(),
        );
        assert_eq!(other, other_given, "{cmd:?}");
    }
    // What cannot be read from the file is refused in one line naming the flag.
    let e = refused(
        &d,
        &[
            "campbell", "--config", "w.json", "--modes", "2", "--rotor", "wheel_a",
        ],
    );
    assert!(e.contains("--rotor") && e.contains("--spin"), "{e}");
    let e = refused(&d, &["campbell", "--modes", "2"]);
    assert!(e.contains("--spin") && e.contains("beam"), "{e}");
    let e = refused(
        &d,
        &["frf", "--input", "rotor.radial_force", "--output", "tip.ux"],
    );
    assert!(e.contains("--spin") && e.contains("beam"), "{e}");
    std::fs::remove_dir_all(&d).unwrap();
}

/// Writes the structure-only export of `text` (a structure file) into `d`.
fn export_into(text: &str, d: &Path) {
    let model = StructureModel::from_json_str(text).unwrap();
    for (name, body) in export_structure_files(&model).unwrap() {
        std::fs::write(d.join(name), body).unwrap();
    }
}

/// Provenance: one model run from its own folder is the reference; the same command run
/// from a folder holding a decoy export (the same file names and dofs, a 30 % stiffer arm)
/// must give the reference, not the decoy's answer (which the decoy run from its own folder
/// shows to differ).
#[test]
fn imported_matrices_are_read_beside_the_model_file() {
    let (real, decoy) = (dir("real"), dir("decoy"));
    export_into(&small_l_frame(), &real);
    let stiffer = small_l_frame().replacen("\"ei_y_n_m2\": 3.0e4", "\"ei_y_n_m2\": 3.9e4", 1);
    assert_ne!(stiffer, small_l_frame());
    export_into(&stiffer, &decoy);
    let model = real.join("model.json");
    let model = model.to_str().unwrap();
    let commands: [&[&str]; 7] = [
        &["campbell", "--modes", "5", "--spin", "0:400:3"],
        &["modes", "--modes", "3", "--spin", "100"],
        &[
            "frf",
            "--input",
            "wheel_tip.radial_force",
            "--output",
            "tip.ux",
            "--freq",
            "0.1:10:5",
            "--spin",
            "100",
        ],
        &[
            "jitter",
            "--output",
            "tip.ux",
            "--static-imbalance",
            "1e-5",
            "--spin",
            "10:100:4",
            "--damping",
            "0.01",
        ],
        &[
            "statespace",
            "--inputs",
            "wheel_tip.radial_force",
            "--outputs",
            "tip.ux",
            "--spin",
            "100",
            "--modes",
            "6",
        ],
        &["critical-speeds", "--spin", "0:400:9", "--branches", "3"],
        &["complex-modes", "--spin", "100", "--modes", "6"],
    ];
    for cmd in commands {
        let here = ok(
            &real,
            &[cmd, &["--config", "model.json", "--format", "json"]].concat(),
        );
        let elsewhere = ok(
            &decoy,
            &[cmd, &["--config", model, "--format", "json"]].concat(),
        );
        let decoys = ok(
            &decoy,
            &[cmd, &["--config", "model.json", "--format", "json"]].concat(),
        );
        assert_eq!(here, elsewhere, "{cmd:?}");
        assert_ne!(here, decoys, "{cmd:?}: the decoy is no decoy");
    }
    std::fs::remove_dir_all(&real).unwrap();
    std::fs::remove_dir_all(&decoy).unwrap();
}

/// The critical-speed search of `campbell --orders` evaluates about three times the grid;
/// a refusal names the speeds asked (not three times as many) and the factor apart.
#[test]
fn work_limits_count_the_speeds_asked() {
    let d = dir("work");
    std::fs::write(d.join("l.json"), small_l_frame()).unwrap();
    for method in ["exact", "fe"] {
        let e = refused(
            &d,
            &[
                "campbell",
                "--config",
                "l.json",
                "--modes",
                "20",
                "--spin",
                "0:1000:100001",
                "--orders",
                "1",
                "--method",
                method,
            ],
        );
        // The library's words name no flag: "the orders search" (was "the --orders search").
        assert!(
            e.contains("100001 speeds x 3 (the orders search)") && !e.contains("300003"),
            "{e}"
        );
    }
    std::fs::remove_dir_all(&d).unwrap();
}
