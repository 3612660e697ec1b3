//! `gyrobeam figures`: every figure of the catalogue (Chapters 2-6, Campbell, convergence) is
//! produced in both formats, SVGs parse and carry their axis titles, PNGs decode at the
//! figure's size, `--only` and `--data` work, the FE data match the thesis, the catalogue,
//! the files written and the figures/README.md index agree, the README's commands run, and
//! bad input is a one-line error with exit status 2. Everything is written to a fresh temp
//! directory.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use gyrobeam::pde::Model;
use gyrobeam_figures::{catalogue, FigureData, FigureId};

fn temp_dir(tag: &str) -> PathBuf {
    use std::sync::atomic::{AtomicUsize, Ordering};
    static N: AtomicUsize = AtomicUsize::new(0);
    let nanos = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_nanos());
    let dir = std::env::temp_dir().join(format!(
        "gyrobeam-figures-{tag}-{}-{nanos}-{}",
        std::process::id(),
        N.fetch_add(1, Ordering::Relaxed)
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

fn files_in(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

/// Axis titles each figure must carry as SVG text.
fn axis_text(id: FigureId) -> &'static [&'static str] {
    match id {
        FigureId::Fig5_3 | FigureId::Fig5_4 | FigureId::Campbell => {
            &["spin rate Ω [rad/s]", "natural frequency [Hz]"]
        }
        FigureId::Fig5_10 => &["b2: ψ(L,t) [rad]", "b3: −u1′(L,t) [rad]"],
        FigureId::Fig2_1 => &["x [l]", "y [l]", "Tisserand", "principal axis"],
        FigureId::Fig3_2 => &["transverse mode shape φ(x) [l]", "deformational mode"],
        FigureId::Fig6_1 => &["position along the undeformed beam z [m]"],
        FigureId::Fig6_2 => &["position along the beam z [m]", "u1 [kg−1/2]", "mode 3"],
        FigureId::Fig6_3 => &["position along the beam z [m]", "ψ [kg−1/2 m−1]", "mode 3"],
        FigureId::Fig6_4 => &["position along the beam z [m]", "∂u1/∂t [mm/s]", "ψ [µrad]"],
        FigureId::Fig6_5 | FigureId::Fig6_6 | FigureId::Fig6_7 | FigureId::Fig6_8 => &[
            "position along the beam z [m]",
            "u1 [mm]",
            "ψ [µrad]",
            "closed form",
            "15-body model",
        ],
        FigureId::Fig6_9 => &["b2: ψ(L,t) [µrad]", "b3: −u1′(L,t) [µrad]", "15-body model"],
        FigureId::Convergence => &["elements N", "rigid bodies n", "relative frequency error"],
        _ => &[
            "position along the beam z [m]",
            "in-plane bending f(z) [m]",
            "torsion g(z) [rad]",
        ],
    }
}

fn svg_text(path: &Path) -> String {
    let text = std::fs::read_to_string(path).unwrap();
    let doc = roxmltree::Document::parse(&text)
        .unwrap_or_else(|e| panic!("{} is not XML: {e}", path.display()));
    assert_eq!(doc.root_element().tag_name().name(), "svg");
    // Text is drawn as glyph outlines; each line of text carries its plain text as the
    // group's aria-label.
    doc.descendants()
        .filter_map(|n| n.attribute("aria-label"))
        .collect::<Vec<_>>()
        .join("\n")
}

/// The `width` and `height` attributes of an SVG's root element.
fn svg_size(path: &Path) -> (u32, u32) {
    let text = std::fs::read_to_string(path).unwrap();
    let doc = roxmltree::Document::parse(&text).unwrap();
    let root = doc.root_element();
    let attr = |name: &str| -> u32 {
        root.attribute(name)
            .and_then(|v| v.trim_end_matches("px").parse().ok())
            .unwrap_or_else(|| panic!("{} lacks {name}", path.display()))
    };
    (attr("width"), attr("height"))
}

fn png_size(path: &Path) -> (u32, u32) {
    let file = std::fs::File::open(path).unwrap();
    let mut reader = png::Decoder::new(file).read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    (info.width, info.height)
}

fn csv_rows(path: &Path) -> Vec<Vec<String>> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(str::to_string).collect())
        .collect()
}

