//! [`NaturalMode`] for the finite-element modes, so a caller can treat them like the closed
//! form's [`gyrobeam_pde::ModeShape`].

use gyrobeam_pde::{NaturalMode, SampledShape, Whirl};

use crate::full::FullSpinningMode;
use crate::spinning::SpinningMode;

impl NaturalMode for SpinningMode {
    fn omega_rad_s(&self) -> f64 {
        self.omega_rad_s
    }

    fn whirl(&self) -> Whirl {
        self.whirl
    }

    fn tip_slope(&self) -> f64 {
        self.tip_slope_rad
    }

    fn tip_twist(&self) -> f64 {
        self.tip_twist_rad
    }

    /// The structural model's stations (nodes or body centres).
    fn sampled_shape(&self, _points: usize) -> SampledShape {
        SampledShape {
            z_m: self.z_m.clone(),
            bending_m: self.bending_m.clone(),
            torsion_rad: self.torsion_rad.clone(),
        }
    }
}

impl NaturalMode for FullSpinningMode {
    fn omega_rad_s(&self) -> f64 {
        self.omega_rad_s
    }

    fn whirl(&self) -> Whirl {
        self.whirl
    }

    /// The slope at the last node, where the rotor sits.
    fn tip_slope(&self) -> f64 {
        self.bending_slope_rad.last().copied().unwrap_or(0.0)
    }

    /// The twist at the last node, where the rotor sits.
    fn tip_twist(&self) -> f64 {
        self.torsion_rad.last().copied().unwrap_or(0.0)
    }

    /// The nodes of the mesh.
    fn sampled_shape(&self, _points: usize) -> SampledShape {
        SampledShape {
            z_m: self.z_m.clone(),
            bending_m: self.bending_m.clone(),
            torsion_rad: self.torsion_rad.clone(),
        }
    }
}
