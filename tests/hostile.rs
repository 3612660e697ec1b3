//! Hostile but accepted input: extreme model values, huge requests, broken outputs.
//!
//! Every case runs the built binary and holds it to the command line's promise: it either
//! exits 0 with finite output, or exits 2 with one line naming the offending flag or field
//! (write failures: exit 1 naming the destination; a closed pipe: a quiet nonzero exit).
//! It never panics (101), aborts (134) or dies by a signal, and never runs past
//! [`HANG_LIMIT`]: a process still running then is killed and the case fails as a hang.
//! The limit is a hang detector for a debug build on a shared machine, not a performance
//! assertion; the cases that must be fast are refused before any work starts.

use std::io::Read;
use std::path::PathBuf;
use std::process::{Child, Command, ExitStatus, Stdio};
use std::time::{Duration, Instant};

/// A process still running after this long is a hang.
const HANG_LIMIT: Duration = Duration::from_secs(60);

/// The thesis model (eq. 5.70) as a model file, with `overrides` spliced in as raw JSON
/// literals (so that `1e309` or `NaN` reach the parser verbatim).
fn model_json(overrides: &[(&str, &str)]) -> String {
    let mut fields = vec![
        ("beam.length_m", "10.0"),
        ("beam.mass_per_length_kg_m", "15.0"),
        ("beam.ei_in_plane_n_m2", "11820.0"),
        ("beam.ei_out_of_plane_n_m2", "11820.0"),
        ("beam.gj_n_m2", "25000.0"),
        ("beam.polar_inertia_per_length_kg_m", "2.5"),
        ("rotor.mass_kg", "5.236"),
        ("rotor.spin_inertia_kg_m2", "0.2909"),
        ("rotor.transverse_inertia_kg_m2", "0.5818"),
    ];
    for (k, v) in overrides {
        let slot = fields
            .iter_mut()
            .find(|(name, _)| name == k)
            .unwrap_or_else(|| panic!("no model field {k}"));
        slot.1 = v;
    }
    let group = |prefix: &str| {
        fields
            .iter()
            .filter_map(|(k, v)| k.strip_prefix(prefix).map(|f| format!("\"{f}\": {v}")))
            .collect::<Vec<_>>()
            .join(", ")
    };
    format!(
        "{{\"beam\": {{{}}}, \"rotor\": {{{}}}}}\n",
        group("beam."),
        group("rotor.")
    )
}

