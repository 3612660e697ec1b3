//! `gyrobeam model --schema`: the JSON Schema of the model files against every example
//! model, and against the parsers.
//!
//! No JSON Schema validator is in the dependency tree, so this file holds a small one for
//! exactly the keywords the generator emits (`$ref`, `type`, `properties`, `required`,
//! `additionalProperties`, `items`, `minItems`, `maxItems`, `minimum`, `maximum`,
//! `exclusiveMinimum`, `exclusiveMaximum`, `pattern`, `const`, `enum`, `oneOf`, `anyOf`;
//! annotations ignored). A keyword it does not know fails the test, so the validator can
//! never skip a constraint the schema gains.

use std::path::{Path, PathBuf};

use gyrobeam::pde::Model;
use gyrobeam_structure::{examples, StructureModel};
use serde_json::{json, Value};

const ANNOTATIONS: [&str; 7] = [
    "$schema",
    "$defs",
    "title",
    "description",
    "default",
    "format",
    "examples",
];

struct Validator<'a> {
    root: &'a Value,
}

impl Validator<'_> {
    /// The violations of `schema` by `value`, each as `path: what` (empty: valid).
    fn errors(&self, schema: &Value, value: &Value, path: &str) -> Vec<String> {
        let mut out = Vec::new();
        self.check(schema, value, path, &mut out);
        out
    }

    fn check(&self, schema: &Value, v: &Value, path: &str, out: &mut Vec<String>) {
        let s = match schema {
            Value::Bool(true) => return,
            Value::Bool(false) => return out.push(format!("{path}: not allowed")),
            Value::Object(s) => s,
            other => panic!("schema at {path} is {other}"),
        };
        for (key, k) in s {
            match key.as_str() {
                "$ref" => {
                    let name = k.as_str().unwrap().strip_prefix("#/$defs/").unwrap();
                    self.check(&self.root["$defs"][name], v, path, out);
                }
                "type" => {
                    let types: Vec<&str> = match k {
                        Value::String(t) => vec![t.as_str()],
                        Value::Array(list) => list.iter().map(|t| t.as_str().unwrap()).collect(),
                        other => panic!("type {other}"),
                    };
                    if !types.iter().any(|t| is_type(v, t)) {
                        out.push(format!("{path}: {v} is not of type {types:?}"));
                    }
                }
                "properties" => {
                    if let Value::Object(obj) = v {
                        for (name, sub) in k.as_object().unwrap() {
                            if let Some(x) = obj.get(name) {
                                self.check(sub, x, &format!("{path}.{name}"), out);
                            }
                        }
                    }
                }
                "required" => {
                    if let Value::Object(obj) = v {
                        for name in k.as_array().unwrap() {
                            let name = name.as_str().unwrap();
                            if !obj.contains_key(name) {
                                out.push(format!("{path}: {name} is required"));
                            }
                        }
                    }
                }
                "additionalProperties" => {
                    if let Value::Object(obj) = v {
                        let known = s.get("properties").and_then(Value::as_object);
                        for (name, x) in obj {
                            if !known.is_some_and(|p| p.contains_key(name)) {
                                self.check(k, x, &format!("{path}.{name}"), out);
                            }
                        }
                    }
                }
                "items" => {
                    if let Value::Array(list) = v {
                        for (i, x) in list.iter().enumerate() {
                            self.check(k, x, &format!("{path}[{i}]"), out);
                        }
                    }
                }
                "minItems" | "maxItems" => {
                    if let Value::Array(list) = v {
                        let n = k.as_u64().unwrap() as usize;
                        let ok = if key == "minItems" {
                            list.len() >= n
                        } else {
                            list.len() <= n
                        };
                        if !ok {
                            out.push(format!("{path}: {} items, {key} {n}", list.len()));
                        }
                    }
                }
                "minimum" | "maximum" | "exclusiveMinimum" | "exclusiveMaximum" => {
                    if let Some(x) = v.as_f64() {
                        let b = k.as_f64().unwrap();
                        let ok = match key.as_str() {
                            "minimum" => x >= b,
                            "maximum" => x <= b,
                            "exclusiveMinimum" => x > b,
                            _ => x < b,
                        };
                        if !ok {
                            out.push(format!("{path}: {x} violates {key} {b}"));
                        }
                    }
                }
                "pattern" => {
                    if let Value::String(text) = v {
                        if !pattern_matches(k.as_str().unwrap(), text) {
                            out.push(format!("{path}: {text:?} does not match {k}"));
                        }
                    }
                }
                "const" => {
                    if v != k {
                        out.push(format!("{path}: {v} is not {k}"));
                    }
                }
                "enum" => {
                    if !k.as_array().unwrap().contains(v) {
                        out.push(format!("{path}: {v} is not one of {k}"));
                    }
                }
                "oneOf" | "anyOf" => {
                    let each: Vec<Vec<String>> = k
                        .as_array()
                        .unwrap()
                        .iter()
                        .map(|sub| self.errors(sub, v, path))
                        .collect();
                    let passing = each.iter().filter(|e| e.is_empty()).count();
                    let ok = if key == "oneOf" {
                        passing == 1
                    } else {
                        passing >= 1
                    };
                    if !ok {
                        out.push(format!(
                            "{path}: {passing} of the {key} alternatives match ({})",
                            each.iter()
                                .map(|e| e.join(", "))
                                .collect::<Vec<_>>()
                                .join(" | ")
                        ));
                    }
                }
                a if ANNOTATIONS.contains(&a) => {}
                unknown => panic!("the schema uses {unknown:?}, which this validator lacks"),
            }
        }
    }
}

