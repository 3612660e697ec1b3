//! Critical speeds: where a Campbell branch meets an excitation line omega = n |spin|.

use gyrobeam::campbell::{natural_frequencies, zeroin, CampbellError};
use gyrobeam::pde::{Model, Whirl};
use gyrobeam::CampbellReport;

/// Relative tolerance of the critical spin (the frequencies themselves are exact to 4 eps).
const RTOL: f64 = 1e-13;

/// One crossing of mode `mode` with the line of `order`.
pub struct CriticalSpeed {
    /// Excitation order n.
    pub order: f64,
    /// Mode number (1-based).
    pub mode: usize,
    /// The critical spin [rad/s].
    pub spin_rad_s: f64,
    /// The mode's frequency there (equal to n |spin| / 2 pi) \[Hz\].
    pub frequency_hz: f64,
    /// Its whirl there.
    pub whirl: Whirl,
}

/// `omega_k(spin) - n |spin|` [rad/s], with the frequency \[Hz\] and whirl of mode `k`
/// (1-based) at `spin`.
fn gap(model: &Model, spin: f64, k: usize, n: f64) -> Result<(f64, f64, Whirl), CampbellError> {
    let f = natural_frequencies(model, spin, k)?;
    let m = &f[k - 1];
    Ok((m.omega_rad_s - n * spin.abs(), m.frequency_hz, m.whirl))
}

/// The crossings bracketed by sign changes of the gap on the grid of `r`.
pub fn speeds(
    model: &Model,
    r: &CampbellReport,
    orders: &[f64],
) -> Result<Vec<CriticalSpeed>, CampbellError> {
    let modes = r.frequency_hz.first().map_or(0, Vec::len);
    let tau = std::f64::consts::TAU;
    let mut out = Vec::new();
    for &n in orders {
        for k in 1..=modes {
            let g: Vec<f64> = r
                .spin_rad_s
                .iter()
                .zip(&r.frequency_hz)
                .map(|(s, row)| tau * row[k - 1] - n * s.abs())
                .collect();
            let mut found: Vec<f64> = Vec::new();
            for j in 0..g.len() {
                let s = r.spin_rad_s[j];
                if g[j] == 0.0 && s != 0.0 {
                    found.push(s);
                }
                if j + 1 < g.len() && g[j] * g[j + 1] < 0.0 {
                    let (a, b) = (s, r.spin_rad_s[j + 1]);
                    let mut err = None;
                    let mut f = |x: f64| match gap(model, x, k, n) {
                        Ok((v, _, _)) => v,
                        Err(e) => {
                            err = Some(e);
                            0.0
                        }
                    };
                    let (fa, fb) = (f(a), f(b));
                    let root = zeroin(&mut f, a, fa, b, fb, RTOL, 200);
                    if let Some(e) = err {
                        return Err(e);
                    }
                    if let Some(root) = root {
                        found.push(root.x);
                    }
                }
            }
            for s in found {
                let (_, frequency_hz, whirl) = gap(model, s, k, n)?;
                out.push(CriticalSpeed {
                    order: n,
                    mode: k,
                    spin_rad_s: s,
                    frequency_hz,
                    whirl,
                });
            }
        }
    }
    Ok(out)
}
