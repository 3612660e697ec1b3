//! Chapter 6 figures, finite elements: the frozen-rotor modes of the 15-body model (Figs.
//! 6.2-6.3), the section 6.3 experiment against the closed form (Figs. 6.4-6.9), computed
//! with `gyrobeam-fe` and laid out by [`layout`]; the drawing of the model (Fig. 6.1) in
//! [`lumped_model`].

pub mod layout;
pub mod lumped_model;

use gyrobeam_fe::experiment;

use crate::chapter5::{TipOverlay, TipPathData};
use crate::data::{FigureData, BODIES};
use crate::error::FiguresError;
use crate::layout::BuiltFigure;
use layout::{
    beam_profiles_figure, body_modes_figure, fe_tip_path_figure, BeamProfile, BodyModeShape,
    BodyModesData, ProfilePoints,
};

/// Display units of the Chapter 6 experiment (its amplitudes are of order 1e-4 m, 1e-5 rad).
const MM: f64 = 1e3;
const MICRORAD: f64 = 1e6;

/// Thesis Figs. 6.2 (`bending`) and 6.3 (torsion): the first three nonzero-frequency
/// frozen-rotor modes of the [`BODIES`]-body model, mass-normalised; `thesis` names the
/// printed figure.
pub fn body_modes(
    name: &str,
    thesis: &str,
    fd: &mut FigureData,
    bending: bool,
) -> Result<BuiltFigure, FiguresError> {
    let model = fd.model();
    let (s, f) = fd.lumped(name)?;
    let (modes, map, label, what) = if bending {
        (
            &f.bending,
            &s.displacement_map,
            "u1 [kg^-1/2]",
            "in-plane bending",
        )
    } else {
        (&f.torsion, &s.twist_map, "ψ [kg^-1/2 m^-1]", "torsion")
    };
    let hz = modes.elastic_frequencies_hz();
    let shapes = (0..3)
        .filter(|k| modes.rigid + k < modes.shapes.ncols())
        .map(|k| {
            let phi = modes.shapes.column(modes.rigid + k);
            BodyModeShape {
                number: k + 1,
                frequency_hz: hz[k],
                z_m: s.stations_m.clone(),
                values: (map * phi).iter().copied().collect(),
            }
        })
        .collect();
    Ok(body_modes_figure(
        name,
        &format!(
            "{thesis}: {what} mode shapes of the {BODIES}-body model (rotor frozen, mass-normalised)"
        ),
        &BodyModesData {
            value_label: label.into(),
            beam_length_m: model.beam().length_m,
            modes: shapes,
        },
    ))
}

