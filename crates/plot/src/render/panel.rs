//! Lays out a figure: its title, the grid of panels, and in each panel the axes, series,
//! shapes and legend.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters_backend::FontTransform;

use super::canvas::{px, px_i, SCALE};
use super::chart::rgb;
use super::glyphs::{self, Font};
use super::text::font;
use super::{axes, heatmap, labels, legend, series, shapes};
use crate::error::PlotError;
use crate::figure::{Figure, LegendPosition, Panel, Shape};
use crate::style;

/// A drawing error of `figure`.
pub(super) fn draw_error(figure: &Figure, e: impl std::fmt::Display) -> PlotError {
    PlotError::Draw {
        figure: figure.name.clone(),
        message: e.to_string(),
    }
}

/// Width of the strip holding a shared (rotated) y-axis title, and height of the strip
/// holding a shared x-axis title \[nominal px\].
const SHARED_TITLE_PX: u32 = 34;

/// Which axis titles the panels share: one x title under each row whose panels (two or
/// more, or a column of rows) all carry it, kept only under the lowest of consecutive rows
/// with the same title; one y title left of each column likewise, kept only at the left of
/// consecutive columns with the same title. A shared title is drawn once, centred on the
/// plots it serves; the panels then draw ticks only.
#[derive(Debug, Clone, PartialEq)]
struct SharedTitles {
    /// Per row: the title every panel of the row carries, if any.
    row_x: Vec<Option<String>>,
    /// Per row: whether the row holds the strip with its (shared) x title.
    row_strip: Vec<bool>,
    /// Per column: the title every panel of the column carries, if any.
    col_y: Vec<Option<String>>,
    /// Per column: whether the column holds the strip with its (shared) y title.
    col_strip: Vec<bool>,
}

fn shared_titles(figure: &Figure) -> SharedTitles {
    let (rows, cols) = figure.grid;
    let at = |r: usize, c: usize| figure.panels.get(r * cols + c);
    // The title all panels of a group share, when the group has more than one panel
    // in the figure's direction of sharing.
    let common = |group: Vec<Option<&Panel>>, x: bool| -> Option<String> {
        let mut label: Option<&str> = None;
        for p in group.into_iter().flatten() {
            let axis = if x { &p.x_axis } else { &p.y_axis };
            // A legend under the plot sits between the axis and a shared title: such a
            // panel keeps its own x title.
            let below = x && p.legend == LegendPosition::Below;
            if !axis.visible || axis.label.is_empty() || p.equal_aspect || below {
                return None;
            }
            match label {
                None => label = Some(&axis.label),
                Some(l) if l == axis.label => {}
                Some(_) => return None,
            }
        }
        label.map(str::to_string)
    };
    let grid_shares = rows * cols > 1 && figure.panels.len() > 1;
    let row_x: Vec<Option<String>> = (0..rows)
        .map(|r| {
            let group: Vec<_> = (0..cols).map(|c| at(r, c)).collect();
            if grid_shares {
                common(group, true)
            } else {
                None
            }
        })
        .collect();
    let col_y: Vec<Option<String>> = (0..cols)
        .map(|c| {
            let group: Vec<_> = (0..rows).map(|r| at(r, c)).collect();
            if grid_shares {
                common(group, false)
            } else {
                None
            }
        })
        .collect();
    // A row keeps its strip unless the row below shares the same title; a column keeps
    // its strip unless the column to its left shares the same title.
    let row_strip = (0..rows)
        .map(|r| row_x[r].is_some() && (r + 1 == rows || row_x[r + 1] != row_x[r]))
        .collect();
    let col_strip = (0..cols)
        .map(|c| col_y[c].is_some() && (c == 0 || col_y[c - 1] != col_y[c]))
        .collect();
    SharedTitles {
        row_x,
        row_strip,
        col_y,
        col_strip,
    }
}

/// Breakpoints of `n` cells over `total` units, cell `i` wider by `extra` where `with[i]`.
fn breakpoints(total: u32, with: &[bool], extra: u32) -> Vec<i32> {
    let n = with.len().max(1) as u32;
    let extras = with.iter().filter(|&&w| w).count() as u32 * extra;
    let base = total.saturating_sub(extras) / n;
    let mut at = 0i32;
    let mut out = Vec::new();
    for w in with.iter().take(with.len().saturating_sub(1)) {
        at += (base + if *w { extra } else { 0 }) as i32;
        out.push(at);
    }
    out
}

