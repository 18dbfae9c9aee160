//! Why a configuration could not be used: [`ConfigError`], what a key takes ([`Wanted`]),
//! the constructors of a bad value's error, and where in a TOML text a key is written, for
//! citing its line.

use dragon_core::InputError;

use crate::numbers::{readable_numbers, short};

/// Why a configuration could not be used.
#[derive(Debug)]
pub enum ConfigError {
    /// The file could not be read.
    Read(String, std::io::Error),
    /// The TOML is malformed or has unknown keys or wrong types.
    Parse(String),
    /// A value is out of range.
    Invalid(InputError),
    /// A value is unusable, with its key (e.g. `coil.pitch_m`, `route.segment[2].radius_m`).
    Value {
        /// The key.
        key: String,
        /// Why.
        reason: String,
    },
    /// A value of the wrong type: what the key takes and what it holds, so that each front
    /// end can word them itself (TOML's words here, Python's in the Python package).
    WrongType {
        /// The key (`coil.pitch_m`, `route.segment[2].length_m`, or a table's name).
        key: String,
        /// What the key takes.
        wants: Wanted,
        /// What it holds: a TOML kind ("a float", "a date-time"), or the value as written.
        holds: String,
        /// Where in the source, if known (`config.toml line 3`).
        at: Option<String>,
    },
}

/// What a key takes, for a [`ConfigError::WrongType`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Wanted {
    /// A table, written `[key]`.
    Table,
    /// An array of tables, written `[[key]]`.
    ArrayOfTables,
    /// A number.
    Number,
    /// A whole number.
    Integer,
    /// A whole number, 0 or more.
    Count,
    /// `true` or `false`.
    Boolean,
    /// A string.
    Text,
    /// An array of this many numbers.
    Numbers(usize),
    /// An array.
    Array,
    /// Anything else, in the reader's own words.
    Other(String),
}

impl Wanted {
    /// What serde says it expected (`f64`, `i64`, `a sequence`, `struct CoilConfig`).
    pub fn from_serde(expected: &str) -> Self {
        let expected = expected.trim();
        match expected {
            "f64" | "f32" => Self::Number,
            "i8" | "i16" | "i32" | "i64" | "isize" => Self::Integer,
            "u8" | "u16" | "u32" | "u64" | "usize" => Self::Count,
            "a boolean" | "bool" => Self::Boolean,
            "a string" | "a borrowed string" => Self::Text,
            "a sequence" => Self::Array,
            _ if expected.starts_with("struct ") || expected.ends_with("map") => Self::Table,
            _ => match expected
                .strip_prefix("an array of length ")
                .and_then(|n| n.parse().ok())
            {
                Some(n) => Self::Numbers(n),
                None => Self::Other(expected.to_string()),
            },
        }
    }

    /// In TOML's words, for `key` (`a table [coil]`, `an integer`).
    pub fn in_toml_words(&self, key: &str) -> String {
        match self {
            Self::Table => format!("a table [{key}]"),
            Self::ArrayOfTables => format!("an array of tables [[{key}]]"),
            Self::Number => "a number".into(),
            Self::Integer => "an integer".into(),
            Self::Count => "an integer, 0 or more".into(),
            Self::Boolean => "a boolean".into(),
            Self::Text => "a string".into(),
            Self::Numbers(n) => format!("an array of {n} numbers"),
            Self::Array => "an array".into(),
            Self::Other(words) => words.clone(),
        }
    }
}

impl std::fmt::Display for ConfigError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        // Whatever wrote a number into the message (TOML's echo of a value, a core reason),
        // no 300-digit number reaches the line.
        let line = match self {
            Self::Read(path, e) => format!("cannot read configuration {path}: {e}"),
            Self::Parse(msg) => msg.clone(),
            Self::Invalid(e) => crate::keys::input_message(e),
            Self::Value { .. } | Self::WrongType { .. } => {
                let (key, reason) = self.keyed().unwrap_or_default();
                format!("{key}: {reason}")
            }
        };
        f.write_str(&readable_numbers(&line))
    }
}

impl ConfigError {
    /// The key at fault and why, for an error that names one.
    pub fn keyed(&self) -> Option<(String, String)> {
        match self {
            Self::Value { key, reason } => Some((key.clone(), reason.clone())),
            Self::WrongType {
                key,
                wants,
                holds,
                at,
            } => {
                let at = at.as_ref().map_or(String::new(), |a| format!(" ({a})"));
                let reason = format!("must be {}, got {holds}{at}", wants.in_toml_words(key));
                Some((key.clone(), reason))
            }
            Self::Read(..) | Self::Parse(_) | Self::Invalid(_) => None,
        }
    }
}

impl std::error::Error for ConfigError {}

impl From<InputError> for ConfigError {
    fn from(e: InputError) -> Self {
        Self::Invalid(e)
    }
}

