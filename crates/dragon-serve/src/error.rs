//! The error of a request that cannot be answered: an HTTP status and the one line that says
//! why, `<key>: <reason>` as the CLI prints it, with the key on its own where one is to blame.
//! Its JSON form is `{ "error": "<line>" }`, plus `"key"` when the key is known apart.

use dragon_answers::{Problem, ProblemKind};
use serde_json::{Value, json};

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
}

impl ApiError {
    /// An error with this status and message.
    pub fn new(status: u16, message: impl Into<String>) -> Self {
        Self {
            status,
            message: message.into(),
            key: None,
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

    /// The same, naming the key at fault.
    pub fn with_key(mut self, key: impl Into<String>) -> Self {
        self.key = Some(key.into());
        self
    }

    /// The JSON body that carries it.
    pub fn to_json(&self) -> Value {
        match &self.key {
            Some(key) => json!({ "error": self.message, "key": key }),
            None => json!({ "error": self.message }),
        }
    }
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
