//! Layout of the finite-element figures of Chapter 6 (thesis Figs. 6.2-6.9) from plain
//! data: finite-element values are markers, closed-form values are lines, and the table
//! holds every number drawn.

use gyrobeam_plot::style::{self, Colour, Dash, Marker, BLACK, GREY};
use gyrobeam_plot::{Axis, Figure, LegendPosition, Panel, Series, SeriesStyle, Shape, Table};

use gyrobeam_pde::Whirl;

use crate::chapter5::{centre_cross, TipPathData};
use crate::layout::{
    mode_colour, num, sci, symmetric, whirl_dash, zero_line, BuiltFigure, LUMPED_MARKER, Z_LABEL,
};

/// One frozen-rotor real mode of a lumped model, sampled at its bodies (thesis Figs. 6.2-6.3).
#[derive(Debug, Clone, PartialEq)]
pub struct BodyModeShape {
    /// Mode number among the nonzero-frequency modes (1 = lowest).
    pub number: usize,
    /// Natural frequency \[Hz\].
    pub frequency_hz: f64,
    /// Body positions \[m\].
    pub z_m: Vec<f64>,
    /// Modal displacement (or rotation) of each body, in the units of the axis label.
    pub values: Vec<f64>,
}

/// The data of thesis Fig. 6.2 (bending) or 6.3 (torsion).
#[derive(Debug, Clone, PartialEq)]
pub struct BodyModesData {
    /// Vertical axis title with unit, e.g. `"u_{1} [kg^{−1/2}]"` (markup for scripts).
    pub value_label: String,
    /// Beam length \[m\] (the horizontal axis runs from 0 to it).
    pub beam_length_m: f64,
    /// The modes, one panel each, top to bottom.
    pub modes: Vec<BodyModeShape>,
    /// Colour of the quantity ([`crate::BENDING`] or [`crate::TORSION`]).
    pub colour: Colour,
}

/// Thesis Figs. 6.2 and 6.3: the first nonzero-frequency real modes of the lumped model,
/// one panel per mode, the bodies as markers joined by straight lines.
pub fn body_modes_figure(name: &str, title: &str, data: &BodyModesData) -> BuiltFigure {
    let l = data.beam_length_m;
    let mut panels = Vec::new();
    let mut table = Table::new(&["mode", "frequency_hz", "body", "z_m", "value"]);
    for m in &data.modes {
        let colour = data.colour;
        panels.push(Panel {
            title: format!("mode {}: {:.3} Hz", m.number, m.frequency_hz),
            x_axis: Axis::fixed(Z_LABEL, 0.0, l),
            y_axis: {
                let (a, b) = symmetric(m.values.iter().copied());
                Axis::fixed(data.value_label.as_str(), a, b)
            },
            series: vec![
                zero_line(0.0, l),
                Series {
                    label: None,
                    x_data: m.z_m.clone(),
                    y_data: m.values.clone(),
                    style: SeriesStyle {
                        colour,
                        dash: Some(Dash::Solid),
                        width_px: 2,
                        marker: Some(LUMPED_MARKER),
                    },
                },
            ],
            shapes: vec![],
            equal_aspect: false,
            legend: LegendPosition::None,
        });
        for (i, (z, v)) in m.z_m.iter().zip(&m.values).enumerate() {
            table.push(vec![
                m.number.to_string(),
                sci(m.frequency_hz),
                (i + 1).to_string(),
                num(*z),
                sci(*v),
            ]);
        }
    }
    let rows = panels.len().max(1);
    BuiltFigure {
        figure: Figure {
            name: name.into(),
            title: title.into(),
            width_px: 1100,
            height_px: 300 * rows as u32 + 70,
            grid: (rows, 1),
            panels,
        },
        table,
    }
}

/// Discrete values at the bodies (or stations) of a discretisation, drawn as markers.
#[derive(Debug, Clone, PartialEq)]
pub struct ProfilePoints {
    /// Legend text.
    pub label: String,
    /// Positions \[m\].
    pub z_m: Vec<f64>,
    /// Values, in the units of the panel's axis label.
    pub values: Vec<f64>,
    /// Colour (the quantity drawn).
    pub colour: Colour,
    /// Marker (the source: [`crate::LUMPED_MARKER`] for the thesis' chain).
    pub marker: Marker,
}

/// One quantity along the beam at one instant: a closed-form curve and discrete points.
#[derive(Debug, Clone, PartialEq)]
pub struct BeamProfile {
    /// Panel title, e.g. `"in-plane bending u1(z, t)"`.
    pub title: String,
    /// Vertical axis title with unit.
    pub value_label: String,
    /// Column name in the CSV, e.g. `"bending_mm"`.
    pub key: String,
    /// Closed-form positions \[m\] (dense).
    pub closed_form_z_m: Vec<f64>,
    /// Closed-form values.
    pub closed_form: Vec<f64>,
    /// Discrete (finite-element) values, drawn as markers in order.
    pub points: Vec<ProfilePoints>,
    /// The least half-range of the vertical axis (0: fitted to the data alone); the range
    /// covers the data of the panel's row of the figure and at least `±limit`.
    pub limit: f64,
    /// Colour of the closed-form line (the quantity: [`crate::BENDING`], [`crate::TORSION`]).
    pub colour: Colour,
    /// Whirl of the closed-form mode (its line pattern).
    pub whirl: Whirl,
    /// The rigid part of the discrete values, drawn as a line in [`crate::RIGID`].
    pub rigid: Option<ProfilePoints>,
    /// Notes written in the legend box, one per line, below its entries.
    pub notes: Vec<String>,
}

