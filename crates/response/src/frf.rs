//! Frequency response functions by modal superposition with static correction, and the
//! direct solve of the full damped system that checks them.
//!
//! Modal: $y(\omega) = c^T[R\ \Phi]\,x_m + c^T r(f)$ with $Z(\omega)x_m = [R\ \Phi]^Tf$ solved on
//! the modal model (rigid coordinates with no stiffness, so the rigid part of a free-free
//! structure gives its finite mass line $-1/\omega^2$ exactly; one $m\times m$ complex LU per
//! frequency) and $r(f)$ the static residual of the elastic modes not kept
//! ([`crate::ModalModel::residual_response`]). (A superposition of the complex modes of
//! [`crate::state`] is cheaper per frequency, but its eigenvectors lose
//! $\mathrm{cond}(V)\epsilon$ on 3-D frames with close modes: $3\times10^{-5}$ on the l-frame
//! example, so it is not used.) Direct: $(-\omega^2M + i\omega(D + G) + K)x = f$
//! with the physical $D$ of the same modal form, one complex LU per frequency.
//!
//! Inputs are named `ROTOR.radial_force`, `ROTOR.radial_torque` (unit loads rotating
//! forward with the wheel in its plane, [`LinearGyroscopicSystem::rotating_load`]),
//! `ROTOR.axial_force`, `ROTOR.motor_torque` (the motor's reaction on the node, $-a$) and
//! `NODE.fx` ... `NODE.tz` (unit force or torque along a global axis).

use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

use crate::modal::ModalModel;
use crate::system::LinearGyroscopicSystem;
use crate::ResponseError;

/// Resolves an input name to its (complex) load vector at the rotor speeds `spins`.
pub fn input_load(
    sys: &LinearGyroscopicSystem,
    field: &str,
    name: &str,
    spins_rad_s: &[f64],
) -> Result<DVector<Complex64>, ResponseError> {
    let unknown = || {
        ResponseError::UnknownName {
        field: field.into(),
        what: "input",
        name: name.to_string(),
        known: "ROTOR.radial_force, ROTOR.radial_torque, ROTOR.axial_force, ROTOR.motor_torque, NODE.fx|fy|fz|tx|ty|tz".into(),
    }
    };
    let (head, kind) = name.rsplit_once('.').ok_or_else(unknown)?;
    if let Some(r) = sys.rotors().iter().position(|r| r.name == head) {
        let rotor = &sys.rotors()[r];
        let sense = if spins_rad_s.get(r).copied().unwrap_or(0.0) < 0.0 {
            -1.0
        } else {
            1.0
        };
        let a = rotor.axis;
        return match kind {
            "radial_force" => sys.rotating_load(field, &rotor.node, a, sense, false),
            "radial_torque" => sys.rotating_load(field, &rotor.node, a, sense, true),
            "axial_force" => sys.node_load(field, &rotor.node, a, false),
            "motor_torque" => sys.node_load(field, &rotor.node, [-a[0], -a[1], -a[2]], true),
            _ => Err(unknown()),
        };
    }
    let (torque, axis) = match kind {
        "fx" => (false, 0),
        "fy" => (false, 1),
        "fz" => (false, 2),
        "tx" => (true, 0),
        "ty" => (true, 1),
        "tz" => (true, 2),
        _ => return Err(unknown()),
    };
    let mut d = [0.0; 3];
    d[axis] = 1.0;
    sys.node_load(field, head, d, torque)
}

