//! Steady-state response against wheel speed ("jitter"), its RMS, worst case and the
//! waterfall.
//!
//! At wheel speed $\Omega$ (the swept rotor; the others at their file speeds, the
//! gyroscopic matrix following $\Omega$), harmonic $i$ drives at $\omega_i = h_i|\Omega|$; the
//! modal equations $Z(\omega_i)x = [R\ \Phi]^Tf$ ([`crate::ModalModel::dynamic_stiffness`]) are
//! solved directly (one $m\times m$ complex LU per harmonic and speed), plus the static
//! residual of the modes not kept. Amplitude of output $y$ for harmonic $i$:
//! $A_i = \Omega^2\sqrt{|y_F|^2C_i^2 + |y_T|^2T_i^2 + |y_A|^2A_i^2}$ (unit-load responses of the
//! three independent-phase components); the RMS over time of the sum of harmonics at
//! distinct frequencies is $\sqrt{\sum_iA_i^2/2}$. An undamped resonance exactly on the
//! grid gives an infinite amplitude.

use nalgebra::DVector;
use num_complex::Complex64;

use crate::disturbance::WheelDisturbance;
use crate::frf::input_load;
use crate::modal::ModalModel;
use crate::ResponseError;

/// Amplitudes against wheel speed.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct JitterSweep {
    /// Rotor swept.
    pub rotor: String,
    /// Wheel speeds \[rad/s\].
    pub speed_rad_s: Vec<f64>,
    /// Orders of the harmonics.
    pub orders: Vec<f64>,
    /// Output names.
    pub outputs: Vec<String>,
    /// `amplitude[o][i][s]`: output `o`, harmonic `i`, speed `s` (output units).
    pub amplitude: Vec<Vec<Vec<f64>>>,
    /// `rms[o][s]`: $\sqrt{\sum_iA_i^2/2}$.
    pub rms: Vec<Vec<f64>>,
}

/// Summary of one output over the sweep.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct JitterSummary {
    /// Output name.
    pub output: String,
    /// Speed of the largest RMS \[rad/s\] (grid point).
    pub worst_speed_rad_s: f64,
    /// That RMS.
    pub worst_rms: f64,
    /// RMS over the speed distribution (uniform on the sweep unless weights are given).
    pub rms_over_speeds: f64,
}

/// The sweep of `rotor` over `speeds_rad_s` with disturbance `dist`, for named outputs.
pub fn jitter_sweep(
    modal: &ModalModel,
    rotor: usize,
    dist: &WheelDisturbance,
    outputs: &[String],
    speeds_rad_s: &[f64],
) -> Result<JitterSweep, ResponseError> {
    dist.validate("disturbance")?;
    let sys = &modal.system;
    let harmonics = dist.effective_harmonics();
    let rows: Vec<DVector<f64>> = outputs
        .iter()
        .map(|n| sys.output("output", n).map(|o| o.row.clone()))
        .collect::<Result<_, _>>()?;
    let cm: Vec<DVector<Complex64>> = rows
        .iter()
        .map(|c| modal.project_output(c).map(|x| Complex64::new(x, 0.0)))
        .collect();
    let name = sys.rotors()[rotor].name.clone();
    let kinds = ["radial_force", "radial_torque", "axial_force"];
    // Unit loads for forward and backward sense, their modal loads and static residuals.
    let mut unit = Vec::new();
    for sense in [1.0, -1.0] {
        let spins = vec![sense; sys.rotors().len()];
        let mut per_kind = Vec::new();
        for k in kinds {
            let f = input_load(sys, "rotor", &format!("{name}.{k}"), &spins)?;
            let bm = modal.project_load(&f);
            let res: Vec<Complex64> = match modal.residual_response(&f) {
                Some(r) => rows
                    .iter()
                    .map(|c| c.iter().zip(r.iter()).map(|(a, b)| *b * *a).sum())
                    .collect(),
                None => vec![Complex64::default(); rows.len()],
            };
            per_kind.push((bm, res));
        }
        unit.push(per_kind);
    }
    let no = rows.len();
    let nh = harmonics.len();
    let ns = speeds_rad_s.len();
    let mut amplitude = vec![vec![vec![0.0; ns]; nh]; no];
    let mut rms = vec![vec![0.0; ns]; no];
    for (s, &speed) in speeds_rad_s.iter().enumerate() {
        crate::error::check_range("speed_rad_s", speed, f64::MIN, f64::MAX, "finite")?;
        if speed == 0.0 {
            continue;
        }
        let spins = sys.spins_with(Some(rotor), speed);
        let loads = &unit[usize::from(speed < 0.0)];
        for (i, h) in harmonics.iter().enumerate() {
            let w = h.order * speed.abs();
            let lu = modal.dynamic_stiffness(w, &spins).lu();
            let coef = [
                h.radial_force_n_s2,
                h.radial_torque_n_m_s2,
                h.axial_force_n_s2,
            ];
            let mut ms = vec![0.0; no];
            for (kind, (bm, res)) in loads.iter().enumerate() {
                if coef[kind] == 0.0 {
                    continue;
                }
                match lu.solve(bm) {
                    Some(x) => {
                        for o in 0..no {
                            let y = cm[o].dot(&x) + res[o];
                            ms[o] += (y.norm() * coef[kind]).powi(2);
                        }
                    }
                    None => ms.iter_mut().for_each(|v| *v = f64::INFINITY),
                }
            }
            for o in 0..no {
                let a = speed * speed * ms[o].sqrt();
                amplitude[o][i][s] = a;
                rms[o][s] += 0.5 * a * a;
            }
        }
        for o in 0..no {
            rms[o][s] = rms[o][s].sqrt();
        }
    }
    Ok(JitterSweep {
        rotor: name,
        speed_rad_s: speeds_rad_s.to_vec(),
        orders: harmonics.iter().map(|h| h.order).collect(),
        outputs: outputs.to_vec(),
        amplitude,
        rms,
    })
}

