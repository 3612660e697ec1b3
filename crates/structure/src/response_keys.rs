//! Optional model-file keys read by forced-response analyses: damping and lines of sight.
//!
//! ```json
//! "damping": {"modal_ratio": 0.005, "rayleigh_alpha_per_s": 0.0, "rayleigh_beta_s": 0.0},
//! "lines_of_sight": [
//!   {"name": "los_y", "terms": [{"node": "tip", "dof": "ry", "weight": 1.0},
//!                               {"node": "bus", "dof": "ry", "weight": -1.0}]}
//! ]
//! ```
//!
//! `damping`: a modal ratio $\zeta$ for every elastic mode (`modal_ratio`) or one per mode,
//! lowest first (`modal_ratios`, modes beyond the list take its last value), each in
//! $[0, 1)$, plus Rayleigh damping $\alpha M + \beta K$ (both $\ge 0$). A line of sight is
//! $y = \sum_k w_k q_k$ over node translations \[m\] and small rotations \[rad\] in global
//! axes; it needs at least one term. Natural-frequency analyses ignore both keys.

use std::collections::HashSet;

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use crate::spec::{Dof, StructureSpec};
use crate::StructureError;

/// Damping of the structure for forced response.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct DampingSpec {
    /// One modal damping ratio for every elastic mode, in $[0, 1)$.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schemars(range(min = 0.0), extend("exclusiveMaximum" = 1))]
    pub modal_ratio: Option<f64>,
    /// One ratio per elastic mode, lowest first (the last one repeats).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    #[schemars(transform = ratio_items)]
    pub modal_ratios: Vec<f64>,
    /// Rayleigh mass coefficient $\alpha$ \[1/s\].
    #[serde(default)]
    #[schemars(range(min = 0.0))]
    pub rayleigh_alpha_per_s: f64,
    /// Rayleigh stiffness coefficient $\beta$ \[s\].
    #[serde(default)]
    #[schemars(range(min = 0.0))]
    pub rayleigh_beta_s: f64,
}

/// One term $w\,q$ of a line of sight.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct LineOfSightTerm {
    /// The node.
    pub node: String,
    /// Its degree of freedom (global axes).
    pub dof: Dof,
    /// The weight (\[rad/m\] on translations, \[rad/rad\] on rotations for an angle).
    pub weight: f64,
}

/// A named line of sight: a linear combination of node motions.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct LineOfSightSpec {
    /// Name (an output of the response commands).
    #[schemars(pattern(crate::spec::NAME_PATTERN))]
    pub name: String,
    /// Its terms (at least one).
    #[schemars(length(min = 1))]
    pub terms: Vec<LineOfSightTerm>,
}

/// The schema of `modal_ratios`' items: each in $[0, 1)$ like `modal_ratio`.
fn ratio_items(schema: &mut schemars::Schema) {
    if let Some(items) = schema.get_mut("items").and_then(|i| i.as_object_mut()) {
        items.insert("minimum".into(), 0.0.into());
        items.insert("exclusiveMaximum".into(), 1.into());
    }
}

fn ratio(v: f64, field: String) -> Result<(), StructureError> {
    if (0.0..1.0).contains(&v) {
        Ok(())
    } else {
        Err(StructureError::invalid(
            field,
            format!("{v} is not in [0, 1)"),
        ))
    }
}

fn rayleigh(v: f64, field: &str) -> Result<(), StructureError> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(StructureError::invalid(
            field,
            format!("{v} is not finite and >= 0"),
        ))
    }
}

/// Checks the damping and line-of-sight keys against the nodes: `dofs_of(name)` gives the
/// dofs a node has (`None` for no such node; an imported node may lack some, see
/// [`StructureModel::node_dofs`](crate::StructureModel::node_dofs)).
pub(crate) fn check(
    spec: &StructureSpec,
    dofs_of: impl Fn(&str) -> Option<[bool; 6]>,
) -> Result<(), StructureError> {
    if let Some(d) = &spec.damping {
        if d.modal_ratio.is_some() && !d.modal_ratios.is_empty() {
            return Err(StructureError::invalid(
                "damping.modal_ratios",
                "give either modal_ratio or modal_ratios, not both",
            ));
        }
        if let Some(z) = d.modal_ratio {
            ratio(z, "damping.modal_ratio".into())?;
        }
        for (k, z) in d.modal_ratios.iter().enumerate() {
            ratio(*z, format!("damping.modal_ratios[{k}]"))?;
        }
        rayleigh(d.rayleigh_alpha_per_s, "damping.rayleigh_alpha_per_s")?;
        rayleigh(d.rayleigh_beta_s, "damping.rayleigh_beta_s")?;
    }
    let mut names = HashSet::new();
    for (i, l) in spec.lines_of_sight.iter().enumerate() {
        let p = format!("lines_of_sight[{i}]");
        crate::model::check_name(&format!("{p}.name"), &l.name)?;
        if !names.insert(l.name.as_str()) {
            return Err(StructureError::invalid(
                format!("{p}.name"),
                format!("duplicate name \"{}\"", l.name),
            ));
        }
        if l.terms.is_empty() {
            return Err(StructureError::invalid(
                format!("{p}.terms"),
                "empty: a line of sight needs at least one term",
            ));
        }
        for (k, t) in l.terms.iter().enumerate() {
            let Some(dofs) = dofs_of(&t.node) else {
                return Err(StructureError::invalid(
                    format!("{p}.terms[{k}].node"),
                    format!("unknown node \"{}\"", t.node),
                ));
            };
            if !dofs[t.dof.index()] {
                return Err(StructureError::invalid(
                    format!("{p}.terms[{k}].dof"),
                    format!(
                        "imported node \"{}\" has no {} row in the dof table",
                        t.node,
                        t.dof.name()
                    ),
                ));
            }
            if !t.weight.is_finite() {
                return Err(StructureError::invalid(
                    format!("{p}.terms[{k}].weight"),
                    format!("{} is not finite", t.weight),
                ));
            }
        }
    }
    Ok(())
}