/// JSON Schema's types; an `integer` is any number with no fractional part.
fn is_type(v: &Value, t: &str) -> bool {
    match t {
        "object" => v.is_object(),
        "array" => v.is_array(),
        "string" => v.is_string(),
        "number" => v.is_number(),
        "integer" => v.as_f64().is_some_and(|x| x.fract() == 0.0),
        "boolean" => v.is_boolean(),
        "null" => v.is_null(),
        other => panic!("type {other:?}"),
    }
}

/// A character class (inclusive ranges) and its repetition bounds.
type Atom = (Vec<(char, char)>, usize, usize);

/// An anchored pattern of literal characters and bracket classes (ranges allowed), each
/// optionally followed by `{m,n}`, `{m}`, `*`, `+` or `?`: the regular expressions the
/// generator emits. Anything else panics.
fn pattern_matches(pattern: &str, text: &str) -> bool {
    let p = pattern
        .strip_prefix('^')
        .and_then(|p| p.strip_suffix('$'))
        .expect("anchored pattern");
    let mut atoms: Vec<Atom> = Vec::new();
    let mut chars = p.chars().peekable();
    while let Some(c) = chars.next() {
        let class = match c {
            '[' => {
                let mut ranges = Vec::new();
                let body: Vec<char> = chars.by_ref().take_while(|&c| c != ']').collect();
                let mut i = 0;
                while i < body.len() {
                    if i + 2 < body.len() && body[i + 1] == '-' {
                        ranges.push((body[i], body[i + 2]));
                        i += 3;
                    } else {
                        ranges.push((body[i], body[i]));
                        i += 1;
                    }
                }
                ranges
            }
            '(' | ')' | '|' | '.' | '\\' | '^' | '$' => panic!("pattern {pattern:?}"),
            c => vec![(c, c)],
        };
        let (lo, hi) = match chars.peek() {
            Some('*') => (0, usize::MAX),
            Some('+') => (1, usize::MAX),
            Some('?') => (0, 1),
            Some('{') => {
                chars.next();
                let spec: String = chars.by_ref().take_while(|&c| c != '}').collect();
                let (a, b) = spec.split_once(',').unwrap_or((&spec, &spec));
                atoms.push((class, a.parse().unwrap(), b.parse().unwrap()));
                continue;
            }
            _ => (1, 1),
        };
        if (lo, hi) != (1, 1) {
            chars.next();
        }
        atoms.push((class, lo, hi));
    }
    fn run(atoms: &[Atom], text: &[char]) -> bool {
        let Some(((class, lo, hi), rest)) = atoms.split_first() else {
            return text.is_empty();
        };
        let fits = |c: &char| class.iter().any(|(a, b)| a <= c && c <= b);
        let most = text.iter().take_while(|c| fits(c)).count().min(*hi);
        (*lo..=most).rev().any(|k| run(rest, &text[k..]))
    }
    let text: Vec<char> = text.chars().collect();
    run(&atoms, &text)
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The fenced `json` blocks of a markdown file: (line, text).
fn json_blocks(file: &Path) -> Vec<(usize, String)> {
    let text = std::fs::read_to_string(file).unwrap();
    let mut out = Vec::new();
    let mut current: Option<(usize, String)> = None;
    for (i, line) in text.lines().enumerate() {
        match &mut current {
            None if line.trim_start() == "```json" => current = Some((i + 2, String::new())),
            Some(_) if line.trim_start() == "```" => out.extend(current.take()),
            Some((_, body)) => {
                body.push_str(line);
                body.push('\n');
            }
            None => {}
        }
    }
    out
}

/// Every model the project shows a user: the default model, the ready examples, the model
/// files in examples/, and the `json` blocks of the README and docs/ (a block of top-level
/// keys, such as `"cmgs": [...]`, is checked key by key against the structure's
/// properties).
fn shown_models() -> Vec<(String, Value)> {
    let mut out = vec![(
        "model --default".to_string(),
        serde_json::from_str(&Model::thesis().to_json_pretty()).unwrap(),
    )];
    for name in examples::NAMES {
        let text = examples::example(name).unwrap();
        out.push((
            format!("model --example {name}"),
            serde_json::from_str(text).unwrap(),
        ));
    }
    for entry in std::fs::read_dir(root().join("examples")).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "json") {
            let text = std::fs::read_to_string(&path).unwrap();
            out.push((
                path.display().to_string(),
                serde_json::from_str(&text).unwrap(),
            ));
        }
    }
    let mut docs = vec![root().join("README.md")];
    for entry in std::fs::read_dir(root().join("docs")).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "md") {
            docs.push(path);
        }
    }
    for file in docs {
        for (line, text) in json_blocks(&file) {
            let at = format!("{}:{line}", file.display());
            match serde_json::from_str::<Value>(&text) {
                Ok(v) => out.push((at, v)),
                Err(_) => {
                    let v: Value = serde_json::from_str(&format!("{{{text}}}"))
                        .unwrap_or_else(|e| panic!("{at}: neither JSON nor keys: {e}"));
                    out.push((format!("{at} (keys)"), json!({ "__keys": v })));
                }
            }
        }
    }
    out
}

