//! What one wheel does to a structure: the Campbell diagram of the swept wheel with its
//! excitation order lines and critical speeds, a Bode diagram, the steady jitter against
//! wheel speed and its waterfall, all computed by `gyrobeam-response` on the modal model
//! of the structure ([`gyrobeam_response::structure_modal_model`]).
//!
//! One wheel (`--rotor`, default the first rotor) is swept; the other rotors and CMGs
//! keep their file speeds. Damping is the model file's, or a modal ratio of
//! [`RESPONSE_DAMPING`] when the file gives none; the outputs are the file's lines of
//! sight, or the rotations of the wheel's node about the global axes across its spin axis.

use gyrobeam_pde::Whirl;
use gyrobeam_plot::style::{self, Dash, Marker, BLACK, GREY};
use gyrobeam_plot::{
    Axis, Figure, HeatMap, LegendPosition, Panel, Series, SeriesStyle, Shape, Table,
};
use gyrobeam_response::critical::modal_branches;
use gyrobeam_response::frf::log_grid;
use gyrobeam_response::{
    frequency_response, frf_peaks, jitter_sweep, modal_critical_speeds, Damping, FrfMethod,
    JitterModel, WheelDisturbance, WheelHarmonic,
};

use crate::error::FiguresError;
use crate::layout::{mode_colour, num, sci, whirl_dash, BuiltFigure, SPIN_LABEL};
pub use crate::structure_data::ResponseData;
use crate::structure_data::StructureFigureData;

mod campbell;
pub use campbell::critical_speeds;

/// Frozen elastic modes of the modal model (the rest enter as a static correction).
pub const RESPONSE_MODES: usize = 60;
/// Modal damping ratio of every elastic mode when the model file gives no damping.
pub const RESPONSE_DAMPING: f64 = 0.005;
/// Wheel speeds of the Campbell branches and of the critical-speed scan (whose roots are
/// polished between them) \[rad/s\]: start, stop, count.
pub const CAMPBELL_SPEEDS: (f64, f64, usize) = (1.0, 100.0, 100);
/// Wheel speeds of the jitter sweep \[rad/s\]: start, stop, count (steps of 0.05 rad/s,
/// finer than the half-power width of the lowest resonances at the figures' damping).
pub const JITTER_SPEEDS: (f64, f64, usize) = (1.0, 100.0, 1981);
/// Excitation orders: the imbalance (1) and the two wheel harmonics of [`disturbance`].
pub const RESPONSE_ORDERS: [f64; 3] = [1.0, 2.0, 3.4];
/// Campbell branches drawn and searched for critical speeds.
pub const RESPONSE_BRANCHES: usize = 10;
/// Frequencies of the Bode diagram \[Hz\]: START:STOP:COUNT, log spaced.
pub const BODE_FREQUENCIES: &str = "0.1:100:1000";
/// Frequency bins of the waterfall.
pub const WATERFALL_BINS: usize = 150;
/// Wheel speeds averaged into one column of the waterfall.
pub const WATERFALL_GROUP: usize = 4;
/// Decades of the waterfall's colour scale below its top.
pub const WATERFALL_DECADES: f64 = 6.0;

/// The wheel disturbance of the figures (Masterson-Miller form): static imbalance
/// 1e-5 kg m and dynamic imbalance 1e-6 kg m² (order 1), order 2 with radial force
/// 1e-7 N/(rad/s)² and radial torque 1e-8 N m/(rad/s)², order 3.4 with 5e-8 and 5e-9.
pub fn disturbance() -> WheelDisturbance {
    let mut d = WheelDisturbance::imbalance(1e-5, 1e-6);
    d.harmonics.push(WheelHarmonic {
        order: 2.0,
        radial_force_n_s2: 1e-7,
        radial_torque_n_m_s2: 1e-8,
        axial_force_n_s2: 0.0,
    });
    d.harmonics.push(WheelHarmonic {
        order: 3.4,
        radial_force_n_s2: 5e-8,
        radial_torque_n_m_s2: 5e-9,
        axial_force_n_s2: 0.0,
    });
    d
}

