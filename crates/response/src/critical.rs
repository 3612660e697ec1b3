//! Harmonic order lines and critical wheel speeds.
//!
//! A critical speed of order $h$ is a speed $\Omega^*$ where a Campbell branch meets the order
//! line, $\omega_k(\Omega^*) = h\,\Omega^*$ (both \[rad/s\]; on a Hz diagram the line is
//! $h\Omega/2\pi$). Branch $k$ is the $k$-th listed natural frequency (ascending, mode 1 the
//! nutation branch), continuous in $\Omega$ because sorted eigenvalues of a continuous
//! family are; so $g(\Omega) = \omega_k(\Omega) - h\Omega$ is continuous and its sign changes
//! on a speed grid bracket every transversal crossing, which
//! [`gyrobeam_campbell::zeroin()`] polishes to a relative tolerance. Only $|h\Omega|$ is used
//! for the order line (frequencies are positive); a speed of zero is never reported (the
//! nutation branch meets every line there trivially).
//!
//! A rotating disturbance of order $h > 0$ turns forward with the wheel, so it excites
//! forward-whirl modes; at $h = 1$ (imbalance) such a crossing is flagged
//! [`CriticalSpeed::excited_by_imbalance`].

use gyrobeam_campbell::{crossings, ExcitationLine, Spectrum};
use gyrobeam_pde::{Model, Whirl};

use crate::modal::ModalModel;
use crate::state::StateModel;
use crate::ResponseError;

/// One critical speed.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct CriticalSpeed {
    /// Rotor whose speed is swept.
    pub rotor: String,
    /// Order $h$.
    pub order: f64,
    /// Mode (branch) number, 1-based.
    pub mode: usize,
    /// Speed \[rad/s\].
    pub speed_rad_s: f64,
    /// Frequency $h\Omega/2\pi$ \[Hz\].
    pub frequency_hz: f64,
    /// Whirl of the mode there (about the rotor's axis).
    pub whirl: Whirl,
    /// A forward-whirl mode met by the synchronous ($h = 1$) line.
    pub excited_by_imbalance: bool,
}

/// Relative tolerance of the critical speeds.
pub const SPEED_RTOL: f64 = 1e-12;

/// Checks the orders: finite and $> 0$ (`field` names the flag).
pub fn check_orders(field: &str, orders: &[f64]) -> Result<(), ResponseError> {
    for (k, &h) in orders.iter().enumerate() {
        crate::error::check_range(
            &format!("{field}[{k}]"),
            h,
            f64::MIN_POSITIVE,
            f64::INFINITY,
            "> 0",
        )?;
    }
    Ok(())
}

/// The generic search: `branches(Ω)` returns the first `modes` listed frequencies \[rad/s\],
/// `whirl(Ω, k)` the whirl of mode `k` (0-based) there; `speeds` the ascending scan grid.
/// The bracketing and polish are [`gyrobeam_campbell::crossings`] on the line $h|\Omega|$.
pub fn find_critical_speeds<F, W>(
    mut branches: F,
    mut whirl_of: W,
    rotor: &str,
    orders: &[f64],
    speeds_rad_s: &[f64],
    modes: usize,
) -> Result<Vec<CriticalSpeed>, ResponseError>
where
    F: FnMut(f64) -> Result<Vec<f64>, ResponseError>,
    W: FnMut(f64, usize) -> Result<Whirl, ResponseError>,
{
    check_orders("orders", orders)?;
    let samples: Vec<Vec<f64>> = speeds_rad_s
        .iter()
        .map(|&s| branches(s))
        .collect::<Result<_, _>>()?;
    let found = crossings(
        speeds_rad_s,
        &samples,
        orders,
        modes,
        ExcitationLine::Magnitude,
        SPEED_RTOL,
        |s, k| branches(s).map(|v| v.get(k).copied()),
    )?;
    let mut out = Vec::with_capacity(found.len());
    for c in found {
        if !c.converged {
            return Err(ResponseError::NoConvergence {
                mode: c.mode,
                speed_rad_s: c.spin_rad_s,
            });
        }
        let (h, x) = (c.order, c.spin_rad_s);
        let whirl = whirl_of(x, c.mode - 1)?;
        let fwd = whirl
            == (if x >= 0.0 {
                Whirl::Forward
            } else {
                Whirl::Backward
            });
        out.push(CriticalSpeed {
            rotor: rotor.to_string(),
            order: h,
            mode: c.mode,
            speed_rad_s: x,
            frequency_hz: h * x.abs() / std::f64::consts::TAU,
            whirl,
            excited_by_imbalance: fwd && (h - 1.0).abs() <= f64::EPSILON,
        });
    }
    out.sort_by(|a, b| {
        a.order
            .total_cmp(&b.order)
            .then(a.speed_rad_s.total_cmp(&b.speed_rad_s))
    });
    Ok(out)
}

