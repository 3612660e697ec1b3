//! Annotations: arrows, arrowheads, rectangles, polylines, dots (text in [`super::text`]).

use plotters::prelude::*;

use super::canvas::{px, px_i};
use super::chart::{rgb, Chart};
use super::text;
use crate::figure::Shape;

fn arrowhead_vertices(dir_px: (f64, f64), size: f64) -> Vec<(i32, i32)> {
    let n = (dir_px.0 * dir_px.0 + dir_px.1 * dir_px.1)
        .sqrt()
        .max(1e-300);
    let (ux, uy) = (dir_px.0 / n, dir_px.1 / n);
    let (nx, ny) = (-uy, ux);
    let back = (-size * ux, -size * uy);
    let half = 0.45 * size;
    vec![
        (0, 0),
        (
            (back.0 + half * nx).round() as i32,
            (back.1 + half * ny).round() as i32,
        ),
        ((0.7 * back.0).round() as i32, (0.7 * back.1).round() as i32),
        (
            (back.0 - half * nx).round() as i32,
            (back.1 - half * ny).round() as i32,
        ),
    ]
}

/// Draws one annotation; `px_per_unit` converts data directions to pixel directions.
pub(super) fn draw_shape<'a, DB: DrawingBackend + 'a>(
    chart: &mut Chart<'a, DB>,
    shape: &Shape,
    px_per_unit: (f64, f64),
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    // Data direction to pixel direction (pixel y grows downwards).
    let to_px = |d: (f64, f64)| (d.0 * px_per_unit.0, -d.1 * px_per_unit.1);
    match shape {
        Shape::Arrow {
            from,
            to,
            colour,
            width_px,
        } => {
            let c = rgb(*colour);
            chart.draw_series(std::iter::once(PathElement::new(
                vec![*from, *to],
                c.stroke_width(px(*width_px)),
            )))?;
            let dir = to_px((to.0 - from.0, to.1 - from.1));
            let size = f64::from(px(10 + 2 * *width_px));
            chart.draw_series(std::iter::once(
                EmptyElement::at(*to) + Polygon::new(arrowhead_vertices(dir, size), c.filled()),
            ))?;
        }
        Shape::Arrowhead {
            at,
            direction,
            colour,
            size_px,
        } => {
            let dir = to_px(*direction);
            chart.draw_series(std::iter::once(
                EmptyElement::at(*at)
                    + Polygon::new(
                        arrowhead_vertices(dir, f64::from(px(*size_px))),
                        rgb(*colour).filled(),
                    ),
            ))?;
        }
        Shape::Text {
            text,
            at,
            offset_px,
            anchor,
            size_px,
            colour,
        } => text::draw_text(chart, text, *at, *offset_px, *anchor, *size_px, *colour)?,
        Shape::Rectangle {
            corner_a,
            corner_b,
            fill,
            outline,
        } => {
            if let Some(f) = fill {
                chart.draw_series(std::iter::once(Rectangle::new(
                    [*corner_a, *corner_b],
                    rgb(*f).filled(),
                )))?;
            }
            chart.draw_series(std::iter::once(Rectangle::new(
                [*corner_a, *corner_b],
                rgb(*outline).stroke_width(px(2)),
            )))?;
        }
        Shape::Polyline {
            points,
            colour,
            dash,
            width_px,
        } => {
            let line = rgb(*colour).stroke_width(px(*width_px));
            match dash.pattern_px() {
                None => {
                    chart.draw_series(LineSeries::new(points.clone(), line))?;
                }
                Some((on, off)) => {
                    chart.draw_series(DashedLineSeries::new(
                        points.clone(),
                        px_i(on as i32),
                        px_i(off as i32),
                        line,
                    ))?;
                }
            }
        }
        // Drawn by the panel, which owns the layout (labels last, placed around the rest).
        Shape::Inset { .. } | Shape::Label { .. } | Shape::HeatMap(_) => {}
        Shape::Dot {
            at,
            radius_px,
            colour,
            filled,
        } => {
            let c = rgb(*colour);
            let st = if *filled {
                c.filled()
            } else {
                c.stroke_width(px(2))
            };
            chart.draw_series(std::iter::once(Circle::new(
                *at,
                px_i(*radius_px as i32),
                st,
            )))?;
        }
    }
    Ok(())
}