/// A scratch directory private to this test process.
fn scratch() -> PathBuf {
    let dir = std::env::temp_dir().join(format!("gyrobeam-hostile-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn file(name: &str, text: &str) -> String {
    let p = scratch().join(name);
    // Tests running in parallel write the same file (each the same text): write a copy and
    // rename it into place, so that a command started by another test never reads the file
    // truncated and not yet written.
    let copy = scratch().join(format!("{name}.{:?}", std::thread::current().id()));
    std::fs::write(&copy, text).unwrap();
    std::fs::rename(&copy, &p).unwrap();
    p.to_string_lossy().into_owned()
}

/// What came out of one run.
struct Run {
    status: ExitStatus,
    stdout: String,
    stderr: String,
}

/// Waits for `child`, killing it after [`HANG_LIMIT`]; `None` on a hang. The pipes are
/// drained on threads so that a large output cannot block the child.
fn wait(mut child: Child) -> Option<Run> {
    let drain = |pipe: Option<Box<dyn Read + Send>>| {
        std::thread::spawn(move || {
            let mut buf = Vec::new();
            if let Some(mut p) = pipe {
                let _ = p.read_to_end(&mut buf);
            }
            String::from_utf8_lossy(&buf).into_owned()
        })
    };
    let out = drain(
        child
            .stdout
            .take()
            .map(|p| Box::new(p) as Box<dyn Read + Send>),
    );
    let err = drain(
        child
            .stderr
            .take()
            .map(|p| Box::new(p) as Box<dyn Read + Send>),
    );
    let start = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().expect("wait") {
            break s;
        }
        if start.elapsed() > HANG_LIMIT {
            let _ = child.kill();
            let _ = child.wait();
            return None;
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    Some(Run {
        status,
        stdout: out.join().unwrap(),
        stderr: err.join().unwrap(),
    })
}

fn spawn(args: &[String], stdout: Stdio, stderr: Stdio) -> Child {
    Command::new(env!("CARGO_BIN_EXE_gyrobeam"))
        .args(args)
        .current_dir(scratch())
        .stdin(Stdio::null())
        .stdout(stdout)
        .stderr(stderr)
        .spawn()
        .expect("binary starts")
}

/// `nan`/`inf` as a token of the output (JSON `null` is how serde writes a NaN).
fn non_finite_token(text: &str) -> Option<String> {
    text.split(|c: char| !(c.is_ascii_alphanumeric() || c == '.' || c == '+' || c == '-'))
        .map(|t| t.trim_start_matches(['+', '-']).to_ascii_lowercase())
        .find(|t| t == "nan" || t == "inf" || t == "infinity" || t == "null")
}

/// The promise: exit 0 with non-empty finite output, or exit 2 with one line that names
/// one of `names`.
fn holds(args: &[String], names: &[&str]) {
    let child = spawn(args, Stdio::piped(), Stdio::piped());
    let Some(r) = wait(child) else {
        panic!("{args:?}: still running after {HANG_LIMIT:?}");
    };
    let err = r.stderr.trim_end();
    match r.status.code() {
        Some(0) => {
            assert!(!r.stdout.trim().is_empty(), "{args:?}: exit 0, no output");
            if let Some(t) = non_finite_token(&r.stdout) {
                panic!("{args:?}: exit 0 with {t:?} in the output");
            }
        }
        Some(2) => {
            assert_eq!(err.lines().count(), 1, "{args:?}: one line, got {err:?}");
            assert!(
                names.iter().any(|n| err.contains(n)),
                "{args:?}: {err:?} should name one of {names:?}"
            );
        }
        other => panic!("{args:?}: exit {other:?} ({:?}), stderr {err:?}", r.status),
    }
}

fn strings(args: &[&str]) -> Vec<String> {
    args.iter().map(|s| s.to_string()).collect()
}

/// A command run on the thesis model with `overrides`.
fn with_model(name: &str, overrides: &[(&str, &str)], args: &[&str]) -> Vec<String> {
    let path = file(&format!("{name}.json"), &model_json(overrides));
    let mut a = strings(args);
    a.push("--config".into());
    a.push(path);
    a
}

/// Cases on the thesis model: `name: [args...] => [names a refusal may give]`.
macro_rules! cli_cases {
    ($($(#[$m:meta])* $name:ident: [$($a:expr),* $(,)?] => [$($n:expr),* $(,)?];)*) => {$(
        $(#[$m])*
        #[test]
        fn $name() {
            holds(&strings(&[$($a),*]), &[$($n),*]);
        }
    )*};
}

/// Cases on a modified model: `name: {field: literal, ...} [args...] => [names]`.
macro_rules! model_cases {
    ($($(#[$m:meta])* $name:ident: {$($f:literal: $v:literal),* $(,)?} [$($a:expr),* $(,)?] => [$($n:expr),* $(,)?];)*) => {$(
        $(#[$m])*
        #[test]
        fn $name() {
            let args = with_model(stringify!($name), &[$(($f, $v)),*], &[$($a),*]);
            holds(&args, &[$($n),*]);
        }
    )*};
}

const L: &str = "beam.length_m";
const M: &str = "beam.mass_per_length_kg_m";
const EI: &str = "beam.ei_in_plane_n_m2";
const GJ: &str = "beam.gj_n_m2";
const IP: &str = "beam.polar_inertia_per_length_kg_m";
const IT: &str = "rotor.transverse_inertia_kg_m2";

// Extreme values the validator accepts: a finite answer or a refusal naming the field.
model_cases! {
    transverse_inertia_1e155_campbell: {"rotor.transverse_inertia_kg_m2": "1e155"}
        ["campbell", "--spin", "0:1000:3", "--modes", "4"] => [IT];
    length_1e100_campbell: {"beam.length_m": "1e100"}
        ["campbell", "--spin", "0:1000:3", "--modes", "4"] => [L];
    length_1e50_campbell: {"beam.length_m": "1e50"}
        ["campbell", "--spin", "0", "--modes", "4"] => [L];
    length_1e300_campbell: {"beam.length_m": "1e300"}
        ["campbell", "--spin", "0", "--modes", "4"] => [L];
    length_1e50_modes: {"beam.length_m": "1e50"}
        ["modes", "--spin", "0", "--modes", "3"] => [L];
    length_1e50_validate: {"beam.length_m": "1e50"}
        ["validate", "--elements", "20", "--modes", "3", "--spin", "0:100:2"] => [L];
    length_1e50_fe_simulate: {"beam.length_m": "1e50"}
        ["fe", "simulate"] => [L];
    length_1e50_fe_truncation: {"beam.length_m": "1e50"}
        ["fe", "truncation", "--no-response"] => [L];
    gj_1e_150_campbell: {"beam.gj_n_m2": "1e-150"}
        ["campbell", "--spin", "0:1000:3", "--modes", "4"] => [GJ];
    gj_1e_150_modes: {"beam.gj_n_m2": "1e-150"}
        ["modes", "--spin", "100", "--modes", "3"] => [GJ];
    ei_1e_300_campbell: {"beam.ei_in_plane_n_m2": "1e-300"}
        ["campbell", "--spin", "0:1000:3", "--modes", "4"] => [EI];
    ei_1e_300_validate: {"beam.ei_in_plane_n_m2": "1e-300"}
        ["validate", "--elements", "20", "--modes", "3", "--spin", "0:100:2"] => [EI];
    mass_1e200_campbell: {"beam.mass_per_length_kg_m": "1e200"}
        ["campbell", "--spin", "0:1000:3", "--modes", "4"] => [M];
    mass_1e200_fe_truncation: {"beam.mass_per_length_kg_m": "1e200"}
        ["fe", "truncation", "--no-response"] => [M];
    mass_1e300_tiny_spin: {"beam.mass_per_length_kg_m": "1e300"}
        ["campbell", "--spin", "1e-10", "--modes", "4"] => [M];
    polar_1e150_campbell: {"beam.polar_inertia_per_length_kg_m": "1e150"}
        ["campbell", "--spin", "0:1000:3", "--modes", "4"] => [IP];
    polar_1e150_fe_simulate: {"beam.polar_inertia_per_length_kg_m": "1e150"}
        ["fe", "simulate"] => [IP];
    zero_rotor_modes: {"rotor.mass_kg": "0", "rotor.spin_inertia_kg_m2": "0",
        "rotor.transverse_inertia_kg_m2": "0"}
        ["modes", "--spin", "100", "--modes", "3"] => [];
    zero_rotor_fe_modes: {"rotor.mass_kg": "0", "rotor.spin_inertia_kg_m2": "0",
        "rotor.transverse_inertia_kg_m2": "0"}
        ["fe", "modes"] => [];
    zero_rotor_fe_simulate: {"rotor.mass_kg": "0", "rotor.spin_inertia_kg_m2": "0",
        "rotor.transverse_inertia_kg_m2": "0"}
        ["fe", "simulate"] => [];
    zero_rotor_fe_truncation: {"rotor.mass_kg": "0", "rotor.spin_inertia_kg_m2": "0",
        "rotor.transverse_inertia_kg_m2": "0"}
        ["fe", "truncation", "--no-response"] => [];
    zero_rotor_campbell: {"rotor.mass_kg": "0", "rotor.spin_inertia_kg_m2": "0",
        "rotor.transverse_inertia_kg_m2": "0"}
        ["campbell", "--spin", "0:1000:3", "--modes", "4"] => [];
    length_1e300_validate: {"beam.length_m": "1e300"}
        ["validate", "--elements", "20", "--modes", "3", "--spin", "0:100:2"] => [L];
    length_1e300_frf: {"beam.length_m": "1e300"}
        ["frf", "--spin", "100", "--input", "tip.fx", "--output", "tip.ux", "--freq", "1"] => [L];
    gj_1e_150_fe_truncation: {"beam.gj_n_m2": "1e-150"}
        ["fe", "truncation", "--no-response"] => [];
    gj_1e_300_fe_truncation: {"beam.gj_n_m2": "1e-300"}
        ["fe", "truncation", "--no-response"] => [];
    literal_1e309: {"beam.length_m": "1e309"} ["campbell", "--spin", "0", "--modes", "2"] => [L];
    literal_nan: {"beam.gj_n_m2": "NaN"} ["campbell", "--spin", "0", "--modes", "2"] => [GJ];
    literal_infinity: {"rotor.mass_kg": "Infinity"}
        ["campbell", "--spin", "0", "--modes", "2"] => ["rotor.mass_kg"];
}

// Extreme spins and huge requests on the thesis model.
cli_cases! {
    spin_subnormal_1e_320: ["campbell", "--spin", "1e-320", "--modes", "4"] => ["--spin", "spin"];
    spin_subnormal_1e_318: ["campbell", "--spin", "1e-318", "--modes", "4"] => ["--spin", "spin"];
    spin_smallest_subnormal: ["campbell", "--spin", "5e-324", "--modes", "2"] => ["--spin", "spin"];
    spin_largest_finite_modes: ["modes", "--spin", "1.7976931348623157e308", "--modes", "3"]
        => ["--spin", "spin"];
    spin_1e20_modes: ["modes", "--spin", "1e20", "--modes", "3"] => ["--spin", "spin"];
    spin_range_full_double: ["campbell", "--spin=-1e308:1e308:3", "--modes", "3"]
        => [];
    spin_count_u64_max: ["campbell", "--spin", "0:1000:18446744073709551615", "--modes", "3"]
        => ["--spin"];
    spin_count_1e11: ["campbell", "--spin", "0:1000:100000000000", "--modes", "3"] => ["--spin"];
    modes_points_times_modes: ["modes", "--spin", "100", "--points", "1000000", "--modes", "1000"]
        => ["--points", "--modes"];
    modes_10000: ["modes", "--spin", "100", "--modes", "10000"] => ["--modes"];
    fe_simulate_steps: ["fe", "simulate", "--dt", "1e-5", "--t-end", "1000"] => ["--dt", "--t-end"];
    fe_simulate_t_end_1e6: ["fe", "simulate", "--t-end", "1e6"] => ["--dt", "--t-end"];
    fe_modes_2000_bodies: ["fe", "modes", "--bodies", "2000"] => ["--bodies"];
    fe_modes_4096_elements: ["fe", "modes", "--elements", "4096"] => ["--elements"];
    hybrid_fe_elements_2000: ["hybrid", "--torque-profile", "pulse", "--fe-elements", "2000"]
        => ["--fe-elements"];
    outofplane_samples_times_modes: ["outofplane", "--profile", "step", "--samples", "1000000",
        "--modes", "5000"] => ["--samples", "--modes"];
    outofplane_ramp_duration_subnormal: ["outofplane", "--profile", "ramp", "--duration", "1e-320"]
        => ["--duration", "duration_s"];
    outofplane_ramp_full_double: ["outofplane", "--profile", "ramp", "--from=-1e308", "--to",
        "1e308"] => ["--from", "--to", "to_rad_s"];
    outofplane_step_overflow: ["outofplane", "--profile", "step", "--accel", "1e300", "--t-end",
        "1e10"] => ["--accel", "--t-end"];
    outofplane_t_end_1e300: ["outofplane", "--profile", "step", "--t-end", "1e300"] => ["--t-end"];
    hybrid_torque_1e308: ["hybrid", "--torque-profile", "pulse", "--torque-n-m", "1e308"]
        => ["--torque-n-m"];
    hybrid_t_end_1e300: ["hybrid", "--torque-profile", "pulse", "--t-end-s", "1e300"]
        => ["--t-end-s"];
    negative_spin_fe_campbell: ["fe", "campbell", "--spin", "-5", "--modes", "3"] => [];
    negative_spin_validate: ["validate", "--elements", "20", "--modes", "3", "--spin", "-1000"]
        => [];
    negative_spin_campbell: ["campbell", "--spin", "-5", "--modes", "3"] => [];
    negative_modes_named: ["campbell", "--spin", "5", "--modes", "-3"] => ["--modes"];
    fe_truncation_modes_beyond_model: ["fe", "truncation", "--no-response", "--modes", "1000"]
        => ["--modes"];
    fe_simulate_damping_1e300: ["fe", "simulate", "--damping", "1e300"] => ["--damping"];
    fe_simulate_damping_1e300_midpoint: ["fe", "simulate", "--damping", "1e300", "--integrator",
        "midpoint"] => ["--damping"];
    fe_simulate_damping_inside: ["fe", "simulate", "--damping", "4.59"] => [];
    frf_beam_spin_1e300: ["frf", "--spin", "1e300", "--input", "tip.fx", "--output", "tip.ux",
        "--freq", "1"] => ["--spin"];
    jitter_beam_spin_1e300: ["jitter", "--spin", "0:1e300:3", "--static-imbalance", "1e-4",
        "--output", "tip.ux"] => ["--spin"];
    statespace_beam_spin_1e300: ["statespace", "--spin", "1e300", "--inputs",
        "wheel.radial_force", "--outputs", "tip.ux"] => ["--spin"];
    complex_modes_beam_spin_1e300: ["complex-modes", "--spin", "1e300"] => ["--spin"];
    critical_speeds_beam_fe_spin_1e300: ["critical-speeds", "--fe", "--spin", "0:1e300:5"]
        => ["--spin"];
    critical_speeds_beam_closed_form_spin_1e300: ["critical-speeds", "--spin", "0:1e300:5"]
        => [];
}

/// A step past rk4's stability interval ($|\omega\,\Delta t| \le 2\sqrt 2$ on the imaginary
/// axis) makes the integration diverge; the refusal names `--dt-s` (and points to the
/// A-stable midpoint rule), and the same step with `--integrator midpoint` runs.
#[test]
fn fe_simulate_step_too_long_names_the_step() {
    let args = strings(&["fe", "simulate", "--dt-s", "0.1", "--t-end-s", "50"]);
    let r = wait(spawn(&args, Stdio::piped(), Stdio::piped())).expect("finishes");
    let err = r.stderr.trim_end();
    assert_eq!(r.status.code(), Some(2), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains("--dt-s") && err.contains("midpoint"), "{err}");
    let mut args = args;
    args.extend(strings(&["--integrator", "midpoint"]));
    holds(&args, &[]);
}

/// `--modes` above a model's elastic count is refused by every response command, naming
/// the flag and the count (it used to keep all modes silently).
#[test]
fn response_modes_beyond_the_model_are_refused() {
    let refused = |args: &[String]| {
        let r = wait(spawn(args, Stdio::piped(), Stdio::piped())).expect("finishes");
        let err = r.stderr.trim_end();
        assert_eq!(r.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(
            err.starts_with("gyrobeam: --modes 100000: this model has only")
                && err.contains("elastic modes"),
            "{args:?}: {err}"
        );
    };
    let beam = [
        vec![
            "frf", "--spin", "10", "--input", "tip.fx", "--output", "tip.ux", "--freq", "1",
        ],
        vec![
            "statespace",
            "--spin",
            "10",
            "--inputs",
            "wheel.radial_force",
            "--outputs",
            "tip.ux",
        ],
        vec![
            "jitter",
            "--spin",
            "1:10:3",
            "--static-imbalance",
            "1e-4",
            "--output",
            "tip.ux",
        ],
        vec!["complex-modes", "--spin", "10"],
    ];
    for args in beam {
        let mut a = strings(&args);
        a.extend(strings(&["--modes", "100000"]));
        refused(&a);
    }
    let tripod = structure_file("tripod_modes", "tripod", |_| {});
    let mut a = strings(&[
        "statespace",
        "--spin",
        "10",
        "--inputs",
        "hub.fx",
        "--outputs",
        "hub.ux",
        "--modes",
        "100000",
        "--config",
    ]);
    a.push(tripod);
    refused(&a);
}

#[test]
fn figures_out_empty_is_refused() {
    // Refused, not written into the current directory.
    let r = wait(spawn(
        &strings(&["figures", "--only", "fig5_3", "--out", ""]),
        Stdio::piped(),
        Stdio::piped(),
    ))
    .expect("finishes");
    assert_eq!(r.status.code(), Some(2), "{}", r.stderr);
    assert!(r.stderr.contains("--out"), "{}", r.stderr);
}

fn profile_case(name: &str, csv: &str) {
    let path = file(name, csv);
    holds(
        &strings(&["outofplane", "--profile", &path, "--t-end", "1"]),
        &["--profile"],
    );
}

#[test]
fn outofplane_profile_first_row_nan() {
    profile_case("nan.csv", "t_s,spin_rad_s\nnan,0\n1,10\n");
}

#[test]
fn outofplane_profile_first_row_inf() {
    profile_case("inf.csv", "t_s,spin_rad_s\n0,inf\n1,10\n");
}

#[test]
fn outofplane_profile_slope_overflow() {
    profile_case("slope.csv", "t_s,spin_rad_s\n0,-1e308\n1e-300,1e308\n1,0\n");
}

#[test]
fn hybrid_tiny_appendage() {
    let path = file(
        "tiny_appendage.json",
        r#"{"hub": {"mass_kg": 100.0, "inertia_kg_m2": 50.0, "attachment_radius_m": 1.0},
            "appendage": {"length_m": 1e-80, "mass_per_length_kg_m": 15.0, "ei_n_m2": 11820.0}}"#,
    );
    holds(
        &strings(&["hybrid", "--torque-profile", "pulse", "--config", &path]),
        &["appendage.length_m"],
    );
}

fn body_case(name: &str, json: &str) {
    let path = file(name, json);
    holds(
        &strings(&["frames", "--body", &path]),
        &["--body", "elements", "attached"],
    );
}

#[test]
fn frames_collinear_attached() {
    body_case(
        "collinear.json",
        r#"{"elements":[{"x_m":0,"y_m":0,"mass_kg":1},{"x_m":1,"y_m":0,"mass_kg":1},
            {"x_m":2,"y_m":0,"mass_kg":1},{"x_m":1,"y_m":1,"mass_kg":1}],"attached":[0,1,2],
            "path":[{"displacements_m":[[0,0],[0,0],[0,0],[0,0]]},
                    {"displacements_m":[[0,0.1],[0,0],[0,-0.1],[0.1,0]]}]}"#,
    );
}

#[test]
fn frames_coincident_attached() {
    body_case(
        "coincident.json",
        r#"{"elements":[{"x_m":0,"y_m":0,"mass_kg":1},{"x_m":0,"y_m":0,"mass_kg":1},
            {"x_m":1,"y_m":1,"mass_kg":1}],"attached":[0,1],
            "path":[{"displacements_m":[[0,0],[0,0],[0,0]]},
                    {"displacements_m":[[0,0.1],[0,0],[0.1,0]]}]}"#,
    );
}

#[test]
fn frames_huge_masses() {
    body_case(
        "huge_masses.json",
        r#"{"elements":[{"x_m":0,"y_m":0,"mass_kg":1e300},{"x_m":1,"y_m":0,"mass_kg":1e300},
            {"x_m":1,"y_m":1,"mass_kg":1e300}],
            "path":[{"displacements_m":[[0,0],[0,0],[0,0]]},
                    {"displacements_m":[[0,0.1],[0,0],[0.1,0]]}]}"#,
    );
}

const AGAINST_HEADER: &str = "spin_rad_s,mode,frequency_hz\n";

#[test]
fn validate_against_large_file() {
    let mut csv = String::from(AGAINST_HEADER);
    for i in 0..1_000_000 {
        csv.push_str(&format!("{},{},{}\n", (i % 1000) as f64, 1 + i % 3, 1.0));
    }
    let path = file("large.csv", &csv);
    holds(&strings(&["validate", "--against", &path]), &["--against"]);
    let _ = std::fs::remove_file(&path); // 25 MB: not left in the temporary directory
}

#[test]
fn validate_against_header_only_is_refused() {
    let path = file("header_only.csv", AGAINST_HEADER);
    let child = spawn(
        &strings(&["validate", "--against", &path]),
        Stdio::piped(),
        Stdio::piped(),
    );
    let r = wait(child).expect("finishes");
    assert_eq!(r.status.code(), Some(2), "{}", r.stderr);
    assert!(r.stderr.contains("--against"), "{}", r.stderr);
}

#[test]
fn validate_against_comment_before_header() {
    let path = file(
        "comment.csv",
        "# FE results\nspin_rad_s,mode,frequency_hz\n0,2,0.5\n",
    );
    holds(&strings(&["validate", "--against", &path]), &[]);
}

#[test]
fn validate_against_line_numbers_count_from_the_first_line() {
    // Line 1 is the header, line 2 good, line 3 bad.
    let path = file(
        "bad_line.csv",
        "spin_rad_s,mode,frequency_hz\n0,2,0.5\n0,x,0.5\n",
    );
    let child = spawn(
        &strings(&["validate", "--against", &path]),
        Stdio::piped(),
        Stdio::piped(),
    );
    let r = wait(child).expect("finishes");
    assert_eq!(r.status.code(), Some(2), "{}", r.stderr);
    assert!(r.stderr.contains("line 3"), "{}", r.stderr);
}

/// A run whose stdout is `/dev/full`: exit 1 with one line naming stdout.
fn full_disk(args: &[&str]) {
    let Ok(full) = std::fs::OpenOptions::new().write(true).open("/dev/full") else {
        return; // no /dev/full on this system: nothing to test
    };
    let r = wait(spawn(&strings(args), Stdio::from(full), Stdio::piped())).expect("finishes");
    let err = r.stderr.trim_end();
    assert_eq!(r.status.code(), Some(1), "{args:?}: {err}");
    assert_eq!(err.lines().count(), 1, "{args:?}: {err:?}");
    assert!(err.contains("stdout"), "{args:?}: {err:?}");
}

#[test]
fn full_disk_campbell() {
    full_disk(&["campbell", "--spin", "0:1000:3", "--modes", "3"]);
}

#[test]
fn full_disk_figures() {
    let out = scratch().join("figures_full");
    full_disk(&[
        "figures",
        "--only",
        "fig5_3",
        "--out",
        out.to_str().unwrap(),
    ]);
}

/// A run whose stdout pipe is closed before it writes: a quiet nonzero exit, no panic.
fn closed_pipe(args: &[&str]) {
    let mut child = spawn(&strings(args), Stdio::piped(), Stdio::piped());
    drop(child.stdout.take());
    let r = wait(child).expect("finishes");
    let code = r.status.code();
    assert!(
        matches!(code, Some(c) if c != 0 && c != 101 && c != 134),
        "{args:?}: exit {code:?}, stderr {:?}",
        r.stderr
    );
    assert!(!r.stderr.contains("panicked"), "{}", r.stderr);
}

#[test]
fn closed_pipe_campbell() {
    closed_pipe(&["campbell", "--spin", "0:1000:2000", "--modes", "5"]);
}

#[test]
fn closed_pipe_figures() {
    let out = scratch().join("figures_pipe");
    closed_pipe(&[
        "figures",
        "--only",
        "fig5_3",
        "--out",
        out.to_str().unwrap(),
    ]);
}

#[test]
fn unwritable_stderr_keeps_the_exit_status() {
    let Ok(full) = std::fs::OpenOptions::new().write(true).open("/dev/full") else {
        return;
    };
    let args = strings(&["campbell", "--spin", "5", "--modes", "0"]);
    let r = wait(spawn(&args, Stdio::piped(), Stdio::from(full))).expect("finishes");
    assert_eq!(r.status.code(), Some(2));
}

#[test]
fn zero_rotor_figures() {
    let path = file(
        "zero_rotor_figures.json",
        &model_json(&[
            ("rotor.mass_kg", "0"),
            ("rotor.spin_inertia_kg_m2", "0"),
            ("rotor.transverse_inertia_kg_m2", "0"),
        ]),
    );
    let out = scratch().join("zero_rotor_figures");
    let args = strings(&[
        "figures",
        "--only",
        "fig5_3",
        "--out",
        out.to_str().unwrap(),
        "--config",
        &path,
    ]);
    let r = wait(spawn(&args, Stdio::piped(), Stdio::piped())).expect("finishes");
    assert_eq!(r.status.code(), Some(0), "{}", r.stderr);
}

#[test]
fn model_literal_cases_name_the_field() {
    // The model file's own field names (1e309 overflows f64: the reader must say where).
    for (field, lit) in [
        (L, "1e309"),
        (M, "-1e309"),
        (EI, "NaN"),
        (GJ, "Infinity"),
        (IP, "-Infinity"),
    ] {
        let args = with_model("literal", &[(field, lit)], &["model"]);
        let r = wait(spawn(&args, Stdio::piped(), Stdio::piped())).expect("finishes");
        assert_eq!(r.status.code(), Some(2), "{field}={lit}: {}", r.stderr);
        assert!(r.stderr.contains(field), "{field}={lit}: {}", r.stderr);
    }
}

#[test]
fn profile_csv_lines_count_from_the_first_line() {
    use gyrobeam_outofplane::profile::SpinProfile;
    // Line 1 a comment, 2 the header, 3 and 4 samples at the same time: line 4 is wrong.
    let e = SpinProfile::from_csv("# spin-up\nt_s,spin_rad_s\n0,0\n0,5\n").unwrap_err();
    assert!(e.to_string().starts_with("line 4:"), "{e}");
    let e = SpinProfile::from_csv("t_s,spin_rad_s\nnan,0\n1,10\n").unwrap_err();
    assert!(e.to_string().starts_with("line 2:"), "{e}");
    let e = SpinProfile::from_csv("t_s,spin_rad_s\n0,-1e308\n1e-300,1e308\n").unwrap_err();
    assert!(e.to_string().starts_with("line 3:"), "{e}");
}

/// A structure example (`model --example NAME`) as JSON, edited by `edit`, in a file.
fn structure_file(name: &str, example: &str, edit: impl Fn(&mut serde_json::Value)) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_gyrobeam"))
        .args(["model", "--example", example])
        .output()
        .expect("binary starts");
    assert!(out.status.success(), "model --example {example}");
    let mut v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("example is JSON");
    edit(&mut v);
    file(&format!("{name}.json"), &v.to_string())
}