/// Thesis Figs. 6.4-6.8: profiles along the beam, closed form as lines, the bodies of the
/// finite-element model as markers, one panel per quantity.
/// The panels fill `columns` columns row by row.
pub fn beam_profiles_figure(
    name: &str,
    title: &str,
    profiles: &[BeamProfile],
    columns: usize,
) -> BuiltFigure {
    let cols = columns.max(1);
    // Vertical ranges fitted to the data, shared by the panels of a row (the inertial
    // values and the deformation of one quantity compare on one scale).
    let extent = |p: &BeamProfile| {
        let values = p
            .closed_form
            .iter()
            .chain(p.points.iter().flat_map(|q| q.values.iter()))
            .chain(p.rigid.iter().flat_map(|r| r.values.iter()))
            .copied();
        values.fold((0.0f64, 0.0f64), |(lo, hi), v| (lo.min(v), hi.max(v)))
    };
    let row_range: Vec<(f64, f64)> = profiles
        .chunks(cols)
        .map(|row| {
            let (lo, hi) = row
                .iter()
                .map(|p| {
                    let (lo, hi) = extent(p);
                    (lo.min(-p.limit.abs()), hi.max(p.limit.abs()))
                })
                .fold((0.0f64, 0.0f64), |a, b| (a.0.min(b.0), a.1.max(b.1)));
            let span = (hi - lo).max(1e-300);
            (lo - 0.08 * span, hi + 0.08 * span)
        })
        .collect();
    let mut panels = Vec::new();
    let mut table = Table::new(&["quantity", "source", "z_m", "value"]);
    for (i, p) in profiles.iter().enumerate() {
        let l = p.closed_form_z_m.last().copied().unwrap_or(1.0).max(
            p.points
                .iter()
                .flat_map(|q| q.z_m.last())
                .fold(0.0, |a, &b| a.max(b)),
        );
        let mut series = vec![
            zero_line(0.0, l),
            Series {
                label: Some("closed form".into()),
                x_data: p.closed_form_z_m.clone(),
                y_data: p.closed_form.clone(),
                style: SeriesStyle::line(p.colour, whirl_dash(p.whirl)),
            },
        ];
        for q in &p.points {
            series.push(Series {
                label: Some(q.label.clone()),
                x_data: q.z_m.clone(),
                y_data: q.values.clone(),
                style: SeriesStyle::markers(q.colour, q.marker),
            });
            for (z, v) in q.z_m.iter().zip(&q.values) {
                table.push(vec![p.key.clone(), q.label.clone(), num(*z), sci(*v)]);
            }
        }
        if let Some(r) = &p.rigid {
            series.push(Series {
                label: Some(r.label.clone()),
                x_data: r.z_m.clone(),
                y_data: r.values.clone(),
                style: SeriesStyle::line(r.colour, Dash::Solid),
            });
            for (z, v) in r.z_m.iter().zip(&r.values) {
                table.push(vec![p.key.clone(), r.label.clone(), num(*z), sci(*v)]);
            }
        }
        for (z, v) in p.closed_form_z_m.iter().zip(&p.closed_form) {
            table.push(vec![p.key.clone(), "closed form".into(), num(*z), sci(*v)]);
        }
        for line in &p.notes {
            series.push(Series {
                label: Some(line.clone()),
                x_data: vec![],
                y_data: vec![],
                style: SeriesStyle {
                    dash: None,
                    marker: None,
                    ..SeriesStyle::line(BLACK, Dash::Solid)
                },
            });
        }
        let (y0, y1) = row_range[i / cols];
        panels.push(Panel {
            title: p.title.clone(),
            x_axis: Axis::fixed(Z_LABEL, 0.0, l),
            y_axis: Axis::fixed(p.value_label.as_str(), y0, y1),
            series,
            shapes: Vec::new(),
            equal_aspect: false,
            // Under the plot, so the range fits the data and no curve hides behind it.
            legend: LegendPosition::Below,
        });
    }
    let rows = panels.len().div_ceil(cols).max(1);
    // Room for the legend under each plot: the longest legend of a row.
    let legend_rows: Vec<usize> = profiles
        .chunks(cols)
        .map(|row| {
            row.iter()
                .map(|p| 1 + p.points.len() + usize::from(p.rigid.is_some()) + p.notes.len())
                .max()
                .unwrap_or(1)
        })
        .collect();
    let height = legend_rows
        .iter()
        .map(|&n| 420 + 25 * n as u32)
        .sum::<u32>();
    BuiltFigure {
        figure: Figure {
            name: name.into(),
            title: title.into(),
            width_px: 1100 + 700 * (cols as u32 - 1),
            height_px: height + 60,
            grid: (rows, cols),
            panels,
        },
        table,
    }
}

