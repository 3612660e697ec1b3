//! Draws a [`Figure`] with plotters: the same drawing code for SVG and PNG.
//!
//! One private module per concern: the backends (SVG, PNG, files), axes and ticks, series
//! and markers, shapes, text; this module checks a figure and lays out its panels.

mod axes;
mod backend;
mod series;
mod shapes;
mod text;

pub use backend::{to_png, to_svg, write_figure};

use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;

use crate::figure::{Figure, LegendPosition, Panel};
use crate::style::{self, Colour};
use crate::PlotError;
use text::font;

/// A chart with linear coordinates (logarithmic axes are drawn in log space).
type Chart<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// An output format.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Format {
    /// Scalable vector graphics (text kept as text).
    Svg,
    /// Portable network graphics, 8-bit RGB.
    Png,
}

impl Format {
    /// Both formats, SVG first.
    pub const ALL: [Format; 2] = [Format::Svg, Format::Png];

    /// The file extension, `"svg"` or `"png"`.
    pub fn extension(self) -> &'static str {
        match self {
            Format::Svg => "svg",
            Format::Png => "png",
        }
    }

    /// Parses `"svg"` or `"png"` (case-insensitive).
    pub fn parse(name: &str) -> Result<Self, PlotError> {
        match name.trim().to_ascii_lowercase().as_str() {
            "svg" => Ok(Format::Svg),
            "png" => Ok(Format::Png),
            _ => Err(PlotError::UnknownFormat {
                name: name.to_string(),
            }),
        }
    }
}

fn draw_error(figure: &Figure, e: impl std::fmt::Display) -> PlotError {
    PlotError::Draw {
        figure: figure.name.clone(),
        message: e.to_string(),
    }
}

fn validate(figure: &Figure) -> Result<(), PlotError> {
    let (rows, cols) = figure.grid;
    if figure.width_px < 100 || figure.height_px < 100 || rows * cols < figure.panels.len() {
        return Err(PlotError::Layout {
            figure: figure.name.clone(),
            message: format!(
                "{} panels on a {rows}x{cols} grid of {}x{} px",
                figure.panels.len(),
                figure.width_px,
                figure.height_px
            ),
        });
    }
    for panel in &figure.panels {
        for s in &panel.series {
            let name = s.label.clone().unwrap_or_default();
            if s.x_data.len() != s.y_data.len() {
                return Err(PlotError::SeriesLength {
                    figure: figure.name.clone(),
                    series: name,
                    x_len: s.x_data.len(),
                    y_len: s.y_data.len(),
                });
            }
            if let Some(index) = s
                .x_data
                .iter()
                .zip(&s.y_data)
                .position(|(x, y)| !(x.is_finite() && y.is_finite()))
            {
                return Err(PlotError::NonFinite {
                    figure: figure.name.clone(),
                    series: name,
                    index,
                });
            }
        }
        for (s, axis, values) in panel
            .series
            .iter()
            .flat_map(|s| [(s, &panel.x_axis, &s.x_data), (s, &panel.y_axis, &s.y_data)])
        {
            if axis.log10 {
                if let Some(index) = values.iter().position(|v| *v <= 0.0) {
                    return Err(PlotError::Layout {
                        figure: figure.name.clone(),
                        message: format!(
                            "series {:?} has a non-positive value at point {index} on the logarithmic axis {:?}",
                            s.label.clone().unwrap_or_default(),
                            axis.label
                        ),
                    });
                }
            }
        }
        for axis in [&panel.x_axis, &panel.y_axis] {
            if let Some((a, b)) = axis.range {
                if !(a.is_finite() && b.is_finite() && a < b && (!axis.log10 || a > 0.0)) {
                    return Err(PlotError::Layout {
                        figure: figure.name.clone(),
                        message: format!("axis {:?} has range {a}..{b}", axis.label),
                    });
                }
            }
        }
    }
    Ok(())
}

fn rgb(c: Colour) -> RGBColor {
    RGBColor(c.r, c.g, c.b)
}

fn draw_figure<DB: DrawingBackend>(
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn formats_parse() {
        assert_eq!(Format::parse("SVG").unwrap(), Format::Svg);
        assert!(matches!(
            Format::parse("jpg"),
            Err(PlotError::UnknownFormat { .. })
        ));
    }
}
