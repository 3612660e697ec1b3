//! One structure ready for spectra: assembled, rigid motions, frozen modes, reduced.

use nalgebra::{DVector, Vector3};
use num_complex::Complex64;

use gyrobeam_pde::Whirl;

use crate::assembly::AssembledSystem;
use crate::frozen::FrozenModes;
use crate::model::StructureModel;
use crate::rigid::RigidModes;
use crate::spinning::{ReducedSystem, SpinSpectrum};
use crate::StructureError;

/// The most frozen modes kept in the reduced problem that the command line (`--keep`) and
/// the Python package accept.
pub const MAX_KEEP: usize = 100_000;

/// Options of the finite-element analysis.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub struct FeOptions {
    /// Frozen modes kept in the reduced problem; `None`: three times the modes requested,
    /// at least 60 (or all there are).
    pub keep: Option<usize>,
    /// Enrich the frozen modes with attachment vectors at the rotor nodes (default true).
    pub attachments: bool,
}

impl Default for FeOptions {
    fn default() -> Self {
        FeOptions {
            keep: None,
            attachments: true,
        }
    }
}

impl FeOptions {
    /// Sets the number of frozen modes kept.
    pub fn keep(mut self, keep: usize) -> Self {
        self.keep = Some(keep);
        self
    }

    /// Sets whether attachment vectors enrich the basis.
    pub fn attachments(mut self, on: bool) -> Self {
        self.attachments = on;
        self
    }
}

/// A structure reduced for spinning analyses.
#[derive(Debug, Clone)]
pub struct StructureAnalysis {
    /// The model.
    pub model: StructureModel,
    /// Its finite-element system.
    pub system: AssembledSystem,
    /// Its rigid motions.
    pub rigid: RigidModes,
    /// Its frozen-rotor elastic modes.
    pub frozen: FrozenModes,
    /// The reduced gyroscopic system.
    pub reduced: ReducedSystem,
    /// Rows of the reduced basis at the node rotations of each spinning part (3 x (k+n)).
    pub spinner_rows: Vec<nalgebra::DMatrix<f64>>,
}

impl StructureAnalysis {
    /// Assembles and reduces `model` for the first `modes` natural frequencies.
    pub fn new(
        model: &StructureModel,
        modes: usize,
        options: &FeOptions,
    ) -> Result<Self, StructureError> {
        let system = AssembledSystem::new(model);
        system.check_moves()?;
        let rigid = RigidModes::new(model, &system);
        Self::from_assembly(model, system, rigid, modes, options)
    }

    /// [`StructureAnalysis::new`] on the assembly `system` of `model` and its rigid motions
    /// `rigid` (from [`AssembledSystem::new`] and [`RigidModes::new`]), for a caller that
    /// needs them before the reduction and would otherwise assemble the model twice.
    pub fn from_assembly(
        model: &StructureModel,
        system: AssembledSystem,
        rigid: RigidModes,
        modes: usize,
        options: &FeOptions,
    ) -> Result<Self, StructureError> {
        let keep = options.keep.unwrap_or((3 * modes).max(60));
        if keep == 0 {
            return Err(StructureError::Request {
                option: "keep".into(),
                reason: "must be >= 1".into(),
            });
        }
        let mut attach: Vec<usize> = Vec::new();
        if options.attachments {
            for node in model
                .rotors()
                .iter()
                .map(|r| r.node)
                .chain(model.cmgs().iter().map(|c| c.node))
            {
                attach.extend(system.index[node][3..].iter().flatten());
            }
            attach.extend(&system.gimbal_index);
            attach.sort_unstable();
            attach.dedup();
        }
        let dof = system.dim();
        let vectors = keep.min(dof.saturating_sub(rigid.count())) + attach.len();
        crate::limits::check_work(
            if options.keep.is_some() {
                "--keep"
            } else {
                "--modes"
            },
            &format!("{dof} coordinates x ({vectors} frozen modes and attachment vectors)^2"),
            dof as f64 * (vectors as f64).powi(2),
            crate::limits::MAX_SETUP_WORK,
            "ask for fewer modes (or --keep), or use fewer elements",
        )?;
        let frozen =
            FrozenModes::with_attachments(&system.mass, &system.stiffness, &rigid, keep, &attach)?;
        let reduced = ReducedSystem::new(&system, &rigid, &frozen);
        let dim = reduced.basis.ncols();
        let spinner_rows = model
            .rotors()
            .iter()
            .map(|r| r.node)
            .chain(model.cmgs().iter().map(|c| c.node))
            .map(|node| {
                nalgebra::DMatrix::from_fn(3, dim, |r, c| {
                    system.index[node][3 + r].map_or(0.0, |i| reduced.basis[(i, c)])
                })
            })
            .collect();
        Ok(StructureAnalysis {
            spinner_rows,
            model: model.clone(),
            system,
            rigid,
            frozen,
            reduced,
        })
    }

    /// Number of frequencies listed at these spins: $n + \mathrm{rank}(G_{RR})/2$ (plus the
    /// 0 Hz entries at zero total angular momentum).
    pub fn spectrum(&self, spins_rad_s: &[f64]) -> SpinSpectrum {
        self.reduced.spectrum(spins_rad_s)
    }

