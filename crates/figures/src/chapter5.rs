//! Chapter 5 figures, closed form: the first two frequencies against spin (Figs. 5.3-5.4),
//! the first five mode shapes at 1000 rad/s (Figs. 5.5-5.9) and the rotor-shaft tip paths
//! (Fig. 5.10), computed with `gyrobeam-pde` and `gyrobeam-campbell`.

use gyrobeam_pde::{ModeShape, Model, Whirl};
use gyrobeam_plot::style::{Colour, Dash, BLACK, GREY};
use gyrobeam_plot::{
    Anchor, Axis, Figure, LegendPosition, Panel, Series, SeriesStyle, Shape, Table,
};

use crate::campbell::{branch_series, closed_form_sweep, FrequencyBranch};
use crate::data::MODE_SHAPE_SPIN_RAD_S;
use crate::error::{self, FiguresError};
use crate::layout::{
    mode_colour, num, sci, text, whirl_dash, whirl_legend, zero_line, BuiltFigure, BENDING,
    FREQ_LABEL, LUMPED_MARKER, SPIN_LABEL, TORSION, Z_LABEL,
};

/// "solid" or "dashed", for legends that state the line code.
pub(crate) fn dash_word(dash: Dash) -> &'static str {
    match dash {
        Dash::Solid => "solid",
        Dash::Dashed => "dashed",
        Dash::Dotted => "dotted",
    }
}

/// Thesis Figs. 5.3 (`mode` 1) and 5.4 (`mode` 2): one closed-form branch over the Chapter
/// 5 spin range; `thesis` names the printed figure.
pub fn frequency_against_spin(
    name: &str,
    thesis: &str,
    model: &Model,
    mode: usize,
) -> Result<BuiltFigure, FiguresError> {
    let d = closed_form_sweep(model, name, mode)?;
    let branch = FrequencyBranch::from_diagram(&d).remove(mode - 1);
    let what = if mode == 1 {
        "first natural frequency (nutation branch)"
    } else {
        "second natural frequency"
    };
    Ok(frequency_figure(
        name,
        &format!("{thesis}: {what} against spin"),
        &branch,
    ))
}

/// The closed-form mode `mode` (1-based) at [`MODE_SHAPE_SPIN_RAD_S`].
fn mode_at(model: &Model, name: &str, mode: usize) -> Result<ModeShape, FiguresError> {
    let freqs = gyrobeam_campbell::natural_frequencies(model, MODE_SHAPE_SPIN_RAD_S, mode)
        .map_err(error::campbell(name))?;
    let f = freqs.get(mode - 1).ok_or(FiguresError::Data {
        figure: name.to_string(),
        message: format!("mode {mode} not found"),
    })?;
    ModeShape::new(model, MODE_SHAPE_SPIN_RAD_S, f.omega_rad_s).map_err(error::pde(name))
}

/// Thesis Figs. 5.5-5.9: closed-form mode `mode` at [`MODE_SHAPE_SPIN_RAD_S`], 201 stations.
pub fn mode_shape(
    name: &str,
    thesis: &str,
    model: &Model,
    mode: usize,
) -> Result<BuiltFigure, FiguresError> {
    let shape = mode_at(model, name, mode)?;
    let data = ModeShapeData::from_mode_shape(mode, &shape, 201);
    Ok(mode_shape_figure(name, thesis, &data))
}

/// Thesis Fig. 5.10: the tip paths of the first five modes at [`MODE_SHAPE_SPIN_RAD_S`].
pub fn tip_paths(name: &str, thesis: &str, model: &Model) -> Result<BuiltFigure, FiguresError> {
    let freqs = gyrobeam_campbell::natural_frequencies(model, MODE_SHAPE_SPIN_RAD_S, 5)
        .map_err(error::campbell(name))?;
    let mut paths = Vec::new();
    for f in &freqs {
        let shape = ModeShape::new(model, MODE_SHAPE_SPIN_RAD_S, f.omega_rad_s)
            .map_err(error::pde(name))?;
        paths.push(TipPathData::from_mode_shape(f.index, &shape, 120));
    }
    Ok(tip_path_figure(
        name,
        &format!(
            "{thesis}: motion of the tip of the rotor shaft at Ω = {MODE_SHAPE_SPIN_RAD_S:.0} rad/s (unit shaft length, unit modal mass)"
        ),
        &paths,
    ))
}

