//! The model of a structure figure run, its settings, and the results its figures share,
//! each computed on first use; the settings the structure family's figures have in common.

use gyrobeam_pde::Whirl;
use gyrobeam_response::{CriticalSpeed, JitterSweep, ModalModel};
use gyrobeam_structure::{
    FeOptions, SpinSelection, SpinSpectrum, StructureAnalysis, StructureCampbell, StructureError,
    StructureModel,
};

use crate::error::FiguresError;

/// Default spin sweep of the structure Campbell diagram \[rad/s\]: start, stop, count.
pub const STRUCTURE_SPINS: (f64, f64, usize) = (0.0, 1000.0, 101);
/// Modes of the structure Campbell diagram.
pub const STRUCTURE_CAMPBELL_MODES: usize = 10;
/// Modes drawn in the mode-shape figure (the first nonzero ones).
pub const STRUCTURE_SHAPE_MODES: usize = 4;
/// Modes whose rotor-axis orbits are drawn (the first nonzero ones).
pub const STRUCTURE_ORBIT_MODES: usize = 6;

/// Wraps a structure error with the figure's name.
pub(crate) fn structure_err(figure: &str) -> impl Fn(StructureError) -> FiguresError + '_ {
    move |source| FiguresError::Structure {
        figure: figure.to_string(),
        source,
    }
}

/// Wraps an exact-method error with the figure's name.
pub(crate) fn exact_err(figure: &str) -> impl Fn(gyrobeam_exact::ExactError) -> FiguresError + '_ {
    move |source| FiguresError::Exact {
        figure: figure.to_string(),
        source,
    }
}

/// The response results the four figures share, computed once.
#[derive(Debug, Clone)]
pub struct ResponseData {
    /// The damped modal model.
    pub modal: ModalModel,
    /// Index of the swept wheel among the system's rotors (rotors, then CMGs).
    pub rotor: usize,
    /// Outputs drawn.
    pub outputs: Vec<String>,
    /// The speeds of the branches and the critical-speed scan \[rad/s\].
    pub speeds_rad_s: Vec<f64>,
    /// Per speed, the first [`RESPONSE_BRANCHES`](crate::structure_response::RESPONSE_BRANCHES) branches: frequency \[Hz\] and whirl
    /// about the wheel's axis.
    pub branches: Vec<Vec<(f64, Whirl)>>,
    /// The critical speeds of [`RESPONSE_ORDERS`](crate::structure_response::RESPONSE_ORDERS) on those branches.
    pub critical: Vec<CriticalSpeed>,
    /// The jitter sweep over [`JITTER_SPEEDS`](crate::structure_response::JITTER_SPEEDS) with [`disturbance`](crate::structure_response::disturbance).
    pub jitter: JitterSweep,
}

/// The model of a structure run, its settings, and the results its figures share (the
/// reduced finite-element analysis, the Campbell sweep, the spectrum at the shape spin),
/// each computed on first use.
pub struct StructureFigureData {
    model: StructureModel,
    label: String,
    spins: Vec<f64>,
    shape_spin: Option<f64>,
    analysis: Option<StructureAnalysis>,
    campbell: Option<StructureCampbell>,
    shapes: Option<SpinSpectrum>,
    rotor: Option<String>,
    pub(crate) response: Option<ResponseData>,
}

impl StructureFigureData {
    /// A run for `model`, called `label` in the titles, with the default sweep
    /// [`STRUCTURE_SPINS`] and the shape spin at its last speed.
    pub fn new(model: &StructureModel, label: &str) -> Self {
        let (a, b, n) = STRUCTURE_SPINS;
        StructureFigureData {
            model: model.clone(),
            label: label.to_string(),
            spins: (0..n)
                .map(|i| a + (b - a) * i as f64 / (n - 1) as f64)
                .collect(),
            shape_spin: None,
            analysis: None,
            campbell: None,
            shapes: None,
            rotor: None,
            response: None,
        }
    }

    /// The wheel (rotor or CMG) whose speed the response figures sweep (default the
    /// first).
    pub fn rotor(mut self, name: &str) -> Self {
        self.rotor = Some(name.to_string());
        self.response = None;
        self
    }

