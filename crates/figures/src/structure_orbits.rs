//! Whirl orbits of the rotor axes: the ellipse the tip of each spinning part's unit spin
//! axis traces in a mode, seen from the tip of the axis.
//!
//! The node rotates by $\mathrm{Re}(\hat\theta e^{i\omega t})$, so the unit axis $a$ tilts by
//! $\mathrm{Re}(\hat d e^{i\omega t})$ with $\hat d = \hat\theta \times a$ (the rule of
//! `gyrobeam_structure::ShaftEllipse`). It is drawn in the plane normal to $a$ on axes
//! $p, q$ with $p \times q = a$, so that counter-clockwise on the page is the positive sense
//! about $a$: forward whirl.

use gyrobeam_pde::Whirl;
use gyrobeam_plot::style::{Dash, BLACK, GREY};
use gyrobeam_plot::{Axis, Figure, LegendPosition, Panel, Series, SeriesStyle, Shape, Table};
use nalgebra::Vector3;

use crate::error::FiguresError;
use crate::layout::{mode_colour, num, sci, whirl_dash, whirl_legend, BuiltFigure};
use crate::structure_data::{StructureFigureData, STRUCTURE_ORBIT_MODES};

/// Samples per period.
const SAMPLES: usize = 120;

/// Unit vectors $p, q$ spanning the plane normal to the unit axis `a`, $p \times q = a$:
/// $p$ from the global axis least aligned with $a$.
pub fn orbit_plane(a: [f64; 3]) -> ([f64; 3], [f64; 3]) {
    let a = Vector3::from(a).normalize();
    let i = (0..3)
        .min_by(|&i, &j| a[i].abs().total_cmp(&a[j].abs()))
        .unwrap_or(0);
    let mut e = Vector3::zeros();
    e[i] = 1.0;
    let p = (e - a * e.dot(&a)).normalize();
    let q = a.cross(&p);
    (p.into(), q.into())
}

fn fmt_vec(v: [f64; 3]) -> String {
    let c = |x: f64| {
        let r = (x * 100.0).round() / 100.0;
        if r == 0.0 {
            "0".to_string()
        } else {
            format!("{r}")
        }
    };
    format!("({}, {}, {})", c(v[0]), c(v[1]), c(v[2]))
}

