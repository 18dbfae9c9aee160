//! The `config` argument: a dict with the TOML file's tables and keys (or `None` for the
//! contest values), turned into the same [`Config`] the CLI loads and validated by the same
//! code, so a bad value raises the CLI's message naming the key.

use std::collections::HashMap;

use dragon_io::{Config, ConfigError, Wanted};
use pyo3::prelude::*;

use crate::error::Error;

/// A TOML configuration, checked by the CLI's loader, as the table it holds (only the keys
/// written in it; missing keys keep their contest values when it is passed back as `config`).
/// `origin` names the source in messages, as the CLI does with the file's path.
pub fn toml_table(text: &str, origin: &str) -> Result<toml::Table, Error> {
    Config::from_toml(text, origin)?;
    text.parse::<toml::Table>()
        .map_err(|e| Error::input(format!("{origin}: {}", e.message().trim())))
}

/// The configuration of a `config` argument.
pub fn from_py(config: Option<&Bound<'_, PyAny>>) -> Result<Config, Error> {
    let Some(obj) = config.filter(|c| !c.is_none()) else {
        return Ok(Config::default());
    };
    let mut written = Written::new();
    let value = to_json(obj, "config", 0, &mut written)?;
    if !value.is_object() {
        return Err(Error::input(format!(
            "config: must be a dict of tables such as {{\"coil\": {{\"pitch_m\": 0.5}}}}, got {}",
            python_repr(obj)
        )));
    }
    from_json(&value, &written)
}

/// Most tables and lists around a value: a configuration nests four (`route`, `segment`, a
/// segment's table, `centre`), so this leaves room and still stops a dict that contains
/// itself long before the stack ends.
const MAX_DEPTH: usize = 32;

/// What Python wrote for each value, by dotted key (`coil.pitch_m`, `route.segment[2]`), so
/// that a message can quote the value as the user typed it rather than as TOML would.
type Written = HashMap<String, String>;

/// `repr()` of a Python value, or its type's name if even that fails.
fn python_repr(obj: &Bound<'_, PyAny>) -> String {
    obj.repr()
        .map_or_else(|_| format!("a {}", type_name(obj)), |r| r.to_string())
}

fn type_name(obj: &Bound<'_, PyAny>) -> String {
    obj.get_type()
        .name()
        .map_or_else(|_| "?".to_string(), |n| n.to_string())
}

/// A Python value as JSON: dicts with string keys, lists and tuples, strings, booleans, and
/// numbers, numpy scalars included (anything with `__index__` or `__float__`). `path` is the
/// dotted key, for messages; `None` and non-finite numbers are refused there, since TOML has
/// no null and the CLI's checks would name the key anyway. Each value's `repr()` goes into
/// `written` under its path. `depth` counts the tables and lists around `obj`: past
/// [`MAX_DEPTH`] the value is refused, so a dict that contains itself or one nested a hundred
/// thousand deep is a `ValueError`, not a stack overflow. An array-like value (a numpy array
/// or scalar, anything with `tolist()`) is read as the Python value it lists.
fn to_json(
    obj: &Bound<'_, PyAny>,
    path: &str,
    depth: usize,
    written: &mut Written,
) -> Result<serde_json::Value, Error> {
    use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};
    use serde_json::Value;
    let bad = |why: String| Error::input(format!("{path}: {why}"));
    if depth > MAX_DEPTH {
        return Err(bad(format!(
            "nested more than {MAX_DEPTH} tables and lists deep (does it contain itself?); a configuration nests at most 4"
        )));
    }
    let plain = [
        obj.is_instance_of::<PyBool>(),
        obj.is_instance_of::<PyString>(),
        obj.is_instance_of::<PyDict>(),
        obj.is_instance_of::<PyList>(),
        obj.is_instance_of::<PyTuple>(),
        obj.is_instance_of::<PyInt>(),
        obj.is_instance_of::<PyFloat>(),
    ];
    if !plain.contains(&true) && obj.hasattr("tolist").unwrap_or(false) {
        let listed = obj.call_method0("tolist").map_err(|e| bad(e.to_string()))?;
        if !listed.is(obj) {
            return to_json(&listed, path, depth + 1, written);
        }
    }
    written.insert(path.to_string(), python_repr(obj));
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
                .map_err(|_| bad(format!("keys must be strings, got {}", python_repr(&k))))?;
            let inner = format!("{path}.{key}");
            let inner = inner.strip_prefix("config.").unwrap_or(&inner);
            map.insert(key, to_json(&v, inner, depth + 1, written)?);
        }
        return Ok(Value::Object(map));
    }
    if obj.is_instance_of::<PyList>() || obj.is_instance_of::<PyTuple>() {
        let mut items = Vec::new();
        for (k, v) in obj.try_iter().map_err(|e| bad(e.to_string()))?.enumerate() {
            let v = v.map_err(|e| bad(e.to_string()))?;
            items.push(to_json(
                &v,
                &format!("{path}[{}]", k + 1),
                depth + 1,
                written,
            )?);
        }
        return Ok(Value::Array(items));
    }
    let is_int = obj.is_instance_of::<PyInt>() || obj.hasattr("__index__").unwrap_or(false);
    if is_int && !obj.is_instance_of::<PyFloat>() {
        let index = obj
            .call_method0("__index__")
            .map_err(|e| bad(e.to_string()))?;
        if let Ok(n) = index.extract::<i64>() {
            return Ok(Value::from(n));
        }
        // Too large for a whole-number key; handed on as the float it rounds to, so a key
        // that takes a number judges its range, and a key that takes a count says so.
        let x: f64 = index
            .call_method0("__float__")
            .and_then(|f| f.extract())
            .map_err(|_| {
                bad(format!(
                    "is too large for any number, got {}",
                    python_repr(obj)
                ))
            })?;
        return serde_json::Number::from_f64(x)
            .map(Value::Number)
            .ok_or_else(|| bad(format!("must be a finite number, got {}", python_repr(obj))));
    }
    if obj.hasattr("__float__").unwrap_or(false) {
        let x: f64 = obj
            .call_method0("__float__")
            .and_then(|f| f.extract())
            .map_err(|e| bad(e.to_string()))?;
        return serde_json::Number::from_f64(x)
            .map(Value::Number)
            .ok_or_else(|| bad(format!("must be a finite number, got {}", python_repr(obj))));
    }
    Err(bad(format!(
        "a {} is not a configuration value (a number, a string, true or false, a list or a table), got {}",
        type_name(obj),
        python_repr(obj)
    )))
}

