//! One structure ready for spectra: assembled, rigid motions, frozen modes, reduced.

use nalgebra::DVector;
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
    /// Rows of the reduced basis at the rotations of every mesh point with a rotation
    /// (3 rows a point, a held rotation a zero row), for the mode's largest rotation of
    /// the whirl rule ([`gyrobeam_numerics::tilt_ellipse`]).
    pub rotation_rows: nalgebra::DMatrix<f64>,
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
                param: crate::Param::Keep,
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
                crate::Param::Keep
            } else {
                crate::Param::Modes
            },
            &format!("{dof} coordinates x ({vectors} frozen modes and attachment vectors)^2"),
            dof as f64 * (vectors as f64).powi(2),
            crate::limits::MAX_SETUP_WORK,
            "ask for fewer modes (or keep fewer frozen modes), or use fewer elements",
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
        let rotating: Vec<&[Option<usize>; 6]> = system
            .index
            .iter()
            .filter(|idx| idx[3..].iter().any(Option::is_some))
            .collect();
        let rotation_rows = nalgebra::DMatrix::from_fn(3 * rotating.len(), dim, |r, c| {
            rotating[r / 3][3 + r % 3].map_or(0.0, |i| reduced.basis[(i, c)])
        });
        Ok(StructureAnalysis {
            spinner_rows,
            rotation_rows,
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

    /// The shaft-tip ellipse of each spinning part for a reduced shape `x` (only the rows
    /// at the mesh points' rotations); see [`StructureAnalysis::ellipses`] for the rule.
    pub fn ellipses_reduced(&self, x: &DVector<Complex64>, spinning: bool) -> Vec<ShaftEllipse> {
        // Real rows times the real and imaginary parts: no complex copy of the (3 x mesh
        // points) x basis rows for each shape.
        let (re, im) = (x.map(|c| c.re), x.map(|c| c.im));
        let times = |rows: &nalgebra::DMatrix<f64>| -> Vec<Complex64> {
            let (a, b) = (rows * &re, rows * &im);
            a.iter()
                .zip(b.iter())
                .map(|(&p, &q)| Complex64::new(p, q))
                .collect()
        };
        let rot = times(&self.rotation_rows);
        let largest =
            gyrobeam_numerics::largest_rotation(rot.chunks_exact(3).map(|t| [t[0], t[1], t[2]]));
        self.spinner_axes()
            .into_iter()
            .zip(&self.spinner_rows)
            .map(|((_, axis), rows)| {
                let th = times(rows);
                ShaftEllipse::new([th[0], th[1], th[2]], axis).classified(largest, spinning)
            })
            .collect()
    }

    /// The shaft-tip ellipse of each spinning part in a full shape, its whirl by the
    /// project's one rule ([`gyrobeam_numerics::tilt_ellipse`]): none when no part spins
    /// (`spinning` false), when the part tilts at most $10^{-4}$ of the shape's largest
    /// rotation over all mesh points, or when the ellipse's minor axis is at most $10^{-8}$
    /// of that rotation.
    pub fn ellipses(&self, full: &DVector<Complex64>, spinning: bool) -> Vec<ShaftEllipse> {
        let largest = gyrobeam_numerics::largest_rotation(
            (0..self.system.index.len()).map(|p| self.node_rotation(full, p)),
        );
        self.spinner_axes()
            .into_iter()
            .map(|(node, axis)| {
                ShaftEllipse::new(self.node_rotation(full, node), axis)
                    .classified(largest, spinning)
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
    /// (`gyrobeam_numerics::orbit_sense`). The ellipse alone (a point or a line of zero
    /// minor axis is no whirl); the rule needs the whole mode ([`ShaftEllipse::classified`]).
    pub fn new(theta: [Complex64; 3], axis: [f64; 3]) -> Self {
        let t = gyrobeam_numerics::tilt_ellipse(theta, axis, 0.0, true);
        ShaftEllipse {
            semi_major_rad: t.semi_major_rad,
            semi_minor_rad: t.semi_minor_rad,
            whirl: Whirl::from(t.sense),
        }
    }

    /// The ellipse with the whole whirl rule applied ([`gyrobeam_numerics::tilt_ellipse`],
    /// [`gyrobeam_numerics::whirls`]): no whirl unless a part spins (`spinning`) and the
    /// rotor tilts more than [`gyrobeam_numerics::WHIRL_MIN_TILT`] and its minor axis is
    /// more than [`gyrobeam_numerics::WHIRL_MIN_MINOR`] of the mode's largest rotation
    /// `largest_rotation_rad` ([`gyrobeam_numerics::largest_rotation`]).
    pub fn classified(mut self, largest_rotation_rad: f64, spinning: bool) -> Self {
        if !gyrobeam_numerics::whirls(
            self.semi_major_rad,
            self.semi_minor_rad,
            largest_rotation_rad,
            spinning,
        ) {
            self.whirl = Whirl::None;
        }
        self
    }
}
