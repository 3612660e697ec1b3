//! Series (lines, dashed lines, markers) and the marker shapes.

use plotters::prelude::*;

use super::canvas::{px, px_i};
use super::chart::{rgb, Chart};
use crate::figure::Series;
use crate::style::{self, Dash, Marker};

/// Draws one series: its markers, then its line.
pub(super) fn draw_series<'a, DB: DrawingBackend + 'a>(
    chart: &mut Chart<'a, DB>,
    s: &Series,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let st = s.style;
    let colour = rgb(st.colour);
    let pts: Vec<(f64, f64)> = s
        .x_data
        .iter()
        .copied()
        .zip(s.y_data.iter().copied())
        .collect();
    if let Some(marker) = st.marker {
        let (fill, outline) = marker_paths(marker, px_i(style::MARKER_PX as i32));
        let fill_style = match marker {
            Marker::HollowCircle => WHITE.filled(),
            _ => colour.filled(),
        };
        chart.draw_series(
            pts.iter()
                .map(|&p| EmptyElement::at(p) + Polygon::new(fill.clone(), fill_style)),
        )?;
        chart.draw_series(pts.iter().map(|&p| {
            EmptyElement::at(p) + PathElement::new(outline.clone(), colour.stroke_width(px(2)))
        }))?;
    }
    let line = colour.stroke_width(px(st.width_px));
    match st.dash {
        Some(Dash::Solid) => {
            chart.draw_series(LineSeries::new(pts, line))?;
        }
        Some(dash) => {
            let (on, off) = dash.pattern_px().unwrap_or((10, 0));
            chart.draw_series(DashedLineSeries::new(
                pts,
                px_i(on as i32),
                px_i(off as i32),
                line,
            ))?;
        }
        None => {}
    }
    Ok(())
}

/// Pixel offsets of a path.
type PixelPath = Vec<(i32, i32)>;

/// Filled polygon and closed outline of a marker, in backend-unit offsets.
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
        Marker::Circle | Marker::HollowCircle => polar(32, rf, 0.0),
        Marker::Triangle => polar(3, rf * 1.3, std::f64::consts::FRAC_PI_2),
        Marker::Square => polar(4, rf * 1.2, std::f64::consts::FRAC_PI_4),
        Marker::Diamond => polar(4, rf * 1.3, 0.0),
    };
    let mut outline = v.clone();
    outline.push(v[0]);
    (v, outline)
}