/// A log-spaced frequency grid `START:STOP:COUNT` \[Hz\] (or one value), validated.
pub fn log_grid(field: &str, text: &str) -> Result<Vec<f64>, ResponseError> {
    let bad = |value: f64, requirement: &'static str| ResponseError::InvalidArgument {
        name: field.into(),
        value,
        requirement,
    };
    let parts: Vec<&str> = text.split(':').collect();
    let num = |s: &str| {
        s.trim()
            .parse::<f64>()
            .map_err(|_| bad(f64::NAN, "a number"))
    };
    match parts.as_slice() {
        [one] => {
            let f = num(one)?;
            crate::error::check_range(field, f, f64::MIN_POSITIVE, f64::INFINITY, "> 0")?;
            Ok(vec![f])
        }
        [a, b, n] => {
            let (a, b) = (num(a)?, num(b)?);
            let n: usize = n
                .trim()
                .parse()
                .map_err(|_| bad(f64::NAN, "START:STOP:COUNT with an integer COUNT"))?;
            crate::error::check_range(field, a, f64::MIN_POSITIVE, f64::INFINITY, "START > 0")?;
            if b.is_nan() || b <= a || !b.is_finite() {
                return Err(bad(b, "STOP > START (an ascending grid)"));
            }
            if n < 2 {
                return Err(bad(n as f64, "COUNT >= 2"));
            }
            let (la, lb) = (a.ln(), b.ln());
            Ok((0..n)
                .map(|k| {
                    if k == n - 1 {
                        b
                    } else {
                        (la + (lb - la) * k as f64 / (n - 1) as f64).exp()
                    }
                })
                .collect())
        }
        _ => Err(bad(f64::NAN, "F or START:STOP:COUNT")),
    }
}

/// Checks a frequency list is positive, finite and strictly ascending.
pub fn check_ascending(field: &str, f_hz: &[f64]) -> Result<(), ResponseError> {
    for (k, &f) in f_hz.iter().enumerate() {
        let ok = f.is_finite() && f > 0.0 && (k == 0 || f > f_hz[k - 1]);
        if !ok {
            return Err(ResponseError::InvalidArgument {
                name: format!("{field}[{k}]").into(),
                value: f,
                requirement: "positive and strictly ascending",
            });
        }
    }
    Ok(())
}

/// Transfer functions $y_i/f_j$ on a frequency grid.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct FrequencyResponse {
    /// Frequencies \[Hz\].
    pub frequency_hz: Vec<f64>,
    /// Rotor speeds \[rad/s\].
    pub spins_rad_s: Vec<f64>,
    /// Input names.
    pub inputs: Vec<String>,
    /// Output names.
    pub outputs: Vec<String>,
    /// `values[i][j][k]`: output `i`, input `j`, frequency `k` (\[m/N\], \[rad/N m\], ...).
    #[serde(skip)]
    pub values: Vec<Vec<Vec<Complex64>>>,
}

impl FrequencyResponse {
    /// $|H|$ for output `i`, input `j`.
    pub fn magnitude(&self, i: usize, j: usize) -> Vec<f64> {
        self.values[i][j].iter().map(|z| z.norm()).collect()
    }
    /// Phase \[deg\] for output `i`, input `j`.
    pub fn phase_deg(&self, i: usize, j: usize) -> Vec<f64> {
        self.values[i][j]
            .iter()
            .map(|z| z.arg().to_degrees())
            .collect()
    }
}

/// What the FRF is computed from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum FrfMethod {
    /// Modal superposition, with the static correction of the truncated modes.
    Modal,
    /// Modal superposition without the static correction.
    ModalUncorrected,
    /// Direct solve of the full damped physical system.
    Direct,
}

