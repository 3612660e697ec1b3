//! The Campbell diagram as a report: the model, the spins, the frequencies and whirl of
//! every mode at every spin, and the branch events. It is the output contract shared by
//! every solver (the closed form here, the finite-element models in `gyrobeam-fe`), so the
//! command line prints them the same way.

use gyrobeam_pde::{Model, Whirl};

use crate::spectrum::NaturalFrequency;
use crate::sweep::{
    branch_events, sweep_with_progress, BranchEvent, CampbellDiagram, SweepOptions,
};
use crate::CampbellError;

/// A Campbell diagram in the JSON contract of `gyrobeam campbell --format json`.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct CampbellReport {
    /// The model the diagram belongs to.
    pub model: Model,
    /// Spin rates \[rad/s\].
    pub spin_rad_s: Vec<f64>,
    /// `frequency_hz[j][k]`: mode `k + 1` at spin `j` \[Hz\].
    pub frequency_hz: Vec<Vec<f64>>,
    /// `whirl[j][k]`: `"forward"`, `"backward"` or `"none"` (zero spin).
    pub whirl: Vec<Vec<Whirl>>,
    /// Veerings and crossings between neighbouring modes.
    pub events: Vec<BranchEvent>,
}

impl CampbellReport {
    /// The report of a closed-form sweep of `model`.
    pub fn from_diagram(model: &Model, diagram: CampbellDiagram) -> Self {
        CampbellReport {
            model: *model,
            frequency_hz: diagram.frequency_hz(),
            whirl: diagram.whirl(),
            spin_rad_s: diagram.spin_rad_s,
            events: diagram.events,
        }
    }

    /// The report of any solver's table of branches: `rows[j][k]` is mode `k + 1` at
    /// `spins[j]`; the events are found by [`branch_events`], as for a closed-form sweep.
    pub fn from_rows(model: &Model, spins: &[f64], rows: &[Vec<NaturalFrequency>]) -> Self {
        CampbellReport {
            model: *model,
            spin_rad_s: spins.to_vec(),
            frequency_hz: rows
                .iter()
                .map(|r| r.iter().map(|f| f.frequency_hz).collect())
                .collect(),
            whirl: rows
                .iter()
                .map(|r| r.iter().map(|f| f.whirl).collect())
                .collect(),
            events: branch_events(spins, rows),
        }
    }

    /// Number of modes per spin.
    pub fn modes(&self) -> usize {
        self.frequency_hz.first().map_or(0, Vec::len)
    }
}

/// Solves the first `modes` frequencies of `model` at each of `spins_rad_s`.
///
/// ```
/// use gyrobeam_campbell::campbell_report;
/// use gyrobeam_pde::Model;
/// let r = campbell_report(&Model::thesis(), &[0.0, 500.0, 1000.0], 3).unwrap();
/// assert_eq!(r.frequency_hz.len(), 3);
/// assert_eq!(r.frequency_hz[0][0], 0.0); // the rigid rotation at zero spin
/// ```
pub fn campbell_report(
    model: &Model,
    spins_rad_s: &[f64],
    modes: usize,
) -> Result<CampbellReport, CampbellError> {
    campbell_report_with_progress(model, spins_rad_s, modes, &|_| {})
}

/// [`campbell_report`] with a progress callback (number of spins just finished).
pub fn campbell_report_with_progress(
    model: &Model,
    spins_rad_s: &[f64],
    modes: usize,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<CampbellReport, CampbellError> {
    let d = sweep_with_progress(model, spins_rad_s, modes, SweepOptions::default(), progress)?;
    Ok(CampbellReport::from_diagram(model, d))
}