/// A mode shape sampled along the beam (thesis Figs. 5.5-5.9).
#[derive(Debug, Clone, PartialEq)]
pub struct ModeShapeData {
    /// Mode number.
    pub mode: usize,
    /// Spin rate [rad/s].
    pub spin_rad_s: f64,
    /// Natural frequency \[Hz\].
    pub frequency_hz: f64,
    /// Whirl direction.
    pub whirl: Whirl,
    /// Stations along the beam \[m\].
    pub z_m: Vec<f64>,
    /// In-plane bending $f(z)$ \[m\] ($u_1 = f\cos\omega t$).
    pub bending_m: Vec<f64>,
    /// Torsion $g(z)$ \[rad\] ($\psi = g\sin\omega t$, $h = -i g$).
    pub torsion_rad: Vec<f64>,
    /// Finite-element body values to overlay, when available.
    pub fe_bodies: Option<BodyShape>,
}

/// Discrete mode-shape values at the bodies of a lumped model.
#[derive(Debug, Clone, PartialEq)]
pub struct BodyShape {
    /// Legend text, e.g. `"15-body FE model"`.
    pub label: String,
    /// Body positions \[m\].
    pub z_m: Vec<f64>,
    /// Bending at the bodies \[m\].
    pub bending_m: Vec<f64>,
    /// Torsion at the bodies \[rad\].
    pub torsion_rad: Vec<f64>,
}

impl ModeShapeData {
    /// Samples `shape` at `points >= 2` evenly spaced stations from 0 to $L$.
    pub fn from_mode_shape(mode: usize, shape: &ModeShape, points: usize) -> Self {
        let points = points.max(2);
        let l = shape.length_m();
        let z_m: Vec<f64> = (0..points)
            .map(|i| l * i as f64 / (points - 1) as f64)
            .collect();
        ModeShapeData {
            mode,
            spin_rad_s: shape.spin_rad_s(),
            frequency_hz: shape.frequency_hz(),
            whirl: shape.whirl(),
            bending_m: z_m.iter().map(|&z| shape.bending(z)).collect(),
            torsion_rad: z_m.iter().map(|&z| shape.torsion(z)).collect(),
            z_m,
            fe_bodies: None,
        }
    }
}

/// The path of the rotor-shaft tip over one period (thesis Fig. 5.10).
#[derive(Debug, Clone, PartialEq)]
pub struct TipPathData {
    /// Mode number.
    pub mode: usize,
    /// Spin rate [rad/s].
    pub spin_rad_s: f64,
    /// Natural frequency \[Hz\].
    pub frequency_hz: f64,
    /// Whirl direction (forward = the sense of the spin about $+\hat b_1$).
    pub whirl: Whirl,
    /// Sample times over one period \[s\], increasing.
    pub t_s: Vec<f64>,
    /// Tip displacement along $\hat b_2$, $\psi(L,t)$ \[rad\] (unit shaft length).
    pub b2_rad: Vec<f64>,
    /// Tip displacement along $\hat b_3$, $-u_1'(L,t)$ \[rad\].
    pub b3_rad: Vec<f64>,
    /// Another path to overlay (e.g. the FE integration of thesis Fig. 6.9).
    pub overlay: Option<TipOverlay>,
}

/// A second tip path drawn over the closed form.
#[derive(Debug, Clone, PartialEq)]
pub struct TipOverlay {
    /// Legend text.
    pub label: String,
    /// Along $\hat b_2$ \[rad\].
    pub b2_rad: Vec<f64>,
    /// Along $\hat b_3$ \[rad\].
    pub b3_rad: Vec<f64>,
}

impl TipPathData {
    /// Samples [`ModeShape::tip_path`] at `samples >= 8` instants over one period.
    pub fn from_mode_shape(mode: usize, shape: &ModeShape, samples: usize) -> Self {
        let samples = samples.max(8);
        let period = shape.period_s();
        let t_s: Vec<f64> = (0..=samples)
            .map(|k| period * k as f64 / samples as f64)
            .collect();
        let (b2_rad, b3_rad) = t_s.iter().map(|&t| shape.tip_path(t)).unzip();
        TipPathData {
            mode,
            spin_rad_s: shape.spin_rad_s(),
            frequency_hz: shape.frequency_hz(),
            whirl: shape.whirl(),
            t_s,
            b2_rad,
            b3_rad,
            overlay: None,
        }
    }
}

