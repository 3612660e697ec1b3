//! Checks a figure before drawing: sizes, grid, series lengths, finite values, ranges.

use crate::error::PlotError;
use crate::figure::Figure;

/// The figure can be drawn, or the first thing wrong with it.
pub(super) fn validate(figure: &Figure) -> Result<(), PlotError> {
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
        for shape in &panel.shapes {
            if let crate::figure::Shape::HeatMap(h) = shape {
                heat_map(figure, h)?;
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

/// A colour map can be drawn: ascending finite edges, one value per cell, a finite
/// increasing colour range (positive on a logarithmic scale).
fn heat_map(figure: &Figure, h: &crate::figure::HeatMap) -> Result<(), PlotError> {
    let bad = |message: String| PlotError::Layout {
        figure: figure.name.clone(),
        message: format!("colour map {:?}: {message}", h.colour_bar),
    };
    for (axis, edges) in [("x", &h.x_edges), ("y", &h.y_edges)] {
        if edges.len() < 2 || edges.windows(2).any(|w| !(w[0].is_finite() && w[0] < w[1])) {
            return Err(bad(format!(
                "the {axis} edges must be at least two, finite and ascending"
            )));
        }
        if edges.last().is_some_and(|v| !v.is_finite()) {
            return Err(bad(format!("the {axis} edges must be finite")));
        }
    }
    let (nx, ny) = (h.x_edges.len() - 1, h.y_edges.len() - 1);
    if h.values.len() != nx || h.values.iter().any(|c| c.len() != ny) {
        return Err(bad(format!(
            "the values must be {nx} columns of {ny} cells"
        )));
    }
    let (lo, hi) = h.range;
    if !(lo.is_finite() && hi.is_finite() && lo < hi && (!h.log10 || lo > 0.0)) {
        return Err(bad(format!("the colour range is {lo}..{hi}")));
    }
    Ok(())
}
