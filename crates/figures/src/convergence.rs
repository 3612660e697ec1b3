//! Convergence of the finite-element frequencies to the closed form against mesh size:
//! consistent Hermite elements and the thesis' lumped chain, computed with
//! `gyrobeam-fe`'s convergence study.

use gyrobeam_fe::convergence::{study, Family};
use gyrobeam_pde::Model;
use gyrobeam_plot::style::{self, Dash, BLACK};
use gyrobeam_plot::{Axis, Figure, LegendPosition, Panel, Series, SeriesStyle, Shape, Table};

use crate::error::{self, FiguresError};
use crate::layout::{mode_colour, num, sci, BuiltFigure, CONSISTENT_MARKER, LUMPED_MARKER};

/// Modes of the convergence figure.
pub const CONVERGENCE_MODES: usize = 5;
/// Spin of the convergence figure \[rad/s\].
pub const CONVERGENCE_SPIN_RAD_S: f64 = 1000.0;
/// Mesh sizes of the consistent family (elements).
pub const CONSISTENT_SIZES: [usize; 7] = [2, 4, 8, 16, 32, 64, 128];
/// Mesh sizes of the lumped family (rigid bodies).
pub const LUMPED_SIZES: [usize; 6] = [4, 8, 15, 30, 60, 120];
/// Errors below this are rounding, not discretisation (see the FE tests).
const ROUNDING_FLOOR: f64 = 1e-9;

/// The convergence figure for `model`: relative error of the first [`CONVERGENCE_MODES`]
/// frequencies at [`CONVERGENCE_SPIN_RAD_S`] for both families.
pub fn convergence(name: &str, model: &Model) -> Result<BuiltFigure, FiguresError> {
    let spin = CONVERGENCE_SPIN_RAD_S;
    let reference: Vec<f64> =
        gyrobeam_campbell::natural_frequencies(model, spin, CONVERGENCE_MODES)
            .map_err(error::campbell(name))?
            .iter()
            .map(|f| f.omega_rad_s)
            .collect();
    let family = |fam: Family, sizes: &[usize], title: &str, axis: &str, key: &str| {
        let rows = study(model, fam, sizes, spin, &reference).map_err(error::fe(name))?;
        let curves = (0..CONVERGENCE_MODES)
            .map(|k| ConvergenceCurve {
                mode: k + 1,
                sizes: rows.iter().map(|r| r.size as f64).collect(),
                relative_error: rows.iter().map(|r| r.relative_error[k]).collect(),
                // The finest pair above the rounding floor.
                observed_order: rows
                    .iter()
                    .rev()
                    .filter(|r| r.relative_error[k] > ROUNDING_FLOOR)
                    .find_map(|r| r.observed_order[k]),
            })
            .collect();
        Ok::<_, FiguresError>(ConvergenceFamily {
            title: title.into(),
            size_label: axis.into(),
            key: key.into(),
            curves,
        })
    };
    Ok(convergence_figure(
        name,
        &format!(
            "Convergence to the closed form at Ω = {spin:.0} rad/s, first {CONVERGENCE_MODES} modes"
        ),
        &[
            family(
                Family::Consistent,
                &CONSISTENT_SIZES,
                "consistent Hermite elements (rotor at L)",
                "elements N",
                "consistent",
            )?,
            family(
                Family::Lumped,
                &LUMPED_SIZES,
                "thesis' lumped chain (rotor at L − Δz)",
                "rigid bodies n",
                "lumped",
            )?,
        ],
    ))
}

/// One mode's error against mesh size.
#[derive(Debug, Clone, PartialEq)]
pub struct ConvergenceCurve {
    /// Mode number (1 = nutation branch).
    pub mode: usize,
    /// Mesh sizes (elements or bodies).
    pub sizes: Vec<f64>,
    /// Relative frequency error at each size (positive; zero errors are left out).
    pub relative_error: Vec<f64>,
    /// Observed order on the finest meshes, if measurable.
    pub observed_order: Option<f64>,
}

/// One discretisation family of a convergence study, drawn as one panel.
#[derive(Debug, Clone, PartialEq)]
pub struct ConvergenceFamily {
    /// Panel title.
    pub title: String,
    /// Horizontal axis title, e.g. `"consistent elements N"`.
    pub size_label: String,
    /// CSV key of the family.
    pub key: String,
    /// One curve per mode.
    pub curves: Vec<ConvergenceCurve>,
}

