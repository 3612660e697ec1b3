//! The numbers several figures share, computed once per run on first use, and the settings
//! of the thesis' examples that the figure families have in common.

use gyrobeam_fe::experiment::{self, ExperimentOptions, ExperimentResult};
use gyrobeam_fe::{lumped_model, FrozenModes, StructuralModel};
use gyrobeam_pde::{ModeShape, Model};

use crate::error::{self, FiguresError};

/// Spin rate of the thesis' mode-shape figures (Figs. 5.5-5.10) \[rad/s\].
pub const MODE_SHAPE_SPIN_RAD_S: f64 = 1000.0;
/// The Chapter 5 spin range \[rad/s\] and its number of samples.
pub const CHAPTER5_SPINS: (f64, f64, usize) = (0.0, 1000.0, 201);
/// Excitation orders drawn on the Campbell diagram by default (1X, 2X).
pub const DEFAULT_ORDERS: [f64; 2] = [1.0, 2.0];
/// Bodies of the thesis' lumped model (section 6.2).
pub const BODIES: usize = 15;

/// The model of a run and the finite-element results its figures share (the 15-body
/// model with its frozen-rotor modes, the section 6.3 experiment), each computed on first
/// use so that a run of a few figures computes only what they need.
pub struct FigureData<'m> {
    model: &'m Model,
    lumped: Option<(StructuralModel, FrozenModes)>,
    experiment: Option<(ExperimentResult, ModeShape)>,
    orders: Vec<f64>,
}

impl<'m> FigureData<'m> {
    /// Nothing computed yet.
    pub fn new(model: &'m Model) -> Self {
        FigureData {
            model,
            lumped: None,
            experiment: None,
            orders: DEFAULT_ORDERS.to_vec(),
        }
    }

    /// The excitation orders of the Campbell diagram (default [`DEFAULT_ORDERS`]).
    pub fn with_orders(mut self, orders: &[f64]) -> Self {
        self.orders = orders.to_vec();
        self
    }

    /// The excitation orders of the Campbell diagram.
    pub fn orders(&self) -> &[f64] {
        &self.orders
    }

    /// The model every figure is computed for.
    pub fn model(&self) -> &'m Model {
        self.model
    }

    /// The thesis' [`BODIES`]-body lumped model and its frozen-rotor modes.
    pub(crate) fn lumped(
        &mut self,
        figure: &str,
    ) -> Result<&(StructuralModel, FrozenModes), FiguresError> {
        if self.lumped.is_none() {
            let s = lumped_model(self.model, BODIES).map_err(error::fe(figure))?;
            let f = FrozenModes::new(&s).map_err(error::fe(figure))?;
            self.lumped = Some((s, f));
        }
        Ok(self.lumped.as_ref().expect("just set"))
    }

    /// The section 6.3 experiment on the lumped model and the closed-form mode it starts
    /// from.
    pub(crate) fn experiment(
        &mut self,
        figure: &str,
    ) -> Result<&(ExperimentResult, ModeShape), FiguresError> {
        if self.experiment.is_none() {
            let model = *self.model;
            let options = ExperimentOptions::thesis();
            let r = {
                let (s, _) = self.lumped(figure)?;
                experiment::run(s, &options).map_err(error::fe(figure))?
            };
            let cf =
                gyrobeam_campbell::natural_frequencies(&model, options.spin_rad_s, options.mode)
                    .map_err(error::campbell(figure))?;
            let shape =
                ModeShape::new(&model, options.spin_rad_s, cf[options.mode - 1].omega_rad_s)
                    .map_err(error::pde(figure))?;
            self.experiment = Some((r, shape));
        }
        Ok(self.experiment.as_ref().expect("just set"))
    }
}
