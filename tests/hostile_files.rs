//! Hostile files and outputs: repeated keys, names that would break a CSV, a file name or a
//! response key, outputs that would overwrite an input or leave a partial set, a closed
//! standard output, endless inputs and Matrix Market headers that lie about their size.
//! Each case: exit 2 (1 for a failed write) with one line naming the field or flag, and
//! the target folder as it was.

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

fn dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("gyrobeam-files-{}-{tag}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn run(cwd: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_gyrobeam"))
        .current_dir(cwd)
        .args(args)
        .output()
        .expect("binary runs")
}

/// The last stderr line of a refusal with exit status `code` (earlier lines may only say
/// which model was read).
fn refused(cwd: &Path, args: &[&str], code: i32) -> String {
    let out = run(cwd, args);
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(out.status.code(), Some(code), "{args:?}: {err}");
    let last = err.lines().last().unwrap_or("").to_string();
    assert!(
        err.lines()
            .all(|l| l == last || l.starts_with("gyrobeam: read a")),
        "{args:?}: more than one message: {err}"
    );
    last
}

/// Names of the files in `d`, sorted, hidden ones included.
fn listing(d: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(d)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

fn l_frame() -> serde_json::Value {
    serde_json::from_str(gyrobeam_structure::examples::l_frame()).unwrap()
}

/// A JSON parser keeps the last of two equal keys; the model readers name the key instead.
#[test]
fn repeated_keys_are_refused_by_path() {
    let d = dir("keys");
    let beam = r#"{"beam": {"length_m": 10.0, "mass_per_length_kg_m": 15.0, "length_m": 5.0,
        "ei_in_plane_n_m2": 11820.0, "ei_out_of_plane_n_m2": 11820.0, "gj_n_m2": 25000.0,
        "polar_inertia_per_length_kg_m": 2.5},
        "rotor": {"mass_kg": 5.236, "spin_inertia_kg_m2": 0.2909, "transverse_inertia_kg_m2": 0.5818}}"#;
    std::fs::write(d.join("beam.json"), beam).unwrap();
    let e = refused(
        &d,
        &[
            "campbell",
            "--config",
            "beam.json",
            "--spin",
            "0",
            "--modes",
            "2",
        ],
        2,
    );
    assert!(e.contains("beam.length_m") && e.contains("twice"), "{e}");
    let text = gyrobeam_structure::examples::l_frame().replacen(
        "\"mass_kg\": 4.0,",
        "\"mass_kg\": 4.0, \"mass_kg\": 40.0,",
        1,
    );
    assert_ne!(text, gyrobeam_structure::examples::l_frame());
    std::fs::write(d.join("s.json"), text).unwrap();
    for cmd in [
        &["campbell", "--modes", "2"][..],
        &[
            "frf",
            "--input",
            "wheel_tip.radial_force",
            "--output",
            "tip.ux",
            "--freq",
            "1",
        ],
    ] {
        let e = refused(&d, &[cmd, &["--config", "s.json"]].concat(), 2);
        assert!(
            e.contains("rotors[1].mass_kg") && e.contains("twice"),
            "{e}"
        );
    }
    std::fs::remove_dir_all(&d).unwrap();
}

/// Names become file names, CSV fields and response keys: a path, a separator, white space
/// or a leading '-' is refused where the name is read, and nothing is written.
#[test]
fn names_that_break_files_or_keys_are_refused() {
    let d = dir("names");
    let out = d.join("out");
    for bad in [
        "x/../../ESCAPED",
        "a#b",
        "a,b",
        "a\nb",
        " wheel",
        "-w",
        "tip.ux",
        "",
    ] {
        let mut v = l_frame();
        v["rotors"][1]["name"] = serde_json::json!(bad);
        std::fs::write(d.join("m.json"), v.to_string()).unwrap();
        let e = refused(&d, &["matrices", "--config", "m.json", "--out", "out"], 2);
        assert!(e.contains("rotors[1].name"), "{bad:?}: {e}");
        assert!(!out.exists(), "{bad:?}: matrices wrote {out:?}");
    }
    assert!(!d.parent().unwrap().join("ESCAPED.mtx").exists());
    // A line of sight may not be named like an output it would shadow.
    std::fs::write(d.join("ok.json"), l_frame().to_string()).unwrap();
    let e = refused(
        &d,
        &[
            "frf",
            "--config",
            "ok.json",
            "--input",
            "wheel_tip.radial_force",
            "--output",
            "tip.ux",
            "--freq",
            "1",
            "--los",
            "tip.ux=tip.uy:1",
        ],
        2,
    );
    assert!(e.contains("--los[0]"), "{e}");
    // The names gyrobeam writes itself, `<member>#<k>` points in an export, read back.
    let exported = d.join("exp");
    let ok = run(
        &d,
        &[
            "matrices",
            "--config",
            "ok.json",
            "--out",
            "exp",
            "--structure-only",
        ],
    );
    assert!(ok.status.success());
    let back = run(
        &exported,
        &[
            "campbell",
            "--config",
            "model.json",
            "--modes",
            "2",
            "--spin",
            "0",
        ],
    );
    assert!(
        back.status.success(),
        "{}",
        String::from_utf8_lossy(&back.stderr)
    );
    std::fs::remove_dir_all(&d).unwrap();
}

