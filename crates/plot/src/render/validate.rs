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