/// Thesis Figs. 5.3 and 5.4: one mode's frequency against spin.
pub fn frequency_figure(name: &str, title: &str, branch: &FrequencyBranch) -> BuiltFigure {
    let mut series = branch_series(branch, mode_colour(branch.mode));
    let backward = branch.whirl.contains(&Whirl::Backward);
    series.extend(whirl_legend(backward));
    let fmax = branch.frequency_hz.iter().copied().fold(0.0, f64::max);
    let fmin = branch.frequency_hz.iter().copied().fold(fmax, f64::min);
    // Fig. 5.3 starts at 0 Hz: keep 0 on the axis for any branch that reaches it.
    // A branch at 0 Hz throughout (no rotor: mode 1 is the rigid rotation at every spin)
    // gets a 1 Hz axis, a constant one a span of a tenth of its value.
    let y_axis = if fmin <= 0.0 {
        let top = if fmax > 0.0 { fmax } else { 1.0 };
        Axis::fixed(FREQ_LABEL, -0.08 * top, top * 1.12)
    } else {
        let span = (fmax - fmin).max(0.1 * fmax);
        Axis::fixed(FREQ_LABEL, fmin - 0.08 * span, fmax + 0.2 * span)
    };
    let mut shapes = Vec::new();
    for j in [0, branch.spin_rad_s.len().saturating_sub(1)] {
        if let (Some(&x), Some(&y)) = (branch.spin_rad_s.get(j), branch.frequency_hz.get(j)) {
            shapes.push(Shape::Dot {
                at: (x, y),
                radius_px: 6,
                colour: mode_colour(branch.mode),
                filled: true,
            });
            // Both branches rise with spin: the start label goes below right of the curve,
            // the end label above left of it.
            let (off, anchor) = if j == 0 {
                ((16, 20), Anchor::Left)
            } else {
                ((-16, -24), Anchor::Right)
            };
            shapes.push(text(
                format!("{y:.3} Hz at {x:.0} rad/s"),
                (x, y),
                off,
                anchor,
            ));
        }
    }
    let mut table = Table::new(&["spin_rad_s", "frequency_hz", "whirl"]);
    for j in 0..branch.spin_rad_s.len() {
        table.push(vec![
            num(branch.spin_rad_s[j]),
            sci(branch.frequency_hz[j]),
            branch.whirl[j].to_string(),
        ]);
    }
    BuiltFigure {
        figure: Figure {
            name: name.into(),
            title: title.into(),
            width_px: 1100,
            height_px: 720,
            grid: (1, 1),
            panels: vec![Panel {
                title: String::new(),
                x_axis: Axis::auto(SPIN_LABEL),
                y_axis,
                series,
                shapes,
                equal_aspect: false,
                legend: LegendPosition::UpperLeft,
            }],
        },
        table,
    }
}

fn ordinal(n: usize) -> &'static str {
    ["zeroth", "first", "second", "third", "fourth", "fifth"]
        .get(n)
        .copied()
        .unwrap_or("next")
}

/// Thesis Figs. 5.5-5.9: bending $f(z)$ above, torsion $g(z)$ below.
pub fn mode_shape_figure(name: &str, thesis_figure: &str, data: &ModeShapeData) -> BuiltFigure {
    let l = data.z_m.last().copied().unwrap_or(1.0);
    let whirl_note = match data.whirl {
        Whirl::Forward => "forward whirl",
        Whirl::Backward => "backward whirl",
        Whirl::None => "no whirl",
    };
    let mut panels = Vec::new();
    // Colour tells the quantity, the line pattern the mode's whirl (both panels alike).
    let dash = whirl_dash(data.whirl);
    let parts: [(&str, &str, &Vec<f64>, Colour, Dash); 2] = [
        (
            "in-plane bending f(z) [m]",
            "bending: u_{1}(z, t) = f(z) cos ωt",
            &data.bending_m,
            BENDING,
            dash,
        ),
        (
            "torsion g(z) [rad]",
            "torsion: ψ(z, t) = g(z) sin ωt  (h = −i g)",
            &data.torsion_rad,
            TORSION,
            dash,
        ),
    ];
    for (i, (ylabel, title, values, colour, dash)) in parts.into_iter().enumerate() {
        let mut series = vec![
            zero_line(data.z_m.first().copied().unwrap_or(0.0), l),
            Series {
                label: Some(format!("closed form ({whirl_note}: {})", dash_word(dash))),
                x_data: data.z_m.clone(),
                y_data: values.clone(),
                style: SeriesStyle::line(colour, dash),
            },
        ];
        if let Some(fe) = &data.fe_bodies {
            series.push(Series {
                label: Some(fe.label.clone()),
                x_data: fe.z_m.clone(),
                y_data: if i == 0 {
                    fe.bending_m.clone()
                } else {
                    fe.torsion_rad.clone()
                },
                style: SeriesStyle::markers(colour, LUMPED_MARKER),
            });
        }
        let (lo, hi) = values
            .iter()
            .fold((0.0f64, 0.0f64), |(a, b), &v| (a.min(v), b.max(v)));
        let span = (hi - lo).max(1e-12);
        let y_axis = Axis::fixed(ylabel, lo - 0.1 * span, hi + 0.32 * span);
        let tip = values.last().copied().unwrap_or(0.0);
        panels.push(Panel {
            title: title.into(),
            x_axis: Axis::fixed(Z_LABEL, 0.0, l),
            y_axis,
            series,
            shapes: vec![
                Shape::Dot {
                    at: (l, tip),
                    radius_px: 7,
                    colour: BLACK,
                    filled: true,
                },
                Shape::Label {
                    text: "rotor".into(),
                    at: (l, tip),
                    size_px: gyrobeam_plot::style::NOTE_PX,
                    colour: BLACK,
                },
            ],
            equal_aspect: false,
            legend: LegendPosition::UpperLeft,
        });
    }
    let mut table = Table::new(&["z_m", "bending_m", "torsion_rad"]);
    for i in 0..data.z_m.len() {
        table.push(vec![
            num(data.z_m[i]),
            sci(data.bending_m[i]),
            sci(data.torsion_rad[i]),
        ]);
    }
    BuiltFigure {
        figure: Figure {
            name: name.into(),
            title: format!(
                "{thesis_figure}: {} mode at Ω = {:.0} rad/s, {:.4} Hz, {whirl_note}",
                ordinal(data.mode),
                data.spin_rad_s,
                data.frequency_hz
            ),
            width_px: 1100,
            height_px: 900,
            grid: (2, 1),
            panels,
        },
        table,
    }
}

