//! Critical speeds: where a Campbell branch meets an excitation line omega = n |spin|, found
//! by `gyrobeam::campbell::crossings` on the Campbell report's own spin grid.

use gyrobeam::campbell::{crossings, natural_frequencies, CampbellError, ExcitationLine};
use gyrobeam::pde::Model;
use gyrobeam::CampbellReport;

pub use gyrobeam::campbell::CriticalSpeed;

/// Relative tolerance of the critical spin (the frequencies themselves are exact to 4 eps).
const RTOL: f64 = 1e-13;

/// The crossings bracketed by sign changes of `omega_k(spin) - n |spin|` on the grid of
/// `r`; the frequency \[Hz\] and whirl are the closed form's at each crossing.
pub fn speeds(
    model: &Model,
    r: &CampbellReport,
    orders: &[f64],
) -> Result<Vec<CriticalSpeed>, CampbellError> {
    let modes = r.frequency_hz.first().map_or(0, Vec::len);
    let tau = std::f64::consts::TAU;
    let samples: Vec<Vec<f64>> = r
        .frequency_hz
        .iter()
        .map(|row| row.iter().map(|f| tau * f).collect())
        .collect();
    let found = crossings(
        &r.spin_rad_s,
        &samples,
        orders,
        modes,
        ExcitationLine::Magnitude,
        RTOL,
        |s, k| natural_frequencies(model, s, k + 1).map(|v| Some(v[k].omega_rad_s)),
    )?;
    found
        .into_iter()
        .map(|c| {
            let m = natural_frequencies(model, c.spin_rad_s, c.mode)?[c.mode - 1];
            Ok(CriticalSpeed {
                order: c.order,
                mode: c.mode,
                spin_rad_s: c.spin_rad_s,
                frequency_hz: m.frequency_hz,
                whirl: m.whirl,
            })
        })
        .collect()
}
