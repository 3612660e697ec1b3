//! The hub + appendage system and its JSON configuration.
//!
//! ```json
//! {
//!   "hub": { "mass_kg": 100.0, "inertia_kg_m2": 50.0, "attachment_radius_m": 1.0 },
//!   "appendage": { "length_m": 10.0, "mass_per_length_kg_m": 15.0, "ei_n_m2": 11820.0 }
//! }
//! ```
//!
//! The hub's inertia is about its own centre $B$; the appendage's root $Q$ sits at
//! `attachment_radius_m` from $B$ along the body axis $\hat b_1$ and the beam extends
//! radially from $Q$, bending in the plane of the hub's rotation (planar model). The
//! default ([`HubAppendage::default_system`]) is not a thesis case: the thesis' beam
//! (section 5.4: $l = 10$ m, $m = 15$ kg/m, $EI = 11820$ N m$^2$) cantilevered at $R = 1$ m
//! on a hub of 100 kg and 50 kg m$^2$, chosen so hub and appendage inertias are of the same
//! order ($I_{hub} = 50$ against $\int (R+r)^2 dm = 6050$ kg m$^2$) and the coupling is
//! strong.

use serde::{Deserialize, Serialize};

use crate::HybridError;

/// The rigid central body.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Hub {
    /// Mass $M_{hub}$ \[kg\].
    pub mass_kg: f64,
    /// Moment of inertia about its own centre, about the rotation axis [kg m^2].
    pub inertia_kg_m2: f64,
    /// Distance from the hub centre to the appendage root \[m\].
    pub attachment_radius_m: f64,
}

/// The cantilevered uniform beam.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Appendage {
    /// Length $l$ \[m\].
    pub length_m: f64,
    /// Mass per length $m$ [kg/m].
    pub mass_per_length_kg_m: f64,
    /// In-plane flexural rigidity $EI$ [N m^2].
    pub ei_n_m2: f64,
}

/// Hub and appendage.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HubAppendage {
    /// The hub.
    pub hub: Hub,
    /// The appendage.
    pub appendage: Appendage,
}

/// The appendage's frequency scale $\sqrt{EI/m}/L^2$ must lie within this many decades of
/// 1 rad/s.
pub const MAX_LOG10_FREQUENCY_SCALE: f64 = 100.0;

fn require(name: &str, v: f64, ok: bool, requirement: &'static str) -> Result<(), HybridError> {
    if v.is_finite() && ok {
        Ok(())
    } else {
        Err(HybridError::InvalidParameter {
            name: name.to_string(),
            value: v,
            requirement,
        })
    }
}

impl HubAppendage {
    /// The documented default (see the module docs).
    pub fn default_system() -> Self {
        HubAppendage {
            hub: Hub {
                mass_kg: 100.0,
                inertia_kg_m2: 50.0,
                attachment_radius_m: 1.0,
            },
            appendage: Appendage {
                length_m: 10.0,
                mass_per_length_kg_m: 15.0,
                ei_n_m2: 11820.0,
            },
        }
    }

    /// Checks every field: masses, inertia, length, $EI$ finite and $> 0$, radius finite
    /// and $\ge 0$.
    pub fn validate(&self) -> Result<(), HybridError> {
        let (h, a) = (&self.hub, &self.appendage);
        require("hub.mass_kg", h.mass_kg, h.mass_kg > 0.0, "finite and > 0")?;
        require(
            "hub.inertia_kg_m2",
            h.inertia_kg_m2,
            h.inertia_kg_m2 > 0.0,
            "finite and > 0",
        )?;
        require(
            "hub.attachment_radius_m",
            h.attachment_radius_m,
            h.attachment_radius_m >= 0.0,
            "finite and >= 0",
        )?;
        require(
            "appendage.length_m",
            a.length_m,
            a.length_m > 0.0,
            "finite and > 0",
        )?;
        require(
            "appendage.mass_per_length_kg_m",
            a.mass_per_length_kg_m,
            a.mass_per_length_kg_m > 0.0,
            "finite and > 0",
        )?;
        require(
            "appendage.ei_n_m2",
            a.ei_n_m2,
            a.ei_n_m2 > 0.0,
            "finite and > 0",
        )?;
        // The assumed-mode matrices carry EI/L^3 and m L^3 side by side, and the solvers
        // square frequencies: keep the frequency scale where omega^2 and both matrices stay
        // representable. log10 of sqrt(EI/m)/L^2, each field's share named.
        let parts = [
            ("appendage.ei_n_m2", 0.5 * a.ei_n_m2.log10(), a.ei_n_m2),
            (
                "appendage.mass_per_length_kg_m",
                -0.5 * a.mass_per_length_kg_m.log10(),
                a.mass_per_length_kg_m,
            ),
            ("appendage.length_m", -2.0 * a.length_m.log10(), a.length_m),
        ];
        let log_scale: f64 = parts.iter().map(|p| p.1).sum();
        if log_scale.abs() > MAX_LOG10_FREQUENCY_SCALE {
            let sign = log_scale.signum();
            let worst = parts
                .iter()
                .max_by(|x, y| (sign * x.1).total_cmp(&(sign * y.1)))
                .expect("three parts");
            return Err(HybridError::InvalidParameter {
                name: worst.0.to_string(),
                value: worst.2,
                requirement: "such that sqrt(EI/m)/L^2 lies in [1e-100, 1e100] rad/s",
            });
        }
        Ok(())
    }

    /// Parses and validates a configuration.
    pub fn from_json_str(text: &str) -> Result<Self, HybridError> {
        let s: HubAppendage = serde_json::from_str(text).map_err(|e| {
            let msg = e.to_string();
            let message = match msg.rfind(" at line ") {
                Some(i) => msg[..i].to_string(),
                None => msg,
            };
            HybridError::Config {
                line: e.line(),
                column: e.column(),
                message,
            }
        })?;
        s.validate()?;
        Ok(s)
    }

    /// Appendage mass $M = ml$ \[kg\].
    pub fn appendage_mass_kg(&self) -> f64 {
        self.appendage.mass_per_length_kg_m * self.appendage.length_m
    }

    /// System mass $\mathcal M = M_{hub} + ml$ \[kg\].
    pub fn total_mass_kg(&self) -> f64 {
        self.hub.mass_kg + self.appendage_mass_kg()
    }

    /// Distance $c$ from the hub centre $B$ to the undeformed system's centre of mass $O$
    /// (appendix D: $-(\mathcal M - M)L + M(R + r_A) = 0$ with $L$ = $c$) \[m\].
    pub fn centre_of_mass_m(&self) -> f64 {
        let a = &self.appendage;
        self.appendage_mass_kg() * (self.hub.attachment_radius_m + 0.5 * a.length_m)
            / self.total_mass_kg()
    }

    /// $R$ of appendix D: the root $Q$ measured from $O$, $R = R_{hub} - c$ \[m\].
    pub fn root_from_centre_m(&self) -> f64 {
        self.hub.attachment_radius_m - self.centre_of_mass_m()
    }

    /// $I^*$: the undeformed system's inertia about $O$ (appendix D's $\mathrm{I}^*$),
    /// $I_{hub} + M_{hub}c^2 + m\,[(R+l)^3 - R^3]/3$ with $R$ from $O$ [kg m^2].
    pub fn inertia_star_kg_m2(&self) -> f64 {
        let (r, a) = (self.root_from_centre_m(), &self.appendage);
        let c = self.centre_of_mass_m();
        self.hub.inertia_kg_m2
            + self.hub.mass_kg * c * c
            + a.mass_per_length_kg_m * ((r + a.length_m).powi(3) - r.powi(3)) / 3.0
    }
}
