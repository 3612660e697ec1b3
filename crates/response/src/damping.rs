//! Damping: modal ratios and Rayleigh damping.
//!
//! In the frozen modal coordinates ($\Phi^TM\Phi = E$, $\Phi^TK\Phi = \Lambda$) both kinds are
//! diagonal: elastic mode $j$ gets $c_j = 2\zeta_j\omega_j + \alpha + \beta\omega_j^2$, a rigid
//! mode $c = \alpha$ (mass-proportional damping acts on rigid motion; a modal ratio and
//! $\beta K$ do not). The physical matrix with the same modal form, for a direct solve of
//! the full model, is $D = \alpha M + \beta K + M\Phi\,\mathrm{diag}(2\zeta_j\omega_j)\Phi^TM$
//! over all elastic modes ([`crate::ModalModel::physical_damping`]).

use crate::error::check_range;
use crate::ResponseError;

/// Modal damping ratios.
#[derive(Debug, Clone, PartialEq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
#[non_exhaustive]
pub enum ModalDamping {
    /// No modal damping.
    #[default]
    None,
    /// One ratio $\zeta$ for every elastic mode.
    Uniform(f64),
    /// One ratio per elastic mode, lowest first; modes beyond the list take its last value.
    PerMode(Vec<f64>),
}

/// The damping of a model: modal ratios plus Rayleigh $\alpha M + \beta K$.
#[derive(Debug, Clone, PartialEq, Default, serde::Serialize, serde::Deserialize)]
#[non_exhaustive]
pub struct Damping {
    /// Modal ratios.
    pub modal: ModalDamping,
    /// Rayleigh mass coefficient $\alpha$ \[1/s\].
    pub rayleigh_alpha_per_s: f64,
    /// Rayleigh stiffness coefficient $\beta$ \[s\].
    pub rayleigh_beta_s: f64,
}

impl Damping {
    /// Uniform modal damping $\zeta$.
    pub fn modal(zeta: f64) -> Self {
        Damping {
            modal: ModalDamping::Uniform(zeta),
            ..Damping::default()
        }
    }

    /// Sets the Rayleigh coefficients.
    pub fn with_rayleigh(mut self, alpha_per_s: f64, beta_s: f64) -> Self {
        self.rayleigh_alpha_per_s = alpha_per_s;
        self.rayleigh_beta_s = beta_s;
        self
    }

    /// Checks ratios in $[0, 1)$ and Rayleigh coefficients finite and $\ge 0$; `field`
    /// prefixes the error's field name.
    pub fn validate(&self, field: &str) -> Result<(), ResponseError> {
        let ratios: Vec<f64> = match &self.modal {
            ModalDamping::None => vec![],
            ModalDamping::Uniform(z) => vec![*z],
            ModalDamping::PerMode(v) => v.clone(),
        };
        for (k, z) in ratios.iter().enumerate() {
            let name = match self.modal {
                ModalDamping::PerMode(_) => format!("{field}.modal[{k}]"),
                _ => format!("{field}.modal"),
            };
            check_range(name.as_str(), *z, 0.0, 1.0, "in [0, 1)")?;
        }
        check_range(
            format!("{field}.rayleigh_alpha_per_s"),
            self.rayleigh_alpha_per_s,
            0.0,
            f64::INFINITY,
            "finite and >= 0",
        )?;
        check_range(
            format!("{field}.rayleigh_beta_s"),
            self.rayleigh_beta_s,
            0.0,
            f64::INFINITY,
            "finite and >= 0",
        )
    }

    /// The ratio $\zeta_j$ of elastic mode `j` (0-based).
    pub fn ratio(&self, j: usize) -> f64 {
        match &self.modal {
            ModalDamping::None => 0.0,
            ModalDamping::Uniform(z) => *z,
            ModalDamping::PerMode(v) => v.get(j).or(v.last()).copied().unwrap_or(0.0),
        }
    }

    /// Modal damping coefficient $c_j$ \[1/s\] of elastic mode `j` with
    /// $\lambda_j = \omega_j^2$.
    pub fn elastic_coefficient(&self, j: usize, lambda: f64) -> f64 {
        2.0 * self.ratio(j) * lambda.max(0.0).sqrt()
            + self.rayleigh_alpha_per_s
            + self.rayleigh_beta_s * lambda
    }

    /// The diagonal modal damping \[1/s\] of a modal model: $\alpha$ on each of `rigid`
    /// rigid coordinates (their stiffness is zero), then [`Damping::elastic_coefficient`]
    /// of each elastic mode with $\lambda_j$ from `eigenvalues`.
    pub fn modal_coefficients(&self, rigid: usize, eigenvalues: &[f64]) -> Vec<f64> {
        let mut c = vec![self.rayleigh_alpha_per_s; rigid];
        c.extend(
            eigenvalues
                .iter()
                .enumerate()
                .map(|(j, &l)| self.elastic_coefficient(j, l)),
        );
        c
    }
}
