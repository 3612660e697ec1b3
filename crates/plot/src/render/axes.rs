//! Axis ranges, tick labels, logarithmic axes and the grid of a panel.

use plotters::prelude::*;

use super::canvas::px;
use super::chart::{rgb, Chart};
use super::text::font;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::figure::{Panel, SecondaryScale, Shape};
use crate::style;

/// The panel's axis ranges: fixed ones as given, free ones fitted to its series and
/// shapes, logarithmic ones (already in log space) widened to whole decades.
pub(super) fn data_ranges(panel: &Panel) -> ((f64, f64), (f64, f64)) {
    let pts = panel_points(panel);
    let mut xr = panel
        .x_axis
        .range
        .unwrap_or_else(|| fit(pts.iter().map(|p| p.0)));
    let mut yr = panel
        .y_axis
        .range
        .unwrap_or_else(|| fit(pts.iter().map(|p| p.1)));
    // Logarithmic axes span whole decades (in log space, after `log_space`).
    if panel.x_axis.log10 {
        xr = (xr.0.floor(), xr.1.ceil().max(xr.0.floor() + 1.0));
    }
    if panel.y_axis.log10 {
        yr = (yr.0.floor(), yr.1.ceil().max(yr.0.floor() + 1.0));
    }
    (xr, yr)
}

/// All data-space points of a panel, for fitting ranges.
pub(super) fn panel_points(panel: &Panel) -> Vec<(f64, f64)> {
    let mut pts: Vec<(f64, f64)> = Vec::new();
    for s in &panel.series {
        pts.extend(s.x_data.iter().copied().zip(s.y_data.iter().copied()));
    }
    for shape in &panel.shapes {
        match shape {
            Shape::Arrow { from, to, .. } => pts.extend([*from, *to]),
            Shape::Arrowhead { at, .. }
            | Shape::Text { at, .. }
            | Shape::Label { at, .. }
            | Shape::Dot { at, .. } => pts.push(*at),
            Shape::Rectangle {
                corner_a, corner_b, ..
            }
            | Shape::Inset {
                corner_a, corner_b, ..
            } => pts.extend([*corner_a, *corner_b]),
            Shape::Polyline { points, .. } => pts.extend(points.iter().copied()),
            Shape::HeatMap(h) => {
                if let (Some(x0), Some(x1), Some(y0), Some(y1)) = (
                    h.x_edges.first(),
                    h.x_edges.last(),
                    h.y_edges.first(),
                    h.y_edges.last(),
                ) {
                    pts.extend([(*x0, *y0), (*x1, *y1)]);
                }
            }
        }
    }
    pts
}

pub(super) fn fit(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !(lo.is_finite() && hi.is_finite()) {
        return (0.0, 1.0);
    }
    let span = hi - lo;
    if span <= 1e-12 * lo.abs().max(hi.abs()).max(1e-300) {
        let d = 0.1 * lo.abs().max(1.0);
        return (lo - d, hi + d);
    }
    (lo - 0.05 * span, hi + 0.05 * span)
}

/// Decimals for tick labels over a span of `span` data units.
pub(super) fn decimals(span: f64) -> usize {
    let step = span / 8.0;
    (-(step.log10().floor())).clamp(0.0, 6.0) as usize
}

pub(super) fn tick_label(v: f64, decimals: usize, span: f64) -> String {
    let v = if v.abs() < 1e-9 * span { 0.0 } else { v };
    format!("{v:.decimals$}")
}

/// Tick label of a logarithmic axis at `v = log10(value)`: 1, 10, 100, 1000, else 10ⁿ;
/// off-decade ticks as three significant digits.
pub(super) fn log_tick_label(v: f64) -> String {
    let k = v.round();
    if (v - k).abs() > 1e-6 {
        return format!("{:.3}", 10f64.powf(v));
    }
    let k = k as i32;
    if (0..=3).contains(&k) {
        return format!("{}", 10i32.pow(k as u32));
    }
    const SUP: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    let mut s = String::from("10");
    if k < 0 {
        s.push('⁻');
    }
    for d in k.unsigned_abs().to_string().chars() {
        s.push(SUP[d.to_digit(10).unwrap_or(0) as usize]);
    }
    s
}

