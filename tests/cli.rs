//! The command line: output contracts and bad input (exit 2, one line naming the field).

use std::process::{Command, Output};

fn gyrobeam(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_gyrobeam"))
        .args(args)
        .output()
        .expect("binary runs")
}

fn tmp(name: &str, text: &str) -> String {
    let dir = std::env::temp_dir().join(format!("gyrobeam-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p.to_string_lossy().into_owned()
}

fn assert_usage_error(args: &[&str], needle: &str) {
    let o = gyrobeam(args);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    assert_eq!(
        err.trim_end().lines().count(),
        1,
        "{args:?}: one line, got {err:?}"
    );
    assert!(
        err.contains(needle),
        "{args:?}: {err:?} should name {needle:?}"
    );
    assert!(!err.contains("panicked"), "{err}");
    assert!(o.stdout.is_empty());
}

#[test]
fn campbell_json_contract() {
    let o = gyrobeam(&[
        "campbell",
        "--spin",
        "0:1000:11",
        "--modes",
        "3",
        "--format",
        "json",
    ]);
    assert!(o.status.success());
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["spin_rad_s"].as_array().unwrap().len(), 11);
    assert_eq!(v["frequency_hz"][10].as_array().unwrap().len(), 3);
    assert_eq!(v["whirl"][10][0], "forward");
    assert_eq!(v["whirl"][0][0], "none");
    assert_eq!(v["frequency_hz"][0][0], 0.0);
    assert_eq!(v["model"]["beam"]["gj_n_m2"], 25000.0);
    assert_eq!(v["model"]["rotor"]["spin_inertia_kg_m2"], 0.2909);
    // The same numbers as the library.
    let lib = gyrobeam::campbell::natural_frequencies(&gyrobeam::pde::Model::thesis(), 1000.0, 3)
        .unwrap();
    assert_eq!(
        v["frequency_hz"][10][2].as_f64().unwrap(),
        lib[2].frequency_hz
    );
}

#[test]
fn campbell_csv_and_table_and_out_file() {
    let o = gyrobeam(&[
        "campbell", "--spin", "10", "--modes", "2", "--format", "csv",
    ]);
    let text = String::from_utf8(o.stdout).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("spin_rad_s,mode,frequency_hz,whirl"));
    assert_eq!(lines.count(), 2);
    let o = gyrobeam(&["campbell", "--spin", "0:100:3", "--modes", "2"]);
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(text.contains("mode 2 [Hz]") && text.contains("forward/backward whirl"));
    let out = tmp("c.json", "");
    let o = gyrobeam(&[
        "campbell", "--spin", "5", "--modes", "2", "--format", "json", "--out", &out,
    ]);
    assert!(o.status.success() && o.stdout.is_empty());
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    assert_eq!(v["spin_rad_s"][0], 5.0);
}