/// The structure commands on a model file, each held to the promise.
fn structure_commands(path: &str, names: &[&str]) {
    for args in [
        vec!["campbell", "--spin", "0:1000:3", "--modes", "4"],
        vec!["modes", "--spin", "100", "--modes", "3"],
        vec!["simulate", "--duration", "0.01"],
    ] {
        let mut a = strings(&args);
        a.extend(["--config".to_string(), path.to_string()]);
        holds(&a, names);
    }
}

#[test]
fn structure_beam_mass_1e300_is_refused_by_field() {
    let path = structure_file("tripod_heavy", "tripod", |v| {
        v["beams"][0]["mass_per_length_kg_m"] = 1e300.into();
    });
    structure_commands(&path, &["beams[0].mass_per_length_kg_m"]);
}

#[test]
fn structure_beam_mass_1e_300_is_refused_by_field() {
    let path = structure_file("tripod_light", "tripod", |v| {
        v["beams"][0]["mass_per_length_kg_m"] = 1e-300.into();
    });
    structure_commands(&path, &["beams[0].mass_per_length_kg_m"]);
}

#[test]
fn structure_torsion_stiffness_1e_300_is_refused_by_field() {
    let path = structure_file("tripod_soft", "tripod", |v| {
        v["beams"][1]["gj_n_m2"] = 1e-300.into();
    });
    structure_commands(
        &path,
        &["beams[1].polar_inertia_per_length_kg_m", "beams[1].gj_n_m2"],
    );
}