fn response_err(figure: &str) -> impl Fn(gyrobeam_response::ResponseError) -> FiguresError + '_ {
    move |source| FiguresError::Response {
        figure: figure.to_string(),
        source,
    }
}

impl StructureFigureData {
    /// The response results shared by the critical-speed, Bode, jitter and waterfall
    /// figures.
    pub(crate) fn response(&mut self, figure: &str) -> Result<&ResponseData, FiguresError> {
        if self.response.is_none() {
            self.response = Some(compute(figure, self)?);
        }
        Ok(self.response.as_ref().expect("just set"))
    }
}

/// Computes the shared response data of `data`'s model.
pub(crate) fn compute(
    figure: &str,
    data: &StructureFigureData,
) -> Result<ResponseData, FiguresError> {
    let err = response_err(figure);
    let model = data.model();
    let mut modal =
        gyrobeam_response::structure_modal_model(model, RESPONSE_MODES).map_err(&err)?;
    if model.spec().damping.is_none() {
        let mut sys = modal.system.clone();
        sys.damping = Damping::modal(RESPONSE_DAMPING);
        modal = modal.with_system(&sys).map_err(&err)?;
    }
    let sys = &modal.system;
    let rotor = match data.response_rotor() {
        Some(name) => sys.rotor_index("--rotor", name).map_err(&err)?,
        None => 0,
    };
    let port = sys.rotors().get(rotor).ok_or_else(|| FiguresError::Data {
        figure: figure.into(),
        message: "the structure has no rotor to sweep".into(),
    })?;
    let mut outputs: Vec<String> = model
        .spec()
        .lines_of_sight
        .iter()
        .map(|l| l.name.clone())
        .collect();
    if outputs.is_empty() {
        outputs = ["rx", "ry", "rz"]
            .iter()
            .zip(port.axis)
            .filter(|(_, a)| a.abs() < 0.7)
            .map(|(k, _)| format!("{}.{k}", port.node))
            .collect();
    }
    let grid = |(a, b, n): (f64, f64, usize)| -> Vec<f64> {
        (0..n)
            .map(|i| a + (b - a) * i as f64 / (n - 1) as f64)
            .collect()
    };
    let speeds = grid(CAMPBELL_SPEEDS);
    let branches = speeds
        .iter()
        .map(|&s| {
            modal_branches(&modal, rotor, s).map(|v| {
                v.into_iter()
                    .take(RESPONSE_BRANCHES)
                    .map(|(w, whirl)| (w / std::f64::consts::TAU, whirl))
                    .collect()
            })
        })
        .collect::<Result<Vec<Vec<(f64, Whirl)>>, _>>()
        .map_err(&err)?;
    let critical =
        modal_critical_speeds(&modal, rotor, &RESPONSE_ORDERS, &speeds, RESPONSE_BRANCHES)
            .map_err(&err)?;
    let jitter = jitter_sweep(
        &modal,
        rotor,
        &disturbance(),
        &outputs,
        &grid(JITTER_SPEEDS),
    )
    .map_err(&err)?;
    Ok(ResponseData {
        modal,
        rotor,
        outputs,
        speeds_rad_s: speeds,
        branches,
        critical,
        jitter,
    })
}

/// The unit of output `out`: radians for a rotation or a line of sight, metres for a
/// translation.
pub(super) fn unit(out: &str) -> &'static str {
    match out.rsplit_once('.').map(|(_, k)| k) {
        Some("ux" | "uy" | "uz") => "m",
        _ => "rad",
    }
}

/// The name of the swept wheel.
pub(super) fn wheel(r: &ResponseData) -> String {
    r.modal.system.rotors()[r.rotor].name.clone()
}

/// Top of the frequency axis of the Campbell and waterfall figures \[Hz\]: 15 % above the
/// highest branch drawn.
pub(super) fn frequency_top(r: &ResponseData) -> f64 {
    1.15 * r
        .branches
        .iter()
        .flatten()
        .fold(0.0f64, |m, b| m.max(b.0))
        .max(1e-9)
}