/// A plotting area's corners in backend units, `(left, top, right, bottom)`.
type PlotRect = (i32, i32, i32, i32);

/// Draws the figure's title and its panels on the grid, with the shared axis titles.
pub(super) fn draw_figure<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    figure: &Figure,
) -> Result<(), PlotError> {
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| draw_error(figure, e);
    let metrics = glyphs::font()?;
    root.fill(&WHITE).map_err(err)?;
    let body = if figure.title.is_empty() {
        root.clone()
    } else {
        let top = root.margin(px(8), 0, 0, 0);
        let size = fitted_size(metrics, &figure.title, style::TITLE_PX, figure.width_px);
        top.titled(&figure.title, font(size)).map_err(err)?
    };
    let shared = shared_titles(figure);
    let (rows, cols) = figure.grid;
    let (bw, bh) = body.dim_in_pixel();
    let strip = px(SHARED_TITLE_PX);
    let xs = breakpoints(bw, &shared.col_strip, strip);
    let ys = breakpoints(bh, &shared.row_strip, strip);
    let cells = body.split_by_breakpoints(xs, ys);
    let mut rects: Vec<Option<PlotRect>> = vec![None; rows * cols];
    // Legends under the plots: each row's strip as tall as its tallest, so the plots of a
    // row line up.
    let below_h: Vec<Option<i32>> = (0..rows)
        .map(|r| {
            figure
                .panels
                .iter()
                .skip(r * cols)
                .take(cols)
                .filter(|p| p.legend == LegendPosition::Below)
                .filter_map(|p| legend::legend_size(&p.series, metrics).map(|s| s.1))
                .max()
        })
        .collect();
    for (i, (panel, cell)) in figure.panels.iter().zip(&cells).enumerate() {
        let (r, c) = (i / cols.max(1), i % cols.max(1));
        let (cw, _) = cell.dim_in_pixel();
        let inner = cell.margin(
            0,
            if shared.row_strip[r] { strip } else { 0 },
            if shared.col_strip[c] { strip } else { 0 },
            0,
        );
        let titles = (shared.row_x[r].is_none(), shared.col_y[c].is_none());
        let below = below_h[r].filter(|_| panel.legend == LegendPosition::Below);
        let layout = PanelLayout { titles, below };
        let rect = draw_panel(&inner, panel, metrics, cw / SCALE, layout).map_err(|message| {
            PlotError::Draw {
                figure: figure.name.clone(),
                message,
            }
        })?;
        rects[i] = Some(rect);
    }
    // The shared titles, centred on the plots they serve.
    let base = root.get_base_pixel();
    let union = |cells: &mut dyn Iterator<Item = usize>| {
        cells.filter_map(|i| rects.get(i).copied().flatten()).fold(
            None,
            |u: Option<PlotRect>, r| {
                Some(u.map_or(r, |u| {
                    (u.0.min(r.0), u.1.min(r.1), u.2.max(r.2), u.3.max(r.3))
                }))
            },
        )
    };
    let style_x = font(style::AXIS_TITLE_PX).pos(Pos::new(HPos::Center, VPos::Bottom));
    for r in 0..rows {
        let Some(label) = shared.row_x[r].as_ref().filter(|_| shared.row_strip[r]) else {
            continue;
        };
        // The rows above with the same title are served by this one.
        let mut first = r;
        while first > 0 && shared.row_x[first - 1].as_ref() == Some(label) {
            first -= 1;
        }
        let Some(u) = union(&mut (first * cols..(r + 1) * cols)) else {
            continue;
        };
        let cell = &cells[r * cols];
        let bottom = cell.get_base_pixel().1 + cell.dim_in_pixel().1 as i32 - px(4) as i32;
        root.draw(&Text::new(
            label.clone(),
            ((u.0 + u.2) / 2 - base.0, bottom - base.1),
            style_x.clone(),
        ))
        .map_err(err)?;
    }
    let style_y = font(style::AXIS_TITLE_PX)
        .transform(FontTransform::Rotate270)
        .pos(Pos::new(HPos::Center, VPos::Top));
    for c in 0..cols {
        let Some(label) = shared.col_y[c].as_ref().filter(|_| shared.col_strip[c]) else {
            continue;
        };
        let mut last = c;
        while last + 1 < cols && shared.col_y[last + 1].as_ref() == Some(label) {
            last += 1;
        }
        let Some(u) = union(&mut (0..rows).flat_map(|r| (c..=last).map(move |k| r * cols + k)))
        else {
            continue;
        };
        let Some(cell) = cells.get(c) else { continue };
        let left = cell.get_base_pixel().0 + px(4) as i32;
        root.draw(&Text::new(
            label.clone(),
            (left - base.0, (u.1 + u.3) / 2 - base.1),
            style_y.clone(),
        ))
        .map_err(err)?;
    }
    Ok(())
}