    /// The wheel the response figures sweep, if one was named.
    pub fn response_rotor(&self) -> Option<&str> {
        self.rotor.as_deref()
    }

    /// The spins of the Campbell sweep \[rad/s\] (every rotor and CMG at each).
    pub fn spins(mut self, spins_rad_s: &[f64]) -> Self {
        self.spins = spins_rad_s.to_vec();
        self.campbell = None;
        self
    }

    /// The spin of the mode-shape and orbit figures \[rad/s\] (default: the sweep's last).
    pub fn shape_spin(mut self, spin_rad_s: f64) -> Self {
        self.shape_spin = Some(spin_rad_s);
        self.shapes = None;
        self
    }

    /// The model.
    pub fn model(&self) -> &StructureModel {
        &self.model
    }

    /// The model's name in titles.
    pub fn label(&self) -> &str {
        &self.label
    }

    /// The Campbell sweep's spins \[rad/s\].
    pub fn sweep(&self) -> &[f64] {
        &self.spins
    }

    /// The spin of the mode-shape and orbit figures \[rad/s\].
    pub fn spin_of_shapes(&self) -> f64 {
        self.shape_spin
            .or_else(|| self.spins.last().copied())
            .unwrap_or(0.0)
    }

    /// The reduced finite-element analysis (frozen modes for the Campbell modes).
    pub(crate) fn analysis(&mut self, figure: &str) -> Result<&StructureAnalysis, FiguresError> {
        if self.analysis.is_none() {
            let a = StructureAnalysis::new(
                &self.model,
                STRUCTURE_CAMPBELL_MODES,
                &FeOptions::default(),
            )
            .map_err(structure_err(figure))?;
            self.analysis = Some(a);
        }
        Ok(self.analysis.as_ref().expect("just set"))
    }

    /// The Campbell sweep, every spinning part driven.
    pub(crate) fn campbell(&mut self, figure: &str) -> Result<&StructureCampbell, FiguresError> {
        if self.campbell.is_none() {
            if self.spins.len() < 2 {
                return Err(FiguresError::Data {
                    figure: figure.into(),
                    message: "the Campbell diagram needs at least two spins".into(),
                });
            }
            let spins = self.spins.clone();
            let a = self.analysis(figure)?;
            let sel = SpinSelection::new(a, &[]).map_err(structure_err(figure))?;
            let c = gyrobeam_structure::campbell(a, &sel, &spins, STRUCTURE_CAMPBELL_MODES)
                .map_err(structure_err(figure))?;
            self.campbell = Some(c);
        }
        Ok(self.campbell.as_ref().expect("just set"))
    }

    /// The spectrum (reduced shapes) at the shape spin, enough modes for the shape and
    /// orbit figures after the 0 Hz entries.
    pub(crate) fn shapes(&mut self, figure: &str) -> Result<&SpinSpectrum, FiguresError> {
        if self.shapes.is_none() {
            let spin = self.spin_of_shapes();
            let a = self.analysis(figure)?;
            let sel = SpinSelection::new(a, &[]).map_err(structure_err(figure))?;
            let spins = sel.spins(a, spin);
            let want = STRUCTURE_SHAPE_MODES.max(STRUCTURE_ORBIT_MODES) + 12;
            let s = a.reduced.spectrum_first(&spins, want);
            self.shapes = Some(s);
        }
        Ok(self.shapes.as_ref().expect("just set"))
    }

    /// The colour index of mode `k` (0-based) at the shape spin: its Campbell branch when
    /// the shape spin is one of the sweep's speeds (the same mode, the same colour), else
    /// its position.
    pub(crate) fn colour_index(&mut self, figure: &str, k: usize) -> Result<usize, FiguresError> {
        let spin = self.spin_of_shapes();
        let c = self.campbell(figure)?;
        let scale = c.spin_rad_s.iter().fold(1.0f64, |m, s| m.max(s.abs()));
        let j = c
            .spin_rad_s
            .iter()
            .position(|s| (s - spin).abs() <= 1e-12 * scale);
        Ok(match j {
            Some(j) if k < c.branch[j].len() => c.branch[j][k],
            _ => k,
        })
    }
}