/// Critical speeds of the closed-form thesis beam (branches from
/// [`gyrobeam_campbell::Spectrum`]).
pub fn closed_form_critical_speeds(
    model: &Model,
    orders: &[f64],
    speeds_rad_s: &[f64],
    modes: usize,
) -> Result<Vec<CriticalSpeed>, ResponseError> {
    find_critical_speeds(
        |s| {
            let f = Spectrum::new(model, s)?.first(modes)?;
            Ok(f.iter().map(|x| x.omega_rad_s).collect())
        },
        |s, k| Ok(Spectrum::new(model, s)?.first(k + 1)?[k].whirl),
        "wheel",
        orders,
        speeds_rad_s,
        modes,
    )
}

/// The undamped listed frequencies \[rad/s\] and whirl (about `rotor`'s axis) of a modal
/// model with rotor `rotor` at `speed_rad_s` (others at their file speeds), from the complex
/// modes of [`StateModel::undamped`]. At zero rigid gyroscopic coupling the listing rule
/// puts the nutation branch at 0 Hz (as many zero modes as the coupling pairs at unit
/// speed: half the extra zero eigenvalues).
pub fn modal_branches(
    modal: &ModalModel,
    rotor: usize,
    speed_rad_s: f64,
) -> Result<Vec<(f64, Whirl)>, ResponseError> {
    let reference = reference_zeros(modal)?;
    let spins = modal.system.spins_with(Some(rotor), speed_rad_s);
    let st = StateModel::undamped(modal, &spins)?;
    let cm = st.complex_modes(modal);
    let extra = st.zeros().saturating_sub(reference) / 2;
    let mut out: Vec<(f64, Whirl)> = vec![(0.0, Whirl::None); extra];
    out.extend(cm.modes.iter().map(|m| {
        (
            m.imag_rad_s,
            m.whirl_by_rotor.get(rotor).copied().unwrap_or(Whirl::None),
        )
    }));
    Ok(out)
}

fn reference_zeros(modal: &ModalModel) -> Result<usize, ResponseError> {
    let ones = vec![1.0; modal.system.rotors().len()];
    Ok(crate::hermitian::undamped_frequencies(modal, &ones)?.1)
}

/// Critical speeds of a modal model for its rotor `rotor` (branches from the Hermitian
/// eigenvalues of [`crate::hermitian::undamped_frequencies`], whirl from the complex modes).
pub fn modal_critical_speeds(
    modal: &ModalModel,
    rotor: usize,
    orders: &[f64],
    speeds_rad_s: &[f64],
    modes: usize,
) -> Result<Vec<CriticalSpeed>, ResponseError> {
    let name = modal.system.rotors()[rotor].name.clone();
    let reference = reference_zeros(modal)?;
    find_critical_speeds(
        |s| {
            let spins = modal.system.spins_with(Some(rotor), s);
            let (w, zeros) = crate::hermitian::undamped_frequencies(modal, &spins)?;
            let mut out = vec![0.0; zeros.saturating_sub(reference) / 2];
            out.extend(w);
            Ok(out)
        },
        |s, k| {
            Ok(modal_branches(modal, rotor, s)?
                .get(k)
                .map(|x| x.1)
                .unwrap_or(Whirl::None))
        },
        &name,
        orders,
        speeds_rad_s,
        modes,
    )
}