/// Thesis Fig. 5.10: the tip of the rotor shaft, one panel per mode, seen from $+\hat b_1$
/// ($\hat b_2$ right, $\hat b_3$ up), with arrows along the sense of travel and a key panel
/// showing the spin.
pub fn tip_path_figure(name: &str, title: &str, paths: &[TipPathData]) -> BuiltFigure {
    let mut panels = Vec::new();
    let mut table = Table::new(&["mode", "frequency_hz", "whirl", "t_s", "b2_rad", "b3_rad"]);
    for p in paths {
        let colour = mode_colour(p.mode);
        let mut series = vec![Series {
            label: None,
            x_data: p.b2_rad.clone(),
            y_data: p.b3_rad.clone(),
            style: SeriesStyle::line(colour, whirl_dash(p.whirl)),
        }];
        let mut shapes = Vec::new();
        // Arrowheads along the sampled path, pointing from one sample to the next: the
        // sense of travel comes from the data's time order.
        let n = p.b2_rad.len().min(p.b3_rad.len());
        // A thin ellipse gets two smaller arrowheads, so they do not overlap.
        let span = |v: &[f64]| v.iter().fold(0.0f64, |a, x| a.max(x.abs()));
        let thin =
            span(&p.b2_rad).min(span(&p.b3_rad)) < 0.25 * span(&p.b2_rad).max(span(&p.b3_rad));
        let (quarters, head_px): (&[usize], u32) = if thin {
            (&[0, 2], 14)
        } else {
            (&[0, 1, 2, 3], 20)
        };
        if n >= 4 {
            for &q in quarters {
                let i = (q * (n - 1)) / 4 + (n - 1) / 8;
                let j = (i + 1).min(n - 1);
                let dir = (p.b2_rad[j] - p.b2_rad[i], p.b3_rad[j] - p.b3_rad[i]);
                shapes.push(Shape::Arrowhead {
                    at: (p.b2_rad[j], p.b3_rad[j]),
                    direction: dir,
                    colour,
                    size_px: head_px,
                });
            }
            shapes.push(Shape::Dot {
                at: (p.b2_rad[0], p.b3_rad[0]),
                radius_px: 6,
                colour: BLACK,
                filled: true,
            });
            shapes.push(Shape::Label {
                text: "t = 0".into(),
                at: (p.b2_rad[0], p.b3_rad[0]),
                size_px: gyrobeam_plot::style::NOTE_PX,
                colour: BLACK,
            });
        }
        if let Some(o) = &p.overlay {
            series.push(Series {
                label: Some(o.label.clone()),
                x_data: o.b2_rad.clone(),
                y_data: o.b3_rad.clone(),
                style: SeriesStyle::markers(BLACK, LUMPED_MARKER),
            });
        }
        // The undeformed shaft (explained in the key panel).
        shapes.push(centre_cross(GREY));
        let whirl = match p.whirl {
            Whirl::Forward => "forward",
            Whirl::Backward => "backward",
            Whirl::None => "no whirl",
        };
        let amax = p
            .b2_rad
            .iter()
            .chain(&p.b3_rad)
            .fold(0.0f64, |a, v| a.max(v.abs()))
            .max(1e-12);
        let r = 1.3 * amax;
        panels.push(Panel {
            title: format!("mode {}: {:.3} Hz, {whirl}", p.mode, p.frequency_hz),
            x_axis: Axis::fixed("b2: ψ(L,t) [rad]", -r, r),
            y_axis: Axis::fixed("b3: −u_{1}′(L,t) [rad]", -r, r),
            series,
            shapes,
            equal_aspect: true,
            legend: if p.overlay.is_some() {
                LegendPosition::UpperRight
            } else {
                LegendPosition::None
            },
        });
        for i in 0..n {
            table.push(vec![
                p.mode.to_string(),
                sci(p.frequency_hz),
                p.whirl.to_string(),
                sci(p.t_s[i]),
                sci(p.b2_rad[i]),
                sci(p.b3_rad[i]),
            ]);
        }
    }
    panels.push(tip_key_panel(paths.first().map_or(0.0, |p| p.spin_rad_s)));
    let cols = 3;
    let rows = panels.len().div_ceil(cols);
    BuiltFigure {
        figure: Figure {
            name: name.into(),
            title: title.into(),
            width_px: 1400,
            height_px: 470 * rows as u32 + 60,
            grid: (rows, cols),
            panels,
        },
        table,
    }
}

