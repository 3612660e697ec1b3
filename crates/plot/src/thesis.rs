//! The thesis' figures: plain-data inputs built from the `pde` and `campbell` types, the
//! figure builders, and the catalogue of figure names.
//!
//! Each builder takes plain data (`Vec<f64>` series with units in the field names), so the
//! finite-element results of Chapter 6 are passed in the same way: the `Option` fields
//! (`fe_fifteen_body`, `fe_converged`, `fe_bodies`, `overlay`) are drawn as markers over the
//! closed form when they are `Some`, and the Chapter 6 figures are laid out by
//! [`crate::chapter6`] from data the caller computes with `gyrobeam-fe`.

use gyrobeam_campbell::{sweep, CampbellDiagram, SpinSpec, SweepOptions};
use gyrobeam_pde::{ModeShape, Model, Whirl};

use crate::figure::{Anchor, Axis, Figure, LegendPosition, Panel, Series, SeriesStyle, Shape};
use crate::style::{self, palette, Colour, Dash, Marker, BLACK, GREY};
use crate::PlotError;

/// Line pattern that marks the whirl direction in every figure: solid forward, dashed
/// backward (so whirl reads without colour).
pub fn whirl_dash(whirl: Whirl) -> Dash {
    match whirl {
        Whirl::Backward => Dash::Dashed,
        _ => Dash::Solid,
    }
}

/// One branch of a Campbell diagram: a mode's frequency against spin.
#[derive(Debug, Clone, PartialEq)]
pub struct FrequencyBranch {
    /// Mode number (1 = nutation branch).
    pub mode: usize,
    /// Spin rates [rad/s].
    pub spin_rad_s: Vec<f64>,
    /// Natural frequency at each spin \[Hz\].
    pub frequency_hz: Vec<f64>,
    /// Whirl at each spin.
    pub whirl: Vec<Whirl>,
}

impl FrequencyBranch {
    /// The branches of a computed Campbell diagram, mode 1 first.
    pub fn from_diagram(diagram: &CampbellDiagram) -> Vec<Self> {
        let modes = diagram.frequencies.first().map_or(0, Vec::len);
        (0..modes)
            .map(|k| FrequencyBranch {
                mode: k + 1,
                spin_rad_s: diagram.spin_rad_s.clone(),
                frequency_hz: diagram
                    .frequencies
                    .iter()
                    .map(|r| r[k].frequency_hz)
                    .collect(),
                whirl: diagram.frequencies.iter().map(|r| r[k].whirl).collect(),
            })
            .collect()
    }

    /// Splits the branch into runs of one whirl direction for drawing. A point without
    /// whirl (zero spin) joins the run after it; neighbouring runs share their end point so
    /// the curve stays continuous.
    pub fn whirl_runs(&self) -> Vec<(Whirl, Vec<f64>, Vec<f64>)> {
        let n = self.spin_rad_s.len().min(self.frequency_hz.len());
        let mut resolved: Vec<Whirl> = self.whirl.iter().copied().take(n).collect();
        resolved.resize(n, Whirl::None);
        let mut next = Whirl::None;
        for w in resolved.iter_mut().rev() {
            if *w == Whirl::None {
                *w = next;
            } else {
                next = *w;
            }
        }
        let mut runs: Vec<(Whirl, Vec<f64>, Vec<f64>)> = Vec::new();
        for (j, &w) in resolved.iter().enumerate() {
            let (x, y) = (self.spin_rad_s[j], self.frequency_hz[j]);
            match runs.last_mut() {
                Some(run) if run.0 == w => {
                    run.1.push(x);
                    run.2.push(y);
                }
                Some(run) => {
                    let (px, py) = (*run.1.last().unwrap_or(&x), *run.2.last().unwrap_or(&y));
                    runs.push((w, vec![px, x], vec![py, y]));
                }
                None => runs.push((w, vec![x], vec![y])),
            }
        }
        runs
    }
}