/// What the figure decides for a panel's layout.
#[derive(Debug, Clone, Copy, PartialEq)]
struct PanelLayout {
    /// Whether the panel draws its own x and y axis titles (false where the figure draws
    /// a shared one).
    titles: (bool, bool),
    /// Height of the strip under the plot for a legend [`LegendPosition::Below`] \[backend
    /// units\].
    below: Option<i32>,
}

/// Draws one panel: title, axes, series, shapes, legend, laid out as `layout` says.
/// Returns the plotting area in backend units.
fn draw_panel<DB: DrawingBackend>(
    cell: &DrawingArea<DB, Shift>,
    panel: &Panel,
    metrics: &Font,
    cell_w: u32,
    layout: PanelLayout,
) -> Result<PlotRect, String> {
    let titles = layout.titles;
    let e2s = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    let area = if panel.title.is_empty() {
        cell.margin(px(4), px(4), px(4), px(4))
    } else {
        let size = fitted_size(metrics, &panel.title, style::PANEL_TITLE_PX, cell_w);
        cell.margin(px(4), px(4), px(4), px(4))
            .titled(&panel.title, font(size))
            .map_err(e2s)?
    };
    // A legend below the plot gets its own strip.
    let (area, strip) = match layout.below {
        Some(h) => {
            let (_, ah) = area.dim_in_pixel();
            let h = (h + px_i(12)).min(ah as i32 / 2).max(0) as u32;
            let (plot, strip) = area.split_vertically(ah.saturating_sub(h));
            (plot, Some(strip))
        }
        None => (area, None),
    };
    let transformed;
    let panel = if panel.x_axis.log10 || panel.y_axis.log10 {
        transformed = axes::log_space(panel);
        &transformed
    } else {
        panel
    };
    let (mut xr, mut yr) = axes::data_ranges(panel);
    let x_area = match (panel.x_axis.visible, titles.0) {
        (false, _) => 0,
        (true, true) => px(64),
        (true, false) => px(36),
    };
    let y_area = match (panel.y_axis.visible, titles.1) {
        (false, _) => 0,
        (true, true) => px(96),
        (true, false) => px(72),
    };
    // A colour map's bar takes a strip of its own right of the plot.
    let bar_strip = heatmap::heat_map(panel).map_or(0, |h| heatmap::bar_strip(h, metrics));
    let top_area = if panel.x_axis.visible && panel.x_axis.secondary.is_some() {
        px(64)
    } else {
        0
    };
    let builder = |xr: (f64, f64), yr: (f64, f64)| {
        // The secondary scale is drawn in the top margin (a plotters top label area would
        // repeat the primary labels there).
        ChartBuilder::on(&area)
            .margin_top(px(8) + top_area)
            .margin_bottom(px(8))
            .margin_left(px(8))
            .margin_right(px(24) + bar_strip)
            .x_label_area_size(x_area)
            .y_label_area_size(y_area)
            .build_cartesian_2d(xr.0..xr.1, yr.0..yr.1)
            .map_err(e2s)
    };
    if panel.equal_aspect {
        let probe = builder(xr, yr)?;
        let (w, h) = probe.plotting_area().dim_in_pixel();
        let (w, h) = (w.max(1) as f64, h.max(1) as f64);
        let unit = ((xr.1 - xr.0) / w).max((yr.1 - yr.0) / h);
        let (cx, cy) = (0.5 * (xr.0 + xr.1), 0.5 * (yr.0 + yr.1));
        xr = (cx - 0.5 * unit * w, cx + 0.5 * unit * w);
        yr = (cy - 0.5 * unit * h, cy + 0.5 * unit * h);
    }
    let mut chart = builder(xr, yr)?;
    let (w, h) = chart.plotting_area().dim_in_pixel();
    let px_per_unit = (
        w.max(1) as f64 / (xr.1 - xr.0),
        h.max(1) as f64 / (yr.1 - yr.0),
    );

    // Colour maps lie under the grid lines, the series and the annotations.
    for shape in &panel.shapes {
        if let Shape::HeatMap(h) = shape {
            heatmap::draw_cells(&chart, h).map_err(e2s)?;
        }
    }
    axes::draw_mesh(&mut chart, panel, xr, yr, titles).map_err(e2s)?;

    for s in &panel.series {
        series::draw_series(&mut chart, s).map_err(e2s)?;
    }
    for shape in &panel.shapes {
        shapes::draw_shape(&mut chart, shape, px_per_unit).map_err(e2s)?;
    }
    if let (true, Some(sec)) = (panel.x_axis.visible, &panel.x_axis.secondary) {
        axes::draw_secondary_x(&area, &chart, sec, xr).map_err(e2s)?;
    }
    for shape in &panel.shapes {
        if let Shape::Inset {
            panel: inset,
            corner_a,
            corner_b,
        } = shape
        {
            let a = chart.backend_coord(corner_a);
            let b = chart.backend_coord(corner_b);
            let base = cell.get_base_pixel();
            let (x0, y0) = (a.0.min(b.0) - base.0, a.1.min(b.1) - base.1);
            let (w, h) = ((a.0 - b.0).unsigned_abs(), (a.1 - b.1).unsigned_abs());
            let sub = cell.clone().shrink((x0, y0), (w, h));
            sub.fill(&WHITE).map_err(e2s)?;
            sub.draw(&Rectangle::new(
                [(0, 0), (w as i32 - 1, h as i32 - 1)],
                rgb(style::GREY).stroke_width(px(1)),
            ))
            .map_err(e2s)?;
            let own = PanelLayout {
                titles: (true, true),
                below: None,
            };
            draw_panel(&sub, inset, metrics, w / SCALE, own)?;
        }
    }
    let plot = chart.plotting_area().strip_coord_spec();
    let (pb, (pw, ph)) = (plot.get_base_pixel(), plot.dim_in_pixel());
    if let Some(h) = heatmap::heat_map(panel) {
        let corners = (pb.0, pb.1, pb.0 + pw as i32, pb.1 + ph as i32);
        heatmap::draw_colour_bar(&area, corners, h, metrics).map_err(e2s)?;
    }
    // Labels last but the legend: placed around everything else, the legend box included.
    let inside_legend = match (strip.is_some(), panel.legend) {
        (false, LegendPosition::None) | (true, _) => None,
        (false, position) => legend::legend_size(&panel.series, metrics).map(|(w, h)| {
            let inset = px_i(10);
            let (pw, ph) = (pw as i32, ph as i32);
            let x0 = match position {
                LegendPosition::UpperRight | LegendPosition::LowerRight => pw - inset - w,
                _ => inset,
            };
            let y0 = match position {
                LegendPosition::LowerLeft | LegendPosition::LowerRight => ph - inset - h,
                _ => inset,
            };
            let (x0, y0) = (f64::from(pb.0 + x0), f64::from(pb.1 + y0));
            (x0, y0, x0 + f64::from(w), y0 + f64::from(h))
        }),
    };
    if panel
        .shapes
        .iter()
        .any(|s| matches!(s, Shape::Label { .. }))
    {
        let obstacles = labels::obstacles(&chart, panel, metrics, inside_legend);
        let plot_box = (
            f64::from(pb.0),
            f64::from(pb.1),
            f64::from(pb.0 + pw as i32),
            f64::from(pb.1 + ph as i32),
        );
        labels::draw_labels(&mut chart, panel, metrics, obstacles, plot_box).map_err(e2s)?;
    }
    match strip {
        Some(strip) => {
            // Aligned with the plot's left edge, under the axis.
            let sb = strip.get_base_pixel();
            let (sw, _) = strip.dim_in_pixel();
            let left = (pb.0 - sb.0).clamp(0, sw as i32) as u32;
            let under = strip.margin(px(6), 0, left, 0);
            legend::draw_legend(&under, &panel.series, LegendPosition::UpperLeft, metrics, 0)
                .map_err(e2s)?;
        }
        None => legend::draw_legend(&plot, &panel.series, panel.legend, metrics, px_i(10))
            .map_err(e2s)?,
    }
    Ok((pb.0, pb.1, pb.0 + pw as i32, pb.1 + ph as i32))
}

/// The largest size up to `size_px` at which `text` fits `width_px` less a margin of
/// 12 px each side (titles shrink rather than run off the image).
fn fitted_size(metrics: &Font, text: &str, size_px: u32, width_px: u32) -> u32 {
    let room = f64::from(width_px.saturating_sub(24));
    let width_em = metrics.layout(text).1.max(1e-9);
    ((room / width_em).floor() as u32).clamp(8, size_px)
}