#[test]
fn every_shown_model_satisfies_the_schema() {
    let schema = gyrobeam::schema::model_schema();
    let v = Validator { root: &schema };
    let structure = &schema["$defs"]["StructureModel"];
    let models = shown_models();
    // 1 default + 4 examples + README (beam model, imported, damping keys) at least.
    assert!(models.len() >= 8, "{} models", models.len());
    for (at, model) in &models {
        let errors = match model.get("__keys") {
            Some(keys) => {
                let mut errors = Vec::new();
                for (key, x) in keys.as_object().unwrap() {
                    let sub = structure["properties"]
                        .get(key)
                        .unwrap_or_else(|| panic!("{at}: {key} is no structure key"));
                    errors.extend(v.errors(sub, x, key));
                }
                errors
            }
            None => v.errors(&schema, model, "model"),
        };
        assert!(errors.is_empty(), "{at}: {errors:#?}");
        // A whole model is a real one: the parser reads it (an imported one needs its
        // matrix files, which a document does not ship).
        if model.get("__keys").is_none() && model.get("imported").is_none() {
            let text = serde_json::to_string(model).unwrap();
            let read = if model.get("beam").is_some() {
                Model::from_json_str(&text)
                    .map(|_| ())
                    .map_err(|e| e.to_string())
            } else {
                StructureModel::from_json_str(&text)
                    .map(|_| ())
                    .map_err(|e| e.to_string())
            };
            assert!(read.is_ok(), "{at}: {read:?}");
        }
    }
}

/// What the command prints is the library's schema, and it names both kinds.
#[test]
fn model_schema_command_prints_the_schema() {
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_gyrobeam"))
        .args(["model", "--schema"])
        .output()
        .unwrap();
    assert!(o.status.success());
    let printed: Value = serde_json::from_slice(&o.stdout).unwrap();
    let schema = gyrobeam::schema::model_schema();
    assert_eq!(printed, schema);
    let defs = schema["$defs"].as_object().unwrap();
    for kind in [
        "BeamModel",
        "StructureModel",
        "ImportedSpec",
        "CmgSpec",
        "DampingSpec",
    ] {
        assert!(defs.contains_key(kind), "{kind}");
    }
    // Units are in the descriptions, ranges in the keywords.
    let rotor = &defs["RotorSpec"]["properties"]["spin_inertia_kg_m2"];
    assert!(rotor["description"].as_str().unwrap().contains("[kg m^2]"));
    assert_eq!(rotor["exclusiveMinimum"], json!(0));
}