/// The panel with every coordinate on a logarithmic axis replaced by its `log10`.
pub(super) fn log_space(panel: &Panel) -> Panel {
    let (lx, ly) = (panel.x_axis.log10, panel.y_axis.log10);
    let fx = |v: f64| if lx { v.log10() } else { v };
    let fy = |v: f64| if ly { v.log10() } else { v };
    let p = |(x, y): (f64, f64)| (fx(x), fy(y));
    let mut out = panel.clone();
    for s in &mut out.series {
        s.x_data.iter_mut().for_each(|v| *v = fx(*v));
        s.y_data.iter_mut().for_each(|v| *v = fy(*v));
    }
    out.x_axis.range = panel.x_axis.range.map(|(a, b)| (fx(a), fx(b)));
    out.y_axis.range = panel.y_axis.range.map(|(a, b)| (fy(a), fy(b)));
    for shape in &mut out.shapes {
        match shape {
            Shape::Arrow { from, to, .. } => {
                *from = p(*from);
                *to = p(*to);
            }
            Shape::Arrowhead { at, .. }
            | Shape::Text { at, .. }
            | Shape::Label { at, .. }
            | Shape::Dot { at, .. } => *at = p(*at),
            Shape::Rectangle {
                corner_a, corner_b, ..
            }
            | Shape::Inset {
                corner_a, corner_b, ..
            } => {
                *corner_a = p(*corner_a);
                *corner_b = p(*corner_b);
            }
            Shape::Polyline { points, .. } => points.iter_mut().for_each(|q| *q = p(*q)),
            Shape::HeatMap(h) => {
                h.x_edges.iter_mut().for_each(|v| *v = fx(*v));
                h.y_edges.iter_mut().for_each(|v| *v = fy(*v));
            }
        }
    }
    out
}

/// Draws the grid, ticks and axis titles of a panel over the ranges `xr`, `yr` (in log
/// space for logarithmic axes); nothing for a panel with both axes hidden. `titles` says
/// whether the x and y axis titles are drawn here (not where the figure shares them).
pub(super) fn draw_mesh<'a, DB: DrawingBackend + 'a>(
    chart: &mut Chart<'a, DB>,
    panel: &Panel,
    xr: (f64, f64),
    yr: (f64, f64),
    titles: (bool, bool),
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    if panel.x_axis.visible || panel.y_axis.visible {
        let (xs, ys) = (xr.1 - xr.0, yr.1 - yr.0);
        let (xd, yd) = (decimals(xs), decimals(ys));
        let (xlog, ylog) = (panel.x_axis.log10, panel.y_axis.log10);
        let xf = move |v: &f64| {
            if xlog {
                log_tick_label(*v)
            } else {
                tick_label(*v, xd, xs)
            }
        };
        let yf = move |v: &f64| {
            if ylog {
                log_tick_label(*v)
            } else {
                tick_label(*v, yd, ys)
            }
        };
        // One label per decade on logarithmic axes (at most 12).
        let labels = |log: bool, span: f64| {
            if log {
                (span.round() as usize + 1).clamp(2, 12)
            } else {
                8
            }
        };
        let (xn, yn) = (labels(xlog, xs), labels(ylog, ys));
        let mut mesh = chart.configure_mesh();
        if titles.0 {
            mesh.x_desc(panel.x_axis.label.as_str());
        }
        if titles.1 {
            mesh.y_desc(panel.y_axis.label.as_str());
        }
        mesh.axis_desc_style(font(style::AXIS_TITLE_PX))
            .label_style(font(style::TICK_PX))
            .x_labels(xn)
            .y_labels(yn)
            .x_label_formatter(&xf)
            .y_label_formatter(&yf)
            .bold_line_style(rgb(style::LIGHT_GREY).stroke_width(px(1)))
            .light_line_style(TRANSPARENT)
            .axis_style(BLACK.stroke_width(px(1)))
            .set_all_tick_mark_size(px(5));
        if !panel.x_axis.visible {
            mesh.disable_x_axis().disable_x_mesh();
        }
        if !panel.y_axis.visible {
            mesh.disable_y_axis().disable_y_mesh();
        }
        mesh.draw()?;
    }

    Ok(())
}