/// An output that resolves to an input is refused before anything is written, for one
/// file (`--out`) and for a set (`matrices --out` over its own imported model).
#[test]
fn outputs_never_overwrite_inputs() {
    let d = dir("inputs");
    std::fs::write(d.join("m.json"), l_frame().to_string()).unwrap();
    let before = std::fs::read(d.join("m.json")).unwrap();
    for out in ["m.json", "./m.json"] {
        let e = refused(
            &d,
            &[
                "campbell", "--config", "m.json", "--modes", "2", "--out", out,
            ],
            2,
        );
        assert!(e.contains("--out") && e.contains("input"), "{e}");
    }
    assert_eq!(std::fs::read(d.join("m.json")).unwrap(), before);
    let ok = run(
        &d,
        &[
            "matrices",
            "--config",
            "m.json",
            "--out",
            "exp",
            "--structure-only",
        ],
    );
    assert!(ok.status.success());
    let exp = d.join("exp");
    let files = listing(&exp);
    let k = std::fs::read(exp.join("K.mtx")).unwrap();
    let e = refused(
        &exp,
        &["matrices", "--config", "model.json", "--out", "."],
        2,
    );
    assert!(e.contains("--out") && e.contains("input"), "{e}");
    assert_eq!(listing(&exp), files);
    assert_eq!(std::fs::read(exp.join("K.mtx")).unwrap(), k);
    std::fs::remove_dir_all(&d).unwrap();
}

/// A single output replaces the old file whole (no temporary left beside it); a set that
/// cannot be completed leaves the folder as it was.
#[test]
fn outputs_are_written_whole_or_not_at_all() {
    let d = dir("atomic");
    std::fs::write(d.join("m.json"), l_frame().to_string()).unwrap();
    std::fs::write(
        d.join("c.txt"),
        "old content that is much longer than nothing\n".repeat(50),
    )
    .unwrap();
    let ok = run(
        &d,
        &[
            "campbell", "--config", "m.json", "--modes", "2", "--out", "c.txt",
        ],
    );
    assert!(ok.status.success());
    let text = std::fs::read_to_string(d.join("c.txt")).unwrap();
    assert!(
        text.starts_with("spin [rad/s]") && !text.contains("old content"),
        "{text}"
    );
    assert_eq!(listing(&d), ["c.txt", "m.json"]);
    // A set: one of its names is taken by a folder, so no file of the set may land.
    let out = d.join("set");
    std::fs::create_dir_all(out.join("dofs.csv")).unwrap();
    let e = refused(&d, &["matrices", "--config", "m.json", "--out", "set"], 2);
    assert!(e.contains("dofs.csv"), "{e}");
    assert_eq!(listing(&out), ["dofs.csv"]);
    // A figure set the same way: its PNG's name is taken, so its SVG must not land either.
    let figs = d.join("figs");
    std::fs::create_dir_all(figs.join("structure_campbell.png")).unwrap();
    let e = refused(
        &d,
        &[
            "figures",
            "--config",
            "m.json",
            "--out",
            "figs",
            "--only",
            "structure_campbell",
        ],
        2,
    );
    assert!(e.contains("structure_campbell.png"), "{e}");
    assert_eq!(listing(&figs), ["structure_campbell.png"]);
    std::fs::remove_dir_all(&d).unwrap();
}

/// A standard output closed at start (`>&-`) is a failed write: exit 1 naming stdout.
#[test]
fn a_closed_standard_output_is_a_failure() {
    let d = dir("closed");
    std::fs::write(d.join("m.json"), l_frame().to_string()).unwrap();
    // `sh -c '... >&-'` closes descriptor 1 for the child, as a user's shell does.
    let bin = env!("CARGO_BIN_EXE_gyrobeam");
    let out = Command::new("sh")
        .current_dir(&d)
        .arg("-c")
        .arg(format!("'{bin}' campbell --config m.json --modes 2 >&-"))
        .stderr(Stdio::piped())
        .output()
        .unwrap();
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(err.lines().last().unwrap().contains("stdout"), "{err}");
    // Redirected to /dev/null on purpose is a success.
    let null = Command::new("sh")
        .current_dir(&d)
        .arg("-c")
        .arg(format!(
            "'{bin}' campbell --config m.json --modes 2 >/dev/null"
        ))
        .output()
        .unwrap();
    assert!(null.status.success());
    std::fs::remove_dir_all(&d).unwrap();
}