/// A model file with one change: a key removed, a value replaced, a key added.
fn mutations(base: &Value) -> Vec<(String, Value)> {
    let replacements = [
        json!(-1.0),
        json!(0.0),
        json!(0.5),
        json!(1.0),
        json!(2.5),
        json!("x"),
        json!(null),
        json!([]),
        json!("bad name"),
        json!({}),
        json!(true),
    ];
    let mut out = Vec::new();
    fn walk(v: &Value, path: Vec<Value>, leaves: &mut Vec<Vec<Value>>) {
        leaves.push(path.clone());
        match v {
            Value::Object(m) => m
                .iter()
                .for_each(|(k, x)| walk(x, [path.clone(), vec![json!(k)]].concat(), leaves)),
            Value::Array(a) => a
                .iter()
                .enumerate()
                .for_each(|(i, x)| walk(x, [path.clone(), vec![json!(i)]].concat(), leaves)),
            _ => {}
        }
    }
    let mut paths = Vec::new();
    walk(base, Vec::new(), &mut paths);
    for p in paths.iter().filter(|p| !p.is_empty()) {
        let name = format!("{p:?}");
        for r in &replacements {
            let mut m = base.clone();
            *at(&mut m, p) = r.clone();
            out.push((format!("{name} = {r}"), m));
        }
        let (parent, last) = p.split_at(p.len() - 1);
        let mut m = base.clone();
        match (&last[0], at(&mut m, parent)) {
            (Value::String(k), Value::Object(obj)) => {
                obj.remove(k);
                let removed = m.clone();
                at(&mut m, parent)["unknown_key"] = json!(1.0);
                out.push((format!("{name} removed"), removed));
                out.push((format!("{name} removed, an unknown key added"), m));
            }
            (Value::Number(i), Value::Array(list)) => {
                list.remove(i.as_u64().unwrap() as usize);
                out.push((format!("{name} removed"), m));
            }
            _ => unreachable!(),
        }
    }
    out
}

/// The value at a path of keys and indices.
fn at<'a>(v: &'a mut Value, path: &[Value]) -> &'a mut Value {
    path.iter().fold(v, |cur, k| match k {
        Value::String(s) => &mut cur[s.as_str()],
        _ => &mut cur[k.as_u64().unwrap() as usize],
    })
}

/// The schema is never stricter than the parsers: every file it refuses, the model reader
/// refuses too (the reverse does not hold: references, frequency scales and work limits
/// are checked only when the model is built). Over every one-change mutation of the
/// default model and of each example (keys removed or added, values of every type and
/// sign), and the schema must refuse a good share of them, or it says nothing.
#[test]
fn schema_refusals_are_parser_refusals() {
    let schema = gyrobeam::schema::model_schema();
    let v = Validator { root: &schema };
    let mut bases = vec![serde_json::to_value(Model::thesis()).unwrap()];
    for name in examples::NAMES {
        bases.push(serde_json::from_str(examples::example(name).unwrap()).unwrap());
    }
    let (mut refused, mut total) = (0, 0);
    for base in &bases {
        assert!(v.errors(&schema, base, "model").is_empty());
        for (what, m) in mutations(base) {
            total += 1;
            let text = serde_json::to_string(&m).unwrap();
            let parsed = if m.get("beam").is_some() || m.get("rotor").is_some() {
                Model::from_json_str(&text).is_ok()
            } else {
                StructureModel::from_json_str(&text).is_ok()
            };
            let errors = v.errors(&schema, &m, "model");
            if !errors.is_empty() {
                refused += 1;
                assert!(
                    !parsed,
                    "{what}: the schema refuses ({errors:?}), the parser reads it"
                );
            }
        }
    }
    assert!(total > 2000, "{total} mutations");
    assert!(
        refused * 10 > total * 7,
        "the schema refused only {refused} of {total}"
    );
}

