//! How failures cross into Python: bad input becomes `ValueError` with the CLI's one-line
//! message, any other failure `RuntimeError`, and a Rust panic is caught before it reaches the
//! interpreter and raised as `RuntimeError` too, so that `except Exception` sees it.

use std::panic::{AssertUnwindSafe, catch_unwind};

use pyo3::PyErr;
use pyo3::exceptions::{PyRuntimeError, PyValueError};

/// A failure of a `bench_dragon` call.
#[derive(Debug)]
pub enum Error {
    /// Bad input: the configuration or an argument (raised as `ValueError`).
    Input(String),
    /// Anything else (raised as `RuntimeError`).
    Failure(String),
}

impl From<dragon_core::InputError> for Error {
    fn from(e: dragon_core::InputError) -> Self {
        Self::Input(dragon_io::keys::input_message(&e))
    }
}

impl From<dragon_io::ConfigError> for Error {
    fn from(e: dragon_io::ConfigError) -> Self {
        Self::Input(e.to_string())
    }
}

impl From<dragon_io::document::DocumentError> for Error {
    fn from(e: dragon_io::document::DocumentError) -> Self {
        use dragon_io::document::DocumentError;
        match e {
            DocumentError::Input(m) => Self::Input(m),
            DocumentError::Failure(m) => Self::Failure(m),
        }
    }
}

impl From<Error> for PyErr {
    fn from(e: Error) -> Self {
        match e {
            Error::Input(m) => PyValueError::new_err(m),
            Error::Failure(m) => PyRuntimeError::new_err(m),
        }
    }
}

/// Run `f`, turning a panic inside it into [`Error::Failure`].
///
/// The computation is pure (it owns or only reads what it touches), so nothing is left half
/// updated when it unwinds.
pub fn guarded<T>(f: impl FnOnce() -> Result<T, Error>) -> Result<T, Error> {
    match catch_unwind(AssertUnwindSafe(f)) {
        Ok(result) => result,
        Err(payload) => {
            let what = payload
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown panic".to_string());
            Err(Error::Failure(format!(
                "internal error in bench_dragon (please report it): {what}"
            )))
        }
    }
}
