//! `gyrobeam figures`: every figure is produced in both formats, SVGs parse and carry their
//! axis titles, PNGs decode at the figure's size, `--only` and `--data` work, and bad input
//! is a one-line error with exit status 2. Everything is written to a fresh temp directory.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use gyrobeam::pde::Model;
use gyrobeam_plot::{thesis, FigureId};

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
        FigureId::Fig6_1 => &["position along the undeformed beam z [m]"],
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
    doc.descendants()
        .filter(|n| n.is_text())
        .filter_map(|n| n.text())
        .collect::<Vec<_>>()
        .join("\n")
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
fn every_available_figure_is_written_in_both_formats_with_its_data() {
    let dir = temp_dir("all");
    let out = gyrobeam(&["figures", "--out", dir.to_str().unwrap(), "--data"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let model = Model::thesis();
    let available = FigureId::available();
    assert_eq!(available.len(), 10, "fig5_3..fig5_10, fig6_1, campbell");
    for id in available {
        let name = id.name();
        let svg = dir.join(format!("{name}.svg"));
        let text = svg_text(&svg);
        for want in axis_text(id) {
            assert!(text.contains(want), "{name}.svg lacks {want:?}");
        }
        let expected = thesis::build(id, &model).unwrap().figure;
        assert_eq!(
            png_size(&dir.join(format!("{name}.png"))),
            (expected.width_px, expected.height_px),
            "{name}.png"
        );
        let csv = std::fs::read_to_string(dir.join(format!("{name}.csv"))).unwrap();
        assert!(csv.lines().count() > 2, "{name}.csv has no rows");
    }
    assert_eq!(files_in(&dir).len(), 30);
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
        &gyrobeam(&["figures", "--out", d, "--only", "fig6_9"]),
        &["--only", "fig6_9", "finite-element"],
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

#[test]
fn the_committed_readme_lists_every_available_figure() {
    let readme = Path::new(env!("CARGO_MANIFEST_DIR")).join("figures/README.md");
    let text = std::fs::read_to_string(&readme).expect("figures/README.md exists");
    for id in FigureId::available() {
        assert!(
            text.contains(&format!("{}.png", id.name())),
            "figures/README.md lacks {}",
            id.name()
        );
    }
}
