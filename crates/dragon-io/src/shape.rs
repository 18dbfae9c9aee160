//! The shape of a configuration's TOML before its values are read: each table of the file is a
//! table (`[coil]`, not `coil = []` nor `[[coil]]`), and a value of the wrong type is named in
//! TOML's words (`a date-time`, `an array of tables`) rather than in the words of the Rust
//! type it was read into (`map`, `expected i64`).

use crate::error::{ConfigError, Wanted};

/// The configuration's tables: each must be written as one table.
const TABLES: [&str; 7] = [
    "dragon", "coil", "turn", "animate", "route", "tempo", "venue",
];

/// A TOML value's kind, in the words of the TOML format.
pub fn toml_kind(value: &toml::Value) -> &'static str {
    use toml::Value as V;
    match value {
        V::String(_) => "a string",
        V::Integer(_) => "an integer",
        V::Float(_) => "a float",
        V::Boolean(_) => "a boolean",
        V::Datetime(_) => "a date-time",
        V::Array(a) if !a.is_empty() && a.iter().all(toml::Value::is_table) => "an array of tables",
        V::Array(_) => "an array",
        V::Table(_) => "a table",
    }
}

/// Refuse a configuration table that is not written as one table, naming it.
pub fn check_tables(tables: &toml::Table) -> Result<(), ConfigError> {
    for name in TABLES {
        let Some(value) = tables.get(name) else {
            continue;
        };
        if !value.is_table() {
            return Err(ConfigError::WrongType {
                key: name.to_string(),
                wants: Wanted::Table,
                holds: toml_kind(value).to_string(),
                at: None,
            });
        }
    }
    if let Some(segments) = tables
        .get("route")
        .and_then(|r| r.get("segment"))
        .filter(|s| !s.is_array())
    {
        return Err(ConfigError::WrongType {
            key: "route.segment".into(),
            wants: Wanted::ArrayOfTables,
            holds: toml_kind(segments).to_string(),
            at: None,
        });
    }
    Ok(())
}

/// The value at a dotted key such as `coil.pitch_m` or `route.segment[2].radius_m` (arrays
/// counted from 1), if the tables hold one there.
pub fn value_at<'a>(tables: &'a toml::Table, key: &str) -> Option<&'a toml::Value> {
    let mut parts = key.split('.');
    let mut value = index(tables.get(name_of(parts.next()?))?, parts_index(key, 0))?;
    for (n, part) in parts.enumerate() {
        value = index(value.get(name_of(part))?, parts_index(key, n + 1))?;
    }
    Some(value)
}

/// `segment` of `segment[2]`.
fn name_of(part: &str) -> &str {
    part.split('[').next().unwrap_or(part)
}

/// The 1-based index written after part `n` of `key`, if any.
fn parts_index(key: &str, n: usize) -> Option<usize> {
    let part = key.split('.').nth(n)?;
    part.split_once('[')?.1.strip_suffix(']')?.parse().ok()
}

fn index(value: &toml::Value, at: Option<usize>) -> Option<&toml::Value> {
    match at {
        None => Some(value),
        Some(n) => value.as_array()?.get(n.checked_sub(1)?),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tables(text: &str) -> toml::Table {
        toml::from_str(text).unwrap()
    }

    #[test]
    fn a_table_written_as_anything_else_is_named() {
        for (text, key, kind) in [
            ("coil = []", "coil", "an array"),
            ("[[dragon]]\nbenches = 3", "dragon", "an array of tables"),
            ("turn = 3", "turn", "an integer"),
            ("[route]\nsegment = 1", "route.segment", "an integer"),
        ] {
            match check_tables(&tables(text)) {
                Err(e @ ConfigError::WrongType { .. }) => {
                    let ConfigError::WrongType { key: k, holds, .. } = &e else {
                        unreachable!()
                    };
                    assert_eq!(k, key, "{text}");
                    assert_eq!(holds, kind, "{text}");
                    assert!(e.to_string().ends_with(kind), "{text}: {e}");
                }
                other => panic!("{text}: {other:?}"),
            }
        }
        assert!(check_tables(&tables("[coil]\npitch_m = 0.5")).is_ok());
    }

    #[test]
    fn values_are_found_by_their_dotted_keys() {
        let t = tables(
            "[coil]\npitch_m = 1979-05-27\n[route]\n[[route.segment]]\nkind = \"line\"\n[[route.segment]]\nradius_m = \"x\"\n",
        );
        assert_eq!(
            toml_kind(value_at(&t, "coil.pitch_m").unwrap()),
            "a date-time"
        );
        assert_eq!(
            value_at(&t, "route.segment[2].radius_m").and_then(|v| v.as_str()),
            Some("x")
        );
        assert!(value_at(&t, "route.segment[3].radius_m").is_none());
    }

    #[test]
    fn a_value_of_the_wrong_type_is_named_in_toml_words() {
        let e = crate::Config::from_toml("[coil]\npitch_m = 1979-05-27\n", "c.toml").unwrap_err();
        assert!(
            matches!(&e, ConfigError::WrongType { key, wants: Wanted::Number, holds, at }
                if key == "coil.pitch_m" && holds == "a date-time"
                    && at.as_deref() == Some("c.toml line 2")),
            "{e:?}"
        );
        assert_eq!(
            e.to_string(),
            "coil.pitch_m: must be a number, got a date-time (c.toml line 2)"
        );
    }
}