/// Thesis Fig. 6.9: the rotor-shaft tip over one period, closed form as a line with the
/// sense of travel, a second path (the finite-element integration, `data.overlay`) as
/// markers at most 40 of its samples (the CSV has them all). `unit` names the unit of the
/// values, e.g. `"µrad"`.
pub fn fe_tip_path_figure(name: &str, title: &str, data: &TipPathData, unit: &str) -> BuiltFigure {
    let colour = mode_colour(data.mode);
    let mut series = vec![Series {
        label: Some("closed form".into()),
        x_data: data.b2_rad.clone(),
        y_data: data.b3_rad.clone(),
        style: SeriesStyle::line(colour, whirl_dash(data.whirl)),
    }];
    let mut shapes = Vec::new();
    let n = data.b2_rad.len().min(data.b3_rad.len());
    if n >= 4 {
        for q in 0..4 {
            let i = (q * (n - 1)) / 4 + (n - 1) / 8;
            let j = (i + 1).min(n - 1);
            shapes.push(Shape::Arrowhead {
                at: (data.b2_rad[j], data.b3_rad[j]),
                direction: (
                    data.b2_rad[j] - data.b2_rad[i],
                    data.b3_rad[j] - data.b3_rad[i],
                ),
                colour,
                size_px: 20,
            });
        }
        shapes.push(Shape::Dot {
            at: (data.b2_rad[0], data.b3_rad[0]),
            radius_px: 6,
            colour: BLACK,
            filled: true,
        });
        shapes.push(Shape::Label {
            text: "t = 0".into(),
            at: (data.b2_rad[0], data.b3_rad[0]),
            size_px: style::NOTE_PX,
            colour: BLACK,
        });
    }
    let mut table = Table::new(&["t_s", "closed_b2", "closed_b3", "fe_b2", "fe_b3"]);
    let mut b2: Vec<f64> = data.b2_rad.clone();
    let mut b3: Vec<f64> = data.b3_rad.clone();
    if let Some(o) = &data.overlay {
        let m = o.b2_rad.len().min(o.b3_rad.len());
        let stride = m.div_ceil(40).max(1);
        let pick = |v: &[f64]| v.iter().step_by(stride).copied().collect::<Vec<_>>();
        series.push(Series {
            label: Some(o.label.clone()),
            x_data: pick(&o.b2_rad[..m]),
            y_data: pick(&o.b3_rad[..m]),
            style: SeriesStyle::markers(BLACK, LUMPED_MARKER),
        });
        b2.extend(&o.b2_rad);
        b3.extend(&o.b3_rad);
    }
    for i in 0..n {
        let (fb2, fb3) = match &data.overlay {
            Some(o) if i < o.b2_rad.len().min(o.b3_rad.len()) => {
                (sci(o.b2_rad[i]), sci(o.b3_rad[i]))
            }
            _ => (String::new(), String::new()),
        };
        table.push(vec![
            num(data.t_s.get(i).copied().unwrap_or(f64::NAN)),
            sci(data.b2_rad[i]),
            sci(data.b3_rad[i]),
            fb2,
            fb3,
        ]);
    }
    // The undeformed shaft.
    shapes.push(centre_cross(GREY));
    shapes.push(Shape::Label {
        text: "undeformed shaft (+)".into(),
        at: (0.0, 0.0),
        size_px: style::NOTE_PX,
        colour: GREY,
    });
    // Each axis fitted on its own: the path is a narrow ellipse (twist amplitudes are far
    // smaller than slopes), so the scales differ, as in the thesis' figure.
    let (x0, x1) = symmetric(b2.into_iter());
    let (y0, y1) = symmetric(b3.into_iter());
    BuiltFigure {
        figure: Figure {
            name: name.into(),
            title: title.into(),
            width_px: 1100,
            height_px: 900,
            grid: (1, 1),
            panels: vec![Panel {
                title: format!(
                    "seen from +b1 (spin Ω = {:.0} rad/s counter-clockwise), mode {}: {:.3} Hz",
                    data.spin_rad_s, data.mode, data.frequency_hz
                ),
                x_axis: Axis::fixed(format!("b2: ψ(L,t) [{unit}]  (scales differ)"), x0, x1),
                y_axis: Axis::fixed(
                    format!("b3: −u_{{1}}′(L,t) [{unit}]"),
                    y0,
                    y1 + 0.25 * (y1 - y0),
                ),
                series,
                shapes,
                equal_aspect: false,
                legend: LegendPosition::UpperRight,
            }],
        },
        table,
    }
}
