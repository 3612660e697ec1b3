//! `gyrobeam figures` on a structure model: the structure family is written in both
//! formats with its data, looks right (the checks of `figures_look`), its numbers follow
//! the physics (orbit sense against the whirl, orbit semi-axes against the shaft ellipse,
//! mesh convergence at the orders of the elements), its index in figures/README.md is the
//! generated one, and bad input is one line with exit status 2.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use gyrobeam_figures::structure::{self as sf, STRUCTURE_INDEX_BEGIN, STRUCTURE_INDEX_END};

fn temp_dir(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!(
        "gyrobeam-structure-figures-{tag}-{}",
        std::process::id()
    ));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn gyrobeam(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_gyrobeam"))
        .args(args)
        .output()
        .expect("gyrobeam runs")
}

fn csv(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header = lines
        .next()
        .unwrap()
        .split(',')
        .map(str::to_string)
        .collect();
    let rows = lines
        .map(|l| l.split(',').map(str::to_string).collect())
        .collect();
    (header, rows)
}

fn col(header: &[String], name: &str) -> usize {
    header
        .iter()
        .position(|h| h == name)
        .unwrap_or_else(|| panic!("no column {name}"))
}

#[test]
fn the_structure_figures_are_written_look_right_and_follow_the_physics() {
    let dir = temp_dir("all");
    let out = gyrobeam(&[
        "figures",
        "--example",
        "l-frame",
        "--spin",
        "0:1000:21",
        "--rotor",
        "wheel_tip",
        "--out",
        dir.to_str().unwrap(),
        "--data",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let mut files: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    files.sort();
    let mut want: Vec<String> = sf::structure_names()
        .iter()
        .flat_map(|n| ["csv", "png", "svg"].map(|e| format!("{n}.{e}")))
        .collect();
    want.sort();
    assert_eq!(files, want);
    for name in sf::structure_names() {
        super::figures_look::look_at(&dir, name);
    }

    // Campbell: 21 speeds x 10 modes, a whirl column per spinning part (two wheels, a CMG).
    let (h, rows) = csv(&dir.join("structure_campbell.csv"));
    assert_eq!(rows.len(), 21 * 10);
    for part in ["wheel_elbow", "wheel_tip", "cmg_bus"] {
        col(&h, &format!("whirl_{part}"));
    }

    // Orbits: on axes p, q with p x q = a, counter-clockwise (positive shoelace area) is
    // the positive sense about the axis, which ShaftEllipse calls forward; the sampled
    // path, scaled to unit semi-major axis, spans radii 1 and minor/major (the ellipse's
    // semi-axes from the singular values of [Re d, Im d]).
    let (h, rows) = csv(&dir.join("structure_orbits.csv"));
    let (cp, cm, cw) = (col(&h, "part"), col(&h, "mode"), col(&h, "whirl"));
    let (ca, cb) = (col(&h, "semi_major_rad"), col(&h, "semi_minor_rad"));
    let (cx, cy) = (col(&h, "p"), col(&h, "q"));
    let mut keys: Vec<(String, String)> = rows
        .iter()
        .map(|r| (r[cp].clone(), r[cm].clone()))
        .collect();
    keys.dedup();
    assert!(keys.len() >= 12, "{keys:?}");
    let (mut forward, mut backward) = (0, 0);
    for (part, mode) in &keys {
        let path: Vec<&Vec<String>> = rows
            .iter()
            .filter(|r| &r[cp] == part && &r[cm] == mode)
            .collect();
        let pts: Vec<(f64, f64)> = path
            .iter()
            .map(|r| (r[cx].parse().unwrap(), r[cy].parse().unwrap()))
            .collect();
        let area: f64 = pts
            .windows(2)
            .map(|w| w[0].0 * w[1].1 - w[1].0 * w[0].1)
            .sum::<f64>()
            / 2.0;
        let ratio = path[0][cb].parse::<f64>().unwrap() / path[0][ca].parse::<f64>().unwrap();
        let radii: Vec<f64> = pts.iter().map(|(x, y)| x.hypot(*y)).collect();
        let rmax = radii.iter().cloned().fold(0.0, f64::max);
        let rmin = radii.iter().cloned().fold(f64::INFINITY, f64::min);
        // 120 samples per period, each within half a step (pi/120 in phase) of the
        // extremes: 1 >= rmax >= cos(pi/120), ratio <= rmin <= hypot(ratio, sin(pi/120)).
        let (s, c) = (std::f64::consts::PI / 120.0).sin_cos();
        assert!(
            rmax <= 1.0 + 1e-9 && rmax >= c - 1e-9,
            "{part} mode {mode}: {rmax}"
        );
        assert!(
            rmin >= ratio - 1e-9 && rmin <= ratio.hypot(s) + 1e-9,
            "{part} mode {mode}: {rmin} vs {ratio}"
        );
        // Area of the ellipse: pi * 1 * ratio, the sign the sense.
        match path[0][cw].as_str() {
            "forward" => {
                forward += 1;
                assert!(area > 0.0, "{part} mode {mode}: {area}");
            }
            "backward" => {
                backward += 1;
                assert!(area < 0.0, "{part} mode {mode}: {area}");
            }
            _ => {}
        }
        if path[0][cw] != "none" {
            let expect = std::f64::consts::PI * ratio;
            assert!(
                (area.abs() - expect).abs() < 2e-3 * expect.max(1e-3),
                "{part} mode {mode}: {area} vs {expect}"
            );
        }
    }
    assert!(
        forward > 0 && backward > 0,
        "{forward} forward, {backward} backward"
    );

    // Convergence: Hermite bending elements converge at order 4 (frequency error ~ h^4),
    // the linear axial and torsion elements at order 2 (textbook FE error estimates:
    // Strang & Fix, ch. 6); every example has a mode at order ~4 and the thesis beam's
    // sixth (the first torsion mode, T1 about 5 Hz) is at order ~2. Errors fall under refinement.
    let (h, rows) = csv(&dir.join("structure_convergence.csv"));
    let (cf, cm, co, ce) = (
        col(&h, "family"),
        col(&h, "mode"),
        col(&h, "observed_order"),
        col(&h, "relative_error"),
    );
    for example in gyrobeam_structure::examples::NAMES {
        let orders: Vec<f64> = rows
            .iter()
            .filter(|r| r[cf] == example)
            .filter_map(|r| r[co].parse().ok())
            .collect();
        assert!(
            orders.iter().any(|p| (3.7..4.3).contains(p)),
            "{example}: {orders:?}"
        );
        let coarse: f64 = rows
            .iter()
            .filter(|r| r[cf] == example)
            .map(|r| r[ce].parse::<f64>().unwrap())
            .fold(0.0, f64::max);
        assert!(coarse < 0.2, "{example}: {coarse}");
    }
    let torsion: Vec<f64> = rows
        .iter()
        .filter(|r| r[cf] == "thesis-beam" && r[cm] == "6")
        .filter_map(|r| r[co].parse().ok())
        .collect();
    assert!(
        torsion.iter().all(|p| (1.8..2.2).contains(p)) && !torsion.is_empty(),
        "{torsion:?}"
    );
    response_figures_follow_the_physics(&dir);
    std::fs::remove_dir_all(&dir).ok();
}

/// The numbers of the critical-speed, Bode, jitter and waterfall figures (wheel_tip swept).
fn response_figures_follow_the_physics(dir: &Path) {
    let two_pi = std::f64::consts::TAU;
    // Critical speeds: on the order line by definition (f = h Omega / 2 pi), flagged as
    // driven by the imbalance at order 1 by the share of its rotating loads.
    let (h, rows) = csv(&dir.join("structure_critical_speeds.csv"));
    let (ck, cs, co, cf) = (
        col(&h, "kind"),
        col(&h, "spin_rad_s"),
        col(&h, "order"),
        col(&h, "frequency_hz"),
    );
    let (ce, cshare) = (col(&h, "excited_by_imbalance"), col(&h, "imbalance_share"));
    let critical: Vec<&Vec<String>> = rows.iter().filter(|r| r[ck] == "critical").collect();
    assert!(critical.len() >= 10, "{} critical speeds", critical.len());
    let mut order1 = Vec::new();
    for r in &critical {
        let (s, o, f): (f64, f64, f64) = (
            r[cs].parse().unwrap(),
            r[co].parse().unwrap(),
            r[cf].parse().unwrap(),
        );
        assert!((f - o * s / two_pi).abs() <= 1e-12 * f, "{r:?}");
        // Flagged by the share of the rotating imbalance (not by whirl: the structure is
        // anisotropic), gyrobeam_response::participation.
        let share: f64 = r[cshare].parse().unwrap();
        assert!((0.0..=1.0).contains(&share), "{r:?}");
        assert_eq!(r[ce] == "true", o == 1.0 && share >= 0.1, "{r:?}");
        if o == 1.0 {
            order1.push(s);
        }
    }
    // Jitter: the worst RMS of each output lies at an imbalance critical speed (within the
    // resonance's width at 0.5 % damping, well under one rad/s here).
    let (h, rows) = csv(&dir.join("structure_jitter.csv"));
    let speeds: Vec<f64> = rows.iter().map(|r| r[0].parse().unwrap()).collect();
    let (wh, wrows) = csv(&dir.join("structure_waterfall.csv"));
    let (wo, wf, wb, wp) = (
        col(&wh, "output"),
        col(&wh, "spin_from_rad_s"),
        col(&wh, "bin_width_hz"),
        col(&wh, "psd"),
    );
    for out in ["tip.ry", "tip.rz"] {
        let c = col(&h, &format!("{out}_rms"));
        let rms: Vec<f64> = rows.iter().map(|r| r[c].parse().unwrap()).collect();
        let k = (0..rms.len())
            .max_by(|&a, &b| rms[a].total_cmp(&rms[b]))
            .unwrap();
        let near = order1
            .iter()
            .map(|s| (s - speeds[k]).abs())
            .fold(f64::INFINITY, f64::min);
        assert!(
            near < 1.0,
            "{out}: worst at {} rad/s, critical {order1:?}",
            speeds[k]
        );
        // Waterfall: the first column (the first 4 speeds, every harmonic below the top
        // of the frequency axis) holds the mean square of the sum: the sum of PSD x bin
        // width is the mean over its speeds of RMS^2.
        let first = &wrows.iter().find(|r| r[wo] == out).unwrap()[wf];
        let power: f64 = wrows
            .iter()
            .filter(|r| r[wo] == out && &r[wf] == first)
            .map(|r| r[wp].parse::<f64>().unwrap() * r[wb].parse::<f64>().unwrap())
            .sum();
        let mean_square = rms[..4].iter().map(|v| v * v).sum::<f64>() / 4.0;
        assert!(
            (power - mean_square).abs() <= 1e-9 * mean_square,
            "{out}: {power} vs {mean_square}"
        );
    }
    // Bode: the figure's numbers are those of `gyrobeam frf` at the same point.
    let (h, rows) = csv(&dir.join("structure_bode.csv"));
    let (co, cf, cm) = (
        col(&h, "output"),
        col(&h, "frequency_hz"),
        col(&h, "magnitude"),
    );
    let row = rows.iter().filter(|r| r[co] == "tip.rz").nth(500).unwrap();
    let model = dir.join("l-frame.json");
    let text = gyrobeam(&["model", "--example", "l-frame"]);
    std::fs::write(&model, &text.stdout).unwrap();
    let out = gyrobeam(&[
        "frf",
        "--config",
        model.to_str().unwrap(),
        "--rotor",
        "wheel_tip",
        "--spin",
        "400",
        "--damping",
        "0.005",
        "--input",
        "wheel_tip.radial_torque",
        "--output",
        "tip.rz",
        "--freq",
        &row[cf],
        "--format",
        "csv",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let values: Vec<&str> = lines.next().unwrap().split(',').collect();
    let mag = header.iter().position(|c| *c == "magnitude").unwrap();
    let (a, b): (f64, f64) = (values[mag].parse().unwrap(), row[cm].parse().unwrap());
    assert!((a - b).abs() <= 1e-9 * b, "frf {a} vs figure {b}");
}

/// The committed structure index is the generated one: regenerate it with
/// `gyrobeam figures --example l-frame --index`.
#[test]
fn the_committed_structure_index_is_the_catalogue() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("figures/README.md");
    let text = std::fs::read_to_string(path).unwrap();
    let begin = text
        .find(STRUCTURE_INDEX_BEGIN)
        .expect("figures/README.md has the structure index");
    let end = text[begin..]
        .find(STRUCTURE_INDEX_END)
        .map(|e| begin + e + STRUCTURE_INDEX_END.len() + 1)
        .expect("the structure index ends");
    assert_eq!(&text[begin..end], sf::structure_index_markdown());
    let out = gyrobeam(&["figures", "--example", "l-frame", "--index"]);
    assert!(out.status.success());
    assert_eq!(String::from_utf8_lossy(&out.stdout), &text[begin..end]);
    // The committed files exist for every figure of the family.
    let figures = Path::new(env!("CARGO_MANIFEST_DIR")).join("figures");
    for name in sf::structure_names() {
        for ext in ["svg", "png", "csv"] {
            assert!(
                figures.join(format!("{name}.{ext}")).exists(),
                "{name}.{ext}"
            );
        }
    }
}

fn assert_usage_error(out: &Output, needles: &[&str]) {
    assert_eq!(out.status.code(), Some(2), "{out:?}");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.lines().count(), 1, "one line: {err}");
    for n in needles {
        assert!(err.contains(n), "{err:?} lacks {n:?}");
    }
}

#[test]
fn bad_structure_figure_requests_are_exit_2() {
    let dir = temp_dir("bad");
    let d = dir.to_str().unwrap();
    assert_usage_error(
        &gyrobeam(&["figures", "--example", "nope", "--out", d]),
        &["--example", "l-frame"],
    );
    assert_usage_error(
        &gyrobeam(&[
            "figures",
            "--example",
            "l-frame",
            "--only",
            "fig5_3",
            "--out",
            d,
        ]),
        &["--only", "fig5_3", "structure_orbits"],
    );
    assert_usage_error(
        &gyrobeam(&[
            "figures",
            "--example",
            "l-frame",
            "--spin",
            "10",
            "--out",
            d,
        ]),
        &["--spin", "COUNT"],
    );
    assert_usage_error(
        &gyrobeam(&["figures", "--spin", "0:10:3", "--out", d]),
        &["--spin", "structure"],
    );
    assert_usage_error(
        &gyrobeam(&["figures", "--shape-spin", "10", "--out", d]),
        &["--shape-spin", "structure"],
    );
    let entries = std::fs::read_dir(&dir).unwrap().count();
    assert_eq!(entries, 0, "nothing written by the failed runs");
    std::fs::remove_dir_all(&dir).ok();
}
