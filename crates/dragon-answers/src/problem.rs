//! Why a question has no answer for a configuration: one error for every front end. The
//! command line turns its kind into an exit code, the server into an HTTP status, Python into
//! an exception class; all three show the same key and reason.

use dragon_core::InputError;
use dragon_io::ConfigError;
use serde::Serialize;

/// What kind of failure a [`Problem`] is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ProblemKind {
    /// The configuration is broken or its geometry impossible: the user must change it.
    BadInput,
    /// The input is sound but the question has no answer there (no contact before the
    /// centre, no passable turn, no speed peak).
    NoAnswer,
    /// Anything else: a search that gave up, a file that could not be made.
    Failure,
}

/// Why a question could not be answered: its kind, the configuration key at fault when one
/// is, and why, in one line.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Problem {
    /// What kind of failure.
    pub kind: ProblemKind,
    /// The configuration key at fault (`coil.pitch_m`, `route.segment[2].radius_m`).
    pub key: Option<String>,
    /// Why, without the key.
    pub reason: String,
}

impl Problem {
    /// A bad value of `key`.
    pub fn bad_input(key: impl Into<String>, reason: impl Into<String>) -> Self {
        Self {
            kind: ProblemKind::BadInput,
            key: Some(key.into()),
            reason: reason.into(),
        }
    }

    /// Bad input that no single key is to blame for.
    pub fn bad_input_unkeyed(reason: impl Into<String>) -> Self {
        Self {
            kind: ProblemKind::BadInput,
            key: None,
            reason: reason.into(),
        }
    }

    /// A failure that is nobody's input.
    pub fn failure(reason: impl Into<String>) -> Self {
        Self {
            kind: ProblemKind::Failure,
            key: None,
            reason: reason.into(),
        }
    }

    /// The same problem, of another kind.
    pub fn with_kind(mut self, kind: ProblemKind) -> Self {
        self.kind = kind;
        self
    }

    /// Whether the user's input is to blame.
    pub fn is_bad_input(&self) -> bool {
        self.kind == ProblemKind::BadInput
    }
}

impl Problem {
    /// The problem as a request names its keys: a command-line flag's key (`--rotate`) as the
    /// request's own (`rotate`), for the API and Python, which take the flags as keys.
    pub fn for_request(mut self) -> Self {
        if let Some(key) = &mut self.key
            && let Some(bare) = key.strip_prefix("--")
        {
            *key = bare.to_string();
        }
        self
    }
}

impl std::fmt::Display for Problem {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        // Whichever layer wrote a number into the reason, no 300-digit echo reaches a line.
        let reason = dragon_io::limits::readable_numbers(&self.reason);
        match &self.key {
            Some(key) => write!(f, "{key}: {reason}"),
            None => f.write_str(&reason),
        }
    }
}

impl std::error::Error for Problem {}

impl From<InputError> for Problem {
    fn from(e: InputError) -> Self {
        Self::bad_input(dragon_io::keys::config_key(e.quantity), e.reason)
    }
}

impl From<ConfigError> for Problem {
    fn from(e: ConfigError) -> Self {
        match e {
            ConfigError::Invalid(e) => e.into(),
            other => match other.keyed() {
                Some((key, reason)) => Self::bad_input(key, reason),
                None => Self::bad_input_unkeyed(other.to_string()),
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use dragon_core::{Quantity, Role, Subject};

    #[test]
    fn a_core_error_names_its_configuration_key_once() {
        let p = Problem::from(InputError::new(
            Quantity::new(Subject::Turnaround, Role::Radius),
            "too small",
        ));
        assert_eq!(p.key.as_deref(), Some("turn.radius_m"));
        assert_eq!(p.to_string(), "turn.radius_m: too small");
        assert!(p.is_bad_input());
    }

    #[test]
    fn a_keyed_configuration_error_keeps_its_key_apart() {
        let p = Problem::from(ConfigError::Value {
            key: "route.segment[2].radius_m".into(),
            reason: "must be positive".into(),
        });
        assert_eq!(p.key.as_deref(), Some("route.segment[2].radius_m"));
        assert_eq!(p.reason, "must be positive");
    }
}
