//! Layout of the finite-element figures of Chapter 6 (thesis Figs. 6.2-6.9) from plain
//! data: finite-element values are markers, closed-form values are lines, and the table
//! holds every number drawn.

use gyrobeam_plot::style::{self, palette, Dash, Marker, BLACK, GREY};
use gyrobeam_plot::{
    Anchor, Axis, Figure, LegendPosition, Panel, Series, SeriesStyle, Shape, Table,
};

use crate::chapter5::TipPathData;
use crate::layout::{num, sci, symmetric, zero_line, BuiltFigure, Z_LABEL};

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
    /// Vertical axis title with unit, e.g. `"u1 [kg^-1/2]"`.
    pub value_label: String,
    /// Beam length \[m\] (the horizontal axis runs from 0 to it).
    pub beam_length_m: f64,
    /// The modes, one panel each, top to bottom.
    pub modes: Vec<BodyModeShape>,
}

/// Thesis Figs. 6.2 and 6.3: the first nonzero-frequency real modes of the lumped model,
/// one panel per mode, the bodies as markers joined by straight lines.
pub fn body_modes_figure(name: &str, title: &str, data: &BodyModesData) -> BuiltFigure {
    let l = data.beam_length_m;
    let mut panels = Vec::new();
    let mut table = Table::new(&["mode", "frequency_hz", "body", "z_m", "value"]);
    for (k, m) in data.modes.iter().enumerate() {
        let colour = palette(k);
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
                        marker: Some(Marker::Circle),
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
    /// Half-range of the vertical axis (the same for a series of figures, so they compare).
    pub limit: f64,
}

/// Thesis Figs. 6.4-6.8: profiles along the beam, closed form as lines, the bodies of the
/// finite-element model as markers, one panel per quantity.
pub fn beam_profiles_figure(name: &str, title: &str, profiles: &[BeamProfile]) -> BuiltFigure {
    const MARKERS: [Marker; 3] = [Marker::HollowCircle, Marker::Square, Marker::Triangle];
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
                style: SeriesStyle::line(
                    palette(i),
                    if i == 0 { Dash::Solid } else { Dash::Dashed },
                ),
            },
        ];
        for (k, q) in p.points.iter().enumerate() {
            series.push(Series {
                label: Some(q.label.clone()),
                x_data: q.z_m.clone(),
                y_data: q.values.clone(),
                style: SeriesStyle::markers(
                    if k == 0 { BLACK } else { palette(k + 2) },
                    MARKERS[k % MARKERS.len()],
                ),
            });
            for (z, v) in q.z_m.iter().zip(&q.values) {
                table.push(vec![p.key.clone(), q.label.clone(), num(*z), sci(*v)]);
            }
        }
        for (z, v) in p.closed_form_z_m.iter().zip(&p.closed_form) {
            table.push(vec![p.key.clone(), "closed form".into(), num(*z), sci(*v)]);
        }
        let lim = p.limit.abs().max(1e-300);
        panels.push(Panel {
            title: p.title.clone(),
            x_axis: Axis::fixed(Z_LABEL, 0.0, l),
            // Room above the curves for the legend.
            y_axis: Axis::fixed(p.value_label.as_str(), -lim, 1.55 * lim),
            series,
            shapes: vec![],
            equal_aspect: false,
            legend: LegendPosition::UpperLeft,
        });
    }
    let rows = panels.len().max(1);
    BuiltFigure {
        figure: Figure {
            name: name.into(),
            title: title.into(),
            width_px: 1100,
            height_px: 420 * rows as u32 + 70,
            grid: (rows, 1),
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
    let colour = palette(0);
    let mut series = vec![Series {
        label: Some("closed form".into()),
        x_data: data.b2_rad.clone(),
        y_data: data.b3_rad.clone(),
        style: SeriesStyle::line(colour, Dash::Solid),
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
        shapes.push(Shape::Text {
            text: "t = 0".into(),
            at: (data.b2_rad[0], data.b3_rad[0]),
            offset_px: (12, 16),
            anchor: Anchor::Left,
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
            style: SeriesStyle::markers(BLACK, Marker::HollowCircle),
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
    // Centre of the closed-form path.
    series.push(Series {
        label: None,
        x_data: vec![0.0],
        y_data: vec![0.0],
        style: SeriesStyle::markers(GREY, Marker::Diamond),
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
                y_axis: Axis::fixed(format!("b3: −u1′(L,t) [{unit}]"), y0, y1 + 0.25 * (y1 - y0)),
                series,
                shapes,
                equal_aspect: false,
                legend: LegendPosition::UpperRight,
            }],
        },
        table,
    }
}
