//! Duplicate keys in JSON text. JSON parsers, `serde_json` among them, keep the last of two
//! equal keys in one object, so a model file with `"length_m"` twice would silently answer
//! for the second; the model readers refuse such a file naming the key's path.

use std::cell::RefCell;
use std::collections::HashSet;
use std::fmt;

use serde::de::{self, DeserializeSeed, Deserializer, MapAccess, SeqAccess, Visitor};

/// The path of the first key that appears twice in one JSON object of `text`
/// (`beam.length_m`, `beams[2].name`), or `None` if there is none. Text that is not JSON
/// gives `None`: the reader's own parse reports it.
///
/// ```
/// use gyrobeam_numerics::duplicate_key;
/// assert_eq!(duplicate_key(r#"{"a": {"b": 1, "b": 2}}"#).as_deref(), Some("a.b"));
/// assert_eq!(duplicate_key(r#"{"l": [{"x": 1}, {"x": 1, "y": 0, "x": 2}]}"#).as_deref(), Some("l[1].x"));
/// assert_eq!(duplicate_key(r#"{"a": 1, "b": {"a": 2}}"#), None);
/// ```
pub fn duplicate_key(text: &str) -> Option<String> {
    let path = RefCell::new(Vec::new());
    let found = RefCell::new(None);
    let mut de = serde_json::Deserializer::from_str(text);
    // Nesting deeper than serde_json's recursion limit is an error of the text, reported
    // by the reader's own parse; no stack is at risk here.
    let _ = Walk {
        path: &path,
        found: &found,
    }
    .deserialize(&mut de);
    found.into_inner()
}

/// One step of a path: an object key or a list index.
enum Step {
    Key(String),
    Index(usize),
}

fn render(path: &[Step]) -> String {
    let mut s = String::new();
    for step in path {
        match step {
            Step::Key(k) if s.is_empty() => s.push_str(k),
            Step::Key(k) => {
                s.push('.');
                s.push_str(k);
            }
            Step::Index(i) => s.push_str(&format!("[{i}]")),
        }
    }
    s
}

#[derive(Clone, Copy)]
struct Walk<'a> {
    path: &'a RefCell<Vec<Step>>,
    found: &'a RefCell<Option<String>>,
}

impl<'de> DeserializeSeed<'de> for Walk<'_> {
    type Value = ();
    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<(), D::Error> {
        d.deserialize_any(self)
    }
}

impl<'de> Visitor<'de> for Walk<'_> {
    type Value = ();

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("any JSON value")
    }
    fn visit_bool<E>(self, _: bool) -> Result<(), E> {
        Ok(())
    }
    fn visit_i64<E>(self, _: i64) -> Result<(), E> {
        Ok(())
    }
    fn visit_u64<E>(self, _: u64) -> Result<(), E> {
        Ok(())
    }
    fn visit_f64<E>(self, _: f64) -> Result<(), E> {
        Ok(())
    }
    fn visit_str<E>(self, _: &str) -> Result<(), E> {
        Ok(())
    }
    fn visit_unit<E>(self) -> Result<(), E> {
        Ok(())
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<(), A::Error> {
        let mut i = 0;
        loop {
            self.path.borrow_mut().push(Step::Index(i));
            let next = seq.next_element_seed(self)?;
            self.path.borrow_mut().pop();
            if next.is_none() {
                return Ok(());
            }
            i += 1;
        }
    }
    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<(), A::Error> {
        let mut seen = HashSet::new();
        while let Some(key) = map.next_key::<String>()? {
            self.path.borrow_mut().push(Step::Key(key.clone()));
            if !seen.insert(key) {
                *self.found.borrow_mut() = Some(render(&self.path.borrow()));
                return Err(de::Error::custom("duplicate key"));
            }
            map.next_value_seed(self)?;
            self.path.borrow_mut().pop();
        }
        Ok(())
    }
}