    /// The full-coordinate complex amplitude of a reduced shape.
    pub fn full_shape(&self, x: &DVector<Complex64>) -> DVector<Complex64> {
        self.reduced.basis.map(|v| Complex64::new(v, 0.0)) * x
    }

    /// Complex rotation amplitude of model node `node` in a full shape.
    pub fn node_rotation(&self, full: &DVector<Complex64>, node: usize) -> [Complex64; 3] {
        let idx = &self.system.index[node];
        [3, 4, 5].map(|k| idx[k].map_or(Complex64::new(0.0, 0.0), |i| full[i]))
    }

    /// Complex displacement amplitude of mesh point `point` in a full shape.
    pub fn point_displacement(&self, full: &DVector<Complex64>, point: usize) -> [Complex64; 3] {
        let idx = &self.system.index[point];
        [0, 1, 2].map(|k| idx[k].map_or(Complex64::new(0.0, 0.0), |i| full[i]))
    }

    /// The spin axis and node of each spinning part (rotors, then CMGs at zero gimbal).
    pub fn spinner_axes(&self) -> Vec<(usize, [f64; 3])> {
        self.model
            .rotors()
            .iter()
            .map(|r| (r.node, r.axis))
            .chain(self.model.cmgs().iter().map(|c| (c.node, c.spin_axis)))
            .collect()
    }

    /// The shaft-tip ellipse of each spinning part for a reduced shape `x` (cheap: only
    /// the rows at the parts' nodes); see [`StructureAnalysis::ellipses`] for the rules.
    pub fn ellipses_reduced(&self, x: &DVector<Complex64>, spinning: bool) -> Vec<ShaftEllipse> {
        let scale = x.iter().fold(0.0f64, |a, v| a.max(v.norm()));
        self.spinner_axes()
            .into_iter()
            .zip(&self.spinner_rows)
            .map(|((_, axis), rows)| {
                let th = rows.map(|v| Complex64::new(v, 0.0)) * x;
                let mut e = ShaftEllipse::new([th[0], th[1], th[2]], axis);
                if !spinning || e.semi_minor_rad <= 1e-8 * scale {
                    e.whirl = Whirl::None;
                }
                e
            })
            .collect()
    }

    /// The shaft-tip ellipse of each spinning part in a full shape. An ellipse whose
    /// minor axis is below $10^{-8}$ of the shape's largest rotation is a line (no whirl),
    /// as is every ellipse when no part spins (`spinning` false).
    pub fn ellipses(&self, full: &DVector<Complex64>, spinning: bool) -> Vec<ShaftEllipse> {
        let scale = self
            .system
            .coordinates
            .iter()
            .zip(full.iter())
            .filter(|(c, _)| matches!(c, crate::Coordinate::Node { dof, .. } if dof.index() >= 3))
            .fold(0.0f64, |a, (_, v)| a.max(v.norm()));
        self.spinner_axes()
            .into_iter()
            .map(|(node, axis)| {
                let mut e = ShaftEllipse::new(self.node_rotation(full, node), axis);
                if !spinning || e.semi_minor_rad <= 1e-8 * scale {
                    e.whirl = Whirl::None;
                }
                e
            })
            .collect()
    }
}

/// The ellipse the unit shaft tip of a spinning part travels: tilt $d = \theta \times a$.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ShaftEllipse {
    /// Semi-major axis \[rad\] (tilt amplitude).
    pub semi_major_rad: f64,
    /// Semi-minor axis \[rad\].
    pub semi_minor_rad: f64,
    /// Sense about the part's own $+a$: forward = counter-clockwise seen from $+a$.
    pub whirl: Whirl,
}

impl ShaftEllipse {
    /// From the complex node rotation $\hat\theta$ and the unit axis $a$: the tip moves as
    /// $\mathrm{Re}(\hat d e^{iwt})$, $\hat d = \hat\theta \times a$; its angular momentum
    /// about $a$ is $-w\, a\cdot(\mathrm{Re}\,\hat d \times \mathrm{Im}\,\hat d)$, so the
    /// whirl is forward when $a\cdot(\mathrm{Re}\,\hat d\times\mathrm{Im}\,\hat d) < 0$
    /// (`gyrobeam_numerics::orbit_sense`, the project's one whirl rule).
    pub fn new(theta: [Complex64; 3], axis: [f64; 3]) -> Self {
        let a = Vector3::from(axis);
        let re = Vector3::new(theta[0].re, theta[1].re, theta[2].re).cross(&a);
        let im = Vector3::new(theta[0].im, theta[1].im, theta[2].im).cross(&a);
        // Semi-axes of t -> re cos - im sin: singular values of [re, im].
        let (p, q, r) = (re.dot(&re), im.dot(&im), re.dot(&im));
        let mean = 0.5 * (p + q);
        let dev = (0.25 * (p - q) * (p - q) + r * r).sqrt();
        let major = (mean + dev).max(0.0).sqrt();
        let minor = (mean - dev).max(0.0).sqrt();
        let d = |v: &Vector3<f64>, w: &Vector3<f64>| [0, 1, 2].map(|k| Complex64::new(v[k], w[k]));
        let whirl = if major == 0.0 {
            Whirl::None
        } else {
            Whirl::from(gyrobeam_numerics::orbit_sense(d(&re, &im), axis))
        };
        ShaftEllipse {
            semi_major_rad: major,
            semi_minor_rad: minor,
            whirl,
        }
    }
}