#[test]
fn structure_zero_length_beam_is_refused_by_field() {
    let path = structure_file("tripod_zero_length", "tripod", |v| {
        let apex = v["nodes"][0]["position_m"].clone();
        v["nodes"][1]["position_m"] = apex;
    });
    structure_commands(&path, &["beams[0].to"]);
}

#[test]
fn structure_in_pieces_is_refused_by_field() {
    let path = structure_file("tripod_pieces", "tripod", |v| {
        let nodes = v["nodes"].as_array_mut().unwrap();
        nodes.push(serde_json::json!({"name": "x1", "position_m": [100.0, 0.0, 0.0]}));
        nodes.push(serde_json::json!({"name": "x2", "position_m": [101.0, 0.0, 0.0]}));
        let mut far = v["beams"][0].clone();
        far["name"] = "far".into();
        far["from"] = "x1".into();
        far["to"] = "x2".into();
        v["beams"].as_array_mut().unwrap().push(far);
    });
    structure_commands(&path, &["nodes[4]"]);
}

#[test]
fn structure_commands_refuse_empty_and_binary_files_naming_config() {
    let empty = file("empty.json", "");
    let garbage = scratch().join("garbage.json");
    std::fs::write(&garbage, [0xff, 0xfe, 0x00, 0x9c, 0x01, 0x80]).unwrap();
    for path in [empty, garbage.to_string_lossy().into_owned()] {
        structure_commands(&path, &["--config"]);
        let out = scratch().join("matrices_out");
        holds(
            &strings(&[
                "matrices",
                "--config",
                &path,
                "--out",
                out.to_str().unwrap(),
            ]),
            &["--config"],
        );
    }
}