/// The data of the Campbell figure: the closed form and, later, the finite-element models.
#[derive(Debug, Clone, PartialEq)]
pub struct CampbellData {
    /// Closed-form (continuum) branches.
    pub closed_form: Vec<FrequencyBranch>,
    /// The thesis' 15-body finite-element model, when available (drawn as hollow circles).
    pub fe_fifteen_body: Option<Vec<FrequencyBranch>>,
    /// A converged finite-element model, when available (drawn as triangles).
    pub fe_converged: Option<Vec<FrequencyBranch>>,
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

/// The geometry of the lumped (finite-element) model of thesis Fig. 6.1.
#[derive(Debug, Clone, PartialEq)]
pub struct LumpedModelGeometry {
    /// Centre of mass of each rigid body along the beam \[m\].
    pub body_z_m: Vec<f64>,
    /// Mass of each body \[kg\].
    pub body_mass_kg: f64,
    /// Moment of inertia of each body about axis 3 (the beam) [kg m^2].
    pub body_inertia_3_kg_m2: f64,
    /// Index (0-based) of the body carrying the rotor.
    pub rotor_body: usize,
    /// Continuum beam length \[m\], for reference.
    pub beam_length_m: f64,
    /// Rotor mass \[kg\].
    pub rotor_mass_kg: f64,
    /// Rotor spin inertia $I_S$ [kg m^2].
    pub rotor_spin_inertia_kg_m2: f64,
    /// Rotor transverse inertia $I_T$ [kg m^2].
    pub rotor_transverse_inertia_kg_m2: f64,
}

impl LumpedModelGeometry {
    /// The thesis' division of `model` into `bodies` equal rigid bodies $\Delta z = L/n$
    /// apart, the first at $z = 0$ and the rotor collocated with the last (section 6.2: 15
    /// bodies of 10 kg, 2/3 m apart, rotor at 9.333 m).
    pub fn equal_bodies(model: &Model, bodies: usize) -> Self {
        let n = bodies.max(1);
        let l = model.beam().length_m;
        let dz = l / n as f64;
        LumpedModelGeometry {
            body_z_m: (0..n).map(|i| dz * i as f64).collect(),
            body_mass_kg: model.beam().mass_per_length_kg_m * dz,
            body_inertia_3_kg_m2: model.beam().polar_inertia_per_length_kg_m * dz,
            rotor_body: n - 1,
            beam_length_m: l,
            rotor_mass_kg: model.rotor().mass_kg,
            rotor_spin_inertia_kg_m2: model.rotor().spin_inertia_kg_m2,
            rotor_transverse_inertia_kg_m2: model.rotor().transverse_inertia_kg_m2,
        }
    }
}

/// A figure with the numbers behind it.
#[derive(Debug, Clone, PartialEq)]
pub struct BuiltFigure {
    /// What to draw.
    pub figure: Figure,
    /// The numbers behind the figure as CSV (header line first).
    pub csv: String,
}

const SPIN_LABEL: &str = "spin rate Ω [rad/s]";
const FREQ_LABEL: &str = "natural frequency [Hz]";

fn text(s: impl Into<String>, at: (f64, f64), offset_px: (i32, i32), anchor: Anchor) -> Shape {
    Shape::Text {
        text: s.into(),
        at,
        offset_px,
        anchor,
        size_px: style::NOTE_PX,
        colour: BLACK,
    }
}

fn whirl_legend(with_backward: bool) -> Vec<Series> {
    let mut v = vec![Series {
        label: Some("forward whirl".into()),
        x_data: vec![],
        y_data: vec![],
        style: SeriesStyle::line(BLACK, Dash::Solid),
    }];
    if with_backward {
        v.push(Series {
            label: Some("backward whirl".into()),
            x_data: vec![],
            y_data: vec![],
            style: SeriesStyle::line(BLACK, Dash::Dashed),
        });
    }
    v
}

fn branch_series(b: &FrequencyBranch, colour: Colour) -> Vec<Series> {
    b.whirl_runs()
        .into_iter()
        .map(|(w, x, y)| Series {
            label: None,
            x_data: x,
            y_data: y,
            style: SeriesStyle::line(colour, whirl_dash(w)),
        })
        .collect()
}

/// Thesis Figs. 5.3 and 5.4: one mode's frequency against spin.
pub fn frequency_figure(name: &str, title: &str, branch: &FrequencyBranch) -> BuiltFigure {
    let mut series = branch_series(branch, palette(0));
    let backward = branch.whirl.contains(&Whirl::Backward);
    series.extend(whirl_legend(backward));
    let fmax = branch.frequency_hz.iter().copied().fold(0.0, f64::max);
    let fmin = branch.frequency_hz.iter().copied().fold(fmax, f64::min);
    // Fig. 5.3 starts at 0 Hz: keep 0 on the axis for any branch that reaches it.
    let y_axis = if fmin <= 0.0 {
        Axis::fixed(FREQ_LABEL, -0.08 * fmax, fmax * 1.12)
    } else {
        let span = fmax - fmin;
        Axis::fixed(FREQ_LABEL, fmin - 0.08 * span, fmax + 0.2 * span)
    };
    let mut shapes = Vec::new();
    for j in [0, branch.spin_rad_s.len().saturating_sub(1)] {
        if let (Some(&x), Some(&y)) = (branch.spin_rad_s.get(j), branch.frequency_hz.get(j)) {
            shapes.push(Shape::Dot {
                at: (x, y),
                radius_px: 6,
                colour: palette(0),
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
    let mut csv = String::from("spin_rad_s,frequency_hz,whirl\n");
    for j in 0..branch.spin_rad_s.len() {
        csv.push_str(&format!(
            "{},{:e},{}\n",
            branch.spin_rad_s[j], branch.frequency_hz[j], branch.whirl[j]
        ));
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
        csv,
    }
}

/// The Campbell diagram: every closed-form branch, whirl by line pattern, FE overlays by
/// marker; mode numbers at the right-hand end of each branch.
pub fn campbell_figure(data: &CampbellData) -> BuiltFigure {
    let mut series = Vec::new();
    let mut shapes = Vec::new();
    let mut csv = String::from("model,spin_rad_s,mode,frequency_hz,whirl\n");
    let mut fmax: f64 = 0.0;
    let mut smax: f64 = 0.0;
    for (k, b) in data.closed_form.iter().enumerate() {
        series.extend(branch_series(b, palette(k)));
        fmax = b.frequency_hz.iter().copied().fold(fmax, f64::max);
        smax = b.spin_rad_s.iter().copied().fold(smax, f64::max);
        if let (Some(&x), Some(&y)) = (b.spin_rad_s.last(), b.frequency_hz.last()) {
            shapes.push(Shape::Text {
                text: b.mode.to_string(),
                at: (x, y),
                offset_px: (10, 0),
                anchor: Anchor::Left,
                size_px: style::NOTE_PX,
                colour: palette(k),
            });
        }
        push_branch_csv(&mut csv, "closed_form", b);
    }
    let any_backward = data
        .closed_form
        .iter()
        .any(|b| b.whirl.contains(&Whirl::Backward));
    series.extend(whirl_legend(any_backward));
    let overlays = [
        (
            &data.fe_fifteen_body,
            "15-body FE model",
            "fe_15_body",
            Marker::HollowCircle,
        ),
        (
            &data.fe_converged,
            "converged FE model (consistent elements)",
            "fe_converged",
            Marker::Triangle,
        ),
    ];
    for (overlay, label, key, marker) in overlays {
        if let Some(branches) = overlay {
            // Markers in the colour of their closed-form branch; the legend entry in black.
            series.push(Series {
                label: Some(label.to_string()),
                x_data: vec![],
                y_data: vec![],
                style: SeriesStyle::markers(BLACK, marker),
            });
            for (k, b) in branches.iter().enumerate() {
                series.push(Series {
                    label: None,
                    x_data: b.spin_rad_s.clone(),
                    y_data: b.frequency_hz.clone(),
                    style: SeriesStyle::markers(palette(k), marker),
                });
                fmax = b.frequency_hz.iter().copied().fold(fmax, f64::max);
                push_branch_csv(&mut csv, key, b);
            }
        }
    }
    let entries = series.iter().filter(|s| s.label.is_some()).count() as f64;
    let top = (fmax * (1.08 + 0.055 * entries)).max(1e-3);
    let smax = if smax > 0.0 { smax } else { 1.0 };
    BuiltFigure {
        figure: Figure {
            name: "campbell".into(),
            title: format!(
                "Campbell diagram: the first {} modes against spin ({})",
                data.closed_form.len(),
                if data.fe_fifteen_body.is_some() || data.fe_converged.is_some() {
                    "closed form: lines, finite elements: markers"
                } else {
                    "closed form"
                }
            ),
            width_px: 1200,
            height_px: 860,
            grid: (1, 1),
            panels: vec![Panel {
                title: String::new(),
                x_axis: Axis::fixed(SPIN_LABEL, 0.0, smax * 1.07),
                y_axis: Axis::fixed(FREQ_LABEL, 0.0, top),
                series,
                shapes,
                equal_aspect: false,
                legend: LegendPosition::UpperLeft,
            }],
        },
        csv,
    }
}

fn push_branch_csv(csv: &mut String, key: &str, b: &FrequencyBranch) {
    for j in 0..b.spin_rad_s.len().min(b.frequency_hz.len()) {
        let w = b.whirl.get(j).copied().unwrap_or(Whirl::None);
        csv.push_str(&format!(
            "{key},{},{},{:e},{w}\n",
            b.spin_rad_s[j], b.mode, b.frequency_hz[j]
        ));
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
    let zero = |z: &[f64]| Series {
        label: None,
        x_data: vec![z.first().copied().unwrap_or(0.0), l],
        y_data: vec![0.0, 0.0],
        style: SeriesStyle {
            colour: GREY,
            dash: Some(Dash::Solid),
            width_px: 1,
            marker: None,
        },
    };
    let whirl_note = match data.whirl {
        Whirl::Forward => "forward whirl",
        Whirl::Backward => "backward whirl",
        Whirl::None => "no whirl",
    };
    let mut panels = Vec::new();
    let parts: [(&str, &str, &Vec<f64>, Colour, Dash); 2] = [
        (
            "in-plane bending f(z) [m]",
            "bending: u1(z, t) = f(z) cos ωt",
            &data.bending_m,
            palette(0),
            Dash::Solid,
        ),
        (
            "torsion g(z) [rad]",
            "torsion: ψ(z, t) = g(z) sin ωt  (h = −i g)",
            &data.torsion_rad,
            palette(1),
            Dash::Dashed,
        ),
    ];
    for (i, (ylabel, title, values, colour, dash)) in parts.into_iter().enumerate() {
        let mut series = vec![
            zero(&data.z_m),
            Series {
                label: Some("closed form".into()),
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
                style: SeriesStyle::markers(BLACK, Marker::HollowCircle),
            });
        }
        let (lo, hi) = values
            .iter()
            .fold((0.0f64, 0.0f64), |(a, b), &v| (a.min(v), b.max(v)));
        let span = (hi - lo).max(1e-12);
        let y_axis = Axis::fixed(ylabel, lo - 0.1 * span, hi + 0.32 * span);
        let tip = values.last().copied().unwrap_or(0.0);
        // Label the rotor on the side of the tip away from the curve just before it.
        let before = values
            .get(values.len().saturating_sub(1 + values.len() / 12))
            .copied()
            .unwrap_or(tip);
        let label_dy = if before > tip { 20 } else { -20 };
        panels.push(Panel {
            title: title.into(),
            x_axis: Axis::fixed("position along the beam z [m]", 0.0, l),
            y_axis,
            series,
            shapes: vec![
                Shape::Dot {
                    at: (l, tip),
                    radius_px: 7,
                    colour: BLACK,
                    filled: true,
                },
                text("rotor", (l, tip), (-14, label_dy), Anchor::Right),
            ],
            equal_aspect: false,
            legend: if data.fe_bodies.is_some() {
                LegendPosition::UpperLeft
            } else {
                LegendPosition::None
            },
        });
    }
    let mut csv = String::from("z_m,bending_m,torsion_rad\n");
    for i in 0..data.z_m.len() {
        csv.push_str(&format!(
            "{},{:e},{:e}\n",
            data.z_m[i], data.bending_m[i], data.torsion_rad[i]
        ));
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
        csv,
    }
}

/// Thesis Fig. 5.10: the tip of the rotor shaft, one panel per mode, seen from $+\hat b_1$
/// ($\hat b_2$ right, $\hat b_3$ up), with arrows along the sense of travel and a key panel
/// showing the spin.
pub fn tip_path_figure(name: &str, title: &str, paths: &[TipPathData]) -> BuiltFigure {
    let mut panels = Vec::new();
    let mut csv = String::from("mode,frequency_hz,whirl,t_s,b2_rad,b3_rad\n");
    for (k, p) in paths.iter().enumerate() {
        let colour = if p.whirl == Whirl::Backward {
            palette(1)
        } else {
            palette(0)
        };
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
        if n >= 4 {
            for q in 0..4 {
                let i = (q * (n - 1)) / 4 + (n - 1) / 8;
                let j = (i + 1).min(n - 1);
                let dir = (p.b2_rad[j] - p.b2_rad[i], p.b3_rad[j] - p.b3_rad[i]);
                shapes.push(Shape::Arrowhead {
                    at: (p.b2_rad[j], p.b3_rad[j]),
                    direction: dir,
                    colour,
                    size_px: 20,
                });
            }
            shapes.push(Shape::Dot {
                at: (p.b2_rad[0], p.b3_rad[0]),
                radius_px: 6,
                colour: BLACK,
                filled: true,
            });
            shapes.push(text(
                "t = 0",
                (p.b2_rad[0], p.b3_rad[0]),
                (10, 14),
                Anchor::Left,
            ));
        }
        if let Some(o) = &p.overlay {
            series.push(Series {
                label: Some(o.label.clone()),
                x_data: o.b2_rad.clone(),
                y_data: o.b3_rad.clone(),
                style: SeriesStyle::markers(BLACK, Marker::HollowCircle),
            });
        }
        // Centre cross.
        series.push(Series {
            label: None,
            x_data: vec![0.0],
            y_data: vec![0.0],
            style: SeriesStyle::markers(GREY, Marker::Diamond),
        });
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
            y_axis: Axis::fixed("b3: −u1′(L,t) [rad]", -r, r),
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
            csv.push_str(&format!(
                "{},{:e},{},{:e},{:e},{:e}\n",
                p.mode, p.frequency_hz, p.whirl, p.t_s[i], p.b2_rad[i], p.b3_rad[i]
            ));
        }
        let _ = k;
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
        csv,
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

/// Thesis Fig. 6.1: the lumped model drawn from its geometry.
pub fn lumped_model_figure(name: &str, title: &str, g: &LumpedModelGeometry) -> BuiltFigure {
    let n = g.body_z_m.len();
    let dz = if n >= 2 {
        g.body_z_m[1] - g.body_z_m[0]
    } else {
        g.beam_length_m
    };
    let half = 0.2 * dz.min(1.0) / (2.0 / 3.0);
    let mut shapes = Vec::new();
    // Massless beams between the bodies.
    for w in g.body_z_m.windows(2) {
        shapes.push(Shape::Polyline {
            points: vec![(w[0] + half, 0.0), (w[1] - half, 0.0)],
            colour: BLACK,
            dash: Dash::Solid,
            width_px: 3,
        });
    }
    for (i, &z) in g.body_z_m.iter().enumerate() {
        shapes.push(Shape::Rectangle {
            corner_a: (z - half, -half),
            corner_b: (z + half, half),
            fill: Some(style::PALETTE[5]),
            outline: BLACK,
        });
        if i == 0 || i + 1 == n || (i + 1) % 5 == 0 {
            shapes.push(text(
                format!("{}", i + 1),
                (z, -half),
                (0, 16),
                Anchor::Centre,
            ));
        }
    }
    // Rotor on its body: shaft along b1 (up in the drawing) and the disc edge-on.
    if let Some(&zr) = g.body_z_m.get(g.rotor_body) {
        let disc_half = 0.45;
        shapes.push(Shape::Polyline {
            points: vec![(zr, half), (zr, 1.25)],
            colour: BLACK,
            dash: Dash::Solid,
            width_px: 3,
        });
        shapes.push(Shape::Rectangle {
            corner_a: (zr - disc_half, 0.55),
            corner_b: (zr + disc_half, 0.75),
            fill: Some(style::PALETTE[4]),
            outline: BLACK,
        });
        shapes.push(Shape::Arrow {
            from: (zr, 1.25),
            to: (zr, 1.7),
            colour: BLACK,
            width_px: 2,
        });
        shapes.push(text(
            "b1: rotor spin axis, spin Ω",
            (zr, 1.7),
            (0, -16),
            Anchor::Right,
        ));
        shapes.push(text(
            format!(
                "rotor {} kg, IS = {} kg m², IT = {} kg m²",
                g.rotor_mass_kg, g.rotor_spin_inertia_kg_m2, g.rotor_transverse_inertia_kg_m2
            ),
            (zr - disc_half, 0.65),
            (-12, 0),
            Anchor::Right,
        ));
        shapes.push(text(
            format!("on body {} at z = {zr:.3} m", g.rotor_body + 1),
            (zr - disc_half, 0.65),
            (-12, 26),
            Anchor::Right,
        ));
    }
    // Spacing dimension between the first two bodies.
    if n >= 2 {
        let (a, b) = (g.body_z_m[0], g.body_z_m[1]);
        let y = -0.75;
        for z in [a, b] {
            shapes.push(Shape::Polyline {
                points: vec![(z, y - 0.1), (z, y + 0.1)],
                colour: GREY,
                dash: Dash::Solid,
                width_px: 2,
            });
        }
        shapes.push(Shape::Polyline {
            points: vec![(a, y), (b, y)],
            colour: GREY,
            dash: Dash::Solid,
            width_px: 2,
        });
        shapes.push(text(
            format!("Δz = {dz:.4} m: massless beam"),
            (b, y),
            (12, 0),
            Anchor::Left,
        ));
    }
    shapes.push(text(
        format!(
            "{n} rigid bodies of {:.3} kg, I3 = {:.4} kg m² each (body numbers below)",
            g.body_mass_kg, g.body_inertia_3_kg_m2
        ),
        (0.0, -1.25),
        (0, 0),
        Anchor::Left,
    ));
    // Axis triad.
    let o = (-0.2, 1.05);
    shapes.extend([
        Shape::Arrow {
            from: o,
            to: (o.0 + 1.0, o.1),
            colour: BLACK,
            width_px: 2,
        },
        Shape::Arrow {
            from: o,
            to: (o.0, o.1 + 0.6),
            colour: BLACK,
            width_px: 2,
        },
        text("b3 (beam)", (o.0 + 1.0, o.1), (8, 0), Anchor::Left),
        text("b1", (o.0, o.1 + 0.6), (12, 0), Anchor::Left),
        Shape::Dot {
            at: o,
            radius_px: 9,
            colour: BLACK,
            filled: false,
        },
        Shape::Dot {
            at: o,
            radius_px: 3,
            colour: BLACK,
            filled: true,
        },
        text("b2 (out of page)", o, (-4, 24), Anchor::Left),
    ]);
    let mut csv = String::from("body,z_m,mass_kg,inertia_3_kg_m2,rotor\n");
    for (i, z) in g.body_z_m.iter().enumerate() {
        csv.push_str(&format!(
            "{},{z},{},{},{}\n",
            i + 1,
            g.body_mass_kg,
            g.body_inertia_3_kg_m2,
            i == g.rotor_body
        ));
    }
    let x_max = g
        .body_z_m
        .last()
        .copied()
        .unwrap_or(0.0)
        .max(g.beam_length_m)
        + 0.3;
    BuiltFigure {
        figure: Figure {
            name: name.into(),
            title: title.into(),
            width_px: 1400,
            height_px: 620,
            grid: (1, 1),
            panels: vec![Panel {
                title: String::new(),
                x_axis: Axis::fixed("position along the undeformed beam z [m]", -0.5, x_max),
                y_axis: Axis::hidden(-1.4, 1.95),
                series: vec![],
                shapes,
                equal_aspect: true,
                legend: LegendPosition::None,
            }],
        },
        csv,
    }
}

/// The figures of the catalogue, by file name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum FigureId {
    /// Thesis Fig. 2.1 style: the hinge example with its floating frames.
    Fig2_1,
    /// Thesis Fig. 3.2 style: the free-free modes of the section 3.3 example.
    Fig3_2,
    /// Thesis Fig. 5.3.
    Fig5_3,
    /// Thesis Fig. 5.4.
    Fig5_4,
    /// Thesis Fig. 5.5.
    Fig5_5,
    /// Thesis Fig. 5.6.
    Fig5_6,
    /// Thesis Fig. 5.7.
    Fig5_7,
    /// Thesis Fig. 5.8.
    Fig5_8,
    /// Thesis Fig. 5.9.
    Fig5_9,
    /// Thesis Fig. 5.10.
    Fig5_10,
    /// Thesis Fig. 6.1.
    Fig6_1,
    /// Thesis Figs. 6.2-6.9 (need the finite-element crate): `n` = 2..=9.
    Fig6(u8),
    /// The Campbell diagram beyond the thesis.
    Campbell,
    /// Convergence of the FE model (needs the finite-element crate).
    Convergence,
}

/// Hinge angle of the Fig. 2.1-style drawing \[rad\].
pub const HINGE_FIGURE_ALPHA_RAD: f64 = 1.0;
/// Spin rate of the thesis' mode-shape figures [rad/s].
pub const MODE_SHAPE_SPIN_RAD_S: f64 = 1000.0;
/// The Chapter 5 spin range [rad/s] and its sampling.
pub const CHAPTER5_SPINS: (f64, f64, usize) = (0.0, 1000.0, 201);
/// Number of modes in the Campbell figure.
pub const CAMPBELL_MODES: usize = 10;

impl FigureId {
    /// Every figure of the catalogue, in document order.
    pub fn all() -> Vec<FigureId> {
        let mut v = vec![
            FigureId::Fig2_1,
            FigureId::Fig3_2,
            FigureId::Fig5_3,
            FigureId::Fig5_4,
            FigureId::Fig5_5,
            FigureId::Fig5_6,
            FigureId::Fig5_7,
            FigureId::Fig5_8,
            FigureId::Fig5_9,
            FigureId::Fig5_10,
            FigureId::Fig6_1,
        ];
        v.extend((2..=9).map(FigureId::Fig6));
        v.push(FigureId::Campbell);
        v.push(FigureId::Convergence);
        v
    }

    /// Whether the figure's data come from the finite-element crate `gyrobeam-fe`, which
    /// this crate does not depend on: [`build`] refuses these, and the caller computes the
    /// data and lays them out with the builders of [`crate::chapter6`] (as `gyrobeam
    /// figures` does). The Campbell figure is not one of them: [`build`] draws its closed
    /// form, and the caller may add FE overlays through [`campbell_data`].
    pub fn finite_element(self) -> bool {
        matches!(self, FigureId::Fig6(_) | FigureId::Convergence)
    }

    /// The file stem, e.g. `"fig5_3"`.
    pub fn name(self) -> String {
        match self {
            FigureId::Fig2_1 => "fig2_1".into(),
            FigureId::Fig3_2 => "fig3_2".into(),
            FigureId::Fig5_3 => "fig5_3".into(),
            FigureId::Fig5_4 => "fig5_4".into(),
            FigureId::Fig5_5 => "fig5_5".into(),
            FigureId::Fig5_6 => "fig5_6".into(),
            FigureId::Fig5_7 => "fig5_7".into(),
            FigureId::Fig5_8 => "fig5_8".into(),
            FigureId::Fig5_9 => "fig5_9".into(),
            FigureId::Fig5_10 => "fig5_10".into(),
            FigureId::Fig6_1 => "fig6_1".into(),
            FigureId::Fig6(n) => format!("fig6_{n}"),
            FigureId::Campbell => "campbell".into(),
            FigureId::Convergence => "convergence".into(),
        }
    }

    /// Parses a file stem; unknown names list the known ones.
    pub fn parse(name: &str) -> Result<FigureId, PlotError> {
        let name = name.trim();
        Self::all()
            .into_iter()
            .find(|f| f.name() == name)
            .ok_or_else(|| PlotError::UnknownFigure {
                name: name.to_string(),
                known: Self::all()
                    .iter()
                    .map(|f| f.name())
                    .collect::<Vec<_>>()
                    .join(", "),
            })
    }

    /// One-line caption.
    pub fn caption(self) -> String {
        match self {
            FigureId::Fig2_1 => "The hinged two-bar example of section 2.4 at alpha = 1 rad with the axes of the Tisserand, Buckens, principal-axis, rigid-body-mode and locally attached frames".into(),
            FigureId::Fig3_2 => "The free-free modes of the section 3.3 example: translation, rigid rotation and the deformational mode (Mode Shape Constraint)".into(),
            FigureId::Fig5_3 => "First natural frequency (the nutation branch, forward whirl) against spin 0-1000 rad/s: 0 Hz at rest, 0.174 Hz at 1000 rad/s".into(),
            FigureId::Fig5_4 => "Second natural frequency against spin 0-1000 rad/s: 0.941 Hz at rest rising to 1.071 Hz".into(),
            FigureId::Fig5_5 => "First mode shape at 1000 rad/s: in-plane bending f(z) and torsion g(z) (h = -i g); mostly rigid rotation".into(),
            FigureId::Fig5_6 => "Second mode shape at 1000 rad/s: in-plane bending f(z) and torsion g(z)".into(),
            FigureId::Fig5_7 => "Third mode shape at 1000 rad/s: in-plane bending f(z) and torsion g(z)".into(),
            FigureId::Fig5_8 => "Fourth mode shape at 1000 rad/s: in-plane bending f(z) and torsion g(z)".into(),
            FigureId::Fig5_9 => "Fifth mode shape at 1000 rad/s: in-plane bending f(z) and torsion g(z)".into(),
            FigureId::Fig5_10 => "Path of the rotor-shaft tip over one period, modes 1-5 at 1000 rad/s, seen from +b1, with the sense of travel (forward or backward whirl)".into(),
            FigureId::Fig6_1 => "The 15-body lumped model: rigid bodies 2/3 m apart joined by massless beams, the rotor on the last body, body axes".into(),
            FigureId::Fig6(2) => "First three nonzero-frequency in-plane bending modes of the 15-body model, rotor frozen (mass-normalised)".into(),
            FigureId::Fig6(3) => "First three nonzero-frequency torsion modes of the 15-body model, rotor frozen (mass-normalised)".into(),
            FigureId::Fig6(4) => "Initial conditions: the closed-form normal mode (mode 2, 1.063 s at 10 rad/s) as bending velocity and twist, sampled on the 15 bodies".into(),
            FigureId::Fig6(5) => "Quarter-period point: 15-body integration (4 coordinates, RK4) against the closed form, in-plane bending and torsion".into(),
            FigureId::Fig6(6) => "Half-period point: 15-body integration against the closed form, in-plane bending and torsion".into(),
            FigureId::Fig6(7) => "Three-quarter-period point: 15-body integration against the closed form, in-plane bending and torsion".into(),
            FigureId::Fig6(8) => "One-period point: 15-body integration against the closed form, in-plane bending and torsion".into(),
            FigureId::Fig6(9) => "Motion of the tip of the rotor shaft over one period: 15-body integration against the closed form".into(),
            FigureId::Fig6(n) => format!("Thesis Fig. 6.{n}"),
            FigureId::Campbell => "Campbell diagram: the first 10 closed-form modes against spin 0-1000 rad/s, whirl by line pattern, with the 15-body and a converged consistent FE model as markers".into(),
            FigureId::Convergence => "Convergence of the FE frequencies to the closed form against mesh size, consistent elements and the thesis' lumped chain, log-log with observed orders".into(),
        }
    }

    /// The thesis figure it reproduces, if any (e.g. `"Figure 5.3"`).
    pub fn thesis_figure(self) -> Option<String> {
        match self {
            FigureId::Campbell | FigureId::Convergence => None,
            other => {
                let n = other.name();
                let rest = n.trim_start_matches("fig");
                Some(format!("Figure {}", rest.replace('_', ".")))
            }
        }
    }
}

fn pde_err(figure: FigureId) -> impl Fn(gyrobeam_pde::PdeError) -> PlotError {
    move |source| PlotError::Pde {
        figure: figure.name(),
        source,
    }
}

fn campbell_err(figure: FigureId) -> impl Fn(gyrobeam_campbell::CampbellError) -> PlotError {
    move |source| PlotError::Campbell {
        figure: figure.name(),
        source,
    }
}

fn chapter5_sweep(model: &Model, id: FigureId, modes: usize) -> Result<CampbellDiagram, PlotError> {
    let (a, b, n) = CHAPTER5_SPINS;
    let spins = SpinSpec::linspace(a, b, n);
    sweep(model, spins.values(), modes, SweepOptions::default()).map_err(campbell_err(id))
}

fn mode_at(model: &Model, id: FigureId, mode: usize) -> Result<ModeShape, PlotError> {
    let freqs = gyrobeam_campbell::natural_frequencies(model, MODE_SHAPE_SPIN_RAD_S, mode)
        .map_err(campbell_err(id))?;
    let f = freqs.get(mode - 1).ok_or(PlotError::Layout {
        figure: id.name(),
        message: format!("mode {mode} not found"),
    })?;
    ModeShape::new(model, MODE_SHAPE_SPIN_RAD_S, f.omega_rad_s).map_err(pde_err(id))
}

/// The closed-form data of the Campbell figure: [`CAMPBELL_MODES`] modes over
/// [`CHAPTER5_SPINS`], no FE overlays (fill `fe_fifteen_body`, `fe_converged` to add them).
pub fn campbell_data(model: &Model) -> Result<CampbellData, PlotError> {
    let d = chapter5_sweep(model, FigureId::Campbell, CAMPBELL_MODES)?;
    Ok(CampbellData {
        closed_form: FrequencyBranch::from_diagram(&d),
        fe_fifteen_body: None,
        fe_converged: None,
    })
}

/// Computes the data of figure `id` for `model` (through the pde and campbell crates) and
/// lays it out.
///
/// Finite-element figures ([`FigureId::finite_element`]) are [`PlotError::Unavailable`]
/// here: their data come from `gyrobeam-fe`, see [`crate::chapter6`].
pub fn build(id: FigureId, model: &Model) -> Result<BuiltFigure, PlotError> {
    if id.finite_element() {
        return Err(PlotError::Unavailable {
            name: id.name(),
            needs: "finite-element data from gyrobeam-fe (lay it out with gyrobeam_plot::chapter6; `gyrobeam figures` does)",
        });
    }
    let thesis = id.thesis_figure().unwrap_or_default();
    let frames_err = |e: gyrobeam_frames::FramesError| PlotError::Frames {
        figure: id.name(),
        source: e,
    };
    let built = match id {
        FigureId::Fig2_1 => {
            let ex = gyrobeam_frames::hinge::HingeExample::unit();
            let alpha = HINGE_FIGURE_ALPHA_RAD;
            let h = gyrobeam_frames::frame_history(
                &ex.body(),
                &ex.path(alpha),
                &ex.body_two(),
                &[alpha],
            )
            .map_err(frames_err)?;
            crate::frames_figures::hinge_frames_figure(
                &id.name(),
                &format!(
                    "{thesis} (style): floating frames of the hinged two-bar body, α = {alpha} rad"
                ),
                &ex.figure(&h, 0).map_err(frames_err)?,
            )
        }
        FigureId::Fig3_2 => {
            let ex = gyrobeam_frames::hinge::HingeExample::unit();
            let modes = ex.free_free_modes(1.0).map_err(frames_err)?;
            crate::frames_figures::mode_shape_constraint_figure(
                &id.name(),
                &format!("{thesis} (style): free-free modes of the section 3.3 example"),
                &ex.mode_shape_figure(&modes, 41),
            )
        }
        FigureId::Fig5_3 | FigureId::Fig5_4 => {
            let mode = if id == FigureId::Fig5_3 { 1 } else { 2 };
            let d = chapter5_sweep(model, id, mode)?;
            let branch = FrequencyBranch::from_diagram(&d).remove(mode - 1);
            let what = if mode == 1 {
                "first natural frequency (nutation branch)"
            } else {
                "second natural frequency"
            };
            frequency_figure(
                &id.name(),
                &format!("{thesis}: {what} against spin"),
                &branch,
            )
        }
        FigureId::Fig5_5
        | FigureId::Fig5_6
        | FigureId::Fig5_7
        | FigureId::Fig5_8
        | FigureId::Fig5_9 => {
            let mode = match id {
                FigureId::Fig5_5 => 1,
                FigureId::Fig5_6 => 2,
                FigureId::Fig5_7 => 3,
                FigureId::Fig5_8 => 4,
                _ => 5,
            };
            let shape = mode_at(model, id, mode)?;
            let data = ModeShapeData::from_mode_shape(mode, &shape, 201);
            mode_shape_figure(&id.name(), &thesis, &data)
        }
        FigureId::Fig5_10 => {
            let freqs = gyrobeam_campbell::natural_frequencies(model, MODE_SHAPE_SPIN_RAD_S, 5)
                .map_err(campbell_err(id))?;
            let mut paths = Vec::new();
            for f in &freqs {
                let shape = ModeShape::new(model, MODE_SHAPE_SPIN_RAD_S, f.omega_rad_s)
                    .map_err(pde_err(id))?;
                paths.push(TipPathData::from_mode_shape(f.index, &shape, 120));
            }
            tip_path_figure(
                &id.name(),
                &format!(
                    "{thesis}: motion of the tip of the rotor shaft at Ω = {MODE_SHAPE_SPIN_RAD_S:.0} rad/s (unit shaft length, unit modal mass)"
                ),
                &paths,
            )
        }
        FigureId::Fig6_1 => lumped_model_figure(
            &id.name(),
            &format!(
                "{thesis}: the finite-element model (15 rigid bodies, massless beams, tip rotor)"
            ),
            &LumpedModelGeometry::equal_bodies(model, 15),
        ),
        FigureId::Campbell => campbell_figure(&campbell_data(model)?),
        FigureId::Fig6(_) | FigureId::Convergence => unreachable!("rejected above"),
    };
    Ok(built)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for f in FigureId::all() {
            assert_eq!(FigureId::parse(&f.name()).unwrap(), f);
        }
        let e = FigureId::parse("fig9_9").unwrap_err();
        assert!(e.to_string().contains("fig5_10"), "{e}");
    }

    #[test]
    fn whirl_runs_join_and_absorb_zero_spin() {
        let b = FrequencyBranch {
            mode: 1,
            spin_rad_s: vec![0.0, 1.0, 2.0, 3.0],
            frequency_hz: vec![0.0, 1.0, 2.0, 3.0],
            whirl: vec![
                Whirl::None,
                Whirl::Forward,
                Whirl::Backward,
                Whirl::Backward,
            ],
        };
        let runs = b.whirl_runs();
        assert_eq!(runs.len(), 2);
        assert_eq!(runs[0].0, Whirl::Forward);
        assert_eq!(runs[0].1, vec![0.0, 1.0]);
        assert_eq!(runs[1].1, vec![1.0, 2.0, 3.0]);
    }

    #[test]
    fn fe_figures_say_where_their_data_come_from() {
        let e = build(FigureId::Fig6(9), &Model::thesis()).unwrap_err();
        assert!(matches!(e, PlotError::Unavailable { .. }), "{e}");
        assert!(e.to_string().contains("chapter6"), "{e}");
        assert!(FigureId::Convergence.finite_element());
        assert!(!FigureId::Campbell.finite_element());
    }

    #[test]
    fn lumped_model_matches_section_6_2() {
        let g = LumpedModelGeometry::equal_bodies(&Model::thesis(), 15);
        assert_eq!(g.body_z_m.len(), 15);
        assert!((g.body_mass_kg - 10.0).abs() < 1e-12);
        assert!((g.body_z_m[14] - 9.333_333).abs() < 1e-5);
        assert!((g.body_inertia_3_kg_m2 - 1.666_667).abs() < 1e-5);
    }
}
