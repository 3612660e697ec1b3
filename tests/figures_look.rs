//! A test that looks at every figure as a reader would: its SVG parses; the curves keep
//! sub-pixel coordinates (no polyline of whole pixels where the data are smooth); no letter
//! lies outside the canvas, each glyph's box computed here from DejaVu Sans' advance widths
//! and ascender/descender through the SVG's own transforms; no two lines of text overlap;
//! no placed label lies on a curve or a marker; and the PNG is the rasterisation of the
//! SVG.

use std::path::{Path, PathBuf};
use std::process::Command;

use ttf_parser::{Face, GlyphId};

fn out_dir() -> PathBuf {
    let dir = std::env::temp_dir().join(format!("gyrobeam-figures-look-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// An affine map `(a b c d e f)`: x' = a x + c y + e, y' = b x + d y + f.
#[derive(Debug, Clone, Copy)]
struct Affine([f64; 6]);

impl Affine {
    const ID: Affine = Affine([1.0, 0.0, 0.0, 1.0, 0.0, 0.0]);
    fn then(self, inner: Affine) -> Affine {
        // self ∘ inner
        let [a, b, c, d, e, f] = self.0;
        let [a2, b2, c2, d2, e2, f2] = inner.0;
        Affine([
            a * a2 + c * b2,
            b * a2 + d * b2,
            a * c2 + c * d2,
            b * c2 + d * d2,
            a * e2 + c * f2 + e,
            b * e2 + d * f2 + f,
        ])
    }
    fn apply(self, (x, y): (f64, f64)) -> (f64, f64) {
        let [a, b, c, d, e, f] = self.0;
        (a * x + c * y + e, b * x + d * y + f)
    }
}

/// Parses an SVG transform list of translate, rotate, scale and matrix.
fn parse_transform(text: &str) -> Affine {
    let mut m = Affine::ID;
    for part in text.split(')').map(str::trim).filter(|p| !p.is_empty()) {
        let (name, args) = part.split_once('(').expect("transform(args)");
        let v: Vec<f64> = args
            .split([' ', ','])
            .filter(|s| !s.is_empty())
            .map(|s| s.parse().expect("number"))
            .collect();
        let t = match name.trim() {
            "translate" => Affine([1.0, 0.0, 0.0, 1.0, v[0], *v.get(1).unwrap_or(&0.0)]),
            "scale" => Affine([v[0], 0.0, 0.0, *v.get(1).unwrap_or(&v[0]), 0.0, 0.0]),
            "rotate" => {
                let (s, c) = v[0].to_radians().sin_cos();
                Affine([c, s, -s, c, 0.0, 0.0])
            }
            "matrix" => Affine([v[0], v[1], v[2], v[3], v[4], v[5]]),
            other => panic!("unexpected transform {other}"),
        };
        m = m.then(t);
    }
    m
}

/// An axis-aligned box `(left, top, right, bottom)` in SVG units.
type Bbox = (f64, f64, f64, f64);

fn overlaps(a: Bbox, b: Bbox) -> bool {
    a.0 < b.2 && b.0 < a.2 && a.1 < b.3 && b.1 < a.3
}

fn points_box(pts: &[(f64, f64)]) -> Option<Bbox> {
    pts.iter().fold(None, |b: Option<Bbox>, &(x, y)| {
        Some(b.map_or((x, y, x, y), |b| {
            (b.0.min(x), b.1.min(y), b.2.max(x), b.3.max(y))
        }))
    })
}

/// Whether the segment `p`-`q` meets the box `b` (clipped against its four sides).
fn segment_hits(p: (f64, f64), q: (f64, f64), b: Bbox) -> bool {
    let (dx, dy) = (q.0 - p.0, q.1 - p.1);
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (den, num) in [
        (-dx, p.0 - b.0),
        (dx, b.2 - p.0),
        (-dy, p.1 - b.1),
        (dy, b.3 - p.1),
    ] {
        if den.abs() < 1e-12 {
            if num < 0.0 {
                return false;
            }
        } else {
            let t = num / den;
            if den < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
            if t0 > t1 {
                return false;
            }
        }
    }
    true
}

fn check_svg(path: &Path, face: &Face) -> (u32, u32) {
    let text = std::fs::read_to_string(path).unwrap();
    let doc = roxmltree::Document::parse(&text)
        .unwrap_or_else(|e| panic!("{} is not XML: {e}", path.display()));
    let root = doc.root_element();
    let num = |n: &str| -> f64 { root.attribute(n).unwrap().parse().unwrap() };
    let (w, h) = (num("width"), num("height"));
    let vb: Vec<f64> = root
        .attribute("viewBox")
        .expect("a viewBox")
        .split(' ')
        .map(|s| s.parse().unwrap())
        .collect();
    assert_eq!(vb, vec![0.0, 0.0, w, h], "{}: viewBox", path.display());
    let name = path.display();

    // Curves: polylines of many points are data; at 0.1 px resolution a smooth curve has
    // about one whole-pixel coordinate in ten, a curve rounded to pixels has only those.
    let (mut coords, mut whole) = (0usize, 0usize);
    for p in doc.descendants().filter(|n| n.has_tag_name("polyline")) {
        let pts: Vec<&str> = p.attribute("points").unwrap().split(' ').collect();
        if pts.len() < 12 {
            continue;
        }
        for c in pts.iter().flat_map(|p| p.split(',')) {
            let v: f64 = c.parse().unwrap();
            coords += 1;
            whole += usize::from((v - v.round()).abs() < 1e-9);
        }
    }
    if coords > 0 {
        assert!(
            (whole as f64) < 0.5 * coords as f64,
            "{name}: {whole} of {coords} curve coordinates are whole pixels"
        );
    }

    // Text: every glyph's box inside the canvas.
    let (asc, desc) = (f64::from(face.ascender()), f64::from(face.descender()));
    let mut glyphs = 0;
    // Each line of text's box (union of its glyphs' boxes), and whether it is a placed label.
    let mut lines: Vec<(String, Bbox, bool)> = Vec::new();
    for g in doc
        .descendants()
        .filter(|n| n.attribute("class") == Some("text"))
    {
        let label = g.attribute("aria-label").unwrap_or_default();
        let outer = parse_transform(g.attribute("transform").expect("text transform"));
        let mut bbox: Option<Bbox> = None;
        for u in g.children().filter(|n| n.has_tag_name("use")) {
            let href = u
                .attribute(("http://www.w3.org/1999/xlink", "href"))
                .expect("xlink:href");
            let id: u16 = href.trim_start_matches("#g").parse().unwrap();
            let adv = f64::from(face.glyph_hor_advance(GlyphId(id)).unwrap());
            let inner = match u.attribute("transform") {
                Some(t) => parse_transform(t),
                None => Affine([
                    1.0,
                    0.0,
                    0.0,
                    1.0,
                    u.attribute("x").map_or(0.0, |x| x.parse().unwrap()),
                    0.0,
                ]),
            };
            let m = outer.then(inner);
            for corner in [(0.0, desc), (adv, desc), (0.0, asc), (adv, asc)] {
                let (x, y) = m.apply(corner);
                bbox = Some(bbox.map_or((x, y, x, y), |b| {
                    (b.0.min(x), b.1.min(y), b.2.max(x), b.3.max(y))
                }));
                assert!(
                    (-0.5..=w + 0.5).contains(&x) && (-0.5..=h + 0.5).contains(&y),
                    "{name}: text {label:?} reaches ({x:.1}, {y:.1}) outside {w}x{h}"
                );
            }
            glyphs += 1;
        }
        if let Some(b) = bbox {
            let placed = g.attribute("class") == Some("text label");
            lines.push((label.to_string(), b, placed));
        }
    }
    assert!(glyphs > 20, "{name}: only {glyphs} glyphs");

    // No two lines of text overlap. A glyph box spans the font's whole ascender to
    // descender (1.16 em), more than the ink, so boxes are shrunk by a tenth of their
    // height before comparing: letters touching at the ink would still be caught.
    let shrink = |b: Bbox| {
        let d = 0.1 * (b.3 - b.1).min(b.2 - b.0);
        (b.0 + d, b.1 + d, b.2 - d, b.3 - d)
    };
    for (i, (ta, a, _)) in lines.iter().enumerate() {
        for (tb, b, _) in &lines[i + 1..] {
            assert!(
                !overlaps(shrink(*a), shrink(*b)),
                "{name}: text {ta:?} overlaps text {tb:?}"
            );
        }
    }

    // Placed labels touch no curve, marker or dot: their boxes against every drawn
    // polyline's segments (but the light-grey grid) and every marker polygon and circle.
    let mut segments: Vec<((f64, f64), (f64, f64))> = Vec::new();
    let mut blobs: Vec<Bbox> = Vec::new();
    let pair = |t: &str| -> (f64, f64) {
        let (x, y) = t.split_once(',').expect("x,y");
        (x.parse().unwrap(), y.parse().unwrap())
    };
    for n in doc.descendants() {
        match n.tag_name().name() {
            "polyline" if n.attribute("stroke") != Some("#e1e1e1") => {
                let pts: Vec<(f64, f64)> = n
                    .attribute("points")
                    .unwrap_or_default()
                    .split(' ')
                    .filter(|t| !t.is_empty())
                    .map(pair)
                    .collect();
                segments.extend(pts.windows(2).map(|w| (w[0], w[1])));
            }
            "polygon" => {
                let pts: Vec<(f64, f64)> = n
                    .attribute("points")
                    .unwrap_or_default()
                    .split(' ')
                    .filter(|t| !t.is_empty())
                    .map(pair)
                    .collect();
                if let Some(b) = points_box(&pts) {
                    blobs.push(b);
                }
            }
            "circle" => {
                let f = |a: &str| -> f64 { n.attribute(a).unwrap().parse().unwrap() };
                let (x, y, r) = (f("cx"), f("cy"), f("r"));
                blobs.push((x - r, y - r, x + r, y + r));
            }
            _ => {}
        }
    }
    for (text, b, _) in lines.iter().filter(|l| l.2) {
        let inner = shrink(*b);
        for (p, q) in &segments {
            // A leader line ends on its label's edge: only a segment reaching into the box
            // (beyond the shrunk margin) collides.
            assert!(
                !segment_hits(*p, *q, inner),
                "{name}: label {text:?} lies on the line {p:?}-{q:?}"
            );
        }
        for m in &blobs {
            assert!(
                !overlaps(inner, *m),
                "{name}: label {text:?} covers the marker at {m:?}"
            );
        }
    }
    (w as u32, h as u32)
}

fn decode_rgba(path: &Path) -> (u32, u32, Vec<u8>) {
    let mut reader = png::Decoder::new(std::fs::File::open(path).unwrap())
        .read_info()
        .unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    // Opaque 8-bit RGB, expanded here to the rasteriser's RGBA.
    assert_eq!(info.color_type, png::ColorType::Rgb, "{}", path.display());
    buf.truncate(info.buffer_size());
    let rgba = buf
        .chunks_exact(3)
        .flat_map(|p| [p[0], p[1], p[2], 255])
        .collect();
    (info.width, info.height, rgba)
}

/// Every figure, as a reader would look at it.
#[test]
fn every_figure_is_smooth_uncut_and_the_same_in_both_formats() {
    let dir = out_dir();
    let out = Command::new(env!("CARGO_BIN_EXE_gyrobeam"))
        .args(["figures", "--out", dir.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    for name in gyrobeam_figures::names() {
        look_at(&dir, name);
    }
    std::fs::remove_dir_all(&dir).ok();
}

/// Looks at figure `name` (its SVG and PNG in `dir`) as a reader would: smooth curves, no
/// text outside the canvas, the PNG the rasterised SVG, anti-aliased.
pub(super) fn look_at(dir: &Path, name: &str) {
    let face = Face::parse(dejavu::sans::regular(), 0).unwrap();
    let svg_path = dir.join(format!("{name}.svg"));
    let (w, h) = check_svg(&svg_path, &face);
    // The PNG is the SVG rasterised at its nominal size.
    let (pw, ph, png) = decode_rgba(&dir.join(format!("{name}.png")));
    assert_eq!((pw, ph), (w, h), "{name}");
    let svg = std::fs::read_to_string(&svg_path).unwrap();
    let tree = resvg::usvg::Tree::from_str(&svg, &resvg::usvg::Options::default()).unwrap();
    let mut pixmap = resvg::tiny_skia::Pixmap::new(w, h).unwrap();
    pixmap.fill(resvg::tiny_skia::Color::WHITE);
    resvg::render(
        &tree,
        resvg::tiny_skia::Transform::identity(),
        &mut pixmap.as_mut(),
    );
    let worst = pixmap
        .data()
        .iter()
        .zip(&png)
        .map(|(a, b)| a.abs_diff(*b))
        .max()
        .unwrap_or(0);
    assert!(worst <= 1, "{name}: PNG differs from the SVG by {worst}");
    // Anti-aliased: edges leave many intermediate shades.
    let shades: std::collections::BTreeSet<[u8; 3]> =
        png.chunks(4).map(|p| [p[0], p[1], p[2]]).collect();
    assert!(shades.len() > 100, "{name}: {} colours", shades.len());
}
