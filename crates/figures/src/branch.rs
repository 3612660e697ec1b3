//! One branch of a Campbell diagram as figure data: a mode's frequency against spin, and
//! its runs of one whirl direction for drawing.

use gyrobeam_campbell::CampbellDiagram;
use gyrobeam_pde::Whirl;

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