#[test]
fn every_figure_is_written_in_both_formats_with_its_data() {
    let dir = temp_dir("all");
    let out = gyrobeam(&["figures", "--out", dir.to_str().unwrap(), "--data"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let model = Model::thesis();
    let mut data = FigureData::new(&model);
    let all = FigureId::all();
    assert_eq!(
        all.len(),
        21,
        "fig2_1, fig3_2, fig5_3..fig5_10, fig6_1..fig6_9, campbell, convergence"
    );
    for id in all {
        let name = id.name();
        let svg = dir.join(format!("{name}.svg"));
        let text = svg_text(&svg);
        for want in axis_text(id) {
            assert!(text.contains(want), "{name}.svg lacks {want:?}");
        }
        let png = png_size(&dir.join(format!("{name}.png")));
        assert_eq!(png, svg_size(&svg), "{name}: PNG and SVG sizes");
        let expected = gyrobeam_figures::build(id, &mut data).unwrap();
        assert_eq!(expected.figure.name, name);
        assert_eq!(
            png,
            (expected.figure.width_px, expected.figure.height_px),
            "{name}.png"
        );
        let csv = std::fs::read_to_string(dir.join(format!("{name}.csv"))).unwrap();
        assert!(csv.lines().count() > 2, "{name}.csv has no rows");
        assert_eq!(csv, expected.table.to_csv(), "{name}.csv");
    }
    // The files written are exactly the catalogue's names in the three formats.
    let mut want: Vec<String> = gyrobeam_figures::names()
        .iter()
        .flat_map(|n| ["csv", "png", "svg"].map(|ext| format!("{n}.{ext}")))
        .collect();
    want.sort();
    assert_eq!(files_in(&dir), want);
    assert_eq!(want.len(), 63);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn the_finite_element_data_follow_the_thesis() {
    let dir = temp_dir("fe");
    let out = gyrobeam(&[
        "figures",
        "--out",
        dir.to_str().unwrap(),
        "--only",
        "fig6_2,fig6_3,fig6_9,campbell,convergence",
        "--format",
        "png",
        "--data",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(files_in(&dir).len(), 10);
    // Figs. 6.2-6.3: the first three nonzero frequencies of Table 6.1.
    for (name, want) in [
        ("fig6_2", [0.964, 2.713, 5.427]),
        ("fig6_3", [4.880, 9.718, 14.471]),
    ] {
        let rows = csv_rows(&dir.join(format!("{name}.csv")));
        assert_eq!(rows.len(), 45, "{name}: 3 modes x 15 bodies");
        for (k, hz) in want.iter().enumerate() {
            let got: f64 = rows[15 * k][1].parse().unwrap();
            assert!((got - hz).abs() < 5e-4 * hz, "{name} mode {}: {got}", k + 1);
        }
    }
    // Fig. 6.9: the FE tip path starts near the closed form's start (6 % apart in twist:
    // the rotor sits on body 15 at 9.333 m, not at L, and only one torsion mode is kept),
    // on the b2 axis (no bending slope at t = 0).
    let rows = csv_rows(&dir.join("fig6_9.csv"));
    let v = |r: &Vec<String>, j: usize| r[j].parse::<f64>().unwrap();
    assert!((v(&rows[0], 1) - v(&rows[0], 3)).abs() < 0.1 * v(&rows[0], 1).abs());
    assert!(v(&rows[0], 2).abs() < 1e-9 && v(&rows[0], 4).abs() < 1e-9);
    // Campbell: the converged FE markers sit on the closed-form curves (0.1 %), the
    // 15-body ones within 15 % (rotor at L - dz, first-order convergence).
    let rows = csv_rows(&dir.join("campbell.csv"));
    let closed = |spin: &str, mode: &str| -> f64 {
        rows.iter()
            .find(|r| r[0] == "closed_form" && r[1] == spin && r[2] == mode)
            .map(|r| r[3].parse().unwrap())
            .unwrap_or_else(|| panic!("closed form at {spin}, mode {mode}"))
    };
    let mut checked = 0;
    for r in rows.iter().filter(|r| r[0].starts_with("fe_")) {
        let (fe, cf): (f64, f64) = (r[3].parse().unwrap(), closed(&r[1], &r[2]));
        let tol = if r[0] == "fe_converged" { 1e-3 } else { 0.15 };
        assert!(
            (fe - cf).abs() <= tol * cf.max(1e-3),
            "{}: spin {} mode {}: {fe} vs {cf}",
            r[0],
            r[1],
            r[2]
        );
        checked += 1;
    }
    assert_eq!(checked, 2 * 21 * 10);
    // Matching by shape and whirl: the converged model (1e-7 in frequency, convergence
    // figure) matches its own branch at every spin; the 15-body model's modes 7, 9 and 10
    // whirl the other way than the closed form's modes of the same number at 1000 rad/s,
    // and match none.
    for r in rows.iter().filter(|r| r[0] == "fe_converged") {
        assert_eq!(
            r[5], r[2],
            "converged mode {} at {} matched {}",
            r[2], r[1], r[5]
        );
        assert!(r[6].parse::<f64>().unwrap() > 0.99, "{r:?}");
    }
    for mode in ["7", "9", "10"] {
        let r = rows
            .iter()
            .find(|r| r[0] == "fe_15_body" && r[1] == "1000" && r[2] == mode)
            .unwrap();
        let cf = rows
            .iter()
            .find(|c| c[0] == "closed_form" && c[1] == "1000" && c[2] == mode)
            .unwrap();
        assert_ne!(r[4], cf[4], "{r:?} against {cf:?}");
        assert_eq!(r[5], "", "{r:?}");
    }
    // Critical speeds: the crossing rows satisfy f = h Ω / 2π.
    let crit: Vec<&Vec<String>> = rows
        .iter()
        .filter(|r| r[0].starts_with("critical_"))
        .collect();
    assert_eq!(crit.len(), 18, "1X and 2X each cross modes 2-10");
    for r in crit {
        let h: f64 = r[0]
            .trim_start_matches("critical_")
            .trim_end_matches('X')
            .parse()
            .unwrap();
        let (s, f): (f64, f64) = (r[1].parse().unwrap(), r[3].parse().unwrap());
        assert!(
            (f - h * s / std::f64::consts::TAU).abs() < 1e-12 * f,
            "{r:?}"
        );
    }
    // Convergence: consistent elements reach 1e-7 for every mode, the lumped chain does not
    // reach 1e-3.
    let rows = csv_rows(&dir.join("convergence.csv"));
    let best = |family: &str, mode: &str| {
        rows.iter()
            .filter(|r| r[0] == family && r[1] == mode)
            .map(|r| r[3].parse::<f64>().unwrap())
            .fold(f64::INFINITY, f64::min)
    };
    for mode in ["1", "2", "3", "4", "5"] {
        assert!(best("consistent", mode) < 1e-7, "mode {mode}");
        assert!(best("lumped", mode) > 1e-3, "mode {mode}");
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn only_and_format_restrict_the_output() {
    let dir = temp_dir("only");
    let out = gyrobeam(&[
        "figures",
        "--out",
        dir.to_str().unwrap(),
        "--only",
        "fig5_3, campbell",
        "--format",
        "png",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(files_in(&dir), vec!["campbell.png", "fig5_3.png"]);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn the_data_follow_the_physics() {
    let dir = temp_dir("data");
    let out = gyrobeam(&[
        "figures",
        "--out",
        dir.to_str().unwrap(),
        "--only",
        "fig5_3,fig5_4,fig5_10",
        "--format",
        "svg",
        "--data",
    ]);
    assert!(out.status.success());
    // Fig. 5.3: the nutation branch rises from 0 Hz to about 0.174 Hz, forward whirl.
    let rows = csv_rows(&dir.join("fig5_3.csv"));
    let f = |r: &Vec<String>| r[1].parse::<f64>().unwrap();
    assert_eq!(rows[0][0], "0");
    assert!(f(&rows[0]).abs() < 1e-9);
    let last = rows.last().unwrap();
    assert_eq!(last[0], "1000");
    assert!((f(last) - 0.174).abs() < 0.002, "{last:?}");
    assert!(rows.iter().skip(1).all(|r| r[2] == "forward"));
    // Fig. 5.4: about 0.94 Hz at rest, 1.07 Hz at 1000 rad/s.
    let rows = csv_rows(&dir.join("fig5_4.csv"));
    assert!((f(&rows[0]) - 0.94).abs() < 0.01);
    assert!((f(rows.last().unwrap()) - 1.07).abs() < 0.01);
    // Fig. 5.10: the sampled path's signed area (shoelace in the b2-b3 plane, seen from
    // +b1) is positive (counter-clockwise, with the spin) exactly for forward modes.
    let rows = csv_rows(&dir.join("fig5_10.csv"));
    for mode in 1..=5 {
        let path: Vec<&Vec<String>> = rows.iter().filter(|r| r[0] == mode.to_string()).collect();
        let pts: Vec<(f64, f64)> = path
            .iter()
            .map(|r| (r[4].parse().unwrap(), r[5].parse().unwrap()))
            .collect();
        let area: f64 = pts
            .windows(2)
            .map(|w| w[0].0 * w[1].1 - w[1].0 * w[0].1)
            .sum();
        let whirl = &path[0][2];
        assert_eq!(
            area > 0.0,
            whirl == "forward",
            "mode {mode}: {whirl}, {area}"
        );
        assert!(whirl == "forward" || whirl == "backward");
    }
    std::fs::remove_dir_all(&dir).ok();
}

fn assert_usage_error(out: &Output, needles: &[&str]) {
    assert_eq!(out.status.code(), Some(2), "{out:?}");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.lines().count(), 1, "one line: {err}");
    for n in needles {
        assert!(err.contains(n), "{err:?} lacks {n:?}");
    }
    assert!(!err.contains("panicked"));
}

#[test]
fn bad_names_formats_and_directories_are_exit_2() {
    let dir = temp_dir("bad");
    let d = dir.to_str().unwrap();
    assert_usage_error(
        &gyrobeam(&["figures", "--out", d, "--only", "fig5_3,fig9_9"]),
        &["--only", "fig9_9", "fig5_10"],
    );
    assert_usage_error(
        &gyrobeam(&["figures", "--out", d, "--only", "fig6_10"]),
        &["--only", "fig6_10", "convergence"],
    );
    assert_usage_error(
        &gyrobeam(&["figures", "--out", d, "--format", "svg,jpg"]),
        &["--format", "jpg"],
    );
    // A directory below a regular file cannot be created, even by root.
    let file = dir.join("plain-file");
    std::fs::write(&file, "x").unwrap();
    let below = file.join("figures");
    assert_usage_error(
        &gyrobeam(&[
            "figures",
            "--out",
            below.to_str().unwrap(),
            "--only",
            "fig5_3",
        ]),
        &["--out"],
    );
    // Nothing was written by the failed runs.
    assert_eq!(files_in(&dir), vec!["plain-file"]);
    std::fs::remove_dir_all(&dir).ok();
}

fn readme() -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("figures/README.md");
    std::fs::read_to_string(path).expect("figures/README.md exists")
}

/// The committed index is the generated one: regenerate it with `gyrobeam figures --index`.
#[test]
fn the_committed_readme_index_is_the_catalogue() {
    let text = readme();
    let begin = text
        .find(catalogue::INDEX_BEGIN)
        .expect("figures/README.md has the index block");
    let end = text[begin..]
        .find(catalogue::INDEX_END)
        .map(|e| begin + e + catalogue::INDEX_END.len() + 1)
        .expect("the index block ends");
    assert_eq!(
        &text[begin..end],
        gyrobeam_figures::index_markdown(),
        "figures/README.md: replace the index block with `gyrobeam figures --index`"
    );
    let out = gyrobeam(&["figures", "--index"]);
    assert!(out.status.success());
    assert_eq!(String::from_utf8_lossy(&out.stdout), &text[begin..end]);
    // One row per catalogue figure, in catalogue order.
    let rows: Vec<&str> = text[begin..end]
        .lines()
        .filter_map(|l| l.strip_prefix("| ["))
        .filter_map(|l| l.split(".png]").next())
        .collect();
    assert_eq!(rows, gyrobeam_figures::names());
}

/// `figures --help` lists every figure of the catalogue, and nothing in it is escaped.
#[test]
fn help_lists_the_catalogue() {
    let out = gyrobeam(&["figures", "--help"]);
    assert!(out.status.success());
    let help = String::from_utf8_lossy(&out.stdout);
    for e in gyrobeam_figures::CATALOGUE {
        assert!(
            help.lines()
                .any(|l| l.trim_start().starts_with(&format!("{} ", e.name))
                    && l.contains(e.title)),
            "--help lacks {}",
            e.name
        );
    }
    assert!(!help.contains('\\'), "{help}");
}

/// Every `gyrobeam figures` command of figures/README.md runs (its `--out` redirected to a
/// temp directory) and writes the files it names.
#[test]
fn the_readme_commands_run() {
    let text = readme();
    let mut commands = Vec::new();
    let mut in_sh = false;
    for line in text.lines() {
        let t = line.trim();
        if t.starts_with("```") {
            in_sh = t == "```sh";
            continue;
        }
        if !in_sh {
            continue;
        }
        let t = t.split('#').next().unwrap_or("").trim();
        let args = t
            .strip_prefix("cargo run --release -- ")
            .or_else(|| t.strip_prefix("gyrobeam "));
        if let Some(args) = args {
            commands.push(
                args.split_whitespace()
                    .map(str::to_string)
                    .collect::<Vec<_>>(),
            );
        }
    }
    assert!(commands.len() >= 4, "{commands:?}");
    for mut args in commands {
        assert_eq!(args[0], "figures", "{args:?}");
        let dir = temp_dir("readme");
        match args.iter().position(|a| a == "--out") {
            Some(i) => args[i + 1] = dir.display().to_string(),
            None => args.extend(["--out".to_string(), dir.display().to_string()]),
        }
        let argv: Vec<&str> = args.iter().map(String::as_str).collect();
        let out = gyrobeam(&argv);
        assert!(
            out.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let only = args.iter().position(|a| a == "--only").map(|i| {
            args[i + 1]
                .split(',')
                .map(str::to_string)
                .collect::<Vec<_>>()
        });
        // A structure model (`--example`, `--config`) draws the structure family.
        let structure = args.iter().any(|a| a == "--example" || a == "--config");
        let names: Vec<String> = only.unwrap_or_else(|| {
            if structure {
                gyrobeam_figures::structure::structure_names()
            } else {
                gyrobeam_figures::names()
            }
            .iter()
            .map(|n| n.to_string())
            .collect()
        });
        let formats = args
            .iter()
            .position(|a| a == "--format")
            .map_or("svg,png".to_string(), |i| args[i + 1].clone());
        let mut exts: Vec<&str> = formats.split(',').collect();
        if args.iter().any(|a| a == "--data") {
            exts.push("csv");
        }
        let mut want: Vec<String> = names
            .iter()
            .flat_map(|n| exts.iter().map(move |e| format!("{n}.{e}")))
            .collect();
        want.sort();
        assert_eq!(files_in(&dir), want, "{args:?}");
        std::fs::remove_dir_all(&dir).ok();
    }
}
