//! # gyrobeam
//!
//! Vibration of a free-free beam carrying a spinning axisymmetric rotor at its tip, after
//! J. R. Canavin, *Vibration of a Flexible Spacecraft with Momentum Exchange Controllers*
//! (UCLA-ENG-7631, 1976). This facade re-exports every workspace crate as a module and
//! provides the report types behind the `gyrobeam` command line, which only parses
//! arguments and prints these reports.
//!
//! * [`pde`]: the continuum model, its boundary-value problem, characteristic function,
//!   root count and complex mode shapes (thesis chapter 5).
//! * [`campbell`]: natural frequencies at any spin, and sweeps against spin rate.
//! * [`exact`]: exact natural frequencies and modes of frames of uniform members with
//!   rotors (dynamic stiffness, Wittrick-Williams count).
//! * [`fe`]: finite-element models (chapters 4 and 6): lumped and consistent meshes,
//!   frozen and spinning modes, truncation, the section 6.3 experiment.
//! * [`frames`]: floating reference frames of a deformable body (chapters 2-3).
//! * [`outofplane`]: out-of-plane bending under a spin-rate change (section 5.3).
//! * [`hybrid`]: hub and appendage in hybrid coordinates (appendix D).
//! * [`structure`]: structure model files (members, rigid bodies, rotors, CMGs, supports,
//!   imported matrices), their finite-element assembly, frozen modes and attachment
//!   vectors, the reduced gyroscopic eigenproblem per speed with its inertia-count
//!   certificate, matrix export and time simulation.
//! * [`response`]: forced response: damping, complex modes, critical wheel speeds,
//!   frequency response, wheel-speed jitter, state-space export.
//! * [`numerics`]: what several crates share: count-certified zeroin, Gauss-Legendre,
//!   time integrators, Hermite assembly, the whirl rule, banded LDL^H.
//! * [`figures`]: the figure catalogue, computing every figure's data;
//!   [`plot`]: draws them (SVG, PNG).
//! * [`schema`]: the JSON Schema of the model files (`gyrobeam model --schema`);
//!   [`structure_solver`]: the choice between the exact and the finite-element method.
//!
//! ```
//! use gyrobeam::{campbell::campbell_report, modes_report, pde::Model};
//! let model = Model::thesis();
//! let report = campbell_report(&model, &[0.0, 500.0, 1000.0], 3).unwrap();
//! assert_eq!(report.frequency_hz.len(), 3);
//! let modes = modes_report(&model, 1000.0, 2, 11).unwrap();
//! assert_eq!(modes.modes[0].whirl, gyrobeam::pde::Whirl::Forward);
//! ```
#![warn(missing_docs)]
#![deny(clippy::float_cmp)]

pub use gyrobeam_campbell as campbell;
pub use gyrobeam_exact as exact;
pub use gyrobeam_fe as fe;
pub use gyrobeam_figures as figures;
pub use gyrobeam_frames as frames;
pub use gyrobeam_hybrid as hybrid;
pub use gyrobeam_numerics as numerics;
pub use gyrobeam_outofplane as outofplane;
pub use gyrobeam_pde as pde;
pub use gyrobeam_plot as plot;
pub use gyrobeam_response as response;
pub use gyrobeam_structure as structure;
pub mod schema;
pub mod structure_request;
pub mod structure_solver;

pub use campbell::{campbell_report, campbell_report_with_progress, CampbellReport};

use campbell::{CampbellError, Spectrum};
use pde::{Model, NaturalMode, PdeError, Whirl};
use serde::Serialize;

/// Errors of the facade: those of the crates, plus file I/O.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// From the continuum model.
    #[error(transparent)]
    Pde(#[from] PdeError),
    /// From the root finder.
    #[error(transparent)]
    Campbell(#[from] CampbellError),
    /// A file could not be read or written.
    #[error("{path}: {message}")]
    Io {
        /// The file.
        path: String,
        /// The operating system's description.
        message: String,
    },
    /// A request whose work or memory exceeds a documented limit.
    #[error("{what} = {requested} exceeds the limit of {limit}")]
    TooLarge {
        /// What was counted, e.g. `modes x points`.
        what: &'static str,
        /// The requested amount.
        requested: usize,
        /// The limit.
        limit: usize,
    },
}

/// Tip amplitudes of a mode: the semi-axes of the rotor-shaft tip ellipse.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TipAmplitudes {
    /// $f'(L)$ \[rad\], the bending slope at the tip (semi-axis along $\hat b_3$).
    pub slope: f64,
    /// $g(L)$ \[rad\], the twist at the tip (semi-axis along $\hat b_2$).
    pub twist: f64,
}