/// Parse and validate a JSON-shaped configuration with [`Config::from_json`], the explorer's
/// code path. Range errors keep its message, which is the CLI's; a value of the wrong type or
/// an unknown key gets a message in Python's terms (see [`plain_parse_message`]).
fn from_json(value: &serde_json::Value, written: &Written) -> Result<Config, Error> {
    Config::from_json(value).map_err(|e| match e {
        ConfigError::Parse(message) => Error::input(plain_parse_message(&message, value, written)),
        // A value of the wrong type: the guide's words for what the key takes, and the value
        // as Python wrote it.
        ConfigError::WrongType {
            key, wants, holds, ..
        } => {
            let got = written.get(&key).cloned().unwrap_or(holds);
            Error::input(format!(
                "{key}: must be {}, got {got}",
                in_python_words(&wants)
            ))
        }
        other => Error::from(other),
    })
}

/// What a key takes, in the words of the Python guide.
fn in_python_words(wants: &Wanted) -> String {
    match wants {
        Wanted::Table => "a table".into(),
        Wanted::ArrayOfTables => "a list of dicts".into(),
        Wanted::Number => "a number".into(),
        Wanted::Integer => "a whole number".into(),
        Wanted::Count => "a whole number, 0 or more".into(),
        Wanted::Boolean => "true or false".into(),
        Wanted::Text => "a string".into(),
        Wanted::Numbers(n) => format!("a list of {n} numbers"),
        Wanted::Array => "a list".into(),
        Wanted::Other(words) => words.clone(),
    }
}

/// The loader's message for a type error or an unknown key, rewritten for someone who wrote a
/// dict: the dotted key once, the kind of value wanted in words ("a number", "a whole number",
/// "a table") and the value as Python wrote it, with no line of the TOML text the dict was
/// turned into (the user never saw it) and no Rust type names.
fn plain_parse_message(message: &str, value: &serde_json::Value, written: &Written) -> String {
    let message = strip_line_reference(message);
    let (key, reason) = match message.split_once(": ") {
        Some((origin, reason)) if origin == "config" || origin.starts_with("config line") => {
            (culprit(value), reason)
        }
        Some((key, reason)) => (key.to_string(), reason),
        None => (culprit(value), message),
    };
    let reason = reason.strip_prefix(&format!("{key}: ")).unwrap_or(reason);
    let wrong = ["invalid type: ", "invalid value: "]
        .iter()
        .find_map(|p| reason.strip_prefix(p));
    if let Some((what, expected)) = wrong.and_then(|w| w.rsplit_once(", expected ")) {
        let got = written
            .get(&key)
            .cloned()
            .unwrap_or_else(|| what.to_string());
        let wants = in_python_words(&Wanted::from_serde(expected));
        return format!("{key}: must be {wants}, got {got}");
    }
    let reason = reason
        .replace("unknown field", "unknown key")
        .replace("missing field", "missing key")
        .replace("unknown variant", "unknown value");
    format!("{key}: {reason}")
}

/// `message` without the loader's trailing ` (config line N)`.
fn strip_line_reference(message: &str) -> &str {
    match message.rfind(" (config line ") {
        Some(at) if message.ends_with(')') => &message[..at],
        _ => message,
    }
}

/// `{ key: value }`.
fn one_key(key: &str, value: serde_json::Value) -> serde_json::Value {
    serde_json::Value::Object(serde_json::Map::from_iter([(key.to_string(), value)]))
}

/// The `table.key` whose value alone fails to deserialize, or `config` when none does alone.
fn culprit(value: &serde_json::Value) -> String {
    let Some(tables) = value.as_object() else {
        return "config".into();
    };
    for (table, keys) in tables {
        let empty = one_key(table, serde_json::Value::Object(serde_json::Map::new()));
        let Some(keys) = keys.as_object() else {
            return table.clone();
        };
        if serde_json::from_value::<Config>(empty).is_err() {
            return table.clone();
        }
        for (key, v) in keys {
            let single = one_key(table, one_key(key, v.clone()));
            if serde_json::from_value::<Config>(single).is_err() {
                return format!("{table}.{key}");
            }
        }
    }
    "config".into()
}
