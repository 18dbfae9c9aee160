//! A question the toolkit answers: what it is called, how it is solved from a configuration,
//! and the answer it gives. Every front end (the command line, the server, Python, the map
//! sweep) asks through this trait, so each question is solved in one place.

use dragon_io::Config;
use serde::Serialize;
use serde_json::Value;

use crate::problem::Problem;

/// Told of a long question's steps as they finish, to draw a progress bar.
pub trait Progress: Sync {
    /// One more of the question's [`Question::steps`] is done.
    fn step(&self) {}
}

/// A progress that nobody watches.
#[derive(Clone, Copy, Debug, Default)]
pub struct Quiet;

impl Progress for Quiet {}

/// One question, answered from a configuration.
pub trait Question {
    /// The answer; its JSON form is the question's document.
    type Answer: Serialize;

    /// The name of the question on the command line and in the API (`collide`, `min-pitch`).
    const NAME: &'static str;

    /// How many steps [`Progress::step`] counts off, and what they are, for a progress bar.
    fn steps(&self) -> Option<(u64, &'static str)> {
        None
    }

    /// Solve the question for `config`.
    fn solve(&self, config: &Config, progress: &dyn Progress) -> Result<Self::Answer, Problem>;
}

/// An answer's JSON document. Keys come out sorted, as every document has always had them.
pub fn document<A: Serialize>(answer: &A) -> Result<Value, Problem> {
    serde_json::to_value(answer).map_err(|e| Problem::failure(format!("answer as JSON: {e}")))
}

/// Solve `question` for `config` and give its document.
pub fn answer_document<Q: Question>(question: &Q, config: &Config) -> Result<Value, Problem> {
    document(&question.solve(config, &Quiet)?)
}
