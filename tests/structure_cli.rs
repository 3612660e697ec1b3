//! The command line on structure files (gyrobeam-structure behind `gyrobeam`).
use std::process::{Command, Output};

fn gyrobeam(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_gyrobeam"))
        .args(args)
        .output()
        .expect("binary runs")
}

fn example_file(name: &str) -> String {
    let o = gyrobeam(&["model", "--example", name]);
    assert!(o.status.success());
    let dir = std::env::temp_dir().join(format!("gyrobeam-structure-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(format!("{name}.json"));
    std::fs::write(&p, &o.stdout).unwrap();
    p.to_string_lossy().into_owned()
}

#[test]
fn campbell_of_a_structure_file_has_the_beam_keys_plus_whirl_by_rotor() {
    let f = example_file("l-frame");
    let o = gyrobeam(&[
        "campbell",
        "--config",
        &f,
        "--spin",
        "0:600:3",
        "--modes",
        "4",
        "--rotor",
        "wheel_tip",
        "--method",
        "fe",
        "--format",
        "json",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(String::from_utf8_lossy(&o.stderr).contains("structure model"));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["model_kind"], "structure");
    assert_eq!(v["spin_rad_s"].as_array().unwrap().len(), 3);
    assert_eq!(v["frequency_hz"][2].as_array().unwrap().len(), 4);
    assert_eq!(
        v["whirl_by_rotor"]["wheel_tip"][2]
            .as_array()
            .unwrap()
            .len(),
        4
    );
    assert_eq!(v["driven"][0], "wheel_tip");
    assert!(v["events"].is_array() && v["whirl"].is_array() && v["branch"].is_array());
    // The same numbers as the library.
    let m =
        gyrobeam_structure::StructureModel::from_json_str(gyrobeam_structure::examples::l_frame())
            .unwrap();
    let a = gyrobeam_structure::StructureAnalysis::new(&m, 4, &Default::default()).unwrap();
    let mut spins = m.file_spins_rad_s();
    spins[1] = 600.0;
    let s = a.spectrum(&spins);
    let hz = s.omega_rad_s[1] / (2.0 * std::f64::consts::PI);
    assert_eq!(v["frequency_hz"][2][1].as_f64().unwrap(), hz);
}

#[test]
fn modes_of_a_structure_file_report_nodes_ellipses_and_energy() {
    let f = example_file("cantilever-rotor");
    let o = gyrobeam(&[
        "modes", "--config", &f, "--spin", "800", "--modes", "2", "--format", "json",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let m0 = &v["modes"][0];
    assert_eq!(m0["nodes"].as_array().unwrap().len(), 3);
    assert_eq!(
        m0["nodes"][2]["rotation_rad"][0].as_array().unwrap().len(),
        2
    );
    assert!(
        m0["ellipses"]["overhung"]["semi_major_rad"]
            .as_f64()
            .unwrap()
            > 0.0
    );
    let ke = &m0["kinetic_energy_share"];
    let total: f64 = ["by_member", "by_rigid_body", "by_rotor"]
        .iter()
        .flat_map(|k| {
            ke[k]
                .as_object()
                .unwrap()
                .values()
                .map(|x| x.as_f64().unwrap())
                .collect::<Vec<_>>()
        })
        .sum();
    // Shares of x^H M x = 1, from the parts' own mass matrices.
    assert!((total - 1.0).abs() < 1e-9, "{total}");
}

#[test]
fn bad_structure_input_is_one_line_exit_2() {
    let f = example_file("tripod");
    let bad = std::fs::read_to_string(&f).unwrap().replacen(
        "\"section_y\": [0.0, 0.0, 1.0]",
        "\"section_y\": [2.0, 0.0, -3.0]",
        1,
    );
    let p = f.replace("tripod.json", "bad.json");
    std::fs::write(&p, bad).unwrap();
    for args in [
        vec!["campbell", "--config", &p, "--spin", "1", "--modes", "2"],
        vec![
            "campbell", "--config", &f, "--spin", "1", "--modes", "2", "--rotor", "nope",
        ],
        vec!["model", "--example", "nope"],
        vec!["campbell", "--spin", "1", "--modes", "2", "--rotor", "x"],
    ] {
        let o = gyrobeam(&args);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
        assert!(o.stdout.is_empty());
    }
    let o = gyrobeam(&["campbell", "--config", &p, "--spin", "1", "--modes", "2"]);
    assert!(String::from_utf8_lossy(&o.stderr)
        .contains("beams[0].section_y: parallel to the beam axis"));
}

/// `matrices --structure-only` writes a model.json that every structure command reads
/// back (the attachments named again, the matrices imported); a broken imported file is
/// one line on stderr and exit code 2.
#[test]
fn structure_only_export_feeds_every_structure_command() {
    let f = example_file("l-frame");
    let out = std::env::temp_dir().join(format!("gyrobeam-structure-only-{}", std::process::id()));
    let out_s = out.to_string_lossy().into_owned();
    let o = gyrobeam(&[
        "matrices",
        "--config",
        &f,
        "--out",
        &out_s,
        "--structure-only",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let model = out.join("model.json").to_string_lossy().into_owned();
    let again = out.with_extension("again");
    let again_s = again.to_string_lossy().into_owned();
    for args in [
        vec![
            "campbell", "--config", &model, "--spin", "0:300:2", "--modes", "3",
        ],
        vec!["modes", "--config", &model, "--spin", "100", "--modes", "2"],
        vec![
            "simulate",
            "--config",
            &model,
            "--duration",
            "0.01",
            "--profile",
            "wheel_tip=ramp:400:500:0.01",
            "--gimbal-rate",
            "cmg_bus=sine:0:0.1:5",
            "--format",
            "json",
        ],
        vec!["matrices", "--config", &model, "--out", &again_s],
    ] {
        let o = gyrobeam(&args);
        assert!(
            o.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
    }
    // The full export over the folder of its own imported model would replace the
    // matrices it reads (and make the model unreadable): refused, the folder unchanged.
    let before = std::fs::read(out.join("K.mtx")).unwrap();
    let o = gyrobeam(&["matrices", "--config", &model, "--out", &out_s]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("is an input"));
    assert_eq!(std::fs::read(out.join("K.mtx")).unwrap(), before);
    std::fs::remove_dir_all(&again).unwrap();
    let k = out.join("K.mtx");
    let text = std::fs::read_to_string(&k).unwrap();
    std::fs::write(&k, text.replacen("symmetric", "general", 1)).unwrap();
    let o = gyrobeam(&[
        "campbell", "--config", &model, "--spin", "0", "--modes", "2",
    ]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.contains("imported.stiffness_matrix: K.mtx line "),
        "{err}"
    );
    std::fs::remove_dir_all(&out).unwrap();
}

/// The exact method's work estimate is its factorisation's: 1,000 parallel members between
/// the l-frame's nodes (the dense factor took 18.6 s for 10 modes, and an estimate of
/// 18 freedoms had let it start) are answered on node blocks, the members' 1,000-fold
/// clamped-clamped frequency (arm1 bending about its local z: $4.730^2\sqrt{EI_z/(mL^4)}
/// /2\pi$ = 8.2234 Hz) listed from mode 5; 2,000 modes are refused up front naming
/// `--spin/--modes`; `--method fe` answers.
#[test]
fn exact_work_follows_the_factorisation() {
    let v = crate::hostile_sizes::parallel(1000);
    let dir = std::env::temp_dir().join(format!("gyrobeam-par-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("par.json");
    std::fs::write(&path, v.to_string()).unwrap();
    let run = |modes: &str, method: Option<&str>| {
        let mut c = std::process::Command::new(env!("CARGO_BIN_EXE_gyrobeam"));
        c.args(["campbell", "--modes", modes, "--format", "csv", "--config"])
            .arg(&path);
        if let Some(m) = method {
            c.args(["--method", m]);
        }
        c.output().unwrap()
    };
    let o = run("10", None);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let out = String::from_utf8_lossy(&o.stdout);
    // Long format: spin_rad_s, mode, frequency_hz, ...
    let hz: Vec<f64> = out
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(2).unwrap().parse().unwrap())
        .collect();
    assert_eq!(hz.len(), 10, "{out}");
    let clamped_hz = 4.730_040_744_862_704f64.powi(2) * (2e4 / (6.0 * 625.0f64)).sqrt()
        / (2.0 * std::f64::consts::PI);
    for &f in &hz[4..] {
        assert!(
            ((f - clamped_hz) / clamped_hz).abs() < 1e-9,
            "{f} vs {clamped_hz}: {out}"
        );
    }
    let o = run("2000", None);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("--spin/--modes") && err.contains("pole coordinates"),
        "{err}"
    );
    let o = run("10", Some("fe"));
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