/// The FRF of `modal` at rotor speeds `spins_rad_s` from inputs to outputs (names).
pub fn frequency_response(
    modal: &ModalModel,
    spins_rad_s: &[f64],
    inputs: &[String],
    outputs: &[String],
    frequency_hz: &[f64],
    method: FrfMethod,
) -> Result<FrequencyResponse, ResponseError> {
    check_ascending("frequency_hz", frequency_hz)?;
    let sys = &modal.system;
    let (loads, rows) = loads_and_rows(sys, inputs, outputs, spins_rad_s)?;
    let mut values =
        vec![vec![vec![Complex64::new(0.0, 0.0); frequency_hz.len()]; loads.len()]; rows.len()];
    match method {
        FrfMethod::Direct => {
            let d = modal
                .physical_damping()
                .ok_or(ResponseError::DimensionMismatch {
                    what: "physical damping (needs a dense modal model)".into(),
                    expected: sys.dim(),
                    got: 0,
                })?;
            let g = sys.gyroscopic_at(spins_rad_s);
            let dg = &d + &g;
            let fmat = DMatrix::from_columns(&loads);
            for (k, &f) in frequency_hz.iter().enumerate() {
                let x = direct_solve(sys, &dg, f * std::f64::consts::TAU, &fmat)?;
                for (i, c) in rows.iter().enumerate() {
                    for j in 0..loads.len() {
                        values[i][j][k] =
                            c.iter().zip(x.column(j).iter()).map(|(a, b)| *b * *a).sum();
                    }
                }
            }
        }
        FrfMethod::Modal | FrfMethod::ModalUncorrected => {
            let frf = ModalFrf::new(
                modal,
                spins_rad_s,
                &loads,
                &rows,
                method == FrfMethod::Modal,
            )?;
            let mut work = vec![Complex64::default(); frf.sweep.schur.eigenvalues().len()];
            for (k, &fz) in frequency_hz.iter().enumerate() {
                let w = fz * std::f64::consts::TAU;
                for j in 0..loads.len() {
                    frf.sweep.solve(w, j, &mut work);
                    for i in 0..rows.len() {
                        values[i][j][k] = frf.sweep.output(w, i, &work) + frf.rstat[i][j];
                    }
                }
            }
        }
    }
    Ok(FrequencyResponse {
        frequency_hz: frequency_hz.to_vec(),
        spins_rad_s: spins_rad_s.to_vec(),
        inputs: inputs.to_vec(),
        outputs: outputs.to_vec(),
        values,
    })
}

/// The modal transfer functions with their static correction (zero if uncorrected).
struct ModalFrf {
    sweep: ModalSweep,
    rstat: Vec<Vec<Complex64>>,
}

impl ModalFrf {
    fn new(
        modal: &ModalModel,
        spins_rad_s: &[f64],
        loads: &[DVector<Complex64>],
        rows: &[DVector<f64>],
        corrected: bool,
    ) -> Result<Self, ResponseError> {
        let mut rstat = vec![vec![Complex64::default(); loads.len()]; rows.len()];
        if corrected {
            for (j, f) in loads.iter().enumerate() {
                if let Some(r) = modal.residual_response(f) {
                    for (i, c) in rows.iter().enumerate() {
                        rstat[i][j] = c.iter().zip(r.iter()).map(|(a, b)| *b * *a).sum();
                    }
                }
            }
        }
        let sweep = ModalSweep::new(modal, spins_rad_s, loads, rows)?;
        Ok(ModalFrf { sweep, rstat })
    }

    /// $H_{ij}$ at $\omega$ \[rad/s\].
    fn value(&self, omega_rad_s: f64, i: usize, j: usize) -> Complex64 {
        let mut work = vec![Complex64::default(); self.sweep.schur.eigenvalues().len()];
        self.sweep.solve(omega_rad_s, j, &mut work);
        self.sweep.output(omega_rad_s, i, &work) + self.rstat[i][j]
    }
}

/// A located local maximum of one transfer function's magnitude.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct FrfPeak {
    /// Output name.
    pub output: String,
    /// Input name.
    pub input: String,
    /// Frequency of the maximum \[Hz\].
    pub frequency_hz: f64,
    /// $|H|$ there (infinite at an undamped resonance).
    pub magnitude: f64,
    /// Phase there \[deg\].
    pub phase_deg: f64,
    /// Real part of $H$.
    pub re: f64,
    /// Imaginary part of $H$.
    pub im: f64,
}

