//! The `config` argument: a dict with the TOML file's tables and keys (or `None` for the
//! contest values), turned into the same [`Config`] the CLI loads and validated by the same
//! code, so a bad value raises the CLI's message naming the key.

use dragon_io::{Config, ConfigError};
use pyo3::prelude::*;

use crate::error::Error;

/// A TOML configuration, checked by the CLI's loader, as the table it holds (only the keys
/// written in it; missing keys keep their contest values when it is passed back as `config`).
/// `origin` names the source in messages, as the CLI does with the file's path.
pub fn toml_table(text: &str, origin: &str) -> Result<toml::Table, Error> {
    Config::from_toml(text, origin)?;
    text.parse::<toml::Table>()
        .map_err(|e| Error::Input(format!("{origin}: {}", e.message().trim())))
}

/// The configuration of a `config` argument.
pub fn from_py(config: Option<&Bound<'_, PyAny>>) -> Result<Config, Error> {
    let Some(obj) = config.filter(|c| !c.is_none()) else {
        return Ok(Config::default());
    };
    let value = to_json(obj, "config")?;
    if !value.is_object() {
        return Err(Error::Input(
            "config: must be a dict of tables such as {\"coil\": {\"pitch_m\": 0.5}}".into(),
        ));
    }
    from_json(&value)
}

/// A Python value as JSON: dicts with string keys, lists and tuples, strings, booleans, and
/// numbers, numpy scalars included (anything with `__index__` or `__float__`). `path` is the
/// dotted key, for messages; `None` and non-finite numbers are refused there, since TOML has
/// no null and the CLI's checks would name the key anyway.
fn to_json(obj: &Bound<'_, PyAny>, path: &str) -> Result<serde_json::Value, Error> {
    use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};
    use serde_json::Value;
    let bad = |why: String| Error::Input(format!("{path}: {why}"));
    if obj.is_none() {
        return Err(bad(
            "None is not a value: leave the key out for its default".into(),
        ));
    }
    if let Ok(b) = obj.cast::<PyBool>() {
        return Ok(Value::Bool(b.is_true()));
    }
    if let Ok(s) = obj.cast::<PyString>() {
        return Ok(Value::String(s.to_string()));
    }
    if let Ok(d) = obj.cast::<PyDict>() {
        let mut map = serde_json::Map::new();
        for (k, v) in d.iter() {
            let key: String = k
                .extract()
                .map_err(|_| bad(format!("keys must be strings, got {k}")))?;
            let inner = format!("{path}.{key}");
            let inner = inner.strip_prefix("config.").unwrap_or(&inner);
            map.insert(key, to_json(&v, inner)?);
        }
        return Ok(Value::Object(map));
    }
    if obj.is_instance_of::<PyList>() || obj.is_instance_of::<PyTuple>() {
        let mut items = Vec::new();
        for (k, v) in obj.try_iter().map_err(|e| bad(e.to_string()))?.enumerate() {
            let v = v.map_err(|e| bad(e.to_string()))?;
            items.push(to_json(&v, &format!("{path}[{}]", k + 1))?);
        }
        return Ok(Value::Array(items));
    }
    let is_int = obj.is_instance_of::<PyInt>() || obj.hasattr("__index__").unwrap_or(false);
    if is_int && !obj.is_instance_of::<PyFloat>() {
        let n: i64 = obj
            .call_method0("__index__")
            .and_then(|i| i.extract())
            .map_err(|_| bad(format!("the integer {obj} is out of range")))?;
        return Ok(Value::from(n));
    }
    if obj.hasattr("__float__").unwrap_or(false) {
        let x: f64 = obj
            .call_method0("__float__")
            .and_then(|f| f.extract())
            .map_err(|e| bad(e.to_string()))?;
        return serde_json::Number::from_f64(x)
            .map(Value::Number)
            .ok_or_else(|| bad(format!("must be a finite number, got {x}")));
    }
    let type_name = obj
        .get_type()
        .name()
        .map_or_else(|_| "?".to_string(), |n| n.to_string());
    Err(bad(format!(
        "type {type_name} is not a configuration value (numbers, strings, booleans, lists, dicts)"
    )))
}

/// Parse and validate a JSON-shaped configuration with [`Config::from_json`], the explorer's
/// code path. Range errors keep its message, which is the CLI's; a value of the wrong type or
/// an unknown key is named as `table.key` in place of the line of the TOML it was read as.
fn from_json(value: &serde_json::Value) -> Result<Config, Error> {
    Config::from_json(value).map_err(|e| match e {
        ConfigError::Parse(message) => {
            let reason = message
                .split_once(": ")
                .filter(|(origin, _)| origin.starts_with("config"))
                .map_or(message.as_str(), |(_, reason)| reason);
            Error::Input(format!("{}: {reason}", culprit(value)))
        }
        other => Error::from(other),
    })
}

/// The `table.key` whose value alone fails to deserialize, or `config` when none does alone
/// (serde's message names the value's type but not where it sits).
fn culprit(value: &serde_json::Value) -> String {
    let Some(tables) = value.as_object() else {
        return "config".into();
    };
    for (table, keys) in tables {
        let empty = serde_json::json!({ table.as_str(): {} });
        let Some(keys) = keys.as_object() else {
            return table.clone();
        };
        if serde_json::from_value::<Config>(empty).is_err() {
            return table.clone();
        }
        for (key, v) in keys {
            let single = serde_json::json!({ table.as_str(): { key.as_str(): v } });
            if serde_json::from_value::<Config>(single).is_err() {
                return format!("{table}.{key}");
            }
        }
    }
    "config".into()
}