/// Inputs are bounded before they size an allocation: an endless file, and a Matrix Market
/// size line declaring more entries than its file or its matrix can hold.
#[test]
fn inputs_are_bounded_before_they_size_anything() {
    let d = dir("bounded");
    let e = refused(
        &d,
        &[
            "campbell",
            "--config",
            "/dev/zero",
            "--spin",
            "0",
            "--modes",
            "2",
        ],
        2,
    );
    assert!(
        e.contains("--config /dev/zero") && e.contains("limit"),
        "{e}"
    );
    std::fs::write(d.join("m.json"), l_frame().to_string()).unwrap();
    assert!(run(
        &d,
        &[
            "matrices",
            "--config",
            "m.json",
            "--out",
            "exp",
            "--structure-only"
        ]
    )
    .status
    .success());
    let exp = d.join("exp");
    let k = std::fs::read_to_string(exp.join("K.mtx")).unwrap();
    let size = k.lines().find(|l| !l.starts_with('%')).unwrap().to_string();
    let n: usize = size.split_whitespace().next().unwrap().parse().unwrap();
    for (declared, what) in [
        (format!("{n} {n} 1000000000"), "holds"),
        (format!("{n} {n} {}", n * 10), "bytes"),
    ] {
        std::fs::write(exp.join("K.mtx"), k.replacen(&size, &declared, 1)).unwrap();
        let e = refused(
            &exp,
            &["campbell", "--config", "model.json", "--modes", "2"],
            2,
        );
        assert!(e.contains("K.mtx") && e.contains(what), "{declared}: {e}");
    }
    std::fs::remove_dir_all(&d).unwrap();
}

/// Each refusal names the real cause in the user's terms.
#[test]
fn messages_name_the_real_cause() {
    let d = dir("messages");
    let mut v = l_frame();
    v["lines_of_sight"] = serde_json::json!([{"name": "los", "terms": [{"node": "tip", "dof": "qq", "weight": 1.0}]}]);
    std::fs::write(d.join("los.json"), v.to_string()).unwrap();
    let e = refused(&d, &["campbell", "--config", "los.json", "--modes", "2"], 2);
    assert!(e.contains("lines_of_sight[0].terms[0].dof"), "{e}");
    let mut v = l_frame();
    v["rotors"][0]["spin_inertia_kg_m2"] = serde_json::json!(1e308);
    std::fs::write(d.join("is.json"), v.to_string()).unwrap();
    let e = refused(&d, &["campbell", "--config", "is.json", "--modes", "2"], 2);
    assert!(e.contains("rotors[0].spin_inertia_kg_m2 = 1e308"), "{e}");
    std::fs::write(d.join("m.json"), l_frame().to_string()).unwrap();
    let e = refused(
        &d,
        &[
            "jitter",
            "--config",
            "m.json",
            "--output",
            "tip.ux",
            "--harmonic",
            "2:nan:0:0",
            "--spin",
            "100",
        ],
        2,
    );
    assert!(
        e.contains("--harmonic[0]") && !e.contains("disturbance"),
        "{e}"
    );
    let e = refused(
        &d,
        &[
            "jitter",
            "--config",
            "m.json",
            "--output",
            "tip.ux",
            "--static-imbalance",
            "inf",
            "--spin",
            "100",
        ],
        2,
    );
    assert!(
        e.contains("--static-imbalance") && !e.contains("disturbance"),
        "{e}"
    );
    let long = "1".repeat(100_000);
    let e = refused(
        &d,
        &[
            "campbell", "--config", "m.json", "--modes", "2", "--spin", &long,
        ],
        2,
    );
    assert!(e.len() < 1000 && e.contains("--spin"), "{} bytes", e.len());
    for cmd in [
        &["matrices", "--out", "o"][..],
        &["simulate", "--duration", "0.01"],
    ] {
        let e = refused(&d, &[cmd, &["--config", "absent.json"]].concat(), 2);
        assert!(
            e.contains("--config absent.json") && !e.contains("not a structure"),
            "{e}"
        );
    }
    // A load that overflows at the top speed is named by its flag.
    let e = refused(
        &d,
        &[
            "jitter",
            "--config",
            "m.json",
            "--output",
            "tip.ux",
            "--static-imbalance",
            "1e308",
            "--spin",
            "100",
            "--damping",
            "0.01",
            "--format",
            "json",
        ],
        2,
    );
    assert!(
        e.contains("--static-imbalance") && e.contains("not a finite load"),
        "{e}"
    );
    std::fs::remove_dir_all(&d).unwrap();
}