#[test]
fn structure_huge_mode_counts_are_refused_naming_modes() {
    let path = structure_file("tripod_modes", "tripod", |_| {});
    for cmd in ["campbell", "modes"] {
        holds(
            &strings(&[
                cmd,
                "--spin",
                "100",
                "--modes",
                "1000000000",
                "--config",
                &path,
            ]),
            &["--modes"],
        );
    }
}

#[test]
fn model_example_into_a_closed_pipe() {
    // A 3 kB output fits a pipe buffer: while another test's child still holds a copy of
    // the read end (between its fork and exec) the write succeeds, so exit 0 is allowed;
    // a panic or an abort is not.
    let mut child = spawn(
        &strings(&["model", "--example", "tripod"]),
        Stdio::piped(),
        Stdio::piped(),
    );
    drop(child.stdout.take());
    let r = wait(child).expect("finishes");
    let code = r.status.code();
    assert!(
        matches!(code, Some(0 | 1 | 141)),
        "exit {code:?}, stderr {:?}",
        r.stderr
    );
    assert!(!r.stderr.contains("panicked"), "{}", r.stderr);
}

#[test]
fn frf_unknown_input_is_refused_naming_input() {
    holds(
        &strings(&[
            "frf",
            "--spin",
            "100",
            "--input",
            "x.radial_force",
            "--output",
            "tip.ux",
        ]),
        &["--input"],
    );
}

