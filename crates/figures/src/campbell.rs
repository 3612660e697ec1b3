//! The Campbell diagram beyond the thesis: the closed-form branches over the Chapter 5 spin
//! range with the finite-element models as markers, and the finite-element Campbell sweep.

use gyrobeam_campbell::{critical_speeds, sweep, CampbellDiagram, SpinSpec, SweepOptions};
use gyrobeam_fe::{consistent_model, FrozenModes};
use gyrobeam_pde::{Model, Whirl};
use gyrobeam_plot::style::Colour;
use gyrobeam_plot::{Series, SeriesStyle, Table};

pub use crate::branch::FrequencyBranch;
pub use crate::campbell_layout::{campbell_figure, CampbellData};
use crate::data::{FigureData, BODIES, CHAPTER5_SPINS};
use crate::error::{self, FiguresError};
use crate::layout::{num, sci, whirl_dash, BuiltFigure};
use crate::matching::matched_fe_modes;

/// Number of modes in the Campbell figure.
pub const CAMPBELL_MODES: usize = 10;
/// Elements of the converged consistent model in the Campbell overlay.
pub const CONVERGED_ELEMENTS: usize = 100;
/// FE marker spins of the Campbell overlay: 0..1000 rad/s in steps of 50.
pub const FE_CAMPBELL_SPINS: usize = 21;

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

pub(crate) fn push_branch_rows(table: &mut Table, key: &str, b: &FrequencyBranch) {
    for j in 0..b.spin_rad_s.len().min(b.frequency_hz.len()) {
        let w = b.whirl.get(j).copied().unwrap_or(Whirl::None);
        table.push(vec![
            key.to_string(),
            num(b.spin_rad_s[j]),
            b.mode.to_string(),
            sci(b.frequency_hz[j]),
            w.to_string(),
            String::new(),
            String::new(),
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
/// [`CHAPTER5_SPINS`], the critical speeds of `orders`, the mode families named from the
/// frozen-rotor frequencies `frozen` of a converged model, no FE overlays (fill
/// `fe_fifteen_body`, `fe_converged` to add them).
pub fn campbell_data(
    model: &Model,
    orders: &[f64],
    frozen: &FrozenModes,
) -> Result<CampbellData, FiguresError> {
    let name = "campbell";
    let d = closed_form_sweep(model, name, CAMPBELL_MODES)?;
    let closed_form = FrequencyBranch::from_diagram(&d);
    let (a, b, _) = CHAPTER5_SPINS;
    let critical =
        critical_speeds(model, orders, CAMPBELL_MODES, (a, b)).map_err(error::campbell(name))?;
    let families = mode_families(&closed_form, frozen);
    Ok(CampbellData {
        closed_form,
        families,
        orders: orders.to_vec(),
        critical,
        fe_fifteen_body: None,
        fe_converged: None,
    })
}

/// The family of each closed-form branch at rest, where bending and torsion decouple:
/// "nutation" for the branch at 0 Hz, else `B`n or `T`n for the nearest frozen-rotor
/// bending or torsion frequency of `frozen`.
pub fn mode_families(branches: &[FrequencyBranch], frozen: &FrozenModes) -> Vec<String> {
    let bend = frozen.bending.elastic_frequencies_hz();
    let tors = frozen.torsion.elastic_frequencies_hz();
    branches
        .iter()
        .map(|b| {
            let f0 = b.frequency_hz.first().copied().unwrap_or(0.0);
            let near = |v: &[f64]| {
                v.iter()
                    .enumerate()
                    .map(|(i, &f)| (i + 1, (f - f0).abs()))
                    .min_by(|x, y| x.1.total_cmp(&y.1))
            };
            match (near(&bend), near(&tors)) {
                _ if f0 < 1e-3 => "nutation".to_string(),
                (Some((i, db)), Some((_, dt))) if db <= dt => format!("B{i}"),
                (_, Some((j, _))) => format!("T{j}"),
                (Some((i, _)), None) => format!("B{i}"),
                (None, None) => String::new(),
            }
        })
        .collect()
}

/// The Campbell figure: the closed form with the [`BODIES`]-body model and a
/// [`CONVERGED_ELEMENTS`]-element consistent model as markers at [`FE_CAMPBELL_SPINS`]
/// spins, matched to the branches by shape and whirl, and the excitation orders of `data`.
pub fn campbell(name: &str, data: &mut FigureData) -> Result<BuiltFigure, FiguresError> {
    let model = data.model();
    let orders = data.orders().to_vec();
    let converged = consistent_model(model, CONVERGED_ELEMENTS).map_err(error::fe(name))?;
    let frozen = FrozenModes::new(&converged).map_err(error::fe(name))?;
    let mut cd = campbell_data(model, &orders, &frozen)?;
    let (a, b, _) = CHAPTER5_SPINS;
    let spins: Vec<f64> = (0..FE_CAMPBELL_SPINS)
        .map(|j| a + (b - a) * j as f64 / (FE_CAMPBELL_SPINS - 1) as f64)
        .collect();
    let modes = CAMPBELL_MODES;
    let (s, fm) = data.lumped(name)?;
    cd.fe_fifteen_body = Some(matched_fe_modes(name, model, s, fm, &spins, modes)?);
    cd.fe_converged = Some(matched_fe_modes(
        name, model, &converged, &frozen, &spins, modes,
    )?);
    let mut built = campbell_figure(&cd);
    built.figure.title = format!(
        "Campbell diagram, first {modes} modes: closed form (lines), {BODIES}-body and {CONVERGED_ELEMENTS}-element FE (markers)"
    );
    Ok(built)
}
