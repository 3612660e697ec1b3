//! Lays out a figure: its title, the grid of panels, and in each panel the axes, series,
//! shapes and legend.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::canvas::{px, SCALE};
use super::chart::rgb;
use super::glyphs::{self, Font};
use super::text::font;
use super::{axes, legend, series, shapes};
use crate::error::PlotError;
use crate::figure::{Figure, Panel, Shape};
use crate::style;

/// A drawing error of `figure`.
pub(super) fn draw_error(figure: &Figure, e: impl std::fmt::Display) -> PlotError {
    PlotError::Draw {
        figure: figure.name.clone(),
        message: e.to_string(),
    }
}

/// Draws the figure's title and its panels on the grid.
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
    let cells = body.split_evenly(figure.grid);
    let cell_w = figure.width_px / figure.grid.1.max(1) as u32;
    for (panel, cell) in figure.panels.iter().zip(cells) {
        draw_panel(&cell, panel, metrics, cell_w).map_err(|message| PlotError::Draw {
            figure: figure.name.clone(),
            message,
        })?;
    }
    Ok(())
}

/// Draws one panel: title, axes, series, shapes, legend.
fn draw_panel<DB: DrawingBackend>(
    cell: &DrawingArea<DB, Shift>,
    panel: &Panel,
    metrics: &Font,
    cell_w: u32,
) -> Result<(), String> {
    let e2s = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    let area = if panel.title.is_empty() {
        cell.margin(px(4), px(4), px(4), px(4))
    } else {
        let size = fitted_size(metrics, &panel.title, style::PANEL_TITLE_PX, cell_w);
        cell.margin(px(4), px(4), px(4), px(4))
            .titled(&panel.title, font(size))
            .map_err(e2s)?
    };
    let transformed;
    let panel = if panel.x_axis.log10 || panel.y_axis.log10 {
        transformed = axes::log_space(panel);
        &transformed
    } else {
        panel
    };
    let (mut xr, mut yr) = axes::data_ranges(panel);
    let x_area = if panel.x_axis.visible { px(64) } else { 0 };
    let y_area = if panel.y_axis.visible { px(96) } else { 0 };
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
            .margin_right(px(24))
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

    axes::draw_mesh(&mut chart, panel, xr, yr).map_err(e2s)?;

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
            draw_panel(&sub, inset, metrics, w / SCALE)?;
        }
    }
    let plot = chart.plotting_area().strip_coord_spec();
    legend::draw_legend(&plot, &panel.series, panel.legend, metrics).map_err(e2s)?;
    Ok(())
}

/// The largest size up to `size_px` at which `text` fits `width_px` less a margin of
/// 12 px each side (titles shrink rather than run off the image).
fn fitted_size(metrics: &Font, text: &str, size_px: u32, width_px: u32) -> u32 {
    let room = f64::from(width_px.saturating_sub(24));
    let width_em = metrics.layout(text).1.max(1e-9);
    ((room / width_em).floor() as u32).clamp(8, size_px)
}
