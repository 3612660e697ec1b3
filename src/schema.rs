//! The JSON Schema of the model files, `gyrobeam model --schema`.
//!
//! Generated (JSON Schema draft 2020-12, by `schemars`) from the serde types that parse the
//! files, so a key added to a parser is in the schema: [`gyrobeam_pde::Model`] (the thesis'
//! beam model, `BeamModel`) and [`gyrobeam_structure::StructureSpec`] (a structure, with its
//! `imported` matrices, damping and lines of sight, `StructureModel`). The root schema is
//! `oneOf` the two: a beam model has exactly the keys `beam` and `rotor`, a structure at
//! least one of `nodes`, `beams` and `imported` and no key of the other kind.
//!
//! Descriptions are the types' rustdoc (units in brackets, e.g. `[kg/m]`), ranges are the
//! validation's (`exclusiveMinimum: 0` for a value that must be positive, `minimum: 0` for
//! one that may be zero), names follow [`gyrobeam_structure::NAME_PATTERN`]. The schema checks the shape of
//! a file; what it cannot say (that `from` names a node, frequency scales, work limits) is
//! checked when the model is read, with a message naming the field.
//!
//! ```
//! let schema = gyrobeam::schema::model_schema();
//! assert_eq!(schema["oneOf"].as_array().unwrap().len(), 2);
//! assert!(schema["$defs"]["StructureModel"]["properties"]["rotors"].is_object());
//! ```

use schemars::generate::SchemaSettings;
use serde_json::{json, Value};

/// The `$id`-free title of the root schema.
pub const TITLE: &str = "gyrobeam model file";

/// The JSON Schema of every model file gyrobeam reads (see the module docs).
pub fn model_schema() -> Value {
    let mut generator = SchemaSettings::draft2020_12().into_generator();
    let beam = generator.subschema_for::<gyrobeam_pde::Model>();
    let structure = generator.subschema_for::<gyrobeam_structure::StructureSpec>();
    let defs: serde_json::Map<String, Value> = generator
        .take_definitions(true)
        .into_iter()
        .map(|(name, mut schema)| {
            tidy(&mut schema);
            (name, schema)
        })
        .collect();
    json!({
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "title": TITLE,
        "description": "A model file of gyrobeam (`--config FILE`): the thesis' beam model or a structure. SI units in the key names. `gyrobeam model --default` and `gyrobeam model --example NAME` print files of each kind.",
        "oneOf": [beam.to_value(), structure.to_value()],
        "$defs": defs,
    })
}

/// Rustdoc to plain text in every `description`: the escaped brackets of units (`\[m\]`)
/// unescaped, intra-doc links (``[`a::B`]``) reduced to their code, and the source's line
/// breaks joined into one paragraph each.
fn tidy(value: &mut Value) {
    match value {
        Value::Object(map) => {
            for (key, v) in map.iter_mut() {
                match v {
                    Value::String(text) if key == "description" => *text = plain(text),
                    _ => tidy(v),
                }
            }
        }
        Value::Array(list) => list.iter_mut().for_each(tidy),
        _ => {}
    }
}

fn plain(text: &str) -> String {
    let text = text.replace("\\[", "[").replace("\\]", "]");
    // [`path::Name`] -> `Name`
    let mut out = String::with_capacity(text.len());
    let mut rest = text.as_str();
    while let Some(i) = rest.find("[`") {
        out.push_str(&rest[..i]);
        let after = &rest[i + 2..];
        match after.find("`]") {
            Some(j) => {
                let code = &after[..j];
                let name = code.rsplit("::").next().unwrap_or(code);
                out.push('`');
                out.push_str(name);
                out.push('`');
                rest = &after[j + 2..];
                // a link target in parentheses, `[`x`](path)`, is dropped
                if let Some(r) = rest.strip_prefix('(') {
                    if let Some(k) = r.find(')') {
                        rest = &r[k + 1..];
                    }
                }
            }
            None => {
                out.push_str("[`");
                rest = after;
            }
        }
    }
    out.push_str(rest);
    out.split("\n\n")
        .map(|p| p.split_whitespace().collect::<Vec<_>>().join(" "))
        .collect::<Vec<_>>()
        .join("\n\n")
}
