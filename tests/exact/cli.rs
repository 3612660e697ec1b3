//! `--method exact|fe` and `validate --config STRUCTURE` on the command line.

use std::collections::BTreeSet;
use std::process::{Command, Output};

fn gyrobeam(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_gyrobeam"))
        .args(args)
        .output()
        .expect("binary runs")
}

fn example_file(name: &str, tag: &str) -> String {
    let o = gyrobeam(&["model", "--example", name]);
    assert!(o.status.success());
    let dir = std::env::temp_dir().join(format!("gyrobeam-exact-{}-{tag}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(format!("{name}.json"));
    std::fs::write(&p, &o.stdout).unwrap();
    p.to_string_lossy().into_owned()
}

fn json(o: &Output) -> serde_json::Value {
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).unwrap()
}

fn keys(v: &serde_json::Value) -> BTreeSet<String> {
    v.as_object().unwrap().keys().cloned().collect()
}

#[test]
fn campbell_exact_has_the_fe_keys_and_agrees_to_the_discretisation_error() {
    let f = example_file("l-frame", "campbell");
    let run = |method: &str| {
        json(&gyrobeam(&[
            "campbell", "--config", &f, "--spin", "0:600:3", "--modes", "5", "--method", method,
            "--format", "json",
        ]))
    };
    let (ex, fe) = (run("exact"), run("fe"));
    assert_eq!(keys(&ex), keys(&fe));
    assert_eq!(ex["method"], "exact");
    assert_eq!(fe["method"], "fe");
    // The default is the exact method for a model of uniform members.
    let default = json(&gyrobeam(&[
        "campbell", "--config", &f, "--spin", "0:600:3", "--modes", "5", "--format", "json",
    ]));
    assert_eq!(default["method"], "exact");
    for j in 0..3 {
        for k in 0..5 {
            let a = ex["frequency_hz"][j][k].as_f64().unwrap();
            let b = fe["frequency_hz"][j][k].as_f64().unwrap();
            // FE at the example mesh (20 Hermite elements per arm, 60 frozen modes): the
            // validate test below measures its error at 2e-6 on these modes.
            assert!((a - b).abs() <= 1e-5 * b.max(1e-3), "{j} {k}: {a} vs {b}");
            assert_eq!(ex["whirl"][j][k], fe["whirl"][j][k], "{j} {k}");
            for r in ["wheel_elbow", "wheel_tip", "cmg_bus"] {
                assert_eq!(
                    ex["whirl_by_rotor"][r][j][k], fe["whirl_by_rotor"][r][j][k],
                    "{r} {j} {k}"
                );
            }
        }
    }
    assert_eq!(ex["branch"], fe["branch"]);
    // CSV: the same header.
    let csv = |method: &str| {
        let o = gyrobeam(&[
            "campbell", "--config", &f, "--spin", "10", "--modes", "2", "--method", method,
            "--format", "csv",
        ]);
        String::from_utf8(o.stdout)
            .unwrap()
            .lines()
            .next()
            .unwrap()
            .to_string()
    };
    assert_eq!(csv("exact"), csv("fe"));
}

#[test]
fn modes_exact_reports_member_interiors_consistent_with_the_nodes() {
    let f = example_file("cantilever-rotor", "modes");
    let ex = json(&gyrobeam(&[
        "modes", "--config", &f, "--spin", "800", "--modes", "3", "--points", "5", "--format",
        "json",
    ]));
    let fe = json(&gyrobeam(&[
        "modes", "--config", &f, "--spin", "800", "--modes", "3", "--method", "fe", "--format",
        "json",
    ]));
    assert_eq!(ex["method"], "exact");
    let mut k_fe = keys(&fe);
    k_fe.extend(["method", "member_points", "certificate"].map(String::from));
    assert_eq!(keys(&ex), k_fe);
    let c =
        |v: &serde_json::Value| -> (f64, f64) { (v[0].as_f64().unwrap(), v[1].as_f64().unwrap()) };
    for k in 0..3 {
        let m = &ex["modes"][k];
        assert_eq!(keys(m), keys(&fe["modes"][k]));
        assert_eq!(m["whirl"], fe["modes"][k]["whirl"], "mode {}", k + 1);
        // Certified: N(a) = k - 1, N(b) = k.
        assert_eq!(ex["certificate"][k][0].as_u64().unwrap() as usize, k);
        assert_eq!(ex["certificate"][k][1].as_u64().unwrap() as usize, k + 1);
        // Shares of the continuous x^H M x = 1 sum to one and match the FE shares.
        let ke = &m["kinetic_energy_share"];
        let mut total = 0.0;
        for part in ["by_member", "by_rigid_body", "by_rotor"] {
            for (name, v) in ke[part].as_object().unwrap() {
                let v = v.as_f64().unwrap();
                total += v;
                let w = fe["modes"][k]["kinetic_energy_share"][part][name]
                    .as_f64()
                    .unwrap();
                assert!((v - w).abs() < 1e-3, "mode {} {name}: {v} vs {w}", k + 1);
            }
        }
        assert!((total - 1.0).abs() < 1e-9, "{total}");
        // Member samples at s = 0 and s = 1 are the end nodes' motion.
        let pts = &ex["member_points"][k];
        for (member, from, to) in [("inner", 0, 1), ("outer", 1, 2)] {
            let p = &pts[member];
            assert_eq!(p["s"].as_array().unwrap().len(), 5);
            for (end, node) in [(0, from), (4, to)] {
                for d in 0..3 {
                    let a = c(&p["displacement_m"][end][d]);
                    let b = c(&m["nodes"][node]["displacement_m"][d]);
                    assert!(
                        (a.0 - b.0).abs() + (a.1 - b.1).abs() < 1e-9,
                        "mode {} {member} end {end}: {a:?} vs {b:?}",
                        k + 1
                    );
                }
            }
        }
    }
}

#[test]
fn validate_a_structure_mesh_against_the_exact_frequencies() {
    let f = example_file("tripod", "validate");
    let o = gyrobeam(&[
        "validate",
        "--config",
        &f,
        "--elements",
        "2",
        "--modes",
        "3",
        "--spin",
        "100",
        "--tol",
        "1e-9",
        "--format",
        "json",
    ]);
    assert_eq!(o.status.code(), Some(1));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["pass"], false);
    assert_eq!(v["elements"], 2);
    let rows = v["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 3);
    let max = v["max_rel_error"].as_f64().unwrap();
    // Two Hermite elements per leg: errors of order 1e-4 (measured 2e-4), far above 1e-9.
    assert!(max > 1e-6 && max < 1e-2, "{max}");
    // A finer mesh is closer to the exact frequencies.
    let fine = json(&gyrobeam(&[
        "validate",
        "--config",
        &f,
        "--elements",
        "8",
        "--modes",
        "3",
        "--spin",
        "100",
        "--format",
        "json",
        "--tol",
        "1",
    ]));
    assert_eq!(fine["pass"], true);
    assert!(fine["max_rel_error"].as_f64().unwrap() < max / 8.0);
    for args in [
        vec!["validate", "--config", &f, "--against", &f],
        vec!["validate", "--config", &f, "--tol", "-1"],
    ] {
        let o = gyrobeam(&args);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    }
}

#[test]
fn method_exact_on_a_model_it_cannot_take_is_one_line_exit_2() {
    let f = example_file("l-frame", "refuse");
    let damped = std::fs::read_to_string(&f).unwrap().replace(
        "\"gimbal_damping_n_m_s_rad\": 0.0",
        "\"gimbal_damping_n_m_s_rad\": 2.0",
    );
    let p = f.replace("l-frame.json", "damped.json");
    std::fs::write(&p, damped).unwrap();
    let o = gyrobeam(&[
        "campbell", "--config", &p, "--spin", "1", "--modes", "2", "--method", "exact",
    ]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(
        err.contains("--method exact: cmgs[0].gimbal_damping_n_m_s_rad"),
        "{err}"
    );
    assert!(o.stdout.is_empty());
    // Without --method the finite elements take it.
    let v = json(&gyrobeam(&[
        "campbell", "--config", &p, "--spin", "1", "--modes", "2", "--format", "json",
    ]));
    assert_eq!(v["method"], "fe");
    let o = gyrobeam(&[
        "modes", "--config", &f, "--spin", "1", "--modes", "2", "--method", "exact", "--keep", "9",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--keep"));
}
