//! The legend of a panel: one row per labelled series (its line pattern over 36 px with
//! its marker in the middle, then the label; a labelled series with neither line nor
//! marker is a line of note text across the box), in a white box at a corner of the plot,
//! measured with the embedded font's advance widths so the box holds its text.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::canvas::{px, px_i};
use super::chart::rgb;
use super::glyphs::Font;
use super::series::marker_paths;
use super::text::font;
use crate::figure::{LegendPosition, Series};
use crate::style::{self, Marker};

/// Length of a legend glyph \[nominal px\].
const GLYPH_PX: i32 = 36;
/// Inner margin of the box and gap between glyph and text \[nominal px\].
const PAD_PX: i32 = 8;

/// Width and height of the legend box of `series` in backend units, `None` if no series
/// has a label.
pub(super) fn legend_size(series: &[Series], font_metrics: &Font) -> Option<(i32, i32)> {
    let rows: Vec<(&str, &Series)> = series
        .iter()
        .filter_map(|s| s.label.as_deref().map(|l| (l, s)))
        .collect();
    if rows.is_empty() {
        return None;
    }
    let size = f64::from(px(style::LEGEND_PX));
    let row_h = (1.35 * size).round() as i32;
    let (pad, glyph) = (px_i(PAD_PX), px_i(GLYPH_PX));
    let w = rows
        .iter()
        .map(|(l, s)| {
            let text = (font_metrics.layout(l).1 * size).ceil() as i32;
            if is_note(s) {
                pad + text + pad
            } else {
                pad + glyph + pad + text + pad
            }
        })
        .max()
        .unwrap_or(0);
    Some((w, pad + row_h * rows.len() as i32 + pad))
}

/// A labelled series with neither line nor marker: a line of note text.
fn is_note(s: &Series) -> bool {
    s.style.dash.is_none() && s.style.marker.is_none()
}

/// Draws the legend of `series` on the plotting area `area` (backend units) at the corner
/// `position`, `inset` (backend units) from it; nothing if no series has a label or the
/// position is [`LegendPosition::None`] ([`LegendPosition::Below`] is drawn upper left:
/// the panel hands it the strip under the plot).
pub(super) fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    series: &[Series],
    position: LegendPosition,
    font_metrics: &Font,
    inset: i32,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let rows: Vec<(&str, &Series)> = series
        .iter()
        .filter_map(|s| s.label.as_deref().map(|l| (l, s)))
        .collect();
    if position == LegendPosition::None {
        return Ok(());
    }
    let Some((w, h)) = legend_size(series, font_metrics) else {
        return Ok(());
    };
    let size = f64::from(px(style::LEGEND_PX));
    let row_h = (1.35 * size).round() as i32;
    let (pad, glyph) = (px_i(PAD_PX), px_i(GLYPH_PX));
    let (aw, ah) = area.dim_in_pixel();
    let (aw, ah) = (aw as i32, ah as i32);
    let x0 = match position {
        LegendPosition::UpperRight | LegendPosition::LowerRight => aw - inset - w,
        _ => inset,
    };
    let y0 = match position {
        LegendPosition::LowerLeft | LegendPosition::LowerRight => ah - inset - h,
        _ => inset,
    };
    area.draw(&Rectangle::new(
        [(x0, y0), (x0 + w, y0 + h)],
        WHITE.mix(0.92).filled(),
    ))?;
    area.draw(&Rectangle::new(
        [(x0, y0), (x0 + w, y0 + h)],
        rgb(style::GREY).stroke_width(px(1)),
    ))?;
    for (i, (label, s)) in rows.iter().enumerate() {
        let yc = y0 + pad + row_h * i as i32 + row_h / 2;
        let gx = x0 + pad;
        let st = s.style;
        let colour = rgb(st.colour);
        if let Some(dash) = st.dash {
            let line = colour.stroke_width(px(st.width_px));
            let spans: Vec<(i32, i32)> = match dash.pattern_px() {
                None => vec![(0, glyph)],
                Some((on, off)) => {
                    let (on, off) = (px_i(on as i32), px_i(off as i32));
                    let mut v = Vec::new();
                    let mut a = 0;
                    while a < glyph {
                        v.push((a, (a + on).min(glyph)));
                        a += on + off;
                    }
                    v
                }
            };
            for (a, b) in spans {
                area.draw(&PathElement::new(vec![(gx + a, yc), (gx + b, yc)], line))?;
            }
        }
        if let Some(m) = st.marker {
            let (fill, outline) = marker_paths(m, px_i(style::MARKER_PX as i32));
            let c = (gx + glyph / 2, yc);
            let fill_style = match m {
                Marker::HollowCircle => WHITE.filled(),
                _ => colour.filled(),
            };
            area.draw(&(EmptyElement::at(c) + Polygon::new(fill, fill_style)))?;
            area.draw(
                &(EmptyElement::at(c) + PathElement::new(outline, colour.stroke_width(px(2)))),
            )?;
        }
        let text_style = font(style::LEGEND_PX).pos(Pos::new(HPos::Left, VPos::Center));
        let tx = if is_note(s) { gx } else { gx + glyph + pad };
        area.draw(&Text::new(label.to_string(), (tx, yc), text_style))?;
    }
    Ok(())
}