/// The key of Fig. 5.10: the view from $+\hat b_1$ and the sense of the spin.
fn tip_key_panel(spin_rad_s: f64) -> Panel {
    let mut shapes = vec![
        Shape::Arrow {
            from: (-0.9, -0.9),
            to: (-0.2, -0.9),
            colour: BLACK,
            width_px: 2,
        },
        Shape::Arrow {
            from: (-0.9, -0.9),
            to: (-0.9, -0.2),
            colour: BLACK,
            width_px: 2,
        },
        text("b2", (-0.2, -0.9), (8, 0), Anchor::Left),
        text("b3", (-0.9, -0.2), (0, -16), Anchor::Centre),
        Shape::Dot {
            at: (-0.9, -0.9),
            radius_px: 9,
            colour: BLACK,
            filled: false,
        },
        Shape::Dot {
            at: (-0.9, -0.9),
            radius_px: 3,
            colour: BLACK,
            filled: true,
        },
        text("b1 (towards you)", (-0.9, -0.9), (0, 24), Anchor::Left),
    ];
    // Spin: a counter-clockwise arc, its label below it.
    let (cx, cy, r) = (0.45, -0.05, 0.3);
    let arc: Vec<(f64, f64)> = (0..=40)
        .map(|k| {
            let a = -1.2 + 5.0 * k as f64 / 40.0;
            (cx + r * a.cos(), cy + r * a.sin())
        })
        .collect();
    let end = arc[arc.len() - 1];
    let before = arc[arc.len() - 2];
    shapes.push(Shape::Polyline {
        points: arc,
        colour: BLACK,
        dash: Dash::Solid,
        width_px: 3,
    });
    shapes.push(Shape::Arrowhead {
        at: end,
        direction: (end.0 - before.0, end.1 - before.1),
        colour: BLACK,
        size_px: 20,
    });
    shapes.push(text(
        format!("spin Ω = {spin_rad_s:.0} rad/s"),
        (cx, cy - r),
        (0, 26),
        Anchor::Centre,
    ));
    for (i, line) in [
        "seen from +b1: spin counter-clockwise",
        "solid: forward whirl (with the spin)",
        "dashed: backward whirl (against it)",
        "arrows: sense of travel of the tip",
        "grey cross: the undeformed shaft",
    ]
    .into_iter()
    .enumerate()
    {
        shapes.push(text(line, (-1.0, 1.0), (0, 28 * i as i32), Anchor::Left));
    }
    Panel {
        title: "key".into(),
        x_axis: Axis::hidden(-1.05, 1.05),
        y_axis: Axis::hidden(-1.15, 1.1),
        // (not equal-aspect: the text lines are placed in pixels from the top left)
        series: vec![],
        shapes,
        equal_aspect: false,
        legend: LegendPosition::None,
    }
}

/// A small cross at the origin: the undeformed shaft in the tip-path figures.
pub(crate) fn centre_cross(colour: Colour) -> Shape {
    Shape::Text {
        text: "+".into(),
        at: (0.0, 0.0),
        offset_px: (0, 0),
        anchor: Anchor::Centre,
        size_px: 26,
        colour,
    }
}