/// The local maxima of $|H_{ij}|$ of the modal FRF (with the static correction if
/// `corrected`) on the band `band_hz` \[Hz\], located by [`crate::peaks::locate_peaks`]:
/// searches seeded from the poles $\lambda$ of the modal state matrix (centre
/// $\mathrm{Im}\,\lambda/2\pi$, half-width $|\mathrm{Re}\,\lambda|/2\pi$) and from the
/// maxima of `grid` (an FRF of the same pairs on a grid, if given), to
/// [`crate::peaks::AMPLITUDE_RTOL`] in magnitude. By output, input, then frequency.
pub fn frf_peaks(
    modal: &ModalModel,
    spins_rad_s: &[f64],
    inputs: &[String],
    outputs: &[String],
    band_hz: (f64, f64),
    corrected: bool,
    grid: Option<&FrequencyResponse>,
) -> Result<Vec<FrfPeak>, ResponseError> {
    let sys = &modal.system;
    let (loads, rows) = loads_and_rows(sys, inputs, outputs, spins_rad_s)?;
    let frf = ModalFrf::new(modal, spins_rad_s, &loads, &rows, corrected)?;
    let tau = std::f64::consts::TAU;
    let resonances: Vec<crate::peaks::Resonance> = frf
        .sweep
        .schur
        .eigenvalues()
        .iter()
        .filter(|l| l.im > 0.0)
        .map(|l| crate::peaks::Resonance {
            centre: l.im / tau,
            half_width: l.re.abs() / tau,
        })
        .collect();
    let mut out = Vec::new();
    for (i, o) in outputs.iter().enumerate() {
        for (j, n) in inputs.iter().enumerate() {
            let samples: Vec<(f64, f64)> = match grid {
                Some(g) => g
                    .frequency_hz
                    .iter()
                    .zip(&g.values[i][j])
                    .map(|(f, z)| (*f, z.norm()))
                    .collect(),
                None => Vec::new(),
            };
            let mag = |f: f64| frf.value(f * tau, i, j).norm();
            for p in crate::peaks::locate_peaks(mag, band_hz, &resonances, &samples) {
                let z = frf.value(p.x * tau, i, j);
                out.push(FrfPeak {
                    output: o.clone(),
                    input: n.clone(),
                    frequency_hz: p.x,
                    magnitude: p.value,
                    phase_deg: z.arg().to_degrees(),
                    re: z.re,
                    im: z.im,
                });
            }
        }
    }
    Ok(out)
}

/// The modal transfer functions on the balanced first-order form of the modal model.
///
/// State $s = (u, S\eta, \dot\eta)$ with rigid rates $u = \dot\rho$ and $S = \Lambda^{1/2}$:
/// $\dot s = As + b$, $A = \begin{pmatrix}-B_{RR} & 0 & -B_{Re}\\ 0 & 0 & S\\ -B_{eR} &
/// -\Lambda S^{-1} & -B_{ee}\end{pmatrix}$, $b = (R^Tf, 0, \Phi^Tf)$ (entries of order $\omega$,
/// not $\omega^2$). With $A = UTU^H$ ([`crate::schur::ShiftedSchur`], once per speed) each
/// frequency is one triangular solve; the output is
/// $y = c_R^Tu/(i\omega) + (S^{-1}c_e)^T(S\eta)$, the rigid part being the exact mass line.
#[derive(Debug, Clone)]
pub struct ModalSweep {
    /// The Schur form of $A$.
    pub schur: crate::schur::ShiftedSchur,
    inputs: Vec<Vec<Complex64>>,
    rigid_outputs: Vec<Vec<Complex64>>,
    elastic_outputs: Vec<Vec<Complex64>>,
}

impl ModalSweep {
    /// Prepares the sweep of `modal` at `spins_rad_s` for physical loads and output rows.
    pub fn new(
        modal: &ModalModel,
        spins_rad_s: &[f64],
        loads: &[DVector<Complex64>],
        rows: &[DVector<f64>],
    ) -> Result<Self, ResponseError> {
        let (nr, ne) = (modal.rigid(), modal.elastic());
        let n = nr + 2 * ne;
        let b = modal.velocity_matrix(spins_rad_s);
        let scale: Vec<f64> = modal
            .eigenvalues
            .iter()
            .map(|&l| if l > 0.0 { l.sqrt() } else { 1.0 })
            .collect();
        let mut a = DMatrix::<f64>::zeros(n, n);
        // Rows/columns: u = 0..nr, S eta = nr..nr+ne, eta' = nr+ne..n.
        let vel = |i: usize| if i < nr { i } else { i + ne };
        for i in 0..nr + ne {
            for j in 0..nr + ne {
                a[(vel(i), vel(j))] = -b[(i, j)];
            }
        }
        for j in 0..ne {
            a[(nr + j, nr + ne + j)] = scale[j];
            a[(nr + ne + j, nr + j)] = -modal.eigenvalues[j] / scale[j];
        }
        let schur = crate::schur::ShiftedSchur::from_real(a)?;
        let re = |x: f64| Complex64::new(x, 0.0);
        let inputs = loads
            .iter()
            .map(|f| {
                let m = modal.project_load(f);
                let mut s = DVector::zeros(n);
                for i in 0..nr + ne {
                    s[vel(i)] = m[i];
                }
                schur.input(&s)
            })
            .collect();
        let mut rigid_outputs = Vec::new();
        let mut elastic_outputs = Vec::new();
        for c in rows {
            let cm = modal.project_output(c);
            let mut cr = DVector::zeros(n);
            let mut ce = DVector::zeros(n);
            for i in 0..nr {
                cr[i] = re(cm[i]);
            }
            for j in 0..ne {
                ce[nr + j] = re(cm[nr + j] / scale[j]);
            }
            rigid_outputs.push(schur.output(&cr));
            elastic_outputs.push(schur.output(&ce));
        }
        Ok(ModalSweep {
            schur,
            inputs,
            rigid_outputs,
            elastic_outputs,
        })
    }

