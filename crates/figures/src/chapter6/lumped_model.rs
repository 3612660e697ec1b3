//! Thesis Fig. 6.1: the lumped (finite-element) model drawn from its geometry.

use gyrobeam_pde::Model;
use gyrobeam_plot::style::{self, Dash, BLACK, GREY};
use gyrobeam_plot::{Anchor, Axis, Figure, LegendPosition, Panel, Shape, Table};

use crate::data::{FigureData, BODIES};
use crate::error::FiguresError;
use crate::layout::{num, text, BuiltFigure};

/// Thesis Fig. 6.1 for `model` divided into [`BODIES`] equal bodies; `thesis` names the
/// printed figure.
/// The model's system inertias are noted on the figure beside the thesis' printed ones.
pub fn fig6_1(name: &str, thesis: &str, fd: &mut FigureData) -> Result<BuiltFigure, FiguresError> {
    let model = fd.model();
    let (_, frozen) = fd.lumped(name)?;
    let [i1, i2, i3] = frozen.system_inertia_kg_m2;
    let mut built = lumped_model_figure(
        name,
        &format!("{thesis}: the finite-element model (15 rigid bodies, massless beams, tip rotor)"),
        &LumpedModelGeometry::equal_bodies(model, BODIES),
    );
    if let Some(panel) = built.figure.panels.first_mut() {
        panel.shapes.push(text(
            format!(
                "system inertias of this model I_{{1}}, I_{{2}}, I_{{3}} = {i1:.2}, {i2:.2}, {i3:.2} kg m²; section 6.2 prints 1262.8, 1263.1, 25.6"
            ),
            (0.0, -1.25),
            (0, 30),
            Anchor::Left,
        ));
        panel.shapes.push(text(
            "(those are the solid beam's, without the rotor's offset M_{R}d²: gyrobeam-fe, StructuralModel docs)",
            (0.0, -1.25),
            (0, 56),
            Anchor::Left,
        ));
        panel.y_axis = Axis::hidden(-1.85, 1.95);
    }
    built.figure.height_px += 60;
    Ok(built)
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
                "rotor {} kg, I_{{S}} = {} kg m², I_{{T}} = {} kg m²",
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
            "{n} rigid bodies of {:.3} kg, I_{{3}} = {:.4} kg m² each (body numbers below)",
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
    let mut table = Table::new(&["body", "z_m", "mass_kg", "inertia_3_kg_m2", "rotor"]);
    for (i, z) in g.body_z_m.iter().enumerate() {
        table.push(vec![
            (i + 1).to_string(),
            num(*z),
            num(g.body_mass_kg),
            num(g.body_inertia_3_kg_m2),
            (i == g.rotor_body).to_string(),
        ]);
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
        table,
    }
}