/// A tick step of about `span / 6` from the series 1, 2, 5 x 10ⁿ.
pub(super) fn nice_step(span: f64) -> f64 {
    let raw = (span / 6.0).max(1e-300);
    let p = 10f64.powf(raw.log10().floor());
    let m = raw / p;
    let k = if m < 1.5 {
        1.0
    } else if m < 3.5 {
        2.0
    } else if m < 7.5 {
        5.0
    } else {
        10.0
    };
    k * p
}

/// Draws the secondary scale of the x axis along the top of the plot: spine, ticks,
/// labels (value x `factor`) and title, in the label area above the plot.
pub(super) fn draw_secondary_x<'a, DB: DrawingBackend + 'a>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    chart: &Chart<'a, DB>,
    sec: &SecondaryScale,
    xr: (f64, f64),
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let base = area.get_base_pixel();
    let plot = chart.plotting_area();
    let (pb, (pw, _)) = (plot.get_base_pixel(), plot.dim_in_pixel());
    let (left, top) = (pb.0 - base.0, pb.1 - base.1);
    let width = pw as i32;
    let to_x = |v: f64| left + ((v - xr.0) / (xr.1 - xr.0) * f64::from(width)).round() as i32;
    let black = BLACK.stroke_width(px(1));
    area.draw(&PathElement::new(
        vec![(left, top), (left + width, top)],
        black,
    ))?;
    let (s0, s1) = (xr.0 * sec.factor, xr.1 * sec.factor);
    let (s0, s1) = (s0.min(s1), s0.max(s1));
    let step = nice_step(s1 - s0);
    let d = decimals(6.0 * step);
    let tick_len = px(5) as i32;
    let label_style = font(style::TICK_PX).pos(Pos::new(HPos::Center, VPos::Bottom));
    let mut k = (s0 / step).ceil();
    while k * step <= s1 + 1e-9 * step {
        let v = k * step;
        let x = to_x(v / sec.factor);
        area.draw(&PathElement::new(
            vec![(x, top), (x, top - tick_len)],
            black,
        ))?;
        area.draw(&Text::new(
            tick_label(v, d, s1 - s0),
            (x, top - tick_len - px(3) as i32),
            label_style.clone(),
        ))?;
        k += 1.0;
    }
    let title_style = font(style::AXIS_TITLE_PX).pos(Pos::new(HPos::Center, VPos::Bottom));
    let title_y = top - tick_len - px(3 + style::TICK_PX + 8) as i32;
    area.draw(&Text::new(
        sec.label.clone(),
        (left + width / 2, title_y),
        title_style,
    ))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tick_decimals_follow_the_span() {
        assert_eq!(decimals(1000.0), 0);
        assert_eq!(decimals(0.2), 2);
        assert_eq!(decimals(10.0), 0);
        assert_eq!(decimals(0.02), 3);
        assert_eq!(tick_label(-1e-17, 2, 1.0), "0.00");
    }

    #[test]
    fn log_ticks_are_decades() {
        assert_eq!(log_tick_label(0.0), "1");
        assert_eq!(log_tick_label(2.0), "100");
        assert_eq!(log_tick_label(-10.0), "10⁻¹⁰");
        assert_eq!(log_tick_label(5.0), "10⁵");
        assert_eq!(log_tick_label(0.5), "3.162");
    }
}
