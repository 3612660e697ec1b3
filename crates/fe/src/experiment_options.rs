//! Builder-style construction of [`ExperimentOptions`]: the default is the thesis'
//! section 6.3 run ([`ExperimentOptions::thesis`]), and each setter changes one field.
//!
//! ```
//! use gyrobeam_fe::experiment::ExperimentOptions;
//! use gyrobeam_fe::integrate::Integrator;
//! let o = ExperimentOptions::default().integrator(Integrator::ImplicitMidpoint).dt_s(1e-3);
//! assert_eq!(o.spin_rad_s, 10.0);
//! ```

use crate::experiment::ExperimentOptions;
use crate::integrate::Integrator;
use crate::{FeError, Keep};

/// Largest number of steps of one experiment run (a million steps of the reduced model take
/// seconds; more is refused before the run starts rather than left running for minutes).
pub const MAX_EXPERIMENT_STEPS: f64 = 1e6;

impl Default for ExperimentOptions {
    fn default() -> Self {
        ExperimentOptions::thesis()
    }
}

impl ExperimentOptions {
    /// Checks the options before a run: the spin finite and nonzero (the experiment
    /// follows a whirling closed-form mode; at zero spin the Tisserand system is singular),
    /// the damping ratio finite and $\ge 0$, the step and end time by
    /// [`crate::check_steps`] with at most [`crate::MAX_EXPERIMENT_STEPS`] steps.
    ///
    /// ```
    /// use gyrobeam_fe::experiment::ExperimentOptions;
    /// assert!(ExperimentOptions::default().check().is_ok());
    /// assert!(ExperimentOptions::default().spin_rad_s(0.0).check().is_err());
    /// ```
    pub fn check(&self) -> Result<(), FeError> {
        if !(self.spin_rad_s.is_finite() && self.spin_rad_s != 0.0) {
            return Err(FeError::InvalidArgument {
                name: "spin",
                value: self.spin_rad_s,
                requirement: "finite and nonzero",
            });
        }
        if !(self.damping_ratio.is_finite() && self.damping_ratio >= 0.0) {
            return Err(FeError::InvalidArgument {
                name: "damping",
                value: self.damping_ratio,
                requirement: "finite and >= 0",
            });
        }
        crate::check_steps(self.dt_s, self.t_end_s, MAX_EXPERIMENT_STEPS)
    }

    /// Sets [`ExperimentOptions::spin_rad_s`].
    pub fn spin_rad_s(mut self, v: f64) -> Self {
        self.spin_rad_s = v;
        self
    }
    /// Sets [`ExperimentOptions::mode`].
    pub fn mode(mut self, v: usize) -> Self {
        self.mode = v;
        self
    }
    /// Sets [`ExperimentOptions::keep`].
    pub fn keep(mut self, v: Keep) -> Self {
        self.keep = v;
        self
    }
    /// Sets [`ExperimentOptions::integrator`].
    pub fn integrator(mut self, v: Integrator) -> Self {
        self.integrator = v;
        self
    }
    /// Sets [`ExperimentOptions::dt_s`].
    pub fn dt_s(mut self, v: f64) -> Self {
        self.dt_s = v;
        self
    }
    /// Sets [`ExperimentOptions::t_end_s`].
    pub fn t_end_s(mut self, v: f64) -> Self {
        self.t_end_s = v;
        self
    }
    /// Sets [`ExperimentOptions::damping_ratio`].
    pub fn damping_ratio(mut self, v: f64) -> Self {
        self.damping_ratio = v;
        self
    }
}