/// The legend entry (no data) of the critical-speed marker.
fn critical_legend() -> Series {
    Series {
        label: Some("critical speed: an order line meets a branch (root-found)".into()),
        x_data: vec![],
        y_data: vec![],
        style: SeriesStyle::markers(BLACK, Marker::Diamond),
    }
}

fn orders_text() -> String {
    RESPONSE_ORDERS
        .iter()
        .map(|h| h.to_string())
        .collect::<Vec<_>>()
        .join(", ")
}

/// A figure of `panels` stacked in one column, 1100 px wide, `height_px.0` px for the
/// title and legend plus `height_px.1` px per panel.
fn stacked(
    name: &str,
    title: String,
    height_px: (u32, u32),
    panels: Vec<Panel>,
    table: Table,
) -> BuiltFigure {
    let n = panels.len().max(1);
    BuiltFigure {
        figure: Figure {
            name: name.into(),
            title,
            width_px: 1100,
            height_px: height_px.0 + height_px.1 * n as u32,
            grid: (n, 1),
            panels,
        },
        table,
    }
}

/// Unwraps a phase in degrees: each step shifted by whole turns to the nearest value.
fn unwrap_deg(phase: &[f64]) -> Vec<f64> {
    let mut out: Vec<f64> = Vec::with_capacity(phase.len());
    for &p in phase {
        let v = match out.last() {
            Some(&prev) => p - 360.0 * ((p - prev) / 360.0).round(),
            None => p,
        };
        out.push(v);
    }
    out
}

/// The Bode diagram: the wheel's rotating radial torque to each output, at its file speed.
pub fn bode(name: &str, data: &mut StructureFigureData) -> Result<BuiltFigure, FiguresError> {
    let label = data.label().to_string();
    let r = data.response(name)?;
    let err = response_err(name);
    let wheel = wheel(r);
    let sys = &r.modal.system;
    let spin = sys.rotors()[r.rotor].spin_rad_s;
    let spins = sys.spins_with(Some(r.rotor), spin);
    let freq = log_grid("frequency", BODE_FREQUENCIES).map_err(&err)?;
    let input = format!("{wheel}.radial_torque");
    let frf = frequency_response(
        &r.modal,
        &spins,
        std::slice::from_ref(&input),
        &r.outputs,
        &freq,
        FrfMethod::Modal,
    )
    .map_err(&err)?;
    // The drawn curves take the located peaks of |H| between the grid points, so that a
    // drawn peak is the true one; the table keeps the grid.
    let peaks = frf_peaks(
        &r.modal,
        &spins,
        std::slice::from_ref(&input),
        &r.outputs,
        (freq[0], freq[freq.len() - 1]),
        true,
        Some(&frf),
    )
    .map_err(&err)?;
    let mut mag_series = Vec::new();
    let mut phase_series = Vec::new();
    let mut table = Table::new(&["output", "input", "frequency_hz", "magnitude", "phase_deg"]);
    for (i, out) in r.outputs.iter().enumerate() {
        let mag = frf.magnitude(i, 0);
        let phase = unwrap_deg(&frf.phase_deg(i, 0));
        for k in 0..freq.len() {
            table.push(vec![
                out.clone(),
                input.clone(),
                sci(freq[k]),
                sci(mag[k]),
                num(phase[k]),
            ]);
        }
        // (frequency, re, im) of the grid and of the peaks, by frequency.
        let mut points: Vec<(f64, f64, f64)> = freq
            .iter()
            .zip(&frf.values[i][0])
            .map(|(f, z)| (*f, z.re, z.im))
            .chain(
                peaks
                    .iter()
                    .filter(|p| &p.output == out)
                    .map(|p| (p.frequency_hz, p.re, p.im)),
            )
            .collect();
        points.sort_by(|a, b| a.0.total_cmp(&b.0));
        let x: Vec<f64> = points.iter().map(|p| p.0).collect();
        let mag: Vec<f64> = points.iter().map(|p| p.1.hypot(p.2)).collect();
        let phase = unwrap_deg(
            &points
                .iter()
                .map(|p| p.2.atan2(p.1).to_degrees())
                .collect::<Vec<_>>(),
        );
        let keep: Vec<usize> = (0..x.len())
            .filter(|&k| mag[k] > 0.0 && mag[k].is_finite())
            .collect();
        let colour = style::palette(i);
        mag_series.push(Series {
            label: Some(format!("{out} per unit {input}")),
            x_data: keep.iter().map(|&k| x[k]).collect(),
            y_data: keep.iter().map(|&k| mag[k]).collect(),
            style: SeriesStyle::line(colour, Dash::Solid),
        });
        phase_series.push(Series {
            label: None,
            x_data: x,
            y_data: phase,
            style: SeriesStyle::line(colour, Dash::Solid),
        });
    }
    let (f0, f1) = (freq[0], freq[freq.len() - 1]);
    let x_axis = || Axis {
        range: Some((f0, f1)),
        ..Axis::log("frequency [Hz]")
    };
    let magnitude = Panel {
        title: "magnitude".into(),
        x_axis: x_axis(),
        y_axis: Axis::log(format!("|H| [{}/(N m)]", unit(&r.outputs[0]))),
        series: mag_series,
        shapes: vec![],
        equal_aspect: false,
        legend: LegendPosition::LowerLeft,
    };
    let phase = Panel {
        title: "phase (unwrapped)".into(),
        x_axis: x_axis(),
        y_axis: Axis::auto("phase [deg]"),
        series: phase_series,
        shapes: vec![],
        equal_aspect: false,
        legend: LegendPosition::None,
    };
    let title = format!(
        "Bode diagram of {label}: rotating radial torque of {wheel} at {spin} rad/s, {}",
        damping_text(data.model())
    );
    Ok(stacked(
        name,
        title,
        (0, 500),
        vec![magnitude, phase],
        table,
    ))
}

