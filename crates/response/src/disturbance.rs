//! The wheel disturbance model of Masterson and Miller: harmonics of the wheel speed.
//!
//! Harmonic $i$ of order $h_i$ has amplitudes proportional to $\Omega^2$: a radial force
//! $C_i\Omega^2$ and a radial torque $T_i\Omega^2$, both rotating forward with the wheel in its
//! plane at $h_i|\Omega|$ ([`crate::LinearGyroscopicSystem::rotating_load`]), and an axial force
//! $A_i\Omega^2$ along the axis. Static imbalance $U_s$ \[kg m\] is the radial force of order 1,
//! $U_s\Omega^2$; dynamic imbalance $U_d$ \[kg m^2\] its radial torque $U_d\Omega^2$. The three
//! components of a harmonic have independent phases (as in the measured models), so their
//! responses add in mean square.

use crate::error::check_range;
use crate::ResponseError;

/// One harmonic.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WheelHarmonic {
    /// Order $h$ (fractional allowed, $> 0$).
    pub order: f64,
    /// Radial force coefficient $C$ \[N/(rad/s)^2\].
    #[serde(default)]
    pub radial_force_n_s2: f64,
    /// Radial torque coefficient \[N m/(rad/s)^2\].
    #[serde(default)]
    pub radial_torque_n_m_s2: f64,
    /// Axial force coefficient \[N/(rad/s)^2\].
    #[serde(default)]
    pub axial_force_n_s2: f64,
}

/// A wheel's disturbance model.
#[derive(Debug, Clone, PartialEq, Default, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WheelDisturbance {
    /// Harmonics.
    #[serde(default)]
    pub harmonics: Vec<WheelHarmonic>,
    /// Static imbalance $U_s$ \[kg m\].
    #[serde(default)]
    pub static_imbalance_kg_m: f64,
    /// Dynamic imbalance $U_d$ \[kg m^2\].
    #[serde(default)]
    pub dynamic_imbalance_kg_m2: f64,
}

impl WheelDisturbance {
    /// Imbalance only.
    pub fn imbalance(static_kg_m: f64, dynamic_kg_m2: f64) -> Self {
        WheelDisturbance {
            harmonics: vec![],
            static_imbalance_kg_m: static_kg_m,
            dynamic_imbalance_kg_m2: dynamic_kg_m2,
        }
    }

    /// Checks orders $> 0$ and finite coefficients (`field` prefixes the names).
    pub fn validate(&self, field: &str) -> Result<(), ResponseError> {
        for (k, h) in self.harmonics.iter().enumerate() {
            check_range(
                format!("{field}.harmonics[{k}].order"),
                h.order,
                f64::MIN_POSITIVE,
                f64::INFINITY,
                "> 0",
            )?;
            for (name, v) in [
                ("radial_force_n_s2", h.radial_force_n_s2),
                ("radial_torque_n_m_s2", h.radial_torque_n_m_s2),
                ("axial_force_n_s2", h.axial_force_n_s2),
            ] {
                check_range(
                    format!("{field}.harmonics[{k}].{name}"),
                    v,
                    f64::MIN,
                    f64::MAX,
                    "finite",
                )?;
            }
        }
        check_range(
            format!("{field}.static_imbalance_kg_m"),
            self.static_imbalance_kg_m,
            0.0,
            f64::INFINITY,
            "finite and >= 0",
        )?;
        check_range(
            format!("{field}.dynamic_imbalance_kg_m2"),
            self.dynamic_imbalance_kg_m2,
            0.0,
            f64::INFINITY,
            "finite and >= 0",
        )
    }

    /// All harmonics with the imbalance as an order-1 harmonic (listed first when nonzero).
    pub fn effective_harmonics(&self) -> Vec<WheelHarmonic> {
        let mut out = Vec::new();
        if self.static_imbalance_kg_m != 0.0 || self.dynamic_imbalance_kg_m2 != 0.0 {
            out.push(WheelHarmonic {
                order: 1.0,
                radial_force_n_s2: self.static_imbalance_kg_m,
                radial_torque_n_m_s2: self.dynamic_imbalance_kg_m2,
                axial_force_n_s2: 0.0,
            });
        }
        out.extend(self.harmonics.iter().copied());
        out
    }
}
