//! Request bodies read as JSON strictly: the same values as `serde_json`'s, except that an
//! object holding a key twice is refused, naming the key by its path (`config.coil.pitch_m`),
//! where a lax reader would quietly keep the last one.

use std::cell::RefCell;
use std::fmt;

use serde::de::{self, DeserializeSeed, Deserializer, MapAccess, SeqAccess, Visitor};
use serde_json::{Map, Value};

use crate::error::ApiError;

/// Parse a request body: a JSON value with no key given twice in any object.
pub fn parse_body(body: &[u8]) -> Result<Value, ApiError> {
    let duplicate = RefCell::new(None);
    let mut reader = serde_json::Deserializer::from_slice(body);
    let parsed = Node {
        path: String::new(),
        duplicate: &duplicate,
    }
    .deserialize(&mut reader)
    .and_then(|v| reader.end().map(|()| v));
    match (parsed, duplicate.into_inner()) {
        (Ok(v), _) => Ok(v),
        (Err(_), Some(key)) => Err(ApiError::input(format!(
            "{key}: given twice in the request body; give each key once"
        ))
        .with_key(key)),
        (Err(e), None) => Err(ApiError::input(format!("request body: not JSON: {e}"))),
    }
}

/// One value at `path`; records the first duplicated key it meets.
struct Node<'a> {
    path: String,
    duplicate: &'a RefCell<Option<String>>,
}

impl<'de> DeserializeSeed<'de> for Node<'_> {
    type Value = Value;

    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<Value, D::Error> {
        d.deserialize_any(self)
    }
}

impl<'de> Visitor<'de> for Node<'_> {
    type Value = Value;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a JSON value")
    }

    fn visit_bool<E>(self, v: bool) -> Result<Value, E> {
        Ok(Value::Bool(v))
    }

    fn visit_i64<E>(self, v: i64) -> Result<Value, E> {
        Ok(Value::from(v))
    }

    fn visit_u64<E>(self, v: u64) -> Result<Value, E> {
        Ok(Value::from(v))
    }

    fn visit_f64<E>(self, v: f64) -> Result<Value, E> {
        Ok(Value::from(v))
    }

    fn visit_str<E>(self, v: &str) -> Result<Value, E> {
        Ok(Value::String(v.to_string()))
    }

    fn visit_string<E>(self, v: String) -> Result<Value, E> {
        Ok(Value::String(v))
    }

    fn visit_unit<E>(self) -> Result<Value, E> {
        Ok(Value::Null)
    }

    fn visit_none<E>(self) -> Result<Value, E> {
        Ok(Value::Null)
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Value, A::Error> {
        let mut items = Vec::new();
        while let Some(v) = seq.next_element_seed(Node {
            path: format!("{}[{}]", self.path, items.len()),
            duplicate: self.duplicate,
        })? {
            items.push(v);
        }
        Ok(Value::Array(items))
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Value, A::Error> {
        let mut object = Map::new();
        while let Some(key) = map.next_key::<String>()? {
            let path = if self.path.is_empty() {
                key.clone()
            } else {
                format!("{}.{key}", self.path)
            };
            if object.contains_key(&key) {
                *self.duplicate.borrow_mut() = Some(path);
                return Err(de::Error::custom("duplicate key"));
            }
            let value = map.next_value_seed(Node {
                path,
                duplicate: self.duplicate,
            })?;
            object.insert(key, value);
        }
        Ok(Value::Object(object))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_are_serde_jsons_and_a_duplicate_is_named_by_its_path() {
        let text = br#"{"config":{"coil":{"pitch_m":0.55}},"times_s":[0,1.5,-2e3],"x":null}"#;
        assert_eq!(
            parse_body(text).unwrap(),
            serde_json::from_slice::<Value>(text).unwrap()
        );
        let e = parse_body(br#"{"config":{"coil":{"pitch_m":0.55,"pitch_m":0.6}}}"#).unwrap_err();
        assert_eq!(e.status, 400);
        assert_eq!(e.key.as_deref(), Some("config.coil.pitch_m"));
        assert!(
            e.message.starts_with("config.coil.pitch_m: "),
            "{}",
            e.message
        );
        let e = parse_body(br#"[{"a":1},{"a":1,"a":2}]"#).unwrap_err();
        assert_eq!(e.key.as_deref(), Some("[1].a"));
        let e = parse_body(b"{} x").unwrap_err();
        assert!(
            e.message.starts_with("request body: not JSON: "),
            "{}",
            e.message
        );
    }
}