/// Convergence of the finite-element frequencies to the closed form: relative error
/// against mesh size, log-log, one panel per family with a shared error axis, the observed
/// order in each legend entry.
pub fn convergence_figure(name: &str, title: &str, families: &[ConvergenceFamily]) -> BuiltFigure {
    let positive = |c: &ConvergenceCurve| -> (Vec<f64>, Vec<f64>) {
        c.sizes
            .iter()
            .zip(&c.relative_error)
            .filter(|(n, e)| **n > 0.0 && **e > 0.0 && e.is_finite())
            .map(|(n, e)| (*n, *e))
            .unzip()
    };
    let (mut emin, mut emax) = (f64::INFINITY, 0.0f64);
    for c in families.iter().flat_map(|f| &f.curves) {
        for e in positive(c).1 {
            emin = emin.min(e);
            emax = emax.max(e);
        }
    }
    if !(emin.is_finite() && emax > 0.0) {
        (emin, emax) = (1e-3, 1.0);
    }
    // Headroom above the largest error for the legend.
    let y_range = (
        emin,
        emax * 10f64.powf(0.15 * (emax / emin).log10().max(1.0)),
    );
    let mut panels = Vec::new();
    let mut table = Table::new(&["family", "mode", "size", "relative_error", "observed_order"]);
    for f in families {
        let mut series = Vec::new();
        let marker = if f.key.contains("lumped") {
            LUMPED_MARKER
        } else {
            CONSISTENT_MARKER
        };
        for c in &f.curves {
            let (x, y) = positive(c);
            let order = c
                .observed_order
                .map_or(String::new(), |p| format!(", order {p:.1}"));
            series.push(Series {
                label: Some(format!("mode {}{order}", c.mode)),
                x_data: x,
                y_data: y,
                // Colour is the mode, the marker the source (as on the Campbell diagram).
                style: SeriesStyle {
                    colour: mode_colour(c.mode),
                    dash: Some(Dash::Solid),
                    width_px: 2,
                    marker: Some(marker),
                },
            });
            for (n, e) in c.sizes.iter().zip(&c.relative_error) {
                table.push(vec![
                    f.key.clone(),
                    c.mode.to_string(),
                    num(*n),
                    sci(*e),
                    c.observed_order.map_or(String::new(), num),
                ]);
            }
        }
        let (nmin, nmax) = f
            .curves
            .iter()
            .flat_map(|c| &c.sizes)
            .fold((f64::INFINITY, 0.0f64), |(a, b), &n| (a.min(n), b.max(n)));
        // This family's own error range (its panel is fitted to it).
        let (mut fmin, mut fmax) = (f64::INFINITY, 0.0f64);
        for c in &f.curves {
            for e in positive(c).1 {
                fmin = fmin.min(e);
                fmax = fmax.max(e);
            }
        }
        let y_range = if fmin.is_finite() && fmax > fmin {
            (fmin / 1.5, fmax * 1.2)
        } else {
            y_range
        };
        // Slope triangle of the family's typical observed order, at the lower left.
        let orders: Vec<f64> = f.curves.iter().filter_map(|c| c.observed_order).collect();
        let mut shapes = Vec::new();
        if !orders.is_empty() && nmin.is_finite() && nmin > 0.0 && fmin.is_finite() {
            let p = (orders.iter().sum::<f64>() / orders.len() as f64)
                .round()
                .max(1.0);
            let (xa, ya) = (nmin * 1.3, fmin);
            let xb = xa * 2.0;
            let yc = ya * 2f64.powf(p);
            shapes.push(Shape::Polyline {
                points: vec![(xa, yc), (xa, ya), (xb, ya), (xa, yc)],
                colour: BLACK,
                dash: Dash::Solid,
                width_px: 1,
            });
            shapes.push(Shape::Label {
                text: format!("slope −{p:.0}: error ∝ size^{{−{p:.0}}}"),
                at: (xb, ya),
                size_px: style::NOTE_PX,
                colour: BLACK,
            });
        }
        panels.push(Panel {
            title: f.title.clone(),
            x_axis: Axis {
                range: (nmin.is_finite() && nmin > 0.0 && nmax > nmin).then_some((nmin, nmax)),
                ..Axis::log(f.size_label.as_str())
            },
            y_axis: Axis {
                range: Some(y_range),
                ..Axis::log("relative frequency error |ω − ω_{cf}| / ω_{cf}")
            },
            series,
            shapes,
            equal_aspect: false,
            // Under the plot: the error range stays fitted to the data.
            legend: LegendPosition::Below,
        });
    }
    let cols = panels.len().max(1);
    BuiltFigure {
        figure: Figure {
            name: name.into(),
            title: title.into(),
            width_px: 760 * cols as u32,
            height_px: 960,
            grid: (1, cols),
            panels,
        },
        table,
    }
}
