//! How failures cross into Python: bad input becomes `ValueError` with the CLI's one-line
//! message, any other failure `RuntimeError`, and a Rust panic is caught before it reaches the
//! interpreter and raised as `RuntimeError` too, so that `except Exception` sees it.

use std::panic::{AssertUnwindSafe, catch_unwind};

use dragon_answers::{Problem, ProblemKind};
use pyo3::PyErr;
use pyo3::exceptions::{PyRuntimeError, PyValueError};

/// A failure of a `bench_dragon` call: the answers layer's [`Problem`], on its way to a
/// Python exception.
#[derive(Debug)]
pub struct Error(pub Problem);

impl Error {
    /// Bad input that names its key in the message (raised as `ValueError`).
    pub fn input(message: impl Into<String>) -> Self {
        Self(Problem::bad_input_unkeyed(message))
    }

    /// Anything else (raised as `RuntimeError`).
    pub fn failure(message: impl Into<String>) -> Self {
        Self(Problem::failure(message))
    }
}

impl From<Problem> for Error {
    fn from(p: Problem) -> Self {
        Self(p)
    }
}

impl From<dragon_core::InputError> for Error {
    fn from(e: dragon_core::InputError) -> Self {
        Self(e.into())
    }
}

impl From<dragon_io::ConfigError> for Error {
    fn from(e: dragon_io::ConfigError) -> Self {
        Self(e.into())
    }
}

impl From<Error> for PyErr {
    fn from(Error(p): Error) -> Self {
        match p.kind {
            ProblemKind::BadInput | ProblemKind::NoAnswer => PyValueError::new_err(p.to_string()),
            ProblemKind::Failure => PyRuntimeError::new_err(p.to_string()),
        }
    }
}

/// Run `f`, turning a panic inside it into a failure.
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
            Err(Error::failure(format!(
                "internal error in bench_dragon (please report it): {what}"
            )))
        }
    }
}
