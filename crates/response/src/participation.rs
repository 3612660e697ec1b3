//! How much a rotor's rotating loads drive each mode: the excitation measure of the
//! critical speeds.
//!
//! # The measure
//!
//! The undamped gyroscopic system $M\ddot q + G\dot q + Kq = f e^{i\omega t}$ has modes
//! $(i\omega_k, x_k)$, $\omega_k > 0$, and their conjugates $(-i\omega_k, \bar x_k)$; the left
//! vector of $x_k$ is $\bar x_k$ ($G^T = -G$). With $n_k = x_k^H(2\omega_kM - iG)x_k =
//! (\omega_k^2 x_k^HMx_k + x_k^HKx_k)/\omega_k > 0$ the response is
//!
//! $$q = \sum_k \frac{x_k\,(x_k^Hf)}{n_k(\omega_k - \omega)} + \frac{\bar x_k\,(x_k^Tf)}{n_k(\omega_k + \omega)}
//!   \quad(\text{up to a common factor } i),$$
//!
//! so the collocated response $H(\omega) = f^Hq$ (real: the undamped dynamic stiffness is
//! Hermitian) has the term $c_k\,\omega_k/(\omega_k - \omega)$ of mode $k$, with the modal
//! compliance
//!
//! $$c_k = \frac{|x_k^Hf|^2}{\omega_k^2 x_k^HMx_k + x_k^HKx_k}$$
//!
//! (independent of how $x_k$ is normalised; only $x_k^Hf$, the load's projection on the
//! mode, couples it). At the relative detuning $\delta_0 = $ [`DETUNING`] $= 10^{-2}$
//! below the mode, $\omega = \omega_k(1 - \delta_0)$, the term is $R = c_k/\delta_0$; the
//! **share** of mode $k$ in the load's response is
//!
//! $$\varepsilon_k = \frac{R}{R + |H(\omega) - R|} \in [0, 1],$$
//!
//! the resonant part's fraction of the collocated response 1 % from the crossing, where
//! $H$ is the whole response of the model: every kept mode, the rigid motions (which a
//! free structure's imbalance mostly shakes) and the static correction of the modes not
//! kept. It is 0 when the load does not reach the mode, 1 when nothing else responds.
//!
//! The loads are those of the wheel disturbance ([`crate::WheelDisturbance`]): the radial
//! force and the radial torque rotating with the rotor in its plane, $f = \hat e_1 -
//! i\,\mathrm{sign}(\Omega)\,\hat e_2$ at the rotor's node ($\hat e_1\times\hat e_2 = \hat a$,
//! [`crate::LinearGyroscopicSystem::rotating_load`]; static and dynamic imbalance at order
//! 1), and the axial force $\hat a$. Force and torque are measured apart (each share is
//! dimensionless; no length is needed to add newtons to newton metres).
//!
//! # The threshold
//!
//! A load drives a mode when its share is at least [`EXCITED_SHARE`] $= 0.1$: 1 % from
//! the crossing the mode gives at least a tenth of the response (and more than half of it
//! at 0.1 %); below, the crossing does not show in the response at 1 % resolution. A mode
//! that the symmetry of the structure keeps away from the rotor's load has a share at
//! rounding level ($\sim 10^{-25}$). Whirl does not enter: on an anisotropic structure a
//! mode of no whirl (the rotor translating on a line) or a backward one can take most of
//! the response of a forward-rotating load.

use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

use crate::modal::ModalModel;
use crate::state::StateModel;
use crate::ResponseError;

/// The share at or above which a load drives a mode (module docs).
pub const EXCITED_SHARE: f64 = 0.1;

/// The relative detuning $\delta_0$ below a mode at which its share is measured.
pub const DETUNING: f64 = 1e-2;

/// The shares of a rotor's loads in one mode (module docs), each in $[0, 1]$.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct LoadShares {
    /// Of the radial force rotating with the rotor (static imbalance at order 1).
    pub radial_force: f64,
    /// Of the radial torque rotating with the rotor (dynamic imbalance at order 1).
    pub radial_torque: f64,
    /// Of the axial force.
    pub axial_force: f64,
}

impl LoadShares {
    /// The larger share of the two rotating loads.
    pub fn rotating(&self) -> f64 {
        self.radial_force.max(self.radial_torque)
    }