/// Thesis Figs. 6.4 (`n` = 4, the initial conditions) to 6.8 (`n` = 8, one period): the
/// section 6.3 experiment's profiles along the beam at the quarter-period points against
/// the closed form, inertial.
pub fn profiles(
    name: &str,
    thesis: &str,
    fd: &mut FigureData,
    n: u8,
) -> Result<BuiltFigure, FiguresError> {
    let model = fd.model();
    let l = model.beam().length_m;
    let (r, shape) = fd.experiment(name)?;
    let dense: Vec<f64> = (0..=200).map(|i| l * i as f64 / 200.0).collect();
    let at = |t: f64, q: usize| -> Vec<f64> {
        dense
            .iter()
            .map(|&z| experiment::reference_motion(shape, r.amplitude, t, z)[q])
            .collect()
    };
    // Shared vertical ranges: the closed-form envelope and every FE value.
    let envelope = |q: usize, scale: f64| {
        let period = r.closed_form_period_s;
        (0..=16)
            .flat_map(|k| at(period * k as f64 / 16.0, q))
            .map(|v| (v * scale).abs())
            .fold(0.0, f64::max)
    };
    let fe_max = |pick: fn(&experiment::Snapshot) -> &Vec<f64>, scale: f64| {
        r.snapshots
            .iter()
            .flat_map(|sn| pick(sn).iter())
            .map(|v| (v * scale).abs())
            .fold(0.0, f64::max)
    };
    let bend_lim = 1.1 * envelope(0, MM).max(fe_max(|s| &s.bending_m, MM));
    let tors_lim = 1.1 * envelope(2, MICRORAD).max(fe_max(|s| &s.torsion_rad, MICRORAD));
    let scaled = |v: &[f64], k: f64| v.iter().map(|x| x * k).collect::<Vec<f64>>();
    let label = format!(
        "{BODIES}-body model: {} bending + {} torsion mode(s)",
        r.options.keep.bending, r.options.keep.torsion
    );
    let snap = &r.snapshots[(n - 4) as usize];
    if n == 4 {
        let z = &snap.z_m;
        let sample = |q: usize, k: f64| -> Vec<f64> {
            z.iter()
                .map(|&z| k * experiment::reference_motion(shape, r.amplitude, 0.0, z)[q])
                .collect()
        };
        let w = shape.omega_rad_s();
        let points = |v: Vec<f64>| {
            vec![ProfilePoints {
                label: format!("sampled on the {BODIES} bodies"),
                z_m: z.clone(),
                values: v,
            }]
        };
        Ok(beam_profiles_figure(
            name,
            &format!(
                "{thesis}: initial conditions, closed-form mode {} at Ω = {:.0} rad/s (period {:.3} s)",
                r.options.mode, r.options.spin_rad_s, r.closed_form_period_s
            ),
            &[
                BeamProfile {
                    title: "in-plane bending velocity ∂u1/∂t (z, 0) (displacement u1(z, 0) = 0)"
                        .into(),
                    value_label: "∂u1/∂t [mm/s]".into(),
                    key: "bending_rate_mm_s".into(),
                    closed_form_z_m: dense.clone(),
                    closed_form: scaled(&at(0.0, 1), MM),
                    points: points(sample(1, MM)),
                    limit: 1.1 * bend_lim * w,
                },
                BeamProfile {
                    title: "torsion ψ(z, 0) (at rest)".into(),
                    value_label: "ψ [µrad]".into(),
                    key: "torsion_urad".into(),
                    closed_form_z_m: dense.clone(),
                    closed_form: scaled(&at(0.0, 2), MICRORAD),
                    points: points(sample(2, MICRORAD)),
                    limit: tors_lim,
                },
            ],
        ))
    } else {
        let which = ["quarter", "half", "three-quarter", "one"][(n - 5) as usize];
        Ok(beam_profiles_figure(
            name,
            &format!(
                "{thesis}: numerical results at the {which}-period point, t = {:.2} s (T = {:.3} s)",
                snap.t_s, r.closed_form_period_s
            ),
            &[
                BeamProfile {
                    title: "in-plane bending u1(z, t)".into(),
                    value_label: "u1 [mm]".into(),
                    key: "bending_mm".into(),
                    closed_form_z_m: dense.clone(),
                    closed_form: scaled(&at(snap.t_s, 0), MM),
                    points: vec![ProfilePoints {
                        label: label.clone(),
                        z_m: snap.z_m.clone(),
                        values: scaled(&snap.bending_m, MM),
                    }],
                    limit: bend_lim,
                },
                BeamProfile {
                    title: "torsion ψ(z, t)".into(),
                    value_label: "ψ [µrad]".into(),
                    key: "torsion_urad".into(),
                    closed_form_z_m: dense.clone(),
                    closed_form: scaled(&at(snap.t_s, 2), MICRORAD),
                    points: vec![ProfilePoints {
                        label,
                        z_m: snap.z_m.clone(),
                        values: scaled(&snap.torsion_rad, MICRORAD),
                    }],
                    limit: tors_lim,
                },
            ],
        ))
    }
}

/// Thesis Fig. 6.9: the rotor-shaft tip over one period, the experiment against the closed
/// form.
pub fn tip_path(
    name: &str,
    thesis: &str,
    fd: &mut FigureData,
) -> Result<BuiltFigure, FiguresError> {
    let (r, shape) = fd.experiment(name)?;
    let col = |j: usize, k: f64| r.tip_path.iter().map(|row| k * row[j]).collect::<Vec<_>>();
    let data = TipPathData {
        mode: r.options.mode,
        spin_rad_s: r.options.spin_rad_s,
        frequency_hz: r.closed_form_frequency_hz,
        whirl: shape.whirl(),
        t_s: col(0, 1.0),
        b2_rad: col(3, MICRORAD),
        b3_rad: col(4, MICRORAD),
        overlay: Some(TipOverlay {
            label: format!(
                "{BODIES}-body model: {} bending + {} torsion mode(s)",
                r.options.keep.bending, r.options.keep.torsion
            ),
            b2_rad: col(1, MICRORAD),
            b3_rad: col(2, MICRORAD),
        }),
    };
    Ok(fe_tip_path_figure(
        name,
        &format!("{thesis}: motion of the tip of the rotor shaft (unit shaft length)"),
        &data,
        "µrad",
    ))
}