    /// Solves for input `j` at $\omega$ \[rad/s\] into `work` (length $N$).
    pub fn solve(&self, omega_rad_s: f64, j: usize, work: &mut [Complex64]) {
        self.schur
            .solve(Complex64::new(0.0, omega_rad_s), &self.inputs[j], work);
    }

    /// Output `i` (modal part) of the state `work` solved at $\omega$ by [`ModalSweep::solve`].
    pub fn output(&self, omega_rad_s: f64, i: usize, work: &[Complex64]) -> Complex64 {
        let dot = |c: &[Complex64]| -> Complex64 {
            c.iter().zip(work.iter()).map(|(a, b)| *a * *b).sum()
        };
        dot(&self.rigid_outputs[i]) / Complex64::new(0.0, omega_rad_s)
            + dot(&self.elastic_outputs[i])
    }
}

/// $x = (-\omega^2M + i\omega(D + G) + K)^{-1}F$ (columns of `f`).
pub fn direct_solve(
    sys: &LinearGyroscopicSystem,
    damping_plus_gyro: &DMatrix<f64>,
    omega_rad_s: f64,
    f: &DMatrix<Complex64>,
) -> Result<DMatrix<Complex64>, ResponseError> {
    let w = omega_rad_s;
    let n = sys.dim();
    let mut z = DMatrix::<Complex64>::zeros(n, n);
    for c in 0..n {
        for r in 0..n {
            z[(r, c)] = Complex64::new(
                sys.stiffness()[(r, c)] - w * w * sys.mass()[(r, c)],
                w * damping_plus_gyro[(r, c)],
            );
        }
    }
    z.lu()
        .solve(f)
        .ok_or(ResponseError::Singular { omega_rad_s: w })
}

/// Steady-state power balance of the direct solution $x$ to load $f$ at $\omega$:
/// (input power $\tfrac12\mathrm{Re}[(i\omega x)^Hf]$, dissipated power
/// $\tfrac12\omega^2x^HDx$) \[W per unit load squared\]; the gyroscopic forces do no work.
pub fn power_balance(
    damping: &DMatrix<f64>,
    omega_rad_s: f64,
    x: &DVector<Complex64>,
    f: &DVector<Complex64>,
) -> (f64, f64) {
    let w = omega_rad_s;
    let v = x * Complex64::new(0.0, w);
    let input = 0.5 * v.dotc(f).re;
    let dc = damping.map(|a| Complex64::new(a, 0.0));
    let dissipated = 0.5 * v.dotc(&(dc * &v)).re;
    (input, dissipated)
}

/// The load vector of each input and the output row of each output, errors naming the
/// `input`/`output` argument.
#[allow(clippy::type_complexity)]
fn loads_and_rows(
    sys: &crate::system::LinearGyroscopicSystem,
    inputs: &[String],
    outputs: &[String],
    spins_rad_s: &[f64],
) -> Result<(Vec<DVector<Complex64>>, Vec<DVector<f64>>), ResponseError> {
    let loads = inputs
        .iter()
        .map(|n| input_load(sys, "input", n, spins_rad_s))
        .collect::<Result<_, _>>()?;
    let rows = outputs
        .iter()
        .map(|n| sys.output("output", n).map(|o| o.row))
        .collect::<Result<_, _>>()?;
    Ok((loads, rows))
}
