//! The error of a request that cannot be answered: an HTTP status and the one line that says
//! why, `<key>: <reason>` as the CLI prints it, with the key on its own where one is to blame.
//! Its JSON form is `{ "error": "<line>" }`, plus `"key"` when the key is known apart.

use dragon_answers::{Problem, ProblemKind};
use serde::Serialize;
use serde_json::Value;

/// A request that cannot be answered: the status and the one-line reason.
#[derive(Clone, Debug, PartialEq)]
pub struct ApiError {
    /// HTTP status, 4xx for the client's fault, 503 when the server is too busy or an answer
    /// took too long, 500 otherwise.
    pub status: u16,
    /// One line: `<key>: <reason>`.
    pub message: String,
    /// The key at fault, where the message names one that is not a configuration key's
    /// (a duplicated key of the request body).
    pub key: Option<String>,
    /// Seconds after which the same request is worth sending again, sent as `Retry-After`:
    /// set on a 503 for a full class of answers, which empties as its answers finish.
    pub retry_after_s: Option<u32>,
}

impl ApiError {
    /// An error with this status and message.
    pub fn new(status: u16, message: impl Into<String>) -> Self {
        Self {
            status,
            message: message.into(),
            key: None,
            retry_after_s: None,
        }
    }

    /// Bad input (400).
    pub fn input(message: impl Into<String>) -> Self {
        Self::new(400, message)
    }

    /// Valid input that asks for more work than one request may (422).
    pub fn too_much(message: impl Into<String>) -> Self {
        Self::new(422, message)
    }

    /// A failure of the server's own (500).
    pub fn failure(message: impl Into<String>) -> Self {
        Self::new(500, message)
    }

    /// The server cannot take this now (503); worth trying again later.
    pub fn unavailable(message: impl Into<String>) -> Self {
        Self::new(503, message)
    }

    /// The server is too busy now (503), and the request is worth sending again in
    /// `seconds`.
    pub fn busy(message: impl Into<String>, seconds: u32) -> Self {
        Self {
            retry_after_s: Some(seconds),
            ..Self::unavailable(message)
        }
    }

    /// The same, naming the key at fault.
    pub fn with_key(mut self, key: impl Into<String>) -> Self {
        self.key = Some(key.into());
        self
    }

    /// The JSON body that carries it.
    pub fn to_json(&self) -> Value {
        let body = ErrorBody {
            error: &self.message,
            key: self.key.as_deref(),
        };
        // A struct of two strings always has a JSON form.
        serde_json::to_value(body).unwrap_or(Value::Null)
    }
}

/// `{ "error": "<line>" }`, with `"key"` when it is known.
#[derive(Serialize)]
struct ErrorBody<'a> {
    error: &'a str,
    #[serde(skip_serializing_if = "Option::is_none")]
    key: Option<&'a str>,
}

impl std::fmt::Display for ApiError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} {}", self.status, self.message)
    }
}

impl std::error::Error for ApiError {}

/// A question's problem: bad input and a question without an answer are the client's (400),
/// anything else the server's (500); the key at fault goes into the body's `key`.
impl From<Problem> for ApiError {
    fn from(p: Problem) -> Self {
        let error = match p.kind {
            ProblemKind::BadInput | ProblemKind::NoAnswer => Self::input(p.to_string()),
            ProblemKind::Failure => Self::failure(p.to_string()),
        };
        match p.key {
            Some(key) => error.with_key(key),
            None => error,
        }
    }
}

impl From<dragon_io::ConfigError> for ApiError {
    fn from(e: dragon_io::ConfigError) -> Self {
        Problem::from(e).into()
    }
}

impl From<dragon_core::InputError> for ApiError {
    fn from(e: dragon_core::InputError) -> Self {
        Problem::from(e).into()
    }
}