/// One mode in the JSON contract of `gyrobeam modes --format json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModeReport {
    /// Mode number (1 = nutation branch).
    pub index: usize,
    /// Frequency \[Hz\].
    pub frequency_hz: f64,
    /// Circular frequency \[rad/s\].
    pub omega_rad_s: f64,
    /// Period \[s\] (infinite for the 0 Hz mode at zero spin).
    #[serde(serialize_with = "gyrobeam_numerics::infinite_as_none")]
    pub period_s: f64,
    /// Whirl direction.
    pub whirl: Whirl,
    /// Tip slope and twist amplitudes.
    pub tip: TipAmplitudes,
    /// Sample points $z$ \[m\].
    pub z_m: Vec<f64>,
    /// $f(z)$ \[m\]: real motion $u_1 = f\cos\omega t$.
    pub bending: Vec<f64>,
    /// $g(z)$ \[rad\]: real motion $\psi = g\sin\omega t$.
    pub torsion: Vec<f64>,
}

/// The modes of one spin rate in the JSON contract of `gyrobeam modes --format json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModesReport {
    /// Spin rate \[rad/s\].
    pub spin_rad_s: f64,
    /// How the shapes are scaled.
    pub normalisation: &'static str,
    /// The modes, ascending in frequency.
    pub modes: Vec<ModeReport>,
}

/// The most modes one [`modes_report`] is asked for (`gyrobeam modes --modes`, also for
/// structure models, and `modes=` in Python): each needs its own root search and null
/// vector.
pub const MAX_SHAPE_MODES: usize = 2000;

/// The most sample points along the beam of one [`modes_report`] (`--points`).
pub const MAX_SHAPE_POINTS: usize = 1_000_000;

/// The most shape samples (modes times points) one [`modes_report`] computes: each costs
/// three `f64` plus the shape evaluation.
pub const MAX_MODE_SAMPLES: usize = 1_000_000;

/// Normalisation statement used in [`ModesReport`].
pub const NORMALISATION: &str = "int_0^L (m f^2 + I_P g^2) dz + M_R f(L)^2 + I_T (f'(L)^2 + g(L)^2) = 1 kg m^2; f(L) > 0; u1 = f cos(wt), psi = g sin(wt)";

/// The first `modes` mode shapes of `model` at `spin_rad_s`, each sampled at `points >= 2`
/// evenly spaced stations from $z = 0$ to $z = L$.
///
/// At zero spin mode 1 is the 0 Hz rigid rotation; its shape is reported as the rigid
/// rotation about the centre of mass ($f = z - z_c$, scaled to unit modal mass).
pub fn modes_report(
    model: &Model,
    spin_rad_s: f64,
    modes: usize,
    points: usize,
) -> Result<ModesReport, Error> {
    let samples = modes.saturating_mul(points);
    if samples > MAX_MODE_SAMPLES {
        return Err(Error::TooLarge {
            what: "modes x points",
            requested: samples,
            limit: MAX_MODE_SAMPLES,
        });
    }
    let spectrum = Spectrum::new(model, spin_rad_s)?;
    let freqs = spectrum.first(modes)?;
    let mut out = Vec::with_capacity(modes);
    for f in &freqs {
        let shape = spectrum.mode_shape(f)?;
        let sampled = shape.sampled_shape(points);
        out.push(ModeReport {
            index: f.index,
            frequency_hz: f.frequency_hz,
            omega_rad_s: f.omega_rad_s,
            period_s: shape.period_s(),
            whirl: f.whirl,
            tip: TipAmplitudes {
                slope: shape.tip_slope(),
                twist: shape.tip_twist(),
            },
            z_m: sampled.z_m,
            bending: sampled.bending_m,
            torsion: sampled.torsion_rad,
        });
    }
    Ok(ModesReport {
        spin_rad_s,
        normalisation: NORMALISATION,
        modes: out,
    })
}

pub use gyrobeam_response::thesis::{
    beam_spin_limit_rad_s, check_beam_spin, MAX_BEAM_GYROSCOPIC_RATIO,
};

/// Reads a model file (the JSON contract of [`pde::model`]); errors name the field.
///
/// A model whose bending or torsion frequency scale lies outside
/// [`pde::characteristic::FREQUENCY_SCALE_RANGE_RAD_S`] is refused here, naming the field
/// that pushes the scale furthest out, so that every command (closed form, finite
/// elements, response) refuses it alike instead of failing later in its own solver.
pub fn read_model_file(path: &str) -> Result<Model, Error> {
    let text =
        gyrobeam_structure::limits::read_text(std::path::Path::new(path)).map_err(|message| {
            Error::Io {
                path: path.to_string(),
                message,
            }
        })?;
    let model = Model::from_json_str(&text)?;
    pde::Characteristic::new(&model, 0.0)?;
    Ok(model)
}