/// A structure command on the tripod example, held to the promise.
fn tripod_case(args: &[&str], names: &[&str]) {
    let path = structure_file("tripod_plain", "tripod", |_| {});
    let mut a = strings(args);
    a.extend(["--config".to_string(), path]);
    holds(&a, names);
}

#[test]
fn structure_extreme_spins_answer_or_name_the_limit() {
    // Up to the gyroscopic limit (about 6e12 rad/s for the tripod) both methods answer;
    // beyond it `--spin` is refused with the limit, never a wrong answer or a hang.
    for method in ["exact", "fe"] {
        for spin in [
            "1e6",
            "1e9",
            "1e12",
            "1.7976931348623157e308",
            "-1e6",
            "-1e300",
        ] {
            for cmd in ["campbell", "modes"] {
                let spin = format!("--spin={spin}");
                tripod_case(
                    &[cmd, "--method", method, &spin, "--modes", "4"],
                    &["--spin"],
                );
            }
        }
    }
}

/// The CSV frequencies of a tripod Campbell run.
fn tripod_frequencies(method: &str, spin: &str) -> Vec<f64> {
    let path = structure_file("tripod_freqs", "tripod", |_| {});
    let spin = format!("--spin={spin}");
    let args = strings(&[
        "campbell", "--config", &path, "--method", method, &spin, "--modes", "4", "--format", "csv",
    ]);
    let r = wait(spawn(&args, Stdio::piped(), Stdio::piped())).expect("finishes");
    assert_eq!(r.status.code(), Some(0), "{}", r.stderr);
    r.stdout
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(2).unwrap().parse().unwrap())
        .collect()
}