#[test]
fn modes_json_contract() {
    let o = gyrobeam(&[
        "modes", "--spin", "1000", "--modes", "3", "--points", "11", "--format", "json",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["spin_rad_s"], 1000.0);
    let m = &v["modes"][0];
    for key in [
        "index",
        "frequency_hz",
        "whirl",
        "tip",
        "z_m",
        "bending",
        "torsion",
    ] {
        assert!(!m[key].is_null(), "missing {key}");
    }
    assert_eq!(m["z_m"].as_array().unwrap().len(), 11);
    assert_eq!(m["whirl"], "forward");
    assert!(m["tip"]["slope"].is_number() && m["tip"]["twist"].is_number());
    // Zero spin: mode 1 is the 0 Hz rigid rotation.
    let o = gyrobeam(&["modes", "--spin", "0", "--modes", "2", "--format", "json"]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["modes"][0]["frequency_hz"], 0.0);
    assert_eq!(v["modes"][0]["whirl"], "none");
}

#[test]
fn model_default_round_trips_through_config() {
    let o = gyrobeam(&["model", "--default"]);
    assert!(o.status.success());
    let text = String::from_utf8(o.stdout).unwrap();
    let path = tmp("model.json", &text);
    let a = gyrobeam(&[
        "campbell", "--spin", "7", "--modes", "4", "--format", "json", "--config", &path,
    ]);
    let b = gyrobeam(&[
        "campbell", "--spin", "7", "--modes", "4", "--format", "json",
    ]);
    assert!(a.status.success());
    assert_eq!(a.stdout, b.stdout);
}

#[test]
fn bad_config_files_name_the_field() {
    let good: serde_json::Value =
        serde_json::from_str(&gyrobeam::pde::Model::thesis().to_json_pretty()).unwrap();
    let mut v = good.clone();
    v["beam"]["gj_n_m2"] = serde_json::json!(-1);
    let p = tmp("neg.json", &v.to_string());
    assert_usage_error(
        &["campbell", "--spin", "1", "--modes", "1", "--config", &p],
        "beam.gj_n_m2 must be > 0, got -1",
    );
    let mut v = good.clone();
    v["rotor"]["mass_kg"] = serde_json::json!("x");
    let p = tmp("nan.json", &v.to_string());
    assert_usage_error(
        &["modes", "--spin", "1", "--modes", "1", "--config", &p],
        "rotor.mass_kg",
    );
    let mut v = good.clone();
    v["beam"]["length_m"] = serde_json::json!(0.0);
    let p = tmp("zero.json", &v.to_string());
    assert_usage_error(
        &["campbell", "--spin", "1", "--modes", "1", "--config", &p],
        "beam.length_m must be > 0, got 0",
    );
    let mut v = good.clone();
    v["beam"]
        .as_object_mut()
        .unwrap()
        .remove("ei_in_plane_n_m2");
    let p = tmp("missing.json", &v.to_string());
    assert_usage_error(
        &["campbell", "--spin", "1", "--modes", "1", "--config", &p],
        "beam.ei_in_plane_n_m2 is missing",
    );
    // A non-finite number is not representable in JSON; 1e999 overflows the parser, and
    // the message names the field it was given for.
    let p = tmp("inf.json", &good.to_string().replace("25000.0", "1e999"));
    assert_usage_error(
        &["campbell", "--spin", "1", "--modes", "1", "--config", &p],
        "beam.gj_n_m2 must be a number, got 1e999",
    );
    let p = tmp("bad.json", "{\n \"beam\": {\n  \"length_m\": 10,,\n");
    assert_usage_error(
        &["campbell", "--spin", "1", "--modes", "1", "--config", &p],
        "line 3, column",
    );
    assert_usage_error(
        &[
            "campbell",
            "--spin",
            "1",
            "--modes",
            "1",
            "--config",
            "/nonexistent/m.json",
        ],
        "--config /nonexistent/m.json",
    );
}

#[test]
fn negative_spins_need_no_equals_sign() {
    // clap would take "-1000" for a flag without allow_hyphen_values.
    for spin in ["-1000", "-1000:1000:3"] {
        let o = gyrobeam(&[
            "campbell", "--spin", spin, "--modes", "2", "--format", "csv",
        ]);
        assert!(
            o.status.success(),
            "{spin}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
    }
    let o = gyrobeam(&["modes", "--spin", "-5", "--modes", "1", "--format", "json"]);
    assert!(o.status.success());
}

#[test]
fn bad_flags_exit_2_with_one_line() {
    assert_usage_error(
        &["campbell", "--spin", "0:1000:0", "--modes", "3"],
        "--spin",
    );
    assert_usage_error(
        &["campbell", "--spin", "0:1000:2.5", "--modes", "3"],
        "COUNT",
    );
    assert_usage_error(&["campbell", "--spin", "inf", "--modes", "3"], "--spin");
    assert_usage_error(&["campbell", "--spin", "NaN", "--modes", "3"], "--spin");
    assert_usage_error(&["campbell", "--spin", "10", "--modes", "0"], "--modes");
    assert_usage_error(&["campbell", "--spin", "10", "--modes", "three"], "--modes");
    assert_usage_error(&["campbell", "--spin", "ten", "--modes", "3"], "--spin");
    assert_usage_error(
        &[
            "campbell", "--spin", "10", "--modes", "3", "--format", "xml",
        ],
        "--format",
    );
    assert_usage_error(&["modes", "--spin", "inf", "--modes", "3"], "--spin");
    assert_usage_error(
        &["modes", "--spin", "1", "--modes", "3", "--points", "1"],
        "--points",
    );
    assert_usage_error(
        &[
            "campbell",
            "--spin",
            "10",
            "--modes",
            "3",
            "--out",
            "/nonexistent/dir/x",
        ],
        "--out",
    );
    assert_usage_error(&["frobnicate"], "frobnicate");
    // A step longer than the run would take zero steps, and a tiny step is the step's
    // fault, not the run length's. The old flag names are aliases of the suffixed ones.
    for (dt, t_end) in [("--dt", "--t-end"), ("--dt-s", "--t-end-s")] {
        assert_usage_error(
            &["fe", "simulate", dt, "10", t_end, "1"],
            "--dt-s 10 must not exceed --t-end-s 1",
        );
        assert_usage_error(
            &["fe", "simulate", dt, "1e-300", t_end, "1"],
            "--dt-s 1e-300 is too small",
        );
    }
    // The experiment follows a whirling mode: zero spin is refused before any work.
    assert_usage_error(
        &["fe", "simulate", "--spin", "0"],
        "--spin must be finite and nonzero, got 0",
    );
    // A missing required flag is named.
    assert_usage_error(&["campbell", "--modes", "2"], "--spin");
    assert_usage_error(&["campbell", "--spin", "2"], "--modes");
    assert_usage_error(&["fe", "campbell", "--modes", "2"], "--spin");
}

/// `fe campbell` prints the report of `campbell`: the same JSON keys, table header and
/// legend, CSV and `--out`; the frequencies are the FE model's own.
#[test]
fn fe_campbell_has_the_campbell_contract() {
    let spin = ["--spin", "0:1000:3", "--modes", "3"];
    let o = gyrobeam(&[&["fe", "campbell"][..], &spin, &["--format", "json"]].concat());
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let fe: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let o = gyrobeam(&[&["campbell"][..], &spin, &["--format", "json"]].concat());
    let cf: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let keys = |v: &serde_json::Value| {
        let mut k: Vec<String> = v.as_object().unwrap().keys().cloned().collect();
        k.sort();
        k
    };
    assert_eq!(keys(&fe), keys(&cf));
    assert_eq!(
        keys(&fe),
        ["events", "frequency_hz", "model", "spin_rad_s", "whirl"]
    );
    assert_eq!(fe["model"], cf["model"]);
    assert_eq!(fe["whirl"], cf["whirl"]);
    // Same model, different method: the 15-body chain's first bending branch at 0 spin is
    // Table 6.1's 0.964 Hz, the continuum's 0.9408 Hz.
    assert!((fe["frequency_hz"][0][1].as_f64().unwrap() - 0.964).abs() < 5e-4);
    assert!((cf["frequency_hz"][0][1].as_f64().unwrap() - 0.9408).abs() < 1e-4);

    let out = tmp("fe.csv", "");
    let o = gyrobeam(
        &[
            &["fe", "campbell"][..],
            &spin,
            &["--format", "csv", "--out", &out],
        ]
        .concat(),
    );
    assert!(o.status.success() && o.stdout.is_empty());
    let text = std::fs::read_to_string(&out).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("spin_rad_s,mode,frequency_hz,whirl"));
    assert_eq!(lines.count(), 9);

    let table = |args: &[&str]| String::from_utf8(gyrobeam(args).stdout).unwrap();
    let fe = table(&[&["fe", "campbell"][..], &spin].concat());
    let cf = table(&[&["campbell"][..], &spin].concat());
    assert_eq!(fe.lines().next(), cf.lines().next());
    assert_eq!(fe.lines().nth(4), cf.lines().nth(4));
    assert!(fe
        .lines()
        .nth(4)
        .unwrap()
        .starts_with("F/B = forward/backward whirl"));
}

/// Help texts are plain: no backslash (escaped rustdoc brackets) and no LaTeX dollar
/// signs, in every subcommand's help.
#[test]
fn help_texts_are_plain() {
    let subcommands: &[&[&str]] = &[
        &[],
        &["campbell"],
        &["modes"],
        &["figures"],
        &["fe"],
        &["fe", "modes"],
        &["fe", "simulate"],
        &["fe", "truncation"],
        &["fe", "campbell"],
        &["validate"],
        &["model"],
        &["frames"],
        &["outofplane"],
        &["hybrid"],
    ];
    for sub in subcommands {
        let o = gyrobeam(&[*sub, &["--help"]].concat());
        assert!(o.status.success(), "{sub:?}");
        let help = String::from_utf8(o.stdout).unwrap();
        assert!(!help.is_empty());
        assert!(
            !help.contains('\\'),
            "{sub:?} --help has a backslash:\n{help}"
        );
        assert!(!help.contains('$'), "{sub:?} --help has LaTeX:\n{help}");
    }
}

/// `validate --against` reads FE results from a CSV (columns in any order, blank lines
/// skipped) and compares them with the closed form; the reference values are the
/// library's own closed-form frequencies, so a perfect file has zero error and a 1 %
/// error shows as 1e-2. Bad rows name the file line, counted from the first line.
#[test]
fn validate_against_a_results_file() {
    let m = gyrobeam::pde::Model::thesis();
    let f = gyrobeam::campbell::natural_frequencies(&m, 100.0, 2).unwrap();
    let csv = format!(
        "mode,frequency_hz,spin_rad_s\n\n1,{},100\n2,{},100\n",
        f[0].frequency_hz,
        1.01 * f[1].frequency_hz
    );
    let path = tmp("fe.csv", &csv);
    let o = gyrobeam(&["validate", "--against", &path, "--format", "json"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["rows"][0]["rel_error"].as_f64(), Some(0.0));
    let e = v["max_rel_error"].as_f64().unwrap();
    assert!((e - 0.01).abs() < 1e-12, "{e}");
    let o = gyrobeam(&["validate", "--against", &path, "--tol", "1e-3"]);
    assert_eq!(o.status.code(), Some(1));
    let bad = tmp(
        "bad.csv",
        "spin_rad_s,mode,frequency_hz\n10,1,0.1\n10,zero,0.2\n",
    );
    assert_usage_error(&["validate", "--against", &bad], "line 3: bad mode");
    let nohead = tmp("nohead.csv", "spin_rad_s,frequency_hz\n");
    assert_usage_error(
        &["validate", "--against", &nohead],
        "header lacks column mode",
    );
}

/// `fe truncation --keep` names modes as `fe modes` numbers them; a bad set or a mode the
/// mesh does not have is a usage error naming the flag or the mode.
#[test]
fn truncation_keep_set_errors() {
    assert_usage_error(&["fe", "truncation", "--keep", "B1..T3"], "--keep");
    assert_usage_error(&["fe", "truncation", "--keep", "X1"], "--keep");
    assert_usage_error(
        &[
            "fe",
            "truncation",
            "--bodies",
            "3",
            "--modes",
            "2",
            "--keep",
            "B9",
            "--no-response",
        ],
        "--keep: bending mode number 9",
    );
}

fn critical_rows(o: &Output) -> Vec<serde_json::Value> {
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    v["critical_speeds"].as_array().unwrap().clone()
}

fn field(r: &serde_json::Value, k: &str) -> f64 {
    r[k].as_f64().unwrap()
}

/// `campbell --orders` adds the rows of `critical-speeds` to the Campbell JSON: on the
/// thesis beam both are the closed form on the same grid, so they must agree to the
/// polish tolerance (1e-12 relative); every row lies on its order line
/// $2\pi f = h\Omega$; and the first 1X speed is the README's 5.911 rad/s (the thesis
/// beam's critical speeds, tests/response.rs).
#[test]
fn campbell_orders_equal_the_critical_speeds_command() {
    let grid = ["--spin", "0:60:61", "--orders", "1,2"];
    let c = critical_rows(&gyrobeam(
        &[
            &["campbell", "--modes", "4", "--format", "json"][..],
            &grid[..],
        ]
        .concat(),
    ));
    let d = critical_rows(&gyrobeam(
        &[
            &["critical-speeds", "--branches", "4", "--format", "json"][..],
            &grid[..],
        ]
        .concat(),
    ));
    assert!(!c.is_empty());
    assert_eq!(c.len(), d.len());
    for (a, b) in c.iter().zip(&d) {
        assert_eq!(a["mode"], b["mode"]);
        assert_eq!(a["order"], b["order"]);
        assert_eq!(a["whirl"], b["whirl"]);
        let (sa, sb) = (field(a, "speed_rad_s"), field(b, "speed_rad_s"));
        assert!((sa - sb).abs() <= 1e-12 * sb, "{a} {b}");
        let h = field(a, "order");
        let line = h * sa / std::f64::consts::TAU;
        assert!(
            (field(a, "frequency_hz") - line).abs() <= 1e-10 * line,
            "{a}"
        );
    }
    assert!(
        (field(&c[0], "speed_rad_s") - 5.911).abs() < 5e-4,
        "{}",
        c[0]
    );
}

/// On a structure file `campbell --orders` searches the solver's own branches (here the
/// exact method, the default for uniform members); `critical-speeds` uses the modal FE
/// model of the same file. Same rows, speeds equal to the FE discretisation error
/// (the l-frame's FE branches agree with the exact method to ~1e-6, tests/exact).
#[test]
fn structure_campbell_orders_match_the_fe_critical_speeds() {
    let f = tmp(
        "orders-lframe.json",
        &String::from_utf8(gyrobeam(&["model", "--example", "l-frame"]).stdout).unwrap(),
    );
    let grid = [
        "--rotor",
        "wheel_tip",
        "--spin",
        "1:3000:61",
        "--orders",
        "1,2",
    ];
    let c = critical_rows(&gyrobeam(
        &[
            &[
                "campbell", "--config", &f, "--modes", "5", "--format", "json",
            ][..],
            &grid[..],
        ]
        .concat(),
    ));
    let d = critical_rows(&gyrobeam(
        &[
            &[
                "critical-speeds",
                "--config",
                &f,
                "--branches",
                "5",
                "--format",
                "json",
            ][..],
            &grid[..],
        ]
        .concat(),
    ));
    assert_eq!(c.len(), 8);
    assert_eq!(c.len(), d.len());
    for (a, b) in c.iter().zip(&d) {
        assert_eq!(a["mode"], b["mode"]);
        assert_eq!(a["whirl"], b["whirl"]);
        assert_eq!(a["excited_by_imbalance"], b["excited_by_imbalance"]);
        let (sa, sb) = (field(a, "speed_rad_s"), field(b, "speed_rad_s"));
        assert!((sa - sb).abs() <= 1e-6 * sb, "{a} {b}");
    }
}

#[test]
fn campbell_orders_bad_input_names_the_flag() {
    assert_usage_error(
        &[
            "campbell", "--spin", "0:60:61", "--modes", "3", "--orders", "0",
        ],
        "--orders",
    );
    assert_usage_error(
        &["campbell", "--spin", "5", "--modes", "3", "--orders", "1"],
        "--orders",
    );
    assert_usage_error(
        &[
            "campbell", "--spin", "0:60:61", "--modes", "3", "--orders", "1", "--format", "csv",
        ],
        "--orders",
    );
}
