//! Reading the model file with field-named errors (`beams[2].ea_n: must be a number`).
//!
//! The JSON is walked once against the table of known keys and their kinds before serde
//! fills the [`StructureSpec`], so every type error names its field.

use serde_json::{Map, Value};

use crate::spec::StructureSpec;
use crate::StructureError;

#[derive(Clone, Copy)]
enum Kind {
    Text,
    Number,
    Count,
    Vec3,
    Mat3,
    DofList,
    Dof,
    Object,
    List,
}

type Table = &'static [(&'static str, Kind, bool)];

const TOP: Table = &[
    ("nodes", Kind::List, false),
    ("beams", Kind::List, false),
    ("rigid_bodies", Kind::List, false),
    ("rotors", Kind::List, false),
    ("cmgs", Kind::List, false),
    ("supports", Kind::List, false),
    ("imported", Kind::Object, false),
    ("damping", Kind::Object, false),
    ("lines_of_sight", Kind::List, false),
];
const DAMPING: Table = &[
    ("modal_ratio", Kind::Number, false),
    ("modal_ratios", Kind::List, false),
    ("rayleigh_alpha_per_s", Kind::Number, false),
    ("rayleigh_beta_s", Kind::Number, false),
];
const LINE_OF_SIGHT: Table = &[("name", Kind::Text, true), ("terms", Kind::List, true)];
const LOS_TERM: Table = &[
    ("node", Kind::Text, true),
    ("dof", Kind::Dof, true),
    ("weight", Kind::Number, true),
];
const NODE: Table = &[("name", Kind::Text, true), ("position_m", Kind::Vec3, true)];
const BEAM: Table = &[
    ("name", Kind::Text, true),
    ("from", Kind::Text, true),
    ("to", Kind::Text, true),
    ("mass_per_length_kg_m", Kind::Number, true),
    ("ea_n", Kind::Number, true),
    ("section_y", Kind::Vec3, true),
    ("ei_y_n_m2", Kind::Number, true),
    ("ei_z_n_m2", Kind::Number, true),
    ("gj_n_m2", Kind::Number, true),
    ("polar_inertia_per_length_kg_m", Kind::Number, true),
    ("elements", Kind::Count, true),
];
const BODY: Table = &[
    ("name", Kind::Text, true),
    ("node", Kind::Text, true),
    ("mass_kg", Kind::Number, true),
    ("inertia_kg_m2", Kind::Mat3, true),
    ("offset_m", Kind::Vec3, false),
];
const ROTOR: Table = &[
    ("name", Kind::Text, true),
    ("node", Kind::Text, true),
    ("axis", Kind::Vec3, true),
    ("mass_kg", Kind::Number, true),
    ("spin_inertia_kg_m2", Kind::Number, true),
    ("transverse_inertia_kg_m2", Kind::Number, true),
    ("spin_rad_s", Kind::Number, false),
];
const CMG: Table = &[
    ("name", Kind::Text, true),
    ("node", Kind::Text, true),
    ("gimbal_axis", Kind::Vec3, true),
    ("spin_axis", Kind::Vec3, true),
    ("mass_kg", Kind::Number, true),
    ("spin_inertia_kg_m2", Kind::Number, true),
    ("transverse_inertia_kg_m2", Kind::Number, true),
    ("gimbal_inertia_kg_m2", Kind::Number, true),
    ("gimbal_stiffness_n_m_rad", Kind::Number, true),
    ("gimbal_damping_n_m_s_rad", Kind::Number, false),
    ("spin_rad_s", Kind::Number, false),
];
const SUPPORT: Table = &[("node", Kind::Text, true), ("dofs", Kind::DofList, true)];
const IMPORTED: Table = &[
    ("mass_matrix", Kind::Text, true),
    ("stiffness_matrix", Kind::Text, true),
    ("dofs", Kind::Text, true),
];

fn found(v: &Value) -> String {
    let t = v.to_string();
    if t.len() > 40 {
        format!(
            "{}...",
            &t[..t.char_indices().nth(37).map_or(t.len(), |c| c.0)]
        )
    } else {
        t
    }
}

