//! The `config` argument: a dict with the TOML file's tables and keys (or `None` for the
//! contest values), turned into the same [`Config`] the CLI loads and validated by the same
//! code, so a bad value raises the CLI's message naming the key.

use dragon_io::Config;
use pyo3::prelude::*;

use crate::error::Error;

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

/// Parse and validate a JSON-shaped configuration.
fn from_json(value: &serde_json::Value) -> Result<Config, Error> {
    let config: Config =
        serde_json::from_value(value.clone()).map_err(|e| Error::Input(format!("config: {e}")))?;
    config.validate()?;
    Ok(config)
}