/// The orbit figure.
pub fn orbits(name: &str, data: &mut StructureFigureData) -> Result<BuiltFigure, FiguresError> {
    let spin = data.spin_of_shapes();
    let label = data.label().to_string();
    let s = data.shapes(name)?.clone();
    let chosen: Vec<usize> = (0..s.omega_rad_s.len())
        .filter(|&k| k >= s.zero_listed && s.omega_rad_s[k] > 0.0)
        .take(STRUCTURE_ORBIT_MODES)
        .collect();
    let mut colours = Vec::new();
    for &k in &chosen {
        colours.push(data.colour_index(name, k)?);
    }
    let a = data.analysis(name)?;
    let parts: Vec<String> = a
        .model
        .spinner_names()
        .iter()
        .map(|s| s.to_string())
        .collect();
    let axes = a.spinner_axes();
    if axes.is_empty() {
        return Err(FiguresError::Data {
            figure: name.into(),
            message: "the model has no rotor or CMG".into(),
        });
    }
    let mut table = Table::new(&[
        "part",
        "mode",
        "frequency_hz",
        "whirl",
        "semi_major_rad",
        "semi_minor_rad",
        "t_over_period",
        "p",
        "q",
    ]);
    let mut panels = Vec::new();
    let mut any_backward = false;
    // Every part is driven at `spin`: at rest no orbit has a sense.
    let spinning = spin != 0.0;
    for (pi, (node, axis)) in axes.iter().enumerate() {
        let av = Vector3::from(*axis).normalize();
        let (p, q) = orbit_plane(*axis);
        let (p, q) = (Vector3::from(p), Vector3::from(q));
        let mut series = Vec::new();
        let mut shapes = Vec::new();
        for (&k, &colour_id) in chosen.iter().zip(&colours) {
            let full = a.full_shape(&s.shapes[k]);
            let ellipse = a.ellipses(&full, spinning)[pi];
            let f_hz = s.omega_rad_s[k] / std::f64::consts::TAU;
            let th = a.node_rotation(&full, *node);
            let re = Vector3::new(th[0].re, th[1].re, th[2].re).cross(&av);
            let im = Vector3::new(th[0].im, th[1].im, th[2].im).cross(&av);
            let major = ellipse.semi_major_rad;
            if major <= 0.0 {
                series.push(Series {
                    label: Some(format!("mode {} ({f_hz:.3} Hz): not tilted", k + 1)),
                    x_data: vec![],
                    y_data: vec![],
                    style: SeriesStyle::line(mode_colour(colour_id + 1), Dash::Solid),
                });
                continue;
            }
            // Tip path Re(d e^{iwt}) = re cos wt - im sin wt, per unit semi-major axis.
            let at = |t: f64| {
                let (sn, cs) = (std::f64::consts::TAU * t).sin_cos();
                let d = (re * cs - im * sn) / major;
                (d.dot(&p), d.dot(&q))
            };
            let vel = |t: f64| {
                let (sn, cs) = (std::f64::consts::TAU * t).sin_cos();
                let v = -(re * sn + im * cs);
                (v.dot(&p), v.dot(&q))
            };
            let ts: Vec<f64> = (0..=SAMPLES).map(|i| i as f64 / SAMPLES as f64).collect();
            let (x, y): (Vec<f64>, Vec<f64>) = ts.iter().map(|&t| at(t)).unzip();
            for (i, t) in ts.iter().enumerate() {
                table.push(vec![
                    parts[pi].clone(),
                    (k + 1).to_string(),
                    sci(f_hz),
                    ellipse.whirl.to_string(),
                    sci(major),
                    sci(ellipse.semi_minor_rad),
                    num(*t),
                    sci(x[i]),
                    sci(y[i]),
                ]);
            }
            any_backward |= ellipse.whirl == Whirl::Backward;
            let colour = mode_colour(colour_id + 1);
            if ellipse.whirl != Whirl::None {
                for t in [0.1, 0.6] {
                    shapes.push(Shape::Arrowhead {
                        at: at(t),
                        direction: vel(t),
                        colour,
                        size_px: 16,
                    });
                }
            }
            series.push(Series {
                label: Some(format!(
                    "mode {} ({f_hz:.3} Hz): {:.2e} rad, {}",
                    k + 1,
                    major,
                    ellipse.whirl
                )),
                x_data: x,
                y_data: y,
                style: SeriesStyle {
                    colour,
                    dash: Some(whirl_dash(ellipse.whirl)),
                    width_px: 2,
                    marker: None,
                },
            });
        }
        series.push(Series {
            label: None,
            x_data: vec![-1.0, 1.0],
            y_data: vec![0.0, 0.0],
            style: SeriesStyle {
                colour: GREY,
                dash: Some(Dash::Solid),
                width_px: 1,
                marker: None,
            },
        });
        series.push(Series {
            label: None,
            x_data: vec![0.0, 0.0],
            y_data: vec![-1.0, 1.0],
            style: SeriesStyle {
                colour: GREY,
                dash: Some(Dash::Solid),
                width_px: 1,
                marker: None,
            },
        });
        shapes.push(Shape::Dot {
            at: (0.0, 0.0),
            radius_px: 4,
            colour: BLACK,
            filled: true,
        });
        panels.push(Panel {
            title: format!("{}: axis {} seen from its tip", parts[pi], fmt_vec(*axis)),
            x_axis: Axis::fixed(
                format!("tilt along p = {} / semi-major axis", fmt_vec(p.into())),
                -1.25,
                1.25,
            ),
            y_axis: Axis::fixed(
                format!("tilt along q = {} / semi-major axis", fmt_vec(q.into())),
                -1.25,
                2.6,
            ),
            series,
            shapes,
            equal_aspect: true,
            legend: LegendPosition::UpperLeft,
        });
    }
    if let Some(p) = panels.first_mut() {
        let n = p.series.len() - 2;
        let legend = whirl_legend(any_backward);
        for (i, l) in legend.into_iter().enumerate() {
            p.series.insert(n + i, l);
        }
    }
    let cols = panels.len().min(3);
    let rows = panels.len().div_ceil(cols);
    Ok(BuiltFigure {
        figure: Figure {
            name: name.into(),
            title: format!(
                "Whirl orbits of the rotor axes of {label} at Ω = {spin:.0} rad/s: unit spin-axis tip over one period, first {} nonzero modes",
                chosen.len()
            ),
            width_px: 600 * cols as u32,
            height_px: 60 + 820 * rows as u32,
            grid: (rows, cols),
            panels,
        },
        table,
    })
}
