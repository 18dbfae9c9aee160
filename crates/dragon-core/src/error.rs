//! The error for input that makes a question meaningless: it names the configuration key at
//! fault and says why, so every front end can report it in one line.

/// Input that cannot be used, with the configuration key it comes from.
#[derive(Clone, Debug, PartialEq)]
pub struct InputError {
    /// The configuration key, e.g. `coil.pitch_m`.
    pub key: &'static str,
    /// Why the value is unusable.
    pub reason: String,
}

impl InputError {
    /// An error for `key` with the given reason.
    pub fn new(key: &'static str, reason: impl Into<String>) -> Self {
        Self {
            key,
            reason: reason.into(),
        }
    }
}

impl std::fmt::Display for InputError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: {}", self.key, self.reason)
    }
}

impl std::error::Error for InputError {}

/// Check that `value` is finite and positive, naming `key` otherwise.
pub fn positive(key: &'static str, value: f64) -> Result<f64, InputError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(InputError::new(
            key,
            format!("must be a finite positive number, got {value}"),
        ))
    }
}