fn number(v: &Value, path: &str) -> Result<(), StructureError> {
    match v.as_f64() {
        Some(x) if x.is_finite() => Ok(()),
        _ => Err(StructureError::invalid(
            path,
            format!("must be a finite number, got {}", found(v)),
        )),
    }
}

fn check_kind(v: &Value, kind: Kind, path: &str) -> Result<(), StructureError> {
    let bad =
        |what: &str| StructureError::invalid(path, format!("must be {what}, got {}", found(v)));
    match kind {
        Kind::Text => v.as_str().map(|_| ()).ok_or_else(|| bad("a string")),
        Kind::Number => number(v, path),
        Kind::Count => match v.as_u64() {
            Some(n) if (1..=10_000_000).contains(&n) => Ok(()),
            _ => Err(bad("a whole number from 1 to 10000000")),
        },
        Kind::Vec3 => {
            let a = v
                .as_array()
                .filter(|a| a.len() == 3)
                .ok_or_else(|| bad("[x, y, z]"))?;
            for (i, x) in a.iter().enumerate() {
                number(x, &format!("{path}[{i}]"))?;
            }
            Ok(())
        }
        Kind::Mat3 => {
            let a = v
                .as_array()
                .filter(|a| a.len() == 3)
                .ok_or_else(|| bad("a 3x3 matrix [[..], [..], [..]]"))?;
            for (i, row) in a.iter().enumerate() {
                check_kind(row, Kind::Vec3, &format!("{path}[{i}]"))?;
            }
            Ok(())
        }
        Kind::DofList => {
            let a = v.as_array().ok_or_else(|| bad("a list of dofs"))?;
            if a.is_empty() {
                return Err(StructureError::invalid(
                    path,
                    "empty: name at least one of ux uy uz rx ry rz",
                ));
            }
            for (i, d) in a.iter().enumerate() {
                if d.as_str().and_then(crate::spec::Dof::parse).is_none() {
                    return Err(StructureError::invalid(
                        format!("{path}[{i}]"),
                        format!("must be one of ux uy uz rx ry rz, got {}", found(d)),
                    ));
                }
            }
            Ok(())
        }
        Kind::Dof => v
            .as_str()
            .and_then(crate::spec::Dof::parse)
            .map(|_| ())
            .ok_or_else(|| bad("one of ux uy uz rx ry rz")),
        Kind::Object => v.as_object().map(|_| ()).ok_or_else(|| bad("an object")),
        Kind::List => v.as_array().map(|_| ()).ok_or_else(|| bad("a list")),
    }
}

fn check_object(obj: &Map<String, Value>, table: Table, path: &str) -> Result<(), StructureError> {
    let sep = if path.is_empty() { "" } else { "." };
    for key in obj.keys() {
        if !table.iter().any(|(k, _, _)| k == key) {
            let expected: Vec<&str> = table.iter().map(|t| t.0).collect();
            return Err(StructureError::invalid(
                format!("{path}{sep}{key}"),
                format!(
                    "not a known field (expected one of: {})",
                    expected.join(", ")
                ),
            ));
        }
    }
    for (key, kind, required) in table {
        let p = format!("{path}{sep}{key}");
        match obj.get(*key) {
            None if *required => return Err(StructureError::invalid(p, "missing")),
            None => {}
            Some(v) => check_kind(v, *kind, &p)?,
        }
    }
    Ok(())
}

fn check_list(top: &Map<String, Value>, key: &str, table: Table) -> Result<(), StructureError> {
    if let Some(list) = top.get(key).and_then(Value::as_array) {
        for (i, item) in list.iter().enumerate() {
            let path = format!("{key}[{i}]");
            let obj = item.as_object().ok_or_else(|| {
                StructureError::invalid(&path, format!("must be an object, got {}", found(item)))
            })?;
            check_object(obj, table, &path)?;
        }
    }
    Ok(())
}

/// Decodes JSON text to a [`StructureSpec`], naming the field of every error.
pub fn parse_spec(text: &str) -> Result<StructureSpec, StructureError> {
    if let Some(path) = gyrobeam_numerics::duplicate_key(text) {
        return Err(StructureError::invalid(
            path,
            "given twice (each key may appear once)",
        ));
    }
    let value: Value = serde_json::from_str(text).map_err(json_error)?;
    spec_from_value(&value)
}

