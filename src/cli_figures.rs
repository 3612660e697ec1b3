//! `gyrobeam figures`: regenerates the thesis' figures as SVG and PNG (crate gyrobeam-plot).
//!
//! The Chapter 6 figures, the Campbell FE overlays and the convergence figure take their
//! numbers from `gyrobeam-fe`; this module computes them (once per run, shared between
//! figures) and hands them to the layout functions of `gyrobeam_plot::chapter6`.

use std::path::Path;
use std::time::Instant;

use gyrobeam::pde::{ModeShape, Model};
use gyrobeam_fe::convergence::{study, Family};
use gyrobeam_fe::experiment::{self, ExperimentOptions, ExperimentResult};
use gyrobeam_fe::{
    consistent_model, lumped_model, FrozenModes, GyroscopicModalModel, Keep, StructuralModel,
};
use gyrobeam_plot::chapter6::{
    self, BeamProfile, BodyModeShape, BodyModesData, ConvergenceCurve, ConvergenceFamily,
    ProfilePoints,
};
use gyrobeam_plot::thesis::{BuiltFigure, FrequencyBranch, TipOverlay, TipPathData};
use gyrobeam_plot::{render, thesis, FigureId, Format, PlotError};

use super::{load_model, Failure};

/// Arguments of `gyrobeam figures`.
#[derive(clap::Args, Debug)]
pub struct FiguresArgs {
    /// Directory to write into (created if absent).
    #[arg(long, default_value = "figures")]
    out: String,
    /// Comma-separated formats: svg, png.
    #[arg(long, default_value = "svg,png")]
    format: String,
    /// Comma-separated figure names (e.g. fig5_3,fig5_10,campbell); all available if absent.
    #[arg(long)]
    only: Option<String>,
    /// Model file (JSON); the thesis' model if absent.
    #[arg(long)]
    config: Option<String>,
    /// Also write the numbers behind each figure as NAME.csv beside it.
    #[arg(long)]
    data: bool,
}

fn parse_list<T>(
    flag: &str,
    text: &str,
    parse: impl Fn(&str) -> Result<T, PlotError>,
) -> Result<Vec<T>, Failure>
where
    T: PartialEq,
{
    let mut out = Vec::new();
    for item in text.split(',').map(str::trim).filter(|s| !s.is_empty()) {
        let v = parse(item).map_err(|e| Failure(format!("{flag}: {e}")))?;
        if !out.contains(&v) {
            out.push(v);
        }
    }
    if out.is_empty() {
        return Err(Failure(format!("{flag}: empty list")));
    }
    Ok(out)
}

/// Runs `gyrobeam figures`.
pub fn run(args: FiguresArgs) -> Result<(), Failure> {
    let start = Instant::now();
    let formats = parse_list("--format", &args.format, Format::parse)?;
    let figures = match &args.only {
        None => FigureId::all(),
        Some(list) => parse_list("--only", list, FigureId::parse)?,
    };
    let model = load_model(&args.config)?;
    let dir = Path::new(&args.out);
    std::fs::create_dir_all(dir).map_err(|e| Failure(format!("--out {}: {e}", args.out)))?;
    let out_err = |e: PlotError| match e {
        PlotError::Io { path, message } => Failure(format!("--out {path}: {message}")),
        other => Failure(other.to_string()),
    };
    let mut files = 0;
    let mut fe = FeData::new(&model);
    for id in &figures {
        let built = build(*id, &model, &mut fe)?;
        let mut written = render::write_figure(&built.figure, dir, &formats).map_err(out_err)?;
        if args.data {
            let path = dir.join(format!("{}.csv", built.figure.name));
            std::fs::write(&path, &built.csv)
                .map_err(|e| Failure(format!("--out {}: {e}", path.display())))?;
            written.push(path);
        }
        files += written.len();
        let names: Vec<String> = written.iter().map(|p| p.display().to_string()).collect();
        println!("{}: {}", id.name(), names.join(" "));
    }
    println!(
        "{} figures, {files} files in {:.2} s",
        figures.len(),
        start.elapsed().as_secs_f64()
    );
    Ok(())
}

/// Bodies of the thesis' lumped model (section 6.2).
const BODIES: usize = 15;
/// Elements of the converged consistent model in the Campbell overlay.
const CONVERGED_ELEMENTS: usize = 100;
/// FE marker spins of the Campbell overlay: 0..1000 rad/s in steps of 50.
const FE_CAMPBELL_SPINS: usize = 21;
/// Modes and spin of the convergence figure.
const CONVERGENCE_MODES: usize = 5;
const CONVERGENCE_SPIN_RAD_S: f64 = 1000.0;
const CONSISTENT_SIZES: [usize; 7] = [2, 4, 8, 16, 32, 64, 128];
const LUMPED_SIZES: [usize; 6] = [4, 8, 15, 30, 60, 120];
/// Errors below this are rounding, not discretisation (see tests/fe.rs).
const ROUNDING_FLOOR: f64 = 1e-9;
/// Display units of the Chapter 6 experiment (its amplitudes are of order 1e-4 m, 1e-5 rad).
const MM: f64 = 1e3;
const MICRORAD: f64 = 1e6;

/// The finite-element numbers, computed on first use and shared between figures.
struct FeData<'a> {
    model: &'a Model,
    lumped: Option<(StructuralModel, FrozenModes)>,
    experiment: Option<(ExperimentResult, ModeShape)>,
}

impl<'a> FeData<'a> {
    fn new(model: &'a Model) -> Self {
        FeData {
            model,
            lumped: None,
            experiment: None,
        }
    }

