//! The Campbell diagram beyond the thesis: the closed-form branches over the Chapter 5 spin
//! range with the finite-element models as markers, and the finite-element Campbell sweep.

use gyrobeam_campbell::{sweep, CampbellDiagram, SpinSpec, SweepOptions};
use gyrobeam_fe::{consistent_model, FrozenModes, StructuralModel};
use gyrobeam_pde::{Model, Whirl};
use gyrobeam_plot::style::{self, palette, Colour, Marker, BLACK};
use gyrobeam_plot::{
    Anchor, Axis, Figure, LegendPosition, Panel, Series, SeriesStyle, Shape, Table,
};

use crate::data::{FigureData, BODIES, CHAPTER5_SPINS};
use crate::error::{self, FiguresError};
use crate::layout::{num, sci, whirl_dash, whirl_legend, BuiltFigure, FREQ_LABEL, SPIN_LABEL};

/// Number of modes in the Campbell figure.
pub const CAMPBELL_MODES: usize = 10;
/// Elements of the converged consistent model in the Campbell overlay.
pub const CONVERGED_ELEMENTS: usize = 100;
/// FE marker spins of the Campbell overlay: 0..1000 rad/s in steps of 50.
pub const FE_CAMPBELL_SPINS: usize = 21;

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

/// The branch as line series of one colour, the pattern following its whirl.
pub(crate) fn branch_series(b: &FrequencyBranch, colour: Colour) -> Vec<Series> {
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

/// The Campbell diagram: every closed-form branch, whirl by line pattern, FE overlays by
/// marker; mode numbers at the right-hand end of each branch.
pub fn campbell_figure(data: &CampbellData) -> BuiltFigure {
    let mut series = Vec::new();
    let mut shapes = Vec::new();
    let mut table = Table::new(&["model", "spin_rad_s", "mode", "frequency_hz", "whirl"]);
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
        push_branch_rows(&mut table, "closed_form", b);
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
                push_branch_rows(&mut table, key, b);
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
        table,
    }
}

fn push_branch_rows(table: &mut Table, key: &str, b: &FrequencyBranch) {
    for j in 0..b.spin_rad_s.len().min(b.frequency_hz.len()) {
        let w = b.whirl.get(j).copied().unwrap_or(Whirl::None);
        table.push(vec![
            key.to_string(),
            num(b.spin_rad_s[j]),
            b.mode.to_string(),
            sci(b.frequency_hz[j]),
            w.to_string(),
        ]);
    }
}

/// The closed-form Campbell diagram of `model` over [`CHAPTER5_SPINS`], first `modes` modes.
pub(crate) fn closed_form_sweep(
    model: &Model,
    name: &str,
    modes: usize,
) -> Result<CampbellDiagram, FiguresError> {
    let (a, b, n) = CHAPTER5_SPINS;
    let spins = SpinSpec::linspace(a, b, n);
    sweep(model, spins.values(), modes, SweepOptions::default()).map_err(error::campbell(name))
}

/// The closed-form data of the Campbell figure: [`CAMPBELL_MODES`] modes over
/// [`CHAPTER5_SPINS`], no FE overlays (fill `fe_fifteen_body`, `fe_converged` to add them).
pub fn campbell_data(model: &Model) -> Result<CampbellData, FiguresError> {
    let d = closed_form_sweep(model, "campbell", CAMPBELL_MODES)?;
    Ok(CampbellData {
        closed_form: FrequencyBranch::from_diagram(&d),
        fe_fifteen_body: None,
        fe_converged: None,
    })
}

/// The Campbell figure: the closed form with the [`BODIES`]-body model and a
/// [`CONVERGED_ELEMENTS`]-element consistent model as markers at [`FE_CAMPBELL_SPINS`]
/// spins.
pub fn campbell(name: &str, data: &mut FigureData) -> Result<BuiltFigure, FiguresError> {
    let model = data.model();
    let mut cd = campbell_data(model)?;
    let (a, b, _) = CHAPTER5_SPINS;
    let spins: Vec<f64> = (0..FE_CAMPBELL_SPINS)
        .map(|j| a + (b - a) * j as f64 / (FE_CAMPBELL_SPINS - 1) as f64)
        .collect();
    let modes = CAMPBELL_MODES;
    let (s, fm) = data.lumped(name)?;
    cd.fe_fifteen_body = Some(fe_branches(s, fm, &spins, modes).map_err(error::fe(name))?);
    let converged = consistent_model(model, CONVERGED_ELEMENTS).map_err(error::fe(name))?;
    let frozen = FrozenModes::new(&converged).map_err(error::fe(name))?;
    cd.fe_converged =
        Some(fe_branches(&converged, &frozen, &spins, modes).map_err(error::fe(name))?);
    let mut built = campbell_figure(&cd);
    built.figure.title = format!(
        "Campbell diagram, first {modes} modes: closed form (lines), {BODIES}-body and {CONVERGED_ELEMENTS}-element FE (markers)"
    );
    Ok(built)
}

/// The finite-element Campbell sweep of the figures: [`gyrobeam_fe::campbell_of`] (the
/// frozen-rotor modes `frozen` of `s`, computed once, every one of them kept in the
/// spinning modal model) at each spin of `spins`, its first `modes` modes as branches in
/// mode order.
pub fn fe_branches(
    s: &StructuralModel,
    frozen: &FrozenModes,
    spins: &[f64],
    modes: usize,
) -> Result<Vec<FrequencyBranch>, gyrobeam_fe::FeError> {
    let r = gyrobeam_fe::campbell_of(s, frozen, spins, modes)?;
    Ok((0..modes)
        .map(|k| FrequencyBranch {
            mode: k + 1,
            spin_rad_s: spins.to_vec(),
            frequency_hz: r.frequency_hz.iter().map(|row| row[k]).collect(),
            whirl: r.whirl.iter().map(|row| row[k]).collect(),
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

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
}