/// A bad value of configuration key `key`.
pub(crate) fn bad(key: impl Into<String>, reason: impl Into<String>) -> ConfigError {
    ConfigError::Value {
        key: key.into(),
        reason: reason.into(),
    }
}

/// A finite value.
pub(crate) fn finite(key: &str, v: f64) -> Result<f64, ConfigError> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(bad(
            key,
            format!("must be a finite number, got {}", short(v)),
        ))
    }
}

/// A finite positive value.
pub(crate) fn positive(key: &str, v: f64) -> Result<f64, ConfigError> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(bad(
            key,
            format!("must be a finite positive number, got {}", short(v)),
        ))
    }
}

/// A finite value in `[lo, hi]`.
pub(crate) fn within(
    key: &str,
    v: f64,
    (lo, hi): (f64, f64),
    unit: &str,
) -> Result<f64, ConfigError> {
    if v.is_finite() && v >= lo && v <= hi {
        Ok(v)
    } else {
        Err(bad(
            key,
            format!(
                "must be between {} and {} {unit}, got {}",
                short(lo),
                short(hi),
                short(v)
            ),
        ))
    }
}

/// A fault of a key of `[route]` (a segment's, found after the tables were read) with the
/// line of `text` that holds it: the key's own line, or for a key the segment lacks its
/// `[[route.segment]]` line.
pub(crate) fn cite_route_line(e: ConfigError, text: &str, origin: &str) -> ConfigError {
    let line_of = |key: &str| {
        let (table, _) = key.rsplit_once('.')?;
        line_of_key(text, key).or_else(|| line_of_key(text, table))
    };
    match e {
        ConfigError::Value { key, reason } if key.starts_with("route.") => {
            let cited = reason.contains(&format!("{origin} line "));
            match line_of(&key).filter(|_| !cited) {
                Some(line) => ConfigError::Value {
                    reason: format!("{reason} ({origin} line {line})"),
                    key,
                },
                None => ConfigError::Value { key, reason },
            }
        }
        ConfigError::WrongType {
            key,
            wants,
            holds,
            at: None,
        } if key.starts_with("route.") => ConfigError::WrongType {
            at: line_of(&key).map(|line| format!("{origin} line {line}")),
            key,
            wants,
            holds,
        },
        other => other,
    }
}

/// The line (from 1) of a TOML text where the dotted `key` (`route.segment[2].radius_m`) is
/// written, or where the table `key` (`route.segment[2]`) opens; the inverse of [`key_at`].
fn line_of_key(text: &str, key: &str) -> Option<usize> {
    let mut table = String::new();
    let mut counts: std::collections::HashMap<String, usize> = std::collections::HashMap::new();
    for (i, raw) in text.lines().enumerate() {
        let line = raw.trim();
        if let Some(name) = line.strip_prefix("[[").and_then(|l| l.split("]]").next()) {
            let name = name.trim().to_string();
            let n = counts.entry(name.clone()).or_insert(0);
            *n += 1;
            table = format!("{name}[{n}]");
            if table == key {
                return Some(i + 1);
            }
            continue;
        }
        if let Some(name) = line.strip_prefix('[').and_then(|l| l.split(']').next()) {
            table = name.trim().to_string();
            if table == key {
                return Some(i + 1);
            }
            continue;
        }
        let Some((name, _)) = line.split_once('=') else {
            continue;
        };
        let name = name.trim().trim_matches('"');
        let dotted = if table.is_empty() {
            name.to_string()
        } else {
            format!("{table}.{name}")
        };
        if dotted == key {
            return Some(i + 1);
        }
    }
    None
}

/// The dotted key whose line holds byte `at` of a TOML text: the table header above it (an
/// array of tables counted from 1) and the key on that line.
pub(crate) fn key_at(text: &str, at: usize) -> Option<String> {
    let mut table = String::new();
    let mut counts: std::collections::HashMap<String, usize> = std::collections::HashMap::new();
    let mut offset = 0;
    for raw in text.split_inclusive('\n') {
        let end = offset + raw.len();
        let line = raw.trim();
        if let Some(name) = line.strip_prefix("[[").and_then(|l| l.split("]]").next()) {
            let name = name.trim().to_string();
            let n = counts.entry(name.clone()).or_insert(0);
            *n += 1;
            table = format!("{name}[{n}]");
        } else if let Some(name) = line.strip_prefix('[').and_then(|l| l.split(']').next()) {
            table = name.trim().to_string();
        }
        if at < end || end == text.len() {
            let key = line.split('=').next()?.trim();
            if line.starts_with('[') || !line.contains('=') || key.is_empty() {
                return (!table.is_empty()).then_some(table);
            }
            return Some(if table.is_empty() {
                key.to_string()
            } else {
                format!("{table}.{key}")
            });
        }
        offset = end;
    }
    None
}
