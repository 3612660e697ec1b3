//! Series (lines, dashed lines, markers) and their legend glyphs.

use plotters::prelude::*;

use super::chart::{rgb, Chart};
use crate::figure::{Series, SeriesStyle};
use crate::style::{self, Dash, Marker};

/// The pieces of a legend glyph: 36 px of the series' line pattern with its marker in the
/// middle. Always five dash segments (unused ones transparent) so the glyph has one type.
#[derive(Clone)]
struct Glyph {
    segments: [(Vec<(i32, i32)>, ShapeStyle); 5],
    fill: (Vec<(i32, i32)>, ShapeStyle),
    outline: (Vec<(i32, i32)>, ShapeStyle),
}

fn glyph(st: SeriesStyle) -> Glyph {
    const LEN: i32 = 36;
    let mut spans: Vec<(i32, i32)> = Vec::new();
    match st.dash {
        Some(Dash::Solid) => spans.push((0, LEN)),
        Some(dash) => {
            let (on, off) = dash.pattern_px().unwrap_or((LEN as u32, 0));
            let mut s = 0;
            while s < LEN && spans.len() < 5 {
                spans.push((s, (s + on as i32).min(LEN)));
                s += (on + off) as i32;
            }
        }
        None => {}
    }
    let line = rgb(st.colour).stroke_width(st.width_px);
    let none = TRANSPARENT.stroke_width(0);
    let seg = |i: usize| match spans.get(i) {
        Some(&(a, b)) => (vec![(a, 0), (b, 0)], line),
        None => (vec![(0, 0), (0, 0)], none),
    };
    let (fill, outline) = match st.marker {
        Some(m) => {
            let (mut f, mut o) = marker_paths(m, style::MARKER_PX as i32);
            for p in f.iter_mut().chain(o.iter_mut()) {
                p.0 += LEN / 2;
            }
            let fs = match m {
                Marker::HollowCircle => WHITE.filled(),
                _ => rgb(st.colour).filled(),
            };
            ((f, fs), (o, rgb(st.colour).stroke_width(2)))
        }
        None => (
            (vec![(0, 0)], TRANSPARENT.filled()),
            (vec![(0, 0), (0, 0)], none),
        ),
    };
    Glyph {
        segments: [seg(0), seg(1), seg(2), seg(3), seg(4)],
        fill,
        outline,
    }
}

/// Builds the legend element of a [`Glyph`] at pixel `(x, y)`.
macro_rules! glyph_element {
    ($g:expr, $x:expr, $y:expr) => {{
        let g = $g.clone();
        let [s0, s1, s2, s3, s4] = g.segments;
        EmptyElement::at(($x, $y))
            + PathElement::new(s0.0, s0.1)
            + PathElement::new(s1.0, s1.1)
            + PathElement::new(s2.0, s2.1)
            + PathElement::new(s3.0, s3.1)
            + PathElement::new(s4.0, s4.1)
            + Polygon::new(g.fill.0, g.fill.1)
            + PathElement::new(g.outline.0, g.outline.1)
    }};
}

/// Draws one series; returns whether it went into the legend.
pub(super) fn draw_series<'a, DB: DrawingBackend + 'a>(
    chart: &mut Chart<'a, DB>,
    s: &Series,
) -> Result<bool, DrawingAreaErrorKind<DB::ErrorType>> {
    let st = s.style;
    let colour = rgb(st.colour);
    let pts: Vec<(f64, f64)> = s
        .x_data
        .iter()
        .copied()
        .zip(s.y_data.iter().copied())
        .collect();
    let g = glyph(st);
    let labelled = s.label.is_some() && (st.dash.is_some() || st.marker.is_some());
    // Markers first, labelled only when there is no line to carry the label.
    if let Some(marker) = st.marker {
        let (fill, outline) = marker_paths(marker, style::MARKER_PX as i32);
        let fill_style = match marker {
            Marker::HollowCircle => WHITE.filled(),
            _ => colour.filled(),
        };
        chart.draw_series(
            pts.iter()
                .map(|&p| EmptyElement::at(p) + Polygon::new(fill.clone(), fill_style)),
        )?;
        let anno = chart.draw_series(pts.iter().map(|&p| {
            EmptyElement::at(p) + PathElement::new(outline.clone(), colour.stroke_width(2))
        }))?;
        if st.dash.is_none() {
            if let Some(label) = &s.label {
                let g = g.clone();
                anno.label(label.as_str())
                    .legend(move |(x, y)| glyph_element!(g, x, y));
            }
        }
    }
    let line = colour.stroke_width(st.width_px);
    let anno = match st.dash {
        Some(Dash::Solid) => Some(chart.draw_series(LineSeries::new(pts, line))?),
        Some(dash) => {
            let (on, off) = dash.pattern_px().unwrap_or((10, 0));
            Some(chart.draw_series(DashedLineSeries::new(pts, on as i32, off as i32, line))?)
        }
        None => None,
    };
    if let (Some(anno), Some(label)) = (anno, &s.label) {
        anno.label(label.as_str())
            .legend(move |(x, y)| glyph_element!(g, x, y));
    }
    Ok(labelled)
}

/// Pixel offsets of a path.
type PixelPath = Vec<(i32, i32)>;

/// Filled polygon and closed outline of a marker, in pixel offsets.
pub(super) fn marker_paths(marker: Marker, r: i32) -> (PixelPath, PixelPath) {
    let polar = |n: usize, r: f64, phase: f64| -> Vec<(i32, i32)> {
        (0..n)
            .map(|k| {
                let a = phase + std::f64::consts::TAU * k as f64 / n as f64;
                ((r * a.cos()).round() as i32, (-r * a.sin()).round() as i32)
            })
            .collect()
    };
    let rf = r as f64;
    let v = match marker {
        Marker::Circle | Marker::HollowCircle => polar(16, rf, 0.0),
        Marker::Triangle => polar(3, rf * 1.3, std::f64::consts::FRAC_PI_2),
        Marker::Square => polar(4, rf * 1.2, std::f64::consts::FRAC_PI_4),
        Marker::Diamond => polar(4, rf * 1.3, 0.0),
    };
    let mut outline = v.clone();
    outline.push(v[0]);
    (v, outline)
}
