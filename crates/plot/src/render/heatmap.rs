//! Colour maps ([`HeatMap`]): the cells, drawn under the series, and the colour bar in a
//! strip of its own right of the plot.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters_backend::FontTransform;

use super::axes::{decimals, log_tick_label, nice_step, tick_label};
use super::canvas::{px, px_i};
use super::chart::{rgb, Chart};
use super::glyphs::Font;
use super::text::font;
use crate::figure::{HeatMap, Panel, Shape};
use crate::style::{self, viridis};

/// The first colour map of a panel (the one its colour bar shows).
pub(super) fn heat_map(panel: &Panel) -> Option<&HeatMap> {
    panel.shapes.iter().find_map(|s| match s {
        Shape::HeatMap(h) => Some(h.as_ref()),
        _ => None,
    })
}

/// Gap between the plot and the bar, and the bar's width \[nominal px\].
const BAR_GAP_PX: u32 = 16;
const BAR_WIDTH_PX: u32 = 20;
/// Tick length, gap before the tick labels, gap before the title \[nominal px\].
const TICK_PX: u32 = 5;
const LABEL_GAP_PX: u32 = 4;
const TITLE_GAP_PX: u32 = 10;

/// How far each filled rectangle reaches into its neighbour \[backend units, 0.5 px\]:
/// anti-aliased edges of abutting rectangles would let the ground show through.
const SEAM: i32 = 5;

/// The colour bar's ticks: `(position 0..=1 on the bar, label)`.
fn ticks(h: &HeatMap) -> Vec<(f64, String)> {
    let (lo, hi) = if h.log10 {
        (h.range.0.log10(), h.range.1.log10())
    } else {
        h.range
    };
    let span = hi - lo;
    let step = if h.log10 {
        // Whole decades, at most eight labels.
        (span / 8.0).ceil().max(1.0)
    } else {
        nice_step(span)
    };
    let d = decimals(6.0 * step);
    let mut out = Vec::new();
    let mut k = (lo / step - 1e-9).ceil();
    while k * step <= hi + 1e-9 * step {
        let v = k * step;
        let label = if h.log10 {
            log_tick_label(v)
        } else {
            tick_label(v, d, span)
        };
        out.push(((v - lo) / span, label));
        k += 1.0;
    }
    out
}

/// Width of the strip right of the plot that holds the colour bar, its tick labels and
/// its title \[backend units\].
pub(super) fn bar_strip(h: &HeatMap, metrics: &Font) -> u32 {
    let labels = ticks(h)
        .iter()
        .map(|(_, l)| metrics.layout(l).1 * f64::from(style::TICK_PX))
        .fold(0.0f64, f64::max);
    let title = 1.2 * f64::from(style::AXIS_TITLE_PX);
    let total = f64::from(BAR_GAP_PX + BAR_WIDTH_PX + TICK_PX + LABEL_GAP_PX + TITLE_GAP_PX)
        + labels
        + title
        + 4.0;
    px(total.ceil() as u32)
}

/// Draws the cells of `h` on the chart, clipped to the plot; vertically adjacent cells of
/// one colour are drawn as one rectangle, and every rectangle reaches [`SEAM`] into its
/// neighbours so that no seam of background shows between cells.
pub(super) fn draw_cells<'a, DB: DrawingBackend + 'a>(
    chart: &Chart<'a, DB>,
    h: &HeatMap,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let plot = chart.plotting_area().strip_coord_spec();
    let (base, (pw, ph)) = (plot.get_base_pixel(), plot.dim_in_pixel());
    let at = |x: f64, y: f64| {
        let p = chart.backend_coord(&(x, y));
        (
            (p.0 - base.0).clamp(0, pw as i32),
            (p.1 - base.1).clamp(0, ph as i32),
        )
    };
    for (i, column) in h.values.iter().enumerate() {
        let (Some(&x0), Some(&x1)) = (h.x_edges.get(i), h.x_edges.get(i + 1)) else {
            continue;
        };
        let mut j = 0;
        while j < column.len() {
            let Some(t) = h.scale_position(column[j]) else {
                j += 1;
                continue;
            };
            let colour = viridis(t);
            let mut end = j + 1;
            while end < column.len() && h.scale_position(column[end]).map(viridis) == Some(colour) {
                end += 1;
            }
            let (Some(&y0), Some(&y1)) = (h.y_edges.get(j), h.y_edges.get(end)) else {
                break;
            };
            let (a, b) = (at(x0, y1), at(x1, y0));
            if b.0 > a.0 && b.1 > a.1 {
                plot.draw(&Rectangle::new(
                    [a, (b.0 + SEAM, b.1 + SEAM)],
                    rgb(colour).filled(),
                ))?;
            }
            j = end;
        }
    }
    Ok(())
}

/// Draws the colour bar of `h` in `area` right of the plot whose corners (backend units,
/// absolute) are `plot`: the scale from low (bottom) to high, its frame, ticks, labels and
/// the title, read upwards.
pub(super) fn draw_colour_bar<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    plot: (i32, i32, i32, i32),
    h: &HeatMap,
    metrics: &Font,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let base = area.get_base_pixel();
    let (left, top, bottom) = (
        plot.2 - base.0 + px_i(BAR_GAP_PX as i32),
        plot.1 - base.1,
        plot.3 - base.1,
    );
    let right = left + px_i(BAR_WIDTH_PX as i32);
    let height = f64::from(bottom - top);
    let y_of = |t: f64| bottom - (t * height).round() as i32;
    const SLICES: usize = 128;
    for k in 0..SLICES {
        let (t0, t1) = (k as f64 / SLICES as f64, (k + 1) as f64 / SLICES as f64);
        let colour = viridis(0.5 * (t0 + t1));
        area.draw(&Rectangle::new(
            [(left, y_of(t1)), (right, (y_of(t0) + SEAM).min(bottom))],
            rgb(colour).filled(),
        ))?;
    }
    let black = BLACK.stroke_width(px(1));
    area.draw(&Rectangle::new([(left, top), (right, bottom)], black))?;
    let label_style = font(style::TICK_PX).pos(Pos::new(HPos::Left, VPos::Center));
    let label_x = right + px_i((TICK_PX + LABEL_GAP_PX) as i32);
    let mut widest = 0.0f64;
    for (t, label) in ticks(h) {
        let y = y_of(t);
        area.draw(&PathElement::new(
            vec![(right, y), (right + px_i(TICK_PX as i32), y)],
            black,
        ))?;
        widest = widest.max(metrics.layout(&label).1 * f64::from(px(style::TICK_PX)));
        area.draw(&Text::new(label, (label_x, y), label_style.clone()))?;
    }
    let title_style = font(style::AXIS_TITLE_PX)
        .transform(FontTransform::Rotate270)
        .pos(Pos::new(HPos::Center, VPos::Top));
    let title_x = label_x + widest.ceil() as i32 + px_i(TITLE_GAP_PX as i32);
    area.draw(&Text::new(
        h.colour_bar.clone(),
        (title_x, (top + bottom) / 2),
        title_style,
    ))?;
    Ok(())
}