/// Degenerate but valid models: nothing free in the mesh is a clear refusal naming
/// `supports`; a lone free rigid body is answered (rigid motion only, no elastic mode).
#[test]
fn degenerate_models_are_answered_or_refused_clearly() {
    let d = dir("degenerate");
    let fixed = r#"{"nodes": [{"name": "a", "position_m": [0, 0, 0]}, {"name": "b", "position_m": [1, 0, 0]}],
 "beams": [{"name": "m", "from": "a", "to": "b", "mass_per_length_kg_m": 1.0, "ea_n": 1e7, "section_y": [0, 1, 0],
   "ei_y_n_m2": 1e4, "ei_z_n_m2": 1e4, "gj_n_m2": 1e4, "polar_inertia_per_length_kg_m": 0.01, "elements": 1}],
 "rotors": [{"name": "w", "node": "b", "axis": [1, 0, 0], "mass_kg": 1, "spin_inertia_kg_m2": 0.1, "transverse_inertia_kg_m2": 0.05}],
 "supports": [{"node": "a", "dofs": ["ux", "uy", "uz", "rx", "ry", "rz"]}, {"node": "b", "dofs": ["ux", "uy", "uz", "rx", "ry", "rz"]}]}"#;
    std::fs::write(d.join("fixed.json"), fixed).unwrap();
    for cmd in [
        &[
            "campbell", "--spin", "0:10:3", "--modes", "2", "--method", "fe",
        ][..],
        &["critical-speeds", "--spin", "0:10:3"],
        &[
            "frf",
            "--input",
            "w.radial_force",
            "--output",
            "b.uy",
            "--freq",
            "1",
            "--direct",
        ],
        &[
            "frf",
            "--input",
            "w.radial_force",
            "--output",
            "b.uy",
            "--freq",
            "1",
        ],
    ] {
        let e = refused(&d, &[cmd, &["--config", "fixed.json"]].concat(), 2);
        assert!(
            e.contains("supports") && e.contains("nothing moves"),
            "{cmd:?}: {e}"
        );
    }
    // The exact method keeps the member's own clamped modes. Provenance: the clamped-clamped
    // Euler-Bernoulli beam, (beta L)^2 sqrt(EI/(m L^4)) with beta L = 4.730040744862704 (the
    // first root of cos x cosh x = 1), twice (two bending planes, EI equal), and the
    // clamped-clamped shaft's torsion pi sqrt(GJ/I_P)/L.
    let out = run(
        &d,
        &[
            "campbell",
            "--config",
            "fixed.json",
            "--modes",
            "3",
            "--spin",
            "0",
            "--format",
            "json",
        ],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let f: Vec<f64> = serde_json::from_value(v["frequency_hz"][0].clone()).unwrap();
    let tau = 2.0 * std::f64::consts::PI;
    let bending = 4.730040744862704f64.powi(2) * (1e4f64 / 1.0).sqrt() / tau;
    let torsion = std::f64::consts::PI * (1e4f64 / 0.01).sqrt() / tau;
    for (got, want) in f.iter().zip([bending, bending, torsion]) {
        assert!((got - want).abs() <= 1e-9 * want, "{got} vs {want}");
    }
    let lone = r#"{"nodes": [{"name": "c", "position_m": [0, 0, 0]}],
 "rigid_bodies": [{"name": "b", "node": "c", "mass_kg": 10, "inertia_kg_m2": [[1, 0, 0], [0, 2, 0], [0, 0, 3]]}],
 "rotors": [{"name": "w", "node": "c", "axis": [1, 0, 0], "mass_kg": 1, "spin_inertia_kg_m2": 0.1,
   "transverse_inertia_kg_m2": 0.05, "spin_rad_s": 100}]}"#;
    std::fs::write(d.join("lone.json"), lone).unwrap();
    // Provenance: a free rigid body of mass m = 10 + 1 kg under a unit force through its
    // centre of mass moves as 1/(m w^2): at 1 Hz, 1/(11 (2 pi)^2) m/N, by both solutions.
    let expected = 1.0 / (11.0 * (2.0 * std::f64::consts::PI).powi(2));
    for direct in [false, true] {
        let mut args = vec![
            "frf",
            "--config",
            "lone.json",
            "--input",
            "w.radial_force",
            "--output",
            "c.uy",
            "--freq",
            "1",
            "--format",
            "json",
        ];
        if direct {
            args.push("--direct");
        }
        let out = run(&d, &args);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        let h = v["rows"][0]["magnitude"].as_f64().unwrap();
        assert!(
            (h - expected).abs() <= 1e-9 * expected,
            "direct {direct}: {h} vs {expected}"
        );
    }
    let out = run(
        &d,
        &[
            "critical-speeds",
            "--config",
            "lone.json",
            "--spin",
            "0:10:3",
        ],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    std::fs::remove_dir_all(&d).unwrap();
}