/// The JSON error with its position.
pub(crate) fn json_error(e: serde_json::Error) -> StructureError {
    let message = e.to_string();
    let message = match message.rfind(" at line ") {
        Some(i) => message[..i].to_string(),
        None => message,
    };
    StructureError::Json {
        line: e.line(),
        column: e.column(),
        message,
    }
}

/// Decodes an already-parsed JSON value; see [`parse_spec`].
pub fn spec_from_value(value: &Value) -> Result<StructureSpec, StructureError> {
    let top = value.as_object().ok_or_else(|| {
        StructureError::invalid(
            "model",
            format!("must be a JSON object, got {}", found(value)),
        )
    })?;
    check_object(top, TOP, "")?;
    check_list(top, "nodes", NODE)?;
    check_list(top, "beams", BEAM)?;
    check_list(top, "rigid_bodies", BODY)?;
    check_list(top, "rotors", ROTOR)?;
    check_list(top, "cmgs", CMG)?;
    check_list(top, "supports", SUPPORT)?;
    if let Some(obj) = top.get("imported").and_then(Value::as_object) {
        check_object(obj, IMPORTED, "imported")?;
    }
    if let Some(obj) = top.get("damping").and_then(Value::as_object) {
        check_object(obj, DAMPING, "damping")?;
    }
    check_list(top, "lines_of_sight", LINE_OF_SIGHT)?;
    if let Some(list) = top.get("lines_of_sight").and_then(Value::as_array) {
        for (i, l) in list.iter().enumerate() {
            if let Some(obj) = l.as_object() {
                check_list(obj, "terms", LOS_TERM)
                    .map_err(|e| e.under(&format!("lines_of_sight[{i}]")))?;
            }
        }
    }
    if let Some(list) = top
        .get("damping")
        .and_then(|d| d.get("modal_ratios"))
        .and_then(Value::as_array)
    {
        for (k, z) in list.iter().enumerate() {
            number(z, &format!("damping.modal_ratios[{k}]"))?;
        }
    }
    serde_json::from_value(value.clone())
        .map_err(|e| StructureError::invalid("model", e.to_string()))
}

/// Which kind of model file a JSON text is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum ModelKind {
    /// The beam-with-tip-rotor file of `gyrobeam_pde::Model` (top-level `beam`/`rotor`).
    Beam,
    /// A structure file (top-level `nodes`).
    Structure,
}

impl ModelKind {
    /// The name used in messages and in the JSON `model` key (`beam` or `structure`).
    pub fn name(self) -> &'static str {
        match self {
            ModelKind::Beam => "beam",
            ModelKind::Structure => "structure",
        }
    }
}

/// Tells a structure file from a beam model file by its top-level keys.
///
/// A file with `nodes` (or `beams`, `imported`) is a structure; one with `beam` or `rotor`
/// is a beam model. Anything else is an error naming what was expected.
///
/// ```
/// use gyrobeam_structure::{detect_kind, ModelKind};
/// assert_eq!(detect_kind(r#"{"nodes": []}"#).unwrap(), ModelKind::Structure);
/// assert_eq!(detect_kind(r#"{"beam": {}, "rotor": {}}"#).unwrap(), ModelKind::Beam);
/// assert!(detect_kind("[1]").is_err());
/// ```
pub fn detect_kind(text: &str) -> Result<ModelKind, StructureError> {
    let value: Value = serde_json::from_str(text).map_err(json_error)?;
    let obj = value.as_object().ok_or_else(|| {
        StructureError::invalid(
            "model",
            "must be a JSON object (a beam model or a structure)",
        )
    })?;
    let structure = ["nodes", "beams", "imported"]
        .iter()
        .any(|k| obj.contains_key(*k));
    let beam = ["beam", "rotor"].iter().any(|k| obj.contains_key(*k));
    match (structure, beam) {
        (true, false) => Ok(ModelKind::Structure),
        (false, true) => Ok(ModelKind::Beam),
        (true, true) => Err(StructureError::invalid(
            "model",
            "has both beam-model keys (beam, rotor) and structure keys (nodes, beams)",
        )),
        (false, false) => Err(StructureError::invalid(
            "model",
            "neither a beam model (keys beam, rotor) nor a structure (key nodes)",
        )),
    }
}