/// The damping in a title.
fn damping_text(model: &gyrobeam_structure::StructureModel) -> String {
    match &model.spec().damping {
        None => format!("modal damping {RESPONSE_DAMPING}"),
        Some(_) => "the file's damping".into(),
    }
}

/// Steady amplitude of each output against wheel speed, each harmonic and their RMS, the
/// critical speeds marked on the harmonic of their order.
pub fn jitter(name: &str, data: &mut StructureFigureData) -> Result<BuiltFigure, FiguresError> {
    let label = data.label().to_string();
    let damping = damping_text(data.model());
    let r = data.response(name)?;
    let wheel = wheel(r);
    let j = &r.jitter;
    let s = &j.speed_rad_s;
    let mut panels = Vec::new();
    let mut header = vec!["spin_rad_s".to_string()];
    for out in &j.outputs {
        for h in &j.orders {
            header.push(format!("{out}@h{h}"));
        }
        header.push(format!("{out}_rms"));
    }
    let mut table = Table::new(&header.iter().map(String::as_str).collect::<Vec<_>>());
    for (k, speed) in s.iter().enumerate() {
        let mut row = vec![num(*speed)];
        for o in 0..j.outputs.len() {
            for i in 0..j.orders.len() {
                row.push(sci(j.amplitude[o][i][k]));
            }
            row.push(sci(j.rms[o][k]));
        }
        table.push(row);
    }
    let summary = j.summary(None);
    // The curves take their located peaks between the grid points (a drawn peak is the true
    // one); the table keeps the grid.
    let positive = |v: &[f64], order: Option<f64>, o: usize| -> (Vec<f64>, Vec<f64>) {
        let mut points: Vec<(f64, f64)> = s
            .iter()
            .copied()
            .zip(v.iter().copied())
            .chain(
                j.peaks[o]
                    .iter()
                    .filter(|p| p.order == order)
                    .map(|p| (p.speed_rad_s, p.value)),
            )
            .filter(|p| p.1 > 0.0 && p.1.is_finite())
            .collect();
        points.sort_by(|a, b| a.0.total_cmp(&b.0));
        points.into_iter().unzip()
    };
    // The response at the critical speeds themselves, evaluated there.
    let on_grid: Vec<(usize, f64)> = r
        .critical
        .iter()
        .filter_map(|c| {
            let i = j
                .orders
                .iter()
                .position(|h| (h - c.order).abs() <= 1e-12 * h)?;
            (s[0] <= c.speed_rad_s && c.speed_rad_s <= s[s.len() - 1]).then_some((i, c.speed_rad_s))
        })
        .collect();
    let model = JitterModel::new(
        &r.modal,
        r.rotor,
        &disturbance(),
        &j.outputs,
        (s[0], s[s.len() - 1]),
    )
    .map_err(response_err(name))?;
    let critical_amplitude = model
        .evaluate(&on_grid.iter().map(|c| c.1).collect::<Vec<_>>())
        .0;
    for (o, out) in j.outputs.iter().enumerate() {
        let mut series = Vec::new();
        for (i, h) in j.orders.iter().enumerate() {
            let (x, y) = positive(&j.amplitude[o][i], Some(*h), o);
            let last = o + 1 == j.outputs.len();
            series.push(Series {
                label: last.then(|| format!("order {h} amplitude")),
                x_data: x,
                y_data: y,
                style: SeriesStyle {
                    width_px: 2,
                    ..SeriesStyle::line(style::palette(i), Dash::Solid)
                },
            });
        }
        let (x, y) = positive(&j.rms[o], None, o);
        series.push(Series {
            label: (o + 1 == j.outputs.len()).then(|| "RMS over time of the sum".into()),
            x_data: x,
            y_data: y,
            style: SeriesStyle::line(BLACK, Dash::Solid),
        });
        let (mut cx, mut cy) = (Vec::new(), Vec::new());
        for (c, &(i, speed)) in on_grid.iter().enumerate() {
            let v = critical_amplitude[o][i][c];
            if v > 0.0 && v.is_finite() {
                cx.push(speed);
                cy.push(v);
            }
        }
        series.push(Series {
            label: None,
            x_data: cx,
            y_data: cy,
            style: SeriesStyle::markers(BLACK, Marker::Diamond),
        });
        if o + 1 == j.outputs.len() {
            series.push(critical_legend());
        }
        let sm = &summary[o];
        panels.push(Panel {
            title: format!(
                "{out}: worst RMS {:.3e} at {:.2} rad/s, RMS over uniform speeds {:.3e}",
                sm.worst_rms, sm.worst_speed_rad_s, sm.rms_over_speeds
            ),
            x_axis: Axis::fixed(
                SPIN_LABEL.replace('Ω', &format!("Ω of {wheel}")),
                s[0],
                s[s.len() - 1],
            ),
            y_axis: Axis::log(format!("amplitude of {out} [{}]", unit(out))),
            series,
            shapes: vec![],
            equal_aspect: false,
            legend: if o + 1 == j.outputs.len() {
                LegendPosition::Below
            } else {
                LegendPosition::None
            },
        });
    }
    let title = format!(
        "Jitter of {label} against the speed of {wheel}: orders {} (1: imbalance), {damping}",
        orders_text()
    );
    Ok(stacked(name, title, (200, 520), panels, table))
}