impl JitterSweep {
    /// Worst case and RMS over speeds of each output; `weights` (one per speed, $\ge 0$) is
    /// the speed distribution, uniform (trapezoidal in speed) when `None`.
    pub fn summary(&self, weights: Option<&[f64]>) -> Vec<JitterSummary> {
        let s = &self.speed_rad_s;
        let w: Vec<f64> = match weights {
            Some(w) => w.to_vec(),
            None => (0..s.len())
                .map(|k| {
                    let lo = if k > 0 { s[k] - s[k - 1] } else { 0.0 };
                    let hi = if k + 1 < s.len() {
                        s[k + 1] - s[k]
                    } else {
                        0.0
                    };
                    0.5 * (lo + hi)
                })
                .collect(),
        };
        let total: f64 = w.iter().sum();
        self.outputs
            .iter()
            .enumerate()
            .map(|(o, name)| {
                let r = &self.rms[o];
                let (kw, worst) =
                    r.iter()
                        .enumerate()
                        .fold(
                            (0, f64::NEG_INFINITY),
                            |a, (k, &v)| if v > a.1 { (k, v) } else { a },
                        );
                let ms: f64 = r.iter().zip(&w).map(|(v, w)| v * v * w).sum::<f64>()
                    / if total > 0.0 { total } else { 1.0 };
                JitterSummary {
                    output: name.clone(),
                    worst_speed_rad_s: s.get(kw).copied().unwrap_or(0.0),
                    worst_rms: worst,
                    rms_over_speeds: ms.sqrt(),
                }
            })
            .collect()
    }

    /// The waterfall of output `o`: power spectral density \[unit^2/Hz\] on `bins` equal
    /// frequency bins from 0 to `f_max_hz`, each harmonic's power $A_i^2/2$ placed in the bin
    /// of $h_i|\Omega|/2\pi$; `psd[speed][bin]`.
    pub fn waterfall(&self, o: usize, f_max_hz: f64, bins: usize) -> Vec<Vec<f64>> {
        let df = f_max_hz / bins as f64;
        self.speed_rad_s
            .iter()
            .enumerate()
            .map(|(s, &speed)| {
                let mut row = vec![0.0; bins];
                for (i, &h) in self.orders.iter().enumerate() {
                    let f = h * speed.abs() / std::f64::consts::TAU;
                    let b = (f / df).floor();
                    if b >= 0.0 && (b as usize) < bins {
                        let a = self.amplitude[o][i][s];
                        row[b as usize] += 0.5 * a * a / df;
                    }
                }
                row
            })
            .collect()
    }
}