/// Cases the schema must refuse, one per kind of keyword, each refused by the parser too.
#[test]
fn schema_refuses_each_kind_of_bad_file() {
    let schema = gyrobeam::schema::model_schema();
    let v = Validator { root: &schema };
    let l_frame: Value = serde_json::from_str(examples::example("l-frame").unwrap()).unwrap();
    let beam = serde_json::to_value(Model::thesis()).unwrap();
    let cases: Vec<(&str, Value, &str)> = vec![
        (
            "a missing beam key",
            json!({"beam": beam["beam"]}),
            "rotor is required",
        ),
        (
            "an unknown key",
            json!({"beam": beam["beam"], "rotor": beam["rotor"], "x": 1}),
            "",
        ),
        (
            "a structure without nodes, beams or imported",
            json!({"rotors": []}),
            "",
        ),
        (
            "both kinds",
            json!({"beam": beam["beam"], "rotor": beam["rotor"], "nodes": []}),
            "",
        ),
    ];
    let mut cases = cases;
    let mut edit = |what: &'static str, path: &[Value], value: Value, says: &'static str| {
        let mut m = l_frame.clone();
        *at(&mut m, path) = value;
        cases.push((what, m, says));
    };
    edit(
        "a zero mass",
        &[json!("rotors"), json!(0), json!("mass_kg")],
        json!(0.0),
        "exclusiveMinimum",
    );
    edit(
        "no elements",
        &[json!("beams"), json!(0), json!("elements")],
        json!(0),
        "minimum",
    );
    edit(
        "a fractional element count",
        &[json!("beams"), json!(0), json!("elements")],
        json!(2.5),
        "integer",
    );
    edit(
        "a name with a space",
        &[json!("nodes"), json!(0), json!("name")],
        json!("a b"),
        "does not match",
    );
    edit(
        "a name with a leading '-'",
        &[json!("nodes"), json!(0), json!("name")],
        json!("-a"),
        "does not match",
    );
    edit(
        "a two-component position",
        &[json!("nodes"), json!(0), json!("position_m")],
        json!([0.0, 1.0]),
        "minItems",
    );
    edit(
        "a negative servo stiffness",
        &[json!("cmgs"), json!(0), json!("gimbal_stiffness_n_m_rad")],
        json!(-1.0),
        "minimum",
    );
    edit(
        "an unknown dof",
        &[json!("supports")],
        json!([{"node": "bus", "dofs": ["uw"]}]),
        "oneOf",
    );
    edit(
        "a damping ratio of 1",
        &[json!("damping")],
        json!({"modal_ratio": 1.0}),
        "exclusiveMaximum",
    );
    edit(
        "a line of sight without terms",
        &[json!("lines_of_sight")],
        json!([{"name": "los", "terms": []}]),
        "minItems",
    );
    for (what, m, says) in &cases {
        let errors = v.errors(&schema, m, "model").join("; ");
        assert!(!errors.is_empty(), "{what}: the schema accepts it");
        assert!(errors.contains(says), "{what}: {errors}");
        let text = serde_json::to_string(m).unwrap();
        assert!(
            Model::from_json_str(&text).is_err() && StructureModel::from_json_str(&text).is_err(),
            "{what}"
        );
    }
}

#[test]
fn pattern_subset_matches_like_a_regex() {
    let p = gyrobeam_structure::NAME_PATTERN;
    for ok in ["a", "_", "0", "bus", "wheel_tip", "a-b", &"x".repeat(64)] {
        assert!(pattern_matches(p, ok), "{ok}");
    }
    for bad in ["", "-a", "a b", "a.b", "a#1", "é", &"x".repeat(65)] {
        assert!(!pattern_matches(p, bad), "{bad}");
    }
    // Each name the pattern takes, the model's name rule takes, and the converse, on
    // every one- and two-character ASCII string.
    let ascii: Vec<char> = (32u8..127).map(char::from).collect();
    for a in &ascii {
        for b in std::iter::once(None).chain(ascii.iter().map(Some)) {
            let name: String = std::iter::once(*a).chain(b.copied()).collect();
            let rule = gyrobeam_structure::check_name("x", &name).is_ok();
            assert_eq!(pattern_matches(p, &name), rule, "{name:?}");
        }
    }
}