/// The waterfall: PSD of each output against wheel speed and frequency, each harmonic's
/// power in the frequency bin of $h|\Omega|/2\pi$, averaged over
/// [`WATERFALL_GROUP`] speeds per column, the branches in thin grey.
pub fn waterfall(name: &str, data: &mut StructureFigureData) -> Result<BuiltFigure, FiguresError> {
    let label = data.label().to_string();
    let r = data.response(name)?;
    let wheel = wheel(r);
    let j = &r.jitter;
    let s = &j.speed_rad_s;
    let f_top = frequency_top(r);
    let df = f_top / WATERFALL_BINS as f64;
    let groups = s.len().div_ceil(WATERFALL_GROUP);
    // Column edges halfway between the speeds at the group boundaries.
    let mid = |k: usize| -> f64 {
        if k == 0 {
            s[0]
        } else if k >= s.len() {
            s[s.len() - 1]
        } else {
            0.5 * (s[k - 1] + s[k])
        }
    };
    let x_edges: Vec<f64> = (0..=groups).map(|g| mid(g * WATERFALL_GROUP)).collect();
    let y_edges: Vec<f64> = (0..=WATERFALL_BINS).map(|b| b as f64 * df).collect();
    let mut table = Table::new(&[
        "output",
        "spin_from_rad_s",
        "spin_to_rad_s",
        "frequency_from_hz",
        "bin_width_hz",
        "psd",
    ]);
    let mut panels = Vec::new();
    let modes = r.branches.iter().map(Vec::len).min().unwrap_or(0);
    for (o, out) in j.outputs.iter().enumerate() {
        let psd = j.waterfall(o, f_top, WATERFALL_BINS);
        let values: Vec<Vec<f64>> = (0..groups)
            .map(|g| {
                let rows = &psd[g * WATERFALL_GROUP..((g + 1) * WATERFALL_GROUP).min(s.len())];
                (0..WATERFALL_BINS)
                    .map(|b| {
                        let m = rows.iter().map(|row| row[b]).sum::<f64>() / rows.len() as f64;
                        if m > 0.0 {
                            m
                        } else {
                            f64::NAN
                        }
                    })
                    .collect()
            })
            .collect();
        for (g, col) in values.iter().enumerate() {
            for (b, v) in col.iter().enumerate() {
                if v.is_finite() {
                    table.push(vec![
                        out.clone(),
                        num(x_edges[g]),
                        num(x_edges[g + 1]),
                        num(y_edges[b]),
                        num(df),
                        sci(*v),
                    ]);
                }
            }
        }
        let top = values
            .iter()
            .flatten()
            .filter(|v| v.is_finite())
            .fold(0.0f64, |m, v| m.max(*v));
        if top <= 0.0 {
            return Err(FiguresError::Data {
                figure: name.into(),
                message: format!("output {out} has no response to draw"),
            });
        }
        let hi = 10f64.powf(top.log10().ceil());
        let mut series = Vec::new();
        for k in 0..modes {
            series.push(Series {
                label: (k == 0).then(|| "Campbell branches (natural frequencies)".into()),
                x_data: r.speeds_rad_s.clone(),
                y_data: r.branches.iter().map(|b| b[k].0).collect(),
                style: SeriesStyle {
                    colour: GREY,
                    dash: Some(Dash::Solid),
                    width_px: 1,
                    marker: None,
                },
            });
        }
        panels.push(Panel {
            title: format!("{out}: PSD in bins of {df:.3} Hz, {WATERFALL_GROUP} speeds per column"),
            x_axis: Axis::fixed(
                SPIN_LABEL.replace('Ω', &format!("Ω of {wheel}")),
                s[0],
                s[s.len() - 1],
            ),
            y_axis: Axis::fixed("frequency [Hz]", 0.0, f_top),
            series,
            shapes: vec![Shape::HeatMap(Box::new(HeatMap {
                x_edges: x_edges.clone(),
                y_edges: y_edges.clone(),
                values,
                range: (hi * 10f64.powf(-WATERFALL_DECADES), hi),
                log10: true,
                colour_bar: format!("PSD of {out} [{}²/Hz]", unit(out)),
            }))],
            equal_aspect: false,
            legend: if o == 0 {
                LegendPosition::UpperLeft
            } else {
                LegendPosition::None
            },
        });
    }
    let title = format!(
        "Waterfall of {label} against the speed of {wheel}: orders {}",
        orders_text()
    );
    Ok(stacked(name, title, (60, 560), panels, table))
}