#[test]
fn structure_spin_1e12_methods_agree() {
    // At 1e12 rad/s (inside the limit) the exact and FE methods agree to the mesh's
    // discretisation error, so neither lost its digits. Measured (release build): the four
    // frequencies differ by at most 8.2e-8 relative at 1000 rad/s and 5.6e-8 at 1e12 rad/s;
    // beyond the limit (1e15 rad/s) the FE nutation root was off by a factor 3e7.
    let e = tripod_frequencies("exact", "1e12");
    let f = tripod_frequencies("fe", "1e12");
    assert_eq!(e.len(), 4);
    for (a, b) in e.iter().zip(&f) {
        assert!((a - b).abs() <= 1e-7 * a.abs(), "{e:?} vs {f:?}");
    }
}

#[test]
fn structure_huge_meshes_and_file_speeds_are_refused_by_field() {
    let fine = structure_file("tripod_fine", "tripod", |v| {
        v["beams"][0]["elements"] = 1_000_000_000_000_000u64.into();
    });
    let fast = structure_file("tripod_fast", "tripod", |v| {
        v["rotors"][0]["spin_rad_s"] = 1e300.into();
    });
    for args in [
        vec!["campbell", "--spin", "0", "--modes", "4"],
        vec!["modes", "--spin", "0", "--modes", "4"],
        vec!["simulate", "--duration", "0.01"],
        vec!["critical-speeds", "--spin", "0:1000:11"],
        vec!["complex-modes", "--spin", "100"],
    ] {
        for (path, name) in [
            (&fine, "beams[0].elements"),
            (&fast, "rotors[0].spin_rad_s"),
        ] {
            let mut a = strings(&args);
            a.extend(["--config".to_string(), path.clone()]);
            holds(&a, &[name]);
        }
    }
}

