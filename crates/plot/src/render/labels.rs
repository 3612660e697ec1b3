//! Placement of [`Shape::Label`]s: each label goes to the first of a set of candidate
//! positions around its point, nearest first, where its box collides with nothing already
//! on the plot (curve segments, markers, annotation shapes, text, the legend box, other
//! labels) and stays inside the plotting area; a label placed away from its point gets a
//! thin leader line back to it.

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::canvas::{px, px_i, LABEL_FAMILY};
use super::chart::{rgb, Chart};
use super::glyphs::Font;
use crate::figure::{Anchor, Panel, Shape};
use crate::style::{self, GREY};

/// An axis-aligned box in backend units, `(left, top, right, bottom)`.
pub(super) type BoxPx = (f64, f64, f64, f64);

/// Gap kept around a label's box \[nominal px\].
const CLEARANCE_PX: f64 = 3.0;

fn overlaps(a: BoxPx, b: BoxPx) -> bool {
    a.0 < b.2 && b.0 < a.2 && a.1 < b.3 && b.1 < a.3
}

/// Whether segment `p`-`q` meets box `b` (Liang-Barsky clipping).
fn segment_hits(p: (f64, f64), q: (f64, f64), b: BoxPx) -> bool {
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

/// What a label must not touch, in backend units.
#[derive(Debug, Default)]
pub(super) struct Obstacles {
    segments: Vec<((f64, f64), (f64, f64))>,
    boxes: Vec<BoxPx>,
}

impl Obstacles {
    fn hit(&self, b: BoxPx) -> bool {
        self.boxes.iter().any(|o| overlaps(*o, b))
            || self.segments.iter().any(|(p, q)| segment_hits(*p, *q, b))
    }
}

/// Box of `text` at `size_px` whose left edge is at `x` and vertical centre at `y`.
fn text_box(font: &Font, text: &str, size_px: u32, x: f64, y: f64) -> BoxPx {
    let size = f64::from(px(size_px));
    let w = font.layout(text).1 * size;
    let h = (font.ascender_em() + font.descender_em()) * size;
    (x, y - 0.5 * h, x + w, y + 0.5 * h)
}

/// The obstacles of a panel's series and shapes (labels excluded: they are placed in
/// order, each becoming an obstacle for the next), plus the legend box `legend`.
pub(super) fn obstacles<'a, DB: DrawingBackend + 'a>(
    chart: &Chart<'a, DB>,
    panel: &Panel,
    font: &Font,
    legend: Option<BoxPx>,
) -> Obstacles {
    let at = |p: (f64, f64)| {
        let (x, y) = chart.backend_coord(&p);
        (f64::from(x), f64::from(y))
    };
    let mut o = Obstacles::default();
    let marker_r = f64::from(px_i(style::MARKER_PX as i32)) * 1.3;
    for s in &panel.series {
        let pts: Vec<(f64, f64)> = s
            .x_data
            .iter()
            .zip(&s.y_data)
            .map(|(x, y)| at((*x, *y)))
            .collect();
        if s.style.dash.is_some() {
            o.segments.extend(pts.windows(2).map(|w| (w[0], w[1])));
        }
        if s.style.marker.is_some() {
            o.boxes.extend(pts.iter().map(|p| {
                (
                    p.0 - marker_r,
                    p.1 - marker_r,
                    p.0 + marker_r,
                    p.1 + marker_r,
                )
            }));
        }
    }
    for shape in &panel.shapes {
        match shape {
            Shape::Arrow { from, to, .. } => o.segments.push((at(*from), at(*to))),
            Shape::Polyline { points, .. } => {
                let pts: Vec<_> = points.iter().map(|p| at(*p)).collect();
                o.segments.extend(pts.windows(2).map(|w| (w[0], w[1])));
            }
            Shape::Arrowhead { at: p, size_px, .. } => {
                let (c, r) = (at(*p), f64::from(px(*size_px)));
                o.boxes.push((c.0 - r, c.1 - r, c.0 + r, c.1 + r));
            }
            Shape::Dot {
                at: p, radius_px, ..
            } => {
                let (c, r) = (at(*p), f64::from(px(*radius_px)));
                o.boxes.push((c.0 - r, c.1 - r, c.0 + r, c.1 + r));
            }
            Shape::Rectangle {
                corner_a, corner_b, ..
            }
            | Shape::Inset {
                corner_a, corner_b, ..
            } => {
                let (a, b) = (at(*corner_a), at(*corner_b));
                o.boxes
                    .push((a.0.min(b.0), a.1.min(b.1), a.0.max(b.0), a.1.max(b.1)));
            }
            Shape::Text {
                text,
                at: p,
                offset_px,
                anchor,
                size_px,
                ..
            } => {
                let c = at(*p);
                let (x, y) = (
                    c.0 + f64::from(px_i(offset_px.0)),
                    c.1 + f64::from(px_i(offset_px.1)),
                );
                let b = text_box(font, text, *size_px, 0.0, y);
                let w = b.2 - b.0;
                let left = match anchor {
                    Anchor::Left => x,
                    Anchor::Centre => x - 0.5 * w,
                    Anchor::Right => x - w,
                };
                o.boxes.push((left, b.1, left + w, b.3));
            }
            // The colour map is the ground labels sit on, not an obstacle.
            Shape::Label { .. } | Shape::HeatMap(_) => {}
        }
    }
    o.boxes.extend(legend);
    o
}

/// Candidate boxes for a label of width `w`, height `h` about point `c`: rings of growing
/// distance, eight directions each, the box touching the candidate point with the side or
/// corner facing `c`.
fn candidates(c: (f64, f64), w: f64, h: f64) -> Vec<BoxPx> {
    let mut out = Vec::new();
    for d in [14.0, 24.0, 40.0, 65.0, 100.0, 150.0, 210.0, 290.0] {
        let d = f64::from(px(1)) * d;
        for (ux, uy) in [
            (1.0, 0.0),
            (1.0, -1.0),
            (0.0, -1.0),
            (-1.0, -1.0),
            (-1.0, 0.0),
            (-1.0, 1.0),
            (0.0, 1.0),
            (1.0, 1.0),
        ] {
            let (px_, py_) = (c.0 + ux * d, c.1 + uy * d);
            let left = match ux {
                u if u > 0.0 => px_,
                u if u < 0.0 => px_ - w,
                _ => px_ - 0.5 * w,
            };
            let top = match uy {
                u if u > 0.0 => py_,
                u if u < 0.0 => py_ - h,
                _ => py_ - 0.5 * h,
            };
            out.push((left, top, left + w, top + h));
        }
    }
    out
}

/// Places and draws the panel's labels in order; `plot` is the plotting area's box.
pub(super) fn draw_labels<'a, DB: DrawingBackend + 'a>(
    chart: &mut Chart<'a, DB>,
    panel: &Panel,
    font: &Font,
    mut obstacles: Obstacles,
    plot: BoxPx,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let gap = f64::from(px(1)) * CLEARANCE_PX;
    for shape in &panel.shapes {
        let Shape::Label {
            text,
            at,
            size_px,
            colour,
        } = shape
        else {
            continue;
        };
        let (cx, cy) = chart.backend_coord(at);
        let c = (f64::from(cx), f64::from(cy));
        let b = text_box(font, text, *size_px, 0.0, 0.0);
        let (w, h) = (b.2 - b.0, b.3 - b.1);
        let grown = |b: BoxPx| (b.0 - gap, b.1 - gap, b.2 + gap, b.3 + gap);
        let inside = |b: BoxPx| b.0 >= plot.0 && b.1 >= plot.1 && b.2 <= plot.2 && b.3 <= plot.3;
        let all = candidates(c, w, h);
        let chosen = all
            .iter()
            .copied()
            .find(|b| inside(*b) && !obstacles.hit(grown(*b)))
            // Nowhere free: the first candidate inside the plot, else the first.
            .or_else(|| all.iter().copied().find(|b| inside(*b)))
            .unwrap_or(all[0]);
        let (bx, by) = (chosen.0, 0.5 * (chosen.1 + chosen.3));
        // A leader line from the point to the nearest point of a distant label's box.
        let near = (c.0.clamp(chosen.0, chosen.2), c.1.clamp(chosen.1, chosen.3));
        if (near.0 - c.0).hypot(near.1 - c.1) > f64::from(px(30)) {
            let line = rgb(GREY).stroke_width(px(1));
            let backend = chart.plotting_area().strip_coord_spec();
            let base = backend.get_base_pixel();
            backend.draw(&PathElement::new(
                vec![
                    (c.0 as i32 - base.0, c.1 as i32 - base.1),
                    (near.0 as i32 - base.0, near.1 as i32 - base.1),
                ],
                line,
            ))?;
            obstacles.segments.push((c, near));
        }
        let st = (LABEL_FAMILY, f64::from(px(*size_px)))
            .into_font()
            .color(&rgb(*colour))
            .pos(Pos::new(HPos::Left, VPos::Center));
        let area = chart.plotting_area().strip_coord_spec();
        let base = area.get_base_pixel();
        area.draw(&Text::new(
            text.clone(),
            (bx.round() as i32 - base.0, by.round() as i32 - base.1),
            st,
        ))?;
        obstacles.boxes.push(chosen);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn segments_and_boxes_meet_as_geometry_says() {
        let b = (0.0, 0.0, 10.0, 10.0);
        assert!(segment_hits((-5.0, 5.0), (15.0, 5.0), b), "crosses");
        assert!(segment_hits((2.0, 2.0), (3.0, 3.0), b), "inside");
        assert!(!segment_hits((-5.0, -1.0), (15.0, -1.0), b), "passes above");
        assert!(!segment_hits((11.0, -5.0), (20.0, 5.0), b), "beside");
        assert!(segment_hits((-5.0, 5.0), (5.0, -5.0), b), "cuts a corner");
        assert!(
            !segment_hits((-5.0, 4.0), (4.0, -5.0), b),
            "misses the corner"
        );
        assert!(overlaps(b, (9.0, 9.0, 12.0, 12.0)));
        assert!(!overlaps(b, (10.5, 0.0, 12.0, 12.0)));
    }
}
