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
//! Each crossing carries how much the rotor's loads of that harmonic drive the mode there:
//! the shares of [`crate::participation`] of the radial force and torque rotating with the
//! wheel and of the axial force (the modal compliance each load puts in the mode, over its
//! total, dimensionless), computed from the mode shape at the located speed. A crossing is
//! [`CriticalSpeed::excited`] when a share is at least
//! [`crate::participation::EXCITED_SHARE`] $= 10^{-6}$, and
//! [`CriticalSpeed::excited_by_imbalance`] when at $h = 1$ the rotating force or torque
//! (static or dynamic imbalance) reaches it. Whirl does not decide it: on an anisotropic
//! structure a mode the rotor meets on a line, or a backward one, can resonate under a
//! forward-rotating imbalance. The closed form of the axisymmetric thesis beam has no
//! shapes here: its shares are absent and its flags keep the isotropic rule (exact there),
//! forward whirl at $h = 1$ (every order for [`CriticalSpeed::excited`]).

use gyrobeam_campbell::{crossings, ExcitationLine, Spectrum};
use gyrobeam_pde::{Model, Whirl};

use crate::modal::ModalModel;
use crate::participation::LoadShares;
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
    /// Share of the rotating radial force (module docs); absent for the closed form.
    pub radial_force_share: Option<f64>,
    /// Share of the rotating radial torque; absent for the closed form.
    pub radial_torque_share: Option<f64>,
    /// Share of the axial force; absent for the closed form.
    pub axial_force_share: Option<f64>,
    /// The harmonic of this order drives the mode: a share at least
    /// [`crate::participation::EXCITED_SHARE`] (closed form: forward whirl).
    pub excited: bool,
    /// At $h = 1$, the rotating imbalance (radial force or torque) drives the mode: its
    /// share at least [`crate::participation::EXCITED_SHARE`] (closed form: forward whirl).
    pub excited_by_imbalance: bool,
}

impl CriticalSpeed {
    /// Sets the shares and the flags from `shares` (the mode at this crossing).
    pub fn set_shares(&mut self, shares: LoadShares) {
        self.radial_force_share = Some(shares.radial_force);
        self.radial_torque_share = Some(shares.radial_torque);
        self.axial_force_share = Some(shares.axial_force);
        self.excited = shares.driven();
        self.excited_by_imbalance = is_one(self.order) && shares.driven_by_rotating();
    }
}

fn is_one(h: f64) -> bool {
    (h - 1.0).abs() <= f64::EPSILON
}

/// Relative tolerance of the critical speeds.
pub const SPEED_RTOL: f64 = 1e-12;

/// Checks the orders: finite and $> 0$ (`field` names the flag).
pub fn check_orders(field: &str, orders: &[f64]) -> Result<(), ResponseError> {
    for (k, &h) in orders.iter().enumerate() {
        crate::error::check_range(
            format!("{field}[{k}]"),
            h,
            f64::MIN_POSITIVE,
            f64::INFINITY,
            "> 0",
        )?;
    }
    Ok(())
}

/// The generic search: `branches(Ω)` returns the first `modes` listed frequencies \[rad/s\],
/// `mode_at(Ω, k)` the whirl of mode `k` (0-based) there and the shares of the rotor's
/// loads in it (`None`: the flags keep the isotropic rule, module docs); `speeds` the
/// ascending scan grid. The bracketing and polish are [`gyrobeam_campbell::crossings`] on
/// the line $h|\Omega|$; `mode_at` is called at each located speed.
pub fn find_critical_speeds<F, W>(
    mut branches: F,
    mut mode_at: W,
    rotor: &str,
    orders: &[f64],
    speeds_rad_s: &[f64],
    modes: usize,
) -> Result<Vec<CriticalSpeed>, ResponseError>
where
    F: FnMut(f64) -> Result<Vec<f64>, ResponseError>,
    W: FnMut(f64, usize) -> Result<(Whirl, Option<LoadShares>), ResponseError>,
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
        let (whirl, shares) = mode_at(x, c.mode - 1)?;
        let fwd = whirl
            == (if x >= 0.0 {
                Whirl::Forward
            } else {
                Whirl::Backward
            });
        let mut row = CriticalSpeed {
            rotor: rotor.to_string(),
            order: h,
            mode: c.mode,
            speed_rad_s: x,
            frequency_hz: h * x.abs() / std::f64::consts::TAU,
            whirl,
            radial_force_share: None,
            radial_torque_share: None,
            axial_force_share: None,
            excited: fwd,
            excited_by_imbalance: fwd && is_one(h),
        };
        if let Some(sh) = shares {
            row.set_shares(sh);
        }
        out.push(row);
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
        |s, k| Ok((Spectrum::new(model, s)?.first(k + 1)?[k].whirl, None)),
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
    Ok(modal_modes(modal, rotor, speed_rad_s)?
        .into_iter()
        .map(|(w, h, _)| (w, h))
        .collect())
}

/// [`modal_branches`] with the shares of `rotor`'s loads in each listed mode
/// ([`crate::participation::load_shares`]; zero for the 0 Hz entries).
pub fn modal_modes(
    modal: &ModalModel,
    rotor: usize,
    speed_rad_s: f64,
) -> Result<Vec<(f64, Whirl, LoadShares)>, ResponseError> {
    let reference = reference_zeros(modal)?;
    let spins = modal.system.spins_with(Some(rotor), speed_rad_s);
    let st = StateModel::undamped(modal, &spins)?;
    let cm = st.complex_modes(modal);
    let shares = crate::participation::load_shares(modal, &st, rotor)?;
    let extra = st.zeros().saturating_sub(reference) / 2;
    let none = LoadShares {
        radial_force: 0.0,
        radial_torque: 0.0,
        axial_force: 0.0,
    };
    let mut out = vec![(0.0, Whirl::None, none); extra];
    out.extend(cm.modes.iter().zip(shares).map(|(m, sh)| {
        (
            m.imag_rad_s,
            m.whirl_by_rotor.get(rotor).copied().unwrap_or(Whirl::None),
            sh,
        )
    }));
    Ok(out)
}

/// The shares of `rotor`'s loads in the listed mode of `modal` nearest in frequency to
/// `frequency_rad_s` at `speed_rad_s` (for critical speeds found on another solver's
/// branches, `gyrobeam campbell --orders`); `None` if nothing is listed.
pub fn shares_near(
    modal: &ModalModel,
    rotor: usize,
    speed_rad_s: f64,
    frequency_rad_s: f64,
) -> Result<Option<LoadShares>, ResponseError> {
    Ok(modal_modes(modal, rotor, speed_rad_s)?
        .into_iter()
        .filter(|m| m.0 > 0.0)
        .min_by(|a, b| {
            (a.0 - frequency_rad_s)
                .abs()
                .total_cmp(&(b.0 - frequency_rad_s).abs())
        })
        .map(|m| m.2))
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
            Ok(modal_modes(modal, rotor, s)?
                .get(k)
                .map_or((Whirl::None, None), |x| (x.1, Some(x.2))))
        },
        &name,
        orders,
        speeds_rad_s,
        modes,
    )
}