    fn lumped(&mut self) -> Result<&(StructuralModel, FrozenModes), Failure> {
        if self.lumped.is_none() {
            let s = lumped_model(self.model, BODIES)?;
            let f = FrozenModes::new(&s)?;
            self.lumped = Some((s, f));
        }
        Ok(self.lumped.as_ref().expect("just set"))
    }

    fn experiment(&mut self) -> Result<&(ExperimentResult, ModeShape), Failure> {
        if self.experiment.is_none() {
            let model = *self.model;
            let options = ExperimentOptions::thesis();
            let r = {
                let (s, _) = self.lumped()?;
                experiment::run(s, &options)?
            };
            let cf =
                gyrobeam::campbell::natural_frequencies(&model, options.spin_rad_s, options.mode)?;
            let shape =
                ModeShape::new(&model, options.spin_rad_s, cf[options.mode - 1].omega_rad_s)?;
            self.experiment = Some((r, shape));
        }
        Ok(self.experiment.as_ref().expect("just set"))
    }
}

/// Builds one figure: the closed-form ones through `thesis::build`, the rest from FE data.
fn build(id: FigureId, model: &Model, fe: &mut FeData) -> Result<BuiltFigure, Failure> {
    let thesis_fig = id.thesis_figure().unwrap_or_default();
    Ok(match id {
        FigureId::Fig6(2) | FigureId::Fig6(3) => {
            let bending = id == FigureId::Fig6(2);
            let (s, f) = fe.lumped()?;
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
            chapter6::body_modes_figure(
                &id.name(),
                &format!(
                    "{thesis_fig}: {what} mode shapes of the {BODIES}-body model (rotor frozen, mass-normalised)"
                ),
                &BodyModesData {
                    value_label: label.into(),
                    beam_length_m: model.beam().length_m,
                    modes: shapes,
                },
            )
        }
        FigureId::Fig6(n @ 4..=8) => {
            let l = model.beam().length_m;
            let (r, shape) = fe.experiment()?;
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
                chapter6::beam_profiles_figure(
                    &id.name(),
                    &format!(
                        "{thesis_fig}: initial conditions, closed-form mode {} at Ω = {:.0} rad/s (period {:.3} s)",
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
                )
            } else {
                let which = ["quarter", "half", "three-quarter", "one"][(n - 5) as usize];
                chapter6::beam_profiles_figure(
                    &id.name(),
                    &format!(
                        "{thesis_fig}: numerical results at the {which}-period point, t = {:.2} s (T = {:.3} s)",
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
                )
            }
        }
        FigureId::Fig6(9) => {
            let (r, shape) = fe.experiment()?;
            let col =
                |j: usize, k: f64| r.tip_path.iter().map(|row| k * row[j]).collect::<Vec<_>>();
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
            chapter6::fe_tip_path_figure(
                &id.name(),
                &format!("{thesis_fig}: motion of the tip of the rotor shaft (unit shaft length)"),
                &data,
                "µrad",
            )
        }
        FigureId::Campbell => {
            let mut data = thesis::campbell_data(model)?;
            let (a, b, _) = thesis::CHAPTER5_SPINS;
            let spins: Vec<f64> = (0..FE_CAMPBELL_SPINS)
                .map(|j| a + (b - a) * j as f64 / (FE_CAMPBELL_SPINS - 1) as f64)
                .collect();
            let modes = thesis::CAMPBELL_MODES;
            data.fe_fifteen_body = Some(fe_branches(&lumped_model(model, BODIES)?, &spins, modes)?);
            data.fe_converged = Some(fe_branches(
                &consistent_model(model, CONVERGED_ELEMENTS)?,
                &spins,
                modes,
            )?);
            let mut built = thesis::campbell_figure(&data);
            built.figure.title = format!(
                "Campbell diagram, first {modes} modes: closed form (lines), {BODIES}-body and {CONVERGED_ELEMENTS}-element FE (markers)"
            );
            built
        }
        FigureId::Convergence => {
            let spin = CONVERGENCE_SPIN_RAD_S;
            let reference: Vec<f64> =
                gyrobeam::campbell::natural_frequencies(model, spin, CONVERGENCE_MODES)?
                    .iter()
                    .map(|f| f.omega_rad_s)
                    .collect();
            let family = |fam: Family, sizes: &[usize], title: &str, axis: &str, key: &str| {
                let rows = study(model, fam, sizes, spin, &reference)?;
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
                Ok::<_, Failure>(ConvergenceFamily {
                    title: title.into(),
                    size_label: axis.into(),
                    key: key.into(),
                    curves,
                })
            };
            chapter6::convergence_figure(
                &id.name(),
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
            )
        }
        other => thesis::build(other, model)?,
    })
}

/// FE Campbell branches: frozen modes once, the spinning modal model over all of them.
fn fe_branches(
    s: &StructuralModel,
    spins: &[f64],
    modes: usize,
) -> Result<Vec<FrequencyBranch>, Failure> {
    let fm = FrozenModes::new(s)?;
    let gm = GyroscopicModalModel::new(&fm, s.model.rotor().spin_inertia_kg_m2, Keep::ALL);
    let mut branches: Vec<FrequencyBranch> = (1..=modes)
        .map(|mode| FrequencyBranch {
            mode,
            spin_rad_s: spins.to_vec(),
            frequency_hz: Vec::with_capacity(spins.len()),
            whirl: Vec::with_capacity(spins.len()),
        })
        .collect();
    for &spin in spins {
        let m = gm.modes(spin, modes)?;
        for (b, x) in branches.iter_mut().zip(&m) {
            b.frequency_hz.push(x.frequency_hz);
            b.whirl.push(x.whirl);
        }
    }
    Ok(branches)
}
