//! Lays out a figure: its title, the grid of panels, and in each panel the axes, series,
//! shapes and legend.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::text::font;
use super::{axes, series, shapes};
use crate::error::PlotError;
use crate::figure::{Figure, LegendPosition, Panel};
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
    root.fill(&WHITE).map_err(err)?;
    let body = if figure.title.is_empty() {
        root.clone()
    } else {
        let top = root.margin(8, 0, 0, 0);
        top.titled(&figure.title, font(style::TITLE_PX))
            .map_err(err)?
    };
    let cells = body.split_evenly(figure.grid);
    for (panel, cell) in figure.panels.iter().zip(cells) {
        draw_panel(&cell, panel).map_err(|message| PlotError::Draw {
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
) -> Result<(), String> {
    let e2s = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    let area = if panel.title.is_empty() {
        cell.margin(4, 4, 4, 4)
    } else {
        cell.margin(4, 4, 4, 4)
            .titled(&panel.title, font(style::PANEL_TITLE_PX))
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
    let x_area = if panel.x_axis.visible { 64 } else { 0 };
    let y_area = if panel.y_axis.visible { 96 } else { 0 };
    let builder = |xr: (f64, f64), yr: (f64, f64)| {
        ChartBuilder::on(&area)
            .margin_top(8)
            .margin_bottom(8)
            .margin_left(8)
            .margin_right(24)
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

    let mut labelled = false;
    for s in &panel.series {
        labelled |= series::draw_series(&mut chart, s).map_err(e2s)?;
    }
    for shape in &panel.shapes {
        shapes::draw_shape(&mut chart, shape, px_per_unit).map_err(e2s)?;
    }
    let position = match panel.legend {
        LegendPosition::None => None,
        LegendPosition::UpperLeft => Some(SeriesLabelPosition::UpperLeft),
        LegendPosition::UpperRight => Some(SeriesLabelPosition::UpperRight),
        LegendPosition::LowerLeft => Some(SeriesLabelPosition::LowerLeft),
        LegendPosition::LowerRight => Some(SeriesLabelPosition::LowerRight),
    };
    if let (true, Some(position)) = (labelled, position) {
        chart
            .configure_series_labels()
            .position(position)
            .legend_area_size(48)
            .margin(12)
            .label_font(font(style::LEGEND_PX))
            .background_style(WHITE.mix(0.92))
            .border_style(BLACK.stroke_width(1))
            .draw()
            .map_err(e2s)?;
    }
    Ok(())
}
