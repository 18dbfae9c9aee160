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
    let value: serde_json::Value = pythonize::depythonize(obj)
        .map_err(|e| Error::Input(format!("config: cannot be read as a table: {e}")))?;
    if !value.is_object() {
        return Err(Error::Input(
            "config: must be a dict of tables such as {\"coil\": {\"pitch_m\": 0.5}}".into(),
        ));
    }
    from_json(&value)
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