// Huge requests of the structure and response commands: refused before any work starts.
cli_cases! {
    frf_freq_count_u64_max: ["frf", "--spin", "100", "--input", "wheel.radial_force",
        "--output", "tip.ux", "--freq", "0.01:100:18446744073709551615"] => ["--freq"];
    frf_freq_count_1e8: ["frf", "--spin", "100", "--input", "wheel.radial_force",
        "--output", "tip.ux", "--freq", "0.01:100:100000000"] => ["--freq"];
    frf_elements_100000: ["frf", "--spin", "100", "--elements", "100000", "--input",
        "wheel.radial_force", "--output", "tip.ux", "--freq", "1"] => ["--elements"];
    statespace_elements_100000: ["statespace", "--spin", "100", "--elements", "100000",
        "--inputs", "wheel.radial_force", "--outputs", "tip.ux"] => ["--elements"];
    statespace_modes_u32_overflow: ["statespace", "--spin", "100", "--modes", "10000000000",
        "--inputs", "wheel.radial_force", "--outputs", "tip.ux"] => ["--modes"];
    jitter_speeds_1e6: ["jitter", "--spin", "0:1000:1000000", "--static-imbalance", "1e-4",
        "--output", "tip.ux"] => ["--spin"];
    critical_speeds_grid_1e6: ["critical-speeds", "--spin", "0:1000:1000000"] => ["--spin"];
    critical_speeds_branches_100000: ["critical-speeds", "--spin", "0:1000:1000",
        "--branches", "100000"] => ["--spin", "--branches"];
    complex_modes_elements_100000: ["complex-modes", "--spin", "100", "--elements", "100000"]
        => ["--elements"];
}

#[test]
fn structure_response_requests_are_refused_naming_the_flag() {
    tripod_case(
        &[
            "jitter",
            "--spin",
            "0:1000:1000000",
            "--static-imbalance",
            "1e-4",
            "--output",
            "apex.ux",
        ],
        &["--spin"],
    );
    tripod_case(&["critical-speeds", "--spin", "0:1000:100000"], &["--spin"]);
    tripod_case(
        &[
            "campbell",
            "--method",
            "exact",
            "--spin",
            "0:1000:1000000",
            "--modes",
            "10",
        ],
        &["--spin"],
    );
    tripod_case(
        &[
            "campbell",
            "--method",
            "fe",
            "--spin",
            "0:1000:1000000",
            "--modes",
            "10",
        ],
        &["--spin"],
    );
    tripod_case(
        &[
            "campbell", "--method", "fe", "--spin", "0", "--modes", "100000",
        ],
        &["--modes"],
    );
    tripod_case(
        &[
            "frf",
            "--spin",
            "1e300",
            "--input",
            "wheel_a.radial_force",
            "--output",
            "apex.ux",
            "--freq",
            "1",
        ],
        &["--spin"],
    );
}

#[test]
fn limit_messages_write_extreme_numbers_compactly() {
    // 1e300 as "1e300", not 301 digits.
    let r = wait(spawn(
        &strings(&["outofplane", "--profile", "step", "--t-end", "1e300"]),
        Stdio::piped(),
        Stdio::piped(),
    ))
    .expect("finishes");
    assert_eq!(r.status.code(), Some(2), "{}", r.stderr);
    assert!(r.stderr.contains("1e300"), "{}", r.stderr);
    assert!(!r.stderr.contains("000000000000"), "{}", r.stderr);
}

#[test]
fn help_texts_state_the_limits_of_the_constants() {
    let help = |args: &[&str]| {
        let out = Command::new(env!("CARGO_BIN_EXE_gyrobeam"))
            .args(args)
            .arg("--help")
            .output()
            .expect("binary starts");
        String::from_utf8_lossy(&out.stdout).into_owned()
    };
    let at_most = |n: usize| format!("at most {n}");
    let modes = help(&["modes"]);
    assert!(
        modes.contains(&at_most(gyrobeam::MAX_SHAPE_MODES)),
        "{modes}"
    );
    let fe = help(&["fe", "modes"]);
    assert!(fe.contains(&at_most(gyrobeam::fe::MAX_ELEMENTS)), "{fe}");
    assert!(fe.contains(&at_most(gyrobeam::fe::MAX_BODIES)), "{fe}");
    let sim = help(&["fe", "simulate"]);
    assert!(sim.contains(&at_most(gyrobeam::fe::MAX_BODIES)), "{sim}");
    let frf = help(&["frf"]);
    assert!(frf.contains("at most "), "{frf}");
    let crit = help(&["critical-speeds"]);
    assert!(
        crit.contains(&at_most(gyrobeam::campbell::MAX_MODES)),
        "{crit}"
    );
}