    /// The rotating imbalance (force or torque) drives the mode: [`LoadShares::rotating`]
    /// at least [`EXCITED_SHARE`].
    pub fn driven_by_rotating(&self) -> bool {
        self.rotating() >= EXCITED_SHARE
    }

    /// Some load of a harmonic (rotating force, rotating torque or axial force) drives the
    /// mode: a share at least [`EXCITED_SHARE`].
    pub fn driven(&self) -> bool {
        self.driven_by_rotating() || self.axial_force >= EXCITED_SHARE
    }
}

/// The shares of rotor `rotor`'s loads in every listed mode of the undamped state model
/// `st` of `modal` (the order of [`StateModel::listed`], the modes of
/// [`StateModel::complex_modes`]).
pub fn load_shares(
    modal: &ModalModel,
    st: &StateModel,
    rotor: usize,
) -> Result<Vec<LoadShares>, ResponseError> {
    let sys = &modal.system;
    let r = sys
        .rotors()
        .get(rotor)
        .ok_or(ResponseError::InvalidArgument {
            name: "rotor".into(),
            requirement: "a rotor of the model",
            value: rotor as f64,
        })?;
    let sense = if st.spins_rad_s.get(rotor).copied().unwrap_or(0.0) < 0.0 {
        -1.0
    } else {
        1.0
    };
    let loads = [
        sys.rotating_load("rotor", &r.node, r.axis, sense, false)?,
        sys.rotating_load("rotor", &r.node, r.axis, sense, true)?,
        sys.node_load("rotor", &r.node, r.axis, false)?,
    ];
    let nr = modal.rigid();
    let spins = &st.spins_rad_s;
    let mut g = DMatrix::<f64>::zeros(modal.size(), modal.size());
    for (gr, &w) in modal.gyroscopic.iter().zip(spins) {
        g += gr * w;
    }
    let full = loads.map(|f| {
        let static_part = modal.residual_response(&f).map_or(0.0, |x| f.dotc(&x).re);
        (modal.project_load(&f), static_part)
    });
    st.listed()
        .into_iter()
        .map(|k| {
            let z = st.modal_amplitudes(modal, k);
            let w = st.eigen.values[k].im;
            let stiff: f64 = modal
                .eigenvalues
                .iter()
                .enumerate()
                .map(|(e, l)| l * z[nr + e].norm_sqr())
                .sum();
            let d = (w * w * z.norm_squared() + stiff).abs();
            let at = w * (1.0 - DETUNING);
            let lu = dynamic_stiffness(modal, &g, at).lu();
            let [a, b, c] = full.each_ref().map(|(f, s)| {
                let h = lu.solve(f).map_or(f64::NAN, |q| f.dotc(&q).re) + s;
                share(&z, f, d, h)
            });
            Ok(LoadShares {
                radial_force: a,
                radial_torque: b,
                axial_force: c,
            })
        })
        .collect()
}

/// $Z(\omega) = -\omega^2E + i\omega\sum_r\Omega_r\hat G_r + \mathrm{diag}(0, \Lambda)$, the
/// undamped modal dynamic stiffness (`g` the summed gyroscopic matrix).
fn dynamic_stiffness(modal: &ModalModel, g: &DMatrix<f64>, w: f64) -> DMatrix<Complex64> {
    let nr = modal.rigid();
    let mut z = g.map(|x| Complex64::new(0.0, w * x));
    for i in 0..modal.size() {
        let lam = if i < nr {
            0.0
        } else {
            modal.eigenvalues[i - nr]
        };
        z[(i, i)] += Complex64::new(lam - w * w, 0.0);
    }
    z
}

/// $\varepsilon = R/(R + |H - R|)$ with $R = c/\delta_0$, $c = |z^Hf|^2/d$ (module docs);
/// 0 when the load misses the mode or $H$ is not finite.
fn share(z: &DVector<Complex64>, f: &DVector<Complex64>, d: f64, h: f64) -> f64 {
    if d.is_nan() || d <= 0.0 || !h.is_finite() {
        return 0.0;
    }
    let r = z.dotc(f).norm_sqr() / d / DETUNING;
    if r > 0.0 {
        r / (r + (h - r).abs())
    } else {
        0.0
    }
}
